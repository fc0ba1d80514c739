#include "fieldguide/transcribe/mesh_error.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/numerics/legendre.hpp"

namespace fieldguide {
namespace {

// All Lagrange basis polynomials of `nodes` at x (barycentric form).
std::vector<double> lagrange_basis(const std::vector<double>& nodes,
                                   const std::vector<double>& weights, double x) {
  std::vector<double> L(nodes.size(), 0.0);
  double den = 0.0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double d = x - nodes[j];
    if (d == 0.0) {
      std::fill(L.begin(), L.end(), 0.0);
      L[j] = 1.0;
      return L;
    }
    L[j] = weights[j] / d;
    den += L[j];
  }
  for (double& v : L) v /= den;
  return L;
}

// A[l][m] = ∫_{−1}^{σ_l} L_m(τ) dτ for the Lagrange basis on the points σ,
// exactly (an M-point Gauss rule on [−1, σ_l] integrates degree M − 1).
std::vector<std::vector<double>> integration_matrix(const Quadrature& sigma) {
  const std::size_t M = sigma.nodes.size();
  const std::vector<double> bw = barycentric_weights(sigma.nodes);
  std::vector<std::vector<double>> A(M + 1, std::vector<double>(M, 0.0));
  for (std::size_t l = 0; l <= M; ++l) {
    const double upper = l < M ? sigma.nodes[l] : 1.0, half = 0.5 * (upper + 1.0);
    for (std::size_t q = 0; q < M; ++q) {
      const double xi = -1.0 + half * (sigma.nodes[q] + 1.0);
      const std::vector<double> L = lagrange_basis(sigma.nodes, bw, xi);
      for (std::size_t m = 0; m < M; ++m) A[l][m] += half * sigma.weights[q] * L[m];
    }
  }
  return A;
}

// How far the added node constraints of the segment's phase are from their
// bounds at z (0 when all hold, ∞ when one is not finite).
double added_violation(const TranscriptionAdditions& additions, int phase,
                       std::span<const double> z) {
  double worst = 0.0;
  std::vector<double> c;
  for (const NodeConstraint& a : additions.node_constraints) {
    if (!a.phases.empty() && std::find(a.phases.begin(), a.phases.end(), phase) == a.phases.end())
      continue;
    c.assign(a.function.outputs(), 0.0);
    a.function(z, std::span<double>(c));
    for (std::size_t r = 0; r < c.size(); ++r)
      worst =
          std::isfinite(c[r]) ? std::max({worst, a.lower[r] - c[r], c[r] - a.upper[r]}) : INFINITY;
  }
  return worst;
}

double segment_error(const Problem& problem, const CollocationPolynomial& sol, int k,
                     std::span<const double> p, const TranscriptionAdditions& additions) {
  const CollocationPolynomial::Segment& s = sol.segment(k);
  const int nx = problem.sizes().states, nu = problem.sizes().controls;
  const int M = static_cast<int>(s.nodes.size()) + 1;
  const Quadrature sigma = legendre_gauss(M);
  const std::vector<std::vector<double>> A = integration_matrix(sigma);
  const double h = 0.5 * (s.t1 - s.t0);
  std::vector<std::vector<double>> f(M, std::vector<double>(nx)), X(M + 1);
  std::vector<double> z(problem.node_arguments()), path(problem.sizes().path);
  double violation = 0.0;  // path and added node constraints between the nodes
  for (int m = 0; m <= M; ++m) {
    const double tau = m < M ? sigma.nodes[m] : 1.0;
    X[m] = m < M ? sol.state(k, tau) : s.final_state;
    if (m == M) break;
    const std::vector<double> u = sol.control(k, tau);
    z[0] = s.t0 + h * (tau + 1.0);
    std::copy(X[m].begin(), X[m].end(), z.begin() + 1);
    std::copy(u.begin(), u.end(), z.begin() + 1 + nx);
    std::copy(p.begin(), p.end(), z.begin() + 1 + nx + nu);
    problem.evaluate<double>(NodeFunction::Dynamics, s.phase, z, f[m]);
    if (!path.empty()) {
      problem.evaluate<double>(NodeFunction::Path, s.phase, z, path);
      for (double c : path) violation = std::isfinite(c) ? std::max(violation, c) : INFINITY;
    }
    violation = std::max(violation, added_violation(additions, s.phase, z));
  }
  double worst = violation;
  for (int r = 0; r < nx; ++r) {
    double scale = std::abs(s.final_state[r]);
    for (double v : s.X[r]) scale = std::max(scale, std::abs(v));
    for (int l = 0; l <= M; ++l) {
      double integral = 0.0;
      for (int m = 0; m < M; ++m) integral += A[l][m] * f[m][r];
      const double e = std::abs(s.X[r][0] + h * integral - X[l][r]) / (1.0 + scale);
      worst = std::isfinite(e) ? std::max(worst, e) : INFINITY;
    }
  }
  return worst;
}

enum class Level { Lower, Interior, Upper };
struct Run {
  Level level;
  std::size_t first, last;  // indices into the phase's node list
  std::size_t length() const { return last - first + 1; }
};

std::vector<Run> runs_of(const std::vector<double>& u, const Interval& b) {
  const double tol = 1e-3 * (b.upper - b.lower);
  std::vector<Run> runs;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const Level l = u[i] <= b.lower + tol   ? Level::Lower
                    : u[i] >= b.upper - tol ? Level::Upper
                                            : Level::Interior;
    if (!runs.empty() && runs.back().level == l)
      runs.back().last = i;
    else
      runs.push_back({l, i, i});
  }
  return runs;
}

