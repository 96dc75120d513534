//! Lie groups, numerically, behind one trait ([`LieGroup`]: compose, inverse, exp, log, Ad,
//! Ad*, and the bracket of the Lie algebra), the way sophus-rs and manif do them: SE(2)
//! ([`Se2Element`]), SO(3) ([`So3`]), SE(3) ([`Se3`]), the Heisenberg group ([`Heisenberg`]), the
//! vector groups ℝᴺ ([`Rn`]) and the central extension of any of them by a group 2-cocycle
//! ([`Extension`]; the oscillator group is [`OscElement`]). One test suite
//! (`lie-dynamics/tests/groups.rs`) checks every implementation against the group laws and the
//! exact structure constants of lie-core's families.
//!
//! Tangent vectors are coordinates in the basis of the matching lie-core family: SE(2)
//! `(Ω, V_x, V_y)`, SO(3) `(e1, e2, e3)`, SE(3) `(e1, e2, e3, t1, t2, t3)`, the Heisenberg group
//! `(X, Y, Z)` with `[X, Y] = Z`.

use std::fmt::Debug;
use std::ops::{Index, IndexMut};

mod extension;
mod heisenberg;
mod se2;
mod se3;
mod so3;

pub use extension::{Extended, Extension, GroupCocycle, OscElement, OscillatorCocycle};
pub use heisenberg::Heisenberg;
pub use se2::{
    algebra_cocycle_of, circulation_psi, group_cocycle_defect, j, omega, oscillator_cocycle,
    rotate, spatial_momentum, Se2Cocycle, Se2Element,
};
pub use se3::Se3;
pub use so3::So3;

/// Coordinates of a Lie algebra element (or of a covector) in a basis.
pub trait Tangent: Copy + Debug + PartialEq + Index<usize, Output = f64> + IndexMut<usize> {
    /// The dimension.
    const DIM: usize;
    /// The vector whose `i`-th coordinate is `f(i)`.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// The zero vector.
    fn zero() -> Self {
        Self::from_fn(|_| 0.0)
    }
    /// The `i`-th basis vector.
    fn basis(i: usize) -> Self {
        Self::from_fn(|k| if k == i { 1.0 } else { 0.0 })
    }
    /// `s · self`.
    fn scaled(&self, s: f64) -> Self {
        Self::from_fn(|i| s * self[i])
    }
    /// `self + s · other`.
    fn axpy(&self, s: f64, other: &Self) -> Self {
        Self::from_fn(|i| self[i] + s * other[i])
    }
    /// The pairing `Σ self_i other_i`.
    fn dot(&self, other: &Self) -> f64 {
        (0..Self::DIM).map(|i| self[i] * other[i]).sum()
    }
    /// The largest absolute coordinate.
    fn max_abs(&self) -> f64 {
        (0..Self::DIM).map(|i| self[i].abs()).fold(0.0, f64::max)
    }
}

impl<const N: usize> Tangent for [f64; N] {
    const DIM: usize = N;
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        std::array::from_fn(f)
    }
}

/// A Lie group with its Lie algebra in coordinates: the operations every group implements.
pub trait LieGroup: Copy + Debug {
    /// Coordinates on the Lie algebra (and, paired with them, on its dual).
    type Tangent: Tangent;
    /// The identity.
    fn identity() -> Self;
    /// The product `g h`.
    fn compose(&self, h: &Self) -> Self;
    /// The inverse `g⁻¹`.
    fn inverse(&self) -> Self;
    /// The exponential map.
    fn exp(xi: &Self::Tangent) -> Self;
    /// The logarithm: a `ξ` with `exp ξ = g`, the one of smallest rotation where there are several.
    fn log(&self) -> Self::Tangent;
    /// The adjoint action `Ad_g ξ = d/dt g exp(tξ) g⁻¹ |₀`.
    fn adjoint(&self, xi: &Self::Tangent) -> Self::Tangent;
    /// The bracket `[ξ, η]` of the Lie algebra, `d/dt Ad_{exp tξ} η |₀`.
    fn bracket(xi: &Self::Tangent, eta: &Self::Tangent) -> Self::Tangent;
    /// The coadjoint action `Ad*_{g⁻¹} μ`, defined by `⟨Ad*_{g⁻¹} μ, η⟩ = ⟨μ, Ad_{g⁻¹} η⟩`: a
    /// left action on the dual, whose orbits are the symplectic leaves of the Lie–Poisson bracket.
    fn coadjoint(&self, mu: &Self::Tangent) -> Self::Tangent {
        let inv = self.inverse();
        Self::Tangent::from_fn(|i| mu.dot(&inv.adjoint(&Self::Tangent::basis(i))))
    }
}

impl LieGroup for Se2Element {
    type Tangent = [f64; 3];
    fn identity() -> Self {
        Se2Element::IDENTITY
    }
    fn compose(&self, h: &Self) -> Self {
        Se2Element::compose(self, h)
    }
    fn inverse(&self) -> Self {
        Se2Element::inverse(self)
    }
    fn exp(xi: &[f64; 3]) -> Self {
        Se2Element::exp(*xi)
    }
    fn log(&self) -> [f64; 3] {
        Se2Element::log(self)
    }
    fn adjoint(&self, xi: &[f64; 3]) -> [f64; 3] {
        self.ad(*xi)
    }
    /// `[(Ω₁, V₁), (Ω₂, V₂)] = (0, Ω₁ J′V₂ − Ω₂ J′V₁)` with `J′ = [[0, −1], [1, 0]]`, the rotation
    /// generator of the paper's `matse`: `[e_Ω, e_x] = e_y`, `[e_Ω, e_y] = −e_x`.
    fn bracket(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
        [0.0, -a[0] * b[2] + b[0] * a[2], a[0] * b[1] - b[0] * a[1]]
    }
    fn coadjoint(&self, mu: &[f64; 3]) -> [f64; 3] {
        Se2Element::coadjoint(self, *mu)
    }
}

/// The vector group ℝᴺ under addition (an abelian Lie group: exp and log are the identity map).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rn<const N: usize>(pub [f64; N]);

impl<const N: usize> LieGroup for Rn<N> {
    type Tangent = [f64; N];
    fn identity() -> Self {
        Rn([0.0; N])
    }
    fn compose(&self, h: &Self) -> Self {
        Rn(std::array::from_fn(|i| self.0[i] + h.0[i]))
    }
    fn inverse(&self) -> Self {
        Rn(std::array::from_fn(|i| -self.0[i]))
    }
    fn exp(xi: &[f64; N]) -> Self {
        Rn(*xi)
    }
    fn log(&self) -> [f64; N] {
        self.0
    }
    fn adjoint(&self, xi: &[f64; N]) -> [f64; N] {
        *xi
    }
    fn bracket(_: &[f64; N], _: &[f64; N]) -> [f64; N] {
        [0.0; N]
    }
}

/// The cross product `a × b`.
pub(crate) fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
