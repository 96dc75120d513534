//! Renderers: equations and Casimirs as plain text (Unicode names), LaTeX, SymPy, JSON and Rust.
//!
//! Every renderer is deterministic byte for byte: terms come in the canonical order of
//! [`Polynomial`], variables in the layout of [`Coordinates`], and nothing depends on hashing.
//!
//! Names carry a display form derived from their spelling: a Greek letter's name becomes the letter
//! (`Pi` → `Π` in text, `\Pi` in LaTeX), and in LaTeX a short tail becomes a subscript
//! (`Px` → `P_{x}`, `mu_Omega` → `\mu_{\Omega}`).

use std::fmt::Write as _;

use crate::equations::Equations;
use crate::poisson::Coordinates;
use crate::{Monomial, Polynomial, Rational};

/// An output style for expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Style {
    /// Unicode names, `·` for products, superscript powers, `−` for minus.
    Text,
    /// LaTeX math.
    Latex,
    /// SymPy-parsable: `*`, `**`, rationals as `p/q`.
    Sympy,
    /// Rust `f64` expressions.
    Rust,
}

/// An output format for whole documents.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// Plain text with Unicode names.
    Text,
    /// LaTeX (`\dot{\Pi} = …`).
    Latex,
    /// A Python module that builds the expressions with SymPy.
    Sympy,
    /// JSON with expressions in SymPy syntax.
    Json,
    /// Rust source for a right-hand-side function.
    Rust,
    /// A Julia file: `rhs!(du, u, p, t)` in the in-place form of DifferentialEquations.jl, the
    /// energy, and the names of `u` and `p`; exact rationals as `p//q`.
    Julia,
}

impl Format {
    /// Parses `text`, `latex`, `sympy`, `json`, `rust` or `julia`.
    pub fn parse(s: &str) -> Option<Format> {
        Some(match s {
            "text" => Format::Text,
            "latex" => Format::Latex,
            "sympy" => Format::Sympy,
            "json" => Format::Json,
            "rust" => Format::Rust,
            "julia" => Format::Julia,
            _ => return None,
        })
    }
}

const GREEK: [(&str, &str, &str); 35] = [
    ("alpha", "α", "\\alpha"),
    ("beta", "β", "\\beta"),
    ("gamma", "γ", "\\gamma"),
    ("delta", "δ", "\\delta"),
    ("epsilon", "ε", "\\epsilon"),
    ("zeta", "ζ", "\\zeta"),
    ("eta", "η", "\\eta"),
    ("theta", "θ", "\\theta"),
    ("iota", "ι", "\\iota"),
    ("kappa", "κ", "\\kappa"),
    ("lambda", "λ", "\\lambda"),
    ("mu", "μ", "\\mu"),
    ("nu", "ν", "\\nu"),
    ("xi", "ξ", "\\xi"),
    ("pi", "π", "\\pi"),
    ("rho", "ρ", "\\rho"),
    ("sigma", "σ", "\\sigma"),
    ("tau", "τ", "\\tau"),
    ("upsilon", "υ", "\\upsilon"),
    ("phi", "φ", "\\phi"),
    ("chi", "χ", "\\chi"),
    ("psi", "ψ", "\\psi"),
    ("omega", "ω", "\\omega"),
    ("Gamma", "Γ", "\\Gamma"),
    ("Delta", "Δ", "\\Delta"),
    ("Theta", "Θ", "\\Theta"),
    ("Lambda", "Λ", "\\Lambda"),
    ("Xi", "Ξ", "\\Xi"),
    ("Pi", "Π", "\\Pi"),
    ("Sigma", "Σ", "\\Sigma"),
    ("Upsilon", "Υ", "\\Upsilon"),
    ("Phi", "Φ", "\\Phi"),
    ("Psi", "Ψ", "\\Psi"),
    ("Omega", "Ω", "\\Omega"),
    ("Chi", "Χ", "\\Chi"),
];

/// Splits a name into a Greek letter (when it starts with one, followed by nothing, a digit or
/// `_`) and the rest.
fn split_greek(name: &str) -> Option<(&'static str, &'static str, &str)> {
    let mut best: Option<(&'static str, &'static str, &str)> = None;
    for (word, uni, tex) in GREEK {
        if let Some(rest) = name.strip_prefix(word) {
            let ok = rest.is_empty()
                || rest.starts_with('_')
                || rest.starts_with(|c: char| c.is_ascii_digit());
            let longer = best.is_none_or(|(_, _, r)| rest.len() < r.len());
            if ok && longer {
                best = Some((uni, tex, rest));
            }
        }
    }
    best
}

