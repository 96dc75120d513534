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

use crate::linalg::{canonicalize, Echelon, SparseVec};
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

/// Deterministic points with small rational coordinates, none of them zero (for generic ranks:
/// a rank reached at some point is a lower bound of the generic rank, and by the Schwartz–Zippel
/// lemma equal to it at all but a thin set of points; the largest over several points is taken).
fn sample_points(len: usize, count: usize) -> Vec<Vec<Rational>> {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    (0..count)
        .map(|_| {
            (0..len)
                .map(|_| {
                    state = state
                        .wrapping_mul(6_364_136_223_846_793_005)
                        .wrapping_add(1_442_695_040_888_963_407);
                    let a = ((state >> 33) % 29) as i64 - 14;
                    let b = ((state >> 13) % 7) as i64 + 2;
                    Rational::new(if a == 0 { 15 } else { a } * b + 1, b)
                        .expect("non-zero denominator")
                })
                .collect()
        })
        .collect()
}

/// How many points the generic ranks are sampled at.
const SAMPLES: usize = 4;

/// The rank of the gradients (in the dual coordinates) of `polys` at `point` (layout values).
fn gradient_rank(polys: &[Polynomial], coords: &crate::Coordinates, point: &[Rational]) -> usize {
    let n = coords.dual.len();
    let mut e = Echelon::new(n);
    for p in polys {
        let g: Option<Vec<Rational>> = (0..n)
            .map(|j| p.derivative(coords.mu(j)).eval(point))
            .collect();
        if let Some(g) = g {
            e.insert(crate::linalg::sparse_from_dense(&g));
        }
    }
    e.rank()
}

/// The invariants a Casimir search can and cannot account for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InvariantCount {
    /// The generic rank of Λ (its rank at generic points and parameter values).
    pub generic_rank: usize,
    /// `dim − generic rank`: the number of functionally independent Casimirs near a generic
    /// point (local invariants, not necessarily polynomial).
    pub independent_invariants: usize,
    /// How many of them the polynomials given account for (the rank of their gradients at
    /// generic points).
    pub found: usize,
}

impl PoissonTensor {
    /// The generic rank of Λ: the largest rank at a few deterministic rational points (with
    /// rational parameter values), computed exactly.
    pub fn generic_rank(&self) -> usize {
        let c = self.coordinates();
        let n = self.dim();
        let len = n + c.parameters.len() + c.gradient.len();
        sample_points(len, SAMPLES)
            .iter()
            .map(|pt| {
                let mut e = Echelon::new(n);
                for i in 0..n {
                    let row: Option<Vec<Rational>> =
                        (0..n).map(|j| self.entry(i, j).eval(pt)).collect();
                    if let Some(row) = row {
                        e.insert(crate::linalg::sparse_from_dense(&row));
                    }
                }
                e.rank()
            })
            .max()
            .unwrap_or(0)
    }

    /// The count of invariants: the generic rank of Λ, `dim − rank`, and how many of them the
    /// Casimirs `casimirs` account for.
    pub fn invariant_count(&self, casimirs: &[Polynomial]) -> InvariantCount {
        let c = self.coordinates();
        let n = self.dim();
        let rank = self.generic_rank();
        let len = n + c.parameters.len() + c.gradient.len();
        let found = sample_points(len, SAMPLES)
            .iter()
            .map(|pt| gradient_rank(casimirs, c, pt))
            .max()
            .unwrap_or(0);
        InvariantCount {
            generic_rank: rank,
            independent_invariants: n - rank,
            found,
        }
    }
}

/// A minimal set of generators of the Casimirs `casimirs` (a basis up to total degree
/// `degree`, as [`PoissonTensor::casimirs`] gives it): in increasing degree, each Casimir that is
/// not a linear combination of products of the generators kept before it (times monomials in the
/// parameters, which are constants for fixed parameter values) within the degree. So(3)'s
/// `m1² + m2² + m3²` and its square give the generator `m1² + m2² + m3²` alone.
pub fn casimir_generators(
    casimirs: &[Polynomial],
    coords: &crate::Coordinates,
    degree: u32,
) -> Vec<Polynomial> {
    let params: Vec<usize> = (0..coords.parameters.len())
        .map(|r| coords.param(r))
        .collect();
    let param_monos: Vec<Monomial> = std::iter::once(Monomial::one())
        .chain(
            crate::poisson::monomials_up_to(params.len(), degree)
                .into_iter()
                .map(|m| Monomial::from_pairs(m.factors().iter().map(|(v, e)| (params[*v], *e)))),
        )
        .collect();
    let mut order: Vec<&Polynomial> = casimirs.iter().collect();
    order.sort_by_key(|p| p.degree());
    // The span of every product of generators within the degree, times parameter monomials, as
    // vectors over the monomials of degree ≤ `degree` in the layout's variables.
    let vars = coords.dual.len() + params.len();
    let Some(cols) = monomial_count(vars, degree).and_then(|c| usize::try_from(c).ok()) else {
        return order.into_iter().cloned().collect();
    };
    let mut index: std::collections::HashMap<Monomial, usize> = std::collections::HashMap::new();
    let mut vec_of = |q: &Polynomial| -> SparseVec {
        canonicalize(
            q.terms()
                .map(|(m, c)| {
                    let next = index.len();
                    (*index.entry(m.clone()).or_insert(next), c.clone())
                })
                .collect(),
        )
    };
    let mut span = Echelon::new(cols);
    let mut gens: Vec<Polynomial> = Vec::new();
    for p in order {
        if span.contains(&vec_of(p)) {
            continue;
        }
        gens.push(p.clone());
        // The products that contain the new generator: it times nondecreasing runs of the
        // generators (each multiset once), while within the degree.
        let mut frontier: Vec<(Polynomial, usize)> = vec![(p.clone(), 0)];
        while let Some((q, from)) = frontier.pop() {
            let d = q.degree().unwrap_or(0);
            for pm in &param_monos {
                if pm.degree() + d <= degree {
                    span.insert(vec_of(&q.mul_monomial(pm)));
                }
            }
            for (i, g) in gens.iter().enumerate().skip(from) {
                if g.degree().unwrap_or(0) + d <= degree {
                    frontier.push((&q * g, i));
                }
            }
        }
    }
    gens
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{families, Sign};

    #[test]
    fn so3_has_one_generator_and_its_rank_leaves_one_invariant() {
        let dual: Vec<String> = ["m1", "m2", "m3"].map(String::from).to_vec();
        let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, dual).unwrap();
        let c = t.casimirs(4).unwrap();
        assert_eq!(c.len(), 2);
        let g = casimir_generators(&c, t.coordinates(), 4);
        assert_eq!(g.len(), 1);
        assert_eq!(
            g[0].display(&t.coordinates().symbols()).to_string(),
            "m1^2 + m2^2 + m3^2"
        );
        let count = t.invariant_count(&g);
        assert_eq!(
            count,
            InvariantCount {
                generic_rank: 2,
                independent_invariants: 1,
                found: 1
            }
        );
    }
}
