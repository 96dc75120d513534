//! RK4 of the free rigid body, H = m1²/2a + m2²/2b + m3²/2c (its moments in denominators), two
//! ways: the code the `spec!` macro generates, and the field compiled at run time from the same
//! spec text (the path of `lie simulate`). Prints one JSON line per way: the best wall time of
//! five runs of the steps and the final state.
//!
//! Run with `cargo run --release --example field_speed -- 1000000`.

use std::hint::black_box;
use std::time::Instant;

use lie::integrate::rk4_step;
use lie::VectorField;

lie::spec! {
    algebra So3 {
        basis e1, e2, e3;
        dual m1, m2, m3;
        [e1, e2] = e3;
        [e2, e3] = e1;
        [e3, e1] = e2;
    }
    system Body on So3 {
        hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c;
    }
}

/// The same system as a spec file's text.
const SPEC: &str = "algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }
system Body on So3 { hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c; }";

/// The best of five runs of `steps` RK4 steps of `dt` from (0.3, 1, 0.2), and the final state.
fn time<F: VectorField<3>>(f: &F, steps: usize) -> (f64, [f64; 3]) {
    let mut best = f64::INFINITY;
    let mut y = [0.0; 3];
    for _ in 0..5 {
        let start = Instant::now();
        y = [0.3, 1.0, 0.2];
        for _ in 0..steps {
            y = rk4_step(black_box(f), &y, 1e-3);
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    (best, y)
}

fn main() {
    let steps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let params = [1.0, 2.0, 3.0];
    let generated = Body::new(params[0], params[1], params[2]).expect("non-zero moments");
    let model = lie::spec_file::load(SPEC).expect("the spec is valid");
    let system = model
        .systems
        .iter()
        .find(|s| s.name == "Body")
        .expect("declared");
    let compiled = lie::field::CompiledField::<3>::new(&system.equations(), &params, None)
        .expect("the field compiles");
    for (way, (seconds, y)) in [
        ("generated", time(&generated, steps)),
        ("compiled", time(&compiled, steps)),
    ] {
        println!(
            "{{\"way\": \"{way}\", \"steps\": {steps}, \"seconds\": {seconds:e}, \"final\": [{}, {}, {}]}}",
            y[0], y[1], y[2]
        );
    }
}
