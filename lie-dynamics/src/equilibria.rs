//! Equilibria on a level set of the Casimirs: the critical points of H there, ∇H + Σ λ_i ∇C_i = 0
//! with C_i = c_i, found by Newton's method from deterministic starting points, then each
//! snapped to nearby rationals and, where the equations vanish there exactly, judged exactly
//! (`lie_core::stability`); otherwise judged in floating point, with the residual.
//!
//! The search is not a proof that no other equilibrium exists on the leaf: it reports what its
//! starts converged to.

use nalgebra::{DMatrix, DVector};

use lie_core::stability::Definiteness;
use lie_core::{Equations, Hamiltonian, PoissonTensor, Polynomial, Rational};

use crate::stability::{stability, Stability, Verdict, GROWTH_TOLERANCE};

/// How many starting points the search takes.
pub const STARTS: usize = 64;

/// The most iterations the SVD, Schur and symmetric eigenvalue decompositions may take (a badly
/// scaled matrix can keep them from converging; then the point is refused).
const MAX_ITERATIONS: usize = 10_000;

/// An equilibrium judged in floating point (it has no nearby rational point where the equations
/// vanish exactly).
#[derive(Clone, Debug, PartialEq)]
pub struct NumericStability {
    /// The largest |f_i| at the point.
    pub residual: f64,
    /// The dimension of the leaf (the numeric rank of Λ, relative tolerance 10⁻⁹).
    pub leaf_dimension: usize,
    /// The eigenvalues of the linearization on the leaf, largest real part first.
    pub eigenvalues: Vec<(f64, f64)>,
    /// The multipliers λ_i.
    pub multipliers: Vec<f64>,
    /// The definiteness of the second variation on the leaf (eigenvalues within 10⁻⁹ of the
    /// largest count as zero).
    pub second_variation: Definiteness,
    /// The verdict.
    pub verdict: Verdict,
}

/// One equilibrium found.
#[derive(Clone, Debug, PartialEq)]
pub enum Found {
    /// At a rational point, verified and judged exactly.
    Exact(Vec<Rational>, Box<Stability>),
    /// In floating point.
    Numeric(Vec<f64>, NumericStability),
}

/// Why the search could not run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EquilibriaError {
    /// A kinetic Hamiltonian: make it a polynomial first.
    Kinetic,
    /// Values of the wrong number.
    Length,
    /// An equilibrium found cannot be judged in floating point (values beyond its range, or a
    /// decomposition that does not converge).
    BeyondF64,
}

impl std::fmt::Display for EquilibriaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EquilibriaError::Kinetic => write!(f, "a kinetic Hamiltonian needs its mass matrix"),
            EquilibriaError::Length => {
                write!(f, "give one value per Casimir and one per parameter")
            }
            EquilibriaError::BeyondF64 => write!(
                f,
                "an equilibrium found cannot be judged in floating point: a value is beyond its range (about 1.8e308) or a decomposition does not converge; scale the system"
            ),
        }
    }
}

impl std::error::Error for EquilibriaError {}

pub(crate) struct Problem<'a> {
    pub(crate) n: usize,
    pub(crate) point_len: usize,
    pub(crate) params: Vec<f64>,
    pub(crate) grad_h: Vec<Polynomial>,
    pub(crate) hess_h: Vec<Vec<Polynomial>>,
    pub(crate) cas: &'a [Polynomial],
    pub(crate) grad_c: Vec<Vec<Polynomial>>,
    pub(crate) hess_c: Vec<Vec<Vec<Polynomial>>>,
    pub(crate) levels: Vec<f64>,
    pub(crate) rhs: Vec<Polynomial>,
    pub(crate) jac_rhs: Vec<Vec<Polynomial>>,
}

