//! The checked request, the watch on H and the Casimirs, and the integration loop every system
//! shares.

use std::ops::ControlFlow;

use lie_core::{casimir_generators, Hamiltonian, Polynomial};

use super::{
    on_se2, Mass, Method, Sample, SimError, Simulation, Sink, StartCause, Trajectory, Warning,
    MAX_DOPRI_STEPS, MAX_DRIFT, MAX_ROWS, WARN_DRIFT,
};
use crate::field::CompiledField;
use crate::integrate::{dopri_until, midpoint_step, rk4_step, DopriOptions, Pair};
use crate::VectorField;

/// The steps the adaptive method takes between two judgements of its pace.
pub(super) const DOPRI_SLICE: usize = 20_000;

/// The checked request: the compiled field, the initial state, the Casimirs and the layout.
#[derive(Clone)]
pub(super) struct Prepared<const N: usize> {
    pub(super) field: CompiledField<N>,
    pub(super) mu0: [f64; N],
    pub(super) mass: Option<[[f64; N]; N]>,
    pub(super) casimirs: Vec<Polynomial>,
    pub(super) casimir_names: Vec<String>,
    pub(super) params: Vec<f64>,
    pub(super) steps: usize,
}

impl<const N: usize> Prepared<N> {
    /// The layout of the run's trajectory, with no samples.
    pub(super) fn layout(&self, o: &Simulation, has_pose: bool, has_pose3: bool) -> Trajectory {
        Trajectory {
            coordinates: o.tensor.coordinates().dual.clone(),
            has_pose,
            has_pose3,
            casimir_count: self.casimirs.len(),
            casimir_names: self.casimir_names.clone(),
            samples: Vec::new(),
        }
    }

    /// The values of the Casimirs at `mu`.
    pub(super) fn casimir_values(&self, mu: &[f64; N]) -> Vec<f64> {
        let x = self.field.layout_point(mu);
        self.casimirs
            .iter()
            .map(|c| c.eval_f64(&x).unwrap_or(f64::NAN))
            .collect()
    }

    /// The sample of the momentum `mu` at `t`, without a pose.
    pub(super) fn sample(&self, t: f64, mu: &[f64; N]) -> Sample {
        Sample {
            t,
            mu: mu.to_vec(),
            pose: None,
            energy: self.field.energy(mu),
            casimirs: self.casimir_values(mu),
            spatial_momentum: None,
            pose3: None,
        }
    }
}

/// The time and size checks of a request; the number of steps.
pub(super) fn steps(o: &Simulation) -> Result<usize, SimError> {
    if !(o.dt.is_finite() && o.dt > 0.0) {
        return Err(SimError::Step { dt: o.dt });
    }
    if !(o.t_end.is_finite() && o.t_end >= 0.0) {
        return Err(SimError::End { t_end: o.t_end });
    }
    let n = o.tensor.dim();
    let coords = o.tensor.coordinates();
    if o.mu0.len() != n {
        return Err(SimError::InitialLength {
            given: o.mu0.len(),
            system: o.name.clone(),
            coordinates: coords.dual.clone(),
        });
    }
    if let Some(k) = o.mu0.iter().position(|x| !x.is_finite()) {
        return Err(SimError::InitialNotFinite {
            coordinate: coords.dual[k].clone(),
        });
    }
    let steps = (o.t_end / o.dt).ceil();
    if steps > 1e9 {
        return Err(SimError::TooManySteps { steps });
    }
    Ok(steps as usize)
}

/// The rows a run of `steps` steps keeps (every `o.every`-th, and the start) within `limit`, when
/// there is one (a sink that collects them has [`MAX_ROWS`]).
pub(super) fn rows(o: &Simulation, steps: usize, limit: Option<usize>) -> Result<(), SimError> {
    let Some(limit) = limit else {
        return Ok(());
    };
    let steps = steps as f64;
    let rows = (steps / o.every.max(1) as f64).ceil() + 1.0;
    if rows > limit as f64 {
        return Err(SimError::TooManyRows {
            rows,
            limit,
            every: (steps / limit as f64).ceil() as u64 + 1,
        });
    }
    Ok(())
}

