#!/usr/bin/env python3
"""This toolkit against the peers' fastest paths on the same exact work, on so(n), gl(n), se(n) and
the exceptional algebras G2 … E8 (their structure constants computed by GAP's SimpleLieAlgebra in
this script, so every program works on the same basis):

- the Jacobi check: GAP's TestJacobi on the structure-constants table;
- the Killing form: GAP's KillingMatrix, compared entry by entry;
- H²(g): GAP's Cocycles and Coboundaries of the trivial module; SymPy, the ranks of the coboundary maps δ₁ and δ₂ as sparse DomainMatrix over QQ
  (python-flint as SymPy's ground types where pip has it);
- the degree-2 Casimirs: SymPy, the nullspace of the linear system on the coefficients as a sparse
  DomainMatrix over QQ, the system built in its sparse polynomial ring QQ[μ]; GAP, KillingMatrix
  (the quadratic Casimir is the inverse Killing form: compared as such);
- the equations of a generic quadratic Hamiltonian: SymPy's sparse polynomial ring QQ[μ].

Every answer is compared before a ratio is printed: the same Jacobi verdict, the same dim H², a
Casimir space of the same dimension whose every element this script brackets to zero with every
coordinate (and, for GAP, proportional to the inverse Killing form), the same equations term by term.
A peer computation past the time limit is reported as a lower bound. Every side repeats a
computation while its runs total under a second and keeps the best (this toolkit at least three
runs, the peers at least one), so a microsecond computation is not timed cold on one side only.

Run from the repository root:  python3 benches/peers/exact_peers.py [--quick]
It installs SymPy and python-flint with pip and GAP with apt-get when they are missing.
"""
import importlib.util
import json
import os
import queue
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from fractions import Fraction

os.environ.setdefault("SYMPY_GROUND_TYPES", "flint")


def ensure(pkg, module=None):
    # Looked up, not imported: SymPy chooses its ground types when it is first imported, so
    # python-flint must be installed before anything imports SymPy.
    if importlib.util.find_spec(module or pkg) is None:
        subprocess.check_call([sys.executable, "-m", "pip", "install", "--quiet", pkg])


try:
    ensure("python-flint", "flint")
except subprocess.CalledProcessError:
    print("python-flint could not be installed; SymPy runs on its Python ground types")
ensure("sympy")
if shutil.which("gap") is None:
    subprocess.call(["apt-get", "install", "-y", "-q", "gap"], stdout=subprocess.DEVNULL)
HAVE_GAP = shutil.which("gap") is not None

import sympy  # noqa: E402
from sympy import QQ  # noqa: E402
from sympy.polys.matrices import DomainMatrix  # noqa: E402
from sympy.polys.rings import ring  # noqa: E402

LIMIT = 60  # seconds per peer computation


class Timeout(Exception):
    pass


def _alarm(_signum, _frame):
    raise Timeout()


signal.signal(signal.SIGALRM, _alarm)


REPEAT = 1.0  # seconds: every side repeats a computation while its runs total less


def timed(f):
    """The best wall time of the runs of `f` that fit in REPEAT seconds (at least one), and its
    value; (None, None) when a run passes the time limit."""
    best, total, v = None, 0.0, None
    while best is None or total < REPEAT:
        signal.alarm(LIMIT)
        t = time.perf_counter()
        try:
            v = f()
        except Timeout:
            return None, None
        finally:
            signal.alarm(0)
        d = time.perf_counter() - t
        best, total = d if best is None else min(best, d), total + d
    return best, v


def gap_run(code):
    with tempfile.NamedTemporaryFile("w", suffix=".g", delete=False) as f:
        # Long lines unbroken (a Killing matrix row of E8 is about 1000 characters).
        f.write("SizeScreen([4096, 100]);;\n" + code + "\nQUIT;\n")
        path = f.name
    try:
        return subprocess.run(
            ["gap", "-q", "-o", "8g", path], capture_output=True, text=True, timeout=4 * LIMIT
        ).stdout
    except subprocess.TimeoutExpired:
        return None
    finally:
        os.unlink(path)


def gap_timed(code, limit):
    """Runs GAP on `code`, which prints "go" just before the timed operation and one line after
    it; returns that line, "timeout" when it has not come `limit` seconds after "go" (so the
    operation took longer than `limit`), or None when GAP failed before."""
    with tempfile.NamedTemporaryFile("w", suffix=".g", delete=False) as f:
        f.write("SizeScreen([4096, 100]);;\n" + code + "\nQUIT;\n")
        path = f.name
    proc = subprocess.Popen(["gap", "-q", "-o", "8g", path], stdout=subprocess.PIPE, text=True)
    lines = queue.Queue()

    def read():
        for line in proc.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=read, daemon=True).start()
    try:
        first = lines.get(timeout=4 * LIMIT)
        if first is None or first.strip() != "go":
            return None
        return lines.get(timeout=limit)
    except queue.Empty:
        return "timeout"
    finally:
        proc.kill()
        proc.wait()
        os.unlink(path)


