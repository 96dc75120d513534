//! Equilibria and their stability, exactly: at a rational point of g* (and rational parameter
//! values) the residual of the equations, the tangent space of the symplectic leaf (the image of
//! Λ(μ)), the linearization restricted to it, and the energy–Casimir test — the multipliers λ with
//! ∇H + Σ λ_i ∇C_i = 0 and the definiteness of the second variation ∇²H + Σ λ_i ∇²C_i on the
//! tangent space of the leaf (Holm, Marsden, Ratiu and Weinstein 1985).
//!
//! The eigenvalues of the restricted linearization are numbers, not rationals; they are
//! computed in the numeric layer (`lie_dynamics::stability`), which turns this into a verdict.

use crate::linalg::{sparse_from_dense, Echelon, Matrix};
use crate::{Equations, Hamiltonian, PoissonTensor, Polynomial, Rational};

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

/// The energy–Casimir test at an equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyCasimir {
    /// The multipliers λ_i, one per Casimir given (0 for those not needed), with
    /// ∇H + Σ λ_i ∇C_i = 0 at the point; `None` when ∇H is not in the span of the ∇C_i there
    /// (the Casimirs found do not reach the point's transverse directions).
    pub multipliers: Option<Vec<Rational>>,
    /// The definiteness of ∇²H + Σ λ_i ∇²C_i on the tangent space of the leaf (`Degenerate`
    /// when there are no multipliers).
    pub second_variation: Definiteness,
}

/// What the exact layer knows about a point.
#[derive(Clone, Debug, PartialEq)]
pub struct PointAnalysis {
    /// The right-hand sides at the point.
    pub residual: Vec<Rational>,
    /// The dimension of the leaf through the point, rank Λ(μ).
    pub leaf_dimension: usize,
    /// A basis of the tangent space of the leaf (the image of Λ(μ)), one row per vector.
    pub leaf_basis: Vec<Vec<Rational>>,
    /// The Jacobian ∂f_i/∂μ_k at the point.
    pub jacobian: Matrix,
    /// At an equilibrium: the linearization restricted to the tangent space of the leaf, in
    /// `leaf_basis` (`J b_k = Σ_l A_lk b_l`). `None` away from an equilibrium.
    pub restricted: Option<Matrix>,
    /// At an equilibrium: the energy–Casimir test.
    pub energy_casimir: Option<EnergyCasimir>,
}

impl PointAnalysis {
    /// True when every right-hand side vanishes at the point.
    pub fn is_equilibrium(&self) -> bool {
        self.residual.iter().all(Rational::is_zero)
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
    /// tensor): the linearization leaves the tangent space of the leaf.
    Mismatch,
    /// The linearization cannot be judged in `f64`, in which its eigenvalues are computed: an
    /// entry is beyond its range, or the eigenvalues do not converge.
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
                "the linearization there cannot be judged in floating point, in which its eigenvalues are computed: an entry is beyond its range (about 1.8e308) or the eigenvalues do not converge in 10 000 iterations; scale the system"
            ),
            StabilityError::Mismatch => write!(
                f,
                "the equations were not derived on this Poisson tensor: their linearization leaves the tangent space of its leaf"
            ),
        }
    }
}

impl std::error::Error for StabilityError {}

