#!/usr/bin/env python3
"""The circulation system integrated by SciPy's solve_ivp (RK45, DOP853) and by lie's adaptive
Dormand-Prince method, to t = 60 at the same tolerances; prints the time of each, the ratio, and
checks first that both reach the same end state (against a tight reference).

Run from the repository root:  python3 benches/peers/scipy_ivp.py
SciPy and NumPy are installed with pip when missing.
"""
import json
import math
import subprocess
import sys
import time


def ensure(pkg):
    try:
        __import__(pkg)
    except ImportError:
        subprocess.check_call([sys.executable, "-m", "pip", "install", "--quiet", pkg])


ensure("numpy")
ensure("scipy")
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

# The default body of the main job: ellipse a = 1, b = 0.5, fluid density 1, neutrally buoyant.
a, b = 1.0, 0.5
m_body = math.pi * a * b
M = np.diag([
    m_body * (a * a + b * b) / 4 + math.pi * (a * a - b * b) ** 2 / 8,
    m_body + math.pi * b * b,
    m_body + math.pi * a * a,
])
Minv = np.linalg.inv(M)
GAMMA = 1.0
MU0 = np.array([0.142353, 2.356194, 0.0])
T_END = 60.0


def rhs(_t, mu):
    om, vx, vy = Minv @ mu
    pi_, px, py = mu
    return [px * vy - py * vx, py * om - GAMMA * vy, -px * om + GAMMA * vx]


def scipy_run(method, tol, repeats=3):
    best, sol = math.inf, None
    for _ in range(repeats):
        t = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, T_END), MU0, method=method, rtol=tol, atol=tol)
        best = min(best, time.perf_counter() - t)
    return best, sol.y[:, -1], sol.nfev


def lie_run(tol):
    out = subprocess.check_output(
        ["cargo", "run", "--quiet", "--release", "--example", "ivp_timing", "--", repr(tol)],
        text=True,
    )
    r = json.loads(out)
    return r["seconds"], np.array(r["final"]), r["accepted"]


def main():
    ref = solve_ivp(rhs, (0.0, T_END), MU0, method="DOP853", rtol=1e-13, atol=1e-13).y[:, -1]
    print(f"{'tolerance':>10} {'method':>8} {'time (s)':>12} {'lie (s)':>12} {'ratio':>8} "
          f"{'peer err':>10} {'lie err':>10}")
    for tol in (1e-6, 1e-8, 1e-10):
        t_lie, y_lie, _ = lie_run(tol)
        e_lie = float(np.max(np.abs(y_lie - ref)))
        for method in ("RK45", "DOP853"):
            t_py, y_py, _ = scipy_run(method, tol)
            e_py = float(np.max(np.abs(y_py - ref)))
            # The same answer first: both end states within 10⁴ × tol of a tight reference (the
            # global error of an adaptive method is a few hundred local tolerances here).
            same = e_py < 1e4 * tol and e_lie < 1e4 * tol
            ratio = f"{t_py / t_lie:8.0f}" if same else "  (differ)"
            print(f"{tol:10.0e} {method:>8} {t_py:12.4e} {t_lie:12.4e} {ratio} {e_py:10.2e} {e_lie:10.2e}")


if __name__ == "__main__":
    main()
