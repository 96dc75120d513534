//! Poisson tensors, equations of motion and Casimirs, with known answers; each Casimir is checked
//! a second way by bracketing it with every coordinate.

use lie::{
    families, Algebra, CasimirError, Equations, Hamiltonian, MassError, Matrix, PoissonTensor,
    Polynomial, Rational, Sign, TwoForm,
};

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

fn circulation() -> PoissonTensor {
    let se2 = families::se2();
    PoissonTensor::lie_poisson(&se2, Sign::Minus, names(&["Pi", "Px", "Py"]))
        .expect("one dual name per basis element")
        .with_magnetic(
            names(&["Gamma"]),
            vec![TwoForm::wedge(3, 1, 2)],
            TwoForm::zero(3),
        )
        .expect("one form per parameter")
}

/// Second way: a Casimir brackets to zero with every coordinate function.
fn assert_casimir(t: &PoissonTensor, c: &Polynomial) {
    for j in 0..t.dim() {
        let mu = Polynomial::var(t.coordinates().mu(j));
        assert!(t.bracket(c, &mu).is_zero(), "{{C, mu_{j}}} != 0 for {c:?}");
    }
}

fn show(t: &PoissonTensor, ps: &[Polynomial]) -> Vec<String> {
    let s = t.coordinates().symbols();
    ps.iter().map(|p| p.display(&s).to_string()).collect()
}

#[test]
fn se2_casimir_is_p_squared() {
    let t = PoissonTensor::lie_poisson(&families::se2(), Sign::Minus, names(&["Pi", "Px", "Py"]))
        .expect("one dual name per basis element");
    assert!(t.check_jacobi().is_empty());
    let c = t.casimirs(2).unwrap();
    assert_eq!(show(&t, &c), ["Px^2 + Py^2"]);
    assert_eq!(
        show(&t, &t.casimirs(4).unwrap()),
        ["Px^4 + 2*Px^2*Py^2 + Py^4", "Px^2 + Py^2"]
    );
    for x in t.casimirs(4).unwrap() {
        assert_casimir(&t, &x);
    }
}

#[test]
fn so3_and_sl2_casimirs() {
    let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, names(&["m1", "m2", "m3"]))
        .expect("one dual name per basis element");
    assert_eq!(show(&t, &t.casimirs(2).unwrap()), ["m1^2 + m2^2 + m3^2"]);
    let t = PoissonTensor::lie_poisson(&families::sl2(), Sign::Minus, names(&["h", "e", "f"]))
        .expect("one dual name per basis element");
    let c = t.casimirs(3).unwrap();
    assert_eq!(show(&t, &c), ["h^2 + 4*e*f"]);
    assert_casimir(&t, &c[0]);
    // The plus bracket has the same Casimirs.
    let t = PoissonTensor::lie_poisson(&families::sl2(), Sign::Plus, names(&["h", "e", "f"]))
        .expect("one dual name per basis element");
    assert_eq!(show(&t, &t.casimirs(2).unwrap()), ["h^2 + 4*e*f"]);
}

#[test]
fn heisenberg_and_oscillator_casimirs() {
    let t = PoissonTensor::lie_poisson(&families::h3(), Sign::Minus, names(&["x", "y", "z"]))
        .expect("one dual name per basis element");
    assert_eq!(show(&t, &t.casimirs(2).unwrap()), ["z^2", "z"]);
    let osc = families::oscillator();
    let t = PoissonTensor::lie_poisson(&osc, Sign::Minus, names(&["Pi", "Px", "Py", "p"]))
        .expect("one dual name per basis element");
    assert!(t.check_jacobi().is_empty());
    let c = t.casimirs(2).unwrap();
    assert_eq!(show(&t, &c), ["2*Pi*p + Px^2 + Py^2", "p^2", "p"]);
    for x in &c {
        assert_casimir(&t, x);
    }
}

#[test]
fn circulation_casimir_depends_on_gamma() {
    let t = circulation();
    assert!(t.check_jacobi().is_empty());
    let c = t.casimirs(2).unwrap();
    assert_eq!(show(&t, &c), ["2*Pi*Gamma + Px^2 + Py^2"]);
    assert_casimir(&t, &c[0]);
    // The tensor is the paper's (poissosc) with p = Γ.
    let m: Vec<Vec<String>> = t
        .matrix()
        .iter()
        .map(|r| {
            r.iter()
                .map(|p| p.display(&t.coordinates().symbols()).to_string())
                .collect()
        })
        .collect();
    assert_eq!(
        m,
        [
            ["0", "-Py", "Px"],
            ["Py", "0", "-Gamma"],
            ["-Px", "Gamma", "0"]
        ]
    );
    let v = t.eval_f64(&[1.0, 2.0, 3.0], &[0.5]).unwrap();
    assert_eq!(v[1][2], -0.5);
    assert_eq!(v[0][1], -3.0);
}

