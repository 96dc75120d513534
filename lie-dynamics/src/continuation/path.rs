//! The branch's equations `E(y) = 0` in `y = (μ, λ, s)`: their values and Jacobian, the
//! oriented tangent and the branch-point test, Newton's corrector on a hyperplane, and a point
//! sampled (judged, with its tangent and its integer invariants).

use lie_core::{Equations, PoissonTensor, Polynomial};
use nalgebra::{DMatrix, DVector};

use super::{BranchPoint, Vary};
use crate::equilibria::{judged_with, Problem, Tests};
use crate::stability::GROWTH_TOLERANCE;

/// `∂/∂p` of ∇H, of each ∇Cᵢ and of each Cᵢ.
pub(super) type ParameterDerivatives = (Vec<Polynomial>, Vec<Vec<Polynomial>>, Vec<Polynomial>);

/// The branch's equations `E(y) = 0` in `y = (μ, λ, s)` and their derivatives.
pub(super) struct System<'a> {
    pub(super) prob: Problem<'a>,
    pub(super) tensor: &'a PoissonTensor,
    pub(super) eq: &'a Equations,
    pub(super) n: usize,
    pub(super) k: usize,
    pub(super) vary: Vary,
    pub(super) freed: Option<usize>,
    /// `∂/∂p` of ∇H, of each ∇Cᵢ and of each Cᵢ (a parameter varied).
    pub(super) dp: Option<ParameterDerivatives>,
}

/// The integer invariants of the linearization on the leaf and of the second variation there:
/// between two points where they differ, something changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Invariants {
    /// Eigenvalues in the open right half-plane (real part above the growth tolerance).
    pub(super) right: usize,
    /// Eigenvalues on the imaginary axis, 0 included (real part within the growth tolerance:
    /// the rounding of the linearization splits a double pair off the axis by far less).
    pub(super) axis: usize,
    /// Eigenvalues on the real axis, 0 included (imaginary part within the same tolerance).
    pub(super) real: usize,
    /// The second variation's negative, zero and positive eigenvalues.
    pub(super) inertia: [usize; 3],
}

impl Invariants {
    fn of(eigenvalues: &[(f64, f64)], tests: &Tests) -> Invariants {
        let tol = GROWTH_TOLERANCE * tests.scale;
        Invariants {
            right: eigenvalues.iter().filter(|(re, _)| *re > tol).count(),
            axis: eigenvalues.iter().filter(|(re, _)| re.abs() <= tol).count(),
            real: eigenvalues.iter().filter(|(_, im)| im.abs() <= tol).count(),
            inertia: tests.inertia,
        }
    }

    /// Whether the second variation is definite (of either sign).
    pub(super) fn definite(&self) -> bool {
        let [neg, null, pos] = self.inertia;
        null == 0 && (neg == 0 || pos == 0)
    }
}

/// A point of the branch with what the search compares between points.
#[derive(Clone, Debug)]
pub(super) struct Sample {
    /// `(μ, λ, s)`.
    pub(super) y: DVector<f64>,
    /// The unit tangent, oriented along the way the branch is followed.
    pub(super) t: DVector<f64>,
    /// `det [E'(y); tᵀ]`, 0 within its rounding: it changes sign at a simple branch point (and
    /// not at a fold), the tangent's orientation kept.
    pub(super) bordered: f64,
    /// The point and its verdict.
    pub(super) point: BranchPoint,
    /// The test functions.
    pub(super) tests: Tests,
    /// The integer invariants (`None` for a point sampled without its eigenvalues).
    pub(super) inv: Option<Invariants>,
}

/// Why a point could not be sampled.
pub(super) enum SampleError {
    /// A value left floating point (the point cannot be judged).
    Judge,
    /// The tangent is undefined there (the bordered Jacobian is singular).
    Tangent,
}

