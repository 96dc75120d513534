//! Equilibria and their stability, exactly: at a rational point of g* (and rational parameter
//! values) the residual of the equations, the tangent space of the symplectic leaf (the image of
//! Λ(μ)), the linearization, its characteristic polynomial over ℚ and what that decides, the
//! energy–Casimir(–momentum) test, the higher-order terms of H where the second variation is
//! degenerate, and one [`Verdict`] with its reason.
//!
//! - At a **regular** point (rank Λ(μ) equal to the generic rank at these parameter values) the
//!   linearization is restricted to the tangent space of the leaf, where it is Hamiltonian: its
//!   characteristic polynomial is `q(λ²)`, and an eigenvalue leaves the imaginary axis exactly
//!   when `q` has a root off `(−∞, 0]`, which Sturm sequences decide ([`UPoly`]). A repeated
//!   eigenvalue is semisimple exactly when the square-free part of the characteristic polynomial
//!   annihilates the matrix. The energy–Casimir test (Holm, Marsden, Ratiu and Weinstein 1985):
//!   ∇H + Σ λ_i ∇C_i + Σ ν_j ∇J_j = 0 and the second variation definite on the tangent space of
//!   the leaf cut by the conserved quantities `J_j`; where the multipliers are not unique, the
//!   family is searched for a definite one (exactly for one free multiplier, on a grid of
//!   rational points, each checked exactly, for more). Where the second variation is singular
//!   with a one-dimensional kernel, H on the leaf is expanded to order [`HIGHER_ORDER`] and reduced
//!   to the kernel (the splitting lemma): a strict extremum is nonlinearly stable, and on a
//!   two-dimensional leaf (one degree of freedom) anything else is a saddle, unstable.
//! - At a **singular** point (a smaller leaf) the leaf says nothing of the motion in g*: the
//!   linearization is taken in all of g* (an eigenvalue with positive real part is unstable) and
//!   the energy–Casimir test in all of g*, on the common kernel of the gradients (for a
//!   definite form there, H + Σ λ_i C_i + κ Σ (C_i − c_i)² is a Lyapunov function for κ large);
//!   otherwise the verdict is [`Verdict::Undetermined`].
//!
//! The eigenvalues themselves are numbers, computed from the characteristic polynomial in the
//! numeric layer (`lie_dynamics::stability`); the verdict does not depend on them.

use crate::linalg::{dense_from_sparse, sparse_from_dense, Echelon, Matrix};
use crate::{
    Coordinates, Equations, Hamiltonian, Monomial, PoissonTensor, Polynomial, Rational, UPoly,
};

/// The order to which H is expanded along the leaf where the second variation is degenerate.
pub const HIGHER_ORDER: u32 = 6;

/// The largest leaf the higher-order test expands H on (the expansion has a term for every
/// monomial of degree ≤ [`HIGHER_ORDER`] in the leaf's coordinates: 3003 for 8 of them).
pub const MAX_HIGHER_ORDER_LEAF: usize = 8;

/// The largest space on which a grid of multipliers is searched (two or three free ones: 13²
/// or 13³ exact definiteness tests).
const MAX_GRID_SPACE: usize = 12;
/// The definiteness of the second variation on the tangent space of the leaf.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Definiteness {
    /// Positive definite: a strict minimum of H on the leaf.
    PositiveDefinite,
    /// Negative definite: a strict maximum of H on the leaf.
    NegativeDefinite,
    /// Non-singular with both signs: a saddle on the leaf.
    Indefinite,
    /// Singular: the second variation does not decide.
    Degenerate,
}

impl Definiteness {
    /// `positive definite`, `negative definite`, `indefinite` or `degenerate`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Definiteness::PositiveDefinite => "positive definite",
            Definiteness::NegativeDefinite => "negative definite",
            Definiteness::Indefinite => "indefinite",
            Definiteness::Degenerate => "degenerate",
        }
    }

    /// True for a definite form, which makes the equilibrium nonlinearly (Lyapunov) stable.
    pub fn is_definite(&self) -> bool {
        matches!(
            self,
            Definiteness::PositiveDefinite | Definiteness::NegativeDefinite
        )
    }
}

/// The definiteness of a symmetric rational matrix, exactly: singular is `Degenerate`; otherwise
/// Sylvester's criterion on the leading principal minors (a non-singular symmetric matrix that
/// is not definite is indefinite). The empty matrix is positive definite.
pub fn definiteness(q: &Matrix) -> Definiteness {
    let r = q.nrows();
    let minor = |k: usize| -> Rational {
        let m = Matrix::from_rows(
            (0..k)
                .map(|i| (0..k).map(|j| q.get(i, j).clone()).collect())
                .collect(),
        );
        m.and_then(|m| m.determinant()).unwrap_or(Rational::ONE)
    };
    let minors: Vec<Rational> = (1..=r).map(minor).collect();
    if minors.last().is_some_and(Rational::is_zero) {
        return Definiteness::Degenerate;
    }
    if minors.iter().all(|m| *m > Rational::ZERO) {
        return Definiteness::PositiveDefinite;
    }
    if minors.iter().enumerate().all(|(k, m)| {
        if k % 2 == 0 {
            m.is_negative()
        } else {
            *m > Rational::ZERO
        }
    }) {
        return Definiteness::NegativeDefinite;
    }
    Definiteness::Indefinite
}

/// The verdict on a point, one vocabulary for every command.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Lyapunov stable: a conserved function has a strict extremum there (a definite second
    /// variation, or a strict extremum of H on the leaf decided by higher-order terms).
    NonlinearlyStable,
    /// Every eigenvalue of the linearization on the leaf is on the imaginary axis and
    /// semisimple; the energy tests do not decide.
    SpectrallyStable,
    /// Every eigenvalue is on the imaginary axis, but one is not semisimple (a Jordan block):
    /// the linearization grows polynomially; the energy tests do not decide.
    LinearlyUnstable,
    /// An eigenvalue has a positive real part, or H has a saddle on a one-degree-of-freedom
    /// leaf.
    Unstable,
    /// Nothing the analysis tries decides (at a singular point: no growing eigenvalue in g*,
    /// and no definite energy–Casimir function).
    Undetermined,
    /// The right-hand side does not vanish there.
    NotAnEquilibrium,
}

impl Verdict {
    /// `nonlinearly stable`, `spectrally stable`, `linearly unstable`, `unstable`,
    /// `undetermined` or `not an equilibrium`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::NonlinearlyStable => "nonlinearly stable",
            Verdict::SpectrallyStable => "spectrally stable",
            Verdict::LinearlyUnstable => "linearly unstable",
            Verdict::Unstable => "unstable",
            Verdict::Undetermined => "undetermined",
            Verdict::NotAnEquilibrium => "not an equilibrium",
        }
    }
}

/// What the characteristic polynomial of the linearization decides, exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// `det(λ I − A)` of the linearization judged.
    pub characteristic: UPoly,
    /// True when `A` is the linearization in all of g* (at a singular point); false when it is
    /// restricted to the tangent space of the leaf.
    pub in_dual: bool,
    /// True when some eigenvalue has a positive real part.
    pub right_half_plane: bool,
    /// True when `A` is diagonalizable over ℂ (its minimal polynomial is square-free).
    pub semisimple: bool,
}

