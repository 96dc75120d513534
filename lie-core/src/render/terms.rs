//! Polynomials and their terms in each style, JSON strings, and the conservation verdict's words.

use super::*;

pub(super) fn rust_number(c: &Rational) -> String {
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
pub(super) fn render_term(a: &Rational, m: &Monomial, style: Style, vars: &[String]) -> String {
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
        Style::Sympy => json_names(coords.symbols().names()),
        Style::Text => coords
            .symbols()
            .names()
            .iter()
            .map(|n| display_name(n, style))
            .collect(),
    }
}

/// What each name of the JSON documents' strings is: the coordinates and then the parameters,
/// as those strings write them (SymPy's style), each with its kind (`"coordinate"`,
/// `"parameter"`); the `"symbols"` object of `lie derive`, `lie casimirs` and `lie equilibria`.
pub fn symbol_kinds(coords: &Coordinates) -> Vec<(String, &'static str)> {
    let (n, p) = (coords.dual.len(), coords.parameters.len());
    let vars = styled_vars(coords, Style::Sympy);
    vars.into_iter()
        .take(n + p)
        .enumerate()
        .map(|(i, v)| (v, if i < n { "coordinate" } else { "parameter" }))
        .collect()
}

/// `{"name": "kind", …}` for [`symbol_kinds`].
pub(crate) fn json_symbols(kinds: &[(String, &str)]) -> String {
    let v: Vec<String> = kinds
        .iter()
        .map(|(name, kind)| format!("{}: {}", json_string(name), json_string(kind)))
        .collect();
    format!("{{{}}}", v.join(", "))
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

pub(super) fn json_list(items: &[String]) -> String {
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
