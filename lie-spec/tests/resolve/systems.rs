//! Systems and families: parameters, denominators, magnetic values, and the families the language refuses.

use crate::load;

#[test]
fn denominators_take_parameters_only() {
    for (h, what) in [
        ("1/2*m1^2/m2", "a coordinate may not stand in a denominator"),
        ("m1^2/(a + b)", "a sum there is not taken"),
        ("m1^2/(a - a)", "division by zero"),
        ("m1^2/(2*a*b^2)", ""),
    ] {
        let text = format!(
            "algebra S = so(3) {{ dual m1, m2, m3; }} system T on S {{ hamiltonian {h}; }}"
        );
        match lie_spec::load(&text) {
            Ok(m) if what.is_empty() => {
                let s = m.system("T").unwrap();
                let eq = s.equations();
                let shown = eq.rhs(1).display(&eq.coordinates().symbols()).to_string();
                // ṁ = m × ∇H with ∇H = (m1/(a b²), 0, 0).
                assert_eq!(shown, "m1*m3/a/b^2");
            }
            Ok(_) => panic!("{h} was accepted"),
            Err(e) => {
                let msg = format!("{:?}", e.errors());
                assert!(!what.is_empty() && msg.contains(what), "{h}: {msg}");
            }
        }
    }
}

#[test]
fn param_declares_the_parameters_and_their_order() {
    let text = "algebra S = so(3) { dual m1, m2, m3; }
                system T on S { param g, I1; hamiltonian 1/2*m1^2/I1 + g*m3; }";
    let m = load(text);
    let eq = m.system("T").unwrap().equations();
    assert_eq!(eq.coordinates().parameters, ["g", "I1"]);
    // Without the declaration the order is that of appearance.
    let text = "algebra S = so(3) { dual m1, m2, m3; }
                system T on S { hamiltonian 1/2*m1^2/I1 + g*m3; }";
    let eq = load(text).system("T").unwrap().equations();
    assert_eq!(eq.coordinates().parameters, ["I1", "g"]);
    for (bad, what) in [
        ("param m1;", "is a basis or coordinate name"),
        ("param a, a;", "used twice"),
        ("param a; param b;", "`param` is given twice"),
    ] {
        let text = format!(
            "algebra S = so(3) {{ dual m1, m2, m3; }} system T on S {{ {bad} hamiltonian m1^2; }}"
        );
        let e = lie_spec::load(&text)
            .err()
            .unwrap_or_else(|| panic!("{bad} accepted"));
        let msg = format!("{:?}", e.errors());
        assert!(msg.contains(what), "{bad}: {msg}");
    }
}

#[test]
fn families_are_refused_where_brackets_must_be_rational_and_checked_identically() {
    for (text, what) in [
        (
            "algebra B { param h; basis x, y, z; [x, y] = y; [x, z] = h*z; [y, z] = x; }",
            "(h + 1)*x",
        ),
        (
            "algebra B { param h; basis x, y; [x, y] = h*y; } algebra C = extend B { central z; cocycle (x, y) = 1; }",
            "has parameters in its brackets",
        ),
        (
            "algebra B { param h; basis x, y; [x, y] = h*y; } algebra C = B + so(3);",
            "has parameters in its brackets",
        ),
        (
            "algebra B { param h; basis x, y; [x, y] = h*x*y; }",
            "is not an element times a coefficient",
        ),
        (
            "algebra B { param h; basis x, y; [x, y] = k*y; }",
            "`k` is neither a basis element nor a parameter",
        ),
        (
            "algebra B { basis x, y; [x, y] = h*y; }",
            "declare them in `B` with `param h;`",
        ),
        (
            "algebra B { param x; basis x, y; [x, y] = x*y; }",
            "a parameter needs a name of its own",
        ),
        (
            "algebra B { basis x, y, z; } algebra C = extend B { central w; cocycle (x, y) = c*w; }",
            "declare them in `C` with `param c;`",
        ),
        (
            "algebra B { basis x, y, z; } algebra C = extend B { param c; central w; cocycle (x, y) = c*w*w; }",
            "is not an element times a coefficient",
        ),
        (
            "algebra B { param h; basis x, y, z; [x, y] = h*z; } system S on B { magnetic (x, z) = 1; }",
            "",
        ),
        (
            "algebra B { param h; basis x, y, z; [z, x] = x; [z, y] = h*y; } system S on B { magnetic (x, y) = c; }",
            "h*c + c",
        ),
    ] {
        let r = lie_spec::load(text);
        if what.is_empty() {
            assert!(r.is_ok(), "{text}: {:?}", r.err());
            continue;
        }
        let e = r.expect_err(text);
        let msg: Vec<String> = e.errors().iter().map(|d| d.message.clone()).collect();
        assert!(msg.iter().any(|m| m.contains(what)), "{text}: {msg:?}");
    }
}

