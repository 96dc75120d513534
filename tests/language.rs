//! The spec language's building blocks and parameters in denominators, each checked against an
//! answer reached another way: the core's constructors, the definition of the (co)adjoint
//! representation, hand-written equations of motion.

use lie::{families, Algebra, Hamiltonian, Rational};

fn load(text: &str) -> lie::spec_file::Model {
    match lie::spec_file::load(text) {
        Ok(m) => m,
        Err(e) => panic!("{:?}", e.errors()),
    }
}

const HEAVY_TOP: &str = "
algebra Se3 = semidirect(so(3), standard) {
    basis e1, e2, e3, f1, f2, f3;
    dual M1, M2, M3, G1, G2, G3;
}
system HeavyTop on Se3 {
    hamiltonian 1/2*M1^2/I1 + 1/2*M2^2/I2 + 1/2*M3^2/I3 + m*g*l*G3;
}";

/// The Euler–Poisson equations written by hand: Ṁ = M × Ω + m g l Γ × χ, Γ̇ = Γ × Ω with
/// Ω_i = M_i / I_i and χ = e3.
fn euler_poisson(x: &[f64; 6], p: &[f64; 6]) -> [f64; 6] {
    let (m, gam) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let om = [m[0] / p[0], m[1] / p[1], m[2] / p[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let mgl = p[3] * p[4] * p[5];
    let a = cross(m, om);
    let b = cross(gam, [0.0, 0.0, 1.0]);
    let c = cross(gam, om);
    [
        a[0] + mgl * b[0],
        a[1] + mgl * b[1],
        a[2] + mgl * b[2],
        c[0],
        c[1],
        c[2],
    ]
}

#[test]
fn a_parameter_in_a_denominator_gives_the_euler_poisson_equations() {
    let model = load(HEAVY_TOP);
    let s = model.system("HeavyTop").unwrap();
    let eq = s.equations();
    assert_eq!(
        eq.coordinates().parameters,
        ["I1", "I2", "I3", "m", "g", "l"]
    );
    assert!(eq.energy_rate().is_zero());
    let Hamiltonian::Polynomial(h) = &s.hamiltonian else {
        panic!("polynomial")
    };
    assert!(!h.is_polynomial());
    // At several points and parameter values, exactly: the right-hand sides at rational
    // points against the hand-written equations evaluated in f64 (the rationals are exact in
    // binary, so the comparison is to rounding).
    let points = [
        (
            [1.0, 0.5, -2.0, 0.25, 0.75, -1.0],
            [1.0, 2.0, 4.0, 1.0, 9.75, 0.125],
        ),
        (
            [-3.0, 1.5, 0.5, 1.0, -0.5, 2.0],
            [0.5, 0.25, 8.0, 2.0, 1.0, 3.0],
        ),
    ];
    for (x, p) in points {
        let want = euler_poisson(&x, &p);
        let point: Vec<f64> = x.iter().chain(p.iter()).copied().collect();
        for (i, w) in want.iter().enumerate() {
            let got = eq.rhs(i).eval_f64(&point).unwrap();
            assert!((got - w).abs() < 1e-12, "rhs {i}: {got} vs {w}");
        }
    }
    // The Casimirs of se(3)* do not depend on the Hamiltonian: |Γ|² and M·Γ.
    let cas = s.tensor.casimirs(2).unwrap();
    let names = eq.coordinates().symbols();
    let shown: Vec<String> = cas.iter().map(|c| c.display(&names).to_string()).collect();
    assert_eq!(shown, ["M1*G1 + M2*G2 + M3*G3", "G1^2 + G2^2 + G3^2"]);
}

mod generated {
    lie::spec! {
        /// se(3) = so(3) ⋉ ℝ³, from building blocks.
        pub algebra Se3 = semidirect(so(3), standard) {
            basis e1, e2, e3, f1, f2, f3;
            dual M1, M2, M3, G1, G2, G3;
        }
        /// The heavy top, its moments of inertia in denominators.
        pub system HeavyTop on Se3 {
            hamiltonian 1/2*M1^2/I1 + 1/2*M2^2/I2 + 1/2*M3^2/I3 + m*g*l*G3;
        }
    }

    #[test]
    fn the_macro_takes_blocks_and_denominators() {
        assert_eq!(
            Se3::algebra(),
            lie::families::se3()
                .renamed(["e1", "e2", "e3", "f1", "f2", "f3"])
                .unwrap()
        );
        let p = [1.0, 2.0, 4.0, 1.0, 9.75, 0.125];
        let top = HeavyTop::new(p[0], p[1], p[2], p[3], p[4], p[5]).unwrap();
        // A moment of inertia of 0 stands in a denominator: refused, not divided by.
        let e = HeavyTop::new(1.0, 0.0, 4.0, 1.0, 9.75, 0.125).unwrap_err();
        assert!(e.to_string().contains("I2"), "{e}");
        assert!(HeavyTop::new(1.0, 2.0, 4.0, 0.0, 9.75, 0.125).is_ok());
        let x = [1.0, 0.5, -2.0, 0.25, 0.75, -1.0];
        let want = super::euler_poisson(&x, &p);
        let got = top.rhs(&x);
        for i in 0..6 {
            assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} vs {want:?}");
        }
        // H at x, by hand.
        let h = 0.5 * (x[0] * x[0] / p[0] + x[1] * x[1] / p[1] + x[2] * x[2] / p[2])
            + p[3] * p[4] * p[5] * x[5];
        assert!((top.energy(&x) - h).abs() < 1e-12);
    }
}

/// `{C, μ_i} = Σ_jk ∂C/∂μ_j c_ji^k μ_k` from the structure constants alone (the minus bracket).
fn commutes_with_every_coordinate(g: &Algebra, c: &lie::Polynomial) -> bool {
    let n = g.dim();
    (0..n).all(|i| {
        let mut s = lie::Polynomial::zero();
        for j in 0..n {
            let d = c.derivative(j);
            for (k, v) in g.bracket_basis(j, i) {
                s = &s + &(&d * &lie::Polynomial::var(*k)).scale(v);
            }
        }
        s.is_zero()
    })
}

/// True when `c` is a linear combination of `basis`.
fn in_span(basis: &[lie::Polynomial], c: &lie::Polynomial) -> bool {
    let mut monos: Vec<lie::Monomial> = Vec::new();
    let mut vec_of = |p: &lie::Polynomial| {
        let mut v = Vec::new();
        for (mo, co) in p.terms() {
            let idx = monos.iter().position(|x| x == mo).unwrap_or_else(|| {
                monos.push(mo.clone());
                monos.len() - 1
            });
            v.push((idx, co.clone()));
        }
        lie::linalg::canonicalize(v)
    };
    let rows: Vec<_> = basis.iter().map(&mut vec_of).collect();
    let target = vec_of(c);
    let mut e = lie::linalg::Echelon::new(monos.len());
    for r in rows {
        e.insert(r);
    }
    e.reduce(&target).is_empty()
}

#[test]
fn the_galilei_and_bargmann_casimirs_are_the_known_ones() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/galilei.lie"
    ))
    .unwrap();
    let m = load(&text);
    let parse = |s: &str, names: &[String]| lie::spec_file::parse_polynomial(s, names).unwrap();
    // Galilei(2+1): ‖p‖² and the planar k ∧ p; Bargmann: the mass m, the mass shell
    // 2hm − ‖p‖² and the spin jm + k ∧ p (literature: Lévy-Leblond; Bose 1995 for 2+1).
    for (alg, known) in [
        ("Galilei", vec!["p1^2 + p2^2", "k1*p2 - k2*p1"]),
        (
            "Bargmann",
            vec!["m", "2*h*m - p1^2 - p2^2", "j*m + k1*p2 - k2*p1"],
        ),
    ] {
        let a = m.algebra(alg).unwrap();
        let sys = lie::spec_file::implicit_system(a);
        let cas = sys.tensor.casimirs(3).unwrap();
        let names = sys.tensor.coordinates().symbols().names().to_vec();
        for k in &known {
            let c = parse(k, &names);
            assert!(commutes_with_every_coordinate(&a.algebra, &c), "{alg}: {k}");
            assert!(in_span(&cas, &c), "{alg}: {k} not among {cas:?}");
        }
        // And every Casimir found commutes, checked the second way.
        for c in &cas {
            assert!(
                commutes_with_every_coordinate(&a.algebra, c),
                "{alg}: {c:?}"
            );
        }
    }
    // H² of Galilei(2+1) is three-dimensional (mass, the exotic K1∧K2, and J∧H).
    let g = &m.algebra("Galilei").unwrap().algebra;
    assert_eq!(g.second_cohomology().dim(), 3);
}

