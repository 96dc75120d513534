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

/// Keeps the polynomials that are linearly independent of the ones before them.
fn independent(polys: Vec<Polynomial>) -> Vec<Polynomial> {
    let mut monos: Vec<Monomial> = polys
        .iter()
        .flat_map(|p| p.terms().map(|(m, _)| m.clone()))
        .collect();
    monos.sort();
    monos.dedup();
    let mut e = Echelon::new(monos.len());
    polys
        .into_iter()
        .filter(|p| {
            let v = canonicalize(
                p.terms()
                    .map(|(m, c)| (monos.binary_search(m).expect("collected"), c.clone()))
                    .collect(),
            );
            e.insert(v)
        })
        .collect()
}

impl PoissonTensor {
    /// A basis of the polynomial Casimirs of total degree at most `degree` with zero constant
    /// term. Without a magnetic term the degree counts the dual coordinates; with one it counts
    /// the dual coordinates and the parameters together (the central coordinates of the extension).
    ///
    /// ```
    /// use lie_core::{families, PoissonTensor, Sign, Symbols};
    /// let t = PoissonTensor::lie_poisson(&families::se2(), Sign::Minus, vec!["Pi".into(), "Px".into(), "Py".into()]);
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
        Ok(independent(back))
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
