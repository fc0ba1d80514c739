// Gauss pseudospectral collocation (docs/methods.md §3; Benson 2005, Garg 2010):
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
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/collocation_polynomial.hpp"
#include "fieldguide/transcribe/collocation_solution.hpp"
#include "fieldguide/transcribe/naive_start.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/transcription_terms.hpp"

namespace fieldguide {

/// Gauss (LG) collocation settings: the mesh (fixed, or refined until its
/// error estimate meets a tolerance), NLP options, initial-state override and
/// the re-flight check.
struct CollocationOptions {
  /// LG nodes per segment; one value applies to every phase. Giving nodes
  /// fixes the mesh (no refinement). Empty: the mesh is refined, starting from
  /// `start` when given, else refinement.initial_segments × initial_nodes.
  std::vector<int> nodes;
  /// Equal mesh segments per phase (one value for every phase, or one per
  /// phase; default: start's segments, else 1).
  std::vector<int> segments;
  /// The mesh to start from when `nodes` is not given (the fixed mesh when
  /// refinement is off), and the segment count when only `nodes` is: a
  /// problem's recommended mesh (the problems library states one beside
  /// each of its problems that needs it). Empty: refinement's initial mesh
  /// when refined, one segment of 20 nodes when not.
  std::optional<MeshStart> start;
  /// An explicit mesh (any breakpoints and node counts per segment); fixes
  /// the mesh like `nodes`.
  std::optional<CollocationMesh> mesh;
  MeshRefinementOptions refinement;
  NlpOptions nlp;
  /// Initial state (default: the problem's nominal x0).
  std::vector<double> initial_state;
  /// Where the static parameters start (empty: the middle of their bounds);
  /// the guess-free pipeline passes the swarm's choice here.
  std::vector<double> parameter_guess;
  /// Re-fly the solution's control polynomials through the true dynamics
  /// (DOPRI5, tolerances 1e-10 / 1e-12) and compare the states over the whole
  /// horizon and the cost with the NLP's: catches meshes too coarse for the
  /// solution (a spurious optimum of the discretization).
  bool verify = true;
  /// On a fixed mesh: the largest allowed state difference (relative to 1 + |x|)
  /// and cost difference (relative to 1 + |J|). A refined mesh uses
  /// refinement.reflight_factor × refinement.tolerance instead.
  double verify_tolerance = 1e-2;
  /// Without a guess, a mesh with more than `presolve_above` nodes in a
  /// segment is first solved from the naive start with `presolve_nodes` per
  /// segment, and that solution starts the fine mesh (a naive start on a
  /// high-degree mesh can land in a worse local optimum). Falls back to the
  /// naive start when the coarse solve fails; presolve_nodes = 0 disables it.
  int presolve_nodes = 20;
  int presolve_above = 60;
  /// The states and controls of the starting point without a guess
  /// (naive_start.hpp): a straight line from x0 to a final state that meets
  /// the terminal constraints, its free end and one control per phase fitted
  /// to the dynamics (the default), the same line with the controls at the
  /// middle of their bounds, or x0 held.
  NaiveStart naive_start = NaiveStart::Fitted;
  /// Constraints and costs beyond the problem's own (transcription_terms.hpp),
  /// added to the transcription of every mesh the solve builds.
  TranscriptionAdditions additions;
  /// True when the mesh is refined: refinement enabled and neither nodes nor mesh given.
  bool refines_mesh() const { return refinement.enabled && nodes.empty() && !mesh; }
  void validate(const Problem& problem) const;
};

/// Solves by Gauss collocation from `guess` (any trajectory on the problem's
/// states and controls: a swarm solution, a simulation, an earlier solve),
/// interpolated onto the nodes; its phase boundaries give the initial phase
/// end times. Without a guess: states as options.naive_start says (a
/// straight line from x0 to the nearest final state meeting the terminal
/// constraints, by default), controls at the middle of their bounds,
/// durations at the middle of their bounds.
/// Unless the options fix the mesh, the mesh is refined (see
/// collocation_mesh.hpp) until the error estimate meets
/// refinement.tolerance, each mesh warm-started from the last; mesh_status
/// says how it ended.
/// Throws Error for bad options or a problem collocation cannot take (a static
/// problem); numerical failure is reported in nlp.status.
CollocationSolution solve_gauss_collocation(const Problem& problem,
                                            const std::optional<Trajectory>& guess,
                                            const CollocationOptions& options);

/// One solve on the given mesh (no refinement); the error estimate and the
/// re-flight check (at options.verify_tolerance) are still made. Without a
/// guess it starts from options.naive_start and, when a line
/// start's NLP fails, once more from x0 held (both solves in mesh_history).
CollocationSolution solve_gauss_collocation_on_mesh(const Problem& problem,
                                                    const std::optional<Trajectory>& guess,
                                                    const CollocationMesh& mesh,
                                                    const CollocationOptions& options);

/// The starting mesh solve_gauss_collocation uses for these options.
CollocationMesh collocation_mesh_for(const Problem& problem, const CollocationOptions& options);

/// Re-flies the solution's control polynomials (then, if they disagree, the
/// piecewise-linear interpolant of the node controls, which does not ring
/// across a switch) and fills verification_error, verified_objective,
/// objective_error, verification_tolerance, verified and control_law.
void verify_by_reflight(const Problem& problem, CollocationSolution& solution, double tolerance);

}  // namespace fieldguide