/// The display form of a variable or basis name in a style.
///
/// ```
/// use lie_core::render::{display_name, Style};
/// assert_eq!(display_name("Pi", Style::Text), "Π");
/// assert_eq!(display_name("Pi", Style::Latex), "\\Pi");
/// assert_eq!(display_name("Px", Style::Latex), "P_{x}");
/// assert_eq!(display_name("mu_Omega", Style::Latex), "\\mu_{\\Omega}");
/// assert_eq!(display_name("Gamma", Style::Sympy), "Gamma");
/// ```
pub fn display_name(name: &str, style: Style) -> String {
    match style {
        Style::Sympy | Style::Rust => name.to_string(),
        Style::Text => match split_greek(name) {
            Some((uni, _, rest)) => {
                let rest = rest.strip_prefix('_').map_or(rest.to_string(), |r| {
                    format!("_{}", display_name(r, Style::Text))
                });
                format!("{uni}{rest}")
            }
            None => match name.split_once('_') {
                Some((a, b)) if !a.is_empty() && !b.is_empty() => {
                    format!("{a}_{}", display_name(b, Style::Text))
                }
                _ => name.to_string(),
            },
        },
        Style::Latex if !name.is_ascii() => latex_unicode(name),
        Style::Latex if !latex_shaped(name) => latex_mathrm(name),
        Style::Latex => {
            let (head, rest) = match split_greek(name) {
                Some((_, tex, rest)) => (tex.to_string(), rest),
                None => {
                    let mut it = name.char_indices();
                    let first_len = it.next().map_or(0, |(_, c)| c.len_utf8());
                    let (h, r) = name.split_at(first_len);
                    // `Px` is P_x and `P12` is P_{12}; a longer word (`eps`, `end`) is
                    // upright, whatever other names stand beside it, with a trailing index as a
                    // subscript (`eps1`).
                    let one_more = r.chars().count() == 1;
                    let digits = !r.is_empty() && r.chars().all(|c| c.is_ascii_digit());
                    if r.starts_with('_') || r.is_empty() || one_more || digits {
                        (h.to_string(), r)
                    } else {
                        let word = name.trim_end_matches(|c: char| c.is_ascii_digit());
                        let index = &name[word.len()..];
                        let upright = format!("\\mathrm{{{}}}", word.replace('_', "\\_"));
                        return if index.is_empty() || word.ends_with('_') {
                            latex_mathrm(name)
                        } else {
                            format!("{upright}_{{{index}}}")
                        };
                    }
                }
            };
            let rest = rest.strip_prefix('_').unwrap_or(rest);
            if rest.is_empty() {
                head
            } else if rest.chars().all(|c| c.is_ascii_digit()) {
                // An index: `P12` is `P_{12}`, not `P_{1_{2}}`.
                format!("{head}_{{{rest}}}")
            } else {
                format!("{head}_{{{}}}", display_name(rest, Style::Latex))
            }
        }
    }
}

/// A name with characters beyond ASCII, for pdflatex: Greek letters as their commands (`α`
/// `\\alpha`, `µ` `\\mu`), `ℏ` as `\\hbar`, mathematical bold letters as `\\mathbf`, any other
/// character spelled by its code point; ASCII kept (underscores escaped), a trailing index as a
/// subscript.
fn latex_unicode(name: &str) -> String {
    let word = name.trim_end_matches(|c: char| c.is_ascii_digit());
    let index = &name[word.len()..];
    let mut out = String::new();
    for c in word.chars() {
        let s = c.to_string();
        if let Some((_, _, tex)) = GREEK.iter().find(|(_, uni, _)| *uni == s) {
            out.push_str(tex);
            out.push(' ');
            continue;
        }
        let code = c as u32;
        match c {
            'µ' => out.push_str("\\mu "),
            'ℏ' => out.push_str("\\hbar "),
            '_' => out.push_str("\\_"),
            c if c.is_ascii() => out.push(c),
            _ if (0x1D400..0x1D41A).contains(&code) => out.push_str(&format!(
                "\\mathbf{{{}}}",
                char::from(b'A' + (code - 0x1D400) as u8)
            )),
            _ if (0x1D41A..0x1D434).contains(&code) => out.push_str(&format!(
                "\\mathbf{{{}}}",
                char::from(b'a' + (code - 0x1D41A) as u8)
            )),
            _ => out.push_str(&format!("\\mathrm{{u{code:x}}}")),
        }
    }
    let out = format!("{{{}}}", out.trim_end());
    if index.is_empty() {
        out
    } else {
        format!("{out}_{{{index}}}")
    }
}

