//! Benchmarks of the exact core: the Jacobi check and H² on families of growing dimension.
//!
//! `cargo bench -p lie-core --bench core` runs the criterion groups, then prints the fitted
//! scaling exponent of each operation in the dimension (time ∝ dim^k, least squares on log-log).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use lie_core::{families, Algebra};

mod common;
use common::{fit_exponent, median_time};

type Family = (&'static str, fn(usize) -> Algebra);

const FAMILIES: [Family; 5] = [
    ("so", families::so),
    ("gl", families::gl),
    ("upper_triangular", families::upper_triangular),
    ("se", families::se),
    ("heisenberg", families::heisenberg),
];

fn jacobi_sizes(name: &str) -> Vec<usize> {
    match name {
        "so" => vec![8, 12, 16, 23],
        "gl" => vec![6, 9, 12, 16],
        "upper_triangular" => vec![8, 12, 16, 21],
        "heisenberg" => vec![16, 32, 64, 125],
        _ => vec![8, 12, 16, 22],
    }
}

fn h2_sizes(name: &str) -> Vec<usize> {
    match name {
        "so" => vec![4, 5, 6, 8],
        "gl" => vec![3, 4, 5],
        "upper_triangular" => vec![4, 5, 6, 7],
        "heisenberg" => vec![3, 5, 8, 12],
        _ => vec![3, 4, 5, 7],
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("jacobi");
    g.sample_size(10);
    for (name, f) in FAMILIES {
        for n in jacobi_sizes(name) {
            let alg = f(n);
            g.bench_with_input(BenchmarkId::new(name, alg.dim()), &alg, |b, a| {
                b.iter(|| black_box(a.check_jacobi()))
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("h2");
    g.sample_size(10);
    for (name, f) in FAMILIES {
        for n in h2_sizes(name) {
            let alg = f(n);
            g.bench_with_input(BenchmarkId::new(name, alg.dim()), &alg, |b, a| {
                b.iter(|| black_box(a.second_cohomology()))
            });
        }
    }
    g.finish();
}

fn scaling() {
    println!("\nscaling (median wall time; exponent k of time ∝ dim^k):");
    for (op, sizes) in [
        ("jacobi", jacobi_sizes as fn(&str) -> Vec<usize>),
        ("h2", h2_sizes),
    ] {
        for (name, f) in FAMILIES {
            let mut pts = Vec::new();
            let mut cells = Vec::new();
            for n in sizes(name) {
                let alg = f(n);
                let t = if op == "jacobi" {
                    median_time(|| {
                        black_box(alg.check_jacobi());
                    })
                } else {
                    median_time(|| {
                        black_box(alg.second_cohomology());
                    })
                };
                pts.push((alg.dim() as f64, t));
                cells.push(format!("dim {} {:.3} ms", alg.dim(), t * 1e3));
            }
            println!(
                "  {op:<6} {name:<17} k = {:.2}   [{}]",
                fit_exponent(&pts),
                cells.join(", ")
            );
        }
    }
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
    c.final_summary();
    scaling();
}
