//! Property tests over algebras built as they can be built correctly (direct sums, semidirect
//! products, central extensions by cocycles, rational changes of basis of known algebras), and a fuzz of the spec
//! parser with arbitrary text and token soup.

use lie::field::CompiledField;
use lie::{
    check_cocycle, coboundary_potential, families, Algebra, Equations, Hamiltonian, Matrix,
    Monomial, PoissonTensor, Polynomial, Rational, Sign, TwoForm, VectorField,
};
use proptest::prelude::*;

fn base(k: usize) -> Algebra {
    match k % 8 {
        0 => families::se2(),
        1 => families::so3(),
        2 => families::sl2(),
        3 => families::h3(),
        4 => families::heisenberg(2),
        5 => families::upper_triangular(2),
        6 => Algebra::abelian(["a1", "a2"]).unwrap(),
        _ => families::strictly_upper_triangular(3),
    }
}

fn rename(a: &Algebra, tag: &str) -> Algebra {
    a.renamed((0..a.dim()).map(|i| format!("{tag}{i}")))
        .unwrap()
}

/// A construction: a base, optionally summed with another or crossed with its adjoint module,
/// optionally extended by a random cocycle, optionally changed to a random basis.
fn construct(
    k1: usize,
    k2: Option<usize>,
    ext: Option<Vec<i64>>,
    basis: Option<Vec<i64>>,
) -> Algebra {
    let mut g = rename(&base(k1), "e");
    if let Some(k2) = k2 {
        g = g.direct_sum(&rename(&base(k2), "f")).unwrap();
    }
    if let Some(coeffs) = ext {
        let z = g.cocycle_space();
        if !z.is_empty() {
            let mut form = TwoForm::zero(g.dim());
            for (c, b) in coeffs.iter().zip(&z) {
                form = form.add_scaled(&Rational::from(*c), b);
            }
            if !form.is_zero() {
                g = g.central_extension(&["z"], &[form]).unwrap().algebra;
            }
        }
    }
    if let Some(entries) = basis {
        let n = g.dim();
        // Unit upper-triangular plus small lower entries: invertible whenever det ≠ 0.
        let rows: Vec<Vec<Rational>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let e = entries[(i * n + j) % entries.len()];
                        Rational::from(if i == j {
                            1
                        } else if j > i {
                            e
                        } else {
                            e / 2
                        })
                    })
                    .collect()
            })
            .collect();
        let p = Matrix::from_rows(rows).unwrap();
        if p.determinant().is_some_and(|d| !d.is_zero()) {
            g = g.change_basis((0..n).map(|i| format!("b{i}")), &p).unwrap();
        }
    }
    g
}

fn algebra_strategy() -> impl Strategy<Value = (Algebra, Algebra)> {
    (
        0usize..8,
        proptest::option::of(0usize..8),
        proptest::option::of(proptest::collection::vec(-2i64..=2, 6)),
        proptest::collection::vec(-3i64..=3, 7),
    )
        .prop_map(|(k1, k2, ext, basis)| {
            let plain = construct(k1, k2, ext.clone(), None);
            let changed = construct(k1, k2, ext, Some(basis));
            (plain, changed)
        })
}

