#!/usr/bin/python3
"""Kriging peers on the DACE oracle data (1400 x 5), beside fieldguide in one run.

Fits the linear-trend exponential-correlation model (DACE's poly1_exp) with
  * fieldguide  (`fieldguide fit`, DACE's boxmin, theta0 0.5, bounds [1e-3, 10])
  * scikit-learn GaussianProcessRegressor (constant mean, Matern nu=1/2 = exponential
    kernel with one length scale per input, normalized inputs and outputs, L-BFGS-B)
  * OpenTURNS KrigingAlgorithm (linear trend, AbsoluteExponential, ML scales)
and reports fit time, single-point prediction latency (median of 2000 calls) and
RMSE on the 540 novel points. DACE's own figures come from the oracle JSON.

and the same fit through the Python module (fieldguide.KrigingModel), whose
single-point latency includes the Python call.

Usage: /usr/bin/python3 bench/kriging_peers.py [--exe build/release/fieldguide]
       [--module build/release/python] [--data tests/data/dace] [--json out.json]
"""
import argparse
import json
import os
import subprocess
import tempfile
import time

import numpy as np


def latency(fn, X, reps=2000):
    t = []
    for i in range(reps):
        x = X[i % len(X)][None, :]
        t0 = time.perf_counter()
        fn(x)
        t.append(time.perf_counter() - t0)
    return 1e6 * float(np.median(t))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--exe", default="build/release/fieldguide")
    ap.add_argument("--module", default="build/release/python")
    ap.add_argument("--data", default="tests/data/dace")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    S = np.loadtxt(os.path.join(a.data, "S.csv"), delimiter=",")
    Y = np.loadtxt(os.path.join(a.data, "Y.csv"), delimiter=",")
    Xn = np.loadtxt(os.path.join(a.data, "Xnovel.csv"), delimiter=",")
    Yn = np.loadtxt(os.path.join(a.data, "Ynovel.csv"), delimiter=",")
    dace = json.load(open(os.path.join(a.data, "dace_octave.json")))
    d = [c for c in dace["configs"] if c["name"] == "poly1_exp"][0]
    rows = []
    rows.append(("DACE (Octave, quoted)", d["fit_s"], d["single_predict"]["median_us"],
                 d["err_novel_extremals"]["rmse"]))

    # fieldguide through its CLI: fit time from its summary, latency from its own timer.
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "d.csv")
        np.savetxt(data, np.column_stack([S, Y]), delimiter=",", header="x1,x2,x3,x4,x5,y",
                   comments="", fmt="%.17g")
        pts = os.path.join(tmp, "p.csv")
        np.savetxt(pts, Xn, delimiter=",", header="x1,x2,x3,x4,x5", comments="", fmt="%.17g")
        model, summ, pred = (os.path.join(tmp, f) for f in ("m.json", "s.json", "o.csv"))
        subprocess.run([a.exe, "fit", data, "--responses", "1", "--regression", "1",
                        "--correlation", "exponential", "--threads", "2", "--out", model,
                        "--json", summ], check=True, stdout=subprocess.DEVNULL)
        s = json.load(open(summ))
        subprocess.run([a.exe, "predict", model, pts, "--out", pred], check=True)
        yp = np.loadtxt(pred, delimiter=",", skiprows=1)[:, -1]
        rows.append(("fieldguide", s["fit_seconds"], 1e6 * s["predict_seconds"],
                     float(np.sqrt(np.mean((yp - Yn) ** 2)))))

    import sys

    sys.path.insert(0, a.module)
    import fieldguide as fg

    t0 = time.perf_counter()
    fm = fg.KrigingModel(regression=1, correlation="exponential", theta0=0.5, bounds=(1e-3, 10.0),
                         threads=2).fit(S, Y)
    fit_s = time.perf_counter() - t0
    lat = latency(lambda x: fm.predict(x[0]), Xn)
    rows.append(("fieldguide (Python module)", fit_s, lat,
                 float(np.sqrt(np.mean((fm.predict(Xn) - Yn) ** 2)))))

    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import ConstantKernel, Matern
    mu, sd = S.mean(0), S.std(0, ddof=1)
    Sn, Xnn = (S - mu) / sd, (Xn - mu) / sd
    kern = ConstantKernel(1.0, (1e-3, 1e3)) * Matern(length_scale=np.ones(5) * 2.0,
                                                    length_scale_bounds=(0.1, 1000.0), nu=0.5)
    t0 = time.perf_counter()
    gp = GaussianProcessRegressor(kern, normalize_y=True, alpha=1e-10, n_restarts_optimizer=0,
                                  random_state=0).fit(Sn, Y)
    fit_s = time.perf_counter() - t0
    lat = latency(gp.predict, Xnn)
    rows.append(("scikit-learn GPR", fit_s, lat, float(np.sqrt(np.mean((gp.predict(Xnn) - Yn) ** 2)))))

    import openturns as ot
    inS, outY = ot.Sample(S), ot.Sample(Y[:, None])
    basis = ot.LinearBasisFactory(5).build()
    ot.Log.Show(ot.Log.NONE)
    cov = ot.AbsoluteExponential([float(v) for v in 2.0 * sd])  # start at 2 std per input
    t0 = time.perf_counter()
    algo = ot.KrigingAlgorithm(inS, outY, cov, basis)
    algo.run()
    res = algo.getResult()
    fit_s = time.perf_counter() - t0
    meta = res.getMetaModel()
    lat = latency(lambda x: meta(x[0].tolist()), Xn)
    yo = np.array(meta(ot.Sample(Xn))).ravel()
    rows.append(("OpenTURNS Kriging", fit_s, lat, float(np.sqrt(np.mean((yo - Yn) ** 2)))))

    ours = rows[1]
    print("| engine | fit s | fit vs fieldguide | single-point us | latency vs fieldguide |"
          " RMSE novel |\n|---|---|---|---|---|---|")
    for name, f, l, e in rows:
        print(f"| {name} | {f:.3f} | {f / ours[1]:.1f}x | {l:.2f} | {l / ours[2]:.1f}x | {e:.6g} |")
    if a.json:
        json.dump([dict(engine=r[0], fit_seconds=r[1], predict_us=r[2], rmse_novel=r[3])
                   for r in rows], open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
