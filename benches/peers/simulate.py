#!/usr/bin/env python3
"""`lie simulate` side by side: against the code the `spec!` macro generates for the same system,
and against SciPy's solve_ivp (DOP853, LSODA) on the lambdified SymPy export of the same spec file
(`lie derive --format sympy`, the path a Python user takes). Every timing is the best of several
runs of the whole `lie` process; every ratio is printed after the end states agree.

Run from the repository root:  python3 benches/peers/simulate.py
It builds the release binaries first; SciPy, NumPy and SymPy are installed with pip when missing.
"""
import json
import subprocess
import sys
import time


def ensure(pkg):
    try:
        __import__(pkg)
    except ImportError:
        subprocess.check_call([sys.executable, "-m", "pip", "install", "--quiet", pkg])


for pkg in ("numpy", "scipy", "sympy"):
    ensure(pkg)
import numpy as np  # noqa: E402
import sympy  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

LIE = "target/release/lie"
BODY = """algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }
system Body on So3 { hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c; }
"""
TOP = ["examples/specs/heavy_top.lie", "--system", "HeavyTop"]
TOP_PARAMS = {"I1": 1.0, "I2": 1.0, "I3": 0.5, "m": 1.0, "g": 1.0, "l": 1.0}
TOP_MU0 = [0.1, 0.2, 3.0, 0.0, 0.6, 0.8]


def best_of(run, repeats):
    best, out = float("inf"), None
    for _ in range(repeats):
        t = time.perf_counter()
        out = run()
        best = min(best, time.perf_counter() - t)
    return best, out


def lie(args, repeats=7):
    """The best wall time of `lie ARGS` and its last CSV row (t, then the state)."""
    run = lambda: subprocess.run([LIE, *args], capture_output=True, text=True, check=True).stdout
    seconds, out = best_of(run, repeats)
    return seconds, [float(v) for v in out.strip().splitlines()[-1].split(",")]


def params(values):
    return [a for n, v in values.items() for a in ("--param", f"{n}={v}")]


def sympy_rhs(spec_args, values):
    """The right-hand side of the SymPy export, lambdified to NumPy, at these parameter values."""
    module = subprocess.run([LIE, "derive", *spec_args, "--format", "sympy"],
                            capture_output=True, text=True, check=True).stdout
    ns = {}
    exec(module, ns)
    f = sympy.lambdify(list(ns["coordinates"]) + list(ns["parameters"]), ns["rhs"], "numpy")
    p = [values[str(s)] for s in ns["parameters"]]
    return lambda _t, y: f(*y, *p)


def row(*cells):
    print("| " + " | ".join(str(c) for c in cells) + " |")


def ms(s):
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


def main():
    subprocess.check_call(["cargo", "build", "--quiet", "--release"])
    subprocess.check_call(["cargo", "build", "--quiet", "--release", "--example", "field_speed"])
    row("problem", "lie", "peer", "peer's time", "ratio", "end states differ by")
    row(*["---"] * 6)

    # The rigid body with its moments in denominators, 10⁶ RK4 steps, against the macro's code.
    with open("target/body.lie", "w") as f:
        f.write(BODY)
    # Alternating the two, three rounds (the machine's speed drifts), the best of each.
    t_lie, generated = float("inf"), {"seconds": float("inf")}
    for _ in range(3):
        t, end = lie(["simulate", "target/body.lie", "--system", "Body",
                      *params({"a": 1, "b": 2, "c": 3}), "--mu0", "0.3,1,0.2",
                      "--t-end", "1000", "--dt", "0.001", "--every", "1000000"], 3)
        t_lie = min(t_lie, t)
        ways = [json.loads(line) for line in subprocess.run(
            ["target/release/examples/field_speed", "1000000"],
            capture_output=True, text=True, check=True).stdout.splitlines()]
        g = next(w for w in ways if w["way"] == "generated")
        generated = min(generated, g, key=lambda w: w["seconds"])
    diff = float(np.max(np.abs(np.array(end[1:4]) - np.array(generated["final"]))))
    assert diff < 1e-8, diff
    row("rigid body, 10⁶ RK4 steps", ms(t_lie), "`spec!` generated code", ms(generated["seconds"]),
        f"{t_lie / generated['seconds']:.2f}× slower", f"{diff:.1e}")

    # The heavy top to t = 1000 at 10⁻¹⁰, momentum alone, against SciPy on the SymPy export.
    dopri = ["simulate", *TOP, *params(TOP_PARAMS), "--mu0", ",".join(map(str, TOP_MU0)),
             "--t-end", "1000", "--dt", "1000", "--method", "dopri", "--atol", "1e-10",
             "--rtol", "1e-10"]
    t_lie, end = lie([*dopri, "--no-pose"])
    rhs = sympy_rhs(TOP, TOP_PARAMS)
    for method in ("DOP853", "LSODA"):
        t_py, sol = best_of(lambda: solve_ivp(rhs, (0, 1000), TOP_MU0, method=method,
                                              rtol=1e-10, atol=1e-10), 2)
        diff = float(np.max(np.abs(np.array(end[1:7]) - sol.y[:, -1])))
        ratio = f"{t_py / t_lie:.0f}× faster" if diff < 1e-5 else "(differ)"
        row("heavy top, dopri 10⁻¹⁰ to t = 1000", ms(t_lie), f"SciPy {method}, lambdified export",
            ms(t_py), ratio, f"{diff:.1e}")
    t_pose, _ = lie(dopri, 3)
    row("the same with its pose on SE(3)", ms(t_pose), "", "", "", "")

    # The pose: the implicit midpoint rule's group step against RK4's (RKMK), 10⁵ steps.
    fixed = ["simulate", *TOP, *params(TOP_PARAMS), "--mu0", ",".join(map(str, TOP_MU0)),
             "--t-end", "100", "--dt", "0.001", "--every", "100000"]
    t_rk4, _ = lie(fixed)
    t_mid, _ = lie([*fixed, "--method", "midpoint"])
    row("heavy top with its pose, 10⁵ midpoint steps", ms(t_mid), "RK4 with its pose", ms(t_rk4),
        f"{t_mid / t_rk4:.2f}× slower", "")


if __name__ == "__main__":
    main()
