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
mod casimirs;
mod condition;
mod equations;
mod julia;
mod names;
mod sympy;
mod terms;

use names::*;
pub use names::{display_name, latex_names, python_names};
use terms::*;
pub use terms::{
    conservation_verdict, json_string, render_polynomial, snake_case, styled_vars, symbol_kinds,
};

pub use casimirs::render_casimirs;
pub use condition::{render_condition, render_factors, styled_names};
pub use julia::julia_names;
use julia::*;
pub use sympy::sympy_systems;
use sympy::*;

/// An output style for expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Style {
    /// Unicode names, `·` for products, superscript powers, `−` for minus.
    Text,
    /// LaTeX math.
    Latex,
    /// SymPy-parsable: `*`, `**`, rationals as `p/q`, a name that is a Python keyword spelled
    /// `lambda_` (the strings of the JSON documents).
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
            assert!(!python_reserved().any(|r| r == v), "{v}");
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