impl<'a> Problem<'a> {
    /// The equilibria of `eq` (Hamiltonian `h`) on the level set `levels` of `casimirs`, at the
    /// parameter values `params`.
    pub(crate) fn new(
        tensor: &PoissonTensor,
        eq: &Equations,
        h: &Polynomial,
        casimirs: &'a [Polynomial],
        params: Vec<f64>,
        levels: Vec<f64>,
    ) -> Problem<'a> {
        let c = tensor.coordinates();
        let n = tensor.dim();
        let d = |p: &Polynomial, j: usize| p.derivative(c.mu(j));
        let grad = |p: &Polynomial| (0..n).map(|j| d(p, j)).collect::<Vec<_>>();
        let hess = |p: &Polynomial| {
            (0..n)
                .map(|j| (0..n).map(|m| d(&d(p, j), m)).collect())
                .collect::<Vec<Vec<_>>>()
        };
        Problem {
            n,
            point_len: n + c.parameters.len() + c.gradient.len(),
            params,
            grad_h: grad(h),
            hess_h: hess(h),
            cas: casimirs,
            grad_c: casimirs.iter().map(grad).collect(),
            hess_c: casimirs.iter().map(hess).collect(),
            levels,
            rhs: (0..n).map(|i| eq.rhs(i)).collect(),
            jac_rhs: (0..n).map(|i| grad(&eq.rhs(i))).collect(),
        }
    }

    /// The point of the polynomials' layout at `mu`: μ, the parameters, zeros for ∂H/∂μ.
    pub(crate) fn point(&self, mu: &[f64]) -> Vec<f64> {
        let mut p = mu.to_vec();
        p.extend_from_slice(&self.params);
        p.resize(self.point_len, 0.0);
        p
    }

    pub(crate) fn ev(p: &Polynomial, at: &[f64]) -> f64 {
        p.eval_f64(at).unwrap_or(f64::NAN)
    }

    /// F(μ, λ) and its Jacobian.
    pub(crate) fn system(&self, x: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let (n, k) = (self.n, self.cas.len());
        let at = self.point(&x[..n]);
        let lam = &x[n..];
        let mut f = DVector::zeros(n + k);
        let mut jac = DMatrix::zeros(n + k, n + k);
        for j in 0..n {
            let mut v = Self::ev(&self.grad_h[j], &at);
            for (i, l) in lam.iter().enumerate() {
                v += l * Self::ev(&self.grad_c[i][j], &at);
            }
            f[j] = v;
            for m in 0..n {
                let mut h = Self::ev(&self.hess_h[j][m], &at);
                for (i, l) in lam.iter().enumerate() {
                    h += l * Self::ev(&self.hess_c[i][j][m], &at);
                }
                jac[(j, m)] = h;
            }
            for i in 0..k {
                let g = Self::ev(&self.grad_c[i][j], &at);
                jac[(j, n + i)] = g;
                jac[(n + i, j)] = g;
            }
        }
        for i in 0..k {
            f[n + i] = Self::ev(&self.cas[i], &at) - self.levels[i];
        }
        (f, jac)
    }

    /// Newton's method from `x` on [`Problem::system`]: the point and whether it converged to
    /// the round-off level (`false`: only to 10⁻¹⁰, as near a degenerate equilibrium, where
    /// Newton is slow).
    fn newton(&self, x: Vec<f64>, scale: f64) -> Option<(Vec<f64>, bool)> {
        damped_newton(x, scale, |y| self.system(y))
    }
}

/// Damped Newton on `system` (values and Jacobian) from `x`: LU steps on a square non-singular
/// Jacobian, least-squares (SVD) steps otherwise, each halved until the residual decreases; the
/// point and whether it converged to 10⁻¹³ (`false`: only to 10⁻¹⁰).
fn damped_newton(
    mut x: Vec<f64>,
    scale: f64,
    system: impl Fn(&[f64]) -> (DVector<f64>, DMatrix<f64>),
) -> Option<(Vec<f64>, bool)> {
    for _ in 0..200 {
        let (f, jac) = system(&x);
        let norm = f.norm();
        if !norm.is_finite() {
            return None;
        }
        if holds(&f, &jac, scale, 1e-13) {
            return Some((x, true));
        }
        let lu = if jac.is_square() {
            jac.clone().lu().solve(&(-&f))
        } else {
            None
        };
        let step = lu.or_else(|| svd(jac, true, true)?.solve(&(-&f), 1e-12).ok())?;
        let mut t = 1.0;
        loop {
            let y: Vec<f64> = x.iter().zip(step.iter()).map(|(a, d)| a + t * d).collect();
            let (fy, _) = system(&y);
            if fy.norm() < norm || t < 1e-6 {
                x = y;
                break;
            }
            t *= 0.5;
        }
    }
    let (f, jac) = system(&x);
    holds(&f, &jac, scale, 1e-10).then_some((x, false))
}

/// Whether each equation holds to `tol` of its size at a point of size `scale`: `|fᵢ| ≤
/// tol·‖∇fᵢ‖·scale`, so a leaf at any scale is judged alike (a level of 10⁻²⁰ is not met by a
/// point where `C − c` is 10⁻¹⁴).
fn holds(f: &DVector<f64>, jac: &DMatrix<f64>, scale: f64, tol: f64) -> bool {
    f.iter()
        .zip(jac.row_iter())
        .all(|(v, row)| v.is_finite() && v.abs() <= tol * row.norm() * scale)
}

impl Problem<'_> {
    /// `(f(μ), C(μ) − c)` and its Jacobian: equilibria on the level set on whatever leaf, the
    /// singular ones (where the gradients of the Casimirs are dependent, as on ‖P‖² = 0) too.
    fn level_system(&self, mu: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let (n, k) = (self.n, self.cas.len());
        let at = self.point(mu);
        let mut f = DVector::zeros(n + k);
        let mut jac = DMatrix::zeros(n + k, n);
        for i in 0..n {
            f[i] = Self::ev(&self.rhs[i], &at);
            for j in 0..n {
                jac[(i, j)] = Self::ev(&self.jac_rhs[i][j], &at);
            }
        }
        for i in 0..k {
            f[n + i] = Self::ev(&self.cas[i], &at) - self.levels[i];
            for j in 0..n {
                jac[(n + i, j)] = Self::ev(&self.grad_c[i][j], &at);
            }
        }
        (f, jac)
    }

    /// Gauss–Newton on [`Problem::level_system`] (least-squares steps, which move a point onto a
    /// family of solutions the shortest way), with whether it converged to round-off.
    fn gauss_newton(&self, mu: Vec<f64>, scale: f64) -> Option<(Vec<f64>, bool)> {
        damped_newton(mu, scale, |y| self.level_system(y))
    }
}

