// Ackley's function (Eq. 2.8), the swarm's unconstrained benchmark (Table 2.1),
// and its constrained variant (Eq. 2.52). Static problems: no states, the
// decision is the parameter vector, the Mayer term is the objective.
#include <cmath>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::seed {
namespace {

template <typename T>
T ackley(std::span<const T> r) {
  using namespace fieldguide::math;
  const double n = static_cast<double>(r.size());
  T sq = T(0.0), cs = T(0.0);
  for (const T& x : r) {
    sq += x * x;
    cs += cos(2.0 * std::numbers::pi * x);
  }
  return -20.0 * exp(-0.2 * sqrt(sq / n + 1e-300)) - exp(cs / n) + 20.0 + std::numbers::e;
}

struct Ackley {
  int dimension = 2;
  int num_parameters() const { return dimension; }

  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "ackley";
    i.title = "Ackley's function, unconstrained swarm benchmark (Eq. 2.8, Table 2.1)";
    i.source = "dissertation §2.2.1";
    i.parameter_bounds.assign(dimension, {-32.768, 32.768});
    return i;
  }
  template <typename T>
  T mayer(const T&, std::span<const T>, std::span<const T> p) const {
    return ackley(p);
  }
};

struct AckleyConstrained {
  static constexpr int kParameters = 2;
  static constexpr int kTerminalInequality = 1;

  fieldguide::ProblemInfo info() const {
    fieldguide::ProblemInfo i;
    i.id = "ackley-constrained";
    i.title = "Ackley's function inside an ellipse, penalty-function test (Eq. 2.52)";
    i.source = "dissertation §2.4.3";
    i.parameter_names = {"r1", "r2"};
    i.terminal_inequality_names = {"g1"};
    i.parameter_bounds.assign(2, {-32.768, 32.768});
    i.notes = {"[R] denominators read as 2^2 and 1.2^2",
               "swarm size, iterations and penalty stages are not given by the seed"};
    return i;
  }
  template <typename T>
  T mayer(const T&, std::span<const T>, std::span<const T> p) const {
    return ackley(p);
  }
  template <typename T>
  void terminal_inequality(const T&, std::span<const T>, std::span<const T> p,
                           std::span<T> g) const {
    g[0] = (p[0] - 5.5) * (p[0] - 5.5) / 4.0 + (p[1] - 3.0) * (p[1] - 3.0) / 1.44 - 5.0;
  }
};

}  // namespace

fieldguide::SwarmSolveOptions ackley_swarm() {
  // Table 2.1: N = 50, n_iter = 200, random inertia (run 2 uses the linear
  // law from 0.8 to 0.1): PsoOptions' defaults.
  fieldguide::SwarmSolveOptions o;
  o.swarm.swarm_size = 50;
  o.swarm.iterations = 200;
  o.swarm.inertia = fieldguide::InertiaKind::Random;
  o.swarm.w_up = 0.8;
  o.swarm.w_low = 0.1;
  return o;
}

fieldguide::Problem make_ackley(AckleyOptions options) {
  if (options.dimension < 1) throw fieldguide::Error("ackley: dimension must be at least 1");
  return fieldguide::Problem{Ackley{options.dimension}};
}
fieldguide::Problem make_ackley_constrained() {
  return fieldguide::Problem{AckleyConstrained{}};
}

std::vector<fieldguide::PublishedFigure> ackley_figures() {
  return {{"J_min", 0.0, "Table 2.1"}};
}

std::vector<fieldguide::PublishedFigure> ackley_constrained_figures() {
  return {{"J_pso", 6.55965, "Eq. 2.52"},
          {"r1_pso", 1.97445, "Eq. 2.52"},
          {"r2_pso", 1.97445, "Eq. 2.52"},
          {"J_snopt", 11.5626, "§2.4.3"}};
}

}  // namespace fieldguide::seed
