"""Geometric mechanics on Lie algebras, from Python.

A thin layer over the Rust library ``lie-mechanics``: spec files are read and checked, equations
derived, Casimirs found, points judged and systems integrated by the same code as the ``lie``
command, with the command's messages. Exact results come back as SymPy expressions and
``fractions.Fraction``; runs come back as NumPy arrays.

    import lie_mechanics as lm
    top = lm.load("examples/specs/heavy_top.lie").system("HeavyTop")
    top.casimirs(2)          # [G1**2 + G2**2 + G3**2, G1*M1 + G2*M2 + G3*M3]
"""

from fractions import Fraction
import json
import numbers
import os

from . import _native
from ._native import LieError

__all__ = ["load", "body", "Spec", "Algebra", "System", "LieError"]


def _sympy():
    import sympy

    return sympy


def _number_text(value, what):
    """One number in the command's syntax (``3/2``, ``1.5``, ``2e-3``): ints, floats (by their
    shortest repr), Fractions, SymPy and NumPy numbers and such strings, never rounded."""
    if isinstance(value, bool):
        raise LieError(f"{what}: {value!r} is a bool, not a number")
    if isinstance(value, str):
        return value
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, float):
        return repr(float(value))
    mod = type(value).__module__ or ""
    if mod.startswith("sympy"):
        if getattr(value, "is_Rational", False):
            return f"{value.p}/{value.q}"
        if getattr(value, "is_Float", False):
            return str(value)
        raise LieError(f"{what}: {value} is not a number (give a rational or a float)")
    if mod.startswith("numpy"):
        if hasattr(value, "dtype") and value.dtype.kind in "iu":
            return str(int(value))
        return repr(float(value))
    if isinstance(value, numbers.Rational):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, numbers.Real):
        return repr(float(value))
    raise LieError(f"{what}: {value!r} is not a number; give numbers like 1.5, Fraction(3, 2) or \"3/2\"")


def _numbers_text(values, what):
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise LieError(f"{what}: give a list of numbers, not {values!r}")
    return [_number_text(v, f"{what}[{i}]") for i, v in enumerate(values)]


def _params_text(params):
    if params is None:
        return []
    if not isinstance(params, dict):
        raise LieError(f"params: give a dict of parameter values, like {{\"Gamma\": 1}}, not {params!r}")
    return [(str(k), _number_text(v, f"params[{k!r}]")) for k, v in params.items()]


def _fraction(text):
    return None if text is None else Fraction(text)


def load(path=None, *, text=None):
    """Reads a spec file (or spec ``text``) and checks it; a mistake raises ``LieError`` with the
    command's message and its ``line`` and ``column``."""
    if (path is None) == (text is None):
        raise LieError("give a spec file's path, or its text as load(text=...)")
    if text is None:
        path = os.fspath(path)
        size = os.path.getsize(path)
        if size > _native.MAX_SPEC_BYTES:
            raise LieError(f"{path} is {size} bytes long; the limit for a spec file is {_native.MAX_SPEC_BYTES} bytes")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        file = path
    else:
        file = "<text>"
    return Spec(_native.load(text, file), file)


class Spec:
    """A checked spec: its algebras and systems by name."""

    def __init__(self, native, file):
        self._native = native
        self.file = file

    @property
    def algebras(self):
        """The names of the algebras (those with parameters in their brackets last)."""
        return self._native.algebra_names()

    @property
    def systems(self):
        """The names of the systems (in a file of algebras alone, each algebra's plain one)."""
        return self._native.system_names()

    def algebra(self, name):
        """The algebra ``name``."""
        return Algebra(self, name)

    def system(self, name=None):
        """The system ``name`` (an algebra's name gives its plain Lie–Poisson system); with no
        name, the spec's only system."""
        if name is None:
            names = self.systems
            if len(names) != 1:
                raise LieError(f"the spec has {len(names)} systems ({', '.join(names)}); name one")
            name = names[0]
        return System(self, name)

    def __repr__(self):
        return f"<Spec {self.file}: algebras {self.algebras}, systems {self.systems}>"


