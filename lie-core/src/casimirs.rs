//! Polynomial Casimirs of a Poisson tensor: a basis of the space of polynomials `C(μ)` of total
//! degree at most `d`, with zero constant term, such that `{C, F} = 0` for every `F`.
//!
//! With a magnetic term the search runs on the central extension that carries the magnetic
//! coefficients as central coordinates (all over ℚ), and the Casimirs found there are written back
//! in the original coordinates with their parameter dependence.

use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use crate::linalg::{canonicalize, Echelon};
use crate::poisson::{casimir_kernel, monomial_count, CentralValue, PoissonTensor, Sign};
use crate::{Monomial, Polynomial, Rational};

/// The largest number of unknown coefficients a Casimir search will take on.
pub const MAX_CASIMIR_UNKNOWNS: u128 = 20_000;

/// Why a Casimir search was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CasimirError {
    /// The magnetic term is not a 2-cocycle, so the tensor is not Poisson.
    NotPoisson,
    /// The search would need more unknowns than [`MAX_CASIMIR_UNKNOWNS`].
    TooLarge {
        /// The degree asked for.
        degree: u32,
        /// The number of variables.
        variables: usize,
        /// The unknowns it would need (`None` when that number overflows).
        unknowns: Option<u128>,
    },
}

impl fmt::Display for CasimirError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CasimirError::NotPoisson => write!(
                f,
                "the magnetic term is not a 2-cocycle, so the bracket is not Poisson and has no Casimirs to find"
            ),
            CasimirError::TooLarge { degree, variables, unknowns } => {
                let u = unknowns.map_or("more than 2^128".to_string(), |u| u.to_string());
                write!(
                    f,
                    "degree {degree} in {variables} variables needs {u} unknown coefficients; the limit is {MAX_CASIMIR_UNKNOWNS}, so ask for a lower degree"
                )
            }
        }
    }
}

impl std::error::Error for CasimirError {}

/// Scales a polynomial to integer coefficients with greatest common divisor 1 and a positive
/// leading coefficient.
pub fn primitive(p: &Polynomial) -> Polynomial {
    let mut lcm = BigInt::one();
    let mut gcd = BigInt::zero();
    for (_, c) in p.terms() {
        let r = c.to_big_rational();
        lcm = lcm.lcm(r.denom());
        gcd = gcd.gcd(r.numer());
    }
    if gcd.is_zero() {
        return p.clone();
    }
    let lead_neg = p.terms().next().is_some_and(|(_, c)| c.is_negative());
    let mut f = num_rational::BigRational::new(lcm, gcd.abs());
    if lead_neg {
        f = -f;
    }
    p.scale(&Rational::from(f))
}

/// Keeps the polynomials that are not combinations of the ones kept before them times
/// monomials in the parameters (variables `params`), within total degree `degree`: for fixed
/// parameter values, `Γ·C` is the same Casimir as `C`. Candidates are considered in increasing
/// degree and returned in their original order.
fn independent_over_parameters(
    polys: Vec<Polynomial>,
    params: &[usize],
    degree: u32,
) -> Vec<Polynomial> {
    let param_monos: Vec<Monomial> = std::iter::once(Monomial::one())
        .chain(
            crate::poisson::monomials_up_to(params.len(), degree)
                .into_iter()
                .map(|m| Monomial::from_pairs(m.factors().iter().map(|(v, e)| (params[*v], *e)))),
        )
        .collect();
    let mut order: Vec<usize> = (0..polys.len()).collect();
    order.sort_by_key(|i| (polys[*i].degree(), *i));
    let mut monos: Vec<Monomial> = Vec::new();
    let mut rows: Vec<Vec<(Monomial, Rational)>> = Vec::new();
    let mut keep = vec![false; polys.len()];
    for &i in &order {
        let p = &polys[i];
        // Is p in the span of the rows so far?
        let mut all: Vec<Monomial> = monos.clone();
        all.extend(p.terms().map(|(m, _)| m.clone()));
        all.sort();
        all.dedup();
        let vec_of = |terms: &[(Monomial, Rational)]| {
            canonicalize(
                terms
                    .iter()
                    .map(|(m, c)| (all.binary_search(m).expect("collected"), c.clone()))
                    .collect(),
            )
        };
        let mut e = Echelon::new(all.len());
        for r in &rows {
            e.insert(vec_of(r));
        }
        let pv: Vec<(Monomial, Rational)> =
            p.terms().map(|(m, c)| (m.clone(), c.clone())).collect();
        if e.contains(&vec_of(&pv)) {
            continue;
        }
        keep[i] = true;
        let d = p.degree().unwrap_or(0);
        for pm in &param_monos {
            if pm.degree() + d > degree {
                continue;
            }
            let q = &Polynomial::term(Rational::ONE, pm.clone()) * p;
            let terms: Vec<(Monomial, Rational)> =
                q.terms().map(|(m, c)| (m.clone(), c.clone())).collect();
            monos.extend(terms.iter().map(|(m, _)| m.clone()));
            rows.push(terms);
        }
        monos.sort();
        monos.dedup();
    }
    polys
        .into_iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(p))
        .collect()
}

