// Direct-shooting fitness for the swarm (docs/methods.md §2): decode the
// decision vector into a control structure, integrate the dynamics
// explicitly, and add the multi-stage penalty for the violation of the
// terminal constraints and, unless told otherwise, of the path constraints
// and the phases' state bounds (Ghosh's (2013) swarm handles neither).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/optimize/penalty.hpp"
#include "fieldguide/optimize/pso.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// The swarm's search box for a problem in a parameterization (and the
/// parameter bounds), in the layout of decode_decision. Throws Error when a
/// needed bound is missing or infinite, naming the field to set.
std::vector<Interval> shooting_bounds(const Problem& problem,
                                      const ShootingParameterization& parameterization);

/// Positions of the categorical genes in the decision vector, with a name each
/// (e.g. "degree u1", "burn count", "start u2", "switches u2").
struct GeneSlot {
  int index;
  std::string name;
};
/// The categorical genes (structure choices) of a parameterization, in
/// decision-vector order.
std::vector<GeneSlot> categorical_genes(const Problem& problem,
                                        const ShootingParameterization& parameterization);

/// Whether the swarm's fitness penalizes the path constraints C ≤ 0 and the
/// phases' state_bounds along the flight, as it does the terminal constraints.
enum class PathConstraintHandling {
  /// Each path constraint's peak max(0, max_t C_i) and each state's largest
  /// excess past its bounds enter the multi-stage penalty as violations q_i.
  Penalized,
  /// Ghosh's (2013) swarm (docs/methods.md §2): only the terminal constraints
  /// are penalized. The answer's status still counts the path and bound
  /// violations, so a flight that breaks them is never `converged`.
  Ignored
};

/// How the swarm weighs a flight's constraint violations against its cost.
enum class SwarmConstraints {
  /// Ghosh's (2013) multi-stage exterior penalty (Eqs. 2.50–2.51): one
  /// fitness F = J + h(j) Σ θ q^γ (shooting_fitness).
  Penalty,
  /// Objective and largest violation kept apart (shooting_score) and
  /// compared by the ε-level rule (optimize/pso.hpp, EpsilonLevel), its
  /// final level the swarm's feasibility tolerance: among flights within it
  /// the cheaper wins, whatever the penalty would have said. Beyond
  /// Ghosh 2013.
  EpsilonLevel,
};
/// "penalty", "epsilon"; swarm_constraints_from_string throws Error naming both.
const char* to_string(SwarmConstraints c);
SwarmConstraints swarm_constraints_from_string(const std::string& text);

/// Direct-shooting fitness settings: the parameterization, integrator
/// tolerances, the constraint handling and its penalty.
struct ShootingOptions {
  /// How a decision vector becomes controls and times (none by default: a
  /// dynamic problem must be given one; the problems library has
  /// Ghosh's (2013), seed::swarm_options).
  ShootingParameterization parameterization;
  SwarmConstraints constraints = SwarmConstraints::Penalty;
  PenaltyOptions penalty;
  OdeOptions ode = {1e-8, 1e-10};
  /// Saturate the decoded controls at the phase's control bounds. Ghosh (2013)
  /// does not say it does [A]; without it a spline may leave the admissible
  /// set between its coefficients.
  bool clamp_controls = false;
  /// Penalize path constraints and state bounds (the default) or, as the
  /// seed, only the terminal constraints.
  PathConstraintHandling path_constraints = PathConstraintHandling::Penalized;
};

/// Violations of the junction conditions a flight recorded (SimulationResult::junction):
/// |c| for an equality, max(0, c) for an inequality; NaN counts as ∞.
std::vector<double> junction_violations(const Problem& problem, const SimulationResult& flight);

/// The flight's violations of the path constraints (max(0, peak C_i), one per
/// constraint) then of the state bounds (largest excess, one per state), as
/// the penalty and the swarm's status count them.
std::vector<double> path_and_bound_violations(const SimulationResult& flight);

/// The law with each control saturated at the phase's control bounds (finite ones).
ControlLaw saturated(const Problem& problem, ControlLaw law);

/// Penalized fitness F = J + h(j) Σ θ q^γ at swarm iteration j; +∞ when the
/// integration fails (NaN, step limit), which the swarm scores as its
/// (large, finite) failed_cost and counts as a failed evaluation.
double shooting_fitness(const Problem& problem, std::span<const double> decision, int iteration,
                        const ShootingOptions& options);

/// The flight's objective J and its largest violation max_i q_i of the same
/// constraints shooting_fitness penalizes (each in its own units); {∞, ∞}
/// when the integration fails. What SwarmConstraints::EpsilonLevel compares.
PsoScore shooting_score(const Problem& problem, std::span<const double> decision,
                        const ShootingOptions& options);

}  // namespace fieldguide
