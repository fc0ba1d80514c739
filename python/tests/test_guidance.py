"""The feedback pipeline on §5.2's orbit insertion: a small field, a law,
closed-loop flights, a Monte Carlo evaluation, Ctrl-C and resume."""

import os
import signal

import numpy as np
import pytest

import fieldguide as fg


@pytest.fixture(scope="module")
def insertion():
    return fg.problem("orbit-insertion")


@pytest.fixture(scope="module")
def field(insertion):
    # The dissertation's 21 extremals of 30 sites (its recipe; the problem has only its box).
    return fg.generate_field(insertion, fg.field_options(fg.field_recipe("orbit-insertion")))


@pytest.fixture(scope="module")
def selection(insertion, field):
    return fg.select_law(insertion, field, fg.selection_options(fg.law_recipe("orbit-insertion")))


def test_a_field_reports_every_extremal(insertion, field):
    assert len(field) == 21 and field.problem == "orbit-insertion" and field.failed == 0
    assert [e.index for e in field.extremals] == list(range(21))
    assert all(e.status == fg.ExtremalStatus.SOLVED for e in field.extremals)
    assert all(len(e.trajectory) == 30 for e in field.extremals)  # the dissertation's 30 sites
    assert all(e.trajectory.costate is not None for e in field.extremals)
    assert field.brief_report().startswith("Field of extremals: 21 of 21 solved by Gauss collocation")


# Table 5.1's initial states; the dissertation's flights end within 4.3e-4.
TABLE_5_1 = [[0.1265, 0.0906, 0, 0], [0.1094, 0.0278, 0, 0], [0.1941, 0.0485, 0, 0], [0.0763, 0.0766, 0, 0]]


@pytest.mark.parametrize("x0", TABLE_5_1)
def test_the_chosen_law_meets_table_5_1(insertion, selection, x0):
    assert selection.met and selection.status == fg.LawSelectionStatus.MET
    assert selection.best_score <= selection.target == 1e-3
    flight = fg.fly_closed_loop(insertion, selection.law, x0)
    assert flight.integrated and flight.reached
    assert flight.miss <= 1e-3
    assert len(flight.trajectory) > 2


def test_the_selection_reports_its_verdict_and_every_candidate(selection):
    report = selection.full_report()
    assert report.startswith("Feedback law: target met (score ")
    assert report.count("  candidate   ") == len(selection.candidates)
    assert "target met" in repr(selection)


def test_a_law_recipe_is_the_sources_table_and_bad_values_are_refused():
    recipe = fg.law_recipe("orbit-insertion")  # Table 5.3
    assert recipe.inputs == ["Y", "U", "V"] and recipe.responses == ["beta", "t_go"]
    assert recipe.correlation == fg.Correlation.SPLINE and recipe.regression == 2
    assert recipe.published_theta == [3.85e-4, 0.0303, 0.0081]
    options = fg.selection_options(recipe)
    assert options.published_theta == recipe.published_theta
    assert options.law.kriging.regression == 2 and options.law.responses == ["beta", "t_go"]
    assert fg.law_recipe("brachistochrone").published_theta == []  # a classic problem: the default
    field = fg.field_recipe("orbit-transfer")  # §5.3: 21 extremals of 52 sites by shooting
    assert (field.extremals, field.sites_per_extremal) == (21, 52)
    assert field.method == fg.ExtremalMethod.INDIRECT and field.margin == 0.2
    assert fg.field_options(field).sites_per_extremal == 52
    with pytest.raises(ValueError, match="sites_per_extremal must be 0"):
        fg.field_options(fg.FieldRecipe(sites_per_extremal=2))
    with pytest.raises(ValueError, match="regression must be 0, 1 or 2"):
        fg.law_options(fg.LawRecipe(regression=3))
    with pytest.raises(ValueError, match="unknown problem id"):
        fg.law_recipe("no-such-problem")


def test_a_law_file_round_trips_and_exports_to_c(insertion, selection, tmp_path):
    law = selection.law
    centre = insertion.initial_state_from([(b.lower + b.upper) / 2 for b in insertion.info.box])
    u, t_go = law.evaluate(0.0, centre)
    assert len(u) == insertion.sizes.controls and law.has_time_to_go and t_go > 0
    path = tmp_path / "law.json"
    law.save(str(path))
    back = fg.FeedbackLaw.from_json(insertion, path.read_text())
    assert back.evaluate(0.0, centre) == law.evaluate(0.0, centre)
    header, source = fg.export_law_c(law)
    assert "law_orbit_insertion_evaluate" in header and "law_orbit_insertion_evaluate" in source