/// True when the coordinates of `x` (a point, possibly followed by multipliers) are within
/// `10⁻⁷·scale` of `mu` in every entry: the same equilibrium found twice.
fn near(x: &[f64], mu: &[f64], scale: f64) -> bool {
    x.iter()
        .zip(mu)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        < 1e-7 * scale
}

/// The nearest rational with denominator at most `max_den` (continued fractions), if it is
/// within `tol` of `x`.
fn snap(x: f64, max_den: i64, tol: f64) -> Option<Rational> {
    if !x.is_finite() || x.abs() > 1e12 {
        return None;
    }
    let (mut h0, mut h1, mut k0, mut k1) = (0i64, 1i64, 1i64, 0i64);
    let mut y = x;
    for _ in 0..40 {
        let a = y.floor();
        let ai = a as i64;
        let h2 = ai.checked_mul(h1)?.checked_add(h0)?;
        let k2 = ai.checked_mul(k1)?.checked_add(k0)?;
        if k2 > max_den {
            break;
        }
        (h0, h1, k0, k1) = (h1, h2, k1, k2);
        if (x - h1 as f64 / k1 as f64).abs() <= tol {
            return Rational::new(h1, k1);
        }
        let frac = y - a;
        if frac.abs() < 1e-300 {
            break;
        }
        y = 1.0 / frac;
    }
    ((x - h1 as f64 / k1 as f64).abs() <= tol && k1 != 0).then(|| Rational::new(h1, k1))?
}

/// Deterministic pseudo-random numbers in [−1, 1].
fn starts(len: usize, count: usize) -> Vec<Vec<f64>> {
    let mut rng = lie_core::random::Lcg::new(0x2545_f491_4f6c_dd1d);
    (0..count)
        .map(|_| {
            (0..len)
                .map(|_| crate::numeric::symmetric(&mut rng))
                .collect()
        })
        .collect()
}

/// A flat family of equilibria on the level set — a line, a plane, … — verified exactly
/// ([`lie_core::stability::flat_of_equilibria`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// Its point nearest the origin.
    pub point: Vec<Rational>,
    /// Its directions, independent: as many as its dimension.
    pub tangents: Vec<Vec<Rational>>,
    /// The verdict at `point`.
    pub stability: Box<Stability>,
}

/// The equilibria found on a level set: isolated points and flat families of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibria {
    /// The points not on a family, in lexicographic order.
    pub points: Vec<Found>,
    /// The flat families of equilibria, each listed once with the points found on it left out
    /// of `points`.
    pub families: Vec<Family>,
}

/// [`equilibria_on_level`] with the points that lie on a flat family of equilibria gathered into
/// that family.
pub fn equilibria_and_families(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    levels: &[f64],
    exact_levels: Option<&[Rational]>,
    params: &[Rational],
    scale: f64,
) -> Result<Equilibria, EquilibriaError> {
    let points = search(tensor, eq, casimirs, levels, exact_levels, params, scale)?;
    let scale = if scale > 0.0 && scale.is_finite() {
        scale
    } else {
        1.0
    };
    let mut families: Vec<Family> = Vec::new();
    let on = |fam: &Family, mu: &[f64]| -> bool {
        let p: Vec<f64> = fam.point.iter().map(Rational::to_f64).collect();
        let w = DVector::from_iterator(mu.len(), mu.iter().zip(&p).map(|(a, b)| a - b));
        let k = DMatrix::from_fn(mu.len(), fam.tangents.len(), |i, j| {
            fam.tangents[j][i].to_f64()
        });
        // The distance from the family: what least squares on its directions leaves.
        let Some(svd) = svd(k.clone(), true, true) else {
            return false;
        };
        let Ok(t) = svd.solve(&w, 1e-12) else {
            return false;
        };
        (&w - &k * t).amax() < 1e-6 * scale
    };
    for f in &points {
        let Found::Exact(q, _) = f else { continue };
        let qf: Vec<f64> = q.iter().map(Rational::to_f64).collect();
        if families.iter().any(|fam| on(fam, &qf)) {
            continue;
        }
        let Ok(Some(d)) = lie_core::stability::flat_of_equilibria(eq, casimirs, q, params) else {
            continue;
        };
        let Some(point) = nearest_origin(q, &d) else {
            continue;
        };
        let Ok(st) = stability(tensor, eq, casimirs, &[], &point, params) else {
            continue;
        };
        families.push(Family {
            point,
            tangents: d,
            stability: Box::new(st),
        });
    }
    let points = points
        .into_iter()
        .filter(|f| {
            let mu: Vec<f64> = match f {
                Found::Exact(q, _) => q.iter().map(Rational::to_f64).collect(),
                Found::Numeric(m, _) => m.clone(),
            };
            !families.iter().any(|fam| on(fam, &mu))
        })
        .collect();
    Ok(Equilibria { points, families })
}