class Algebra:
    """A checked Lie algebra of a spec."""

    def __init__(self, spec, name):
        self._spec = spec
        self.name = name
        (self.dimension, self.basis, self.dual, self.parameters) = spec._native.algebra_info(name)

    def check(self):
        """The verdict ``lie check`` prints on the algebra (a loaded spec has passed every check)."""
        return self._spec._native.verdict(self.name)

    def structure(self):
        """The non-zero structure constants: ``{(a, b): {c: Fraction}}`` for ``[a, b] = Σ c``,
        ``a`` before ``b`` in the basis."""
        out = {}
        for a, b, c, v in self._spec._native.structure(self.name):
            out.setdefault((a, b), {})[c] = Fraction(v)
        return out

    def cohomology(self):
        """The second cohomology: ``{"dimension", "cocycles", "coboundaries", "basis"}``, each
        basis element ``{(a, b): Fraction}`` (the cocycle's value on the pair)."""
        dim, z, b, basis = self._spec._native.cohomology(self.name)
        return {
            "dimension": dim,
            "cocycles": z,
            "coboundaries": b,
            "basis": [{(x, y): Fraction(v) for x, y, v in c} for c in basis],
        }

    def casimirs(self, degree):
        """The generating polynomial Casimirs up to ``degree`` of the algebra's Lie–Poisson
        bracket, as SymPy expressions in the dual coordinates."""
        return System(self._spec, self.name).casimirs(degree)

    def __repr__(self):
        return f"<Algebra {self.name}: dimension {self.dimension}, basis {self.basis}>"