// Where the node values cross the middle of the bounds between nodes a and b.
double crossing(const std::vector<double>& t, const std::vector<double>& u, std::size_t a,
                std::size_t b, double middle) {
  for (std::size_t i = a; i < b; ++i)
    if ((u[i] - middle) * (u[i + 1] - middle) <= 0.0 && u[i + 1] != u[i])
      return t[i] + (middle - u[i]) / (u[i + 1] - u[i]) * (t[i + 1] - t[i]);
  return 0.5 * (t[a] + t[b]);
}

void jumps_of(const std::vector<double>& t, const std::vector<int>& seg,
              const std::vector<double>& u, const Interval& b, std::vector<ControlJump>& out) {
  const std::vector<Run> runs = runs_of(u, b);
  auto jump = [&](double time, std::size_t i, std::size_t j) {
    return ControlJump{time, t[i], t[j], seg[i], seg[j]};
  };
  const double middle = 0.5 * (b.lower + b.upper);
  auto bound = [](const Run& r) { return r.level != Level::Interior; };
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const Run &a = runs[i], &c = runs[i + 1];
    if (bound(a) && bound(c)) {
      out.push_back(jump(crossing(t, u, a.last, c.first, middle), a.last, c.first));
    } else if (bound(a) && i + 2 < runs.size() && c.length() <= 3 && bound(runs[i + 2]) &&
               runs[i + 2].level != a.level) {
      const std::size_t e = runs[i + 2].first;
      out.push_back(jump(crossing(t, u, a.last, e, middle), a.last, e));
      ++i;
    } else if ((bound(a) && a.length() >= 2 && c.length() >= 4) ||
               (bound(c) && c.length() >= 2 && a.length() >= 4)) {
      out.push_back(jump(0.5 * (t[a.last] + t[c.first]), a.last, c.first));
    }
  }
}

}  // namespace

std::vector<double> estimate_segment_errors(const Problem& problem,
                                            const CollocationPolynomial& solution,
                                            std::span<const double> parameters,
                                            const TranscriptionAdditions& additions) {
  std::vector<double> e(solution.segments());
  for (int k = 0; k < solution.segments(); ++k)
    e[k] = segment_error(problem, solution, k, parameters, additions);
  return e;
}

std::vector<std::vector<ControlJump>> locate_control_jumps(const CollocationPolynomial& solution) {
  int phases = 0;
  for (int k = 0; k < solution.segments(); ++k)
    phases = std::max(phases, solution.segment(k).phase + 1);
  std::vector<std::vector<ControlJump>> jumps(phases);
  for (int P = 0; P < phases; ++P) {
    std::vector<double> t;
    std::vector<int> seg;
    std::vector<std::vector<double>> u;  // [control][node]
    std::vector<Interval> bounds;
    for (int k = 0; k < solution.segments(); ++k) {
      const CollocationPolynomial::Segment& s = solution.segment(k);
      if (s.phase != P) continue;
      bounds = s.control_bounds;
      u.resize(s.U.size());
      for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        t.push_back(s.t0 + 0.5 * (s.nodes[i] + 1.0) * (s.t1 - s.t0));
        seg.push_back(k);
        for (std::size_t c = 0; c < s.U.size(); ++c) u[c].push_back(s.U[c][i]);
      }
    }
    for (std::size_t c = 0; c < u.size() && c < bounds.size(); ++c)
      if (bounds[c].is_bounded() && bounds[c].upper > bounds[c].lower)
        jumps_of(t, seg, u[c], bounds[c], jumps[P]);
    std::sort(jumps[P].begin(), jumps[P].end(),
              [](const ControlJump& a, const ControlJump& b) { return a.time < b.time; });
  }
  return jumps;
}

}  // namespace fieldguide
