import math

import numpy as np
import pytest

import fieldguide as fg


def test_the_registry_lists_the_dissertations_and_the_classic_problems():
    entries = fg.problems()
    groups = {e.group for e in entries}
    assert groups == {"seed", "classic"}
    ids = [e.id for e in entries]
    assert len(ids) == len(set(ids))
    assert "brachistochrone" in ids and "orbit-insertion" in ids
    assert "brachistochrone" in fg.builtin_problems()
    assert len(fg.builtin_problems()) == len(entries)


def test_a_problem_states_its_names_phases_and_bounds():
    p = fg.problem("brachistochrone")
    info = p.info
    assert p.id == "brachistochrone" == info.id
    assert info.state_names == ["x", "y", "v"]
    assert info.control_names == ["theta"]
    assert p.sizes.states == 3 and p.sizes.controls == 1 and p.sizes.terminal == 2
    (phase,) = info.phases
    assert phase.duration == fg.Interval(0.1, 2.0)
    assert tuple(phase.control_bounds[0]) == (0.0, math.pi)
    assert info.initial_state == [0.0, 0.0, 0.0]
    assert not p.is_game and not p.is_static
    assert "brachistochrone" in repr(p)


def test_the_uncertainty_box_maps_to_initial_states():
    p = fg.problem("orbit-insertion")
    box = p.info.box
    assert len(box) == p.sizes.states
    centre = [(b.lower + b.upper) / 2 for b in box]
    np.testing.assert_allclose(p.initial_state_from(centre), centre)


def test_an_unknown_problem_is_a_value_error_listing_the_known_ones():
    with pytest.raises(ValueError) as e:
        fg.problem("no-such-problem")
    assert "brachistochrone" in str(e.value)


def test_a_variant_the_problem_does_not_take_is_refused():
    with pytest.raises(ValueError, match="brachistochrone"):
        fg.problem("brachistochrone", dimension=3)


def test_a_game_says_so():
    assert fg.problem("orbital-pursuit").is_game
