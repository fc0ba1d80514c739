"""Kriging against the DACE toolbox's own outputs (tests/data/dace) and
against the C++ command line, plus the numpy conventions of a predictor."""

import json
import os
import subprocess

import numpy as np
import pytest

import fieldguide as fg

CONFIGS = [("poly1_exp", 1, "exponential"), ("poly1_gauss", 1, "gaussian"), ("poly0_gauss", 0, "gaussian")]


def load(data_dir, name):
    return np.loadtxt(os.path.join(data_dir, "dace", name), delimiter=",", ndmin=2)


@pytest.fixture(scope="module")
def dace(data_dir):
    with open(os.path.join(data_dir, "dace", "dace_octave.json")) as f:
        ref = {c["name"]: c for c in json.load(f)["configs"]}
    return load(data_dir, "S.csv"), load(data_dir, "Y.csv")[:, 0], ref


@pytest.mark.parametrize("name,regression,correlation", CONFIGS)
def test_fit_and_predict_equal_dace(dace, data_dir, name, regression, correlation):
    S, Y, ref = dace
    model = fg.KrigingModel(regression=regression, correlation=correlation, theta0=0.5, bounds=(1e-3, 10.0))
    assert model.fit(S, Y) is model
    np.testing.assert_allclose(model.theta_, ref[name]["theta"], rtol=1e-6)
    assert model.fit_summary_["psi"] == pytest.approx(ref[name]["psi"], rel=1e-10)
    assert model.fit_summary_["evaluations"] == ref[name]["nv"]
    X = load(data_dir, "Xnovel.csv")
    y, mse = model.predict(X, return_mse=True)
    assert y.shape == (X.shape[0],) and mse.shape == (X.shape[0],)
    np.testing.assert_allclose(y, load(data_dir, f"{name}_pred_novel.csv")[:, 0], rtol=0, atol=1e-8)
    E = load(data_dir, f"{name}_mse_novel.csv")[:, 0]
    np.testing.assert_allclose(mse[::20], E[::20], rtol=1e-8, atol=1e-14)


def test_the_same_model_as_the_command_line_to_1e_12(dace, cli, tmp_path):
    S, Y, _ = dace
    S, Y = S[:300], Y[:300]
    csv = tmp_path / "data.csv"
    np.savetxt(csv, np.column_stack([S, Y]), delimiter=",", header="a,b,c,d,e,y", comments="", fmt="%.17g")
    subprocess.run([cli, "fit", str(csv), "--out", str(tmp_path / "m.json")], check=True, capture_output=True)
    theirs = fg.KrigingModel.load(str(tmp_path / "m.json"))
    ours = fg.KrigingModel().fit(S, Y)
    np.testing.assert_array_equal(ours.theta_, theirs.theta_)
    X = S[:50] + 0.01
    np.testing.assert_allclose(ours.predict(X), theirs.predict(X), rtol=0, atol=1e-12)


def test_single_points_batches_and_gradients():
    rng = np.random.default_rng(1)
    X = rng.uniform(-1, 1, (40, 2))
    Y = np.column_stack([np.sin(X[:, 0]) + X[:, 1] ** 2, np.cos(X[:, 1])])
    m = fg.KrigingModel(correlation=fg.Correlation.GAUSSIAN).fit(X, Y)
    one = m.predict(X[3])
    assert one.shape == (2,)
    np.testing.assert_allclose(one, Y[3], atol=1e-6)  # an interpolator at its sites
    batch = m.predict(X)
    assert batch.shape == (40, 2)
    np.testing.assert_array_equal(batch[3], one)
    y, g = m.predict(X[:5], return_gradient=True)
    assert g.shape == (5, 2, 2)
    # θ is small here, so R is ill conditioned and predictions carry ~1e-10
    # of rounding: a step of 1e-3 keeps the difference quotient above it.
    h = 1e-3
    fd = (m.predict(X[0] + [h, 0]) - m.predict(X[0] - [h, 0])) / (2 * h)
    np.testing.assert_allclose(g[0][:, 0], fd, rtol=1e-5, atol=1e-6)


