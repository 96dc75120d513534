//! The vector-field trait that integrators take and the macros implement for declared systems.

/// A vector field on ℝᴺ with its Jacobian, as the macros generate for a declared system.
pub trait VectorField<const N: usize> {
    /// The right-hand side `f(μ)` of `μ̇ = f(μ)`.
    fn rhs(&self, mu: &[f64; N]) -> [f64; N];
    /// The Jacobian `∂f_i/∂μ_k`, row `i`, column `k`.
    fn jacobian(&self, mu: &[f64; N]) -> [[f64; N]; N];
}
