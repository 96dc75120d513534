/// The right-hand side of the equations of motion of `RigidBody`.
///
/// `mu` = [m1, m2, m3]
#[allow(unused_variables, clippy::all)]
pub fn rigid_body_rhs(mu: &[f64; 3], params: &[f64; 0]) -> [f64; 3] {
    [
        -(1.0 / 6.0) * mu[1] * mu[2],
        (2.0 / 3.0) * mu[0] * mu[2],
        -(1.0 / 2.0) * mu[0] * mu[1],
    ]
}