fn dual(g: &Algebra) -> Vec<String> {
    (0..g.dim()).map(|i| format!("m{i}")).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn constructions_are_lie_algebras_and_keep_their_invariants((g, h) in algebra_strategy()) {
        prop_assert!(g.check_jacobi().is_empty());
        prop_assert!(h.check_jacobi().is_empty());
        // A change of basis keeps dim H², the centre, the derived algebra and the Casimir space.
        prop_assert_eq!(g.second_cohomology().dim(), h.second_cohomology().dim());
        prop_assert_eq!(g.center().len(), h.center().len());
        prop_assert_eq!(g.derived_algebra().len(), h.derived_algebra().len());
        let cg = PoissonTensor::lie_poisson(&g, Sign::Minus, dual(&g)).expect("one dual name per basis element").casimirs(2).unwrap();
        let ch = PoissonTensor::lie_poisson(&h, Sign::Minus, dual(&h)).expect("one dual name per basis element").casimirs(2).unwrap();
        prop_assert_eq!(cg.len(), ch.len());
    }

    #[test]
    fn h2_classes_are_cocycles_but_not_coboundaries((g, _h) in algebra_strategy()) {
        for c in g.second_cohomology().basis {
            prop_assert!(check_cocycle(&g, &c).unwrap().is_empty());
            prop_assert!(coboundary_potential(&g, &c).is_none());
        }
    }

    #[test]
    fn tensors_of_extensions_are_poisson_and_conserve_energy(
        (g, _h) in algebra_strategy(),
        coeffs in proptest::collection::vec(-3i64..=3, 10),
    ) {
        let t = PoissonTensor::lie_poisson(&g, Sign::Minus, dual(&g)).expect("one dual name per basis element");
        prop_assert!(t.check_jacobi().is_empty());
        // A random quadratic-plus-cubic Hamiltonian: {H, H} = 0 exactly.
        let n = g.dim();
        let mut h = Polynomial::zero();
        for (k, c) in coeffs.iter().enumerate() {
            let (i, j) = (k % n, (k * 7 + 3) % n);
            h.add_term(Monomial::from_pairs([(i, 1), (j, 1 + (k % 2) as i32)]), &Rational::from(*c));
        }
        let eq = Equations::derive(&t, &Hamiltonian::Polynomial(h.clone()));
        prop_assert!(eq.energy_rate().is_zero());
        prop_assert!(eq.time_derivative(&h).is_zero());
        for c in t.casimirs(2).unwrap() {
            prop_assert!(eq.time_derivative(&c).is_zero());
        }
    }
}