/// The energy–Casimir(–momentum) test at an equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyCasimir {
    /// The multipliers, one per Casimir given and then one per conserved quantity, with
    /// ∇H + Σ λ_i ∇C_i + Σ ν_j ∇J_j = 0 at the point: a definite choice where the search found
    /// one, otherwise one solution. `None` when ∇H is not in the span of those gradients there.
    pub multipliers: Option<Vec<Rational>>,
    /// How many multipliers are free (the dimension of the family of solutions).
    pub free: usize,
    /// The dimension of the space the second variation is tested on.
    pub space_dimension: usize,
    /// The definiteness of the second variation there for `multipliers` (`Degenerate` when
    /// there are no multipliers).
    pub second_variation: Definiteness,
    /// True when H enters only as `(H − H₀)²` (at a singular point): the multipliers then solve
    /// Σ λ_i ∇C_i + Σ ν_j ∇J_j = 0, and the space tested is also cut by ∇H.
    pub energy_squared: bool,
}

/// What the terms of H beyond the second order decide along a one-dimensional kernel of the
/// second variation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extremum {
    /// A strict local minimum of H on the leaf.
    Minimum,
    /// A strict local maximum of H on the leaf.
    Maximum,
    /// Not a local extremum.
    Saddle,
    /// H reduced to the kernel vanishes to the order tried (the point may lie on a curve of
    /// equilibria).
    Undecided,
}

/// The higher-order test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HigherOrder {
    /// The order of the first non-zero term of H reduced to the kernel (the order tried when
    /// `Undecided`).
    pub order: u32,
    /// What it decides.
    pub extremum: Extremum,
}

/// What the exact layer knows about a point.
#[derive(Clone, Debug, PartialEq)]
pub struct PointAnalysis {
    /// The right-hand sides at the point.
    pub residual: Vec<Rational>,
    /// The dimension of the leaf through the point, rank Λ(μ).
    pub leaf_dimension: usize,
    /// The generic rank of Λ at these parameter values.
    pub generic_rank: usize,
    /// A basis of the tangent space of the leaf (the image of Λ(μ)), one row per vector.
    pub leaf_basis: Vec<Vec<Rational>>,
    /// The Jacobian ∂f_i/∂μ_k at the point.
    pub jacobian: Matrix,
    /// At an equilibrium: the linearization restricted to the tangent space of the leaf, in
    /// `leaf_basis` (`J b_k = Σ_l A_lk b_l`). `None` away from an equilibrium.
    pub restricted: Option<Matrix>,
    /// At an equilibrium: the spectrum of the linearization judged (on the leaf at a regular
    /// point, in g* at a singular one).
    pub spectrum: Option<Spectrum>,
    /// At an equilibrium: the energy–Casimir test.
    pub energy_casimir: Option<EnergyCasimir>,
    /// Where the second variation on the leaf is singular with a one-dimensional kernel: the
    /// higher-order test.
    pub higher_order: Option<HigherOrder>,
    /// The verdict.
    pub verdict: Verdict,
    /// Why, in one line.
    pub reason: String,
    /// For data known only to a relative rounding (masses of a body computed in floating point):
    /// that rounding, as given to [`analyse_within`].
    pub rounding: Option<Rational>,
    /// With a rounding: the tolerance of each right-hand side, `16 ε Σ |terms|` at the point
    /// (empty for exact data).
    pub residual_tolerance: Vec<Rational>,
}

impl PointAnalysis {
    /// True when every right-hand side vanishes at the point, or, for rounded data, is within
    /// its tolerance.
    pub fn is_equilibrium(&self) -> bool {
        self.is_exact_equilibrium()
            || (!self.residual_tolerance.is_empty()
                && self
                    .residual
                    .iter()
                    .zip(&self.residual_tolerance)
                    .all(|(r, t)| r.abs() <= *t))
    }

    /// True when every right-hand side vanishes at the point exactly.
    pub fn is_exact_equilibrium(&self) -> bool {
        self.residual.iter().all(Rational::is_zero)
    }

    /// True when the leaf is smaller than the generic one.
    pub fn is_singular(&self) -> bool {
        self.leaf_dimension < self.generic_rank
    }
}

/// Why a point could not be analysed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StabilityError {
    /// The point or the parameters have the wrong length.
    Length {
        /// What was given.
        what: &'static str,
        /// How many values are needed.
        expected: usize,
        /// How many were given.
        found: usize,
    },
    /// A kinetic Hamiltonian without a mass matrix: make it a polynomial first
    /// ([`Hamiltonian::kinetic_polynomial`]).
    Kinetic,
    /// A value in a denominator is 0 at the point (a parameter in a denominator set to 0).
    Undefined,
    /// The equations do not preserve the leaves of the tensor (they were derived on another
    /// tensor): the linearization leaves the tangent space of its leaf.
    Mismatch,
    /// A conserved quantity given does not Poisson-commute with H at these parameter values.
    NotConserved {
        /// Its position among those given.
        index: usize,
        /// `{J, H}`, with the parameter values put in (polynomial in the dual coordinates).
        rate: Polynomial,
    },
    /// The linearization cannot be judged in `f64` (kept for the numeric layer: an entry is
    /// beyond its range, or the eigenvalues do not converge).
    BeyondF64,
}

impl std::fmt::Display for StabilityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StabilityError::Length {
                what,
                expected,
                found,
            } => write!(f, "{what} has {found} values; {expected} are needed"),
            StabilityError::Kinetic => write!(
                f,
                "a kinetic Hamiltonian needs its mass matrix to be analysed (give --mass, or make H a polynomial)"
            ),
            StabilityError::Undefined => write!(
                f,
                "the equations are undefined there: a parameter in a denominator is 0"
            ),
            StabilityError::BeyondF64 => write!(
                f,
                "the eigenvalues there cannot be computed in floating point: an entry is beyond its range (about 1.8e308); scale the system"
            ),
            StabilityError::Mismatch => write!(
                f,
                "the equations were not derived on this Poisson tensor: their linearization leaves the tangent space of its leaf"
            ),
            StabilityError::NotConserved { index, rate } => write!(
                f,
                "conserved quantity {} does not Poisson-commute with H: {{J, H}} = {rate:?} (in x0, x1, … for the coordinates); give a first integral of this system",
                index + 1
            ),
        }
    }
}

impl std::error::Error for StabilityError {}

/// `p` with the parameters set to `params` (dual coordinates kept, gradient components 0);
/// `None` when a parameter in a denominator is 0.
pub fn with_parameters(
    p: &Polynomial,
    coords: &Coordinates,
    params: &[Rational],
) -> Option<Polynomial> {
    let n = coords.dual.len();
    let mut out = Polynomial::zero();
    for (m, c) in p.terms() {
        let mut c = c.clone();
        let mut keep = Vec::new();
        let mut zero = false;
        for &(v, e) in m.factors() {
            if v < n {
                keep.push((v, e));
            } else if v < n + params.len() {
                let x = &params[v - n];
                let x = if e < 0 { x.recip()? } else { x.clone() };
                c *= &x.pow(e.unsigned_abs());
            } else {
                zero = true;
            }
        }
        if !zero {
            out.add_term(Monomial::from_pairs(keep), &c);
        }
    }
    Some(out)
}

/// Checks that each of `conserved` Poisson-commutes with H for the equations `eq` at these
/// parameter values: `Σ_i ∂J/∂μ_i f_i = 0` identically in the coordinates.
pub fn check_conserved(
    eq: &Equations,
    conserved: &[Polynomial],
    params: &[Rational],
) -> Result<(), StabilityError> {
    let c = eq.coordinates();
    let n = c.dual.len();
    let rhs: Vec<Polynomial> = (0..n)
        .map(|i| with_parameters(&eq.rhs(i), c, params).ok_or(StabilityError::Undefined))
        .collect::<Result<_, _>>()?;
    for (index, j) in conserved.iter().enumerate() {
        let j = with_parameters(j, c, params).ok_or(StabilityError::Undefined)?;
        let mut rate = Polynomial::zero();
        for (i, f) in rhs.iter().enumerate() {
            rate.add_product(&j.derivative(c.mu(i)), f);
        }
        if !rate.is_zero() {
            return Err(StabilityError::NotConserved { index, rate });
        }
    }
    Ok(())
}

