"""The Python package against the `lie` command on the same files: every function's answer is the
command's (the same documents, the same numbers, the same messages), with NumPy shapes and dtypes
and exact values as Fractions and SymPy expressions."""

from fractions import Fraction
import json
import os
import pathlib
import re
import subprocess
import threading

import numpy as np
import pytest
import sympy

import lie_mechanics as lm

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECS = ROOT / "examples" / "specs"
TOP = str(SPECS / "heavy_top.lie")
BODY = str(SPECS / "so3.lie")
TOP_PARAMS = {"I1": 1, "I2": 1, "I3": Fraction(1, 2), "m": 1, "g": 1, "l": 1}
JACOBI = """algebra Bad {
    basis a, b, c;
    [a, b] = c;
    [b, c] = a;
    [c, a] = c;
}
"""


@pytest.fixture(scope="session")
def lie():
    """Runs the `lie` command (built here if `LIE_BIN` does not name one) and returns stdout."""
    binary = os.environ.get("LIE_BIN")
    if not binary:
        subprocess.run(["cargo", "build", "--quiet", "--bin", "lie"], cwd=ROOT, check=True)
        target = os.environ.get("CARGO_TARGET_DIR", str(ROOT / "target"))
        binary = str(pathlib.Path(target) / "debug" / "lie")

    def run(*args, ok=True):
        p = subprocess.run([binary, *map(str, args)], cwd=ROOT, capture_output=True, text=True)
        if ok:
            assert p.returncode == 0, p.stderr
            return p.stdout
        return p

    return run


def params_flags(params):
    return [f"--param={k}={v}" for k, v in params.items()]


def test_the_heavy_tops_casimirs_are_two_sympy_expressions(lie):
    top = lm.load(TOP).system("HeavyTop")
    got = top.casimirs(2)
    assert len(got) == 2 and all(isinstance(c, sympy.Expr) for c in got)
    M1, M2, M3, G1, G2, G3 = sympy.symbols("M1 M2 M3 G1 G2 G3")
    assert got == [M1 * G1 + M2 * G2 + M3 * G3, G1**2 + G2**2 + G3**2]
    doc = json.loads(lie("casimirs", TOP, "--degree", 2, "--format", "json"))["systems"][0]
    assert got == [sympy.sympify(g, locals=top.symbols) for g in doc["generators"]]
    # At parameter values, the tensor taken there first: the same generators.
    assert top.casimirs(2, params=TOP_PARAMS) == got


def test_the_rigid_bodys_intermediate_axis_is_unstable_with_growth_0_288675(lie):
    body = lm.load(BODY).system("RigidBody")
    r = body.stability([0, 1, 0])
    assert r["verdict"] == "unstable"
    assert round(r["growth"], 6) == 0.288675
    assert r["eigenvalues"] == [[r["growth"], 0.0], [-r["growth"], 0.0]]
    lam = sympy.Symbol("lambda_")
    assert r["characteristic_polynomial"] == lam**2 - sympy.Rational(1, 12)
    assert r["point"] == [0, 1, 0] and all(isinstance(x, Fraction) for x in r["point"])
    # The command's document, key by key, after the same reading of its exact values.
    cmd = json.loads(lie("stability", BODY, "--system", "RigidBody", "--at", "0,1,0", "--format", "json"))
    assert list(r) == list(cmd)
    assert r == body._analysis(cmd)
    # The least and greatest axes: nonlinearly stable, by the energy–Casimir test.
    assert body.stability([1, 0, 0])["verdict"] == "nonlinearly stable"
    assert body.stability(["0", "0", Fraction(3, 2)])["energy_casimir"]["multipliers"] == [Fraction(-1, 6)]


def test_conserved_quantities_and_parameters_are_the_commands(lie):
    top = lm.load(TOP).system("HeavyTop")
    at = [0, 0, 3, 0, 0, 1]
    r = top.stability(at, params=TOP_PARAMS, conserved=["M3"])
    cmd = json.loads(lie("stability", TOP, "--system", "HeavyTop", "--at", "0,0,3,0,0,1",
                         *params_flags({**TOP_PARAMS, "I3": "1/2"}), "--conserved", "M3",
                         "--format", "json"))
    assert r == top._analysis(cmd)
    assert r["verdict"] == cmd["verdict"] == "nonlinearly stable"
    # A fast top is stable, a slow one is not: M3² = 4 m g l I1 is the threshold.
    slow = top.stability([0, 0, 1, 0, 0, 1], params=TOP_PARAMS)
    assert slow["verdict"] == "unstable"
    with pytest.raises(lm.LieError, match="is not a first integral"):
        top.stability(at, params=TOP_PARAMS, conserved=["M1"])
    with pytest.raises(lm.LieError, match="give the parameter l in params"):
        top.stability(at, params={k: v for k, v in TOP_PARAMS.items() if k != "l"})
    with pytest.raises(lm.LieError, match="at has 3 values but `HeavyTop` has 6 coordinates"):
        top.stability([0, 0, 1], params=TOP_PARAMS)


