//! Conditions ([`crate::conditions::Condition`]) as text and as SymPy's boolean expressions.

use super::*;
use crate::conditions::{Condition, Relation};
use crate::factor::Factors;

/// The names of the variables of a layout followed by names of a point's own, in a style (as
/// [`styled_vars`] writes the layout's).
pub fn styled_names(names: &[String], style: Style) -> Vec<String> {
    match style {
        Style::Latex => latex_names(names),
        Style::Sympy => json_names(names),
        Style::Text | Style::Rust => names.iter().map(|n| display_name(n, style)).collect(),
    }
}

/// A product of factors in a style: `unit·monomial·(f₁)·(f₂)^2…`, a lone factor unbracketed.
pub fn render_factors(f: &Factors, style: Style, vars: &[String]) -> String {
    let times = if style == Style::Sympy { "*" } else { "·" };
    let one = f.unit.is_one() && f.monomial.factors().is_empty();
    if one && f.factors.len() == 1 && f.factors[0].1 == 1 {
        return render_polynomial(&f.factors[0].0, style, vars);
    }
    let mut parts: Vec<String> = Vec::new();
    if !one || f.factors.is_empty() {
        let lead = Polynomial::term(f.unit.clone(), f.monomial.clone());
        parts.push(render_polynomial(&lead, style, vars));
    }
    for (g, e) in &f.factors {
        let body = format!("({})", render_polynomial(g, style, vars));
        parts.push(match (e, style) {
            (1, _) => body,
            (e, Style::Sympy) => format!("{body}**{e}"),
            (e, _) => format!("{body}^{e}"),
        });
    }
    parts.join(times)
}

/// A condition in a style: text (`≥`, `∧`, `∨`) or SymPy (`>=`, `&`, `|`, `Eq`, `Ne`, `True`,
/// `False`), which `sympify` reads.
pub fn render_condition(c: &Condition, style: Style, vars: &[String]) -> String {
    let sympy = style == Style::Sympy;
    match c {
        Condition::True => if sympy { "True" } else { "always" }.to_string(),
        Condition::False => if sympy { "False" } else { "never" }.to_string(),
        Condition::Atom(f, r) => {
            let e = render_factors(f, style, vars);
            match (r, sympy) {
                (Relation::Eq, true) => format!("Eq({e}, 0)"),
                (Relation::Ne, true) => format!("Ne({e}, 0)"),
                (r, true) => format!(
                    "{e} {} 0",
                    match r {
                        Relation::Gt => ">",
                        Relation::Ge => ">=",
                        Relation::Lt => "<",
                        _ => "<=",
                    }
                ),
                (r, false) => format!(
                    "{e} {} 0",
                    match r {
                        Relation::Gt => ">",
                        Relation::Ge => "≥",
                        Relation::Lt => "<",
                        Relation::Le => "≤",
                        Relation::Eq => "=",
                        Relation::Ne => "≠",
                    }
                ),
            }
        }
        Condition::All(v) | Condition::Any(v) => {
            let join = match (c, sympy) {
                (Condition::All(_), true) => " & ",
                (_, true) => " | ",
                (Condition::All(_), false) => " and ",
                (_, false) => " or ",
            };
            v.iter()
                .map(|p| match p {
                    Condition::All(_) | Condition::Any(_) => {
                        format!("({})", render_condition(p, style, vars))
                    }
                    _ if sympy => format!("({})", render_condition(p, style, vars)),
                    _ => render_condition(p, style, vars),
                })
                .collect::<Vec<_>>()
                .join(join)
        }
    }
}
