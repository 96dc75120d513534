//! Every verdict of the paper check, reached a second way: failures by an independent computation
//! (the paper's own defining equation, explicit matrices, the group commutator, the spec path of
//! the `lie` command), holds by the check itself plus the tests elsewhere.

use lie::groups::{j, omega, oscillator_cocycle, rotate, LieGroup, OscElement, Se2Element};
use lie::{families, AffineCoadjoint, PoissonTensor, Sign, TwoForm};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn the_report_has_the_expected_verdicts() {
    let claims = lie_cli::paper::check();
    let verdict: Vec<(&str, bool)> = claims.iter().map(|c| (c.label, c.holds())).collect();
    assert_eq!(
        verdict,
        [
            ("matse", true),
            ("appendix-bracket", false),
            ("lpbracket", true),
            ("liepoisson", true),
            ("eucpoisson", true),
            ("pbcoord", true),
            ("EoM", true),
            ("curvB", true),
            ("psiexpr", false),
            ("affactioncirc", false),
            ("orbits", false),
            ("groupcocycle", false),
            ("algcocycle", true),
            ("oscbracket", true),
            ("poissosc", false),
            ("prop:inc", false),
            ("eomosc", false),
        ]
    );
    let report = lie_cli::paper::report(&claims);
    assert!(report.ends_with("17 claims checked, 9 hold, 8 fail\n"));
    for line in report.lines().take(claims.len()) {
        assert!(
            line.ends_with(": holds") || line.contains(": FAILS — "),
            "{line}"
        );
    }
}

/// The matrix of ξ = (Ω, Vx, Vy) in the representation matse.
fn hat(xi: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -xi[0], xi[1]], [xi[0], 0.0, xi[2]], [0.0, 0.0, 0.0]]
}

fn commutator(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for k in 0..3 {
            c[i][k] = (0..3).map(|m| a[i][m] * b[m][k] - b[i][m] * a[m][k]).sum();
        }
    }
    c
}

#[test]
fn appendix_bracket_by_matrix_commutators() {
    let (x, y) = ([1.5, -4.5, 1.25], [-1.25, -3.0, -2.0]);
    let c = commutator(hat(x), hat(y));
    // Read (Ω, V) off the commutator matrix.
    let derived = [c[1][0], c[0][2], c[1][2]];
    let (j1, j2) = (j([x[1], x[2]]), j([y[1], y[2]]));
    let printed = [
        0.0,
        -x[0] * j2[0] + y[0] * j2[0],
        -x[0] * j2[1] + y[0] * j2[1],
    ];
    let corrected = [
        0.0,
        -x[0] * j2[0] + y[0] * j1[0],
        -x[0] * j2[1] + y[0] * j1[1],
    ];
    assert!((0..3).any(|k| !close(printed[k], derived[k], 1e-12)));
    assert!((0..3).all(|k| close(corrected[k], derived[k], 1e-12)));
}

/// ψ by the paper's own defining equation (bgpot):
/// B(e)(Ad_{g⁻¹}ξ, Ad_{g⁻¹}η) = ⟨dψ_ξ, η_SE(2)(g)⟩ with η_SE(2)(g) = d/dt exp(tη) g.
fn bgpot_defect(
    psi: impl Fn(&Se2Element) -> [f64; 3],
    gamma: f64,
    g: Se2Element,
    xi: [f64; 3],
    eta: [f64; 3],
) -> f64 {
    let gi = g.inverse();
    let (a, b) = (gi.ad(xi), gi.ad(eta));
    let lhs = gamma * (a[1] * b[2] - a[2] * b[1]);
    let psi_xi = |h: &Se2Element| {
        let p = psi(h);
        p[0] * xi[0] + p[1] * xi[1] + p[2] * xi[2]
    };
    let e = 1e-5;
    let fwd = Se2Element::exp([e * eta[0], e * eta[1], e * eta[2]]).compose(&g);
    let bwd = Se2Element::exp([-e * eta[0], -e * eta[1], -e * eta[2]]).compose(&g);
    let rhs = (psi_xi(&fwd) - psi_xi(&bwd)) / (2.0 * e);
    lhs - rhs
}

