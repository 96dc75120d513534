//! Poincaré sections: the times and points where a run crosses a level set `g(μ) = 0`, each
//! located by a root finder on the integrator's own steps, not on the sample grid.
//!
//! The run is the adaptive Dormand–Prince method at the request's tolerances. Between two
//! accepted steps where `g` changes sign in the wanted direction, the crossing time is the root
//! of `s ↦ g(y(t_k + s))`, where `y(t_k + s)` is one Dormand–Prince step of length `s` from the
//! step's start (the method's own solution, accurate to its tolerance at every `s`: a continuous
//! extension of the order of the method). The root is bracketed and found by the Illinois variant
//! of regula falsi to 10⁻¹³ of the step.

use lie_core::Polynomial;

use super::run::{prepare, Prepared, Shared, Start};
use super::{SimError, Simulation};
use crate::integrate::{dopri_error, dopri_factor, dopri_step};

/// Which crossings of the level set are kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `g` increasing through 0.
    Up,
    /// `g` decreasing through 0.
    Down,
    /// Both.
    Both,
}

/// One crossing of the level set.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossing {
    /// The time.
    pub t: f64,
    /// The momentum there.
    pub point: Vec<f64>,
}

/// The most crossings a section keeps.
pub const MAX_CROSSINGS: usize = 1_000_000;

impl Simulation {
    /// The crossings of `g(μ) = 0` by the run from [`Simulation::mu0`] to
    /// [`Simulation::t_end`] in `direction` (`g` a polynomial in the layout of the tensor's
    /// coordinates: μ, the parameters at their values, ∂H/∂μ), integrated by the adaptive
    /// Dormand–Prince method at [`Simulation::tol`], with steps of at most [`Simulation::dt`].
    /// The momentum alone is integrated (no pose).
    pub fn section(&self, g: &Polynomial, direction: Direction) -> Result<Vec<Crossing>, SimError> {
        macro_rules! dispatch {
            ($($k:literal),*) => {
                match self.tensor.dim() {
                    $($k => section::<$k>(self, g, direction),)*
                    n => Err(SimError::Dimension { system: self.name.clone(), dimension: n }),
                }
            };
        }
        dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }
}

impl Simulation {
    /// [`Simulation::section`] from each of `starts` (one initial momentum each, in place of
    /// [`Simulation::mu0`]); with the crate's `parallel` feature, the runs share every core. In
    /// the order of `starts`.
    pub fn section_ensemble(
        &self,
        g: &Polynomial,
        direction: Direction,
        starts: &[Vec<f64>],
    ) -> Vec<Result<Vec<Crossing>, SimError>> {
        let starts: Vec<Start> = starts.iter().cloned().map(Start::from).collect();
        self.section_ensemble_of(g, direction, &starts)
    }

    /// [`Simulation::section_ensemble`] from starts that may give parameter values of their own
    /// (as [`Simulation::run_ensemble_of`] takes them).
    pub fn section_ensemble_of(
        &self,
        g: &Polynomial,
        direction: Direction,
        starts: &[Start],
    ) -> Vec<Result<Vec<Crossing>, SimError>> {
        macro_rules! dispatch {
            ($($k:literal),*) => {
                match self.tensor.dim() {
                    $($k => ensemble::<$k>(self, g, direction, starts),)*
                    n => starts
                        .iter()
                        .map(|_| Err(SimError::Dimension { system: self.name.clone(), dimension: n }))
                        .collect(),
                }
            };
        }
        dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }
}

/// The sections from each of `starts`, the system derived once and its field compiled once for
/// the starts without parameter values of their own.
fn ensemble<const N: usize>(
    o: &Simulation,
    g: &Polynomial,
    direction: Direction,
    starts: &[Start],
) -> Vec<Result<Vec<Crossing>, SimError>> {
    let shared = Shared::<N>::new(o, starts);
    let one = |start: &Start| {
        let (o, p) = shared.prepare(o, start)?;
        crossings(&o, p, g, direction)
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        starts.par_iter().map(one).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        starts.iter().map(one).collect()
    }
}

/// `g` at `mu` (the gradient and the parameters in the field's layout).
fn level<const N: usize>(p: &Prepared<N>, g: &Polynomial, mu: &[f64; N]) -> f64 {
    g.eval_f64(&p.field.layout_point(mu)).unwrap_or(f64::NAN)
}

fn section<const N: usize>(
    o: &Simulation,
    g: &Polynomial,
    direction: Direction,
) -> Result<Vec<Crossing>, SimError> {
    crossings(o, prepare::<N>(o)?, g, direction)
}

/// The crossings of the run of a prepared request.
fn crossings<const N: usize>(
    o: &Simulation,
    p: Prepared<N>,
    g: &Polynomial,
    direction: Direction,
) -> Result<Vec<Crossing>, SimError> {
    let (atol, rtol) = o.tol;
    let mut y = p.mu0;
    let (mut t, mut h) = (0.0f64, o.dt.min(1e-2));
    let mut gy = level(&p, g, &y);
    let mut out = Vec::new();
    let mut steps = 0usize;
    while t < o.t_end {
        if steps >= super::MAX_DOPRI_STEPS {
            return Err(SimError::Stiff {
                method: super::Method::Dopri,
                projected: steps as f64 * o.t_end / t.max(f64::MIN_POSITIVE),
                t_end: o.t_end,
                used: steps,
                t,
                h,
            });
        }
        steps += 1;
        let step = h.min(o.dt).min(o.t_end - t);
        let (y5, err) = dopri_step(&p.field, &y, step);
        let e = dopri_error(&y, &y5, &err, atol, rtol);
        let ok = e <= 1.0 && y5.iter().all(|v| v.is_finite());
        let factor = dopri_factor(e);
        if !ok {
            h = step * factor;
            if h < 1e-14 * t.abs().max(1.0) {
                return Err(SimError::NotFinite { t });
            }
            continue;
        }
        let g1 = level(&p, g, &y5);
        let wanted = match direction {
            Direction::Up => gy < 0.0 && g1 >= 0.0,
            Direction::Down => gy > 0.0 && g1 <= 0.0,
            Direction::Both => (gy < 0.0 && g1 >= 0.0) || (gy > 0.0 && g1 <= 0.0),
        };
        if wanted {
            let s = crate::numeric::illinois(
                |s| Some(level(&p, g, &dopri_step(&p.field, &y, s).0)),
                (0.0, gy),
                (step, g1),
                1e-13 * step,
            )
            .map_or(step, |(s, _)| s);
            let point = if s == step {
                y5
            } else {
                dopri_step(&p.field, &y, s).0
            };
            out.push(Crossing {
                t: t + s,
                point: point.to_vec(),
            });
            if out.len() > MAX_CROSSINGS {
                return Err(SimError::TooManyCrossings { t: t + s });
            }
        }
        t += step;
        y = y5;
        gy = g1;
        h = step * factor;
    }
    Ok(out)
}
