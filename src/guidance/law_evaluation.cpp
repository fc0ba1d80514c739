#include "fieldguide/guidance/law_evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

#include "fieldguide/core/digest.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/remote_workers.hpp"
#include "fieldguide/version.hpp"
#include "law_trial_codec.hpp"
#include "task_executor.hpp"
#include "trial_journal.hpp"

namespace fieldguide {

const char* to_string(LawEvaluationStatus status) {
  switch (status) {
    case LawEvaluationStatus::AllReached: return "all-reached";
    case LawEvaluationStatus::SomeMissed: return "some-missed";
  }
  return "unknown";
}

void LawEvaluationOptions::validate(const Problem& problem) const {
  if (starts.empty()) {
    if (trials < 1)
      throw Error("law evaluation: trials must be at least 1, got " + std::to_string(trials));
    if (problem.info().field.box.empty())
      throw Error("law evaluation: '" + problem.id() + "' has no uncertainty box to sample",
                  "give the starts explicitly (LawEvaluationOptions::starts)");
  }
  for (const auto& x0 : starts)
    if (static_cast<int>(x0.size()) != problem.sizes().states)
      throw Error("law evaluation: a start has " + std::to_string(x0.size()) + " values, '" +
                  problem.id() + "' has " + std::to_string(problem.sizes().states) + " states");
  if (!(flight.target_tolerance > 0.0))
    throw Error("law evaluation: the flights' target tolerance must be positive");
}

std::string LawEvaluation::brief_report() const {
  char b[256];
  std::snprintf(
      b, sizeof b, "%d of %d %s within %.0e (%s); worst |Psi| %.2g, worst |J_fb - J*| %.2g",
      reached, trials, trials == 1 ? "flight" : "flights", tolerance, judges_inequalities ? "max |Psi| and max g" : "max |Psi|",
      worst_miss, worst_cost_gap);
  std::string s = b;
  if (trials - reached - not_completed > 0)
    s += "; " + std::to_string(trials - reached - not_completed) + " missed";
  if (not_completed > 0) s += "; " + std::to_string(not_completed) + " did not complete";
  if (without_optimum > 0)
    s += "; " + std::to_string(without_optimum) + " without a converged optimum (gap not counted)";
  if (resumed > 0) s += "; " + std::to_string(resumed) + " taken from the journal";
  return s;
}

std::vector<std::vector<double>> random_starts(const Problem& problem, int trials,
                                               std::uint64_t seed) {
  const std::vector<Interval>& box = problem.info().field.box;
  if (box.empty())
    throw Error("random starts: '" + problem.id() + "' has no uncertainty box (info().field.box)");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::vector<double>> starts;
  for (int i = 0; i < trials; ++i) {
    std::vector<double> sample;
    for (const Interval& b : box) sample.push_back(b.lower + U(rng) * b.width());
    starts.push_back(problem.initial_state_from(sample));
  }
  return starts;
}

namespace {

// One trial from x0: the flight, then J* warm-started by it.
LawTrial fly_trial(const Problem& problem, const FeedbackLaw& law,
                   const OpenLoopReference& reference, const ClosedLoopOptions& options,
                   const std::vector<double>& x0) {
  LawTrial t;
  t.initial_state = x0;
  try {
    t.flight = fly_closed_loop(problem, law, x0, options);
  } catch (const Error& e) {
    t.error = e.what();
    return t;
  }
  const SimulationResult& f = t.flight.flight;
  t.open_loop = reference.solve(
      x0, t.flight.integrated() ? std::optional<Trajectory>(f.trajectory) : std::nullopt);
  if (!f.path_max.empty()) t.peak_path = *std::max_element(f.path_max.begin(), f.path_max.end());
  if (t.completed() && t.open_loop.ok()) t.cost_gap = std::abs(f.objective - t.open_loop.objective);
  if (!options.disturbances.empty() && t.open_loop.ok())
    t.open_loop_continued = fly_open_loop(problem, t.open_loop.trajectory, x0, options).terminal;
  return t;
}

// Adds one trial to the statistics; `gaps` collects the cost gaps.
void count_trial(const LawTrial& t, LawEvaluation& out, std::vector<double>& gaps) {
  out.reached += t.flight.reached();
  out.resumed += t.resumed;
  if (!t.completed()) {
    ++out.not_completed;
    return;
  }
  out.worst_miss = std::max(out.worst_miss, t.flight.miss);
  out.worst_peak_path = std::max(out.worst_peak_path, t.peak_path);
  if (std::isnan(t.cost_gap))
    ++out.without_optimum;
  else
    gaps.push_back(t.cost_gap);
}

// The pending trials flown by remote workers, recorded as they arrive and
// handed to `take` with those already done in index order, whatever order
// they arrive in.
void fly_remotely(std::vector<std::optional<LawTrial>>& done, const std::vector<int>& pending,
                  RemoteWorkers& workers, const std::string& mark,
                  const detail::TrialJournal& journal,
                  const std::function<void(int, const LawTrial&)>& take) {
  const int trials = static_cast<int>(done.size());
  std::vector<bool> asked(trials, false);
  for (int i : pending) asked[i] = true;
  int next = 0;
  auto flush = [&] {
    for (; next < trials && done[next]; ++next) {
      take(next, *done[next]);
      done[next].reset();  // the trajectories are not kept past the call
    }
  };
  flush();
  detail::run_remote(pending, workers, [&](int i, const std::string& payload) {
    if (i < 0 || i >= trials || !asked[i])
      throw Error("law evaluation: a worker answered for trial " + std::to_string(i) +
                  ", which is not one it was given");
    asked[i] = false;
    // A worker that read another law or field (an older copy on its node,
    // say) flies other trials: refused, not mixed in.
    if (payload.compare(0, mark.size(), mark) != 0)
      throw Error("law evaluation: a worker's trial " + std::to_string(i) +
                      " belongs to another evaluation (fingerprint " + payload.substr(0, 16) +
                      ", here " + mark.substr(0, 16) + ")",
                  "give every worker the same law, field and options (the same files on every "
                  "node)");
    done[i] = detail::law_trial_from_line(std::string_view(payload).substr(mark.size()));
    journal.append(i, *done[i]);
    flush();
  });
  if (next < trials)
    throw Error("law evaluation: trial " + std::to_string(next) + " never came back");
}

std::vector<std::vector<double>> trial_starts(const Problem& problem,
                                              const LawEvaluationOptions& options) {
  options.validate(problem);
  return options.starts.empty() ? random_starts(problem, options.trials, options.seed)
                                : options.starts;
}

// What decides the trials: the law, the starts, how each is flown and how
// its optimum is re-solved.
std::string fingerprint(const FeedbackLaw& law, const OpenLoopReference& reference,
                        const LawEvaluationOptions& options,
                        const std::vector<std::vector<double>>& starts) {
  const ClosedLoopOptions& f = options.flight;
  Digest d;
  d.add(FIELDGUIDE_VERSION_STRING).add(law.to_json()).add(reference.settings());
  for (const auto& x0 : starts) d.add(x0);
  const std::vector<double> flight = {
      f.target_tolerance, f.end ? 1.0 + static_cast<double>(*f.end) : 0.0,
      f.hold_period,      f.ode.rtol,
      f.ode.atol,         f.ode.initial_step,
      f.ode.max_step,     static_cast<double>(f.ode.max_steps),
      f.max_time_factor};
  d.add(flight);
  for (const Disturbance& j : f.disturbances)
    d.add(std::vector<double>{j.fraction}).add(j.relative);
  return d.hex();
}

}  // namespace

LawEvaluation evaluate_law(const Problem& problem, const FeedbackLaw& law,
                           const OpenLoopReference& reference,
                           const LawEvaluationOptions& options) {
  const std::vector<std::vector<double>> starts = trial_starts(problem, options);
  LawEvaluation out;
  out.tolerance = options.flight.target_tolerance;
  out.judges_inequalities = problem.sizes().terminal_inequality > 0;
  out.trials = static_cast<int>(starts.size());
  const std::string print = fingerprint(law, reference, options, starts);
  const detail::TrialJournal journal(options.journal, problem.id(), print, out.trials);
  std::vector<std::optional<LawTrial>> done = journal.resume();
  std::vector<double> gaps;
  auto take = [&](int i, const LawTrial& t) {
    count_trial(t, out, gaps);
    if (options.on_trial) options.on_trial(i, t);
  };
  std::vector<int> pending;
  for (int i = 0; i < out.trials; ++i)
    if (!done[i]) pending.push_back(i);
  if (options.workers) {
    fly_remotely(done, pending, *options.workers, print + " ", journal, take);
  } else {
    for (int i = 0; i < out.trials; ++i) {
      if (!done[i]) {
        done[i] = fly_trial(problem, law, reference, options.flight, starts[i]);
        journal.append(i, *done[i]);
      }
      take(i, *done[i]);
      done[i].reset();
    }
  }
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty()) {
    out.worst_cost_gap = gaps.back();
    out.median_cost_gap = gaps[gaps.size() / 2];
  }
  out.status =
      out.reached == out.trials ? LawEvaluationStatus::AllReached : LawEvaluationStatus::SomeMissed;
  return out;
}

void serve_law_evaluation(const Problem& problem, const FeedbackLaw& law,
                          const OpenLoopReference& reference, const LawEvaluationOptions& options,
                          TaskSource& source) {
  const std::vector<std::vector<double>> starts = trial_starts(problem, options);
  const int n = static_cast<int>(starts.size());
  // Each answer says which evaluation it belongs to (see fly_remotely).
  const std::string mark = fingerprint(law, reference, options, starts) + " ";
  while (const std::optional<int> task = source.next()) {
    if (*task < 0 || *task >= n)
      throw Error("law evaluation worker: task " + std::to_string(*task) + " is not a trial of a " +
                  std::to_string(n) + "-trial evaluation");
    const LawTrial t = fly_trial(problem, law, reference, options.flight, starts[*task]);
    source.reply(*task, mark + detail::law_trial_line(t));
  }
}

}  // namespace fieldguide