/// The README's example of every building block loads as it is printed there.
#[test]
fn the_readmes_building_blocks_load() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let start = readme
        .find("One example per block:")
        .expect("the README shows the blocks");
    let rest = &readme[start..];
    let open = rest.find("```text\n").unwrap() + "```text\n".len();
    let close = rest[open..].find("```").unwrap();
    let block: String = rest[open..open + close]
        .lines()
        .map(|l| l.strip_prefix("  ").unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n");
    let m = load(&block);
    assert_eq!(m.algebras.len(), 6);
    assert_eq!(
        m.algebra("Se3").unwrap().algebra,
        families::se3()
            .renamed(["e1", "e2", "e3", "f1", "f2", "f3"])
            .unwrap()
    );
}

/// The same in 3+1 dimensions: H²(Galilei) is one-dimensional (the mass), and the Bargmann
/// algebra has the mass m, the mass shell 2hm − ‖p‖² and the spin ‖m j − k × p‖².
#[test]
fn the_galilei_and_bargmann_algebras_of_3_plus_1_dimensions() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/galilei3.lie"
    ))
    .unwrap();
    let m = load(&text);
    let g = &m.algebra("Galilei").unwrap().algebra;
    assert_eq!(g.dim(), 10);
    assert_eq!(g.second_cohomology().dim(), 1);
    let b = m.algebra("Bargmann").unwrap();
    let sys = lie::spec_file::implicit_system(b);
    let names = sys.tensor.coordinates().symbols().names().to_vec();
    let spin = "(m*j1 - k2*p3 + k3*p2)^2 + (m*j2 - k3*p1 + k1*p3)^2 + (m*j3 - k1*p2 + k2*p1)^2";
    let cas = sys.tensor.casimirs(4).unwrap();
    for k in ["m", "2*h*m - p1^2 - p2^2 - p3^2", spin] {
        let c = lie::spec_file::parse_polynomial(k, &names).unwrap();
        assert!(commutes_with_every_coordinate(&b.algebra, &c), "{k}");
        assert!(in_span(&cas, &c), "{k}");
    }
    // The spin without its boost term is not invariant: the check can fail.
    let wrong = lie::spec_file::parse_polynomial("j1^2 + j2^2 + j3^2", &names).unwrap();
    assert!(!commutes_with_every_coordinate(&b.algebra, &wrong));
}

