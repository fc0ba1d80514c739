// Direct-shooting fitness for the swarm (algorithms.md §2.5): decode the
// decision vector into a control structure, integrate the dynamics
// explicitly, and add the multi-stage penalty for terminal-constraint
// violation. Path constraints are not handled here (as in the seed).
#pragma once

#include <span>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/optimize/penalty.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// The swarm's search box for a problem, built from info().shooting (and the
/// parameter bounds for static problems), in the layout of decode_decision.
/// Throws Error when a needed bound is missing or infinite.
std::vector<Interval> shooting_bounds(const Problem& problem);

struct ShootingOptions {
  PenaltyOptions penalty;  ///< defaults to info().shooting.penalty_stages when given
  OdeOptions ode = {1e-8, 1e-10};
};

/// ShootingOptions with the problem's own penalty stages, when the seed gives them.
ShootingOptions shooting_defaults(const Problem& problem);

/// Penalized fitness F = J + h(j) Σ θ q^γ at swarm iteration j; +∞ when the
/// integration fails (NaN, step limit), which the swarm counts as a failed evaluation.
double shooting_fitness(const Problem& problem, std::span<const double> decision, int iteration,
                        const ShootingOptions& options);

}  // namespace fieldguide
