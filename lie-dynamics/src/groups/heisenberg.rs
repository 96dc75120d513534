//! The Heisenberg group in exponential coordinates `(x, y, z) = exp(xX + yY + zZ)`, whose algebra
//! is lie-core's `h3`: `[X, Y] = Z`. As matrices, `[[1, x, z + xy/2], [0, 1, y], [0, 0, 1]]`.

use super::LieGroup;

/// An element `exp(xX + yY + zZ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Heisenberg(pub [f64; 3]);

impl LieGroup for Heisenberg {
    type Tangent = [f64; 3];
    fn identity() -> Self {
        Heisenberg([0.0; 3])
    }
    /// The Baker–Campbell–Hausdorff product, exact for a 2-step nilpotent algebra:
    /// `(x, y, z)(x′, y′, z′) = (x + x′, y + y′, z + z′ + (x y′ − y x′)/2)`.
    fn compose(&self, h: &Self) -> Self {
        let ([x, y, z], [a, b, c]) = (self.0, h.0);
        Heisenberg([x + a, y + b, z + c + (x * b - y * a) / 2.0])
    }
    fn inverse(&self) -> Self {
        Heisenberg([-self.0[0], -self.0[1], -self.0[2]])
    }
    fn exp(xi: &[f64; 3]) -> Self {
        Heisenberg(*xi)
    }
    fn log(&self) -> [f64; 3] {
        self.0
    }
    /// `Ad_g ξ = ξ + [log g, ξ] = (a, b, c + x b − y a)`.
    fn adjoint(&self, xi: &[f64; 3]) -> [f64; 3] {
        let [x, y, _] = self.0;
        [xi[0], xi[1], xi[2] + x * xi[1] - y * xi[0]]
    }
    /// `[(a, b, c), (a′, b′, c′)] = (0, 0, a b′ − b a′)`.
    fn bracket(u: &[f64; 3], v: &[f64; 3]) -> [f64; 3] {
        [0.0, 0.0, u[0] * v[1] - u[1] * v[0]]
    }
}