#[test]
fn circulation_equations_split_into_lie_poisson_and_kutta_zhukowski() {
    let t = circulation();
    let eq = Equations::derive(&t, &Hamiltonian::Kinetic);
    assert_eq!(
        eq.to_text(),
        "Pi' = Px*Vy - Py*Vx\nPx' = Py*Omega - Gamma*Vy\nPy' = -Px*Omega + Gamma*Vx\n"
    );
    let s = t.coordinates().symbols();
    let mag: Vec<String> = (0..3)
        .map(|i| eq.magnetic_part(i).display(&s).to_string())
        .collect();
    // Γ b₃ × V = Γ (−V_y, V_x).
    assert_eq!(mag, ["0", "-Gamma*Vy", "Gamma*Vx"]);
    let lp: Vec<String> = (0..3)
        .map(|i| eq.lie_poisson_part(i).display(&s).to_string())
        .collect();
    assert_eq!(lp, ["Px*Vy - Py*Vx", "Py*Omega", "-Px*Omega"]);
    assert!(eq.energy_rate().is_zero());
    // dC/dt is zero for the Casimir whatever the gradient.
    let c = &t.casimirs(2).unwrap()[0];
    assert!(eq.time_derivative(c).is_zero());
    // A function that is not a Casimir is not conserved.
    assert!(!eq.time_derivative(&Polynomial::var(0)).is_zero());
}

#[test]
fn free_rigid_body_gives_euler_equations() {
    // H = ½ (m1²/1 + m2²/2 + m3²/3).
    let mass = Matrix::from_i64(&[&[1, 0, 0], &[0, 2, 0], &[0, 0, 3]]).unwrap();
    let h = Hamiltonian::kinetic_polynomial(&mass, 3).unwrap();
    let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, names(&["m1", "m2", "m3"]))
        .expect("one dual name per basis element");
    let eq = Equations::derive(&t, &Hamiltonian::Polynomial(h.clone()));
    // ṁ = m × ω with ω_i = m_i / I_i: ṁ1 = (1/I3 − 1/I2) m2 m3 = −1/6 m2 m3, etc.
    assert_eq!(
        eq.to_text(),
        "m1' = -1/6*m2*m3\nm2' = 2/3*m1*m3\nm3' = -1/2*m1*m2\n"
    );
    assert!(eq.energy_rate().is_zero());
    assert!(eq.time_derivative(&h).is_zero());
    let c = &t.casimirs(2).unwrap()[0];
    assert!(eq.time_derivative(c).is_zero());
}

#[test]
fn magnetic_term_that_is_not_a_cocycle_breaks_jacobi() {
    let g = families::se2()
        .direct_sum(&Algebra::abelian(["t"]).unwrap())
        .unwrap();
    let t = PoissonTensor::lie_poisson(&g, Sign::Minus, names(&["Pi", "Px", "Py", "s"]))
        .expect("one dual name per basis element")
        .with_magnetic(
            names(&["k"]),
            vec![TwoForm::wedge(4, 1, 3)],
            TwoForm::zero(4),
        )
        .expect("one form per parameter");
    let fails = t.check_jacobi();
    assert_eq!(fails.len(), 1);
    assert_eq!(fails[0].triple, ["Pi", "Py", "s"]);
    // Second way: for Λ = Λ_LP − B with constant B the Schouten component is minus the cocycle
    // residual of B: δB(Omega, Vy, t) = B([Omega, Vy], t) = B(−Vx, t) = −k, so [Λ,Λ] = k.
    assert_eq!(fails[0].residual, "k");
    assert_eq!(t.casimirs(2), Err(CasimirError::NotPoisson));
}

#[test]
fn bad_mass_matrices_and_oversized_searches_are_refused() {
    let singular = Matrix::from_i64(&[&[1, 1], &[1, 1]]).unwrap();
    assert_eq!(
        Hamiltonian::kinetic_polynomial(&singular, 2),
        Err(MassError::NotPositiveDefinite {
            order: 2,
            minor: Rational::ZERO
        })
    );
    let indefinite = Matrix::from_i64(&[&[1, 0], &[0, -1]]).unwrap();
    assert!(matches!(
        Hamiltonian::kinetic_polynomial(&indefinite, 2),
        Err(MassError::NotPositiveDefinite { order: 2, .. })
    ));
    let asym = Matrix::from_i64(&[&[1, 2], &[0, 1]]).unwrap();
    assert_eq!(
        Hamiltonian::kinetic_polynomial(&asym, 2)
            .unwrap_err()
            .to_string(),
        "the mass matrix is not symmetric: entry (1, 2) differs from (2, 1)"
    );
    let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, names(&["a", "b", "c"]))
        .expect("one dual name per basis element");
    // so(3) in this basis is graded by (ℤ/2)²: the limit is one of each of the four blocks.
    let e = t.casimirs(200).unwrap_err().to_string();
    assert!(e.starts_with("degree 200 in 3 variables needs 343"), "{e}");
    assert!(
        e.contains("unknown coefficients in the largest of its 4 blocks (the monomials of one weight under the grading of the basis, of 1373700 in all); the limit is 20000 per block"),
        "{e}"
    );
}