/// Kirchhoff's equations for an ellipsoid, against Ṁ = M × Ω + P × V, Ṗ = P × Ω written by hand
/// (Ω = M/I, V = P/m); the Casimirs ‖P‖² and M·P.
#[test]
fn kirchhoffs_equations_for_an_ellipsoid() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/kirchhoff.lie"
    ))
    .unwrap();
    let s = load(&text).system("Ellipsoid").unwrap();
    let eq = s.equations();
    assert_eq!(
        eq.coordinates().parameters,
        ["I1", "I2", "I3", "m1", "m2", "m3"]
    );
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let x = [0.5, -1.0, 2.0, 1.5, 0.25, -0.75];
    let p = [1.0, 2.0, 4.0, 3.0, 0.5, 8.0];
    let (mm, pp) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let om = [mm[0] / p[0], mm[1] / p[1], mm[2] / p[2]];
    let v = [pp[0] / p[3], pp[1] / p[4], pp[2] / p[5]];
    let (a, b, c) = (cross(mm, om), cross(pp, v), cross(pp, om));
    let want = [a[0] + b[0], a[1] + b[1], a[2] + b[2], c[0], c[1], c[2]];
    let point: Vec<f64> = x.iter().chain(&p).copied().collect();
    for (i, w) in want.iter().enumerate() {
        let got = eq.rhs(i).eval_f64(&point).unwrap();
        assert!((got - w).abs() < 1e-12, "rhs {i}: {got} vs {w}");
    }
    let names = eq.coordinates().symbols();
    let shown: Vec<String> = s
        .tensor
        .casimirs(2)
        .unwrap()
        .iter()
        .map(|c| c.display(&names).to_string())
        .collect();
    assert_eq!(shown, ["M1*P1 + M2*P2 + M3*P3", "P1^2 + P2^2 + P3^2"]);
}

