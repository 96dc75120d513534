//! The phase portrait on a leaf (`lie plot --portrait`): for a three-dimensional system with one
//! generating Casimir, the leaf through the initial point (drawn as points of it), trajectories
//! on it — the level curves of H on the leaf — and its equilibria marked by their verdict.

use lie::dynamics::simulate::leaf::Leaf;
use lie::field::CompiledField;
use lie::stability::{equilibria_on_level, Found};
use lie::{Hamiltonian, Rational};

use crate::cli::SimArgs;
use crate::commands::derive::{with_mass, Extras};
use crate::commands::stability::exact_params;
use crate::error::{invalid, CliError};
use crate::input::{exact_numbers, load, pick_systems};

/// What the portrait figure draws.
#[derive(Clone, Debug)]
pub struct Portrait {
    /// The title: the system, the leaf and its value.
    pub title: String,
    /// The three coordinate names.
    pub names: [String; 3],
    /// Points of the leaf.
    pub cloud: Vec<[f64; 3]>,
    /// Trajectories on the leaf; the first is the run's own.
    pub curves: Vec<Vec<[f64; 3]>>,
    /// The equilibria and their verdicts.
    pub equilibria: Vec<([f64; 3], String)>,
    /// The box drawn, per coordinate.
    pub bounds: [(f64, f64); 3],
}

/// How many points of the leaf and how many trajectories are drawn.
const CLOUD: usize = 4000;
const CURVES: usize = 14;

/// Computes the portrait of the leaf through `--mu0`, the trajectories run to `--t-end` with
/// step `--dt` (RK4).
pub fn portrait(a: &SimArgs) -> Result<Portrait, CliError> {
    let model = load(&a.file)?;
    let mut s = pick_systems(&model, Some(&a.system))?.remove(0);
    if matches!(s.hamiltonian, Hamiltonian::Kinetic) {
        with_mass(
            &mut s,
            &Extras {
                mass: a.mass.clone(),
                body: a.body.clone(),
                standalone: false,
            },
        )?;
    }
    let params = exact_params(&a.params, &s.tensor.coordinates().parameters)?;
    let mu0 = exact_numbers("--mu0", a.mu0.as_deref().unwrap_or_default())?;
    portrait_of(&s, &params, &mu0, a.t_end, a.dt)
}

/// The portrait of the leaf through `mu0` of a system with a polynomial Hamiltonian, with exact
/// parameter values, the trajectories run to `t_end` with step `dt` (RK4).
pub fn portrait_of(
    s: &lie::spec_file::SystemModel,
    params: &[Rational],
    mu0: &[Rational],
    t_end: f64,
    dt: f64,
) -> Result<Portrait, CliError> {
    let coords = s.tensor.coordinates().clone();
    if matches!(s.hamiltonian, Hamiltonian::Kinetic) {
        return Err(invalid(format!(
            "`{}` has a kinetic Hamiltonian: give its mass matrix (--mass or --body)",
            s.name
        )));
    }
    if coords.dual.len() != 3 {
        return Err(invalid(format!(
            "the portrait draws a leaf of a three-dimensional system; `{}` has dimension {}",
            s.name,
            coords.dual.len()
        )));
    }
    if mu0.len() != 3 {
        return Err(invalid(format!(
            "--mu0 has {} values; `{}` has 3 coordinates",
            mu0.len(),
            s.name
        )));
    }
    if params.len() != coords.parameters.len() {
        return Err(invalid(format!(
            "{} parameter values for the {} parameters of `{}`",
            params.len(),
            coords.parameters.len(),
            s.name
        )));
    }
    let all = s.casimirs_at(params, 2).map_err(invalid)?;
    let gens = lie::casimir_generators(&all, &coords, 2);
    let [cas] = gens.as_slice() else {
        return Err(invalid(format!(
            "the portrait needs one Casimir of degree ≤ 2 whose levels are the leaves; `{}` has {}",
            s.name,
            gens.len()
        )));
    };
    let len = 3 + coords.parameters.len() + coords.gradient.len();
    let layout = |mu: &[Rational]| {
        let mut v = mu.to_vec();
        v.extend_from_slice(params);
        v.resize(len, Rational::ZERO);
        v
    };
    let level = cas
        .eval(&layout(mu0))
        .ok_or_else(|| invalid("a parameter in a denominator is 0"))?;
    let eq = s.equations();
    let pf: Vec<f64> = params.iter().map(Rational::to_f64).collect();
    let m0: [f64; 3] = std::array::from_fn(|i| mu0[i].to_f64());
    let (a_dt, a_t_end) = (dt, t_end);
    let scale = m0.iter().map(|x| x.abs()).fold(1e-3, f64::max);
    let found = equilibria_on_level(
        &s.tensor,
        &eq,
        &gens,
        &[level.to_f64()],
        Some(std::slice::from_ref(&level)),
        params,
        scale,
    )?;
    let equilibria: Vec<([f64; 3], String)> = found
        .iter()
        .map(|f| match f {
            Found::Exact(mu, r) => (
                std::array::from_fn(|i| mu[i].to_f64()),
                r.verdict.as_str().to_string(),
            ),
            Found::Numeric(mu, r) => ([mu[0], mu[1], mu[2]], r.verdict.as_str().to_string()),
        })
        .collect();
    // The box: the initial point and the equilibria, padded.
    let mut bounds = [(0.0f64, 0.0f64); 3];
    for (k, b) in bounds.iter_mut().enumerate() {
        let vals = std::iter::once(m0[k]).chain(equilibria.iter().map(|e| e.0[k]));
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
        let pad = (0.3 * (hi - lo)).max(0.5 * scale);
        *b = (lo - pad, hi + pad);
    }
    let leaf = Leaf {
        casimir: cas,
        level: level.to_f64(),
        coordinates: &coords,
        params: &pf,
        bounds,
    };
    let cloud = leaf.sample(CLOUD);
    let field = CompiledField::<3>::new(&eq, &pf, None)?;
    if !(a_dt.is_finite() && a_dt > 0.0 && a_t_end.is_finite() && a_t_end > 0.0) {
        return Err(invalid("--dt and --t-end must be positive numbers"));
    }
    let steps = ((a_t_end / a_dt).ceil() as usize).min(200_000);
    let run = |start: [f64; 3]| leaf.motion(&field, start, a_dt, steps);
    let mut curves = vec![run(m0)];
    let stride = (cloud.len() / CURVES).max(1);
    for seed in cloud.iter().step_by(stride).take(CURVES) {
        curves.push(run(*seed));
    }
    let vars = lie::render::styled_vars(&coords, lie::render::Style::Text);
    let shown = lie::render::render_polynomial(cas, lie::render::Style::Text, &vars);
    Ok(Portrait {
        title: {
            let exact = level.to_string();
            let value = if exact.len() <= 12 {
                format!("= {exact}")
            } else {
                format!("≈ {:.6}", level.to_f64())
            };
            let ps: Vec<String> = coords
                .parameters
                .iter()
                .zip(params)
                .map(|(n, v)| {
                    format!(
                        "{} = {v}",
                        lie::render::display_name(n, lie::render::Style::Text)
                    )
                })
                .collect();
            let at = if ps.is_empty() {
                String::new()
            } else {
                format!(" ({})", ps.join(", "))
            };
            format!(
                "{}: the leaf {shown} {value}{at}, motions on it, its equilibria",
                s.name
            )
        },
        names: std::array::from_fn(|i| {
            lie::render::display_name(&coords.dual[i], lie::render::Style::Text)
        }),
        cloud,
        curves,
        equilibria,
        bounds,
    })
}
