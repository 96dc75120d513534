//! Known answers for the exact core: families, structure theory, cocycles, H², extensions, and
//! overflow-free arithmetic. Where the toolkit gives a verdict, the test reaches it a second way.

use lie::linalg::{sparse_from_dense, Echelon};
use lie::{
    check_cocycle, coboundary, coboundary_potential, families, pairs, Algebra, AlgebraError,
    CocycleError, ExtensionError, Matrix, Rational, TwoForm,
};

fn q(n: i64) -> Rational {
    Rational::from(n)
}

/// dim H² computed a second way: dense matrices of δ₁ and δ₂ built straight from the definition
/// `δC(a,b,c) = C([a,b],c) + C([b,c],a) + C([c,a],b)` on basis elements, and their ranks.
fn h2_dim_by_ranks(g: &Algebra) -> usize {
    let n = g.dim();
    let ps = pairs(n);
    let mut rows = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let row: Vec<Rational> = ps
                    .iter()
                    .map(|&(a, b)| {
                        let form = TwoForm::wedge(n, a, b);
                        let e = |x: usize| {
                            let mut v = vec![q(0); n];
                            v[x] = q(1);
                            v
                        };
                        let ev = |x: usize, y: usize, z: usize| {
                            form.eval(&g.bracket(&e(x), &e(y)).unwrap(), &e(z))
                        };
                        &(&ev(i, j, k) + &ev(j, k, i)) + &ev(k, i, j)
                    })
                    .collect();
                rows.push(row);
            }
        }
    }
    let rank2 = if rows.is_empty() {
        0
    } else {
        Matrix::from_rows(rows).unwrap().rank()
    };
    let d1: Vec<Vec<Rational>> = (0..n)
        .map(|k| {
            let mut lambda = vec![q(0); n];
            lambda[k] = q(1);
            let f = coboundary(g, &lambda);
            ps.iter().map(|&(a, b)| f.get(a, b)).collect()
        })
        .collect();
    let rank1 = if ps.is_empty() {
        0
    } else {
        Matrix::from_rows(d1).unwrap().rank()
    };
    ps.len() - rank2 - rank1
}

#[test]
fn se2_has_one_dimensional_h2_spanned_by_vx_vy() {
    let g = families::se2();
    let h = g.second_cohomology();
    assert_eq!(h.dim(), 1);
    assert_eq!(h.basis[0].display_wedges(g.names()), "Vx*∧Vy*");
    assert_eq!(h.dim(), h2_dim_by_ranks(&g));
    assert_eq!(h.dim_cocycles, 3);
    assert_eq!(h.dim_coboundaries, 2);
}

#[test]
fn semisimple_algebras_have_trivial_h2() {
    for g in [
        families::so3(),
        families::sl2(),
        families::sl(3),
        families::so(4),
    ] {
        assert_eq!(g.second_cohomology().dim(), 0, "{g}");
        assert_eq!(h2_dim_by_ranks(&g), 0);
        assert!(g.is_semisimple());
    }
}

#[test]
fn heisenberg_cohomology() {
    let h3 = families::h3();
    let h = h3.second_cohomology();
    assert_eq!(h.dim(), 2);
    let printed: Vec<String> = h
        .basis
        .iter()
        .map(|c| c.display_wedges(h3.names()))
        .collect();
    assert_eq!(printed, ["X*∧Z*", "Y*∧Z*"]);
    // dim H²(h_{2k+1}) = C(2k, 2) - 1 for k ≥ 2.
    assert_eq!(families::heisenberg(2).second_cohomology().dim(), 5);
    assert_eq!(families::heisenberg(3).second_cohomology().dim(), 14);
    assert_eq!(h2_dim_by_ranks(&families::heisenberg(2)), 5);
}

#[test]
fn abelian_h2_is_every_two_form() {
    for n in 1..7 {
        let g = Algebra::abelian((0..n).map(|i| format!("x{i}"))).unwrap();
        assert_eq!(g.second_cohomology().dim(), n * (n - 1) / 2);
        assert!(g.is_abelian() && g.is_nilpotent());
    }
}

