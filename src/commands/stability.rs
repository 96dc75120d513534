//! `lie stability`: the verdict on a point of a system, exactly where it can be.

use lie::render::json_string;
use lie::stability::{stability as analyse, Stability};
use lie::{Hamiltonian, Rational};

use crate::cli::CohomologyFormat;
use crate::commands::derive::{with_mass, Extras};
use crate::error::{invalid, CliError};
use crate::input::{exact_numbers, load, pick_systems};

/// Reads `NAME=VALUE` pairs exactly, in the order of `names`; every parameter must be given once.
pub fn exact_params(given: &[String], names: &[String]) -> Result<Vec<Rational>, CliError> {
    let mut pairs: Vec<(String, Rational)> = Vec::new();
    for p in given {
        let (n, v) = p
            .split_once('=')
            .ok_or_else(|| invalid(format!("--param `{p}`: write NAME=VALUE, like I1=1/3")))?;
        let n = n.trim().to_string();
        if !names.contains(&n) {
            return Err(invalid(format!(
                "`{n}` is not a parameter; the parameters are {}",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            )));
        }
        if pairs.iter().any(|(m, _)| *m == n) {
            return Err(invalid(format!(
                "--param {n} is given twice; give each parameter once"
            )));
        }
        let v = exact_numbers(&format!("--param {n}"), v)?.remove(0);
        pairs.push((n, v));
    }
    names
        .iter()
        .map(|n| {
            pairs
                .iter()
                .find(|(m, _)| m == n)
                .map(|(_, v)| v.clone())
                .ok_or_else(|| invalid(format!("give the parameter with --param {n}=VALUE")))
        })
        .collect()
}

fn number(x: f64) -> String {
    format!("{x:.6}")
}

/// Runs the sub-command.
pub fn stability(
    file: &str,
    system: &str,
    at: &str,
    params: &[String],
    extras: &Extras,
    degree: u32,
    format: CohomologyFormat,
) -> Result<String, CliError> {
    let model = load(file)?;
    let mut s = pick_systems(&model, Some(system))?.remove(0);
    if matches!(s.hamiltonian, Hamiltonian::Kinetic)
        || extras.mass.is_some()
        || extras.body.is_some()
    {
        with_mass(&mut s, extras)?;
    }
    let coords = s.tensor.coordinates().clone();
    let mu = exact_numbers("--at", at)?;
    if mu.len() != coords.dual.len() {
        return Err(invalid(format!(
            "--at has {} values but `{}` has {} coordinates ({})",
            mu.len(),
            s.name,
            coords.dual.len(),
            coords.dual.join(", ")
        )));
    }
    let p = exact_params(params, &coords.parameters)?;
    let casimirs = s
        .tensor
        .casimirs(degree)
        .map_err(|e| invalid(format!("in `{}`: {e}", s.name)))?;
    let eq = s.equations();
    let r = analyse(&s.tensor, &eq, &casimirs, &mu, &p).map_err(|e| invalid(e.to_string()))?;
    Ok(match format {
        CohomologyFormat::Text => text(&s.name, &coords, &casimirs, &mu, &r),
        CohomologyFormat::Json => json(&s.name, &mu, &r),
    })
}

fn list(v: &[Rational]) -> String {
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn eigen_text(ev: &[(f64, f64)]) -> String {
    let v: Vec<String> = ev
        .iter()
        .map(|(re, im)| match (*re == 0.0, *im == 0.0) {
            (_, true) => number(*re),
            (true, false) => format!("{}i", number(*im)),
            (false, false) => format!(
                "{} {} {}i",
                number(*re),
                if *im < 0.0 { "−" } else { "+" },
                number(im.abs())
            ),
        })
        .collect();
    v.join(", ")
}

fn text(
    name: &str,
    coords: &lie::Coordinates,
    casimirs: &[lie::Polynomial],
    mu: &[Rational],
    r: &Stability,
) -> String {
    let a = &r.analysis;
    let mut out = format!(
        "system {name} at ({}) = ({})\n",
        coords.dual.join(", "),
        list(mu)
    );
    if a.is_equilibrium() {
        out.push_str("  equilibrium: yes, the right-hand side vanishes exactly\n");
    } else {
        out.push_str(&format!(
            "  equilibrium: no, the right-hand side there is ({})\n",
            list(&a.residual)
        ));
    }
    out.push_str(&format!(
        "  leaf: dimension {} (the rank of Λ there)\n",
        a.leaf_dimension
    ));
    if a.is_equilibrium() {
        out.push_str(&format!(
            "  eigenvalues of the linearization on the leaf: {}\n",
            if r.eigenvalues.is_empty() {
                "none (a point leaf)".to_string()
            } else {
                eigen_text(&r.eigenvalues)
            }
        ));
        if let Some(ec) = &a.energy_casimir {
            let vars = lie::render::styled_vars(coords, lie::render::Style::Text);
            let show = |c: &lie::Polynomial| {
                lie::render::render_polynomial(c, lie::render::Style::Text, &vars)
            };
            match &ec.multipliers {
                Some(l) => {
                    let terms: Vec<String> = l
                        .iter()
                        .zip(casimirs)
                        .filter(|(x, _)| !x.is_zero())
                        .map(|(x, c)| format!("{x} for {}", show(c)))
                        .collect();
                    out.push_str(&format!(
                        "  energy–Casimir: ∇H + Σ λ_i ∇C_i = 0 with λ = {}; the second variation on the leaf is {}\n",
                        if terms.is_empty() { "0".to_string() } else { terms.join(", ") },
                        ec.second_variation.as_str()
                    ));
                }
                None => out.push_str(
                    "  energy–Casimir: no multipliers (∇H is not a combination of the Casimirs' gradients there); inconclusive\n",
                ),
            }
        }
    }
    out.push_str(&format!("verdict: {}\n", r.verdict.as_str()));
    out
}

fn json(name: &str, mu: &[Rational], r: &Stability) -> String {
    let a = &r.analysis;
    let strings = |v: &[Rational]| {
        let s: Vec<String> = v.iter().map(|x| json_string(&x.to_string())).collect();
        format!("[{}]", s.join(", "))
    };
    let ev: Vec<String> = r
        .eigenvalues
        .iter()
        .map(|(re, im)| format!("[{re}, {im}]"))
        .collect();
    let ec = match &a.energy_casimir {
        None => "null".to_string(),
        Some(e) => format!(
            "{{\"multipliers\": {}, \"second_variation\": {}}}",
            e.multipliers
                .as_ref()
                .map_or("null".to_string(), |m| strings(m)),
            json_string(e.second_variation.as_str())
        ),
    };
    format!(
        "{{\"format_version\": {}, \"system\": {}, \"point\": {}, \"equilibrium\": {}, \"residual\": {}, \"leaf_dimension\": {}, \"eigenvalues\": [{}], \"energy_casimir\": {ec}, \"verdict\": {}}}\n",
        crate::commands::derive::JSON_FORMAT_VERSION,
        json_string(name),
        strings(mu),
        a.is_equilibrium(),
        strings(&a.residual),
        a.leaf_dimension,
        ev.join(", "),
        json_string(r.verdict.as_str())
    )
}
