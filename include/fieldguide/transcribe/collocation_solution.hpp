// What a Gauss collocation solve returns: the NLP's outcome, the trajectory
// with costates and its polynomials, residuals, the mesh with its error
// estimate and history, and the re-flight check.
#pragma once

#include <optional>
#include <vector>

#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/collocation_polynomial.hpp"
#include "fieldguide/transcribe/naive_start.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// The collocation result: NLP summary, objective, phase end times, the
/// trajectory at the nodes with costates, the mesh and its error estimate,
/// and the re-flight check.
struct CollocationSolution {
  NlpSummary nlp;
  double objective = 0.0;
  std::vector<double> phase_end;   ///< end time of each phase
  std::vector<double> parameters;  ///< static parameters
  /// Samples: τ = −1, the LG nodes, τ = +1 per segment, with costate estimates.
  Trajectory trajectory;
  /// The continuous solution: state and control polynomials per segment.
  CollocationPolynomial polynomial;
  std::vector<double> terminal_residual;  ///< Ψ then max(0, g) at the solution
  /// Per junction (end of each phase but the last): c, then max(0, c) of the
  /// junction inequalities, at the solution.
  std::vector<double> junction_residual;
  double path_max = 0.0;  ///< max C over the nodes (−∞ without path constraints)
  /// The largest distance of the added node and endpoint constraints
  /// (CollocationOptions::additions) from their bounds, 0 when all hold or
  /// none were added; NaN when one could not be evaluated.
  double added_constraint_violation = 0.0;
  /// The added endpoint costs' part of `objective` (0 when none were added).
  double added_cost = 0.0;
  /// How many terms were added (node and endpoint constraints, costs).
  int added_terms = 0;

  /// The mesh solved on (free breaks where the NLP put them), each segment's
  /// relative error estimate (estimate_segment_errors) and the largest.
  CollocationMesh mesh;
  std::vector<double> segment_errors;
  double mesh_error = 0.0;
  MeshStatus mesh_status = MeshStatus::Fixed;
  double mesh_tolerance = 0.0;              ///< the target of refinement (0 on a fixed mesh)
  std::vector<MeshIteration> mesh_history;  ///< one entry per NLP solve

  /// Re-flight check (see CollocationOptions::verify): the largest relative
  /// state difference over the horizon (−1 when not run), the re-flown
  /// objective (the problem's J; the added endpoint costs are functions of
  /// the end state the check compares) and its relative difference from the
  /// NLP's objective less added_cost, the tolerance
  /// both were held to, and whether both met it.
  double verification_error = -1.0;
  double verified_objective = 0.0;
  double objective_error = -1.0;
  double verification_tolerance = 0.0;
  bool verified = false;
  double wall_seconds = 0.0;
  /// > 0: the fine mesh started from a converged solve with this many nodes
  /// per segment (see CollocationOptions::presolve_nodes); wall_seconds includes it.
  int presolved_nodes = 0;
  /// The start's states when no guess was given (the constant one after the
  /// interpolated one failed the NLP); empty when a guess started it.
  std::optional<NaiveStart> naive_start;
  /// The control law the re-flight check flew; empty when verify was off.
  ControlLaw control_law;
  /// The NLP converged (on the last mesh). Whether the answer is accurate is
  /// `accurate()`.
  bool ok() const { return nlp.ok(); }
  /// Converged, the mesh met its tolerance (or was fixed by the caller), and
  /// the re-flight agrees.
  bool accurate() const {
    return ok() && verified &&
           (mesh_status == MeshStatus::Converged || mesh_status == MeshStatus::Fixed);
  }
};

}  // namespace fieldguide
