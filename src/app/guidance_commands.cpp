// `fieldguide field`, `fieldguide fit-law` and `fieldguide guide`: the
// feedback-guidance pipeline from the command line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "config.hpp"
#include "fieldguide/guidance/c_export.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"
#include "guidance_args.hpp"
#include "mpi_session.hpp"
#include "output.hpp"
#include "progress.hpp"

namespace fieldguide::app {

namespace {

// The model keys: p, d, k, ν, correlation, θ, M, t_pred.
nlohmann::json model_info(const KrigingModel& m, double predict_seconds) {
  return {{"p", m.sites()},
          {"d", m.regression()},
          {"k", m.trend_terms()},
          {"nu", m.responses()},
          {"correlation", to_string(m.correlation())},
          {"theta", m.theta()},
          {"memory_bytes", m.prediction_memory_bytes()},
          {"predict_seconds", predict_seconds}};
}

// The best candidate's name, for the message of a missed target.
std::string best_candidate(const LawSelection& s) {
  // An infinite best score matches every candidate that never flew: naming
  // the first of them would single out one model for no reason.
  if (!std::isfinite(s.best_score)) return "no candidate flew every validation start";
  for (const LawValidation& v : s.candidates)
    if (v.score == s.best_score)
      return std::string(to_string(v.correlation)) + ", d = " + std::to_string(v.regression) +
             (v.published_theta ? ", the published theta" : "");
  return "no candidate flew";
}

// Says on `err` that no candidate met the target, and what to try. A law
// that missed is not written unless asked for: a file on disk reads as a
// law that works.
void report_missed_target(const LawSelection& s, bool written, std::ostream& err) {
  err << "fieldguide fit-law: no candidate met the closed-loop target: best score "
      << std::setprecision(3) << s.best_score << " (" << best_candidate(s) << ") against "
      << exponent_text(s.target) << " over " << s.validation_starts << " validation starts; "
      << (written ? "the law was written anyway (--force)" : "no law written") << "\n"
      << "  hint: more extremals (field --extremals N), a larger margin past the box (field\n"
      << "  --margin 0.2), other models (--correlation NAME, --regression d); "
      << (s.law.form() == LawForm::SwitchTimes
              ? "a switch-time\n  law has no switch to spare for a disturbance: validate it "
                "undisturbed (a law\n  recipe's validation_jump 0)"
          : s.law.has_switching()
              ? "this law reads\n  switching functions: the field must cover both sides of "
                "every switching surface\n  (docs/methods.md, section 7)"
              : "if the optimal\n  control is bang-bang, a kriging law of the control smooths "
                "its switches: predict\n  the time to each switch instead (--form switch-times)")
      << (written ? "" : "; --force writes this law anyway") << "\n";
}

// A number, or null where it is not finite (JSON has no NaN or infinity).
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json law_info_json(const ExtremalField& f, const LawSelection& s, double t_pred) {
  nlohmann::json vj = nlohmann::json::array();
  for (const auto& v : s.candidates)
    vj.push_back({{"correlation", to_string(v.correlation)},
                  {"regression", v.regression},
                  {"published_theta", v.published_theta},
                  {"score", number(v.score)}});
  nlohmann::json j = model_info(s.law.model(), t_pred);
  j["problem"] = f.problem;
  if (!f.variant.empty()) j["variant"] = f.variant;
  j["merged_sites"] = s.summary.merged_sites;
  j["form"] = to_string(s.law.form());
  if (s.law.form() == LawForm::SwitchTimes) j["arcs"] = s.law.arcs().size();
  j["validation"] = vj;
  j["validation_status"] = to_string(s.status);
  j["validation_target"] = s.target;
  j["best_score"] = number(s.best_score);
  return j;
}

// One trial of the guide command as a JSON row.
nlohmann::json trial_row(const Problem& problem, const LawTrial& t) {
  const ProblemInfo& info = problem.info();
  nlohmann::json row = {{"initial_state", t.initial_state}};
  if (t.error) {
    row["status"] = "failed: " + *t.error;
    return row;
  }
  const ClosedLoopResult& fb = t.flight;
  row["status"] = fb.integrated() ? std::string(to_string(fb.status))
                                  : std::string(to_string(fb.status)) + ": " +
                                        to_string(fb.flight.status) + ": " + fb.flight.message;
  row["miss"] = fb.miss;
  if (!fb.flight.terminal_inequality.empty()) {
    row["terminal_inequality"] = fb.flight.terminal_inequality;
    row["inequality_violation"] = fb.inequality_violation;
  }
  row["terminal_residual"] = fb.flight.terminal;
  row["cost_feedback"] = info.reported_objective_scale * fb.flight.objective;
  row["cost_open_loop"] = info.reported_objective_scale * t.open_loop.objective;
  row["cost_gap"] = number(t.cost_gap);
  row["open_loop_status"] = t.open_loop.describe();
  row["final_time_feedback"] = fb.flight.final_time;
  row["final_time_open_loop"] = t.open_loop.final_time;
  row["end"] = to_string(fb.end);
  if (std::isfinite(t.peak_path)) row["peak_path"] = t.peak_path;
  if (!t.open_loop_continued.empty()) row["open_loop_continued_residual"] = t.open_loop_continued;
  return row;
}

// The guide command's summary: the evaluation's statistics as JSON.
nlohmann::json guide_summary(const LawEvaluation& e) {
  nlohmann::json j = {{"status", to_string(e.status)},
                      {"trials", e.trials},
                      {"within_1e-3", e.reached},
                      {"fraction_within_1e-3", double(e.reached) / e.trials},
                      {"tolerance", e.tolerance},
                      {"max_abs_residual", e.worst_miss},
                      {"max_cost_gap", e.worst_cost_gap},
                      {"median_cost_gap", e.median_cost_gap},
                      {"flights_not_completed", e.not_completed},
                      {"flights_without_open_loop_optimum", e.without_optimum}};
  if (std::isfinite(e.worst_peak_path)) j["max_peak_path"] = e.worst_peak_path;
  return j;
}

// Runs a command alone, or under mpirun as one rank of the job (rank 0 runs
// the command, the others serve it). An error on any rank ends the whole job,
// since the others may wait for messages that never come.
int run_on_ranks(const char* command, std::ostream& err,
                 const std::function<int(MpiSession*)>& body) {
  const std::unique_ptr<MpiSession> mpi = MpiSession::start_if_launched();
  try {
    return body(mpi.get());
  } catch (const std::exception& e) {
    if (!mpi) throw;
    // One write, so that the ranks' messages do not interleave.
    err << ("fieldguide " + std::string(command) + ": rank " + std::to_string(mpi->rank()) +
            " of " + std::to_string(mpi->size()) + ": " + e.what() + "\n")
        << std::flush;
    mpi->abort_job();
  }
}

// The guide command's lines on the terminal.
void print_guide_report(const GuideSetup& s, const LawEvaluation& ev, const nlohmann::json& trials,
                        const MpiSession* mpi, std::ostream& out) {
  out << "fieldguide guide " << s.problem.id() << ": " << ev.brief_report();
  if (mpi) out << " on " << mpi->size() << " ranks";
  out << "\n";
  if (ev.not_completed > 0) out << "  the --json rows say why each flight did not complete\n";
  if (ev.trials == 1 && trials[0].contains("terminal_residual")) {
    out << "  Psi " << trials[0]["terminal_residual"].dump() << "\n  t_f feedback "
        << std::setprecision(8) << trials[0]["final_time_feedback"].get<double>() << ", open loop "
        << trials[0]["final_time_open_loop"].get<double>() << "\n";
    if (trials[0].contains("open_loop_continued_residual"))
      out << "  open-loop program continued after the disturbance: Psi "
          << trials[0]["open_loop_continued_residual"].dump() << "\n";
  }
}

// `fieldguide guide`: alone, or as one rank of an MPI job (rank 0 writes the
// output; the others fly the trials it hands them and write nothing).
int run_guide(const GuideArgs& a, const ProblemRegistry& problems, MpiSession* mpi,
              std::ostream& out, std::ostream& err) {
  GuideSetup s = guide_setup(a, problems);
  if (mpi && !mpi->coordinator()) {
    serve_law_evaluation(s.problem, s.law, s.reference, s.evaluation, mpi->tasks());
    return 0;
  }
  if (mpi) s.evaluation.workers = &mpi->workers();
  const ClosedLoopOptions& co = s.evaluation.flight;
  const int n = static_cast<int>(s.evaluation.starts.size());
  // What "within" means, in the words of the flights' own tolerance.
  const std::string target =
      std::string(s.problem.sizes().terminal_inequality > 0 ? "|Psi| and max g" : "|Psi|") +
      " <= " + exponent_text(co.target_tolerance);
  nlohmann::json trials = nlohmann::json::array();
  Progress bar(err, progress_mode(err, a.quiet || n < 2), "trial", n);
  int within = 0;
  s.evaluation.on_trial = [&](int i, const LawTrial& t) {
    trials.push_back(trial_row(s.problem, t));
    if (i == 0 && !a.csv.empty() && !t.error) {
      // A journal keeps no trajectories; the flight is deterministic and
      // cheap beside its re-solve, so it is flown again.
      Trajectory flown_again;
      if (t.resumed)
        flown_again = fly_closed_loop(s.problem, s.law, t.initial_state, co).flight.trajectory;
      const Trajectory& flown = t.resumed ? flown_again : t.flight.flight.trajectory;
      write_file_atomic(a.csv, trajectory_to_csv(flown));
    }
    within += t.flight.reached();
    if (n > 1) bar.update(i + 1, std::to_string(within) + " within " + target);
  };
  const LawEvaluation ev = evaluate_law(s.problem, s.law, s.reference, s.evaluation);
  if (n > 1) bar.finish(std::to_string(ev.reached) + " within " + target);
  print_guide_report(s, ev, trials, mpi, out);
  if (!a.json.empty()) {
    const KrigingModel& m = s.law.model();
    write_json(a.json,
               {{"problem", s.problem.id()},
                {"model", model_info(m, predict_seconds(m, std::vector<double>(m.dims(), 0.0)))},
                {"trials", trials},
                {"summary", guide_summary(ev)}});
  }
  return ev.all_reached() ? 0 : 1;
}

// `fieldguide field`: alone, or as one rank of an MPI job (rank 0 writes the
// file; the others solve the extremals it hands them and write nothing).
int run_field(const FieldArgs& a, const ProblemRegistry& problems, MpiSession* mpi,
              std::ostream& out, std::ostream& err) {
  const Problem problem = problems.make(a.id, variants_from_list(a.variants));
  if (!a.variants.empty() && problem.info().variant.empty())
    throw Error("field: '" + a.id + "' records no variant for these --variant values",
                "they are the problem's defaults, or its variants are not kept in field "
                "files (fit-law and guide would rebuild the problem as stated): drop them");
  FieldOptions o = field_from_flags(a, problem, problems.find(a.id)->field);
  if (mpi && !mpi->coordinator()) {
    serve_field(problem, o, mpi->tasks());
    return 0;
  }
  if (mpi) o.workers = &mpi->workers();
  const auto bar = std::make_shared<ProgressSlot>(err, progress_mode(err, a.quiet), "extremal");
  int failed = 0;
  o.progress = [bar, &failed](int done, int total, const Extremal& e) {
    failed += e.ok() ? 0 : 1;
    bar->update(done, total,
                (e.ok() ? "last ok (" : "last FAILED (") + std::string(to_string(e.status)) + ": " +
                    e.detail + ", from " + e.start + "), " + std::to_string(failed) + " failed");
  };
  const auto t0 = std::chrono::steady_clock::now();
  const ExtremalField f = generate_field(problem, o);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out << "fieldguide field " << problem.id() << ": " << std::setprecision(3) << sec << " s";
  if (mpi) out << " on " << mpi->size() << " ranks";
  out << " -> " << a.out << "\n" << brief_report(f);
  return f.failed() ? 1 : 0;
}

}  // namespace

void add_field_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<FieldArgs>();
  auto* cmd = app.add_subcommand(
      "field",
      "Generate a field of extremals: maximin Latin hypercube samples of the problem's\n"
      "uncertain initial box, one optimal trajectory each (collocation warm-started from the\n"
      "nominal, or indirect shooting continued from it).\n"
      "Each extremal is appended to --out as soon as it is solved; rerun the same command\n"
      "to resume an interrupted field. Under mpirun -np K, rank 0 writes the file and the\n"
      "other K - 1 ranks solve the extremals (docs/distributed.md).");
  add_field_flags(*cmd, *a, problems);
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      return run_on_ranks("field", err,
                          [&](MpiSession* mpi) { return run_field(*a, problems, mpi, out, err); });
    };
  });
}

