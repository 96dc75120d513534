//! The equations of a system as text, LaTeX, JSON and Rust (and the dispatch to the SymPy and
//! Julia modules).

use super::*;

impl Equations {
    /// Renders the equations of the system `name` in a format.
    pub fn render(&self, name: &str, format: Format) -> String {
        let c = self.coordinates();
        let n = self.len();
        let expr =
            |p: &Polynomial, style: Style| render_polynomial(p, style, &styled_vars(c, style));
        let mut out = String::new();
        match format {
            Format::Text => {
                let dual: Vec<String> = c
                    .dual
                    .iter()
                    .map(|d| display_name(d, Style::Text))
                    .collect();
                let _ = writeln!(out, "system {name}");
                let _ = writeln!(out, "  coordinates: {}", dual.join(", "));
                match self.hamiltonian() {
                    crate::Hamiltonian::Kinetic => {
                        let _ = writeln!(out, "  hamiltonian: kinetic, H = ½ μᵀ M⁻¹ μ");
                    }
                    crate::Hamiltonian::Polynomial(h) => {
                        let _ = writeln!(out, "  hamiltonian: H = {}", expr(h, Style::Text));
                    }
                }
                if self.in_gradient() {
                    let grad: Vec<String> = c
                        .gradient
                        .iter()
                        .map(|d| display_name(d, Style::Text))
                        .collect();
                    let _ = writeln!(
                        out,
                        "  gradient: {} (= ∂H/∂{})",
                        grad.join(", "),
                        dual.join(", ∂H/∂")
                    );
                }
                if !c.parameters.is_empty() {
                    let ps: Vec<String> = c
                        .parameters
                        .iter()
                        .map(|d| display_name(d, Style::Text))
                        .collect();
                    let _ = writeln!(out, "  parameters: {}", ps.join(", "));
                }
                for (i, d) in dual.iter().enumerate() {
                    let _ = writeln!(out, "d{d}/dt = {}", expr(&self.rhs(i), Style::Text));
                }
                let verdict = conservation_verdict(
                    "H",
                    &self.energy_conservation(crate::MAX_RATE_WORK),
                    "Λ is antisymmetric",
                    |p| expr(p, Style::Text),
                );
                let _ = writeln!(out, "energy: {verdict}");
                if (0..n).any(|i| !self.magnetic_part(i).is_zero()) {
                    let _ = writeln!(out, "magnetic part:");
                    for (i, d) in dual.iter().enumerate() {
                        let m = self.magnetic_part(i);
                        if !m.is_zero() {
                            let _ = writeln!(out, "  d{d}/dt ⊃ {}", expr(m, Style::Text));
                        }
                    }
                }
            }
            Format::Latex => {
                let _ = writeln!(out, "% {name}");
                // Display math, ready to paste into a document that loads amsmath.
                let _ = writeln!(out, "\\[");
                let _ = writeln!(out, "\\begin{{aligned}}");
                for i in 0..n {
                    let end = if i + 1 < n { " \\\\" } else { "" };
                    let _ = writeln!(
                        out,
                        "  {} &= {}{end}",
                        latex_dot(&styled_vars(c, Style::Latex)[i]),
                        expr(&self.rhs(i), Style::Latex)
                    );
                }
                let _ = writeln!(out, "\\end{{aligned}}");
                let _ = writeln!(out, "\\]");
            }
            Format::Sympy => out.push_str(&self.sympy_module(name)),
            Format::Julia => out.push_str(&self.julia_module(name)),
            Format::Json => {
                let _ = write!(out, "{{\"system\": {}", json_string(name));
                let _ = write!(out, ", \"coordinates\": {}", json_list(&c.dual));
                let _ = write!(out, ", \"gradient\": {}", json_list(&c.gradient));
                let _ = write!(out, ", \"parameters\": {}", json_list(&c.parameters));
                let eqs: Vec<String> = (0..n)
                    .map(|i| {
                        format!(
                            "{}: {}",
                            json_string(&c.dual[i]),
                            json_string(&expr(&self.rhs(i), Style::Sympy))
                        )
                    })
                    .collect();
                let _ = write!(out, ", \"equations\": {{{}}}", eqs.join(", "));
                let mag: Vec<String> = (0..n)
                    .map(|i| {
                        format!(
                            "{}: {}",
                            json_string(&c.dual[i]),
                            json_string(&expr(self.magnetic_part(i), Style::Sympy))
                        )
                    })
                    .collect();
                let _ = write!(out, ", \"magnetic\": {{{}}}", mag.join(", "));
                out.push_str(&self.json_energy());
                let _ = writeln!(out, "}}");
            }
            Format::Rust => {
                let f = snake_case(name);
                let p = c.parameters.len();
                let _ = writeln!(
                    out,
                    "/// The right-hand side of the equations of motion of `{name}`."
                );
                let _ = writeln!(out, "///");
                let _ = writeln!(out, "/// `mu` = [{}]", c.dual.join(", "));
                if p > 0 {
                    let _ = writeln!(out, "/// `params` = [{}]", c.parameters.join(", "));
                }
                if self.in_gradient() {
                    let _ = writeln!(out, "/// `grad` = [{}] = ∂H/∂mu", c.gradient.join(", "));
                }
                let _ = write!(
                    out,
                    "#[allow(unused_variables, clippy::all)]\npub fn {f}_rhs(mu: &[f64; {n}]"
                );
                if self.in_gradient() {
                    let _ = write!(out, ", grad: &[f64; {n}]");
                }
                let _ = writeln!(out, ", params: &[f64; {p}]) -> [f64; {n}] {{");
                let _ = writeln!(out, "    [");
                for i in 0..n {
                    let _ = writeln!(out, "        {},", expr(&self.rhs(i), Style::Rust));
                }
                let _ = writeln!(out, "    ]");
                let _ = writeln!(out, "}}");
            }
        }
        out
    }
}

