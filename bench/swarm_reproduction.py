#!/usr/bin/env python3
"""Best / median / worst of R seeds for every swarm reproduction of the seed.

Runs `fieldguide solve ID --method pso` at the seed's settings (and, with
--config tuned, with this project's tuned swarm options) and prints a
markdown table with the seed's figures beside ours.

Usage: python3 bench/swarm_reproduction.py [--runs 10] [--threads 2]
           [--config seed|tuned|both] [--exe build/release/fieldguide] [--out DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

# id, variants, seed's reported J (as the seed reports it), seed's t_f, the seed's structure
CASES = [
    ("max-energy-orbit", [], -0.09515, 50.0, "cubic (12 coefficients)"),
    ("solar-sail", [], -1.527, 7.7413, "quadratic"),
    ("b727-climb", ["lift=linear"], -0.5128, 2.4, "alpha cubic, sigma cubic"),
    ("b727-climb", ["lift=quadratic"], -0.5128, 2.4, "alpha cubic, sigma cubic"),
    ("multiburn-transfer", [], 0.3999, 18.37, "3 burns; linear, cubic, linear"),
    ("two-link-arm", [], 2.993, 2.993, "u1 +1, 1 switch; u2 +1, 2 switches"),
    ("aotv", ["heat-rate-limit=false"], 0.94999, 78.7483, "c_l cubic, sigma cubic"),
]
# The seed's collocation (GPOPS + SNOPT) optima, as the seed reports them.
GPM = {"max-energy-orbit": "-0.09512 (COV)", "solar-sail": "-1.525", "b727-climb": "-0.5131",
       "multiburn-transfer": "0.3955", "two-link-arm": "2.982", "aotv": "0.950618"}
CONFIGS = {
    "seed": [],
    "tuned": ["--velocity-limit", "0.2"],
    "v0.2+reeval": ["--velocity-limit", "0.2", "--reevaluate-bests"],
    "v0.5": ["--velocity-limit", "0.5"],
    "v0.1": ["--velocity-limit", "0.1"],
    "epsilon": ["--constraints", "epsilon"],
    "tuned+epsilon": ["--velocity-limit", "0.2", "--constraints", "epsilon"],
    "niches": ["--topology", "niches"],
    "niches+epsilon": ["--topology", "niches", "--constraints", "epsilon"],
}
# The guess-free pipeline: best of R swarms, each refined by collocation (plus
# collocation's naive start), at the seed's swarm settings.
PIPELINE = ["--method", "pso+gpm"]


def run(exe, case, extra, seed, threads, out_dir):
    pid, variants = case[0], case[1]
    tag = "_".join([pid] + [v.replace("=", "-") for v in variants])
    path = os.path.join(out_dir, f"{tag}_{''.join(extra) or 'seed'}_{seed}.json")
    method = [] if "--method" in extra else ["--method", "pso"]
    cmd = [exe, "solve", pid] + method + ["--seed", str(seed), "--threads", str(threads),
           "--quiet", "--json", path] + sum([["--variant", v] for v in variants], []) + extra
    # Exit code 1 is a numerical outcome (e.g. an NLP that did not converge):
    # its JSON is still written and reported.
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
    if rc not in (0, 1):
        raise SystemExit(f"{' '.join(cmd)} failed with exit code {rc}")
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--config", default="seed,tuned",
                    help="comma-separated: " + ", ".join(CONFIGS))
    ap.add_argument("--exe", default="build/release/fieldguide")
    ap.add_argument("--out", default="out/bench/swarm")
    ap.add_argument("--only", default="", help="comma-separated problem ids")
    ap.add_argument("--pipeline", action="store_true",
                    help="also run pso+gpm with --restarts RUNS for every problem")
    ap.add_argument("--pipeline-only", action="store_true", help="skip the swarm-only table")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    configs = a.config.split(",")
    for c in configs:
        if c not in CONFIGS:
            ap.error(f"unknown config '{c}'")
    rows, summary = [], []
    print("| problem | config | seed J | best J | median J | worst J | best max|Psi| | best t_f |"
          " structure of best | runs with seed's structure | best F(n_iter) | lowest F(n_iter) |"
          " mean wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for case in CASES:
        if a.only and case[0] not in a.only.split(","):
            continue
        if a.pipeline_only:
            break
        for cfg in configs:
            results = [run(a.exe, case, CONFIGS[cfg], s, a.threads, a.out)
                       for s in range(1, a.runs + 1)]
            # Rank like the seed: answers meeting the constraints first (the
            # problem's feasibility tolerance), then by cost.
            def key(r):
                return (r["status"] != "converged", r["objective_minimized"])
            results.sort(key=key)
            J = [r["objective"] for r in results]
            best = results[0]
            viol = max([abs(x) for x in best["terminal_residual"]] or [0.0])
            structures = [r["structure"].get("text", "") for r in results]
            match = sum(1 for s in structures if s == best["structure"].get("text", ""))
            wall = statistics.mean(r["wall_seconds"] for r in results)
            # The penalized fitness with the last iteration's weight: what the
            # swarm itself minimizes (compare with `fieldguide replay`'s F for
            # the seed's printed decision).
            # (null under the ε-level rule, which scores no penalized F)
            fit = [r.get("fitness_last_iteration") for r in results]
            fit = [float("nan") if f is None else f for f in fit]
            name = case[0] + (" (" + ",".join(case[1]) + ")" if case[1] else "")
            print(f"| {name} | {cfg} | {case[2]:.6g} | {J[0]:.6g} | {J[len(J) // 2]:.6g} | "
                  f"{J[-1]:.6g} | {viol:.2e} | {best['final_time']:.6g} | "
                  f"{best['structure'].get('text', '')} | {match}/{len(J)} same as best | "
                  f"{fit[0]:.6g} | {min(fit):.6g} | {wall:.2f} |")
            sys.stdout.flush()
            summary.append({"problem": case[0], "variants": case[1], "config": cfg,
                            "seed_objective": case[2], "seed_final_time": case[3],
                            "seed_structure": case[4], "objectives_ranked": J,
                            "best": best, "mean_wall_seconds": wall})
    if a.pipeline or a.pipeline_only:
        print("\n| problem | swarm config | pso+gpm objective | t_f | start that won | NLP status |"
              " seed GPM J | wall s |")
        print("|---|---|---|---|---|---|---|---|")
        for case in CASES:
            if a.only and case[0] not in a.only.split(","):
                continue
            for cfg in configs:
                extra = PIPELINE + ["--restarts", str(a.runs), "--max-restarts", str(a.runs)] + CONFIGS[cfg]
                r = run(a.exe, case, extra, 1, a.threads, a.out)
                name = case[0] + (" (" + ",".join(case[1]) + ")" if case[1] else "")
                print(f"| {name} | {cfg} | {r['objective']:.6g} | {r['final_time']:.6g} | "
                      f"{r['start']} | {r['status']} | {GPM.get(case[0], '')} | "
                      f"{r['wall_seconds'] + sum(x.get('wall_seconds', 0) for x in r['restarts']):.1f} |")
                sys.stdout.flush()
                summary.append({"problem": case[0], "variants": case[1], "config": cfg,
                                "pipeline": r})
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)


if __name__ == "__main__":
    main()
