//! `lie stability`: the verdict on a point of a system, exactly where it can be.

use lie::stability::Stability;
use lie::{Hamiltonian, Rational};

use crate::cli::{CohomologyFormat, EquilibriaArgs, StabilityArgs};
use crate::commands::derive::{with_mass, Extras};
use crate::error::{invalid, CliError};
use crate::input::{exact_numbers, load, parse_body, pick_systems};

/// The relative rounding of a body's masses: 2⁻⁵⁰ (a few units in the last place of the closed
/// forms and conformal maps, computed in `f64`), plus the panel method's error estimate relative
/// to the largest mass where it gives one.
fn body_rounding(body: &str) -> Result<Rational, CliError> {
    Ok(lie::stability::mass_rounding(
        &parse_body(body)?.masses(1.0, 1.0)?,
    ))
}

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
    // Six significant digits in scientific notation at scales six decimals would hide or
    // flood (1e-30, 1.87e15); no "-0.000000" for a value that rounds to zero.
    if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e7) {
        return format!("{x:.6e}");
    }
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .bytes()
        .all(|b| b == b'0' || b == b'.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Runs `lie stability`.
pub fn stability(a: &StabilityArgs) -> Result<String, CliError> {
    let StabilityArgs {
        file,
        system,
        at,
        params,
        conserved,
        degree,
        format,
        ..
    } = a;
    let (degree, format) = (*degree, *format);
    let extras = &Extras {
        mass: a.mass.clone(),
        body: a.body.clone(),
        standalone: false,
    };
    let model = load(file)?;
    let mut s = pick_systems(&model, Some(system))?.remove(0);
    if matches!(s.hamiltonian, Hamiltonian::Kinetic)
        || extras.mass.is_some()
        || extras.body.is_some()
    {
        with_mass(&mut s, extras)?;
    }
    let coords = s.tensor.coordinates().clone();
    if crate::commands::conditions::is_symbolic(a, &coords.parameters) {
        if !conserved.is_empty() {
            eprintln!(
                "warning: --conserved applies to the energy–Casimir–momentum test at a point of \
                 numbers; the conditions at a point written in names do not use it"
            );
        }
        return crate::commands::conditions::conditions(a, &s);
    }
    if a.region.is_some() {
        return Err(invalid(
            "--region draws the stability condition at a point written in names, and this point              and its parameters are all numbers; leave the two names of the plane free, like              --at w,0,0 --region w=0..1,Gamma=0..2",
        ));
    }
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
    let casimirs = s.casimirs_at(&p, degree).map_err(invalid)?;
    let js = s.conserved(conserved, "--conserved").map_err(invalid)?;
    let eq = s.equations();
    let rounding = match &extras.body {
        Some(b) => Some(body_rounding(b)?),
        None => None,
    };
    let r = lie::stability::stability_within(
        &s.tensor,
        &eq,
        &casimirs,
        &js,
        &mu,
        &p,
        rounding.as_ref(),
    )
    .map_err(|e| match e {
        lie::stability::StabilityError::NotConserved { index, rate } => {
            invalid(s.not_conserved("--conserved", &conserved[index], &rate))
        }
        e => CliError::Stability(e),
    })?;
    let integrals: Vec<lie::Polynomial> = casimirs.iter().chain(&js).cloned().collect();
    Ok(match format {
        CohomologyFormat::Text => text(&s.name, &coords, &integrals, &mu, &r),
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
    integrals: &[lie::Polynomial],
    mu: &[Rational],
    r: &Stability,
) -> String {
    let a = &r.analysis;
    let mut out = format!(
        "system {name} at ({}) = ({})\n",
        coords.dual.join(", "),
        list(mu)
    );
    let tolerance = || {
        format!(
            "each |f_i| allowed 16ε·Σ|terms of f_i| = ({}), ε = {:.3e} the relative rounding of the data",
            a.residual_tolerance
                .iter()
                .map(|t| number(t.to_f64()))
                .collect::<Vec<_>>()
                .join(", "),
            a.rounding.as_ref().map_or(0.0, Rational::to_f64)
        )
    };
    let residual = || {
        a.residual
            .iter()
            .map(|x| number(x.to_f64()))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if a.is_exact_equilibrium() {
        out.push_str("  equilibrium: yes, the right-hand side vanishes exactly\n");
    } else if a.is_equilibrium() {
        out.push_str(&format!(
            "  equilibrium: yes, within the rounding of the data: the right-hand side there is ({}); {}\n",
            residual(),
            tolerance()
        ));
    } else if a.rounding.is_some() {
        out.push_str(&format!(
            "  equilibrium: no, the right-hand side there is ({}); {}\n",
            residual(),
            tolerance()
        ));
    } else {
        out.push_str(&format!(
            "  equilibrium: no, the right-hand side there is ({})\n",
            list(&a.residual)
        ));
    }
    out.push_str(&format!(
        "  leaf: dimension {} (the rank of Λ there; the generic rank is {})\n",
        a.leaf_dimension, a.generic_rank
    ));
    if a.is_singular() {
        out.push_str("  singular: yes, the leaf is smaller than the generic one, so the linearization and the energy–Casimir test are taken in all of g*\n");
    }
    if let Some(sp) = &a.spectrum {
        let place = if sp.in_dual { "in g*" } else { "on the leaf" };
        out.push_str(&format!(
            "  characteristic polynomial {place} (exact): {}\n",
            sp.characteristic.display_in("lambda")
        ));
        out.push_str(&format!(
            "  eigenvalues {place}: {}{}\n",
            if r.beyond_f64 {
                "beyond the range of floating point, not listed (the verdict is exact)".to_string()
            } else if r.eigenvalues.is_empty() {
                "none (a point leaf)".to_string()
            } else {
                eigen_text(&r.eigenvalues)
            },
            if sp.semisimple || r.eigenvalues.is_empty() {
                ""
            } else {
                " (not semisimple)"
            }
        ));
    }
    if let Some(ec) = &a.energy_casimir {
        let vars = lie::render::styled_vars(coords, lie::render::Style::Text);
        let show = |c: &lie::Polynomial| {
            lie::render::render_polynomial(c, lie::render::Style::Text, &vars)
        };
        match &ec.multipliers {
            Some(l) => {
                let terms: Vec<String> = l
                    .iter()
                    .zip(integrals)
                    .filter(|(x, _)| !x.is_zero())
                    .map(|(x, c)| format!("{x} for {}", show(c)))
                    .collect();
                out.push_str(&format!(
                    "  energy–Casimir: {} = 0 with λ = {}{}; the second variation on a space of dimension {} is {}\n",
                    if ec.energy_squared { "Σ λ_i ∇C_i (H entering as (H − H₀)²)" } else { "∇H + Σ λ_i ∇C_i" },
                    if terms.is_empty() { "0".to_string() } else { terms.join(", ") },
                    if ec.free > 0 { format!(" (from a family with {} free multiplier{})", ec.free, if ec.free == 1 { "" } else { "s" }) } else { String::new() },
                    ec.space_dimension,
                    ec.second_variation.as_str()
                ));
            }
            None if integrals.is_empty() => out.push_str(
                "  energy–Casimir: no Casimirs up to the degree searched (--degree) and no --conserved quantity, so no multipliers; inconclusive\n",
            ),
            None => out.push_str(
                "  energy–Casimir: no multipliers (∇H is not a combination of the gradients of the Casimirs and conserved quantities there); inconclusive\n",
            ),
        }
    }
    if let Some(h) = &a.higher_order {
        out.push_str(&format!(
            "  higher order: H on the leaf reduced to the kernel of the second variation {}\n",
            match h.extremum {
                lie::stability::Extremum::Undecided =>
                    format!("vanishes to order {}; undecided", h.order),
                e => format!(
                    "begins at order {}: {}",
                    h.order,
                    match e {
                        lie::stability::Extremum::Minimum => "a strict minimum",
                        lie::stability::Extremum::Maximum => "a strict maximum",
                        _ => "not an extremum",
                    }
                ),
            }
        ));
    }
    out.push_str(&format!("  reason: {}\n", a.reason));
    out.push_str(&format!("verdict: {}\n", r.verdict.as_str()));
    out
}

/// `lie stability --format json`.
fn json(name: &str, mu: &[Rational], r: &Stability) -> String {
    let doc = lie::documents::StabilityDocument::of(name, mu, r);
    format!("{}\n", crate::json::to_string(&doc))
}

/// What `lie equilibria` found on a leaf: the points, the lines, the leaf's Casimirs and
/// values, and whether every point was verified exactly.
struct FoundOnLeaf<'a> {
    on: &'a lie::stability::OnLeaf,
    gens: &'a [lie::Polynomial],
}

/// `lie equilibria`'s text.
fn equilibria_text(name: &str, coords: &lie::Coordinates, f: &FoundOnLeaf) -> String {
    use lie::stability::Found;
    let (found, families, gens) = (&f.on.found.points, &f.on.found.families, f.gens);
    let (levels, exact) = (&f.on.levels, f.on.exact);
    let s_name = name;
    let vars = lie::render::styled_vars(coords, lie::render::Style::Text);
    let show =
        |c: &lie::Polynomial| lie::render::render_polynomial(c, lie::render::Style::Text, &vars);
    let leaf: Vec<String> = gens
        .iter()
        .zip(levels)
        .map(|(c, l)| format!("{} = {l}", show(c)))
        .collect();
    let mut out = format!(
        "system {}, on the leaf {}: {} equilibri{}{} found ({})\n",
        s_name,
        if leaf.is_empty() {
            "(no Casimirs)".to_string()
        } else {
            leaf.join(", ")
        },
        found.len(),
        if found.len() == 1 { "um" } else { "a" },
        match families.len() {
            0 => String::new(),
            1 => " and 1 family of equilibria".to_string(),
            k => format!(" and {k} families of equilibria"),
        },
        if found.is_empty() && families.is_empty() {
            "the search found none"
        } else if exact {
            "each verified exactly"
        } else {
            "some only numerically"
        }
    );
    for f in found {
        match f {
            Found::Exact(mu, r) => out.push_str(&format!(
                "  ({}) = ({}): {}; eigenvalues {} {}; second variation {}\n",
                coords.dual.join(", "),
                list(mu),
                r.verdict.as_str(),
                if r.analysis.is_singular() { "in g* (a singular point)" } else { "on the leaf" },
                if r.eigenvalues.is_empty() { "none".to_string() } else { eigen_text(&r.eigenvalues) },
                r.analysis
                    .energy_casimir
                    .as_ref()
                    .map_or("—", |e| e.second_variation.as_str())
            )),
            Found::Numeric(mu, r) => out.push_str(&format!(
                "  ({}) ≈ ({}) (numerically, residual {:.1e}): {}; eigenvalues on the leaf {}; second variation {}\n",
                coords.dual.join(", "),
                mu.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", "),
                r.residual,
                r.verdict.as_str(),
                eigen_text(&r.eigenvalues),
                r.second_variation.as_str()
            )),
        }
    }
    for f in families {
        let what = match f.tangents.len() {
            1 => "a line".to_string(),
            2 => "a plane".to_string(),
            k => format!("a {k}-dimensional family"),
        };
        let span = if f.tangents.len() == 1 {
            format!("t·({})", list(&f.tangents[0]))
        } else {
            f.tangents
                .iter()
                .enumerate()
                .map(|(i, d)| format!("t{}·({})", i + 1, list(d)))
                .collect::<Vec<_>>()
                .join(" + ")
        };
        out.push_str(&format!(
            "  {what} of equilibria, verified exactly: ({}) = ({}) + {span}; at that point: {} ({})\n",
            coords.dual.join(", "),
            list(&f.point),
            f.stability.verdict.as_str(),
            f.stability.analysis.reason
        ));
    }
    out.push_str("(Newton's method from 64 starts, and Gauss–Newton on the equations from 64 more: what they converged to, not a proof that there are no others)\n");
    out
}

/// `lie equilibria`'s JSON document.
fn equilibria_json(name: &str, coords: &lie::Coordinates, f: &FoundOnLeaf) -> String {
    let doc = lie::documents::EquilibriaDocument::of(name, coords, f.gens, f.on);
    format!("{}\n", crate::json::to_string(&doc))
}

/// Runs `lie equilibria`.
pub fn equilibria(a: &EquilibriaArgs) -> Result<String, CliError> {
    let EquilibriaArgs {
        file,
        system,
        params,
        degree,
        format,
        ..
    } = a;
    let (at, casimir) = (a.at.as_deref(), a.casimir.as_deref());
    let (degree, format) = (*degree, *format);
    let extras = &Extras {
        mass: a.mass.clone(),
        body: a.body.clone(),
        standalone: false,
    };
    let model = load(file)?;
    let mut s = pick_systems(&model, Some(system))?.remove(0);
    if matches!(s.hamiltonian, Hamiltonian::Kinetic)
        || extras.mass.is_some()
        || extras.body.is_some()
    {
        with_mass(&mut s, extras)?;
    }
    let coords = s.tensor.coordinates().clone();
    let p = exact_params(params, &coords.parameters)?;
    let all = s.casimirs_at(&p, degree).map_err(invalid)?;
    let gens = lie::casimir_generators(&all, &coords, degree);
    let n = coords.dual.len();
    let (leaf, at_point);
    match (at, casimir) {
        (Some(at), _) => {
            at_point = exact_numbers("--at", at)?;
            if at_point.len() != n {
                return Err(invalid(format!(
                    "--at has {} values but `{}` has {n} coordinates ({})",
                    at_point.len(),
                    s.name,
                    coords.dual.join(", ")
                )));
            }
            leaf = lie::stability::Leaf::Through(&at_point);
        }
        (None, Some(c)) => {
            at_point = exact_numbers("--casimir", c)?;
            if at_point.len() != gens.len() {
                return Err(invalid(format!(
                    "--casimir has {} values but `{}` has {} generating Casimir{} of degree ≤ {degree} (see lie casimirs)",
                    at_point.len(),
                    s.name,
                    gens.len(),
                    if gens.len() == 1 { "" } else { "s" }
                )));
            }
            leaf = lie::stability::Leaf::Levels(&at_point);
        }
        (None, None) => return Err(invalid("give the leaf with --at or --casimir")),
    };
    let eq = s.equations();
    let on = lie::stability::equilibria_on_leaf(&s.tensor, &eq, &all, &gens, leaf, &p)?;
    let found = FoundOnLeaf {
        on: &on,
        gens: &gens,
    };
    Ok(match format {
        CohomologyFormat::Text => equilibria_text(&s.name, &coords, &found),
        CohomologyFormat::Json => equilibria_json(&s.name, &coords, &found),
    })
}
