//! One module per sub-command; [`run`] dispatches a parsed command line to them.

pub mod body;
pub mod casimirs;
pub mod check;
pub mod cohomology;
pub mod conditions;
pub mod continuation;
pub mod derive;
pub mod extend;
pub mod lyapunov;
pub mod main_job;
pub mod simulate;
pub mod stability;

use crate::cli::{Cli, Command};
use crate::error::CliError;
use crate::input::load_with_tree;

/// Runs a command line: its output on success, or the error whose variant gives the exit code.
/// It runs as the `lie` process does, once before exiting: `check` leaves its syntax tree and
/// model unfreed. `lie simulate` streams its rows to standard output as they are computed.
pub fn run(cli: Cli) -> Result<String, CliError> {
    run_to(cli, &mut std::io::stdout().lock())
}

/// [`run`], with what a command streams as it computes (`lie simulate`'s rows) written to `out`.
pub fn run_to(cli: Cli, out: &mut dyn std::io::Write) -> Result<String, CliError> {
    let Some(command) = cli.command else {
        return main_job::main_job();
    };
    match command {
        Command::Check(a) => {
            let (tree, model) = load_with_tree(&a.file)?;
            let out = check::check(&model);
            // The process ends with this command: its syntax tree and model are left to the
            // system, not freed piece by piece (a large spec holds tens of thousands of
            // allocations).
            std::mem::forget(tree);
            std::mem::forget(model);
            Ok(out)
        }
        Command::Derive(a) => derive::derive(&a),
        Command::Casimirs(a) => casimirs::casimirs(&a),
        Command::Cohomology(a) => cohomology::cohomology(&a),
        Command::Simulate(a) => simulate::simulate(&a, out),
        Command::Section(a) => simulate::section(&a),
        Command::Lyapunov(a) => lyapunov::lyapunov(&a),
        Command::Plot(a) => simulate::plot(&a),
        Command::Body(a) => body::body(&a),
        Command::Continue(a) => continuation::continuation(&a),
        Command::Extend(a) => extend::extend(&a),
        Command::Equilibria(a) => stability::equilibria(&a),
        Command::Stability(a) => stability::stability(&a),
    }
}
