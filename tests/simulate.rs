//! Validation of the integrators and the reconstruction against closed-form motion.

#[path = "../examples/common/instances.rs"]
mod instances;

use instances::Circulation;
use lie::groups::{spatial_momentum, Se2Element};
use lie::integrate::{
    dop853_step, dopri, dopri_step, integrate_fixed, midpoint_step, rk4_step, CirculationSplitting,
    DopriOptions, FixedMethod, Pair,
};

fn diag(i: f64, m1: f64, m2: f64) -> [[f64; 3]; 3] {
    [[i, 0.0, 0.0], [0.0, m1, 0.0], [0.0, 0.0, m2]]
}

fn casimir(gamma: f64, m: &[f64; 3]) -> f64 {
    2.0 * m[0] * gamma + m[1] * m[1] + m[2] * m[2]
}

/// Advances μ with `step` and g with the exact exponential of the midpoint velocity.
fn run(
    body: &Circulation,
    mu0: [f64; 3],
    h: f64,
    steps: usize,
    step: impl Fn(&[f64; 3]) -> [f64; 3],
    mut each: impl FnMut(f64, &[f64; 3], &Se2Element),
) {
    let mut mu = mu0;
    let mut g = Se2Element::IDENTITY;
    each(0.0, &mu, &g);
    for k in 1..=steps {
        let next = step(&mu);
        let mid = [
            0.5 * (mu[0] + next[0]),
            0.5 * (mu[1] + next[1]),
            0.5 * (mu[2] + next[2]),
        ];
        let xi = body.gradient(&mid);
        g = g.compose(&Se2Element::exp([h * xi[0], h * xi[1], h * xi[2]]));
        mu = next;
        each(k as f64 * h, &mu, &g);
    }
}

#[test]
fn a_circular_cylinder_with_circulation_moves_on_a_circle() {
    // R = 1 in a fluid of density 1, neutrally buoyant: m = π (body) + π (added) = 2π.
    let body_mass = lie::body::Ellipse::neutrally_buoyant(1.0, 1.0, 1.0).mass_matrix();
    let m = body_mass[1][1];
    assert!((m - 2.0 * std::f64::consts::PI).abs() < 1e-12);
    let gamma = 1.0;
    let body = Circulation::new(gamma, body_mass).unwrap();
    let v = 0.5;
    let mu0 = [0.0, m * v, 0.0];
    let radius = m * v / gamma;
    let period = 2.0 * std::f64::consts::PI * m / gamma;
    let steps = 4000;
    let h = period / steps as f64;
    let mut worst_radius = 0.0f64;
    let mut last = Se2Element::IDENTITY;
    run(
        &body,
        mu0,
        h,
        steps,
        |y| rk4_step(&body, y, h),
        |_, _, g| {
            // Centre (0, m v / Γ): V turns counter-clockwise at Γ/m.
            let d = ((g.x[0]).powi(2) + (g.x[1] - radius).powi(2)).sqrt();
            worst_radius = worst_radius.max((d - radius).abs());
            assert!(g.theta.abs() < 1e-12, "a circle with no rotation");
            last = *g;
        },
    );
    assert!(worst_radius < 1e-5 * radius, "{worst_radius}");
    // After one period it is back where it started.
    assert!(
        last.x[0].abs() < 1e-5 * radius && last.x[1].abs() < 1e-5 * radius,
        "{last:?}"
    );
}

#[test]
fn without_circulation_an_ellipse_translating_along_an_axis_keeps_doing_so() {
    let m = lie::body::Ellipse::neutrally_buoyant(1.0, 0.5, 1.0).mass_matrix();
    let body = Circulation::new(0.0, m).unwrap();
    let v = 0.8;
    let mu0 = [0.0, m[1][1] * v, 0.0];
    let h = 0.01;
    run(
        &body,
        mu0,
        h,
        1000,
        |y| rk4_step(&body, y, h),
        |t, mu, g| {
            assert!((g.x[0] - v * t).abs() < 1e-10);
            assert!(g.x[1].abs() < 1e-14 && g.theta.abs() < 1e-14);
            assert!((mu[1] - mu0[1]).abs() < 1e-14);
        },
    );
}

