//! The panel method on polygons sampled from an ellipse, by the number of panels; a square at the
//! default resolution (graded panels, two solves, Richardson); and the conformal-map formula for
//! a Joukowski airfoil.
//!
//! `cargo bench -p lie-bodies --bench bodies` runs the criterion group, then prints the fitted
//! exponent of time ∝ N^k.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use lie_bodies::{panel_solution, Shape};

#[path = "../../lie-core/benches/common/mod.rs"]
mod common;
use common::{fit_exponent, median_time};

fn ellipse(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|j| {
            let t = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
            [t.cos(), 0.5 * t.sin()]
        })
        .collect()
}

fn main() {
    let sizes = [125, 250, 500, 1000];
    let mut c = Criterion::default().configure_from_args();
    let mut g = c.benchmark_group("panels");
    g.sample_size(10);
    for n in sizes {
        let p = ellipse(n);
        g.bench_with_input(BenchmarkId::new("ellipse", n), &p, |b, p| {
            b.iter(|| black_box(panel_solution(p, 1.0)))
        });
    }
    g.finish();
    // The unit square at the default resolution: 400 graded panels and 200 for the error
    // estimate, combined by Richardson (within 1e-4 of the converged tensor, tests/bodies.rs).
    let square = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]];
    c.bench_function("square_default_resolution", |b| {
        b.iter(|| black_box(Shape::Polygon(square.to_vec()).masses(1.0, 1.0)))
    });
    c.bench_function("joukowski_conformal_map", |b| {
        b.iter(|| {
            black_box(
                Shape::Joukowski {
                    epsilon: 0.1,
                    delta: 0.05,
                }
                .masses(1.0, 1.0),
            )
        })
    });
    c.final_summary();
    let mut pts = Vec::new();
    let mut cells = Vec::new();
    for n in sizes {
        let p = ellipse(n);
        let t = median_time(|| {
            black_box(panel_solution(&p, 1.0));
        });
        pts.push((n as f64, t));
        cells.push(format!("N {n} {:.1} ms", t * 1e3));
    }
    println!(
        "\npanel method: time ∝ N^{:.2}   [{}]",
        fit_exponent(&pts),
        cells.join(", ")
    );
}
