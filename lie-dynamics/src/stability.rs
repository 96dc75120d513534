//! The verdict on a point: the exact analysis of `lie_core::stability` (residual, leaf,
//! linearization and its characteristic polynomial, energy–Casimir and higher-order tests, the
//! verdict) with the eigenvalues as numbers, computed from the exact characteristic polynomial:
//! real roots and the roots of its even part on the imaginary axis isolated exactly and refined
//! to the nearest `f64` at any scale, the other complex roots by the Aberth–Ehrlich iteration
//! on each square-free factor. The verdict never depends on them.

use lie_core::stability::{analyse_within, PointAnalysis, StabilityError};
use lie_core::{Equations, Matrix, PoissonTensor, Polynomial, Rational, UPoly};
use nalgebra::Complex;

pub use lie_core::stability::Verdict;

/// In the floating-point judgement of equilibria found numerically (`lie_dynamics::equilibria`,
/// data that are not exact): an eigenvalue counts as growing when its real part exceeds this
/// times `max(1, ρ)`, ρ the largest modulus: round-off splits a defective eigenvalue by about the
/// square root of the machine epsilon (1.5 × 10⁻⁸), so the tolerance sits well above that.
pub const GROWTH_TOLERANCE: f64 = 1e-6;

/// The exact analysis of a point, the eigenvalues and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// The exact part, with the verdict and its reason.
    pub analysis: PointAnalysis,
    /// The eigenvalues `(re, im)` of the linearization judged (on the leaf at a regular point,
    /// in g* at a singular one), with multiplicity, largest real part first (empty away from an
    /// equilibrium).
    pub eigenvalues: Vec<(f64, f64)>,
    /// True when the eigenvalues are not listed because a coefficient of the characteristic
    /// polynomial is beyond the range of `f64` (the verdict, exact, does not need them).
    pub beyond_f64: bool,
    /// The verdict (the analysis's).
    pub verdict: Verdict,
}

impl Stability {
    /// The largest real part of an eigenvalue (0 without eigenvalues).
    pub fn growth(&self) -> f64 {
        self.eigenvalues.iter().map(|e| e.0).fold(0.0, f64::max)
    }
}

/// `p(z)` and `p'(z)` by Horner (coefficients constant first).
fn horner(c: &[f64], z: Complex<f64>) -> (Complex<f64>, Complex<f64>) {
    let mut p = Complex::new(0.0, 0.0);
    let mut dp = Complex::new(0.0, 0.0);
    for &a in c.iter().rev() {
        dp = dp * z + p;
        p = p * z + a;
    }
    (p, dp)
}

/// The roots of a polynomial with `f64` coefficients (constant first, leading non-zero) by the
/// Aberth–Ehrlich iteration from starts on the circles of the Newton polygon; `None` when a
/// coefficient is not finite.
fn aberth(c: &[f64]) -> Option<Vec<Complex<f64>>> {
    let m = c.len().checked_sub(1)?;
    if m == 0 {
        return Some(Vec::new());
    }
    if c.iter().any(|x| !x.is_finite()) || c[m] == 0.0 {
        return None;
    }
    let lead = c[m];
    let c: Vec<f64> = c.iter().map(|x| x / lead).collect();
    // The upper convex hull of (k, log|c_k|): each edge (i, j) holds j − i roots of modulus
    // (|c_i| / |c_j|)^(1/(j−i)).
    let pts: Vec<(usize, f64)> = c
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(k, v)| (k, v.abs().ln()))
        .collect();
    let mut hull: Vec<(usize, f64)> = Vec::new();
    for p in pts {
        while hull.len() >= 2 {
            let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let cross =
                (b.0 as f64 - a.0 as f64) * (p.1 - a.1) - (b.1 - a.1) * (p.0 as f64 - a.0 as f64);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(p);
    }
    let mut z: Vec<Complex<f64>> = Vec::with_capacity(m);
    // Roots at 0 (c_0 = 0 …) are below the first hull point.
    for _ in 0..hull[0].0 {
        z.push(Complex::new(0.0, 0.0));
    }
    for w in hull.windows(2) {
        let (i, j) = (w[0].0, w[1].0);
        let k = j - i;
        let radius = ((w[0].1 - w[1].1) / k as f64).exp();
        for t in 0..k {
            let angle =
                std::f64::consts::TAU * t as f64 / k as f64 + 0.4 + 1.1 * i as f64 / m as f64;
            z.push(Complex::from_polar(radius, angle));
        }
    }
    for _ in 0..500 {
        let mut moved = false;
        for k in 0..m {
            let (p, dp) = horner(&c, z[k]);
            if p.norm() == 0.0 {
                continue;
            }
            let ratio = p / dp;
            let mut s = Complex::new(0.0, 0.0);
            for j in 0..m {
                if j != k {
                    s += (z[k] - z[j]).inv();
                }
            }
            let step = ratio / (Complex::new(1.0, 0.0) - ratio * s);
            if !step.re.is_finite() || !step.im.is_finite() {
                continue;
            }
            if step.norm() > 1e-16 * z[k].norm().max(f64::MIN_POSITIVE) {
                moved = true;
            }
            z[k] -= step;
        }
        if !moved {
            break;
        }
    }
    Some(z)
}

