// solve_gauss_collocation: one solve on a fixed mesh, or the hp-adaptive loop
// (solve, estimate, refine, warm-start the next mesh from the last solution).
#include <chrono>

#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/mesh_error.hpp"
#include "fieldguide/transcribe/mesh_refinement.hpp"

namespace fieldguide {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The warm start of the next mesh: the last solution's polynomials sampled
// densely enough that linear interpolation between samples loses little.
Trajectory warm_start(const Problem& problem, const CollocationSolution& s) {
  int widest = 2;
  for (const PhaseMesh& m : s.mesh.phases)
    for (int n : m.nodes) widest = std::max(widest, n);
  return s.polynomial.sample(4 * widest, problem.info().state_names, problem.info().control_names);
}

}  // namespace

CollocationSolution solve_gauss_collocation(const Problem& problem,
                                            const std::optional<Trajectory>& guess,
                                            const CollocationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate(problem);
  CollocationMesh mesh = collocation_mesh_for(problem, options);
  CollocationOptions once = options;
  once.verify = false;
  if (!options.refines_mesh()) {
    CollocationSolution s = solve_gauss_collocation_on_mesh(problem, guess, mesh, once);
    if (options.verify) verify_by_reflight(problem, s, options.verify_tolerance);
    s.mesh_status = MeshStatus::Fixed;
    s.wall_seconds = seconds_since(start);
    return s;
  }
  const MeshRefinementOptions& r = options.refinement;
  std::vector<MeshIteration> history;
  std::optional<CollocationSolution> last_good;
  std::optional<Trajectory> from = guess;
  std::optional<NaiveStart> first_start;
  MeshStatus status = MeshStatus::IterationLimit;
  for (int it = 0; it < r.max_iterations; ++it) {
    CollocationSolution s = solve_gauss_collocation_on_mesh(problem, from, mesh, once);
    // Usually one entry; two when a failed interpolated start was retried.
    history.insert(history.end(), s.mesh_history.begin(), s.mesh_history.end());
    if (it == 0) first_start = s.naive_start;  // later meshes start from the last solution
    if (!s.ok()) {
      status = MeshStatus::NlpFailed;
      if (!last_good) last_good = std::move(s);
      break;
    }
    last_good = std::move(s);
    if (last_good->mesh_error <= r.tolerance) {
      status = MeshStatus::Converged;
      break;
    }
    if (it + 1 == r.max_iterations) break;
    const auto jumps = locate_control_jumps(last_good->polynomial);
    const CollocationMesh next =
        refine_mesh(last_good->mesh, last_good->polynomial, last_good->segment_errors, jumps, r);
    if (next.segments() > r.max_segments) {
      status = MeshStatus::SegmentLimit;
      break;
    }
    mesh = next;
    from = warm_start(problem, *last_good);
    once.parameter_guess = last_good->parameters;  // the trajectory carries no parameters
  }
  CollocationSolution s = std::move(*last_good);
  s.mesh_history = std::move(history);
  s.naive_start = first_start;
  s.mesh_status = status;
  s.mesh_tolerance = r.tolerance;
  if (options.verify) verify_by_reflight(problem, s, r.reflight_factor * r.tolerance);
  s.wall_seconds = seconds_since(start);
  return s;
}

}  // namespace fieldguide