/// A magnetic term is accepted exactly when the Schouten bracket [Λ, Λ] of the whole tensor
/// vanishes: the cocycle check the spec language runs against the explicit Schouten check, over
/// every two-form with entries in {−1, 0, 1} on three pairs of a 4-dimensional algebra.
#[test]
fn the_cocycle_check_agrees_with_the_schouten_bracket() {
    let alg =
        "algebra G { basis Omega, Vx, Vy, t; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; [Vx, Vy] = t; }";
    let pairs = [
        ("Omega", "t"),
        ("Vx", "Vy"),
        ("Vx", "t"),
        ("Vy", "t"),
        ("Omega", "Vx"),
    ];
    let mut accepted = 0;
    for code in 0..3i64.pow(pairs.len() as u32) {
        let mut c = code;
        let mut lines = String::new();
        for (a, b) in pairs {
            let v = c % 3 - 1;
            c /= 3;
            if v != 0 {
                lines.push_str(&format!("magnetic ({a}, {b}) = {v}*k; "));
            }
        }
        let text = format!("{alg} system S on G {{ {lines} hamiltonian kinetic; }}");
        let ok = lie::spec_file::load(&text).is_ok();
        // The explicit check, on the tensor built without the language.
        let g = load(alg).algebra("G").unwrap().algebra.clone();
        let mut form = lie::TwoForm::zero(4);
        let mut c = code;
        for (a, b) in pairs {
            let v = c % 3 - 1;
            c /= 3;
            form.set(g.index(a).unwrap(), g.index(b).unwrap(), Rational::from(v));
        }
        let dual: Vec<String> = ["p", "x", "y", "z"].map(String::from).to_vec();
        let t = lie::PoissonTensor::lie_poisson(&g, lie::Sign::Minus, dual)
            .unwrap()
            .with_magnetic(vec!["k".into()], vec![form], lie::TwoForm::zero(4))
            .unwrap();
        assert_eq!(ok, t.check_jacobi().is_empty(), "{text}");
        accepted += ok as usize;
    }
    // Both kinds occur.
    assert!(accepted > 1 && accepted < 243, "{accepted}");
}

/// Chaplygin's heavy body with circulation, in the form of Borisov and Mamaev: the equations the
/// spec derives are Newton's and Euler's laws written by hand (the Kutta–Zhukowski force
/// Γ (−V_y, V_x), the weight less buoyancy −W γ, the torque of the weight G at (a, b) about the
/// centroid, and the vertical γ turning with the body), and the only Casimir is |γ|².
#[test]
fn chaplygins_heavy_body_obeys_newtons_and_eulers_laws() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/chaplygin.lie"
    ))
    .unwrap();
    let s = load(&text).system("Chaplygin").unwrap();
    let eq = s.equations();
    assert_eq!(
        eq.coordinates().parameters,
        ["I", "m1", "m2", "Gamma", "W", "G", "a", "b"]
    );
    assert!(eq.energy_rate().is_zero());
    let points = [
        (
            [0.5, -1.0, 2.0, 0.6, 0.8],
            [1.0, 2.0, 4.0, 0.5, 3.0, 2.0, 0.25, -0.125],
        ),
        (
            [-2.0, 0.25, 1.5, -1.0, 0.0],
            [0.5, 8.0, 1.0, -3.0, 1.0, 0.5, 0.0, 2.0],
        ),
    ];
    for (x, p) in points {
        let [pi, px, py, gx, gy] = x;
        let [i, m1, m2, gamma, w, g, a, b] = p;
        let (om, vx, vy) = (pi / i, px / m1, py / m2);
        // r × F for F = −G γ at r = (a, b); P × V; the force in the turning frame.
        let torque = -g * (a * gy - b * gx);
        let want = [
            px * vy - py * vx + torque,
            om * py - gamma * vy - w * gx,
            -om * px + gamma * vx - w * gy,
            om * gy,
            -om * gx,
        ];
        let point: Vec<f64> = x.iter().chain(&p).copied().collect();
        for (k, want) in want.iter().enumerate() {
            let got = eq.rhs(k).eval_f64(&point).unwrap();
            assert!((got - want).abs() < 1e-12, "rhs {k}: {got} vs {want}");
        }
    }
    let names = eq.coordinates().symbols();
    let shown: Vec<String> = s
        .tensor
        .casimirs(3)
        .unwrap()
        .iter()
        .map(|c| c.display(&names).to_string())
        .collect();
    assert_eq!(shown, ["Gx^2 + Gy^2"]);
}