#[test]
fn psiexpr_fails_its_own_defining_equation() {
    let gamma = 0.8;
    let printed = |g: &Se2Element| {
        let jx = j(g.x);
        [
            -gamma / 4.0 * (g.x[0] * g.x[0] + g.x[1] * g.x[1]),
            gamma / 2.0 * jx[0],
            gamma / 2.0 * jx[1],
        ]
    };
    let corrected = |g: &Se2Element| {
        let jx = j(g.x);
        [
            -gamma / 2.0 * (g.x[0] * g.x[0] + g.x[1] * g.x[1]),
            gamma * jx[0],
            gamma * jx[1],
        ]
    };
    let g = Se2Element::new(0.6, [0.9, -0.4]);
    let mut worst_printed = 0.0f64;
    let mut worst_corrected = 0.0f64;
    for (xi, eta) in [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.3, -0.2, 0.7], [-0.5, 0.4, 0.1]),
    ] {
        worst_printed = worst_printed.max(bgpot_defect(printed, gamma, g, xi, eta).abs());
        worst_corrected = worst_corrected.max(bgpot_defect(corrected, gamma, g, xi, eta).abs());
    }
    assert!(worst_printed > 1e-2, "{worst_printed}");
    assert!(worst_corrected < 1e-8, "{worst_corrected}");
}

fn circulation() -> PoissonTensor {
    PoissonTensor::lie_poisson(
        &families::se2(),
        Sign::Minus,
        vec!["Pi".into(), "Px".into(), "Py".into()],
    )
    .expect("one dual name per basis element")
    .with_magnetic(
        vec!["Gamma".into()],
        vec![TwoForm::wedge(3, 1, 2)],
        TwoForm::zero(3),
    )
    .expect("one form per parameter")
}

/// The rank of the tangent vectors of an orbit together with the image of Λ(μ): 2 when the orbit
/// is tangent to the symplectic leaf, 3 when it leaves it.
fn rank_with_leaf(
    action: impl Fn(Se2Element, [f64; 3]) -> [f64; 3],
    mu: [f64; 3],
    gamma: f64,
) -> usize {
    let t = circulation();
    let l = t.eval_f64(&mu, &[gamma]).unwrap();
    let mut vecs: Vec<Vec<f64>> = (0..3).map(|k| (0..3).map(|i| l[i][k]).collect()).collect();
    let e = 1e-6;
    for b in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        let f = action(Se2Element::exp([e * b[0], e * b[1], e * b[2]]), mu);
        let g = action(Se2Element::exp([-e * b[0], -e * b[1], -e * b[2]]), mu);
        vecs.push((0..3).map(|i| (f[i] - g[i]) / (2.0 * e)).collect());
    }
    lie::numeric_rank(&vecs, 1e-6).unwrap()
}

#[test]
fn the_printed_affine_action_leaves_the_symplectic_leaves() {
    let gamma = 0.8;
    let act = |scale: f64| {
        move |g: Se2Element, mu: [f64; 3]| {
            let rp = rotate(g.theta, [mu[1], mu[2]]);
            let jx = j(g.x);
            let x2 = g.x[0] * g.x[0] + g.x[1] * g.x[1];
            [
                mu[0] - (rp[0] * jx[0] + rp[1] * jx[1]) - scale * gamma / 4.0 * x2,
                rp[0] + scale * gamma / 2.0 * jx[0],
                rp[1] + scale * gamma / 2.0 * jx[1],
            ]
        }
    };
    for mu in [[0.3, -0.7, 0.2], [-1.0, 0.4, 0.9]] {
        assert_eq!(
            rank_with_leaf(act(1.0), mu, gamma),
            3,
            "printed action is not tangent to the leaf"
        );
        assert_eq!(
            rank_with_leaf(act(2.0), mu, gamma),
            2,
            "corrected action is tangent to the leaf"
        );
    }
    // The generic affine action agrees with the corrected formula, and keeps the Casimir.
    let aff = AffineCoadjoint::for_tensor(&circulation(), &[gamma]).unwrap();
    let xi = [0.7, -0.3, 1.1];
    let mu = [0.2, 0.5, -0.6];
    let got = aff.act(&xi, &mu);
    let want = act(2.0)(Se2Element::exp(xi), mu);
    for i in 0..3 {
        assert!(close(got[i], want[i], 1e-12));
    }
    let cas = |m: &[f64]| 2.0 * m[0] * gamma + m[1] * m[1] + m[2] * m[2];
    assert!(close(cas(&got), cas(&mu), 1e-12));
}

