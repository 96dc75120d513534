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

use std::collections::BTreeMap;

use crate::grading::{diagonal_weights, gradings_of_relations, neutral};
use crate::linalg::{canonicalize, Echelon, SparseVec};
use crate::poisson::{casimir_block, monomial_count, CentralValue, PoissonTensor, Sign};
use crate::{Monomial, Polynomial, Rational};

/// The largest number of unknown coefficients a Casimir search will take on: the monomials that
/// can enter a Casimir (those of weight 0 under the diagonal elements of the basis, see
/// [`crate::grading`]), which the search then solves weight block by weight block.
pub const MAX_CASIMIR_UNKNOWNS: u128 = 20_000;

/// The most monomials a Casimir search sorts by weight to find its unknowns (about half a second).
pub const MAX_CASIMIR_MONOMIALS: u128 = 10_000_000;

/// A weight by its non-zero entries (index, value).
type SparseWeight = Vec<(usize, i64)>;

/// The most independent Casimirs a search returns: the answer's own size (an abelian algebra has
/// every monomial as a Casimir, 518 665 of degree ≤ 3 in 144 variables). The search stops as soon
/// as it has found more.
pub const MAX_CASIMIRS: usize = 25_000;

/// Why a Casimir search was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CasimirError {
    /// The magnetic term is not a 2-cocycle, so the tensor is not Poisson.
    NotPoisson,
    /// The search would need more unknowns than [`MAX_CASIMIR_UNKNOWNS`], or would have to sort
    /// more monomials than [`MAX_CASIMIR_MONOMIALS`] to find them.
    TooLarge {
        /// The degree asked for.
        degree: u32,
        /// The number of variables.
        variables: usize,
        /// The monomials of degree 1 to `degree` (`None` when that number overflows).
        unknowns: Option<u128>,
        /// Of those, the unknowns of the largest block the search would solve (the monomials of
        /// one weight, among those of weight 0 under the diagonal elements of the basis): `None`
        /// when the basis is not graded (every monomial is an unknown of one system) or when there
        /// were too many monomials to sort.
        graded: Option<u128>,
        /// The number of blocks of the search (1 when the basis is not graded).
        blocks: usize,
        /// Whether the basis has diagonal elements, which cut the unknowns down.
        diagonal: bool,
        /// Whether the basis is graded (or has diagonal elements): the limit is then per block.
        split: bool,
    },
    /// The answer itself is too large: more than [`MAX_CASIMIRS`] independent Casimirs.
    TooMany {
        /// The degree asked for.
        degree: u32,
        /// The number of variables.
        variables: usize,
        /// The unknowns (monomials that may enter a Casimir) of the search.
        unknowns: usize,
    },
}

