#!/usr/bin/python3
"""What the Python module costs over the C++ calls, measured in one run on the
DACE oracle data (1400 x 5): single-point predict latency and 10^5-point
batch throughput of fieldguide.KrigingModel, beside the C++ figures that
bench_kriging measures on the same models in the same run.

Usage: /usr/bin/python3 bench/python_overhead.py --bench build/release/bench/bench_kriging
       [--module build/release/python] [--data tests/data/dace] [--json out.json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

CONFIGS = [("poly1_exp", 1, "exponential"), ("poly1_gauss", 1, "gaussian"), ("poly0_gauss", 0, "gaussian")]


def median_latency_us(fn, X, reps=20000):
    """Median wall time of fn(x) over single points, less the timer's own cost."""
    timer = []
    for _ in range(2000):
        t0 = time.perf_counter()
        timer.append(time.perf_counter() - t0)
    t = []
    for i in range(reps):
        x = X[i % len(X)]
        t0 = time.perf_counter()
        fn(x)
        t.append(time.perf_counter() - t0)
    return 1e6 * (float(np.median(t)) - float(np.median(timer)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--bench", default="build/release/bench/bench_kriging")
    ap.add_argument("--module", default="build/release/python")
    ap.add_argument("--data", default="tests/data/dace")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    sys.path.insert(0, a.module)
    import fieldguide as fg

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cpp.json")
        subprocess.run([a.bench, "--data", a.data, "--threads", "1", "--json", out], check=True,
                       stdout=subprocess.DEVNULL)
        cpp = {r["config"]: r for r in json.load(open(out)) if r["data"] == "oracle"}
    S = np.loadtxt(os.path.join(a.data, "S.csv"), delimiter=",")
    Y = np.loadtxt(os.path.join(a.data, "Y.csv"), delimiter=",")
    Xn = np.loadtxt(os.path.join(a.data, "Xnovel.csv"), delimiter=",")
    batch = Xn[np.arange(100000) % len(Xn)]
    rows = []
    for name, regression, correlation in CONFIGS:
        m = fg.KrigingModel(regression=regression, correlation=correlation, theta0=0.5,
                            bounds=(1e-3, 10.0)).fit(S, Y)
        single = median_latency_us(m.predict, Xn)
        t0 = time.perf_counter()
        m.predict(batch)
        rate = len(batch) / (time.perf_counter() - t0)
        c = cpp[name]
        rows.append(dict(config=name, cpp_single_us=c["predict_median_us"], python_single_us=single,
                         overhead_us=single - c["predict_median_us"],
                         cpp_batch_points_per_s=c["batch_points_per_second"],
                         python_batch_points_per_s=rate,
                         batch_ratio=rate / c["batch_points_per_second"]))
    print("| config | C++ predict us | Python predict us | overhead us | C++ batch points/s |"
          " Python batch points/s | Python / C++ |\n|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['config']} | {r['cpp_single_us']:.2f} | {r['python_single_us']:.2f} | "
              f"{r['overhead_us']:.2f} | {r['cpp_batch_points_per_s']:.0f} | "
              f"{r['python_batch_points_per_s']:.0f} | {r['batch_ratio']:.2f} |")
    if a.json:
        json.dump(rows, open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
