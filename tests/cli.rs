//! The `lie` command as a user runs it: exit codes (0 ok, 1 invalid, 2 unreadable or unparsable)
//! and the messages for every file in `tests/bad/`.

use std::process::Command;

fn lie(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the lie binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn bad_files_get_clear_errors_and_the_right_exit_code() {
    let mut names: Vec<String> =
        std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bad"))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .filter(|n| n.ends_with(".lie"))
            .collect();
    names.sort();
    assert!(names.len() >= 10);
    for n in names {
        let path = format!("tests/bad/{n}");
        let (code, stdout, stderr) = lie(&["check", &path]);
        assert!(code == 1 || code == 2, "{n}: exit {code}");
        assert!(stdout.is_empty());
        assert!(!stderr.contains("panicked"), "{n}: {stderr}");
        insta::assert_snapshot!(
            format!("bad_{}", n.trim_end_matches(".lie")),
            format!("exit {code}\n{stderr}")
        );
    }
}

#[test]
fn unreadable_files_and_usage_errors_exit_2() {
    let (code, _, stderr) = lie(&["check", "tests/bad/does-not-exist.lie"]);
    assert_eq!(code, 2);
    assert!(stderr.starts_with("error: cannot read `tests/bad/does-not-exist.lie`"));
    let (code, _, _) = lie(&["derive"]);
    assert_eq!(code, 2, "a missing argument is a usage error");
    let (code, _, _) = lie(&["derive", "examples/specs/se2.lie", "--format", "yaml"]);
    assert_eq!(code, 2);
}

#[test]
fn every_subcommand_works_on_the_circulation_file() {
    let f = "examples/specs/circulation.lie";
    let runs: [(&str, &[&str]); 6] = [
        ("check", &["check", f]),
        ("derive", &["derive", f]),
        (
            "derive_json",
            &["derive", f, "--system", "Circulation", "--format", "json"],
        ),
        ("casimirs", &["casimirs", f, "--degree", "2"]),
        (
            "cohomology_json",
            &["cohomology", f, "--algebra", "Se2", "--format", "json"],
        ),
        ("extend", &["extend", f, "--algebra", "Osc"]),
    ];
    for (name, args) in runs {
        let (code, stdout, stderr) = lie(args);
        assert_eq!(code, 0, "{name}: {stderr}");
        insta::assert_snapshot!(format!("cli_{name}"), stdout);
    }
}

#[test]
fn casimir_search_that_is_too_large_is_refused() {
    let (code, _, stderr) = lie(&["casimirs", "examples/specs/so3.lie", "--degree", "1000"]);
    assert_eq!(code, 1);
    assert!(
        stderr.contains("monomials to sort by weight; the limit is 10000000"),
        "{stderr}"
    );
}

#[test]
fn unknown_system_is_named() {
    let (code, _, stderr) = lie(&["derive", "examples/specs/se2.lie", "--system", "Nope"]);
    assert_eq!(code, 1);
    assert_eq!(
        stderr,
        "error: no system or algebra named `Nope`; the file declares Se2\n"
    );
}

#[test]
fn forty_digit_coefficients_stay_exact() {
    let (code, stdout, stderr) = lie(&[
        "derive",
        "examples/specs/big_coefficients.lie",
        "--system",
        "S",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("1234567890123456789012345678901234567890"),
        "{stdout}"
    );
}

#[test]
fn help_documents_every_subcommand() {
    let (code, stdout, _) = lie(&["--help"]);
    assert_eq!(code, 0);
    for sub in ["check", "derive", "casimirs", "cohomology", "extend"] {
        assert!(stdout.contains(sub), "{sub} missing from --help");
    }
    insta::assert_snapshot!("cli_help", stdout);
}

#[test]
fn the_main_job_runs_with_no_arguments() {
    // In a scratch folder: the main job writes its figures to ./out/.
    let dir = std::env::temp_dir().join(format!("lie-main-job-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_lie"))
        .current_dir(&dir)
        .output()
        .unwrap();
    let (code, stdout, stderr) = (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    );
    for f in [
        "trajectory",
        "coordinates",
        "leaves",
        "portrait",
        "stability",
        "joukowski_trajectory",
        "joukowski_leaves",
    ] {
        for ext in ["svg", "png"] {
            let p = dir.join("out").join(format!("{f}.{ext}"));
            assert!(
                std::fs::metadata(&p)
                    .map(|m| m.len() > 1000)
                    .unwrap_or(false),
                "{p:?}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("dPx/dt = Py·Ω − Γ·Vy"), "{stdout}");
    assert!(stdout.contains("C1 = 2·Π·Γ + Px² + Py²"));
    assert!(stdout.contains("EoM: holds"));
    // The stability diagram: the rotations change at the roots I·Γ/m2 and I·Γ/m1 of their
    // closed-form condition, located to round-off.
    let changes: Vec<f64> = stdout
        .lines()
        .filter(|l| l.contains("branch point") && l.ends_with(" apart)"))
        .map(|l| {
            let gap = l.rsplit(", ").next().unwrap().trim_end_matches(" apart)");
            gap.parse().unwrap()
        })
        .collect();
    assert_eq!(changes.len(), 2, "{stdout}");
    assert!(changes.iter().all(|g| *g < 1e-10), "{changes:?}");
    assert!(stdout.contains("nonlinearly stable, then unstable, then nonlinearly stable"));
    let last = stdout.lines().last().unwrap();
    assert_eq!(last, "17 claims checked, 9 hold, 8 fail");
}

/// `lie simulate` of the circulation system for an ellipse, before the initial data and times.
const SIMULATE_CIRCULATION: [&str; 8] = [
    "simulate",
    "examples/specs/circulation.lie",
    "--system",
    "Circulation",
    "--param",
    "Gamma=1",
    "--body",
    "ellipse:1,0.5",
];

#[test]
fn simulate_writes_the_contracted_columns_and_refuses_bad_requests() {
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = SIMULATE_CIRCULATION.to_vec();
        args.extend_from_slice(extra);
        lie(&args)
    };
    let (code, out, err) = run(&["--mu0", "0.1,1,0", "--t-end", "1", "--dt", "0.5"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().next(), Some("t,Pi,Px,Py,x,y,theta,H,C1"));
    assert_eq!(out.lines().count(), 4);
    for method in ["rk4", "dopri", "dop853", "midpoint", "splitting"] {
        let (code, out, err) = run(&[
            "--mu0", "0.1,1,0", "--t-end", "2", "--dt", "0.1", "--method", method, "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{method}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["rows"].as_array().unwrap().len(), 21, "{method}");
    }
    let bad: [(&[&str], &str); 8] = [
        (
            &["--mu0", "0.1,1,0", "--t-end", "1", "--dt", "0"],
            "--dt must be a positive number",
        ),
        (
            &["--mu0", "0.1,1,0", "--t-end", "-1", "--dt", "0.1"],
            "--t-end must be a non-negative number",
        ),
        (
            &["--mu0", "NaN,1,0", "--t-end", "1", "--dt", "0.1"],
            "is not a finite number",
        ),
        (
            &["--mu0", "0.1,1", "--t-end", "1", "--dt", "0.1"],
            "--mu0 has 2 values",
        ),
        (
            &["--mu0", "0.1,x,0", "--t-end", "1", "--dt", "0.1"],
            "`x` is not a number",
        ),
        (
            &[
                "--mu0", "0.1,1,0", "--t-end", "1", "--dt", "0.1", "--param", "Beta=2",
            ],
            "`Beta` is not a parameter",
        ),
        (
            &["--mu0", "0.1,1,0", "--t-end", "10000", "--dt", "0.001"],
            "keep every k-th step with --every 11 or more",
        ),
        (
            &["--mu0", "0.1,1,0", "--t-end", "1e10", "--dt", "1"],
            "the limit is 10⁹",
        ),
    ];
    for (extra, msg) in bad {
        let (code, _, err) = run(extra);
        assert_eq!(code, 1, "{extra:?}");
        assert!(err.contains(msg), "{extra:?}: {err}");
    }
    // A usage error, like every malformed flag: exit 2.
    let (code, _, err) = run(&[
        "--mu0", "0.1,1,0", "--t-end", "1", "--dt", "0.1", "--every", "0",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("invalid value '0' for '--every <EVERY>'"),
        "{err}"
    );
    let (code, _, err) = lie(&[
        "simulate",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--param",
        "Gamma=1",
        "--mu0",
        "0,1,0",
        "--t-end",
        "1",
        "--dt",
        "0.1",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("needs a mass matrix"), "{err}");
}

#[test]
fn body_prints_the_masses_of_every_shape() {
    for (name, args) in [
        ("ellipse", vec!["body", "ellipse", "--a", "1", "--b", "0.5"]),
        (
            "circle_json",
            vec!["body", "circle", "--r", "2", "--format", "json"],
        ),
        (
            "plate",
            vec!["body", "plate", "--c", "1", "--body-density", "0"],
        ),
        (
            "joukowski",
            vec!["body", "joukowski", "--epsilon", "0.1", "--delta", "0.05"],
        ),
        (
            "polygon",
            vec![
                "body",
                "polygon",
                "tests/bodies/pentagon.csv",
                "--rho",
                "1.5",
            ],
        ),
    ] {
        let (code, out, err) = lie(&args);
        assert_eq!(code, 0, "{name}: {err}");
        insta::assert_snapshot!(format!("body_{name}"), out);
    }
    let (code, out, _) = lie(&[
        "body", "ellipse", "--a", "1", "--b", "0.5", "--format", "json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["mass_matrix"][2][2].as_f64().unwrap(),
        1.5 * std::f64::consts::PI
    );
    for (args, msg) in [
        (
            vec!["body", "polygon", "tests/bodies/bowtie.csv"],
            "the outline crosses itself",
        ),
        (
            vec!["body", "ellipse", "--a", "-1", "--b", "1"],
            "must be a positive number",
        ),
    ] {
        let (code, _, err) = lie(&args);
        assert_eq!(code, 1, "{args:?}");
        assert!(err.contains(msg), "{err}");
    }
    let (code, _, err) = lie(&["body", "polygon", "tests/bodies/missing.csv"]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read"));
    // The masses feed the simulation.
    let (code, out, err) = lie(&[
        "simulate",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--param",
        "Gamma=1",
        "--body",
        "polygon:tests/bodies/pentagon.csv",
        "--mu0",
        "0.1,1,0",
        "--t-end",
        "1",
        "--dt",
        "0.5",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 4);
}

#[test]
fn a_reader_that_stops_early_is_not_a_crash() {
    use std::io::Read;
    use std::process::Stdio;
    // About 5 MB of CSV, far more than a pipe holds: the writer meets a closed pipe.
    let mut child = Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(SIMULATE_CIRCULATION)
        .args(["--mu0", "0.1,1,0", "--t-end", "50", "--dt", "0.001"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the lie binary runs");
    let mut head = [0u8; 64];
    child.stdout.take().unwrap().read_exact(&mut head).unwrap();
    // The read end is dropped here, as `| head` does.
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(head.starts_with(b"t,Pi,Px,Py"));
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.code(), Some(0), "{stderr}");
}

#[test]
fn check_dash_reads_standard_input() {
    use std::io::Write;
    let text = std::fs::read("examples/specs/se2.lie").unwrap();
    let run = |input: &[u8]| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_lie"))
            .args(["check", "-"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child.stdin.take().unwrap().write_all(input).unwrap();
        let out = child.wait_with_output().unwrap();
        (
            out.status.code(),
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(out.stderr).unwrap(),
        )
    };
    let (file_code, file_out, _) = lie(&["check", "examples/specs/se2.lie"]);
    let (code, out, err) = run(&text);
    assert_eq!(
        (code, out.as_str()),
        (Some(file_code), file_out.as_str()),
        "{err}"
    );
    // Diagnostics name standard input as `-`, at the right line.
    let (code, _, err) =
        run(b"algebra X {\n    basis a, b, c;\n    [a, b] = c;\n    [b, c] = b;\n}\n");
    assert_eq!(code, Some(1));
    assert!(err.contains("--> -:3:5"), "{err}");
}

#[test]
fn help_texts_describe_their_own_options() {
    let (_, body, _) = lie(&["body", "--help"]);
    assert!(!body.contains("dim_h2"), "{body}");
    assert!(body.contains("added_mass"), "{body}");
    let (_, sim, _) = lie(&["simulate", "--help"]);
    for form in [
        "ellipse:a,b",
        "circle:r",
        "joukowski:",
        "karman-trefftz:",
        "polygon:FILE.csv",
    ] {
        assert!(sim.contains(form), "--body help lacks {form}:\n{sim}");
    }
    assert!(sim.contains("[default: 1e-10]"), "{sim}");
    assert!(!sim.contains("0.0000000001"), "{sim}");
}

#[test]
fn a_long_run_is_drawn_from_a_bounded_number_of_points() {
    let dir = std::env::temp_dir().join(format!("lie-long-plot-{}", std::process::id()));
    let run = [
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--mu0",
        "0.3,1,0.2",
        "--t-end",
        "2000",
        "--dt",
        "0.001",
        "--method",
        "rk4",
    ];
    let (code, _, err) = lie(&[&["plot"], &run[..], &["--out", dir.to_str().unwrap()]].concat());
    assert_eq!(code, 0, "{err}");
    // The same run's 2 000 001 rows are more than `lie simulate` writes; a figure keeps the
    // few it draws, so it takes any length.
    let (code, _, err) = lie(&[&["simulate"], &run[..]].concat());
    assert_eq!(code, 1);
    assert!(
        err.contains("2.000001e6 rows; the limit is 1000000"),
        "{err}"
    );
    // Each series is drawn from the least and greatest of each of 2000 intervals of time (and
    // its first and last point): the SVG's longest line has at most 4002 points, where it had
    // every sample.
    let svg = std::fs::read_to_string(dir.join("coordinates.svg")).unwrap();
    let longest = svg
        .split("points=\"")
        .skip(1)
        .map(|p| p.split('"').next().unwrap().split_whitespace().count())
        .max()
        .unwrap();
    assert!((2000..=4002).contains(&longest), "{longest}");
    assert!(svg.len() < 1_000_000, "{}", svg.len());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_reads_the_trajectory_by_meaning_not_by_column_name() {
    let dir = std::env::temp_dir().join(format!("lie-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // se(2) with other coordinate names (and a coordinate named like the path's `x`).
    let renamed = dir.join("renamed.lie");
    std::fs::write(
        &renamed,
        "algebra E { basis w, u, v; dual x, a, b; [w, u] = v; [w, v] = -u; }\n\
         system S on E { magnetic (u, v) = G; hamiltonian kinetic; }\n",
    )
    .unwrap();
    let out = dir.join("figures");
    let (code, stdout, err) = lie(&[
        "plot",
        renamed.to_str().unwrap(),
        "--system",
        "S",
        "--mu0",
        "0.1,1,0",
        "--t-end",
        "2",
        "--dt",
        "0.1",
        "--param",
        "G=1",
        "--mass",
        "1,2,3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(stdout.lines().count(), 9, "{stdout}");
    assert!(out.join("leaves.png").exists());
    // Each figure also as PDF, which a PDF reader renders without a complaint (where MuPDF's
    // `mutool` is installed).
    for name in ["coordinates", "trajectory", "leaves"] {
        let pdf = out.join(format!("{name}.pdf"));
        assert!(std::fs::read(&pdf).unwrap().starts_with(b"%PDF-1.4"));
        match Command::new("mutool")
            .args(["draw", "-o"])
            .arg(out.join(format!("{name}-from-pdf.png")))
            .arg(&pdf)
            .output()
        {
            Ok(r) => {
                let complaints = String::from_utf8_lossy(&r.stderr);
                let complaints: Vec<&str> = complaints
                    .lines()
                    .filter(|l| {
                        !l.contains("ICC support is not available") && !l.starts_with("page ")
                    })
                    .collect();
                assert!(
                    r.status.success() && complaints.is_empty(),
                    "{name}: {complaints:?}"
                );
                assert!(out.join(format!("{name}-from-pdf.png")).exists());
            }
            Err(_) => {
                eprintln!("skipped: no PDF reader (mutool) is installed to render {name}.pdf")
            }
        }
    }
    // Not on se(2), though a coordinate is named `x`: the coordinates and drifts only, no path
    // and no leaves.
    let other = dir.join("other.lie");
    std::fs::write(
        &other,
        "algebra H { basis p, q, z; dual x, y, c; [p, q] = z; }\n\
         system S on H { hamiltonian 1/2*x^2 + 1/2*y^2; }\n",
    )
    .unwrap();
    let other_out = dir.join("other-figures");
    let (code, _, err) = lie(&[
        "plot",
        other.to_str().unwrap(),
        "--system",
        "S",
        "--mu0",
        "1,0,1",
        "--t-end",
        "1",
        "--dt",
        "0.1",
        "--out",
        other_out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(other_out.join("coordinates.png").exists());
    assert!(other_out.join("coordinates.pdf").exists());
    assert!(!other_out.join("trajectory.png").exists());
    assert!(!other_out.join("leaves.png").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The last line of a circulation run as numbers: `t, Π, Px, Py, x, y, θ, H, C1`.
fn end_state(extra: &[&str]) -> Vec<f64> {
    let mut args: Vec<&str> = SIMULATE_CIRCULATION.to_vec();
    args.extend_from_slice(&["--mu0", "0.142353,2.356194,0"]);
    args.extend_from_slice(extra);
    let (code, out, err) = lie(&args);
    assert_eq!(code, 0, "{args:?}: {err}");
    let last = out.lines().last().unwrap();
    last.split(',').map(|x| x.parse().unwrap()).collect()
}

fn path_error(a: &[f64], b: &[f64]) -> f64 {
    (4..7).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

#[test]
fn the_path_converges_at_the_order_of_the_method() {
    let reference = end_state(&[
        "--t-end", "1", "--dt", "0.5", "--method", "dopri", "--atol", "1e-13", "--rtol", "1e-13",
    ]);
    // RK4: the path is fourth order (it was second: one exponential per step).
    let e1 = path_error(
        &end_state(&["--t-end", "1", "--dt", "0.04", "--every", "25"]),
        &reference,
    );
    let e2 = path_error(
        &end_state(&["--t-end", "1", "--dt", "0.02", "--every", "50"]),
        &reference,
    );
    assert!(e1 / e2 > 12.0, "rk4: {e1:e} then {e2:e}");
    // The implicit midpoint rule: second order.
    let m = |dt: &str| {
        path_error(
            &end_state(&["--t-end", "1", "--dt", dt, "--method", "midpoint"]),
            &reference,
        )
    };
    let (m1, m2) = (m("0.02"), m("0.01"));
    assert!(
        (3.5..4.5).contains(&(m1 / m2)),
        "midpoint: {m1:e} then {m2:e}"
    );
    // Dormand–Prince: the path does not depend on the output interval (it was θ = 8.46 with
    // --dt 5 at t = 60 against the converged −16.3725).
    let coarse = end_state(&["--t-end", "60", "--dt", "5", "--method", "dopri"]);
    let fine = end_state(&["--t-end", "60", "--dt", "0.5", "--method", "dopri"]);
    assert!(path_error(&coarse, &fine) < 1e-7, "{coarse:?} vs {fine:?}");
    assert!((coarse[6] + 16.3725).abs() < 1e-3, "{coarse:?}");
}

#[test]
fn runs_that_cannot_be_followed_are_refused_not_printed() {
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = SIMULATE_CIRCULATION.to_vec();
        args.extend_from_slice(extra);
        lie(&args)
    };
    // A stiff problem under dopri: refused early, with the way out.
    let (code, _, err) = lie(&[
        "simulate",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--param",
        "Gamma=1e8",
        "--body",
        "ellipse:1,0.5",
        "--mu0",
        "0.142353,2.356194,0",
        "--t-end",
        "60",
        "--dt",
        "0.5",
        "--method",
        "dopri",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("stiff") && err.contains("--method midpoint"),
        "{err}"
    );
    // A divergent splitting: the energy's drift stops it.
    let (code, out, err) = run(&[
        "--mu0",
        "0.142353,2.356194,0",
        "--t-end",
        "1000",
        "--dt",
        "50",
        "--method",
        "splitting",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("the energy H went from"), "{err}");
    assert!(out.lines().count() <= 2, "{out}");
    // A state too large for floating point: no `inf` as data.
    let (code, out, err) = run(&["--mu0", "1e160,0,0", "--t-end", "1", "--dt", "0.5"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        !out.contains("inf") && err.contains("not a finite number"),
        "{out}{err}"
    );
    // Masses past the range of floating point are refused, not printed as invalid JSON.
    for args in [
        &[
            "body", "ellipse", "--a", "1e100", "--b", "1", "--format", "json",
        ][..],
        &[
            "body", "circle", "--r", "1", "--rho", "1e308", "--format", "json",
        ][..],
    ] {
        let (code, out, err) = lie(args);
        assert_eq!(code, 1, "{args:?}: {out}");
        assert!(err.contains("range of floating point"), "{err}");
    }
    // A thin ellipse under the implicit midpoint rule: Newton's converged steps are accepted.
    let (code, _, err) = lie(&[
        "simulate",
        "examples/specs/circulation.lie",
        "--system",
        "Circulation",
        "--param",
        "Gamma=1",
        "--body",
        "ellipse:1,0.001",
        "--mu0",
        "0.142353,2.356194,0",
        "--t-end",
        "10",
        "--dt",
        "0.01",
        "--method",
        "midpoint",
        "--every",
        "100",
    ]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn repeated_or_ignored_options_are_said() {
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = SIMULATE_CIRCULATION.to_vec();
        args.extend_from_slice(&["--mu0", "0.1,1,0", "--t-end", "1", "--dt", "0.5"]);
        args.extend_from_slice(extra);
        lie(&args)
    };
    let (code, _, err) = run(&["--param", "Gamma=2"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("--param Gamma is given twice"), "{err}");
    let (code, _, err) = run(&["--atol", "1e-6"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning: --atol and --rtol apply to --method dopri"),
        "{err}"
    );
    let (_, _, err) = run(&["--method", "dopri", "--atol", "1e-6"]);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_reader_that_stops_early_stops_the_run() {
    use std::io::{BufRead, BufReader};
    // A run of 10⁹ steps; the reader takes two lines and goes.
    let mut child = Command::new(env!("CARGO_BIN_EXE_lie"))
        .args(SIMULATE_CIRCULATION)
        .args([
            "--mu0", "0.1,1,0", "--t-end", "1e6", "--dt", "0.001", "--every", "2000",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    assert!(lines.next().unwrap().unwrap().starts_with("t,Pi"));
    assert!(lines.next().unwrap().unwrap().starts_with("0,"));
    drop(lines);
    let start = std::time::Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "{status}");
            break;
        }
        if start.elapsed() > std::time::Duration::from_secs(60) {
            child.kill().unwrap();
            panic!("the run went on after its reader stopped");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

#[test]
fn numeric_code_is_refused_where_it_cannot_be_right() {
    let dir = std::env::temp_dir().join(format!("lie-f64-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.lie");
    std::fs::write(
        &big,
        format!(
            "algebra A {{ basis a, b; [a, b] = b; }}\nsystem S on A {{ hamiltonian 1{}*mu_a^2; }}\n",
            "0".repeat(400)
        ),
    )
    .unwrap();
    let big = big.to_str().unwrap();
    // Rust code would hold a literal rustc rejects; the exact formats stay exact.
    let (code, out, err) = lie(&["derive", big, "--format", "rust"]);
    assert_eq!((code, out.as_str()), (1, ""), "{err}");
    assert!(err.contains("beyond the range of f64"), "{err}");
    let (code, _, err) = lie(&["derive", big, "--format", "sympy"]);
    assert_eq!(code, 0, "{err}");
    // A simulation says why, not "take a smaller --dt".
    let (code, _, err) = lie(&[
        "simulate", big, "--system", "S", "--mu0", "1,1", "--t-end", "1", "--dt", "0.1",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("beyond the range of floating point"), "{err}");
    // Two systems whose Rust functions would share a name.
    let dup = dir.join("dup.lie");
    std::fs::write(
        &dup,
        "algebra A { basis a, b; [a, b] = b; }\n\
         system FooBar on A { hamiltonian mu_a^2; }\n\
         system Foo_bar on A { hamiltonian mu_b^2; }\n",
    )
    .unwrap();
    let dup = dup.to_str().unwrap();
    for sub in [
        &["derive", dup, "--format", "rust"][..],
        &["casimirs", dup, "--degree", "1", "--format", "rust"][..],
    ] {
        let (code, _, err) = lie(sub);
        assert_eq!(code, 1, "{sub:?}: {err}");
        assert!(
            err.contains("`FooBar` and `Foo_bar` would both be the Rust function"),
            "{err}"
        );
    }
    let (code, _, err) = lie(&["derive", dup, "--format", "rust", "--system", "Foo_bar"]);
    assert_eq!(code, 0, "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn simulate_takes_systems_up_to_dimension_12() {
    let dir = std::env::temp_dir().join(format!("lie-dim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // h(11): [P_i, Q_i] = Z, with H = ½ Σ (p_i² + q_i²) + ½ z².
    let k = 5;
    let basis: Vec<String> = (1..=k)
        .map(|i| format!("P{i}"))
        .chain((1..=k).map(|i| format!("Q{i}")))
        .chain(["Z".to_string()])
        .collect();
    let brackets: String = (1..=k).map(|i| format!("[P{i}, Q{i}] = Z; ")).collect();
    let h: Vec<String> = basis.iter().map(|b| format!("1/2*mu_{b}^2")).collect();
    let spec = format!(
        "algebra H11 {{ basis {}; {brackets}}}\nsystem S on H11 {{ hamiltonian {}; }}\n",
        basis.join(", "),
        h.join(" + ")
    );
    let file = dir.join("h11.lie");
    std::fs::write(&file, spec).unwrap();
    let mu0 = ["0.1"; 11].join(",");
    let (code, out, err) = lie(&[
        "simulate",
        file.to_str().unwrap(),
        "--system",
        "S",
        "--mu0",
        &mu0,
        "--t-end",
        "1",
        "--dt",
        "0.1",
        "--method",
        "midpoint",
    ]);
    assert_eq!(code, 0, "{err}");
    let header = out.lines().next().unwrap();
    assert_eq!(
        header.split(',').count(),
        1 + 11 + 1 + casimir_columns(header),
        "{header}"
    );
    assert_eq!(out.lines().count(), 12);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn casimir_columns(header: &str) -> usize {
    header.split(',').filter(|c| c.starts_with('C')).count()
}

/// A system on a family, through the command: stability by the intermediate-axis theorem (with
/// eps = 1 it is the free rigid body, moments 1 < 2 < 3: steady rotation about the first and
/// third axes is stable, about the second unstable), and a simulation whose Casimir column is
/// the family's eps m1² + m2² + m3², conserved.
#[test]
fn a_system_on_a_family_is_analysed_and_simulated_with_its_parameters() {
    let params = [
        "--param", "eps=1", "--param", "I1=1", "--param", "I2=2", "--param", "I3=3",
    ];
    for (at, want) in [
        ("1,0,0", "verdict: nonlinearly stable"),
        ("0,1,0", "verdict: unstable"),
        ("0,0,1", "verdict: nonlinearly stable"),
    ] {
        let mut args = vec![
            "stability",
            "examples/specs/contraction.lie",
            "--system",
            "Euler",
            "--at",
            at,
            "--degree",
            "3",
        ];
        args.extend(params);
        let (code, out, err) = lie(&args);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains(want), "at {at}: {out}");
    }
    let args = [
        "simulate",
        "examples/specs/contraction.lie",
        "--system",
        "Euler",
        "--mu0",
        "1,0.5,0.2",
        "--t-end",
        "5",
        "--dt",
        "0.01",
        "--method",
        "midpoint",
        "--param",
        "eps=0.5",
        "--param",
        "I1=1",
        "--param",
        "I2=2",
        "--param",
        "I3=3",
    ];
    let (code, out, err) = lie(&args);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "t,m1,m2,m3,H,C1");
    let c = |line: &str| -> f64 { line.rsplit(',').next().unwrap().parse().unwrap() };
    let first = c(lines.next().unwrap());
    let last = c(out.lines().last().unwrap());
    // eps m1² + m2² + m3² at the start, by hand, and kept by the midpoint rule.
    assert!((first - (0.5 + 0.25 + 0.04)).abs() < 1e-12, "{first}");
    assert!((last - first).abs() < 1e-9, "{first} → {last}");
}

/// When no polynomial Casimir is found and Λ holds parameters, the command says that the degree
/// counts them (the family's eps·m1² + m2² + m3² is of degree 3), and names them; at degree 3 the
/// Casimir is found. Without parameters in Λ nothing is added.
#[test]
fn the_casimir_degree_counts_the_parameters_of_lambda_and_says_so() {
    let run = |degree: &str, file: &str| {
        let (code, out, err) = lie(&["casimirs", "--degree", degree, file]);
        assert_eq!(code, 0, "{err}");
        out
    };
    let at2 = run("2", "examples/specs/contraction.lie");
    assert!(
        at2.contains("the degree counts the parameters of Λ, eps, as coordinates"),
        "{at2}"
    );
    let at3 = run("3", "examples/specs/contraction.lie");
    assert!(at3.contains("C1 = m1²·eps + m2² + m3²"), "{at3}");
    let so3 = run("1", "examples/specs/so3.lie");
    assert!(so3.contains("none is polynomial up to degree 1\n"), "{so3}");
}

/// A parameter in a denominator of a family's brackets (`e1/I`) or of a magnetic value
/// (`Gamma/m`) is refused the value 0 by `lie simulate`, as one of the Hamiltonian is.
#[test]
fn a_zero_in_a_denominator_of_the_brackets_is_refused() {
    let dir = std::env::temp_dir().join(format!("lie-denominators-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (text, system, mu0, params) in [
        (
            "algebra B { param I; basis e1, e2, e3; [e3, e1] = e1/I; [e3, e2] = e2; }",
            "B",
            "1,1,1",
            ["--param", "I=0", "--mass", "1,1,1"].as_slice(),
        ),
        (
            "algebra R2 { basis X, Y; dual x, y; }\n\
             system S on R2 { magnetic (X, Y) = Gamma/m; hamiltonian 1/2*x^2 + 1/2*y^2; }",
            "S",
            "1,1",
            ["--param", "Gamma=1", "--param", "m=0"].as_slice(),
        ),
    ] {
        let file = dir.join("d.lie");
        std::fs::write(&file, text).unwrap();
        let mut args = vec![
            "simulate",
            file.to_str().unwrap(),
            "--system",
            system,
            "--mu0",
            mu0,
            "--t-end",
            "1",
            "--dt",
            "0.1",
        ];
        args.extend(params);
        let (code, out, err) = lie(&args);
        assert_eq!(code, 1, "{text}: {out}");
        assert!(
            err.contains("stands in a denominator of the equations, so it must not be 0"),
            "{err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// One number syntax for every numeric argument: fractions in `--param`, `--mu0`, `--dt` and
/// `--t-end` of `lie simulate`, and samples of 10⁻³⁰⁰ written in exponent form, not as 300 digits.
#[test]
fn simulate_reads_fractions_and_writes_extremes_in_exponent_form() {
    let (code, out, err) = lie(&[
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
        "--mu0",
        "0,0,19/10,0,1e-300,1",
        "--t-end",
        "1/2",
        "--dt",
        "1/4",
    ]);
    assert_eq!(code, 0, "{err}");
    let second = out.lines().nth(1).unwrap();
    assert!(second.contains(",1e-300,"), "{second}");
    assert!(out.len() < 2000, "{out}");
    let (code, _, err) = lie(&[
        "simulate",
        "examples/specs/so3.lie",
        "--system",
        "RigidBody",
        "--mu0",
        "1e-401,0,1",
        "--t-end",
        "1",
        "--dt",
        "0.5",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("the exponent -401 is beyond the limit ±400"),
        "{err}"
    );
}

/// Messages that say what is wrong, where, and what would be right: a first matrix that is not
/// square, an empty one, one of another size than the first; a raw name that cannot be raw; a
/// parameter so small that H leaves floating point.
#[test]
fn messages_name_the_real_cause() {
    let check = |text: &str| {
        let dir =
            std::env::temp_dir().join(format!("lie-msg-{}-{}", std::process::id(), text.len()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("m.lie");
        std::fs::write(&f, text).unwrap();
        let (code, _, err) = lie(&["check", f.to_str().unwrap()]);
        std::fs::remove_dir_all(&dir).ok();
        // 1 for invalid content, 2 for text that does not parse.
        assert!(code == 1 || code == 2, "{err}");
        err
    };
    let err = check("algebra M = matrices { X = [[0,1,0],[0,0,1]]; }");
    assert!(
        err.contains("the matrix of `X` has 2 rows of 3, 3 entries; a matrix must be square"),
        "{err}"
    );
    let err = check("algebra M = matrices { X = [[]]; }");
    assert!(err.contains("the matrix of `X` is empty"), "{err}");
    let err = check("algebra M = matrices { X = [[0,1],[0,0]]; Y = [[1,0,0],[0,1,0],[0,0,1]]; }");
    assert!(err.contains("but the first one, `X`, is 2 × 2"), "{err}");
    let err = check("algebra A { basis e1, e2; dual r#self, p; [e1, e2] = e2; }");
    assert!(err.contains("`r#self` cannot be a raw name"), "{err}");
    assert!(!err.contains("token stream"), "{err}");
    let (code, _, err) = lie(&[
        "simulate",
        "examples/specs/heavy_top.lie",
        "--system",
        "HeavyTop",
        "--param",
        "I1=1e-320",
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
        "--mu0",
        "1,0,1.9,0,0,1",
        "--t-end",
        "1",
        "--dt",
        "0.5",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("a parameter is so small") && err.contains("I1 = 1e-320"),
        "{err}"
    );
}

/// The implicit midpoint rule keeps H and the Casimirs exactly even when its step is far too
/// long for the motion, so the drift watch cannot see aliasing: a step with dt·ω > 2 at the start
/// is warned about (ω from the linearization's eigenvalues), a resolved one is not.
#[test]
fn the_midpoint_rule_warns_when_its_step_does_not_resolve_the_motion() {
    let run = |mu0: &str| {
        let (code, _, err) = lie(&[
            "simulate",
            "examples/specs/so3.lie",
            "--system",
            "RigidBody",
            "--mu0",
            mu0,
            "--t-end",
            "2",
            "--dt",
            "0.5",
            "--method",
            "midpoint",
        ]);
        assert_eq!(code, 0, "{err}");
        err
    };
    let err = run("0,1000000,1");
    assert!(
        err.contains("does not resolve the motion: dt·ω = 1.443e5"),
        "{err}"
    );
    assert!(!run("0,1,1").contains("does not resolve"));
}

/// The Casimir columns of a run are the generators, under the names `lie casimirs` gives them at
/// the degree searched: for an abelian plane, x and y (C4, C5), not their products.
#[test]
fn casimir_columns_are_the_generators_by_their_names() {
    let dir = std::env::temp_dir().join(format!("lie-columns-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("ab.lie");
    std::fs::write(
        &f,
        "algebra A = abelian(2) { dual x, y; }\nsystem S on A { hamiltonian x*y; }\n",
    )
    .unwrap();
    let file = f.to_str().unwrap();
    let (code, out, err) = lie(&["casimirs", file, "--system", "S", "--degree", "2"]);
    assert_eq!(code, 0, "{err}");
    let gens = out
        .lines()
        .find_map(|l| l.strip_prefix("generators (no products of lower ones): "))
        .unwrap()
        .to_string();
    let (code, out, err) = lie(&[
        "simulate", file, "--system", "S", "--mu0", "1,2", "--t-end", "1", "--dt", "0.5",
    ]);
    assert_eq!(code, 0, "{err}");
    let header = out.lines().next().unwrap();
    assert_eq!(header, format!("t,x,y,H,{}", gens.replace(", ", ",")));
    assert_eq!(header, "t,x,y,H,C4,C5");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn lyapunov_prints_the_exponent_with_its_convergence_in_every_format() {
    // The rigid body (kinetic, masses 1, 2, 3) about its intermediate axis: the exponent is the
    // linearization's growth rate √(1/12) (`lie stability` gives it exactly, tests/stability.rs).
    let base = [
        "lyapunov",
        "examples/specs/so3.lie",
        "--system",
        "So3",
        "--mass",
        "1,2,3",
        "--mu0",
        "0,1,0",
        "--t-end",
        "300",
    ];
    let run = |extra: &[&str]| {
        let args: Vec<&str> = base
            .iter()
            .chain(&["--interval", "0.5"])
            .chain(extra)
            .copied()
            .collect();
        let (code, out, err) = lie(&args);
        assert_eq!(code, 0, "{err}");
        out
    };
    let rate = (1.0f64 / 12.0).sqrt();
    let doc: serde_json::Value = serde_json::from_str(&run(&["--format", "json"])).unwrap();
    let exponent = doc["exponent"].as_f64().unwrap();
    assert!((exponent - rate).abs() < 3e-3, "{exponent}");
    let convergence = doc["convergence"].as_array().unwrap();
    assert_eq!(convergence.len(), 600);
    assert_eq!(convergence[599]["estimate"].as_f64(), Some(exponent));
    assert_eq!(convergence[599]["t"].as_f64(), Some(300.0));
    assert_eq!(doc["method"], "dop853");
    let [lo, hi] = [0, 1].map(|k| doc["spread"][k].as_f64().unwrap());
    assert!(
        lo <= exponent && exponent <= hi && hi - lo < 5e-3,
        "{lo} {hi}"
    );
    // RK4 gives the same to its accuracy; the CSV is the convergence row by row.
    let csv = run(&["--method", "rk4", "--dt", "0.01", "--format", "csv"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "t,estimate");
    assert_eq!(lines.len(), 601);
    let last: f64 = lines[600].split(',').nth(1).unwrap().parse().unwrap();
    assert!((last - exponent).abs() < 1e-6, "{last} {exponent}");
    let text = run(&[]);
    assert!(
        text.starts_with("system So3: largest Lyapunov exponent 0.28"),
        "{text}"
    );
    assert!(
        text.contains("the tangent equation with the exact Jacobian"),
        "{text}"
    );
    assert!(
        text.contains("convergence: over the second half of the run (t ≥ 150)"),
        "{text}"
    );
    let dir = std::env::temp_dir().join(format!("lie-lyapunov-{}", std::process::id()));
    run(&["--out", dir.to_str().unwrap()]);
    for ext in ["svg", "png", "pdf"] {
        assert!(dir.join(format!("lyapunov.{ext}")).exists(), "{ext}");
    }
    let _ = std::fs::remove_dir_all(&dir);
    // Refusals, by name.
    for (extra, says) in [
        (&["--method", "midpoint"][..], "rk4, dopri or dop853"),
        (
            &["--interval", "0"][..],
            "--interval must be a positive number",
        ),
        (
            &["--interval", "1e-5"][..],
            "renormalizations; the limit is 1000000: take --interval",
        ),
    ] {
        let args: Vec<&str> = base.iter().chain(extra).copied().collect();
        let (code, _, err) = lie(&args);
        assert_eq!(code, 1, "{extra:?}");
        assert!(err.contains(says), "{extra:?}: {err}");
    }
}
