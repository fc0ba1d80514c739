// Particle swarm optimization with Ghosh's (2013) velocity and bound handling
// (docs/methods.md §2): Eq. (2.3)–(2.4) updates, random (2.5) or linearly
// decreasing (2.6) inertia, velocity clamped to ±(b − a), particles clamped
// onto the box with their velocity zeroed. Ghosh's (2013) swarm is global-best
// with inertia; local-best topologies (ring, von Neumann) and Clerc–Kennedy
// constriction are options, as in pagmo2's pso:
//
//   J. Kennedy, R. Mendes, "Population structure and particle swarm
//   performance", CEC 2002 (ring and von Neumann neighbourhoods);
//   M. Clerc, J. Kennedy, "The particle swarm — explosion, stability, and
//   convergence in a multidimensional complex space", IEEE TEC 6(1), 2002.
//
// The swarm is evaluated as one batch per iteration on `threads` threads. All
// random numbers are drawn on the calling thread in a fixed order, so a seed
// gives bit-identical results for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/interval.hpp"

namespace fieldguide {

/// The inertia weight w of Eq. (2.3): random in [0.5, 1) each iteration
/// (Eq. 2.5) or decreasing linearly from w_up to w_low (Eq. 2.6).
enum class InertiaKind { Random, Linear };

/// When the ε1, ε2 of Eq. (2.3) are drawn [A]: per component (default) or once per particle.
enum class PsoDraw { PerComponent, PerParticle };

/// Whose best a particle is drawn to (its social term).
enum class PsoTopology {
  Global,  ///< the best of the whole swarm (as in Ghosh 2013)
  /// The best among itself and ring_neighbours particles on each side by
  /// index: information spreads slowly, so the swarm keeps several basins
  /// longer.
  Ring,
  /// The best among itself and its four neighbours on a torus of rows ×
  /// columns (rows the largest divisor of N not above √N).
  VonNeumann,
  /// The best among the particles whose personal bests fall in the same
  /// niche (PsoOptions::niche, e.g. the control structure a decision
  /// selects): each niche keeps its own leader, so the swarm does not
  /// collapse onto the first structure that leads. A particle whose genes
  /// carry it into another niche follows that niche's leader once its
  /// personal best is there.
  Niches,
};
/// "global", "ring", "von-neumann", "niches".
const char* to_string(PsoTopology topology);

/// The velocity update.
enum class PsoUpdate {
  Inertia,  ///< v = w v + c1 ε1 (p − x) + c2 ε2 (g − x), w per `inertia` (as in Ghosh 2013)
  /// v = χ (v + c1 ε1 (p − x) + c2 ε2 (g − x)), χ = 2 / |2 − φ − √(φ² − 4φ)|,
  /// φ = c1 + c2 > 4 (2.05 each gives χ ≈ 0.7298); `inertia` is unused.
  Constriction,
};
/// "inertia", "constriction".
const char* to_string(PsoUpdate update);

/// How the constrained swarm (minimize_pso with a PsoConstrainedFitness)
/// compares two points: Takahama and Sakai's ε-level comparison. Points whose
/// violation is at most ε(j) are compared by their objective, any other pair
/// by violation, and ε(j) falls from the violation of the
/// ⌈initial_quantile · N⌉-th best initial particle to `final_level`:
/// ε(j) = max(final_level, ε(0) (1 − j / T)^exponent) for j < T =
/// control_fraction · n_iter, final_level after. Personal and global bests
/// keep their objective and violation apart, so each iteration compares them
/// at that iteration's ε: nothing is scored under an old rule.
///
///   T. Takahama, S. Sakai, "Constrained optimization by the ε constrained
///   differential evolution with gradient-based mutation and feasible elites",
///   IEEE CEC 2006.
struct EpsilonLevel {
  double final_level = 0.0;  ///< a violation at most this counts as feasible at the end
  double initial_quantile = 0.2;
  double control_fraction = 0.5;
  double exponent = 5.0;
  /// ε at iteration j (1-based) of `iterations`, from the initial level.
  double at(int j, int iterations, double initial) const;
};

/// Swarm settings (Eqs. 2.3–2.6); defaults as in Ghosh (2013). validate() throws
/// Error naming a bad field.
struct PsoOptions {
  int swarm_size = 50;                        ///< N
  int iterations = 200;                       ///< n_iter
  InertiaKind inertia = InertiaKind::Random;  ///< Eq. 2.5 or 2.6
  double w_up = 0.8;                          ///< linear inertia start (Eq. 2.6)
  double w_low = 0.1;                         ///< linear inertia end
  double c1 = 1.49445;                        ///< cognitive constant (Hu & Eberhart)
  double c2 = 1.49445;                        ///< social constant
  PsoTopology topology = PsoTopology::Global;
  int ring_neighbours = 1;  ///< Ring: neighbours on each side (pagmo's lbest uses 2)
  PsoUpdate update = PsoUpdate::Inertia;
  /// Velocity clamp as a fraction of each box width: Ghosh (2013) clamps to the
  /// full width (1); smaller values (pagmo uses 0.5) damp the early swarm.
  double velocity_limit = 1.0;
  PsoDraw draw = PsoDraw::PerComponent;
  /// Stop early when the best cost changed by less than stall_tolerance for
  /// stall_iterations consecutive iterations; 0 disables (Ghosh (2013) ran n_iter).
  double stall_tolerance = 0.0;
  int stall_iterations = 0;
  std::uint64_t seed = 1;
  int threads = 1;  ///< evaluation threads (results do not depend on it)
  /// Re-evaluate personal bests each iteration (for iteration-dependent
  /// penalties); Ghosh's (2013) reading is not to [A].
  bool reevaluate_bests = false;
  /// Cost given to an evaluation whose fitness is NaN or ±∞ (a failed
  /// integration). Large but finite so failed particles still order among
  /// themselves and never become the best while any evaluation succeeds.
  double failed_cost = 1e20;
  /// Called on the calling thread after each iteration (progress reports).
  std::function<void(int iteration, double best_cost)> on_iteration;
  /// The niche of a decision (PsoTopology::Niches; required there):
  /// decisions with equal labels share a leader. Called on the calling
  /// thread, once for every new personal best.
  std::function<std::string(std::span<const double> decision)> niche;
  /// The constrained swarm's comparison (unused by a scalar fitness).
  EpsilonLevel epsilon;
  /// Throws fieldguide::Error naming the bad option.
  void validate() const;
};

/// What the swarm did: best decision and cost, iterations, evaluations, why
/// it stopped, and the per-iteration history of the best cost and genes.
struct PsoSummary {
  std::vector<double> best_decision;
  double best_cost = kInf;
  int iterations = 0;
  long evaluations = 0;
  long failed_evaluations = 0;            ///< fitness was NaN/Inf (scored as failed_cost)
  std::string termination;                ///< "iteration limit" or "stalled: ..."
  std::vector<double> history_best_cost;  ///< per iteration
  std::vector<std::vector<double>> history_best_decision;  ///< per iteration (genes included)
  /// Every particle's personal best at the end, with its stored cost.
  std::vector<std::vector<double>> personal_best_decisions;
  std::vector<double> personal_best_costs;
  /// The constrained swarm: the best's violation, each personal best's, and
  /// ε at the last iteration (all 0 for a scalar fitness).
  double best_violation = 0.0;
  std::vector<double> personal_best_violations;
  double final_epsilon = 0.0;
};

/// Fitness of a decision at swarm iteration j (1-based; penalties use it).
/// Must be safe to call concurrently from several threads.
using PsoFitness = std::function<double(std::span<const double> decision, int iteration)>;

/// A point's objective and its constraint violation (≥ 0; 0: feasible), kept
/// apart so the swarm can compare points by feasibility first (EpsilonLevel).
struct PsoScore {
  double objective = 0.0;
  double violation = 0.0;
};
/// Like PsoFitness; a non-finite objective or violation is a failed
/// evaluation (scored failed_cost in both).
using PsoConstrainedFitness =
    std::function<PsoScore(std::span<const double> decision, int iteration)>;

/// Clerc–Kennedy's χ for φ = c1 + c2 (> 4).
double constriction_factor(double c1, double c2);

/// Per particle, the particles whose personal bests it compares (itself
/// first); every list is empty for the global topology.
std::vector<std::vector<int>> pso_neighbourhoods(int swarm_size, PsoTopology topology,
                                                 int ring_neighbours = 1);

/// Minimizes fitness over the box `bounds` (one interval per coordinate; all finite).
PsoSummary minimize_pso(const PsoFitness& fitness, const std::vector<Interval>& bounds,
                        const PsoOptions& options);

/// Minimizes the objective subject to violation ≤ options.epsilon's level,
/// comparing points by the ε-level rule (EpsilonLevel); best_cost is the
/// best's objective, best_violation its violation. With every violation 0
/// it is the scalar swarm, draw for draw.
PsoSummary minimize_pso(const PsoConstrainedFitness& fitness, const std::vector<Interval>& bounds,
                        const PsoOptions& options);

}  // namespace fieldguide
