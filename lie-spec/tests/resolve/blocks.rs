//! Building blocks: known families, direct sums, semidirect products, matrices, the simple algebras by type, each against the core's constructor or the definition.

use crate::{algebra, load};
use lie_core::{families, Algebra, Rational};

#[test]
fn families_are_the_cores_constructors() {
    let text = "algebra A = gl(3); algebra B = sl(3); algebra C = so(5); algebra D = sp(4);
                algebra E = se(4); algebra F = heisenberg(5); algebra G = upper(3);
                algebra H = strictly_upper(4); algebra I = oscillator; algebra J = so(3);
                algebra K = se(2); algebra L = sl(2); algebra M = heisenberg(3);";
    let m = load(text);
    let expect = [
        ("A", families::gl(3)),
        ("B", families::sl(3)),
        ("C", families::so(5)),
        ("D", families::sp(2)),
        ("E", families::se(4)),
        ("F", families::heisenberg(2)),
        ("G", families::upper_triangular(3)),
        ("H", families::strictly_upper_triangular(4)),
        ("I", families::oscillator()),
        ("J", families::so3()),
        ("K", families::se2()),
        ("L", families::sl2()),
        ("M", families::h3()),
    ];
    for (name, alg) in expect {
        assert_eq!(m.algebra(name).unwrap().algebra, alg, "{name}");
    }
}

#[test]
fn a_renamed_family_keeps_its_brackets() {
    let a = algebra(
        "algebra So3 = so(3) { basis X, Y, Z; dual m1, m2, m3; }",
        "So3",
    );
    assert_eq!(a, families::so3().renamed(["X", "Y", "Z"]).unwrap());
    let m = load("algebra So3 = so(3) { basis X, Y, Z; dual m1, m2, m3; }");
    assert_eq!(m.algebra("So3").unwrap().dual, ["m1", "m2", "m3"]);
}

#[test]
fn the_standard_semidirect_product_of_so3_is_se3() {
    let a = algebra(
        "algebra Se3 = semidirect(so(3), standard) { basis e1, e2, e3, t1, t2, t3; }",
        "Se3",
    );
    assert_eq!(a, families::se3());
    // se(2) = so(2) ⋉ ℝ² the same way, against the core's se(n) built from (n+1)-matrices.
    let b = algebra(
        "algebra B = semidirect(so(2), standard) { basis L12, T1, T2; }",
        "B",
    );
    assert_eq!(b, families::se(2));
}

#[test]
fn direct_sums_put_the_blocks_side_by_side() {
    let a = algebra(
        "algebra S = so(3); algebra D = S + sl(2) + abelian(1);",
        "D",
    );
    let expect = families::so3()
        .direct_sum(&families::sl2())
        .unwrap()
        .direct_sum(&Algebra::abelian(["a1"]).unwrap())
        .unwrap();
    assert_eq!(a, expect);
}

/// `[x, v] = ρ(x) v` read off the algebra, against ad and −adᵀ computed from the base.
#[test]
fn adjoint_and_coadjoint_semidirect_products_follow_the_definition() {
    for (rep, sign, transpose) in [("adjoint", 1, false), ("coadjoint", -1, true)] {
        let text = format!("algebra G = semidirect(sl(2), {rep});");
        let g = algebra(&text, "G");
        let base = families::sl2();
        let n = base.dim();
        for i in 0..n {
            for q in 0..n {
                // [e_i, v_q] = Σ_r ρ(e_i)_{rq} v_r with ρ(e_i)_{rq} = c_{iq}^r (adjoint) or
                // −c_{ir}^q (coadjoint).
                for r in 0..n {
                    let c = if transpose {
                        base.structure_constant(i, r, q)
                    } else {
                        base.structure_constant(i, q, r)
                    };
                    let want = &c * &Rational::from(sign);
                    assert_eq!(
                        g.structure_constant(i, n + q, n + r),
                        want,
                        "{rep}: [e{i}, v{q}] on v{r}"
                    );
                }
            }
        }
        // The module is abelian and the base keeps its brackets.
        for q in n..2 * n {
            for r in n..2 * n {
                assert!(g.bracket_basis(q, r).is_empty());
            }
        }
        assert_eq!(g.check_jacobi(), vec![]);
    }
}