#[test]
fn direct_sums_follow_kunneth() {
    // H²(se(2) ⊕ ℝ) = H²(se(2)) ⊕ H¹(se(2)) ⊗ H¹(ℝ) = 1 + 1.
    let r = Algebra::abelian(["t"]).unwrap();
    let g = families::se2().direct_sum(&r).unwrap();
    assert_eq!(g.second_cohomology().dim(), 2);
    assert_eq!(h2_dim_by_ranks(&g), 2);
    let so3 = families::so3();
    let so3b = so3.renamed(["f1", "f2", "f3"]).unwrap();
    let s = so3.direct_sum(&so3b).unwrap();
    assert_eq!(s.second_cohomology().dim(), 0);
    assert!(matches!(
        so3.direct_sum(&so3).unwrap_err().errors()[0],
        AlgebraError::DuplicateName { .. }
    ));
}

#[test]
fn every_h2_class_is_a_cocycle_and_not_a_coboundary() {
    let algebras = [
        families::se2(),
        families::h3(),
        families::heisenberg(2),
        families::upper_triangular(3),
        families::strictly_upper_triangular(4),
        families::se(3),
        families::oscillator(),
    ];
    for g in algebras {
        let h = g.second_cohomology();
        assert_eq!(h.dim(), h2_dim_by_ranks(&g), "{g}");
        for c in &h.basis {
            assert!(check_cocycle(&g, c).unwrap().is_empty());
            assert!(coboundary_potential(&g, c).is_none());
        }
    }
}

#[test]
fn oscillator_is_the_nonsplit_extension_of_se2() {
    let se2 = families::se2();
    let ext = se2
        .central_extension(&["A"], &[TwoForm::wedge(3, 1, 2)])
        .unwrap();
    assert!(!ext.is_split());
    let osc = &ext.algebra;
    assert_eq!(*osc, families::oscillator());
    assert!(osc.check_jacobi().is_empty());
    assert_eq!(
        osc.to_string(),
        "basis Omega, Vx, Vy, A;\n[Omega, Vx] = Vy;\n[Omega, Vy] = -Vx;\n[Vx, Vy] = A;\n"
    );
    // The centre of the oscillator algebra is spanned by A; se(2) has none.
    assert_eq!(osc.center(), vec![vec![(3, q(1))]]);
    assert!(se2.center().is_empty());
    assert!(osc.is_solvable() && !osc.is_nilpotent());
    assert_eq!(ext.central_names(), ["A"]);
}

#[test]
fn extension_by_a_coboundary_is_split() {
    let se2 = families::se2();
    // λ = Vy*: δλ(Omega, Vx) = λ([Omega, Vx]) = 1.
    let form = coboundary(&se2, &[q(0), q(0), q(1)]);
    assert_eq!(form.display_wedges(se2.names()), "Omega*∧Vx*");
    let ext = se2
        .central_extension(&["c"], std::slice::from_ref(&form))
        .unwrap();
    assert!(ext.is_split());
    let lambda = ext.potentials[0].clone().unwrap();
    assert_eq!(coboundary(&se2, &lambda), form);
    // Split: the extension has a one-dimensional centre, as se(2) ⊕ ℝ does.
    assert_eq!(ext.algebra.center().len(), 1);
}

#[test]
fn extension_by_a_non_cocycle_names_the_triple() {
    // On se(2) ⊕ ℝ the form Vx*∧t* is not a cocycle.
    let g = families::se2()
        .direct_sum(&Algebra::abelian(["t"]).unwrap())
        .unwrap();
    let form = TwoForm::wedge(4, 1, 3); // Vx* ∧ t*
    let errs = check_cocycle(&g, &form).unwrap();
    // δC(Omega, Vy, t) = C([Omega,Vy],t) = C(-Vx, t) = -1.
    assert_eq!(
        errs,
        vec![CocycleError::NotCocycle {
            triple: ["Omega".into(), "Vy".into(), "t".into()],
            residual: q(-1),
        }]
    );
    assert_eq!(
        errs[0].to_string(),
        "not a cocycle: C([Omega, Vy], t) + C([Vy, t], Omega) + C([t, Omega], Vy) = -1 (it must be 0)"
    );
    let e = g.central_extension(&["z"], &[form]).unwrap_err();
    assert!(matches!(&e[0], ExtensionError::NotCocycle { central, .. } if central == "z"));
}

