//! Each stage's messages, exactly: the lexer's, the grammar's, the names' scope, the algebra's
//! checks, the building blocks', the extensions' and the systems', each with the line and column
//! of the token it is about.

/// Every error of a spec that must fail: (line, column, message), the line from 1 and the column
/// from 0 (the command shows columns from 1).
fn errors(text: &str) -> Vec<(u32, u32, String)> {
    let e = lie_spec::load(text).expect_err(text);
    e.errors()
        .iter()
        .map(|d| (d.location.line, d.location.column, d.message.clone()))
        .collect()
}

/// The one error of a spec that must fail with exactly one.
fn error(text: &str) -> (u32, u32, String) {
    let mut all = errors(text);
    assert_eq!(all.len(), 1, "{all:?}");
    all.remove(0)
}

#[test]
fn the_lexer_refuses_an_inexact_number() {
    let (line, column, m) = error("algebra X { basis a, b; [a, b] = 1.5*b; }");
    assert_eq!((line, column), (1, 33));
    assert_eq!(
        m,
        "`1.5` is not an exact number; write an integer like `3` or a fraction like `3/2`"
    );
}

#[test]
fn the_lexer_says_which_bracket_is_not_closed_or_closes_nothing() {
    assert_eq!(
        error("algebra X { basis a, b; [a, b] = b;\n"),
        (
            1,
            10,
            "this `{` is not closed; close it with `}`".to_string()
        )
    );
    assert_eq!(
        error("algebra X { basis a, b; [a, b] = b; } )"),
        (
            1,
            38,
            "this `)` closes nothing; remove it, or open it with `(`".to_string()
        )
    );
    // A closing bracket inside another pair, whatever brackets a comment or string holds.
    assert_eq!(
        error("/// [0, 1) and \"(\"\nalgebra X { basis a, b; [a, b] = (b; }"),
        (
            2,
            37,
            "this `}` does not match the `(` still open before it; close the `(` with `)` first, \
             or remove this `}`"
                .to_string()
        )
    );
}

#[test]
fn an_exponent_that_is_no_integer_is_named_an_exponent() {
    for (h, column) in [("x^y", 30), ("x^", 30), ("x^(2)", 30), ("x^-1", 30)] {
        let text = format!("algebra A {{ basis a, b; dual x, y; [a, b] = b; }}\nsystem S on A {{ hamiltonian {h}; }}");
        let (line, col, m) = error(&text);
        assert_eq!((line, col), (2, column), "{h}");
        assert_eq!(
            m, "expected an exponent after `^`: an integer from 0 to 64, like `x^2`",
            "{h}"
        );
    }
    let (_, _, m) = error(
        "algebra A { basis a, b; dual x, y; [a, b] = b; }\nsystem S on A { hamiltonian x^65; }",
    );
    assert_eq!(m, "exponents must be integers from 0 to 64");
}

#[test]
fn the_grammar_names_the_items_it_expects() {
    let (line, column, m) = error("algebr X { basis a, b; }");
    assert_eq!((line, column), (1, 0));
    assert_eq!(
        m,
        "expected an item: `algebra NAME { … }`, `algebra NAME = extend BASE { … }` or \
         `system NAME on ALGEBRA { … }`"
    );
}

#[test]
fn an_unknown_name_is_listed_beside_the_names_there_are() {
    let (_, column, m) = error("algebra X { basis a, b, c; [a, q] = b; }");
    assert_eq!(column, 31);
    assert_eq!(m, "`q` is not a basis element of `X`; the basis is a, b, c");
    let (line, column, m) =
        error("algebra X = so(3) { dual m1, m2, m3; }\nsystem S on Y { hamiltonian m1^2; }");
    assert_eq!((line, column), (2, 12));
    assert_eq!(
        m,
        "`Y` is not an algebra declared before this system; the algebras are X"
    );
    let (_, column, m) = error("algebra X { basis a, b, a; }");
    assert_eq!(column, 24);
    assert_eq!(
        m,
        "`a` is used twice as a basis name; names must be distinct"
    );
}

#[test]
fn the_algebra_stage_reports_jacobi_conflicts_and_dual_lengths() {
    let (_, column, m) = error("algebra X { basis a, b, c; [a, b] = c; [b, c] = b; }");
    assert_eq!(column, 27);
    assert_eq!(
        m,
        "in `X`: the Jacobi identity fails for (a, b, c): [[a, b], c] + [[b, c], a] + \
         [[c, a], b] = -c (it must be 0); fix the brackets among a, b, c"
    );
    let (_, column, m) = error("algebra X { basis a, b; [a, b] = a; [b, a] = b; }");
    assert_eq!(column, 36);
    assert_eq!(
        m,
        "in `X`: [b, a] is given twice with different values: -a and b (remember [a, b] = \
         -[b, a])"
    );
    let (_, column, m) = error("algebra X { basis a, b; dual p; [a, b] = b; }");
    assert_eq!(column, 24);
    assert_eq!(
        m,
        "`dual` names 1 coordinates but the basis has 2 elements (a, b); give one dual name \
         per basis element"
    );
}

