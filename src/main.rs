//! The `lie` command: check spec files, derive equations of motion, find Casimirs, compute second
//! cohomology, print central extensions, simulate and draw systems, and compute bodies' masses.
//!
//! Exit codes (from [`lie_cli::CliError::exit_code`]): 0 on success, 1 when the input is a valid
//! file describing something invalid (say, the Jacobi identity fails), 2 when the input cannot be
//! read or parsed.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use lie_cli::{run, Cli, CliError};

fn main() -> ExitCode {
    let result = run(Cli::parse()).and_then(|out| {
        let mut stdout = std::io::stdout().lock();
        match stdout
            .write_all(out.as_bytes())
            .and_then(|()| stdout.flush())
        {
            // The reader stopped early (`lie derive … | head`): nothing more to say.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
            _ => Ok(()),
        }
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let _ = std::io::stderr().write_all(e.report().as_bytes());
            ExitCode::from(e.exit_code())
        }
    }
}