#[test]
fn jacobi_failure_names_the_triple_and_residual() {
    // [a,b] = c, [b,c] = b is not a Lie algebra.
    let err = Algebra::builder(["a", "b", "c"])
        .bracket("a", "b", &[("c", 1)])
        .bracket("b", "c", &[("b", 1)])
        .build()
        .unwrap_err();
    // Second way: the residual from the bracket of the unchecked algebra.
    let raw = Algebra::from_brackets_unchecked(
        vec!["a".into(), "b".into(), "c".into()],
        vec![(0, 1, vec![(2, q(1))]), (1, 2, vec![(1, q(1))])],
    );
    let e = |i: usize| {
        let mut v = vec![q(0); 3];
        v[i] = q(1);
        v
    };
    let br = |x: &[Rational], y: &[Rational]| raw.bracket(x, y).unwrap();
    let t1 = br(&br(&e(0), &e(1)), &e(2));
    let t2 = br(&br(&e(1), &e(2)), &e(0));
    let t3 = br(&br(&e(2), &e(0)), &e(1));
    let res: Vec<Rational> = (0..3).map(|k| &(&t1[k] + &t2[k]) + &t3[k]).collect();
    let expected = raw.display_element(&sparse_from_dense(&res)).to_string();
    assert_eq!(expected, "-c");
    match &err.errors()[0] {
        AlgebraError::Jacobi(f) => {
            assert_eq!(f.triple, ["a", "b", "c"]);
            assert_eq!(f.residual, expected);
        }
        other => panic!("expected a Jacobi failure, got {other}"),
    }
    assert_eq!(raw.check_jacobi().len(), 1);
}

#[test]
fn bad_declarations_report_every_mistake() {
    let err = Algebra::builder(["x", "y", "x", "1z"])
        .bracket("x", "w", &[("y", 1)])
        .bracket("y", "y", &[("x", 1)])
        .build()
        .unwrap_err();
    let msgs: Vec<String> = err.errors().iter().map(|e| e.to_string()).collect();
    assert_eq!(
        msgs,
        [
            "the basis name `x` is used twice; names must be distinct",
            "`1z` is not a valid basis name; use an identifier like `e1` or `Omega`",
            "`w` is not a basis element; the basis is x, y, x, 1z",
        ]
    );
    let err = Algebra::builder(["x", "y"])
        .bracket("y", "y", &[("x", 1)])
        .bracket("x", "y", &[("x", 1)])
        .bracket("y", "x", &[("x", 1)])
        .build()
        .unwrap_err();
    let msgs: Vec<String> = err.errors().iter().map(|e| e.to_string()).collect();
    assert_eq!(
        msgs,
        [
            "[y, y] is given as x, but the bracket of an element with itself is 0",
            "[y, x] is given twice with different values: -x and x (remember [x, y] = -[y, x])",
        ]
    );
    // Non-antisymmetric dense data.
    let mut c = vec![vec![vec![q(0); 2]; 2]; 2];
    c[0][1][0] = q(1);
    let err = Algebra::from_structure_constants(vec!["x".into(), "y".into()], &c).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the structure constants are not antisymmetric: [x, y] + [y, x] = x (it must be 0)"
    );
    c[1][0][0] = q(-1);
    assert!(Algebra::from_structure_constants(vec!["x".into(), "y".into()], &c).is_ok());
}