class System:
    """A Lie–Poisson system of a spec: its equations, Casimirs, stability and runs."""

    def __init__(self, spec, name):
        self._spec = spec
        self.name = name
        self._doc = json.loads(spec._native.document(name))
        self.coordinates = self._doc["coordinates"]
        self.parameters = self._doc["parameters"]

    @property
    def symbols(self):
        """Every name the expressions use, as a SymPy symbol (coordinates, parameters and, for a
        kinetic system, velocities and mass entries)."""
        sp = _sympy()
        return {k: sp.Symbol(k) for k in self._doc["symbols"]}

    def _parse(self, text, extra=None):
        sp = _sympy()
        names = self.symbols
        if extra:
            names = {**names, **{k: sp.Symbol(k) for k in extra}}
        return sp.sympify(text, locals=names)

    def _document(self, mass):
        if mass is None:
            return self._doc
        return json.loads(self._spec._native.document(self.name, _numbers_text(mass, "mass")))

    def equations(self, mass=None):
        """The equations of motion ``{coordinate: SymPy expression}`` (for a kinetic system, in
        its velocities unless ``mass`` gives the mass matrix)."""
        d = self._document(mass)
        return {c: self._parse(e) for c, e in d["equations"].items()}

    def hamiltonian(self, mass=None):
        """The Hamiltonian as a SymPy expression."""
        return self._parse(self._document(mass)["hamiltonian"])

    def casimirs(self, degree, params=None):
        """The generating polynomial Casimirs up to ``degree`` (SymPy expressions), at the
        parameter values ``params`` when given."""
        _, gens = self._spec._native.casimirs(self.name, int(degree), _params_text(params) if params is not None else None)
        return [self._parse(g) for g in gens]

    def latex(self, mass=None):
        """The equations in LaTeX, as ``lie derive --format latex`` writes them."""
        m = None if mass is None else _numbers_text(mass, "mass")
        return self._spec._native.latex(self.name, m)

    def _repr_latex_(self):
        """The equations as display math for a notebook: the ``aligned`` block of ``latex()``
        between ``$$`` (MathJax's delimiters), without its comment line."""
        lines = [line for line in self.latex().splitlines()
                 if not line.startswith("%") and line.strip() not in ("\\[", "\\]")]
        return "$$\n" + "\n".join(lines).strip() + "\n$$"

    def _analysis(self, doc):
        """A document's exact numbers as Fractions and its expressions as SymPy's."""
        sp = _sympy()
        lam = sp.Symbol("lambda_")

        def point(p):
            if p.get("exact"):
                for key in ("point", "residual", "residual_tolerance"):
                    if p.get(key) is not None:
                        p[key] = [Fraction(x) for x in p[key]]
                if p.get("data_rounding") is not None:
                    p["data_rounding"] = Fraction(p["data_rounding"])
                if p.get("characteristic_polynomial") is not None:
                    p["characteristic_polynomial"] = sp.sympify(p["characteristic_polynomial"], locals={"lambda_": lam})
                ec = p.get("energy_casimir")
                if ec and ec.get("multipliers") is not None:
                    ec["multipliers"] = [Fraction(x) for x in ec["multipliers"]]
            return p

        if "equilibria" in doc:
            doc["leaf"]["casimirs"] = [self._parse(c) for c in doc["leaf"]["casimirs"]]
            doc["leaf"]["values"] = [Fraction(v) for v in doc["leaf"]["values"]]
            doc["equilibria"] = [point(p) for p in doc["equilibria"]]
            for f in doc["families"]:
                f["point"] = [Fraction(x) for x in f["point"]]
                f["tangent"] = [Fraction(x) for x in f["tangent"]]
                f["tangents"] = [[Fraction(x) for x in d] for d in f["tangents"]]
                f["at_point"] = point(f["at_point"])
            return doc
        return point(doc)

    def stability(self, at, params=None, conserved=(), degree=2, mass=None, body=None):
        """The exact verdict on the point ``at``, as ``lie stability --format json``'s document:
        ``verdict``, ``eigenvalues`` as ``[re, im]`` pairs, ``growth``, ``energy_casimir``, …;
        exact numbers as Fractions. ``conserved`` lists first integrals beside the Casimirs
        (polynomials in the coordinates and parameters, as text). A kinetic system takes its
        mass matrix exactly (``mass``) or from a planar ``body`` (``"ellipse:1,0.5"``, as ``lie
        stability --body``: the masses as floating point computes them, the verdict allowing for
        their rounding)."""
        doc = self._spec._native.stability(
            self.name,
            _numbers_text(at, "at"),
            _params_text(params),
            [str(c) for c in conserved],
            int(degree),
            None if mass is None else _numbers_text(mass, "mass"),
            None if body is None else _shape(body),
        )
        return self._analysis(json.loads(doc))

    def equilibria(self, at=None, casimir=None, params=None, degree=2, mass=None, body=None):
        """The equilibria on the leaf through ``at`` or where the generating Casimirs take the
        values ``casimir``, as ``lie equilibria --format json``'s document (a kinetic system's
        masses from ``mass`` or ``body``, as for ``stability``)."""
        doc = self._spec._native.equilibria(
            self.name,
            None if at is None else _numbers_text(at, "at"),
            None if casimir is None else _numbers_text(casimir, "casimir"),
            _params_text(params),
            int(degree),
            None if mass is None else _numbers_text(mass, "mass"),
            None if body is None else _shape(body),
        )
        return self._analysis(json.loads(doc))

    def branch(self, at, vary, to, params=None, steps=100, mass=None):
        """The branch of equilibria through ``at`` as ``vary`` (a parameter, from its value in
        ``params``, or a coordinate, from its value in ``at``) goes to ``to``, followed by
        pseudo-arclength continuation with every point judged, as ``lie continue --format json``
        writes it: ``complete``, ``closed``, ``unlocated`` (``from``, ``to``: consecutive points
        between which a change could not be located), ``undefined_at``, ``branch`` (``value``,
        ``point``, ``verdict``, ``eigenvalues`` at each point) and ``bifurcations`` (``value``,
        ``kind``: ``fold``, ``branch point``, ``Hamiltonian–Hopf``, ``collision off the axis`` or
        ``definiteness``, ``point``, and
        where the branch's point does not move, ``exact``, the value as a SymPy number, and
        ``factor``, the factor of the conditions it is a root of). The interpreter is released
        while it runs."""
        doc = json.loads(self._spec._native.branch(
            self.name,
            _numbers_text(at, "at"),
            str(vary),
            _number_text(to, "to"),
            int(steps),
            _params_text(params),
            None if mass is None else _numbers_text(mass, "mass"),
        ))
        sp = _sympy()
        names = {k: sp.Symbol(k) for k in doc.get("symbols", {})}
        for b in doc["bifurcations"]:
            if "exact" in b:
                b["exact"] = sp.sympify(b["exact"], locals=names)
                b["factor"] = sp.sympify(b["factor"], locals=names)
        return doc

    def simulate(self, mu0, t_end, dt, method="midpoint", params=None, mass=None, body=None,
                 every=1, atol=1e-10, rtol=1e-10, pose=True):
        """Integrates the system from ``mu0`` to ``t_end`` by ``method`` (``rk4``, ``dopri``,
        ``dop853``, ``midpoint``, ``splitting``) with step ``dt`` (the adaptive methods take
        ``atol`` and ``rtol``), keeping every ``every``-th step, as ``lie simulate`` does. Returns
        ``{"t", "states", "pose", "energy", "casimirs", "columns", "casimir_names", "warnings"}``:
        ``t`` a 1-D array, ``states`` one row per sample and one column per coordinate, ``pose``
        the body's pose (``x, y, theta`` on se(2); ``x, y, z, rx, ry, rz`` on se(3)) or ``None``.
        The interpreter is released while it runs."""
        import numpy as np

        if isinstance(every, bool) or not isinstance(every, numbers.Integral) or every < 1:
            raise LieError(f"every must be a whole number ≥ 1 (keep every n-th step), got {every!r}")
        mass_values, body_values = self._masses(mass, body)
        columns, rows, data, warnings = self._spec._native.simulate(
            self.name,
            _numbers_text(mu0, "mu0"),
            _number_text(t_end, "t_end"),
            _number_text(dt, "dt"),
            str(method),
            _params_text(params),
            mass_values,
            body_values,
            int(every),
            float(atol),
            float(rtol),
            bool(pose),
        )
        return self._run(columns, rows, data, warnings)

    def _run(self, columns, rows, data, warnings):
        import numpy as np

        table = np.frombuffer(data, dtype=np.float64).reshape(rows, len(columns))
        n = len(self.coordinates)
        h = columns.index("H")
        return {
            "t": table[:, 0],
            "states": table[:, 1:1 + n],
            "pose": table[:, 1 + n:h] if h > 1 + n else None,
            "energy": table[:, h],
            "casimirs": table[:, h + 1:],
            "columns": columns,
            "casimir_names": columns[h + 1:],
            "warnings": list(warnings),
        }

    def ensemble(self, starts, t_end, dt, method="midpoint", params=None, start_params=None,
                 mass=None, body=None, every=1, atol=1e-10, rtol=1e-10, pose=True):
        """Runs from each of ``starts`` (one initial momentum per row, like ``lie simulate
        --ensemble``), the system derived and compiled once and the runs sharing every core;
        ``start_params``, one dict per start, gives parameter values of its own over ``params``.
        Returns one dict per start, as ``simulate`` returns it. The rows of all the runs together
        stay within ``lie simulate``'s limit (10⁶; keep every n-th step with ``every``)."""
        if isinstance(every, bool) or not isinstance(every, numbers.Integral) or every < 1:
            raise LieError(f"every must be a whole number ≥ 1 (keep every n-th step), got {every!r}")
        if isinstance(starts, (str, bytes)) or not hasattr(starts, "__iter__"):
            raise LieError(f"starts: give a list of initial momenta, not {starts!r}")
        rows = [_numbers_text(s, f"starts[{k}]") for k, s in enumerate(starts)]
        own = None
        if start_params is not None:
            own = [_params_text(p) for p in start_params]
        mass_values, body_values = self._masses(mass, body)
        columns, runs = self._spec._native.ensemble(
            self.name,
            rows,
            own,
            _number_text(t_end, "t_end"),
            _number_text(dt, "dt"),
            str(method),
            _params_text(params),
            mass_values,
            body_values,
            int(every),
            float(atol),
            float(rtol),
            bool(pose),
        )
        return [self._run(columns, n, data, warnings) for n, data, warnings in runs]

    def section(self, mu0, where, t_end, dt=None, direction="up", params=None, mass=None,
                body=None, atol=1e-12, rtol=1e-12):
        """The crossings of the level ``where`` (``"EXPR=VALUE"``, polynomials in the
        coordinates and parameters) by the run from ``mu0`` to ``t_end``, in ``direction``
        (``"up"``, ``"down"`` or ``"both"``), as ``lie section`` finds them: each the root of the
        level along one Dormand–Prince step (at ``atol``, ``rtol``; steps of at most ``dt``,
        ``t_end / 100`` by default). Returns ``{"t", "points"}``: ``t`` a 1-D array, ``points`` one
        row per crossing and one column per coordinate. The interpreter is released while it
        runs."""
        import numpy as np

        mass_values, body_values = self._masses(mass, body)
        rows, data = self._spec._native.section(
            self.name,
            _numbers_text(mu0, "mu0"),
            str(where),
            _number_text(t_end, "t_end"),
            None if dt is None else _number_text(dt, "dt"),
            str(direction),
            _params_text(params),
            mass_values,
            body_values,
            float(atol),
            float(rtol),
        )
        table = np.frombuffer(data, dtype=np.float64).reshape(rows, 1 + len(self.coordinates))
        return {"t": table[:, 0], "points": table[:, 1:]}

    def lyapunov(self, mu0, t_end, interval=1, method="dop853", dt=None, params=None, mass=None,
                 body=None, atol=1e-10, rtol=1e-10):
        """The largest Lyapunov exponent of the run from ``mu0`` to ``t_end``, as ``lie
        lyapunov`` estimates it: Benettin's method on the tangent equation with the exact
        Jacobian, renormalized every ``interval``, integrated by ``method`` (``dop853``,
        ``dopri`` at ``atol`` and ``rtol``, or ``rk4`` with steps ``dt``, ``interval / 100`` by
        default). Returns ``{"exponent", "spread", "t", "estimates"}``: the final estimate, the
        least and greatest estimate over the second half of the run, and the estimate at each
        renormalization time (1-D arrays)."""
        import numpy as np

        mass_values, body_values = self._masses(mass, body)
        times, estimates = self._spec._native.lyapunov(
            self.name,
            _numbers_text(mu0, "mu0"),
            _number_text(t_end, "t_end"),
            _number_text(interval, "interval"),
            str(method),
            None if dt is None else _number_text(dt, "dt"),
            _params_text(params),
            mass_values,
            body_values,
            float(atol),
            float(rtol),
        )
        t = np.asarray(times, dtype=np.float64)
        e = np.asarray(estimates, dtype=np.float64)
        late = e[t >= t[-1] / 2] if len(t) else e
        return {
            "exponent": float(e[-1]) if len(e) else float("nan"),
            "spread": (float(late.min()), float(late.max())) if len(late) else None,
            "t": t,
            "estimates": e,
        }

    def _masses(self, mass, body_shape):
        if mass is not None and body_shape is not None:
            raise LieError("give mass or body, not both")
        if body_shape is not None:
            m = body_shape if isinstance(body_shape, dict) else body(body_shape)
            return None, [repr(float(x)) for x in m["mass_matrix"].ravel()]
        return (None if mass is None else _numbers_text(mass, "mass")), None

    def rhs(self, params=None, mass=None, body=None):
        """The system's vector field compiled at ``params`` (and ``mass`` or ``body`` for a
        kinetic system): ``f(t, y)`` returns ``dy/dt`` as a NumPy array, for SciPy's
        ``solve_ivp``; ``f.jacobian(t, y)`` the Jacobian."""
        mass_values, body_values = self._masses(mass, body)
        return _Rhs(self._spec._native.rhs(self.name, _params_text(params), mass_values, body_values))

    def __repr__(self):
        return f"<System {self.name}: coordinates {self.coordinates}, parameters {self.parameters}>"


