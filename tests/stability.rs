//! Stability verdicts on classical results, each reached a second way: the eigenvalues of the exact
//! restricted linearization against those of the compiled field's Jacobian, and the
//! energy–Casimir verdict against a perturbed simulation that stays near the equilibrium or
//! leaves it.

use lie::field::CompiledField;
use lie::stability::{stability, Definiteness, Verdict};
use lie::{Hamiltonian, Rational, VectorField};

fn load(path: &str) -> lie::spec_file::Model {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    lie::spec_file::load(&text).unwrap()
}

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n, d).unwrap()
}

fn f(v: &[Rational]) -> Vec<f64> {
    v.iter().map(Rational::to_f64).collect()
}

/// The eigenvalues of the compiled field's Jacobian at `mu` (nalgebra), without the zeros of the
/// directions across the leaves, largest real part first.
fn jacobian_eigenvalues<const N: usize, F: VectorField<N>>(
    field: &F,
    mu: &[f64; N],
    zeros: usize,
) -> Vec<(f64, f64)> {
    let j = field.jacobian(mu);
    let m = lie::nalgebra::DMatrix::from_fn(N, N, |a, b| j[a][b]);
    let mut ev: Vec<(f64, f64)> = m
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    ev.sort_by(|a, b| a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1)));
    let rest = &ev[zeros..];
    assert!(
        ev[..zeros].iter().all(|(re, im)| re.hypot(*im) < 1e-9),
        "{ev:?}"
    );
    let mut rest = rest.to_vec();
    rest.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    rest
}

/// The same eigenvalues, as multisets (each matched to the nearest one not yet taken).
fn same_spectrum(a: &[(f64, f64)], b: &[(f64, f64)]) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    let mut free: Vec<(f64, f64)> = b.to_vec();
    for x in a {
        let (k, d) = free
            .iter()
            .enumerate()
            .map(|(k, y)| (k, (x.0 - y.0).hypot(x.1 - y.1)))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .unwrap();
        assert!(d < 1e-9, "{a:?} vs {b:?}");
        free.remove(k);
    }
}

/// The largest distance from `mu0` over a run from `mu0 + delta` (RK4).
fn excursion<const N: usize, F: VectorField<N>>(
    field: &F,
    mu0: [f64; N],
    delta: [f64; N],
    t_end: f64,
) -> f64 {
    let mut y: [f64; N] = std::array::from_fn(|i| mu0[i] + delta[i]);
    let dt = 0.01;
    let mut far = 0.0f64;
    for _ in 0..(t_end / dt) as usize {
        y = lie::integrate::rk4_step(field, &y, dt);
        let d = y
            .iter()
            .zip(&mu0)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        far = far.max(d);
    }
    far
}

#[test]
fn the_free_rigid_body_is_stable_about_its_major_and_minor_axes_only() {
    let m = load("examples/specs/so3.lie");
    let s = m.system("RigidBody").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let field = CompiledField::<3>::new(&eq, &[], None).unwrap();
    // H = m1²/2 + m2²/4 + m3²/6: I = (1, 2, 3).
    let (i1, i2, i3): (f64, f64, f64) = (1.0, 2.0, 3.0);
    for (axis, want) in [
        (0, Verdict::NonlinearlyStable),
        (1, Verdict::Unstable),
        (2, Verdict::NonlinearlyStable),
    ] {
        let mut at = vec![Rational::ZERO; 3];
        at[axis] = q(3, 2);
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &[]).unwrap();
        assert_eq!(r.verdict, want, "axis {axis}");
        assert_eq!(r.analysis.leaf_dimension, 2);
        let mu: [f64; 3] = std::array::from_fn(|i| at[i].to_f64());
        same_spectrum(&r.eigenvalues, &jacobian_eigenvalues(&field, &mu, 1));
        // A perturbation of 10⁻³ stays within 10⁻² over t = 200 about a stable axis, and grows to
        // order one about the intermediate one.
        let far = excursion(&field, mu, [1e-3, 1e-3, 1e-3], 200.0);
        if want == Verdict::NonlinearlyStable {
            assert!(far < 1e-2, "axis {axis}: {far}");
        } else {
            assert!(far > 0.5, "axis {axis}: {far}");
        }
    }
    // The growth rate about the intermediate axis: √((1/I1 − 1/I2)(1/I2 − 1/I3))·|m|.
    let at = [Rational::ZERO, q(3, 2), Rational::ZERO];
    let r = stability(&s.tensor, &eq, &cas, &[], &at, &[]).unwrap();
    let rate = ((1.0 / i1 - 1.0 / i2) * (1.0 / i2 - 1.0 / i3)).sqrt() * 1.5;
    assert!(
        (r.eigenvalues[0].0 - rate).abs() < 1e-12,
        "{:?}",
        r.eigenvalues
    );
    // Away from the axes: not an equilibrium, with the residual.
    let r = stability(
        &s.tensor,
        &eq,
        &cas,
        &[],
        &[q(1, 2), q(1, 2), Rational::ZERO],
        &[],
    )
    .unwrap();
    assert_eq!(r.verdict, Verdict::NotAnEquilibrium);
    assert_eq!(f(&r.analysis.residual), [0.0, 0.0, -0.125]);
}

/// An elliptic cylinder without circulation (Kirchhoff): translating broadside (along the axis of
/// the larger mass) is stable, end-on unstable.
#[test]
fn kirchhoffs_ellipse_is_stable_broadside_and_unstable_end_on() {
    let m = load("examples/specs/circulation.lie");
    let mut s = m.system("Circulation").unwrap();
    // M = diag(I, m1, m2) = (1, 1, 4): the larger mass along y.
    let mass = lie::Matrix::from_i64(&[&[1, 0, 0], &[0, 1, 0], &[0, 0, 4]]).unwrap();
    s.hamiltonian = Hamiltonian::Polynomial(Hamiltonian::kinetic_polynomial(&mass, 3).unwrap());
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let params = [Rational::ZERO];
    let field = CompiledField::<3>::new(&eq, &[0.0], None).unwrap();
    for (at, want) in [
        ([0, 0, 1], Verdict::NonlinearlyStable),
        ([0, 1, 0], Verdict::Unstable),
    ] {
        let at: Vec<Rational> = at.iter().map(|x| Rational::from(*x)).collect();
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &params).unwrap();
        assert_eq!(r.verdict, want, "{at:?}");
        let mu: [f64; 3] = std::array::from_fn(|i| at[i].to_f64());
        same_spectrum(&r.eigenvalues, &jacobian_eigenvalues(&field, &mu, 1));
        let far = excursion(&field, mu, [1e-3, 1e-3, 1e-3], 100.0);
        if want == Verdict::NonlinearlyStable {
            assert!(far < 1e-2, "{far}");
        } else {
            assert!(far > 0.5, "{far}");
        }
    }
}

/// The Lagrange top (I1 = I2): the sleeping top is stable iff M3² > 4 m g l I1.
#[test]
fn the_sleeping_lagrange_top_is_stable_iff_it_spins_fast() {
    let m = load("examples/specs/heavy_top.lie");
    let s = m.system("HeavyTop").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    // I1 = I2 = 1, I3 = 2, m g l = 1: the threshold is M3 = 2.
    let params = [q(1, 1), q(1, 1), q(2, 1), q(1, 1), q(1, 1), q(1, 1)];
    let pf = f(&params);
    let field = CompiledField::<6>::new(&eq, &pf, None).unwrap();
    for (m3, want) in [
        (q(3, 1), Verdict::NonlinearlyStable),
        (q(5, 2), Verdict::NonlinearlyStable),
        (q(3, 2), Verdict::Unstable),
        (q(1, 1), Verdict::Unstable),
    ] {
        let at = [
            Rational::ZERO,
            Rational::ZERO,
            m3.clone(),
            Rational::ZERO,
            Rational::ZERO,
            Rational::ONE,
        ];
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &params).unwrap();
        assert_eq!(r.verdict, want, "M3 = {m3}");
        assert_eq!(r.analysis.leaf_dimension, 4);
        let mu: [f64; 6] = std::array::from_fn(|i| at[i].to_f64());
        same_spectrum(&r.eigenvalues, &jacobian_eigenvalues(&field, &mu, 2));
        let far = excursion(&field, mu, [1e-3, -1e-3, 0.0, 1e-3, 0.0, 0.0], 60.0);
        if want == Verdict::NonlinearlyStable {
            assert!(far < 2e-2, "M3 = {m3}: {far}");
        } else {
            assert!(far > 0.3, "M3 = {m3}: {far}");
        }
        // Below the threshold the linearization grows at √(mgl/I1 − M3²/(4 I1²)).
        if want == Verdict::Unstable {
            let m3f = m3.to_f64();
            let rate = (1.0 - m3f * m3f / 4.0).sqrt();
            assert!(
                (r.eigenvalues[0].0 - rate).abs() < 1e-6,
                "{:?}",
                r.eigenvalues
            );
        }
    }
}

#[test]
fn second_variations_are_classified_exactly() {
    let m = load("examples/specs/so3.lie");
    let s = m.system("RigidBody").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let ec = |at: [i64; 3]| {
        let at: Vec<Rational> = at.iter().map(|x| Rational::from(*x)).collect();
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &[]).unwrap();
        r.analysis.energy_casimir.unwrap()
    };
    // H = Σ m_i²/(2 I_i) on the sphere: a maximum at the minor axis, a minimum at the major.
    assert_eq!(
        ec([1, 0, 0]).second_variation,
        Definiteness::NegativeDefinite
    );
    assert_eq!(ec([0, 1, 0]).second_variation, Definiteness::Indefinite);
    assert_eq!(
        ec([0, 0, 1]).second_variation,
        Definiteness::PositiveDefinite
    );
    assert_eq!(ec([0, 0, 2]).multipliers, Some(vec![q(-1, 6)]));
    // The origin is a point leaf: nothing to linearize, and stable.
    let r = stability(&s.tensor, &eq, &cas, &[], &[Rational::ZERO; 3], &[]).unwrap();
    assert_eq!(r.analysis.leaf_dimension, 0);
    assert_eq!(r.verdict, Verdict::NonlinearlyStable);
}

