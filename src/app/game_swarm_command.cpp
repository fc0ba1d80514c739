// `fieldguide solve GAME --method pso`: the library's max–min swarm from the
// game's bounds, handed to indirect shooting and checked by both players'
// best responses; printed, and written as JSON and CSV.
#include "fieldguide/transcribe/game_swarm.hpp"
#include "output.hpp"
#include "solve_args.hpp"

namespace fieldguide::app {
namespace {

// The swarm minimized the maximizer's −J: its best as the game's J; null
// when no particle was scored.
nlohmann::json best_particle_value(const GameSwarmOptions& o, const GameSwarmSolution& s) {
  if (s.swarm.evaluations == s.swarm.failed_evaluations) return nullptr;
  return o.searched_player == 1 ? -s.swarm.best_cost : s.swarm.best_cost;
}

nlohmann::json game_swarm_json(const Problem& game, const SolveArgs& a, const GameSwarmOptions& o,
                               const GameSwarmSolution& s) {
  const IndirectSolution& sh = s.shooting;
  return {{"problem", game.id()},
          {"method", "pso"},
          {"status", to_string(s.status)},
          {"detail", s.detail},
          {"value", s.value},
          {"objective", game.info().reported_objective_scale * s.value},
          {"final_time", sh.final_time},
          {"swarm",
           {{"searched_player", o.searched_player},
            {"seed", a.seed},
            {"swarm_size", o.swarm.swarm_size},
            {"iterations", s.swarm.iterations},
            {"coefficients", o.coefficients},
            {"degree", o.degree},
            {"horizon", s.horizon},
            {"responses", s.responses},
            {"rescored_responses", s.rescored_responses},
            {"failed_responses", s.failed_responses},
            {"best_particle_value", best_particle_value(o, s)},
            {"value_against_refined_response", s.swarm_value},
            {"value_against_refined_response_accurate", s.swarm_value_accurate},
            {"decision", s.swarm.best_decision}}},
          {"shooting",
           {{"status", to_string(sh.root.status)},
            {"ok", sh.ok()},
            {"message", sh.ok() ? sh.root.message : sh.failure()},
            {"constraint_violation", sh.constraint_violation},
            {"residual", sh.root.residual_norm},
            {"tolerance", sh.tolerance},
            {"iterations", sh.root.iterations},
            {"costate_initial", sh.costate},
            {"multipliers", sh.multipliers}}},
          {"saddle_point_check", saddle_point_check_json(s.check)},
          {"wall_seconds", s.wall_seconds}};
}

// solve's flags over the max–min swarm's defaults: only those that mean the
// same thing here (the size, iterations and seed of the swarm, the
// collocation and shooting settings).
GameSwarmOptions game_swarm_options(const SolveArgs& a, const ProblemRegistry& problems,
                                    const std::shared_ptr<ProgressSlot>& bar) {
  GameSwarmOptions o;
  o.searched_player = a.searched_player;
  if (a.swarm) o.swarm.swarm_size = a.swarm;
  if (a.iterations) o.swarm.iterations = a.iterations;
  o.swarm.seed = a.seed;
  if (a.threads > 1)
    throw Error("--threads: the max-min swarm evaluates its particles on one thread",
                "drop --threads: each particle's response is an IPOPT solve, whose linear "
                "solver is not thread-safe");
  o.collocation = collocation_options(a, problems);
  o.collocation.start.reset();  // the game's mesh start is for its best responses' size
  o.check.collocation = o.collocation;
  o.shooting.segments = a.shooting_segments > 0 ? a.shooting_segments : 1;
  o.shooting.root.tolerance = a.shooting_tolerance;
  o.shooting.root.max_iterations = a.max_shooting_iterations;
  o.swarm.on_iteration = [bar, n = o.swarm.iterations, sign = o.searched_player == 1 ? -1.0 : 1.0](
                             int j, double best) {
    char text[64];
    std::snprintf(text, sizeof text, "best particle's J %.8g", sign * best);
    bar->update(j, n, text);
  };
  return o;
}

}  // namespace

IndirectGuess game_swarm_guess(const SolveArgs& a, const ProblemRegistry& problems,
                               std::ostream& err) {
  const Problem game = problems.make(a.id, variants_from_list(a.variants));
  const auto bar =
      std::make_shared<ProgressSlot>(err, progress_mode(err, a.quiet), "max-min swarm");
  const GameSwarmSolution s = solve_game_by_swarm(game, game_swarm_options(a, problems, bar));
  bar->close();
  if (!s.ok())
    throw Error("no start for shooting '" + a.id + "': the max-min swarm gave " +
                    to_string(s.status) + (s.detail.empty() ? "" : " (" + s.detail + ")"),
                "give a guess: --costate, --multipliers, --final-time-guess");
  IndirectGuess g = s.shooting.as_guess();
  g.trajectory = s.shooting.trajectory;
  return g;
}

int run_game_swarm(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                   std::ostream& err) {
  const Problem game = problems.make(a.id, variants_from_list(a.variants));
  const auto bar =
      std::make_shared<ProgressSlot>(err, progress_mode(err, a.quiet), "max-min swarm");
  const GameSwarmOptions o = game_swarm_options(a, problems, bar);
  const GameSwarmSolution s = solve_game_by_swarm(game, o);
  bar->close();
  out << "fieldguide solve " << a.id << " (max-min swarm over player " << o.searched_player
      << "'s program, then indirect shooting)\n"
      << s.brief_report();
  if (!a.csv.empty() && !s.shooting.trajectory.empty())
    write_file_atomic(a.csv, trajectory_to_csv(s.shooting.trajectory));
  if (!a.json.empty()) write_json(a.json, game_swarm_json(game, a, o, s));
  if (!s.ok()) {
    err << "fieldguide: the swarm's answer is not a checked saddle point (" << to_string(s.status)
        << ")\n  hint: more --iterations or --swarm, another --seed, or --method semi-direct\n";
    return 1;
  }
  return 0;
}

}  // namespace fieldguide::app
