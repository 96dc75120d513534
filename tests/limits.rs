//! The documented limits of the Casimir search, from both sides. The spec language's own limits
//! are tested in lie-spec (`lie-spec/tests/resolve/limits.rs`); each refusal also has a file in
//! `tests/bad/`.

/// The Casimir search counts its unknowns after grading: sl(2) at degree 300 has 4 590 550
/// monomials, of which the 22 800 of weight 0 under `H` (`H^a (EF)^b`, a + 2b ≤ 300) would be
/// unknowns, over the limit of 20 000; E8 at degree 4 has more monomials than are sorted; E8 at
/// degree 2 needs 164 unknowns and is found (one Casimir).
#[test]
fn the_casimir_search_limits_count_graded_unknowns() {
    use lie::{families, PoissonTensor, Sign};
    let tensor = |g: &lie::Algebra| {
        let dual: Vec<String> = (0..g.dim()).map(|i| format!("m{i}")).collect();
        PoissonTensor::lie_poisson(g, Sign::Minus, dual).unwrap()
    };
    let e = tensor(&families::sl2())
        .casimirs(300)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("degree 300 in 3 variables needs 22800 unknown coefficients (the monomials of weight 0 under the diagonal elements of the basis, of 4590550 in all); the limit is 20000"),
        "{e}"
    );
    let e8 = lie::chevalley::simple(lie::chevalley::CartanType::E(8)).unwrap();
    let t = tensor(&e8);
    let e = t.casimirs(4).unwrap_err().to_string();
    assert!(
        e.starts_with("degree 4 in 248 variables has 164059874 monomials to sort by weight; the limit is 10000000"),
        "{e}"
    );
    assert_eq!(t.casimirs(2).unwrap().len(), 1);
}

/// The answer's own size is bounded: an abelian algebra has every monomial as a Casimir, and
/// abelian(144) to degree 3 would give 518 664 of them (a search that once ran past a minute and a
/// gigabyte); it is refused as soon as the count passes `MAX_CASIMIRS`, with the count of the
/// unknowns. abelian(50) to degree 3, 23 425 Casimirs, is below the limit and found.
#[test]
fn the_casimir_search_bounds_its_answer() {
    use lie::{PoissonTensor, Sign};
    let tensor = |n: usize| {
        let g = lie::Algebra::abelian((0..n).map(|i| format!("e{i}"))).unwrap();
        let dual: Vec<String> = (0..n).map(|i| format!("m{i}")).collect();
        PoissonTensor::lie_poisson(&g, Sign::Minus, dual).unwrap()
    };
    let e = tensor(144).casimirs(3).unwrap_err().to_string();
    assert!(
        e.starts_with("degree 3 in 144 variables has more than 25000 independent Casimirs"),
        "{e}"
    );
    assert!(e.contains("of the 518664 monomials"), "{e}");
    assert_eq!(tensor(50).casimirs(3).unwrap().len(), 23_425);
}