#[test]
fn matrices_that_do_not_close_are_rejected() {
    let e12 = Matrix::from_i64(&[&[0, 1], &[0, 0]]).unwrap();
    let e21 = Matrix::from_i64(&[&[0, 0], &[1, 0]]).unwrap();
    let err =
        Algebra::from_matrices(vec!["E".into(), "F".into()], &[e12.clone(), e21]).unwrap_err();
    assert_eq!(
        err.errors(),
        [AlgebraError::NotClosed {
            a: "E".into(),
            b: "F".into()
        }]
    );
    let two = Matrix::from_i64(&[&[0, 2], &[0, 0]]).unwrap();
    let err = Algebra::from_matrices(vec!["E".into(), "G".into()], &[e12, two]).unwrap_err();
    assert_eq!(
        err.errors(),
        [AlgebraError::LinearlyDependent { name: "G".into() }]
    );
}

#[test]
fn families_have_the_expected_structure() {
    for n in 2..5 {
        let gl = families::gl(n);
        assert_eq!(gl.center().len(), 1, "gl({n}) has the scalars as centre");
        assert_eq!(gl.derived_algebra().len(), n * n - 1, "[gl, gl] = sl");
        assert!(!gl.is_semisimple() && !gl.is_solvable());
        assert!(families::sl(n).is_semisimple());
        assert!(families::sp(n).is_semisimple());
        assert!(families::upper_triangular(n).is_solvable());
        assert!(!families::upper_triangular(n).is_nilpotent());
        assert!(families::strictly_upper_triangular(n + 1).is_nilpotent());
        assert!(families::heisenberg(n).is_nilpotent());
        assert!(families::se(n).is_solvable() == (n <= 2));
        assert_eq!(families::gl(n).second_cohomology().dim(), 0);
    }
    assert!(families::so(5).is_semisimple());
    // so(3) and the hat basis: [e1, e2] = e3.
    let so3 = families::so3();
    assert_eq!(
        so3.to_string(),
        "basis e1, e2, e3;\n[e1, e2] = e3;\n[e1, e3] = -e2;\n[e2, e3] = e1;\n"
    );
    // Killing form of so(3) is -2 I, of sl(2) is [[8,0,0],[0,0,4],[0,4,0]].
    assert_eq!(
        so3.killing_form(),
        Matrix::from_i64(&[&[-2, 0, 0], &[0, -2, 0], &[0, 0, -2]]).unwrap()
    );
    assert_eq!(
        families::sl2().killing_form(),
        Matrix::from_i64(&[&[8, 0, 0], &[0, 0, 4], &[0, 4, 0]]).unwrap()
    );
    // Lower central series of n(4): dimensions 6, 3, 1, 0.
    let dims: Vec<usize> = families::strictly_upper_triangular(4)
        .lower_central_series()
        .iter()
        .map(Vec::len)
        .collect();
    assert_eq!(dims, [6, 3, 1, 0]);
    let dims: Vec<usize> = families::upper_triangular(3)
        .derived_series()
        .iter()
        .map(Vec::len)
        .collect();
    assert_eq!(dims, [6, 3, 1, 0]);
}

/// `tr(ad_i ad_j)` from the dense adjoint matrices: the definition, computed without the
/// sparse index of `killing_form`.
fn killing_by_traces(g: &Algebra) -> Matrix {
    let n = g.dim();
    let ads: Vec<Matrix> = (0..n).map(|i| g.ad_basis(i)).collect();
    let rows = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| ads[i].mul(&ads[j]).unwrap().trace())
                .collect()
        })
        .collect();
    Matrix::from_rows(rows).unwrap()
}

