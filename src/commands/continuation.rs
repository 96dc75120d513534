//! `lie continue`: a branch of equilibria through a parameter or a coordinate, its verdicts and
//! its bifurcations, as text, JSON and a diagram.

use lie::documents::BranchDocument;
use lie::stability::{
    branch_casimirs, exact_values as exact_values_of, follow, Branch, Request, Vary, WrittenValue,
};
use lie::Hamiltonian;

use crate::cli::{CohomologyFormat, ContinueArgs};
use crate::commands::derive::{with_mass, Extras};
use crate::error::{invalid, CliError};
use crate::input::{format_f64, load, numbers, pick_systems};

/// The rows of the branch the text output shows (the bifurcations all).
const SHOWN: usize = 24;

/// `lie continue`.
pub fn continuation(a: &ContinueArgs) -> Result<String, CliError> {
    let model = load(&a.file)?;
    let mut s = pick_systems(&model, Some(&a.system))?.remove(0);
    let extras = Extras {
        mass: a.mass.clone(),
        body: a.body.clone(),
        standalone: false,
    };
    if matches!(s.hamiltonian, Hamiltonian::Kinetic) || a.mass.is_some() || a.body.is_some() {
        with_mass(&mut s, &extras)?;
    }
    let c = s.tensor.coordinates().clone();
    let (name, range) = a.vary.split_once('=').ok_or_else(|| {
        invalid(format!(
            "--vary `{}`: write NAME=A..B, like {}=0..1",
            a.vary,
            c.parameters.first().unwrap_or(&c.dual[0])
        ))
    })?;
    let name = name.trim();
    let (from, to) = range.split_once("..").ok_or_else(|| {
        invalid(format!(
            "--vary `{}`: the range is A..B, like {name}=0..1",
            a.vary
        ))
    })?;
    let from = numbers(&format!("--vary {name}"), from)?[0];
    let to = numbers(&format!("--vary {name}"), to)?[0];
    if from == to {
        return Err(invalid(format!(
            "--vary `{}`: {}",
            a.vary,
            lie::stability::ContinuationError::EmptyRange
        )));
    }
    let vary =
        Vary::named(&c, name, &s.name).map_err(|e| invalid(format!("--vary {name}: {e}")))?;
    let mu0 = numbers("--at", &a.at)?;
    if mu0.len() != c.dual.len() {
        return Err(invalid(format!(
            "--at has {} values but `{}` has {} coordinates ({})",
            mu0.len(),
            s.name,
            c.dual.len(),
            c.dual.join(", ")
        )));
    }
    if let Vary::Coordinate(j) = vary {
        if mu0[j] != from {
            return Err(invalid(format!(
                "--at gives {name} = {} but the range starts at {}; start the branch at its \
                 first value",
                format_f64(mu0[j]),
                format_f64(from)
            )));
        }
    }
    let mut params = vec![f64::NAN; c.parameters.len()];
    for p in &a.params {
        let (n, v) = p
            .split_once('=')
            .ok_or_else(|| invalid(format!("--param `{p}`: write NAME=VALUE, like Gamma=1")))?;
        let n = n.trim();
        let r = c.parameters.iter().position(|q| q == n).ok_or_else(|| {
            invalid(format!(
                "`{n}` is not a parameter; the parameters are {}",
                c.parameters.join(", ")
            ))
        })?;
        if vary == Vary::Parameter(r) {
            return Err(invalid(format!(
                "--param {n}: {n} is varied by --vary; its range gives its values"
            )));
        }
        if !params[r].is_nan() {
            return Err(invalid(format!(
                "--param {n} is given twice; give each parameter once"
            )));
        }
        params[r] = numbers(&format!("--param {n}"), v)?[0];
    }
    if let Vary::Parameter(r) = vary {
        params[r] = from;
    }
    if let Some(r) = params.iter().position(|v| v.is_nan()) {
        return Err(invalid(format!(
            "give the parameter with --param {}=VALUE",
            c.parameters[r]
        )));
    }
    let branch = branch_of(&s, params, mu0, vary, to, a.steps as usize)
        .map_err(|e| invalid(format!("--at {}: {e}", a.at)))?;
    let exact = exact_values(&s, a, name, vary, &branch)?;
    if let Some(dir) = &a.out {
        let figure = crate::plot::BranchFigure {
            title: format!(
                "{}: the branch in {name} (green: nonlinearly stable, blue: spectrally stable, \
                 red: unstable)",
                s.name
            ),
            parameter: name.to_string(),
            branch: &branch,
            coordinates: &c.dual,
        };
        for p in crate::plot::write_branch(std::path::Path::new(dir), &figure).map_err(invalid)? {
            eprintln!("wrote {}", p.display());
        }
    }
    Ok(match a.format {
        CohomologyFormat::Text => text(&s.name, name, &c.dual, &branch, &exact),
        CohomologyFormat::Json => json(&s.name, name, vary, &branch, &exact),
    })
}

/// The exact value of each bifurcation where the branch's point does not move but in the
/// varied coordinate (`lie::stability::exact_values`), the values of `--at` and `--param` read
/// exactly, written with the varied quantity named `name`.
fn exact_values(
    s: &lie::spec_file::SystemModel,
    a: &ContinueArgs,
    name: &str,
    vary: Vary,
    b: &Branch,
) -> Result<Vec<Option<WrittenValue>>, CliError> {
    let c = s.tensor.coordinates();
    let Ok(mu) = crate::input::exact_numbers("--at", &a.at) else {
        return Ok(b.bifurcations.iter().map(|_| None).collect());
    };
    let mut params = vec![lie::Rational::ZERO; c.parameters.len()];
    for p in &a.params {
        if let Some((n, v)) = p.split_once('=') {
            if let (Some(r), Ok(v)) = (
                c.parameters.iter().position(|q| q == n.trim()),
                crate::input::exact_numbers("--param", v),
            ) {
                params[r] = v[0].clone();
            }
        }
    }
    let casimirs = casimirs_of(s)?;
    Ok(
        exact_values_of(&s.tensor, &s.equations(), &casimirs, &mu, &params, vary, b)
            .into_iter()
            .map(|v| v.map(|v| v.written(c, name)))
            .collect(),
    )
}