fn lie(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn the_command_prints_one_document_and_exits_0_whatever_the_verdict() {
    let (code, out, err) = lie(&[
        "stability",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--at",
        "0,3/2,0",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "unstable");
    assert_eq!(v["equilibrium"], true);
    assert_eq!(v["leaf_dimension"], 2);
    assert_eq!(v["point"][1], "3/2");
    assert_eq!(v["energy_casimir"]["second_variation"], "indefinite");
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 2);
    let (code, out, _) = lie(&[
        "stability",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--at",
        "0,0,1",
        "--param",
        "Gamma=0",
        "--mass",
        "1,1,4",
    ]);
    assert_eq!(code, 0);
    assert!(out.ends_with("verdict: nonlinearly stable\n"), "{out}");
    // Invalid arguments exit 1, an unparsable file 2.
    for (args, want) in [
        (
            vec![
                "examples/specs/so3.lie",
                "--system",
                "RigidBody",
                "--at",
                "0,1",
            ],
            "--at has 2 values",
        ),
        (
            vec![
                "examples/specs/circulation.lie",
                "--system",
                "Circulation",
                "--at",
                "0,0,1",
                "--param",
                "Gamma=0",
            ],
            "give its mass matrix",
        ),
        (
            vec![
                "examples/specs/heavy_top.lie",
                "--system",
                "HeavyTop",
                "--at",
                "0,0,1,0,0,1",
                "--param",
                "I1=0",
                "--param",
                "I2=1",
                "--param",
                "I3=1",
                "--param",
                "m=1",
                "--param",
                "g=1",
                "--param",
                "l=1",
            ],
            "a parameter in a denominator is 0",
        ),
    ] {
        let mut all = vec!["stability"];
        all.extend(args);
        let (code, _, err) = lie(&all);
        assert_eq!(code, 1, "{err}");
        assert!(err.contains(want), "{err}");
    }
    // A parameter not given stays free: the conditions in closed form, here the equilibrium
    // condition Γ = 0 of a translation along the axis of m2.
    let (code, out, err) = lie(&[
        "stability",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--at",
        "0,0,1",
        "--mass",
        "1,1,4",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("free: Gamma\nequilibrium: where\n  Γ = 0\n"),
        "{out}"
    );
    let (code, _, _) = lie(&[
        "stability",
        "tests/bad/lone_sign.lie",
        "--system",
        "S",
        "--at",
        "0",
    ]);
    assert_eq!(code, 2);
}

/// Minimal generators and the count of invariants against the known degrees of the basic
/// invariants (Chevalley): so(4) ≅ so(3) ⊕ so(3) has two quadratic ones, sl(3) one of degree 2
/// and one of degree 3; the Bargmann algebra of 3+1 dimensions has three (m, the mass shell, the
/// spin); r₃ with [a, b] = b, [a, c] = 2c has an invariant b²/c that is not polynomial.
#[test]
fn generators_and_the_count_of_invariants() {
    let cases: [(&str, &str, u32, &[u32], usize); 4] = [
        ("algebra G = so(4);", "G", 4, &[2, 2], 2),
        ("algebra G = sl(3);", "G", 3, &[2, 3], 2),
        (
            &std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/examples/specs/galilei3.lie"
            ))
            .unwrap(),
            "Bargmann",
            4,
            &[1, 2, 4],
            3,
        ),
        (
            "algebra G { basis a, b, c; [a, b] = b; [a, c] = 2*c; }",
            "G",
            4,
            &[],
            1,
        ),
    ];
    for (text, name, degree, want_degrees, invariants) in cases {
        let m = lie::spec_file::load(text).unwrap();
        let s = m.system(name).unwrap();
        let cas = s.tensor.casimirs(degree).unwrap();
        let gens = lie::casimir_generators(&cas, s.tensor.coordinates(), degree);
        let mut degrees: Vec<u32> = gens.iter().map(|g| g.degree().unwrap()).collect();
        degrees.sort();
        assert_eq!(degrees, want_degrees, "{name}");
        let count = s.tensor.invariant_count(&gens);
        assert_eq!(count.independent_invariants, invariants, "{name}");
        assert_eq!(count.generic_rank + invariants, s.tensor.dim());
        // The generators found are functionally independent exactly when they are as many as
        // their degrees say; r₃ has none, so its invariant is not polynomial.
        assert_eq!(count.found, want_degrees.len(), "{name}");
    }
}