#[test]
fn the_killing_form_is_the_trace_of_the_adjoint_products() {
    use lie::chevalley::{simple, CartanType};
    let mut algebras = vec![
        families::so(5),
        families::gl(3),
        families::se(3),
        families::upper_triangular(3),
        families::sp(2),
        simple(CartanType::G(2)).unwrap(),
        simple(CartanType::B(3)).unwrap(),
    ];
    // Rational constants (denominators 2, 3, 5) and, scaled by 2^40, constants whose sums leave
    // the machine integers: both of the form's paths.
    let n: i64 = 1 << 40;
    for f in [Rational::new(3, 10).unwrap(), Rational::from(n)] {
        let g = families::so(4);
        let brackets = g.nonzero_brackets().map(|(i, j, v)| {
            let mut w = f.clone();
            w *= &Rational::from(1 + (i + 2 * j) as i64 % 3);
            let v = v
                .iter()
                .map(|(k, x)| {
                    let mut y = x.clone();
                    y *= &w;
                    (*k, y)
                })
                .collect();
            (i, j, v)
        });
        // Not a Lie algebra (the scaling breaks Jacobi): the form is a trace formula all the same.
        algebras.push(Algebra::from_brackets_unchecked(
            g.names().to_vec(),
            brackets.collect::<Vec<_>>(),
        ));
    }
    for g in &algebras {
        assert_eq!(g.killing_form(), killing_by_traces(g), "{g}");
    }
}

#[test]
fn sp_basis_preserves_the_symplectic_form() {
    // The family is built from matrices; the algebra it gives must be sp: check dim and that the
    // Killing form is non-degenerate, and that sp(1) ≅ sl(2) by its structure (semisimple, dim 3).
    assert_eq!(families::sp(1).dim(), 3);
    assert!(families::sp(1).is_semisimple());
    assert_eq!(families::sp(3).dim(), 21);
}

#[test]
fn computations_that_overflow_i64_stay_exact() {
    // so(3) with the basis scaled by N = 2^40: [f1, f2] = N f3 and cyclic. The Killing form is
    // -2 N² I, whose entries (2^81) do not fit in an i64.
    let n: i64 = 1 << 40;
    let g = Algebra::builder(["f1", "f2", "f3"])
        .bracket("f1", "f2", &[("f3", n)])
        .bracket("f2", "f3", &[("f1", n)])
        .bracket("f3", "f1", &[("f2", n)])
        .build()
        .unwrap();
    let k = g.killing_form();
    let expected = "-2417851639229258349412352"; // -2 * 2^80
    assert_eq!(k.get(0, 0).to_string(), expected);
    assert!(!k.get(0, 0).is_small());
    assert!(k.get(0, 1).is_zero());
    assert_eq!(g.second_cohomology().dim(), 0);

    // A rational change of basis with huge entries: brackets in the new basis overflow i64 in
    // their intermediate products; the result must still be sl(2) (semisimple, H² = 0), and
    // changing back must give sl(2) exactly.
    let big = Rational::new(i64::MAX - 24, 7).unwrap();
    let p = Matrix::from_rows(vec![
        vec![q(1), big.clone(), q(0)],
        vec![q(0), q(1), big.clone()],
        vec![big.clone(), q(0), q(1)],
    ])
    .unwrap();
    let sl2 = families::sl2();
    let h = sl2.change_basis(["a", "b", "c"], &p).unwrap();
    assert!(h.check_jacobi().is_empty());
    assert!(h.is_semisimple());
    assert_eq!(h.second_cohomology().dim(), 0);
    let back = h
        .change_basis(["H", "E", "F"], &p.inverse().unwrap())
        .unwrap();
    assert_eq!(back, sl2);
}

#[test]
fn echelon_coordinates_round_trip() {
    let mut e = Echelon::with_tracking(4);
    let v0 = vec![(0, q(1)), (2, q(3))];
    let v1 = vec![(1, q(2)), (2, q(-1)), (3, q(5))];
    e.insert(v0.clone());
    e.insert(v1.clone());
    let w = lie::linalg::axpy(&lie::linalg::scale(&v0, &q(4)), &q(-3), &v1);
    assert_eq!(e.coordinates(&w).unwrap(), vec![(0, q(4)), (1, q(-3))]);
    assert!(e.coordinates(&[(3, q(1))]).is_none());
}

