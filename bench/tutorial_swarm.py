#!/usr/bin/env python3
"""The tutorial's swarm statements, measured: best / median / worst of R seeds.

Runs the tutorial's own command-line tool (examples/brachistochrone, built
against the installed package: its `brachistochrone_cli`) as
`solve brachistochrone --method pso` for every setting below and seeds
1..R, and prints a markdown table of the final time against the cycloid's
exact minimum, relative excess over it, and how many runs were feasible.

Usage: python3 bench/tutorial_swarm.py PATH/TO/brachistochrone_cli [--runs 10]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

EXACT = 1.77255052  # the cycloid's minimum time (the tutorial's figure)

# name, extra flags: the tutorial's settings (60 x 60, velocity limit 0.2)
# and what a user would try next.
SETTINGS = [
    ("tutorial (60 x 60, v 0.2)", ["--velocity-limit", "0.2"]),
    ("v 1 (no clamp)", []),
    ("100 x 200, v 0.2", ["--velocity-limit", "0.2", "--swarm", "100", "--iterations", "200"]),
    ("epsilon, v 0.2", ["--velocity-limit", "0.2", "--constraints", "epsilon"]),
    ("epsilon, 100 x 200, v 0.2",
     ["--velocity-limit", "0.2", "--constraints", "epsilon", "--swarm", "100", "--iterations",
      "200"]),
    ("tutorial + polish decision", ["--velocity-limit", "0.2", "--polish", "decision"]),
]


def run(exe, flags, seed, folder):
    out = os.path.join(folder, "s.json")
    cmd = [exe, "solve", "brachistochrone", "--method", "pso", "--seed", str(seed), "--quiet",
           "--json", out] + flags
    r = subprocess.run(cmd, capture_output=True, text=True)
    if not os.path.exists(out):
        sys.exit(f"no JSON from {' '.join(cmd)}:\n{r.stderr}")
    with open(out) as f:
        j = json.load(f)
    os.remove(out)
    return j["final_time"], j["status"] == "converged", j["wall_seconds"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--runs", type=int, default=10)
    args = ap.parse_args()
    print(f"| setting | feasible | t_f best / median / worst | excess over {EXACT} best / "
          "median / worst | wall s median |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for name, flags in SETTINGS:
            rows = [run(args.exe, flags, s, folder) for s in range(1, args.runs + 1)]
            tf = sorted(r[0] for r in rows)
            feasible = sum(r[1] for r in rows)
            ex = [100.0 * (t - EXACT) / EXACT for t in tf]
            wall = statistics.median(r[2] for r in rows)
            print(f"| {name} | {feasible}/{len(rows)} | {tf[0]:.5f} / {statistics.median(tf):.5f}"
                  f" / {tf[-1]:.5f} | {ex[0]:.2f} % / {statistics.median(ex):.2f} % / "
                  f"{ex[-1]:.2f} % | {wall:.3f} |")


if __name__ == "__main__":
    main()