/// The equilibria on the level set `C_i = levels[i]` of the Casimirs `casimirs` (independent ones:
/// the generators), with parameter values `params` (exact; they are also used in floating
/// point), searched within `|μ_i| ≲ scale`: the critical points of H there (Newton on
/// ∇H + Σ λ ∇C = 0, C = c) and the zeros of the equations there (Gauss–Newton on f = 0, C = c,
/// which finds those on smaller leaves of a singular level set). Exact levels (`exact_levels`)
/// let a snapped point be verified exactly; without them every equilibrium is judged
/// numerically. A straight line of equilibria appears as its point nearest the origin
/// ([`equilibria_and_families`] says which are lines).
pub fn equilibria_on_level(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    levels: &[f64],
    exact_levels: Option<&[Rational]>,
    params: &[Rational],
    scale: f64,
) -> Result<Vec<Found>, EquilibriaError> {
    let e = equilibria_and_families(tensor, eq, casimirs, levels, exact_levels, params, scale)?;
    let mut out = e.points;
    out.extend(
        e.families
            .into_iter()
            .map(|f| Found::Exact(f.point, f.stability)),
    );
    Ok(out)
}

fn search(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    levels: &[f64],
    exact_levels: Option<&[Rational]>,
    params: &[Rational],
    scale: f64,
) -> Result<Vec<Found>, EquilibriaError> {
    let c = tensor.coordinates();
    let n = tensor.dim();
    let Hamiltonian::Polynomial(h) = eq.hamiltonian() else {
        return Err(EquilibriaError::Kinetic);
    };
    if levels.len() != casimirs.len() || params.len() != c.parameters.len() {
        return Err(EquilibriaError::Length);
    }
    let pf: Vec<f64> = params.iter().map(Rational::to_f64).collect();
    let prob = Problem::new(tensor, eq, h, casimirs, pf, levels.to_vec());
    let k = casimirs.len();
    let scale = if scale > 0.0 && scale.is_finite() {
        scale
    } else {
        1.0
    };
    let mut found: Vec<(Vec<f64>, bool)> = Vec::new();
    for s in starts(n + k, STARTS) {
        let x0: Vec<f64> = s
            .iter()
            .enumerate()
            .map(|(i, v)| if i < n { v * scale } else { *v })
            .collect();
        if let Some((x, converged)) = prob.newton(x0, scale) {
            let mu = x[..n].to_vec();
            match found.iter_mut().find(|y| near(&y.0, &mu, scale)) {
                Some(y) => y.1 |= converged,
                None => found.push((x, converged)),
            }
        }
    }
    // The level set as a union of leaves: equilibria of the equations themselves on it.
    for st in starts(n, STARTS) {
        let x0: Vec<f64> = st.iter().map(|v| v * scale).collect();
        if let Some((mu, _)) = prob.gauss_newton(x0, scale) {
            if found.iter().any(|y| near(&y.0, &mu, scale)) {
                continue;
            }
            // The least-squares multipliers, ∇H + Σ λ ∇C as small as it gets there.
            let at = prob.point(&mu);
            let g = DMatrix::from_fn(n, k, |j, i| Problem::ev(&prob.grad_c[i][j], &at));
            let gh = DVector::from_fn(n, |j, _| -Problem::ev(&prob.grad_h[j], &at));
            let lam: Vec<f64> = if k == 0 {
                Vec::new()
            } else {
                match svd(g, true, true).and_then(|svd| svd.solve(&gh, 1e-12).ok()) {
                    Some(l) => l.iter().copied().collect(),
                    None => continue,
                }
            };
            // Kept only where it verifies exactly (below): near a degenerate equilibrium the
            // equations are flat, and a residual at round-off proves nothing.
            let mut x = mu;
            x.extend(lam);
            found.push((x, false));
        }
    }
    // A deterministic order: lexicographic in μ.
    found.sort_by(|a, b| {
        a.0[..n]
            .iter()
            .zip(&b.0[..n])
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut out = Vec::new();
    for (x, converged) in found {
        let mu = &x[..n];
        // Snap to small rationals and verify exactly: first close, then looser (Newton converges
        // only linearly to a degenerate equilibrium); the exact check keeps either sound.
        let mut judged_exactly = false;
        for tol in [1e-9, 1e-6] {
            let exact: Option<Vec<Rational>> =
                mu.iter().map(|v| snap(*v, 10_000, tol * scale)).collect();
            let (Some(q), Some(levels_q)) = (&exact, exact_levels) else {
                continue;
            };
            let mut point: Vec<Rational> = q.clone();
            point.extend_from_slice(params);
            point.resize(prob.point_len, Rational::ZERO);
            let on_level = casimirs
                .iter()
                .zip(levels_q)
                .all(|(cas, l)| cas.eval(&point).as_ref() == Some(l));
            if !on_level {
                continue;
            }
            if let Ok(st) = stability(tensor, eq, casimirs, &[], q, params) {
                if st.analysis.is_equilibrium() {
                    // Several starts may converge to the same point: list it once.
                    let seen = out
                        .iter()
                        .any(|f| matches!(f, Found::Exact(p, _) if p == q));
                    if !seen {
                        out.push(Found::Exact(q.clone(), Box::new(st)));
                    }
                    judged_exactly = true;
                    break;
                }
            }
        }
        if judged_exactly {
            continue;
        }
        // A point Newton approached only slowly and that is no exact equilibrium is dropped: near
        // a degenerate equilibrium such points are not equilibria of their own.
        if !converged {
            continue;
        }
        // An equilibrium that cannot be judged in floating point is refused, not printed.
        let judged = numeric_stability(tensor, eq, &prob, &x).ok_or(EquilibriaError::BeyondF64)?;
        out.push(Found::Numeric(mu.to_vec(), judged));
    }
    Ok(out)
}

fn numeric_stability(
    tensor: &PoissonTensor,
    eq: &Equations,
    prob: &Problem,
    x: &[f64],
) -> Option<NumericStability> {
    judged(tensor, eq, prob, x).map(|(s, _)| s)
}

/// The singular value decomposition of `m`, or `None` where an entry is not finite (nalgebra
/// panics on a NaN singular value) or the iteration does not converge.
pub(crate) fn svd(
    m: DMatrix<f64>,
    u: bool,
    v: bool,
) -> Option<nalgebra::linalg::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    nalgebra::linalg::SVD::try_new(m, u, v, f64::EPSILON, MAX_ITERATIONS)
}

/// The test functions of a branch at a point: their signs change where its stability can; each
/// is 0 where it is within its rounding of 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Tests {
    /// The determinant of the linearization on the leaf (the product of its eigenvalues): 0
    /// where an eigenvalue is.
    pub(crate) det: f64,
    /// The discriminant of q in p(λ) = q(λ²) (degree 2 or 3; `None` otherwise): 0 where two
    /// pairs of eigenvalues meet.
    pub(crate) disc: Option<f64>,
    /// The determinant of the second variation on the leaf: 0 where its definiteness can
    /// change.
    pub(crate) second: f64,
    /// The three before rounding to 0 (the discriminant NaN where there is none), for the
    /// root-finding between two points where a test has opposite signs.
    pub(crate) raw: [f64; 3],
    /// The inertia of the second variation on the leaf: how many of its eigenvalues are
    /// negative, within 10⁻⁹ of the largest of 0, and positive.
    pub(crate) inertia: [usize; 3],
    /// The eigenvalues' scale the verdict's growth tolerance is relative to.
    pub(crate) scale: f64,
}

