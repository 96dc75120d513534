//! Benchmarks of the graded searches on the simple algebras in their root-vector bases: the Jacobi
//! check, H² (block by block, the acyclic blocks of the Cartan subalgebra left out), and the
//! Casimir search (the monomials of weight 0 only), at the sizes of the performance goals; and the
//! Casimirs of so(8) in its own basis `L_ij`, which only the grading modulo 2 splits.
//!
//! `cargo bench -p lie-core --bench simple`; then a table of median wall times.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use lie_core::chevalley::{simple, CartanType};
use lie_core::{PoissonTensor, Sign};

#[allow(dead_code)] // fit_exponent is for the scaling benchmarks
mod common;
use common::median_time;

const TYPES: [(&str, CartanType); 6] = [
    ("G2", CartanType::G(2)),
    ("D4", CartanType::D(4)),
    ("F4", CartanType::F(4)),
    ("E6", CartanType::E(6)),
    ("E7", CartanType::E(7)),
    ("E8", CartanType::E(8)),
];

/// The Casimir searches of the goals: E8 at degree 2, G2 at degree 6 (its generator of degree
/// 6), so(8) = D4 at degree 4 (the Pfaffian and the quartic).
const CASIMIRS: [(&str, CartanType, u32); 4] = [
    ("E8", CartanType::E(8), 2),
    ("G2", CartanType::G(2), 6),
    ("D4", CartanType::D(4), 4),
    ("F4", CartanType::F(4), 2),
];

fn tensor(kind: CartanType) -> PoissonTensor {
    let g = simple(kind).expect("an existing type");
    let dual = (0..g.dim()).map(|i| format!("m{i}")).collect();
    PoissonTensor::lie_poisson(&g, Sign::Minus, dual).expect("one name per element")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("simple");
    g.sample_size(10);
    for (name, kind) in TYPES {
        let alg = simple(kind).expect("an existing type");
        g.bench_with_input(BenchmarkId::new("jacobi", name), &alg, |b, a| {
            b.iter(|| black_box(a.check_jacobi()))
        });
        g.bench_with_input(BenchmarkId::new("h2", name), &alg, |b, a| {
            b.iter(|| black_box(a.second_cohomology()))
        });
        g.bench_with_input(BenchmarkId::new("killing", name), &alg, |b, a| {
            b.iter(|| black_box(a.killing_form()))
        });
    }
    for (name, kind, d) in CASIMIRS {
        let t = tensor(kind);
        g.bench_with_input(
            BenchmarkId::new(format!("casimirs_d{d}"), name),
            &t,
            |b, t| b.iter(|| black_box(t.casimirs(d).expect("within the limits"))),
        );
    }
    // so(8) in its own basis L_ij: no diagonal element, graded modulo 2 only.
    let so8 = so8_tensor();
    g.bench_function(BenchmarkId::new("casimirs_d4", "so8 L_ij"), |b| {
        b.iter(|| black_box(so8.casimirs(4).expect("within the limits")))
    });
    g.finish();
}

fn so8_tensor() -> PoissonTensor {
    let g = lie_core::families::so(8);
    let dual = (0..g.dim()).map(|i| format!("m{i}")).collect();
    PoissonTensor::lie_poisson(&g, Sign::Minus, dual).expect("one name per element")
}

fn table() {
    println!("\nmedian wall time (ms):");
    println!(
        "  {:<4} {:>5} {:>10} {:>10} {:>10}",
        "type", "dim", "jacobi", "h2", "killing"
    );
    for (name, kind) in TYPES {
        let alg = simple(kind).expect("an existing type");
        let j = median_time(|| {
            black_box(alg.check_jacobi());
        });
        let h = median_time(|| {
            black_box(alg.second_cohomology());
        });
        let k = median_time(|| {
            black_box(alg.killing_form());
        });
        println!(
            "  {name:<4} {:>5} {:>10.3} {:>10.3} {:>10.3}",
            alg.dim(),
            j * 1e3,
            h * 1e3,
            k * 1e3
        );
    }
    for (name, kind, d) in CASIMIRS {
        let t = tensor(kind);
        let mut found = 0;
        let s = median_time(|| {
            found = black_box(t.casimirs(d).expect("within the limits")).len();
        });
        println!(
            "  casimirs {name} degree ≤ {d}: {:.3} ms ({found} Casimirs)",
            s * 1e3
        );
    }
    let t = so8_tensor();
    let mut found = 0;
    let s = median_time(|| {
        found = black_box(t.casimirs(4).expect("within the limits")).len();
    });
    println!(
        "  casimirs so(8) in L_ij degree ≤ 4: {:.3} ms ({found} Casimirs)",
        s * 1e3
    );
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
    c.final_summary();
    table();
}
