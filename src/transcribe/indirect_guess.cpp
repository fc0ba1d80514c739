// Where indirect shooting starts: a caller's guess, a collocation answer's
// costates, or (for a game) the max–min swarm's checked saddle point.
#include <Eigen/Dense>
#include <string>

#include "fieldguide/core/error.hpp"
#include "fieldguide/numerics/derivatives.hpp"
#include "fieldguide/transcribe/game_swarm.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"

namespace fieldguide {

namespace {

// A game's start without a stated guess: the max–min swarm's checked saddle
// point, or a refusal saying why there is none. The swarm keeps its own
// defaults (its responses need mesh refinement, which a caller's fixed mesh
// would turn off) and takes only the caller's stop request.
IndirectGuess swarm_guess(const Problem& game, const CollocationOptions& caller) {
  const auto refuse = [&game](const std::string& why) {
    return Error("indirect: '" + game.id() + "' is a game, no shooting guess was given, and " + why,
                 "give an IndirectGuess (λ(t0), ν, t_f) near the saddle point");
  };
  GameSwarmOptions o;
  o.collocation.nlp.stop_requested = caller.nlp.stop_requested;
  o.check.collocation.nlp.stop_requested = caller.nlp.stop_requested;
  GameSwarmSolution s;
  try {
    s = solve_game_by_swarm(game, o);
  } catch (const Error& e) {
    throw refuse(std::string("the max-min swarm cannot take it: ") + e.what());
  }
  if (!s.ok())
    throw refuse(std::string("the max-min swarm found no checked saddle point: ") +
                 to_string(s.status) + (s.detail.empty() ? "" : " (" + s.detail + ")"));
  IndirectGuess g = s.shooting.as_guess();
  g.trajectory = s.shooting.trajectory;
  return g;
}

}  // namespace

IndirectGuess starting_guess(const Problem& problem, const std::optional<IndirectGuess>& stated,
                             const CollocationOptions& collocation,
                             const std::optional<Trajectory>& collocation_guess) {
  if (stated) return *stated;
  // Collocation minimizes one cost over every control, so it has no costates
  // of a saddle point to offer; the max–min swarm finds a checked one.
  if (problem.info().is_game()) return swarm_guess(problem, collocation);
  const CollocationSolution c = solve_gauss_collocation(problem, collocation_guess, collocation);
  IndirectGuess g = indirect_guess_from(problem, c.trajectory);
  g.trajectory = c.trajectory;
  return g;
}

namespace {

// The samples on either side of each phase boundary: for phase k, its last
// sample; empty when the trajectory does not have the problem's phases in order.
std::vector<std::size_t> phase_last_samples(const Trajectory& tr, int phases) {
  std::vector<std::size_t> last(phases, tr.size());
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const int k = tr.phase(i);
    if (k < 0 || k >= phases) return {};
    last[k] = i;
  }
  for (int k = 0; k < phases; ++k)
    if (last[k] == tr.size() || (k > 0 && last[k] <= last[k - 1])) return {};
  return last;
}

// ν_j from the costates' jump at junction k, λ⁻ − λ⁺ = ∂c/∂xᵀ ν, in the
// least-squares sense.
std::vector<double> fitted_junction_multipliers(const Problem& problem, const Trajectory& tr, int k,
                                                std::size_t before) {
  const int nx = problem.sizes().states, ne = problem.sizes().junction;
  std::vector<double> ze(1 + nx);
  ze[0] = tr.time(before);
  const auto x = tr.state(before);
  std::copy(x.begin(), x.end(), ze.begin() + 1);
  auto c = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem.junction<S>(k, zz[0], zz.subspan(1, nx), {}, out);
  };
  const Eigen::MatrixXd C = jacobian(c, std::span<const double>(ze), ne);
  const auto lm = tr.costate(before), lp = tr.costate(before + 1);
  Eigen::VectorXd drop(nx);
  for (int i = 0; i < nx; ++i) drop[i] = lm[i] - lp[i];
  const Eigen::MatrixXd A = C.rightCols(nx).transpose();
  const Eigen::VectorXd nu = A.completeOrthogonalDecomposition().solve(drop);
  return {nu.data(), nu.data() + ne};
}

// ν from λ(t_f) − ∂Φ/∂x = (∂Ψ/∂x)ᵀ ν in the least-squares sense.
std::vector<double> fitted_terminal_multipliers(const Problem& problem, const Trajectory& tr) {
  const int nx = problem.sizes().states, nq = problem.sizes().terminal;
  if (nq == 0) return {};
  const std::size_t last = tr.size() - 1;
  const auto xf = tr.state(last), lf = tr.costate(last);
  std::vector<double> ze(1 + nx);
  ze[0] = tr.final_time();
  std::copy(xf.begin(), xf.end(), ze.begin() + 1);
  const Eigen::MatrixXd dphi = endpoint_jacobian(problem, EndpointFunction::Mayer, ze);
  const Eigen::MatrixXd dpsi = endpoint_jacobian(problem, EndpointFunction::Terminal, ze);
  Eigen::VectorXd rhs(nx);
  for (int i = 0; i < nx; ++i) rhs[i] = lf[i] - dphi(0, 1 + i);
  const Eigen::MatrixXd A = dpsi.rightCols(nx).transpose();
  const Eigen::VectorXd nu = A.completeOrthogonalDecomposition().solve(rhs);
  return {nu.data(), nu.data() + nq};
}

}  // namespace

IndirectGuess indirect_guess_from(const Problem& problem, const Trajectory& solution) {
  if (!solution.has_costates() || solution.empty())
    throw Error("indirect guess: the trajectory has no costates",
                "use a collocation solution (it estimates costates from the multipliers)");
  const int nx = problem.sizes().states;
  if (solution.num_states() != nx)
    throw Error("indirect guess: trajectory has " + std::to_string(solution.num_states()) +
                " states, problem '" + problem.id() + "' has " + std::to_string(nx));
  IndirectGuess g;
  const auto l0 = solution.costate(0);
  g.costate.assign(l0.begin(), l0.end());
  g.final_time = solution.final_time();
  g.multipliers = fitted_terminal_multipliers(problem, solution);
  const int phases = static_cast<int>(problem.info().phases.size());
  if (phases == 1) return g;
  // Several phases: their ends and the junctions' ν_j, when the trajectory
  // has the problem's phases (otherwise shooting starts them itself).
  const std::vector<std::size_t> last = phase_last_samples(solution, phases);
  if (last.empty()) return g;
  for (int k = 0; k < phases; ++k) g.phase_end.push_back(solution.time(last[k]));
  if (problem.sizes().junction > 0)
    for (int k = 0; k + 1 < phases; ++k) {
      const std::vector<double> nu = fitted_junction_multipliers(problem, solution, k, last[k]);
      g.junction_multipliers.insert(g.junction_multipliers.end(), nu.begin(), nu.end());
    }
  return g;
}

}  // namespace fieldguide