def test_every_number_type_is_read_exactly():
    top = lm.load(TOP).system("HeavyTop")
    base = top.stability([0, 0, 3, 0, 0, 1], params=TOP_PARAMS)
    for half in (Fraction(1, 2), "1/2", 0.5, sympy.Rational(1, 2), np.float64(0.5), "5e-1"):
        r = top.stability([0, 0, 3, 0, 0, 1], params={**TOP_PARAMS, "I3": half})
        assert r == base, half
    # 0.1 is read as its shortest decimal, 1/10, exactly as the command reads `0.1`.
    r = top.stability([0, 0, 0.1, 0, 0, 1], params=TOP_PARAMS)
    assert r["point"][2] == Fraction(1, 10)
    for bad in (True, sympy.sqrt(2), "x", float("nan")):
        with pytest.raises(lm.LieError):
            top.stability([0, 0, bad, 0, 0, 1], params=TOP_PARAMS)


def test_equilibria_are_the_commands(lie):
    body = lm.load(BODY).system("RigidBody")
    got = body.equilibria(casimir=[1])
    cmd = json.loads(lie("equilibria", BODY, "--system", "RigidBody", "--casimir", "1", "--format", "json"))
    assert got == body._analysis(cmd)
    assert sorted(p["verdict"] for p in got["equilibria"]) == ["nonlinearly stable"] * 4 + ["unstable"] * 2
    m1, m2, m3 = sympy.symbols("m1 m2 m3")
    assert got["leaf"]["casimirs"] == [m1**2 + m2**2 + m3**2]
    through = body.equilibria(at=[0, 2, 0])
    assert through["leaf"]["values"] == [4]
    assert through == body._analysis(json.loads(lie(
        "equilibria", BODY, "--system", "RigidBody", "--at", "0,2,0", "--format", "json")))
    with pytest.raises(lm.LieError, match="casimir has 2 values"):
        body.equilibria(casimir=[1, 2])
    with pytest.raises(lm.LieError, match="at=\\[...\\] or casimir=\\[...\\]"):
        body.equilibria()


def test_equations_and_hamiltonian_are_the_commands(lie):
    top = lm.load(TOP).system("HeavyTop")
    doc = json.loads(lie("derive", TOP, "--format", "json"))["systems"][0]
    eqs = top.equations()
    assert list(eqs) == top.coordinates == doc["coordinates"]
    assert top.parameters == ["I1", "I2", "I3", "m", "g", "l"]
    for c, e in doc["equations"].items():
        assert sympy.simplify(eqs[c] - sympy.sympify(e, locals=top.symbols)) == 0
    M1, M2, M3, G3, I1, I2, I3, m, g, l = sympy.symbols("M1 M2 M3 G3 I1 I2 I3 m g l")
    assert top.hamiltonian() == M1**2 / (2 * I1) + M2**2 / (2 * I2) + M3**2 / (2 * I3) + m * g * l * G3
    # {H, C} = 0 along the equations: the Casimirs are conserved, checked by SymPy.
    for c in top.casimirs(2):
        assert sympy.expand(sum(sympy.diff(c, sympy.Symbol(k)) * v for k, v in eqs.items())) == 0
    # A name SymPy reads as the imaginary unit is a plain symbol here.
    odd = lm.load(text="algebra A { basis x, y, z; dual I, E, lambda; [x, y] = z; }").system("A")
    eq = odd.equations(mass=[1, 2, 3])
    assert all(s.is_Symbol and not s.is_imaginary for e in eq.values() for s in e.free_symbols)
    assert set(eq) == {"I", "E", "lambda"}


def test_latex_is_the_commands_and_a_notebook_shows_it(lie):
    top = lm.load(TOP).system("HeavyTop")
    assert top.latex() == lie("derive", TOP, "--format", "latex")
    shown = top._repr_latex_()
    assert shown.startswith("$$\n\\begin{aligned}") and shown.endswith("\\end{aligned}\n$$")
    assert "%" not in shown and "\\[" not in shown and shown.count("\\dot") == 6