class _Rhs:
    """A compiled vector field ``f(t, y) -> dy/dt``."""

    def __init__(self, native):
        self._native = native
        self.coordinates = native.coordinates

    def __call__(self, t, y):
        import numpy as np

        return np.asarray(self._native(float(t), [float(v) for v in y]), dtype=np.float64)

    def jacobian(self, t, y):
        """The Jacobian ``∂f_i/∂y_k`` at ``y``, an ``n × n`` array."""
        import numpy as np

        n = len(self.coordinates)
        return np.asarray(self._native.jacobian_flat(float(t), [float(v) for v in y]), dtype=np.float64).reshape(n, n)


def body(shape, *values, rho=1, body_density=None):
    """The masses of a planar body in potential flow: ``shape`` is ``circle``, ``ellipse``,
    ``plate``, ``joukowski``, ``karman-trefftz`` or ``polygon`` with its numbers (``body("ellipse",
    1, 0.5)``, or the command's ``body("ellipse:1,0.5")``; a polygon's points as ``[(x, y), …]``).
    Returns NumPy arrays ``added_mass``, ``body_mass``, ``mass_matrix`` (3 × 3, basis Ω, Vx, Vy)
    and ``conformal_centre``, with ``area``, ``mass``, ``inertia``, ``method`` and ``error`` (the
    panel method's estimate, or ``None``)."""
    import numpy as np

    kind, nums = _shape(shape, *values)
    d = _native.body(kind, nums, float(rho), None if body_density is None else float(body_density))
    for key in ("added_mass", "body_mass", "mass_matrix", "conformal_centre"):
        d[key] = np.array(d[key], dtype=np.float64)
    if d["error"] is not None:
        d["error"] = np.array(d["error"], dtype=np.float64)
    return d


def _shape(shape, *values):
    """A body's shape as the native layer takes it: its kind and its numbers, from
    ``"ellipse:1,0.5"``, ``("ellipse", 1, 0.5)`` or ``shape, *values``."""
    if isinstance(shape, (tuple, list)) and not values:
        shape, values = shape[0], tuple(shape[1:])
    kind = str(shape)
    if ":" in kind and not values:
        kind, rest = kind.split(":", 1)
        values = tuple(v for v in rest.split(",") if v.strip())
    if kind == "polygon" and len(values) == 1 and not isinstance(values[0], (str, numbers.Real)):
        values = tuple(c for point in values[0] for c in point)
    return kind, [_native_f64(v, f"body {kind}") for v in values]


def _native_f64(value, what):
    return _native.read_f64(_number_text(value, what), what)
