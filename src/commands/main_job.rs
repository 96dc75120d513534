//! The main job (`lie` with no sub-command): the circulation case on an elliptic cylinder,
//! derived and checked, simulated and drawn, a Joukowski airfoil from its shape alone, and the
//! machine check of the paper.

use crate::commands::body::body_outline;
use crate::error::{invalid, CliError};
use crate::plot::FigureInfo;
use crate::simulate::{body_mass, simulation, Method, Simulation, Words};

/// Reports the files a figure writer wrote, or why it wrote none.
fn report(what: &str, written: Result<Vec<std::path::PathBuf>, String>, out: &mut String) {
    match written {
        Ok(paths) => {
            out.push_str(&format!("  {what}:"));
            for p in paths {
                out.push_str(&format!(" {}", p.display()));
            }
            out.push('\n');
        }
        Err(e) => out.push_str(&format!("  {what} not written: {e}\n")),
    }
}

/// The system with the ellipse's masses, exactly as `lie body` gives them.
fn with_ellipse(
    sys: &lie::spec_file::SystemModel,
    body: &lie::body::Ellipse,
) -> Result<lie::spec_file::SystemModel, CliError> {
    let mut exact_sys = sys.clone();
    crate::commands::derive::with_mass(
        &mut exact_sys,
        &crate::commands::derive::Extras {
            mass: None,
            body: Some(format!("ellipse:{},{}", body.a, body.b)),
            standalone: false,
        },
    )?;
    Ok(exact_sys)
}

/// Runs a simulation for the main job, writes its figures, and reports the end state and the
/// largest relative drifts of the energy and the Casimir.
fn simulate_and_draw(
    opts: &Simulation,
    info: &FigureInfo,
    what: &str,
    out: &mut String,
) -> Result<(), CliError> {
    let (traj, warnings) = opts.run_decimated(crate::plot::COLUMNS)?;
    for w in warnings {
        out.push_str(&format!("  warning: {}\n", w.message(Words::Flags)));
    }
    let last = traj
        .samples
        .last()
        .ok_or_else(|| invalid("the simulation kept no sample"))?;
    let g = last
        .pose
        .ok_or_else(|| invalid("the main job's system is on se(2) and has a pose"))?;
    let drift = |v: Option<Vec<f64>>| {
        v.map_or(f64::NAN, |v| {
            v.iter()
                .map(|x| ((x - v[0]) / v[0]).abs())
                .fold(0.0, f64::max)
        })
    };
    let mu = &last.mu;
    out.push_str(&format!(
        "  {what} to t = {}: (x, y, θ) = ({:.6}, {:.6}, {:.6}), μ = ({:.6}, {:.6}, {:.6});\n  largest relative drift: energy {:.2e}, Casimir {:.2e}\n",
        opts.t_end,
        g.x[0],
        g.x[1],
        g.theta,
        mu[0],
        mu[1],
        mu[2],
        drift(Some(traj.energies())),
        drift(traj.casimir(0))
    ));
    report(
        "figures",
        crate::plot::write_figures(std::path::Path::new("out"), &traj, info),
        out,
    );
    Ok(())
}

