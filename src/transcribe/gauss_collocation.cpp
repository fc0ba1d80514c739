#include "fieldguide/transcribe/gauss_collocation.hpp"

#include <algorithm>
#include <chrono>

#include "fieldguide/transcribe/gauss_transcription.hpp"

namespace fieldguide {

void CollocationOptions::validate(const Problem& problem) const {
  const std::size_t K = problem.info().phases.size();
  if (!nodes.empty() && nodes.size() != 1 && nodes.size() != K)
    throw Error("collocation: " + std::to_string(nodes.size()) + " node counts for " +
                    std::to_string(K) + " phases",
                "give one count for every phase or one per phase");
  for (int n : nodes)
    if (n < 2 || n > 400)
      throw Error("collocation: node count " + std::to_string(n) + " is outside 2..400");
  if (!segments.empty() && segments.size() != 1 && segments.size() != K)
    throw Error("collocation: " + std::to_string(segments.size()) + " segment counts for " +
                std::to_string(K) + " phases");
  for (int s : segments)
    if (s < 1 || s > 200)
      throw Error("collocation: segment count " + std::to_string(s) + " is outside 1..200");
  if (!initial_state.empty() && static_cast<int>(initial_state.size()) != problem.sizes().states)
    throw Error("collocation: initial state has " + std::to_string(initial_state.size()) +
                " values, the problem has " + std::to_string(problem.sizes().states) + " states");
  if (presolve_nodes < 0 || (presolve_nodes > 0 && presolve_nodes < 2))
    throw Error("collocation: presolve_nodes must be 0 (off) or at least 2");
  if (!parameter_guess.empty() &&
      static_cast<int>(parameter_guess.size()) != problem.sizes().parameters)
    throw Error("collocation: parameter guess has " + std::to_string(parameter_guess.size()) +
                " values, the problem has " + std::to_string(problem.sizes().parameters) +
                " parameters");
  if (mesh) mesh->validate(static_cast<int>(K));
  if (start) start->validate();
  if (!(verify_tolerance > 0.0)) throw Error("collocation: verify_tolerance must be positive");
  additions.validate(problem);
  refinement.validate();
  nlp.validate();
}

namespace {

// On a coarser copy of the mesh (at most `nodes` per segment) from the
// naive start; the caller warm-starts the fine mesh from it.
std::optional<CollocationSolution> coarse_presolve(const Problem& problem,
                                                   const CollocationMesh& mesh,
                                                   const CollocationOptions& options) {
  CollocationMesh coarse = mesh;
  for (PhaseMesh& m : coarse.phases)
    for (int& n : m.nodes) n = std::min(n, options.presolve_nodes);
  CollocationOptions o = options;
  o.presolve_nodes = 0;
  CollocationSolution c = solve_gauss_collocation_on_mesh(problem, std::nullopt, coarse, o);
  if (!c.ok()) return std::nullopt;
  return c;
}

}  // namespace

CollocationMesh collocation_mesh_for(const Problem& problem, const CollocationOptions& options) {
  if (options.mesh) return *options.mesh;
  const int K = static_cast<int>(problem.info().phases.size());
  const bool adaptive = options.refines_mesh();
  const std::optional<MeshStart>& declared = options.start;
  const int fallback_nodes = adaptive ? options.refinement.initial_nodes : 20;
  const int fallback_segments = adaptive && !declared ? options.refinement.initial_segments : 1;
  std::vector<int> nodes(K, declared ? declared->nodes : fallback_nodes);
  if (options.nodes.size() == 1)
    nodes.assign(K, options.nodes[0]);
  else if (static_cast<int>(options.nodes.size()) == K)
    nodes = options.nodes;
  std::vector<int> segs(K, declared ? declared->segments : fallback_segments);
  if (options.segments.size() == 1)
    segs.assign(K, options.segments[0]);
  else if (static_cast<int>(options.segments.size()) == K)
    segs = options.segments;
  CollocationMesh mesh;
  for (int P = 0; P < K; ++P) mesh.phases.push_back(PhaseMesh::uniform(segs[P], nodes[P]));
  return mesh;
}

namespace {

// Without a guess, a mesh wider than presolve_above solved from a coarse
// solve's answer (CollocationOptions::presolve_nodes); empty when no
// presolve applies or neither solve converged (the caller then starts the
// fine mesh from the naive start, as without a presolve).
std::optional<CollocationSolution> solve_presolved(const Problem& problem,
                                                   const CollocationMesh& mesh,
                                                   const CollocationOptions& options) {
  int widest = 0;
  for (const PhaseMesh& m : mesh.phases)
    for (int n : m.nodes) widest = std::max(widest, n);
  if (options.presolve_nodes <= 0 || widest <= options.presolve_above) return std::nullopt;
  const auto c = coarse_presolve(problem, mesh, options);
  if (!c) return std::nullopt;
  CollocationOptions fine = options;
  fine.presolve_nodes = 0;
  CollocationSolution s = solve_gauss_collocation_on_mesh(problem, c->trajectory, mesh, fine);
  if (!s.ok()) return std::nullopt;
  s.presolved_nodes = options.presolve_nodes;
  s.wall_seconds += c->wall_seconds;
  s.naive_start = c->naive_start;  // the coarse mesh's start
  return s;
}

CollocationSolution solve_on_mesh_from(const Problem& problem,
                                       const std::optional<Trajectory>& guess,
                                       const CollocationMesh& mesh,
                                       const CollocationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate(problem);
  if (!guess)
    if (auto s = solve_presolved(problem, mesh, options)) return std::move(*s);
  GaussTranscription transcription(problem, mesh, options.additions, options.initial_state);
  const std::optional<NaiveStart> naive =
      transcription.set_start_from(guess, options.parameter_guess, options.naive_start);
  CollocationSolution sol = transcription.reconstruct(solve_with_ipopt(transcription, options.nlp));
  if (options.verify) verify_by_reflight(problem, sol, options.verify_tolerance);
  sol.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sol.mesh_history.back().wall_seconds = sol.wall_seconds;
  sol.naive_start = naive;
  return sol;
}

}  // namespace

CollocationSolution solve_gauss_collocation_on_mesh(const Problem& problem,
                                                    const std::optional<Trajectory>& guess,
                                                    const CollocationMesh& mesh,
                                                    const CollocationOptions& options) {
  CollocationSolution s = solve_on_mesh_from(problem, guess, mesh, options);
  // No retry when the start was x0 held already (asked for, or a line that
  // would not move): it would repeat the same solve.
  if (guess || s.ok() || s.naive_start == NaiveStart::Constant) return s;
  // The straight line can be worse than x0 held where states the terminal
  // constraints leave free must still move far (the hang glider's range):
  // one more try from x0. Its outcome is the answer, success or not (the
  // failure from x0 held is the one this problem always gave); the history
  // keeps both solves.
  CollocationOptions held = options;
  held.naive_start = NaiveStart::Constant;
  CollocationSolution c = solve_on_mesh_from(problem, guess, mesh, held);
  c.wall_seconds += s.wall_seconds;
  c.mesh_history.insert(c.mesh_history.begin(), s.mesh_history.begin(), s.mesh_history.end());
  return c;
}

}  // namespace fieldguide
