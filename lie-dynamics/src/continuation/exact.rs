//! The exact values of a branch's changes: the branch's point written in the varied name, its
//! closed-form conditions derived, and the root of a factor near the located value.

use lie_core::conditions::point_conditions_casimirs;
use lie_core::{Equations, PoissonTensor, Polynomial, Rational};

use super::{Branch, Vary};

/// A bifurcation's value exactly: a root of a factor of the closed-form conditions of the
/// branch's point written in the varied name.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactValue {
    /// The factor, as a polynomial in the varied quantity alone (in the variable of the
    /// parameter, or in the variable after the layout for a coordinate).
    pub factor: Polynomial,
    /// The root.
    pub root: ExactRoot,
}

/// A root of a factor of degree 1 or 2.
#[derive(Clone, Debug, PartialEq)]
pub enum ExactRoot {
    /// A rational root.
    Rational(Rational),
    /// `(−b + sign·√disc) / (2a)` for the factor `a x² + b x + c`, `disc = b² − 4ac` no square.
    Quadratic {
        /// The leading coefficient.
        a: Rational,
        /// The linear coefficient.
        b: Rational,
        /// The discriminant (positive, no square).
        disc: Rational,
        /// +1 or −1.
        sign: i8,
    },
}

impl ExactRoot {
    /// Its value in floating point.
    pub fn to_f64(&self) -> f64 {
        match self {
            ExactRoot::Rational(r) => r.to_f64(),
            ExactRoot::Quadratic { a, b, disc, sign } => {
                (-b.to_f64() + f64::from(*sign) * disc.to_f64().sqrt()) / (2.0 * a.to_f64())
            }
        }
    }
}

/// The exact value near `value` of a change on a branch whose point does not move but in the
/// varied coordinate: `mu` the point (exact), `params` every parameter's exact value (the varied
/// one's ignored). The point is written in the varied name, its conditions derived over ℚ(name)
/// ([`point_conditions_casimirs`]), and among the factors of the spectral and energy–Casimir
/// conditions of degree 1 or 2 the root nearest `value`, within 10⁻⁶ of it, is returned;
/// `None` where there is none.
pub fn exact_value(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    vary: Vary,
    value: f64,
) -> Option<ExactValue> {
    let c = tensor.coordinates();
    let (n, k) = (tensor.dim(), c.parameters.len());
    if mu.len() != n || params.len() != k {
        return None;
    }
    let constant = |r: &Rational| Polynomial::constant(r.clone());
    let mut point: Vec<Polynomial> = mu.iter().map(constant).collect();
    let (x, names, values): (usize, usize, Vec<(usize, Polynomial)>) = match vary {
        Vary::Parameter(r) => (
            c.param(r),
            0,
            (0..k)
                .filter(|&q| q != r)
                .map(|q| (c.param(q), constant(&params[q])))
                .collect(),
        ),
        Vary::Coordinate(j) => {
            let x = 2 * n + k;
            point[j] = Polynomial::var(x);
            (
                x,
                1,
                (0..k).map(|q| (c.param(q), constant(&params[q]))).collect(),
            )
        }
    };
    let pc = point_conditions_casimirs(tensor, eq, casimirs, &point, names, &values).ok()?;
    let mut factors: Vec<Polynomial> = Vec::new();
    for cond in [
        pc.spectral.as_ref().ok(),
        pc.energy_casimir.as_ref().ok().map(|ec| &ec.definite),
    ]
    .into_iter()
    .flatten()
    {
        for f in cond.factors() {
            if !factors.contains(&f) {
                factors.push(f);
            }
        }
    }
    let tolerance = 1e-6 * value.abs().max(1.0);
    let mut best: Option<(f64, ExactValue)> = None;
    for f in factors {
        // The coefficients in x, low to high; a factor in other variables is none of these.
        let mut coeffs = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        let mut fits = true;
        for (m, coef) in f.terms() {
            match m.factors() {
                [] => coeffs[0] = coeffs[0].clone() + coef.clone(),
                [(v, e)] if *v == x && (1..=2).contains(e) => {
                    coeffs[*e as usize] = coeffs[*e as usize].clone() + coef.clone()
                }
                _ => fits = false,
            }
        }
        if !fits {
            continue;
        }
        let [c0, c1, c2] = coeffs;
        let roots: Vec<ExactRoot> = if c2.is_zero() {
            match (c1.is_zero(), (-c0).checked_div(&c1)) {
                (false, Some(r)) => vec![ExactRoot::Rational(r)],
                _ => Vec::new(),
            }
        } else {
            let disc = c1.clone() * c1.clone() - Rational::integer(4) * c2.clone() * c0;
            if disc.is_negative() {
                Vec::new()
            } else {
                match lie_core::factor::sqrt(&Polynomial::constant(disc.clone()))
                    .and_then(|s| s.eval(&[]))
                {
                    Some(s) => [s.clone(), -s]
                        .into_iter()
                        .filter_map(|s| {
                            (s - c1.clone())
                                .checked_div(&(Rational::integer(2) * c2.clone()))
                                .map(ExactRoot::Rational)
                        })
                        .collect(),
                    None => [1i8, -1]
                        .into_iter()
                        .map(|sign| ExactRoot::Quadratic {
                            a: c2.clone(),
                            b: c1.clone(),
                            disc: disc.clone(),
                            sign,
                        })
                        .collect(),
                }
            }
        };
        for root in roots {
            let gap = (root.to_f64() - value).abs();
            if gap <= tolerance && best.as_ref().is_none_or(|(g, _)| gap < *g) {
                best = Some((
                    gap,
                    ExactValue {
                        factor: f.clone(),
                        root,
                    },
                ));
            }
        }
    }
    best.map(|(_, v)| v)
}

