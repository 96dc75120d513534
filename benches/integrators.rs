//! Steps per second of the integrators on the circulation system (the macro's generated `rhs`),
//! against the arithmetic lower bound of one step.
//!
//! `cargo bench --bench integrators` runs the criterion group, then prints a table: time per step,
//! steps per second, the floating-point operations of one step (counted from the generated code),
//! and the time those operations need at 2 scalar double operations per cycle at the clock read
//! from /proc/cpuinfo.

use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use lie::integrate::{dopri_step, midpoint_step, rk4_step, CirculationSplitting};

lie::spec! {
    algebra Se2 {
        basis Omega, Vx, Vy;
        dual Pi, Px, Py;
        [Omega, Vx] = Vy;
        [Omega, Vy] = -Vx;
    }
    system Circulation on Se2 {
        magnetic (Vx, Vy) = Gamma;
        hamiltonian kinetic;
    }
}

/// Operations of the generated rhs: the gradient M⁻¹μ (3 × (3 mul + 2 add)) and the three
/// components (2 mul + 1 add each, one negation): 15 + 10.
const RHS_FLOPS: f64 = 25.0;

fn clock_ghz() -> f64 {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("cpu MHz"))
                .and_then(|l| l.split(':').nth(1))
                .and_then(|v| v.trim().parse::<f64>().ok())
        })
        .map_or(2.0, |mhz| mhz / 1000.0)
}

fn per_step(mut step: impl FnMut(&[f64; 3]) -> [f64; 3], n: usize) -> f64 {
    let mut y = [0.142353, 2.356194, 0.0];
    let t = Instant::now();
    for _ in 0..n {
        y = step(black_box(&y));
    }
    black_box(y);
    t.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn main() {
    let m = lie::body::Ellipse::neutrally_buoyant(1.0, 0.5, 1.0).mass_matrix();
    let body = Circulation::new(1.0, m).expect("positive definite");
    let split = CirculationSplitting {
        inertia: m[0][0],
        m1: m[1][1],
        m2: m[2][2],
        gamma: 1.0,
    };
    let h = 0.01;
    let mu = [0.142353, 2.356194, 0.0];

    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("circulation_step");
    g.bench_function("rk4", |b| b.iter(|| rk4_step(&body, black_box(&mu), h)));
    g.bench_function("dopri5", |b| {
        b.iter(|| dopri_step(&body, black_box(&mu), h))
    });
    g.bench_function("midpoint", |b| {
        b.iter(|| midpoint_step(&body, black_box(&mu), h, 1e-15).expect("converges"))
    });
    g.bench_function("splitting", |b| b.iter(|| split.step(black_box(&mu), h)));
    g.finish();
    c.final_summary();

    let ghz = clock_ghz();
    let n = 2_000_000;
    // Flops per step: RK4 = 4 rhs + 3 stage updates (3 × 2) + the combination (3 × 6);
    // DOPRI5 = 6 rhs + the stage sums (Σ_s 2s per component) + solution and error (2 × 3 × 12).
    let rk4_flops = 4.0 * RHS_FLOPS + 18.0 + 18.0;
    let dopri_flops = 6.0 * RHS_FLOPS + 3.0 * (2.0 * (1 + 2 + 3 + 4 + 5 + 6) as f64) + 72.0;
    let rows = [
        (
            "rk4",
            per_step(|y| rk4_step(&body, y, h), n),
            Some(rk4_flops),
        ),
        (
            "dopri5",
            per_step(|y| dopri_step(&body, y, h).0, n),
            Some(dopri_flops),
        ),
        (
            "midpoint",
            per_step(
                |y| midpoint_step(&body, y, h, 1e-15).expect("converges"),
                n / 4,
            ),
            None,
        ),
        ("splitting", per_step(|y| split.step(y, h), n), None),
    ];
    println!("\ncirculation system, one step (dependent chain of {n} steps), clock {ghz:.2} GHz:");
    println!(
        "  {:<10} {:>10} {:>14} {:>10} {:>16} {:>8}",
        "method", "ns/step", "steps/s", "flops", "bound ns (2/cyc)", "ratio"
    );
    for (name, ns, flops) in rows {
        match flops {
            Some(f) => {
                let bound = f / (2.0 * ghz);
                println!(
                    "  {name:<10} {ns:>10.1} {:>14.3e} {f:>10.0} {bound:>16.1} {:>8.2}",
                    1e9 / ns,
                    ns / bound
                );
            }
            None => println!(
                "  {name:<10} {ns:>10.1} {:>14.3e} {:>10} {:>16} {:>8}",
                1e9 / ns,
                "-",
                "-",
                "-"
            ),
        }
    }
}