/// The characteristic polynomial `det(λ − A)` of a small matrix in floating point
/// (Faddeev–LeVerrier), the coefficient of `λ^k` at `k`.
fn charpoly_f64(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut c = vec![0.0; n + 1];
    c[n] = 1.0;
    let mut m = DMatrix::<f64>::zeros(n, n);
    for k in 1..=n {
        m = a * &m + DMatrix::identity(n, n) * c[n - k + 1];
        c[n - k] = -(a * &m).trace() / k as f64;
    }
    c
}

/// The verdict on the equilibrium `x` (the point and its multipliers) of `prob`, with the test
/// functions of [`Tests`].
pub(crate) fn judged(
    tensor: &PoissonTensor,
    eq: &Equations,
    prob: &Problem,
    x: &[f64],
) -> Option<(NumericStability, Tests)> {
    judged_with(tensor, eq, prob, x, true)
}

/// [`judged`], without the eigenvalues where `eigen` is false (the test functions alone: the
/// verdict is then not decided and the eigenvalues are empty).
pub(crate) fn judged_with(
    tensor: &PoissonTensor,
    eq: &Equations,
    prob: &Problem,
    x: &[f64],
    eigen: bool,
) -> Option<(NumericStability, Tests)> {
    let n = prob.n;
    let at = prob.point(&x[..n]);
    let residual = (0..n)
        .map(|i| Problem::ev(&eq.rhs(i), &at).abs())
        .fold(0.0, f64::max);
    let lam = DMatrix::from_fn(n, n, |i, j| Problem::ev(&tensor.entry(i, j), &at));
    let finite = |m: &DMatrix<f64>| m.iter().all(|v| v.is_finite());
    if !residual.is_finite() || !finite(&lam) || x.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let svd = svd(lam, true, false)?;
    let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
    let u = svd.u.expect("computed");
    let cols: Vec<usize> = (0..n)
        .filter(|&i| svd.singular_values[i] > 1e-9 * smax.max(1e-300))
        .collect();
    let r = cols.len();
    let t = DMatrix::from_fn(n, r, |i, j| u[(i, cols[j])]);
    let jac = DMatrix::from_fn(n, n, |i, k| {
        Problem::ev(&eq.rhs(i).derivative(eq.coordinates().mu(k)), &at)
    });
    let a = t.transpose() * &jac * &t;
    if !finite(&a) {
        return None;
    }
    // The eigenvalues of the floating-point linearization, as the exact roots of the
    // characteristic polynomial of its entries (each an exact dyadic rational): no iteration that
    // can stall (a real Schur form does on a quartet ±a ± bi).
    let mut ev = if eigen {
        let exact = lie_core::Matrix::from_rows(
            (0..r)
                .map(|i| {
                    (0..r)
                        .map(|j| Rational::from_f64(a[(i, j)]))
                        .collect::<Option<Vec<_>>>()
                })
                .collect::<Option<Vec<_>>>()?,
        )?;
        crate::stability::eigenvalues(&exact)?
    } else {
        Vec::new()
    };
    // The eigenvalues' scale: their largest modulus, and at least the linearization's norm up
    // to 1 (a point near 0 of a leaf of size 10⁻¹⁰ has eigenvalues of that size, and its
    // rounding is relative to them).
    let floor = a.norm().min(1.0);
    let scale = ev
        .iter()
        .map(|(x, y)| x.hypot(*y))
        .fold(0.0, f64::max)
        .max(floor);
    for e in &mut ev {
        if e.0.abs() < 1e-12 * scale {
            e.0 = 0.0;
        }
        if e.1.abs() < 1e-12 * scale {
            e.1 = 0.0;
        }
    }
    ev.sort_by(|p, q| q.0.total_cmp(&p.0).then(q.1.total_cmp(&p.1)));
    let lams: Vec<f64> = x[n..].to_vec();
    let hess = DMatrix::from_fn(n, n, |j, m| {
        let mut v = Problem::ev(&prob.hess_h[j][m], &at);
        for (i, l) in lams.iter().enumerate() {
            v += l * Problem::ev(&prob.hess_c[i][j][m], &at);
        }
        v
    });
    let second = t.transpose() * hess * &t;
    if !finite(&second) {
        return None;
    }
    let qe =
        nalgebra::linalg::SymmetricEigen::try_new(second.clone(), f64::EPSILON, MAX_ITERATIONS)?
            .eigenvalues;
    let qmax = qe.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let tol = 1e-9 * qmax.max(1e-300);
    let inertia = [
        qe.iter().filter(|v| **v < -tol).count(),
        qe.iter().filter(|v| v.abs() <= tol).count(),
        qe.iter().filter(|v| **v > tol).count(),
    ];
    let second_variation = if qe.iter().any(|v| v.abs() <= tol) {
        Definiteness::Degenerate
    } else if qe.iter().all(|v| *v > 0.0) {
        Definiteness::PositiveDefinite
    } else if qe.iter().all(|v| *v < 0.0) {
        Definiteness::NegativeDefinite
    } else {
        Definiteness::Indefinite
    };
    let rho = scale;
    let verdict = if second_variation.is_definite() {
        Verdict::NonlinearlyStable
    } else if ev.iter().any(|(re, _)| *re > GROWTH_TOLERANCE * rho) {
        Verdict::Unstable
    } else {
        Verdict::SpectrallyStable
    };
    let p = charpoly_f64(&a);
    let qc: Vec<f64> = p.iter().step_by(2).copied().collect();
    let disc = match qc.len() {
        3 => Some(qc[1] * qc[1] - 4.0 * qc[0]),
        4 => {
            let (a2, a1, a0) = (qc[2], qc[1], qc[0]);
            Some(
                a2 * a2 * a1 * a1 - 4.0 * a1.powi(3) - 4.0 * a2.powi(3) * a0 + 18.0 * a2 * a1 * a0
                    - 27.0 * a0 * a0,
            )
        }
        _ => None,
    };
    // Each test is 0 where it is within its rounding of 0 (a sign there says nothing): 10⁻⁸
    // of the matrix's norm to the power r, or of the size of the discriminant's terms (which
    // cancel: a quartet ±a ± bi with b ≪ a has a discriminant −16a²b² beside terms of a⁴).
    let within = |v: f64, size: f64| if v.abs() <= 1e-8 * size { 0.0 } else { v };
    let size = |m: &DMatrix<f64>| m.norm().powi(m.nrows() as i32);
    let disc_size = match qc.len() {
        3 => qc[1] * qc[1] + 4.0 * qc[0].abs(),
        4 => {
            let (a2, a1, a0) = (qc[2].abs(), qc[1].abs(), qc[0].abs());
            a2 * a2 * a1 * a1
                + 4.0 * a1.powi(3)
                + 4.0 * a2.powi(3) * a0
                + 18.0 * a2 * a1 * a0
                + 27.0 * a0 * a0
        }
        _ => 0.0,
    };
    // And a discriminant is 0 within what the rounding of the linearization's entries can
    // move it: each entry of `a` is off by up to δ ≈ n·ε·‖jac‖, so the coefficient of λ^(r−k)
    // (the sum of the k × k principal minors) by up to C(r, k)·k·‖a‖^(k−1)·δ, and the
    // discriminant by the sum of its partial derivatives times those. On a far from normal
    // linearization (entries of 10¹⁵ beside eigenvalues of 10⁷) this is what decides.
    let delta = 4.0 * n as f64 * f64::EPSILON * jac.norm();
    let an = a.norm();
    let coefficient_error = |k: usize| {
        let binom = (0..k).fold(1.0, |b, i| b * (r - i) as f64 / (i + 1) as f64);
        binom * k as f64 * an.powi(k as i32 - 1) * delta
    };
    // qc[i] is the coefficient of λ^(2i), k = r − 2i.
    let e: Vec<f64> = (0..qc.len())
        .map(|i| coefficient_error(r - 2 * i))
        .collect();
    let disc_error = 10.0
        * match qc.len() {
            3 => 2.0 * qc[1].abs() * e[1] + 4.0 * e[0],
            4 => {
                let (a2, a1, a0) = (qc[2], qc[1], qc[0]);
                (2.0 * a2 * a1 * a1 - 12.0 * a2 * a2 * a0 + 18.0 * a1 * a0).abs() * e[2]
                    + (2.0 * a2 * a2 * a1 - 12.0 * a1 * a1 + 18.0 * a2 * a0).abs() * e[1]
                    + (-4.0 * a2.powi(3) + 18.0 * a2 * a1 - 54.0 * a0).abs() * e[0]
            }
            _ => 0.0,
        };
    let disc = disc.map(|d| if d.abs() <= disc_error { 0.0 } else { d });
    let (det, second_det) = (a.determinant(), second.determinant());
    let tests = Tests {
        det: within(det, size(&a)),
        disc: disc.map(|d| within(d, disc_size)),
        second: within(second_det, size(&second)),
        raw: [det, disc.unwrap_or(f64::NAN), second_det],
        inertia,
        scale,
    };
    (ev.iter().all(|(a, b)| a.is_finite() && b.is_finite()) && lams.iter().all(|v| v.is_finite()))
        .then_some((
            NumericStability {
                residual,
                leaf_dimension: r,
                eigenvalues: ev,
                multipliers: lams,
                second_variation,
                verdict,
            },
            tests,
        ))
}

