//! SE(3), the rigid motions of space, as `(R, t)` acting by `x ↦ R x + t`; its algebra se(3) in
//! the basis `e1, e2, e3` (rotations) and `t1, t2, t3` (translations) of lie-core's `se3`:
//! tangent vectors are `(ω, v)`.

use super::so3::{coefficients, mat_vec, series, transpose};
use super::{cross, LieGroup, So3};

/// A rigid motion `(R, t)`: the matrix `[[R, t], [0, 1]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se3 {
    /// The rotation.
    pub rotation: So3,
    /// The translation.
    pub t: [f64; 3],
}

fn split(xi: &[f64; 6]) -> ([f64; 3], [f64; 3]) {
    ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]])
}

fn join(w: [f64; 3], v: [f64; 3]) -> [f64; 6] {
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

impl LieGroup for Se3 {
    type Tangent = [f64; 6];
    fn identity() -> Self {
        Se3 {
            rotation: So3::identity(),
            t: [0.0; 3],
        }
    }
    /// `(R₁, t₁)(R₂, t₂) = (R₁R₂, t₁ + R₁t₂)`.
    fn compose(&self, h: &Self) -> Self {
        let rt = mat_vec(&self.rotation.r, &h.t);
        Se3 {
            rotation: self.rotation.compose(&h.rotation),
            t: [self.t[0] + rt[0], self.t[1] + rt[1], self.t[2] + rt[2]],
        }
    }
    /// `(Rᵀ, −Rᵀt)`.
    fn inverse(&self) -> Self {
        let rt = transpose(&self.rotation.r);
        let t = mat_vec(&rt, &self.t);
        Se3 {
            rotation: So3 { r: rt },
            t: [-t[0], -t[1], -t[2]],
        }
    }
    /// `exp(ω, v) = (exp ω̂, V v)` with `V = I + (1 − cos θ)/θ² ω̂ + (θ − sin θ)/θ³ ω̂²`.
    fn exp(xi: &[f64; 6]) -> Self {
        let (w, v) = split(xi);
        let (_, a, b, c) = coefficients(&w);
        Se3 {
            rotation: So3 {
                r: series(&w, a, b),
            },
            t: mat_vec(&series(&w, b, c), &v),
        }
    }
    /// `log(R, t) = (ω, V⁻¹ t)` with `V⁻¹ = I − ω̂/2 + (1/θ²)(1 − θ sin θ / (2(1 − cos θ))) ω̂²`.
    fn log(&self) -> [f64; 6] {
        let w = self.rotation.rotation_vector();
        let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        let theta = t2.sqrt();
        let d = if theta < 1e-4 {
            1.0 / 12.0 + t2 / 720.0
        } else {
            let (s, c) = theta.sin_cos();
            (1.0 - theta * s / (2.0 * (1.0 - c))) / t2
        };
        let vinv = series(&w, -0.5, d);
        join(w, mat_vec(&vinv, &self.t))
    }
    /// `Ad_(R, t)(ω, v) = (Rω, t × Rω + Rv)`.
    fn adjoint(&self, xi: &[f64; 6]) -> [f64; 6] {
        let (w, v) = split(xi);
        let rw = mat_vec(&self.rotation.r, &w);
        let rv = mat_vec(&self.rotation.r, &v);
        let tx = cross(&self.t, &rw);
        join(rw, [tx[0] + rv[0], tx[1] + rv[1], tx[2] + rv[2]])
    }
    /// `[(ω₁, v₁), (ω₂, v₂)] = (ω₁ × ω₂, ω₁ × v₂ − ω₂ × v₁)`.
    fn bracket(a: &[f64; 6], b: &[f64; 6]) -> [f64; 6] {
        let (w1, v1) = split(a);
        let (w2, v2) = split(b);
        let p = cross(&w1, &v2);
        let q = cross(&w2, &v1);
        join(cross(&w1, &w2), [p[0] - q[0], p[1] - q[1], p[2] - q[2]])
    }
}

impl Se3 {
    /// The matrix `[[R, t], [0, 1]]`.
    pub fn matrix(&self) -> [[f64; 4]; 4] {
        let r = &self.rotation.r;
        std::array::from_fn(|i| {
            std::array::from_fn(|j| match (i, j) {
                (3, 3) => 1.0,
                (3, _) => 0.0,
                (_, 3) => self.t[i],
                _ => r[i][j],
            })
        })
    }
}

impl Se3 {
    /// The Cayley map of se(3), `cay(ξ) = (I − ξ̂/2)⁻¹(I + ξ̂/2)` for the 4 × 4 matrix ξ̂ of
    /// `ξ = (ω, v)`: `(cay(ω̂), (I − ω̂/2)⁻¹ v)`, with `cay(ω̂) = I + 4/(4 + θ²)(ω̂ + ω̂²/2)`. It is
    /// what the implicit midpoint rule does to `ġ = g ξ` in matrices, and its rotation is
    /// orthogonal to round-off.
    pub fn cayley(xi: &[f64; 6]) -> Se3 {
        let (w, v) = split(xi);
        let t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        let c = 4.0 / (4.0 + t2);
        // (I − ω̂/2)⁻¹ = I + (ω̂/2 + ω̂²/4)/(1 + θ²/4).
        let inv = series(&w, 0.5 / (1.0 + t2 / 4.0), 0.25 / (1.0 + t2 / 4.0));
        Se3 {
            rotation: So3 {
                r: series(&w, c, 0.5 * c),
            },
            t: mat_vec(&inv, &v),
        }
    }
}