/// The parameters' values in the system's order, each given once.
fn parameters(o: &Simulation) -> Result<Vec<f64>, SimError> {
    let names = &o.tensor.coordinates().parameters;
    for (k, (name, _)) in o.params.iter().enumerate() {
        if !names.contains(name) {
            return Err(SimError::UnknownParameter {
                name: name.clone(),
                system: o.name.clone(),
                parameters: names.clone(),
            });
        }
        if o.params[..k].iter().any(|(n, _)| n == name) {
            return Err(SimError::ParameterTwice { name: name.clone() });
        }
    }
    let params: Vec<f64> = names
        .iter()
        .map(|p| {
            o.params
                .iter()
                .find(|(n, _)| n == p)
                .map(|(_, v)| *v)
                .ok_or_else(|| SimError::MissingParameter { name: p.clone() })
        })
        .collect::<Result<_, _>>()?;
    if let Some(k) = params.iter().position(|x| !x.is_finite()) {
        return Err(SimError::ParameterNotFinite {
            name: names[k].clone(),
        });
    }
    Ok(params)
}

/// The mass matrix of a kinetic Hamiltonian, `None` for a polynomial one.
fn mass<const N: usize>(o: &Simulation) -> Result<Option<[[f64; N]; N]>, SimError> {
    let kinetic = matches!(o.hamiltonian, Hamiltonian::Kinetic);
    match (&o.mass, kinetic) {
        (Mass::None, true) => Err(SimError::NeedsMass),
        (Mass::None, false) => Ok(None),
        (_, false) => Err(SimError::MassWithoutKinetic {
            system: o.name.clone(),
        }),
        (Mass::Values(v), true) if v.len() == N => Ok(Some(std::array::from_fn(|i| {
            std::array::from_fn(|k| if i == k { v[i] } else { 0.0 })
        }))),
        (Mass::Values(v), true) if v.len() == N * N => Ok(Some(std::array::from_fn(|i| {
            std::array::from_fn(|k| v[i * N + k])
        }))),
        (Mass::Values(v), true) => Err(SimError::MassLength {
            given: v.len(),
            dimension: N,
        }),
        (Mass::Body(m), true) => {
            if N != 3 || !on_se2(&o.tensor) || m.len() != 9 {
                return Err(SimError::BodyNotPlanar);
            }
            if m.iter().any(|x| !x.is_finite()) {
                return Err(SimError::BodyNotFinite);
            }
            Ok(Some(std::array::from_fn(|i| {
                std::array::from_fn(|k| m[i * 3 + k])
            })))
        }
    }
}

/// What a request's system gives before any value: its equations and its Casimirs' generators
/// (searched on the tensor with the parameters as symbols), with their names.
pub(super) struct Derived {
    eq: lie_core::Equations,
    casimirs: Vec<Polynomial>,
    casimir_names: Vec<String>,
}

/// Derives the equations of `o`'s system and finds its Casimirs.
pub(super) fn derive(o: &Simulation) -> Derived {
    let eq = lie_core::Equations::derive(&o.tensor, &o.hamiltonian);
    // The degree counts the parameters of Λ: a family's quadratic Casimirs (`eps*m1^2 + m2^2`)
    // are of degree 2 plus their parameters'.
    let extra = o.tensor.family().map_or(0, |f| f.parameters().len() as u32);
    let all: Vec<Polynomial> = o.tensor.casimirs(2 + extra).unwrap_or_default();
    // The generators only (no products of lower ones), named by their place in `lie casimirs`.
    let casimirs = casimir_generators(&all, o.tensor.coordinates(), 2 + extra);
    let casimir_names = casimirs
        .iter()
        .map(|g| {
            all.iter()
                .position(|c| c == g)
                .map_or_else(|| "C?".to_string(), |i| format!("C{}", i + 1))
        })
        .collect();
    Derived {
        eq,
        casimirs,
        casimir_names,
    }
}