/// The rank of Λ at deterministic points of g* with the parameters at `params`: the generic
/// rank for these parameter values (the largest of several samples).
fn generic_rank_at(tensor: &PoissonTensor, params: &[Rational]) -> Result<usize, StabilityError> {
    let c = tensor.coordinates();
    let n = tensor.dim();
    let mut rng = crate::random::Lcg::new(0x2545_f491_4f6c_dd1d);
    let mut best = 0;
    for _ in 0..4 {
        let mut pt: Vec<Rational> = (0..n)
            .map(|_| {
                let state = rng.next();
                let a = ((state >> 33) % 61) as i64 - 30;
                let b = ((state >> 13) % 11) as i64 + 1;
                Rational::new(if a == 0 { 31 } else { a }, b).expect("non-zero")
            })
            .collect();
        pt.extend_from_slice(params);
        pt.resize(n + c.parameters.len() + c.gradient.len(), Rational::ZERO);
        let mut e = Echelon::new(n);
        for i in 0..n {
            let row: Vec<Rational> = (0..n)
                .map(|j| {
                    tensor
                        .entry(i, j)
                        .eval(&pt)
                        .ok_or(StabilityError::Undefined)
                })
                .collect::<Result<_, _>>()?;
            e.insert(sparse_from_dense(&row));
        }
        best = best.max(e.rank());
    }
    Ok(best)
}

/// `vᵀ M w` for dense vectors.
fn form(m: &Matrix, v: &[Rational], w: &[Rational]) -> Rational {
    let mw = m.apply(w).expect("square");
    let mut s = Rational::ZERO;
    for (x, y) in v.iter().zip(&mw) {
        s.add_mul(x, y);
    }
    s
}

/// The Gram matrix `Bᵀ M B` of the form `M` on the vectors `basis`.
fn restrict_form(m: &Matrix, basis: &[Vec<Rational>]) -> Matrix {
    let r = basis.len();
    let mut q = Matrix::zeros(r, r);
    for (a, va) in basis.iter().enumerate() {
        for (b, vb) in basis.iter().enumerate() {
            q.set(a, b, form(m, va, vb));
        }
    }
    q
}

/// A basis of `{ v ∈ span(basis) : g · v = 0 for every g in cuts }`.
fn cut(basis: &[Vec<Rational>], cuts: &[Vec<Rational>]) -> Vec<Vec<Rational>> {
    let r = basis.len();
    let n = basis.first().map_or(0, Vec::len);
    let mut e = Echelon::new(r);
    for g in cuts {
        let row: Vec<Rational> = basis
            .iter()
            .map(|b| {
                let mut s = Rational::ZERO;
                for (x, y) in g.iter().zip(b) {
                    s.add_mul(x, y);
                }
                s
            })
            .collect();
        e.insert(sparse_from_dense(&row));
    }
    e.kernel()
        .iter()
        .map(|k| {
            let mut v = vec![Rational::ZERO; n];
            for (a, x) in k {
                for (vi, bi) in v.iter_mut().zip(&basis[*a]) {
                    vi.add_mul(x, bi);
                }
            }
            v
        })
        .collect()
}

/// `det(A + t B)` as a polynomial in `t` (square matrices of one size), by interpolation at
/// `t = 0, 1, …, n`.
fn det_pencil(a: &Matrix, b: &Matrix) -> UPoly {
    let n = a.nrows();
    let ts: Vec<Rational> = (0..=n as i64).map(Rational::from).collect();
    let vals: Vec<Rational> = ts
        .iter()
        .map(|t| {
            let mut m = a.clone();
            for i in 0..n {
                for j in 0..n {
                    let v = a.get(i, j) + &(t * b.get(i, j));
                    m.set(i, j, v);
                }
            }
            m.determinant().unwrap_or(Rational::ONE)
        })
        .collect();
    // Newton's divided differences.
    let mut coef = vals.clone();
    for k in 1..coef.len() {
        for i in (k..coef.len()).rev() {
            let d = &ts[i] - &ts[i - k];
            coef[i] = (&coef[i] - &coef[i - 1]).checked_div(&d).expect("distinct");
        }
    }
    let mut p = UPoly::constant(coef[n].clone());
    for i in (0..n).rev() {
        p = p
            .mul(&UPoly::linear_root(&ts[i]))
            .add(&UPoly::constant(coef[i].clone()));
    }
    p
}

/// The largest integer not above `x`.
fn floor(x: &Rational) -> Rational {
    let n: Rational = x.to_big_rational().floor().into();
    n
}

/// The rational of least denominator (then least size) in the open interval `(a, b)`, `a ≥ 0`,
/// `b` `None` for +∞ (continued fractions).
fn simplest_above(a: &Rational, b: Option<&Rational>) -> Rational {
    let f = floor(a);
    let next = &f + &Rational::ONE;
    if b.is_none_or(|b| next < *b) {
        return next;
    }
    let b = b.expect("finite");
    let inner_b = (b - &f).recip().expect("b > f");
    let rest = if *a == f {
        simplest_above(&inner_b, None)
    } else {
        let inner_a = (a - &f).recip().expect("a > f");
        simplest_above(&inner_b, Some(&inner_a))
    };
    &f + &rest.recip().expect("positive")
}

/// The simplest rational strictly between `a < b`.
fn simplest_between(a: &Rational, b: &Rational) -> Rational {
    if a.is_negative() && *b > Rational::ZERO {
        Rational::ZERO
    } else if !a.is_negative() {
        simplest_above(a, Some(b))
    } else {
        -simplest_above(&-b, Some(&-a))
    }
}

/// Rational points to try for one free multiplier: 0, and the simplest rational in each gap
/// between the real roots of `det(Q0 + t Q1)` and beyond them (definiteness can change only at
/// a root; each point is checked exactly, so a root computed inexactly costs completeness at
/// worst, never soundness).
fn pencil_candidates(q0: &Matrix, q1: &Matrix) -> Vec<Rational> {
    let d = det_pencil(q0, q1);
    let mut out = vec![Rational::ZERO];
    if d.is_zero() {
        return out;
    }
    let roots: Vec<Rational> = d
        .real_roots()
        .into_iter()
        .filter_map(Rational::from_f64)
        .collect();
    let Some((first, last)) = roots.first().zip(roots.last()) else {
        return out;
    };
    out.push(simplest_between(
        &(first - &(first.abs() + Rational::ONE)),
        first,
    ));
    for w in roots.windows(2) {
        if w[0] < w[1] {
            out.push(simplest_between(&w[0], &w[1]));
        }
    }
    out.push(simplest_between(
        last,
        &(last + &(last.abs() + Rational::ONE)),
    ));
    out
}

