#!/usr/bin/env python3
"""The Python package against the `lie` command on the same run: the heavy top to t = 1000 at
10⁻¹⁰ by DOP853 (and Dormand–Prince 5(4)), and 10⁶ RK4 steps of the rigid body kept every 100
steps. Old and new alternate within the same minutes; each figure is the best of 7. The command's
time includes its process start and reading the spec file; Python's is `System.simulate` alone
(the spec loaded once, as a session does) and, beside it, `load` + `simulate`. The end states are
compared before any ratio is printed.

Run from the repository root, with the package installed (`python3 -m pip install ./python`):
    python3 benches/python.py
It builds the release `lie` binary first.
"""
import subprocess
import time

import numpy as np

import lie_mechanics as lm

LIE = "target/release/lie"
TOP = "examples/specs/heavy_top.lie"
TOP_PARAMS = {"I1": 1.0, "I2": 1.0, "I3": 0.5, "m": 1.0, "g": 1.0, "l": 1.0}
TOP_MU0 = [0.1, 0.2, 3.0, 0.0, 0.6, 0.8]
BODY = "examples/specs/so3.lie"


def command(args):
    t = time.perf_counter()
    out = subprocess.run([LIE, *args], capture_output=True, text=True, check=True).stdout
    elapsed = time.perf_counter() - t
    last = out.strip().splitlines()[-1]
    return elapsed, np.array([float(x) for x in last.split(",")])


def timed(run):
    t = time.perf_counter()
    out = run()
    return time.perf_counter() - t, out


def compare(label, args, py_run, py_load_run, columns, repeats=7):
    best = {"command": float("inf"), "python": float("inf"), "load": float("inf")}
    for _ in range(repeats):
        t, cmd_end = command(args)
        best["command"] = min(best["command"], t)
        t, r = timed(py_run)
        best["python"] = min(best["python"], t)
        t, _ = timed(py_load_run)
        best["load"] = min(best["load"], t)
    py_end = np.concatenate([[r["t"][-1]], r["states"][-1]])
    diff = float(np.max(np.abs(cmd_end[:columns] - py_end[:columns])))
    ms = {k: v * 1e3 for k, v in best.items()}
    ratio = ms["python"] / ms["command"]
    print(f"| {label} | {ms['command']:.1f} ms | {ms['python']:.1f} ms | {ms['load']:.1f} ms | "
          f"{ratio:.2f} | {diff:.1e} |")


def main():
    subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "lie"], check=True)
    top = lm.load(TOP).system("HeavyTop")
    params = [f"--param={k}={v}" for k, v in TOP_PARAMS.items()]
    print("| run | `lie simulate` | `System.simulate` | `load` + `simulate` | Python / command | end states differ by |")
    print("|---|---|---|---|---|---|")
    for method in ("dop853", "dopri"):
        args = ["simulate", TOP, "--system", "HeavyTop", *params, "--mu0", ",".join(map(str, TOP_MU0)),
                "--t-end", "1000", "--dt", "1000", "--method", method, "--atol", "1e-10",
                "--rtol", "1e-10", "--no-pose", "--format", "csv"]

        def run(method=method):
            return top.simulate(TOP_MU0, 1000, 1000, method=method, params=TOP_PARAMS, pose=False)

        def load_run(method=method):
            return lm.load(TOP).system("HeavyTop").simulate(TOP_MU0, 1000, 1000, method=method,
                                                             params=TOP_PARAMS, pose=False)

        compare(f"heavy top, {method} 10⁻¹⁰ to t = 1000", args, run, load_run, 7)
    body = lm.load(BODY).system("RigidBody")
    args = ["simulate", BODY, "--system", "RigidBody", "--mu0", "1,0.1,0", "--t-end", "10000",
            "--dt", "0.01", "--method", "rk4", "--every", "100", "--format", "csv"]
    compare("rigid body, 10⁶ RK4 steps, every 100th kept",
            args,
            lambda: body.simulate([1, 0.1, 0], 10000, 0.01, method="rk4", every=100),
            lambda: lm.load(BODY).system("RigidBody").simulate([1, 0.1, 0], 10000, 0.01, method="rk4", every=100),
            4)


if __name__ == "__main__":
    main()