fn sqrt_pair(mu: Complex<f64>) -> [(f64, f64); 2] {
    let s = mu.sqrt();
    [(s.re, s.im), (-s.re, -s.im)]
}

/// The roots of a square-free `s` as `(re, im)`: its real roots exactly refined, the others by
/// Aberth (the real ones among them dropped: those nearest the real axis, as many as there are
/// real roots), in conjugate pairs.
fn squarefree_roots(s: &UPoly) -> Option<Vec<(f64, f64)>> {
    let real = s.real_roots();
    let deg = s.degree().unwrap_or(0);
    let mut out: Vec<(f64, f64)> = real.iter().map(|x| (*x, 0.0)).collect();
    if deg > real.len() {
        let c: Vec<f64> = s.coeffs().iter().map(Rational::to_f64).collect();
        let mut z = aberth(&c)?;
        z.sort_by(|a, b| a.im.abs().total_cmp(&b.im.abs()));
        for w in z.iter().skip(real.len()) {
            if w.im > 0.0 {
                out.push((w.re, w.im));
                out.push((w.re, -w.im));
            }
        }
        if out.len() != deg {
            // The numeric roots did not pair; keep them as they are.
            out.truncate(real.len());
            out.extend(z.iter().skip(real.len()).map(|w| (w.re, w.im)));
        }
    }
    Some(out)
}

/// The roots of `p` with multiplicity, `(re, im)`, largest real part first, then largest
/// imaginary part. The roots that come in pairs `z`, `−z` (`gcd(p(x), p(−x)) = x^k q(x²)`) are
/// the square roots of the roots of `q`, so those on the imaginary axis have real part exactly 0
/// and full relative precision; `None` when a coefficient is beyond the range of `f64`.
pub fn polynomial_roots(p: &UPoly) -> Option<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for (i, f) in p.squarefree_factors().iter().enumerate() {
        if f.degree() == Some(0) {
            continue;
        }
        let h = f.gcd(&f.reflect());
        let rest = f.div_rem(&h).0;
        let (k, even) = h.split_zero_root();
        let q = even.in_square().expect("gcd(p(x), p(−x)) is even or odd");
        let mut roots: Vec<(f64, f64)> = vec![(0.0, 0.0); k];
        for (re, im) in squarefree_roots(&q)? {
            if im == 0.0 {
                if re < 0.0 {
                    let y = (-re).sqrt();
                    roots.extend([(0.0, y), (0.0, -y)]);
                } else {
                    let x = re.sqrt();
                    roots.extend([(x, 0.0), (-x, 0.0)]);
                }
            } else {
                roots.extend(sqrt_pair(Complex::new(re, im)));
            }
        }
        roots.extend(squarefree_roots(&rest)?);
        for r in roots {
            for _ in 0..=i {
                out.push(r);
            }
        }
    }
    if out.iter().any(|(a, b)| !a.is_finite() || !b.is_finite()) {
        return None;
    }
    out.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    Some(out)
}

/// The eigenvalues `(re, im)` of a rational matrix, with multiplicity, largest real part first,
/// then largest imaginary part: the roots of its characteristic polynomial, computed exactly
/// ([`polynomial_roots`]). `None` when a coefficient is beyond the range of `f64`.
pub fn eigenvalues(a: &Matrix) -> Option<Vec<(f64, f64)>> {
    polynomial_roots(&UPoly::characteristic(a))
}

/// The verdict on `mu` (exact, with exact parameter values) for the equations `eq` of a
/// polynomial Hamiltonian on `tensor`, with the Casimirs `casimirs` and the further conserved
/// quantities `conserved` (see [`lie_core::stability::analyse`]).
pub fn stability(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    conserved: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
) -> Result<Stability, StabilityError> {
    stability_within(tensor, eq, casimirs, conserved, mu, params, None)
}

