//! Stability, equilibria and branches: the facade's analyses, their documents the command's
//! (`lie::documents`), serialised as JSON text for the Python package to read.

use lie::spec_file::SystemModel;
use lie::stability::{equilibria_on_leaf, stability_within, Leaf, StabilityError};
use lie::Hamiltonian;
use pyo3::prelude::*;

use crate::{error, exact, exact_params};

/// A kinetic system needs its mass matrix before it can be analysed.
fn polynomial(s: &SystemModel) -> PyResult<()> {
    if matches!(s.hamiltonian, Hamiltonian::Kinetic) {
        return Err(error(format!(
            "`{}` has a kinetic Hamiltonian: give its mass matrix with mass=[...] (the diagonal or all entries)",
            s.name
        )));
    }
    Ok(())
}

fn json<T: serde::Serialize>(doc: &T) -> String {
    serde_json::to_string(doc).expect("the documents serialise (no map has a non-string key)")
}

/// `lie stability`'s document of the point `at`.
pub(crate) fn stability(
    py: Python<'_>,
    s: &SystemModel,
    at: &[String],
    params: &[(String, String)],
    conserved: &[String],
    degree: u32,
    rounding: Option<&lie::Rational>,
) -> PyResult<String> {
    polynomial(s)?;
    let coords = s.tensor.coordinates().clone();
    let mu = exact("at", at)?;
    if mu.len() != coords.dual.len() {
        return Err(error(format!(
            "at has {} values but `{}` has {} coordinates ({})",
            mu.len(),
            s.name,
            coords.dual.len(),
            coords.dual.join(", ")
        )));
    }
    let p = exact_params(params, &coords.parameters)?;
    let js = s.conserved(conserved, "conserved").map_err(error)?;
    let r = py.detach(|| -> PyResult<_> {
        let casimirs = s.casimirs_at(&p, degree).map_err(error)?;
        let eq = s.equations();
        Ok(stability_within(
            &s.tensor, &eq, &casimirs, &js, &mu, &p, rounding,
        ))
    })?;
    let r = r.map_err(|e| match e {
        StabilityError::NotConserved { index, rate } => {
            error(s.not_conserved("conserved", &conserved[index], &rate))
        }
        e => error(e.to_string()),
    })?;
    Ok(json(&lie::documents::StabilityDocument::of(
        &s.name, &mu, &r,
    )))
}

/// `lie equilibria`'s document of the leaf through `at` or at the Casimirs' values `casimir`.
pub(crate) fn equilibria(
    py: Python<'_>,
    s: &SystemModel,
    at: Option<&[String]>,
    casimir: Option<&[String]>,
    params: &[(String, String)],
    degree: u32,
) -> PyResult<String> {
    polynomial(s)?;
    let coords = s.tensor.coordinates().clone();
    let n = coords.dual.len();
    let p = exact_params(params, &coords.parameters)?;
    let all = py.detach(|| s.casimirs_at(&p, degree)).map_err(error)?;
    let gens = lie::casimir_generators(&all, &coords, degree);
    let values = match (at, casimir) {
        (Some(_), Some(_)) => return Err(error("give the leaf by at or by casimir, not both")),
        (Some(a), None) => {
            let v = exact("at", a)?;
            if v.len() != n {
                return Err(error(format!(
                    "at has {} values but `{}` has {n} coordinates ({})",
                    v.len(),
                    s.name,
                    coords.dual.join(", ")
                )));
            }
            v
        }
        (None, Some(c)) => {
            let v = exact("casimir", c)?;
            if v.len() != gens.len() {
                return Err(error(format!(
                    "casimir has {} values but `{}` has {} generating Casimir{} of degree ≤ {degree} (see casimirs)",
                    v.len(),
                    s.name,
                    gens.len(),
                    if gens.len() == 1 { "" } else { "s" }
                )));
            }
            v
        }
        (None, None) => return Err(error("give the leaf with at=[...] or casimir=[...]")),
    };
    let leaf = if at.is_some() {
        Leaf::Through(&values)
    } else {
        Leaf::Levels(&values)
    };
    let on = py
        .detach(|| equilibria_on_leaf(&s.tensor, &s.equations(), &all, &gens, leaf, &p))
        .map_err(|e| error(e.to_string()))?;
    Ok(json(&lie::documents::EquilibriaDocument::of(
        &s.name, &coords, &gens, &on,
    )))
}

/// `lie continue`'s document of the branch from `at` varying `vary` to `to`.
pub(crate) fn branch(
    py: Python<'_>,
    s: &SystemModel,
    at: &[String],
    vary: &str,
    to: &str,
    steps: usize,
    params: &[(String, String)],
) -> PyResult<String> {
    use lie::stability::{branch_casimirs, exact_values, follow, ContinuationError, Request, Vary};
    polynomial(s)?;
    let c = s.tensor.coordinates().clone();
    let varied = Vary::named(&c, vary, &s.name).map_err(|e| error(format!("vary: {e}")))?;
    let mu = exact("at", at)?;
    if mu.len() != c.dual.len() {
        return Err(error(format!(
            "at has {} values but `{}` has {} coordinates ({})",
            mu.len(),
            s.name,
            c.dual.len(),
            c.dual.join(", ")
        )));
    }
    let p = exact_params(params, &c.parameters)?;
    let f64s = |what: &str, v: &[String]| {
        v.iter()
            .map(|x| lie::exact::read::read_f64(x).map_err(|e| error(format!("{what}: {e}"))))
            .collect::<PyResult<Vec<f64>>>()
    };
    let mu0 = f64s("at", at)?;
    let mut order = vec![String::new(); c.parameters.len()];
    for (n, v) in params {
        if let Some(r) = c.parameters.iter().position(|q| q == n) {
            order[r] = v.clone();
        }
    }
    let values = f64s("params", &order)?;
    let to = lie::exact::read::read_f64(to).map_err(|e| error(format!("to: {e}")))?;
    let (branch, exact) = py.detach(|| -> PyResult<_> {
        let casimirs =
            branch_casimirs(&s.tensor).map_err(|e| error(format!("in `{}`: {e}", s.name)))?;
        let eq = s.equations();
        let branch = follow(&Request {
            tensor: &s.tensor,
            eq: &eq,
            casimirs: &casimirs,
            params: values,
            mu0,
            vary: varied,
            to,
            steps,
        })
        .map_err(|e| match e {
            // The range's and the steps' refusals are the library's, said as the command says
            // them.
            ContinuationError::EmptyRange => error(format!("to: {e}")),
            ContinuationError::Steps(_) => error(format!("steps: {e}")),
            _ => error(format!("at: {e}")),
        })?;
        let exact: Vec<_> = exact_values(&s.tensor, &eq, &casimirs, &mu, &p, varied, &branch)
            .into_iter()
            .map(|v| v.map(|v| v.written(&c, vary)))
            .collect();
        Ok((branch, exact))
    })?;
    Ok(json(&lie::documents::BranchDocument::of(
        &s.name,
        vary,
        matches!(varied, Vary::Parameter(_)),
        &branch,
        &exact,
    )))
}