/// The energy–Casimir(–momentum) test: `grads` are the gradients of the Casimirs and then of
/// the conserved quantities at the point, `hessians` their Hessians, `space` the basis of the
/// space tested on.
fn energy_casimir(
    grad_h: &[Rational],
    hess_h: &Matrix,
    grads: &[Vec<Rational>],
    hessians: &[Matrix],
    space: &[Vec<Rational>],
) -> EnergyCasimir {
    let n = grad_h.len();
    let m = grads.len();
    let mut span = Echelon::with_tracking(n);
    for g in grads {
        span.insert(sparse_from_dense(g));
    }
    let minus: Vec<Rational> = grad_h.iter().map(|x| -x).collect();
    let Some(sol) = span.coordinates(&sparse_from_dense(&minus)) else {
        return EnergyCasimir {
            multipliers: None,
            free: 0,
            space_dimension: space.len(),
            second_variation: Definiteness::Degenerate,
            energy_squared: false,
        };
    };
    let mut l0 = vec![Rational::ZERO; m];
    for (i, x) in sol {
        l0[i] = x;
    }
    // The free directions: ν with Σ ν_k ∇G_k = 0.
    let mut cols = Echelon::new(m);
    for j in 0..n {
        let col: Vec<Rational> = grads.iter().map(|g| g[j].clone()).collect();
        cols.insert(sparse_from_dense(&col));
    }
    let free: Vec<Vec<Rational>> = cols
        .kernel()
        .iter()
        .map(|k| dense_from_sparse(k, m))
        .collect();
    let q_of = |l: &[Rational]| -> Matrix {
        restrict_form(&hess_h_plus(hess_h, hessians, Some(l)), space)
    };
    let combine = |ts: &[Rational]| -> Vec<Rational> {
        let mut l = l0.clone();
        for (t, f) in ts.iter().zip(&free) {
            for (li, fi) in l.iter_mut().zip(f) {
                li.add_mul(t, fi);
            }
        }
        l
    };
    let first = definiteness(&q_of(&l0));
    let done = |l: Vec<Rational>, d: Definiteness| EnergyCasimir {
        multipliers: Some(l),
        free: free.len(),
        space_dimension: space.len(),
        second_variation: d,
        energy_squared: false,
    };
    if first.is_definite() || free.is_empty() {
        return done(l0, first);
    }
    let candidates: Vec<Vec<Rational>> = if free.len() == 1 {
        let q0 = q_of(&l0);
        let q1 = {
            let l1 = combine(&[Rational::ONE]);
            let mut d = q_of(&l1);
            for a in 0..d.nrows() {
                for b in 0..d.ncols() {
                    let v = d.get(a, b) - q0.get(a, b);
                    d.set(a, b, v);
                }
            }
            d
        };
        pencil_candidates(&q0, &q1)
            .into_iter()
            .map(|t| vec![t])
            .collect()
    } else if free.len() <= 3 && space.len() <= MAX_GRID_SPACE {
        // A grid of rational points, each checked exactly.
        let values: Vec<Rational> = [-4i64, -2, -1, 1, 2, 4]
            .iter()
            .flat_map(|&a| [Rational::from(a), Rational::new(a, 8).expect("non-zero")])
            .chain([Rational::ZERO])
            .collect();
        let mut grid: Vec<Vec<Rational>> = vec![Vec::new()];
        for _ in 0..free.len() {
            grid = grid
                .into_iter()
                .flat_map(|g| {
                    values.iter().map(move |v| {
                        let mut h = g.clone();
                        h.push(v.clone());
                        h
                    })
                })
                .collect();
        }
        grid
    } else {
        Vec::new()
    };
    for ts in candidates {
        let l = combine(&ts);
        let d = definiteness(&q_of(&l));
        if d.is_definite() {
            return done(l, d);
        }
    }
    done(l0, first)
}

/// `a · b` without the terms of degree above `d`.
fn mul_trunc(a: &Polynomial, b: &Polynomial, d: u32) -> Polynomial {
    let mut out = Polynomial::zero();
    for (ma, ca) in a.terms() {
        for (mb, cb) in b.terms() {
            if ma.degree() + mb.degree() <= d {
                out.add_term(ma.mul(mb), &(ca * cb));
            }
        }
    }
    out
}

/// `p(subs_0, subs_1, …)` without the terms of degree above `d` (every `subs_v` without a
/// constant term, so no term of higher degree can drop below `d`).
fn compose(p: &Polynomial, subs: &[Polynomial], d: u32) -> Polynomial {
    let mut out = Polynomial::zero();
    let mut powers: Vec<Vec<Polynomial>> = subs
        .iter()
        .map(|_| vec![Polynomial::constant(Rational::ONE)])
        .collect();
    for (m, c) in p.terms() {
        if m.degree() > d {
            continue;
        }
        let mut t = Polynomial::constant(c.clone());
        for &(v, e) in m.factors() {
            let e = e.unsigned_abs() as usize;
            while powers[v].len() <= e {
                let next = mul_trunc(powers[v].last().expect("one"), &subs[v], d);
                powers[v].push(next);
            }
            t = mul_trunc(&t, &powers[v][e], d);
        }
        out = &out + &t;
    }
    out
}

