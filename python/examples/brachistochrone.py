"""The tutorial's brachistochrone from Python, start to finish (docs/python.md):
load the C++ problem as a plugin, find the trajectory without a guess, check
it against the exact cycloid, build a field of extremals, choose a feedback
law in closed loop, fly it from random starts, and plot both.

    python3 brachistochrone.py --plugin build/libbrachistochrone_problems.so --out plots/

Exits 1 when an answer misses the exact one, so it doubles as a test.
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display needed
import matplotlib.pyplot as plt
import numpy as np

import fieldguide as fg


def cycloid_phase(dx, dy):
    """The cycloid's final angle: (phi - sin phi) / (1 - cos phi) = dx / dy, by bisection."""
    lo, hi = 1e-9, 2 * math.pi - 1e-9
    for _ in range(200):
        phi = (lo + hi) / 2
        lo, hi = (phi, hi) if (phi - math.sin(phi)) / (1 - math.cos(phi)) < dx / dy else (lo, phi)
    return (lo + hi) / 2


def cycloid_time(dx, dy, g=1.0):
    """Exact minimum time from rest over a horizontal dx and a drop dy."""
    phi = cycloid_phase(dx, dy)
    return phi * math.sqrt(dy / (1 - math.cos(phi)) / g)


def check(what, ours, exact, tolerance):
    ok = abs(ours - exact) <= tolerance
    print(f"{what:28s} {ours:.8f}  (exact {exact:.8f}) {'ok' if ok else 'MISSED'}")
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="libbrachistochrone_problems.so")
    parser.add_argument("--out", default=".", help="folder for the PNG plots")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the plugin's id shadows the built-in benchmark
        fg.load_problems(args.plugin)
    problem = fg.problem("brachistochrone")
    target = (1.0, 0.65)
    exact = cycloid_time(*target)
    good = True

    # 1. No guess: the swarm picks the control's structure, collocation polishes it.
    options = fg.GuessFreeOptions(swarm=fg.swarm_defaults(problem), max_restarts=3)
    guess_free = fg.solve_guess_free(problem, options)
    print(guess_free.brief_report())
    best = guess_free.best
    good &= best.accurate and check("t_f, guess-free", best.final_time, exact, 1e-6)

    # 2. A field of extremals over the box of starts, and a law chosen in closed loop.
    field = fg.generate_field(problem, progress=lambda done, total, e: print(f"\rextremal {done}/{total}", end=""))
    print(f"\n{field}")
    selection = fg.select_law(problem, field)
    print(f"law: {selection.law}, validation {selection.status.name} (score {selection.best_score:.2e})")

    # 3. Flights with the law in the loop from random starts in the box. As in
    #    the C++ tutorial, the target is 2e-3 rather than the library's 1e-3:
    #    a 240-site law is weakest near the box's edges.
    flight_options = fg.ClosedLoopOptions(target_tolerance=2e-3)
    starts = fg.random_starts(problem, 8, seed=3)
    flights = [fg.fly_closed_loop(problem, selection.law, x0, flight_options) for x0 in starts]
    for x0, flight in zip(starts, flights):
        print(f"flight from ({x0[0]:.3f}, {x0[1]:.3f}): {flight.status.name.lower()}, miss {flight.miss:.1e}")
        good &= flight.reached
        good &= check("  t_f by feedback", flight.final_time,
                      cycloid_time(target[0] - x0[0], target[1] - x0[1]), 2e-3)

    # Plots: the optimal path and its control; the closed-loop flights.
    tr = best.trajectory
    fig, (path, control) = plt.subplots(1, 2, figsize=(10, 4))
    phi_f = cycloid_phase(*target)
    radius = target[1] / (1 - math.cos(phi_f))
    phi = np.linspace(0, phi_f, 200)
    path.plot(radius * (phi - np.sin(phi)), radius * (1 - np.cos(phi)), "k--", lw=1, label="exact cycloid")
    path.plot(tr.x[:, 0], tr.x[:, 1], "o", ms=3, label="collocation nodes")
    path.invert_yaxis()
    path.set(xlabel="x", ylabel="y (down)", title=f"brachistochrone, t_f = {best.final_time:.6f}")
    path.legend()
    control.plot(tr.t, tr.u[:, 0], ".-")
    control.set(xlabel="t", ylabel="theta (rad)", title="steering angle")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "brachistochrone_trajectory.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(5, 4))
    for flight in flights:
        ax.plot(flight.trajectory.x[:, 0], flight.trajectory.x[:, 1], lw=1)
    ax.plot(*target, "k*", ms=12, label="target")
    ax.invert_yaxis()
    ax.set(xlabel="x", ylabel="y (down)", title="closed-loop flights, kriging law")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "brachistochrone_flights.png"), dpi=120)
    return 0 if good else 1


if __name__ == "__main__":
    sys.exit(main())