def test_an_algebra_is_the_commands(lie):
    spec = lm.load(SPECS / "se2.lie")
    assert spec.algebras == ["Se2"]
    se2 = spec.algebra("Se2")
    assert (se2.dimension, se2.basis) == (3, ["Omega", "Vx", "Vy"])
    assert se2.check() + "\n" in lie("check", SPECS / "se2.lie")
    assert se2.structure() == {("Omega", "Vx"): {"Vy": 1}, ("Omega", "Vy"): {"Vx": -1}}
    h = se2.cohomology()
    cmd = json.loads(lie("cohomology", SPECS / "se2.lie", "--format", "json"))["algebras"][0]
    assert h["dimension"] == cmd["dim_h2"] == 1
    assert h["basis"] == [{tuple(k.split(",")): Fraction(v) for k, v in c.items()} for c in cmd["basis"]]
    assert len(se2.casimirs(2)) == 1


def test_a_jacobi_violating_algebra_raises_lie_error_at_its_line(lie, tmp_path):
    with pytest.raises(lm.LieError) as e:
        lm.load(text=JACOBI)
    err = e.value
    assert "Jacobi" in str(err)
    # The place of the failing triple's first bracket, line and column from 1.
    assert (err.line, err.column, err.file) == (3, 5, "<text>")
    assert err.errors[0][:2] == (3, 5) and "the Jacobi identity fails for (a, b, c)" in err.errors[0][2]
    # The message is the command's, with the file's name.
    path = tmp_path / "bad.lie"
    path.write_text(JACOBI)
    cmd = lie("check", path, ok=False)
    assert cmd.returncode == 1
    with pytest.raises(lm.LieError) as from_file:
        lm.load(path)
    assert str(from_file.value) + "\n" == cmd.stderr
    # A syntax error: its line and column, from 1.
    with pytest.raises(lm.LieError) as syntax:
        lm.load(text="algebra X { basis a b; }")
    assert (syntax.value.line, syntax.value.column) == (1, 21)


def test_a_midpoint_run_comes_back_as_numpy_arrays_keeping_the_energy(lie):
    body = lm.load(BODY).system("RigidBody")
    r = body.simulate([1, 0.1, 0], t_end=100, dt=0.01)
    assert r["t"].shape == (10001,) and r["states"].shape == (10001, 3)
    assert r["energy"].shape == (10001,) and r["casimirs"].shape == (10001, 1)
    assert all(r[k].dtype == np.float64 for k in ("t", "states", "energy", "casimirs"))
    assert r["pose"] is None and r["casimir_names"] == ["C1"] and r["warnings"] == []
    assert np.max(np.abs(r["energy"] - r["energy"][0])) < 1e-10
    # The command's CSV, number for number.
    csv = lie("simulate", BODY, "--system", "RigidBody", "--mu0", "1,0.1,0", "--t-end", 100,
              "--dt", 0.01, "--method", "midpoint", "--format", "csv")
    lines = csv.splitlines()
    assert lines[0].split(",") == r["columns"]
    table = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    assert np.array_equal(table, np.column_stack([r["t"], r["states"], r["energy"], r["casimirs"]]))


def test_a_run_with_its_pose_and_a_body(lie):
    circ = lm.load(SPECS / "circulation.lie").system("Circulation")
    r = circ.simulate([0.1, 1, 0], t_end=5, dt=0.01, method="rk4", params={"Gamma": 1},
                      body="ellipse:1,0.5", every=10)
    assert r["pose"].shape == (51, 3) and r["columns"][4:7] == ["x", "y", "theta"]
    csv = lie("simulate", SPECS / "circulation.lie", "--system", "Circulation", "--mu0", "0.1,1,0",
              "--t-end", 5, "--dt", 0.01, "--method", "rk4", "--param", "Gamma=1",
              "--body", "ellipse:1,0.5", "--every", 10, "--format", "csv")
    table = np.array([[float(x) for x in line.split(",")] for line in csv.splitlines()[1:]])
    assert np.array_equal(table[:, 4:7], r["pose"])
    with pytest.raises(lm.LieError, match="kinetic"):
        circ.simulate([0.1, 1, 0], t_end=1, dt=0.1, params={"Gamma": 1})
    with pytest.raises(lm.LieError, match="every must be a whole number"):
        circ.simulate([0.1, 1, 0], t_end=1, dt=0.1, params={"Gamma": 1}, mass=[1, 2, 3], every=0)
    with pytest.raises(lm.LieError, match="t_end must be a non-negative number, got -1"):
        circ.simulate([0.1, 1, 0], t_end=-1, dt=0.1, params={"Gamma": 1}, mass=[1, 2, 3])
    with pytest.raises(lm.LieError, match="method `euler` is not one of"):
        circ.simulate([0.1, 1, 0], t_end=1, dt=0.1, method="euler", params={"Gamma": 1}, mass=[1, 2, 3])


