//! Benchmarks of the Poisson layer: deriving the equations of a generic quadratic Hamiltonian on
//! so(n), gl(n) and se(n), and Casimir searches up to degree 3.
//!
//! `cargo bench -p lie-core --bench poisson` runs the criterion groups, then prints the fitted
//! scaling exponent of the derivation in the dimension.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use lie_core::{
    families, Algebra, Equations, Hamiltonian, Monomial, PoissonTensor, Polynomial, Rational, Sign,
};

mod common;
use common::{fit_exponent, median_time};

type Family = (&'static str, fn(usize) -> Algebra);

const FAMILIES: [Family; 3] = [
    ("so", families::so),
    ("gl", families::gl),
    ("se", families::se),
];

fn sizes(name: &str) -> Vec<usize> {
    match name {
        "so" => vec![6, 8, 10, 12, 15],
        "gl" => vec![4, 6, 8, 10],
        "upper" => vec![5, 7, 9, 13],
        "heisenberg" => vec![8, 16, 32, 49],
        _ => vec![5, 7, 9, 11, 13],
    }
}

/// A quadratic Hamiltonian with every coefficient non-zero and distinct:
/// H = Σ_{i ≤ j} (i + 2j + 1)/(i + 1) μ_i μ_j.
fn generic_quadratic(n: usize) -> Polynomial {
    Polynomial::from_terms((0..n).flat_map(|i| {
        (i..n).map(move |j| {
            (
                Monomial::from_pairs([(i, 1), (j, 1)]),
                Rational::new((i + 2 * j + 1) as i64, (i + 1) as i64).expect("non-zero"),
            )
        })
    }))
}

fn tensor(a: &Algebra) -> PoissonTensor {
    let dual = (0..a.dim()).map(|i| format!("mu{i}")).collect();
    PoissonTensor::lie_poisson(a, Sign::Minus, dual).expect("one dual name per basis element")
}

fn derive(t: &PoissonTensor, h: &Hamiltonian) -> Equations {
    Equations::derive(t, h)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("derive_quadratic");
    g.sample_size(10);
    for (name, f) in FAMILIES {
        for n in sizes(name) {
            let a = f(n);
            let t = tensor(&a);
            let h = Hamiltonian::Polynomial(generic_quadratic(a.dim()));
            g.bench_with_input(BenchmarkId::new(name, a.dim()), &(t, h), |b, (t, h)| {
                b.iter(|| black_box(derive(t, h)))
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("casimirs_degree3");
    g.sample_size(10);
    let cases: [(&str, Algebra); 6] = [
        ("so3", families::so3()),
        ("sl2", families::sl2()),
        ("se3", families::se3()),
        ("gl3", families::gl(3)),
        ("h9", families::heisenberg(4)),
        ("so5", families::so(5)),
    ];
    for (name, a) in cases {
        let t = tensor(&a);
        g.bench_with_input(BenchmarkId::new(name, a.dim()), &t, |b, t| {
            b.iter(|| black_box(t.casimirs(3).expect("small enough")))
        });
    }
    g.finish();
}

fn scaling() {
    println!("\nscaling of the derivation (median wall time; exponent k of time ∝ dim^k):");
    for (name, f) in FAMILIES {
        let mut pts = Vec::new();
        let mut cells = Vec::new();
        for n in sizes(name) {
            let a = f(n);
            let t = tensor(&a);
            let h = Hamiltonian::Polynomial(generic_quadratic(a.dim()));
            let s = median_time(|| {
                black_box(derive(&t, &h));
            });
            pts.push((a.dim() as f64, s));
            cells.push(format!("dim {} {:.2} ms", a.dim(), s * 1e3));
        }
        println!(
            "  derive {name:<3} k = {:.2}   [{}]",
            fit_exponent(&pts),
            cells.join(", ")
        );
    }
}

fn casimir_sizes(name: &str) -> Vec<usize> {
    match name {
        "so" => vec![3, 4, 5, 6, 7],
        "gl" => vec![2, 3, 4, 5],
        "upper" => vec![3, 4, 5, 6],
        "heisenberg" => vec![2, 4, 6, 10],
        _ => vec![2, 3, 4, 5, 6],
    }
}

fn casimir_scaling() {
    println!("\nscaling of the degree-2 Casimir search (exponent k of time ∝ dim^k):");
    for (name, f) in FAMILIES {
        let mut pts = Vec::new();
        let mut cells = Vec::new();
        for n in casimir_sizes(name) {
            let a = f(n);
            let t = tensor(&a);
            let s = median_time(|| {
                black_box(t.casimirs(2).expect("small enough"));
            });
            pts.push((a.dim() as f64, s));
            cells.push(format!("dim {} {:.2} ms", a.dim(), s * 1e3));
        }
        println!(
            "  casimirs {name:<10} k = {:.2}   [{}]",
            fit_exponent(&pts),
            cells.join(", ")
        );
    }
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
    c.final_summary();
    scaling();
    casimir_scaling();
}