/// The main job: the circulation case on an embedded default.
pub fn main_job() -> Result<String, CliError> {
    const SPEC: &str = include_str!("../../examples/specs/circulation.lie");
    let model = lie::spec_file::load(SPEC)
        .map_err(|e| invalid(format!("the embedded spec is invalid: {:?}", e.errors())))?;
    let sys = model
        .system("Circulation")
        .ok_or_else(|| invalid("the embedded spec has no system Circulation"))?;
    let body = lie::body::Ellipse::neutrally_buoyant(1.0, 0.5, 1.0);
    let m = body.mass_matrix();
    let gamma = 1.0;
    // The stated initial velocity: Ω = 0.2, V = (1, 0) in the body frame; μ₀ = M ξ₀.
    let xi0 = [0.2, 1.0, 0.0];
    let mu0: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| m[i][k] * xi0[k]).sum());
    let mut out = String::new();
    out.push_str("The planar rigid body in potential flow with circulation\n");
    out.push_str("=========================================================\n\n");
    out.push_str(&format!(
        "body: elliptic cylinder a = {}, b = {}, neutrally buoyant in a fluid of density {}; circulation Γ = {gamma}\n",
        body.a, body.b, body.fluid_density
    ));
    out.push_str("mass matrix M = M_body + M_fluid in the basis (Ω, Vx, Vy):\n");
    for row in &m {
        out.push_str(&format!(
            "  [{:>9.6} {:>9.6} {:>9.6}]\n",
            row[0], row[1], row[2]
        ));
    }
    out.push_str(&format!(
        "initial velocity ξ₀ = (Ω, Vx, Vy) = ({}, {}, {}), momentum μ₀ = M ξ₀ = ({:.6}, {:.6}, {:.6})\n\n",
        xi0[0], xi0[1], xi0[2], mu0[0], mu0[1], mu0[2]
    ));
    out.push_str("The equations, derived exactly (lie derive examples/specs/circulation.lie):\n\n");
    let eq = sys.equations();
    out.push_str(&eq.render(&sys.name, lie::render::Format::Text));
    let cas = sys
        .tensor
        .casimirs(2)
        .map_err(|e| invalid(format!("{e}")))?;
    out.push_str("\nThe Casimir (lie casimirs --degree 2):\n");
    for (k, c) in cas.iter().enumerate() {
        let conserved = eq.time_derivative(c).is_zero();
        let value = c
            .eval_f64(&[mu0[0], mu0[1], mu0[2], gamma, xi0[0], xi0[1], xi0[2]])
            .unwrap_or(f64::NAN);
        out.push_str(&format!(
            "  C{} = {}   ({{C, H}} = 0 {}; C(μ₀) = {value:.6} at Γ = {gamma})\n",
            k + 1,
            lie::render::render_polynomial(
                c,
                lie::render::Style::Text,
                &lie::render::styled_vars(sys.tensor.coordinates(), lie::render::Style::Text)
            ),
            if conserved { "exactly" } else { "FAILS" },
        ));
    }
    let h0 = 0.5 * (0..3).map(|i| mu0[i] * xi0[i]).sum::<f64>();
    out.push_str(&format!("  energy H(μ₀) = ½ μ₀·ξ₀ = {h0:.6}\n"));
    out.push_str("\nThe symplectic leaves are the level sets of the Casimir, paraboloids Π = const − ‖P‖²/(2Γ);\nthey are the orbits of the affine coadjoint action of the oscillator group (lie::AffineCoadjoint).\n");
    // The simulation: the exact-subflow splitting (M is diagonal), and the figures in ./out/.
    let t_end = 60.0;
    let dt = 0.01;
    let opts = Simulation {
        mu0: mu0.to_vec(),
        t_end,
        dt,
        method: Method::Splitting,
        params: vec![("Gamma".into(), gamma)],
        mass: body_mass(&lie::body::Shape::Ellipse {
            a: body.a,
            b: body.b,
        })?,
        every: 5,
        ..simulation(&sys)
    };
    out.push_str("\nThe simulation (the Lie–Poisson splitting, dt = 0.01):\n");
    let info = FigureInfo {
        title: format!("ellipse a = {}, b = {}, Γ = {gamma}", body.a, body.b),
        outline: body_outline(&lie::body::Shape::Ellipse {
            a: body.a,
            b: body.b,
        }),
        prefix: String::new(),
        gamma: Some(gamma),
    };
    simulate_and_draw(&opts, &info, "integrated", &mut out)?;
    portrait_section(&sys, &body, &mu0, gamma, &mut out)?;
    stability_section(&sys, &body, gamma, &mut out)?;
    joukowski_section(&sys, &xi0, gamma, &mut out)?;
    out.push_str(
        "\nThe machine check of the paper (cargo run --release --example paper_check):\n\n",
    );
    out.push_str(&crate::paper::report(&crate::paper::check()));
    Ok(out)
}