/// True when a name's underscores all separate non-empty parts (`P_x`, `mu_Omega`), the shape the
/// LaTeX style turns into subscripts; `P__x`, `_a`, `x__`, `b_` are not.
fn latex_shaped(name: &str) -> bool {
    !name.is_empty() && name.split('_').all(|part| !part.is_empty())
}

/// A name as upright text, underscores escaped: always valid TeX, and distinct for distinct names.
fn latex_mathrm(name: &str) -> String {
    format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
}

/// The LaTeX forms of a list of names that appear together: [`display_name`]'s, except that names
/// whose forms would coincide (`P_12` and `P12` both give `P_{12}`) are written upright in full,
/// so that distinct names stay distinct.
pub fn latex_names(names: &[String]) -> Vec<String> {
    let forms: Vec<String> = names
        .iter()
        .map(|n| display_name(n, Style::Latex))
        .collect();
    forms
        .iter()
        .zip(names)
        .map(|(f, n)| {
            if forms.iter().filter(|g| *g == f).count() > 1 {
                latex_mathrm(n)
            } else {
                f.clone()
            }
        })
        .collect()
}

/// Python's keywords and the names a SymPy module of this crate imports: a variable so named would
/// break the module or shadow the import.
const PYTHON_RESERVED: &[&str] = &[
    "False",
    "None",
    "True",
    "and",
    "as",
    "assert",
    "async",
    "await",
    "break",
    "class",
    "continue",
    "def",
    "del",
    "elif",
    "else",
    "except",
    "finally",
    "for",
    "from",
    "global",
    "if",
    "import",
    "in",
    "is",
    "lambda",
    "nonlocal",
    "not",
    "or",
    "pass",
    "raise",
    "return",
    "try",
    "while",
    "with",
    "yield",
    "Rational",
    "symbols",
    "Symbol",
    "sympy",
    "Matrix",
    // The names a module of equations or Casimirs defines.
    "H",
    "rhs",
    "coordinates",
    "parameters",
    "equations",
    "mass",
    "_velocity",
    "casimirs",
];

/// The Python variables of the names of a SymPy module: a name itself where it is an ASCII
/// identifier that is no keyword and shadows no import; otherwise a safe ASCII spelling
/// (`lambda_`; `_u1d431` for `𝐱`, since Python folds `𝐱` into `x` by NFKC), made distinct from
/// every other. The SymPy symbols keep the names as declared.
pub fn python_names(names: &[String]) -> Vec<String> {
    safe_identifiers(names, PYTHON_RESERVED)
}

/// The names a SymPy module binds or calls besides the user's: a coordinate or parameter named
/// like one of them gets a Python variable of another name (`dict_`), its SymPy symbol keeping the
/// declared name.
const SYMPY_MODULE_NAMES: &[&str] = &[
    "H",
    "Matrix",
    "Rational",
    "_velocity",
    "coordinates",
    "dict",
    "equations",
    "list",
    "mass",
    "parameters",
    "rhs",
    "symbols",
    "zip",
];

/// Each name as an ASCII identifier: itself when it is one and not `reserved`, `name_` when
/// reserved, non-ASCII characters spelled `_u<hex>`; then made distinct from every other name.
fn safe_identifiers(names: &[String], reserved: &[&str]) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(names.len());
    for n in names {
        let ascii = n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !n.starts_with(|c: char| c.is_ascii_digit());
        let mut v = if !ascii {
            n.chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '_' {
                        c.to_string()
                    } else {
                        format!("_u{:x}", c as u32)
                    }
                })
                .collect()
        } else if reserved.contains(&n.as_str()) {
            format!("{n}_")
        } else {
            n.clone()
        };
        while out.contains(&v) || (v != *n && names.contains(&v)) {
            v.push('_');
        }
        out.push(v);
    }
    out
}

/// `\dot{P}_{x}` for `P_{x}`: the dot goes on the head of a subscripted name.
fn latex_dot(name: &str) -> String {
    match name.split_once("_{") {
        Some((head, sub)) => format!("\\dot{{{head}}}_{{{sub}"),
        None => format!("\\dot{{{name}}}"),
    }
}

