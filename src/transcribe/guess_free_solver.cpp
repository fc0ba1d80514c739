#include "fieldguide/transcribe/guess_free_solver.hpp"

#include <algorithm>

namespace fieldguide {

bool preferred(const CollocationSolution& a, const CollocationSolution& b) {
  if (a.ok() != b.ok()) return a.ok();
  if (a.accurate() != b.accurate()) return a.accurate();
  if (a.verified != b.verified) return a.verified;
  if (!a.verified) return a.verification_error < b.verification_error;
  return a.objective < b.objective - 1e-9;
}

const char* to_string(CandidateStatus status) {
  switch (status) {
    case CandidateStatus::Accurate: return "accurate";
    case CandidateStatus::Converged: return "converged";
    case CandidateStatus::Failed: return "failed";
    case CandidateStatus::NotStarted: return "not-started";
    case CandidateStatus::SwarmRefused: return "swarm-refused";
  }
  return "unknown";
}

namespace {

// The candidates found so far and the preferred solution among them.
struct Search {
  const Problem& problem;
  const GuessFreeOptions& options;
  GuessFreeSolution out;
  std::optional<CollocationSolution> best;

  // Solves one candidate start, records it, and keeps it if it is preferred.
  void consider(GuessFreeCandidate c, const std::optional<Trajectory>& guess,
                const std::vector<double>& parameters, const SwarmSolution* swarm) {
    if (options.on_collocation) options.on_collocation(c.start);
    CollocationOptions copt = options.collocation;
    if (!parameters.empty()) copt.parameter_guess = parameters;
    CollocationSolution g = solve_gauss_collocation(problem, guess, copt);
    c.status = g.accurate() ? CandidateStatus::Accurate
               : g.ok()     ? CandidateStatus::Converged
                            : CandidateStatus::Failed;
    c.detail = std::string("NLP ") + to_string(g.nlp.status);
    c.objective = g.objective;
    c.verified = g.verified;
    out.candidates.push_back(c);
    if (!best || preferred(g, *best)) {
      best = std::move(g);
      out.start = c.start;
      out.handed_off = c.structure;
      if (swarm)
        out.swarm = *swarm;
      else
        out.swarm.reset();
    }
  }

  // One swarm and collocation from the best of each structure it holds (its
  // overall best first): a structure the penalty ranked second (e.g. 3 burns
  // while 2 burns led) still gets its chance. False when the swarm refuses
  // the problem (e.g. no control parameterization declared).
  bool swarm_and_its_structures(const SwarmSolveOptions& sopt, int index) {
    SwarmSolution s;
    try {
      s = solve_by_swarm(problem, sopt);
    } catch (const Error& e) {
      GuessFreeCandidate c;
      c.seed = sopt.swarm.seed;
      c.start = "swarm seed " + std::to_string(c.seed);
      c.status = CandidateStatus::SwarmRefused;
      c.detail = e.what();
      out.candidates.push_back(c);
      return false;
    }
    ++out.swarms;
    if (options.on_swarm) options.on_swarm(index, s);
    for (const auto& d : best_per_structure(problem, sopt.shooting.parameterization, s.swarm,
                                            std::max(1, options.structures))) {
      const OpenLoopProgram prog = decode_decision(problem, sopt.shooting.parameterization, d);
      GuessFreeCandidate c;
      c.seed = sopt.swarm.seed;
      c.structure = prog.structure;
      c.start = "swarm seed " + std::to_string(c.seed) + ", " + prog.structure;
      c.swarm_objective = s.objective;
      SimulationOptions so;
      so.ode = sopt.replay_ode;
      const SimulationResult fl = simulate(problem, prog.law, prog.phase_end,
                                           problem.info().initial_state, prog.parameters, so);
      if (!fl.ok()) {
        c.status = CandidateStatus::NotStarted;
        c.detail = "its flight failed: " + fl.message;
        out.candidates.push_back(c);
        continue;
      }
      consider(c, fl.trajectory, prog.parameters, &s);
    }
    return true;
  }
};

}  // namespace

GuessFreeSolution solve_guess_free(const Problem& problem, const GuessFreeOptions& options) {
  if (options.restarts < 1)
    throw Error("guess-free: restarts must be at least 1, got " + std::to_string(options.restarts));
  Search search{problem, options, {}, {}};
  SwarmSolveOptions sopt = options.swarm;
  const std::uint64_t first_seed = sopt.swarm.seed;
  const int budget = std::max(options.restarts, options.max_restarts);
  bool naive_tried = !options.naive_candidate;
  for (int r = 0; r < budget; ++r) {
    // Past the swarms asked for, another one only while no answer is accurate.
    if (r >= options.restarts && search.best && search.best->accurate()) break;
    sopt.swarm.seed = first_seed + r;
    const bool flew = search.swarm_and_its_structures(sopt, r);
    // Collocation's own naive start costs a fraction of a swarm and sometimes
    // lands in a better basin (3.3): tried once, after the first swarm.
    if (!naive_tried) {
      GuessFreeCandidate c;
      c.start = "naive";
      search.consider(c, std::nullopt, {}, nullptr);
      naive_tried = true;
    }
    if (!flew) break;
  }
  // The swarm refused the problem, or none of its answers could be flown:
  // the naive start is the one left, even when it was not asked for.
  if (!search.best) {
    GuessFreeCandidate c;
    c.start = "naive";
    search.consider(c, std::nullopt, {}, nullptr);
  }
  search.out.best = std::move(*search.best);
  return std::move(search.out);
}

}  // namespace fieldguide
