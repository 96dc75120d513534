//! The verdict on a point: the exact analysis of `lie_core::stability` (residual, leaf,
//! restricted linearization, energy–Casimir test) with the eigenvalues of the restricted
//! linearization, computed in floating point (nalgebra's real Schur form).

use lie_core::stability::{analyse, PointAnalysis, StabilityError};
use lie_core::{Equations, Matrix, PoissonTensor, Polynomial, Rational};

/// An eigenvalue counts as growing when its real part exceeds this times `max(1, ρ)`, ρ the
/// largest modulus: round-off splits a defective eigenvalue by about the square root of the
/// machine epsilon (1.5 × 10⁻⁸), so the tolerance sits well above that.
pub const GROWTH_TOLERANCE: f64 = 1e-6;

/// The verdict on a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The second variation of H + Σ λ_i C_i is definite on the leaf: Lyapunov stable.
    NonlinearlyStable,
    /// No eigenvalue of the restricted linearization grows, and energy–Casimir is inconclusive.
    SpectrallyStable,
    /// An eigenvalue of the restricted linearization has a positive real part.
    Unstable,
    /// The right-hand side does not vanish there.
    NotAnEquilibrium,
}

impl Verdict {
    /// `nonlinearly stable`, `spectrally stable`, `unstable` or `not an equilibrium`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::NonlinearlyStable => "nonlinearly stable",
            Verdict::SpectrallyStable => "spectrally stable",
            Verdict::Unstable => "unstable",
            Verdict::NotAnEquilibrium => "not an equilibrium",
        }
    }
}

/// The exact analysis of a point, the eigenvalues and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// The exact part.
    pub analysis: PointAnalysis,
    /// The eigenvalues `(re, im)` of the linearization restricted to the leaf, largest real part
    /// first (empty away from an equilibrium).
    pub eigenvalues: Vec<(f64, f64)>,
    /// The verdict.
    pub verdict: Verdict,
}

/// The eigenvalues `(re, im)` of a rational matrix, largest real part first, then largest
/// imaginary part; parts below 10⁻¹² of the largest modulus are printed as 0. `None` when an
/// entry is beyond the range of `f64` or the real Schur form does not converge in 10 000
/// iterations.
pub fn eigenvalues(a: &Matrix) -> Option<Vec<(f64, f64)>> {
    let n = a.nrows();
    if n == 0 {
        return Some(Vec::new());
    }
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a.get(i, j).to_f64());
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let ev = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 10_000)?.complex_eigenvalues();
    let scale = ev.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1.0);
    let clean = |x: f64| if x.abs() < 1e-12 * scale { 0.0 } else { x };
    let mut v: Vec<(f64, f64)> = ev.iter().map(|z| (clean(z.re), clean(z.im))).collect();
    v.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    v.iter()
        .all(|(a, b)| a.is_finite() && b.is_finite())
        .then_some(v)
}

/// The verdict on `mu` (exact, with exact parameter values) for the equations `eq` of a
/// polynomial Hamiltonian on `tensor`, with the Casimirs `casimirs`.
pub fn stability(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<Stability, StabilityError> {
    let analysis = analyse(tensor, eq, casimirs, mu, params)?;
    let Some(restricted) = &analysis.restricted else {
        return Ok(Stability {
            analysis,
            eigenvalues: Vec::new(),
            verdict: Verdict::NotAnEquilibrium,
        });
    };
    let eigenvalues = eigenvalues(restricted).ok_or(StabilityError::BeyondF64)?;
    let rho = eigenvalues
        .iter()
        .map(|(re, im)| re.hypot(*im))
        .fold(0.0, f64::max)
        .max(1.0);
    let grows = eigenvalues
        .iter()
        .any(|(re, _)| *re > GROWTH_TOLERANCE * rho);
    let definite = analysis
        .energy_casimir
        .as_ref()
        .is_some_and(|e| e.second_variation.is_definite());
    let verdict = if definite {
        Verdict::NonlinearlyStable
    } else if grows {
        Verdict::Unstable
    } else {
        Verdict::SpectrallyStable
    };
    Ok(Stability {
        analysis,
        eigenvalues,
        verdict,
    })
}
