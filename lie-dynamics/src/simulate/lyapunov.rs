//! The largest Lyapunov exponent by Benettin's method: the motion and one tangent vector,
//! `v̇ = J(μ) v` with the exact Jacobian `J` of the compiled equations, integrated together; every
//! interval τ the vector's growth is logged and the vector set back to length 1. The estimate at
//! `t_k = k τ` is `(1/t_k) Σ ln ‖v(t_j)‖`; its values along the run are its convergence.

use super::run::{dopri_options, prepare, steps, Prepared, DOPRI_SLICE};
use super::{Method, SimError, Simulation, MAX_DOPRI_STEPS};
use crate::field::CompiledField;
use crate::integrate::{dopri_until, rk4_step};
use crate::VectorField;

/// The estimate of the largest Lyapunov exponent of a run, with its convergence.
#[derive(Clone, Debug, PartialEq)]
pub struct Lyapunov {
    /// The renormalization interval τ.
    pub interval: f64,
    /// The times of the renormalizations, `τ, 2τ, …, t_end`.
    pub times: Vec<f64>,
    /// The estimate at each of them.
    pub estimates: Vec<f64>,
    /// The momentum at the end.
    pub end: Vec<f64>,
}

impl Lyapunov {
    /// The final estimate (at `t_end`).
    pub fn exponent(&self) -> f64 {
        self.estimates.last().copied().unwrap_or(f64::NAN)
    }

    /// The least and the greatest estimate over the second half of the run, `t ≥ t_end / 2`: how
    /// far the estimate has settled.
    pub fn spread(&self) -> (f64, f64) {
        let half = self.times.last().copied().unwrap_or(0.0) / 2.0;
        self.times
            .iter()
            .zip(&self.estimates)
            .filter(|(t, _)| **t >= half)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, e)| {
                (lo.min(*e), hi.max(*e))
            })
    }
}

/// The most renormalizations a run keeps.
pub const MAX_INTERVALS: usize = 1_000_000;

impl Simulation {
    /// The largest Lyapunov exponent of the run from [`Simulation::mu0`] to
    /// [`Simulation::t_end`] by Benettin's method, renormalizing every `interval`. The tangent
    /// equation uses the exact Jacobian of the equations. The method is [`Method::Rk4`] (steps of
    /// [`Simulation::dt`], made to divide the interval), [`Method::Dopri`] or [`Method::Dop853`]
    /// (at [`Simulation::tol`], both vectors in the error); the implicit methods need the
    /// second derivatives of the field and are refused. The momentum alone is integrated (no
    /// pose). The first tangent vector is a fixed one of length 1 (the same on every call).
    pub fn lyapunov(&self, interval: f64) -> Result<Lyapunov, SimError> {
        if !matches!(self.method, Method::Rk4 | Method::Dopri | Method::Dop853) {
            return Err(SimError::TangentMethod {
                method: self.method,
            });
        }
        if !(interval.is_finite() && interval > 0.0) {
            return Err(SimError::Interval { interval });
        }
        // No sample is kept: the checks of the request without the limit on output rows.
        let o = &Simulation {
            every: usize::MAX,
            ..self.clone()
        };
        let count = (self.t_end / interval).ceil();
        if count > MAX_INTERVALS as f64 {
            return Err(SimError::TooManyIntervals {
                count,
                least: self.t_end / MAX_INTERVALS as f64,
            });
        }
        steps(o)?;
        if o.t_end <= 0.0 {
            return Err(SimError::NoTime { t_end: o.t_end });
        }
        macro_rules! dispatch {
            ($(($k:literal, $m:literal)),*) => {
                match self.tensor.dim() {
                    $($k => benettin::<$k, $m>(o, prepare::<$k>(o)?, interval),)*
                    n => Err(SimError::Dimension { system: o.name.clone(), dimension: n }),
                }
            };
        }
        dispatch!(
            (1, 2),
            (2, 4),
            (3, 6),
            (4, 8),
            (5, 10),
            (6, 12),
            (7, 14),
            (8, 16),
            (9, 18),
            (10, 20),
            (11, 22),
            (12, 24)
        )
    }
}

/// The motion and a tangent vector, `(μ, v)` with `μ̇ = f(μ)`, `v̇ = J(μ) v`; `M = 2N`.
struct Tangent<'a, const N: usize, const M: usize>(&'a CompiledField<N>);

