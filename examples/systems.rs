//! The six instances declared with `lie::spec!`, their exact equations and a short numeric run of
//! the generated right-hand sides.
//!
//! Run with `cargo run --release --example systems`.

#[path = "common/instances.rs"]
mod instances;

use instances::*;

fn main() {
    println!(
        "{}",
        Circulation::equations().render("Circulation", lie::render::Format::Text)
    );
    println!(
        "{}",
        RigidBody::equations().render("RigidBody", lie::render::Format::Text)
    );
    println!(
        "{}",
        Kirchhoff::equations().render("Kirchhoff", lie::render::Format::Text)
    );
    println!(
        "{}",
        Charged::equations().render("Charged", lie::render::Format::Text)
    );
    println!(
        "{}",
        OscGeodesic::equations().render("OscGeodesic", lie::render::Format::Text)
    );

    // An elliptic cylinder (illustrative masses) with circulation Γ = 1, explicit Euler steps of
    // the generated right-hand side: the Casimir 2ΠΓ + Px² + Py² barely moves.
    let body = Circulation::new(1.0, [[0.6, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.5]])
        .expect("positive definite");
    let mut mu = [0.1, 1.0, 0.0];
    let casimir = |m: &[f64; 3]| 2.0 * m[0] * body.Gamma + m[1] * m[1] + m[2] * m[2];
    let (c0, h0) = (casimir(&mu), body.energy(&mu));
    let dt = 1e-4;
    for _ in 0..10_000 {
        let f = body.rhs(&mu);
        for i in 0..3 {
            mu[i] += dt * f[i];
        }
    }
    println!(
        "circulation, 10000 Euler steps of dt = 1e-4: mu = {:.6?}, Casimir drift {:.2e}, energy drift {:.2e}",
        mu,
        casimir(&mu) - c0,
        body.energy(&mu) - h0
    );
    println!(
        "se(2) bracket [Omega, Vx] = {:?}",
        Se2.bracket(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0])
    );
    println!(
        "dim osc = {}, dim se(3) = {}, dim h3 = {}",
        Osc::DIM,
        Se3::DIM,
        H3::DIM
    );
}
