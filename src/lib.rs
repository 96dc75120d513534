//! The `lie` application: the command line ([`cli`]), one module per sub-command ([`commands`]),
//! their typed errors ([`CliError`]), the paper check, simulations of spec systems and their
//! figures. Library users depend on `lie-mechanics`; this package is the `lie` binary and what its
//! tests and examples share.
#![warn(missing_docs)]

pub mod cli;
pub mod commands;
pub mod error;
pub mod glyphs;
pub mod input;
pub mod json;
pub mod paper;
pub mod pdf;
pub mod plot;
pub mod portrait;
pub mod simulate;

pub use cli::Cli;
pub use commands::run;
pub use error::CliError;
/// The checked model of a spec file that the commands and [`simulate::simulation`] work on.
pub use lie::spec_file::{AlgebraModel, Model, SystemModel};