void add_merge_command(CLI::App& app, Action& action) {
  struct MergeArgs {
    std::vector<std::string> slices;
    std::string out;
  };
  auto a = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge",
      "Join the slices of a field solved as a job array ('fieldguide field ... --shard I/N')\n"
      "into one field file, as a whole run writes it. Refuses, writing nothing, slices of\n"
      "different fields, a slice given twice or missing, and missing extremals.");
  cmd->add_option("slices", a->slices, "The N slice files, in any order.")->required();
  cmd->add_option("--out", a->out, "The field file to write.")->required();
  cmd->callback([&action, a] {
    action = [a](std::ostream& out, std::ostream&) {
      const ExtremalField f = merge_field_shards(a->slices, a->out);
      out << "fieldguide merge: " << a->slices.size() << " slices, " << f.extremals.size()
          << " extremals (" << f.failed() << " failed) -> " << a->out << "\n";
      return f.failed() ? 1 : 0;  // as field: a failed extremal is not a finished field
    };
  });
}

void add_fit_law_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<LawArgs>();
  auto* cmd = app.add_subcommand(
      "fit-law",
      "Fit the kriging feedback law to a field: sites are every extremal's samples; inputs,\n"
      "responses, correlation and degree as the problem's law recipe says (the seed's tables\n"
      "for its problems; else every state -> every control and t_go). --correlation auto fits\n"
      "the recipe's published model (with its theta), then the recipe's, Gaussian,\n"
      "exponential, spline and linear correlations by maximum likelihood, and keeps the one\n"
      "that flies fresh starts best in closed loop. Exit code 1 when none meets the\n"
      "closed-loop target (score <= 1e-3); the law is then not written unless --force.");
  add_fit_law_flags(*cmd, *a);
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      const ExtremalField f = read_field(a->field);
      const Problem problem = problems.make(f.problem, variants_from_text(f.variant));
      const LawSelection sel =
          select_validated_law(problem, f, selection_from_flags(*a, *problems.find(f.problem)));
      const bool missed = sel.status == LawSelectionStatus::NotMet;
      if (!missed || a->force) write_file_atomic(a->out, sel.law.to_json());
      const KrigingModel& m = sel.law.model();
      // Prediction time is this machine's, so the command measures it, not the library.
      const double t_pred = predict_seconds(m, std::vector<double>(m.dims(), 0.0));
      out << "fieldguide fit-law " << f.problem << " (" << f.extremals.size() << " extremals from "
          << a->field << ")\n"
          << full_report(sel) << "  t_pred      " << std::setprecision(3) << t_pred * 1e6
          << " us per prediction on this machine\n";
      if (!a->json.empty()) write_json(a->json, law_info_json(f, sel, t_pred));
      if (!missed) return 0;
      report_missed_target(sel, a->force, err);
      return 1;
    };
  });
}