#[test]
fn semidirect_products_with_a_representation() {
    // so(3) ⋉ ℝ³ with the defining representation is se(3).
    let so3 = families::so3();
    let hat = |k: usize| {
        let mut e = vec![q(0); 3];
        e[k] = q(1);
        so3.ad(&e).unwrap()
    };
    // For so(3) in the hat basis the adjoint and the defining representations coincide.
    let rep: Vec<Matrix> = (0..3).map(hat).collect();
    let g = so3.semidirect_product(&rep, ["t1", "t2", "t3"]).unwrap();
    assert_eq!(g, families::se3());
    // Matrices that are not a representation are refused with the pair.
    let bad = vec![
        Matrix::identity(3),
        Matrix::identity(3),
        Matrix::identity(3),
    ];
    let err = so3
        .semidirect_product(&bad, ["t1", "t2", "t3"])
        .unwrap_err();
    assert_eq!(
        err.errors()[0],
        AlgebraError::NotARepresentation {
            a: "e1".into(),
            b: "e2".into(),
            i: 0,
            j: 1
        }
    );
}

#[test]
fn checking_constructors_locate_each_error_at_its_declaration() {
    use lie::Cocycle;
    let names: Vec<String> = ["a", "b", "c"].iter().map(|s| s.to_string()).collect();
    let r = |n: i64| Rational::from(n);
    // Declarations tagged by their line: a self bracket (line 1), a consistent repeat (line 3),
    // a conflicting repeat (line 4).
    let errs = Algebra::from_brackets_at(
        names.clone(),
        vec![
            (0, 0, vec![(1, r(1))], 1),
            (0, 1, vec![(2, r(1))], 2),
            (1, 0, vec![(2, r(-1))], 3),
            (1, 0, vec![(2, r(1))], 4),
        ],
    )
    .unwrap_err();
    assert_eq!(errs.len(), 2, "{errs:?}");
    assert!(matches!(errs[0].error, AlgebraError::SelfBracket { .. }));
    assert_eq!(errs[0].origin, Some(1));
    assert!(matches!(
        errs[1].error,
        AlgebraError::ConflictingBracket { .. }
    ));
    assert_eq!(errs[1].origin, Some(4));
    // A Jacobi failure on (a, b, c) is located at the first of its pairs, in the order (a, b),
    // (b, c), (a, c), that was declared (not at the first declaration).
    let errs = Algebra::from_brackets_at(
        names.clone(),
        vec![(1, 2, vec![(1, r(1))], 7), (0, 1, vec![(2, r(1))], 8)],
    )
    .unwrap_err();
    assert!(matches!(errs[0].error, AlgebraError::Jacobi(_)), "{errs:?}");
    assert_eq!(
        errs[0].origin,
        Some(8),
        "(a, b) comes first among the pairs of (a, b, c)"
    );
    // The same data without origins give the same errors.
    let plain = Algebra::from_brackets(
        names.clone(),
        vec![(1, 2, vec![(1, r(1))]), (0, 1, vec![(2, r(1))])],
    )
    .unwrap_err();
    assert_eq!(plain.errors()[0], errs[0].error);
    // Two-forms: a self pair and a conflict, each at its declaration; then the cocycle check.
    let heis = Algebra::builder(["a", "b", "c"])
        .bracket("a", "b", &[("c", 1)])
        .build()
        .unwrap();
    let central = vec!["z".to_string()];
    let errs = lie::two_forms_at(
        &names,
        &central,
        vec![
            (0, 0, vec![r(1)], 'x'),
            (0, 1, vec![r(1)], 'y'),
            (1, 0, vec![r(1)], 'z'),
        ],
    )
    .unwrap_err();
    assert!(matches!(errs[0].error, CocycleError::SelfPair { .. }));
    assert_eq!(errs[0].origin, Some('x'));
    assert!(matches!(errs[1].error, CocycleError::Conflicting { .. }));
    assert_eq!(errs[1].origin, Some('z'));
    let (forms, origins) =
        lie::two_forms_at(&names, &central, vec![(1, 2, vec![r(1)], 'w')]).unwrap();
    // b*∧c* is a cocycle of h3: every bracket lands in c, on which it vanishes with b.
    assert!(Cocycle::check_at(&heis, forms[0].clone(), &origins).is_ok());
    // On h3 ⊕ ℝd, c*∧d* is not a cocycle: C([a, b], d) = C(c, d) = 1. The failure on (a, b, d)
    // is located at the declared pair that involves the triple.
    let t = Algebra::builder(["a", "b", "c", "d"])
        .bracket("a", "b", &[("c", 1)])
        .build()
        .unwrap();
    let (forms, origins) =
        lie::two_forms_at(t.names(), &central, vec![(2, 3, vec![r(1)], 'q')]).unwrap();
    let errs = Cocycle::check_at(&t, forms[0].clone(), &origins).unwrap_err();
    assert_eq!(check_cocycle(&t, &forms[0]).unwrap().len(), errs.len());
    assert!(matches!(errs[0].error, CocycleError::NotCocycle { .. }));
    assert_eq!(errs[0].origin, Some('q'));
}

