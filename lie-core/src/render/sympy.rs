//! The SymPy module of a system: a closed ODE in the coordinates and parameters, exact rationals.

use super::*;

impl Equations {
    /// For a kinetic Hamiltonian, the symbols of the symmetric mass matrix's entries `(i, j)`,
    /// `i ≤ j`: `mass_ij` (`mass_i_j` from dimension 10), each never the name of a coordinate,
    /// parameter or velocity (underscores are appended until it is not). Empty for a
    /// polynomial Hamiltonian.
    pub(super) fn mass_symbols(&self) -> Vec<((usize, usize), String)> {
        if !self.in_gradient() {
            return Vec::new();
        }
        let n = self.len();
        let user = self.coordinates().symbols().names().to_vec();
        let mut out = Vec::new();
        for i in 0..n {
            for j in i..n {
                let mut m = if n < 10 {
                    format!("mass_{}{}", i + 1, j + 1)
                } else {
                    format!("mass_{}_{}", i + 1, j + 1)
                };
                while user.contains(&m) {
                    m.push('_');
                }
                out.push(((i, j), m));
            }
        }
        out
    }

    /// The SymPy module of the equations: `coordinates` and `parameters` (lists of symbols), `H`,
    /// and `rhs`, the ODE `d/dt coordinates = rhs`, for a polynomial Hamiltonian closed in the
    /// coordinates and parameters that `lambdify(coordinates + parameters, rhs)` takes (and
    /// `equations`, the same as a dict).
    ///
    /// For a kinetic Hamiltonian, whose equations are in the velocities `V = ∂H/∂μ`, the entries
    /// of the symmetric mass matrix are symbols `mass_ij` (i ≤ j) listed in `parameters`, the
    /// velocities are symbols of their own (`velocities`, tied to the coordinates by
    /// `momenta = M V`), `rhs` and `H = ½ μ·V` are written in them, and `velocity_solution()`
    /// gives `V = M⁻¹ μ` by SymPy's LU solve for those who want the equations in the coordinates
    /// alone: nothing is inverted on import, so the module loads at once whatever the dimension.
    /// With a numeric mass matrix, make the Hamiltonian a polynomial first
    /// ([`crate::Hamiltonian::kinetic_polynomial`]), as `lie derive --mass` does.
    pub(super) fn sympy_module(&self, name: &str) -> String {
        let c = self.coordinates();
        let n = self.len();
        let kinetic = self.in_gradient();
        let mut names: Vec<String> = c.symbols().names().to_vec();
        let entries = self.mass_symbols();
        let mass: Vec<(usize, usize)> = entries.iter().map(|e| e.0).collect();
        names.extend(entries.into_iter().map(|e| e.1));
        let reserved: Vec<&str> = python_reserved()
            .chain(SYMPY_MODULE_NAMES.iter().copied())
            .collect();
        let py = safe_identifiers(&names, &reserved);
        let dual = &py[..n];
        let params = &py[n..n + c.parameters.len()];
        let grad = &py[n + c.parameters.len()..n + c.parameters.len() + c.gradient.len()];
        let masses = &py[n + c.parameters.len() + c.gradient.len()..];
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# {name}: the equations of motion, exact, for SymPy: d/dt coordinates = rhs."
        );
        let _ = writeln!(out, "from sympy import Matrix, Rational, symbols");
        let _ = writeln!(out);
        let declare = |out: &mut String, vars: &[String], syms: &[String]| {
            if vars.is_empty() {
                return;
            }
            // `symbols("x,")` is a tuple of one, as `x, = …` unpacks.
            let comma = if vars.len() == 1 { "," } else { "" };
            let _ = writeln!(
                out,
                "{}{comma} = symbols(\"{}{comma}\")",
                vars.join(", "),
                syms.join(" ")
            );
        };
        declare(&mut out, dual, &c.dual);
        declare(&mut out, params, &c.parameters);
        let mass_syms: Vec<String> = names[names.len() - mass.len()..].to_vec();
        if kinetic {
            declare(&mut out, grad, &c.gradient);
        }
        declare(&mut out, masses, &mass_syms);
        let _ = writeln!(out);
        let _ = writeln!(out, "coordinates = [{}]", dual.join(", "));
        let all_params: Vec<String> = params.iter().chain(masses).cloned().collect();
        let _ = writeln!(out, "parameters = [{}]", all_params.join(", "));
        let symbols = c.symbols();
        let exact = |p: &Polynomial| sympy_exact_in(p, &py[..symbols.len()]);
        if kinetic {
            let at = |i: usize, j: usize| {
                let k = mass
                    .iter()
                    .position(|&(a, b)| (a, b) == (i.min(j), i.max(j)))
                    .expect("every pair");
                masses[k].clone()
            };
            let rows: Vec<String> = (0..n)
                .map(|i| {
                    let r: Vec<String> = (0..n).map(|j| at(i, j)).collect();
                    format!("[{}]", r.join(", "))
                })
                .collect();
            let _ = writeln!(out);
            for line in [
                "# The mass matrix M (symmetric) and the velocities V = ∂H/∂μ = M⁻¹ μ, symbols of their own",
                "# tied to the coordinates by μ = M V (`momenta`). rhs and H are written in them: integrate",
                "# `lambdify(coordinates + velocities + parameters, rhs)` with V solved from M V = μ numerically,",
                "# or substitute `velocity_solution()` for rhs in the coordinates alone (SymPy's LU solve, whose",
                "# expressions grow quickly with the dimension).",
            ] {
                let _ = writeln!(out, "{line}");
            }
            let _ = writeln!(out, "mass = Matrix([{}])", rows.join(", "));
            let _ = writeln!(out, "velocities = [{}]", grad.join(", "));
            let _ = writeln!(out, "momenta = list(mass * Matrix(velocities))");
            let half: Vec<String> = dual
                .iter()
                .zip(grad)
                .map(|(m, v)| format!("{m}*{v}"))
                .collect();
            let _ = writeln!(out, "H = Rational(1, 2)*({})", half.join(" + "));
            let _ = writeln!(out);
            let _ = writeln!(out);
            let _ = writeln!(out, "def velocity_solution():");
            let _ = writeln!(
                out,
                "    \"\"\"{{V: (M⁻¹ μ)_i}}: `e.xreplace(velocity_solution())` is e in the coordinates and parameters.\"\"\""
            );
            let _ = writeln!(
                out,
                "    return dict(zip(velocities, mass.LUsolve(Matrix(coordinates))))"
            );
            let _ = writeln!(out);
        } else if let crate::Hamiltonian::Polynomial(h) = self.hamiltonian() {
            let _ = writeln!(out, "H = {}", exact(h));
        }
        let _ = writeln!(out);
        let _ = writeln!(out, "rhs = [");
        for i in 0..n {
            let _ = writeln!(out, "    {},  # d{}/dt", exact(&self.rhs(i)), c.dual[i]);
        }
        let _ = writeln!(out, "]");
        let _ = writeln!(out, "equations = dict(zip(coordinates, rhs))");
        out
    }
}

