// `fieldguide solve ID --method pso`: guess-free solution by the swarm.
#include <cstdio>
#include <iomanip>
#include <map>

#include "commands.hpp"
#include "config.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "solve_args.hpp"

namespace fieldguide::app {

namespace {

nlohmann::json structure_json(const OpenLoopProgram& p) {
  const ControlStructure& c = p.chosen;
  nlohmann::json j = {{"text", p.structure}, {"phase_end", p.phase_end}};
  switch (c.kind) {
    case ControlKind::BSpline:
      j["kind"] = "bspline";
      j["degrees"] = c.degrees;
      break;
    case ControlKind::BurnCoast:
      j["kind"] = "burn-coast";
      j["burns"] = c.burns;
      j["degrees"] = c.degrees;
      break;
    case ControlKind::BangBang:
      j["kind"] = "bang-bang";
      j["start_levels"] = c.start_levels;
      j["switch_times"] = c.switch_times;
      break;
    case ControlKind::None: j["kind"] = "parameters"; break;
  }
  return j;
}

// pso for an entry that asks for its swarm first and whose parameterization
// fits the problem as built (a variant may change its controls), else gpm.
std::string default_method(const ProblemRegistry& problems, const std::string& id,
                           const std::vector<std::string>& variants) {
  const RegisteredProblem* entry = problems.find(id);
  if (!entry || !entry->swarm_by_default) return "gpm";
  const Problem problem = problems.make(id, variants_from_list(variants));
  try {
    shooting_bounds(problem, entry->swarm->shooting.parameterization);
  } catch (const Error&) {
    return "gpm";
  }
  return "pso";
}

nlohmann::json swarm_json(const SolveArgs& a, const Problem& problem, const SwarmSolveOptions& opt,
                          const SwarmSolution& sol) {
  const ProblemInfo& info = problem.info();
  const double reported = info.reported_objective_scale * sol.objective;

  // History: best cost and the categorical genes of the best particle.
  const std::vector<GeneSlot> genes = categorical_genes(problem, opt.shooting.parameterization);
  nlohmann::json gene_names = nlohmann::json::array(), gene_hist = nlohmann::json::array();
  for (const auto& g : genes) gene_names.push_back(g.name);
  for (const auto& d : sol.swarm.history_best_decision) {
    nlohmann::json row = nlohmann::json::array();
    for (const auto& g : genes) row.push_back(d[g.index]);
    gene_hist.push_back(row);
  }
  nlohmann::json j = {{"problem", problem.id()},
                      {"method", "pso"},
                      {"variants", a.variants},
                      {"objective", reported},
                      {"objective_minimized", sol.objective},
                      {"final_time", problem.is_static() ? 0.0 : sol.flight.final_time},
                      {"terminal_residual", sol.terminal_residual},
                      {"terminal_names", info.terminal_names},
                      {"structure", problem.is_static() ? nlohmann::json{{"kind", "parameters"}}
                                                        : structure_json(sol.program)},
                      {"decision", sol.swarm.best_decision},
                      {"evaluations", sol.swarm.evaluations},
                      {"failed_evaluations", sol.swarm.failed_evaluations},
                      {"iterations", sol.swarm.iterations},
                      {"termination", sol.swarm.termination},
                      {"wall_seconds", sol.wall_seconds},
                      {"seed", a.seed},
                      {"threads", a.threads},
                      {"swarm",
                       {{"swarm_size", opt.swarm.swarm_size},
                        {"iterations", opt.swarm.iterations},
                        {"inertia", opt.swarm.inertia == InertiaKind::Random ? "random" : "linear"},
                        {"w_up", opt.swarm.w_up},
                        {"w_low", opt.swarm.w_low},
                        {"c1", opt.swarm.c1},
                        {"c2", opt.swarm.c2},
                        {"velocity_limit", opt.swarm.velocity_limit},
                        {"topology", to_string(opt.swarm.topology)},
                        {"velocity_update", to_string(opt.swarm.update)},
                        {"draw", a.draw},
                        {"reevaluate_bests", opt.swarm.reevaluate_bests},
                        {"clamp_controls", opt.shooting.clamp_controls},
                        {"constraints", to_string(opt.shooting.constraints)},
                        {"penalty_stages", opt.shooting.penalty.stages}}},
                      {"status", to_string(sol.status)},
                      {"polish",
                       {{"asked", to_string(opt.polish)},
                        {"tried", sol.polish.tried},
                        {"applied", sol.polish.applied},
                        {"objective_before", sol.polish.objective_before},
                        {"structure_before", sol.polish.structure_before},
                        {"message", sol.polish.message},
                        {"decision", sol.polish.decision},
                        {"flights", sol.polish.flights}}},
                      {"worst_violation", sol.worst_violation},
                      {"violation", sol.violation},
                      {"feasibility_tolerance", opt.feasibility_tolerance},
                      {"path_violation", sol.path_violation},
                      {"history",
                       {{"best_cost", sol.swarm.history_best_cost},
                        {"gene_names", gene_names},
                        {"genes", gene_hist}}}};
  if (!problem.is_static()) j["flight"] = simulation_json(problem, sol.flight);
  if (opt.shooting.constraints == SwarmConstraints::Penalty) {
    j["penalized_cost"] = sol.swarm.best_cost;
    // F of the best decision with the last iteration's penalty weight:
    // comparable across runs and with a published decision's (replay).
    j["fitness_last_iteration"] =
        shooting_fitness(problem, sol.swarm.best_decision, sol.swarm.iterations, opt.shooting);
  } else {
    // The ε-level rule scores no penalized F: the best's objective and
    // violation, as the swarm compared them.
    j["penalized_cost"] = nullptr;
    j["fitness_last_iteration"] = nullptr;
    j["epsilon_best"] = {{"objective", sol.swarm.best_cost},
                         {"violation", sol.swarm.best_violation}};
  }
  return j;
}

void print_swarm(const Problem& problem, const SwarmSolveOptions& opt, const SwarmSolution& sol,
                 int threads, std::ostream& out) {
  const ProblemInfo& info = problem.info();
  out << "fieldguide solve " << problem.id() << " (particle swarm, direct shooting)\n"
      << "  swarm " << opt.swarm.swarm_size << " particles on " << threads << " thread(s)\n";
  if (info.reported_objective_scale != 1.0)
    out << std::setprecision(10) << "  objective as the source reports it  "
        << info.reported_objective_scale * sol.objective << "\n";
  out << full_report(sol);
}

nlohmann::json restart_row(const Problem& problem, std::uint64_t seed, const SwarmSolution& s) {
  return {{"seed", seed},
          {"objective", problem.info().reported_objective_scale * s.objective},
          {"max_abs_residual", max_abs(s.terminal_residual)},
          {"structure", s.program.structure},
          {"status", to_string(s.status)},
          {"worst_violation", s.worst_violation},
          {"wall_seconds", s.wall_seconds}};
}

int run_swarm(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
              std::ostream& err) {
  const Problem problem = problems.make(a.id, variants_from_list(a.variants));
  const auto bar = std::make_shared<ProgressSlot>(err, progress_mode(err, a.quiet), "swarm");
  SwarmSolveOptions opt = swarm_options(a, registered_swarm(problems, a.id), bar);
  std::optional<SwarmSolution> best;
  std::uint64_t best_seed = a.seed;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < a.restarts; ++r) {
    opt.swarm.seed = a.seed + r;
    if (a.restarts > 1 && !a.quiet)
      err << "  swarm " << r + 1 << "/" << a.restarts << " (seed " << opt.swarm.seed << ")\n";
    SwarmSolution s = solve_by_swarm(problem, opt);
    bar->close();
    rows.push_back(restart_row(problem, opt.swarm.seed, s));
    if (!best || swarm_preferred(s, *best)) {
      best = std::move(s);
      best_seed = opt.swarm.seed;
    }
  }
  const SwarmSolution& sol = *best;
  opt.swarm.seed = best_seed;
  SolveArgs shown = a;
  shown.seed = best_seed;
  nlohmann::json j = swarm_json(shown, problem, opt, sol);
  if (a.restarts > 1) j["restarts"] = rows;
  print_swarm(problem, opt, sol, a.threads, out);
  if (a.restarts > 1) out << "  best of " << a.restarts << " swarms: seed " << best_seed << "\n";
  if (!a.csv.empty() && !problem.is_static())
    write_file_atomic(a.csv, trajectory_to_csv(sol.flight.trajectory));
  if (!a.json.empty()) write_json(a.json, j);
  if (sol.status == SwarmStatus::Failed) {
    err << "fieldguide: the best decision could not be flown: " << sol.flight.message << "\n";
    return 1;
  }
  if (sol.status == SwarmStatus::Infeasible) {
    err << "fieldguide: the swarm's best flight misses a constraint: " << sol.violation
        << " (tolerance " << opt.feasibility_tolerance << ")\n"
        << "  hint: more --restarts or --iterations, or --method pso+gpm to let collocation\n"
        << "  meet the constraints from this start\n";
    return 1;
  }
  return 0;
}

nlohmann::json mesh_json(const CollocationSolution& sol) {
  nlohmann::json history = nlohmann::json::array(), segments = nlohmann::json::array();
  for (const MeshIteration& m : sol.mesh_history)
    history.push_back({{"segments", m.segments},
                       {"nodes", m.nodes},
                       {"max_error", m.max_error},
                       {"nlp_iterations", m.nlp_iterations},
                       {"nlp_status", to_string(m.nlp_status)},
                       {"wall_seconds", m.wall_seconds}});
  int k = 0;
  for (std::size_t P = 0; P < sol.mesh.phases.size(); ++P) {
    const PhaseMesh& pm = sol.mesh.phases[P];
    for (int s = 0; s < pm.segments(); ++s, ++k)
      segments.push_back({{"phase", P},
                          {"start", sol.polynomial.segment(k).t0},
                          {"end", sol.polynomial.segment(k).t1},
                          {"nodes", pm.nodes[s]},
                          {"starts_at_switch", static_cast<bool>(pm.free_break[s])},
                          {"error", sol.segment_errors[k]}});
  }
  return {{"status", to_string(sol.mesh_status)},
          {"tolerance", sol.mesh_tolerance},
          {"max_error", sol.mesh_error},
          {"segments", sol.mesh.segments()},
          {"nodes", sol.mesh.total_nodes()},
          {"iterations", history},
          {"final_mesh", segments}};
}

void warn_if_inaccurate(const CollocationSolution& sol, std::ostream& err) {
  if (!sol.ok()) return;  // the caller reports the NLP failure
  if (sol.mesh_status == MeshStatus::IterationLimit || sol.mesh_status == MeshStatus::SegmentLimit)
    err << "fieldguide: warning: mesh refinement stopped at its " << to_string(sol.mesh_status)
        << " with error estimate " << sol.mesh_error << " above its tolerance "
        << sol.mesh_tolerance << "\n  hint: raise --max-mesh-iterations or --max-segments, or "
        << "loosen --mesh-tolerance\n";
  if (sol.mesh_status == MeshStatus::NlpFailed)
    err << "fieldguide: warning: the NLP failed on a refined mesh; this is the last mesh that "
           "converged (error estimate "
        << sol.mesh_error << ")\n";
  if (!sol.verified)
    err << "fieldguide: warning: the control re-flown through the dynamics does not reproduce "
           "the NLP's states or cost;\n  the mesh is likely too coarse for this solution: "
           "leave out --nodes to refine it, or give more\n";
}

int run_collocation(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                    std::ostream& err) {
  const Problem problem = problems.make(a.id, variants_from_list(a.variants));
  const ProblemInfo& info = problem.info();
  const CollocationOptions copt = collocation_options(a, problems);
  nlohmann::json swarm, rows = nlohmann::json::array();
  std::optional<CollocationSolution> best;
  std::string winner = a.method == "pso+gpm" ? "swarm" : a.guess.empty() ? "naive" : "guess";
  int swarms_run = 0;
  std::string tried;  // pso+gpm: how many starts and swarms it took
  if (a.method == "pso+gpm") {
    if (!a.guess.empty())
      throw Error("--guess and --method pso+gpm both give the start", "use one of them");
    const auto bar = std::make_shared<ProgressSlot>(err, progress_mode(err, a.quiet), "swarm");
    GuessFreeOptions g = guess_free_options(a, problems, bar);
    g.on_swarm = [&](int, const SwarmSolution& s) {
      bar->close();
      print_swarm(problem, g.swarm, s, a.threads, out);
    };
    if (!a.quiet)
      g.on_collocation = [&err](const std::string& start) {
        err << "  collocation from " << start << "...\n";
      };
    GuessFreeSolution gf = solve_guess_free(problem, g);
    for (const GuessFreeCandidate& c : gf.candidates)
      rows.push_back({{"start", c.start},
                      {"seed", c.seed},
                      {"structure", c.structure},
                      {"swarm_objective", info.reported_objective_scale * c.swarm_objective},
                      {"status", to_string(c.status)},
                      {"gpm_status", c.detail},
                      {"gpm_objective", info.reported_objective_scale * c.objective},
                      {"gpm_verified", c.verified},
                      {"gpm_accurate", c.accurate()}});
    winner = gf.start;
    tried = " (best of " + std::to_string(gf.candidates.size()) + " starts from " +
            std::to_string(gf.swarms) + " swarm(s))";
    swarms_run = gf.swarms;
    if (gf.swarm) {
      SolveArgs shown = a;
      SwarmSolveOptions won = g.swarm;
      for (const GuessFreeCandidate& c : gf.candidates)
        if (c.start == gf.start) shown.seed = won.swarm.seed = c.seed;
      swarm = swarm_json(shown, problem, won, *gf.swarm);
      swarm.erase("flight");
      swarm["structure"]["handed_off"] = gf.handed_off;
    }
    best = std::move(gf.best);
  } else {
    std::optional<Trajectory> guess;
    if (!a.guess.empty())
      guess = trajectory_from_csv(read_csv(a.guess), info.state_names, info.control_names);
    if (!a.quiet) err << "  collocation: IPOPT on the Gauss transcription...\n";
    best = solve_gauss_collocation(problem, guess, copt);
  }
  const CollocationSolution& sol = *best;
  const double reported = info.reported_objective_scale * sol.objective;
  nlohmann::json j = {
      {"problem", problem.id()},
      {"method", a.method},
      {"variants", a.variants},
      {"objective", reported},
      {"objective_minimized", sol.objective},
      {"final_time", sol.phase_end.back()},
      {"phase_end", sol.phase_end},
      {"parameters", sol.parameters},
      {"terminal_residual", sol.terminal_residual},
      {"terminal_names", info.terminal_names},
      {"junction_residual", sol.junction_residual},
      {"path_max", sol.path_max},
      {"path_names", info.path_names},
      {"nodes", sol.trajectory.size()},
      {"verification",
       {{"verified", sol.verified},
        {"state_error", sol.verification_error},
        {"reflown_objective", info.reported_objective_scale * sol.verified_objective}}},
      {"status", to_string(sol.nlp.status)},
      {"message", sol.nlp.message},
      {"wall_seconds", sol.wall_seconds},
      {"seed", a.seed},
      {"nlp",
       {{"iterations", sol.nlp.iterations},
        {"status", to_string(sol.nlp.status)},
        {"message", sol.nlp.message},
        {"constraint_violation", sol.nlp.constraint_violation},
        {"dual_infeasibility", sol.nlp.dual_infeasibility},
        {"hessian", a.hessian},
        {"scaling", a.scaling},
        {"scaling_applied", to_string(sol.nlp.scaling)}}}};
  if (!swarm.is_null()) {
    j["swarm"] = swarm;
    j["structure"] = swarm["structure"];
    j["seed"] = swarm["seed"];
  }
  j["mesh"] = mesh_json(sol);
  j["verification"]["objective_error"] = sol.objective_error;
  j["verification"]["tolerance"] = sol.verification_tolerance;
  j["accurate"] = sol.accurate();
  if (a.method == "pso+gpm") {
    j["restarts"] = rows;  // every collocation start and its outcome
    j["swarms"] = swarms_run;
  }
  j["start"] = winner;
  j["nlp"]["presolve_nodes"] = sol.presolved_nodes;  // 0: the mesh was solved directly
  out << "fieldguide solve " << problem.id() << " (Gauss pseudospectral collocation, IPOPT)\n"
      << "  started from  " << winner << tried << "\n";
  if (info.reported_objective_scale != 1.0)
    out << std::setprecision(10) << "  objective as the source reports it  " << reported
        << " (re-flown " << info.reported_objective_scale * sol.verified_objective << ")\n";
  out << full_report(sol);
  warn_if_inaccurate(sol, err);
  if (!a.csv.empty()) write_file_atomic(a.csv, trajectory_to_csv(sol.trajectory));
  if (!a.json.empty()) write_json(a.json, j);
  if (!sol.ok()) {
    err << "fieldguide: the NLP did not converge: " << sol.nlp.message << "\n"
        << "  hint: try --method pso+gpm (a swarm start), more --nodes, or --hessian "
           "limited-memory\n";
    return 1;
  }
  return 0;
}

// Where the command's shooting starts: the unknowns, in words, and the
// summary of the solve that supplied them (null for a guess).
struct ShootingStart {
  IndirectGuess guess;
  std::string start;
  nlohmann::json supplier;
};

ShootingStart hand_shooting_start(const SolveArgs& a) {
  if (!a.guess.empty())
    throw Error(
        "--guess starts the collocation that supplies the costates, and a hand guess "
        "(--costate, --multipliers, --final-time-guess, --phase-end-guess, "
        "--junction-multipliers) replaces that collocation",
        "give one or the other");
  ShootingStart s;
  s.guess.costate = a.costate_guess;
  s.guess.multipliers = a.multiplier_guess;
  s.guess.final_time = a.final_time_guess;
  s.guess.phase_end = a.phase_end_guess;
  s.guess.junction_multipliers = a.junction_multiplier_guess;
  s.start = "given";
  return s;
}

// A game's start: its semi-direct form's checked saddle point where the
// registry derives one (a game's collocation has no saddle-point costates),
// else the max–min swarm's.
ShootingStart game_shooting_start(const SolveArgs& a, const ProblemRegistry& problems,
                                  const Problem& game, std::ostream& err) {
  if (!a.guess.empty())
    throw Error("--guess starts collocation, whose costates are not a game's saddle point's",
                "give the game's unknowns (--costate, --multipliers, --final-time-guess), or "
                "none: the semi-direct form or the max-min swarm finds them");
  ShootingStart s;
  std::string why;
  if (problems.find(a.id)->semi_direct) {
    const SemiDirectSolution sd = derived_semi_direct(a, problems, err);
    s.supplier = {{"status", to_string(sd.status)},
                  {"objective", game.info().reported_objective_scale * sd.value},
                  {"final_time", sd.trajectory.empty() ? NAN : sd.trajectory.final_time()}};
    if (sd.ok()) {
      s.guess = indirect_guess_from(game, sd.trajectory);
      s.guess.trajectory = sd.trajectory;
      s.start = "the semi-direct form's checked saddle point";
      return s;
    }
    why = std::string(" (the semi-direct form gave ") + to_string(sd.status) + ")";
  }
  if (!a.quiet) err << "  the max-min swarm for the starting costates" << why << "...\n";
  s.guess = game_swarm_guess(a, problems, err);
  s.start = "the max-min swarm's checked saddle point" + why;
  return s;
}

ShootingStart shooting_start(const SolveArgs& a, const ProblemRegistry& problems,
                             const Problem& problem, std::ostream& err) {
  const ProblemInfo& info = problem.info();
  if (!a.costate_guess.empty() || !a.multiplier_guess.empty() || a.final_time_guess > 0 ||
      !a.phase_end_guess.empty() || !a.junction_multiplier_guess.empty())
    return hand_shooting_start(a);
  const auto& stated = problems.find(a.id)->field.shooting_guess;
  if (stated && a.guess.empty()) return {*stated, "problem's guess", nullptr};
  if (info.is_game()) return game_shooting_start(a, problems, problem, err);
  if (!a.quiet) err << "  collocation for the starting costates...\n";
  std::optional<Trajectory> from;
  if (!a.guess.empty())
    from = trajectory_from_csv(read_csv(a.guess), info.state_names, info.control_names);
  const CollocationSolution c =
      solve_gauss_collocation(problem, from, collocation_options(a, problems));
  ShootingStart s;
  s.guess = indirect_guess_from(problem, c.trajectory);
  s.guess.trajectory = c.trajectory;
  s.start = a.guess.empty() ? "collocation costates"
                            : "collocation costates, collocation started from " + a.guess;
  s.supplier = {{"status", to_string(c.nlp.status)},
                {"objective", info.reported_objective_scale * c.objective},
                {"final_time", c.phase_end.back()}};
  return s;
}

// Each player's controls at both ends of the extremal (a game's JSON).
nlohmann::json players_json(const Problem& game, const IndirectSolution& sol) {
  const ProblemInfo& info = game.info();
  nlohmann::json players = nlohmann::json::array();
  for (int pl = 0; pl < 2; ++pl) {
    nlohmann::json names = nlohmann::json::array(), u0 = nlohmann::json::array(),
                   uf = nlohmann::json::array();
    for (int c = 0; c < game.sizes().controls; ++c)
      if (info.control_player[c] == pl) {
        names.push_back(info.control_names[c]);
        if (sol.trajectory.empty()) continue;
        u0.push_back(sol.trajectory.control(0)[c]);
        uf.push_back(sol.trajectory.control(sol.trajectory.size() - 1)[c]);
      }
    players.push_back({{"role", pl == 0 ? "pursuer (minimizes)" : "evader (maximizes)"},
                       {"controls", names},
                       {"initial_controls", u0},
                       {"final_controls", uf}});
  }
  return players;
}

nlohmann::json indirect_json(const SolveArgs& a, const Problem& problem, const ShootingStart& from,
                             const IndirectSolution& sol) {
  const ProblemInfo& info = problem.info();
  const double reported = info.reported_objective_scale * sol.objective;
  nlohmann::json j = {{"problem", problem.id()},
                      {"method", "indirect"},
                      {"variants", a.variants},
                      {"ok", sol.ok()},
                      {"objective", reported},
                      {"objective_minimized", sol.objective},
                      {"final_time", sol.final_time},
                      {"terminal_residual", sol.terminal_residual},
                      {"terminal_names", info.terminal_names},
                      {"costate_initial", sol.costate},
                      {"multipliers", sol.multipliers},
                      {"phase_end", sol.phase_end},
                      {"junction_multipliers", sol.junction_multipliers},
                      {"duration_violation", sol.duration_violation},
                      {"constraint_violation", sol.constraint_violation},
                      {"violated_constraint", sol.violated_constraint},
                      {"hamiltonian_drift", sol.hamiltonian_drift},
                      {"start", from.start},
                      {"status", to_string(sol.root.status)},
                      {"message", sol.ok() ? sol.root.message : sol.failure()},
                      {"wall_seconds", sol.wall_seconds},
                      {"shooting",
                       {{"residual", sol.root.residual_norm},
                        {"iterations", sol.root.iterations},
                        {"evaluations", sol.root.evaluations},
                        {"unknowns", sol.unknowns},
                        {"segments", sol.segments},
                        {"status", to_string(sol.root.status)}}}};
  if (!from.supplier.is_null()) j["collocation_start"] = from.supplier;
  if (info.is_game()) {
    j["players"] = players_json(problem, sol);
    j["value"] = reported;
  }
  return j;
}

int run_indirect(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                 std::ostream& err) {
  const Problem problem = problems.make(a.id, variants_from_list(a.variants));
  const ProblemInfo& info = problem.info();
  IndirectOptions o;
  o.segments = a.shooting_segments > 0 ? a.shooting_segments : 1;
  o.root.tolerance = a.shooting_tolerance;
  o.root.max_iterations = a.max_shooting_iterations;
  o.validate(problem);  // before any collocation work
  const ShootingStart from = shooting_start(a, problems, problem, err);
  if (!a.quiet)
    o.root.on_iteration = [&err](int it, double r) {
      err << "  shooting iteration " << it << ": max |F| = " << r << "\n";
    };
  const IndirectSolution sol = solve_indirect(problem, from.guess, o);
  // The command's own lines (where the answer started, J as the source
  // reports it), then the library's report.
  out << "fieldguide solve " << problem.id() << " (indirect shooting)\n"
      << "  started from  " << from.start << "\n"
      << std::setprecision(10) << "  objective as the source reports it  "
      << info.reported_objective_scale * sol.objective
      << (info.is_game() ? " (value of the game)" : "") << "\n"
      << full_report(sol);
  if (!a.csv.empty()) write_file_atomic(a.csv, trajectory_to_csv(sol.trajectory));
  if (!a.json.empty()) write_json(a.json, indirect_json(a, problem, from, sol));
  if (sol.ok()) return 0;
  err << "fieldguide: shooting gave no answer: " << sol.failure() << "\n";
  if (sol.root.ok() && sol.flown)
    err << "  hint: solve it by --method gpm, which holds the duration and state bounds and\n"
        << "  the path constraints\n";
  else
    err << "  hint: try --shooting-segments 4, a guess (--costate, --multipliers,\n"
        << "  --final-time-guess; several phases: --phase-end-guess, --junction-multipliers),\n"
        << "  --guess with a trajectory of the right structure, or --method gpm\n";
  return 1;
}

int run_semi_direct(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                    std::ostream& err) {
  const RegisteredProblem* entry = problems.find(a.id);
  if (entry && entry->semi_direct) return run_derived_semi_direct(a, problems, out, err);
  const std::string companion = a.id + "-semidirect";
  if (!problems.contains(companion))
    throw Error("problem '" + a.id + "' has no semi-direct form ('" + companion + "')",
                "the semi-direct method needs the game restated with one player's necessary "
                "conditions (see problems/ballistic_pursuit.cpp); use --method indirect");
  SolveArgs b = a;
  b.id = companion;
  return run_collocation(b, problems, out, err);
}

}  // namespace

