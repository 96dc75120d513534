//! The Julia module of a system.

use super::*;

pub(super) const JULIA_RESERVED: &[&str] = &[
    "baremodule",
    "begin",
    "break",
    "catch",
    "const",
    "continue",
    "do",
    "else",
    "elseif",
    "end",
    "export",
    "false",
    "finally",
    "for",
    "function",
    "global",
    "if",
    "import",
    "let",
    "local",
    "macro",
    "module",
    "quote",
    "return",
    "struct",
    "true",
    "try",
    "using",
    "while",
    "abstract",
    "mutable",
    "primitive",
    "type",
    "where",
    "in",
    "isa",
    "outer",
    // The arguments and locals of the generated functions.
    "du",
    "u",
    "p",
    "t",
    "mass",
    "velocity",
    // The functions they call (Base and LinearAlgebra).
    "Symmetric",
    "collect",
    "dot",
    "String",
];

/// The Julia variables of the names: ASCII identifiers as they are unless reserved (then with a
/// `_`), other names spelled in ASCII as in [`python_names`]; all distinct.
pub fn julia_names(names: &[String]) -> Vec<String> {
    safe_identifiers(names, JULIA_RESERVED)
}

/// `a//b` for a Julia rational: `Int` when it fits in 64 bits, `big"…"` otherwise.
pub(super) fn julia_rational(a: &Rational) -> String {
    let int = |s: String| {
        if s.trim_start_matches('-').len() < 19 {
            s
        } else {
            format!("big\"{s}\"")
        }
    };
    if a.is_integer() {
        int(a.numer_string())
    } else {
        format!("{}//{}", int(a.numer_string()), int(a.denom_string()))
    }
}

/// A polynomial as a Julia expression in the variables `vars`.
pub(super) fn julia_expr(p: &Polynomial, vars: &[String]) -> String {
    code_expr(p, vars, "^", &|a| {
        let r = julia_rational(a);
        if a.is_integer() {
            r
        } else {
            format!("({r})")
        }
    })
}

/// `x, y, z = u` and `a, b = p` (nothing for an empty list).
pub(super) fn julia_unpack(out: &mut String, names: &[String], n: usize, params: usize) {
    let comma = |k: usize| if k == 1 { "," } else { "" };
    if n > 0 {
        let _ = writeln!(out, "    {}{} = u", names[..n].join(", "), comma(n));
    }
    if params > 0 {
        let _ = writeln!(
            out,
            "    {}{} = p",
            names[n..n + params].join(", "),
            comma(params)
        );
    }
}

impl Equations {
    /// The Julia file of the equations (see [`Format::Julia`]). For a kinetic Hamiltonian the
    /// entries of the symmetric mass matrix (`mass_ij`, i ≤ j, row by row) follow the
    /// parameters in `p`, and the velocities are `M \\ u`.
    pub(super) fn julia_module(&self, name: &str) -> String {
        let c = self.coordinates();
        let n = self.len();
        let f = snake_case(name);
        let kinetic = self.in_gradient();
        let mut all: Vec<String> = c.symbols().names().to_vec();
        let mut mass_names = Vec::new();
        if kinetic {
            let user = all.len();
            for i in 0..n {
                for j in i..n {
                    // A name of its own: never a coordinate's or a parameter's.
                    let mut m = format!("mass_{}_{}", i + 1, j + 1);
                    while all[..user].contains(&m) {
                        m.push('_');
                    }
                    mass_names.push(m);
                }
            }
            all.extend(mass_names.iter().cloned());
        }
        let names = julia_names(&all);
        let np = c.parameters.len();
        let vars = &names[..c.symbols().len()];
        let mut out = String::new();
        let _ = writeln!(out, "# {name}: the equations of motion, for Julia.");
        let _ = writeln!(
            out,
            "# `{f}_rhs!(du, u, p, t)` is the in-place form DifferentialEquations.jl takes:"
        );
        let _ = writeln!(out, "# prob = ODEProblem({f}_rhs!, u0, (0.0, T), p).");
        if kinetic {
            let _ = writeln!(out, "using LinearAlgebra");
        }
        let list = |v: &[String]| {
            let q: Vec<String> = v.iter().map(|s| json_string(s)).collect();
            format!("[{}]", q.join(", "))
        };
        let mut pnames: Vec<String> = c.parameters.clone();
        pnames.extend(mass_names.iter().cloned());
        let _ = writeln!(out, "const {f}_coordinates = {}", list(&c.dual));
        let _ = writeln!(out, "const {f}_parameters = String{}", list(&pnames));
        let _ = writeln!(out);
        let unpack = |out: &mut String| {
            julia_unpack(out, &names, n, 0);
            let pv: Vec<String> = names[n..n + np]
                .iter()
                .chain(&names[c.symbols().len()..])
                .cloned()
                .collect();
            if !pv.is_empty() {
                let comma = if pv.len() == 1 { "," } else { "" };
                let _ = writeln!(out, "    {}{comma} = p", pv.join(", "));
            }
            if kinetic {
                let m = &names[c.symbols().len()..];
                let at = |i: usize, j: usize| {
                    let (a, b) = (i.min(j), i.max(j));
                    let k = a * n - a * (a + 1) / 2 + b;
                    m[k].clone()
                };
                let rows: Vec<String> = (0..n)
                    .map(|i| (0..n).map(|j| at(i, j)).collect::<Vec<_>>().join(" "))
                    .collect();
                let _ = writeln!(out, "    mass = [{}]", rows.join("; "));
                let _ = writeln!(out, "    velocity = Symmetric(mass) \\ collect(u)");
                let g = &names[n + np..n + np + n];
                let comma = if n == 1 { "," } else { "" };
                let _ = writeln!(out, "    {}{comma} = velocity", g.join(", "));
            }
        };
        let _ = writeln!(out, "function {f}_energy(u, p)");
        unpack(&mut out);
        match self.hamiltonian() {
            crate::Hamiltonian::Kinetic => {
                let _ = writeln!(out, "    return dot(collect(u), velocity) / 2");
            }
            crate::Hamiltonian::Polynomial(h) => {
                let _ = writeln!(out, "    return {}", julia_expr(h, vars));
            }
        }
        let _ = writeln!(out, "end");
        let _ = writeln!(out);
        let _ = writeln!(out, "function {f}_rhs!(du, u, p, t)");
        unpack(&mut out);
        for i in 0..n {
            let _ = writeln!(
                out,
                "    du[{}] = {}",
                i + 1,
                julia_expr(&self.rhs(i), vars)
            );
        }
        let _ = writeln!(out, "    return nothing");
        let _ = writeln!(out, "end");
        out
    }
}
