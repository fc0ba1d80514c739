// Direct-shooting fitness for the swarm (algorithms.md §2.5): decode the
// decision vector into a control structure, integrate the dynamics
// explicitly, and add the multi-stage penalty for terminal-constraint
// violation. Path constraints are not handled here (as in the seed).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/optimize/penalty.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// The swarm's search box for a problem, built from info().shooting (and the
/// parameter bounds for static problems), in the layout of decode_decision.
/// Throws Error when a needed bound is missing or infinite.
std::vector<Interval> shooting_bounds(const Problem& problem);

/// Positions of the categorical genes in the decision vector, with a name each
/// (e.g. "degree u1", "burn count", "start u2", "switches u2").
struct GeneSlot {
  int index;
  std::string name;
};
/// The categorical genes (structure choices) a problem's parameterization
/// has, in decision-vector order.
std::vector<GeneSlot> categorical_genes(const Problem& problem);

/// Direct-shooting fitness settings: integrator tolerances, penalty, and the
/// cost given to a failed integration.
struct ShootingOptions {
  PenaltyOptions penalty;  ///< defaults to info().shooting.penalty_stages when given
  OdeOptions ode = {1e-8, 1e-10};
  /// Saturate the decoded controls at the phase's control bounds. The seed
  /// does not say it does [A]; without it a spline may leave the admissible
  /// set between its coefficients.
  bool clamp_controls = false;
};

/// The law with each control saturated at the phase's control bounds (finite ones).
ControlLaw saturated(const Problem& problem, ControlLaw law);

/// ShootingOptions with the problem's own penalty stages, when the seed gives them.
ShootingOptions shooting_defaults(const Problem& problem);

/// Penalized fitness F = J + h(j) Σ θ q^γ at swarm iteration j; +∞ when the
/// integration fails (NaN, step limit), which the swarm scores as its
/// (large, finite) failed_cost and counts as a failed evaluation.
double shooting_fitness(const Problem& problem, std::span<const double> decision, int iteration,
                        const ShootingOptions& options);

}  // namespace fieldguide