/// Chaplygin's theorem for a circular body: it does not fall but drifts horizontally, on average
/// at W/Γ, whatever its spin. The velocity seen from the body, V = P/m, is turned into space by
/// the vertical γ the simulation carries (e_X = (γ_y, −γ_x), e_Y = γ in the body) and averaged
/// over whole periods 2π m/Γ of the oscillation about the drift.
#[test]
fn a_circular_heavy_body_with_circulation_drifts_horizontally_at_w_over_gamma() {
    use std::f64::consts::PI;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/chaplygin.lie"
    ))
    .unwrap();
    let s = load(&text).system("Chaplygin").unwrap();
    let (m, gamma, w) = (1.0, 2.0 * PI, 3.0 * PI);
    let params = [
        ("I", 0.5),
        ("m1", m),
        ("m2", m),
        ("Gamma", gamma),
        ("W", w),
        ("G", 0.0),
        ("a", 0.0),
        ("b", 0.0),
    ];
    let opts = lie_cli::simulate::Simulation {
        // Spinning at Π/I = 1.4, tilted, starting at rest.
        mu0: vec![0.7, 0.0, 0.0, 0.6, 0.8],
        t_end: 5.0,
        dt: 0.0005,
        method: lie_cli::simulate::Method::Rk4,
        params: params.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        ..lie_cli::simulate::simulation(&s)
    };
    let t = opts.run().unwrap().0;
    let space = |mu: &[f64]| {
        let (vx, vy) = (mu[1] / m, mu[2] / m);
        (vx * mu[4] - vy * mu[3], vx * mu[3] + vy * mu[4])
    };
    let (mut x, mut y) = (0.0, 0.0);
    for pair in t.samples.windows(2) {
        let (a, b) = (space(&pair[0].mu), space(&pair[1].mu));
        let h = pair[1].t - pair[0].t;
        x += h * (a.0 + b.0) / 2.0;
        y += h * (a.1 + b.1) / 2.0;
    }
    let end = t.samples.last().unwrap().t;
    assert!((end - 5.0).abs() < 1e-9, "{end}");
    // 2π m/Γ = 1: five whole periods.
    assert!((x / end - w / gamma).abs() < 1e-5, "horizontal {}", x / end);
    assert!((y / end).abs() < 1e-5, "vertical {}", y / end);
}