/// [`stability`] for data known to a relative `rounding` ε (masses computed in floating point;
/// see [`lie_core::stability::analyse_within`]). The exact decisions are made on the rounded
/// data; where the rounding could have made them, the verdict is `undetermined`: a growth rate
/// at most `√(16 ε)·ρ` (ρ the largest modulus: what a perturbation of relative size 16ε moves a
/// double eigenvalue by), or, for a stable-looking spectrum, two eigenvalues within that of each
/// other (a collision the rounding may have split).
pub fn stability_within(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    conserved: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    rounding: Option<&Rational>,
) -> Result<Stability, StabilityError> {
    let mut analysis = analyse_within(tensor, eq, casimirs, conserved, mu, params, rounding)?;
    let roots = analysis
        .spectrum
        .as_ref()
        .map(|s| polynomial_roots(&s.characteristic));
    let beyond_f64 = matches!(roots, Some(None));
    let eigenvalues = roots.flatten().unwrap_or_default();
    if let (Some(eps), false) = (rounding, eigenvalues.is_empty()) {
        let rho = eigenvalues
            .iter()
            .map(|(a, b)| a.hypot(*b))
            .fold(0.0, f64::max);
        let tol = (16.0 * eps.to_f64()).sqrt() * rho;
        let growth = eigenvalues.iter().map(|e| e.0).fold(0.0, f64::max);
        let close = eigenvalues.iter().enumerate().any(|(i, a)| {
            eigenvalues[i + 1..]
                .iter()
                .any(|b| (a.0 - b.0).hypot(a.1 - b.1) <= tol)
        });
        use lie_core::stability::Verdict as V;
        let undecided = match analysis.verdict {
            V::Unstable if growth > 0.0 && growth <= tol => Some(format!(
                "the largest growth rate, {growth:.3e}, is within what the rounding of the data can produce ({tol:.3e} = √(16ε)·ρ, ε = {:.3e})",
                eps.to_f64()
            )),
            V::SpectrallyStable if close => Some(format!(
                "two eigenvalues lie within {tol:.3e} (√(16ε)·ρ, ε = {:.3e}) of each other: a collision, which the rounding of the data may have split, cannot be excluded",
                eps.to_f64()
            )),
            _ => None,
        };
        if let Some(reason) = undecided {
            analysis.verdict = V::Undetermined;
            analysis.reason = reason;
        }
    }
    let verdict = analysis.verdict;
    Ok(Stability {
        analysis,
        eigenvalues,
        beyond_f64,
        verdict,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn roots_at_separated_scales_keep_full_precision() {
        // (4λ² + 5)(4·10⁻³⁰·λ² − 9·10⁻³⁰ + 14): ±1.118034i beside ±1.87·10¹⁵i.
        let i1 = Rational::from(10).pow(30).recip().unwrap();
        let a = UPoly::new(vec![q(5, 1), Rational::ZERO, q(4, 1)]);
        let b = UPoly::new(vec![
            &(&i1 * &q(-9, 1)) + &q(14, 1),
            Rational::ZERO,
            &i1 * &q(4, 1),
        ]);
        let r = polynomial_roots(&a.mul(&b)).unwrap();
        assert_eq!(r.len(), 4);
        assert!(r.iter().all(|(re, _)| *re == 0.0));
        let ims: Vec<f64> = r.iter().map(|e| e.1.abs()).collect();
        assert!(ims.iter().any(|y| (y - 1.25f64.sqrt()).abs() < 1e-15));
        assert!(ims
            .iter()
            .any(|y| (y / (3.5e30f64).sqrt() - 1.0).abs() < 1e-14));
    }

    #[test]
    fn a_quartet_and_repeated_roots() {
        // (λ² − 2λ + 2)(λ² + 2λ + 2) = λ⁴ + 4: ±1 ± i; times λ²(λ² + 1)².
        let quartet = UPoly::from_i64(&[4, 0, 0, 0, 1]);
        let rest = UPoly::from_i64(&[0, 0, 1, 0, 2, 0, 1]);
        let r = polynomial_roots(&quartet.mul(&rest)).unwrap();
        assert_eq!(r.len(), 10);
        assert!((r[0].0 - 1.0).abs() < 1e-14 && (r[0].1.abs() - 1.0).abs() < 1e-14);
        assert_eq!(r.iter().filter(|e| **e == (0.0, 1.0)).count(), 2);
        assert_eq!(r.iter().filter(|e| **e == (0.0, 0.0)).count(), 2);
        // A generic cubic with one real root: x³ − 2x + 2.
        let c = polynomial_roots(&UPoly::from_i64(&[2, -2, 0, 1])).unwrap();
        let real: Vec<_> = c.iter().filter(|e| e.1 == 0.0).collect();
        assert_eq!(real.len(), 1);
        for (re, im) in &c {
            let z = Complex::new(*re, *im);
            assert!((z * z * z - 2.0 * z + 2.0).norm() < 1e-12);
        }
    }
}
