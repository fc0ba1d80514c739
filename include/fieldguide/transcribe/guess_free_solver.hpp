// The guess-free pipeline (Ghosh 2013, chapter 3, then collocation): independent swarms find
// near-optimal controls and structures from bounds alone; the best particle
// of each distinct structure each swarm holds is flown and starts a Gauss
// collocation solve; collocation's naive start is one more candidate. The
// winner is a converged solution whose re-flight agrees, then the lowest cost.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide {

/// Settings of `pso+gpm`: swarm restarts, how many structures to hand over,
/// and the collocation that polishes each.
struct GuessFreeOptions {
  SwarmSolveOptions swarm;  ///< seeds run from swarm.swarm.seed upwards
  CollocationOptions collocation;
  int restarts = 1;  ///< independent swarms run in any case (seeds S, S+1, ...)
  /// The budget: while no candidate has given an accurate answer (converged,
  /// mesh tolerance met, re-flight agrees), more swarms run, up to this many
  /// in all (a value below `restarts` means `restarts`).
  int max_restarts = 10;
  int structures = 3;  ///< distinct structures handed off per swarm
  bool naive_candidate = true;
  /// Called after each swarm (index, solution) and before each collocation
  /// solve (description of the start): progress reports.
  std::function<void(int, const SwarmSolution&)> on_swarm;
  std::function<void(const std::string&)> on_collocation;
};

/// What became of one start of the guess-free pipeline, best first.
enum class CandidateStatus {
  Accurate,      ///< collocation converged, met its mesh tolerance and re-flew
  Converged,     ///< collocation converged short of CollocationSolution::accurate()
  Failed,        ///< collocation did not converge
  NotStarted,    ///< the swarm's answer could not be flown to give a start
  SwarmRefused,  ///< the swarm cannot parameterize the problem (detail says why)
};
/// "accurate", "converged", "failed", "not-started", "swarm-refused".
const char* to_string(CandidateStatus status);

/// One collocation start and its outcome.
struct GuessFreeCandidate {
  std::string start;       ///< "swarm seed S, <structure>" or "naive"
  std::uint64_t seed = 0;  ///< swarm seed (0 for the naive start)
  std::string structure;   ///< the handed-off structure in words
  double swarm_objective = 0.0;
  CandidateStatus status = CandidateStatus::NotStarted;
  std::string detail;  ///< the NLP's status, or why it did not start
  double objective = 0.0;
  bool verified = false;
  bool accurate() const { return status == CandidateStatus::Accurate; }
};

/// The best collocation solution found from the swarm's structures, with
/// the swarm runs that led to it.
struct GuessFreeSolution {
  CollocationSolution best;
  std::string start;                           ///< which candidate won
  std::optional<SwarmSolution> swarm;          ///< the winning swarm (empty if the naive start won)
  std::string handed_off;                      ///< the winning structure in words
  std::vector<GuessFreeCandidate> candidates;  ///< every start tried, in order
  int swarms = 0;                              ///< swarms run (restarts plus the budget's)
};

/// Converged beats not converged, accurate (mesh tolerance met, re-flight
/// agrees) beats not, verified by re-flight beats unverified; among verified
/// answers the lower cost wins, among unverified the smaller re-flight error.
bool preferred(const CollocationSolution& a, const CollocationSolution& b);

/// The guess-free pipeline: `restarts` swarms, collocation from the best of
/// each structure each holds, collocation's naive start once (after the
/// first swarm), then more swarms while no answer is accurate, up to
/// `max_restarts`. The preferred answer wins; `candidates` says what was
/// tried. Throws Error when no candidate could start (no swarm answer could
/// be flown and the naive start is off).
GuessFreeSolution solve_guess_free(const Problem& problem, const GuessFreeOptions& options);

}  // namespace fieldguide