/// `H(μ(x)) − H(μ0)` on the leaf, as a polynomial in the tangent coordinates `x` to order
/// [`HIGHER_ORDER`]: `μ(x) = μ0 + Σ x_a t_a + Σ w_b(x) ∇C_b` with `C_b(μ(x)) = c_b` solved order by
/// order. `None` when the Casimirs do not cut out the leaf (not `n − r` independent gradients).
fn on_leaf(
    h: &Polynomial,
    casimirs: &[Polynomial],
    mu: &[Rational],
    tangent: &[Vec<Rational>],
) -> Option<Polynomial> {
    let n = mu.len();
    let r = tangent.len();
    let d = HIGHER_ORDER;
    // Independent Casimirs that cut out the leaf: n − r of them, with independent gradients.
    let at = |p: &Polynomial| p.eval(mu);
    let mut normal = Echelon::new(n);
    let mut cut_out: Vec<(Polynomial, Vec<Rational>, Rational)> = Vec::new();
    for c in casimirs {
        let g: Vec<Rational> = (0..n)
            .map(|j| at(&c.derivative(j)))
            .collect::<Option<_>>()?;
        if normal.insert(sparse_from_dense(&g)) {
            cut_out.push((c.clone(), g, at(c)?));
        }
    }
    if cut_out.len() != n - r {
        return None;
    }
    // μ(x) = μ0 + Σ x_a t_a + Σ w_b(x) ∇C_b, with C_b(μ(x)) = c_b solved order by order:
    // w ← w − G⁻¹ (C(μ(x)) − c), G_bc = ∇C_b · ∇C_c.
    let kk = cut_out.len();
    let gram = Matrix::from_rows(
        cut_out
            .iter()
            .map(|(_, gb, _)| {
                cut_out
                    .iter()
                    .map(|(_, gc, _)| {
                        let mut s = Rational::ZERO;
                        for (x, y) in gb.iter().zip(gc) {
                            s.add_mul(x, y);
                        }
                        s
                    })
                    .collect()
            })
            .collect(),
    )
    .unwrap_or_else(|| Matrix::zeros(0, 0));
    let ginv = if kk == 0 {
        Matrix::zeros(0, 0)
    } else {
        gram.inverse()?
    };
    let linear: Vec<Polynomial> = (0..n)
        .map(|j| {
            Polynomial::linear(
                &tangent
                    .iter()
                    .enumerate()
                    .map(|(a, t)| (a, t[j].clone()))
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let mut w: Vec<Polynomial> = vec![Polynomial::zero(); kk];
    let shifted = |p: &Polynomial, disp: &[Polynomial]| -> Polynomial {
        // p(μ0 + disp), then the constant term dropped.
        let subs: Vec<Polynomial> = (0..n)
            .map(|j| &disp[j] + &Polynomial::constant(mu[j].clone()))
            .collect();
        // The substitutions have constant terms here: expand exactly, then truncate.
        let mut out = Polynomial::zero();
        for (m, c) in p.terms() {
            let mut t = Polynomial::constant(c.clone());
            for &(v, e) in m.factors() {
                for _ in 0..e.unsigned_abs() {
                    t = mul_trunc(&t, &subs[v], d);
                }
            }
            out = &out + &t;
        }
        out
    };
    let displacement = |w: &[Polynomial]| -> Vec<Polynomial> {
        (0..n)
            .map(|j| {
                let mut p = linear[j].clone();
                for (b, (_, gb, _)) in cut_out.iter().enumerate() {
                    p.add_scaled(&gb[j], &w[b]);
                }
                p
            })
            .collect()
    };
    for _ in 0..d {
        let disp = displacement(&w);
        let defect: Vec<Polynomial> = cut_out
            .iter()
            .map(|(c, _, level)| {
                let mut v = shifted(c, &disp);
                v.add_scaled(&-Rational::ONE, &Polynomial::constant(level.clone()));
                v
            })
            .collect();
        for (b, wb) in w.iter_mut().enumerate() {
            for (c, dc) in defect.iter().enumerate() {
                wb.add_scaled(&-ginv.get(b, c), dc);
            }
        }
    }
    let disp = displacement(&w);
    let mut g = shifted(h, &disp);
    g.add_scaled(&-at(h)?, &Polynomial::constant(Rational::ONE));
    Some(g)
}

/// The higher-order test on the leaf: `h` and `casimirs` with the parameters put in (in the
/// dual coordinates), the leaf's tangent basis `tangent` at `mu`, and `q` the second variation
/// on it (singular). `None` when the test does not apply (a kernel of dimension other than one,
/// or Casimirs that do not cut out the leaf).
fn higher_order(
    h: &Polynomial,
    casimirs: &[Polynomial],
    mu: &[Rational],
    tangent: &[Vec<Rational>],
    q: &Matrix,
) -> Option<HigherOrder> {
    let r = tangent.len();
    let d = HIGHER_ORDER;
    // The kernel of q, and a complement (its image, which q is non-singular on).
    let mut rows = Echelon::new(r);
    for i in 0..r {
        rows.insert(sparse_from_dense(q.row(i)));
    }
    let kernel = rows.kernel();
    if kernel.len() != 1 {
        return None;
    }
    let k = dense_from_sparse(&kernel[0], r);
    let complement: Vec<Vec<Rational>> = rows
        .rref()
        .iter()
        .map(|v| dense_from_sparse(v, r))
        .collect();
    let g = on_leaf(h, casimirs, mu, tangent)?;
    // g(x) on the leaf; x = k y + Σ z_j p_j with z = φ(y) solving ∂g/∂z = 0 (y is variable 0).
    let y = Polynomial::var(0);
    let grads: Vec<Polynomial> = (0..r).map(|a| g.derivative(a)).collect();
    let qz = Matrix::from_rows(
        complement
            .iter()
            .map(|pi| complement.iter().map(|pj| form(q, pi, pj)).collect())
            .collect(),
    )
    .unwrap_or_else(|| Matrix::zeros(0, 0));
    let qz_inv = if complement.is_empty() {
        Matrix::zeros(0, 0)
    } else {
        qz.inverse()?
    };
    let mut z: Vec<Polynomial> = vec![Polynomial::zero(); complement.len()];
    let x_of = |z: &[Polynomial]| -> Vec<Polynomial> {
        (0..r)
            .map(|a| {
                let mut p = y.scale(&k[a]);
                for (j, pj) in complement.iter().enumerate() {
                    p.add_scaled(&pj[a], &z[j]);
                }
                p
            })
            .collect()
    };
    for _ in 0..d {
        let x = x_of(&z);
        let gx: Vec<Polynomial> = grads.iter().map(|ga| compose(ga, &x, d)).collect();
        // ∂g/∂z_j = Σ_a p_j[a] ∂_a g; the Hessian in z is qz (the quadratic part of g is ½ xᵀ q x).
        let dz: Vec<Polynomial> = complement
            .iter()
            .map(|pj| {
                let mut s = Polynomial::zero();
                for (a, ga) in gx.iter().enumerate() {
                    s.add_scaled(&pj[a], ga);
                }
                s
            })
            .collect();
        for (i, zi) in z.iter_mut().enumerate() {
            for (j, dj) in dz.iter().enumerate() {
                zi.add_scaled(&-qz_inv.get(i, j), dj);
            }
        }
    }
    let reduced = compose(&g, &x_of(&z), d);
    let lead = (2..=d).find_map(|e| {
        let c = reduced.coefficient(&Monomial::from_pairs([(0, e as i32)]));
        (!c.is_zero()).then_some((e, c))
    });
    let Some((order, c)) = lead else {
        return Some(HigherOrder {
            order: d,
            extremum: Extremum::Undecided,
        });
    };
    // The non-degenerate part's sign.
    let part = definiteness(&qz);
    let extremum = if order % 2 == 1 {
        Extremum::Saddle
    } else {
        match (part, c > Rational::ZERO) {
            (Definiteness::PositiveDefinite, true) => Extremum::Minimum,
            (Definiteness::NegativeDefinite, false) => Extremum::Maximum,
            _ => Extremum::Saddle,
        }
    };
    Some(HigherOrder { order, extremum })
}

/// Analyses the point `mu` with parameter values `params` (both exact) for the equations of a
/// polynomial Hamiltonian on `tensor`, with the Casimirs `casimirs` and the further first
/// integrals `conserved` (polynomials in the layout of the tensor's coordinates, as
/// [`PoissonTensor::casimirs`] gives them; each conserved quantity is checked to
/// Poisson-commute with H), and decides the verdict.
///
/// ```
/// use lie_core::{families, stability, Equations, Hamiltonian, Monomial, PoissonTensor, Polynomial, Rational, Sign};
/// // The free rigid body with I = (1, 2, 3) spinning about its third (major) axis.
/// let dual = vec!["m1".into(), "m2".into(), "m3".into()];
/// let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, dual).unwrap();
/// let h = Polynomial::from_terms((0..3).map(|i| {
///     (Monomial::from_pairs([(i, 2)]), Rational::new(1, 2 * (i as i64 + 1)).unwrap())
/// }));
/// let eq = Equations::derive(&t, &Hamiltonian::Polynomial(h));
/// let at = [Rational::ZERO, Rational::ZERO, Rational::ONE];
/// let a = stability::analyse(&t, &eq, &t.casimirs(2).unwrap(), &[], &at, &[]).unwrap();
/// assert!(a.is_equilibrium());
/// assert_eq!(a.leaf_dimension, 2);
/// // H is least on the sphere |m| = 1 there: a positive definite second variation.
/// let ec = a.energy_casimir.as_ref().unwrap();
/// assert_eq!(ec.second_variation, stability::Definiteness::PositiveDefinite);
/// assert_eq!(a.verdict, stability::Verdict::NonlinearlyStable);
/// // The intermediate axis: an eigenvalue with positive real part, decided exactly.
/// let b = stability::analyse(&t, &eq, &t.casimirs(2).unwrap(), &[], &[Rational::ZERO, Rational::ONE, Rational::ZERO], &[]).unwrap();
/// assert_eq!(b.verdict, stability::Verdict::Unstable);
/// ```
pub fn analyse(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    conserved: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<PointAnalysis, StabilityError> {
    analyse_within(tensor, eq, casimirs, conserved, mu, params, None)
}

/// The point in the layout of the equations (coordinates, parameters, zeros for the gradient),
/// with the exact evaluations the analysis takes there.
struct At<'a> {
    point: Vec<Rational>,
    c: &'a Coordinates,
    n: usize,
}

impl At<'_> {
    fn value(&self, p: &Polynomial) -> Result<Rational, StabilityError> {
        p.eval(&self.point).ok_or(StabilityError::Undefined)
    }

    fn grad(&self, p: &Polynomial) -> Result<Vec<Rational>, StabilityError> {
        (0..self.n)
            .map(|j| self.value(&p.derivative(self.c.mu(j))))
            .collect()
    }

    fn hess(&self, p: &Polynomial) -> Result<Matrix, StabilityError> {
        let n = self.n;
        let mut m = Matrix::zeros(n, n);
        for j in 0..n {
            let dj = p.derivative(self.c.mu(j));
            for k in 0..n {
                m.set(j, k, self.value(&dj.derivative(self.c.mu(k)))?);
            }
        }
        Ok(m)
    }

    /// Λ(μ).
    fn tensor(&self, tensor: &PoissonTensor) -> Result<Matrix, StabilityError> {
        let n = self.n;
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                m.set(i, j, self.value(&tensor.entry(i, j))?);
            }
        }
        Ok(m)
    }
}