def gap_simple(kind, rank):
    """GAP's Chevalley basis of a simple algebra, as spec text."""
    out = gap_run(
        f"""L := SimpleLieAlgebra("{kind}", {rank}, Rationals);; T := StructureConstantsTable(Basis(L));;
n := Dimension(L);; Print("dim ", n, "\\n");
for i in [1..n] do for j in [i+1..n] do e := T[i][j];
  if Length(e[1]) > 0 then Print("b ", i, " ", j);
    for k in [1..Length(e[1])] do Print(" ", e[1][k], " ", e[2][k]); od; Print("\\n"); fi;
od; od;"""
    )
    lines = out.split("\n")
    n = int(lines[0].split()[1])
    names = [f"x{i}" for i in range(1, n + 1)]
    text = [f"algebra {kind}{rank} {{", "    basis " + ", ".join(names) + ";"]
    for line in lines[1:]:
        parts = line.split()
        if not parts or parts[0] != "b":
            continue
        i, j = int(parts[1]), int(parts[2])
        terms = [f"{parts[m + 1]}*x{parts[m]}" for m in range(3, len(parts), 2)]
        text.append(f"    [x{i}, x{j}] = {' + '.join(terms)};".replace("+ -", "- "))
    text.append("}")
    return f"{kind}{rank}", "\n".join(text) + "\n"


def lie_run(spec, name, derive):
    with tempfile.NamedTemporaryFile("w", suffix=".lie", delete=False) as f:
        f.write(spec)
        path = f.name
    try:
        out = subprocess.check_output(
            ["target/release/examples/peer_exact", path, name, derive], text=True
        )
    finally:
        os.unlink(path)
    return json.loads(out)


def structure(p):
    c = {}
    for i, j, k, v in p["structure_constants"]:
        c.setdefault((i, j), {})[k] = QQ(Fraction(v).numerator, Fraction(v).denominator)
        c.setdefault((j, i), {})[k] = -c[(i, j)][k]
    return c


def gap_table(p):
    """GAP code that sets T to the algebra's structure-constants table."""
    lines = [f"T := EmptySCTable({p['dim']}, 0, \"antisymmetric\");;"]
    for (i, j), v in sorted(structure(p).items()):
        if i < j:
            entry = ", ".join(f"{Fraction(str(c))}, {k + 1}" for k, c in sorted(v.items()))
            lines.append(f"SetEntrySCTable(T, {i + 1}, {j + 1}, [{entry}]);;")
    return lines


def gap_h2(p):
    """dim H² from GAP's Cocycles and Coboundaries of the trivial one-dimensional module (its own
    Lie algebra cohomology), one run, wall time in GAP, as (status, seconds, dim H²)."""
    lines = gap_table(p)
    lines.append(
        """L := LieAlgebraByStructureConstants(Rationals, T);;
V := LeftAlgebraModule(L, function(x, v) return 0 * v; end, FullRowSpace(Rationals, 1));;
Print("go\\n");
t := NanosecondsSinceEpoch();; zz := Cocycles(V, 2);; bb := Coboundaries(V, 2);;
t := NanosecondsSinceEpoch() - t;; Print("h2 ", Dimension(zz) - Dimension(bb), " ", t, "\\n");"""
    )
    out = gap_timed("\n".join(lines), LIMIT)
    if out is None or out == "timeout":
        return out or "failed", None, None
    _, h2, t = out.split()
    return "done", int(t) / 1e9, int(h2)