/// The parameter values where the Casimirs change: Chaplygin's body at Γ = 0 (no circulation) has
/// a generic rank of 2, not 4, and the quadratic Casimirs ‖P‖², |γ|², P·γ and P × γ (three
/// independent: (P·γ)² + (P × γ)² = ‖P‖²|γ|²), each checked against the hand-written bracket at
/// Γ = 0 ({Π, ·} turns P and γ, {Px, Py} = 0); the circulation system at
/// Γ = 0 keeps its rank and its one Casimir, so nothing is reported.
#[test]
fn the_casimirs_change_where_the_circulation_vanishes() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/chaplygin.lie"
    ))
    .unwrap();
    let s = load(&text).system("Chaplygin").unwrap();
    let generic = s.tensor.casimirs(2).unwrap();
    assert_eq!(generic.len(), 1);
    let special = s.tensor.special_values(2, &generic);
    assert_eq!(special.len(), 1);
    let v = &special[0];
    assert_eq!(s.tensor.coordinates().parameters[v.parameter], "Gamma");
    assert_eq!(v.value, Rational::ZERO);
    assert_eq!(v.generic_rank, 2);
    assert_eq!(v.casimirs.len(), 4);
    // The bracket at Γ = 0 written by hand on (Π, Px, Py, Gx, Gy): {Π, Px} = −Py, {Π, Py} = Px,
    // {Π, Gx} = −Gy, {Π, Gy} = Gx, every other pair 0 (the minus Lie–Poisson bracket).
    let var = |k: usize| lie::Polynomial::var(k);
    let neg = |p: lie::Polynomial| p.scale(&Rational::from(-1));
    let mut lam = vec![vec![lie::Polynomial::zero(); 5]; 5];
    for (a, val) in [(1, neg(var(2))), (2, var(1)), (3, neg(var(4))), (4, var(3))] {
        lam[0][a] = val.clone();
        lam[a][0] = neg(val);
    }
    for c in &v.casimirs {
        for j in 0..5 {
            let mut b = lie::Polynomial::zero();
            for (i, row) in lam.iter().enumerate() {
                b = &b + &(&c.derivative(i) * &row[j]);
            }
            assert!(b.is_zero(), "{c:?} with coordinate {j}");
        }
    }
    let circulation = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/circulation.lie"
    ))
    .unwrap();
    let c = load(&circulation).system("Circulation").unwrap();
    let generic = c.tensor.casimirs(2).unwrap();
    assert!(c.tensor.special_values(2, &generic).is_empty());
}

fn contraction() -> lie::spec_file::Model {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/specs/contraction.lie"
    ))
    .unwrap();
    load(&text)
}

/// A parameter in the brackets: the family g_eps is so(3) at eps = 1 and se(2) at eps = 0 (each
/// compared with the core's constructor), its Euler equations are the hand-written ones, and its
/// Casimir eps m1² + m2² + m3² specializes to each algebra's own.
#[test]
fn a_family_with_a_parameter_in_its_brackets_contracts_so3_to_se2() {
    let model = contraction();
    let f = &model.family("Contraction").unwrap().family;
    assert_eq!(f.parameters(), ["eps"]);
    let at = |v: i64| f.at(&[Rational::from(v)]).unwrap();
    assert_eq!(at(1), families::so3().renamed(["e1", "e2", "e3"]).unwrap());
    // se(2) = span{Omega, Vx, Vy}: e1 = Omega, e2 = Vx, e3 = Vy.
    assert_eq!(at(0), families::se2().renamed(["e1", "e2", "e3"]).unwrap());
    assert!(at(-1).is_semisimple() && !at(0).is_semisimple());
    // Euler's equations, written by hand: m' = m × Ω with the eps-twisted cross product.
    let s = model.system("Euler").unwrap();
    let eq = s.equations();
    assert_eq!(eq.coordinates().parameters, ["eps", "I1", "I2", "I3"]);
    for (x, p) in [
        ([1.0, 0.5, -2.0], [1.0, 1.0, 2.0, 4.0]),
        ([-3.0, 1.5, 0.25], [0.0, 0.5, 0.25, 8.0]),
        ([0.5, -1.0, 2.0], [-2.0, 3.0, 1.0, 0.5]),
    ] {
        let [m1, m2, m3] = x;
        let [eps, i1, i2, i3] = p;
        let want = [
            m2 * m3 * (1.0 / i3 - 1.0 / i2),
            m1 * m3 * (1.0 / i1 - eps / i3),
            m1 * m2 * (eps / i2 - 1.0 / i1),
        ];
        let point: Vec<f64> = x.iter().chain(p.iter()).copied().collect();
        for (i, w) in want.iter().enumerate() {
            let got = eq.rhs(i).eval_f64(&point).unwrap();
            assert!(
                (got - w).abs() < 1e-12,
                "rhs {i} at {point:?}: {got} vs {w}"
            );
        }
    }
    // The Casimir: found in m and eps together (degree 3), it brackets to zero with every
    // coordinate, and at eps = 1 and 0 it is the Casimir the algebra's own search finds.
    let c = s.tensor.casimirs(3).unwrap();
    assert_eq!(c.len(), 1);
    let names = eq.coordinates().symbols();
    assert_eq!(c[0].display(&names).to_string(), "m1^2*eps + m2^2 + m3^2");
    for j in 0..3 {
        let mu = lie::Polynomial::var(s.tensor.coordinates().mu(j));
        assert!(s.tensor.bracket(&c[0], &mu).is_zero());
    }
    let eps = s.tensor.coordinates().param(0);
    for v in [1, 0] {
        let t = lie::PoissonTensor::lie_poisson(
            &at(v),
            lie::Sign::Minus,
            eq.coordinates().dual.clone(),
        )
        .unwrap();
        let own = t.casimirs(2).unwrap();
        let value = lie::Polynomial::constant(Rational::from(v));
        assert_eq!(own, vec![c[0].substitute(eps, &value)], "eps = {v}");
    }
}

