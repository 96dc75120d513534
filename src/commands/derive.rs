//! `lie derive`: the equations of motion of every system of a file, in one of five formats.

use crate::cli::OutFormat;
use crate::error::CliError;
use crate::input::{load, pick_systems};

/// Runs the sub-command.
pub fn derive(file: &str, system: Option<&str>, format: OutFormat) -> Result<String, CliError> {
    let model = load(file)?;
    let systems = pick_systems(&model, system)?;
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
