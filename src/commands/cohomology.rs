//! `lie cohomology`: the second cohomology H²(g, ℝ) of the algebras of a file.

use crate::cli::{CohomologyArgs, CohomologyFormat};
use crate::error::{invalid, CliError};
use crate::input::load;
use crate::json::Ordered;
use serde::Serialize;

/// One algebra of `lie cohomology --format json`: H² and a basis of classes, or why it was not
/// computed.
#[derive(Serialize)]
#[serde(untagged)]
enum AlgebraH2 {
    Computed {
        algebra: String,
        dim_h2: usize,
        basis: Vec<Ordered<String>>,
    },
    NotComputed {
        algebra: String,
        not_computed: String,
    },
}

/// Runs `lie cohomology`.
pub fn cohomology(a: &CohomologyArgs) -> Result<String, CliError> {
    let (file, algebra, format) = (a.file.as_str(), a.algebra.as_deref(), a.format);
    let model = load(file)?;
    let algebras: Vec<&lie::spec_file::AlgebraModel> = match algebra {
        None => model.algebras.iter().collect(),
        Some(n) if model.family(n).is_some() => {
            return Err(invalid(format!(
                "`{n}` has parameters in its brackets; its second cohomology changes with them and is not computed generically: declare the algebra with the values substituted"
            )))
        }
        Some(n) => vec![model.algebra(n).ok_or_else(|| {
            invalid(format!(
                "no algebra named `{n}`; the file declares {}",
                model
                    .algebras
                    .iter()
                    .map(|a| a.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?],
    };
    let mut out = String::new();
    let mut objects: Vec<AlgebraH2> = Vec::new();
    for a in algebras {
        let h = a
            .algebra
            .second_cohomology_within(lie::MAX_EXACT_WORK)
            .map_err(|_| {
                invalid(format!(
                    "the second cohomology of `{}` would take more than {} word operations of exact elimination (products of long coefficients cost the square of their length); declare the algebra in a basis with shorter coefficients",
                    a.name,
                    lie::MAX_EXACT_WORK
                ))
            })?;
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
                // Each class by its values on the pairs, in the pairs' order.
                let basis: Vec<Ordered<String>> = h
                    .basis
                    .iter()
                    .map(|c| {
                        Ordered(
                            c.values()
                                .map(|(i, j, v)| {
                                    (format!("{},{}", names[i], names[j]), v.to_string())
                                })
                                .collect(),
                        )
                    })
                    .collect();
                objects.push(AlgebraH2::Computed {
                    algebra: a.name.clone(),
                    dim_h2: h.dim(),
                    basis,
                });
            }
        }
    }
    // The algebras with parameters in their brackets are named, not skipped in silence.
    if algebra.is_none() {
        for f in &model.families {
            let why = format!(
                "not computed: parameters {} in the brackets (declare the algebra with values substituted)",
                f.family.parameters().join(", ")
            );
            match format {
                CohomologyFormat::Text => out.push_str(&format!("{}: H² {why}\n", f.name)),
                CohomologyFormat::Json => objects.push(AlgebraH2::NotComputed {
                    algebra: f.name.clone(),
                    not_computed: why,
                }),
            }
        }
    }
    if matches!(format, CohomologyFormat::Json) {
        #[derive(Serialize)]
        struct Document {
            format_version: u32,
            algebras: Vec<AlgebraH2>,
        }
        let doc = Document {
            format_version: crate::commands::derive::JSON_FORMAT_VERSION,
            algebras: objects,
        };
        out = format!("{}\n", crate::json::to_string(&doc));
    }
    Ok(out)
}