#[test]
fn casimirs_say_when_an_invariant_is_not_polynomial() {
    let dir = std::env::temp_dir().join(format!("lie-invariants-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("r3.lie");
    std::fs::write(
        &path,
        "algebra R { basis a, b, c; [a, b] = b; [a, c] = 2*c; }\n",
    )
    .unwrap();
    let p = path.to_str().unwrap();
    let (code, out, err) = lie(&["casimirs", p, "--degree", "4"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("R: 0 polynomial Casimirs of degree ≤ 4"),
        "{out}"
    );
    assert!(
        out.contains(
            "1 more invariant exists near a generic point; none is polynomial up to degree 4"
        ),
        "{out}"
    );
    let (code, out, _) = lie(&["casimirs", p, "--degree", "2", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["systems"][0]["generic_rank"], 2);
    assert_eq!(v["systems"][0]["independent_invariants"], 1);
    assert_eq!(v["systems"][0]["generators"].as_array().unwrap().len(), 0);
    std::fs::remove_dir_all(&dir).ok();
}

/// The equilibria on a leaf: exactly where they are rational, numerically where not, and the two
/// agree on the kind of each.
#[test]
fn equilibria_on_a_leaf_exactly_and_numerically() {
    use lie::stability::{equilibria_on_level, Found};
    let m = load("examples/specs/so3.lie");
    let s = m.system("RigidBody").unwrap();
    let eq = s.equations();
    let cas = lie::casimir_generators(&s.tensor.casimirs(2).unwrap(), s.tensor.coordinates(), 2);
    assert_eq!(cas.len(), 1);
    // |m|² = 9/4: the six points ±3/2 on the axes, rational, judged exactly.
    let found =
        equilibria_on_level(&s.tensor, &eq, &cas, &[2.25], Some(&[q(9, 4)]), &[], 1.5).unwrap();
    assert_eq!(found.len(), 6);
    let mut kinds = Vec::new();
    for f in &found {
        let Found::Exact(mu, r) = f else {
            panic!("{f:?} not exact")
        };
        let axis = mu.iter().position(|x| !x.is_zero()).unwrap();
        assert_eq!(mu[axis].abs(), q(3, 2));
        kinds.push((axis, r.verdict));
    }
    kinds.sort_by_key(|k| k.0);
    assert_eq!(
        kinds.iter().map(|k| k.1).collect::<Vec<_>>(),
        [
            Verdict::NonlinearlyStable,
            Verdict::NonlinearlyStable,
            Verdict::Unstable,
            Verdict::Unstable,
            Verdict::NonlinearlyStable,
            Verdict::NonlinearlyStable
        ]
    );
    // |m|² = 2: the points ±√2 on the axes are irrational, so judged numerically, with the same
    // verdicts, and they are equilibria of the compiled field on that level.
    let found =
        equilibria_on_level(&s.tensor, &eq, &cas, &[2.0], Some(&[q(2, 1)]), &[], 1.5).unwrap();
    assert_eq!(found.len(), 6);
    let field = CompiledField::<3>::new(&eq, &[], None).unwrap();
    for f in &found {
        let Found::Numeric(mu, r) = f else {
            panic!("{f:?} is not numeric")
        };
        let x: [f64; 3] = [mu[0], mu[1], mu[2]];
        assert!(field.rhs(&x).iter().all(|v| v.abs() < 1e-12));
        assert!((x.iter().map(|v| v * v).sum::<f64>() - 2.0).abs() < 1e-12);
        let axis = (0..3)
            .max_by(|a, b| x[*a].abs().total_cmp(&x[*b].abs()))
            .unwrap();
        let want = if axis == 1 {
            Verdict::Unstable
        } else {
            Verdict::NonlinearlyStable
        };
        assert_eq!(r.verdict, want, "{mu:?}");
        assert_eq!(r.leaf_dimension, 2);
    }
}

#[test]
fn the_equilibria_command_writes_one_document() {
    let (code, out, err) = lie(&[
        "equilibria",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--casimir",
        "1",
        "--param",
        "Gamma=0",
        "--mass",
        "1,1,4",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["method"], "exact");
    assert_eq!(v["leaf"]["values"][0], "1");
    let eqs = v["equilibria"].as_array().unwrap();
    assert_eq!(eqs.len(), 4);
    let stable = eqs
        .iter()
        .filter(|e| e["verdict"] == "nonlinearly stable")
        .count();
    assert_eq!(stable, 2, "{out}");
    let (code, _, err) = lie(&[
        "equilibria",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--casimir",
        "1,2",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("1 generating Casimir"), "{err}");
}

/// The portrait of Euler's sphere: its points lie on the leaf, its curves on level sets of H
/// (checked along each), and its six equilibria carry the verdicts of the axes.
#[test]
fn the_portrait_draws_the_leaf_its_level_curves_and_its_equilibria() {
    let m = load("examples/specs/so3.lie");
    let s = m.system("RigidBody").unwrap();
    let mu0 = [Rational::ONE, Rational::ONE, q(1, 2)];
    let p = lie_cli::portrait::portrait_of(&s, &[], &mu0, 20.0, 0.01).unwrap();
    assert!(p.title.contains("m1² + m2² + m3² = 9/4"), "{}", p.title);
    assert!(p.cloud.len() > 1000);
    for x in &p.cloud {
        assert!((x.iter().map(|v| v * v).sum::<f64>() - 2.25).abs() < 1e-9);
    }
    let h = |x: &[f64; 3]| x[0] * x[0] / 2.0 + x[1] * x[1] / 4.0 + x[2] * x[2] / 6.0;
    for c in &p.curves {
        let h0 = h(&c[0]);
        assert!(c.iter().all(|x| (h(x) - h0).abs() < 1e-6 * (1.0 + h0)));
    }
    assert_eq!(p.equilibria.len(), 6);
    let unstable = p.equilibria.iter().filter(|(_, v)| v == "unstable").count();
    assert_eq!(unstable, 2);
    for (x, v) in &p.equilibria {
        if v == "unstable" {
            assert!((x[1].abs() - 1.5).abs() < 1e-12, "{x:?}");
        }
    }
    // A system that is not three-dimensional is refused with the reason.
    let top = load("examples/specs/heavy_top.lie")
        .system("HeavyTop")
        .unwrap();
    let params = vec![Rational::ONE; 6];
    let e =
        lie_cli::portrait::portrait_of(&top, &params, &[Rational::ONE; 6], 1.0, 0.1).unwrap_err();
    assert!(e.to_string().contains("three-dimensional"), "{e}");
}

/// A family at a parameter value is analysed as the algebra at that value: the contraction at
/// eps = 1 with moments 1, 2, 3 is the rigid body of `so3.lie`, and the portrait and
/// `lie stability` find its Casimir m1² + m2² + m3² (the family's own, m1² + eps m2² + m3², is of
/// degree 3 when eps counts). Second way: the same answers from the algebra declared as so(3).
#[test]
fn a_family_at_a_value_is_analysed_as_the_algebra_there() {
    let so3 = load("examples/specs/so3.lie").system("RigidBody").unwrap();
    let family = load("examples/specs/contraction.lie")
        .system("Euler")
        .unwrap();
    let params: Vec<Rational> = family
        .tensor
        .coordinates()
        .parameters
        .iter()
        .map(|n| match n.as_str() {
            "eps" | "I1" => q(1, 1),
            "I2" => q(2, 1),
            "I3" => q(3, 1),
            other => panic!("parameter {other}"),
        })
        .collect();
    let mu0 = [Rational::ONE, Rational::ONE, q(1, 2)];
    let a = lie_cli::portrait::portrait_of(&so3, &[], &mu0, 20.0, 0.01).unwrap();
    let b = lie_cli::portrait::portrait_of(&family, &params, &mu0, 20.0, 0.01).unwrap();
    assert!(b.title.contains("m1² + m2² + m3² = 9/4"), "{}", b.title);
    let sorted = |p: &lie_cli::portrait::Portrait| {
        let mut e = p.equilibria.clone();
        e.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
        e
    };
    let (ea, eb) = (sorted(&a), sorted(&b));
    assert_eq!(ea.len(), 6);
    assert_eq!(ea.len(), eb.len());
    for ((xa, va), (xb, vb)) in ea.iter().zip(&eb) {
        assert_eq!(va, vb);
        assert!(
            (0..3).all(|k| (xa[k] - xb[k]).abs() < 1e-12),
            "{xa:?} {xb:?}"
        );
    }
    // The rotation about the axis of least inertia: stable by energy–Casimir, both ways.
    let verdict = |args: &[&str]| {
        let (code, out, err) = lie(args);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("m1² + m2² + m3²"), "{out}");
        out.lines().last().unwrap().to_string()
    };
    let declared = verdict(&[
        "stability",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--at",
        "1,0,0",
    ]);
    let at_value = verdict(&[
        "stability",
        "examples/specs/contraction.lie",
        "--system",
        "Euler",
        "--at",
        "1,0,0",
        "--param",
        "eps=1",
        "--param",
        "I1=1",
        "--param",
        "I2=2",
        "--param",
        "I3=3",
    ]);
    assert_eq!(declared, "verdict: nonlinearly stable");
    assert_eq!(at_value, declared);
}

/// The relative equilibria of the circulation case (the main job's ellipse, Γ = 1) on the leaf of
/// its motion: translating broadside (±Py) and rotating in place are stable, end-on (±Px)
/// unstable; each checked by a perturbed simulation.
#[test]
fn the_relative_equilibria_of_the_circulation_case() {
    use lie::stability::{equilibria_on_level, Found};
    let m = load("examples/specs/circulation.lie");
    let mut s = m.system("Circulation").unwrap();
    lie_cli::commands::derive::with_mass(
        &mut s,
        &lie_cli::commands::derive::Extras {
            mass: None,
            body: Some("ellipse:1,0.5".into()),
            standalone: false,
        },
    )
    .unwrap();
    let eq = s.equations();
    let gens = lie::casimir_generators(&s.tensor.casimirs(2).unwrap(), s.tensor.coordinates(), 2);
    let gamma = [Rational::ONE];
    // The leaf of μ₀ = M ξ₀ for ξ₀ = (0.2, 1, 0): C = 2ΓΠ + ‖P‖².
    let mu0 = [0.142353, 2.356194, 0.0];
    let c = 2.0 * mu0[0] + mu0[1] * mu0[1];
    let found = equilibria_on_level(&s.tensor, &eq, &gens, &[c], None, &gamma, 2.4).unwrap();
    assert_eq!(found.len(), 5, "{found:?}");
    let field = CompiledField::<3>::new(&eq, &[1.0], None).unwrap();
    for f in &found {
        let Found::Numeric(mu, r) = f else {
            panic!("irrational points are judged numerically")
        };
        let x = [mu[0], mu[1], mu[2]];
        assert!(field.rhs(&x).iter().all(|v| v.abs() < 1e-10), "{x:?}");
        let kind = if x[1].abs() > 1e-6 {
            "end-on"
        } else if x[2].abs() > 1e-6 {
            "broadside"
        } else {
            "spinning"
        };
        let want = if kind == "end-on" {
            Verdict::Unstable
        } else {
            Verdict::NonlinearlyStable
        };
        assert_eq!(r.verdict, want, "{kind} {x:?}");
        // A perturbation along the leaf's tangent directions stays or leaves.
        let far = excursion(&field, x, [0.0, 1e-3, 1e-3], 60.0);
        if want == Verdict::NonlinearlyStable {
            assert!(far < 5e-2, "{kind}: {far}");
        } else {
            assert!(far > 0.3, "{kind}: {far}");
        }
    }
}

fn kirchhoff_run(
    mu0: [f64; 6],
    params: [f64; 6],
    method: lie_cli::simulate::Method,
) -> lie_cli::simulate::Trajectory {
    let m = load("examples/specs/kirchhoff.lie");
    let s = m.system("Ellipsoid").unwrap();
    let names = ["I1", "I2", "I3", "m1", "m2", "m3"];
    let opts = lie_cli::simulate::Simulation {
        mu0: mu0.to_vec(),
        t_end: 5.0,
        dt: 0.001,
        method,
        params: names
            .iter()
            .zip(params)
            .map(|(n, v)| (n.to_string(), v))
            .collect(),
        every: 100,
        ..lie_cli::simulate::simulation(&s)
    };
    opts.run().unwrap().0
}

/// On se(3) the body's pose is integrated with its momentum: an isotropic body moves on a straight
/// line at |P|/m, and for any body the momentum in space, R P and R M + x × R P, is conserved.
#[test]
fn kirchhoff_bodies_move_in_space_as_the_conservation_laws_say() {
    use lie_cli::simulate::Method;
    let t = kirchhoff_run([0.3, -0.2, 0.5, 1.0, 0.5, -0.25], [2.0; 6], Method::Rk4);
    assert!(t.has_pose3);
    for s in &t.samples {
        let g = s.pose3.unwrap();
        for i in 0..3 {
            let want = [1.0, 0.5, -0.25][i] / 2.0 * s.t;
            assert!((g.x[i] - want).abs() < 1e-10, "t = {}: {:?}", s.t, g.x);
        }
    }
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let apply = |r: [[f64; 3]; 3], v: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|k| r[i][k] * v[k]).sum())
    };
    for method in [Method::Rk4, Method::Midpoint] {
        let t = kirchhoff_run(
            [1.0, 0.5, 0.2, 1.0, 0.3, 2.0],
            [1.0, 2.0, 3.0, 1.0, 2.0, 3.0],
            method,
        );
        let s0 = &t.samples[0];
        let p0 = [s0.mu[3], s0.mu[4], s0.mu[5]];
        let l0 = [s0.mu[0], s0.mu[1], s0.mu[2]];
        for s in &t.samples {
            let g = s.pose3.unwrap();
            let p = apply(g.r, [s.mu[3], s.mu[4], s.mu[5]]);
            let xp = cross(g.x, p);
            let l = apply(g.r, [s.mu[0], s.mu[1], s.mu[2]]);
            for i in 0..3 {
                assert!(
                    (p[i] - p0[i]).abs() < 1e-6,
                    "{method:?} t = {}: R P = {p:?}",
                    s.t
                );
                assert!(
                    (l[i] + xp[i] - l0[i]).abs() < 1e-6,
                    "{method:?} t = {}",
                    s.t
                );
            }
        }
    }
}

/// Inputs the numeric fuzzer found: a moment of inertia of 10⁻³⁰⁰ made the eigenvalues infinite
/// (they were printed), and a point at 10¹⁸ kept the Schur form from converging (133 s). Both are
/// judged exactly now, at once; eigenvalues beyond the range of `f64` are not listed.
#[test]
fn stability_beyond_floating_point_is_judged_exactly() {
    let base = [
        "stability",
        "examples/specs/heavy_top.lie",
        "--system",
        "HeavyTop",
        "--param",
        "I1=1",
        "--param",
        "I2=1",
        "--param",
        "m=1",
        "--param",
        "g=1",
        "--param",
        "l=1",
        "--format",
        "json",
    ];
    // The symmetric top sleeps spectrally stably when M3² > 4 I1 m g l whatever I3 (9 > 4
    // here); with G3 = 10¹⁸ it does not (9 < 4·10¹⁸).
    for (i3, at, verdict) in [
        ("I3=1e-300", "0,0,3,0,0,1", "spectrally stable"),
        ("I3=2", "0,0,3,0,0,1000000000000000000", "unstable"),
    ] {
        let mut args = base.to_vec();
        args.extend(["--param", i3, "--at", at]);
        let began = std::time::Instant::now();
        let (code, out, err) = lie(&args);
        assert!(began.elapsed().as_secs() < 10, "{i3} {at}");
        assert_eq!(code, 0, "{err}");
        assert!(!out.contains("inf") && !out.contains("NaN"), "{out}");
        assert!(out.contains("\"method\": \"exact\""), "{out}");
        assert!(
            out.contains(&format!("\"verdict\": \"{verdict}\"")),
            "{out}"
        );
    }
}

fn spec(text: &str) -> lie::spec_file::Model {
    lie::spec_file::load(text).unwrap()
}

fn poly(coeffs: &[Rational]) -> lie::UPoly {
    lie::UPoly::new(coeffs.to_vec())
}

/// The sleeping Lagrange top with I3 < I1 (I1 = I2 = 1, I3 = 1/2, m g l = 1): the Hamiltonian–Hopf
/// regime, where the eigenvalues form a quartet ±a ± ib below the threshold M3² = 4 I1 m g l. The
/// characteristic polynomial on the leaf is written by hand: λ⁴ + 2(b² − a²)λ² + (a² + b²)² with
/// b = M3 (1/I3 − 1/(2 I1)) and a² = (4 I1 mgl − M3²)/(4 I1²), checked for equality with the
/// exact one; the verdicts by perturbed runs that leave or stay.
#[test]
fn the_lagrange_top_in_the_hamiltonian_hopf_regime() {
    let m = load("examples/specs/heavy_top.lie");
    let s = m.system("HeavyTop").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let params = [q(1, 1), q(1, 1), q(1, 2), q(1, 1), q(1, 1), q(1, 1)];
    let field = CompiledField::<6>::new(&eq, &f(&params), None).unwrap();
    let m3_poly = lie::spec_file::parse_polynomial(
        "M3",
        &[
            "M1", "M2", "M3", "G1", "G2", "G3", "I1", "I2", "I3", "m", "g", "l",
        ]
        .map(String::from),
    )
    .unwrap();
    for (l, growth) in [(q(19, 10), 0.312250), (q(1, 1), 0.866025), (q(21, 10), 0.0)] {
        let at = [
            Rational::ZERO,
            Rational::ZERO,
            l.clone(),
            Rational::ZERO,
            Rational::ZERO,
            Rational::ONE,
        ];
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &params).unwrap();
        let b = &l * &q(3, 2);
        let a2 = (&q(4, 1) - &(&l * &l)) / &q(4, 1);
        let b2 = &b * &b;
        let by_hand = poly(&[
            (&a2 + &b2).pow(2),
            Rational::ZERO,
            &q(2, 1) * &(&b2 - &a2),
            Rational::ZERO,
            Rational::ONE,
        ]);
        let sp = r.analysis.spectrum.as_ref().unwrap();
        assert_eq!(sp.characteristic, by_hand, "M3 = {l}");
        assert!(!sp.in_dual);
        assert!(
            (r.growth() - growth).abs() < 5e-7,
            "{l}: {:?}",
            r.eigenvalues
        );
        let mu: [f64; 6] = std::array::from_fn(|i| at[i].to_f64());
        let far = excursion(&field, mu, [1e-3, -1e-3, 0.0, 1e-3, 0.0, 0.0], 60.0);
        if growth > 0.0 {
            assert_eq!(r.verdict, Verdict::Unstable, "M3 = {l}");
            assert!(far > 0.3, "M3 = {l}: {far}");
        } else {
            // Above the threshold with I3 < I1 the energy–Casimir test alone is indefinite; with
            // M3 conserved (I1 = I2) a free multiplier makes it definite (Holm, Marsden, Ratiu and
            // Weinstein 1985).
            assert_eq!(r.verdict, Verdict::SpectrallyStable, "M3 = {l}");
            let with = stability(
                &s.tensor,
                &eq,
                &cas,
                std::slice::from_ref(&m3_poly),
                &at,
                &params,
            )
            .unwrap();
            assert_eq!(with.verdict, Verdict::NonlinearlyStable);
            let ec = with.analysis.energy_casimir.as_ref().unwrap();
            assert_eq!(ec.free, 1);
            assert!(far < 2e-2, "M3 = {l}: {far}");
        }
    }
    // At the threshold M3 = 2 the quartet collides in ±3i, not semisimple: linearly unstable,
    // and the linearization grows linearly in time (integrated here: twice the time, about
    // twice the size).
    let at = [
        Rational::ZERO,
        Rational::ZERO,
        q(2, 1),
        Rational::ZERO,
        Rational::ZERO,
        Rational::ONE,
    ];
    let r = stability(&s.tensor, &eq, &cas, &[m3_poly], &at, &params).unwrap();
    assert_eq!(
        r.verdict,
        Verdict::LinearlyUnstable,
        "{}",
        r.analysis.reason
    );
    let a = r.analysis.restricted.as_ref().unwrap();
    let n = a.nrows();
    let af: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| a.get(i, j).to_f64()).collect())
        .collect();
    let apply = |x: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| (0..n).map(|j| af[i][j] * x[j]).sum())
            .collect()
    };
    let mut x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 0.1).collect();
    let dt = 1e-3;
    let mut norms = Vec::new();
    for step in 1..=200_000 {
        let k1 = apply(&x);
        let y: Vec<f64> = x.iter().zip(&k1).map(|(a, k)| a + 0.5 * dt * k).collect();
        let k2 = apply(&y);
        let y: Vec<f64> = x.iter().zip(&k2).map(|(a, k)| a + 0.5 * dt * k).collect();
        let k3 = apply(&y);
        let y: Vec<f64> = x.iter().zip(&k3).map(|(a, k)| a + dt * k).collect();
        let k4 = apply(&y);
        for i in 0..n {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if step % 100_000 == 0 {
            norms.push(x.iter().map(|v| v * v).sum::<f64>().sqrt());
        }
    }
    let ratio = norms[1] / norms[0];
    assert!(ratio > 1.6 && ratio < 2.4, "{norms:?}");
}