/// A SymPy expression with exact rationals (`Rational(p, q)`); `vars[i]` is the Python name of
/// variable `i`.
pub(super) fn sympy_exact_in(p: &Polynomial, vars: &[String]) -> String {
    code_expr(p, vars, "**", &|a| {
        if a.is_integer() {
            a.to_string()
        } else {
            format!("Rational({}, {})", a.numer_string(), a.denom_string())
        }
    })
}

/// A polynomial as source code: `*` between factors, `pow` for powers, `number` for each
/// coefficient's absolute value, the parameters in a denominator after a `/` (in parentheses
/// when there are several, or the one is a power written with `*`).
pub(super) fn code_expr(
    p: &Polynomial,
    vars: &[String],
    pow: &str,
    number: &dyn Fn(&Rational) -> String,
) -> String {
    if p.is_zero() {
        return "0".to_string();
    }
    let power = |v: usize, e: u32| {
        if e == 1 {
            vars[v].clone()
        } else {
            format!("{}{pow}{e}", vars[v])
        }
    };
    let mut out = String::new();
    for (k, (m, c)) in p.terms().enumerate() {
        out.push_str(match (k, c.is_negative()) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => " - ",
            (_, false) => " + ",
        });
        let a = c.abs();
        let mut factors: Vec<String> = Vec::new();
        let num: Vec<String> = m.numerator().map(|(v, e)| power(v, e)).collect();
        if !a.is_one() || num.is_empty() {
            factors.push(number(&a));
        }
        factors.extend(num);
        out.push_str(&factors.join("*"));
        let den: Vec<String> = m.denominator().map(|(v, e)| power(v, e)).collect();
        match den.as_slice() {
            [] => {}
            [one] if !one.contains('*') => {
                out.push('/');
                out.push_str(one);
            }
            _ => {
                let _ = write!(out, "/({})", den.join("*"));
            }
        }
    }
    out
}

/// A SymPy expression with exact rationals (`Rational(p, q)`) for use in a Python module.
pub(super) fn sympy_exact(p: &Polynomial, c: &Coordinates) -> String {
    sympy_exact_in(p, &python_names(c.symbols().names()))
}

/// One SymPy module of several systems, each in a namespace of its own: the system's module
/// (as [`Equations::render`] writes it for [`Format::Sympy`]) inside a function whose names it
/// returns as a `SimpleNamespace`, bound to the system's name (made a Python identifier that is
/// no builtin, `systems` or a helper's); `systems` maps each system's name to its namespace, so
/// `systems["Circulation"].rhs` is that system's right-hand side and no system's names replace
/// another's.
pub fn sympy_systems(systems: &[(&str, &Equations)]) -> String {
    let names: Vec<String> = systems.iter().map(|(n, _)| n.to_string()).collect();
    let reserved: Vec<&str> = python_reserved()
        .chain(SYMPY_MODULE_NAMES.iter().copied())
        .chain(["systems", "SimpleNamespace"])
        .collect();
    let py = safe_identifiers(&names, &reserved);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# {}: each system's equations in a namespace of its own; `systems` maps each name to it.",
        names.join(", ")
    );
    let _ = writeln!(out, "from types import SimpleNamespace");
    for (k, (name, eq)) in systems.iter().enumerate() {
        let _ = writeln!(out);
        let _ = writeln!(out);
        let _ = writeln!(out, "def _system_{k}():");
        for line in eq.sympy_module(name).lines() {
            if line.is_empty() {
                let _ = writeln!(out);
            } else {
                let _ = writeln!(out, "    {line}");
            }
        }
        let _ = writeln!(out, "    _names = dict(locals())");
        let _ = writeln!(
            out,
            "    helpers = (\"_names\", \"Matrix\", \"Rational\", \"symbols\")"
        );
        let _ = writeln!(
            out,
            "    return SimpleNamespace(**{{k: v for k, v in _names.items() if k not in helpers}})"
        );
    }
    let _ = writeln!(out);
    let _ = writeln!(out);
    for (k, p) in py.iter().enumerate() {
        let _ = writeln!(out, "{p} = _system_{k}()");
    }
    let entries: Vec<String> = names
        .iter()
        .zip(&py)
        .map(|(n, p)| format!("{}: {p}", json_string(n)))
        .collect();
    let _ = writeln!(out, "systems = {{{}}}", entries.join(", "));
    out
}