void add_guide_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<GuideArgs>();
  auto* cmd = app.add_subcommand(
      "guide",
      "Fly the feedback law in closed loop from given or random initial states (uniform in\n"
      "the problem's box), optionally with state jumps, and compare each flight with the\n"
      "open-loop optimum re-solved from the same start. Under mpirun -np K, rank 0 writes\n"
      "the output and the other K - 1 ranks fly the trials; --journal makes a long run\n"
      "resumable (docs/distributed.md).");
  add_guide_flags(*cmd, *a);
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      return run_on_ranks("guide", err,
                          [&](MpiSession* mpi) { return run_guide(*a, problems, mpi, out, err); });
    };
  });
}

void add_export_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  struct ExportArgs {
    std::string model, dir, name;
  };
  auto a = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand(
      "export",
      "Write a feedback law as dependency-free C99 (NAME.h, NAME.c): coefficients embedded,\n"
      "no allocation, only exp and fabs from libm. Compile NAME.c with any C99 compiler and\n"
      "call NAME_evaluate(t, x, u, &t_go); it agrees with 'fieldguide guide' to rounding.");
  cmd->add_option("model", a->model, "Law file from 'fieldguide fit-law'.")->required();
  cmd->add_option("--c", a->dir, "Directory to write NAME.h and NAME.c into (created).")
      ->required();
  cmd->add_option("--name", a->name,
                  "C identifier prefix of the files and the function (default: law_ + the\n"
                  "problem id with '-' as '_').");
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream&) {
      namespace fs = std::filesystem;
      const std::string text = read_text_file(a->model);
      const auto [id, variant] = law_problem(a->model, text);
      const Problem problem = problems.make(id, variants_from_text(variant));
      const FeedbackLaw law = FeedbackLaw::from_json(problem, text, a->model);
      const CLawSource c = export_law_c(law, a->name.empty() ? default_c_name(id) : a->name);
      std::error_code ec;
      fs::create_directories(a->dir, ec);
      if (ec)
        throw Error("export: cannot create '" + a->dir + "': " + ec.message(),
                    "choose a writable directory");
      const fs::path h = fs::path(a->dir) / (c.name + ".h"),
                     src = fs::path(a->dir) / (c.name + ".c");
      write_file_atomic(src, c.source);
      try {
        write_file_atomic(h, c.header);
      } catch (...) {
        fs::remove(src, ec);  // both files or neither
        throw;
      }
      const KrigingModel& m = law.model();
      out << "fieldguide export " << id << ": wrote " << h.string() << " and " << src.string()
          << " (" << m.sites() << " sites, " << to_string(m.correlation()) << ", "
          << c.source.size() / 1024 << " kB of source)\n  call " << c.name
          << "_evaluate(t, x, u, &t_go); link with -lm\n";
      return 0;
    };
  });
}

}  // namespace fieldguide::app