/// Checks the request and compiles its field.
pub(super) fn prepare<const N: usize>(o: &Simulation) -> Result<Prepared<N>, SimError> {
    steps(o)?;
    prepare_derived(o, &derive(o))
}

/// Checks the request (its values: the start, the parameters, the mass) and compiles the field
/// of the system `derived` from it.
pub(super) fn prepare_derived<const N: usize>(
    o: &Simulation,
    derived: &Derived,
) -> Result<Prepared<N>, SimError> {
    let steps = steps(o)?;
    let mu0: [f64; N] = std::array::from_fn(|i| o.mu0[i]);
    let params = parameters(o)?;
    let mass = mass::<N>(o)?;
    let field =
        CompiledField::<N>::new(&derived.eq, &params, mass.as_ref()).map_err(SimError::Field)?;
    Ok(Prepared {
        field,
        mu0,
        mass,
        casimirs: derived.casimirs.clone(),
        casimir_names: derived.casimir_names.clone(),
        params,
        steps,
    })
}

/// The checks every kept sample passes: finite values, and the energy and Casimirs within
/// [`MAX_DRIFT`] of their initial values (a warning past [`WARN_DRIFT`]).
pub(super) struct Watch {
    names: Vec<String>,
    initial: Vec<f64>,
    scale: Vec<f64>,
    warned: Vec<bool>,
    method: Method,
    dt: f64,
}

impl Watch {
    fn new(first: &Sample, casimir_names: &[String], o: &Simulation) -> Result<Watch, SimError> {
        let mut names = vec!["the energy H".to_string()];
        names.extend(casimir_names.iter().map(|k| format!("the Casimir {k}")));
        let mut initial = vec![first.energy];
        initial.extend_from_slice(&first.casimirs);
        if let Some(k) = initial.iter().position(|x| !x.is_finite()) {
            let big = first.mu.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let tiny: Vec<(String, f64)> = o
                .params
                .iter()
                .filter(|(_, v)| *v != 0.0 && v.abs() < 1e-100)
                .cloned()
                .collect();
            let cause = if !tiny.is_empty() {
                StartCause::TinyParameters(tiny)
            } else if big > 1e100 {
                StartCause::LargeMomentum(big)
            } else {
                StartCause::Range
            };
            return Err(SimError::NotFiniteAtStart {
                quantity: names[k].clone(),
                value: initial[k],
                cause,
            });
        }
        // A quantity that starts at 0 is measured against the size of the state.
        let norm = first.mu.iter().map(|x| x * x).sum::<f64>().sqrt();
        let scale = initial
            .iter()
            .map(|x| x.abs().max(norm.max(norm * norm)).max(f64::MIN_POSITIVE))
            .collect();
        Ok(Watch {
            warned: vec![false; initial.len()],
            names,
            initial,
            scale,
            method: o.method,
            dt: o.dt,
        })
    }

    /// Checks `s` (the first sample sets the initial values), warning `sink` once per quantity.
    pub(super) fn check(
        watch: &mut Option<Watch>,
        s: &Sample,
        casimir_names: &[String],
        o: &Simulation,
        sink: &mut dyn Sink,
    ) -> Result<(), SimError> {
        let w = match watch {
            Some(w) => w,
            None => watch.insert(Watch::new(s, casimir_names, o)?),
        };
        let values = std::iter::once(s.energy).chain(s.casimirs.iter().copied());
        let mut pose = s.pose.map_or(Vec::new(), |g| vec![g.x[0], g.x[1], g.theta]);
        if let Some(g) = &s.pose3 {
            pose.extend(g.r.iter().flatten().chain(&g.x));
        }
        if s.mu.iter().chain(&pose).any(|x| !x.is_finite()) {
            return Err(SimError::NotFinite { t: s.t });
        }
        for (k, v) in values.enumerate() {
            let drift = (v - w.initial[k]).abs() / w.scale[k];
            if !drift.is_finite() || drift > MAX_DRIFT {
                return Err(SimError::Drift {
                    quantity: w.names[k].clone(),
                    from: w.initial[k],
                    to: v,
                    t: s.t,
                    drift,
                    method: w.method,
                    dt: w.dt,
                });
            }
            if drift > WARN_DRIFT && !w.warned[k] {
                w.warned[k] = true;
                sink.warning(&Warning::Drifted {
                    quantity: w.names[k].clone(),
                    drift,
                    t: s.t,
                });
            }
        }
        Ok(())
    }
}