/// Two uncoupled rigid bodies (I = (1, 2, 3) each): one on its intermediate axis at |m| = 1, the
/// other on its major axis at |m| = 3·10⁷. The characteristic polynomial is the product of the
/// two bodies' own, written by hand: (λ² − 1/12)(λ² + 10¹⁴); the growth √(1/12) is not hidden by
/// the frequency 10⁷.
#[test]
fn a_slow_instability_beside_a_fast_rotation() {
    let m = spec(
        "algebra Pair = so(3) + so(3) { basis a1, a2, a3, b1, b2, b3; dual m1, m2, m3, n1, n2, n3; }
         system Two on Pair { hamiltonian 1/2*m1^2 + 1/4*m2^2 + 1/6*m3^2 + 1/2*n1^2 + 1/4*n2^2 + 1/6*n3^2; }",
    );
    let s = m.system("Two").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let big = Rational::from(30_000_000);
    let at = [
        Rational::ZERO,
        Rational::ONE,
        Rational::ZERO,
        Rational::ZERO,
        Rational::ZERO,
        big,
    ];
    let r = stability(&s.tensor, &eq, &cas, &[], &at, &[]).unwrap();
    assert_eq!(r.verdict, Verdict::Unstable);
    let by_hand = poly(&[-q(1, 12), Rational::ZERO, Rational::ONE]).mul(&poly(&[
        Rational::from(10).pow(14),
        Rational::ZERO,
        Rational::ONE,
    ]));
    assert_eq!(
        r.analysis.spectrum.as_ref().unwrap().characteristic,
        by_hand
    );
    assert_eq!(r.growth(), (1.0f64 / 12.0).sqrt());
    assert!(r.eigenvalues.contains(&(0.0, 1e7)));
}

/// Singular points: a leaf smaller than the generic one. The Bianchi family at h = 2 has the point
/// leaf (0, 0, 1), where the Jacobian in g* is diag(1, 2, 0) (checked against the compiled field)
/// and a perturbation leaves; se(2) with H = Px²/2 + Π Py at the origin, whose linearization is 0,
/// is not called stable (a perturbation drifts away); the free rigid body at 0 is nonlinearly
/// stable in g* (a perturbation stays, as |m| is conserved).
#[test]
fn singular_points_are_judged_in_the_whole_dual() {
    let m = spec(
        "algebra B { param h; basis e1, e2, e3; dual m1, m2, m3; [e3, e2] = h*e2; [e3, e1] = e1; }
         system Flow on B { hamiltonian 1/2*m1^2 + 1/2*m2^2 + 1/2*m3^2; }
         algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
         system S on Se2 { hamiltonian 1/2*Px^2 + Pi*Py; }",
    );
    let s = m.system("Flow").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let at = [Rational::ZERO, Rational::ZERO, Rational::ONE];
    let r = stability(&s.tensor, &eq, &cas, &[], &at, &[q(2, 1)]).unwrap();
    assert!(r.analysis.is_singular());
    assert_eq!((r.analysis.leaf_dimension, r.analysis.generic_rank), (0, 2));
    assert_eq!(r.verdict, Verdict::Unstable);
    assert_eq!(r.growth(), 2.0);
    let field = CompiledField::<3>::new(&eq, &[2.0], None).unwrap();
    let mut jac = jacobian_eigenvalues(&field, &[0.0, 0.0, 1.0], 0);
    jac.retain(|e| e.0.abs() > 1e-12);
    same_spectrum(&r.eigenvalues[..2], &jac);
    let far = excursion(&field, [0.0, 0.0, 1.0], [1e-4, 1e-4, 0.0], 20.0);
    assert!(far > 0.3, "{far}");

    let s = m.system("S").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let r = stability(&s.tensor, &eq, &cas, &[], &[Rational::ZERO; 3], &[]).unwrap();
    assert!(r.analysis.is_singular());
    assert_eq!(r.verdict, Verdict::Undetermined, "{}", r.analysis.reason);
    let field = CompiledField::<3>::new(&eq, &[], None).unwrap();
    let far = excursion(&field, [0.0; 3], [0.0, 0.0, 1e-3], 20000.0);
    assert!(far > 1.0, "{far}");

    let m = load("examples/specs/so3.lie");
    let s = m.system("RigidBody").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let r = stability(&s.tensor, &eq, &cas, &[], &[Rational::ZERO; 3], &[]).unwrap();
    assert!(r.analysis.is_singular());
    assert_eq!(
        r.verdict,
        Verdict::NonlinearlyStable,
        "{}",
        r.analysis.reason
    );
    let field = CompiledField::<3>::new(&eq, &[], None).unwrap();
    let far = excursion(&field, [0.0; 3], [1e-3, 1e-3, 1e-3], 200.0);
    assert!(far < 2e-3, "{far}");
}

/// The body with circulation (I = 1, m1 = 2, m2 = 4, Γ = 1) spinning without translating: at
/// Ω = Γ/m2 and Γ/m1 the second variation on the leaf is degenerate and the linearization a
/// Jordan block (λ²). On the leaf, by hand, H − H₀ = Px²/8 + (Px² + Py²)²/8 at Π = 1/4 (a strict
/// minimum) and −Py²/8 + (Px² + Py²)²/8 at Π = 1/2 (a degenerate saddle); perturbed runs stay
/// and leave.
#[test]
fn pure_rotations_decided_by_higher_order_terms() {
    let m = load("examples/specs/circulation.lie");
    let mut s = m.system("Circulation").unwrap();
    lie_cli::commands::derive::with_mass(
        &mut s,
        &lie_cli::commands::derive::Extras {
            mass: Some("1,2,4".into()),
            body: None,
            standalone: false,
        },
    )
    .unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let field = CompiledField::<3>::new(&eq, &[1.0], None).unwrap();
    for (pi, want) in [
        (q(1, 4), Verdict::NonlinearlyStable),
        (q(1, 2), Verdict::Unstable),
    ] {
        let at = [pi.clone(), Rational::ZERO, Rational::ZERO];
        let r = stability(&s.tensor, &eq, &cas, &[], &at, &[Rational::ONE]).unwrap();
        assert_eq!(r.verdict, want, "Π = {pi}: {}", r.analysis.reason);
        let sp = r.analysis.spectrum.as_ref().unwrap();
        assert_eq!(
            sp.characteristic,
            poly(&[Rational::ZERO, Rational::ZERO, Rational::ONE])
        );
        assert!(!sp.semisimple);
        let h = r.analysis.higher_order.unwrap();
        assert_eq!(h.order, 4);
        // Near a degenerate minimum a perturbation δ moves by about √δ (H grows as the fourth
        // power along the kernel).
        let x = [pi.to_f64(), 0.0, 0.0];
        if want == Verdict::NonlinearlyStable {
            let far = excursion(&field, x, [0.0, 1e-4, 1e-4], 400.0);
            assert!(far < 0.05, "Π = {pi}: {far}");
        } else {
            let far = excursion(&field, x, [0.0, 1e-2, 1e-2], 400.0);
            assert!(far > 0.3, "Π = {pi}: {far}");
        }
    }
}

