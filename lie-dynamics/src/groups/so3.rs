//! SO(3), the rotations of space, as rotation matrices; its algebra so(3) in the basis `e1, e2,
//! e3` of infinitesimal rotations about the axes (`[e1, e2] = e3`, the hat map `ω ↦ ω̂`).

use super::{cross, LieGroup};

/// A rotation matrix `R` (orthogonal, determinant 1), row by row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct So3 {
    /// The matrix.
    pub r: [[f64; 3]; 3],
}

/// `ω̂`, the matrix of `x ↦ ω × x`.
pub(crate) fn hat(w: &[f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]]
}

pub(crate) fn mat_mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

pub(crate) fn mat_vec(a: &[[f64; 3]; 3], x: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| a[i][k] * x[k]).sum())
}

pub(crate) fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// `I + a K + b K²` for `K = ω̂`.
pub(crate) fn series(w: &[f64; 3], a: f64, b: f64) -> [[f64; 3]; 3] {
    let k = hat(w);
    let k2 = mat_mul(&k, &k);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (if i == j { 1.0 } else { 0.0 }) + a * k[i][j] + b * k2[i][j])
    })
}

/// The angle θ = ‖ω‖ and the Rodrigues coefficients `sin θ/θ`, `(1 − cos θ)/θ²`,
/// `(θ − sin θ)/θ³` (by their series near 0).
pub(crate) fn coefficients(w: &[f64; 3]) -> (f64, f64, f64, f64) {
    let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    let t = t2.sqrt();
    if t < 1e-4 {
        (
            t,
            1.0 - t2 / 6.0 + t2 * t2 / 120.0,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
        )
    } else {
        let (s, c) = t.sin_cos();
        (t, s / t, (1.0 - c) / t2, (t - s) / (t2 * t))
    }
}

impl So3 {
    /// The rotation by angle ‖ω‖ about ω (Rodrigues' formula).
    pub fn from_rotation_vector(w: &[f64; 3]) -> So3 {
        let (_, a, b, _) = coefficients(w);
        So3 { r: series(w, a, b) }
    }

    /// The rotation vector ω (‖ω‖ ≤ π) with `exp ω̂ = R`.
    pub fn rotation_vector(&self) -> [f64; 3] {
        let r = &self.r;
        let tr = r[0][0] + r[1][1] + r[2][2];
        let c = ((tr - 1.0) / 2.0).clamp(-1.0, 1.0);
        let theta = c.acos();
        // vee(R − Rᵀ)/2 = sin θ · n.
        let v = [
            (r[2][1] - r[1][2]) / 2.0,
            (r[0][2] - r[2][0]) / 2.0,
            (r[1][0] - r[0][1]) / 2.0,
        ];
        if theta < 1e-4 {
            let t2 = theta * theta;
            let f = 1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0;
            return [v[0] * f, v[1] * f, v[2] * f];
        }
        if theta < std::f64::consts::PI - 1e-3 {
            let f = theta / theta.sin();
            return [v[0] * f, v[1] * f, v[2] * f];
        }
        // Near π, sin θ is small: the axis from the symmetric part (R + Rᵀ)/2 − cos θ I =
        // (1 − cos θ) n nᵀ, its sign from v.
        let s: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| (r[i][j] + r[j][i]) / 2.0 - if i == j { c } else { 0.0 })
        });
        let k = (0..3)
            .max_by(|&a, &b| s[a][a].total_cmp(&s[b][b]))
            .unwrap_or(0);
        let norm = (s[k][k] * (1.0 - c)).sqrt().max(f64::MIN_POSITIVE);
        let mut n = [s[0][k] / norm, s[1][k] / norm, s[2][k] / norm];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        n = [n[0] / len, n[1] / len, n[2] / len];
        if n[0] * v[0] + n[1] * v[1] + n[2] * v[2] < 0.0 {
            n = [-n[0], -n[1], -n[2]];
        }
        [theta * n[0], theta * n[1], theta * n[2]]
    }
}

impl LieGroup for So3 {
    type Tangent = [f64; 3];
    fn identity() -> Self {
        So3 {
            r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        }
    }
    fn compose(&self, h: &Self) -> Self {
        So3 {
            r: mat_mul(&self.r, &h.r),
        }
    }
    fn inverse(&self) -> Self {
        So3 {
            r: transpose(&self.r),
        }
    }
    fn exp(xi: &[f64; 3]) -> Self {
        So3::from_rotation_vector(xi)
    }
    fn log(&self) -> [f64; 3] {
        self.rotation_vector()
    }
    /// `Ad_R ω = R ω`.
    fn adjoint(&self, xi: &[f64; 3]) -> [f64; 3] {
        mat_vec(&self.r, xi)
    }
    /// `[ω, η] = ω × η`.
    fn bracket(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
        cross(a, b)
    }
    /// `Ad*_{R⁻¹} μ = R μ` (R is orthogonal).
    fn coadjoint(&self, mu: &[f64; 3]) -> [f64; 3] {
        mat_vec(&self.r, mu)
    }
}

impl So3 {
    /// The rotation of a quaternion `(w, x, y, z)`, normalised first (so any non-zero quaternion
    /// gives a rotation, orthogonal to round-off).
    pub fn from_quaternion(q: &[f64; 4]) -> So3 {
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        let [w, x, y, z] = q.map(|c| c / n);
        So3 {
            r: [
                [
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y - w * z),
                    2.0 * (x * z + w * y),
                ],
                [
                    2.0 * (x * y + w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z - w * x),
                ],
                [
                    2.0 * (x * z - w * y),
                    2.0 * (y * z + w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ],
            ],
        }
    }
}