/// Keeps the state at a time; `Break` ends the run early.
pub(super) type Record<'a, const M: usize> =
    dyn FnMut(f64, &[f64; M]) -> Result<ControlFlow<()>, SimError> + 'a;

/// The output times `dt, 2 dt, …, t_end`.
fn output_time(o: &Simulation, k: usize, total: usize) -> f64 {
    if k == total {
        o.t_end
    } else {
        k as f64 * o.dt
    }
}

/// For the implicit midpoint rule: a warning when the step does not resolve the motion at the
/// start ([`Warning::Unresolved`]).
pub(super) fn midpoint_resolution<const N: usize, F: VectorField<N>>(
    o: &Simulation,
    f: &F,
    mu0: &[f64; N],
) -> Option<Warning> {
    if o.method != Method::Midpoint {
        return None;
    }
    let j = f.jacobian(mu0);
    if j.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    // The eigenvalues in floating point (a bounded Schur iteration: this is a warning, not a
    // verdict); where it does not converge, the row-sum norm, which bounds every modulus. The
    // matrix is scaled by its largest entry first, so that only ω itself can overflow.
    let scale = j.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    if scale == 0.0 {
        return None;
    }
    let m = nalgebra::DMatrix::from_fn(N, N, |a, b| j[a][b] / scale);
    let unit = match nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 1000) {
        Some(schur) => schur
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max),
        None => j
            .iter()
            .map(|r| r.iter().map(|x| (x / scale).abs()).sum::<f64>())
            .fold(0.0, f64::max),
    };
    let omega = unit * scale;
    (o.dt * omega > 2.0).then_some(Warning::Unresolved { dt: o.dt, omega })
}

/// The momentum's step by a fixed-step method (RK4 or the implicit midpoint rule).
pub(super) fn fixed_step<const N: usize, F: VectorField<N>>(
    method: Method,
    f: &F,
    y: &[f64; N],
    h: f64,
) -> Result<[f64; N], SimError> {
    match method {
        Method::Rk4 => Ok(rk4_step(f, y, h)),
        _ => midpoint_step(f, y, h, 1e-15).map_err(|error| SimError::StepFailed { t: 0.0, error }),
    }
}

/// Integrates `f` from `y0` with the chosen method (`step` for the fixed-step ones), calling
/// `record` at every kept time; `Break` from `record` ends the run early. `step` is one fixed
/// step `(y, h) ↦ y₁`.
pub(super) fn drive<const M: usize, F: VectorField<M>>(
    o: &Simulation,
    f: &F,
    y0: [f64; M],
    total: usize,
    step: &impl Fn(&[f64; M], f64) -> Result<[f64; M], SimError>,
    record: &mut Record<'_, M>,
) -> Result<(), SimError> {
    if record(0.0, &y0)?.is_break() {
        return Ok(());
    }
    match o.method {
        Method::Dopri | Method::Dop853 => adaptive(o, f, y0, total, record),
        Method::Splitting | Method::Rk4 | Method::Midpoint => {
            let every = o.every.max(1);
            let mut y = y0;
            // Countdowns to the next kept sample and the next progress report: no division a
            // step.
            let (mut to_keep, mut to_report) = (every, 10_000u32);
            for k in 1..=total {
                let h = if k == total {
                    o.t_end - (total - 1) as f64 * o.dt
                } else {
                    o.dt
                };
                let t = (k - 1) as f64 * o.dt;
                let next = step(&y, h).map_err(|e| match e {
                    SimError::StepFailed { error, .. } => SimError::StepFailed { t, error },
                    e => e,
                })?;
                if next.iter().any(|v| !v.is_finite()) {
                    return Err(SimError::NotFinite { t: k as f64 * o.dt });
                }
                y = next;
                to_keep -= 1;
                if to_keep == 0 || k == total {
                    to_keep = every;
                    if record(output_time(o, k, total), &y)?.is_break() {
                        return Ok(());
                    }
                }
                to_report -= 1;
                if to_report == 0 {
                    to_report = 10_000;
                    if let Some(p) = o.progress {
                        p(k as f64 / total as f64);
                    }
                }
            }
            Ok(())
        }
    }
}