def test_non_contiguous_and_integer_inputs_give_the_same_answer():
    rng = np.random.default_rng(2)
    X = rng.uniform(0, 10, (30, 3))
    Y = X.sum(axis=1) + np.sin(X[:, 0])
    m = fg.KrigingModel().fit(X, Y)
    F = np.asfortranarray(X)
    wide = np.zeros((30, 6))
    wide[:, ::2] = X
    np.testing.assert_array_equal(m.predict(F), m.predict(X))
    np.testing.assert_array_equal(m.predict(wide[:, ::2]), m.predict(X))
    np.testing.assert_array_equal(m.predict(np.array([[1, 2, 3]])), m.predict(np.array([[1.0, 2.0, 3.0]])))


def test_save_and_load_round_trip(tmp_path):
    X = np.linspace(0, 1, 12)[:, None]
    m = fg.KrigingModel().fit(X, np.sin(6 * X[:, 0]))
    path = tmp_path / "model.json"
    m.save(str(path))
    back = fg.KrigingModel.load(str(path))
    np.testing.assert_array_equal(back.predict(X), m.predict(X))
    assert "fitted" in repr(back)


def test_bad_data_is_a_value_error_with_a_hint():
    X = np.array([[0.0], [1.0], [np.nan]])
    with pytest.raises(ValueError, match="hint"):
        fg.KrigingModel().fit(X, [0.0, 1.0, 2.0])
    with pytest.raises(ValueError):
        fg.KrigingModel().fit(np.zeros((3, 1)), [0.0, 1.0, 2.0])  # duplicate sites
    with pytest.raises(ValueError):
        fg.KrigingModel().fit(np.zeros((3, 2)), np.zeros(4))  # sizes disagree


def test_wrong_types_and_shapes_are_refused_without_a_crash():
    m = fg.KrigingModel().fit(np.linspace(0, 1, 8)[:, None], np.linspace(0, 1, 8) ** 2)
    with pytest.raises(TypeError):
        m.predict("0.5")
    with pytest.raises(TypeError):
        m.predict(np.array(["a", "b"]))
    with pytest.raises(ValueError, match="features"):
        m.predict(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="features"):
        m.predict(np.zeros((2, 2, 2)))
    assert np.isnan(m.predict(np.array([np.nan]))).all()
    with pytest.raises(ValueError, match="not fitted"):
        fg.KrigingModel().predict(np.zeros((1, 1)))
    with pytest.raises(ValueError):
        fg.KrigingModel(correlation="no-such-model")


def test_latin_hypercube_is_latin_and_scaled():
    X = fg.latin_hypercube(10, 3, seed=4)
    assert X.shape == (10, 3)
    for k in range(3):
        assert sorted(np.floor(X[:, k] * 10).astype(int)) == list(range(10))
    np.testing.assert_array_equal(X, fg.latin_hypercube(10, 3, seed=4))
    assert not np.array_equal(X, fg.latin_hypercube(10, 3, seed=5))
    B = fg.latin_hypercube(10, 3, seed=4, box=[[0, 1], [10, 20], [-1, 1]])
    np.testing.assert_allclose(B[:, 1], 10 + 10 * X[:, 1])
    better = fg.latin_hypercube(10, 3, seed=4, exchange_sweeps=5)
    assert fg.min_distance(better) >= fg.min_distance(X)
    with pytest.raises(ValueError):
        fg.latin_hypercube(0, 3)


def test_ctrl_c_stops_a_kriging_fit(dace):
    # The 1400-site fit takes about a second; Ctrl-C 0.2 s into it stops the
    # θ search before its next ψ evaluation. Had the fit run to its end, the
    # pending signal would raise a KeyboardInterrupt without this message.
    import os
    import signal
    import threading

    S, Y, _ = dace
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt, match="KrigingModel.fit stopped by Ctrl-C"):
        fg.KrigingModel(correlation="exponential").fit(S, Y)
    timer.join()