impl fmt::Display for CasimirError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CasimirError::NotPoisson => write!(
                f,
                "the magnetic term is not a 2-cocycle, so the bracket is not Poisson and has no Casimirs to find"
            ),
            CasimirError::TooMany {
                degree,
                variables,
                unknowns,
            } => write!(
                f,
                "degree {degree} in {variables} variables has more than {MAX_CASIMIRS} independent Casimirs (the limit on the answer; of the {unknowns} monomials that may enter one, the search had found that many when it stopped), so ask for a lower degree"
            ),
            CasimirError::TooLarge {
                degree,
                variables,
                unknowns,
                graded,
                blocks,
                diagonal,
                split,
            } => {
                let u = unknowns.map_or("more than 2^128".to_string(), |u| u.to_string());
                match (graded, split) {
                    (Some(g), _) if *blocks > 1 || !*diagonal => write!(
                        f,
                        "degree {degree} in {variables} variables needs {g} unknown coefficients in the largest of its {blocks} blocks (the monomials of one weight under the grading of the basis{}, of {u} in all); the limit is {MAX_CASIMIR_UNKNOWNS} per block, so ask for a lower degree",
                        if *diagonal { ", among those of weight 0 under its diagonal elements" } else { "" }
                    ),
                    (Some(g), _) => write!(
                        f,
                        "degree {degree} in {variables} variables needs {g} unknown coefficients (the monomials of weight 0 under the diagonal elements of the basis, of {u} in all); the limit is {MAX_CASIMIR_UNKNOWNS}, so ask for a lower degree"
                    ),
                    (None, true) => write!(
                        f,
                        "degree {degree} in {variables} variables has {u} monomials to sort by weight; the limit is {MAX_CASIMIR_MONOMIALS}, so ask for a lower degree"
                    ),
                    (None, false) => write!(
                        f,
                        "degree {degree} in {variables} variables needs {u} unknown coefficients; the limit is {MAX_CASIMIR_UNKNOWNS}, so ask for a lower degree"
                    ),
                }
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
        if self.family().is_some() || !self.magnetic().monomials.is_empty() {
            return self.family_casimirs(degree);
        }
        if self.magnetic().is_zero() {
            let found = graded_casimir_kernel(n, degree, &|i, j| self.lie_poisson_entry(i, j))?;
            return Ok(found.iter().map(primitive).collect());
        }
        let (ext, values) = self.central_extension().ok_or(CasimirError::NotPoisson)?;
        let m = ext.dim();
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
        let found = graded_casimir_kernel(m, degree, &lam)?;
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

impl PoissonTensor {
    /// The Casimirs of the tensor of a family (or of a magnetic term with products or quotients of
    /// parameters): the parameters are coordinates of their own with
    /// zero rows and columns (each is a Casimir), the search runs in the dual coordinates and the
    /// parameters together, and the polynomials in the parameters alone are dropped.
    fn family_casimirs(&self, degree: u32) -> Result<Vec<Polynomial>, CasimirError> {
        let n = self.dim();
        let coords = self.coordinates();
        let lams: Vec<Vec<Polynomial>> = (0..n)
            .map(|i| (0..n).map(|j| self.entry(i, j)).collect())
            .collect();
        // The parameters that occur in Λ are the search's variables n, n + 1, …; the others
        // (of the Hamiltonian alone) would only multiply Casimirs by functions of themselves.
        let mut used: Vec<usize> = lams
            .iter()
            .flatten()
            .flat_map(Polynomial::variables)
            .filter(|v| *v >= n)
            .collect();
        used.sort_unstable();
        used.dedup();
        let compact = |v: usize| used.binary_search(&v).map_or(v, |k| n + k);
        let found = graded_casimir_kernel(n + used.len(), degree, &|i, j| {
            if i < n && j < n {
                lams[i][j].map_vars(compact)
            } else {
                Polynomial::zero()
            }
        })?;
        let back: Vec<Polynomial> = found
            .into_iter()
            .filter(|p| p.variables().iter().any(|v| *v < n))
            .map(|p| primitive(&p.map_vars(|v| if v < n { v } else { used[v - n] })))
            .collect();
        let params: Vec<usize> = (0..coords.parameters.len())
            .map(|k| coords.param(k))
            .collect();
        Ok(independent_over_parameters(back, &params, degree))
    }
}

/// The polynomials `C` of degree `1..=d` in the variables `0..n` with `Σ_i ∂_i C Λ_ij = 0` for
/// every `j` (`lam(i, j)` gives `Λ_ij`): a basis of that space, the kernel of the linear system on
/// the coefficients, solved by weight.
///
/// When every `Λ_ij` is linear in the variables (a Lie–Poisson tensor), its support grades the
/// variables ([`crate::grading`]): the system splits into one block per weight, each solved on
/// its own. A variable `h` with `Λ_hk = λ_k μ_k` for every `k` gives the equations `(Σ a_k λ_k)
/// c_a = 0`, one unknown each, so only the monomials `μ^a` with `Σ a_k λ_k = 0` are unknowns at
/// all. The answer is the one the whole system gives: the reduced row-echelon form of a
/// block-diagonal system is the union of its blocks', and its kernel basis (one vector per free
/// column) is the same.
fn graded_casimir_kernel(
    n: usize,
    d: u32,
    lam: &dyn Fn(usize, usize) -> Polynomial,
) -> Result<Vec<Polynomial>, CasimirError> {
    let lams: Vec<Vec<Polynomial>> = (0..n)
        .map(|i| (0..n).map(|j| lam(i, j)).collect())
        .collect();
    // The system is block-diagonal for weights w with wt(t) = w_i + w_j for every term t of
    // every Λ_ij: the row of {μ^a, μ_j} from t then has the weight wt(a) + w_j. When every Λ_ij is
    // linear in the variables, these are the support relations w_k = w_i + w_j of a bracket.
    let mut relations = Vec::new();
    let mut linear = true;
    for (i, row) in lams.iter().enumerate() {
        for (j, l) in row.iter().enumerate() {
            for (m, _) in l.terms() {
                if !matches!(m.factors(), [(k, 1)] if *k < n) {
                    linear = false;
                }
                let mut r: Vec<(usize, i64)> = m
                    .factors()
                    .iter()
                    .map(|(v, e)| (*v, i64::from(*e)))
                    .collect();
                r.push((i, -1));
                r.push((j, -1));
                relations.push(r);
            }
        }
    }
    let (grading, parity) = gradings_of_relations(n, relations);
    let diag = if linear {
        diagonal_weights(n, |h| {
            (0..n)
                .map(|k| {
                    let l = &lams[h][k];
                    match l.terms().next() {
                        None => Some(Rational::ZERO),
                        Some((m, c)) if l.terms().count() == 1 && m.factors() == [(k, 1)] => {
                            Some(c.clone())
                        }
                        _ => None,
                    }
                })
                .collect()
        })
    } else {
        Vec::new()
    };
    let all = monomial_count(n, d);
    // Split by the diagonal elements, the ℤ-grading or the grading modulo 2: the limit on the
    // unknowns is then one of each block, after sorting at most MAX_CASIMIR_MONOMIALS.
    let split = !diag.is_empty() || !grading.is_trivial() || parity.iter().any(|m| *m != 0);
    let too_large = |graded: Option<u128>, blocks: usize| CasimirError::TooLarge {
        degree: d,
        variables: n,
        unknowns: all,
        graded,
        blocks,
        diagonal: !diag.is_empty(),
        split,
    };
    let limit = if split {
        MAX_CASIMIR_MONOMIALS
    } else {
        MAX_CASIMIR_UNKNOWNS
    };
    match all {
        Some(u) if u <= limit => {}
        _ => return Err(too_large(None, 1)),
    }
    // Graded modulo 2 alone: the blocks' sizes are counted before any monomial is made, so a
    // search too large for its largest block is refused at once.
    if diag.is_empty() && grading.is_trivial() {
        let counts = parity_counts(n, d, &parity);
        let largest = counts.values().copied().max().unwrap_or(0);
        if largest > MAX_CASIMIR_UNKNOWNS {
            return Err(too_large(Some(largest), counts.len()));
        }
    }
    let monos = neutral_monomials(n, d, &diag);
    // Blocks of columns by weight (in ℤʳ, and modulo 2), each in increasing column order.
    // Weights are kept by their non-zero entries: a grading of large rank (ℤ¹⁴⁴ for an abelian
    // algebra) gives each monomial of low degree only a few.
    let mut blocks: BTreeMap<(SparseWeight, u64), Vec<usize>> = BTreeMap::new();
    for (col, m) in monos.iter().enumerate() {
        let w: Vec<(usize, i64)> = grading
            .weight_of(m.factors().iter().map(|(v, e)| (*v, i64::from(*e))))
            .map(|w| w.into_iter().enumerate().filter(|(_, x)| *x != 0).collect())
            // A weight beyond i64 cannot be told apart: one block of its own for all of those.
            .unwrap_or_else(|| vec![(usize::MAX, i64::MIN)]);
        let p = m
            .factors()
            .iter()
            .filter(|(_, e)| e % 2 != 0)
            .fold(0u64, |p, (v, _)| p ^ parity[*v]);
        blocks.entry((w, p)).or_default().push(col);
    }
    let largest = blocks.values().map(Vec::len).max().unwrap_or(0);
    if largest as u128 > MAX_CASIMIR_UNKNOWNS {
        return Err(too_large(Some(largest as u128), blocks.len()));
    }
    let mut kernel: Vec<SparseVec> = Vec::new();
    for cols in blocks.values() {
        let block: Vec<&Monomial> = cols.iter().map(|&c| &monos[c]).collect();
        for v in casimir_block(&block, &lams) {
            kernel.push(v.into_iter().map(|(c, x)| (cols[c], x)).collect());
        }
        if kernel.len() > MAX_CASIMIRS {
            return Err(CasimirError::TooMany {
                degree: d,
                variables: n,
                unknowns: monos.len(),
            });
        }
    }
    // One vector per free column, which is its last entry: the whole system's order.
    kernel.sort_by_key(|v| v.last().map(|e| e.0));
    Ok(kernel
        .into_iter()
        .map(|v| Polynomial::from_terms(v.into_iter().map(|(c, x)| (monos[c].clone(), x))))
        .collect())
}

/// The number of monomials of degree `1..=d` in `n` variables in each class modulo 2 (the
/// exclusive or of `parity[v]` over the variables of odd exponent), by dynamic programming over
/// the variables: `count[k][c]`, the products of the first variables of degree `k` in class `c`.
fn parity_counts(n: usize, d: u32, parity: &[u64]) -> BTreeMap<u64, u128> {
    let d = d as usize;
    let mut count: Vec<BTreeMap<u64, u128>> = vec![BTreeMap::new(); d + 1];
    count[0].insert(0, 1);
    for &mask in parity.iter().take(n) {
        let mut next: Vec<BTreeMap<u64, u128>> = vec![BTreeMap::new(); d + 1];
        for (k, classes) in count.iter().enumerate() {
            for (&c, &m) in classes {
                for e in 0..=d - k {
                    let class = if e % 2 == 1 { c ^ mask } else { c };
                    let slot = next[k + e].entry(class).or_insert(0);
                    *slot = slot.saturating_add(m);
                }
            }
        }
        count = next;
    }
    let mut total: BTreeMap<u64, u128> = BTreeMap::new();
    for classes in &count[1..] {
        for (&c, &m) in classes {
            let slot = total.entry(c).or_insert(0);
            *slot = slot.saturating_add(m);
        }
    }
    total
}

/// The monomials of degree `1..=d` in `n` variables whose total eigenvalue vanishes for every
/// diagonal element (all of them when there are none), in the monomial order (that of
/// `poisson::monomials_up_to`).
fn neutral_monomials(n: usize, d: u32, diag: &[Vec<i64>]) -> Vec<Monomial> {
    fn rec(
        start: usize,
        n: usize,
        left: u32,
        cur: &mut Vec<(usize, i64)>,
        diag: &[Vec<i64>],
        out: &mut Vec<Monomial>,
    ) {
        if !cur.is_empty() && neutral(diag, cur) {
            out.push(Monomial::from_pairs(
                cur.iter().map(|(v, e)| (*v, *e as i32)),
            ));
        }
        if left == 0 {
            return;
        }
        for v in start..n {
            for e in 1..=left {
                cur.push((v, i64::from(e)));
                rec(v + 1, n, left - e, cur, diag, out);
                cur.pop();
            }
        }
    }
    let mut out = Vec::new();
    rec(0, n, d, &mut Vec::new(), diag, &mut out);
    out.sort();
    out
}

/// Deterministic points with small rational coordinates, none of them zero (for generic ranks:
/// a rank reached at some point is a lower bound of the generic rank, and by the Schwartz–Zippel
/// lemma equal to it at all but a thin set of points; the largest over several points is taken).
fn sample_points(len: usize, count: usize) -> Vec<Vec<Rational>> {
    let mut rng = crate::random::Lcg::new(0x9e37_79b9_7f4a_7c15);
    (0..count)
        .map(|_| {
            (0..len)
                .map(|_| {
                    let state = rng.next();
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
    /// rational parameter values). Each rank is computed modulo the prime 2⁶¹ − 1
    /// ([`crate::linalg::rank_mod_prime`]; exact elimination over ℚ where the prime divides a
    /// denominator), which never exceeds the rank over ℚ, so the result is a lower bound of the
    /// generic rank, equal to it but on a thin set of points and primes (Schwartz–Zippel).
    /// [`PoissonTensor::invariant_count`] says when Casimirs found prove it.
    pub fn generic_rank(&self) -> usize {
        let c = self.coordinates();
        let n = self.dim();
        let len = n + c.parameters.len() + c.gradient.len();
        sample_points(len, SAMPLES)
            .iter()
            .map(|pt| {
                let rows: Vec<Vec<Rational>> = (0..n)
                    .filter_map(|i| (0..n).map(|j| self.entry(i, j).eval(pt)).collect())
                    .collect();
                crate::linalg::rank_mod_prime(&rows).unwrap_or_else(|| {
                    let mut e = Echelon::new(n);
                    for row in &rows {
                        e.insert(crate::linalg::sparse_from_dense(row));
                    }
                    e.rank()
                })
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

/// A value of a parameter at which the Casimirs change: the parameter, its value (0: the
/// magnetic term's part in that parameter vanishes and a family's structure constants are taken
/// there), the generic rank of Λ there and a basis of the
/// Casimirs there up to the degree searched.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpecialValue {
    /// The index of the parameter.
    pub parameter: usize,
    /// Its value.
    pub value: Rational,
    /// The generic rank of Λ at that value (the other parameters generic).
    pub generic_rank: usize,
    /// A basis of the polynomial Casimirs there, up to the degree.
    pub casimirs: Vec<Polynomial>,
}

impl PoissonTensor {
    /// The values of the parameters at which the Casimirs up to `degree` change: for each
    /// parameter of the magnetic term or of a family's structure constants (not in a
    /// denominator), its value 0 (the only value probed) when the generic rank
    /// of Λ there differs from the generic one or the number of Casimirs up to `degree` does
    /// (`generic` is [`PoissonTensor::casimirs`]`(degree)`). A search refused there is left out.
    ///
    /// ```
    /// use lie_core::{families, PoissonTensor, Sign, TwoForm};
    /// // ℝ² with {x, y} = −B: symplectic for B ≠ 0, zero at B = 0, where x and y are Casimirs.
    /// let r2 = lie_core::Algebra::builder(["X", "Y"]).build().unwrap();
    /// let t = PoissonTensor::lie_poisson(&r2, Sign::Minus, vec!["x".into(), "y".into()])
    ///     .unwrap()
    ///     .with_magnetic(vec!["B".into()], vec![TwoForm::wedge(2, 0, 1)], TwoForm::zero(2))
    ///     .unwrap();
    /// let generic = t.casimirs(1).unwrap();
    /// assert!(generic.is_empty());
    /// let special = t.special_values(1, &generic);
    /// assert_eq!(special.len(), 1);
    /// assert_eq!((special[0].generic_rank, special[0].casimirs.len()), (0, 2));
    /// ```
    pub fn special_values(&self, degree: u32, generic: &[Polynomial]) -> Vec<SpecialValue> {
        let mut rank = None;
        let mut out = Vec::new();
        let in_family = |r: usize| {
            self.family().is_some_and(|f| {
                f.denominator_parameters().binary_search(&r).is_err()
                    && (0..f.dim()).any(|i| {
                        (0..f.dim()).any(|j| {
                            f.bracket_basis(i, j)
                                .iter()
                                .any(|(_, c)| c.variables().contains(&r))
                        })
                    })
            })
        };
        let in_monomials = |r: usize| {
            self.magnetic()
                .monomials
                .iter()
                .any(|(m, _)| m.exponent(r) > 0)
        };
        for (r, f) in self.magnetic().per_parameter.iter().enumerate() {
            if f.is_zero() && !in_family(r) && !in_monomials(r) {
                continue;
            }
            let Some(t) = self.with_parameter_zero(r) else {
                continue;
            };
            let Ok(c) = t.casimirs(degree) else { continue };
            let at = t.generic_rank();
            let rank = *rank.get_or_insert_with(|| self.generic_rank());
            if at != rank || c.len() != generic.len() {
                out.push(SpecialValue {
                    parameter: r,
                    value: Rational::ZERO,
                    generic_rank: at,
                    casimirs: c,
                });
            }
        }
        out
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

    /// The graded search gives the same basis, vector for vector, as the whole system with
    /// every monomial an unknown, on algebras with and without gradings and diagonal elements,
    /// and on a central extension's tensor (a magnetic term's search).
    #[test]
    fn the_graded_search_is_the_whole_systems_answer() {
        use crate::chevalley::{chevalley, SimplyLaced};
        let cases = [
            (families::gl(3), 3),
            (families::sl(3), 3),
            (families::sl2(), 4),
            (families::sp(2), 2),
            (families::upper_triangular(3), 3),
            (families::strictly_upper_triangular(4), 3),
            (families::h3(), 3),
            (families::heisenberg(2), 3),
            (families::se2(), 4),
            (families::se(3), 2),
            (families::so(4), 2),
            (families::so(3), 4),
            (families::so(4), 4),
            (families::so(5), 2),
            (families::oscillator(), 3),
            (chevalley(SimplyLaced::A(2)).unwrap(), 3),
            (chevalley(SimplyLaced::D(4)).unwrap(), 2),
        ];
        for (alg, d) in cases {
            let dual: Vec<String> = (0..alg.dim()).map(|i| format!("m{i}")).collect();
            let t = PoissonTensor::lie_poisson(&alg, Sign::Minus, dual).unwrap();
            let lam = |i: usize, j: usize| t.lie_poisson_entry(i, j);
            let graded = graded_casimir_kernel(alg.dim(), d, &lam).unwrap();
            let whole = crate::poisson::casimir_kernel(alg.dim(), d, &lam);
            assert_eq!(graded, whole, "{:?} degree {d}", alg.names());
        }
        // Heisenberg's Casimir Z has a weight of its own (not 0) and is found.
        let dual: Vec<String> = ["x", "y", "z"].map(String::from).to_vec();
        let t = PoissonTensor::lie_poisson(&families::h3(), Sign::Minus, dual).unwrap();
        assert_eq!(t.casimirs(1).unwrap().len(), 1);
    }

    /// E8 at degree 2: 31 124 monomials, of which 164 have weight 0; one Casimir, the Killing
    /// form's inverse, checked by bracketing it with every coordinate.
    #[test]
    fn e8_has_one_quadratic_casimir() {
        use crate::chevalley::{chevalley, SimplyLaced};
        let e8 = chevalley(SimplyLaced::E(8)).unwrap();
        let dual: Vec<String> = (0..248).map(|i| format!("m{i}")).collect();
        let t = PoissonTensor::lie_poisson(&e8, Sign::Minus, dual).unwrap();
        let c = t.casimirs(2).unwrap();
        assert_eq!(c.len(), 1);
        for j in 0..248 {
            let mut b = Polynomial::zero();
            for i in 0..248 {
                b = &b + &(&c[0].derivative(i) * &t.lie_poisson_entry(i, j));
            }
            assert!(b.is_zero(), "{{C, m{j}}} = {b:?}");
        }
        // No cubic invariant: degree 3 (2 604 003 monomials, 20 620 of weight 0 … or fewer)
        // gives the same one.
        assert_eq!(t.casimirs(3).unwrap(), c);
    }

    /// The block sizes counted by parity are those of the monomials made one by one.
    #[test]
    fn parity_counts_are_the_blocks_of_the_monomials() {
        for (alg, d) in [
            (families::so(3), 7),
            (families::so(4), 3),
            (families::se2(), 4),
        ] {
            let n = alg.dim();
            let mut relations = Vec::new();
            for i in 0..n {
                for j in 0..n {
                    for (k, _) in alg.bracket_basis(i, j) {
                        relations.push(vec![(*k, 1), (i, -1), (j, -1)]);
                    }
                }
            }
            let (_, parity) = crate::grading::gradings_of_relations(n, relations);
            let mut by_hand: BTreeMap<u64, u128> = BTreeMap::new();
            for m in neutral_monomials(n, d, &[]) {
                let p = m
                    .factors()
                    .iter()
                    .filter(|(_, e)| e % 2 != 0)
                    .fold(0u64, |p, (v, _)| p ^ parity[*v]);
                *by_hand.entry(p).or_insert(0) += 1;
            }
            assert!(by_hand.len() > 1, "{:?}", alg.names());
            assert_eq!(parity_counts(n, d, &parity), by_hand, "{:?}", alg.names());
        }
    }

    /// so(8) in its basis `L_ij` has no ℤ-grading and no diagonal element, but `L_ij` ↦ `e_i + e_j`
    /// modulo 2 grades it: the 35 959 monomials of degree ≤ 4 fall into blocks of at most 20 000,
    /// and the search finds the quadratic Casimir, its square, the Pfaffian and the quartic, as in
    /// the Chevalley basis `d(4)`; each is checked by bracketing it with every coordinate.
    #[test]
    fn so8_in_its_own_basis_has_the_pfaffian() {
        use crate::chevalley::{chevalley, SimplyLaced};
        let so8 = families::so(8);
        let dual: Vec<String> = (0..28).map(|i| format!("m{i}")).collect();
        let t = PoissonTensor::lie_poisson(&so8, Sign::Minus, dual.clone()).unwrap();
        let c = t.casimirs(4).unwrap();
        let d4 = chevalley(SimplyLaced::D(4)).unwrap();
        let t4 = PoissonTensor::lie_poisson(&d4, Sign::Minus, dual).unwrap();
        assert_eq!(c.len(), t4.casimirs(4).unwrap().len());
        let degrees: Vec<u32> = c
            .iter()
            .map(|p| p.terms().map(|(m, _)| m.degree()).max().unwrap())
            .collect();
        assert_eq!(
            degrees.iter().filter(|d| **d == 4).count(),
            3,
            "{degrees:?}"
        );
        assert_eq!(
            degrees.iter().filter(|d| **d == 2).count(),
            1,
            "{degrees:?}"
        );
        // The Pfaffian: a multilinear quartic, each term a product of four distinct L_ij.
        assert!(c.iter().any(|p| p
            .terms()
            .all(|(m, _)| m.degree() == 4 && m.factors().iter().all(|(_, e)| *e == 1))));
        for p in &c {
            for j in 0..28 {
                let mut b = Polynomial::zero();
                for i in 0..28 {
                    b = &b + &(&p.derivative(i) * &t.lie_poisson_entry(i, j));
                }
                assert!(b.is_zero(), "{{C, m{j}}} = {b:?}");
            }
        }
    }
}