/// The phase portrait on the leaf through μ₀: the paraboloid, the motions on it, and its
/// relative equilibria with their verdicts (the masses exactly as `lie body` prints them).
fn portrait_section(
    sys: &lie::spec_file::SystemModel,
    body: &lie::body::Ellipse,
    mu0: &[f64; 3],
    gamma: f64,
    out: &mut String,
) -> Result<(), CliError> {
    let exact_sys = with_ellipse(sys, body)?;
    let mu0_exact = crate::input::exact_numbers(
        "μ₀",
        &mu0.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(","),
    )?;
    let gamma_exact = crate::input::exact_numbers("Γ", &format!("{gamma}"))?;
    let portrait = crate::portrait::portrait_of(&exact_sys, &gamma_exact, &mu0_exact, 30.0, 0.01)?;
    let verdicts: Vec<String> = portrait
        .equilibria
        .iter()
        .map(|(q, v)| {
            // No "-0.000000" for a coordinate that rounds to zero.
            let c = |x: f64| format!("{:.6}", if x.abs() < 5e-7 { 0.0 } else { x });
            format!("({}, {}, {}) {v}", c(q[0]), c(q[1]), c(q[2]))
        })
        .collect();
    out.push_str(&format!(
        "  relative equilibria on the leaf of μ₀ (lie equilibria): {}\n",
        verdicts.join("; ")
    ));
    report(
        "portrait",
        crate::plot::write_portrait(std::path::Path::new("out"), "", &portrait),
        out,
    );
    Ok(())
}

/// The stability diagram of the ellipse's relative equilibria: the pure rotations (Π, 0, 0) and
/// the two families of translations that branch off them, (IΓ/m1, Px, 0) and (IΓ/m2, 0, Py),
/// each followed by `lie continue`, its bifurcations located and compared with the roots of the
/// closed-form condition (Γ·I − m1·w)(Γ·I − m2·w) ≥ 0.
fn stability_section(
    sys: &lie::spec_file::SystemModel,
    body: &lie::body::Ellipse,
    gamma: f64,
    out: &mut String,
) -> Result<(), CliError> {
    use crate::commands::continuation::branch_of;
    use lie::dynamics::continuation::{Branch, Vary};
    let exact_sys = with_ellipse(sys, body)?;
    let m = body.mass_matrix();
    let (inertia, m1, m2) = (m[0][0], m[1][1], m[2][2]);
    let (wx, wy) = (inertia * gamma / m1, inertia * gamma / m2);
    let follow = |mu0: [f64; 3], j: usize, to: f64| -> Result<Branch, CliError> {
        branch_of(
            &exact_sys,
            vec![gamma],
            mu0.to_vec(),
            Vary::Coordinate(j),
            to,
            60,
        )
    };
    let rotations = follow([-0.15, 0.0, 0.0], 0, 0.45)?;
    let families = [
        follow([wx, 0.02, 0.0], 1, 0.8)?,
        follow([wx, -0.02, 0.0], 1, -0.8)?,
        follow([wy, 0.0, 0.02], 2, 0.8)?,
        follow([wy, 0.0, -0.02], 2, -0.8)?,
    ];
    let verdicts = |b: &Branch| {
        let mut v: Vec<&str> = Vec::new();
        for p in &b.points {
            if v.last() != Some(&p.verdict.as_str()) {
                v.push(p.verdict.as_str());
            }
        }
        v.join(", then ")
    };
    out.push_str(&format!(
        "
The stability diagram (lie continue --vary Pi=…, Px=…, Py=…, from the closed-form \
         condition (Γ·I − m1·w)·(Γ·I − m2·w) ≥ 0 of lie stability --at w,0,0):\n  the pure \
         rotations (Π, 0, 0), Π from −0.15 to 0.45: {}\n",
        verdicts(&rotations)
    ));
    for f in &rotations.bifurcations {
        let exact = if (f.value - wy).abs() < (f.value - wx).abs() {
            ("I·Γ/m2", wy)
        } else {
            ("I·Γ/m1", wx)
        };
        out.push_str(&format!(
            "    Π = {:.10}: {} ({} = {:.10}, {:.1e} apart)\n",
            f.value,
            f.kind.as_str(),
            exact.0,
            exact.1,
            (f.value - exact.1).abs()
        ));
    }
    out.push_str(&format!(
        "  the translations along x branching there, (I·Γ/m1, Px, 0), 0.02 ≤ |Px| ≤ 0.8: {}\n  \
         the translations along y, (I·Γ/m2, 0, Py), 0.02 ≤ |Py| ≤ 0.8: {}\n",
        verdicts(&families[0]),
        verdicts(&families[2])
    ));
    let points = |b: &Branch| -> Vec<(f64, f64, &'static str)> {
        b.points
            .iter()
            .map(|p| (p.point[0], p.point[1] + p.point[2], p.verdict.as_str()))
            .collect()
    };
    let diagram = crate::plot::StabilityDiagram {
        title: format!(
            "ellipse a = {}, b = {}, Γ = {gamma}: relative equilibria (green: nonlinearly stable, \
             red: unstable)",
            body.a, body.b
        ),
        x_label: "Π".into(),
        y_label: "Px (translations along x), Py (along y)".into(),
        branches: std::iter::once(&rotations)
            .chain(&families)
            .map(points)
            .collect(),
        marks: rotations
            .bifurcations
            .iter()
            .map(|f| (f.value, 0.0, format!("Π = {:.6}", f.value)))
            .collect(),
    };
    report(
        "stability diagram",
        crate::plot::write_stability(std::path::Path::new("out"), &diagram),
        out,
    );
    Ok(())
}