/// The leaf whose equilibria [`equilibria_on_leaf`] finds.
#[derive(Clone, Copy, Debug)]
pub enum Leaf<'a> {
    /// The leaf through this point (its Casimirs' values there, and only equilibria on leaves
    /// of its dimension: the level set may hold smaller leaves).
    Through(&'a [Rational]),
    /// The level set where the generating Casimirs take these values.
    Levels(&'a [Rational]),
}

/// The equilibria on a leaf, with the Casimirs' values that define it and whether every one was
/// verified exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct OnLeaf {
    /// The points and the lines of equilibria found.
    pub found: Equilibria,
    /// The generating Casimirs' values on the leaf.
    pub levels: Vec<Rational>,
    /// True when something was found and every point was verified exactly.
    pub exact: bool,
}

/// Why [`equilibria_on_leaf`] could not answer.
#[derive(Clone, Debug, PartialEq)]
pub enum OnLeafError {
    /// The point given could not be analysed.
    Stability(lie_core::stability::StabilityError),
    /// The search could not run.
    Equilibria(EquilibriaError),
}

impl std::fmt::Display for OnLeafError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OnLeafError::Stability(e) => write!(f, "{e}"),
            OnLeafError::Equilibria(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for OnLeafError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            OnLeafError::Stability(e) => Some(e),
            OnLeafError::Equilibria(e) => Some(e),
        }
    }
}