/// The first stage: the request checked, the residual (and its tolerance for rounded data), the
/// Jacobian and the leaf's tangent space; the analysis as far as it goes without the verdict.
#[allow(clippy::type_complexity)]
fn point_data<'a>(
    tensor: &'a PoissonTensor,
    eq: &'a Equations,
    conserved: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    rounding: Option<&Rational>,
) -> Result<(PointAnalysis, At<'a>, &'a Polynomial), StabilityError> {
    let c = tensor.coordinates();
    let n = tensor.dim();
    if mu.len() != n {
        return Err(StabilityError::Length {
            what: "the point",
            expected: n,
            found: mu.len(),
        });
    }
    if params.len() != c.parameters.len() {
        return Err(StabilityError::Length {
            what: "the parameters",
            expected: c.parameters.len(),
            found: params.len(),
        });
    }
    let Hamiltonian::Polynomial(h) = eq.hamiltonian() else {
        return Err(StabilityError::Kinetic);
    };
    check_conserved(eq, conserved, params)?;
    let mut point: Vec<Rational> = mu.to_vec();
    point.extend_from_slice(params);
    point.extend(std::iter::repeat_n(Rational::ZERO, c.gradient.len()));
    let at = At { point, c, n };
    let residual: Vec<Rational> = (0..n)
        .map(|i| at.value(&eq.rhs(i)))
        .collect::<Result<_, _>>()?;
    let residual_tolerance: Vec<Rational> = match rounding {
        None => Vec::new(),
        Some(eps) => {
            let sixteen_eps = eps * &Rational::from(16);
            (0..n)
                .map(|i| {
                    let mut s = Rational::ZERO;
                    for (m, c) in eq.rhs(i).terms() {
                        s += &at.value(&Polynomial::term(c.clone(), m.clone()))?.abs();
                    }
                    Ok(&s * &sixteen_eps)
                })
                .collect::<Result<_, StabilityError>>()?
        }
    };
    let mut jacobian = Matrix::zeros(n, n);
    for i in 0..n {
        let f = eq.rhs(i);
        for k in 0..n {
            jacobian.set(i, k, at.value(&f.derivative(c.mu(k)))?);
        }
    }
    // The tangent space of the leaf: the row space of Λ(μ) (= its image, Λ being antisymmetric).
    let lambda = at.tensor(tensor)?;
    let mut image = Echelon::new(n);
    for i in 0..n {
        let row: Vec<Rational> = (0..n).map(|j| lambda.get(i, j).clone()).collect();
        image.insert(sparse_from_dense(&row));
    }
    let leaf: Vec<Vec<Rational>> = image
        .rref()
        .iter()
        .map(|v| dense_from_sparse(v, n))
        .collect();
    let r = leaf.len();
    let generic_rank = generic_rank_at(tensor, params)?.max(r);
    let out = PointAnalysis {
        residual,
        leaf_dimension: r,
        generic_rank,
        leaf_basis: leaf,
        jacobian,
        restricted: None,
        spectrum: None,
        energy_casimir: None,
        higher_order: None,
        verdict: Verdict::NotAnEquilibrium,
        reason: if rounding.is_some() {
            "the right-hand side there exceeds what the rounding of the data allows".into()
        } else {
            "the right-hand side does not vanish there".into()
        },
        rounding: rounding.cloned(),
        residual_tolerance,
    };
    Ok((out, at, h))
}

/// At an equilibrium within rounding: the linearization `Λ(μ)∇²F` with the least-squares
/// multipliers, and ∇H replaced by its part in the span of the gradients (so the energy–Casimir
/// test solves exactly).
fn rounded_linearization(
    at: &At,
    tensor: &PoissonTensor,
    grads: &[Vec<Rational>],
    hessians: &[Matrix],
    grad_h: &mut Vec<Rational>,
    hess_h: &Matrix,
) -> Result<Matrix, StabilityError> {
    let n = at.n;
    let mut basis = Echelon::new(n);
    let independent: Vec<usize> = (0..grads.len())
        .filter(|&i| basis.insert(sparse_from_dense(&grads[i])))
        .collect();
    let k = independent.len();
    let gram = Matrix::from_rows(
        independent
            .iter()
            .map(|&a| {
                independent
                    .iter()
                    .map(|&b| form(&Matrix::identity(n), &grads[a], &grads[b]))
                    .collect()
            })
            .collect(),
    )
    .unwrap_or_else(|| Matrix::zeros(0, 0));
    let rhs: Vec<Rational> = independent
        .iter()
        .map(|&a| -form(&Matrix::identity(n), &grads[a], grad_h))
        .collect();
    let lam = if k == 0 {
        Vec::new()
    } else {
        gram.inverse()
            .and_then(|g| g.apply(&rhs))
            .ok_or(StabilityError::Mismatch)?
    };
    let mut projected = vec![Rational::ZERO; n];
    let mut hf = hess_h.clone();
    for (li, &a) in lam.iter().zip(&independent) {
        for j in 0..n {
            projected[j].add_mul(&-li, &grads[a][j]);
            for m in 0..n {
                let v = hf.get(j, m) + &(li * hessians[a].get(j, m));
                hf.set(j, m, v);
            }
        }
    }
    *grad_h = projected;
    Ok(at.tensor(tensor)?.mul(&hf).expect("square"))
}

/// The linearization on the leaf's tangent space, in its basis: at an equilibrium the flow
/// preserves the leaf and fixes the point, so `linear` maps the tangent space into itself
/// (equations of another tensor need not: `Mismatch`).
fn restrict_to_leaf(linear: &Matrix, leaf: &[Vec<Rational>]) -> Result<Matrix, StabilityError> {
    let n = linear.nrows();
    let r = leaf.len();
    let mut tracked = Echelon::with_tracking(n);
    for b in leaf {
        tracked.insert(sparse_from_dense(b));
    }
    let mut restricted = Matrix::zeros(r, r);
    for (k, b) in leaf.iter().enumerate() {
        let jb = linear.apply(b).expect("square");
        let coords = tracked
            .coordinates(&sparse_from_dense(&jb))
            .ok_or(StabilityError::Mismatch)?;
        for (l, v) in coords {
            restricted.set(l, k, v);
        }
    }
    Ok(restricted)
}

/// What the exact characteristic polynomial of `judged` decides.
fn spectrum_of(judged: &Matrix, in_dual: bool) -> Spectrum {
    let characteristic = UPoly::characteristic(judged);
    let semisimple = characteristic
        .squarefree()
        .eval_matrix(judged)
        .as_slice()
        .iter()
        .all(Rational::is_zero);
    Spectrum {
        right_half_plane: characteristic.has_root_in_right_half_plane(),
        characteristic,
        in_dual,
        semisimple,
    }
}

