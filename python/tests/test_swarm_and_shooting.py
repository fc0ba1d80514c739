import pytest

import fieldguide as fg


def test_the_swarm_is_reproducible_and_matches_the_command_line(run_cli):
    p = fg.problem("max-energy-orbit")
    o = fg.swarm_defaults(p)
    o.swarm.swarm_size, o.swarm.iterations, o.swarm.seed = 20, 20, 3
    a = fg.solve_swarm(p, o)
    b = fg.solve_swarm(p, o)
    assert a.objective == b.objective and a.swarm.best_decision == b.swarm.best_decision
    assert a.status in (fg.SwarmStatus.CONVERGED, fg.SwarmStatus.INFEASIBLE)
    assert a.converged == (a.status == fg.SwarmStatus.CONVERGED)
    assert a.trajectory.x.shape[1] == p.sizes.states
    j = run_cli("solve", "max-energy-orbit", "--method", "pso", "--swarm", "20",
                "--iterations", "20", "--seed", "3")
    assert j["objective_minimized"] == a.objective


def test_the_decision_polish_moves_the_answer_and_matches_the_command_line(run_cli):
    # The same small swarm, its best decision polished with its spline degree
    # held: the polished decision differs from the swarm's, meets the
    # terminal conditions, and the command line reports the same answer.
    p = fg.problem("solar-sail")
    o = fg.swarm_defaults(p)
    o.swarm.swarm_size, o.swarm.iterations, o.swarm.seed = 20, 20, 3
    o.polish = fg.SwarmPolish.DECISION
    s = fg.solve_swarm(p, o)
    assert s.polish.applied, s.polish.message
    assert len(s.polish.decision) == len(s.swarm.best_decision)
    assert s.polish.decision != s.swarm.best_decision
    assert max(abs(v) for v in s.terminal_residual) < 1e-6
    j = run_cli("solve", "solar-sail", "--method", "pso", "--swarm", "20",
                "--iterations", "20", "--seed", "3", "--polish", "decision")
    assert j["polish"]["applied"] and j["objective_minimized"] == s.objective


def test_the_swarm_never_calls_a_broken_state_constraint_converged():
    # Bryson–Denham with x <= 1/9: 10 particles for 5 iterations (seed 1)
    # break the bound, and the answer must say so.
    p = fg.problem("bryson-denham")
    o = fg.swarm_defaults(p)
    o.swarm.swarm_size, o.swarm.iterations = 10, 5
    s = fg.solve_swarm(p, o)
    assert s.status == fg.SwarmStatus.INFEASIBLE and not s.converged
    assert s.violation and s.worst_violation > o.feasibility_tolerance
    assert "x - 1/9" in s.violation
    assert "warning" in s.brief_report()


def test_guess_free_finds_the_brachistochrone_from_bounds_alone():
    p = fg.problem("brachistochrone")
    o = fg.GuessFreeOptions(swarm=fg.swarm_defaults(p), restarts=1, max_restarts=2)
    o.swarm.swarm.swarm_size, o.swarm.swarm.iterations = 20, 30
    s = fg.solve_guess_free(p, o)
    assert s.best.accurate
    assert s.best.objective == pytest.approx(0.8164699, rel=1e-6)
    assert s.candidates and all(isinstance(c.status, fg.CandidateStatus) for c in s.candidates)
    assert "Guess-free" in s.brief_report()


def test_indirect_shooting_agrees_with_collocation():
    p = fg.problem("max-energy-orbit")
    c = fg.solve_collocation(p)
    assert c.accurate
    s = fg.solve_indirect(p, fg.indirect_guess_from(p, c.trajectory))
    assert s.ok and s.status == fg.RootStatus.CONVERGED
    assert s.objective == pytest.approx(c.objective, rel=1e-6)
    assert s.trajectory.costate is not None
    # One phase: its end is t_f, no junction, the duration within its bounds.
    assert s.phase_end == [s.final_time] and s.junction_multipliers == []
    assert s.duration_violation == 0.0
    assert s.as_guess().phase_end == [s.final_time]
    assert "Indirect shooting: converged" in s.brief_report()
    assert s.tolerance == 1e-10 and "against 1e-10" in s.brief_report()
    assert s.full_report().startswith(s.brief_report()) and "max |Psi|" in s.full_report()