/// Bianchi's family [e3, e1] = e1, [e3, e2] = h e2: no polynomial Casimir for generic h, and at
/// h = 0 the Casimir m2 appears (the answer changes there, and the toolkit says so). The value
/// h = -1 (where m1 m2 is a Casimir) is not probed: only 0 is.
#[test]
fn a_family_reports_the_parameter_value_where_its_casimirs_change() {
    let m = load(
        "algebra B { param h; basis e1, e2, e3; dual m1, m2, m3; [e3, e1] = e1; [e3, e2] = h*e2; }",
    );
    let s = m.system("B").unwrap();
    let c = s.tensor.casimirs(3).unwrap();
    assert!(c.is_empty());
    let special = s.tensor.special_values(3, &c);
    assert_eq!(special.len(), 1);
    let names = s.tensor.coordinates().symbols();
    let shown: Vec<String> = special[0]
        .casimirs
        .iter()
        .map(|p| p.display(&names).to_string())
        .collect();
    assert!(shown.iter().any(|c| c == "m2"), "{shown:?}");
    // A second way: at h = 0 the algebra has rational constants and its own search agrees; at
    // h = -1 the search there finds m1 m2.
    for (h, want) in [(0, "m2"), (-1, "m1*m2")] {
        let a = m
            .family("B")
            .unwrap()
            .family
            .at(&[Rational::from(h)])
            .unwrap();
        let t = lie::PoissonTensor::lie_poisson(
            &a,
            lie::Sign::Minus,
            s.tensor.coordinates().dual.clone(),
        )
        .unwrap();
        let own = t.casimirs(2).unwrap();
        let own: Vec<String> = own
            .iter()
            .map(|p| p.display(&t.coordinates().symbols()).to_string())
            .collect();
        assert!(own.iter().any(|c| c == want), "h = {h}: {own:?}");
    }
}

/// A parameter in a cocycle value: the extension is a family, the oscillator algebra at c = 1
/// (the core's), se(2) ⊕ ℝ at c = 0; its Casimir 2Πpc + ‖P‖² is the oscillator's at c = 1; a
/// value that is not a cocycle for any c is refused with the residual in c.
#[test]
fn a_parameter_in_a_cocycle_value_gives_a_family_of_extensions() {
    let m = load(
        "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
         algebra Osc = extend Se2 { param c; central A; dual p; cocycle (Vx, Vy) = c*A; }
         algebra Osc2 = extend Se2 { param c; central A; dual p; cocycle (Vx, Vy) = c; }",
    );
    let f = &m.family("Osc").unwrap().family;
    assert_eq!(f, &m.family("Osc2").unwrap().family);
    assert_eq!(f.at(&[Rational::ONE]).unwrap(), families::oscillator());
    let at0 = f.at(&[Rational::ZERO]).unwrap();
    assert_eq!(at0.center().len(), 1);
    assert!(!at0.is_nilpotent());
    let s = m.system("Osc").unwrap();
    let c = s.tensor.casimirs(3).unwrap();
    let names = s.tensor.coordinates().symbols();
    let shown: Vec<String> = c.iter().map(|p| p.display(&names).to_string()).collect();
    assert!(
        shown.contains(&"2*Pi*p*c + Px^2 + Py^2".to_string()),
        "{shown:?}"
    );
    let osc = lie::PoissonTensor::lie_poisson(
        &families::oscillator(),
        lie::Sign::Minus,
        s.tensor.coordinates().dual.clone(),
    )
    .unwrap();
    let own: Vec<String> = osc
        .casimirs(2)
        .unwrap()
        .iter()
        .map(|p| p.display(&osc.coordinates().symbols()).to_string())
        .collect();
    assert!(own.contains(&"2*Pi*p + Px^2 + Py^2".to_string()), "{own:?}");
    let bad = lie::spec_file::load(
        "algebra B { basis e1, e2, e3; [e3, e1] = e1; [e3, e2] = e2; }
         algebra E = extend B { param c; central Z; cocycle (e1, e2) = c; }",
    )
    .unwrap_err();
    assert!(bad.errors()[0].message.contains("= 2*c*Z"), "{bad}");
    assert_eq!(bad.errors()[0].location.line, 2);
}