/// The generating Casimirs a branch of `tensor` follows: those of degree ≤ 2, and for a family
/// its parameters' count more (a family's `m1² + eps·m2² + m3²` has degree 3 in its variables).
pub fn branch_casimirs(tensor: &PoissonTensor) -> Result<Vec<Polynomial>, lie_core::CasimirError> {
    let extra = tensor.family().map_or(0, |f| f.parameters().len() as u32);
    let all = tensor.casimirs(2 + extra)?;
    Ok(lie_core::casimir_generators(
        &all,
        tensor.coordinates(),
        2 + extra,
    ))
}

/// The exact value of each bifurcation of `b` ([`exact_value`], in the order of
/// `b.bifurcations`) where the branch's point does not move but in the varied coordinate, from
/// the branch's start `mu` and parameter values `params` exactly; `None` for every bifurcation
/// of a branch whose point moves.
pub fn exact_values(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    vary: Vary,
    b: &Branch,
) -> Vec<Option<ExactValue>> {
    let Some(first) = b.points.first().map(|p| &p.point) else {
        return b.bifurcations.iter().map(|_| None).collect();
    };
    let still = |i: usize| {
        b.points
            .iter()
            .all(|p| (p.point[i] - first[i]).abs() <= 1e-12 * first[i].abs().max(1.0))
    };
    if !(0..tensor.dim()).all(|i| vary == Vary::Coordinate(i) || still(i)) {
        return b.bifurcations.iter().map(|_| None).collect();
    }
    b.bifurcations
        .iter()
        .map(|f| exact_value(tensor, eq, casimirs, mu, params, vary, f.value))
        .collect()
}

/// An exact value written out: the root and the factor it is a root of, as text and in SymPy's
/// syntax, and the varied quantity's name in the SymPy strings.
#[derive(Clone, Debug, PartialEq)]
pub struct WrittenValue {
    /// The root, like `(-8 + √(432))/(46)`.
    pub text: String,
    /// The factor, like `23·I2² + 8·I2 − 4`.
    pub factor_text: String,
    /// The root in SymPy's syntax, like `(-8 + (432)**(1/2))/(46)` (no function a name of the
    /// system could shadow).
    pub sympy: String,
    /// The factor in SymPy's syntax.
    pub factor_sympy: String,
    /// The varied quantity's name in the SymPy strings.
    pub symbol: String,
}

impl ExactValue {
    /// The value written with the names of `c` and the varied quantity named `name` (the
    /// factor's variable for a coordinate comes after the layout's names).
    pub fn written(&self, c: &lie_core::Coordinates, name: &str) -> WrittenValue {
        use lie_core::render::{render_polynomial, styled_names, Style};
        let mut names: Vec<String> = c.dual.clone();
        names.extend(c.parameters.iter().cloned());
        names.extend(c.gradient.iter().cloned());
        names.push(name.to_string());
        let render = |style: Style| {
            let vars = styled_names(&names, style);
            let num =
                |r: &Rational| render_polynomial(&Polynomial::constant(r.clone()), style, &vars);
            let root = match &self.root {
                ExactRoot::Rational(r) => num(r),
                ExactRoot::Quadratic { a, b, disc, sign } => {
                    // SymPy's form names no function, so no name of the system can shadow it:
                    // (432)**(1/2) (sympify reads 1/2 as a Rational).
                    let root = if style == Style::Sympy {
                        format!("({})**(1/2)", num(disc))
                    } else {
                        format!("√({})", num(disc))
                    };
                    format!(
                        "({} {} {root})/({})",
                        num(&-b.clone()),
                        if *sign > 0 { "+" } else { "-" },
                        num(&(Rational::integer(2) * a.clone()))
                    )
                }
            };
            (root, render_polynomial(&self.factor, style, &vars))
        };
        let (text, factor_text) = render(Style::Text);
        let (sympy, factor_sympy) = render(Style::Sympy);
        let symbol = styled_names(&names, Style::Sympy)
            .pop()
            .expect("the varied name");
        WrittenValue {
            text,
            factor_text,
            sympy,
            factor_sympy,
            symbol,
        }
    }
}
