//! SE(2) as `(θ, x₀)`, and the pieces of the circulation problem built on it: the B-potential ψ,
//! the spatial momentum, the oscillator group's 2-cocycle and its Lie algebra cocycle.
//!
//! Conventions (the paper's `matse`): `(R_θ, x₀) ↦ [[R_θ, x₀], [0, 1]]`, so
//! `(R_θ, x₀)(R_ψ, y₀) = (R_{θ+ψ}, x₀ + R_θ y₀)`. The Lie algebra element `ξ = (Ω, V_x, V_y)` is the
//! matrix `[[0, −Ω, V_x], [Ω, 0, V_y], [0, 0, 0]]`, which gives `[e_Ω, e_x] = e_y`,
//! `[e_Ω, e_y] = −e_x`.

use std::f64::consts::PI;

/// The symplectic matrix `J = [[0, 1], [−1, 0]]` applied to a vector: `J x = (x_y, −x_x)`.
pub fn j(x: [f64; 2]) -> [f64; 2] {
    [x[1], -x[0]]
}

/// `ω(x, y) = x · J y = x_x y_y − x_y y_x`, the area form of the plane.
pub fn omega(x: [f64; 2], y: [f64; 2]) -> f64 {
    x[0] * y[1] - x[1] * y[0]
}

/// The rotation `R_θ x`.
pub fn rotate(theta: f64, x: [f64; 2]) -> [f64; 2] {
    let (s, c) = theta.sin_cos();
    [c * x[0] - s * x[1], s * x[0] + c * x[1]]
}

/// An element `(R_θ, x₀)` of SE(2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se2Element {
    /// The rotation angle θ.
    pub theta: f64,
    /// The translation x₀.
    pub x: [f64; 2],
}

impl Se2Element {
    /// The identity.
    pub const IDENTITY: Se2Element = Se2Element {
        theta: 0.0,
        x: [0.0, 0.0],
    };

    /// `(R_θ, x₀)`.
    pub fn new(theta: f64, x: [f64; 2]) -> Se2Element {
        Se2Element { theta, x }
    }

    /// `g h = (R_{θ+ψ}, x₀ + R_θ y₀)`.
    pub fn compose(&self, h: &Se2Element) -> Se2Element {
        let r = rotate(self.theta, h.x);
        Se2Element {
            theta: self.theta + h.theta,
            x: [self.x[0] + r[0], self.x[1] + r[1]],
        }
    }

    /// `g⁻¹ = (R_{−θ}, −R_{−θ} x₀)`.
    pub fn inverse(&self) -> Se2Element {
        let r = rotate(-self.theta, self.x);
        Se2Element {
            theta: -self.theta,
            x: [-r[0], -r[1]],
        }
    }

    /// The matrix `[[R_θ, x₀], [0, 1]]`.
    pub fn matrix(&self) -> [[f64; 3]; 3] {
        let (s, c) = self.theta.sin_cos();
        [[c, -s, self.x[0]], [s, c, self.x[1]], [0.0, 0.0, 1.0]]
    }

    /// The exponential of `ξ = (Ω, V_x, V_y)`, exact.
    pub fn exp(xi: [f64; 3]) -> Se2Element {
        let w = xi[0];
        let v = [xi[1], xi[2]];
        let (a, b) = if w.abs() < 1e-8 {
            // sin w / w and (1 − cos w) / w by their series.
            (1.0 - w * w / 6.0, w / 2.0 - w * w * w / 24.0)
        } else {
            (w.sin() / w, (1.0 - w.cos()) / w)
        };
        Se2Element {
            theta: w,
            x: [a * v[0] - b * v[1], b * v[0] + a * v[1]],
        }
    }

    /// The logarithm, with the angle taken in (−π, π].
    pub fn log(&self) -> [f64; 3] {
        let mut w = self.theta.rem_euclid(2.0 * PI);
        if w > PI {
            w -= 2.0 * PI;
        }
        let (a, b) = if w.abs() < 1e-8 {
            (1.0 - w * w / 6.0, w / 2.0 - w * w * w / 24.0)
        } else {
            (w.sin() / w, (1.0 - w.cos()) / w)
        };
        // Solve [[a, −b], [b, a]] v = x.
        let d = a * a + b * b;
        let x = self.x;
        [w, (a * x[0] + b * x[1]) / d, (-b * x[0] + a * x[1]) / d]
    }