/// The options of the request's adaptive method (its pair and tolerances), the first step at most
/// `first` and 10⁻².
pub(super) fn dopri_options(o: &Simulation, first: f64) -> DopriOptions {
    DopriOptions {
        pair: if o.method == Method::Dop853 {
            Pair::Dop853
        } else {
            Pair::Dopri5
        },
        atol: o.tol.0,
        rtol: o.tol.1,
        h_init: first.min(1e-2),
        ..DopriOptions::default()
    }
}

/// The adaptive method: one step budget for the whole run, spent in slices; after each, a run
/// whose pace would take it past the budget is refused at once, and the progress is shown.
fn adaptive<const M: usize, F: VectorField<M>>(
    o: &Simulation,
    f: &F,
    y0: [f64; M],
    total: usize,
    record: &mut Record<'_, M>,
) -> Result<(), SimError> {
    let every = o.every.max(1);
    let times: Vec<f64> = (1..=total).map(|k| output_time(o, k, total)).collect();
    let mut opts = dopri_options(o, o.dt);
    let mut used = 0usize;
    let (mut y, mut t, mut next) = (y0, 0.0, 0usize);
    while next < times.len() {
        opts.max_steps = DOPRI_SLICE.min(MAX_DOPRI_STEPS - used);
        let piece = &times[next..(next + 64).min(times.len())];
        let p = dopri_until(f, &y, t, piece, &opts).map_err(SimError::Adaptive)?;
        used += p.result.accepted + p.result.rejected;
        opts.h_init = p.result.h_next;
        for state in &p.result.states {
            next += 1;
            if (next % every == 0 || next == total) && record(times[next - 1], state)?.is_break() {
                return Ok(());
            }
        }
        (y, t) = (p.y, p.t);
        let projected = used as f64 * o.t_end / t.max(f64::MIN_POSITIVE);
        if next < times.len() && (used >= MAX_DOPRI_STEPS || projected > MAX_DOPRI_STEPS as f64) {
            return Err(SimError::Stiff {
                method: o.method,
                projected,
                t_end: o.t_end,
                used,
                t,
                h: p.result.h_next,
            });
        }
        if let Some(pr) = o.progress {
            pr(t / o.t_end.max(f64::MIN_POSITIVE));
        }
    }
    Ok(())
}

/// Any system: the momentum alone.
pub(super) fn run<const N: usize>(
    o: &Simulation,
    sink: &mut dyn Sink,
) -> Result<Trajectory, SimError> {
    run_prepared(o, prepare::<N>(o)?, sink)
}

