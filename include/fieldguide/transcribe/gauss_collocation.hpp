// Gauss pseudospectral collocation (algorithms.md §4; Benson 2005, Garg 2010):
// per phase, the state at τ = −1 and at the Legendre–Gauss nodes, the control
// at the LG nodes, the final state from Gauss quadrature of the dynamics and
// the running cost by the same quadrature. Solved with IPOPT using exact
// sparse first and second derivatives from the problem's templated functions.
//
// Phases share their boundary states and times as variables, so state and
// time continuity hold by construction (equivalent to linkage constraints).
#pragma once

#include <optional>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// Gauss (LG) collocation settings: nodes per phase or segment, NLP options,
/// initial-state override and the re-flight check.
struct CollocationOptions {
  /// LG nodes per phase; one value applies to every phase; empty: the problem's
  /// info().collocation_nodes (20 when it has none).
  std::vector<int> nodes;
  /// Equal mesh segments per phase, each with `nodes` LG nodes (one value for
  /// every phase, or one per phase; default 1): long or rough solutions need
  /// several (e.g. the 8-revolution spiral of §3.2).
  std::vector<int> segments;
  NlpOptions nlp;
  /// Initial state (default: the problem's nominal x0).
  std::vector<double> initial_state;
  /// Boundary controls (τ = ±1 are not collocation points) are extrapolated
  /// from the node polynomial and saturated at the control bounds.
  /// Re-fly the solution's control polynomial through the true dynamics
  /// (DOPRI5) and compare the final states: catches meshes too coarse for
  /// the solution (a spurious optimum of the discretization).
  bool verify = true;
  double verify_tolerance = 1e-2;  ///< max |x_sim(t_f) − x_nlp(t_f)| / (1 + |x|)
  /// Without a guess, a mesh with more than `presolve_above` nodes in a
  /// segment is first solved from the naive start with `presolve_nodes` per
  /// segment, and that solution starts the fine mesh (a naive start on a
  /// high-degree mesh can land in a worse local optimum: the arm at 120
  /// nodes). Falls back to the naive start when the coarse solve fails;
  /// presolve_nodes = 0 disables it.
  int presolve_nodes = 20;
  int presolve_above = 60;
  void validate(const Problem& problem) const;
};

/// The collocation result: NLP summary, objective, phase end times, the
/// trajectory at the nodes with costates, and the re-flight check.
struct CollocationSolution {
  NlpSummary nlp;
  double objective = 0.0;
  std::vector<double> phase_end;   ///< end time of each phase
  std::vector<double> parameters;  ///< static parameters
  /// Samples: τ = −1, the LG nodes, τ = +1 per phase, with costate estimates.
  Trajectory trajectory;
  std::vector<double> terminal_residual;  ///< Ψ then max(0, g) at the solution
  double path_max = 0.0;  ///< max C over the nodes (−∞ without path constraints)
  /// Re-flight check: max relative final-state difference (−1 when not run),
  /// the re-flown objective, and whether it is within verify_tolerance.
  double verification_error = -1.0;
  double verified_objective = 0.0;
  bool verified = false;
  double wall_seconds = 0.0;
  /// > 0: the fine mesh started from a converged solve with this many nodes
  /// per segment (see CollocationOptions::presolve_nodes); wall_seconds includes it.
  int presolved_nodes = 0;
  /// The control polynomial of each segment, saturated at the control bounds
  /// (what the re-flight check flies); empty when verify was off.
  ControlLaw control_law;
  bool ok() const { return nlp.ok(); }
};

/// Solves by Gauss collocation from `guess` (any trajectory on the problem's
/// states and controls: a swarm solution, a simulation, an earlier solve),
/// interpolated onto the nodes; its phase boundaries give the initial phase
/// end times. Without a guess: states constant at x0, controls at the middle
/// of their bounds, durations at the middle of their bounds.
/// Throws Error for bad options or a problem collocation cannot take (a static
/// problem); numerical failure is reported in nlp.status.
CollocationSolution solve_gauss_collocation(const Problem& problem,
                                            const std::optional<Trajectory>& guess,
                                            const CollocationOptions& options);

}  // namespace fieldguide