    /// `Ad_g ξ = (Ω, R_θ V + Ω J x₀)`.
    pub fn ad(&self, xi: [f64; 3]) -> [f64; 3] {
        let rv = rotate(self.theta, [xi[1], xi[2]]);
        let jx = j(self.x);
        [xi[0], rv[0] + xi[0] * jx[0], rv[1] + xi[0] * jx[1]]
    }

    /// The coadjoint action `Ad*_{g⁻¹} μ`, defined by `⟨Ad*_{g⁻¹} μ, η⟩ = ⟨μ, Ad_{g⁻¹} η⟩`:
    /// `(Π − Pᵀ R_θᵀ J x₀, R_θ P)`.
    pub fn coadjoint(&self, mu: [f64; 3]) -> [f64; 3] {
        let inv = self.inverse();
        // Columns of Ad_{g⁻¹}: its values on the basis.
        let cols = [
            inv.ad([1.0, 0.0, 0.0]),
            inv.ad([0.0, 1.0, 0.0]),
            inv.ad([0.0, 0.0, 1.0]),
        ];
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        [dot(mu, cols[0]), dot(mu, cols[1]), dot(mu, cols[2])]
    }
}

/// The B-potential of the circulation problem, `ψ(R_θ, x₀) = (−Γ/2 ‖x₀‖², Γ J x₀)`, as the
/// coadjoint action of the central extension gives it (see [`crate::AffineCoadjoint`]).
pub fn circulation_psi(gamma: f64, g: &Se2Element) -> [f64; 3] {
    let x = g.x;
    let jx = j(x);
    [
        -gamma / 2.0 * (x[0] * x[0] + x[1] * x[1]),
        gamma * jx[0],
        gamma * jx[1],
    ]
}

/// The momentum of the body and fluid in the inertial frame, `Ad*_{g⁻¹} μ + ψ(g)`, conserved
/// along the motion with circulation Γ (for Γ = 0, the spatial momentum of Kirchhoff's equations).
pub fn spatial_momentum(gamma: f64, g: &Se2Element, mu: [f64; 3]) -> [f64; 3] {
    let c = g.coadjoint(mu);
    let p = circulation_psi(gamma, g);
    [c[0] + p[0], c[1] + p[1], c[2] + p[2]]
}

/// A real-valued group 2-cocycle on SE(2), as a function.
pub type Se2Cocycle = fn(&Se2Element, &Se2Element) -> f64;

/// The oscillator group's cocycle `B((R_θ, x₀), (R_ψ, y₀)) = ω(x₀, R_θ y₀)`.
pub fn oscillator_cocycle(g: &Se2Element, h: &Se2Element) -> f64 {
    omega(g.x, rotate(g.theta, h.x))
}

/// The defect `B(g, h) + B(gh, k) − B(g, hk) − B(h, k)` of the group 2-cocycle identity.
pub fn group_cocycle_defect(b: Se2Cocycle, g: &Se2Element, h: &Se2Element, k: &Se2Element) -> f64 {
    b(g, h) + b(&g.compose(h), k) - b(g, &h.compose(k)) - b(h, k)
}

/// The Lie algebra cocycle of a group cocycle,
/// `C(ξ, η) = ∂²/∂s∂t [B(g(t), h(s)) − B(h(s), g(t))]` at 0 with `g(t) = exp(tξ)`,
/// `h(s) = exp(sη)`, by central differences with step `eps`.
pub fn algebra_cocycle_of(b: Se2Cocycle, xi: [f64; 3], eta: [f64; 3], eps: f64) -> f64 {
    let f = |t: f64, s: f64| {
        let g = Se2Element::exp([t * xi[0], t * xi[1], t * xi[2]]);
        let h = Se2Element::exp([s * eta[0], s * eta[1], s * eta[2]]);
        b(&g, &h) - b(&h, &g)
    };
    (f(eps, eps) - f(eps, -eps) - f(-eps, eps) + f(-eps, -eps)) / (4.0 * eps * eps)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn group_laws() {
        let g = Se2Element::new(0.7, [1.0, -2.0]);
        let h = Se2Element::new(-1.3, [0.5, 0.25]);
        let k = Se2Element::new(2.9, [-0.1, 3.0]);
        let e = g.compose(&g.inverse());
        assert!(close(&[e.theta, e.x[0], e.x[1]], &[0.0, 0.0, 0.0]));
        let a = g.compose(&h).compose(&k);
        let b = g.compose(&h.compose(&k));
        assert!(close(
            &[a.theta, a.x[0], a.x[1]],
            &[b.theta, b.x[0], b.x[1]]
        ));
        let xi = [0.4, -1.0, 2.0];
        assert!(close(&Se2Element::exp(xi).log(), &xi));
    }
}