/// The command's exact path: the characteristic polynomial and the method in JSON, `--conserved`
/// used where it is a first integral and refused, with {J, H}, where it is not.
#[test]
fn the_command_reports_the_exact_path_and_checks_conserved_quantities() {
    let top = |i2: &str, extra: &[&str]| {
        let mut args = vec![
            "stability",
            "examples/specs/heavy_top.lie",
            "--system",
            "HeavyTop",
            "--at",
            "0,0,2.1,0,0,1",
            "--param",
            "I1=1",
            "--param",
            i2,
            "--param",
            "I3=1/2",
            "--param",
            "m=1",
            "--param",
            "g=1",
            "--param",
            "l=1",
        ];
        args.extend_from_slice(extra);
        lie(&args)
    };
    let (code, out, err) = top("I2=1", &["--conserved", "M3", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["method"], "exact");
    assert_eq!(v["singular"], false);
    assert_eq!(v["generic_rank"], 4);
    assert_eq!(
        v["characteristic_polynomial"],
        "lambda_**4 + 401/20*lambda_**2 + 241081/2500"
    );
    assert_eq!(v["verdict"], "nonlinearly stable");
    assert_eq!(v["energy_casimir"]["free_multipliers"], 1);
    let (code, out, _) = top("I2=1", &[]);
    assert_eq!(code, 0);
    assert!(out.contains("verdict: spectrally stable"), "{out}");
    assert!(out.contains("  reason: "), "{out}");
    // Not conserved when I1 ≠ I2.
    let (code, _, err) = top("I2=2", &["--conserved", "M3"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("is not a first integral") && err.contains("{J, H} = −1/2·M1·M2"),
        "{err}"
    );
    let (code, _, err) = top("I2=1", &["--conserved", "M3 +"]);
    assert_eq!(code, 1);
    assert!(err.contains("--conserved `M3 +`"), "{err}");
}

/// The asymmetric heavy top (I = (1, 2, 3), m g l = 1) sleeping at M3 = 3: a pair of eigenvalues
/// at 0 (a threshold) and a degenerate second variation, decided at order four as a strict
/// minimum of H on the leaf. Second way: perturbed runs move by about the square root of the
/// perturbation (a degenerate minimum), not by a size of their own (an instability).
#[test]
fn a_degenerate_sleeping_top_is_decided_at_order_four() {
    let m = load("examples/specs/heavy_top.lie");
    let s = m.system("HeavyTop").unwrap();
    let eq = s.equations();
    let cas = s.tensor.casimirs(2).unwrap();
    let params = [q(1, 1), q(2, 1), q(3, 1), q(1, 1), q(1, 1), q(1, 1)];
    let at = [
        Rational::ZERO,
        Rational::ZERO,
        q(3, 1),
        Rational::ZERO,
        Rational::ZERO,
        Rational::ONE,
    ];
    let r = stability(&s.tensor, &eq, &cas, &[], &at, &params).unwrap();
    assert_eq!(
        r.verdict,
        Verdict::NonlinearlyStable,
        "{}",
        r.analysis.reason
    );
    assert_eq!(r.analysis.higher_order.unwrap().order, 4);
    let field = CompiledField::<6>::new(&eq, &f(&params), None).unwrap();
    let mu = [0.0, 0.0, 3.0, 0.0, 0.0, 1.0];
    let d = [1.0, -1.0, 0.5, 0.3, -0.2, 0.0];
    let far = |s: f64| excursion(&field, mu, d.map(|x| x * s), 300.0);
    let (a, b) = (far(1e-2), far(1e-4));
    assert!(a < 0.5 && b < 0.05, "{a} {b}");
    assert!(a / b > 3.0, "{a} {b}");
}

/// Floating-point data: the ellipse's masses (π in them) are rounded, so at (IΓ/m1, 1, 0) the
/// right-hand side is 3·10⁻¹⁷, not 0. Judged within the rounding of the data (the tolerance
/// stated), the end-on translation is unstable at the rate the compiled field's Jacobian gives,
/// and a perturbation leaves; a point off by 10⁻⁶ is no equilibrium.
#[test]
fn rounded_data_are_judged_within_their_rounding() {
    let base = [
        "stability",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--body",
        "ellipse:1,0.5",
        "--param",
        "Gamma=1",
        "--format",
        "json",
        "--at",
    ];
    let run = |at: &str| {
        let mut args = base.to_vec();
        args.push(at);
        let (code, out, err) = lie(&args);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let v = run("29/96,1,0");
    assert_eq!(v["equilibrium"], true);
    assert_ne!(v["residual"][2], "0");
    assert!(v["data_rounding"].is_string());
    assert_eq!(v["verdict"], "unstable", "{v}");
    let growth = v["growth"].as_f64().unwrap();
    let m = load("examples/specs/circulation.lie");
    let mut s = m.system("Circulation").unwrap();
    lie_cli::commands::derive::with_mass(
        &mut s,
        &lie_cli::commands::derive::Extras {
            mass: None,
            body: Some("ellipse:1,0.5".into()),
            standalone: false,
        },
    )
    .unwrap();
    let eq = s.equations();
    let field = CompiledField::<3>::new(&eq, &[1.0], None).unwrap();
    let x = [29.0 / 96.0, 1.0, 0.0];
    let jac = jacobian_eigenvalues(&field, &x, 1);
    assert!((jac[0].0 - growth).abs() < 1e-9, "{jac:?} vs {growth}");
    let far = excursion(&field, x, [0.0, 0.0, 1e-3], 60.0);
    assert!(far > 0.3, "{far}");
    let v = run("0.302084,1,0");
    assert_eq!(v["equilibrium"], false);
    assert_eq!(v["verdict"], "not an equilibrium");
}

/// `lie equilibria` lists each point once and only on the leaf asked for: the point leaf at the
/// origin of the rigid body once; the origin of the Bianchi family (a leaf of its own) not on the
/// leaf of (1, 1, 1); a point leaf (circulation at Γ = 0, (1, 0, 0)) as its own only
/// equilibrium; and the line (Π, 0, 0) of Kirchhoff's body on ‖P‖² = 0 as one line, whose points
/// the compiled field confirms to be equilibria.
#[test]
fn equilibria_once_each_on_the_leaf_asked_for_and_lines_as_lines() {
    let json = |args: &[&str]| {
        let mut a = vec!["equilibria"];
        a.extend_from_slice(args);
        a.extend(["--format", "json"]);
        let (code, out, err) = lie(&a);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let v = json(&[
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--casimir",
        "0",
    ]);
    assert_eq!(v["equilibria"].as_array().unwrap().len(), 1, "{v}");
    assert_eq!(v["equilibria"][0]["verdict"], "nonlinearly stable");
    assert_eq!(v["equilibria"][0]["singular"], true);

    let dir = std::env::temp_dir().join(format!("lie-equilibria-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bianchi.lie");
    std::fs::write(
        &file,
        "algebra B { param h; basis e1, e2, e3; dual m1, m2, m3; [e3, e2] = h*e2; [e3, e1] = e1; }
         system Flow on B { hamiltonian 1/2*m1^2 + 1/2*m2^2 + 1/2*m3^2; }",
    )
    .unwrap();
    let v = json(&[
        file.to_str().unwrap(),
        "--system",
        "Flow",
        "--at",
        "1,1,1",
        "--param",
        "h=2",
    ]);
    assert!(
        v["equilibria"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e["leaf_dimension"] == 2),
        "{v}"
    );

    let circ = |args: &[&str]| {
        let mut a = vec![
            "examples/specs/circulation.lie",
            "--system",
            "Circulation",
            "--mass",
            "1,2,4",
            "--param",
            "Gamma=0",
        ];
        a.extend_from_slice(args);
        json(&a)
    };
    let v = circ(&["--at", "1,0,0"]);
    let eqs = v["equilibria"].as_array().unwrap();
    assert_eq!(eqs.len(), 1, "{v}");
    assert_eq!(eqs[0]["point"], serde_json::json!(["1", "0", "0"]));

    let v = circ(&["--casimir", "0"]);
    let lines = v["families"].as_array().unwrap();
    assert_eq!(lines.len(), 1, "{v}");
    assert_eq!(lines[0]["tangent"], serde_json::json!(["1", "0", "0"]));
    assert!(v["equilibria"].as_array().unwrap().is_empty(), "{v}");
    let m = load("examples/specs/circulation.lie");
    let mut s = m.system("Circulation").unwrap();
    lie_cli::commands::derive::with_mass(
        &mut s,
        &lie_cli::commands::derive::Extras {
            mass: Some("1,2,4".into()),
            body: None,
            standalone: false,
        },
    )
    .unwrap();
    let field = CompiledField::<3>::new(&s.equations(), &[0.0], None).unwrap();
    for t in [-3.0, -0.5, 0.25, 7.0] {
        assert!(field.rhs(&[t, 0.0, 0.0]).iter().all(|v| *v == 0.0));
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Stability conditions in closed form (`lie::stability::point_conditions_with`) against the
/// exact analysis at numbers: at every sample of the names, the condition holds exactly where
/// the analysis finds no eigenvalue with a positive real part, and the leaf's characteristic
/// polynomial is the analysis's there.
mod conditions {
    use super::{load, q};
    use lie::stability::{analyse, point_conditions_casimirs, PointConditions};
    use lie::{Polynomial, Rational};

    /// Checks `c` against the analysis at each sample: `params` the parameters' values, `names`
    /// those of the point's own names, `mu` the point there.
    fn agree(
        s: &lie::spec_file::SystemModel,
        c: &PointConditions,
        samples: &[(Vec<Rational>, Vec<Rational>)],
        point: &dyn Fn(&[Rational]) -> Vec<Rational>,
    ) -> (usize, usize) {
        let n = s.tensor.dim();
        let k = s.tensor.coordinates().parameters.len();
        let cas = s.tensor.casimirs(2).unwrap();
        let eq = s.equations();
        let condition = c.spectral.as_ref().unwrap();
        let ec = c.energy_casimir.as_ref().unwrap();
        let (mut stable, mut unstable) = (0, 0);
        let (mut definite, mut indefinite) = (0, 0);
        for (params, names) in samples {
            let mut x = vec![Rational::ZERO; 2 * n + k];
            x[n..n + k].clone_from_slice(params);
            x.extend(names.iter().cloned());
            let mu = point(names);
            let a = analyse(&s.tensor, &eq, &cas, &[], &mu, params).unwrap();
            let spectrum = a.spectrum.as_ref().unwrap();
            let holds = condition.holds_at(&x).unwrap();
            assert_eq!(holds, !spectrum.right_half_plane, "{params:?} {names:?}");
            let here: Vec<Rational> = c
                .characteristic
                .iter()
                .map(|p| p.eval(&x).unwrap())
                .collect();
            assert_eq!(
                here,
                spectrum.characteristic.coeffs().to_vec(),
                "{params:?} {names:?}"
            );
            if holds {
                stable += 1;
            } else {
                unstable += 1;
            }
            // The energy–Casimir condition against the exact test at the numbers, where its
            // assumptions hold (the multipliers' denominator and the Gram determinant not 0).
            let nonzero = |p: &Polynomial| p.eval(&x).is_some_and(|v| !v.is_zero());
            if nonzero(&ec.denominator) && nonzero(&ec.gram) {
                let exact = a
                    .energy_casimir
                    .as_ref()
                    .is_some_and(|e| e.multipliers.is_some() && e.second_variation.is_definite());
                assert_eq!(
                    ec.definite.holds_at(&x).unwrap(),
                    exact,
                    "energy–Casimir at {params:?} {names:?}"
                );
                if exact {
                    definite += 1;
                } else {
                    indefinite += 1;
                }
            }
        }
        assert!(
            definite > 0 && indefinite > 0,
            "definite {definite}, not {indefinite}"
        );
        (stable, unstable)
    }

    fn conditions(
        s: &lie::spec_file::SystemModel,
        point: &[Polynomial],
        values: &[(usize, Polynomial)],
    ) -> PointConditions {
        let cas = s.tensor.casimirs(2).unwrap();
        point_conditions_casimirs(&s.tensor, &s.equations(), &cas, point, 1, values).unwrap()
    }

    #[test]
    fn the_sleeping_top_is_spectrally_stable_exactly_where_its_condition_says() {
        let model = load("examples/specs/heavy_top.lie");
        let s = model.system("HeavyTop").unwrap();
        // The point (0, 0, L, 0, 0, 1), L the variable after the layout (6 + 6 + 6); I1 and I2
        // free, then I2 = I1.
        let l = Polynomial::var(18);
        let point = [0, 0, 2, 0, 0, 1].map(|e| match e {
            2 => l.clone(),
            1 => Polynomial::constant(Rational::ONE),
            _ => Polynomial::zero(),
        });
        let at = |names: &[Rational]| {
            let mut mu = vec![Rational::ZERO; 6];
            mu[2] = names[0].clone();
            mu[5] = Rational::ONE;
            mu
        };
        let values = [q(1, 2), q(1, 1), q(2, 1), q(3, 1)];
        let ls = [q(1, 2), q(19, 10), q(21, 10), q(5, 1)];
        let free = conditions(&s, &point, &[]);
        let mut samples = Vec::new();
        for i1 in &values {
            for i2 in &values {
                for m in &values[..2] {
                    for l in &ls {
                        for i3 in [q(1, 2), q(4, 1)] {
                            let params =
                                vec![i1.clone(), i2.clone(), i3, m.clone(), q(1, 1), q(1, 1)];
                            samples.push((params, vec![l.clone()]));
                        }
                    }
                }
            }
        }
        let (stable, unstable) = agree(&s, &free, &samples, &at);
        assert!(stable > 10 && unstable > 10, "{stable} {unstable}");
        // I2 = I1 (the Lagrange top): the factor L² − 4 I1 m g l appears.
        let i2 = s.tensor.coordinates().param(1);
        let i1 = Polynomial::var(s.tensor.coordinates().param(0));
        let lagrange = conditions(&s, &point, &[(i2, i1)]);
        let text = lie::render::render_condition(
            lagrange.spectral.as_ref().unwrap(),
            lie::render::Style::Sympy,
            &lie::render::styled_names(
                &[s.tensor.coordinates().symbols().names(), &["L".to_string()]].concat(),
                lie::render::Style::Sympy,
            ),
        );
        assert!(text.contains("4*I1*m*g*l - L**2 <= 0"), "{text}");
        let symmetric: Vec<_> = samples
            .iter()
            .filter(|(p, _)| p[0] == p[1])
            .cloned()
            .collect();
        let (stable, unstable) = agree(&s, &lagrange, &symmetric, &at);
        assert!(stable > 3 && unstable > 3, "{stable} {unstable}");
    }

    /// A parameter named `lambda_` and one named `sqrt`: the characteristic polynomial's variable
    /// takes another name, and `"symbols"` says what each is.
    #[test]
    fn the_eigenvalue_variable_never_takes_a_name_of_the_system() {
        let spec = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
system Body on Se2 { bracket minus; magnetic (Vx, Vy) = lambda_; hamiltonian 1/2*Pi^2/I + 1/2*Px^2/sqrt + 1/2*Py^2/m2; }";
        let dir = std::env::temp_dir().join(format!("lie-lambda-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("body.lie");
        std::fs::write(&file, spec).unwrap();
        let (code, out, err) = super::lie(&[
            "stability",
            file.to_str().unwrap(),
            "--system",
            "Body",
            "--at",
            "w,0,0",
            "--param",
            "I=1",
            "--param",
            "sqrt=2",
            "--param",
            "m2=4",
            "--format",
            "json",
        ]);
        std::fs::remove_dir_all(&dir).ok();
        assert_eq!(code, 0, "{err}");
        let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(doc["symbols"]["lambda_"], "parameter", "{doc}");
        assert_eq!(doc["symbols"]["lambda__"], "eigenvalue variable", "{doc}");
        let p = doc["characteristic_polynomial"].as_str().unwrap();
        assert!(p.starts_with("lambda__**2 + "), "{p}");
        assert!(p.contains("lambda_**2"), "{p}");
    }

    #[test]
    fn the_pure_rotations_with_circulation_are_unstable_exactly_inside_the_band() {
        let spec = "algebra Se2 { basis Omega, Vx, Vy; dual Pi, Px, Py; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }
system Body on Se2 { bracket minus; magnetic (Vx, Vy) = Gamma; hamiltonian 1/2*Pi^2/I + 1/2*Px^2/m1 + 1/2*Py^2/m2; }";
        let model = lie::spec_file::load(spec).unwrap();
        let s = model.system("Body").unwrap();
        let k = s.tensor.coordinates().parameters.len();
        let w = Polynomial::var(6 + k);
        let c = conditions(&s, &[w, Polynomial::zero(), Polynomial::zero()], &[]);
        // Parameters in the order of the file: Gamma, I, m1, m2.
        let names = s.tensor.coordinates().parameters.clone();
        assert_eq!(names, ["Gamma", "I", "m1", "m2"]);
        let mut samples = Vec::new();
        for gamma in [q(1, 1), q(2, 1)] {
            for w in 0..=12 {
                // I = 1, m1 = 2, m2 = 4: the band Γ/m2 < Ω < Γ/m1 is (Γ/4, Γ/2).
                let w = q(w, 16) * gamma.clone();
                samples.push((vec![gamma.clone(), q(1, 1), q(2, 1), q(4, 1)], vec![w]));
            }
        }
        let at = |n: &[Rational]| vec![n[0].clone(), Rational::ZERO, Rational::ZERO];
        agree(&s, &c, &samples, &at);
        // Inside the band exactly: unstable at 5/16 Γ … 7/16 Γ, stable at the ends and outside.
        for (params, names) in &samples {
            let omega = names[0].clone().checked_div(&params[0]).unwrap();
            let inside = omega > q(1, 4) && omega < q(1, 2);
            let mut x = vec![Rational::ZERO; 6 + k];
            x[3..3 + k].clone_from_slice(params);
            x.push(names[0].clone());
            assert_eq!(
                c.spectral.as_ref().unwrap().holds_at(&x),
                Some(!inside),
                "{omega:?}"
            );
        }
    }
}

/// `lie stability --at w,0,0 --region w=0..1,Gamma=0..2 --out DIR`: the pure rotations' plane of
/// w and Γ, each cell judged from the closed-form condition; cells spread over the plane judged
/// a second way by the exact analysis at the cell's centre (`lie stability` at numbers), and the
/// unstable share against the area of the wedge 2·w < Γ < 4·w in the box (1/4).
#[test]
fn the_region_of_the_pure_rotations_is_the_exact_analysis_cell_by_cell() {
    let dir = std::env::temp_dir().join(format!("lie-region-{}", std::process::id()));
    let (code, out, err) = lie(&[
        "stability",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--mass",
        "1,2,4",
        "--at",
        "w,0,0",
        "--region",
        "w=0..1,Gamma=0..2",
        "--out",
        dir.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    for ext in ["svg", "png", "pdf"] {
        assert!(dir.join(format!("region.{ext}")).exists(), "{ext}");
    }
    std::fs::remove_dir_all(&dir).ok();
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows: Vec<&str> = doc["region"]["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap())
        .collect();
    let n = rows.len();
    assert!(n >= 50 && rows.iter().all(|r| r.len() == n), "{n}");
    let unstable = rows
        .iter()
        .flat_map(|r| r.chars())
        .filter(|c| *c == 'u')
        .count();
    let share = unstable as f64 / (n * n) as f64;
    assert!((share - 0.25).abs() < 4.0 / n as f64, "{share}");
    let mut checked = 0;
    for j in (0..n).step_by(n / 9 + 1) {
        for i in (0..n).step_by(n / 7 + 1) {
            // The centre: w = (2i + 1)/(2n), Γ = 2·(2j + 1)/(2n).
            let w = format!("{}/{}", 2 * i + 1, 2 * n);
            let gamma = format!("{}/{}", 2 * (2 * j + 1), 2 * n);
            let (code, verdict, err) = lie(&[
                "stability",
                "examples/specs/circulation.lie",
                "--system",
                "Circulation",
                "--mass",
                "1,2,4",
                "--at",
                &format!("{w},0,0"),
                "--param",
                &format!("Gamma={gamma}"),
            ]);
            assert_eq!(code, 0, "{err}");
            let cell = rows[j].as_bytes()[i] as char;
            let last = verdict.lines().last().unwrap();
            if i == j {
                // The centre is on the boundary Γ = 2·w: the spectrum is {0}, twice and not
                // semisimple, so spectrally stable (the condition's ≥), while the exact verdict
                // goes further, to the nonlinear instability of a degenerate saddle.
                assert_eq!(cell, 's', "w = {w}, Γ = {gamma}");
                assert!(verdict.contains("lambda^2\n") && last.contains("unstable"));
                continue;
            }
            let expected = if last.contains("unstable") { 'u' } else { 's' };
            assert_eq!(cell, expected, "w = {w}, Γ = {gamma}: {last}");
            checked += 1;
        }
    }
    assert!(checked >= 40, "{checked}");
}

/// `lie continue`: the sleeping top's Hamiltonian–Hopf point and the pure rotations' changes,
/// located on their branches and checked against the exact roots of the closed-form conditions
/// (`lie stability` at the point written in names); the branch's verdicts against perturbed
/// integrations; the diagram written.
mod continuation {
    use super::{excursion, lie};
    use lie::field::CompiledField;

    fn branch(args: &[&str]) -> serde_json::Value {
        let mut all = vec!["continue"];
        all.extend(args);
        all.extend(["--format", "json"]);
        let (code, out, err) = lie(&all);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).unwrap()
    }

    fn values(doc: &serde_json::Value, kind: &str) -> Vec<f64> {
        doc["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|b| b["kind"].as_str().unwrap().starts_with(kind))
            .map(|b| b["value"].as_f64().unwrap())
            .collect()
    }

    const TOP: [&str; 16] = [
        "examples/specs/heavy_top.lie",
        "--system",
        "HeavyTop",
        "--param",
        "I1=1",
        "--param",
        "I2=1",
        "--param",
        "I3=1/2",
        "--param",
        "m=1",
        "--param",
        "g=1",
        "--param",
        "l=1",
        "--at",
    ];

    #[test]
    fn the_sleeping_tops_hamiltonian_hopf_point_is_the_root_of_its_condition() {
        let mut args = TOP.to_vec();
        args.extend(["0,0,1,0,0,1", "--vary", "M3=1..3"]);
        let doc = branch(&args);
        assert_eq!(doc["parameter"], "M3");
        assert_eq!(doc["complete"], true);
        let hh = values(&doc, "Hamiltonian–Hopf");
        // The exact root: the factor 4·I1·m·g·l − L² of `lie stability --at 0,0,L,0,0,1
        // --param I2=I1` vanishes at L = 2√(I1 m g l) = 2.
        let (code, conditions, err) = lie(&[
            "stability",
            "examples/specs/heavy_top.lie",
            "--system",
            "HeavyTop",
            "--at",
            "0,0,L,0,0,1",
            "--param",
            "I2=I1",
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(conditions.contains("4·I1·m·g·l − L² ≤ 0"), "{conditions}");
        assert_eq!(hh.len(), 1, "{doc}");
        assert!((hh[0] - 2.0).abs() < 1e-10, "{hh:?}");
        // Its exact value, from the conditions at the point written in M3.
        let hopf = &doc["bifurcations"][0];
        assert_eq!(hopf["exact"], "2", "{doc}");
        assert_eq!(hopf["factor"], "M3 - 2", "{doc}");
        // The verdicts: unstable below, spectrally stable above; a perturbation of 10⁻⁴ grows to
        // order one below and stays small above.
        let model = super::load("examples/specs/heavy_top.lie");
        let s = model.system("HeavyTop").unwrap();
        let field =
            CompiledField::<6>::new(&s.equations(), &[1.0, 1.0, 0.5, 1.0, 1.0, 1.0], None).unwrap();
        for p in doc["branch"].as_array().unwrap().iter().step_by(7) {
            let value = p["value"].as_f64().unwrap();
            if (value - 2.0).abs() < 0.15 {
                continue;
            }
            let mu: Vec<f64> = p["point"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let mu: [f64; 6] = std::array::from_fn(|i| mu[i]);
            let far = excursion(&field, mu, [1e-4, 1e-4, 0.0, 0.0, 0.0, 0.0], 60.0);
            match p["verdict"].as_str().unwrap() {
                "unstable" => assert!(value < 2.0 && far > 0.05, "{value}: {far}"),
                "spectrally stable" => assert!(value > 2.0 && far < 1e-2, "{value}: {far}"),
                v => panic!("{value}: {v}"),
            }
        }
    }

    #[test]
    fn the_pure_rotations_change_stability_at_the_roots_of_their_condition() {
        let dir = std::env::temp_dir().join(format!("lie-continue-{}", std::process::id()));
        let doc = branch(&[
            "examples/specs/circulation.lie",
            "--system",
            "Circulation",
            "--mass",
            "1,2,4",
            "--param",
            "Gamma=1",
            "--at",
            "0.05,0,0",
            "--vary",
            "Pi=0.05..0.8",
            "--out",
            dir.to_str().unwrap(),
        ]);
        // (Γ·I − m1·w)(Γ·I − m2·w) = 0 at w = 1/4 and 1/2 (I = 1, m1 = 2, m2 = 4, Γ = 1).
        // Branch points: the families of translations branch off there.
        let zeros = values(&doc, "branch point");
        assert_eq!(zeros.len(), 2, "{doc}");
        assert!(
            (zeros[0] - 0.25).abs() < 1e-10 && (zeros[1] - 0.5).abs() < 1e-10,
            "{zeros:?}"
        );
        let exact: Vec<&str> = doc["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b["exact"].as_str().unwrap())
            .collect();
        assert_eq!(exact, ["1/4", "1/2"], "{doc}");
        assert_eq!(doc["symbols"]["Pi"], "coordinate", "{doc}");
        let verdicts: Vec<(f64, &str)> = doc["branch"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| (p["value"].as_f64().unwrap(), p["verdict"].as_str().unwrap()))
            .collect();
        for (w, v) in verdicts {
            let inside = w > 0.25 && w < 0.5;
            assert_eq!(v == "unstable", inside, "{w}: {v}");
        }
        for ext in ["svg", "png", "pdf"] {
            assert!(dir.join(format!("branch.{ext}")).exists(), "{ext}");
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    /// I2 in a denominator: the branch in I2 from 1 towards −1 stops before 0 and reports no
    /// zero eigenvalue at the pole, where the determinant changes sign through infinity. Its
    /// changes are the roots of the factors `lie stability` prints at the point with I2 free:
    /// 4·I2 − 1 (a zero eigenvalue) and 23·I2² + 8·I2 − 4 (two pairs meet off the axis). A
    /// start at I2 = 0 is refused.
    #[test]
    fn a_branch_stops_where_a_denominator_vanishes() {
        let mut top = TOP.to_vec();
        top.drain(5..7);
        let mut at = top.clone();
        at.extend(["0,0,1,0,0,1"]);
        let (code, conditions, err) = lie(&[&["stability"][..], &at].concat());
        assert_eq!(code, 0, "{err}");
        assert!(
            conditions.contains("4·I2 − 1 ≥ 0") && conditions.contains("23·I2² + 8·I2 − 4 ≤ 0"),
            "{conditions}"
        );
        let mut args = at.clone();
        args.extend(["--vary", "I2=1..-1", "--steps", "20"]);
        let doc = branch(&args);
        assert_eq!(doc["complete"], false, "{doc}");
        assert_eq!(doc["undefined_at"], 0.0, "{doc}");
        let zeros = values(&doc, "branch point");
        assert_eq!(zeros.len(), 1, "{doc}");
        assert!((zeros[0] - 0.25).abs() < 1e-10, "{zeros:?}");
        let meet = values(&doc, "collision");
        let root = (-8.0 + 432f64.sqrt()) / 46.0;
        assert_eq!(meet.len(), 1, "{doc}");
        assert!((meet[0] - root).abs() < 1e-10, "{meet:?} vs {root}");
        let exact: Vec<(&str, &str)> = doc["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| (b["exact"].as_str().unwrap(), b["factor"].as_str().unwrap()))
            .collect();
        assert!(
            exact.contains(&("1/4", "4*I2 - 1"))
                && exact.contains(&("(-8 + (432)**(1/2))/(46)", "23*I2**2 + 8*I2 - 4")),
            "{exact:?}"
        );
        let last = doc["branch"].as_array().unwrap().last().unwrap()["value"]
            .as_f64()
            .unwrap();
        assert!(last > 0.0, "{last}");
        let mut zero = TOP.to_vec();
        zero[6] = "I2=0";
        zero.extend(["0,0,1,0,0,1", "--vary", "M3=1..3"]);
        let (code, _, err) = lie(&[&["continue"][..], &zero].concat());
        assert_eq!(code, 1, "{err}");
        assert!(err.contains("a parameter in a denominator is 0"), "{err}");
    }

    const BIF: &str = "examples/specs/bifurcations.lie";

    /// The branch's points as (value, point, verdict, eigenvalues).
    type Point = (f64, Vec<f64>, String, Vec<(f64, f64)>);

    fn points(doc: &serde_json::Value) -> Vec<Point> {
        let floats = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        doc["branch"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let ev = p["eigenvalues"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|e| {
                        let e = floats(e);
                        (e[0], e[1])
                    })
                    .collect();
                (
                    p["value"].as_f64().unwrap(),
                    floats(&p["point"]),
                    p["verdict"].as_str().unwrap().to_string(),
                    ev,
                )
            })
            .collect()
    }

    fn kinds(doc: &serde_json::Value) -> Vec<(String, f64)> {
        doc["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| {
                (
                    b["kind"].as_str().unwrap().to_string(),
                    b["value"].as_f64().unwrap(),
                )
            })
            .collect()
    }

    /// The pure rotations' branch points at w = 1/4 and 1/2 (the roots of (Γ·I − m1·w)(Γ·I −
    /// m2·w)), the same for 1, 10 and 1000 steps and for ranges a thousand times narrower and
    /// wider: the step grows only where the eigenvalues move little, so no window is stepped
    /// over.
    #[test]
    fn the_same_changes_are_found_at_any_step_and_range() {
        let rotations = |range: &str, steps: &str| {
            let at = format!("{},0,0", range.split("..").next().unwrap());
            branch(&[
                "examples/specs/circulation.lie",
                "--system",
                "Circulation",
                "--mass",
                "1,2,4",
                "--param",
                "Gamma=1",
                "--at",
                &at,
                "--vary",
                &format!("Pi={range}"),
                "--steps",
                steps,
            ])
        };
        for (range, roots) in [
            ("0.05..0.8", &[0.25, 0.5][..]),
            ("0.2496..0.2504", &[0.25][..]),
            ("0.05..750", &[0.25, 0.5][..]),
        ] {
            for steps in ["1", "10", "1000"] {
                if steps == "1000" && range == "0.05..750" {
                    continue;
                }
                let doc = rotations(range, steps);
                assert_eq!(doc["complete"], true, "{range} {steps}");
                let found = kinds(&doc);
                assert_eq!(found.len(), roots.len(), "{range} {steps}: {found:?}");
                for ((kind, value), root) in found.iter().zip(roots) {
                    assert_eq!(kind, "branch point", "{range} {steps}");
                    assert!((value - root).abs() < 1e-10, "{range} {steps}: {value}");
                }
                assert!(points(&doc).len() > steps.parse::<usize>().unwrap().min(64));
            }
        }
    }

    /// Two pairs of eigenvalues through 0 at once (no test function changes sign there): the
    /// change of the invariants is located by bisection, a branch point at exactly s = 0, for 1
    /// and 1000 steps; each point's eigenvalues are ±√s twice, as by hand.
    #[test]
    fn a_double_zero_is_found() {
        for steps in ["1", "1000"] {
            let doc = branch(&[
                BIF,
                "--system",
                "Twin",
                "--at",
                "0,0,0,0,1",
                "--vary",
                "s=-1..1",
                "--steps",
                steps,
            ]);
            assert_eq!(doc["complete"], true);
            let found = kinds(&doc);
            assert_eq!(found.len(), 1, "{found:?}");
            assert_eq!(found[0].0, "branch point");
            assert!(found[0].1.abs() < 1e-10, "{found:?}");
            assert_eq!(doc["bifurcations"][0]["exact"], "0", "{doc}");
            for (s, _, verdict, ev) in points(&doc) {
                let root = s.abs().sqrt();
                for (re, im) in &ev {
                    let (re, im) = if s < 0.0 { (*im, *re) } else { (*re, *im) };
                    assert!((re.abs() - root).abs() < 1e-9 && im == 0.0, "{s}: {ev:?}");
                }
                let stable = if s < 0.0 {
                    "nonlinearly stable"
                } else {
                    "unstable"
                };
                if s.abs() > 1e-9 {
                    assert_eq!(verdict, stable, "{s}");
                }
            }
        }
    }

    /// The pitchfork's side branch x = √s followed from s = 1 through the fold at s = 0, where
    /// it meets the trivial branch (a fold and a branch point at once), back out of the range
    /// at s = 1 on x = −√s; every point on x² = s and nonlinearly stable (3x² − s = 2s > 0).
    #[test]
    fn a_branch_is_followed_around_a_fold() {
        for steps in ["5", "500"] {
            let doc = branch(&[
                BIF,
                "--system",
                "Pitchfork",
                "--at",
                "1,0,1",
                "--vary",
                "s=1..-1",
                "--steps",
                steps,
            ]);
            assert_eq!(doc["complete"], true);
            let mut found = kinds(&doc);
            found.sort_by(|a, b| a.0.cmp(&b.0));
            assert_eq!(found.len(), 2, "{found:?}");
            assert_eq!(
                (found[0].0.as_str(), found[1].0.as_str()),
                ("branch point", "fold")
            );
            assert!(found.iter().all(|(_, v)| v.abs() < 1e-9), "{found:?}");
            let pts = points(&doc);
            for (s, p, verdict, _) in &pts {
                assert!((p[0] * p[0] - s).abs() < 1e-9, "{s}: {p:?}");
                if *s > 1e-8 {
                    assert_eq!(verdict, "nonlinearly stable", "{s}");
                }
            }
            let last = pts.last().unwrap();
            assert_eq!(last.0, 1.0);
            assert!((last.1[0] + 1.0).abs() < 1e-12, "{:?}", last.1);
        }
    }

    /// The circle x² + s² = 1 started at its fold s = −1: followed round through the other fold
    /// at s = 1 and back to its start, "closed"; stable where x > 0 and unstable where x < 0
    /// (the eigenvalues ±√(−2x)).
    #[test]
    fn a_closed_branch_says_closed() {
        let doc = branch(&[
            BIF, "--system", "Circle", "--at", "0,0,1", "--vary", "s=-1..2", "--steps", "10",
        ]);
        assert_eq!(doc["closed"], true, "{doc}");
        assert_eq!(doc["complete"], true);
        let found = kinds(&doc);
        assert_eq!(found.len(), 2, "{found:?}");
        assert!(found
            .iter()
            .all(|(k, v)| k == "fold" && (v.abs() - 1.0).abs() < 1e-9));
        let pts = points(&doc);
        assert_eq!(pts.first().unwrap().1, pts.last().unwrap().1);
        assert!(pts.iter().any(|p| p.1[0] < -0.9) && pts.iter().any(|p| p.1[0] > 0.9));
        for (s, p, verdict, ev) in &pts {
            assert!((p[0] * p[0] + s * s - 1.0).abs() < 1e-9, "{s}: {p:?}");
            let growth = ev.iter().map(|e| e.0).fold(0.0, f64::max);
            assert!(
                (growth - (2.0 * p[0]).min(0.0).abs().sqrt()).abs() < 1e-9,
                "{p:?}"
            );
            if p[0].abs() > 1e-6 {
                let want = if p[0] > 0.0 {
                    "nonlinearly stable"
                } else {
                    "unstable"
                };
                assert_eq!(verdict, want, "{p:?}");
            }
        }
    }

    /// I2 = 10⁻²⁶ beside I1 = 1: the rounded linearization's eigenvalues are noise (they jump
    /// between 10¹² real and imaginary however short the step), so the branch stops there and
    /// says so, not complete, in a bounded time.
    #[test]
    fn eigenvalues_the_rounding_cannot_resolve_stop_the_branch() {
        let mut args = TOP.to_vec();
        args[6] = "I2=1e-26";
        args.extend(["0,0,1,0,0,1", "--vary", "M3=1..3", "--steps", "20"]);
        let doc = branch(&args);
        assert_eq!(doc["complete"], false, "{doc}");
        assert!(doc["unresolved_at"].as_f64().is_some(), "{doc}");
    }

    #[test]
    fn a_start_that_is_no_equilibrium_and_a_bad_range_are_refused() {
        for (extra, says) in [
            (
                &["0.1,0.2,1,0,0,1", "--vary", "M3=1..3"][..],
                "is not an equilibrium",
            ),
            (
                &["0,0,1,0,0,1", "--vary", "M3=2..3"][..],
                "but the range starts at 2",
            ),
            (&["0,0,1,0,0,1", "--vary", "M3"][..], "write NAME=A..B"),
            (
                &["0,0,1,0,0,1", "--vary", "M3=1..1"][..],
                "the range is empty",
            ),
            (
                &["0,0,1,0,0,1", "--vary", "M3=1..nan"][..],
                "is not a finite number",
            ),
            (
                &["0,0,1,0,0,-1e308", "--vary", "M3=1..3"][..],
                "beyond the range of floating point",
            ),
            (
                &["0,0,1,0,0,1", "--vary", "x=0..1"][..],
                "not a parameter or a coordinate",
            ),
        ] {
            let mut args = vec!["continue"];
            args.extend(TOP);
            args.extend(extra);
            let (code, _, err) = lie(&args);
            assert_eq!(code, 1, "{extra:?}: {err}");
            assert!(err.contains(says), "{extra:?}: {err}");
        }
    }
}

/// The free rigid body's equilibria on leaves |m|² = 10⁻²⁰, 1 and 10¹⁰⁰: the same six, the
/// principal axes scaled to the leaf, each on it, with the verdicts known by hand (the minor and
/// major axes stable, the intermediate one unstable); a point given with `--at` is among them.
#[test]
fn the_equilibria_on_a_leaf_do_not_depend_on_its_scale() {
    let read = |v: &serde_json::Value| -> f64 {
        match v {
            serde_json::Value::String(s) => match s.split_once('/') {
                Some((a, b)) => a.parse::<f64>().unwrap() / b.parse::<f64>().unwrap(),
                None => s.parse().unwrap(),
            },
            v => v.as_f64().unwrap(),
        }
    };
    for (level, size) in [
        ("1/100000000000000000000", 1e-20),
        ("1", 1.0),
        ("1e100", 1e100),
    ] {
        let (code, out, err) = lie(&[
            "equilibria",
            "examples/specs/so3.lie",
            "--system",
            "RigidBody",
            "--casimir",
            level,
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
        let found = doc["equilibria"].as_array().unwrap();
        assert_eq!(found.len(), 6, "{level}: {doc}");
        let mut axes = Vec::new();
        for e in found {
            let p: Vec<f64> = e["point"].as_array().unwrap().iter().map(read).collect();
            let norm2: f64 = p.iter().map(|x| x * x).sum();
            assert!(
                (norm2 / size - 1.0).abs() < 1e-9,
                "{level}: {p:?} is not on the leaf"
            );
            let r = size.sqrt();
            let axis = (0..3)
                .find(|&i| (p[i].abs() / r - 1.0).abs() < 1e-9)
                .unwrap();
            assert!(p
                .iter()
                .enumerate()
                .all(|(i, x)| i == axis || x.abs() < 1e-9 * r));
            let want = if axis == 1 {
                "unstable"
            } else {
                "nonlinearly stable"
            };
            assert_eq!(e["verdict"], want, "{level}: {p:?}");
            axes.push((axis, p[axis] > 0.0));
        }
        axes.sort();
        axes.dedup();
        assert_eq!(axes.len(), 6, "{level}: {axes:?}");
    }
    let (code, out, err) = lie(&[
        "equilibria",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--at",
        "0,0,1/10000000000",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("6 equilibria found"), "{out}");
    assert!(
        out.contains("(m1, m2, m3) = (0, 0, 1/10000000000): nonlinearly stable"),
        "{out}"
    );
}

/// Free motion on h5 (ẋᵢ = yᵢ·z, ẏᵢ = 0): its equilibria on the leaf z = 1 are the plane
/// y1 = y2 = 0, reported once with dimension 2 and its two directions, linearly unstable (a
/// Jordan block: a perturbation in y drifts x linearly).
#[test]
fn a_plane_of_equilibria_has_dimension_two() {
    let (code, out, err) = lie(&[
        "equilibria",
        "examples/specs/bifurcations.lie",
        "--system",
        "Drift",
        "--casimir",
        "1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(doc["equilibria"].as_array().unwrap().is_empty(), "{doc}");
    let fam = &doc["families"][0];
    assert_eq!(doc["families"].as_array().unwrap().len(), 1, "{doc}");
    assert_eq!(fam["dimension"], 2, "{doc}");
    assert_eq!(fam["point"], serde_json::json!(["0", "0", "0", "0", "1"]));
    assert_eq!(
        fam["tangents"],
        serde_json::json!([["1", "0", "0", "0", "0"], ["0", "0", "1", "0", "0"]])
    );
    assert_eq!(fam["at_point"]["verdict"], "linearly unstable", "{doc}");
}