/// Magnetic values with products and quotients of parameters: `rho*Gamma` is the circulation
/// system with Γ replaced by ρΓ (equations compared term by term after the substitution), its
/// Casimir 2ρΓΠ + ‖P‖²; `Gamma/m` stands in a denominator, so m = 0 is not probed; a value that
/// is not a cocycle is refused with its residual in the parameters.
#[test]
fn magnetic_values_take_products_and_quotients_of_parameters() {
    let se2 = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }";
    let h = "hamiltonian 1/2*Pi^2 + 1/2*Px^2 + 1/4*Py^2;";
    let m = load(&format!(
        "{se2} system Rho on Se2 {{ magnetic (Vx, Vy) = rho*Gamma; {h} }}
         system Plain on Se2 {{ magnetic (Vx, Vy) = Gamma; {h} }}
         system Quotient on Se2 {{ magnetic (Vx, Vy) = Gamma/m; {h} }}"
    ));
    let rho = m.system("Rho").unwrap();
    let plain = m.system("Plain").unwrap();
    assert_eq!(rho.tensor.coordinates().parameters, ["rho", "Gamma"]);
    // Plain's Γ (variable 3) becomes ρΓ (variables 3 and 4 of Rho's layout).
    let (er, ep) = (rho.equations(), plain.equations());
    let c = rho.tensor.coordinates();
    let rho_gamma = &lie_core::Polynomial::var(c.param(0)) * &lie_core::Polynomial::var(c.param(1));
    for i in 0..3 {
        let substituted = ep
            .rhs(i)
            .map_vars(|v| if v == 3 { 1000 } else { v })
            .substitute(1000, &rho_gamma);
        assert_eq!(er.rhs(i), substituted, "equation {i}");
    }
    let cas = rho.tensor.casimirs(3).unwrap();
    let names = c.symbols();
    let shown: Vec<String> = cas.iter().map(|p| p.display(&names).to_string()).collect();
    assert!(
        shown.contains(&"2*Pi*rho*Gamma + Px^2 + Py^2".to_string()),
        "{shown:?}"
    );
    for p in &cas {
        for j in 0..3 {
            let mu = lie_core::Polynomial::var(c.mu(j));
            assert!(rho.tensor.bracket(p, &mu).is_zero());
        }
    }
    let q = m.system("Quotient").unwrap();
    let qc = q.tensor.coordinates();
    assert_eq!(qc.parameters, ["Gamma", "m"]);
    let shown = q.equations().rhs(1).display(&qc.symbols()).to_string();
    assert!(
        shown.contains("Py*Gamma/m") || shown.contains("Gamma*Py/m"),
        "{shown}"
    );
    let special = q.tensor.special_values(3, &q.tensor.casimirs(3).unwrap());
    assert!(special.iter().all(|v| v.parameter == 0), "{special:?}");
    assert!(q.tensor.with_parameter_zero(1).is_none());
    let bad = lie_spec::load(
        "algebra B { basis e1, e2, e3; [e3, e1] = e1; [e3, e2] = e2; }
         system S on B { magnetic (e1, e2) = rho*c; }",
    )
    .unwrap_err();
    assert!(bad.errors()[0].message.contains("= 2*rho*c"), "{bad}");
}