#[test]
fn implicit_midpoint_keeps_energy_and_casimir_to_round_off_over_a_million_steps() {
    let gamma = 0.7;
    let m = [[0.9, 0.1, 0.05], [0.1, 2.0, 0.2], [0.05, 0.2, 3.5]];
    let body = Circulation::new(gamma, m).unwrap();
    let mu0 = [0.3, 1.0, -0.4];
    let (h0, c0) = (body.energy(&mu0), casimir(gamma, &mu0));
    let mut worst_h = 0.0f64;
    let mut worst_c = 0.0f64;
    integrate_fixed(
        &body,
        FixedMethod::Midpoint,
        &mu0,
        0.01,
        1_000_000,
        |k, y| {
            if k % 1000 == 0 {
                worst_h = worst_h.max(((body.energy(y) - h0) / h0).abs());
                worst_c = worst_c.max(((casimir(gamma, y) - c0) / c0).abs());
            }
        },
    )
    .unwrap();
    assert!(worst_h < 1e-11, "relative energy drift {worst_h:e}");
    assert!(worst_c < 1e-11, "relative Casimir drift {worst_c:e}");
}

/// A method under test: name, expected order, one step, the step sizes.
type Case<'a> = (
    &'static str,
    f64,
    Box<dyn Fn(&[f64; 3], f64) -> [f64; 3] + 'a>,
    [f64; 4],
);

/// The slope of log(error) against log(h), by least squares.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0.ln()).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1.ln()).sum::<f64>() / n;
    let num: f64 = points
        .iter()
        .map(|p| (p.0.ln() - mx) * (p.1.ln() - my))
        .sum();
    let den: f64 = points.iter().map(|p| (p.0.ln() - mx).powi(2)).sum();
    num / den
}

