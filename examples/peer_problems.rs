//! One problem of the peer comparison (`benches/peers/sympy_compare.py`): a family member, a
//! generic quadratic Hamiltonian on it, and this toolkit's answers and times for the derivation of
//! the equations, the Jacobi check and the degree-2 Casimir search, as one JSON line.
//!
//! Run with `cargo run --release --example peer_problems -- so 6`.

use std::time::Instant;

use lie::render::{render_polynomial, Style};
use lie::{families, Equations, Hamiltonian, Monomial, PoissonTensor, Polynomial, Rational, Sign};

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

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..runs {
        let t = Instant::now();
        let v = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(v);
    }
    (best, out.expect("ran at least once"))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let family = args.first().map(String::as_str).unwrap_or("so");
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(4);
    let alg = match family {
        "so" => families::so(n),
        "gl" => families::gl(n),
        "se" => families::se(n),
        "heisenberg" => families::heisenberg(n),
        "upper" => families::upper_triangular(n),
        other => {
            eprintln!("unknown family `{other}`; use so, gl, se, heisenberg or upper");
            std::process::exit(2);
        }
    };
    let dim = alg.dim();
    let dual: Vec<String> = (0..dim).map(|i| format!("mu{i}")).collect();
    let t = PoissonTensor::lie_poisson(&alg, Sign::Minus, dual)
        .expect("one dual name per basis element");
    let h = Hamiltonian::Polynomial(generic_quadratic(dim));
    let vars: Vec<String> = (0..dim).map(|i| format!("mu{i}")).collect();
    let sym = |p: &Polynomial| render_polynomial(p, Style::Sympy, &vars);

    let runs = 5;
    let (t_derive, eq) = best_of(runs, || Equations::derive(&t, &h));
    let (t_jacobi, fails) = best_of(runs, || alg.check_jacobi());
    let (t_cas, cas) = best_of(runs, || t.casimirs(2).expect("small"));

    let consts: Vec<String> = alg
        .nonzero_brackets()
        .flat_map(|(i, j, v)| {
            v.iter()
                .map(move |(k, c)| format!("[{i}, {j}, {k}, \"{c}\"]"))
                .collect::<Vec<_>>()
        })
        .collect();
    let q = |s: String| lie::render::json_string(&s);
    let equations: Vec<String> = (0..dim).map(|i| q(sym(&eq.rhs(i)))).collect();
    let casimirs: Vec<String> = cas.iter().map(|c| q(sym(c))).collect();
    let hamiltonian = match &h {
        Hamiltonian::Polynomial(p) => sym(p),
        Hamiltonian::Kinetic => unreachable!("a polynomial Hamiltonian"),
    };
    println!(
        "{{\"family\": \"{family}\", \"n\": {n}, \"dim\": {dim}, \"structure_constants\": [{}], \"hamiltonian\": {}, \"equations\": [{}], \"jacobi_ok\": {}, \"casimirs\": [{}], \"seconds\": {{\"derive\": {t_derive:e}, \"jacobi\": {t_jacobi:e}, \"casimirs\": {t_cas:e}}}}}",
        consts.join(", "),
        q(hamiltonian),
        equations.join(", "),
        fails.is_empty(),
        casimirs.join(", ")
    );
}
