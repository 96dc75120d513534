#!/usr/bin/env python3
"""`lie simulate` side by side: against the code the `spec!` macro generates for the same system,
and against SciPy's solve_ivp (DOP853, LSODA) on the lambdified SymPy export of the same spec file
(`lie derive --format sympy`, the path a Python user takes), for the rigid body, the heavy top and a
12-dimensional chain of four rigid bodies. Every timing is the best of several runs of the whole
`lie` process; every ratio is printed after the end states agree (the chain is chaotic, so its
states are compared over a stretch where round-off has not yet grown: 10⁴ steps, t = 40).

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
# The chain of `examples/field_speed.rs`: four rigid bodies on so(3)⁴ coupled by J mᵢ·mᵢ₊₁.
CHAIN = """algebra Chain = so(3) + so(3) + so(3) + so(3) {
    basis e1, e2, e3, f1, f2, f3, g1, g2, g3, k1, k2, k3;
    dual a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
}
system Spins on Chain {
    hamiltonian 1/2*(a1^2 + b1^2 + c1^2 + d1^2) + 1/4*(a2^2 + b2^2 + c2^2 + d2^2)
        + 1/6*(a3^2 + b3^2 + c3^2 + d3^2)
        + J*(a1*b1 + a2*b2 + a3*b3 + b1*c1 + b2*c2 + b3*c3 + c1*d1 + c2*d2 + c3*d3);
}
"""
CHAIN_MU0 = [0.3, 1, 0.2, 1, 0, 0, 0, 1, 0, 0, 0, 1]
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

    # RK4 against the macro's code: 10⁶ steps timed, the states compared after 10⁴.
    with open("target/body.lie", "w") as f:
        f.write(BODY)
    with open("target/chain.lie", "w") as f:
        f.write(CHAIN)
    cases = [("rigid body", "Body", ["target/body.lie", "--system", "Body",
                                     *params({"a": 1, "b": 2, "c": 3}), "--mu0", "0.3,1,0.2"], 3),
             ("12-dimensional chain", "Spins", ["target/chain.lie", "--system", "Spins",
                                                *params({"J": 0.5}), "--mu0",
                                                ",".join(map(str, CHAIN_MU0))], 12)]

    def generated(system, steps):
        lines = subprocess.run(["target/release/examples/field_speed", str(steps)],
                               capture_output=True, text=True, check=True).stdout.splitlines()
        return next(w for w in map(json.loads, lines)
                    if w["system"] == system and w["way"] == "generated")

    for label, system, args, n in cases:
        short = lie(["simulate", *args, "--t-end", "10", "--dt", "0.001", "--every", "10000"], 1)[1]
        diff = float(np.max(np.abs(np.array(short[1:n + 1]) - generated(system, 10_000)["final"])))
        assert diff < 1e-8, diff
        # Alternating the two, three rounds (the machine's speed drifts), the best of each.
        t_lie, t_gen = float("inf"), float("inf")
        for _ in range(3):
            t, _ = lie(["simulate", *args, "--t-end", "1000", "--dt", "0.001", "--every",
                        "1000000"], 3)
            t_lie = min(t_lie, t)
            t_gen = min(t_gen, generated(system, 1_000_000)["seconds"])
        row(f"{label}, 10⁶ RK4 steps", ms(t_lie), "`spec!` generated code", ms(t_gen),
            f"{t_lie / t_gen:.2f}× slower", f"{diff:.1e}")

    # The adaptive methods at 10⁻¹⁰, momentum alone, against SciPy on the SymPy export.
    def against_scipy(label, spec, values, mu0, t_end):
        rhs = sympy_rhs(spec, values)
        peers = {m: best_of(lambda: solve_ivp(rhs, (0, t_end), mu0, method=m, rtol=1e-10,
                                              atol=1e-10), 2) for m in ("DOP853", "LSODA")}
        for method in ("dopri", "dop853"):
            t_lie, end = lie(["simulate", *spec, *params(values), "--mu0",
                              ",".join(map(str, mu0)), "--t-end", str(t_end), "--dt", str(t_end),
                              "--method", method, "--atol", "1e-10", "--rtol", "1e-10",
                              "--no-pose"])
            for peer, (t_py, sol) in peers.items():
                diff = float(np.max(np.abs(np.array(end[1:len(mu0) + 1]) - sol.y[:, -1])))
                ratio = f"{t_py / t_lie:.0f}× faster" if diff < 1e-5 else "(differ)"
                row(f"{label}, {method} 10⁻¹⁰ to t = {t_end}", ms(t_lie),
                    f"SciPy {peer}, lambdified export", ms(t_py), ratio, f"{diff:.1e}")

    against_scipy("heavy top", TOP, TOP_PARAMS, TOP_MU0, 1000)
    against_scipy("12-dimensional chain", ["target/chain.lie", "--system", "Spins"], {"J": 0.5},
                  CHAIN_MU0, 40)
    dopri = ["simulate", *TOP, *params(TOP_PARAMS), "--mu0", ",".join(map(str, TOP_MU0)),
             "--t-end", "1000", "--dt", "1000", "--atol", "1e-10", "--rtol", "1e-10"]
    for method in ("dopri", "dop853"):
        t_pose, _ = lie([*dopri, "--method", method], 3)
        row(f"heavy top with its pose on SE(3), {method} 10⁻¹⁰ to t = 1000", ms(t_pose), "", "",
            "", "")

    # The pose: the implicit midpoint rule's group step against RK4's (RKMK), 10⁵ steps.
    fixed = ["simulate", *TOP, *params(TOP_PARAMS), "--mu0", ",".join(map(str, TOP_MU0)),
             "--t-end", "100", "--dt", "0.001", "--every", "100000"]
    t_rk4, _ = lie(fixed)
    t_mid, _ = lie([*fixed, "--method", "midpoint"])
    row("heavy top with its pose, 10⁵ midpoint steps", ms(t_mid), "RK4 with its pose", ms(t_rk4),
        f"{t_mid / t_rk4:.2f}× slower", "")


if __name__ == "__main__":
    main()