#[test]
fn the_blocks_stage_reports_families_sizes_and_shared_names() {
    let all = errors(
        "algebra A = su(2);\nalgebra B = so(13);\nalgebra D = so(3) + so(3);\n\
         algebra F = so(3) { basis a, b; }",
    );
    let families = "gl(n), sl(n), so(n), sp(2n), se(n), heisenberg(2k+1), upper(n), \
                    strictly_upper(n), oscillator, abelian(n), a(rank), b(rank), c(rank), \
                    d(rank), e(6|7|8), f(4), g(2)";
    let want = [
        (
            1,
            13,
            format!("`su` is not a family; the families are {families}"),
        ),
        (
            2,
            13,
            "`so` takes a matrix size from 2 to 12, as in `so(3)`".to_string(),
        ),
        (
            3,
            13,
            "the blocks of `D` share the names e1, e2, e3; name all 6 basis elements in \
             braces, `{ basis …; }`"
                .to_string(),
        ),
        (
            4,
            21,
            "`basis` names 2 elements but the algebra has dimension 3 (its basis is e1, e2, \
             e3); give one name per element"
                .to_string(),
        ),
    ];
    assert_eq!(all.len(), want.len(), "{all:?}");
    for (got, want) in all.iter().zip(&want) {
        assert_eq!(
            (got.0, got.2.as_str()),
            (want.0, want.2.as_str()),
            "{got:?}"
        );
    }
}

#[test]
fn matrices_that_are_no_representation_are_named_by_their_elements() {
    let (_, _, m) = error(
        "algebra G = semidirect(so(3), matrices) {\n e1 = [[0, 1], [-1, 0]];\n \
         e2 = [[1, 0], [0, 1]];\n}",
    );
    assert_eq!(
        m,
        "the matrices are not a representation: ρ([e1, e3]) ≠ [ρ(e1), ρ(e3)]"
    );
    let (_, _, m) = error("algebra M = matrices { X = [[0, 1], [0, 0]]; Y = [[0, 0], [1, 0]]; }");
    assert_eq!(
        m,
        "the commutator of the matrices of `X` and `Y` is not in their span; the matrices do \
         not close under the commutator"
    );
}

#[test]
fn the_extension_stage_reports_the_cocycle_condition() {
    let (_, _, m) = error(
        "algebra T { basis a, b, c, d; [a, b] = c; }\n\
         algebra F = extend T { central z; cocycle (a, d) = 1; cocycle (c, d) = 1; }",
    );
    assert_eq!(
        m,
        "in `F`, for `z`: not a cocycle: C([a, b], d) + C([b, d], a) + C([d, a], b) = 1 (it \
         must be 0); only a 2-cocycle extends to a Lie algebra"
    );
}

#[test]
fn a_central_element_named_like_a_coordinate_is_refused() {
    let (line, _, m) = error(
        "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }\n\
         algebra Osc = extend Se2 { central Pi; dual p; cocycle (Vx, Vy) = 1; }",
    );
    assert_eq!(line, 2);
    assert_eq!(
        m,
        "`Pi` is a dual coordinate of `Se2`; the gradient components are named after the \
         basis, so give the central element another name"
    );
}

#[test]
fn the_system_stage_reports_coordinates_denominators_and_the_magnetic_term() {
    let (_, _, m) = error(
        "algebra X { basis a, b; [a, b] = a; }\nsystem S on X { hamiltonian 1/2*mu_a^2 + b; }",
    );
    assert_eq!(
        m,
        "`b` is not a coordinate of this system; a Hamiltonian is a polynomial in mu_a, mu_b (a \
         basis element is a velocity ∂H/∂μ, not a coordinate; any other name is a parameter)"
    );
    let (line, column, m) = error(
        "algebra X = so(3) { dual m1, m2, m3; }\nsystem S on X { hamiltonian m1^2/(a - a); }",
    );
    assert_eq!((line, column), (2, 32));
    assert_eq!(m, "division by zero; divide by a non-zero number");
    let (_, _, m) = error(
        "algebra G { basis Omega, Vx, Vy, t; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }\n\
         system S on G { magnetic (Vx, t) = k; }",
    );
    assert_eq!(
        m,
        "in `S`: the magnetic term is not a 2-cocycle of `G`: B([Omega, Vy], t) + B([Vy, t], \
         Omega) + B([t, Omega], Vy) = -k (it must be 0), so the bracket fails the Jacobi \
         identity"
    );
    let (_, _, m) = error(
        "algebra So3 = so(3) { dual m1, m2, m3; }\nsystem Top on So3 { hamiltonian 1/2*m1^2/m2; }",
    );
    assert_eq!(
        m,
        "a coordinate may not stand in a denominator: a Hamiltonian is a polynomial in the \
         coordinates, with parameters (and only they) also in denominators, like `M1^2/I1`"
    );
}
