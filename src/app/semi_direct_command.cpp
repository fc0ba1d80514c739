// `fieldguide solve GAME --method semi-direct` for a game whose registry
// entry derives its semi-direct form: the library's guess-free solve and its
// saddle-point check, printed, and written as JSON and CSV.
#include "fieldguide/transcribe/semi_direct_solver.hpp"
#include "output.hpp"
#include "solve_args.hpp"

namespace fieldguide::app {
namespace {

nlohmann::json semi_direct_json(const Problem& game, const SemiDirectSolution& s) {
  const CollocationSolution& col = s.collocation;
  return {{"problem", game.id()},
          {"method", "semi-direct"},
          {"status", to_string(s.status)},
          {"value", s.value},
          {"objective", game.info().reported_objective_scale * s.value},
          {"final_time", col.phase_end.empty() ? NAN : col.phase_end.back()},
          {"start_value", s.start_value},
          {"detail", s.detail},
          {"collocation",
           {{"nlp_status", to_string(col.nlp.status)},
            {"mesh_status", to_string(col.mesh_status)},
            {"mesh_error", col.mesh_error},
            {"nodes", col.mesh.total_nodes()},
            {"verified", col.verified},
            {"accurate", col.accurate()}}},
          {"saddle_point_check", saddle_point_check_json(s.check)},
          {"wall_seconds", s.wall_seconds}};
}

}  // namespace

SemiDirectSolution derived_semi_direct(const SolveArgs& a, const ProblemRegistry& problems,
                                       std::ostream& err) {
  const RegisteredProblem& entry = *problems.find(a.id);
  if (!a.variants.empty())
    throw Error("the semi-direct form of '" + a.id + "' is derived from the game as stated",
                "drop --variant");
  SemiDirectSolveOptions o;
  o.form.direct_player = a.direct_player;
  o.collocation = collocation_options(a, problems);
  o.collocation.start.reset();  // the game's mesh start is for its best responses' size
  o.check.collocation = o.collocation;
  if (!a.quiet) err << "  the other player's best response, then the semi-direct form...\n";
  return solve_semi_direct(problems.make(a.id), entry.semi_direct(o.form), o);
}

int run_derived_semi_direct(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                            std::ostream& err) {
  const Problem game = problems.make(a.id);
  const SemiDirectSolution s = derived_semi_direct(a, problems, err);
  out << "fieldguide solve " << a.id << " (semi-direct collocation, derived from the game)\n"
      << "  started from  player " << 1 - a.direct_player
      << "'s (or else the other's) best response to controls held mid-bounds\n"
      << s.brief_report();
  if (!a.csv.empty() && !s.trajectory.empty())
    write_file_atomic(a.csv, trajectory_to_csv(s.trajectory));
  if (!a.json.empty()) write_json(a.json, semi_direct_json(game, s));
  if (!s.ok()) {
    err << "fieldguide: the semi-direct answer is not a checked saddle point ("
        << to_string(s.status)
        << ")\n  hint: --method indirect from a costate guess, or --direct-player "
        << 1 - a.direct_player << "\n";
    return 1;
  }
  return 0;
}

}  // namespace fieldguide::app
