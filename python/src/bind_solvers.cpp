// Solving from Python: collocation, the swarm, the guess-free pipeline and
// indirect shooting. Each call releases the GIL while it runs, so other
// Python threads go on; numerical outcomes are statuses on the result, as in C++.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fieldguide/transcribe/game_swarm.hpp"
#include "fieldguide/transcribe/games.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/semi_direct_solver.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"
#include "interruption.hpp"

namespace fieldguide::python {
namespace {

constexpr auto internal = py::return_value_policy::reference_internal;

void bind_nlp_summary(py::module_& m) {
  py::class_<NlpSummary>(m, "NlpSummary", "What IPOPT did.")
      .def_readonly("status", &NlpSummary::status)
      .def_readonly("message", &NlpSummary::message)
      .def_readonly("iterations", &NlpSummary::iterations)
      .def_readonly("objective", &NlpSummary::objective)
      .def_readonly("constraint_violation", &NlpSummary::constraint_violation)
      .def_readonly("dual_infeasibility", &NlpSummary::dual_infeasibility)
      .def_readonly("scaling", &NlpSummary::scaling,
                    "The scaling IPOPT ran with (AUTOMATIC on an NLP already of order one runs "
                    "as GRADIENT_BASED).")
      .def_property_readonly("ok", &NlpSummary::ok);
  py::class_<MeshIteration>(m, "MeshIteration", "One NLP solve of mesh refinement.")
      .def_readonly("segments", &MeshIteration::segments)
      .def_readonly("nodes", &MeshIteration::nodes)
      .def_readonly("max_error", &MeshIteration::max_error)
      .def_readonly("nlp_iterations", &MeshIteration::nlp_iterations)
      .def_readonly("nlp_status", &MeshIteration::nlp_status)
      .def_readonly("wall_seconds", &MeshIteration::wall_seconds);
}

void bind_collocation_solution(py::module_& m) {
  using S = CollocationSolution;
  py::class_<S>(m, "CollocationSolution",
                "A Gauss collocation answer. `ok`: the NLP converged; `accurate`: also the mesh "
                "met its tolerance and the re-flight through the dynamics agrees.")
      .def_readonly("nlp", &S::nlp)
      .def_readonly("objective", &S::objective, "J as minimized")
      .def_readonly("phase_end", &S::phase_end)
      .def_readonly("parameters", &S::parameters)
      .def_readonly("trajectory", &S::trajectory, "samples at the nodes, with costates")
      .def_readonly("terminal_residual", &S::terminal_residual)
      .def_readonly("junction_residual", &S::junction_residual)
      .def_readonly("path_max", &S::path_max)
      .def_readonly("segment_errors", &S::segment_errors)
      .def_readonly("mesh_error", &S::mesh_error, "the largest segment error estimate")
      .def_readonly("mesh_status", &S::mesh_status)
      .def_readonly("mesh_tolerance", &S::mesh_tolerance)
      .def_readonly("mesh_history", &S::mesh_history)
      .def_property_readonly("mesh_segments", [](const S& s) { return s.mesh.segments(); })
      .def_property_readonly("mesh_nodes", [](const S& s) { return s.mesh.total_nodes(); })
      .def_readonly("verification_error", &S::verification_error)
      .def_readonly("verified_objective", &S::verified_objective)
      .def_readonly("objective_error", &S::objective_error)
      .def_readonly("verification_tolerance", &S::verification_tolerance)
      .def_readonly("verified", &S::verified)
      .def_readonly("wall_seconds", &S::wall_seconds)
      .def_property_readonly("final_time", [](const S& s) { return s.phase_end.back(); })
      .def_property_readonly("ok", &S::ok)
      .def_property_readonly("accurate", &S::accurate)
      .def_readonly("added_constraint_violation", &S::added_constraint_violation,
                    "largest distance of the added terms' constraints from their bounds")
      .def_readonly("added_cost", &S::added_cost, "the added endpoint costs' part of objective")
      .def("brief_report", [](const S& s) { return brief_report(s); })
      .def(
          "full_report", [](const S& s) { return full_report(s); },
          "the brief report with residuals and one line per mesh solve")
      .def("__repr__",
           [](const S& s) { return "<fieldguide.CollocationSolution " + one_line(s) + ">"; });
}

void bind_swarm_solution(py::module_& m) {
  py::enum_<SwarmStatus>(m, "SwarmStatus")
      .value("CONVERGED", SwarmStatus::Converged)
      .value("INFEASIBLE", SwarmStatus::Infeasible)
      .value("FAILED", SwarmStatus::Failed);
  py::class_<PsoSummary>(m, "PsoSummary", "What the swarm did.")
      .def_readonly("best_decision", &PsoSummary::best_decision)
      .def_readonly("best_cost", &PsoSummary::best_cost)
      .def_readonly("iterations", &PsoSummary::iterations)
      .def_readonly("evaluations", &PsoSummary::evaluations)
      .def_readonly("failed_evaluations", &PsoSummary::failed_evaluations)
      .def_readonly("termination", &PsoSummary::termination)
      .def_readonly("history_best_cost", &PsoSummary::history_best_cost);
  py::class_<SwarmPolishResult>(
      m, "SwarmPolishResult", "What the polish of the swarm's best did (SwarmSolveOptions.polish).")
      .def_readonly("tried", &SwarmPolishResult::tried)
      .def_readonly("applied", &SwarmPolishResult::applied)
      .def_readonly("objective_before", &SwarmPolishResult::objective_before)
      .def_readonly("structure_before", &SwarmPolishResult::structure_before)
      .def_readonly("message", &SwarmPolishResult::message)
      .def_readonly("decision", &SwarmPolishResult::decision,
                    "the polished decision (SwarmPolish.DECISION, when applied)")
      .def_readonly("flights", &SwarmPolishResult::flights);
  using S = SwarmSolution;
  py::class_<S>(m, "SwarmSolution",
                "The swarm's best decision flown again: structure, trajectory, cost, the "
                "largest constraint violation and a status that counts every constraint.")
      .def_readonly("swarm", &S::swarm)
      .def_property_readonly("structure", [](const S& s) { return s.program.structure; })
      .def_property_readonly("phase_end", [](const S& s) { return s.program.phase_end; })
      .def_property_readonly("parameters", [](const S& s) { return s.program.parameters; })
      .def_property_readonly(
          "trajectory", [](const S& s) -> const Trajectory& { return s.flight.trajectory; },
          internal)
      .def_readonly("objective", &S::objective)
      .def_readonly("terminal_residual", &S::terminal_residual)
      .def_readonly("path_violation", &S::path_violation)
      .def_readonly("worst_violation", &S::worst_violation)
      .def_readonly("violation", &S::violation)
      .def_readonly("status", &S::status)
      .def_readonly("wall_seconds", &S::wall_seconds)
      .def_readonly("polish", &S::polish)
      .def_property_readonly("converged", &S::converged)
      .def("brief_report", [](const S& s) { return brief_report(s); })
      .def("__repr__", [](const S& s) { return "<fieldguide.SwarmSolution " + one_line(s) + ">"; });
}

void bind_guess_free_solution(py::module_& m) {
  py::enum_<CandidateStatus>(m, "CandidateStatus")
      .value("ACCURATE", CandidateStatus::Accurate)
      .value("CONVERGED", CandidateStatus::Converged)
      .value("FAILED", CandidateStatus::Failed)
      .value("NOT_STARTED", CandidateStatus::NotStarted)
      .value("SWARM_REFUSED", CandidateStatus::SwarmRefused);
  using C = GuessFreeCandidate;
  py::class_<C>(m, "GuessFreeCandidate", "One collocation start and its outcome.")
      .def_readonly("start", &C::start)
      .def_readonly("seed", &C::seed)
      .def_readonly("structure", &C::structure)
      .def_readonly("swarm_objective", &C::swarm_objective)
      .def_readonly("status", &C::status)
      .def_readonly("detail", &C::detail)
      .def_readonly("objective", &C::objective)
      .def_readonly("verified", &C::verified)
      .def("__repr__", [](const C& c) {
        return "<GuessFreeCandidate '" + c.start + "': " + to_string(c.status) + ">";
      });
  using S = GuessFreeSolution;
  py::class_<S>(m, "GuessFreeSolution", "The best collocation answer from the swarms' starts.")
      .def_readonly("best", &S::best)
      .def_readonly("start", &S::start, "which candidate won")
      .def_readonly("swarm", &S::swarm, "the winning swarm, or None if the naive start won")
      .def_readonly("handed_off", &S::handed_off)
      .def_readonly("candidates", &S::candidates)
      .def_readonly("swarms", &S::swarms)
      .def("brief_report", [](const S& s) { return brief_report(s); })
      .def("__repr__", [](const S& s) {
        return "<fieldguide.GuessFreeSolution from '" + s.start + "': " + one_line(s.best) + ">";
      });
}

void bind_indirect_solution(py::module_& m) {
  py::enum_<RootStatus>(m, "RootStatus")
      .value("CONVERGED", RootStatus::Converged)
      .value("STEP_TOO_SMALL", RootStatus::StepTooSmall)
      .value("ITERATION_LIMIT", RootStatus::IterationLimit)
      .value("EVALUATION_FAILED", RootStatus::EvaluationFailed);
  using S = IndirectSolution;
  py::class_<S>(m, "IndirectSolution", "An extremal of the two-point boundary value problem.")
      .def_property_readonly("status", [](const S& s) { return s.root.status; })
      .def_property_readonly("residual_norm", [](const S& s) { return s.root.residual_norm; })
      .def_property_readonly("iterations", [](const S& s) { return s.root.iterations; })
      .def_property_readonly(
          "message", [](const S& s) { return s.ok() ? s.root.message : s.failure(); },
          "the root finder's message, or why the extremal is not an answer")
      .def_readonly("costate", &S::costate, "λ(t0)")
      .def_readonly("multipliers", &S::multipliers)
      .def_readonly("final_time", &S::final_time)
      .def_readonly("phase_end", &S::phase_end, "each phase's end time (the last is t_f)")
      .def_readonly("junction_multipliers", &S::junction_multipliers,
                    "each junction's equality multipliers, in order")
      .def_readonly("duration_violation", &S::duration_violation,
                    "how far the phase durations fall outside their bounds (ok needs 0)")
      .def_readonly("constraint_violation", &S::constraint_violation,
                    "how far the extremal breaks a state bound or path constraint (ok needs 0)")
      .def_readonly("violated_constraint", &S::violated_constraint)
      .def("failure", &S::failure, "why ok is false, in words (empty when ok)")
      .def_readonly("objective", &S::objective)
      .def_readonly("terminal_residual", &S::terminal_residual)
      .def_readonly("hamiltonian_drift", &S::hamiltonian_drift)
      .def_readonly("trajectory", &S::trajectory)
      .def_readonly("wall_seconds", &S::wall_seconds)
      .def_property_readonly("ok", &S::ok)
      .def("as_guess", &S::as_guess)
      .def_readonly("tolerance", &S::tolerance, "what the status was judged against: max |F|")
      .def_readonly("segments", &S::segments)
      .def("brief_report", [](const S& s) { return brief_report(s); })
      .def(
          "full_report", [](const S& s) { return full_report(s); },
          "The brief report with max |Psi|, the flights, the segments and the wall time.")
      .def("__repr__",
           [](const S& s) { return "<fieldguide.IndirectSolution " + one_line(s) + ">"; });
}

std::optional<Trajectory> optional_guess(const py::object& guess) {
  if (guess.is_none()) return std::nullopt;
  return guess.cast<Trajectory>();
}

void bind_solve_functions(py::module_& m) {
  m.def(
      "solve_collocation",
      [](const Problem& p, const py::object& guess, const std::optional<CollocationOptions>& o) {
        const std::optional<Trajectory> g = optional_guess(guess);
        const Interruption stop("solve_collocation");
        CollocationOptions options = o.value_or(CollocationOptions{});
        options.nlp.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] { return solve_gauss_collocation(p, g, options); });
      },
      py::arg("problem"), py::arg("guess") = py::none(), py::arg("options") = py::none(),
      "Gauss pseudospectral collocation on IPOPT. Without a guess: a naive start; without "
      "options.nodes the mesh is refined until its error estimate meets "
      "options.refinement.tolerance. Check `accurate` on the result. Ctrl-C stops it "
      "(KeyboardInterrupt) at the next IPOPT iteration.");
  m.def(
      "solve_swarm",
      [](const Problem& p, const std::optional<SwarmSolveOptions>& o) {
        SwarmSolveOptions options = o.value_or(SwarmSolveOptions{});
        const Interruption stop("solve_swarm");
        options.swarm.on_iteration = stop.iteration_hook();
        return run_interruptibly(stop, [&] { return solve_by_swarm(p, options); });
      },
      py::arg("problem"), py::arg("options") = py::none(),
      "The guess-free swarm over the problem's control structures (default options: "
      "swarm_defaults(problem)). Ctrl-C stops it after the swarm iteration in hand.");
  m.def(
      "solve_guess_free",
      [](const Problem& p, const std::optional<GuessFreeOptions>& o) {
        GuessFreeOptions options = o.value_or(GuessFreeOptions{});
        const Interruption stop("solve_guess_free");
        options.swarm.swarm.on_iteration = stop.iteration_hook();
        options.collocation.nlp.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] { return solve_guess_free(p, options); });
      },
      py::arg("problem"), py::arg("options") = py::none(),
      "Swarm, then collocation from the best of each structure (and the naive start); more "
      "swarms while no answer is accurate, up to options.max_restarts. Ctrl-C stops it.");
  m.def(
      "solve_indirect",
      [](const Problem& p, const std::optional<IndirectGuess>& guess,
         const std::optional<IndirectOptions>& o, const std::optional<CollocationOptions>& c) {
        const Interruption stop("solve_indirect");
        IndirectOptions options = o.value_or(IndirectOptions{});
        options.root.on_iteration = stop.iteration_hook();
        // For the costates when no guess is given.
        CollocationOptions collocation = c.value_or(CollocationOptions{});
        collocation.nlp.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] {
          return solve_indirect(p, starting_guess(p, guess, collocation), options);
        });
      },
      py::arg("problem"), py::arg("guess") = py::none(), py::arg("options") = py::none(),
      py::arg("collocation") = py::none(),
      "Indirect shooting on the necessary conditions (needs the problem's optimal_control). "
      "Without a guess: the costates of a collocation solve with `collocation`; for a game, "
      "the max-min swarm's checked saddle point (solve_game_by_swarm). Ctrl-C stops it.");
  m.def("indirect_guess_from", &indirect_guess_from, py::arg("problem"), py::arg("solution"),
        "Shooting unknowns from a trajectory with costates (a collocation solution's).");
}