/// The generating Casimirs a branch follows (`lie::stability::branch_casimirs`).
pub(crate) fn casimirs_of(
    s: &lie::spec_file::SystemModel,
) -> Result<Vec<lie::Polynomial>, CliError> {
    branch_casimirs(&s.tensor).map_err(|e| invalid(format!("in `{}`: {e}", s.name)))
}

/// The branch of `s` (its mass matrix given) from `mu0` with parameter values `params`, varying
/// `vary` to `to` in about `steps` steps; the Casimirs are the generators of degree ≤ 2 (and the
/// family's parameters' degree).
pub fn branch_of(
    s: &lie::spec_file::SystemModel,
    params: Vec<f64>,
    mu0: Vec<f64>,
    vary: Vary,
    to: f64,
    steps: usize,
) -> Result<Branch, CliError> {
    let casimirs = casimirs_of(s)?;
    let eq = s.equations();
    follow(&Request {
        tensor: &s.tensor,
        eq: &eq,
        casimirs: &casimirs,
        params,
        mu0,
        vary,
        to,
        steps,
    })
    .map_err(|e| invalid(e.to_string()))
}

fn point_text(p: &[f64]) -> String {
    p.iter()
        .map(|v| format!("{v:.6}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn eigen_text(ev: &[(f64, f64)]) -> String {
    ev.iter()
        .map(|(re, im)| match (*re == 0.0, *im == 0.0) {
            (_, true) => format!("{re:.6}"),
            (true, false) => format!("{im:.6}i"),
            _ => format!("{re:.6}{:+.6}i", im),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn text(
    system: &str,
    name: &str,
    coords: &[String],
    b: &Branch,
    exact: &[Option<WrittenValue>],
) -> String {
    let first = b.points.first().map_or(0.0, |p| p.value);
    let last = b.points.last().map_or(0.0, |p| p.value);
    let ending = if b.closed {
        "; it closes on itself".to_string()
    } else if let Some(v) = b.undefined {
        format!(
            "; it stops before {name} = {}, where a denominator of the equations vanishes",
            format_f64(v)
        )
    } else if let Some(v) = b.unresolved {
        format!(
            "; it stops at {name} = {}, where the eigenvalues are not resolved in floating point \
             (they change by as much however short the step): not proven complete",
            format_f64(v)
        )
    } else if !b.unlocated.is_empty() {
        format!(
            "; a change between {} could not be located: not proven complete",
            b.unlocated
                .iter()
                .map(|(a, c)| format!("{name} = {} and {}", format_f64(*a), format_f64(*c)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    } else if !b.complete {
        "; it did not reach the end of the range (the steps ran out, or the corrector failed)"
            .to_string()
    } else if b.points.len() > 1 && first == last {
        "; it turns back and leaves the range at its start".to_string()
    } else {
        String::new()
    };
    let mut out = format!(
        "system {system}: the branch of equilibria in {name} from {} to {} ({} points; \
         pseudo-arclength continuation){ending}\n",
        format_f64(first),
        format_f64(last),
        b.points.len(),
    );
    out.push_str(&format!(
        "  {name}  ({})  verdict  eigenvalues on the leaf\n",
        coords.join(", ")
    ));
    let n = b.points.len();
    let every = n.div_ceil(SHOWN).max(1);
    for (i, p) in b.points.iter().enumerate() {
        if i % every == 0 || i + 1 == n {
            out.push_str(&format!(
                "  {:.6}  ({})  {}  {}\n",
                p.value,
                point_text(&p.point),
                p.verdict.as_str(),
                eigen_text(&p.eigenvalues)
            ));
        }
    }
    if b.bifurcations.is_empty() && b.complete {
        out.push_str(&format!(
            "bifurcations: none found (a search: every change of the eigenvalues' counts and \
             of the second variation's inertia between its points located, no eigenvalue \
             moving in a step by more than a quarter of its distance to the others and to 0, \
             or {} of the largest spectral radius)\n",
            format_f64(lie::stability::RESOLUTION)
        ));
    } else if b.bifurcations.is_empty() {
        out.push_str("bifurcations: none located on the part followed\n");
    } else {
        out.push_str("bifurcations:\n");
        for (f, e) in b.bifurcations.iter().zip(exact) {
            let exactly = e.as_ref().map_or(String::new(), |e| {
                format!(" (exactly {}, a root of {})", e.text, e.factor_text)
            });
            out.push_str(&format!(
                "  {name} = {:.10}{exactly}: {} ({}) at ({})\n",
                f.value,
                f.kind.as_str(),
                f.kind.description(),
                point_text(&f.point)
            ));
        }
    }
    out
}

fn json(
    system: &str,
    name: &str,
    vary: Vary,
    b: &Branch,
    exact: &[Option<WrittenValue>],
) -> String {
    let doc = BranchDocument::of(system, name, matches!(vary, Vary::Parameter(_)), b, exact);
    format!("{}\n", crate::json::to_string(&doc))
}
