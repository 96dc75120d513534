//! The `lie` command: check spec files, derive equations of motion, find Casimirs, compute second
//! cohomology and print central extensions.
//!
//! Exit codes: 0 on success, 1 when the input is a valid file describing something invalid (say,
//! the Jacobi identity fails), 2 when the input cannot be read or parsed.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use lie::render::{json_string, render_casimirs, Format};
use lie_spec::{LoadError, Model, SystemModel};

/// Geometric mechanics on Lie algebras, exactly.
#[derive(Parser, Debug)]
#[command(
    name = "lie",
    version,
    about,
    long_about = "Geometric mechanics on Lie algebras, exactly.\n\nWith no sub-command, runs the main job: the planar rigid body in potential flow with circulation (an elliptic cylinder a = 1, b = 0.5, neutrally buoyant in a fluid of density 1, circulation Γ = 1): its derived equations, Casimir and the machine check of the paper."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum OutFormat {
    /// Plain text with Unicode names (Π, Ω, Γ).
    Text,
    /// LaTeX (\dot{\Pi} = …).
    Latex,
    /// A Python module building the expressions with SymPy.
    Sympy,
    /// JSON, expressions in SymPy syntax.
    Json,
    /// Rust source for a right-hand-side function.
    Rust,
}

impl From<OutFormat> for Format {
    fn from(f: OutFormat) -> Format {
        match f {
            OutFormat::Text => Format::Text,
            OutFormat::Latex => Format::Latex,
            OutFormat::Sympy => Format::Sympy,
            OutFormat::Json => Format::Json,
            OutFormat::Rust => Format::Rust,
        }
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum CohomologyFormat {
    /// Plain text.
    Text,
    /// JSON: {"dim_h2": N, "basis": [{"a,b": "value", ..}, ..]}.
    Json,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SimMethod {
    /// Classic RK4, fixed step.
    Rk4,
    /// Adaptive Dormand–Prince 5(4).
    Dopri,
    /// Implicit midpoint (keeps quadratic invariants).
    Midpoint,
    /// Exact-subflow Lie–Poisson splitting (circulation on se(2), diagonal mass).
    Splitting,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SimFormat {
    /// Comma-separated values with a header line.
    Csv,
    /// {"columns": [..], "rows": [[..], ..]}.
    Json,
}

/// The shapes `lie body` knows.
#[derive(Subcommand, Debug)]
enum BodyShape {
    /// A circle of radius r.
    Circle {
        /// The radius.
        #[arg(long, allow_hyphen_values = true)]
        r: f64,
    },
    /// An ellipse with semi-axes a (along x) and b (closed form).
    Ellipse {
        /// The semi-axis along x.
        #[arg(long, allow_hyphen_values = true)]
        a: f64,
        /// The semi-axis along y.
        #[arg(long, allow_hyphen_values = true)]
        b: f64,
    },
    /// A flat plate of half-length c along x (closed form).
    Plate {
        /// The half-length.
        #[arg(long, allow_hyphen_values = true)]
        c: f64,
    },
    /// The Joukowski airfoil of the circle through 1 with centre (−ε, δ) (conformal map).
    Joukowski {
        /// The thickness parameter ε ≥ 0.
        #[arg(long, allow_hyphen_values = true)]
        epsilon: f64,
        /// The camber parameter δ.
        #[arg(long, allow_hyphen_values = true)]
        delta: f64,
    },
    /// The Kármán–Trefftz airfoil, trailing-edge angle τ (conformal map).
    KarmanTrefftz {
        /// The thickness parameter ε ≥ 0.
        #[arg(long, allow_hyphen_values = true)]
        epsilon: f64,
        /// The camber parameter δ.
        #[arg(long, allow_hyphen_values = true)]
        delta: f64,
        /// The trailing-edge angle τ in radians, 0 ≤ τ < π.
        #[arg(long, allow_hyphen_values = true)]
        tau: f64,
    },
    /// A closed polygon from a CSV file of `x,y` lines (panel method).
    Polygon {
        /// The CSV file.
        file: String,
    },
}

/// The arguments of a simulation.
#[derive(clap::Args, Debug)]
struct SimArgs {
    /// The spec file.
    file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    system: String,
    /// The initial momentum, comma-separated (one value per coordinate).
    #[arg(long, allow_hyphen_values = true)]
    mu0: String,
    /// The final time.
    #[arg(long, allow_hyphen_values = true)]
    t_end: f64,
    /// The step (the output interval for dopri).
    #[arg(long, allow_hyphen_values = true)]
    dt: f64,
    /// The method.
    #[arg(long, value_enum, default_value = "rk4")]
    method: SimMethod,
    /// A parameter value, like Gamma=1 (repeat for several).
    #[arg(long = "param")]
    params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian: the diagonal (I,m1,m2) or all entries row by row.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    mass: Option<String>,
    /// A body whose masses give M: ellipse:a,b (neutrally buoyant, fluid density 1).
    #[arg(long)]
    body: Option<String>,
    /// Keep every K-th step (K ≥ 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    every: u32,
    /// Absolute tolerance of dopri.
    #[arg(long, default_value_t = 1e-10)]
    atol: f64,
    /// Relative tolerance of dopri.
    #[arg(long, default_value_t = 1e-10)]
    rtol: f64,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Validate every item of a spec file: names, antisymmetry, the Jacobi identity, cocycle
    /// conditions, magnetic terms and Hamiltonians. Names the failing pair or triple and the
    /// residual.
    Check {
        /// The spec file.
        file: String,
    },
    /// Derive the equations of motion of every system in the file (an algebra alone means its
    /// plain Lie–Poisson system with the kinetic Hamiltonian).
    Derive {
        /// The spec file.
        file: String,
        /// Only this system (or the plain system of this algebra).
        #[arg(long)]
        system: Option<String>,
        /// The output format.
        #[arg(long, value_enum, default_value = "text")]
        format: OutFormat,
    },
    /// A basis of the polynomial Casimirs of degree at most D with zero constant term.
    Casimirs {
        /// The spec file.
        file: String,
        /// Only this system (or the plain system of this algebra).
        #[arg(long)]
        system: Option<String>,
        /// The largest total degree (in the coordinates and the parameters).
        #[arg(long)]
        degree: u32,
        /// The output format.
        #[arg(long, value_enum, default_value = "text")]
        format: OutFormat,
    },
    /// The second cohomology H²(g, ℝ): its dimension and a basis of cocycle classes.
    Cohomology {
        /// The spec file.
        file: String,
        /// Only this algebra.
        #[arg(long)]
        algebra: Option<String>,
        /// The output format.
        #[arg(long, value_enum, default_value = "text")]
        format: CohomologyFormat,
    },
    /// Integrate a system: the momentum equations, the body's path on SE(2) for systems on se(2),
    /// the energy and the Casimirs. CSV columns: t, <coordinates>, x, y, theta, H, <casimirs>.
    Simulate {
        #[command(flatten)]
        run: SimArgs,
        /// The output format.
        #[arg(long, value_enum, default_value = "csv")]
        format: SimFormat,
    },
    /// Simulate as `simulate` does and write the figures (trajectory, momentum and drifts, leaves)
    /// as SVG and PNG.
    Plot {
        #[command(flatten)]
        run: SimArgs,
        /// The folder to write the figures to.
        #[arg(long, default_value = "out")]
        out: String,
    },
    /// The masses of a body from its shape: the fluid's added-mass tensor, the conformal centre,
    /// the area, the body's mass and inertia, and M = M_body + M_fluid, in (Ω, Vx, Vy).
    Body {
        #[command(subcommand)]
        shape: BodyShape,
        /// The fluid density ρ.
        #[arg(long, default_value_t = 1.0, global = true)]
        rho: f64,
        /// The body's density (default: the fluid's, a neutrally buoyant body).
        #[arg(long, global = true)]
        body_density: Option<f64>,
        /// The output format.
        #[arg(long, value_enum, default_value = "text", global = true)]
        format: CohomologyFormat,
    },
    /// Print an algebra (typically an extension) as spec text that parses again.
    Extend {
        /// The spec file.
        file: String,
        /// The algebra to print.
        #[arg(long)]
        algebra: String,
    },
}

/// A failure with its exit code; the message is already formatted.
struct Failure {
    code: u8,
    message: String,
}

/// Reads a UTF-8 text file of at most `limit` bytes; `what` names the limit in the refusal
/// (`the limit for a spec file is N bytes`).
fn read_text(file: &str, limit: u64, what: &str) -> Result<String, Failure> {
    let meta = std::fs::metadata(file).map_err(|e| Failure {
        code: 2,
        message: format!("error: cannot read `{file}`: {e}\n"),
    })?;
    if meta.len() > limit {
        return Err(Failure {
            code: 2,
            message: format!("error: `{file}` is {} bytes long; {what}\n", meta.len()),
        });
    }
    let bytes = std::fs::read(file).map_err(|e| Failure {
        code: 2,
        message: format!("error: cannot read `{file}`: {e}\n"),
    })?;
    String::from_utf8(bytes).map_err(|e| Failure {
        code: 2,
        message: format!(
            "error: `{file}` is not UTF-8 text (invalid byte at offset {})\n",
            e.utf8_error().valid_up_to()
        ),
    })
}

fn load(file: &str) -> Result<Model, Failure> {
    let limit = lie_spec::MAX_SPEC_BYTES;
    let text = read_text(
        file,
        limit as u64,
        &format!("the limit for a spec file is {limit} bytes"),
    )?;
    lie_spec::load(&text).map_err(|e| {
        let code = match e {
            LoadError::Parse(_) => 2,
            LoadError::Invalid(_) => 1,
        };
        let mut message = String::new();
        for err in e.errors() {
            message.push_str(&lie_spec::diag::render(file, &text, err));
        }
        let n = e.errors().len();
        message.push_str(&format!(
            "{n} error{} in {file}\n",
            if n == 1 { "" } else { "s" }
        ));
        Failure { code, message }
    })
}

fn pick_systems(model: &Model, name: Option<&str>) -> Result<Vec<SystemModel>, Failure> {
    match name {
        None => {
            let s = model.default_systems();
            if s.is_empty() {
                return Err(Failure {
                    code: 1,
                    message: "error: the file declares no algebra or system\n".into(),
                });
            }
            Ok(s)
        }
        Some(n) => model.system(n).map(|s| vec![s]).ok_or_else(|| {
            let mut known: Vec<String> = model.systems.iter().map(|s| s.name.clone()).collect();
            known.extend(model.algebras.iter().map(|a| a.name.clone()));
            Failure {
                code: 1,
                message: format!(
                    "error: no system or algebra named `{n}`; the file declares {}\n",
                    known.join(", ")
                ),
            }
        }),
    }
}

fn check(model: &Model) -> String {
    let mut out = String::new();
    for a in &model.algebras {
        match &a.extension {
            None => out.push_str(&format!(
                "algebra {}: dimension {}, antisymmetric, Jacobi identity holds\n",
                a.name,
                a.algebra.dim()
            )),
            Some(e) => {
                let central = &a.algebra.names()[a.algebra.dim() - e.cocycles.len()..];
                out.push_str(&format!(
                    "algebra {} = extend {} by {}: dimension {}, cocycle condition holds, {}\n",
                    a.name,
                    e.base,
                    central.join(", "),
                    a.algebra.dim(),
                    if e.split {
                        "split (every cocycle is a coboundary)"
                    } else {
                        "not split (a non-zero class in H²)"
                    }
                ));
            }
        }
    }
    for s in &model.systems {
        let c = s.tensor.coordinates();
        let sign = match s.tensor.sign() {
            lie::Sign::Minus => "minus",
            lie::Sign::Plus => "plus",
        };
        let mag = if s.tensor.magnetic().is_zero() {
            String::new()
        } else {
            let names = s.tensor.algebra().names();
            let mut parts: Vec<String> = Vec::new();
            for (r, f) in s.tensor.magnetic().per_parameter.iter().enumerate() {
                if !f.is_zero() {
                    parts.push(format!("{}·({})", c.parameters[r], f.display_wedges(names)));
                }
            }
            if !s.tensor.magnetic().constant.is_zero() {
                parts.push(s.tensor.magnetic().constant.display_wedges(names));
            }
            format!(", magnetic term {}", parts.join(" + "))
        };
        let ham = match &s.hamiltonian {
            lie::Hamiltonian::Kinetic => "kinetic Hamiltonian".to_string(),
            lie::Hamiltonian::Polynomial(p) => {
                format!("Hamiltonian {}", p.display(&c.symbols()))
            }
        };
        out.push_str(&format!(
            "system {} on {}: {sign} bracket{mag}, Poisson (Schouten bracket [Λ, Λ] = 0), {ham}\n",
            s.name, s.on
        ));
    }
    let n = model.algebras.len() + model.systems.len();
    out.push_str(&format!(
        "{n} item{} checked, all valid\n",
        if n == 1 { "" } else { "s" }
    ));
    out
}

/// Runs a simulation for the main job, writes its figures, and reports the end state and the
/// largest relative drifts of the energy and the Casimir.
fn simulate_and_draw(
    opts: &lie_cli::simulate::SimOptions,
    info: &lie_cli::plot::FigureInfo,
    what: &str,
    out: &mut String,
) -> Result<(), Failure> {
    let traj = lie_cli::simulate::simulate(opts).map_err(invalid)?;
    let last = traj.rows.last().cloned().unwrap_or_default();
    let drift = |name: &str| {
        traj.column(name).map_or(f64::NAN, |v| {
            v.iter()
                .map(|x| ((x - v[0]) / v[0]).abs())
                .fold(0.0, f64::max)
        })
    };
    out.push_str(&format!(
        "  {what} to t = {}: (x, y, θ) = ({:.6}, {:.6}, {:.6}), μ = ({:.6}, {:.6}, {:.6});\n  largest relative drift: energy {:.2e}, Casimir {:.2e}\n",
        opts.t_end, last[4], last[5], last[6], last[1], last[2], last[3], drift("H"), drift("C1")
    ));
    match lie_cli::plot::write_figures(std::path::Path::new("out"), &traj, info) {
        Ok(paths) => {
            out.push_str("  figures:");
            for p in paths {
                out.push_str(&format!(" {}", p.display()));
            }
            out.push('\n');
        }
        Err(e) => out.push_str(&format!("  figures not written: {e}\n")),
    }
    Ok(())
}

/// The main job: the circulation case on an embedded default.
fn main_job() -> Result<String, Failure> {
    const SPEC: &str = include_str!("../examples/specs/circulation.lie");
    let model = lie_spec::load(SPEC).map_err(|e| Failure {
        code: 1,
        message: format!("error: the embedded spec is invalid: {:?}\n", e.errors()),
    })?;
    let sys = model.system("Circulation").ok_or_else(|| Failure {
        code: 1,
        message: "error: the embedded spec has no system Circulation\n".into(),
    })?;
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
    let cas = sys.tensor.casimirs(2).map_err(|e| Failure {
        code: 1,
        message: format!("error: {e}\n"),
    })?;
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
    let opts = lie_cli::simulate::SimOptions {
        system: sys.clone(),
        mu0: mu0.to_vec(),
        t_end,
        dt,
        method: lie_cli::simulate::Method::Splitting,
        params: vec![("Gamma".into(), gamma)],
        mass: lie_cli::simulate::MassSpec::Shape(lie::body::Shape::Ellipse {
            a: body.a,
            b: body.b,
        }),
        every: 5,
        tol: (1e-10, 1e-10),
        progress: None,
    };
    out.push_str("\nThe simulation (the Lie–Poisson splitting, dt = 0.01):\n");
    let info = lie_cli::plot::FigureInfo {
        title: format!("ellipse a = {}, b = {}, Γ = {gamma}", body.a, body.b),
        outline: body_outline(&lie::body::Shape::Ellipse {
            a: body.a,
            b: body.b,
        }),
        prefix: String::new(),
        gamma,
    };
    simulate_and_draw(&opts, &info, "integrated", &mut out)?;
    // A Joukowski airfoil with circulation, from its shape alone.
    let foil = lie::body::Shape::Joukowski {
        epsilon: 0.1,
        delta: 0.05,
    };
    let fm = foil.masses(1.0, 1.0).map_err(|e| invalid(e.to_string()))?;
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
    let opts = lie_cli::simulate::SimOptions {
        system: sys.clone(),
        mu0: mu_f,
        t_end: 30.0,
        dt: 0.01,
        method: lie_cli::simulate::Method::Midpoint,
        params: vec![("Gamma".into(), gamma)],
        mass: lie_cli::simulate::MassSpec::Shape(foil.clone()),
        every: 5,
        tol: (1e-10, 1e-10),
        progress: None,
    };
    let info = lie_cli::plot::FigureInfo {
        title: "Joukowski airfoil ε = 0.1, δ = 0.05, Γ = 1".into(),
        outline: body_outline(&foil),
        prefix: "joukowski_".into(),
        gamma,
    };
    simulate_and_draw(
        &opts,
        &info,
        "simulated from the same initial velocity with the implicit midpoint rule",
        &mut out,
    )?;
    out.push_str(
        "\nThe machine check of the paper (cargo run --release --example paper_check):\n\n",
    );
    out.push_str(&lie_cli::paper::report(&lie_cli::paper::check()));
    Ok(out)
}

fn invalid(message: String) -> Failure {
    Failure {
        code: 1,
        message: format!("error: {message}\n"),
    }
}

fn numbers(what: &str, text: &str) -> Result<Vec<f64>, Failure> {
    text.split(',')
        .map(|x| {
            x.trim().parse::<f64>().map_err(|_| {
                invalid(format!(
                    "{what}: `{}` is not a number; give comma-separated numbers like 0.1,1,0",
                    x.trim()
                ))
            })
        })
        .collect()
}

/// The simulation a command line asks for, and what its figures should say.
fn sim_options(
    a: &SimArgs,
) -> Result<(lie_cli::simulate::SimOptions, lie_cli::plot::FigureInfo), Failure> {
    let model = load(&a.file)?;
    let sys = pick_systems(&model, Some(&a.system))?.remove(0);
    let mu0 = numbers("--mu0", &a.mu0)?;
    let params = a
        .params
        .iter()
        .map(|p| {
            let (n, v) = p
                .split_once('=')
                .ok_or_else(|| invalid(format!("--param `{p}`: write NAME=VALUE, like Gamma=1")))?;
            let v: f64 = v
                .trim()
                .parse()
                .map_err(|_| invalid(format!("--param `{p}`: `{v}` is not a number")))?;
            Ok((n.trim().to_string(), v))
        })
        .collect::<Result<Vec<_>, Failure>>()?;
    let mut outline = None;
    let mass = match (&a.mass, &a.body) {
        (Some(m), _) => lie_cli::simulate::MassSpec::Values(numbers("--mass", m)?),
        (None, Some(b)) => {
            let shape = parse_body(b)?;
            outline = body_outline(&shape);
            lie_cli::simulate::MassSpec::Shape(shape)
        }
        (None, None) => lie_cli::simulate::MassSpec::None,
    };
    let method = match a.method {
        SimMethod::Rk4 => lie_cli::simulate::Method::Rk4,
        SimMethod::Dopri => lie_cli::simulate::Method::Dopri,
        SimMethod::Midpoint => lie_cli::simulate::Method::Midpoint,
        SimMethod::Splitting => lie_cli::simulate::Method::Splitting,
    };
    use std::io::IsTerminal;
    let progress: Option<fn(f64)> = if std::io::stderr().is_terminal() {
        Some(|f| {
            let done = ((f * 40.0) as usize).min(40);
            eprint!(
                "\r[{}{}] {:3.0}%",
                "#".repeat(done),
                " ".repeat(40 - done),
                f * 100.0
            );
        })
    } else {
        None
    };
    let gamma = params
        .iter()
        .find(|(n, _)| n == "Gamma")
        .map_or(0.0, |(_, v)| *v);
    let info = lie_cli::plot::FigureInfo {
        title: format!("{}, Γ = {gamma}", sys.name),
        outline,
        prefix: String::new(),
        gamma,
    };
    Ok((
        lie_cli::simulate::SimOptions {
            system: sys,
            mu0,
            t_end: a.t_end,
            dt: a.dt,
            method,
            params,
            mass,
            every: a.every as usize,
            tol: (a.atol, a.rtol),
            progress,
        },
        info,
    ))
}

fn render_body(
    label: &str,
    rho: f64,
    density: f64,
    m: &lie::body::BodyMasses,
    json: bool,
) -> String {
    let total = m.total();
    if json {
        let mat = |a: &lie::body::Mass| {
            let rows: Vec<String> = a
                .iter()
                .map(|r| format!("[{}, {}, {}]", r[0], r[1], r[2]))
                .collect();
            format!("[{}]", rows.join(", "))
        };
        return format!(
            "{{\"shape\": {}, \"method\": {}, \"fluid_density\": {rho}, \"body_density\": {density}, \"area\": {}, \"conformal_centre\": [{}, {}], \"mass\": {}, \"inertia\": {}, \"added_mass\": {}, \"body_mass_matrix\": {}, \"mass_matrix\": {}}}\n",
            lie::render::json_string(label),
            lie::render::json_string(&m.method),
            m.area,
            m.conformal_centre[0],
            m.conformal_centre[1],
            m.mass,
            m.inertia,
            mat(&m.added),
            mat(&m.body),
            mat(&total)
        );
    }
    let mut out = String::new();
    out.push_str(&format!("body: {label} ({})\n", m.method));
    out.push_str(&format!(
        "fluid density ρ = {rho}, body density {density}\n"
    ));
    out.push_str(&format!("area: {:.9}\n", m.area));
    out.push_str(&format!(
        "conformal centre: ({:.9}, {:.9}) — the body frame's origin\n",
        m.conformal_centre[0], m.conformal_centre[1]
    ));
    out.push_str(&format!(
        "body mass m = {:.9}, moment of inertia about the conformal centre I = {:.9}\n",
        m.mass, m.inertia
    ));
    for (title, a) in [
        ("added-mass tensor M_fluid", &m.added),
        ("body mass matrix M_body", &m.body),
        ("M = M_body + M_fluid", &total),
    ] {
        out.push_str(&format!("{title} in (Ω, Vx, Vy):\n"));
        // Values below the printed precision print as 0 (not -0.000000000); JSON keeps them.
        let t = |x: f64| if x.abs() < 5e-10 { 0.0 } else { x };
        for r in a {
            out.push_str(&format!(
                "  [{:>14.9} {:>14.9} {:>14.9}]\n",
                t(r[0]),
                t(r[1]),
                t(r[2])
            ));
        }
    }
    out
}

/// `ellipse:a,b`, `circle:r`, `joukowski:ε,δ`, `karman-trefftz:ε,δ,τ` or `polygon:FILE.csv`.
fn parse_body(b: &str) -> Result<lie::body::Shape, Failure> {
    use lie::body::Shape;
    let (kind, rest) = b.split_once(':').ok_or_else(|| {
        invalid(format!(
            "--body `{b}`: write KIND:PARAMETERS, like ellipse:1,0.5, circle:1, joukowski:0.1,0.05, karman-trefftz:0.1,0.05,0.2 or polygon:outline.csv"
        ))
    })?;
    let want = |v: &[f64], n: usize, what: &str| -> Result<(), Failure> {
        if v.len() == n {
            Ok(())
        } else {
            Err(invalid(format!(
                "--body {kind}:{what} takes {n} number(s), got {}",
                v.len()
            )))
        }
    };
    Ok(match kind {
        "ellipse" => {
            let v = numbers("--body ellipse", rest)?;
            want(&v, 2, "a,b")?;
            Shape::Ellipse { a: v[0], b: v[1] }
        }
        "circle" => {
            let v = numbers("--body circle", rest)?;
            want(&v, 1, "r")?;
            Shape::Circle { r: v[0] }
        }
        "joukowski" => {
            let v = numbers("--body joukowski", rest)?;
            want(&v, 2, "epsilon,delta")?;
            Shape::Joukowski { epsilon: v[0], delta: v[1] }
        }
        "karman-trefftz" => {
            let v = numbers("--body karman-trefftz", rest)?;
            want(&v, 3, "epsilon,delta,tau")?;
            Shape::KarmanTrefftz { epsilon: v[0], delta: v[1], tau: v[2] }
        }
        "polygon" => Shape::Polygon(read_polygon(rest)?),
        other => {
            return Err(invalid(format!(
                "--body: `{other}` is not a known body; use ellipse, circle, joukowski, karman-trefftz or polygon"
            )))
        }
    })
}

/// The largest polygon CSV file read: far more than `lie::body::MAX_POINTS` lines need.
const MAX_CSV_BYTES: u64 = 16 << 20;

fn read_polygon(file: &str) -> Result<Vec<[f64; 2]>, Failure> {
    let text = read_text(
        file,
        MAX_CSV_BYTES,
        &format!(
            "a polygon file may have at most {MAX_CSV_BYTES} bytes (and {} points)",
            lie::body::MAX_POINTS
        ),
    )?;
    lie::body::polygon_from_csv(&text).map_err(|e| Failure {
        code: 2,
        message: format!("error: {file}: {e}\n"),
    })
}

/// The outline of a shape in the frame at its conformal centre, for the figures.
fn body_outline(shape: &lie::body::Shape) -> Option<Vec<[f64; 2]>> {
    use lie::body::Shape;
    let circle = |a: f64, b: f64| {
        (0..96)
            .map(|q| {
                let t = q as f64 / 96.0 * std::f64::consts::TAU;
                [a * t.cos(), b * t.sin()]
            })
            .collect()
    };
    match shape {
        Shape::Circle { r } => Some(circle(*r, *r)),
        Shape::Ellipse { a, b } => Some(circle(*a, *b)),
        Shape::Plate { c } => Some(vec![[-c, 0.0], [*c, 0.0]]),
        Shape::Joukowski { epsilon, delta } => {
            let mut co = lie::body::joukowski_laurent(*epsilon, *delta);
            co[1] = lie::body::C64(0.0, 0.0);
            Some(lie::body::outline_of_map(&co, 200))
        }
        Shape::Polygon(p) => {
            let m = shape.masses(1.0, 1.0).ok()?;
            let c = m.conformal_centre;
            Some(p.iter().map(|q| [q[0] - c[0], q[1] - c[1]]).collect())
        }
        _ => None,
    }
}

fn run_simulation(
    opts: &lie_cli::simulate::SimOptions,
) -> Result<lie_cli::simulate::Trajectory, Failure> {
    let traj = lie_cli::simulate::simulate(opts).map_err(invalid)?;
    if opts.progress.is_some() {
        eprint!("\r{}\r", " ".repeat(48));
    }
    Ok(traj)
}

fn run(cli: Cli) -> Result<String, Failure> {
    let Some(command) = cli.command else {
        return main_job();
    };
    match command {
        Command::Check { file } => Ok(check(&load(&file)?)),
        Command::Derive {
            file,
            system,
            format,
        } => {
            let model = load(&file)?;
            let systems = pick_systems(&model, system.as_deref())?;
            let parts: Vec<String> = systems
                .iter()
                .map(|s| s.equations().render(&s.name, format.into()))
                .collect();
            Ok(parts.join(if matches!(format, OutFormat::Json) {
                ""
            } else {
                "\n"
            }))
        }
        Command::Casimirs {
            file,
            system,
            degree,
            format,
        } => {
            let model = load(&file)?;
            let systems = pick_systems(&model, system.as_deref())?;
            let mut parts = Vec::new();
            for s in &systems {
                let c = s.tensor.casimirs(degree).map_err(|e| Failure {
                    code: 1,
                    message: format!("error: in `{}`: {e}\n", s.name),
                })?;
                let mut text =
                    render_casimirs(&s.name, s.tensor.coordinates(), degree, &c, format.into());
                if matches!(format, OutFormat::Text) && !c.is_empty() {
                    // Each Casimir is conserved by the system's Hamiltonian: dC/dt = {C, H} = 0.
                    let eq = s.equations();
                    let names = s.tensor.coordinates().symbols();
                    for (k, x) in c.iter().enumerate() {
                        let name = format!("C{}", k + 1);
                        let verdict = lie::render::conservation_verdict(
                            &name,
                            &eq.casimir_conservation(&s.tensor, x, lie::MAX_RATE_WORK),
                            &format!("{{{name}, μ_j}} = 0 for every j"),
                            |p| p.display(&names).to_string(),
                        );
                        text.push_str(&verdict);
                        text.push('\n');
                    }
                }
                parts.push(text);
            }
            Ok(parts.join(if matches!(format, OutFormat::Json) {
                ""
            } else {
                "\n"
            }))
        }
        Command::Cohomology {
            file,
            algebra,
            format,
        } => {
            let model = load(&file)?;
            let algebras: Vec<&lie_spec::AlgebraModel> = match &algebra {
                None => model.algebras.iter().collect(),
                Some(n) => vec![model.algebra(n).ok_or_else(|| Failure {
                    code: 1,
                    message: format!(
                        "error: no algebra named `{n}`; the file declares {}\n",
                        model
                            .algebras
                            .iter()
                            .map(|a| a.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                })?],
            };
            let mut out = String::new();
            for a in algebras {
                let h = a.algebra.second_cohomology();
                let names = a.algebra.names();
                match format {
                    CohomologyFormat::Text => {
                        out.push_str(&format!(
                            "{}: dim H² = {} (dim Z² = {}, dim B² = {})\n",
                            a.name,
                            h.dim(),
                            h.dim_cocycles,
                            h.dim_coboundaries
                        ));
                        for c in &h.basis {
                            out.push_str(&format!("  {}\n", c.display_wedges(names)));
                        }
                    }
                    CohomologyFormat::Json => {
                        let basis: Vec<String> = h
                            .basis
                            .iter()
                            .map(|c| {
                                let entries: Vec<String> = c
                                    .values()
                                    .map(|(i, j, v)| {
                                        format!(
                                            "{}: {}",
                                            json_string(&format!("{},{}", names[i], names[j])),
                                            json_string(&v.to_string())
                                        )
                                    })
                                    .collect();
                                format!("{{{}}}", entries.join(", "))
                            })
                            .collect();
                        out.push_str(&format!(
                            "{{\"algebra\": {}, \"dim_h2\": {}, \"basis\": [{}]}}\n",
                            json_string(&a.name),
                            h.dim(),
                            basis.join(", ")
                        ));
                    }
                }
            }
            Ok(out)
        }
        Command::Simulate { run, format } => {
            let (opts, _) = sim_options(&run)?;
            let traj = run_simulation(&opts)?;
            Ok(match format {
                SimFormat::Csv => traj.to_csv(),
                SimFormat::Json => traj.to_json(),
            })
        }
        Command::Plot { run, out } => {
            let (opts, info) = sim_options(&run)?;
            let traj = run_simulation(&opts)?;
            if traj.column("x").is_none() {
                return Err(Failure {
                    code: 1,
                    message:
                        "error: `lie plot` draws bodies in the plane; it needs a system on se(2)\n"
                            .into(),
                });
            }
            let written = lie_cli::plot::write_figures(std::path::Path::new(&out), &traj, &info)
                .map_err(|e| Failure {
                    code: 1,
                    message: format!("error: {e}\n"),
                })?;
            Ok(written
                .iter()
                .map(|p| format!("wrote {}\n", p.display()))
                .collect())
        }
        Command::Body {
            shape,
            rho,
            body_density,
            format,
        } => {
            use lie::body::Shape;
            let (label, shape) = match shape {
                BodyShape::Circle { r } => (format!("circle r = {r}"), Shape::Circle { r }),
                BodyShape::Ellipse { a, b } => {
                    (format!("ellipse a = {a}, b = {b}"), Shape::Ellipse { a, b })
                }
                BodyShape::Plate { c } => (format!("flat plate c = {c}"), Shape::Plate { c }),
                BodyShape::Joukowski { epsilon, delta } => (
                    format!("Joukowski airfoil ε = {epsilon}, δ = {delta}"),
                    Shape::Joukowski { epsilon, delta },
                ),
                BodyShape::KarmanTrefftz {
                    epsilon,
                    delta,
                    tau,
                } => (
                    format!("Kármán–Trefftz airfoil ε = {epsilon}, δ = {delta}, τ = {tau}"),
                    Shape::KarmanTrefftz {
                        epsilon,
                        delta,
                        tau,
                    },
                ),
                BodyShape::Polygon { file } => {
                    let p = read_polygon(&file)?;
                    (
                        format!("polygon {file} ({} points)", p.len()),
                        Shape::Polygon(p),
                    )
                }
            };
            let density = body_density.unwrap_or(rho);
            let m = shape
                .masses(rho, density)
                .map_err(|e| invalid(e.to_string()))?;
            Ok(render_body(
                &label,
                rho,
                density,
                &m,
                matches!(format, CohomologyFormat::Json),
            ))
        }
        Command::Extend { file, algebra } => {
            let model = load(&file)?;
            let a = model.algebra(&algebra).ok_or_else(|| Failure {
                code: 1,
                message: format!("error: no algebra named `{algebra}` in `{file}`\n"),
            })?;
            Ok(lie_spec::print_algebra(
                &a.name, &a.algebra, &a.dual, &a.docs,
            ))
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(out) => {
            use std::io::Write;
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(out.as_bytes())
                .and_then(|()| stdout.flush())
            {
                Ok(()) => ExitCode::SUCCESS,
                // The reader stopped early (`lie derive … | head`): nothing more to say.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: could not write the output: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Err(f) => {
            use std::io::Write;
            let _ = std::io::stderr().write_all(f.message.as_bytes());
            ExitCode::from(f.code)
        }
    }
}