/// The point of the flat `q + span(dirs)` nearest the origin, exactly: `q − Σ cᵢ dᵢ` with the
/// Gram system `G c = (dᵢ·q)` solved (`None` where the directions are dependent).
fn nearest_origin(q: &[Rational], dirs: &[Vec<Rational>]) -> Option<Vec<Rational>> {
    let dot = |a: &[Rational], b: &[Rational]| {
        let mut s = Rational::ZERO;
        for (x, y) in a.iter().zip(b) {
            s.add_mul(x, y);
        }
        s
    };
    let k = dirs.len();
    let gram = lie_core::Matrix::from_rows(
        (0..k)
            .map(|i| (0..k).map(|j| dot(&dirs[i], &dirs[j])).collect())
            .collect(),
    )?;
    let rhs: Vec<Rational> = dirs.iter().map(|d| dot(d, q)).collect();
    let inv = gram.inverse()?;
    let c: Vec<Rational> = (0..k)
        .map(|i| {
            let mut v = Rational::ZERO;
            for (j, r) in rhs.iter().enumerate() {
                v.add_mul(inv.get(i, j), r);
            }
            v
        })
        .collect();
    Some(
        (0..q.len())
            .map(|j| {
                let mut v = q[j].clone();
                for (ci, d) in c.iter().zip(dirs) {
                    v = &v - &(ci * &d[j]);
                }
                v
            })
            .collect(),
    )
}

/// Whether `mu` lies on the flat `point + span(tangents)`, exactly: `mu − point` adds nothing
/// to the rank of the directions.
fn on_flat(point: &[Rational], tangents: &[Vec<Rational>], mu: &[Rational]) -> bool {
    let d: Vec<Rational> = mu
        .iter()
        .zip(point)
        .map(|(m, p)| m.clone() - p.clone())
        .collect();
    let rank = |rows: &[Vec<Rational>]| {
        lie_core::Matrix::from_rows(rows.to_vec()).map_or(usize::MAX, |m| m.rank())
    };
    let mut with = tangents.to_vec();
    with.push(d);
    rank(tangents) == rank(&with)
}