#[test]
fn tensors_with_mismatched_sizes_are_refused_when_built() {
    let se2 = families::se2();
    let e = PoissonTensor::lie_poisson(&se2, Sign::Minus, names(&["Pi", "Px"])).unwrap_err();
    assert_eq!(
        e,
        lie::PoissonError::Shape {
            what: "the dual coordinate names",
            expected: 3,
            found: 2
        }
    );
    assert!(e.to_string().contains("2 given, but 3 are needed"), "{e}");
    let t = PoissonTensor::lie_poisson(&se2, Sign::Minus, names(&["Pi", "Px", "Py"])).unwrap();
    // Two parameters, one form.
    let e = t
        .clone()
        .with_magnetic(
            names(&["a", "b"]),
            vec![TwoForm::wedge(3, 1, 2)],
            TwoForm::zero(3),
        )
        .unwrap_err();
    assert!(
        matches!(
            e,
            lie::PoissonError::Shape {
                expected: 2,
                found: 1,
                ..
            }
        ),
        "{e:?}"
    );
    // A form on the wrong dimension.
    let e = t
        .with_magnetic(
            names(&["a"]),
            vec![TwoForm::wedge(4, 1, 2)],
            TwoForm::zero(3),
        )
        .unwrap_err();
    assert!(
        matches!(
            e,
            lie::PoissonError::Shape {
                expected: 3,
                found: 4,
                ..
            }
        ),
        "{e:?}"
    );
}

/// A tensor at parameter values: a family with a parameter in a denominator and a magnetic term
/// with monomials (`Gamma/m`, `rho*Gamma`, `Gamma`), set at several values. Second way: each entry
/// of the tensor at the values is the original entry with the values substituted, and its
/// Casimirs bracket to zero with every coordinate.
#[test]
fn a_tensor_at_parameter_values_is_its_entries_at_those_values() {
    let model = lie::spec_file::load(
        "algebra B { param I; basis e1, e2, e3; dual m1, m2, m3; \
         [e3, e1] = e1/I; [e3, e2] = e2; [e1, e2] = 0; }\n\
         system S on B { magnetic (e1, e3) = Gamma/m + rho*Gamma + Gamma; \
         hamiltonian 1/2*m1^2 + 1/2*m2^2 + 1/2*m3^2; }",
    )
    .unwrap();
    let t = &model.systems.iter().find(|s| s.name == "S").unwrap().tensor;
    let c = t.coordinates().clone();
    assert_eq!(c.parameters.len(), 4, "{:?}", c.parameters);
    let q = |n, d| Rational::new(n, d).unwrap();
    for values in [
        vec![q(1, 1), q(1, 1), q(2, 1), q(3, 1)],
        vec![q(-2, 3), q(5, 1), q(-1, 2), q(0, 1)],
        vec![q(7, 1), q(0, 1), q(1, 3), q(1, 1)],
    ] {
        let at = t.at_parameters(&values).unwrap();
        assert!(at.algebra().is_some());
        for i in 0..t.dim() {
            for j in 0..t.dim() {
                let want = lie::stability::with_parameters(&t.entry(i, j), &c, &values).unwrap();
                assert_eq!(at.entry(i, j), want, "Λ_{i}{j} at {values:?}");
            }
        }
        for cas in at.casimirs(2).unwrap() {
            assert!(cas.variables().iter().all(|v| *v < c.dual.len()), "{cas:?}");
            assert_casimir(&at, &cas);
        }
    }
    // 0 is no value for a parameter in a denominator (I of the brackets, m of the magnetic term).
    let index = |name: &str| c.parameters.iter().position(|p| p == name).unwrap();
    for zero in ["I", "m"] {
        let mut values = vec![Rational::ONE; 4];
        values[index(zero)] = Rational::ZERO;
        assert!(t.at_parameters(&values).is_none(), "{zero} = 0");
    }
    assert!(
        t.at_parameters(&[Rational::ONE]).is_none(),
        "one value for four parameters"
    );
}
