#include "fieldguide/transcribe/switching_function.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

namespace {

void check_size(const char* what, std::size_t got, int want) {
  if (static_cast<int>(got) != want)
    throw Error(std::string("switching_function: ") + what + " has " + std::to_string(got) +
                " entries, the problem " + std::to_string(want));
}

}  // namespace

void switching_function(const Problem& problem, int phase, double t, std::span<const double> x,
                        std::span<const double> u, std::span<const double> lambda,
                        std::span<const double> parameters, std::span<double> out) {
  const ProblemSizes& n = problem.sizes();
  check_size("x", x.size(), n.states);
  check_size("u", u.size(), n.controls);
  check_size("lambda", lambda.size(), n.states);
  check_size("parameters", parameters.size(), n.parameters);
  check_size("out", out.size(), n.controls);
  std::vector<Dual1> xd(x.begin(), x.end()), pd(parameters.begin(), parameters.end());
  std::vector<Dual1> ud(n.controls), f(n.states);
  const Dual1 td(t);
  // Dual1 carries kDualChunk directions: the controls are seeded a chunk at a time.
  for (int c0 = 0; c0 < n.controls; c0 += kDualChunk) {
    const int c1 = std::min(n.controls, c0 + kDualChunk);
    for (int k = 0; k < n.controls; ++k)
      ud[k] = k >= c0 && k < c1 ? Dual1::variable(u[k], k - c0) : Dual1(u[k]);
    problem.dynamics<Dual1>(phase, td, xd, ud, pd, f);
    Dual1 h = problem.has_lagrange() ? problem.lagrange<Dual1>(phase, td, xd, ud, pd) : Dual1(0.0);
    for (int i = 0; i < n.states; ++i) h += lambda[i] * f[i];
    for (int k = c0; k < c1; ++k) out[k] = h.d[k - c0];
  }
}

}  // namespace fieldguide