fn error_at(
    body: &Circulation,
    mu0: [f64; 3],
    t_end: f64,
    h: f64,
    step: &dyn Fn(&[f64; 3], f64) -> [f64; 3],
    reference: [f64; 3],
) -> f64 {
    let n = (t_end / h).round() as usize;
    let mut y = mu0;
    for _ in 0..n {
        y = step(&y, h);
    }
    let _ = body;
    (0..3)
        .map(|i| (y[i] - reference[i]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn rk4_dopri_midpoint_and_splitting_converge_at_their_orders() {
    let gamma = 1.0;
    let m = diag(0.7, 2.4, 4.7);
    let body = Circulation::new(gamma, m).unwrap();
    let mu0 = [0.2, 2.0, 0.5];
    let t_end = 2.0;
    let reference = dopri(
        &body,
        &mu0,
        0.0,
        &[t_end],
        &DopriOptions {
            atol: 1e-14,
            rtol: 1e-14,
            ..DopriOptions::default()
        },
    )
    .unwrap()
    .states[0];
    let split = CirculationSplitting {
        inertia: 0.7,
        m1: 2.4,
        m2: 4.7,
        gamma,
    };
    let methods: [Case; 5] = [
        (
            "rk4",
            4.0,
            Box::new(|y, h| rk4_step(&body, y, h)),
            [0.1, 0.05, 0.025, 0.0125],
        ),
        (
            "dopri5",
            5.0,
            Box::new(|y, h| dopri_step(&body, y, h).0),
            [0.2, 0.1, 0.05, 0.025],
        ),
        (
            "dop853",
            8.0,
            Box::new(|y, h| dop853_step(&body, y, h, (1e-10, 1e-10)).0),
            [0.25, 0.2, 0.125, 0.1],
        ),
        (
            "midpoint",
            2.0,
            Box::new(|y, h| midpoint_step(&body, y, h, 1e-15).unwrap()),
            [0.05, 0.025, 0.0125, 0.00625],
        ),
        (
            "splitting",
            2.0,
            Box::new(|y, h| split.step(y, h)),
            [0.05, 0.025, 0.0125, 0.00625],
        ),
    ];
    for (name, order, step, hs) in methods {
        let pts: Vec<(f64, f64)> = hs
            .iter()
            .map(|&h| (h, error_at(&body, mu0, t_end, h, &*step, reference)))
            .collect();
        let k = slope(&pts);
        assert!(
            (k - order).abs() < 0.3,
            "{name}: fitted order {k:.2}, expected {order} ({pts:?})"
        );
    }
}

#[test]
fn the_splitting_keeps_the_casimir_and_the_adaptive_method_meets_its_tolerance() {
    let gamma = 1.3;
    let split = CirculationSplitting {
        inertia: 0.7,
        m1: 2.4,
        m2: 4.7,
        gamma,
    };
    let mut y = [0.2, 2.0, 0.5];
    let c0 = casimir(gamma, &y);
    for _ in 0..100_000 {
        y = split.step(&y, 0.01);
    }
    assert!(((casimir(gamma, &y) - c0) / c0).abs() < 1e-12);

    let body = Circulation::new(gamma, diag(0.7, 2.4, 4.7)).unwrap();
    let mu0 = [0.2, 2.0, 0.5];
    let fine = dopri(
        &body,
        &mu0,
        0.0,
        &[5.0],
        &DopriOptions {
            atol: 1e-13,
            rtol: 1e-13,
            ..DopriOptions::default()
        },
    )
    .unwrap()
    .states[0];
    let coarse = dopri(
        &body,
        &mu0,
        0.0,
        &[1.0, 2.5, 5.0],
        &DopriOptions {
            atol: 1e-7,
            rtol: 1e-7,
            ..DopriOptions::default()
        },
    )
    .unwrap();
    assert_eq!(coarse.states.len(), 3);
    let err = (0..3)
        .map(|i| (coarse.states[2][i] - fine[i]).abs())
        .fold(0.0, f64::max);
    assert!(err < 1e-5, "{err}");
    assert!(coarse.accepted > 5);
}

#[test]
fn dop853_meets_its_tolerance_in_fewer_steps_than_dopri5() {
    let body = Circulation::new(1.3, diag(0.7, 2.4, 4.7)).unwrap();
    let mu0 = [0.2, 2.0, 0.5];
    let run = |pair, tol| {
        dopri(
            &body,
            &mu0,
            0.0,
            &[1.0, 2.5, 20.0],
            &DopriOptions {
                pair,
                atol: tol,
                rtol: tol,
                ..DopriOptions::default()
            },
        )
        .unwrap()
    };
    let fine = run(Pair::Dopri5, 1e-14).states[2];
    for tol in [1e-6, 1e-9, 1e-12] {
        let (d5, d8) = (run(Pair::Dopri5, tol), run(Pair::Dop853, tol));
        let err = (0..3)
            .map(|i| (d8.states[2][i] - fine[i]).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e3 * tol, "tol {tol}: error {err}");
        assert!(
            2 * d8.accepted < d5.accepted,
            "tol {tol}: {} steps against {}",
            d8.accepted,
            d5.accepted
        );
    }
}

#[test]
fn the_spatial_momentum_with_the_derived_psi_is_conserved() {
    // J = Ad*_{g⁻¹} μ + ψ(g) with ψ = (−Γ/2 ‖x₀‖², Γ J x₀): conserved by the motion. With the
    // paper's ψ (half of it) it is not — a third confirmation of the psiexpr verdict.
    let gamma = 0.9;
    let m = [[0.9, 0.1, 0.05], [0.1, 2.0, 0.2], [0.05, 0.2, 3.5]];
    let body = Circulation::new(gamma, m).unwrap();
    let mu0 = [0.3, 1.0, -0.4];
    let h = 1e-3;
    let j0 = spatial_momentum(gamma, &Se2Element::IDENTITY, mu0);
    let mut worst = 0.0f64;
    let mut worst_paper = 0.0f64;
    run(
        &body,
        mu0,
        h,
        5000,
        |y| midpoint_step(&body, y, h, 1e-15).unwrap(),
        |_, mu, g| {
            let j = spatial_momentum(gamma, g, *mu);
            worst = worst.max((0..3).map(|i| (j[i] - j0[i]).abs()).fold(0.0, f64::max));
            // The paper's ψ: half the affine term.
            let c = g.coadjoint(*mu);
            let full = lie::groups::circulation_psi(gamma, g);
            let jp = [
                c[0] + full[0] / 2.0,
                c[1] + full[1] / 2.0,
                c[2] + full[2] / 2.0,
            ];
            worst_paper =
                worst_paper.max((0..3).map(|i| (jp[i] - j0[i]).abs()).fold(0.0, f64::max));
        },
    );
    assert!(worst < 1e-6, "{worst}");
    assert!(worst_paper > 1e-2, "{worst_paper}");
}

/// `y' = y²`, which blows up at `t = 1/y₀`; the midpoint rule's quadratic has no real root once
/// `y` is large against `1/h`.
struct Square;

impl lie::VectorField<1> for Square {
    fn rhs(&self, y: &[f64; 1]) -> [f64; 1] {
        [y[0] * y[0]]
    }
    fn jacobian(&self, y: &[f64; 1]) -> [[f64; 1]; 1] {
        [[2.0 * y[0]]]
    }
}

#[test]
fn a_failed_midpoint_step_is_reported_at_its_time() {
    // One step knows no time: its error says only what failed.
    let e = midpoint_step(&Square, &[100.0], 0.1, 1e-15).unwrap_err();
    assert!(!e.to_string().contains("t ="), "{e}");
    assert!(e.to_string().contains("did not converge"), "{e}");
    // The integrator gives the time of the step that failed: after some steps, before blow-up.
    let h = 0.01;
    let e =
        integrate_fixed(&Square, FixedMethod::Midpoint, &[1.0], h, 1000, |_, _| {}).unwrap_err();
    let lie::integrate::IntegrateError::NewtonFailed { t, .. } = e else {
        panic!("{e:?}")
    };
    assert!(t > 0.5 && t < 1.0, "t = {t}");
    assert_eq!((t / h).fract(), 0.0, "t = {t} is a step's start");
    assert_eq!(e.to_string().matches("t = ").count(), 1, "{e}");
}

/// `lie simulate` of the heavy top (I = (1, 1, 1/2), m = g = l = 1) with `extra` arguments: the
/// exit code, standard output and standard error.
fn heavy_top(extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "simulate",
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
    ];
    args.extend(extra);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(&args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// `--no-pose` integrates the momentum alone on se(3): no pose columns, and the same momentum as
/// the run with its pose (RK4 advances μ by itself either way).
#[test]
fn no_pose_integrates_the_momentum_alone() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "--mu0",
            "0.1,0.2,3,0,0.6,0.8",
            "--t-end",
            "2",
            "--dt",
            "0.01",
        ];
        args.extend(extra);
        let (code, out, err) = heavy_top(&args);
        assert_eq!(code, 0, "{err}");
        out
    };
    let (with, without) = (run(&[]), run(&["--no-pose"]));
    let header = |s: &str| s.lines().next().unwrap().to_string();
    assert!(header(&with).contains(",x,y,z,"), "{}", header(&with));
    assert_eq!(header(&without), "t,M1,M2,M3,G1,G2,G3,H,C1,C2");
    assert_eq!(with.lines().count(), without.lines().count());
    for (a, b) in with.lines().zip(without.lines()).skip(1) {
        let a: Vec<f64> = a.split(',').map(|v| v.parse().unwrap()).collect();
        let b: Vec<f64> = b.split(',').map(|v| v.parse().unwrap()).collect();
        for i in 0..7 {
            assert!((a[i] - b[i]).abs() <= 1e-12, "{a:?} vs {b:?}");
        }
    }
}

/// `--ensemble FILE`: one CSV with a column `run`, each run's rows those of the same run with its
/// start as `--mu0` (second way), on se(3) with the pose; a file that does not fit is refused with
/// what it must hold.
#[test]
fn an_ensemble_is_its_runs_one_by_one() {
    let dir = std::env::temp_dir().join(format!("lie-ensemble-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let starts = [
        "0.1,0.2,3,0,0.6,0.8",
        "0.2,0.1,2,0.6,0,0.8",
        "-1,0.5,1,0.8,0.6,0",
    ];
    let file = dir.join("starts.csv");
    std::fs::write(&file, format!("M1,M2,M3,G1,G2,G3\n{}\n", starts.join("\n"))).unwrap();
    let lie = |extra: &[&str]| {
        let mut args = vec!["--t-end", "1", "--dt", "0.01", "--every", "10"];
        args.extend(extra);
        heavy_top(&args)
    };
    let (code, all, err) = lie(&["--ensemble", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let mut lines = all.lines();
    let header = lines.next().unwrap();
    for (k, start) in starts.iter().enumerate() {
        let (code, one, err) = lie(&["--mu0", start]);
        assert_eq!(code, 0, "{err}");
        let mut one = one.lines();
        assert_eq!(header, format!("run,{}", one.next().unwrap()));
        for row in one {
            assert_eq!(lines.next().unwrap(), format!("{},{row}", k + 1));
        }
    }
    assert_eq!(lines.next(), None);
    // Refused: a header that is not the coordinates, a short row, JSON.
    for (text, says) in [
        (
            "M1,M2\n1,2\n",
            "must name the coordinates of `HeavyTop` in order: M1,M2,M3,G1,G2,G3",
        ),
        (
            "M1,M2,M3,G1,G2,G3\n1,2,3\n",
            "line 2: 3 values for the 6 columns M1,M2,M3,G1,G2,G3",
        ),
        ("M1,M2,M3,G1,G2,G3\n", "has a header and no run"),
    ] {
        std::fs::write(&file, text).unwrap();
        let (code, _, err) = lie(&["--ensemble", file.to_str().unwrap()]);
        assert_eq!(code, 1, "{text}");
        assert!(err.contains(says), "{err}");
    }
    let (code, _, err) = lie(&["--ensemble", file.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 1);
    assert!(err.contains("drop --format json"), "{err}");
    // The runs' rows together stay within the limit, refused before any runs: three runs of 10⁶
    // steps need every 4th (3 × 250 001 rows; every 3rd would keep 3 × 333 335).
    std::fs::write(&file, format!("M1,M2,M3,G1,G2,G3\n{}\n", starts.join("\n"))).unwrap();
    let long = |every: &str| {
        heavy_top(&[
            "--t-end",
            "10000",
            "--dt",
            "0.01",
            "--every",
            every,
            "--method",
            "rk4",
            "--no-pose",
            "--ensemble",
            file.to_str().unwrap(),
        ])
    };
    let (code, _, err) = long("3");
    assert_eq!(code, 1);
    assert_eq!(
        err,
        "error: the output would have 1.000005e6 rows; the limit is 1000000: keep every k-th step \
         with --every 4 or more\n"
    );
    let (code, out, err) = long("4");
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 1 + 3 * 250_001);
    std::fs::remove_dir_all(&dir).ok();
}

/// An ensemble file may give parameter values per row after the coordinates (here I3 and m, over
/// the --param values): each run is the run with those values given by --param (second way).
#[test]
fn an_ensemble_with_parameter_columns_is_its_runs_with_those_values() {
    let dir = std::env::temp_dir().join(format!("lie-ensemble-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("starts.csv");
    let rows = [
        ("0.1,0.2,3,0,0.6,0.8", "1/2", "1"),
        ("0.1,0.2,3,0,0.6,0.8", "2", "1"),
        ("0.2,0.1,2,0.6,0,0.8", "0.5", "3"),
    ];
    let body: Vec<String> = rows
        .iter()
        .map(|(mu, i3, m)| format!("{mu},{i3},{m}"))
        .collect();
    std::fs::write(
        &file,
        format!("M1,M2,M3,G1,G2,G3,I3,m\n{}\n", body.join("\n")),
    )
    .unwrap();
    let lie = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "examples/specs/heavy_top.lie",
            "--system",
            "HeavyTop",
            "--param",
            "I1=1",
            "--param",
            "I2=1",
            "--param",
            "g=1",
            "--param",
            "l=1",
            "--t-end",
            "1",
            "--dt",
            "0.01",
            "--every",
            "10",
        ];
        args.extend(extra);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
        (
            out.status.code().unwrap_or(-1),
            text(out.stdout),
            text(out.stderr),
        )
    };
    // The columns give I3 and m; a --param of the same name is overridden row by row.
    for over in [&[][..], &["--param", "m=7"][..]] {
        let mut args = vec!["--ensemble", file.to_str().unwrap()];
        args.extend(over);
        let (code, all, err) = lie(&args);
        assert_eq!(code, 0, "{err}");
        let mut lines = all.lines().skip(1);
        for (k, (mu, i3, m)) in rows.iter().enumerate() {
            let (i3, m) = (format!("I3={i3}"), format!("m={m}"));
            let (code, one, err) = lie(&["--mu0", mu, "--param", &i3, "--param", &m]);
            assert_eq!(code, 0, "{err}");
            for row in one.lines().skip(1) {
                assert_eq!(lines.next().unwrap(), format!("{},{row}", k + 1));
            }
        }
        assert_eq!(lines.next(), None);
    }
    for (text, says) in [
        (
            "M1,M2,M3,G1,G2,G3,x\n1,2,3,0,0.6,0.8,1\n",
            "`x` in the header is no parameter of `HeavyTop`",
        ),
        (
            "M1,M2,M3,G1,G2,G3,m,m\n1,2,3,0,0.6,0.8,1,1\n",
            "names the parameter m twice",
        ),
        (
            "M1,M2,M3,G1,G2,G3,I3,m\n1,2,3,0,0.6,0.8,0,1\n",
            "run 1 (line 2 of",
        ),
    ] {
        std::fs::write(&file, text).unwrap();
        let (code, _, err) = lie(&["--ensemble", file.to_str().unwrap()]);
        assert_eq!(code, 1, "{text}");
        assert!(err.contains(says), "{err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `lie section --ensemble`: the sections of each row, numbered, each the section of that start
/// alone (second way), and one figure of them all; H and |γ|² hold at every crossing of
/// Chaplygin's body.
#[test]
fn a_section_of_an_ensemble_is_the_sections_of_its_runs() {
    let dir = std::env::temp_dir().join(format!("lie-section-ensemble-{}", std::process::id()));
    let run = |extra: &[&str]| {
        let mut args = vec![
            "section",
            "examples/specs/chaplygin.lie",
            "--system",
            "Chaplygin",
            "--param",
            "I=1",
            "--param",
            "m1=1",
            "--param",
            "m2=2",
            "--param",
            "Gamma=1",
            "--param",
            "W=1",
            "--param",
            "G=0.5",
            "--param",
            "a=0.3",
            "--param",
            "b=0.1",
            "--where",
            "Pi=0",
            "--direction",
            "up",
            "--t-end",
            "60",
        ];
        args.extend(extra);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let file = dir.join("starts.csv");
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string("examples/data/chaplygin_starts.csv").unwrap();
    let starts: Vec<&str> = text.lines().skip(1).take(2).collect();
    std::fs::write(&file, format!("Pi,Px,Py,Gx,Gy\n{}\n", starts.join("\n"))).unwrap();
    let out = dir.join("figures");
    let all = run(&[
        "--ensemble",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let mut lines = all.lines();
    assert_eq!(lines.next(), Some("run,t,Pi,Px,Py,Gx,Gy"));
    let (i, m1, m2, w, g, a, b) = (1.0, 1.0, 2.0, 1.0, 0.5, 0.3, 0.1);
    for (k, start) in starts.iter().enumerate() {
        let one = run(&["--mu0", start]);
        let rows: Vec<&str> = one.lines().skip(1).collect();
        assert!(rows.len() > 5, "{one}");
        for row in rows {
            assert_eq!(lines.next().unwrap(), format!("{},{row}", k + 1));
            let v: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
            let (pi, px, py, gx, gy) = (v[1], v[2], v[3], v[4], v[5]);
            let h = pi * pi / (2.0 * i)
                + px * px / (2.0 * m1)
                + py * py / (2.0 * m2)
                + w * (gx * py - gy * px)
                + g * (a * gx + b * gy);
            assert!(pi.abs() < 1e-12 && (h - 1.5).abs() < 1e-8, "{row}");
            assert!((gx * gx + gy * gy - 1.0).abs() < 1e-8, "{row}");
        }
    }
    assert_eq!(lines.next(), None);
    for ext in ["svg", "png", "pdf"] {
        assert!(out.join(format!("section.{ext}")).exists());
    }
    // A section needs a positive end time (the default step is a hundredth of it).
    let refused = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
        .args([
            "section",
            "examples/specs/so3.lie",
            "--system",
            "RigidBody",
            "--mu0",
            "1,1,1",
            "--where",
            "m2=0",
            "--t-end",
            "0",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(1));
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        err.contains("--t-end must be a positive number, got 0"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Lyapunov exponents by Benettin's method (`Simulation::lyapunov`, the tangent equation with the
/// exact Jacobian of the compiled field), each checked a second way.
mod lyapunov {
    use lie::dynamics::simulate::{Method, Simulation};
    use lie::integrate::rk4_step;
    use lie::stability::{stability, Verdict};
    use lie::{Rational, VectorField};

    lie::spec! {
        algebra Chain = so(3) + so(3) + so(3) + so(3) {
            basis e1, e2, e3, f1, f2, f3, g1, g2, g3, k1, k2, k3;
            dual a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
        }
        system Spins on Chain {
            hamiltonian 1/2*(a1^2 + b1^2 + c1^2 + d1^2) + 1/4*(a2^2 + b2^2 + c2^2 + d2^2)
                + 1/6*(a3^2 + b3^2 + c3^2 + d3^2)
                + J*(a1*b1 + a2*b2 + a3*b3 + b1*c1 + b2*c2 + b3*c3 + c1*d1 + c2*d2 + c3*d3);
        }
    }

    const SPEC: &str = "algebra So3 { basis e1, e2, e3; dual m1, m2, m3; [e1, e2] = e3; [e2, e3] = e1; [e3, e1] = e2; }
system Body on So3 { hamiltonian 1/2*m1^2/a + 1/2*m2^2/b + 1/2*m3^2/c; }
algebra Chain = so(3) + so(3) + so(3) + so(3) {
    basis e1, e2, e3, f1, f2, f3, g1, g2, g3, k1, k2, k3;
    dual a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
}
system Spins on Chain {
    hamiltonian 1/2*(a1^2 + b1^2 + c1^2 + d1^2) + 1/4*(a2^2 + b2^2 + c2^2 + d2^2)
        + 1/6*(a3^2 + b3^2 + c3^2 + d3^2)
        + J*(a1*b1 + a2*b2 + a3*b3 + b1*c1 + b2*c2 + b3*c3 + c1*d1 + c2*d2 + c3*d3);
}";

    fn request(name: &str, params: &[(&str, f64)], mu0: &[f64], t_end: f64) -> Simulation {
        let model = lie::spec_file::load(SPEC).unwrap();
        let s = model.system(name).unwrap();
        let mut o = Simulation::new(name, s.tensor.clone(), s.hamiltonian.clone());
        o.params = params.iter().map(|(n, v)| (n.to_string(), *v)).collect();
        o.mu0 = mu0.to_vec();
        o.t_end = t_end;
        o.method = Method::Dop853;
        o
    }

    #[test]
    fn at_a_saddle_the_exponent_is_the_exact_growth_rate_of_the_linearization() {
        // The rigid body I = (1, 2, 3) turning about its intermediate axis.
        let model = lie::spec_file::load(SPEC).unwrap();
        let s = model.system("Body").unwrap();
        let eq = s.equations();
        let q = |n: i64| Rational::from(n);
        let exact = stability(
            &s.tensor,
            &eq,
            &s.tensor.casimirs(2).unwrap(),
            &[],
            &[q(0), q(1), q(0)],
            &[q(1), q(2), q(3)],
        )
        .unwrap();
        assert_eq!(exact.verdict, Verdict::Unstable);
        let growth = exact.growth();
        assert!((growth - (1.0f64 / 12.0).sqrt()).abs() < 1e-12, "{growth}");
        for method in [Method::Rk4, Method::Dopri, Method::Dop853] {
            let mut o = request(
                "Body",
                &[("a", 1.0), ("b", 2.0), ("c", 3.0)],
                &[0.0, 1.0, 0.0],
                400.0,
            );
            o.method = method;
            o.dt = 0.01;
            let l = o.lyapunov(1.0).unwrap();
            // The estimate is the rate plus the first vector's transient, O(1/t).
            assert!(
                (l.exponent() - growth).abs() < 2e-3,
                "{method:?}: {} against {growth}",
                l.exponent()
            );
            assert_eq!(l.times.len(), 400);
        }
    }

    #[test]
    fn a_regular_motion_has_an_exponent_falling_like_log_t_over_t() {
        let o = request(
            "Body",
            &[("a", 1.0), ("b", 2.0), ("c", 3.0)],
            &[0.3, 1.0, 0.2],
            2000.0,
        );
        let l = o.lyapunov(1.0).unwrap();
        // Nearby motions on the integrable rigid body separate linearly in t: ln t / t.
        for (t, e) in l
            .times
            .iter()
            .zip(&l.estimates)
            .filter(|(t, _)| **t >= 100.0)
        {
            assert!(*e < 3.0 * t.ln() / t, "t = {t}: {e}");
        }
        assert!(
            l.exponent() > 0.0 && l.exponent() < 0.01,
            "{}",
            l.exponent()
        );
    }

    #[test]
    fn a_chaotic_exponent_is_what_two_nearby_orbits_of_the_generated_code_give() {
        let mu0 = [0.3, 1.0, 0.2, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let t_end = 3000.0;
        let l = request("Spins", &[("J", 0.5)], &mu0, t_end)
            .lyapunov(1.0)
            .unwrap();
        // The second way: no Jacobian, the macro's code, two orbits 10⁻⁹ apart, their distance
        // set back every unit of time.
        let field = Spins::new(0.5);
        let (mut x, mut y) = (mu0, mu0);
        y[0] += 1e-9;
        let mut logs = 0.0;
        for _ in 0..t_end as usize {
            for _ in 0..100 {
                x = rk4_step(&field, &x, 0.01);
                y = rk4_step(&field, &y, 0.01);
            }
            let d = (0..12).map(|i| (y[i] - x[i]).powi(2)).sum::<f64>().sqrt();
            logs += (d / 1e-9).ln();
            y = std::array::from_fn(|i| x[i] + (y[i] - x[i]) * 1e-9 / d);
        }
        let two_orbits = logs / t_end;
        let (lo, hi) = l.spread();
        assert!(l.exponent() > 0.1, "{}", l.exponent());
        assert!(
            (l.exponent() - two_orbits).abs() < 0.1 * two_orbits,
            "tangent {} ({lo}..{hi}), two orbits {two_orbits}",
            l.exponent()
        );
        // The macro's field and the compiled one are the same system's.
        let model = lie::spec_file::load(SPEC).unwrap();
        let compiled = lie::field::CompiledField::<12>::new(
            &model.system("Spins").unwrap().equations(),
            &[0.5],
            None,
        )
        .unwrap();
        let (f, g) = (field.rhs(&mu0), compiled.rhs(&mu0));
        assert!((0..12).all(|i| (f[i] - g[i]).abs() < 1e-14), "{f:?} {g:?}");
    }

    #[test]
    fn an_implicit_method_and_a_bad_interval_are_refused_by_name() {
        let mut o = request(
            "Body",
            &[("a", 1.0), ("b", 2.0), ("c", 3.0)],
            &[0.3, 1.0, 0.2],
            10.0,
        );
        o.method = Method::Midpoint;
        let e = o.lyapunov(1.0).unwrap_err();
        assert!(e.to_string().contains("rk4, dopri or dop853"), "{e}");
        o.method = Method::Dop853;
        for bad in [0.0, -1.0, f64::NAN] {
            let e = o.lyapunov(bad).unwrap_err();
            assert!(
                e.to_string().contains("interval must be a positive number"),
                "{e}"
            );
        }
        let e = o.lyapunov(1e-8).unwrap_err();
        assert!(
            e.to_string().contains("renormalizations; the limit is"),
            "{e}"
        );
    }
}

/// A level or a conserved quantity that does not read is refused with what is wrong in it (a
/// name that is no coordinate or parameter, a missing `=`) and what would be right, and no word
/// of a spec file's Hamiltonian.
#[test]
fn a_level_or_a_conserved_quantity_that_does_not_read_says_why() {
    let lie = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_lie"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8(out.stderr).unwrap())
    };
    let section = |level: &str| {
        lie(&[
            "section",
            "examples/specs/so3.lie",
            "--system",
            "RigidBody",
            "--mu0",
            "0.3,1,0.2",
            "--t-end",
            "10",
            "--where",
            level,
        ])
    };
    for (level, want) in [
        (
            "m2=q",
            "error: --where `m2=q`: `q` is not one of its variables; write a polynomial in m1, m2, m3\n",
        ),
        ("m2", "error: --where `m2`: write EXPR=VALUE, like m1=0\n"),
        (
            "m2=(m1",
            "error: --where `m2=(m1`: this `(` is not closed; close it with `)`; write a polynomial in m1, m2, m3\n",
        ),
        (
            "m2=m1 +",
            "error: --where `m2=m1 +`: expected a term (a number, a coordinate or `(`…`)`); write a polynomial in m1, m2, m3\n",
        ),
    ] {
        let (code, err) = section(level);
        assert_eq!(code, Some(1), "{level}");
        assert_eq!(err, want, "{level}");
    }
    let (code, err) = lie(&[
        "stability",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--at",
        "0,0,1",
        "--conserved",
        "m1^2 + z",
    ]);
    assert_eq!(code, Some(1));
    assert_eq!(
        err,
        "error: --conserved `m1^2 + z`: `z` is not one of its variables; write a polynomial in m1, m2, m3\n"
    );
}
