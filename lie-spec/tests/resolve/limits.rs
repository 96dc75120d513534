//! The documented limits of the spec language, from both sides: what is just inside is accepted and computed right, what is just outside is refused with a message, and nothing in between overflows the stack or runs without bound. Each refusal also has a file in the root's `tests/bad/`.

use crate::{hamiltonian, message, mu_a, ALGEBRA};
use lie_core::{Polynomial, Rational};
use lie_spec::{MAX_DIGITS, MAX_NESTING};

#[test]
fn a_long_sum_is_a_wide_tree_not_a_deep_one() {
    // 100 000 terms: once a stack overflow, because the sum was a left-nested chain.
    let n = 100_000;
    let text = vec!["mu_a"; n].join(" + ");
    let h = hamiltonian(&text).unwrap();
    assert_eq!(h, mu_a().scale(&Rational::from(n as i64)));
    // Alternating signs cancel term by term.
    let text = format!("mu_b {}", " + mu_a - mu_a".repeat(n / 4));
    assert_eq!(hamiltonian(&text).unwrap(), Polynomial::var(1));
}

#[test]
fn a_long_product_and_a_long_run_of_signs() {
    let text = vec!["mu_a"; 256].join(" * ");
    let h = hamiltonian(&text).unwrap();
    assert_eq!(h.degree(), Some(256));
    let text = vec!["mu_a"; 257].join("*");
    assert!(message(hamiltonian(&text).unwrap_err()).contains("degree 257"));
    // A run of 500 001 signs is one negation (it once recursed once per sign).
    let text = format!("{}mu_a", "-".repeat(500_001));
    assert_eq!(hamiltonian(&text).unwrap(), -mu_a());
    let text = format!("{}mu_a", "- +".repeat(300_000));
    assert_eq!(hamiltonian(&text).unwrap(), mu_a());
}

#[test]
fn parentheses_up_to_the_limit_are_read_and_one_more_is_refused() {
    let nested = |n: usize| format!("{}mu_a{}", "(".repeat(n), ")".repeat(n));
    assert_eq!(hamiltonian(&nested(MAX_NESTING)).unwrap(), mu_a());
    let e = message(hamiltonian(&nested(MAX_NESTING + 1)).unwrap_err());
    assert!(
        e.contains(&format!("nest more than {MAX_NESTING} deep")),
        "{e}"
    );
    // Far beyond: refused before tokenising, instead of overflowing the stack.
    for n in [1_000, 400_000] {
        let e = message(hamiltonian(&nested(n)).unwrap_err());
        assert!(e.contains("brackets nest more than"), "{e}");
    }
    let e = lie_spec::parse_polynomial(&nested(400_000), &["mu_a".into()]).unwrap_err();
    let e = message(e);
    assert!(e.contains("brackets nest more than"), "{e}");
}

#[test]
fn brackets_in_comments_and_strings_do_not_count() {
    let spec = format!(
        "// {}\n/* {} /* nested */ */\n/// {}\n{ALGEBRA}",
        "(".repeat(1000),
        "[".repeat(1000),
        "{".repeat(1000)
    );
    assert!(lie_spec::load(&spec).is_ok());
}

#[test]
fn the_place_of_a_nesting_error_is_its_line_and_column() {
    let spec = format!("{ALGEBRA}\n  // x\n    é = {};", "[".repeat(1000));
    let e = lie_spec::load(&spec).unwrap_err();
    let start = e.errors()[0].location;
    assert_eq!(start.line, 4);
    // `é` is one character: the column counts characters, as the tokenizer's do.
    assert_eq!(start.column as usize, 8 + lie_spec::MAX_TEXT_NESTING);
}

#[test]
fn numbers_up_to_the_digit_limit_are_exact() {
    let big = "9".repeat(MAX_DIGITS);
    let spec = format!("algebra X {{ basis a, b; [a, b] = {big}/7*b; }}");
    let model = lie_spec::load(&spec).unwrap();
    let c = model.algebras[0].algebra.structure_constant(0, 1, 1);
    let expected: Rational = format!("{big}/7").parse().unwrap();
    assert_eq!(c, expected);
    // Leading zeros do not count.
    let spec = format!("algebra X {{ basis a, b; [a, b] = 000{big}*b; }}");
    assert!(lie_spec::load(&spec).is_ok());
    let spec = format!("algebra X {{ basis a, b; [a, b] = 1/1{big}*b; }}");
    let e = message(lie_spec::load(&spec).unwrap_err());
    assert!(e.contains(&format!("{} digits", MAX_DIGITS + 1)), "{e}");
}