void bind_semi_direct(py::module_& m) {
  py::enum_<SemiDirectStatus>(m, "SemiDirectStatus")
      .value("SADDLE", SemiDirectStatus::Saddle)
      .value("NOT_A_SADDLE", SemiDirectStatus::NotASaddle)
      .value("COLLOCATION_FAILED", SemiDirectStatus::CollocationFailed)
      .value("START_FAILED", SemiDirectStatus::StartFailed);
  using C = SaddlePointCheck;
  py::class_<C>(m, "SaddlePointCheck", "Both players' best responses against a program.")
      .def_readonly("value", &C::value)
      .def_readonly("minimizer_best", &C::minimizer_best)
      .def_readonly("maximizer_best", &C::maximizer_best)
      .def_readonly("gap", &C::gap, "what either player gains by leaving, relative")
      .def_readonly("tolerance", &C::tolerance)
      .def_readonly("passed", &C::passed)
      .def_readonly("detail", &C::detail)
      .def("brief_report", &C::brief_report)
      .def("__repr__",
           [](const C& c) { return "<fieldguide.SaddlePointCheck " + c.brief_report() + ">"; });
  using S = SemiDirectSolution;
  py::class_<S>(m, "SemiDirectSolution", "A game's saddle point by its semi-direct form.")
      .def_readonly("status", &S::status)
      .def_readonly("detail", &S::detail)
      .def_readonly("value", &S::value, "the game's J (player 0 minimizes it)")
      .def_readonly("start_value", &S::start_value)
      .def_readonly("collocation", &S::collocation, "the form's collocation solution")
      .def_readonly("trajectory", &S::trajectory, "the game's: states, every control, costates")
      .def_readonly("check", &S::check)
      .def_readonly("wall_seconds", &S::wall_seconds)
      .def_property_readonly("ok", &S::ok)
      .def("brief_report", &S::brief_report)
      .def("__repr__", [](const S& s) {
        return std::string("<fieldguide.SemiDirectSolution ") + to_string(s.status) + ">";
      });
  m.def(
      "solve_semi_direct",
      [](const Problem& game, const Problem& form, int direct_player,
         std::optional<CollocationOptions> c) {
        SemiDirectSolveOptions o;
        o.form.direct_player = direct_player;
        if (c) o.collocation = o.check.collocation = *c;
        py::gil_scoped_release release;
        return solve_semi_direct(game, form, o);
      },
      py::arg("game"), py::arg("form"), py::arg("direct_player") = 1,
      py::arg("collocation") = py::none(),
      "The game's saddle point by collocation of `form` (a registry entry's "
      "semi_direct_form(direct_player)), guess-free, checked by both best responses.");
  m.def(
      "check_saddle_point",
      [](const Problem& game, const Trajectory& program, double value, double tolerance) {
        SaddlePointCheckOptions o;
        o.tolerance = tolerance;
        py::gil_scoped_release release;
        return check_saddle_point(game, program, value, o);
      },
      py::arg("game"), py::arg("program"), py::arg("value"), py::arg("tolerance") = 1e-5,
      "Both players' best responses (collocation) against `program`, compared with `value`.");
}