/// Analyses the point `mu` with parameter values `params` (both exact) for the equations of a
/// polynomial Hamiltonian on `tensor`, with the Casimirs `casimirs` (polynomials in the layout of
/// the tensor's coordinates, as [`PoissonTensor::casimirs`] gives them).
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
/// let a = stability::analyse(&t, &eq, &t.casimirs(2).unwrap(), &at, &[]).unwrap();
/// assert!(a.is_equilibrium());
/// assert_eq!(a.leaf_dimension, 2);
/// let ec = a.energy_casimir.unwrap();
/// // H is least on the sphere |m| = 1 there: a positive definite second variation.
/// assert_eq!(ec.second_variation, stability::Definiteness::PositiveDefinite);
/// ```
pub fn analyse(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<PointAnalysis, StabilityError> {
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
    let mut point: Vec<Rational> = mu.to_vec();
    point.extend_from_slice(params);
    point.extend(std::iter::repeat_n(Rational::ZERO, c.gradient.len()));
    let at = |p: &Polynomial| p.eval(&point).ok_or(StabilityError::Undefined);
    let residual: Vec<Rational> = (0..n).map(|i| at(&eq.rhs(i))).collect::<Result<_, _>>()?;
    let mut jacobian = Matrix::zeros(n, n);
    for i in 0..n {
        let f = eq.rhs(i);
        for k in 0..n {
            jacobian.set(i, k, at(&f.derivative(c.mu(k)))?);
        }
    }
    // The tangent space of the leaf: the row space of Λ(μ) (= its image, Λ being antisymmetric).
    let mut image = Echelon::new(n);
    for i in 0..n {
        let row: Vec<Rational> = (0..n)
            .map(|j| at(&tensor.entry(i, j)))
            .collect::<Result<_, _>>()?;
        image.insert(sparse_from_dense(&row));
    }
    let leaf: Vec<Vec<Rational>> = image
        .rref()
        .iter()
        .map(|v| crate::linalg::dense_from_sparse(v, n))
        .collect();
    let r = leaf.len();
    let mut out = PointAnalysis {
        residual,
        leaf_dimension: r,
        leaf_basis: leaf.clone(),
        jacobian,
        restricted: None,
        energy_casimir: None,
    };
    if !out.is_equilibrium() {
        return Ok(out);
    }
    // J maps the tangent space of the leaf into itself at an equilibrium.
    let mut tracked = Echelon::with_tracking(n);
    for b in &leaf {
        tracked.insert(sparse_from_dense(b));
    }
    let mut restricted = Matrix::zeros(r, r);
    for (k, b) in leaf.iter().enumerate() {
        let jb = out.jacobian.apply(b).expect("square");
        // The flow preserves the leaf and fixes the point, so J maps the leaf's tangent space
        // into itself; equations of another tensor need not.
        let coords = tracked
            .coordinates(&sparse_from_dense(&jb))
            .ok_or(StabilityError::Mismatch)?;
        for (l, v) in coords {
            restricted.set(l, k, v);
        }
    }
    out.restricted = Some(restricted);
    // Energy–Casimir: ∇H + Σ λ_i ∇C_i = 0, then ∇²(H + Σ λ_i C_i) on the leaf's tangent space.
    let grad = |p: &Polynomial| -> Result<Vec<Rational>, StabilityError> {
        (0..n).map(|j| at(&p.derivative(c.mu(j)))).collect()
    };
    let mut span = Echelon::with_tracking(n);
    for cas in casimirs {
        span.insert(sparse_from_dense(&grad(cas)?));
    }
    let minus_grad_h: Vec<Rational> = grad(h)?.iter().map(|x| -x).collect();
    let multipliers = span
        .coordinates(&sparse_from_dense(&minus_grad_h))
        .map(|v| {
            let mut l = vec![Rational::ZERO; casimirs.len()];
            for (i, x) in v {
                l[i] = x;
            }
            l
        });
    let second_variation = match &multipliers {
        None => Definiteness::Degenerate,
        Some(l) => {
            let mut f = h.clone();
            for (cas, li) in casimirs.iter().zip(l) {
                f.add_scaled(li, cas);
            }
            let mut hess = Matrix::zeros(n, n);
            for j in 0..n {
                let dj = f.derivative(c.mu(j));
                for k in 0..n {
                    hess.set(j, k, at(&dj.derivative(c.mu(k)))?);
                }
            }
            let mut q = Matrix::zeros(r, r);
            for (a, va) in leaf.iter().enumerate() {
                let ha = hess.apply(va).expect("square");
                for (b, vb) in leaf.iter().enumerate() {
                    let mut s = Rational::ZERO;
                    for (x, y) in vb.iter().zip(&ha) {
                        s.add_mul(x, y);
                    }
                    q.set(b, a, s);
                }
            }
            definiteness(&q)
        }
    };
    out.energy_casimir = Some(EnergyCasimir {
        multipliers,
        second_variation,
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: &[&[i64]]) -> Matrix {
        Matrix::from_i64(rows).unwrap()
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