def test_sections_and_lyapunov_exponents_are_the_commands(lie):
    body = lm.load(BODY).system("RigidBody")
    r = body.section([0.3, 1, 0.2], where="m2=0", t_end=200, direction="both")
    csv = lie("section", BODY, "--system", "RigidBody", "--mu0", "0.3,1,0.2", "--where", "m2=0",
              "--direction", "both", "--t-end", 200, "--format", "csv")
    table = np.array([[float(x) for x in line.split(",")] for line in csv.splitlines()[1:]])
    assert r["t"].shape == (len(table),) and r["points"].shape == (len(table), 3)
    assert len(table) > 10
    assert np.array_equal(np.column_stack([r["t"], r["points"]]), table)
    # A second way: each crossing lies on the level, and in the direction asked for only the
    # upward ones remain, where the compiled field says m2 grows.
    assert np.max(np.abs(r["points"][:, 1])) < 1e-12
    up = body.section([0.3, 1, 0.2], where="m2=0", t_end=200, direction="up")
    f = body.rhs()
    assert all(f(0, p)[1] > 0 for p in up["points"]) and len(up["t"]) < len(r["t"])
    assert set(up["t"]) <= set(r["t"])
    with pytest.raises(lm.LieError, match="write EXPR=VALUE, like m1=0"):
        body.section([0.3, 1, 0.2], where="m2", t_end=10)
    with pytest.raises(lm.LieError, match="direction `sideways` is not one of up, down, both"):
        body.section([0.3, 1, 0.2], where="m2=0", t_end=10, direction="sideways")

    l = body.lyapunov([0.3, 1, 0.2], t_end=20, interval=1)
    doc = json.loads(lie("lyapunov", BODY, "--system", "RigidBody", "--mu0", "0.3,1,0.2",
                         "--t-end", 20, "--interval", 1, "--format", "json"))
    assert l["exponent"] == doc["exponent"] and list(l["spread"]) == doc["spread"]
    assert list(l["t"]) == [c["t"] for c in doc["convergence"]]
    assert list(l["estimates"]) == [c["estimate"] for c in doc["convergence"]]
    with pytest.raises(lm.LieError, match="rk4, dopri or dop853 .*; midpoint is not one of them"):
        body.lyapunov([0.3, 1, 0.2], t_end=20, method="midpoint")


def test_a_branch_is_the_commands_with_its_exact_bifurcations(lie):
    top = lm.load(TOP).system("HeavyTop")
    params = {**TOP_PARAMS, "I2": 1}
    got = top.branch([0, 0, 1, 0, 0, 1], vary="I2", to=0, params=params)
    flags = params_flags({k: v for k, v in TOP_PARAMS.items() if k != "I2"})
    doc = json.loads(lie("continue", TOP, "--system", "HeavyTop", "--at", "0,0,1,0,0,1",
                         "--vary", "I2=1..0", *flags, "--format", "json"))
    assert list(got) == list(doc)
    for key in ("complete", "closed", "unlocated", "undefined_at", "branch", "symbols"):
        assert got[key] == doc[key], key
    assert [(b["value"], b["kind"], b["point"]) for b in got["bifurcations"]] == \
        [(b["value"], b["kind"], b["point"]) for b in doc["bifurcations"]]
    # The exact values as SymPy numbers: the collision at (−4 + 6√3)/23, the branch point at
    # 1/4, each a root of its factor and within 10⁻⁹ of where the branch located it.
    I2 = sympy.Symbol("I2")
    exact = {b["kind"].split(" ")[0]: b for b in got["bifurcations"]}
    assert sympy.simplify(exact["collision"]["exact"] - (-4 + 6 * sympy.sqrt(3)) / 23) == 0
    assert exact["branch"]["exact"] == sympy.Rational(1, 4)
    for b in got["bifurcations"]:
        assert sympy.simplify(b["factor"].subs(I2, b["exact"])) == 0
        assert abs(float(b["exact"]) - b["value"]) < 1e-9
    # A branch through a coordinate: the sleeping top's Hamiltonian–Hopf point at M3 = 2.
    sleeping = top.branch([0, 0, 1, 0, 0, 1], vary="M3", to=3, params=TOP_PARAMS)
    assert [b["exact"] for b in sleeping["bifurcations"]] == [2]
    with pytest.raises(lm.LieError, match="vary: `q` is not a parameter or a coordinate of `HeavyTop`"):
        top.branch([0, 0, 1, 0, 0, 1], vary="q", to=1, params=TOP_PARAMS)
    # The library's refusals, as the command says them.
    with pytest.raises(lm.LieError, match="to: the range is empty: its ends are equal"):
        top.branch([0, 0, 1, 0, 0, 1], vary="M3", to=1, params=TOP_PARAMS)
    with pytest.raises(lm.LieError, match="steps: 0 steps: give from 1 to 100000"):
        top.branch([0, 0, 1, 0, 0, 1], vary="M3", to=3, params=TOP_PARAMS, steps=0)