mod generated_family {
    lie::spec! {
        /// so(3) at eps = 1, se(2) at eps = 0.
        pub algebra Contraction {
            param eps;
            basis e1, e2, e3;
            dual m1, m2, m3;
            [e1, e2] = e3;
            [e2, e3] = eps*e1;
            [e3, e1] = e2;
        }
        /// Euler's equations on the family.
        pub system Euler on Contraction {
            hamiltonian 1/2*m1^2/I1 + 1/2*m2^2/I2 + 1/2*m3^2/I3;
        }
        algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
        /// A magnetic value in a product of parameters.
        system Rho on Se2 {
            magnetic (Vx, Vy) = rho*Gamma;
            hamiltonian 1/2*Pi^2 + 1/2*Px^2 + 1/2*Py^2;
        }
    }

    /// The macro's magnetic monomial is the spec's, and its right-hand side has ρΓ where the
    /// circulation has Γ: ṗx = Π py − ρΓ py, by hand.
    #[test]
    fn the_macro_takes_a_magnetic_product_of_parameters() {
        let text = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
            system Rho on Se2 { magnetic (Vx, Vy) = rho*Gamma; hamiltonian 1/2*Pi^2 + 1/2*Px^2 + 1/2*Py^2; }";
        assert_eq!(
            Rho::tensor(),
            super::load(text).system("Rho").unwrap().tensor
        );
        let (rho, gamma) = (2.0, 0.75);
        let sys = Rho::new(rho, gamma);
        let [pi, px, py] = [0.5, 1.0, -2.0];
        let got = sys.rhs(&[pi, px, py]);
        // Λ: {Pi, Px} = −Py, {Pi, Py} = Px, {Px, Py} = −ρΓ, with ∇H = (Π, Px, Py).
        let want = [
            -py * px + px * py,
            py * pi - rho * gamma * py,
            -px * pi + rho * gamma * px,
        ];
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} vs {want:?}");
        }
    }

    /// The macro's family and system are the spec file's, and the generated right-hand side is
    /// the hand-written one.
    #[test]
    fn the_macro_takes_a_family_and_its_parameters_are_fields() {
        let file = super::contraction();
        assert_eq!(
            &Contraction::family(),
            &file.family("Contraction").unwrap().family
        );
        assert_eq!(Euler::PARAMETERS, ["eps", "I1", "I2", "I3"]);
        assert_eq!(Euler::tensor(), file.system("Euler").unwrap().tensor);
        let (eps, i1, i2, i3) = (0.5, 1.0, 2.0, 4.0);
        let body = Euler::new(eps, i1, i2, i3).unwrap();
        let [m1, m2, m3] = [1.0, 0.5, -2.0];
        let want = [
            m2 * m3 * (1.0 / i3 - 1.0 / i2),
            m1 * m3 * (1.0 / i1 - eps / i3),
            m1 * m2 * (eps / i2 - 1.0 / i1),
        ];
        let got = body.rhs(&[m1, m2, m3]);
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} vs {want:?}");
        }
    }
}