def gap_peer(p):
    """TestJacobi and KillingMatrix on the same table, wall times in GAP: the best of the runs
    that fit in a second (at least one; KillingMatrix on a fresh algebra each run, as GAP keeps
    it as an attribute)."""
    lines = gap_table(p)
    lines.append(
        """tj := -1;; total := 0;;
repeat t := NanosecondsSinceEpoch();; ok := TestJacobi(T);; d := NanosecondsSinceEpoch() - t;;
  if tj < 0 or d < tj then tj := d;; fi;; total := total + d;;
until total >= 10^9;;
Print("jacobi ", ok = true, " ", tj, "\\n");
tk := -1;; total := 0;;
repeat L := LieAlgebraByStructureConstants(Rationals, T);;
  t := NanosecondsSinceEpoch();; K := KillingMatrix(Basis(L));; d := NanosecondsSinceEpoch() - t;;
  if tk < 0 or d < tk then tk := d;; fi;; total := total + d;;
until total >= 10^9;;
Print("killing ", tk, "\\n");
for i in [1..Length(K)] do Print("K"); for x in K[i] do Print(" ", x); od; Print("\\n"); od;"""
    )
    out = gap_run("\n".join(lines))
    if out is None:
        return None
    res = {"K": []}
    for line in out.split("\n"):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "jacobi":
            res["jacobi"] = (parts[1] == "true", int(parts[2]) / 1e9)
        elif parts[0] == "killing":
            res["killing"] = int(parts[1]) / 1e9
        elif parts[0] == "K":
            res["K"].append([Fraction(x) for x in parts[1:]])
    return res


def poly(R, gens, terms):
    f = R.zero
    for c, factors in terms:
        m = R.one
        for v, e in factors:
            m *= gens[v] ** e
        f += m * QQ(Fraction(c).numerator, Fraction(c).denominator)
    return f


def sympy_h2(p):
    n = p["dim"]
    c = structure(p)
    pairs = {}
    for i in range(n):
        for j in range(i + 1, n):
            pairs[(i, j)] = len(pairs)

    def pair(a, b):
        return (pairs[(a, b)], 1) if a < b else (pairs[(b, a)], -1)

    rows = {}
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                row = {}
                for a, b, cc in ((i, j, k), (j, k, i), (k, i, j)):
                    for l, v in c.get((a, b), {}).items():
                        if l != cc:
                            col, s = pair(l, cc)
                            row[col] = row.get(col, QQ(0)) + s * v
                row = {k2: v for k2, v in row.items() if v}
                if row:
                    rows[len(rows)] = row
    d2 = DomainMatrix.from_dod(rows, (len(rows), len(pairs)), QQ) if rows else None
    r2 = d2.rank() if d2 is not None else 0
    d1 = {}
    for (i, j), v in c.items():
        if i < j:
            for k, x in v.items():
                d1.setdefault(k, {})[pairs[(i, j)]] = x
    r1 = DomainMatrix.from_dod(d1, (n, len(pairs)), QQ).rank() if d1 else 0
    return len(pairs) - r2 - r1


def lam(R, gens, c, i, j):
    return -sum((v * gens[k] for k, v in c.get((i, j), {}).items()), R.zero)


def sympy_casimirs(p):
    n = p["dim"]
    c = structure(p)
    R, *gens = ring(",".join(f"mu{i}" for i in range(n)), QQ)
    gens = list(gens)
    monos = list(gens) + [gens[i] * gens[j] for i in range(n) for j in range(i, n)]
    L = [[lam(R, gens, c, i, j) for j in range(n)] for i in range(n)]
    rows = {}
    for col, m in enumerate(monos):
        for i in range(n):
            di = m.diff(gens[i])
            if not di:
                continue
            for j in range(n):
                if L[i][j]:
                    for mono, v in (di * L[i][j]).terms():
                        r = rows.setdefault((j, mono), {})
                        r[col] = r.get(col, QQ(0)) + v
    rows = {key: {k: v for k, v in r.items() if v} for key, r in rows.items()}
    dod = {r: v for r, v in enumerate(v for v in rows.values() if v)}
    M = DomainMatrix.from_dod(dod, (len(dod), len(monos)), QQ)
    return M.nullspace().shape[0]


def casimirs_bracket_to_zero(p):
    n = p["dim"]
    c = structure(p)
    R, *gens = ring(",".join(f"mu{i}" for i in range(n)), QQ)
    gens = list(gens)
    for terms in p["casimirs"]:
        f = poly(R, gens, terms)
        grads = [f.diff(g) for g in gens]
        for j in range(n):
            if sum((grads[i] * lam(R, gens, c, i, j) for i in range(n)), R.zero):
                return False
    return True


def killing_agrees(p, K):
    """The quadratic Casimir, as a symmetric matrix Q, is a multiple of K⁻¹: Q K = s I."""
    n = p["dim"]
    if len(p["casimirs"]) != 1 or len(K) != n:
        return False
    Q = {}
    for c, factors in p["casimirs"][0]:
        v = Fraction(c)
        if len(factors) == 1 and factors[0][1] == 2:
            Q[(factors[0][0], factors[0][0])] = v
        elif len(factors) == 2:
            a, b = factors[0][0], factors[1][0]
            Q[(a, b)] = Q[(b, a)] = v / 2
        else:
            return False
    rows = {}
    for (a, b), v in Q.items():
        rows.setdefault(a, []).append((b, v))
    scale = None
    for a in range(n):
        for col in range(n):
            s = sum((v * K[b][col] for b, v in rows.get(a, [])), Fraction(0))
            if a == col:
                scale = s if scale is None else scale
                if s != scale or s == 0:
                    return False
            elif s != 0:
                return False
    return True