def test_a_monte_carlo_evaluation_counts_what_it_reached(insertion, field, selection):
    ev = fg.evaluate_law(insertion, selection.law, fg.LawEvaluationOptions(trials=5, seed=2), field=field)
    assert ev.trials == 5 and ev.reached == 5 and ev.all_reached
    assert ev.worst_miss <= 1e-3 and ev.worst_cost_gap < 1e-2
    assert "flights" in ev.brief_report()
    starts = fg.random_starts(insertion, 3, 2)
    assert len(starts) == 3 and all(len(s) == insertion.sizes.states for s in starts)


def test_a_journal_gives_the_same_evaluation_without_flying_again(insertion, field, selection, tmp_path):
    options = fg.LawEvaluationOptions(trials=3, seed=4, journal=str(tmp_path / "mc.jsonl"))
    first = fg.evaluate_law(insertion, selection.law, options, field=field)
    again = fg.evaluate_law(insertion, selection.law, options, field=field)
    assert first.resumed == 0 and again.resumed == 3
    assert (again.reached, again.worst_miss, again.median_cost_gap) == (
        first.reached, first.worst_miss, first.median_cost_gap)
    other = fg.LawEvaluationOptions(trials=3, seed=5, journal=options.journal)
    with pytest.raises(ValueError, match="another evaluation"):
        fg.evaluate_law(insertion, selection.law, other, field=field)


def test_ctrl_c_stops_a_field_and_the_same_call_resumes_it(insertion, tmp_path):
    path = str(tmp_path / "field.jsonl")
    options = fg.FieldOptions(extremals=6, path=path)
    seen = []

    def interrupt_after_two(done, total, extremal):
        seen.append(extremal.index)
        if len(seen) == 2:
            os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C delivers

    with pytest.raises(KeyboardInterrupt):
        fg.generate_field(insertion, options, progress=interrupt_after_two)
    assert len(seen) == 2
    resumed = fg.generate_field(insertion, options)
    assert resumed.resumed == 2
    assert len(resumed) == 6 and resumed.failed == 0
    assert len(fg.read_field(path)) == 6


def test_an_error_in_the_progress_callback_reaches_the_caller(insertion, tmp_path):
    def broken(done, total, extremal):
        raise ZeroDivisionError("in the callback")

    with pytest.raises(ZeroDivisionError, match="in the callback"):
        fg.generate_field(insertion, fg.FieldOptions(extremals=2), progress=broken)


def test_bang_bang_laws_read_the_switching_functions_or_the_switch_times():
    # A kriging law of the two-link arm can predict dH/du of both torques
    # (from the extremals' costates) and t_go, the controls following the
    # sign; the arm's own recipe predicts the time to each switch instead.
    arm = fg.problem("two-link-arm")
    field = fg.generate_field(arm, fg.field_options(fg.field_recipe("two-link-arm")))
    recipe = fg.LawRecipe()
    recipe.responses = ["switching_u1", "switching_u2", "t_go"]
    law = fg.FeedbackLaw.fit(arm, field, fg.law_options(recipe))
    assert law.form == fg.LawForm.KRIGING
    assert law.response_kinds == [fg.LawResponse.SWITCHING, fg.LawResponse.SWITCHING,
                                  fg.LawResponse.TIME_TO_GO]
    assert law.switching_layers[0] > 0 and law.switching_layers[2] == 0
    u, t_go = law.evaluate(0.0, [0.0, 0.0, 0.5, 0.0])
    assert u == [1.0, 1.0]  # both torques start at their upper bound (Table 3.9)
    assert 2.9 < t_go < 3.1  # the nominal's minimum time is 2.982

    arcs = fg.FeedbackLaw.fit(arm, field, fg.law_options(fg.law_recipe("two-link-arm")))
    assert arcs.form == fg.LawForm.SWITCH_TIMES
    assert arcs.responses == ["t_go"]
    # Table 3.9's structure: u2 switches, then u1, then u2 again.
    assert arcs.arc_controls == [[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]]
    u, t_go = arcs.evaluate(0.0, [0.0, 0.0, 0.5, 0.0], arc=1)
    assert u == [1.0, -1.0]
    # The nominal's first switch (u2) comes at 0.94314 of its 2.98228.
    assert abs(arcs.time_to_switch(0.0, [0.0, 0.0, 0.5, 0.0], arc=0) - 0.94314) < 1e-3
    with pytest.raises(ValueError, match="arc 4 does not exist"):
        arcs.evaluate(0.0, [0.0, 0.0, 0.5, 0.0], arc=4)