#[test]
fn matrices_give_the_algebra_they_span() {
    let a = algebra(
        "algebra M = matrices { X = [[0, 1], [0, 0]]; Y = [[0, 0], [1, 0]]; H = [[1, 0], [0, -1]]; }",
        "M",
    );
    // [X, Y] = H, [H, X] = 2X, [H, Y] = −2Y: sl(2) with E = X, F = Y.
    let sl2 = families::sl2();
    let renamed = sl2.renamed(["H", "X", "Y"]).unwrap();
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let (a1, b1) = (renamed.names()[i].as_str(), renamed.names()[j].as_str());
        let (ia, ib) = (a.index(a1).unwrap(), a.index(b1).unwrap());
        let got: Vec<(String, Rational)> = a
            .bracket_basis(ia, ib)
            .iter()
            .map(|(k, c)| (a.names()[*k].clone(), c.clone()))
            .collect();
        let want: Vec<(String, Rational)> = renamed
            .bracket_basis(i, j)
            .iter()
            .map(|(k, c)| (renamed.names()[*k].clone(), c.clone()))
            .collect();
        let mut got = got;
        let mut want = want;
        got.sort();
        want.sort();
        assert_eq!(got, want, "[{a1}, {b1}]");
    }
}

/// The Galilei algebra of 2+1 dimensions as (so(2) ⊕ ℝ) ⋉ ℝ⁴ by matrices, against its brackets
/// typed in: [J, K_i] = ε_ij K_j, [J, P_i] = ε_ij P_j, [H, K_i] = −P_i.
#[test]
fn a_semidirect_product_by_matrices_is_the_galilei_algebra() {
    let text = "algebra Gal = semidirect(so(2) + abelian(1), matrices) {
        basis J, H, K1, K2, P1, P2;
        L12 = [[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]];
        a1 = [[0, 0, 0, 0], [0, 0, 0, 0], [-1, 0, 0, 0], [0, -1, 0, 0]];
    }
    algebra Typed {
        basis J, H, K1, K2, P1, P2;
        [J, K1] = -K2; [J, K2] = K1; [J, P1] = -P2; [J, P2] = P1;
        [H, K1] = -P1; [H, K2] = -P2;
    }";
    let m = load(text);
    assert_eq!(
        m.algebra("Gal").unwrap().algebra,
        m.algebra("Typed").unwrap().algebra
    );
}

/// The simple algebras by Cartan type are the core's and print back to the same algebra.
#[test]
fn the_simple_algebras_by_type_are_the_cores() {
    use lie_core::chevalley::{simple, CartanType};
    let m = load("algebra E8 = e(8); algebra G2 = g(2); algebra B3 = b(3); algebra A2 = a(2);");
    for (name, kind) in [
        ("E8", CartanType::E(8)),
        ("G2", CartanType::G(2)),
        ("B3", CartanType::B(3)),
        ("A2", CartanType::A(2)),
    ] {
        assert_eq!(
            m.algebra(name).unwrap().algebra,
            simple(kind).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn printed_blocks_parse_back_to_the_same_algebra() {
    let text = "algebra Se3 = semidirect(so(3), standard) { basis e1, e2, e3, f1, f2, f3; dual M1, M2, M3, G1, G2, G3; }
                algebra D = so(3) + so(3) { basis a1, a2, a3, b1, b2, b3; }
                algebra C = semidirect(sl(2), coadjoint);
                algebra G = g(2);
                algebra F = f(4);
                algebra E = e(6) + abelian(1);";
    let m = load(text);
    for a in &m.algebras {
        let printed = lie_spec::print_algebra(&a.name, &a.algebra, &a.dual, &a.docs);
        let again = load(&printed);
        let b = again.algebra(&a.name).unwrap();
        assert_eq!(b.algebra, a.algebra, "{printed}");
        assert_eq!(b.dual, a.dual);
    }
}