def sympy_derive(p):
    n = p["dim"]
    c = structure(p)
    R, *gens = ring(",".join(f"mu{i}" for i in range(n)), QQ)
    gens = list(gens)
    h = R.zero
    for i in range(n):
        for j in range(i, n):
            h += QQ(i + 2 * j + 1, i + 1) * gens[i] * gens[j]
    grads = [h.diff(g) for g in gens]
    return R, gens, [sum((lam(R, gens, c, i, j) * grads[j] for j in range(n)), R.zero) for i in range(n)]


def same_equations(p, res):
    R, gens, eqs = res
    return all(poly(R, gens, t) == e for t, e in zip(p["equations"], eqs))


def fmt(t):
    return f"> {LIMIT} s" if t is None else f"{t:.3e}"


def row(problem, name, dim, tl, tp, same, peer):
    if tp is None:
        ratio, note = f"> {LIMIT / tl:.0f}", "peer timed out"
    elif same:
        r = tp / tl
        ratio, note = (f"{r:.0f}" if r >= 10 else f"{r:.2g}"), "yes"
    else:
        ratio, note = "-", "NO: answers differ"
    print(f"{problem:<10} {peer:<22} {name:<6} {dim:>4} {tl:11.3e} {fmt(tp):>11} {ratio:>8}  {note}", flush=True)


def main():
    quick = "--quick" in sys.argv
    subprocess.check_call(["cargo", "build", "--quiet", "--release", "--example", "peer_exact"])
    algebras = []
    for fam, n in ([("so", 8), ("gl", 8), ("se", 8)] if not quick else [("so", 6)]):
        algebras.append((f"{fam}{n}", f"algebra {fam}{n} = {fam}({n});\n"))
    if HAVE_GAP:
        for kind, rank in ([("G", 2), ("F", 4), ("E", 6), ("E", 7), ("E", 8)] if not quick else [("G", 2)]):
            algebras.append(gap_simple(kind, rank))
    else:
        print("GAP is not installed: the exceptional algebras and the GAP rows are left out")
    from sympy.external.gmpy import GROUND_TYPES

    print(f"SymPy {sympy.__version__}, ground types {GROUND_TYPES}")
    print(f"{'problem':<10} {'peer (path)':<22} {'alg':<6} {'dim':>4} {'lie (s)':>11} {'peer (s)':>11} {'ratio':>8}  same answer")
    for name, spec in algebras:
        first = lie_run(spec, name, "--derive-time")
        dim = first["dim"]
        p = lie_run(spec, name, "--derive") if dim <= 78 else first
        s = p["seconds"]
        if HAVE_GAP:
            g = gap_peer(p)
            if g is not None:
                ok, tj = g["jacobi"]
                row("jacobi", name, dim, s["jacobi"], tj, ok == p["jacobi_ok"], "GAP TestJacobi")
                same = [[Fraction(x) for x in r] for r in p["killing"]] == g["K"]
                row("killing", name, dim, s["killing"], g["killing"], same, "GAP KillingMatrix")
                if p["semisimple"]:
                    row("casimir2", name, dim, s["casimirs"], g["killing"], killing_agrees(p, g["K"]), "GAP KillingMatrix")
            status, t, h2 = gap_h2(p)
            if status == "failed":
                print(f"h2 GAP: GAP failed before the computation on {name}")
            else:
                row("h2", name, dim, s["h2"], t, h2 == p["h2"], "GAP Cocycles")
        t, h2 = timed(lambda: sympy_h2(p))
        row("h2", name, dim, s["h2"], t, h2 == p["h2"], "SymPy DomainMatrix")
        t, k = timed(lambda: sympy_casimirs(p))
        row("casimir2", name, dim, s["casimirs"], t, k == len(p["casimirs"]) and casimirs_bracket_to_zero(p), "SymPy DomainMatrix")
        if "equations" in p:
            t, res = timed(lambda: sympy_derive(p))
            row("derive", name, dim, s["derive"], t, res is not None and same_equations(p, res), "SymPy ring QQ[mu]")
        else:
            print(f"{'derive':<10} {'(lie only)':<22} {name:<6} {dim:>4} {first['seconds']['derive']:11.3e}")


if __name__ == "__main__":
    main()