/// [`run`] of a prepared request.
pub(super) fn run_prepared<const N: usize>(
    o: &Simulation,
    p: Prepared<N>,
    sink: &mut dyn Sink,
) -> Result<Trajectory, SimError> {
    if o.method == Method::Splitting {
        return Err(SimError::Splitting);
    }
    let layout = p.layout(o, false, false);
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    let step = |y: &[f64; N], h: f64| fixed_step(o.method, &p.field, y, h);
    let mut watch: Option<Watch> = None;
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let mut record = |t: f64, mu: &[f64; N]| -> Result<ControlFlow<()>, SimError> {
        let s = p.sample(t, mu);
        Watch::check(&mut watch, &s, &p.casimir_names, o, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    drive(o, &p.field, p.mu0, p.steps, &step, &mut record)?;
    Ok(layout)
}

/// One start of an ensemble: an initial momentum and, optionally, values of some parameters
/// in place of the request's.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Start {
    /// The initial momentum, one value per coordinate.
    pub mu0: Vec<f64>,
    /// Parameter values by name, each in place of the request's value for that name.
    pub params: Vec<(String, f64)>,
}

impl Start {
    /// The request `o` from this start: its momentum, and its parameter values over `o`'s.
    pub(super) fn request(&self, o: &Simulation) -> Simulation {
        let mut params: Vec<(String, f64)> = o
            .params
            .iter()
            .filter(|(n, _)| !self.params.iter().any(|(m, _)| m == n))
            .cloned()
            .collect();
        params.extend(self.params.iter().cloned());
        Simulation {
            mu0: self.mu0.clone(),
            params,
            ..o.clone()
        }
    }
}

impl From<Vec<f64>> for Start {
    fn from(mu0: Vec<f64>) -> Start {
        Start {
            mu0,
            params: Vec::new(),
        }
    }
}

/// An ensemble's preparation: the system derived once, and its field compiled once for the starts
/// without parameter values of their own.
pub(super) struct Shared<const N: usize> {
    derived: Derived,
    common: Option<Result<Prepared<N>, SimError>>,
}

impl<const N: usize> Shared<N> {
    /// The preparation of `o` for `starts`.
    pub(super) fn new(o: &Simulation, starts: &[Start]) -> Shared<N> {
        let derived = derive(o);
        let common = starts.iter().any(|s| s.params.is_empty()).then(|| {
            prepare_derived::<N>(
                &Simulation {
                    mu0: vec![0.0; N],
                    ..o.clone()
                },
                &derived,
            )
        });
        Shared { derived, common }
    }

    /// The request of `start` and its preparation: the start's own checks (its length, finite
    /// values), then the common field, or its own where it gives parameter values.
    pub(super) fn prepare(
        &self,
        o: &Simulation,
        start: &Start,
    ) -> Result<(Simulation, Prepared<N>), SimError> {
        let o = start.request(o);
        rows(&o, steps(&o)?, Some(MAX_ROWS))?;
        let p = match &self.common {
            Some(common) if start.params.is_empty() => Prepared {
                mu0: std::array::from_fn(|i| start.mu0[i]),
                ..common.clone()?
            },
            _ => prepare_derived::<N>(&o, &self.derived)?,
        };
        Ok((o, p))
    }
}

/// One run of an ensemble: its trajectory with every sample, and its warnings.
pub type EnsembleRun = Result<(Trajectory, Vec<Warning>), SimError>;

/// The runs of `o` from each of `starts`, the system derived and its Casimirs found once, and
/// its field compiled once for all the starts without parameter values of their own; with the
/// `parallel` feature, on every core. In the order of `starts`.
pub(super) fn ensemble<const N: usize>(
    o: &Simulation,
    starts: &[Start],
    run: impl Fn(&Simulation, Prepared<N>, &mut dyn Sink) -> Result<Trajectory, SimError> + Sync,
) -> Vec<EnsembleRun> {
    let shared = Shared::<N>::new(o, starts);
    let one = |start: &Start| -> EnsembleRun {
        let (o, p) = shared.prepare(o, start)?;
        let mut c = super::Collect::default();
        let mut t = run(&o, p, &mut c)?;
        t.samples = c.samples;
        Ok((t, c.warnings))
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

/// A request's vector field compiled as a run compiles it (its parameters and mass checked
/// and folded in), for a dimension known only at run time: what a caller outside Rust's const
/// generics evaluates, such as an integrator of another language.
pub struct DynField {
    dim: usize,
    rhs: Evaluation,
    jacobian: Evaluation,
}

/// A compiled evaluation from μ into an output slice.
type Evaluation = Box<dyn Fn(&[f64], &mut [f64]) + Send + Sync>;

impl std::fmt::Debug for DynField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DynField {{ dim: {} }}", self.dim)
    }
}

impl DynField {
    /// The dimension of μ.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// `dμ/dt` at `mu` (of length [`DynField::dim`]) into `out` (of the same length).
    ///
    /// # Panics
    /// When `mu` or `out` is not of length [`DynField::dim`].
    pub fn rhs(&self, mu: &[f64], out: &mut [f64]) {
        assert!(
            mu.len() == self.dim && out.len() == self.dim,
            "μ has the field's dimension"
        );
        (self.rhs)(mu, out)
    }

    /// The Jacobian `∂f_i/∂μ_k` at `mu`, row by row, into `out` (of length `dim²`).
    ///
    /// # Panics
    /// When `mu` is not of length `dim` or `out` of length `dim²`.
    pub fn jacobian(&self, mu: &[f64], out: &mut [f64]) {
        assert!(
            mu.len() == self.dim && out.len() == self.dim * self.dim,
            "μ has the field's dimension"
        );
        (self.jacobian)(mu, out)
    }
}

fn dyn_field<const N: usize>(o: &Simulation) -> Result<DynField, SimError> {
    let eq = lie_core::Equations::derive(&o.tensor, &o.hamiltonian);
    let params = parameters(o)?;
    let mass = mass::<N>(o)?;
    let f = CompiledField::<N>::new(&eq, &params, mass.as_ref()).map_err(SimError::Field)?;
    let g = f.clone();
    Ok(DynField {
        dim: N,
        rhs: Box::new(move |mu, out| {
            let mu: [f64; N] = std::array::from_fn(|i| mu[i]);
            out.copy_from_slice(&f.rhs(&mu));
        }),
        jacobian: Box::new(move |mu, out| {
            let mu: [f64; N] = std::array::from_fn(|i| mu[i]);
            for (row, r) in out.chunks_mut(N).zip(g.jacobian(&mu)) {
                row.copy_from_slice(&r);
            }
        }),
    })
}

impl Simulation {
    /// The request's vector field, compiled once (the start, the times and the method are not
    /// read): the parameters and the mass are checked as a run checks them.
    pub fn field(&self) -> Result<DynField, SimError> {
        let n = self.tensor.dim();
        macro_rules! dispatch {
            ($($k:literal),*) => {
                match n {
                    $($k => dyn_field::<$k>(self),)*
                    _ => Err(SimError::Dimension { system: self.name.clone(), dimension: n }),
                }
            };
        }
        dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }
}

#[cfg(test)]
mod field_tests {
    use super::*;
    use lie_core::{families, PoissonTensor, Sign};

    #[test]
    fn the_run_time_field_is_the_compiled_one() {
        let g = families::so3();
        let names = vec!["m1".to_string(), "m2".into(), "m3".into()];
        let tensor = PoissonTensor::lie_poisson(&g, Sign::Minus, names).unwrap();
        let mut o = Simulation::new("Body", tensor, Hamiltonian::Kinetic);
        assert!(matches!(o.field(), Err(SimError::NeedsMass)));
        o.mass = Mass::Values(vec![1.0, 2.0, 3.0]);
        let f = o.field().unwrap();
        let mu = [1.0, 0.5, -2.0];
        let mut out = [0.0; 3];
        f.rhs(&mu, &mut out);
        // Euler's equations ṁ = m × I⁻¹m for the minus bracket.
        let w = [1.0, 0.25, -2.0 / 3.0];
        let want = [
            mu[1] * w[2] - mu[2] * w[1],
            mu[2] * w[0] - mu[0] * w[2],
            mu[0] * w[1] - mu[1] * w[0],
        ];
        for i in 0..3 {
            assert!((out[i] - want[i]).abs() < 1e-15, "{out:?} vs {want:?}");
        }
        let mut j = [0.0; 9];
        f.jacobian(&mu, &mut j);
        // ∂ṁ₁/∂m₂ = w₃ − m₃/I₂ = -2/3 + 1.
        assert!((j[1] - (-2.0 / 3.0 + 1.0)).abs() < 1e-15, "{j:?}");
    }
}
