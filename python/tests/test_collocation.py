import math
import threading

import numpy as np
import pytest

import fieldguide as fg


def cycloid_time(x=2.0, y=2.0, g=10.0):
    """t_f of the brachistochrone from rest at the origin to (x, y), y down."""
    phi = 2.0
    for _ in range(60):
        f = phi - math.sin(phi) - (x / y) * (1 - math.cos(phi))
        phi -= f / (1 - math.cos(phi) - (x / y) * math.sin(phi))
    return phi * math.sqrt(y / (1 - math.cos(phi)) / g)


@pytest.fixture(scope="module")
def brachistochrone():
    p = fg.problem("brachistochrone")
    return p, fg.solve_collocation(p)


def test_refined_collocation_finds_the_cycloid(brachistochrone):
    _, s = brachistochrone
    assert s.ok and s.accurate and s.verified
    assert s.mesh_status == fg.MeshStatus.CONVERGED
    assert s.mesh_error <= s.mesh_tolerance == 1e-6
    assert s.objective == pytest.approx(cycloid_time(), rel=1e-7)
    assert s.final_time == pytest.approx(cycloid_time(), rel=1e-7)
    assert "accurate" in s.brief_report() and "warning" not in s.brief_report()
    full = s.full_report()
    assert "max |Psi|" in full and full.count(" IPOPT iterations ") == len(s.mesh_history)
    assert s.added_constraint_violation == 0.0 and s.added_cost == 0.0


def test_a_problem_in_si_units_is_rescaled_and_one_of_order_one_is_not(brachistochrone):
    _, s = brachistochrone
    assert s.nlp.scaling == fg.NlpScaling.GRADIENT_BASED  # already of order one
    glider = fg.solve_collocation(fg.problem("hang-glider"))  # COPS's glider, in metres
    assert glider.nlp.scaling == fg.NlpScaling.AUTOMATIC
    assert glider.ok and glider.accurate
    assert -glider.objective == pytest.approx(1248.03, rel=5e-6)  # COPS 3.0's range


def test_the_trajectory_is_numpy_without_copies(brachistochrone):
    _, s = brachistochrone
    tr = s.trajectory
    n = len(tr)
    assert tr.t.shape == (n,) and tr.x.shape == (n, 3) and tr.u.shape == (n, 1)
    assert tr.costate.shape == (n, 3)
    assert not tr.x.flags.writeable and tr.x.base is not None
    assert tr.t[0] == 0.0 and tr.t[-1] == pytest.approx(s.final_time)
    np.testing.assert_allclose(tr.x[-1, :2], [2.0, 2.0], atol=1e-8)
    np.testing.assert_allclose(tr.state_at(tr.t[5]), tr.x[5])
    x = tr.x
    del s, tr  # the view keeps its data alive
    assert np.isfinite(x).all()


def test_a_coarse_fixed_mesh_says_it_is_fixed():
    # The hypersensitive boundary layers on 20 nodes: the NLP converges, the
    # re-flight does not agree, and the answer must not read as accurate.
    s = fg.solve_collocation(fg.problem("hypersensitive"), options=fg.CollocationOptions(nodes=[20]))
    assert s.mesh_status == fg.MeshStatus.FIXED
    assert s.ok and not s.verified
    assert not s.accurate and "warning" in s.brief_report()


def test_the_same_solve_as_the_command_line_bit_for_bit(brachistochrone, run_cli):
    p, s = brachistochrone
    j = run_cli("solve", "brachistochrone", "--method", "gpm")
    assert j["objective_minimized"] == s.objective
    assert j["mesh"]["max_error"] == s.mesh_error
    assert j["mesh"]["nodes"] == s.mesh_nodes
    assert j["accurate"] is True


def test_a_guess_from_arrays_starts_collocation(brachistochrone):
    p, s = brachistochrone
    tr = s.trajectory
    guess = fg.Trajectory(tr.t, tr.x, tr.u, tr.state_names, tr.control_names)
    again = fg.solve_collocation(p, guess)
    assert again.accurate
    assert again.objective == pytest.approx(s.objective, rel=1e-9)


def test_solves_release_the_gil():
    p = fg.problem("goddard-rocket")  # about 0.4 s of IPOPT
    during = []
    running = threading.Event()
    stop = threading.Event()

    def count():
        while not stop.is_set():
            if running.is_set():
                during.append(1)
            stop.wait(0.001)

    t = threading.Thread(target=count)
    t.start()
    running.set()
    s = fg.solve_collocation(p)
    running.clear()
    stop.set()
    t.join()
    assert s.accurate
    # Holding the GIL, the solve would let the other thread tick once at most.
    assert s.wall_seconds > 0.1
    assert len(during) > 20


def test_a_guess_of_the_wrong_shape_is_refused():
    with pytest.raises(ValueError, match="rows"):
        fg.Trajectory([0.0, 1.0], np.zeros((3, 3)), np.zeros((2, 1)), ["x", "y", "v"], ["theta"])


def test_results_convert_to_json(brachistochrone):
    import json

    _, s = brachistochrone
    d = json.loads(s.to_json())
    assert d["objective"] == s.objective
    assert d["mesh_status"] == "converged" and d["accurate"] is True
    assert d["trajectory"]["state_names"] == ["x", "y", "v"]
    assert len(d["trajectory"]["t"]) == len(s.trajectory)
    assert d["nlp"]["status"] == "converged"


def test_the_type_stub_names_every_public_call():
    import ast
    import os

    import fieldguide._fieldguide as ext

    stub = os.path.join(os.path.dirname(ext.__file__), "_fieldguide.pyi")
    tree = ast.parse(open(stub).read())
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(ext) if not n.startswith("_")}
    assert public - names == set()


def test_the_fitted_start_is_the_default_and_beats_the_plain_line(brachistochrone):
    p, fitted = brachistochrone
    assert fg.CollocationOptions().naive_start == fg.NaiveStart.FITTED
    assert fg.MeshRefinementOptions().merge_margin == 0.01
    plain = fg.CollocationOptions(naive_start=fg.NaiveStart.INTERPOLATED)
    line = fg.solve_collocation(p, options=plain)
    assert line.accurate and fitted.accurate
    assert line.objective == pytest.approx(fitted.objective, rel=1e-8)
    # The line holds the free final speed at 0 and the wire horizontal.
    its = lambda s: sum(m.nlp_iterations for m in s.mesh_history)
    assert its(fitted) < its(line)