void add_naive_start_option(CLI::App& command, NaiveStart& start) {
  command
      .add_option_function<std::string>(
          "--naive-start",
          [&start](const std::string& v) {
            const std::string s = CLI::detail::to_lower(v);
            start = s == "constant" ? NaiveStart::Constant
                    : s == "fitted" ? NaiveStart::Fitted
                                    : NaiveStart::Interpolated;
          },
          "Collocation's start without a guess: interpolated (a straight line from x0\n"
          "to the nearest final state meeting the terminal constraints, the controls at\n"
          "the middle of their bounds), fitted (that line's free final states and one\n"
          "control per phase fitted to the dynamics) or constant (x0 held over the\n"
          "horizon).")
      ->check(CLI::IsMember({"interpolated", "fitted", "constant"}, CLI::ignore_case))
      ->type_name("interpolated|fitted|constant")
      ->default_str(to_string(start));
}

void add_solve_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<SolveArgs>();
  auto* cmd = app.add_subcommand(
      "solve",
      "Solve a problem's optimal control. --method pso needs no initial guess: a particle swarm\n"
      "searches the controls and their structure (spline degree, burn count, bang-bang switches)\n"
      "within the problem's bounds. Defaults are the seed's settings for each problem.");
  add_solve_flags(*cmd, *a, problems);
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      if (a->method.empty()) a->method = default_method(problems, a->id, a->variants);
      if (a->method == "pso")
        return problems.make(a->id, variants_from_list(a->variants)).info().is_game()
                   ? run_game_swarm(*a, problems, out, err)
                   : run_swarm(*a, problems, out, err);
      if (a->method == "indirect") return run_indirect(*a, problems, out, err);
      if (a->method == "semi-direct") return run_semi_direct(*a, problems, out, err);
      return run_collocation(*a, problems, out, err);
    };
  });
}

}  // namespace fieldguide::app