fn superscript(e: u32) -> String {
    const D: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    e.to_string()
        .chars()
        .map(|c| D[c.to_digit(10).unwrap_or(0) as usize])
        .collect()
}

fn rust_number(c: &Rational) -> String {
    if c.is_integer() {
        format!("{}.0", c.numer_string())
    } else {
        format!("({}.0 / {}.0)", c.numer_string(), c.denom_string())
    }
}

/// Renders a polynomial in a style; `vars[i]` is the already-styled name of variable `i`.
pub fn render_polynomial(p: &Polynomial, style: Style, vars: &[String]) -> String {
    if p.is_zero() {
        return match style {
            Style::Rust => "0.0".to_string(),
            _ => "0".to_string(),
        };
    }
    let (plus, minus, lead_minus) = match style {
        Style::Text => (" + ", " − ", "−"),
        Style::Rust => (" + ", " - ", "-"),
        _ => (" + ", " - ", "-"),
    };
    let mut out = String::new();
    for (k, (m, c)) in p.terms().enumerate() {
        out.push_str(match (k, c.is_negative()) {
            (0, true) => lead_minus,
            (0, false) => "",
            (_, true) => minus,
            (_, false) => plus,
        });
        out.push_str(&render_term(&c.abs(), m, style, vars));
    }
    out
}

/// One term `a · m` (`a > 0`) in a style: the numerator's factors, then the denominator's (the
/// parameters with negative exponents) after a `/`, or as a `\frac` in LaTeX.
fn render_term(a: &Rational, m: &Monomial, style: Style, vars: &[String]) -> String {
    let power = |v: usize, e: u32| {
        let name = vars.get(v).cloned().unwrap_or_else(|| format!("x{v}"));
        match (style, e) {
            (_, 1) => name,
            (Style::Text, e) => format!("{name}{}", superscript(e)),
            (Style::Latex, e) => format!("{name}^{{{e}}}"),
            (Style::Sympy, e) => format!("{name}**{e}"),
            (Style::Rust, 2) => format!("{name} * {name}"),
            (Style::Rust, e) => format!("{name}.powi({e})"),
        }
    };
    let sep = match style {
        Style::Text => "·",
        Style::Latex => " ",
        Style::Sympy => "*",
        Style::Rust => " * ",
    };
    let num: Vec<String> = m.numerator().map(|(v, e)| power(v, e)).collect();
    let den: Vec<String> = m.denominator().map(|(v, e)| power(v, e)).collect();
    if style == Style::Latex && !den.is_empty() {
        let mut top = Vec::new();
        if a.numer_string() != "1" || num.is_empty() {
            top.push(a.numer_string());
        }
        top.extend(num);
        let mut bottom = Vec::new();
        if !a.is_integer() {
            bottom.push(a.denom_string());
        }
        bottom.extend(den);
        return format!("\\frac{{{}}}{{{}}}", top.join(sep), bottom.join(sep));
    }
    let mut factors: Vec<String> = Vec::new();
    if !a.is_one() || num.is_empty() {
        factors.push(match style {
            Style::Latex if !a.is_integer() => {
                format!("\\frac{{{}}}{{{}}}", a.numer_string(), a.denom_string())
            }
            Style::Rust => rust_number(a),
            _ => a.to_string(),
        });
    }
    factors.extend(num);
    let mut out = factors.join(sep);
    let slash = if style == Style::Rust { " / " } else { "/" };
    match den.len() {
        0 => {}
        1 if !den[0].contains(sep) => {
            out.push_str(slash);
            out.push_str(&den[0]);
        }
        _ => {
            out.push_str(slash);
            out.push('(');
            out.push_str(&den.join(sep));
            out.push(')');
        }
    }
    out
}

/// Styled names of all variables of a layout.
pub fn styled_vars(coords: &Coordinates, style: Style) -> Vec<String> {
    match style {
        Style::Rust => (0..coords.dual.len())
            .map(|i| format!("mu[{i}]"))
            .chain((0..coords.parameters.len()).map(|r| format!("params[{r}]")))
            .chain((0..coords.gradient.len()).map(|j| format!("grad[{j}]")))
            .collect(),
        Style::Latex => latex_names(coords.symbols().names()),
        Style::Sympy | Style::Text => coords
            .symbols()
            .names()
            .iter()
            .map(|n| display_name(n, style))
            .collect(),
    }
}

