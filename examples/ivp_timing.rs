//! Time to integrate the circulation system to t = 60 with the adaptive Dormand–Prince method at
//! a given tolerance, for the comparison with SciPy (`benches/peers/scipy_ivp.py`). Prints one
//! JSON line: the tolerance, the best wall time of several runs, the steps, and the final state.
//!
//! Run with `cargo run --release --example ivp_timing -- 1e-10`.

#[path = "common/instances.rs"]
mod instances;

use lie::integrate::{dopri, DopriOptions};

fn main() {
    let tol: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1e-10);
    let m = lie::body::Ellipse::neutrally_buoyant(1.0, 0.5, 1.0).mass_matrix();
    let body = instances::Circulation::new(1.0, m).expect("positive definite");
    let mu0 = [0.142353, 2.356194, 0.0];
    let opts = DopriOptions {
        atol: tol,
        rtol: tol,
        h_init: 1e-3,
        ..DopriOptions::default()
    };
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..20 {
        let t = std::time::Instant::now();
        let r = dopri(&body, &mu0, 0.0, &[60.0], &opts).expect("integrates");
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(r);
    }
    let r = last.expect("ran");
    let y = r.states[0];
    println!(
        "{{\"tol\": {tol:e}, \"seconds\": {best:e}, \"accepted\": {}, \"rejected\": {}, \"final\": [{}, {}, {}]}}",
        r.accepted, r.rejected, y[0], y[1], y[2]
    );
}
