//! One algebra of the exact peer comparison (`benches/peers/exact_peers.py`): this toolkit's
//! answers and best wall times (of at least three runs after loading, and as many as fit in a
//! second) for the Jacobi check, H², the degree-2 Casimir search, the Killing form and, with
//! `--derive`, the equations of a generic quadratic
//! Hamiltonian, as one JSON document. Polynomials are term lists `[coefficient, [[variable,
//! exponent], …]]` with variables numbered from 0, so the peers compare them exactly.
//!
//! Run with `cargo run --release --example peer_exact -- FILE.lie ALGEBRA [--derive | --derive-time]`
//! (`--derive-time` times the derivation without printing the equations).

use std::time::Instant;

use lie::{Equations, Hamiltonian, Monomial, PoissonTensor, Polynomial, Rational, Sign};

/// H = Σ_{i ≤ j} (i + 2j + 1)/(i + 1) μ_i μ_j: every coefficient non-zero.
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

/// The best wall time of `f` over at least `runs` runs and as many more as fit in a second in
/// all (the peers' rule: `benches/peers/exact_peers.py` repeats theirs while they total under a
/// second), and its value.
fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut total = 0.0;
    let mut out = None;
    let mut done = 0;
    while done < runs || total < 1.0 {
        let t = Instant::now();
        let v = f();
        let d = t.elapsed().as_secs_f64();
        best = best.min(d);
        total += d;
        done += 1;
        out = Some(v);
    }
    (best, out.expect("ran at least once"))
}

fn terms(p: &Polynomial) -> String {
    let t: Vec<String> = p
        .terms()
        .map(|(m, c)| {
            let f: Vec<String> = m
                .factors()
                .iter()
                .map(|(v, e)| format!("[{v}, {e}]"))
                .collect();
            format!("[\"{c}\", [{}]]", f.join(", "))
        })
        .collect();
    format!("[{}]", t.join(", "))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(file), Some(name)) = (args.first(), args.get(1)) else {
        eprintln!("usage: peer_exact FILE.lie ALGEBRA [--derive]");
        std::process::exit(2);
    };
    let derive = args.iter().any(|a| a == "--derive");
    let derive_time = args.iter().any(|a| a == "--derive-time");
    let text = std::fs::read_to_string(file).expect("a readable spec file");
    let model = lie::spec_file::load(&text).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let alg = model.algebra(name).expect("the algebra").algebra.clone();
    let n = alg.dim();
    let dual: Vec<String> = (0..n).map(|i| format!("mu{i}")).collect();
    let t = PoissonTensor::lie_poisson(&alg, Sign::Minus, dual).expect("one name per element");
    let runs = 3;
    let (t_jacobi, fails) = best_of(runs, || alg.check_jacobi());
    let (t_h2, h2) = best_of(runs, || alg.second_cohomology());
    let (t_cas, cas) = best_of(runs, || t.casimirs(2).expect("within the limits"));
    let (t_killing, killing) = best_of(runs, || alg.killing_form());
    let killing: Vec<String> = (0..n)
        .map(|i| {
            let row: Vec<String> = killing.row(i).iter().map(|c| format!("\"{c}\"")).collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    let consts: Vec<String> = alg
        .nonzero_brackets()
        .flat_map(|(i, j, v)| {
            v.iter()
                .map(move |(k, c)| format!("[{i}, {j}, {k}, \"{c}\"]"))
                .collect::<Vec<_>>()
        })
        .collect();
    let casimirs: Vec<String> = cas.iter().map(terms).collect();
    let mut out = format!(
        "{{\"algebra\": \"{name}\", \"dim\": {n}, \"structure_constants\": [{}], \"jacobi_ok\": {}, \"semisimple\": {}, \"h2\": {}, \"cocycles\": {}, \"coboundaries\": {}, \"casimirs\": [{}], \"killing\": [{}], \"seconds\": {{\"jacobi\": {t_jacobi:e}, \"h2\": {t_h2:e}, \"casimirs\": {t_cas:e}, \"killing\": {t_killing:e}",
        consts.join(", "),
        fails.is_empty(),
        alg.is_semisimple(),
        h2.dim(),
        h2.dim_cocycles,
        h2.dim_coboundaries,
        casimirs.join(", "),
        killing.join(", "),
    );
    if derive {
        let h = Hamiltonian::Polynomial(generic_quadratic(n));
        let (t_derive, eq) = best_of(runs, || Equations::derive(&t, &h));
        let rhs: Vec<String> = (0..n).map(|i| terms(&eq.rhs(i))).collect();
        out.push_str(&format!(
            ", \"derive\": {t_derive:e}}}, \"equations\": [{}]}}",
            rhs.join(", ")
        ));
    } else if derive_time {
        let h = Hamiltonian::Polynomial(generic_quadratic(n));
        let (t_derive, _) = best_of(runs, || Equations::derive(&t, &h));
        out.push_str(&format!(", \"derive\": {t_derive:e}}}}}"));
    } else {
        out.push_str("}}");
    }
    println!("{out}");
}