/// The energy–Casimir(–momentum) test on `space`; at a singular point, where the gradients of
/// the Casimirs may vanish, H itself may serve as one more integral: Σ λ C with Σ λ ∇C = 0,
/// definite on the kernel of ∇H as well, makes κ_H (H − H₀)² + Σ λ (C − c) + κ Σ (C − c)² a
/// Lyapunov function (the second value: H entered squared).
fn energy_casimir_at(
    singular: bool,
    grad_h: &[Rational],
    hess_h: &Matrix,
    grads: &[Vec<Rational>],
    hessians: &[Matrix],
    space: &[Vec<Rational>],
) -> (EnergyCasimir, bool) {
    let n = hess_h.nrows();
    let ec = energy_casimir(grad_h, hess_h, grads, hessians, space);
    if singular && !ec.second_variation.is_definite() && grad_h.iter().any(|x| !x.is_zero()) {
        let zero = vec![Rational::ZERO; n];
        let narrower = cut(space, &[grad_h.to_vec()]);
        let alt = energy_casimir(&zero, &Matrix::zeros(n, n), grads, hessians, &narrower);
        if alt.second_variation.is_definite() {
            return (
                EnergyCasimir {
                    energy_squared: true,
                    ..alt
                },
                true,
            );
        }
    }
    (ec, false)
}

/// The verdict at a singular point: the linearization and the energy test in all of g*.
fn singular_verdict(
    spectrum: &Spectrum,
    ec: &EnergyCasimir,
    with_h: bool,
    r: usize,
    generic_rank: usize,
) -> (Verdict, String) {
    let definite = ec.second_variation.is_definite();
    let sign = match ec.second_variation {
        Definiteness::PositiveDefinite => "positive",
        _ => "negative",
    };
    let where_ = "in g* (on the common kernel of the gradients)";
    if spectrum.right_half_plane {
        (
            Verdict::Unstable,
            format!("a singular point (Λ has rank {r} there, below the generic rank {generic_rank}): an eigenvalue of the linearization in g* has a positive real part"),
        )
    } else if definite && with_h {
        (
            Verdict::NonlinearlyStable,
            format!("a singular point (rank {r} below the generic {generic_rank}): Σ λ C is critical there with a {sign} definite second variation on the common kernel of ∇H and the gradients, so (H − H₀)² + Σ λ (C − c) + κ Σ (C − c)² is a Lyapunov function"),
        )
    } else if definite {
        (
            Verdict::NonlinearlyStable,
            format!("a singular point (rank {r} below the generic {generic_rank}): the second variation of H + Σ λ C is {sign} definite {where_}, so H + Σ λ C + κ Σ (C − c)² is a Lyapunov function"),
        )
    } else {
        (
            Verdict::Undetermined,
            format!("a singular point (rank {r} below the generic {generic_rank}): no eigenvalue of the linearization in g* has a positive real part, and no second variation of H + Σ λ C tried is definite in g*; the tests on the leaf do not apply"),
        )
    }
}

/// The verdict at a regular point without a definite second variation or an eigenvalue off the
/// axis to the right: the higher-order test where it applies, else the spectrum's.
fn axis_verdict(spectrum: &Spectrum, higher: Option<HigherOrder>, r: usize) -> (Verdict, String) {
    match higher.map(|x| x.extremum) {
        Some(Extremum::Minimum | Extremum::Maximum) => (
            Verdict::NonlinearlyStable,
            format!(
                "the second variation on the leaf is degenerate along one direction, and H reduced to it begins at order {}: a strict local {} of H on the leaf",
                higher.expect("some").order,
                if higher.map(|x| x.extremum) == Some(Extremum::Minimum) { "minimum" } else { "maximum" }
            ),
        ),
        Some(Extremum::Saddle) if r == 2 => (
            Verdict::Unstable,
            format!(
                "the second variation on the leaf is degenerate, and H reduced to its kernel begins at order {}: not an extremum of H on a one-degree-of-freedom leaf, a degenerate saddle",
                higher.expect("some").order
            ),
        ),
        _ if !spectrum.semisimple => (
            Verdict::LinearlyUnstable,
            "every eigenvalue on the leaf is on the imaginary axis, but one is not semisimple (a Jordan block): the linearization grows polynomially, and the energy tests do not decide".to_string(),
        ),
        _ => (
            Verdict::SpectrallyStable,
            "every eigenvalue of the linearization on the leaf is on the imaginary axis and semisimple; the energy–Casimir test is not definite".to_string(),
        ),
    }
}

/// [`analyse`] for data known to a relative `rounding` ε (`None`: exact data). A right-hand side
/// within `16 ε Σ |terms|` of 0 counts as vanishing; at such a point that is no exact equilibrium
/// the multipliers are the least-squares ones (∇F = ∇H + Σ λ ∇C as small as the data allow) and
/// the linearization on the leaf is `Λ(μ)∇²F`, its exact form at an equilibrium (Λ∇C = 0 makes
/// f = Λ∇F, and ∇F = 0 there), so its spectrum keeps the symmetry of a Hamiltonian one; a
/// singular point there is not judged (`Undetermined`), nor are higher-order terms taken.
pub fn analyse_within(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    conserved: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    rounding: Option<&Rational>,
) -> Result<PointAnalysis, StabilityError> {
    let (mut out, at, h) = point_data(tensor, eq, conserved, mu, params, rounding)?;
    if !out.is_equilibrium() {
        return Ok(out);
    }
    let (n, r, generic_rank) = (at.n, out.leaf_dimension, out.generic_rank);
    let singular = out.is_singular();
    let exact_equilibrium = out.is_exact_equilibrium();
    if !exact_equilibrium && singular {
        out.verdict = Verdict::Undetermined;
        out.reason = format!("a singular point (rank {r} below the generic {generic_rank}) that is an equilibrium only within the rounding of the data: not judged");
        return Ok(out);
    }
    // Energy–Casimir(–momentum): the gradients and Hessians at the point.
    let integrals: Vec<&Polynomial> = casimirs.iter().chain(conserved).collect();
    let grads: Vec<Vec<Rational>> = integrals
        .iter()
        .map(|p| at.grad(p))
        .collect::<Result<_, _>>()?;
    let hessians: Vec<Matrix> = integrals
        .iter()
        .map(|p| at.hess(p))
        .collect::<Result<_, _>>()?;
    let mut grad_h = at.grad(h)?;
    let hess_h = at.hess(h)?;
    // The linearization the leaf is judged by: J, or Λ(μ)∇²F at an equilibrium within rounding.
    let linear = if exact_equilibrium {
        out.jacobian.clone()
    } else {
        rounded_linearization(&at, tensor, &grads, &hessians, &mut grad_h, &hess_h)?
    };
    let leaf = out.leaf_basis.clone();
    let restricted = restrict_to_leaf(&linear, &leaf)?;
    let spectrum = spectrum_of(if singular { &out.jacobian } else { &restricted }, singular);
    out.restricted = Some(restricted);
    let space = if singular {
        // The common kernel of every gradient in g*.
        let identity: Vec<Vec<Rational>> = (0..n)
            .map(|i| (0..n).map(|j| Rational::from(i64::from(i == j))).collect())
            .collect();
        cut(&identity, &grads)
    } else {
        cut(&leaf, &grads[casimirs.len()..])
    };
    let (ec, with_h) = energy_casimir_at(singular, &grad_h, &hess_h, &grads, &hessians, &space);
    let definite = ec.second_variation.is_definite();
    let (verdict, reason) = if singular {
        singular_verdict(&spectrum, &ec, with_h, r, generic_rank)
    } else if definite {
        let sign = match ec.second_variation {
            Definiteness::PositiveDefinite => "positive",
            _ => "negative",
        };
        let where_ = if conserved.is_empty() {
            "on the tangent space of the leaf"
        } else {
            "on the tangent space of the leaf and the level set of the conserved quantities"
        };
        (
            Verdict::NonlinearlyStable,
            format!(
                "the second variation of H + Σ λ C is {sign} definite {where_} (energy–Casimir)"
            ),
        )
    } else if spectrum.right_half_plane {
        (
            Verdict::Unstable,
            "an eigenvalue of the linearization on the leaf has a positive real part (decided exactly from its characteristic polynomial)".to_string(),
        )
    } else {
        let higher = if exact_equilibrium
            && r <= MAX_HIGHER_ORDER_LEAF
            && ec.multipliers.is_some()
            && ec.second_variation == Definiteness::Degenerate
        {
            let fixed = |p: &Polynomial| with_parameters(p, at.c, params);
            let hp = fixed(h).ok_or(StabilityError::Undefined)?;
            let cs: Vec<Polynomial> = casimirs
                .iter()
                .map(|p| fixed(p).ok_or(StabilityError::Undefined))
                .collect::<Result<_, _>>()?;
            let q = restrict_form(
                &hess_h_plus(&hess_h, &hessians, ec.multipliers.as_deref()),
                &leaf,
            );
            higher_order(&hp, &cs, mu, &leaf, &q)
        } else {
            None
        };
        out.higher_order = higher;
        axis_verdict(&spectrum, higher, r)
    };
    out.spectrum = Some(spectrum);
    out.energy_casimir = Some(ec);
    out.verdict = verdict;
    out.reason = reason;
    Ok(out)
}

