#!/usr/bin/env python3
"""Re-flies a free-flying robot solution outside fieldguide.

Usage: free_flying_robot_reflight.py SOLUTION.csv [SOLUTION.csv ...]

Each CSV is a trajectory written by `fieldguide solve free-flying-robot
--csv FILE`. Its thrusts, linear between the samples and clipped to [0, 1],
are flown through the dynamics as Sakawa and Betts state them (written here
again, not taken from the library) by SciPy's DOP853 at rtol 1e-11, with the
fuel integral as a seventh state. Prints the final state (the target is the
origin at rest), the fuel and the largest u1 + u2 and u3 + u4, so that two
answers of different cost can be compared on the same footing.
"""
import sys

import numpy as np
from scipy.integrate import solve_ivp

ALPHA = BETA = 0.2
FINAL_TIME = 12.0
START = [-10.0, -10.0, np.pi / 2, 0.0, 0.0, 0.0]


def reflight(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    t = d["t"]
    thrust = np.vstack([d["u1"], d["u2"], d["u3"], d["u4"]]).T
    later = np.concatenate([[True], np.diff(t) > 0])  # segment ends repeat a time
    t, thrust = t[later], np.clip(thrust[later], 0.0, 1.0)

    def rhs(s, z):
        u = np.array([np.interp(s, t, thrust[:, i]) for i in range(4)])
        t1, t2 = u[0] - u[1], u[2] - u[3]
        theta = z[2]
        return [z[3], z[4], z[5], (t1 + t2) * np.cos(theta), (t1 + t2) * np.sin(theta),
                ALPHA * t1 - BETA * t2, u.sum()]

    r = solve_ivp(rhs, (0.0, FINAL_TIME), START + [0.0], method="DOP853", rtol=1e-11,
                  atol=1e-12, max_step=0.002)
    if not r.success:
        sys.exit(f"{path}: integration failed: {r.message}")
    final = r.y[:6, -1]
    print(f"{path}: fuel {r.y[6, -1]:.6f}, final state "
          f"{' '.join(f'{v:+.2e}' for v in final)} (max |.| {np.abs(final).max():.1e}), "
          f"max u1+u2 {(thrust[:, 0] + thrust[:, 1]).max():.9f}, "
          f"max u3+u4 {(thrust[:, 2] + thrust[:, 3]).max():.9f}, {len(t)} samples")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        reflight(p)
