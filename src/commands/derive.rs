//! `lie derive`: the equations of motion of every system of a file, in one of six formats.

use crate::cli::{DeriveArgs, OutFormat};
use crate::error::{invalid, CliError};
use crate::input::{exact_numbers, load, parse_body, pick_systems};
use lie::{Hamiltonian, Matrix, Rational};

/// The options of `lie derive` beside the file, the system and the format.
#[derive(Clone, Debug, Default)]
pub struct Extras {
    /// `--mass`: the mass matrix, exactly.
    pub mass: Option<String>,
    /// `--body`: a body whose masses give the mass matrix.
    pub body: Option<String>,
    /// `--standalone`: a whole LaTeX document.
    pub standalone: bool,
}

/// The version of the JSON documents `lie derive` and `lie casimirs` write.
pub const JSON_FORMAT_VERSION: u32 = lie::documents::JSON_FORMAT_VERSION;

/// One JSON document holding one object per system: `{"format_version": 1, "systems": [...]}`.
pub fn json_document(objects: &[String]) -> String {
    #[derive(serde::Serialize)]
    struct Document {
        format_version: u32,
        systems: Vec<Box<serde_json::value::RawValue>>,
    }
    let doc = Document {
        format_version: JSON_FORMAT_VERSION,
        systems: objects.iter().map(|o| crate::json::raw(o)).collect(),
    };
    format!("{}\n", crate::json::to_string(&doc))
}

/// A LaTeX document around display math.
pub fn latex_document(body: &str) -> String {
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{body}\\end{{document}}\n"
    )
}

/// The mass matrix of `--mass` (exact) or `--body` (its entries as `lie body` prints them) for an
/// n-dimensional system.
pub fn exact_mass(x: &Extras, n: usize) -> Result<Option<Matrix>, CliError> {
    let entries: Vec<Rational> = match (&x.mass, &x.body) {
        (Some(m), _) => exact_numbers("--mass", m)?,
        (None, Some(b)) => {
            if n != 3 {
                return Err(invalid(
                    "--body describes a planar body; it needs a system on se(2)",
                ));
            }
            let m = parse_body(b)?.masses(1.0, 1.0)?.total();
            let mut v = Vec::new();
            for x in m.iter().flatten() {
                // The shortest decimal that reads back as the f64, exactly.
                v.push(exact_numbers("--body", &format!("{x}"))?.remove(0));
            }
            v
        }
        (None, None) => return Ok(None),
    };
    Matrix::square_from_entries(&entries, n)
        .map(Some)
        .ok_or_else(|| {
            invalid(format!(
                "--mass has {} values; give the {n} diagonal entries or all {} entries row by row",
                entries.len(),
                n * n
            ))
        })
}

/// Makes the kinetic Hamiltonian of `s` the polynomial ½ μᵀ M⁻¹ μ of the exact mass matrix of
/// `--mass` or `--body`; refuses them for a polynomial Hamiltonian.
pub fn with_mass(s: &mut lie::spec_file::SystemModel, extras: &Extras) -> Result<(), CliError> {
    if !matches!(s.hamiltonian, Hamiltonian::Kinetic) {
        return Err(invalid(format!(
            "`{}` has a polynomial Hamiltonian; --mass and --body apply to `hamiltonian kinetic` only",
            s.name
        )));
    }
    let n = s.tensor.dim();
    let Some(m) = exact_mass(extras, n)? else {
        return Err(invalid(format!(
            "`{}` has a kinetic Hamiltonian: give its mass matrix with --mass (the diagonal or all entries) or --body",
            s.name
        )));
    };
    let h = Hamiltonian::kinetic_polynomial(&m, n)
        .map_err(|e| invalid(format!("`{}`: {e}", s.name)))?;
    s.hamiltonian = Hamiltonian::Polynomial(h);
    Ok(())
}

/// Runs `lie derive`.
pub fn derive(a: &DeriveArgs) -> Result<String, CliError> {
    let (file, system, format) = (a.file.as_str(), a.system.as_deref(), a.format);
    let extras = &Extras {
        mass: a.mass.clone(),
        body: a.body.clone(),
        standalone: a.standalone,
    };
    let model = load(file)?;
    let mut systems = pick_systems(&model, system)?;
    if extras.mass.is_some() || extras.body.is_some() {
        for s in &mut systems {
            with_mass(s, extras)?;
        }
    }
    if extras.standalone && !matches!(format, OutFormat::Latex) {
        return Err(invalid("--standalone applies to --format latex"));
    }
    if matches!(format, OutFormat::Rust) {
        rust_names(&systems, "rhs")?;
        if let Some(s) = systems.iter().find(|s| !s.fits_f64()) {
            return Err(beyond_f64(&s.name));
        }
    }
    if matches!(format, OutFormat::Julia) {
        rust_names(&systems, "rhs!")?;
    }
    // Each system's equations are derived once, whatever the format.
    let eqs: Vec<lie::Equations> = systems.iter().map(|s| s.equations()).collect();
    if matches!(format, OutFormat::Sympy) && systems.len() > 1 {
        let named: Vec<(&str, &lie::Equations)> = systems
            .iter()
            .zip(&eqs)
            .map(|(s, e)| (s.name.as_str(), e))
            .collect();
        return Ok(lie::render::sympy_systems(&named));
    }
    let parts: Vec<String> = systems
        .iter()
        .zip(&eqs)
        .map(|(s, e)| {
            if extras.standalone {
                e.latex_section(&s.name)
            } else {
                e.render(&s.name, format.into())
            }
        })
        .collect();
    Ok(match format {
        OutFormat::Json => json_document(&parts),
        OutFormat::Latex if extras.standalone => latex_document(&parts.join("\n")),
        _ => parts.join("\n"),
    })
}

/// Refuses systems whose generated functions (`<snake_case name>_<suffix>`, Rust, or Julia for a
/// suffix ending in `!`) would share a name.
pub fn rust_names(systems: &[lie::spec_file::SystemModel], suffix: &str) -> Result<(), CliError> {
    let mut names: Vec<(String, &str)> = Vec::new();
    for s in systems {
        let f = lie::render::snake_case(&s.name);
        if let Some((_, other)) = names.iter().find(|(g, _)| *g == f) {
            return Err(invalid(format!(
                "`{other}` and `{}` would both be the {} function `{f}_{suffix}`; rename one of them, or take one at a time with --system",
                s.name,
                if suffix.ends_with('!') { "Julia" } else { "Rust" }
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
