#!/usr/bin/env python3
"""This toolkit against SymPy on the same exact work: deriving the Lie-Poisson equations of a
generic quadratic Hamiltonian (Λ(μ)·∇H, expanded), the Jacobi check of the structure constants,
and the degree-2 Casimir search, on families of growing dimension. Each answer is compared before
a ratio is reported; the scaling exponent of each operation is fitted and printed.

Run from the repository root:  python3 benches/peers/sympy_compare.py [--quick]
SymPy is installed with pip when missing. A peer computation that runs past the time limit is
reported as a lower bound (">").
"""
import json
import math
import signal
import subprocess
import sys
import time


def ensure(pkg):
    try:
        __import__(pkg)
    except ImportError:
        subprocess.check_call([sys.executable, "-m", "pip", "install", "--quiet", pkg])


ensure("sympy")
import sympy as sp  # noqa: E402

LIMIT = 120  # seconds per peer computation


class Timeout(Exception):
    pass


def _alarm(_signum, _frame):
    raise Timeout()


signal.signal(signal.SIGALRM, _alarm)


def timed(f):
    signal.alarm(LIMIT)
    t = time.perf_counter()
    try:
        v = f()
        return time.perf_counter() - t, v
    except Timeout:
        return None, None
    finally:
        signal.alarm(0)


def lie_problem(family, n):
    out = subprocess.check_output(
        ["cargo", "run", "--quiet", "--release", "--example", "peer_problems", "--", family, str(n)],
        text=True,
    )
    return json.loads(out)


def structure(p):
    c = {}
    for i, j, k, v in p["structure_constants"]:
        c.setdefault((i, j), {})[k] = sp.Rational(v)
        c.setdefault((j, i), {})[k] = -sp.Rational(v)
    return c


def sympy_derive(p, mu):
    n = p["dim"]
    c = structure(p)
    h = sp.sympify(p["hamiltonian"], locals={f"mu{i}": mu[i] for i in range(n)})
    grad = [sp.diff(h, m) for m in mu]
    eqs = []
    for i in range(n):
        s = 0
        for j in range(n):
            lam = -sum(v * mu[k] for k, v in c.get((i, j), {}).items())
            s += lam * grad[j]
        eqs.append(sp.expand(s))
    return eqs


def sympy_jacobi(p):
    n = p["dim"]
    c = structure(p)

    def br(x, y):
        out = {}
        for a, xa in x.items():
            for b, yb in y.items():
                for k, v in c.get((a, b), {}).items():
                    out[k] = out.get(k, 0) + xa * yb * v
        return {k: v for k, v in out.items() if v != 0}

    e = [{i: sp.Integer(1)} for i in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                t = {}
                for a, b, cc in ((i, j, k), (j, k, i), (k, i, j)):
                    for key, v in br(br(e[a], e[b]), e[cc]).items():
                        t[key] = t.get(key, 0) + v
                if any(v != 0 for v in t.values()):
                    return False
    return True


def sympy_casimirs(p, mu):
    n = p["dim"]
    c = structure(p)
    monos = [mu[i] for i in range(n)] + [mu[i] * mu[j] for i in range(n) for j in range(i, n)]
    coeffs = sp.symbols(f"a0:{len(monos)}")
    C = sum(a * m for a, m in zip(coeffs, monos))
    eqs = []
    for j in range(n):
        s = 0
        for i in range(n):
            lam = -sum(v * mu[k] for k, v in c.get((i, j), {}).items())
            if lam != 0:
                s += sp.diff(C, mu[i]) * lam
        poly = sp.Poly(sp.expand(s), *mu)
        eqs.extend(poly.coeffs())
    if not eqs:
        return len(monos), C
    A, _ = sp.linear_eq_to_matrix(eqs, coeffs)
    return len(A.nullspace()), C


def same_equations(p, eqs, mu):
    loc = {f"mu{i}": mu[i] for i in range(p["dim"])}
    return all(sp.expand(sp.sympify(a, locals=loc) - b) == 0 for a, b in zip(p["equations"], eqs))


def casimirs_agree(p, mu, dim_sympy):
    # Same dimension, and each of the toolkit's Casimirs brackets to zero with every coordinate.
    n = p["dim"]
    c = structure(p)
    loc = {f"mu{i}": mu[i] for i in range(n)}
    for expr in p["casimirs"]:
        f = sp.sympify(expr, locals=loc)
        for j in range(n):
            s = sum(
                sp.diff(f, mu[i]) * -sum(v * mu[k] for k, v in c.get((i, j), {}).items())
                for i in range(n)
            )
            if sp.expand(s) != 0:
                return False
    return len(p["casimirs"]) == dim_sympy


def fit(points):
    pts = [(math.log(x), math.log(y)) for x, y in points if y and y > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    num = sum((p[0] - mx) * (p[1] - my) for p in pts)
    den = sum((p[0] - mx) ** 2 for p in pts)
    return num / den


def fmt(t):
    return f"> {LIMIT} s" if t is None else f"{t:.3e}"


def main():
    quick = "--quick" in sys.argv
    sizes = {
        "so": [4, 5, 6, 7] if not quick else [4, 5],
        "gl": [3, 4, 5] if not quick else [3],
        "se": [3, 4, 5, 6] if not quick else [3, 4],
        "heisenberg": [2, 4, 7, 10] if not quick else [2],
        "upper": [3, 4, 5, 6] if not quick else [3],
    }
    print(f"{'problem':<10} {'family':<11} {'dim':>4} {'lie (s)':>11} {'sympy (s)':>11} {'ratio':>9}  same answer")
    scaling = {}
    for family, ns in sizes.items():
        for n in ns:
            p = lie_problem(family, n)
            dim = p["dim"]
            mu = sp.symbols(f"mu0:{dim}")
            rows = []
            t, eqs = timed(lambda: sympy_derive(p, mu))
            rows.append(("derive", p["seconds"]["derive"], t, eqs is not None and same_equations(p, eqs, mu)))
            t, ok = timed(lambda: sympy_jacobi(p))
            rows.append(("jacobi", p["seconds"]["jacobi"], t, ok is not None and ok == p["jacobi_ok"]))
            t, res = timed(lambda: sympy_casimirs(p, mu))
            rows.append(("casimirs", p["seconds"]["casimirs"], t, res is not None and casimirs_agree(p, mu, res[0])))
            for name, tl, tp, same in rows:
                if tp is None:
                    ratio = f"> {LIMIT / tl:.0f}"
                    note = "peer timed out"
                elif same:
                    ratio = f"{tp / tl:.0f}"
                    note = "yes"
                else:
                    ratio = "-"
                    note = "NO: answers differ"
                print(f"{name:<10} {family:<11} {dim:>4} {tl:11.3e} {fmt(tp):>11} {ratio:>9}  {note}")
                scaling.setdefault((name, family), []).append((dim, tl, tp))
    print("\nscaling, time ∝ dim^k (fitted):")
    for (name, family), pts in scaling.items():
        k_lie = fit([(d, a) for d, a, _ in pts])
        k_py = fit([(d, b) for d, _, b in pts if b is not None])
        print(f"  {name:<10} {family:<11} lie k = {k_lie:5.2f}   sympy k = {k_py:5.2f}")


if __name__ == "__main__":
    main()
