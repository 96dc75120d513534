//! Small numeric helpers: the inverse of a symmetric positive-definite mass matrix, by Cholesky
//! factorisation (nalgebra), for generated code; floats from the one pseudo-random generator
//! ([`lie_core::random::Lcg`]).

use std::fmt;

use nalgebra::SMatrix;

/// Why a floating-point mass matrix was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum MassMatrixError {
    /// An entry is NaN or infinite.
    NotFinite {
        /// Row.
        i: usize,
        /// Column.
        j: usize,
    },
    /// `M_ij ≠ M_ji`.
    NotSymmetric {
        /// Row.
        i: usize,
        /// Column.
        j: usize,
    },
    /// The Cholesky factorisation failed: the matrix is singular or indefinite.
    NotPositiveDefinite,
}

impl fmt::Display for MassMatrixError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MassMatrixError::NotFinite { i, j } => write!(
                f,
                "the mass matrix entry ({}, {}) is not a finite number",
                i + 1,
                j + 1
            ),
            MassMatrixError::NotSymmetric { i, j } => write!(
                f,
                "the mass matrix is not symmetric: entry ({}, {}) differs from ({}, {})",
                i + 1,
                j + 1,
                j + 1,
                i + 1
            ),
            MassMatrixError::NotPositiveDefinite => write!(
                f,
                "the mass matrix is not positive definite (it is singular or indefinite); a kinetic energy needs M = Mᵀ > 0"
            ),
        }
    }
}

impl std::error::Error for MassMatrixError {}

/// The inverse of a symmetric positive-definite matrix, checked.
#[allow(clippy::needless_range_loop)] // (i, j) index two entries at once
pub fn spd_inverse<const N: usize>(m: &[[f64; N]; N]) -> Result<[[f64; N]; N], MassMatrixError> {
    for i in 0..N {
        for j in 0..N {
            if !m[i][j].is_finite() {
                return Err(MassMatrixError::NotFinite { i, j });
            }
        }
    }
    for i in 0..N {
        for j in i + 1..N {
            let scale = m[i][j].abs().max(m[j][i].abs()).max(1.0);
            if (m[i][j] - m[j][i]).abs() > 1e-12 * scale {
                return Err(MassMatrixError::NotSymmetric { i, j });
            }
        }
    }
    let a = SMatrix::<f64, N, N>::from_fn(|i, j| m[i][j]);
    let chol = a.cholesky().ok_or(MassMatrixError::NotPositiveDefinite)?;
    let inv = chol.inverse();
    let mut out = [[0.0; N]; N];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = inv[(i, j)];
        }
    }
    Ok(out)
}

/// A float in [0, 1) from the generator's top 53 bits.
pub fn unit(r: &mut lie_core::random::Lcg) -> f64 {
    r.bits53() as f64 / (1u64 << 53) as f64
}

/// A float in [−1, 1) from the generator's top 53 bits.
pub fn symmetric(r: &mut lie_core::random::Lcg) -> f64 {
    unit(r) * 2.0 - 1.0
}

/// The root in `[a, b]` of `f`, with `f(a) = fa` and `f(b) = fb` of opposite signs (or
/// `fb = 0`), by the Illinois variant of regula falsi, to `tol` in the argument (at most 200
/// evaluations): the root, or the end of the last bracket where `|f|` is smaller, with `|f|`
/// there. `None` where an evaluation gives none.
pub(crate) fn illinois(
    mut f: impl FnMut(f64) -> Option<f64>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    tol: f64,
) -> Option<(f64, f64)> {
    if fb == 0.0 {
        return Some((b, 0.0));
    }
    // The bracket, the values the secant uses (halved on a side that stays), and the true ones.
    let (mut a, mut b) = (a, b);
    let (mut wa, mut wb) = (fa, fb);
    let (mut ta, mut tb) = (fa.abs(), fb.abs());
    let mut side = 0i8;
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let c = (a * wb - b * wa) / (wb - wa);
        let c = if c.is_finite() && c > a.min(b) && c < a.max(b) {
            c
        } else {
            0.5 * (a + b)
        };
        let fc = f(c)?;
        if fc == 0.0 {
            return Some((c, 0.0));
        }
        if (fc < 0.0) == (wa < 0.0) {
            (a, wa, ta) = (c, fc, fc.abs());
            if side == -1 {
                wb *= 0.5;
            }
            side = -1;
        } else {
            (b, wb, tb) = (c, fc, fc.abs());
            if side == 1 {
                wa *= 0.5;
            }
            side = 1;
        }
    }
    Some(if ta < tb { (a, ta) } else { (b, tb) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_finder_reaches_the_root_of_a_steep_and_a_flat_function() {
        let f = |x: f64| (x - 0.3).powi(3) + 1e-3 * (x - 0.3);
        let (s, _) = illinois(|x| Some(f(x)), (0.0, f(0.0)), (1.0, f(1.0)), 1e-13).unwrap();
        assert!((s - 0.3).abs() < 1e-12, "{s}");
        let g = |x: f64| (x * 40.0).tanh() - 0.5;
        let (s, _) = illinois(|x| Some(g(x)), (0.0, -0.5), (1.0, g(1.0)), 1e-13).unwrap();
        assert!((s - 0.5f64.atanh() / 40.0).abs() < 1e-13, "{s}");
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn inverse_and_refusals() {
        let m = [[2.0, 1.0], [1.0, 4.0]];
        let inv = spd_inverse(&m).unwrap();
        for i in 0..2 {
            for j in 0..2 {
                let p: f64 = (0..2).map(|k| m[i][k] * inv[k][j]).sum();
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((p - id).abs() < 1e-14);
            }
        }
        assert_eq!(
            spd_inverse(&[[1.0, 1.0], [1.0, 1.0]]),
            Err(MassMatrixError::NotPositiveDefinite)
        );
        assert_eq!(
            spd_inverse(&[[1.0, 2.0], [0.0, 1.0]]),
            Err(MassMatrixError::NotSymmetric { i: 0, j: 1 })
        );
        assert!(matches!(
            spd_inverse(&[[f64::NAN, 0.0], [0.0, 1.0]]),
            Err(MassMatrixError::NotFinite { .. })
        ));
    }
}
