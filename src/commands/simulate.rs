//! `lie simulate` and `lie plot`: integrate a system of a spec file, print the trajectory, or
//! draw its figures.

use crate::cli::{SimArgs, SimFormat, SimMethod};
use crate::commands::body::body_outline;
use crate::error::{invalid, CliError};
use crate::input::{load, numbers, parse_body, pick_systems};
use crate::plot::FigureInfo;
use crate::simulate::{MassSpec, Method, SimOptions, Trajectory};

/// The simulation a command line asks for, and what its figures should say.
pub fn sim_options(a: &SimArgs) -> Result<(SimOptions, FigureInfo), CliError> {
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
        .collect::<Result<Vec<_>, CliError>>()?;
    let mut outline = None;
    let mass = match (&a.mass, &a.body) {
        (Some(m), _) => MassSpec::Values(numbers("--mass", m)?),
        (None, Some(b)) => {
            let shape = parse_body(b)?;
            outline = body_outline(&shape);
            MassSpec::Shape(shape)
        }
        (None, None) => MassSpec::None,
    };
    let method = match a.method {
        SimMethod::Rk4 => Method::Rk4,
        SimMethod::Dopri => Method::Dopri,
        SimMethod::Midpoint => Method::Midpoint,
        SimMethod::Splitting => Method::Splitting,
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
    let info = FigureInfo {
        title: format!("{}, Γ = {gamma}", sys.name),
        outline,
        prefix: String::new(),
        gamma,
    };
    Ok((
        SimOptions {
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

/// Runs a simulation, with a progress bar on a terminal.
pub fn run_simulation(opts: &SimOptions) -> Result<Trajectory, CliError> {
    let traj = crate::simulate::simulate(opts).map_err(invalid)?;
    if opts.progress.is_some() {
        eprint!("\r{}\r", " ".repeat(48));
    }
    Ok(traj)
}

/// `lie simulate`: the trajectory as CSV or JSON.
pub fn simulate(run: &SimArgs, format: SimFormat) -> Result<String, CliError> {
    let (opts, _) = sim_options(run)?;
    let traj = run_simulation(&opts)?;
    Ok(match format {
        SimFormat::Csv => traj.to_csv(),
        SimFormat::Json => traj.to_json(),
    })
}

/// `lie plot`: the figures, written to `out`.
pub fn plot(run: &SimArgs, out: &str) -> Result<String, CliError> {
    let (opts, info) = sim_options(run)?;
    let traj = run_simulation(&opts)?;
    if !traj.has_pose {
        return Err(invalid(
            "`lie plot` draws bodies in the plane; it needs a system on se(2)",
        ));
    }
    let written = crate::plot::write_figures(std::path::Path::new(out), &traj, &info)
        .map_err(|e| invalid(e.to_string()))?;
    Ok(written
        .iter()
        .map(|p| format!("wrote {}\n", p.display()))
        .collect())
}
