// Guess-free trajectory optimization (docs/methods.md §2): the swarm searches
// the problem's shooting box, then the best decision is flown once more at a
// tight tolerance to give the trajectory, the unpenalized cost and the
// terminal residuals.
#pragma once

#include "fieldguide/optimize/pso.hpp"
#include "fieldguide/transcribe/shooting.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide {

/// What a swarm answer met. The swarm gives no optimality certificate: its
/// best is a near-optimal start for collocation, so `Converged` says only
/// that the re-flown best decision meets every constraint of the problem
/// within SwarmSolveOptions::feasibility_tolerance.
enum class SwarmStatus {
  Converged,   ///< terminal constraints, path constraints and state bounds all met
  Infeasible,  ///< flown, but some constraint is violated (SwarmSolution::violation names it)
  Failed       ///< the best decision could not be flown (SwarmSolution::flight.message)
};
/// "converged", "infeasible", "failed".
const char* to_string(SwarmStatus status);

/// What is done with the swarm's best decision before it is reported.
enum class SwarmPolish {
  None,  ///< reported as the swarm left it (as in Ghosh 2013)
  /// Bang-bang problems (one phase, no static parameters): the best decision
  /// read as arcs and its switch times optimized in that parameterization
  /// (optimize_switch_times: min J subject to the terminal constraints, by
  /// IPOPT on exact arc flights), arcs the optimum does not need removed,
  /// then the switch times solved to the constraints once more
  /// (solve_switch_times). Kept when it meets the constraints (to 1e-10),
  /// even at a higher J than the swarm's, whose flight met them only to the
  /// feasibility tolerance; otherwise the swarm's own answer stands and
  /// SwarmSolution::polish says why. Beyond Ghosh 2013.
  SwitchTimes,
  /// B-spline and burn/coast problems: the best decision's continuous genes
  /// (coefficients, burn times, durations, parameters) optimized with its
  /// structure genes held (polish_decision: min J subject to the terminal
  /// constraints within the swarm's box). Kept when its flight meets every
  /// terminal constraint to feasibility_tolerance; otherwise the swarm's
  /// answer stands and SwarmSolution::polish says why. Path constraints,
  /// state bounds and junction conditions are not handled yet (refused with
  /// that reason: decision_polish_refusal). Beyond Ghosh 2013.
  Decision,
};
/// "none", "switch-times", "decision"; swarm_polish_from_string throws Error naming them.
const char* to_string(SwarmPolish polish);
SwarmPolish swarm_polish_from_string(const std::string& text);

/// What the polish did (SwarmSolveOptions::polish).
struct SwarmPolishResult {
  bool tried = false;             ///< the option asked for it and the problem allows it
  bool applied = false;           ///< the polished answer replaced the swarm's
  double objective_before = 0.0;  ///< the swarm's J (its best decision re-flown)
  std::string structure_before;   ///< the swarm's structure in words
  std::string message;            ///< why it was not applied (empty when it was)
  /// SwarmPolish::Decision: the polished decision (empty unless applied);
  /// SwarmSolution::swarm.best_decision stays the swarm's own.
  std::vector<double> decision;
  long flights = 0;  ///< integrations the polish's NLP made
};

/// A swarm solve's best decision decoded: structure in words, trajectory,
/// objective, residuals, and the PSO summary.
struct SwarmSolution {
  PsoSummary swarm;                       ///< the search itself (history, evaluations, termination)
  OpenLoopProgram program;                ///< decoded best decision (empty law for static problems)
  SimulationResult flight;                ///< best decision re-flown at replay_ode tolerances
  double objective = 0.0;                 ///< J without penalty, in the problem's own sign
  std::vector<double> terminal_residual;  ///< Ψ (equalities), then violated inequalities
  /// The re-flight's path-constraint violations max(0, peak C_i), then each
  /// state's excess past its phase bounds (path_and_bound_violations).
  std::vector<double> path_violation;
  /// Junction violations at the end of each phase but the last
  /// (junction_violations): |c| for equalities, max(0, c) for inequalities.
  std::vector<double> junction_violation;
  /// The largest violation of any constraint (terminal, path, state bound),
  /// in that constraint's units; what feasibility_tolerance is held against.
  double worst_violation = 0.0;
  /// Which constraint that is, e.g. "path constraint 'x - 1/9' exceeded by 0.139"
  /// (empty when every constraint is met).
  std::string violation;
  /// What worst_violation was held to for `status` (the options' feasibility_tolerance).
  double feasibility_tolerance = 0.0;
  double wall_seconds = 0.0;
  SwarmPolishResult polish;
  SwarmStatus status = SwarmStatus::Failed;
  bool converged() const { return status == SwarmStatus::Converged; }
};

/// How solve_by_swarm searches: the swarm, the shooting (its
/// parameterization first: a dynamic problem needs one), the re-flight and
/// the polish. The problems library gives Ghosh's (2013) settings for each of
/// its problems (seed::swarm_options, classic::swarm_options), a registry entry
/// carries one for the command line (app::RegisteredProblem::swarm).
struct SwarmSolveOptions {
  PsoOptions swarm;
  ShootingOptions shooting;
  OdeOptions replay_ode = {1e-10, 1e-12};
  SwarmPolish polish = SwarmPolish::None;
  /// The largest violation accepted as meeting a constraint: |Ψ|, a path
  /// constraint's peak, a state's excess past its bounds (the swarm's answer
  /// is near-optimal, not exact: Ghosh's (2013) residuals are 1e-3 .. 1e-2); scale
  /// it to the constraints' units. Under
  /// SwarmConstraints::EpsilonLevel it is also the ε-level's final level
  /// (swarm.epsilon.final_level is then not read).
  double feasibility_tolerance = 1e-2;
};

/// The best personal best of each distinct control structure (spline
/// degrees, burn count, bang-bang start levels and switch counts) the swarm
/// holds at the end, best first, at most `count`: candidates to hand to
/// collocation when the swarm's overall best has the wrong structure.
std::vector<std::vector<double>> best_per_structure(const Problem& problem,
                                                    const ShootingParameterization& shooting,
                                                    const PsoSummary& swarm, int count);

/// Ranks swarm answers as Ghosh (2013) ranks its best of 10: converged before
/// infeasible before failed, then the lower cost.
bool swarm_preferred(const SwarmSolution& a, const SwarmSolution& b);

/// Runs the swarm on the direct-shooting fitness. Throws Error only for bad
/// options or a dynamic problem without a parameterization
/// (options.shooting.parameterization); numerical trouble is in status.
SwarmSolution solve_by_swarm(const Problem& problem, const SwarmSolveOptions& options);

}  // namespace fieldguide
