// The classic suite's rows: each problem solved from the naive start and
// guess-free, judged against its published optimum, and the table's lines.
#include "fieldguide/problems/classic_suite_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fieldguide/core/error.hpp"

namespace fieldguide::classic {

void SuiteOptions::validate() const {
  if (!(mesh_tolerance > 0.0 && mesh_tolerance < 1.0))
    throw Error("classic suite: mesh_tolerance must be in (0, 1), not " +
                std::to_string(mesh_tolerance));
  if (max_restarts < 1)
    throw Error("classic suite: max_restarts must be at least 1, not " +
                std::to_string(max_restarts));
}

namespace {

SuiteAttempt attempt_of(const Problem& p, const CollocationSolution& s, double reference) {
  SuiteAttempt a;
  a.ran = true;
  a.objective = p.info().reported_objective_scale * s.objective;
  a.relative_difference = std::abs(a.objective - reference) / std::max(1e-12, std::abs(reference));
  a.mesh_error = s.mesh_error;
  a.mesh_iterations = static_cast<int>(s.mesh_history.size());
  for (const MeshIteration& m : s.mesh_history) a.nlp_iterations += m.nlp_iterations;
  a.nodes = s.mesh.total_nodes();
  a.accurate = s.accurate();
  a.status = !s.ok()       ? "NLP " + to_string(s.nlp.status)
             : !s.verified ? std::string("re-flight disagrees")
                           : std::string(to_string(s.mesh_status));
  return a;
}

// A failed solve is a row of the table, not the end of the suite.
template <typename Solve>
SuiteAttempt timed(const Problem& p, double reference, Solve solve) {
  const auto t0 = std::chrono::steady_clock::now();
  SuiteAttempt a;
  try {
    a = attempt_of(p, solve(), reference);
  } catch (const Error& e) {
    a.ran = true;
    a.status = std::string("error: ") + e.what();
  }
  a.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

// Where a guess-free answer started: a row that reads "guess-free" must not
// hide that no swarm answer started it (the swarm refused the problem, or
// the naive start won).
std::string started_from(const GuessFreeSolution& s) {
  for (const GuessFreeCandidate& c : s.candidates)
    if (c.status == CandidateStatus::SwarmRefused)
      return "from the naive start: the swarm refused (" + c.detail + ")";
  return "from " + s.start;
}

std::string line(const std::string& id, const char* how, double reference, const SuiteAttempt& a) {
  char b[160];
  std::snprintf(b, sizeof b, "%-28s%-11s%14.9g%16.9g%10.2g%6d%7d%10.2g%8.3g  ", id.c_str(), how,
                reference, a.objective, a.relative_difference, a.mesh_iterations, a.nodes,
                a.mesh_error, a.wall_seconds);
  return std::string(b).append(a.status).append("\n");
}

}  // namespace

SuiteRow solve_classic(const ClassicEntry& entry, const SuiteOptions& options) {
  options.validate();
  CollocationOptions copt;
  copt.refinement.tolerance = options.mesh_tolerance;
  copt.naive_start = options.naive_start;
  copt.start = entry.collocation_start;
  const Problem p = entry.make();
  SuiteRow row{
      entry.id, entry.covers, entry.reference_source, entry.reference, entry.reference_digits, {},
      {}};
  row.naive =
      timed(p, entry.reference, [&] { return solve_gauss_collocation(p, std::nullopt, copt); });
  if (!options.guess_free) return row;
  GuessFreeOptions g;
  g.collocation = copt;
  g.max_restarts = options.max_restarts;
  g.swarm = entry.swarm;
  std::string started;
  row.guess_free = timed(p, entry.reference, [&] {
    GuessFreeSolution s = solve_guess_free(p, g);
    started = started_from(s);
    return std::move(s.best);
  });
  if (!started.empty()) row.guess_free.status += "; " + started;
  return row;
}

std::string suite_report_header() {
  char b[160];
  std::snprintf(b, sizeof b, "%-28s%-11s%14s%16s%10s%6s%7s%10s%8s  status\n", "problem", "start",
                "reference", "ours", "rel diff", "mesh", "nodes", "error", "wall s");
  return b;
}

std::string brief_report(const SuiteRow& row) {
  std::string s;
  if (row.naive.ran) s += line(row.id, "naive", row.reference, row.naive);
  if (row.guess_free.ran)
    s += line(row.naive.ran ? "" : row.id, "guess-free", row.reference, row.guess_free);
  return s;
}

}  // namespace fieldguide::classic
