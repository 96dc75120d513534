//! `lie derive`: the equations of motion of every system of a file, in one of five formats.

use crate::cli::OutFormat;
use crate::error::{invalid, CliError};
use crate::input::{load, pick_systems};

/// Runs the sub-command.
pub fn derive(file: &str, system: Option<&str>, format: OutFormat) -> Result<String, CliError> {
    let model = load(file)?;
    let systems = pick_systems(&model, system)?;
    if matches!(format, OutFormat::Rust) {
        rust_names(&systems, "rhs")?;
        if let Some(s) = systems.iter().find(|s| !s.fits_f64()) {
            return Err(beyond_f64(&s.name));
        }
    }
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

/// Refuses systems whose Rust functions (`<snake_case name>_<suffix>`) would share a name.
pub fn rust_names(systems: &[lie_spec::SystemModel], suffix: &str) -> Result<(), CliError> {
    let mut names: Vec<(String, &str)> = Vec::new();
    for s in systems {
        let f = lie::render::snake_case(&s.name);
        if let Some((_, other)) = names.iter().find(|(g, _)| *g == f) {
            return Err(invalid(format!(
                "`{other}` and `{}` would both be the Rust function `{f}_{suffix}`; rename one of them, or take one at a time with --system",
                s.name
            )));
        }
        names.push((f, &s.name));
    }
    Ok(())
}

/// The refusal of Rust code for a system with a coefficient past the range of f64.
pub fn beyond_f64(name: &str) -> CliError {
    invalid(format!(
        "`{name}` has a coefficient beyond the range of f64 (about 1.8e308), which the Rust code computes in; scale the system, or use --format sympy or json, which stay exact"
    ))
}