def test_an_ensemble_is_the_commands_run_by_run(lie, tmp_path):
    top = lm.load(TOP).system("HeavyTop")
    starts = [[0.1, 0.2, 3.0, 0.0, 0.6, 0.8], [0.3, 0.0, 2.0, 0.0, 0.0, 1.0], [0, 0.5, 1, 0.6, 0, 0.8]]
    runs = top.ensemble(starts, t_end=10, dt=0.01, method="rk4", params=TOP_PARAMS, every=10,
                        start_params=[{}, {"g": 2}, {}])
    assert len(runs) == 3 and all(r["states"].shape == (101, 6) for r in runs)
    # Each run equals the same run alone, from the command and from simulate.
    for k, (mu0, g) in enumerate(zip(starts, [1, 2, 1])):
        alone = top.simulate(mu0, t_end=10, dt=0.01, method="rk4", params={**TOP_PARAMS, "g": g},
                             every=10)
        assert all(np.array_equal(runs[k][key], alone[key])
                   for key in ("t", "states", "pose", "energy", "casimirs")), k
    csv = tmp_path / "starts.csv"
    csv.write_text("M1,M2,M3,G1,G2,G3\n" + "\n".join(",".join(map(repr, s)) for s in starts) + "\n")
    out = lie("simulate", TOP, "--system", "HeavyTop", "--ensemble", csv, "--t-end", 10,
              "--dt", 0.01, "--method", "rk4", "--every", 10, *params_flags(TOP_PARAMS))
    table = np.array([[float(x) for x in line.split(",")] for line in out.splitlines()[1:]])
    for k in (0, 2):
        mine = table[table[:, 0] == k + 1][:, 1:]
        r = runs[k]
        assert np.array_equal(mine, np.column_stack([r["t"], r["states"], r["pose"], r["energy"],
                                                     r["casimirs"]])), k
    with pytest.raises(lm.LieError, match="the limit is 1000000: keep every k-th step with every = 4 or more"):
        top.ensemble(starts, t_end=10000, dt=0.01, params=TOP_PARAMS)
    with pytest.raises(lm.LieError, match="run 1: .*6 coordinates"):
        top.ensemble([starts[0], [1, 2]], t_end=1, dt=0.1, params=TOP_PARAMS)


def test_stability_and_equilibria_take_a_body_as_the_command_does(lie):
    circ = lm.load(SPECS / "circulation.lie").system("Circulation")
    args = ("stability", SPECS / "circulation.lie", "--system", "Circulation", "--param", "Gamma=1",
            "--body", "ellipse:1,0.5", "--format", "json")
    # Pure rotations below and between the two thresholds, and a translation.
    for at in ([0.1, 0, 0], [0.2, 0, 0], [0, 1, 0]):
        got = circ.stability(at, params={"Gamma": 1}, body="ellipse:1,0.5")
        want = circ._analysis(json.loads(lie(*args[:-4], "--at", ",".join(map(str, at)), *args[-4:])))
        assert got == want, at
    assert circ.stability([0.2, 0, 0], params={"Gamma": 1}, body=("ellipse", 1, 0.5))["verdict"] == "unstable"
    eq = circ.equilibria(at=[0.1, 0, 0], params={"Gamma": 1}, body="ellipse:1,0.5")
    want = json.loads(lie("equilibria", SPECS / "circulation.lie", "--system", "Circulation",
                          "--param", "Gamma=1", "--body", "ellipse:1,0.5", "--at", "0.1,0,0",
                          "--format", "json"))
    assert eq == circ._analysis(want)
    with pytest.raises(lm.LieError, match="give mass or body, not both"):
        circ.stability([0.1, 0, 0], params={"Gamma": 1}, mass=[1, 2, 3], body="ellipse:1,0.5")