/// A JSON string literal.
pub fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn json_list(items: &[String]) -> String {
    let v: Vec<String> = items.iter().map(|s| json_string(s)).collect();
    format!("[{}]", v.join(", "))
}

/// `snake_case` of a CamelCase name, for Rust function names.
pub fn snake_case(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_uppercase() {
            if i > 0 && !out.ends_with('_') {
                out.push('_');
            }
            out.extend(c.to_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// The text verdict on `{name, H}`, as `lie derive` and `lie casimirs` print it: `= 0, checked
/// exactly`, the non-zero rate (shown by `show`), or — past the expansion limit — the structural
/// `reason` that was checked instead.
pub fn conservation_verdict(
    name: &str,
    c: &crate::Conserved,
    reason: &str,
    show: impl Fn(&Polynomial) -> String,
) -> String {
    let limit = crate::MAX_RATE_WORK;
    match c {
        crate::Conserved::Expanded(p) if p.is_zero() => {
            format!("{{{name}, H}} = 0, checked exactly")
        }
        crate::Conserved::Expanded(p) => format!("{{{name}, H}} = {} ≠ 0", show(p)),
        crate::Conserved::ByStructure { work } => format!(
            "{{{name}, H}} = 0 because {reason} (checked exactly); not expanded: {work} products \
             of terms, over the limit of {limit}"
        ),
        crate::Conserved::Undecided { work } => format!(
            "{{{name}, H}} not decided: expanding takes {work} products of terms, over the limit \
             of {limit}, and it is not true that {reason}"
        ),
    }
}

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
    /// The SymPy module of the equations: `coordinates` and `parameters` (lists of symbols), `H`,
    /// and `rhs`, a closed ODE `d/dt coordinates = rhs` in the coordinates and parameters that
    /// `lambdify(coordinates + parameters, rhs)` takes (and `equations`, the same as a dict).
    ///
    /// For a kinetic Hamiltonian, whose equations are in the velocities `∂H/∂μ`, the entries of
    /// the symmetric mass matrix are symbols `mass_ij` (i ≤ j) listed in `parameters`, and the
    /// velocities are bound to `M⁻¹ μ`, which SymPy inverts when the module is imported. With a
    /// numeric mass matrix, make the Hamiltonian a polynomial first
    /// ([`crate::Hamiltonian::kinetic_polynomial`]), as `lie derive --mass` does.
    fn sympy_module(&self, name: &str) -> String {
        let c = self.coordinates();
        let n = self.len();
        let kinetic = self.in_gradient();
        let mut names: Vec<String> = c.symbols().names().to_vec();
        let user = names.len();
        let mut mass: Vec<(usize, usize)> = Vec::new();
        if kinetic {
            for i in 0..n {
                for j in i..n {
                    mass.push((i, j));
                    // A symbol of its own: never the name of a coordinate or parameter.
                    let mut m = if n < 10 {
                        format!("mass_{}{}", i + 1, j + 1)
                    } else {
                        format!("mass_{}_{}", i + 1, j + 1)
                    };
                    while names[..user].contains(&m) {
                        m.push('_');
                    }
                    names.push(m);
                }
            }
        }
        let reserved: Vec<&str> = PYTHON_RESERVED
            .iter()
            .chain(SYMPY_MODULE_NAMES)
            .copied()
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
            let _ = writeln!(out, "# The mass matrix M (symmetric) and H = ½ μᵀ M⁻¹ μ.");
            let _ = writeln!(out, "mass = Matrix([{}])", rows.join(", "));
            let _ = writeln!(out, "_velocity = mass.inv() * Matrix(coordinates)");
            let _ = writeln!(out, "H = (Matrix(coordinates).T * _velocity)[0, 0] / 2");
            let _ = writeln!(
                out,
                "# The velocities ∂H/∂μ = M⁻¹ μ, in which the equations are written."
            );
            let comma = if grad.len() == 1 { "," } else { "" };
            let _ = writeln!(out, "{}{comma} = list(_velocity)", grad.join(", "));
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
fn sympy_exact_in(p: &Polynomial, vars: &[String]) -> String {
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
fn code_expr(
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
fn sympy_exact(p: &Polynomial, c: &Coordinates) -> String {
    sympy_exact_in(p, &python_names(c.symbols().names()))
}

/// Renders a list of Casimirs (polynomials in the layout of `coords`) in a format.
pub fn render_casimirs(
    name: &str,
    coords: &Coordinates,
    degree: u32,
    casimirs: &[Polynomial],
    format: Format,
) -> String {
    let mut out = String::new();
    let expr =
        |p: &Polynomial, style: Style| render_polynomial(p, style, &styled_vars(coords, style));
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{name}: {} polynomial Casimir{} of degree ≤ {degree}",
                casimirs.len(),
                if casimirs.len() == 1 { "" } else { "s" }
            );
            for (k, p) in casimirs.iter().enumerate() {
                let _ = writeln!(out, "C{} = {}", k + 1, expr(p, Style::Text));
            }
        }
        Format::Latex => {
            let _ = writeln!(out, "% {name}: Casimirs of degree at most {degree}");
            let _ = writeln!(out, "\\[");
            let _ = writeln!(out, "\\begin{{aligned}}");
            for (k, p) in casimirs.iter().enumerate() {
                let end = if k + 1 < casimirs.len() { " \\\\" } else { "" };
                let _ = writeln!(out, "  C_{{{}}} &= {}{end}", k + 1, expr(p, Style::Latex));
            }
            let _ = writeln!(out, "\\end{{aligned}}");
            let _ = writeln!(out, "\\]");
        }
        Format::Sympy => {
            let names = coords.symbols();
            let list: Vec<&str> = names.names()[..coords.dual.len() + coords.parameters.len()]
                .iter()
                .map(|s| s.as_str())
                .collect();
            let _ = writeln!(
                out,
                "# {name}: polynomial Casimirs of degree at most {degree}, exact, for SymPy."
            );
            let _ = writeln!(out, "from sympy import Rational, symbols");
            let _ = writeln!(out);
            let py = python_names(names.names());
            let _ = writeln!(
                out,
                "{} = symbols(\"{}\")",
                py[..list.len()].join(", "),
                list.join(" ")
            );
            let _ = writeln!(out);
            let _ = writeln!(out, "casimirs = [");
            for p in casimirs {
                let _ = writeln!(out, "    {},", sympy_exact(p, coords));
            }
            let _ = writeln!(out, "]");
        }
        Format::Json => {
            let v: Vec<String> = casimirs.iter().map(|p| expr(p, Style::Sympy)).collect();
            let _ = writeln!(
                out,
                "{{\"system\": {}, \"degree\": {degree}, \"coordinates\": {}, \"parameters\": {}, \"casimirs\": {}}}",
                json_string(name),
                json_list(&coords.dual),
                json_list(&coords.parameters),
                json_list(&v)
            );
        }
        Format::Rust => {
            let f = snake_case(name);
            let n = coords.dual.len();
            let p = coords.parameters.len();
            let _ = writeln!(
                out,
                "/// The polynomial Casimirs of `{name}` of degree at most {degree}."
            );
            let _ = writeln!(out, "///");
            let _ = writeln!(out, "/// `mu` = [{}]", coords.dual.join(", "));
            if p > 0 {
                let _ = writeln!(out, "/// `params` = [{}]", coords.parameters.join(", "));
            }
            let _ = writeln!(
                out,
                "#[allow(unused_variables, clippy::all)]\npub fn {f}_casimirs(mu: &[f64; {n}], params: &[f64; {p}]) -> [f64; {}] {{",
                casimirs.len()
            );
            let _ = writeln!(out, "    [");
            for c in casimirs {
                let _ = writeln!(out, "        {},", expr(c, Style::Rust));
            }
            let _ = writeln!(out, "    ]");
            let _ = writeln!(out, "}}");
        }
        Format::Julia => {
            let f = snake_case(name);
            let names = julia_names(coords.symbols().names());
            let _ = writeln!(
                out,
                "# {name}: polynomial Casimirs of degree at most {degree}, for Julia."
            );
            let _ = writeln!(out, "# u = [{}]", coords.dual.join(", "));
            let _ = writeln!(out, "# p = [{}]", coords.parameters.join(", "));
            let _ = writeln!(out, "function {f}_casimirs(u, p)");
            julia_unpack(&mut out, &names, coords.dual.len(), coords.parameters.len());
            let v: Vec<String> = casimirs.iter().map(|c| julia_expr(c, &names)).collect();
            let _ = writeln!(out, "    return [{}]", v.join(", "));
            let _ = writeln!(out, "end");
        }
    }
    out
}

const JULIA_RESERVED: &[&str] = &[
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
fn julia_rational(a: &Rational) -> String {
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
fn julia_expr(p: &Polynomial, vars: &[String]) -> String {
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
fn julia_unpack(out: &mut String, names: &[String], n: usize, params: usize) {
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
    fn julia_module(&self, name: &str) -> String {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn python_variables_are_safe_and_distinct() {
        let given = names(&["lambda", "Rational", "𝐱", "x", "lambda_", "symbols", "Px"]);
        let py = python_names(&given);
        assert_eq!(py[0], "lambda__", "lambda_ is taken by another name");
        assert_eq!(py[1], "Rational_");
        assert_eq!(py[2], "_u1d431", "Python would fold 𝐱 into x");
        assert_eq!(&py[3..], ["x", "lambda_", "symbols_", "Px"]);
        for (k, v) in py.iter().enumerate() {
            assert!(
                v.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
                "{v}"
            );
            assert!(!PYTHON_RESERVED.contains(&v.as_str()), "{v}");
            assert!(!py[..k].contains(v), "{v} twice");
        }
    }

    /// Every `_` is a subscript `_{` or an escaped `\_`.
    fn valid_underscores(tex: &str) -> bool {
        let b = tex.as_bytes();
        (0..b.len())
            .all(|i| b[i] != b'_' || b.get(i + 1) == Some(&b'{') || (i > 0 && b[i - 1] == b'\\'))
    }

    #[test]
    fn latex_names_are_the_same_in_every_file_and_pdflatex_can_set_them() {
        let l = |n: &str| display_name(n, Style::Latex);
        // Words upright, a trailing index a subscript; two letters are a letter and its index.
        assert_eq!(l("eps"), "\\mathrm{eps}");
        assert_eq!(l("end"), "\\mathrm{end}");
        assert_eq!(l("abc"), "\\mathrm{abc}");
        assert_eq!(l("eps1"), "\\mathrm{eps}_{1}");
        assert_eq!(l("Px"), "P_{x}");
        assert_eq!(l("P12"), "P_{12}");
        assert_eq!(l("mu_Omega"), "\\mu_{\\Omega}");
        // Beyond ASCII: commands pdflatex knows, never the raw character.
        assert_eq!(l("α"), "{\\alpha}");
        assert_eq!(l("µ"), "{\\mu}");
        assert_eq!(l("ℏ"), "{\\hbar}");
        assert_eq!(l("𝐱"), "{\\mathbf{x}}");
        assert_eq!(l("α2"), "{\\alpha}_{2}");
        assert_eq!(l("ж"), "{\\mathrm{u436}}");
        for n in ["α", "µ", "ℏ", "𝐱", "αβx", "ж_1"] {
            assert!(l(n).is_ascii(), "{n}: {}", l(n));
        }
    }

    #[test]
    fn latex_names_are_valid_and_distinct() {
        let given = names(&[
            "P__x", "_a", "x__", "b_", "b", "P_12", "P12", "Px", "mu_Omega", "m1",
        ]);
        let tex = latex_names(&given);
        for (k, t) in tex.iter().enumerate() {
            assert!(valid_underscores(t), "{} gives {t}", given[k]);
            assert!(
                !tex[..k].contains(t),
                "{} and another name both give {t}",
                given[k]
            );
        }
        // The usual shapes keep their subscripts.
        assert_eq!(&tex[7..], ["P_{x}", "\\mu_{\\Omega}", "m_{1}"]);
        assert_eq!(display_name("I12", Style::Latex), "I_{12}");
    }

    #[test]
    fn latex_is_display_math_ready_to_paste() {
        use crate::{families, Equations, Hamiltonian, PoissonTensor, Sign};
        let dual = names(&["Pi", "Px", "Py"]);
        let t = PoissonTensor::lie_poisson(&families::se2(), Sign::Minus, dual).unwrap();
        let eq = Equations::derive(&t, &Hamiltonian::Kinetic);
        let c = t.casimirs(2).unwrap();
        for text in [
            eq.render("Se2", Format::Latex),
            render_casimirs("Se2", t.coordinates(), 2, &c, Format::Latex),
        ] {
            let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('%')).collect();
            assert_eq!(lines.first(), Some(&"\\["), "{text}");
            assert_eq!(lines.last(), Some(&"\\]"), "{text}");
            assert_eq!(lines[1], "\\begin{aligned}");
            assert_eq!(lines[lines.len() - 2], "\\end{aligned}");
        }
    }
}
