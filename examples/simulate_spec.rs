//! A system of a spec file simulated from Rust with its path: Kirchhoff's equations for an
//! ellipsoid in an ideal fluid, the momentum by the implicit midpoint rule and the body's pose on
//! SE(3) by the rule's own group step (the Cayley map of the midpoint velocity), so the rotation
//! stays a rotation to round-off. The momentum in space is the check: `R P` is kept to round-off,
//! `R M + x × R P` to the method's order (2; 4 with RKMK4: give `rk4`).
//!
//! `cargo run --release --example simulate_spec [DT] [rk4]`

use lie::dynamics::simulate::{Method, Simulation};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/kirchhoff.lie"
    ))?;
    let model = lie::spec_file::load(&text)?;
    let body = model.system("Ellipsoid").ok_or("no system Ellipsoid")?;
    let mut run = Simulation::new(
        body.name.clone(),
        body.tensor.clone(),
        body.hamiltonian.clone(),
    );
    run.params = ["I1", "I2", "I3", "m1", "m2", "m3"]
        .iter()
        .zip([1.0, 2.0, 3.0, 1.0, 2.0, 3.0])
        .map(|(n, v)| (n.to_string(), v))
        .collect();
    run.mu0 = vec![1.0, 0.5, 0.2, 1.0, 0.3, 2.0];
    run.t_end = 20.0;
    run.dt = std::env::args().nth(1).map_or(0.01, |a| a.parse().unwrap());
    run.every = 200;
    run.method = if std::env::args().nth(2).is_some() {
        Method::Rk4
    } else {
        Method::Midpoint
    };
    let (trajectory, warnings) = run.run()?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let apply = |r: &[[f64; 3]; 3], v: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|k| r[i][k] * v[k]).sum())
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    println!("    t        x          y          z      |RRᵀ − I|   |Δ(R P)|  |Δ(R M + x × R P)|");
    let (mut p0, mut l0) = ([0.0; 3], [0.0; 3]);
    for (k, s) in trajectory.samples.iter().enumerate() {
        let g = s.pose3.ok_or("a system on se(3) has a pose")?;
        let p = apply(&g.r, [s.mu[3], s.mu[4], s.mu[5]]);
        let rm = apply(&g.r, [s.mu[0], s.mu[1], s.mu[2]]);
        let xp = cross(g.x, p);
        let l: [f64; 3] = std::array::from_fn(|i| rm[i] + xp[i]);
        if k == 0 {
            (p0, l0) = (p, l);
        }
        let dist =
            |a: [f64; 3], b: [f64; 3]| (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
        let mut orth = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|m| g.r[i][m] * g.r[j][m]).sum();
                orth = orth.max((d - f64::from(u8::from(i == j))).abs());
            }
        }
        println!(
            "{:6.2} {:10.5} {:10.5} {:10.5}   {orth:9.1e}  {:9.1e}  {:9.1e}",
            s.t,
            g.x[0],
            g.x[1],
            g.x[2],
            dist(p, p0),
            dist(l, l0)
        );
    }
    Ok(())
}