def test_the_compiled_field_serves_solve_ivp(lie):
    from scipy.integrate import solve_ivp

    top = lm.load(TOP).system("HeavyTop")
    mu0 = [0.1, 0.2, 3.0, 0.0, 0.6, 0.8]
    f = top.rhs(TOP_PARAMS)
    assert f.coordinates == top.coordinates
    y = f(0.0, mu0)
    assert y.shape == (6,) and y.dtype == np.float64
    # The field is the equations' value, checked by SymPy.
    values = {sympy.Symbol(k): sympy.nsimplify(v) for k, v in {**dict(zip(top.coordinates, mu0)), **TOP_PARAMS}.items()}
    want = [float(e.subs(values)) for e in top.equations().values()]
    assert np.allclose(y, want, rtol=1e-15, atol=1e-15)
    jac = f.jacobian(0.0, mu0)
    step = 1e-7
    numeric = np.column_stack([(f(0, np.add(mu0, step * e)) - f(0, np.subtract(mu0, step * e))) / (2 * step)
                               for e in np.eye(6)])
    assert np.allclose(jac, numeric, atol=1e-6)
    sol = solve_ivp(f, (0, 10), mu0, method="DOP853", rtol=1e-10, atol=1e-10)
    run = top.simulate(mu0, t_end=10, dt=10, method="dop853", params=TOP_PARAMS, pose=False)
    assert np.max(np.abs(sol.y[:, -1] - run["states"][-1])) < 1e-7
    # An implicit method takes the exact Jacobian.
    radau = solve_ivp(f, (0, 1), mu0, method="Radau", rtol=1e-10, atol=1e-12, jac=f.jacobian)
    run = top.simulate(mu0, t_end=1, dt=1, method="dop853", params=TOP_PARAMS, pose=False)
    assert radau.success and np.max(np.abs(radau.y[:, -1] - run["states"][-1])) < 1e-7
    with pytest.raises(lm.LieError, match="y has 3 values; the system has 6 coordinates"):
        f(0, [1, 2, 3])


def test_bodies_are_the_commands(lie):
    b = lm.body("ellipse", 1, 0.5)
    cmd = json.loads(lie("body", "--format", "json", "ellipse", "--a", 1, "--b", 0.5))
    assert b["added_mass"].shape == (3, 3) and b["added_mass"].dtype == np.float64
    assert np.array_equal(b["added_mass"], np.array(cmd["added_mass"]))
    assert np.array_equal(b["mass_matrix"], np.array(cmd["mass_matrix"]))
    assert np.array_equal(b["conformal_centre"], np.array(cmd["conformal_centre"]))
    assert np.array_equal(lm.body("ellipse:1,0.5")["mass_matrix"], b["mass_matrix"])
    square = lm.body("polygon", [(0, 0), (1, 0), (1, 1), (0, 1)])
    assert square["error"].shape == (3, 3) and square["method"].startswith("panel method")
    with pytest.raises(lm.LieError, match="takes 2 number"):
        lm.body("ellipse", 1)


def test_a_long_run_releases_the_interpreter():
    body = lm.load(BODY).system("RigidBody")
    done = threading.Event()
    result = {}

    def run():
        result["r"] = body.simulate([1, 0.1, 0], t_end=10000, dt=0.01, method="rk4", every=1000)
        done.set()

    worker = threading.Thread(target=run)
    beats = 0
    worker.start()
    while not done.is_set():
        beats += 1
        done.wait(0.0005)
    worker.join()
    # The main thread ran Python while the run went on: many beats, not the one or two a held
    # interpreter allows.
    assert beats > 20, beats
    assert result["r"]["t"].shape == (1001,)


def test_the_readmes_python_example_runs_and_prints_what_it_says(capsys):
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "the README's Python section has a python block"
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(blocks[0], "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    printed = capsys.readouterr().out.splitlines()
    # Each print's comment in the README starts with what it prints.
    said = [line.split("# ", 1)[1] for line in blocks[0].splitlines()
            if line.startswith(("print(", "    print(")) and "# " in line]
    assert len(printed) == len(said) == 5
    for out, comment in zip(printed, said):
        assert comment.startswith(out), (out, comment)
