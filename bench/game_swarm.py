#!/usr/bin/env python3
"""The max-min swarm on the dissertation's games, over seeds 1..R.

For each game, runs `fieldguide solve GAME --method pso --seed S` (the swarm
over the evader's program from the bounds alone, then indirect shooting,
checked by both best responses) and, once, `--method indirect` from the
problem's stated guess and `--method semi-direct`, and prints a markdown
table: saddle points found, the swarm's own value (best / median / worst,
below the saddle value), the shot value's largest difference from shooting's,
the largest gap, and the wall time of each method (median for the swarm).

Usage: python3 bench/game_swarm.py PATH/TO/fieldguide [--runs 10]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

GAMES = ["ballistic-pursuit", "orbital-pursuit"]


def solve(exe, game, flags, folder):
    out = os.path.join(folder, "s.json")
    start = time.monotonic()
    r = subprocess.run([exe, "solve", game, "--quiet", "--json", out] + flags,
                       capture_output=True, text=True)
    seconds = time.monotonic() - start
    if not os.path.exists(out):
        sys.exit(f"{game} {flags}: no JSON (exit {r.returncode}): {r.stderr}")
    with open(out) as f:
        j = json.load(f)
    os.remove(out)
    return r.returncode, j, seconds


def game_row(exe, game, runs, folder):
    _, shot, shot_s = solve(exe, game, ["--method", "indirect"], folder)
    _, semi, semi_s = solve(exe, game, ["--method", "semi-direct"], folder)
    value = shot["value"]
    saddles, bounds, diffs, gaps, times = 0, [], [], [], []
    for seed in range(1, runs + 1):
        code, j, seconds = solve(exe, game, ["--method", "pso", "--seed", str(seed)], folder)
        saddles += code == 0 and j["status"] == "saddle point"
        bounds.append(j["swarm"]["value_against_refined_response"])
        diffs.append(abs(j["value"] - value))
        gaps.append(j["saddle_point_check"]["gap"])
        times.append(seconds)
    rel = sorted((b - value) / value for b in bounds)
    return (f"| {game} | {value:.10f} | {saddles} of {runs} | "
            f"{rel[-1]:+.2e} / {statistics.median(rel):+.2e} / {rel[0]:+.2e} | "
            f"{max(diffs):.1e} | {max(gaps):.1e} | {statistics.median(times):.2f} "
            f"({min(times):.2f}-{max(times):.2f}) | {semi_s:.2f} | {shot_s:.2f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fieldguide", help="the fieldguide executable")
    ap.add_argument("--runs", type=int, default=10, help="seeds 1..RUNS per game")
    a = ap.parse_args()
    print("| game | value (indirect, stated guess) | swarm: saddle points | swarm value vs it, "
          "best / median / worst | max shot diff | max gap | swarm s, median (range) | "
          "semi-direct s | indirect s |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for game in GAMES:
            print(game_row(a.fieldguide, game, a.runs, folder), flush=True)


if __name__ == "__main__":
    main()