/// The size of the points on the level set `levels` of `gens`: the largest `|ℓᵢ|^(1/dᵢ)`, dᵢ
/// the degree of the i-th generator in the coordinates (of `n`), over the nonzero levels; 0
/// where every level is 0 (the search then takes 1).
fn leaf_scale(gens: &[Polynomial], levels: &[Rational], n: usize) -> f64 {
    gens.iter()
        .zip(levels)
        .filter(|(_, l)| !l.is_zero())
        .filter_map(|(g, l)| {
            let d = g
                .terms()
                .map(|(m, _)| {
                    m.factors()
                        .iter()
                        .filter(|(v, e)| *v < n && *e > 0)
                        .map(|(_, e)| *e as f64)
                        .sum::<f64>()
                })
                .fold(0.0, f64::max);
            (d > 0.0).then(|| l.to_f64().abs().powf(1.0 / d))
        })
        .fold(0.0, f64::max)
}

/// The equilibria of `eq` on a leaf: through a point, where a point leaf is its own only
/// equilibrium and the search keeps the leaves of the point's dimension, or on the level set of
/// the generating Casimirs `gens` (`all` every Casimir up to the degree, for the exact
/// analysis of each point). `params` are the parameter values, exactly.
#[allow(clippy::too_many_arguments)]
pub fn equilibria_on_leaf(
    tensor: &PoissonTensor,
    eq: &Equations,
    all: &[Polynomial],
    gens: &[Polynomial],
    leaf: Leaf<'_>,
    params: &[Rational],
) -> Result<OnLeaf, OnLeafError> {
    let c = tensor.coordinates();
    let n = c.dual.len();
    let layout = |mu: &[Rational]| {
        let mut v = mu.to_vec();
        v.extend_from_slice(params);
        v.resize(n + c.parameters.len() + c.gradient.len(), Rational::ZERO);
        v
    };
    if eq
        .denominator_parameters()
        .iter()
        .any(|&r| params.get(r).is_some_and(Rational::is_zero))
    {
        return Err(OnLeafError::Stability(
            lie_core::stability::StabilityError::Undefined,
        ));
    }
    type Through<'a> = Option<(&'a [Rational], Stability)>;
    let (levels, scale, at): (Vec<Rational>, f64, Through) = match leaf {
        Leaf::Through(mu) => {
            if mu.len() != n {
                return Err(OnLeafError::Equilibria(EquilibriaError::Length));
            }
            let pt = layout(mu);
            let levels = gens
                .iter()
                .map(|g| g.eval(&pt))
                .collect::<Option<Vec<_>>>()
                .ok_or(OnLeafError::Stability(
                    lie_core::stability::StabilityError::Undefined,
                ))?;
            let scale = mu.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
            let a = stability(tensor, eq, all, &[], mu, params).map_err(OnLeafError::Stability)?;
            (levels, scale, Some((mu, a)))
        }
        Leaf::Levels(l) => {
            if l.len() != gens.len() {
                return Err(OnLeafError::Equilibria(EquilibriaError::Length));
            }
            let scale = leaf_scale(gens, l, n);
            (l.to_vec(), scale, None)
        }
    };
    let found = match &at {
        Some((mu, a)) if a.analysis.leaf_dimension == 0 => Equilibria {
            points: if a.analysis.is_equilibrium() {
                vec![Found::Exact(mu.to_vec(), Box::new(a.clone()))]
            } else {
                Vec::new()
            },
            families: Vec::new(),
        },
        _ => {
            let lf: Vec<f64> = levels.iter().map(Rational::to_f64).collect();
            let mut e =
                equilibria_and_families(tensor, eq, gens, &lf, Some(&levels), params, scale)
                    .map_err(OnLeafError::Equilibria)?;
            if let Some((mu, a)) = &at {
                let r = a.analysis.leaf_dimension;
                e.points.retain(|f| match f {
                    Found::Exact(_, st) => st.analysis.leaf_dimension == r,
                    Found::Numeric(_, st) => st.leaf_dimension == r,
                });
                e.families
                    .retain(|f| f.stability.analysis.leaf_dimension == r);
                // The point given is among them where it is an equilibrium, found or not.
                let listed = e
                    .points
                    .iter()
                    .any(|f| matches!(f, Found::Exact(p, _) if p == mu))
                    || e.families.iter().any(|f| {
                        f.stability.analysis.is_equilibrium() && on_flat(&f.point, &f.tangents, mu)
                    });
                if a.analysis.is_equilibrium() && !listed {
                    // In place of the same point found in floating point, in the search's
                    // lexicographic order.
                    let key: Vec<f64> = mu.iter().map(Rational::to_f64).collect();
                    e.points.retain(
                        |f| !matches!(f, Found::Numeric(p, _) if near(p, &key, scale.max(1e-300))),
                    );
                    let at = e.points.partition_point(|f| {
                        let p: Vec<f64> = match f {
                            Found::Exact(p, _) => p.iter().map(Rational::to_f64).collect(),
                            Found::Numeric(p, _) => p.clone(),
                        };
                        p.iter()
                            .zip(&key)
                            .map(|(x, y)| x.total_cmp(y))
                            .find(|o| o.is_ne())
                            .is_some_and(|o| o.is_lt())
                    });
                    e.points
                        .insert(at, Found::Exact(mu.to_vec(), Box::new(a.clone())));
                }
            }
            e
        }
    };
    let exact = !(found.points.is_empty() && found.families.is_empty())
        && found.points.iter().all(|f| matches!(f, Found::Exact(..)));
    Ok(OnLeaf {
        found,
        levels,
        exact,
    })
}