void bind_game_swarm(py::module_& m) {
  py::enum_<GameSwarmStatus>(m, "GameSwarmStatus")
      .value("SADDLE", GameSwarmStatus::Saddle)
      .value("NOT_A_SADDLE", GameSwarmStatus::NotASaddle)
      .value("SHOOTING_FAILED", GameSwarmStatus::ShootingFailed)
      .value("SWARM_FAILED", GameSwarmStatus::SwarmFailed);
  using S = GameSwarmSolution;
  py::class_<S>(m, "GameSwarmSolution", "A game's saddle point from the max-min swarm.")
      .def_readonly("status", &S::status)
      .def_readonly("detail", &S::detail)
      .def_readonly("searched_player", &S::searched_player)
      .def_readonly("swarm", &S::swarm, "best_cost: the game's J, negated when player 1 searched")
      .def_readonly("responses", &S::responses)
      .def_readonly("rescored_responses", &S::rescored_responses,
                    "particles answered a second time, from collocation's naive start")
      .def_readonly("failed_responses", &S::failed_responses)
      .def_readonly("horizon", &S::horizon, "the searched player's spline horizon")
      .def_readonly("swarm_value", &S::swarm_value,
                    "the best program's J against its refined best response")
      .def_readonly("swarm_value_accurate", &S::swarm_value_accurate)
      .def_readonly("swarm_trajectory", &S::swarm_trajectory,
                    "the best program and its response, with the response's costates")
      .def_readonly("shooting", &S::shooting, "indirect shooting from swarm_trajectory")
      .def_readonly("value", &S::value, "the shot extremal's J (player 0 minimizes it)")
      .def_readonly("check", &S::check)
      .def_readonly("wall_seconds", &S::wall_seconds)
      .def_property_readonly("ok", &S::ok)
      .def("brief_report", &S::brief_report)
      .def("__repr__", [](const S& s) {
        return std::string("<fieldguide.GameSwarmSolution ") + to_string(s.status) + ">";
      });
  m.def(
      "solve_game_by_swarm",
      [](const Problem& game, int searched_player, int swarm_size, int iterations,
         std::uint64_t seed, int coefficients, int degree) {
        GameSwarmOptions o;
        o.searched_player = searched_player;
        o.swarm.swarm_size = swarm_size;
        o.swarm.iterations = iterations;
        o.swarm.seed = seed;
        o.coefficients = coefficients;
        o.degree = degree;
        const Interruption stop("solve_game_by_swarm");
        o.swarm.on_iteration = stop.iteration_hook();
        o.collocation.nlp.stop_requested = stop.nlp_hook();
        o.check.collocation.nlp.stop_requested = stop.nlp_hook();
        return run_interruptibly(stop, [&] { return solve_game_by_swarm(game, o); });
      },
      py::arg("game"), py::arg("searched_player") = 1,
      py::arg("swarm_size") = GameSwarmOptions::default_swarm().swarm_size,
      py::arg("iterations") = GameSwarmOptions::default_swarm().iterations, py::arg("seed") = 1,
      py::arg("coefficients") = GameSwarmOptions{}.coefficients,
      py::arg("degree") = GameSwarmOptions{}.degree,
      "A game's saddle point from its bounds alone: a swarm over one player's B-spline program, "
      "each particle scored by the other's best response (collocation), then indirect shooting "
      "from the best one's costates, checked by both best responses. Each particle costs a "
      "mesh-refined collocation solve or two. Ctrl-C stops it.");
}

void bind_game_functions(py::module_& m) {
  m.def("best_response_problem", &best_response_problem, py::arg("game"), py::arg("player"),
        py::arg("program"),
        "The optimal control problem of `player` (0 minimizes, 1 maximizes) against the other "
        "player's controls frozen to `program`: a check of a saddle point by any solver.");
  m.def("player_trajectory", &player_trajectory, py::arg("game"), py::arg("player"),
        py::arg("solution"), "`solution` with only `player`'s controls: a best response's guess.");
}

}  // namespace

void bind_solvers(py::module_& m) {
  bind_nlp_summary(m);
  bind_collocation_solution(m);
  bind_swarm_solution(m);
  bind_guess_free_solution(m);
  bind_indirect_solution(m);
  bind_solve_functions(m);
  bind_game_functions(m);
  bind_semi_direct(m);
  bind_game_swarm(m);
}

}  // namespace fieldguide::python