/// A Joukowski airfoil with circulation, from its shape alone, simulated from the same initial
/// velocity `xi0`.
fn joukowski_section(
    sys: &lie::spec_file::SystemModel,
    xi0: &[f64; 3],
    gamma: f64,
    out: &mut String,
) -> Result<(), CliError> {
    let foil = lie::body::Shape::Joukowski {
        epsilon: 0.1,
        delta: 0.05,
    };
    let fm = foil.masses(1.0, 1.0)?;
    out.push_str(&format!(
        "\nA Joukowski airfoil (ε = 0.1, δ = 0.05, lie body joukowski --epsilon 0.1 --delta 0.05), from its shape alone:\n  area {:.6}, conformal centre ({:.6}, {:.6}), masses by the {}; M = M_body + M_fluid:\n",
        fm.area, fm.conformal_centre[0], fm.conformal_centre[1], fm.method
    ));
    let mf = fm.total();
    for row in &mf {
        out.push_str(&format!(
            "  [{:>10.6} {:>10.6} {:>10.6}]\n",
            row[0], row[1], row[2]
        ));
    }
    let mu_f: Vec<f64> = (0..3)
        .map(|i| (0..3).map(|k| mf[i][k] * xi0[k]).sum())
        .collect();
    let opts = Simulation {
        mu0: mu_f,
        t_end: 30.0,
        dt: 0.01,
        method: Method::Midpoint,
        params: vec![("Gamma".into(), gamma)],
        mass: body_mass(&foil)?,
        every: 5,
        ..simulation(sys)
    };
    let info = FigureInfo {
        title: "Joukowski airfoil ε = 0.1, δ = 0.05, Γ = 1".into(),
        outline: body_outline(&foil),
        prefix: "joukowski_".into(),
        gamma: Some(gamma),
    };
    simulate_and_draw(
        &opts,
        &info,
        "simulated from the same initial velocity with the implicit midpoint rule",
        out,
    )?;
    Ok(())
}
