// Monte Carlo evaluation of a feedback law: the law flown in closed loop
// from many starts, each flight judged against its own target and its cost
// against the open-loop optimum re-solved from the same start. One library
// call, so the `guide` command, the reproductions and a user's own study
// count the same things the same way.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"

namespace fieldguide {

class RemoteWorkers;  // guidance/remote_workers.hpp
class TaskSource;

/// One trial: the closed-loop flight from a start and the open-loop optimum
/// it is judged against.
struct LawTrial {
  std::vector<double> initial_state;
  /// Set when the flight could not be started (the Error's message); the
  /// flight and the optimum are then empty.
  std::optional<std::string> error;
  ClosedLoopResult flight;
  /// Re-solved from the start, warm-started by the flight. Status `failed`
  /// when it did not converge (or was not attempted after an error).
  OpenLoopOptimum open_loop;
  /// |J_fb − J*| when the flight integrated and J* is ok(); NaN otherwise.
  double cost_gap = NAN;
  /// The largest path function along the flight (−∞ without path constraints).
  double peak_path = -kInf;
  /// With disturbances: Ψ at the end of the optimum's control program flown
  /// from the start through the same jumps (what the law corrects and an
  /// open-loop program does not). Empty without disturbances or when the
  /// optimum failed.
  std::vector<double> open_loop_continued;
  /// Read back from LawEvaluationOptions::journal rather than flown in this
  /// run: every value but the trajectories, which a journal does not keep
  /// (they are empty, with the problem's column names).
  bool resumed = false;
  /// Started and integrated to its end rule (reached or missed).
  bool completed() const { return !error && flight.integrated(); }
};

struct LawEvaluationOptions {
  /// Starts to fly; empty: `trials` random samples uniform in the problem's
  /// uncertainty box (random_starts with `seed`).
  std::vector<std::vector<double>> starts;
  int trials = 100;
  std::uint64_t seed = 1;
  /// How each flight is flown and judged (target tolerance, disturbances, hold).
  ClosedLoopOptions flight;
  /// Called after each trial, in order (progress, per-trial output), also
  /// for those taken from the journal. The trial's trajectories are not kept
  /// past the call.
  std::function<void(int index, const LawTrial& trial)> on_trial;
  /// When set, the trials are flown by these workers (MPI ranks, say), each
  /// running serve_law_evaluation with the same problem, law, reference and
  /// options; one trial per worker at a time, the next to whichever answers
  /// first. The trials, their order in on_trial and the statistics are those
  /// of a run here. Not owned; null: every trial is flown here, in order.
  RemoteWorkers* workers = nullptr;
  /// A file that records each finished trial as one line, written and
  /// flushed as it finishes (every value but the trajectories); empty: none.
  /// When it already holds trials of this evaluation (its first line
  /// fingerprints the problem, the law, the starts, the flight options and
  /// the reference's settings()), those are taken from it and only the rest
  /// are flown: a run killed part-way resumes where it stopped, with the same
  /// statistics. A journal of another evaluation is an Error (start a new
  /// file); a half-written last line (a kill while writing) is dropped.
  std::string journal;
  /// Throws Error for a start of the wrong size, trials < 1 without starts,
  /// or random starts asked of a problem without an uncertainty box.
  void validate(const Problem& problem) const;
};

/// Whether every trial met its own target.
enum class LawEvaluationStatus {
  AllReached,  ///< every flight completed and reached its target
  SomeMissed,  ///< at least one flight missed, failed to integrate or could not start
};
/// "all-reached", "some-missed".
const char* to_string(LawEvaluationStatus status);

/// The statistics of a Monte Carlo evaluation. Cost gaps are taken only over
/// flights whose optimum converged (a failed J* is no yardstick); how many
/// were left out is counted.
struct LawEvaluation {
  LawEvaluationStatus status = LawEvaluationStatus::SomeMissed;
  double tolerance = kGuidanceTarget;  ///< each flight's target (ClosedLoopOptions)
  /// The target covers the terminal inequalities' violation as well as |Ψ|
  /// (the problem has some).
  bool judges_inequalities = false;
  int trials = 0;
  int reached = 0;          ///< flights within the tolerance
  int not_completed = 0;    ///< could not start or did not integrate to their end
  int without_optimum = 0;  ///< completed flights whose open-loop optimum failed
  int resumed = 0;          ///< trials taken from the journal rather than flown in this run
  double worst_miss = 0.0;  ///< largest max |Ψ| over completed flights
  double worst_cost_gap = 0.0;
  double median_cost_gap = 0.0;
  double worst_peak_path = -kInf;  ///< over completed flights (−∞ without path constraints)
  bool all_reached() const { return status == LawEvaluationStatus::AllReached; }
  /// One line, e.g. "998 of 1000 flights within 1e-03 (max |Psi|); worst
  /// |Psi| 0.0021, worst |J_fb - J*| 0.0004; 2 missed" ("max |Psi| and max g"
  /// where terminal inequalities are judged too).
  std::string brief_report() const;
};

/// `trials` starts from samples uniform in info().field.box (std::mt19937_64
/// seeded with `seed`, one uniform draw per box side in order), mapped by
/// initial_state_from. Throws Error when the problem has no box.
std::vector<std::vector<double>> random_starts(const Problem& problem, int trials,
                                               std::uint64_t seed);

/// Flies the law from every start and re-solves each start's open-loop
/// optimum with `reference`. Flights run one after another (the reference's
/// collocation is not thread-safe under Debian's MUMPS).
LawEvaluation evaluate_law(const Problem& problem, const FeedbackLaw& law,
                           const OpenLoopReference& reference,
                           const LawEvaluationOptions& options = {});

/// A worker's side of LawEvaluationOptions::workers: flies each trial the
/// source hands it (by index into the starts that evaluate_law uses for
/// these options) and replies with the whole trial, trajectories included,
/// until the source releases it. on_trial is not called here. Throws Error
/// for a task that is not a trial of these options.
void serve_law_evaluation(const Problem& problem, const FeedbackLaw& law,
                          const OpenLoopReference& reference, const LawEvaluationOptions& options,
                          TaskSource& source);

}  // namespace fieldguide