impl PoissonTensor {
    /// A basis of the polynomial Casimirs of total degree at most `degree` with zero constant
    /// term. Without a magnetic term the degree counts the dual coordinates; with one it counts
    /// the dual coordinates and the parameters together (the central coordinates of the extension),
    /// and a Casimir times a function of the parameters alone is not listed again (for fixed
    /// parameters it is the same Casimir).
    ///
    /// ```
    /// use lie_core::{families, PoissonTensor, Sign, Symbols};
    /// let dual = vec!["Pi".into(), "Px".into(), "Py".into()];
    /// let t = PoissonTensor::lie_poisson(&families::se2(), Sign::Minus, dual).unwrap();
    /// let c = t.casimirs(2).unwrap();
    /// assert_eq!(c.len(), 1);
    /// assert_eq!(c[0].display(&t.coordinates().symbols()).to_string(), "Px^2 + Py^2");
    /// ```
    pub fn casimirs(&self, degree: u32) -> Result<Vec<Polynomial>, CasimirError> {
        let n = self.dim();
        if self.magnetic().is_zero() {
            check_size(n, degree)?;
            let found = casimir_kernel(n, degree, &|i, j| self.lie_poisson_entry(i, j));
            return Ok(found.iter().map(primitive).collect());
        }
        let (ext, values) = self.central_extension().ok_or(CasimirError::NotPoisson)?;
        let m = ext.dim();
        check_size(m, degree)?;
        let s = match self.sign() {
            Sign::Minus => Rational::from(-1),
            Sign::Plus => Rational::ONE,
        };
        let lam = |i: usize, j: usize| {
            let mut p = Polynomial::zero();
            for (k, c) in ext.bracket_basis(i, j) {
                p.add_term(Monomial::var(*k), &(&s * c));
            }
            p
        };
        let found = casimir_kernel(m, degree, &lam);
        // Back to the original layout: the central coordinate t (variable n + t) becomes its
        // parameter (variable n + r of the layout) or the constant 1.
        let far = usize::MAX / 2;
        let coords = self.coordinates();
        let back: Vec<Polynomial> = found
            .iter()
            .map(|p| {
                let mut q = p.map_vars(|v| if v >= n { far + (v - n) } else { v });
                for (t, val) in values.iter().enumerate() {
                    let target = match val {
                        CentralValue::Parameter(r) => Polynomial::var(coords.param(*r)),
                        CentralValue::One => Polynomial::constant(Rational::ONE),
                    };
                    q = q.substitute(far + t, &target);
                }
                // Drop the constant term: a Casimir is defined up to a constant.
                let mut out = Polynomial::zero();
                for (mono, c) in q.terms() {
                    if mono.degree() > 0 {
                        out.add_term(mono.clone(), c);
                    }
                }
                out
            })
            .filter(|p| p.variables().iter().any(|v| *v < n))
            .map(|p| primitive(&p))
            .collect();
        let params: Vec<usize> = (0..coords.parameters.len())
            .map(|r| coords.param(r))
            .collect();
        Ok(independent_over_parameters(back, &params, degree))
    }
}

fn check_size(variables: usize, degree: u32) -> Result<(), CasimirError> {
    let unknowns = monomial_count(variables, degree);
    match unknowns {
        Some(u) if u <= MAX_CASIMIR_UNKNOWNS => Ok(()),
        _ => Err(CasimirError::TooLarge {
            degree,
            variables,
            unknowns,
        }),
    }
}
