//! `lie casimirs`: a basis of the polynomial Casimirs up to a degree, each checked conserved.

use lie::render::render_casimirs;

use crate::cli::{CasimirsArgs, OutFormat};
use crate::error::{invalid, CliError};
use crate::input::{load, pick_systems};

/// Runs `lie casimirs`.
pub fn casimirs(a: &CasimirsArgs) -> Result<String, CliError> {
    let (file, system, degree, format) = (a.file.as_str(), a.system.as_deref(), a.degree, a.format);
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
        let gens = lie::casimir_generators(&c, s.tensor.coordinates(), degree);
        let count = s.tensor.invariant_count(&gens);
        let special = s.tensor.special_values(degree, &c);
        if matches!(format, OutFormat::Json) {
            text = json_part(s, &gens, &count, &special, &text);
        }
        if matches!(format, OutFormat::Text) {
            text.push_str(&text_part(s, &c, &gens, &count, &special, degree));
            text.push_str(&conservation(s, &c));
        }
        parts.push(text);
    }
    Ok(if matches!(format, OutFormat::Json) {
        crate::commands::derive::json_document(&parts)
    } else {
        parts.join("\n")
    })
}

/// The JSON document's fields after the Casimirs: the generators, the generic rank, the count of
/// independent invariants and the special values, after the renderer's fields of `text`.
fn json_part(
    s: &lie::spec_file::SystemModel,
    gens: &[lie::Polynomial],
    count: &lie::InvariantCount,
    special: &[lie::SpecialValue],
    text: &str,
) -> String {
    #[derive(serde::Serialize)]
    struct Special<'a> {
        parameter: &'a str,
        value: String,
        generic_rank: usize,
        casimirs: Vec<String>,
    }
    let coords = s.tensor.coordinates();
    let v = lie::render::styled_vars(coords, lie::render::Style::Sympy);
    let sympy =
        |p: &lie::Polynomial| lie::render::render_polynomial(p, lie::render::Style::Sympy, &v);
    let value = |json: String| crate::json::raw(&json);
    let mut doc = crate::json::fields(text);
    let extra: [(&str, Box<serde_json::value::RawValue>); 4] = [
        (
            "generators",
            value(crate::json::to_string(
                &gens.iter().map(sympy).collect::<Vec<_>>(),
            )),
        ),
        (
            "generic_rank",
            value(crate::json::to_string(&count.generic_rank)),
        ),
        (
            "independent_invariants",
            value(crate::json::to_string(&count.independent_invariants)),
        ),
        (
            "special_values",
            value(crate::json::to_string(
                &special
                    .iter()
                    .map(|sv| Special {
                        parameter: &coords.parameters[sv.parameter],
                        value: sv.value.to_string(),
                        generic_rank: sv.generic_rank,
                        casimirs: sv.casimirs.iter().map(sympy).collect(),
                    })
                    .collect::<Vec<_>>(),
            )),
        ),
    ];
    doc.0
        .extend(extra.into_iter().map(|(k, v)| (k.to_string(), v)));
    format!("{}\n", crate::json::to_string(&doc))
}

/// The text's lines after the Casimirs: the generators, the generic rank and what the
/// generators leave, and the parameter values where the answer changes.
fn text_part(
    s: &lie::spec_file::SystemModel,
    c: &[lie::Polynomial],
    gens: &[lie::Polynomial],
    count: &lie::InvariantCount,
    special: &[lie::SpecialValue],
    degree: u32,
) -> String {
    let coords = s.tensor.coordinates();
    let missing = count.independent_invariants.saturating_sub(count.found);
    let mut out = String::new();
    let labels: Vec<String> = gens
        .iter()
        .filter_map(|g| c.iter().position(|x| x == g).map(|k| format!("C{}", k + 1)))
        .collect();
    out.push_str(&format!(
        "generators (no products of lower ones): {}\n",
        if labels.is_empty() {
            "none".to_string()
        } else {
            labels.join(", ")
        }
    ));
    out.push_str(&format!(
        "generic rank of Λ: {} of {}, so {} independent invariant{} near a generic point; the generators give {}\n",
        count.generic_rank,
        s.tensor.dim(),
        count.independent_invariants,
        if count.independent_invariants == 1 { "" } else { "s" },
        count.found
    ));
    if missing > 0 {
        // The degree counts the parameters that Λ holds (a family's, a magnetic term's),
        // which a user may not expect: say so, with the names.
        let n = coords.dual.len();
        let mut in_lambda: Vec<usize> = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .flat_map(|(i, j)| s.tensor.entry(i, j).variables())
            .filter(|v| *v >= n && *v < n + coords.parameters.len())
            .collect();
        in_lambda.sort_unstable();
        in_lambda.dedup();
        let counted = if in_lambda.is_empty() {
            String::new()
        } else {
            let names: Vec<&str> = in_lambda
                .iter()
                .map(|v| coords.parameters[v - n].as_str())
                .collect();
            format!(
                " (the degree counts the parameters of Λ, {}, as coordinates: a Casimir with them may need a higher --degree)",
                names.join(", ")
            )
        };
        out.push_str(&format!(
            "{missing} more invariant{} exist{} near a generic point; none is polynomial up to degree {degree}{counted}\n",
            if missing == 1 { "" } else { "s" },
            if missing == 1 { "s" } else { "" }
        ));
    }
    let text_vars = lie::render::styled_vars(coords, lie::render::Style::Text);
    for v in special {
        let shown: Vec<String> = v
            .casimirs
            .iter()
            .map(|p| lie::render::render_polynomial(p, lie::render::Style::Text, &text_vars))
            .collect();
        out.push_str(&format!(
            "at {} = {} the answer changes: generic rank {} of {}, {} polynomial Casimir{} of degree ≤ {degree}{}{}\n",
            text_vars[coords.param(v.parameter)],
            v.value,
            v.generic_rank,
            s.tensor.dim(),
            v.casimirs.len(),
            if v.casimirs.len() == 1 { "" } else { "s" },
            if shown.is_empty() { "" } else { ": " },
            shown.join(", ")
        ));
    }
    out
}

/// Each Casimir conserved by the system's Hamiltonian, `dC/dt = {C, H} = 0`, checked.
fn conservation(s: &lie::spec_file::SystemModel, c: &[lie::Polynomial]) -> String {
    let mut out = String::new();
    if c.is_empty() {
        return out;
    }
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
        out.push_str(&verdict);
        out.push('\n');
    }
    out
}
