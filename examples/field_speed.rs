//! RK4 two ways: the code the `spec!` macro generates, and the field compiled at run time from the
//! same spec text (the path of `lie simulate`), for the free rigid body, H = m1²/2a + m2²/2b +
//! m3²/2c (its moments in denominators), and a 12-dimensional system, a chain of four rigid bodies
//! on so(3)⁴ coupled by J mᵢ·mᵢ₊₁ (a classical anisotropic spin chain). Prints one JSON line per
//! system and way: the best wall time of five runs of the steps and the final state.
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
    algebra Chain = so(3) + so(3) + so(3) + so(3) {
        basis e1, e2, e3, f1, f2, f3, g1, g2, g3, k1, k2, k3;
        dual a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
    }
    system Spins on Chain {
        hamiltonian 1/2*(a1^2 + b1^2 + c1^2 + d1^2) + 1/4*(a2^2 + b2^2 + c2^2 + d2^2)
            + 1/6*(a3^2 + b3^2 + c3^2 + d3^2)
            + J*(a1*b1 + a2*b2 + a3*b3 + b1*c1 + b2*c2 + b3*c3 + c1*d1 + c2*d2 + c3*d3);
    }
}

/// The same systems as a spec file's text.
const SPEC: &str = "algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }
system Body on So3 { hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c; }
algebra Chain = so(3) + so(3) + so(3) + so(3) {
    basis e1, e2, e3, f1, f2, f3, g1, g2, g3, k1, k2, k3;
    dual a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
}
system Spins on Chain {
    hamiltonian 1/2*(a1^2 + b1^2 + c1^2 + d1^2) + 1/4*(a2^2 + b2^2 + c2^2 + d2^2)
        + 1/6*(a3^2 + b3^2 + c3^2 + d3^2)
        + J*(a1*b1 + a2*b2 + a3*b3 + b1*c1 + b2*c2 + b3*c3 + c1*d1 + c2*d2 + c3*d3);
}";

/// The chain's start: the first body turning about all three axes, the others each about one.
const CHAIN_MU0: [f64; 12] = [0.3, 1.0, 0.2, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];

/// The best of five runs of `steps` RK4 steps of 10⁻³ from `y0`, and the final state.
fn time<const N: usize, F: VectorField<N>>(f: &F, y0: [f64; N], steps: usize) -> (f64, [f64; N]) {
    let mut best = f64::INFINITY;
    let mut y = y0;
    for _ in 0..5 {
        let start = Instant::now();
        y = y0;
        for _ in 0..steps {
            y = rk4_step(black_box(f), &y, 1e-3);
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    (best, y)
}

/// The field of the system `name` of [`SPEC`], compiled at run time.
fn compiled<const N: usize>(name: &str, params: &[f64]) -> lie::field::CompiledField<N> {
    let model = lie::spec_file::load(SPEC).expect("the spec is valid");
    let system = model
        .systems
        .iter()
        .find(|s| s.name == name)
        .expect("declared");
    lie::field::CompiledField::<N>::new(&system.equations(), params, None)
        .expect("the field compiles")
}

fn print<const N: usize>(system: &str, way: &str, steps: usize, (seconds, y): (f64, [f64; N])) {
    let state: Vec<String> = y.iter().map(|v| v.to_string()).collect();
    println!(
        "{{\"system\": \"{system}\", \"way\": \"{way}\", \"steps\": {steps}, \"seconds\": {seconds:e}, \"final\": [{}]}}",
        state.join(", ")
    );
}

fn main() {
    let steps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let body = Body::new(1.0, 2.0, 3.0).expect("non-zero moments");
    let body_compiled = compiled::<3>("Body", &[1.0, 2.0, 3.0]);
    let start = [0.3, 1.0, 0.2];
    print("Body", "generated", steps, time(&body, start, steps));
    print(
        "Body",
        "compiled",
        steps,
        time(&body_compiled, start, steps),
    );
    let chain = Spins::new(0.5);
    let chain_compiled = compiled::<12>("Spins", &[0.5]);
    print("Spins", "generated", steps, time(&chain, CHAIN_MU0, steps));
    print(
        "Spins",
        "compiled",
        steps,
        time(&chain_compiled, CHAIN_MU0, steps),
    );
}