#[test]
fn the_printed_closed_form_of_the_group_cocycle_is_not_a_cocycle() {
    // g = (π/2, (1, 0)), h = (1, (0.5, 2)), k = (−1.1, (1, 1)).
    let g = Se2Element::new(std::f64::consts::FRAC_PI_2, [1.0, 0.0]);
    let h = Se2Element::new(1.0, [0.5, 2.0]);
    let k = Se2Element::new(-1.1, [1.0, 1.0]);
    // The closed form depends on g alone: f(g) = x₀·J R_θ x₀; R_{π/2}(1, 0) = (0, 1), J(0, 1) = (1, 0).
    let f = |g: &Se2Element| {
        let r = rotate(g.theta, g.x);
        g.x[0] * j(r)[0] + g.x[1] * j(r)[1]
    };
    assert!(close(f(&g), 1.0, 1e-12));
    // Its cocycle defect is f(g) + f(gh) − f(g) − f(h) = f(gh) − f(h).
    let defect = f(&g) + f(&g.compose(&h)) - f(&g) - f(&h);
    assert!(defect.abs() > 0.5, "{defect}");
    // ω(x₀, R_θ y₀) satisfies the identity.
    let b = oscillator_cocycle;
    let d = b(&g, &h) + b(&g.compose(&h), &k) - b(&g, &h.compose(&k)) - b(&h, &k);
    assert!(d.abs() < 1e-12);
    assert!(close(
        b(&g, &h),
        omega([1.0, 0.0], rotate(g.theta, [0.5, 2.0])),
        1e-12
    ));
}

#[test]
fn the_oscillator_cocycle_is_twice_the_area_form_by_the_group_commutator() {
    // The group commutator g h g⁻¹ h⁻¹ of exp(tξ), exp(sη) has central part ≈ t s C(ξ, η).
    let (xi, eta) = ([0.3, 0.8, -0.2], [-0.5, 0.1, 0.6]);
    let t = 1e-4;
    let lift =
        |v: [f64; 3], t: f64| OscElement::new(Se2Element::exp([t * v[0], t * v[1], t * v[2]]), 0.0);
    let (g, h) = (lift(xi, t), lift(eta, t));
    let c = g.compose(&h).compose(&g.inverse()).compose(&h.inverse());
    let from_group = c.a / (t * t);
    let two_omega = 2.0 * omega([xi[1], xi[2]], [eta[1], eta[2]]);
    assert!(
        close(from_group, two_omega, 1e-4),
        "{from_group} vs {two_omega}"
    );
}

#[test]
fn with_c_twice_the_area_form_the_oscillator_tensor_has_2p() {
    // The command's path: spec text with algcocycle's C = 2 V1·J V2.
    let model = lie::spec_file::load(
        "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
         algebra Osc = extend Se2 { central A; dual p; cocycle (Vx, Vy) = 2; }",
    )
    .unwrap();
    let s = model.system("Osc").unwrap();
    let m = s.tensor.matrix();
    let names = s.tensor.coordinates().symbols();
    assert_eq!(m[1][2].display(&names).to_string(), "-2*p");
    let eq = s.equations();
    assert_eq!(eq.rhs(1).display(&names).to_string(), "Py*Omega - 2*p*Vy");
    // prop:inc: the tensor at p = Γ/2 is eucpoisson's at Γ.
    let at = |v: f64| s.tensor.eval_f64(&[0.1, 0.2, 0.3, v], &[]).unwrap();
    let euc = circulation().eval_f64(&[0.1, 0.2, 0.3], &[0.8]).unwrap();
    assert!(close(at(0.4)[1][2], euc[1][2], 1e-15));
    assert!(!close(at(0.8)[1][2], euc[1][2], 1e-3));
}
