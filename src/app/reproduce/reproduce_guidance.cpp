// Reproduction experiments of the seed's chapter 5: field of extremals →
// kriging feedback law → closed-loop flights from the seed's test states,
// compared with the open-loop optimum re-solved from the same start; the
// disturbance tests; and (--full) Monte Carlo flights from random starts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "fieldguide/core/io.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "guidance_args.hpp"
#include "output.hpp"
#include "reproduce/experiment_configs.hpp"
#include "reproduce_support.hpp"

namespace fieldguide::app {

namespace {

struct Plane {
  std::string x, y;  ///< states drawn against each other ("t" allowed)
  std::string label;
  bool polar = false;
};

// One experiment: which problem, how its law is fitted, how it is drawn and
// judged. The seed's printed flights come from seed::published_flights.
struct GuidanceSpec {
  std::string id, title, table, seed_model;
  std::vector<Plane> planes;  ///< one per player (games) or one
  int monte_carlo = 100;      ///< --full trials
  std::vector<std::string> notes;
  /// Path peak as printed = max C + peak_offset (AOTV: Q̇ = C + 280); empty
  /// label: no path rows.
  std::string peak_label;
  double peak_offset = 0.0;
  double peak_limit = NAN;  ///< Monte Carlo: flights whose printed peak is ≤ this
  /// Each test start also flies the nominal optimum's program (Table 6.7).
  bool program_contrast = false;
  /// Disturbance flights are also ended on the problem's terminal event.
  std::string manifold_label;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string vec_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt("%.3g", std::abs(v[i]));
  return s + "]";
}

// The seed's flights of the experiment's problem: undisturbed test starts,
// and the disturbance tests.
std::vector<PublishedFlight> undisturbed(const std::string& problem) {
  std::vector<PublishedFlight> out;
  for (PublishedFlight& f : seed::published_flights(problem))
    if (f.disturbances.empty()) out.push_back(std::move(f));
  return out;
}

std::vector<PublishedFlight> disturbance_tests(const std::string& problem) {
  std::vector<PublishedFlight> out;
  for (PublishedFlight& f : seed::published_flights(problem))
    if (!f.disturbances.empty()) out.push_back(std::move(f));
  return out;
}

void add_plane(Figure& f, const Trajectory& t, const Plane& p, const std::string& label,
               const std::string& style = "lines") {
  if (p.polar)
    f.series.push_back(polar_series(t, p.x, p.y, label));
  else
    f.series.push_back(trajectory_series(t, p.x, p.y, label));
  f.series.back().style = style;
}

// References (open loop, continued programs) drawn dashed under the feedback.
constexpr const char* kDashed = "lines dashtype 2 linewidth 2";

void plane_labels(Figure& f, const GuidanceSpec& s) {
  const Plane& p = s.planes.front();
  const bool both = s.planes.size() > 1;  // a game: both players in one picture
  f.xlabel = p.polar ? (both ? "r cos(theta)" : p.x + " cos " + p.y) : (both ? "x" : p.x);
  f.ylabel = p.polar ? (both ? "r sin(theta)" : p.x + " sin " + p.y) : (both ? "y" : p.y);
  f.equal_axes = p.polar;
}

// A flight's path peak as the seed prints it (NaN without path constraints).
double printed_peak(const GuidanceSpec& s, const SimulationResult& r) {
  return r.path_max.empty()
             ? NAN
             : *std::max_element(r.path_max.begin(), r.path_max.end()) + s.peak_offset;
}

// What the experiment's field and fit-law commands made: the flags, the
// field read back from its file and the law written to its file, as the
// commands would (the guide rows then read both files, as `guide` does).
struct GuidanceLaw {
  FieldArgs field_args;
  LawArgs law_args;
  ExtremalField field;
  LawSelection selection;
  double field_seconds = 0.0;
  std::string config;  ///< the run config the flags came from
};

GuidanceLaw field_and_law(const GuidanceSpec& s, const ReproduceContext& c, Experiment& e) {
  const std::filesystem::path dir = c.dir / s.id;
  std::filesystem::create_directories(dir);
  GuidanceLaw g;
  // What to run is the experiment's run config; where it writes, this run's.
  const ExperimentFlags flags = experiment_flags(s.id, c.problems);
  if (flags.field.id.empty()) throw Error(flags.file + ": no [field] table with the problem's id");
  g.config = flags.file;
  g.field_args = flags.field;
  g.law_args = flags.law;
  FieldArgs& fa = g.field_args;
  fa.out = (dir / "field.jsonl").string();
  fa.threads = c.threads;
  // A field file resumes; this run solves every extremal afresh.
  std::filesystem::remove(fa.out);
  // make first: it names the known problems when the config's id is none of them.
  const Problem problem = c.problems.make(fa.id, variants_from_list(fa.variants));
  const RegisteredProblem& entry = *c.problems.find(fa.id);
  FieldOptions fo = field_from_flags(fa, problem, entry.field);
  ProgressSlot bar(c.err, c.mode, s.id + " extremal");
  fo.progress = [&bar](int done, int total, const Extremal&) { bar.update(done, total); };
  const auto t0 = std::chrono::steady_clock::now();
  generate_field(problem, fo);
  bar.close();
  g.field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  g.field = read_field(fa.out);
  if (g.field.failed() > 0)
    e.notes.push_back(std::to_string(g.field.failed()) + " extremal(s) failed and were left out");

  LawArgs& la = g.law_args;
  la.field = fa.out;
  la.out = (dir / "law.json").string();
  g.selection = select_validated_law(problem, g.field, selection_from_flags(la, entry));
  if (g.selection.status == LawSelectionStatus::NotMet) {
    // fit-law writes a law that missed only when asked; the rows fly it anyway.
    la.force = true;
    e.notes.push_back("no law model met the closed-loop target: best validation score " +
                      fmt("%.3g", g.selection.best_score) + " against " +
                      exponent_text(g.selection.target) + " (the law is flown anyway: --force)");
  }
  write_file_atomic(la.out, g.selection.law.to_json());
  e.command = command_line(fa) + " && " + command_line(la);
  return g;
}

// The guide command on the experiment's law and field, from `x0`.
GuideArgs guide_args(const GuidanceLaw& g, std::vector<double> x0) {
  GuideArgs a;
  a.id = g.field_args.id;
  a.model = g.law_args.out;
  a.field = g.field_args.out;
  a.initial_state = std::move(x0);
  return a;
}

// What one guide command flew: its trials (trajectories kept) and the
// statistics, with the method its optima were re-solved by and how its
// flights were flown.
struct GuideRun {
  std::vector<LawTrial> trials;
  LawEvaluation evaluation;
  ExtremalMethod method = ExtremalMethod::Collocation;
  ClosedLoopOptions flight;
};

GuideRun run_guide_args(const GuideArgs& a, const ReproduceContext& c,
                        const std::function<void(int, const LawTrial&)>& on_trial = {}) {
  GuideSetup setup = guide_setup(a, c.problems);
  GuideRun run;
  run.method = setup.reference.method();
  run.flight = setup.evaluation.flight;
  setup.evaluation.on_trial = [&](int i, const LawTrial& t) {
    if (on_trial)
      on_trial(i, t);
    else
      run.trials.push_back(t);
  };
  run.evaluation = evaluate_law(setup.problem, setup.law, setup.reference, setup.evaluation);
  return run;
}

ReportTable model_table(const GuidanceSpec& s, const Problem& problem, const GuidanceLaw& g) {
  const LawRecipe recipe = seed::law_recipe(g.field_args.id);
  const KrigingModel& m = g.selection.law.model();
  const KrigingFitSummary& sum = g.selection.summary;
  const double t_pred = predict_seconds(m, std::vector<double>(m.dims(), 0.0));
  ReportTable model;
  model.caption = s.seed_model + ": the kriging feedback law";
  model.command = command_line(g.field_args) + " && " + command_line(g.law_args);
  model.rows.push_back(
      number_row("extremals", NAN, double(g.field.extremals.size()),
                 fmt("field in %.1f s by ", g.field_seconds) + to_string(g.field.method)));
  model.rows.push_back(number_row(
      "p (sites)", seed_value(problem, "p"), double(m.sites() + sum.merged_sites),
      std::to_string(sum.merged_sites) + " coincident terminal sites merged before the fit"));
  model.rows.push_back(text_row(
      "correlation, trend degree d",
      std::string(to_string(recipe.correlation)) + ", d = " + std::to_string(recipe.regression),
      to_string(m.correlation()) + ", d = " + std::to_string(m.regression()),
      g.law_args.correlation == "auto"
          ? "chosen by closed-loop flights from fresh starts (select_validated_law)"
          : "as " + g.config + " sets it"));
  std::string theta;
  for (double v : m.theta()) theta += (theta.empty() ? "" : ", ") + fmt("%.4g", v);
  model.rows.push_back(text_row("theta", "", "[" + theta + "]"));
  // Whether the model was flown before it was chosen: a law fitted with one
  // fixed model is not, and the report says so rather than leave it unsaid.
  const LawSelection& sel = g.selection;
  model.rows.push_back(text_row(
      "closed-loop validation", "", to_string(sel.status),
      sel.status == LawSelectionStatus::NotValidated
          ? "one model, not flown before the fit: only the flights below judge it"
          : fmt("best score %.3g", sel.best_score) + " against " + exponent_text(sel.target) +
                " over " + std::to_string(sel.validation_starts) + " validation starts"));
  // Memory and time depend on the implementation and the machine: shown, not judged.
  model.rows.push_back(with_tolerance(
      number_row("M (kB)", seed_value(problem, "M_kB"), m.prediction_memory_bytes() / 1024.0,
                 "memory of beta and Phi (ours stores what prediction needs)"),
      NAN));
  model.rows.push_back(
      with_tolerance(number_row("t_pred (ms)", seed_value(problem, "t_pred_ms"), 1e3 * t_pred,
                                "one prediction, all responses (the seed: MATLAB)"),
                     NAN));
  return model;
}

// --full: the law flown from s.monte_carlo random starts uniform in the box
// (seed 1), as `guide --trials N` flies them; a flight counts as within when
// it reached its target (|Psi| and any terminal inequality violation within
// the guidance target).
ReportTable monte_carlo(const GuidanceSpec& s, const ReproduceContext& c, const Problem& problem,
                        const GuidanceLaw& g) {
  const std::string target = exponent_text(ClosedLoopOptions{}.target_tolerance);
  const bool inequalities = problem.sizes().terminal_inequality > 0;
  GuideArgs a = guide_args(g, {});
  a.trials = s.monte_carlo;
  a.seed = 1;
  Progress mc(c.err, c.mode, s.id + " Monte Carlo", s.monte_carlo);
  int within = 0, under_limit = 0;
  const LawEvaluation ev = run_guide_args(a, c, [&](int i, const LawTrial& t) {
                             within += t.flight.reached();
                             // The peak as the seed prints it, over flights that completed.
                             if (t.completed() && std::isfinite(t.peak_path))
                               under_limit += t.peak_path + s.peak_offset <= s.peak_limit;
                             mc.update(i + 1, std::to_string(within) + " within " + target);
                           }).evaluation;
  mc.finish();
  ReportTable t;
  t.caption = "Monte Carlo: " + std::to_string(s.monte_carlo) +
              " random starts uniform in the box (seed 1)";
  t.command = command_line(a);
  t.rows.push_back(number_row(
      std::string("flights with max |Psi| ") + (inequalities ? "and max g " : "") + "<= " + target,
      NAN, double(ev.reached),
      std::to_string(ev.trials - ev.not_completed) + " flights completed, " +
          std::to_string(ev.not_completed) + " did not"));
  t.rows.push_back(number_row("worst max |Psi|", NAN, ev.worst_miss));
  t.rows.push_back(number_row("worst |J_fb - J*|", NAN, ev.worst_cost_gap,
                              ev.without_optimum == 0 ? std::string("over every completed flight")
                                                      : std::to_string(ev.without_optimum) +
                                                            " flight(s) without a converged J*"));
  if (!s.peak_label.empty()) {
    t.rows.push_back(
        number_row("worst " + s.peak_label, NAN,
                   std::isfinite(ev.worst_peak_path) ? ev.worst_peak_path + s.peak_offset : NAN));
    if (!std::isnan(s.peak_limit))
      t.rows.push_back(number_row("flights with " + s.peak_label + " <= " + fmt("%g", s.peak_limit),
                                  NAN, double(under_limit)));
  }
  return t;
}

// The nominal optimum's controls flown open loop from a test start (Table
// 6.7's contrast): a library call no command makes, so its rows say so.
void program_rows(ReportTable& tests, const GuidanceSpec& s, const Problem& problem,
                  const PublishedFlight& tp, const OpenLoopOptimum& nominal) {
  const SimulationResult prog = fly_open_loop(problem, nominal.trajectory, tp.initial_state);
  const std::string how = "the nominal optimum's controls flown open loop (fly_open_loop)";
  // The open-loop contrast: it is meant to miss; shown, not judged.
  ReportRow psi =
      with_tolerance(number_row(tp.label + ": nominal program flown, max |Psi|",
                                max_abs_of(tp.program_miss), max_abs_of(prog.terminal),
                                "ours " + vec_text(prog.terminal) + ", the seed's " +
                                    vec_text(tp.program_miss) + "; no command gives it: " + how),
                     NAN);
  psi.library_only = true;
  tests.rows.push_back(psi);
  if (s.peak_label.empty()) return;
  ReportRow peak = with_tolerance(
      number_row(tp.label + ": nominal program flown, " + s.peak_label, tp.program_peak,
                 printed_peak(s, prog), "no command gives it: " + how),
      NAN);
  peak.library_only = true;
  tests.rows.push_back(peak);
}

// One test start's rows from its guide command's trial.
void test_rows(ReportTable& tests, const GuidanceSpec& s, bool judge_peaks,
               const PublishedFlight& tp, const GuideArgs& a, const GuideRun& run) {
  const LawTrial& t = run.trials.front();
  const std::string command = command_line(a);
  if (t.error) {
    ReportRow r = text_row(tp.label + ": |Psi|", vec_text(tp.terminal_miss), "failed: " + *t.error);
    r.command = command;
    tests.rows.push_back(r);
    return;
  }
  const ClosedLoopResult& fb = t.flight;
  ReportRow psi = no_worse_than(
      number_row(
          tp.label + ": max |Psi|", max_abs_of(tp.terminal_miss), max_abs_of(fb.flight.terminal),
          "ours " + vec_text(fb.flight.terminal) + ", the seed's " + vec_text(tp.terminal_miss) +
              (fb.integrated() ? "" : "; " + fb.flight.message)),
      kGuidanceTarget);
  // Without a converged J* there is no gap to judge (cost_gap is NaN).
  ReportRow gap = no_worse_than(number_row(tp.label + ": |J_fb - J*|", tp.cost_gap, t.cost_gap,
                                           std::string("J* re-solved by ") + to_string(run.method) +
                                               " (" + t.open_loop.describe() + ")"),
                                kGuidanceTarget);
  psi.command = gap.command = command;
  tests.rows.push_back(psi);
  tests.rows.push_back(gap);
  if (!s.peak_label.empty()) {
    ReportRow peak = with_tolerance(
        number_row(tp.label + ": " + s.peak_label + " of the feedback flight", tp.path_peak,
                   std::isfinite(t.peak_path) ? t.peak_path + s.peak_offset : NAN),
        judge_peaks ? kSwarmRowTolerance : NAN);
    peak.command = command;
    tests.rows.push_back(peak);
  }
}

// The seed's test states, each flown by its own guide command; returns the
// first trial that flew and found its J*, for the figures.
std::optional<LawTrial> test_flights(Experiment& e, const GuidanceSpec& s,
                                     const ReproduceContext& c, const Problem& problem,
                                     const GuidanceLaw& g) {
  std::optional<OpenLoopOptimum> nominal;
  if (s.program_contrast) {
    const GuideSetup setup = guide_setup(guide_args(g, {}), c.problems);
    nominal = setup.reference.solve(problem.info().initial_state, std::nullopt);
  }
  ReportTable tests;
  tests.caption = s.table + ": closed-loop flights from the seed's test states";
  std::optional<LawTrial> first;
  // A variant is not the seed's problem: its peaks are shown, not judged.
  const bool judge_peaks = g.field_args.variants.empty();
  for (const PublishedFlight& tp : undisturbed(problem.id())) {
    const GuideArgs a = guide_args(g, tp.initial_state);
    const GuideRun run = run_guide_args(a, c);
    test_rows(tests, s, judge_peaks, tp, a, run);
    if (nominal && nominal->ok()) program_rows(tests, s, problem, tp, *nominal);
    const LawTrial& t = run.trials.front();
    if (!first && t.completed() && t.open_loop.ok()) first = t;
  }
  e.tables.push_back(tests);
  return first;
}

void field_figures(Experiment& e, const GuidanceSpec& s, const ReproduceContext& c,
                   const ExtremalField& field) {
  for (const Plane& p : s.planes) {
    Figure f;
    f.name = "field-" + p.label;
    f.title = s.title + ": field of extremals (" + p.label + ")";
    Series all{"extremals", {}, {}, {}, "lines"};
    for (const Extremal& ex : field.extremals) {
      if (!ex.ok()) continue;
      Figure tmp;
      add_plane(tmp, ex.trajectory, p, "");
      all.x.insert(all.x.end(), tmp.series[0].x.begin(), tmp.series[0].x.end());
      all.y.insert(all.y.end(), tmp.series[0].y.begin(), tmp.series[0].y.end());
      all.x.push_back(NAN);
      all.y.push_back(NAN);
    }
    f.series.push_back(all);
    GuidanceSpec one = s;
    one.planes = {p};
    plane_labels(f, one);
    add_figure(e, c, f, "Field of extremals (" + p.label + ")");
  }
}

void feedback_figures(Experiment& e, const GuidanceSpec& s, const ReproduceContext& c,
                      const Problem& problem, const LawTrial& first) {
  const Trajectory& fb = first.flight.flight.trajectory;
  const Trajectory& ol = first.open_loop.trajectory;
  Figure f;
  f.name = "feedback";
  f.title = s.title + ": feedback against open loop, " + undisturbed(problem.id()).front().label;
  for (const Plane& p : s.planes) {
    add_plane(f, fb, p, p.label + " feedback");
    add_plane(f, ol, p, p.label + " open-loop optimum", kDashed);
  }
  plane_labels(f, s);
  add_figure(e, c, f, "Feedback flight and the re-solved open-loop optimum");
  Figure u;
  u.name = "feedback-controls";
  u.title = s.title + ": controls, feedback against open loop";
  u.xlabel = "t";
  u.ylabel = "control (rad)";
  for (const auto& name : problem.info().control_names) {
    u.series.push_back(trajectory_series(fb, "t", name, name + " feedback"));
    u.series.push_back(trajectory_series(ol, "t", name, name + " open loop", "points"));
  }
  add_figure(e, c, u, "Control histories: feedback and open loop");
}

// |Psi_k| rows of one disturbed flight (`prefix` names how it ended).
void residual_rows(ReportTable& t, const std::string& prefix, const std::vector<double>& seed,
                   const LawTrial& trial, const std::string& command) {
  const ClosedLoopResult& fb = trial.flight;
  for (std::size_t k = 0; k < fb.flight.terminal.size(); ++k) {
    ReportRow r = no_worse_than(
        number_row(prefix + "|Psi_" + std::to_string(k + 1) + "|", k < seed.size() ? seed[k] : NAN,
                   std::abs(fb.flight.terminal[k]), fb.integrated() ? "" : fb.flight.message),
        kGuidanceTarget);
    r.command = command;
    t.rows.push_back(r);
  }
}

// Disturbances: the law corrects, the continued nominal program does not.
void disturbance_tables(Experiment& e, const GuidanceSpec& s, const ReproduceContext& c,
                        const Problem& problem, const GuidanceLaw& g) {
  const std::vector<PublishedFlight> disturbed = disturbance_tests(problem.id());
  for (const PublishedFlight& d : disturbed) {
    ReportTable t;
    t.caption = s.table + " disturbance: " + d.label;
    GuideArgs a = guide_args(g, d.initial_state);
    for (const Disturbance& jump : d.disturbances) a.disturb.push_back(disturbance_text(jump));
    t.command = command_line(a);
    const GuideRun run = run_guide_args(a, c);
    const LawTrial& trial = run.trials.front();
    residual_rows(t, "feedback ", d.terminal_miss, trial, {});
    for (std::size_t k = 0; k < trial.open_loop_continued.size() && !d.program_miss.empty(); ++k)
      t.rows.push_back(
          with_tolerance(number_row("program continued |Psi_" + std::to_string(k + 1) + "|",
                                    k < d.program_miss.size() ? d.program_miss[k] : NAN,
                                    std::abs(trial.open_loop_continued[k])),
                         NAN));
    if (!s.manifold_label.empty()) {
      GuideArgs m = a;
      m.end = "manifold";
      residual_rows(t, "feedback ending " + s.manifold_label + ", ", d.terminal_miss,
                    run_guide_args(m, c).trials.front(), command_line(m));
    }
    e.tables.push_back(t);
    if (&d == &disturbed.front() && trial.completed() && trial.open_loop.ok()) {
      // The figure needs the continued program's path, which a trial keeps
      // only as its end residual.
      const SimulationResult cont =
          fly_open_loop(problem, trial.open_loop.trajectory, d.initial_state, run.flight);
      Figure f;
      f.name = "disturbance";
      f.title = s.title + ": " + d.label;
      for (const Plane& p : s.planes) {
        add_plane(f, trial.flight.flight.trajectory, p, p.label + " feedback");
        add_plane(f, cont.trajectory, p, p.label + " nominal program continued", kDashed);
      }
      plane_labels(f, s);
      add_figure(e, c, f, "Disturbance correction: feedback against the continued program");
    }
  }
}

Experiment run_guidance(const GuidanceSpec& s, const ReproduceContext& c) {
  Experiment e;
  e.id = s.id;
  e.title = s.title;
  e.notes = s.notes;
  const GuidanceLaw g = field_and_law(s, c, e);
  const Problem problem =
      c.problems.make(g.field_args.id, variants_from_list(g.field_args.variants));
  e.tables.push_back(model_table(s, problem, g));
  const std::optional<LawTrial> first = test_flights(e, s, c, problem, g);
  field_figures(e, s, c, g.field);
  if (first) feedback_figures(e, s, c, problem, *first);
  disturbance_tables(e, s, c, problem, g);
  if (c.full && s.monte_carlo > 0) e.tables.push_back(monte_carlo(s, c, problem, g));
  return e;
}

}  // namespace

std::vector<ExperimentEntry> guidance_experiments() {
  std::vector<GuidanceSpec> specs;
  // What each runs is its run config, experiments/ID.toml; what follows is
  // how its tables are captioned and judged and its figures drawn.
  auto spec = [](std::string id, std::string title, std::string table, std::string model) {
    GuidanceSpec s;
    s.id = std::move(id);
    s.title = std::move(title);
    s.table = std::move(table);
    s.seed_model = std::move(model);
    return s;
  };
  {
    GuidanceSpec s = spec("5.2", "Minimum-time orbit insertion", "Table 5.1", "Table 5.3");
    s.monte_carlo = 1000;
    s.planes = {{"X", "Y", "X-Y", false}};
    specs.push_back(s);
  }
  {
    GuidanceSpec s =
        spec("5.3", "Minimum-time low-thrust orbit transfer", "Table 5.4", "Table 5.5");
    s.planes = {{"t", "r", "r(t)", false}};
    s.notes = {
        "the seed's spline law with a quadratic trend misses by more than 2e-3 here; the "
        "law is chosen by closed-loop flights (docs/benchmarks.md)"};
    specs.push_back(s);
  }
  {
    GuidanceSpec s = spec("5.5", "Ballistic pursuit-evasion game", "Table 5.9", "Table 5.10");
    s.planes = {{"x_P", "y_P", "pursuer", false}, {"x_E", "y_E", "evader", false}};
    s.manifold_label = "at capture (x_P = x_E)";
    s.notes = {"the seed's model (spline, constant trend) is used as printed",
               "the disturbance tests' start and sign are not printed [A]: the nominal start "
               "and a +2 % state jump are used; ended where the predicted time-to-go reaches "
               "zero, our feedback misses capture by 3e-2 (P has passed E: the jump makes the "
               "law's t_go too long); ended where P draws level with E (x_P = x_E, "
               "`guide --end manifold`) the miss |y_P - y_E| is 1.4e-3 to 2.7e-3, the seed's "
               "order (3e-4 to 1.9e-3)"};
    specs.push_back(s);
  }
  {
    GuidanceSpec s = spec("5.6", "Orbital pursuit-evasion game", "Table 5.11", "Table 5.12");
    s.planes = {{"r_P", "theta_P", "pursuer", true}, {"r_E", "theta_E", "evader", true}};
    s.notes = {
        "spline correlation with a constant trend (the seed: linear trend; both fly, "
        "the constant trend is cheaper)"};
    specs.push_back(s);
  }
  {
    GuidanceSpec s =
        spec("5.4f", "Hypersonic cruise vehicle around two no-fly zones", "Table 5.7", "Table 5.8");
    s.planes = {{"x", "y", "x-y", false}};
    s.peak_label = "max C (no-fly zones, r^2 - d^2)";
    s.notes = {"the extremal count is not printed: 21 x 66 sites gives the seed's p = 1386 [A]",
               "the nominal is solved on 40 nodes first: from the naive start on the field's 64 "
               "nodes collocation loops around zone 1 (J 14.3 against 7.73)",
               "Table 5.7's first start lies 16' east of the box [A]"};
    specs.push_back(s);
  }
  {
    GuidanceSpec s = spec("6c", "AOTV aeroglide under a heat-rate limit", "Table 6.6", "Table 6.5");
    s.planes = {{"t", "h", "h-t", false}};
    s.peak_label = "peak heat rate (BTU/ft^2/s)";
    s.peak_offset = 280.0;
    s.peak_limit = 1.05 * 280.0;
    s.program_contrast = true;
    s.notes = {
        "Psi_1 is the exit-altitude error in units of 111.3 km (the seed prints metres) and "
        "|J_fb - J*| is in v_s (the seed prints % of J_nom; converted with J_nom = 0.9494)",
        "the field's nominal starts from Table 6.3's swarm decision flown through the "
        "dynamics (collocation alone fails from its naive start, as in the seed)",
        "our law misses the exit altitude by about 1e-2 (1 km) where the seed's misses by "
        "3e-4 to 7e-4: held-out extremals show 40 % errors in c_l at entry, where the "
        "extremals' entry states differ by 1e-4 in v and gamma (open)",
        "nominal program: the nominal optimum's controls flown for its own duration"};
    specs.push_back(s);
    // The same starts with two guidance margins [A, not the seed's problem].
    GuidanceSpec m = s;
    m.id = "6d";
    m.title = "AOTV with guidance margins: exit climb and heat-rate margin";
    m.peak_offset = 270.0;  // C = Q̇ − 270
    m.program_contrast = false;
    m.notes = {
        "not the seed's problem: gamma(t_f) >= 0.01 rad and extremals solved under 270 "
        "BTU/ft^2/s; the stated optimum grazes h0 (half its extremals climb past h0 and "
        "sink back), so a law a few hundred metres low at apogee never exits",
        "flights end where h climbs through h0 (the problem's terminal event): Psi_1 = 0 "
        "by construction; judge by Psi_2, the heat peak and the cost",
        "|J_fb - J*| is against the margined problem's optimum; the margins cost 2.6e-3 of "
        "v_s (0.27 %) against the stated problem's optimum",
        "the seed's columns are its law on the stated problem (Table 6.6)"};
    specs.push_back(m);
  }
  std::vector<ExperimentEntry> out;
  for (const auto& s : specs)
    out.push_back({s.id, s.title, [s](const ReproduceContext& c) { return run_guidance(s, c); }});
  return out;
}

}  // namespace fieldguide::app