def test_indirect_shooting_of_a_problem_without_u_star_is_a_value_error():
    p = fg.problem("brachistochrone")
    assert not p.has_optimal_control
    with pytest.raises(ValueError, match="optimal_control"):
        fg.solve_indirect(p, fg.IndirectGuess())


def test_a_games_saddle_point_is_each_players_best_response():
    # §5.6's orbital pursuit-evasion game: shooting on the saddle-point
    # conditions, then each player's best response by collocation against the
    # other's frozen program must capture at the same time.
    game = fg.problem("orbital-pursuit")
    assert game.is_game
    s = fg.solve_indirect(
        game, fg.field_recipe("orbital-pursuit").shooting_guess, fg.IndirectOptions(output_points=2001)
    )
    assert s.ok and max(abs(v) for v in s.terminal_residual) < 1e-9
    for player in (0, 1):
        response = fg.best_response_problem(game, player, s.trajectory)
        c = fg.solve_collocation(response, fg.player_trajectory(game, player, s.trajectory),
                                 fg.CollocationOptions(nodes=[30]))
        assert c.ok
        assert c.final_time == pytest.approx(s.final_time, abs=1e-6)


def test_a_game_by_its_derived_semi_direct_form_is_checked_by_both_best_responses():
    # §5.5: guess-free, the same saddle point as shooting from the stated guess.
    entry = next(e for e in fg.builtin_problems().entries() if e.id == "ballistic-pursuit")
    assert entry.has_semi_direct
    game = fg.problem("ballistic-pursuit")
    s = fg.solve_semi_direct(game, entry.semi_direct_form())
    assert s.ok and s.status == fg.SemiDirectStatus.SADDLE
    assert s.check.passed and s.check.gap <= s.check.tolerance
    shot = fg.solve_indirect(game, fg.field_recipe("ballistic-pursuit").shooting_guess)
    assert s.value == pytest.approx(shot.final_time, abs=1e-6)
    check = fg.check_saddle_point(game, s.trajectory, s.value)
    assert check.passed and check.minimizer_best == pytest.approx(s.value, abs=1e-6)
    with pytest.raises(ValueError, match="no semi-direct form"):
        next(e for e in fg.builtin_problems().entries() if e.id == "solar-sail").semi_direct_form()


def test_a_game_from_its_bounds_by_the_max_min_swarm_reaches_the_indirect_saddle_point():
    # §5.5 guess-free: a swarm over the evader's program, each particle scored
    # by the pursuer's best response, then shooting from the best one's costates.
    game = fg.problem("ballistic-pursuit")
    s = fg.solve_game_by_swarm(game, swarm_size=8, iterations=10, seed=3)
    assert s.ok and s.status == fg.GameSwarmStatus.SADDLE, s.brief_report()
    shot = fg.solve_indirect(game, fg.field_recipe("ballistic-pursuit").shooting_guess)
    assert s.value == pytest.approx(shot.final_time, abs=1e-8)
    assert s.check.passed and s.check.gap <= s.check.tolerance
    assert s.swarm_value_accurate and s.swarm_value <= shot.final_time + 1e-6
    assert "Max-min swarm: saddle point" in s.brief_report()
    with pytest.raises(ValueError, match="is not a game"):
        fg.solve_game_by_swarm(fg.problem("max-energy-orbit"))


def _interrupt_after(seconds):
    import os
    import signal
    import threading

    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))  # what Ctrl-C sends
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_collocation_solve():
    # The hang glider takes about 20 s here; Ctrl-C after 0.5 s must stop it
    # at the next IPOPT iteration. Had the solve run to its end, the pending
    # signal would raise a KeyboardInterrupt without this message.
    p = fg.problem("hang-glider")
    timer = _interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt, match="solve_collocation stopped by Ctrl-C"):
        fg.solve_collocation(p)
    timer.join()


def test_ctrl_c_stops_a_long_swarm():
    p = fg.problem("max-energy-orbit")
    o = fg.swarm_defaults(p)
    o.swarm.swarm_size, o.swarm.iterations = 200, 100000
    timer = _interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt, match="solve_swarm stopped by Ctrl-C"):
        fg.solve_swarm(p, o)
    timer.join()
