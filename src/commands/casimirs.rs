//! `lie casimirs`: a basis of the polynomial Casimirs up to a degree, each checked conserved.

use lie::render::render_casimirs;

use crate::cli::OutFormat;
use crate::error::{invalid, CliError};
use crate::input::{load, pick_systems};

/// Runs the sub-command.
pub fn casimirs(
    file: &str,
    system: Option<&str>,
    degree: u32,
    format: OutFormat,
) -> Result<String, CliError> {
    let model = load(file)?;
    let systems = pick_systems(&model, system)?;
    let mut parts = Vec::new();
    if matches!(format, OutFormat::Rust) {
        crate::commands::derive::rust_names(&systems, "casimirs")?;
    }
    for s in &systems {
        let c = s
            .tensor
            .casimirs(degree)
            .map_err(|e| invalid(format!("in `{}`: {e}", s.name)))?;
        if matches!(format, OutFormat::Rust) && !c.iter().all(|p| p.fits_f64()) {
            return Err(crate::commands::derive::beyond_f64(&s.name));
        }
        let mut text = render_casimirs(&s.name, s.tensor.coordinates(), degree, &c, format.into());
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
    Ok(if matches!(format, OutFormat::Json) {
        crate::commands::derive::json_document(&parts)
    } else {
        parts.join("\n")
    })
}