impl<const N: usize, const M: usize> VectorField<M> for Tangent<'_, N, M> {
    fn rhs(&self, y: &[f64; M]) -> [f64; M] {
        let mu: [f64; N] = std::array::from_fn(|i| y[i]);
        let f = self.0.rhs(&mu);
        let j = self.0.jacobian(&mu);
        std::array::from_fn(|i| {
            if i < N {
                f[i]
            } else {
                (0..N).map(|k| j[i - N][k] * y[N + k]).sum()
            }
        })
    }

    /// The block-diagonal part `diag(J, J)`, without the block `∂(J v)/∂μ`: only the explicit
    /// methods integrate this field, and they never call it.
    fn jacobian(&self, y: &[f64; M]) -> [[f64; M]; M] {
        let mu: [f64; N] = std::array::from_fn(|i| y[i]);
        let j = self.0.jacobian(&mu);
        std::array::from_fn(|r| {
            std::array::from_fn(|c| if r / N == c / N { j[r % N][c % N] } else { 0.0 })
        })
    }
}

/// The first tangent vector: fixed pseudo-random components (a linear congruential sequence),
/// length 1, so that it lies along no coordinate axis or symmetry direction by accident.
fn first_vector<const N: usize>() -> [f64; N] {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let v: [f64; N] = std::array::from_fn(|_| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    });
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.map(|x| x / norm)
}

fn benettin<const N: usize, const M: usize>(
    o: &Simulation,
    p: Prepared<N>,
    interval: f64,
) -> Result<Lyapunov, SimError> {
    debug_assert_eq!(M, 2 * N, "the tangent system has twice the dimension");
    let field = Tangent::<N, M>(&p.field);
    let v0 = first_vector::<N>();
    let mut y: [f64; M] = std::array::from_fn(|i| if i < N { p.mu0[i] } else { v0[i - N] });
    let count = ((o.t_end / interval).ceil() as usize).max(1);
    let (mut times, mut estimates) = (Vec::with_capacity(count), Vec::with_capacity(count));
    let mut opts = dopri_options(o, o.dt.min(interval));
    let (mut t, mut logs, mut used) = (0.0f64, 0.0f64, 0usize);
    for k in 1..=count {
        let target = if k == count {
            o.t_end
        } else {
            k as f64 * interval
        };
        if target <= t {
            break;
        }
        if o.method == Method::Rk4 {
            let n = ((target - t) / o.dt).ceil().max(1.0) as usize;
            let h = (target - t) / n as f64;
            for _ in 0..n {
                y = rk4_step(&field, &y, h);
            }
        } else {
            // In slices of the step budget, the pace judged after each (as `lie simulate`
            // does): a run that would pass the budget is refused at once.
            let mut at = t;
            loop {
                opts.max_steps = DOPRI_SLICE.min(MAX_DOPRI_STEPS - used);
                let run =
                    dopri_until(&field, &y, at, &[target], &opts).map_err(SimError::Adaptive)?;
                used += run.result.accepted + run.result.rejected;
                opts.h_init = run.result.h_next;
                (y, at) = (run.y, run.t);
                if !run.result.states.is_empty() {
                    break;
                }
                let projected = used as f64 * o.t_end / at.max(f64::MIN_POSITIVE);
                if used >= MAX_DOPRI_STEPS || projected > MAX_DOPRI_STEPS as f64 {
                    return Err(SimError::TangentStiff {
                        method: o.method,
                        projected,
                        t_end: o.t_end,
                        t: at,
                    });
                }
            }
            let projected = used as f64 * o.t_end / target;
            if k < count && projected > MAX_DOPRI_STEPS as f64 {
                return Err(SimError::TangentStiff {
                    method: o.method,
                    projected,
                    t_end: o.t_end,
                    t: target,
                });
            }
        }
        if y[..N].iter().any(|x| !x.is_finite()) {
            return Err(SimError::NotFinite { t: target });
        }
        let norm = y[N..].iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(SimError::TangentGrowth {
                t: target,
                interval,
            });
        }
        for x in &mut y[N..] {
            *x /= norm;
        }
        logs += norm.ln();
        t = target;
        times.push(t);
        estimates.push(logs / t);
    }
    Ok(Lyapunov {
        interval,
        times,
        estimates,
        end: y[..N].to_vec(),
    })
}