impl System<'_> {
    fn set(&mut self, s: f64) {
        if let Vary::Parameter(r) = self.vary {
            self.prob.params[r] = s;
        }
    }

    /// The size of `y = (μ, λ, s)`.
    pub(super) fn m(&self) -> usize {
        self.n + self.k
    }

    /// `E(y)` and its Jacobian `(n + k) × (n + k + 1)`.
    pub(super) fn eval(&mut self, y: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let (n, k) = (self.n, self.k);
        self.set(y[n + k]);
        let (mut f, jx) = self.prob.system(&y[..n + k]);
        let mut jac = DMatrix::zeros(n + k, n + k + 1);
        jac.view_mut((0, 0), (n + k, n + k)).copy_from(&jx);
        let at = self.prob.point(&y[..n]);
        if let Some((dh, dc, dcas)) = &self.dp {
            for j in 0..n {
                let mut v = Problem::ev(&dh[j], &at);
                for i in 0..k {
                    v += y[n + i] * Problem::ev(&dc[i][j], &at);
                }
                jac[(j, n + k)] = v;
            }
            for i in 0..k {
                jac[(n + i, n + k)] = Problem::ev(&dcas[i], &at);
            }
        }
        if let (Vary::Coordinate(j), Some(i)) = (self.vary, self.freed) {
            // The freed level's row: μⱼ − s.
            f[n + i] = y[j] - y[n + k];
            for c in 0..n + k + 1 {
                jac[(n + i, c)] = 0.0;
            }
            jac[(n + i, j)] = 1.0;
            jac[(n + i, n + k)] = -1.0;
        }
        (f, jac)
    }

    /// The unit tangent at `y` oriented along `previous`, and `det [E'(y); tᵀ]` (0 within its
    /// rounding).
    pub(super) fn tangent(
        &mut self,
        y: &[f64],
        previous: &DVector<f64>,
    ) -> Option<(DVector<f64>, f64)> {
        let m = self.m();
        let (_, jac) = self.eval(y);
        let mut b = DMatrix::zeros(m + 1, m + 1);
        b.view_mut((0, 0), (m, m + 1)).copy_from(&jac);
        for c in 0..=m {
            b[(m, c)] = previous[c];
        }
        let mut rhs = DVector::zeros(m + 1);
        rhs[m] = 1.0;
        let t = b.clone().lu().solve(&rhs)?;
        let norm = t.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        let t = t / norm;
        for c in 0..=m {
            b[(m, c)] = t[c];
        }
        Some((t, bordered_det(b)))
    }

    /// The unit tangent at the start `y`: the kernel of `E'(y)` (its cofactors, so a start at a
    /// fold has one too), pointing towards the range's end (`direction`), or where it is
    /// perpendicular to the varied quantity, with its first clear entry positive.
    pub(super) fn first_tangent(&mut self, y: &[f64], direction: f64) -> Option<DVector<f64>> {
        let m = self.m();
        let (_, jac) = self.eval(y);
        let mut t = DVector::from_fn(m + 1, |i, _| {
            let minor = jac.clone().remove_column(i);
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sign * minor.determinant()
        });
        let norm = t.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        t /= norm;
        let along = if t[m].abs() > 1e-10 {
            t[m] * direction
        } else {
            t.iter().copied().find(|v| v.abs() > 1e-8).unwrap_or(1.0)
        };
        if along < 0.0 {
            t = -t;
        }
        Some(t)
    }

    /// Whether each equation at `y` holds to `tol` of its size: `|Eᵢ| ≤ tol·‖∇Eᵢ‖·s`, with s
    /// the size of the point and the varied quantity (not of the multipliers, which can be
    /// large: a weight of 10¹⁵), so each row is judged as a distance.
    fn holds(&self, f: &DVector<f64>, jac: &DMatrix<f64>, y: &DVector<f64>, tol: f64) -> bool {
        let (n, k) = (self.n, self.k);
        let size = y
            .iter()
            .take(n)
            .chain(std::iter::once(&y[n + k]))
            .fold(1.0f64, |m, v| m.max(v.abs()));
        f.iter().all(|v| v.is_finite())
            && (0..n + k).all(|i| f[i].abs() <= tol * jac.row(i).norm() * size)
    }

    /// Newton's corrector from `guess` on `E(y) = 0` and `d·(y − guess) = 0`.
    pub(super) fn correct(
        &mut self,
        guess: &DVector<f64>,
        d: &DVector<f64>,
    ) -> Option<DVector<f64>> {
        let m = self.m();
        let mut y = guess.clone();
        let scale = guess.amax().max(1.0);
        for _ in 0..30 {
            let (f, jac) = self.eval(y.as_slice());
            if !f.iter().chain(jac.iter()).all(|v| v.is_finite()) {
                return None;
            }
            // Converged: the equations at round-off (near a branch point, where the bordered
            // Jacobian is nearly singular, Newton's steps stop shrinking fast).
            if self.holds(&f, &jac, &y, 1e-13) && (d.dot(&(&y - guess))).abs() <= 1e-13 * scale {
                return Some(y);
            }
            let mut b = DMatrix::zeros(m + 1, m + 1);
            b.view_mut((0, 0), (m, m + 1)).copy_from(&jac);
            let mut r = DVector::zeros(m + 1);
            r.rows_mut(0, m).copy_from(&f);
            for c in 0..=m {
                b[(m, c)] = d[c];
            }
            r[m] = d.dot(&(&y - guess));
            let step = b.lu().solve(&(-r))?;
            y += &step;
            if !y.iter().all(|v| v.is_finite()) {
                return None;
            }
            if step.amax() <= 1e-13 * scale {
                let (f, jac) = self.eval(y.as_slice());
                return self.holds(&f, &jac, &y, 1e-9).then_some(y);
            }
        }
        let (f, jac) = self.eval(y.as_slice());
        self.holds(&f, &jac, &y, 1e-10).then_some(y)
    }

    /// The point `y` of the branch judged, with its tangent oriented along `orient`.
    pub(super) fn sample(
        &mut self,
        y: &DVector<f64>,
        orient: &DVector<f64>,
    ) -> Result<Sample, SampleError> {
        self.sample_with(y, orient, true, false)
    }

    /// [`System::sample`], without the eigenvalues (and so the invariants and the verdict)
    /// where `eigen` is false: the test functions alone, which need no exact arithmetic; a
    /// `probe` between two points may stand where the tangent is undefined.
    fn sample_with(
        &mut self,
        y: &DVector<f64>,
        orient: &DVector<f64>,
        eigen: bool,
        probe: bool,
    ) -> Result<Sample, SampleError> {
        let (n, k) = (self.n, self.k);
        self.set(y[n + k]);
        let (s, tests) = judged_with(
            self.tensor,
            self.eq,
            &self.prob,
            &y.as_slice()[..n + k],
            eigen,
        )
        .ok_or(SampleError::Judge)?;
        // At a branch point the tangent is undefined: a probe there takes the chord's
        // direction, and the bordered determinant is 0.
        let (t, bordered) = match self.tangent(y.as_slice(), orient) {
            Some(tb) => tb,
            None if probe => (orient.normalize(), 0.0),
            None => return Err(SampleError::Tangent),
        };
        let inv = eigen.then(|| Invariants::of(&s.eigenvalues, &tests));
        Ok(Sample {
            y: y.clone(),
            t,
            bordered,
            point: BranchPoint {
                value: y[n + k],
                point: y.as_slice()[..n].to_vec(),
                verdict: s.verdict,
                eigenvalues: s.eigenvalues,
            },
            tests,
            inv,
        })
    }

    /// The point of the branch nearest `guess` on the hyperplane through it normal to `d`,
    /// sampled with its tangent oriented along `d` (with its eigenvalues where `eigen`).
    pub(super) fn probe(
        &mut self,
        guess: &DVector<f64>,
        d: &DVector<f64>,
        eigen: bool,
    ) -> Option<Sample> {
        let y = self.correct(guess, d)?;
        self.sample_with(&y, d, eigen, true).ok()
    }
}

/// The determinant of the bordered Jacobian, 0 where it is within 10⁻¹⁰ of the product of its
/// rows' norms (Hadamard's bound).
fn bordered_det(b: DMatrix<f64>) -> f64 {
    let bound: f64 = b.row_iter().map(|r| r.norm()).product();
    let det = b.determinant();
    if det.abs() <= 1e-10 * bound {
        0.0
    } else {
        det
    }
}