/// A straight line of equilibria through the equilibrium `mu` on its level set of `casimirs`:
/// the first direction of [`flat_of_equilibria`]. `None` when there is none.
pub fn line_of_equilibria(
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<Option<Vec<Rational>>, StabilityError> {
    Ok(flat_of_equilibria(eq, casimirs, mu, params)?.map(|mut d| d.swap_remove(0)))
}

/// A flat family of equilibria through the equilibrium `mu` on its level set of `casimirs`:
/// directions `d₁, …, d_k` in the kernel of the Jacobian and of the Casimirs' gradients there
/// (exact) on whose span every right-hand side vanishes and every Casimir is constant
/// identically, `f(μ + Σ tᵢ dᵢ) ≡ 0`, `C(μ + Σ tᵢ dᵢ) ≡ C(μ)` as polynomials in the `tᵢ` (with
/// the parameters at `params`): the whole kernel where it is such a flat, else the kernel's basis
/// directions that are each a line, where together they are one, else the first of them.
/// `None` when no kernel direction of the basis tried is a line (an isolated equilibrium, or a
/// curved family).
pub fn flat_of_equilibria(
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<Option<Vec<Vec<Rational>>>, StabilityError> {
    let c = eq.coordinates();
    let n = mu.len();
    let fixed = |p: &Polynomial| with_parameters(p, c, params).ok_or(StabilityError::Undefined);
    let rhs: Vec<Polynomial> = (0..n)
        .map(|i| fixed(&eq.rhs(i)))
        .collect::<Result<_, _>>()?;
    let cas: Vec<Polynomial> = casimirs.iter().map(fixed).collect::<Result<_, _>>()?;
    let at = |p: &Polynomial| p.eval(mu).ok_or(StabilityError::Undefined);
    let mut rows = Echelon::new(n);
    for p in rhs.iter().chain(&cas) {
        let g: Vec<Rational> = (0..n)
            .map(|j| at(&p.derivative(j)))
            .collect::<Result<_, _>>()?;
        rows.insert(sparse_from_dense(&g));
    }
    let levels: Vec<Rational> = cas.iter().map(at).collect::<Result<_, _>>()?;
    // Whether the span of `dirs` through μ is flat: the parameters tᵢ are variables n, n + 1, …
    // (past the coordinates).
    let flat = |dirs: &[Vec<Rational>]| -> bool {
        let on = |p: &Polynomial| -> Polynomial {
            let mut q = p.clone();
            for j in 0..n {
                let mut v = Polynomial::constant(mu[j].clone());
                for (i, d) in dirs.iter().enumerate() {
                    v = &v + &Polynomial::var(n + i).scale(&d[j]);
                }
                q = q.substitute(j, &v);
            }
            q
        };
        rhs.iter().all(|f| on(f).is_zero())
            && cas
                .iter()
                .zip(&levels)
                .all(|(p, v)| (&on(p) - &Polynomial::constant(v.clone())).is_zero())
    };
    let kernel: Vec<Vec<Rational>> = rows
        .kernel()
        .iter()
        .map(|k| dense_from_sparse(k, n))
        .collect();
    if kernel.len() > 1 && flat(&kernel) {
        return Ok(Some(kernel));
    }
    let lines: Vec<Vec<Rational>> = kernel
        .into_iter()
        .filter(|d| flat(std::slice::from_ref(d)))
        .collect();
    Ok(match lines.len() {
        0 => None,
        1 => Some(lines),
        _ if flat(&lines) => Some(lines),
        _ => Some(vec![lines[0].clone()]),
    })
}

/// `∇²H + Σ λ_k ∇²G_k` (just `∇²H` without multipliers).
fn hess_h_plus(hess_h: &Matrix, hessians: &[Matrix], l: Option<&[Rational]>) -> Matrix {
    let mut m = hess_h.clone();
    let n = m.nrows();
    for (li, hi) in l.unwrap_or(&[]).iter().zip(hessians) {
        for a in 0..n {
            for b in 0..n {
                let v = m.get(a, b) + &(li * hi.get(a, b));
                m.set(a, b, v);
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: &[&[i64]]) -> Matrix {
        Matrix::from_i64(rows).unwrap()
    }

    #[test]
    fn simplest_rationals_between() {
        let q = |n, d| Rational::new(n, d).unwrap();
        assert_eq!(simplest_between(&q(1, 3), &q(1, 2)), q(2, 5));
        assert_eq!(simplest_between(&q(-7, 3), &q(-2, 1)), q(-9, 4));
        assert_eq!(simplest_between(&q(-1, 3), &q(5, 1)), q(0, 1));
        assert_eq!(simplest_between(&q(3, 1), &q(10, 1)), q(4, 1));
        assert_eq!(simplest_between(&q(3, 1), &q(31, 10)), q(34, 11));
    }

    #[test]
    fn definiteness_by_the_leading_minors() {
        assert_eq!(
            definiteness(&m(&[&[2, 1], &[1, 2]])),
            Definiteness::PositiveDefinite
        );
        assert_eq!(
            definiteness(&m(&[&[-2, 1], &[1, -2]])),
            Definiteness::NegativeDefinite
        );
        assert_eq!(
            definiteness(&m(&[&[1, 0], &[0, -1]])),
            Definiteness::Indefinite
        );
        // A zero leading minor of a non-singular matrix: indefinite, not "degenerate".
        assert_eq!(
            definiteness(&m(&[&[0, 1], &[1, 0]])),
            Definiteness::Indefinite
        );
        assert_eq!(
            definiteness(&m(&[&[1, 1], &[1, 1]])),
            Definiteness::Degenerate
        );
        assert_eq!(
            definiteness(&Matrix::zeros(0, 0)),
            Definiteness::PositiveDefinite
        );
    }
}