impl Equations {
    /// The JSON keys that say what the equations' strings mean: `"hamiltonian"` (H in the
    /// coordinates, or for a kinetic H `1/2*(μ·V)` in the velocities), for a kinetic H `"mass"`
    /// (the symmetric mass matrix's symbols, row by row) and `"momenta"` (μ = M V, which defines
    /// the velocities), and `"symbols"`: every name the strings use and what it is
    /// (`coordinate`, `parameter`, `velocity`, `mass entry`), so a consumer can parse them
    /// without guessing (`I` is a parameter, not SymPy's imaginary unit).
    fn json_energy(&self) -> String {
        let c = self.coordinates();
        let n = self.len();
        let p = c.parameters.len();
        // The names as the equations' strings write them: coordinates, parameters, velocities.
        let vars = styled_vars(c, Style::Sympy);
        let (dual, grad) = (&vars[..n], &vars[n + p..]);
        let mut out = String::new();
        let h = match self.hamiltonian() {
            crate::Hamiltonian::Polynomial(h) => render_polynomial(h, Style::Sympy, &vars),
            crate::Hamiltonian::Kinetic => {
                let terms: Vec<String> =
                    (0..n).map(|i| format!("{}*{}", dual[i], grad[i])).collect();
                format!("1/2*({})", terms.join(" + "))
            }
        };
        let _ = write!(out, ", \"hamiltonian\": {}", json_string(&h));
        let mut kinds = symbol_kinds(c);
        let mass = self.mass_symbols();
        if !mass.is_empty() {
            let at = |i: usize, j: usize| {
                mass.iter()
                    .find(|e| e.0 == (i.min(j), i.max(j)))
                    .map(|e| e.1.clone())
                    .unwrap_or_default()
            };
            let rows: Vec<String> = (0..n)
                .map(|i| json_list(&(0..n).map(|j| at(i, j)).collect::<Vec<_>>()))
                .collect();
            let _ = write!(out, ", \"mass\": [{}]", rows.join(", "));
            let momenta: Vec<String> = (0..n)
                .map(|i| {
                    let terms: Vec<String> = (0..n)
                        .map(|j| format!("{}*{}", at(i, j), grad[j]))
                        .collect();
                    format!(
                        "{}: {}",
                        json_string(&dual[i]),
                        json_string(&terms.join(" + "))
                    )
                })
                .collect();
            let _ = write!(out, ", \"momenta\": {{{}}}", momenta.join(", "));
            kinds.extend(grad.iter().map(|g| (g.clone(), "velocity")));
            kinds.extend(mass.into_iter().map(|e| (e.1, "mass entry")));
        }
        let _ = write!(out, ", \"symbols\": {}", json_symbols(&kinds));
        out
    }
}

impl Equations {
    /// The system `name` as a section of a LaTeX document: a title, its Hamiltonian (for a
    /// kinetic one `H = ½ μᵀ M⁻¹ μ` and the velocities it defines) and the equations as
    /// [`Format::Latex`] writes them. Every name goes through the same LaTeX forms as in the
    /// equations, so the section compiles with pdflatex whatever the names.
    pub fn latex_section(&self, name: &str) -> String {
        let c = self.coordinates();
        let vars = styled_vars(c, Style::Latex);
        let n = self.len();
        let title = display_name(name, Style::Latex);
        let mut out = format!("\\section*{{${title}$}}\n");
        match self.hamiltonian() {
            crate::Hamiltonian::Polynomial(h) => {
                let _ = writeln!(
                    out,
                    "\\[ H = {} \\]",
                    render_polynomial(h, Style::Latex, &vars)
                );
            }
            crate::Hamiltonian::Kinetic => {
                let p = c.parameters.len();
                let mu = vars[..n].join(", ");
                let v = vars[n + p..].join(", ");
                let _ = writeln!(
                    out,
                    "\\[ H = \\tfrac{{1}}{{2}}\\, \\mu^{{\\mathsf{{T}}}} M^{{-1}} \\mu, \\quad \\mu = ({mu}), \\quad ({v}) = M^{{-1}} \\mu \\]"
                );
            }
        }
        out.push_str(&self.render(name, Format::Latex));
        out
    }
}