fn compiled_matches(eq: &Equations, point: [f64; 3]) -> bool {
    let f = CompiledField::<3>::new(eq, &[], None).unwrap();
    let got = f.rhs(&point);
    (0..3).all(|i| {
        let want = eq.rhs(i).eval_f64(&point).unwrap();
        (got[i] - want).abs() <= 1e-12 * (1.0 + want.abs())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn compiled_rhs_equals_the_exact_equations(
        k in 0usize..4,
        coeffs in proptest::collection::vec(-5i64..=5, 6),
        x in -2.0f64..2.0, y in -2.0f64..2.0, z in -2.0f64..2.0,
    ) {
        let g = [families::se2(), families::so3(), families::sl2(), families::h3()][k].clone();
        let t = PoissonTensor::lie_poisson(&g, Sign::Minus, dual(&g)).expect("one dual name per basis element");
        let mut h = Polynomial::zero();
        for (m, c) in coeffs.iter().enumerate() {
            h.add_term(Monomial::from_pairs([(m % 3, 1), ((m + 1) % 3, 1)]), &Rational::new(*c, 3).unwrap());
        }
        let eq = Equations::derive(&t, &Hamiltonian::Polynomial(h));
        prop_assert!(compiled_matches(&eq, [x, y, z]));
    }
}

/// Token soup from the spec language's vocabulary.
fn soup() -> impl Strategy<Value = String> {
    let words = prop_oneof![
        Just("algebra"),
        Just("system"),
        Just("extend"),
        Just("basis"),
        Just("dual"),
        Just("central"),
        Just("cocycle"),
        Just("bracket"),
        Just("magnetic"),
        Just("hamiltonian"),
        Just("kinetic"),
        Just("minus"),
        Just("plus"),
        Just("on"),
        Just("a"),
        Just("b"),
        Just("c"),
        Just("X"),
        Just("Gamma"),
        Just("{"),
        Just("}"),
        Just("["),
        Just("]"),
        Just("("),
        Just(")"),
        Just(","),
        Just(";"),
        Just("="),
        Just("+"),
        Just("-"),
        Just("*"),
        Just("/"),
        Just("^"),
        Just("0"),
        Just("1"),
        Just("2"),
        Just("3/2"),
        Just("1/0"),
        Just("1e5"),
        Just("99999999999999999999999999"),
        Just("///doc\n"),
        Just("// c\n"),
        Just("pub"),
        Just("pub(crate)"),
    ];
    proptest::collection::vec(words, 0..60).prop_map(|w| w.join(" "))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn the_parser_never_panics_on_token_soup(text in soup()) {
        if let Ok(model) = lie::spec_file::load(&text) {
            // Whatever parses prints back to the same algebras.
            for a in &model.algebras {
                let printed = lie::spec_file::print_algebra(&a.name, &a.algebra, &a.dual, &a.docs);
                let again = lie::spec_file::load(&printed).unwrap();
                prop_assert_eq!(&again.algebras[0].algebra, &a.algebra);
            }
        }
    }

    #[test]
    fn the_parser_never_panics_on_arbitrary_text(text in "\\PC{0,200}") {
        let _ = lie::spec_file::load(&text);
    }
}

/// The compiled field of a system with every kind of term (constants and linear terms from a
/// magnetic value and the Hamiltonian, cubic terms, parameters in denominators), and of a kinetic
/// one with a mass matrix: its right-hand side and Jacobian equal the exact equations and their
/// derivatives evaluated at the point (μ, parameters, ∂H/∂μ).
const TERMS: &str = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
system S on Se2 { magnetic (Vx, Vy) = Gamma/m; hamiltonian 1/2*Pi^2/a + Px^3/3 + Px*Py*Pi + 1/2*Py^2 + b*Pi + Px^5/m; }
system K on Se2 { magnetic (Vx, Vy) = Gamma; hamiltonian kinetic; }";

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn compiled_fields_of_every_kind_of_term_equal_the_exact_equations(
        params in proptest::collection::vec(0.5f64..2.0, 4),
        mu in proptest::collection::vec(-2.0f64..2.0, 3),
        off in -0.3f64..0.3,
    ) {
        let model = lie::spec_file::load(TERMS).unwrap();
        let mu = [mu[0], mu[1], mu[2]];
        for s in &model.systems {
            let eq = s.equations();
            let c = eq.coordinates().clone();
            let p = &params[..c.parameters.len()];
            let mass = [[1.0, off, 0.0], [off, 2.0, 0.1], [0.0, 0.1, 3.0]];
            let kinetic = s.name == "K";
            let f = CompiledField::<3>::new(&eq, p, kinetic.then_some(&mass)).unwrap();
            let x = f.layout_point(&mu);
            let (rhs, jac) = (f.rhs(&mu), f.jacobian(&mu));
            let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * (1.0 + want.abs());
            for i in 0..3 {
                let want = eq.rhs(i).eval_f64(&x).unwrap();
                prop_assert!(close(rhs[i], want), "{}: f_{i} = {} ≠ {want}", s.name, rhs[i]);
                for k in 0..3 {
                    // ∂f_i/∂μ_k, through ∂H/∂μ = M⁻¹ μ in the kinetic case.
                    let mut want = eq.rhs(i).derivative(c.mu(k)).eval_f64(&x).unwrap();
                    if kinetic {
                        let minv = lie::numeric::spd_inverse(&mass).unwrap();
                        for (j, row) in minv.iter().enumerate() {
                            want += eq.rhs(i).derivative(c.grad(j)).eval_f64(&x).unwrap() * row[k];
                        }
                    }
                    prop_assert!(close(jac[i][k], want), "{}: J_{i}{k} = {} ≠ {want}", s.name, jac[i][k]);
                }
            }
            if !kinetic {
                let h = match eq.hamiltonian() {
                    Hamiltonian::Polynomial(h) => h.eval_f64(&x).unwrap(),
                    Hamiltonian::Kinetic => unreachable!(),
                };
                prop_assert!(close(f.energy(&mu), h));
            }
        }
    }
}
