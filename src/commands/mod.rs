//! One module per sub-command; [`run`] dispatches a parsed command line to them.

pub mod body;
pub mod casimirs;
pub mod check;
pub mod cohomology;
pub mod derive;
pub mod extend;
pub mod main_job;
pub mod simulate;
pub mod stability;

use crate::cli::{Cli, Command};
use crate::error::CliError;
use crate::input::load_with_tree;

/// Runs a command line: its output on success, or the error whose variant gives the exit code.
/// It runs as the `lie` process does, once before exiting: `check` leaves its syntax tree and
/// model unfreed.
pub fn run(cli: Cli) -> Result<String, CliError> {
    let Some(command) = cli.command else {
        return main_job::main_job();
    };
    match command {
        Command::Check { file } => {
            let (tree, model) = load_with_tree(&file)?;
            let out = check::check(&model);
            // The process ends with this command: its syntax tree and model are left to the
            // system, not freed piece by piece (a large spec holds tens of thousands of
            // allocations).
            std::mem::forget(tree);
            std::mem::forget(model);
            Ok(out)
        }
        Command::Derive {
            file,
            system,
            format,
            mass,
            body,
            standalone,
        } => derive::derive(
            &file,
            system.as_deref(),
            format,
            &derive::Extras {
                mass,
                body,
                standalone,
            },
        ),
        Command::Casimirs {
            file,
            system,
            degree,
            format,
        } => casimirs::casimirs(&file, system.as_deref(), degree, format),
        Command::Cohomology {
            file,
            algebra,
            format,
        } => cohomology::cohomology(&file, algebra.as_deref(), format),
        Command::Simulate { run, format } => simulate::simulate(&run, format),
        Command::Plot { run, out, portrait } => simulate::plot(&run, &out, portrait),
        Command::Body {
            shape,
            rho,
            body_density,
            format,
        } => body::body(shape, rho, body_density, format),
        Command::Extend { file, algebra } => extend::extend(&file, &algebra),
        Command::Equilibria {
            file,
            system,
            at,
            casimir,
            params,
            mass,
            body,
            degree,
            format,
        } => stability::equilibria(
            &file,
            &system,
            at.as_deref(),
            casimir.as_deref(),
            &params,
            &derive::Extras {
                mass,
                body,
                standalone: false,
            },
            degree,
            format,
        ),
        Command::Stability {
            file,
            system,
            at,
            params,
            conserved,
            mass,
            body,
            degree,
            format,
        } => stability::stability(
            &file,
            &system,
            &at,
            &params,
            &conserved,
            &derive::Extras {
                mass,
                body,
                standalone: false,
            },
            degree,
            format,
        ),
    }
}
