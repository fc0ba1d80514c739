// Reproduction experiments of the seed's chapters 3 and 6a: guess-free swarm
// solutions (best, median and worst of the seeds), collocation started from
// them, indirect shooting where the problem states u*, and the replay of the
// seed's printed decision vectors.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fieldguide/problems/published_replay.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/shooting.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "reproduce/experiment_configs.hpp"
#include "reproduce_support.hpp"

namespace fieldguide::app {

namespace {

enum class Picture { Polar, ThreeD, Arm, Aotv };

// How an open-loop experiment is captioned, judged and drawn; what it runs
// (problem, variant, swarm and collocation settings) is its run config,
// experiments/ID.toml.
struct OpenLoopSpec {
  std::string id, title;
  std::string j_swarm, j_truth, j_truth_label;  ///< reference keys
  std::string tf_swarm, tf_truth;               ///< reference keys ("" = none)
  std::vector<std::string> psi_swarm;           ///< reference keys of the swarm's |Ψ_i|
  std::string seed_structure;                   ///< the seed's chosen structure in words
  Picture picture = Picture::Polar;
  std::vector<std::string> notes;
  /// With collocate = false: an equivalent form for collocation (naive start),
  /// re-flown through the swarm's problem with its own controls.
  seed::Variants truth_variants = {};
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The solve command of the experiment's run config with what this run adds
// (the command line wins over the file).
std::string config_command(const ExperimentFlags& f, const SolveArgs& a) {
  const SolveArgs& d = f.solve;
  std::string c = "fieldguide solve --config " + f.file;
  if (a.restarts != d.restarts) c += " --restarts " + std::to_string(a.restarts);
  if (a.max_restarts != d.max_restarts) c += " --max-restarts " + std::to_string(a.max_restarts);
  if (a.threads != d.threads) c += " --threads " + std::to_string(a.threads);
  return c;
}

// Collocation of the equivalent form, from the naive start.
std::string truth_form_command(const SolveArgs& a, const OpenLoopSpec& s) {
  std::string c = "fieldguide solve " + a.id + " --method gpm";
  for (const auto& v : a.variants) c += " --variant " + v;
  for (const auto& [k, v] : s.truth_variants) c += " --variant " + k + "=" + v;
  return c;
}

// A row no command gives (the note says which library call does).
ReportRow library_only(ReportRow row, const std::string& call) {
  row.library_only = true;
  row.note += (row.note.empty() ? "" : "; ") + std::string("no command gives it: ") + call;
  return row;
}

void trajectory_figure(Experiment& e, const ReproduceContext& c, const OpenLoopSpec& s,
                       const Trajectory* swarm, const Trajectory* truth) {
  Figure f;
  f.name = "trajectory";
  auto add = [&](const Trajectory* t, const std::string& label) {
    if (!t || t->empty()) return;
    switch (s.picture) {
      case Picture::Polar: f.series.push_back(polar_series(*t, "r", "theta", label)); break;
      case Picture::ThreeD: {
        Series se{label, column(*t, "x"), column(*t, "y"), column(*t, "h"), "lines"};
        f.series.push_back(se);
        break;
      }
      case Picture::Arm: f.series.push_back(trajectory_series(*t, "x3", "x4", label)); break;
      case Picture::Aotv: f.series.push_back(trajectory_series(*t, "t", "h", label)); break;
    }
  };
  add(swarm, "swarm");
  add(truth, "collocation");
  switch (s.picture) {
    case Picture::Polar:
      f.title = s.title + ": trajectory in the orbital plane";
      f.xlabel = "r cos(theta)";
      f.ylabel = "r sin(theta)";
      f.equal_axes = true;
      break;
    case Picture::ThreeD:
      f.title = s.title + ": climbing turn";
      f.three_d = true;
      f.xlabel = "x (ft)";
      f.ylabel = "y (ft)";
      f.zlabel = "h (ft)";
      break;
    case Picture::Arm:
      f.title = s.title + ": joint angles";
      f.xlabel = "x3 (rad)";
      f.ylabel = "x4 (rad)";
      break;
    case Picture::Aotv:
      f.title = s.title + ": altitude in the aeroglide";
      f.xlabel = "tau";
      f.ylabel = "h";
      break;
  }
  add_figure(e, c, f, "Trajectory: swarm (direct shooting) and collocation");
}

void control_figure(Experiment& e, const ReproduceContext& c, const OpenLoopSpec& s,
                    const Trajectory* swarm, const Trajectory* truth) {
  Figure f;
  f.name = "controls";
  f.title = s.title + ": control histories";
  f.xlabel = "t";
  f.ylabel = "control";
  const Trajectory* any = swarm ? swarm : truth;
  for (const auto& u : any->control_names()) {
    if (swarm && !swarm->empty())
      f.series.push_back(trajectory_series(*swarm, "t", u, u + ", swarm",
                                           s.picture == Picture::Arm ? "steps" : "lines"));
    if (truth && !truth->empty())
      f.series.push_back(trajectory_series(*truth, "t", u, u + ", collocation", "linespoints"));
  }
  add_figure(e, c, f, "Controls: swarm against collocation");
}

void history_figures(Experiment& e, const ReproduceContext& c, const OpenLoopSpec& s,
                     const Problem& problem, const SwarmSolveOptions& swarm,
                     const SwarmSolution& sol) {
  Figure f;
  f.name = "best-cost";
  f.title = s.title + ": best penalized cost of the swarm";
  f.xlabel = "iteration";
  f.ylabel = "best F";
  Series b{"best F", {}, sol.swarm.history_best_cost, {}, "lines"};
  for (std::size_t i = 0; i < b.y.size(); ++i) b.x.push_back(double(i + 1));
  f.series.push_back(b);
  add_figure(e, c, f, "Best cost against iteration");
  const auto genes = categorical_genes(problem, swarm.shooting.parameterization);
  if (genes.empty()) return;
  Figure g;
  g.name = "genes";
  g.title = s.title + ": structure genes of the best particle";
  g.xlabel = "iteration";
  g.ylabel = "gene value (continuous; decoded by Eq. 2.44)";
  for (const auto& gene : genes) {
    Series se{gene.name, {}, {}, {}, "steps"};
    for (std::size_t i = 0; i < sol.swarm.history_best_decision.size(); ++i) {
      se.x.push_back(double(i + 1));
      se.y.push_back(sol.swarm.history_best_decision[i][gene.index]);
    }
    g.series.push_back(se);
  }
  add_figure(e, c, g, "Structure genes against iteration");
}

// Heat-rate histories of the AOTV solutions: the limited problem's path
// function is Q̇ − Q̇_max, so Q̇ = C + Q̇_max along any trajectory.
void heat_rate_figure(Experiment& e, const ReproduceContext& c, const Trajectory& unlimited,
                      const Trajectory* limited) {
  const Problem heat = seed::make_seed_problem("aotv", {{"heat-rate-limit", "true"}});
  const double qmax = seed_value(heat, "Qdot_max");
  auto q = [&](const Trajectory& t, const std::string& label) {
    Series s{label, {}, {}, {}, "lines"};
    double cval = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      heat.path<double>(0, t.time(i), t.state(i), t.control(i), {}, std::span<double>(&cval, 1));
      s.x.push_back(t.time(i));
      s.y.push_back(cval + qmax);
    }
    return s;
  };
  Figure f;
  f.name = "heat-rate";
  f.title = "AOTV: stagnation-point heat rate";
  f.xlabel = "tau";
  f.ylabel = "Qdot (BTU/ft^2/s)";
  f.series.push_back(q(unlimited, "no limit (6a)"));
  if (limited) f.series.push_back(q(*limited, "limited (6b)"));
  Series lim{"limit",
             {unlimited.initial_time(), unlimited.final_time()},
             {qmax, qmax},
             {},
             "lines dashtype 2"};
  f.series.push_back(lim);
  add_figure(e, c, f, "Heat-rate histories with and without the limit");
}

Experiment run_open_loop(const OpenLoopSpec& s, const ReproduceContext& c) {
  Experiment e;
  e.id = s.id;
  e.title = s.title;
  e.notes = s.notes;
  // What runs is the run config's solve; --full asks for the seed's 10 swarms.
  const ExperimentFlags flags = experiment_flags(s.id, c.problems);
  SolveArgs a = flags.solve;
  if (a.id.empty()) throw Error(flags.file + ": no [solve] table with the problem's id");
  const bool collocate = a.method == "pso+gpm";
  if (c.full) a.restarts = a.max_restarts = 10;
  a.threads = c.threads;  // the swarm's answer does not depend on it
  const int runs = a.restarts;
  const Problem problem = c.problems.make(a.id, variants_from_list(a.variants));
  const ProblemInfo& info = problem.info();
  const double scale = info.reported_objective_scale;
  e.command = config_command(flags, a);
  if (!collocate && !s.truth_variants.empty()) e.command += "; " + truth_form_command(a, s);

  GuessFreeOptions g = guess_free_options(a, c.problems, nullptr);
  auto bar = std::make_shared<ProgressSlot>(c.err, c.mode, s.id + " swarm");
  g.swarm.swarm.on_iteration = [bar, n = g.swarm.swarm.iterations](int j, double best) {
    bar->update(j, n, fmt("best F %.6g", best));
  };
  std::vector<SwarmSolution> swarms;
  g.on_swarm = [&](int, const SwarmSolution& sol) {
    bar->close();
    swarms.push_back(sol);
  };
  std::optional<GuessFreeSolution> truth;
  if (collocate) {
    truth = solve_guess_free(problem, g);
  } else {
    for (int r = 0; r < runs; ++r) {  // as solve --method pso --restarts runs them
      SwarmSolveOptions o = g.swarm;
      o.swarm.seed = a.seed + r;
      swarms.push_back(solve_by_swarm(problem, o));
      bar->close();
    }
  }
  std::sort(swarms.begin(), swarms.end(), swarm_preferred);
  const SwarmSolution& best = swarms.front();
  std::vector<double> objectives;
  int feasible = 0;
  for (const auto& sw : swarms) {
    objectives.push_back(scale * sw.objective);
    feasible += sw.converged();
  }

  ReportTable t;
  t.command = config_command(flags, a);
  t.caption = seed_source(problem, s.j_swarm) + ": " + s.title +
              " (swarm: seed settings, N = " + std::to_string(g.swarm.swarm.swarm_size) +
              ", n_iter = " + std::to_string(g.swarm.swarm.iterations) + ")";
  std::string spread;
  if (runs > 1)
    spread = "best of " + std::to_string(runs) + " seeds; median " +
             fmt("%.6g", scale * swarms[swarms.size() / 2].objective) + ", worst " +
             fmt("%.6g", scale * swarms.back().objective) + "; " + std::to_string(feasible) +
             " of " + std::to_string(runs) + " meet the constraints";
  else
    spread = "one swarm, seed 1 (--full: best of 10)";
  t.rows.push_back(
      with_tolerance(number_row("J, swarm", seed_value(problem, s.j_swarm), scale * best.objective,
                                spread + "; status " + to_string(best.status)),
                     kSwarmRowTolerance));
  if (!s.tf_swarm.empty())
    t.rows.push_back(with_tolerance(
        number_row("t_f, swarm", seed_value(problem, s.tf_swarm), best.flight.final_time),
        kSwarmRowTolerance));
  // Residuals of two near-feasible answers: shown, not judged (the status is).
  for (std::size_t k = 0; k < s.psi_swarm.size() && k < best.terminal_residual.size(); ++k)
    t.rows.push_back(with_tolerance(
        number_row("|Psi_" + std::to_string(k + 1) + "|, swarm",
                   seed_value(problem, s.psi_swarm[k]), std::abs(best.terminal_residual[k])),
        NAN));
  if (!s.psi_swarm.empty() || !info.terminal_names.empty())
    if (s.psi_swarm.empty())
      t.rows.push_back(number_row("max |Psi|, swarm", NAN, max_abs_of(best.terminal_residual)));
  if (!s.seed_structure.empty() || !problem.is_static())
    t.rows.push_back(text_row("structure, swarm", s.seed_structure, best.program.structure));
  t.rows.push_back(number_row("wall seconds per swarm", NAN, best.wall_seconds,
                              "the seed: minutes to hours per run"));
  const Trajectory* truth_traj = nullptr;
  if (truth) {
    const CollocationSolution& b = truth->best;
    t.rows.push_back(number_row(
        s.j_truth_label, seed_value(problem, s.j_truth), scale * b.objective,
        "IPOPT " + std::string(to_string(b.nlp.status)) + ", started from " + truth->start +
            (b.verified ? "; re-flight agrees" : "; RE-FLIGHT DISAGREES")));
    if (!s.tf_truth.empty())
      t.rows.push_back(
          number_row("t_f, collocation", seed_value(problem, s.tf_truth), b.phase_end.back()));
    if (b.ok()) truth_traj = &b.trajectory;
    if (problem.has_optimal_control() && b.ok()) {
      IndirectGuess guess = indirect_guess_from(problem, b.trajectory);
      guess.trajectory = b.trajectory;
      const IndirectSolution ind = solve_indirect(problem, guess, {});
      t.rows.push_back(library_only(
          number_row("J, indirect shooting", seed_value(problem, s.j_truth), scale * ind.objective,
                     (ind.ok() ? std::string(to_string(ind.root.status)) : ind.failure()) +
                         ", max |F| " + fmt("%.2g", ind.root.residual_norm) +
                         "; independent of collocation"),
          "solve_indirect from the collocation answer's costates"));
    }
  } else if (!s.truth_variants.empty()) {
    ProblemVariants tv = variants_from_list(a.variants);
    tv.insert(s.truth_variants.begin(), s.truth_variants.end());
    const Problem form = c.problems.make(a.id, tv);
    const CollocationSolution b =
        solve_gauss_collocation(form, std::nullopt, seed::collocation_options(a.id));
    std::string how = "IPOPT " + std::string(to_string(b.nlp.status)) + " from the naive start";
    for (const auto& [k, v] : s.truth_variants) how += ", " + k + "=" + v;
    ReportRow row =
        number_row(s.j_truth_label, seed_value(problem, s.j_truth), scale * b.objective, how);
    row.command = truth_form_command(a, s);
    t.rows.push_back(row);
    if (b.ok()) {
      // Independent check: its controls flown through the problem as printed.
      const int nu = problem.sizes().controls;
      Trajectory ctrl(info.state_names, info.control_names);
      for (std::size_t i = 0; i < b.trajectory.size(); ++i)
        ctrl.append(b.trajectory.phase(i), b.trajectory.time(i), b.trajectory.state(i),
                    b.trajectory.control(i).first(nu));
      const SimulationResult r = simulate(problem, control_from_trajectory(ctrl), b.phase_end,
                                          info.initial_state, b.parameters, {});
      t.rows.push_back(library_only(
          number_row("J, those controls flown through the printed law", NAN, scale * r.objective,
                     r.ok() ? "max |Psi| " + fmt("%.2g", max_abs_of(r.terminal)) +
                                  " (controls linear between the nodes)"
                            : r.message),
          "simulate with the collocation answer's controls"));
    }
  } else {
    e.notes.push_back("no collocation here: it does not converge on this reading (see below)");
  }
  e.tables.push_back(t);
  const Trajectory* sw = best.flight.trajectory.empty() ? nullptr : &best.flight.trajectory;
  trajectory_figure(e, c, s, sw, truth_traj);
  control_figure(e, c, s, sw, truth_traj);
  history_figures(e, c, s, problem, g.swarm, best);
  if (s.picture == Picture::Aotv && truth_traj) {
    // 6b: the heat-rate-limited optimum, started from the unlimited one.
    const Problem heat = seed::make_seed_problem("aotv", {{"heat-rate-limit", "true"}});
    const CollocationSolution lim =
        solve_gauss_collocation(heat, *truth_traj, seed::collocation_options("aotv"));
    ReportTable h;
    h.caption = "Table 6.4 / §6b: heat-rate-limited aeroglide by collocation";
    const std::string call =
        "solve_gauss_collocation of heat-rate-limit=true started from the unlimited optimum";
    h.rows.push_back(library_only(number_row("v_s(tau_f), heat-limited", NAN,
                                             heat.info().reported_objective_scale * lim.objective,
                                             std::string("IPOPT ") + to_string(lim.nlp.status)),
                                  call));
    h.rows.push_back(
        library_only(no_worse_than(number_row("max(Qdot - Qdot_max)", 0.0, lim.path_max,
                                              "≤ 0: the limit holds; ≈ 0: it is active"),
                                   1e-6),
                     call));
    e.tables.push_back(h);
    heat_rate_figure(e, c, *truth_traj, lim.ok() ? &lim.trajectory : nullptr);
  }
  for (const auto& n : info.notes) e.notes.push_back("problem note: " + n);
  return e;
}

Experiment run_replay(const ReproduceContext& c) {
  Experiment e;
  e.id = "replay";
  e.title = "The seed's printed decision vectors flown through our dynamics";
  e.command = "fieldguide replay";
  ReportTable t;
  t.caption = "Printed optimal decisions re-simulated (the spec's [V] checks)";
  t.command = e.command;
  for (const std::string& id : seed::replayable_problems()) {
    const seed::Replay r = seed::replay_published(id);
    t.rows.push_back(number_row(
        id + ": " + r.quantity, r.published, r.ours,
        "max |Psi| " + fmt("%.2g", max_abs_of(r.flight.terminal)) + "; " + r.program.structure));
    if (id == "multiburn-transfer" && r.flight.ok()) {
      Figure f;
      f.name = "multiburn";
      f.title = "Multiburn transfer flown from the printed decision (Table 3.7)";
      f.xlabel = "r cos(theta)";
      f.ylabel = "r sin(theta)";
      f.equal_axes = true;
      f.series.push_back(polar_series(r.flight.trajectory, "r", "theta", "printed decision"));
      add_figure(e, c, f, "Multiburn transfer from the seed's printed decision vector");
    }
  }
  e.tables.push_back(t);
  for (const auto& n : seed::replay_notes()) e.notes.push_back(n);
  return e;
}

// §5.4's nominal: collocation from the naive start (the seed: GPM + SNOPT).
Experiment run_hcv(const ReproduceContext& c) {
  Experiment e;
  e.id = "5.4";
  e.title = "Hypersonic cruise vehicle around two no-fly zones (nominal)";
  const ExperimentFlags flags = experiment_flags(e.id, c.problems);
  const SolveArgs& a = flags.solve;
  if (a.method != "gpm") throw Error(flags.file + ": experiment 5.4 is solved by method = \"gpm\"");
  e.command = "fieldguide solve --config " + flags.file;
  const Problem problem = c.problems.make(a.id, variants_from_list(a.variants));
  const CollocationSolution sol =
      solve_gauss_collocation(problem, std::nullopt, collocation_options(a, c.problems));
  ReportTable t;
  t.caption = "§5.4: nominal open-loop optimum";
  t.command = e.command;
  t.rows.push_back(number_row("J = tau_f + eps int w^2", seed_value(problem, "J_nominal"),
                              problem.info().reported_objective_scale * sol.objective,
                              std::string("IPOPT ") + to_string(sol.nlp.status) +
                                  (sol.verified ? ", re-flight agrees" : ", RE-FLIGHT DISAGREES")));
  t.rows.push_back(number_row("tau_f", NAN, sol.phase_end.back()));
  t.rows.push_back(no_worse_than(
      number_row("max C over the nodes", 0.0, sol.path_max, "≤ 0: outside both zones"),
      1e-6));  // the NLP's constraint tolerance
  e.tables.push_back(t);
  e.notes.push_back(
      "the printed 7.6314 is not reached from the printed constants (R_E and g are not "
      "printed); ours is the 40-node optimum on the seed's route (south of zone 1, north of "
      "zone 2); 60 nodes from the naive start does not converge (open)");
  e.notes.push_back("the §5.4 feedback law: experiment 5.4f");
  if (!sol.ok()) return e;
  const Trajectory& tr = sol.trajectory;
  Figure g;
  g.name = "ground-track";
  g.title = "HCV ground track (longitude, latitude in rad)";
  g.xlabel = "x (rad)";
  g.ylabel = "y (rad)";
  g.equal_axes = true;
  g.series.push_back(trajectory_series(tr, "x", "y", "collocation", "linespoints"));
  add_figure(e, c, g, "Ground track of the nominal optimum");
  Figure h;
  h.name = "no-fly";
  h.title = "HCV no-fly-zone functions along the optimum (C_i <= 0 outside)";
  h.xlabel = "tau";
  h.ylabel = "C_i";
  Series c1{"C1", {}, {}, {}, "linespoints"}, c2{"C2", {}, {}, {}, "linespoints"};
  double cv[2];
  for (std::size_t i = 0; i < tr.size(); ++i) {
    problem.path<double>(tr.phase(i), tr.time(i), tr.state(i), tr.control(i), sol.parameters,
                         std::span<double>(cv, 2));
    c1.x.push_back(tr.time(i));
    c1.y.push_back(cv[0]);
    c2.x.push_back(tr.time(i));
    c2.y.push_back(cv[1]);
  }
  h.series = {c1, c2};
  add_figure(e, c, h, "No-fly-zone constraints: touched, not crossed");
  return e;
}

}  // namespace

std::vector<ExperimentEntry> open_loop_experiments() {
  std::vector<OpenLoopSpec> specs;
  specs.push_back({"3.2",
                   "Maximum-energy low-thrust transfer",
                   "J1_pso",
                   "J1_cov",
                   "J1, truth (collocation; the seed: calculus of variations)",
                   "",
                   "",
                   {},
                   "",
                   Picture::Polar,
                   {}});
  specs.push_back({"3.3",
                   "Maximum-radius solar-sail transfer",
                   "J_pso",
                   "J_snopt",
                   "J, collocation (the seed: GPM + SNOPT)",
                   "",
                   "",
                   {"psi1_pso", "psi2_pso"},
                   "",
                   Picture::Polar,
                   {}});
  specs.push_back({"3.4",
                   "B-727 climbing turn, printed (linear) lift law",
                   "J_pso",
                   "J_snopt",
                   "J, collocation (the seed: GPM + SNOPT)",
                   "",
                   "",
                   {"psi1_pso", "psi2_pso"},
                   "",
                   Picture::ThreeD,
                   {"the printed lift law has a kink at 12 deg where the optimum sits; "
                    "collocation does not converge on it as written, but does on its epigraph "
                    "(c_l a third control bounded by both lines: exact where a bound is "
                    "active, docs/benchmarks.md); the quadratic reading is the next experiment"},
                   {{"lift-form", "epigraph"}}});
  specs.push_back({"3.4q",
                   "B-727 climbing turn, quadratic lift (Bryson's code)",
                   "J_pso",
                   "J_snopt",
                   "J, collocation (the seed: GPM + SNOPT)",
                   "",
                   "",
                   {"psi1_pso", "psi2_pso"},
                   "",
                   Picture::ThreeD,
                   {}});
  specs.push_back({"3.5",
                   "Multi-burn minimum-propellant transfer",
                   "J_pso",
                   "J_snopt",
                   "J, collocation (the seed: GPM + SNOPT)",
                   "tf_pso",
                   "tf_snopt",
                   {},
                   "3 burns; burn 1 linear, burn 2 cubic, burn 3 linear",
                   Picture::Polar,
                   {}});
  specs.push_back({"3.6",
                   "Minimum-time two-link arm (bang-bang)",
                   "tf_pso",
                   "tf_snopt",
                   "t_f, collocation (the seed: GPM + SNOPT, 50 nodes)",
                   "",
                   "",
                   {"psi1_pso", "psi2_pso", "psi3_pso", "psi4_pso"},
                   "u1 starts +1, 1 switch; u2 starts +1, 2 switches",
                   Picture::Arm,
                   {}});
  specs.push_back({"6a",
                   "AOTV aeroglide plane change, no heat-rate limit",
                   "vf_pso",
                   "vf_gpm",
                   "v_s(tau_f), collocation (the seed: GPM)",
                   "tauf_pso",
                   "tauf_gpm",
                   {"psi1_pso", "psi2_pso"},
                   "",
                   Picture::Aotv,
                   {}});
  std::vector<ExperimentEntry> out;
  out.push_back({"replay", "The seed's printed decisions re-simulated",
                 [](const ReproduceContext& c) { return run_replay(c); }});
  for (const auto& s : specs)
    out.push_back({s.id, s.title, [s](const ReproduceContext& c) { return run_open_loop(s, c); }});
  out.push_back({"5.4", "Hypersonic cruise vehicle around two no-fly zones (nominal)",
                 [](const ReproduceContext& c) { return run_hcv(c); }});
  return out;
}

}  // namespace fieldguide::app
