/// The right-hand side of the equations of motion of `Circulation`.
///
/// `mu` = [Pi, Px, Py]
/// `params` = [Gamma]
/// `grad` = [Omega, Vx, Vy] = ∂H/∂mu
#[allow(unused_variables, clippy::all)]
pub fn circulation_rhs(mu: &[f64; 3], grad: &[f64; 3], params: &[f64; 1]) -> [f64; 3] {
    [
        mu[1] * grad[2] - mu[2] * grad[1],
        mu[2] * grad[0] - params[0] * grad[2],
        -mu[1] * grad[0] + params[0] * grad[1],
    ]
}