#[test]
fn expansions_are_bounded_before_the_work_is_done() {
    let s = "(mu_a + mu_b + 1)";
    // (x + y + 1)^40 has C(42, 2) = 861 terms.
    assert_eq!(hamiltonian(&format!("{s}^40")).unwrap().len(), 861);
    // 3200 distinct monomials, cheap to read; their square would take 3200² products of terms,
    // more than the limit, and is refused before any of them is done, with one message.
    let p: Vec<String> = (0..3200)
        .map(|k| format!("mu_a^{}*mu_b^{}", k / 57, k % 57))
        .collect();
    let p = format!("({})", p.join(" + "));
    assert_eq!(hamiltonian(&p).unwrap().len(), 3200);
    let e = message(hamiltonian(&format!("{p} * {p} + {p} * {p}")).unwrap_err());
    assert!(
        e.contains("the limit of 10000000 products of terms (here 3200 terms times 3200)"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    let e =
        message(hamiltonian(&format!("mu_a^64 * mu_b^64 * mu_a^64 * mu_b^64 * {s}")).unwrap_err());
    assert!(e.contains("degree 257"), "{e}");
}

#[test]
fn diagnostics_show_a_window_of_a_long_line() {
    let spec = format!(
        "algebra X {{ basis a, b; [a, b] = {} + 1e5*b; }}",
        vec!["b"; 10_000].join(" + ")
    );
    let e = lie_spec::load(&spec).unwrap_err();
    let shown = lie_spec::diag::render_at("x.lie", &spec, e.errors()[0].location, &message(e));
    for line in shown.lines() {
        assert!(
            line.chars().count() <= lie_spec::diag::MAX_SHOWN + 10,
            "{line}"
        );
    }
    assert!(shown.contains("1e5*b; }"), "{shown}");
    let caret_line = shown.lines().last().unwrap();
    let code_line = shown.lines().nth(3).unwrap();
    let at = caret_line.chars().position(|c| c == '^').unwrap();
    let under: String = code_line.chars().skip(at).take(3).collect();
    assert_eq!(under, "1e5", "{shown}");
}

#[test]
fn conservation_past_the_expansion_limit_is_decided_by_structure() {
    use lie_core::{Conserved, MAX_RATE_WORK};
    let so3 = "algebra So3 { basis e1, e2, e3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }\n";
    let spec = |power: u32| {
        format!("{so3}system S on So3 {{ hamiltonian (mu_e1 + 2*mu_e2 + 3*mu_e3 + 1)^{power}; }}\n")
    };
    // Small: both ways agree — the full expansion is zero, and so is the structural verdict.
    let model = lie_spec::load(&spec(6)).unwrap();
    let s = model.system("S").unwrap();
    let eq = s.equations();
    assert_eq!(
        eq.energy_conservation(MAX_RATE_WORK),
        Conserved::Expanded(Polynomial::zero())
    );
    assert!(matches!(
        eq.energy_conservation(0),
        Conserved::ByStructure { .. }
    ));
    let c = &s.tensor.casimirs(2).unwrap()[0];
    assert_eq!(
        eq.casimir_conservation(&s.tensor, c, MAX_RATE_WORK),
        Conserved::Expanded(Polynomial::zero())
    );
    assert!(matches!(
        eq.casimir_conservation(&s.tensor, c, 0),
        Conserved::ByStructure { .. }
    ));
    // Not a Casimir: non-zero in full, undecided (never "conserved") past the limit.
    let m1 = Polynomial::var(s.tensor.coordinates().mu(0));
    match eq.casimir_conservation(&s.tensor, &m1, MAX_RATE_WORK) {
        Conserved::Expanded(p) => assert!(!p.is_zero()),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        eq.casimir_conservation(&s.tensor, &m1, 0),
        Conserved::Undecided { .. }
    ));
    // Large: {H, H} would take 4·10⁸ products of terms; the printed verdict says why it holds.
    let model = lie_spec::load(&spec(40)).unwrap();
    let text = model
        .system("S")
        .unwrap()
        .equations()
        .render("S", lie_core::render::Format::Text);
    let line = text.lines().find(|l| l.starts_with("energy:")).unwrap();
    assert!(
        line.starts_with("energy: {H, H} = 0 because Λ is antisymmetric (checked exactly); not expanded: 420661640 products"),
        "{line}"
    );
}

#[test]
fn a_negative_number_after_an_operator_is_negative() {
    // `a + -2*b` was refused ("`-2` is not a decimal integer"): the tokenizer reads `-2` after an
    // operator as one literal.
    let m = lie_spec::load(
        "algebra A { basis a, b; [a, b] = a + -2*b; }\n\
         algebra B { basis a, b; [a, b] = a - -2*b; }\n\
         system S on A { hamiltonian mu_a^2 + -3/2*mu_b; }",
    )
    .unwrap();
    let q = |n: i64| lie_core::Rational::from(n);
    let a = &m.algebra("A").unwrap().algebra;
    assert_eq!(a.bracket_basis(0, 1), [(0, q(1)), (1, q(-2))]);
    let b = &m.algebra("B").unwrap().algebra;
    assert_eq!(b.bracket_basis(0, 1), [(0, q(1)), (1, q(2))]);
    let s = m.system("S").unwrap();
    let names = s.tensor.coordinates().symbols();
    match &s.hamiltonian {
        lie_core::Hamiltonian::Polynomial(h) => {
            assert_eq!(h.display(&names).to_string(), "mu_a^2 - 3/2*mu_b")
        }
        other => panic!("{other:?}"),
    }
}