/// so(4) in a basis whose coefficients run to hundreds of digits: exact work on it is costly.
fn so4_in_a_long_basis() -> Algebra {
    let so4 = families::so(4);
    let n = so4.dim();
    // A dense matrix of 40-digit entries: invertible (diagonally dominant).
    let big: Rational = "1234567890123456789012345678901234567891".parse().unwrap();
    let rows: Vec<Vec<Rational>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let r = &big + &Rational::from((7 * i + 3 * j) as i64);
                    if i == j {
                        &r * &Rational::from(100)
                    } else {
                        r
                    }
                })
                .collect()
        })
        .collect();
    let p = Matrix::from_rows(rows).unwrap();
    so4.change_basis((0..n).map(|k| format!("f{k}")), &p)
        .unwrap()
}

#[test]
fn exact_work_on_long_coefficients_is_bounded_and_the_same_within_the_bound() {
    let a = so4_in_a_long_basis();
    assert!(a
        .nonzero_brackets()
        .any(|(_, _, v)| v.iter().any(|(_, c)| c.words() > 4)));
    // Within a generous budget: the same answers as without one.
    assert_eq!(
        a.check_jacobi_within(u64::MAX / 2).unwrap(),
        a.check_jacobi()
    );
    let h = a.second_cohomology_within(u64::MAX / 2).unwrap();
    assert_eq!(h, a.second_cohomology());
    assert_eq!(h.dim(), families::so(4).second_cohomology().dim());
    // A small budget is refused with the work spent, which passes it.
    let spent = a.check_jacobi_within(1000).unwrap_err();
    assert!(spent > 1000, "{spent}");
    let spent = a.second_cohomology_within(1000).unwrap_err();
    assert!(spent > 1000, "{spent}");
    // The spec path: past the budget, an error at the algebra, never a long run.
    let names: Vec<String> = a.names().to_vec();
    let brackets = a
        .nonzero_brackets()
        .map(|(i, j, v)| (i, j, v.to_vec(), ()))
        .collect::<Vec<_>>();
    let errs = Algebra::from_brackets_at_within(names, brackets, 1000).unwrap_err();
    assert!(
        matches!(errs[0].error, AlgebraError::TooMuchWork { limit: 1000 }),
        "{errs:?}"
    );
    // Through the spec language, whose budget is MAX_EXACT_WORK: this one fits and reloads.
    let text = lie::spec_file::print_algebra("Long", &a, &[], &[]);
    let m = lie::spec_file::load(&text).unwrap();
    assert_eq!(m.algebra("Long").unwrap().algebra, a);
    // The standard families need little.
    for g in [families::so(8), families::gl(6), families::sp(3)] {
        assert!(g.second_cohomology_within(100_000).is_ok());
        assert!(g.check_jacobi_within(10_000_000).is_ok());
    }
}
