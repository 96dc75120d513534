//! Why a simulation was refused or stopped, and what it warns of, each said in the words of the
//! request: the [`Simulation`](super::Simulation)'s fields (`dt`, `mu0`) for a library user, the
//! `lie` command's flags (`--dt`, `--mu0`) there.

use std::fmt;

use crate::field::FieldError;
use crate::integrate::{IntegrateError, NewtonFailure};

use super::{Method, MAX_DOPRI_STEPS, MAX_DRIFT, MAX_INTERVALS};

/// The words a message uses for the fields of the request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Words {
    /// The [`Simulation`](super::Simulation)'s field names: `dt`, `t_end`, `mu0`, `params`,
    /// `mass`, `every`, `method`, `tol`.
    Fields,
    /// The `lie` command's flags: `--dt`, `--t-end`, `--mu0`, `--param`, `--mass`, `--body`,
    /// `--every`, `--method`, `--atol`/`--rtol`.
    Flags,
}

impl Words {
    fn pick(self, field: &'static str, flag: &'static str) -> &'static str {
        match self {
            Words::Fields => field,
            Words::Flags => flag,
        }
    }
    fn dt(self) -> &'static str {
        self.pick("dt", "--dt")
    }
    fn mu0(self) -> &'static str {
        self.pick("mu0", "--mu0")
    }
    fn midpoint(self) -> &'static str {
        self.pick("Method::Midpoint", "--method midpoint")
    }
}

/// Why the state at the start is beyond floating point.
#[derive(Clone, Debug, PartialEq)]
pub enum StartCause {
    /// Parameters so small that dividing by them leaves floating point (name, value).
    TinyParameters(Vec<(String, f64)>),
    /// The initial momentum is too large (its largest entry's modulus).
    LargeMomentum(f64),
    /// Some other value of the system there.
    Range,
}

impl StartCause {
    /// The cause, and what to do.
    fn why(&self) -> String {
        match self {
            StartCause::TinyParameters(tiny) => format!(
                "a parameter is so small that dividing by it leaves floating point ({}); scale the \
                 system",
                tiny.iter()
                    .map(|(n, v)| format!("{n} = {v:e}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            StartCause::LargeMomentum(big) => format!(
                "the initial momentum is too large for floating point (|μ| up to {big:e}); scale \
                 it down"
            ),
            StartCause::Range => "a value of the system there is beyond the range of floating \
                point (about 1.8e308); scale the system"
                .to_string(),
        }
    }
}

/// Why a simulation was refused, or stopped before its end.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// The step is not a positive number.
    Step {
        /// The step given.
        dt: f64,
    },
    /// The final time is not a non-negative number.
    End {
        /// The final time given.
        t_end: f64,
    },
    /// The initial state has another length than the system.
    InitialLength {
        /// The values given.
        given: usize,
        /// The system.
        system: String,
        /// Its coordinates.
        coordinates: Vec<String>,
    },
    /// A value of the initial state is not finite.
    InitialNotFinite {
        /// The coordinate.
        coordinate: String,
    },
    /// More than 10⁹ steps.
    TooManySteps {
        /// `t_end / dt`.
        steps: f64,
    },
    /// An ensemble of more runs than [`super::MAX_ROWS`] rows hold, two each (the start and the
    /// end).
    TooManyRuns {
        /// The runs asked for.
        runs: usize,
    },
    /// A section crossed its level more than [`super::MAX_CROSSINGS`] times.
    TooManyCrossings {
        /// The time of the crossing past the limit.
        t: f64,
    },
    /// More rows would be kept than the sink takes ([`super::MAX_ROWS`] for one that collects them).
    TooManyRows {
        /// The rows the run would keep.
        rows: f64,
        /// The most the sink takes.
        limit: usize,
        /// The least `every` that keeps the run within the limit.
        every: u64,
    },
    /// A name given a value is not a parameter of the system.
    UnknownParameter {
        /// The name.
        name: String,
        /// The system.
        system: String,
        /// Its parameters.
        parameters: Vec<String>,
    },
    /// A parameter is given twice.
    ParameterTwice {
        /// The parameter.
        name: String,
    },
    /// A parameter is given no value.
    MissingParameter {
        /// The parameter.
        name: String,
    },
    /// A parameter's value is not finite.
    ParameterNotFinite {
        /// The parameter.
        name: String,
    },
    /// A kinetic Hamiltonian was given no mass matrix.
    NeedsMass,
    /// A mass was given for a polynomial Hamiltonian.
    MassWithoutKinetic {
        /// The system.
        system: String,
    },
    /// The mass has neither `n` nor `n²` entries.
    MassLength {
        /// The entries given.
        given: usize,
        /// The system's dimension.
        dimension: usize,
    },
    /// A planar body's masses for a system not on se(2).
    BodyNotPlanar,
    /// A planar body's masses are not finite.
    BodyNotFinite,
    /// The numeric field could not be built.
    Field(FieldError),
    /// The system's dimension is beyond the simulation's (1 to 12).
    Dimension {
        /// The system.
        system: String,
        /// Its dimension.
        dimension: usize,
    },
    /// The splitting method asked of another system than the one it applies to.
    Splitting,
    /// The energy or a Casimir is not finite at the initial state.
    NotFiniteAtStart {
        /// The quantity ("the energy H", "the Casimir C1").
        quantity: String,
        /// Its value.
        value: f64,
        /// Why.
        cause: StartCause,
    },
    /// The solution left floating point.
    NotFinite {
        /// The time.
        t: f64,
    },
    /// The energy or a Casimir drifted past [`MAX_DRIFT`].
    Drift {
        /// The quantity.
        quantity: String,
        /// Its initial value.
        from: f64,
        /// Its value then.
        to: f64,
        /// The time.
        t: f64,
        /// The relative drift.
        drift: f64,
        /// The method.
        method: Method,
        /// The step.
        dt: f64,
    },
    /// A step failed (the implicit midpoint rule's Newton iteration).
    StepFailed {
        /// The time at the step's start.
        t: f64,
        /// Why.
        error: NewtonFailure,
    },
    /// The adaptive method failed.
    Adaptive(IntegrateError),
    /// The tangent equation of a Lyapunov exponent was asked of an implicit method.
    TangentMethod {
        /// The method asked for.
        method: Method,
    },
    /// A Lyapunov exponent was asked of a run of no time.
    NoTime {
        /// The final time given.
        t_end: f64,
    },
    /// The renormalization interval of a Lyapunov exponent is not a positive number.
    Interval {
        /// The interval given.
        interval: f64,
    },
    /// More renormalizations than [`MAX_INTERVALS`] would be kept.
    TooManyIntervals {
        /// How many.
        count: f64,
        /// The least interval within the limit.
        least: f64,
    },
    /// The motion and its tangent would take the adaptive method more than
    /// [`MAX_DOPRI_STEPS`] steps.
    TangentStiff {
        /// The adaptive method.
        method: Method,
        /// The steps it would take.
        projected: f64,
        /// The final time.
        t_end: f64,
        /// The time reached.
        t: f64,
    },
    /// The tangent vector grew past floating point within one interval.
    TangentGrowth {
        /// The end of the interval.
        t: f64,
        /// The interval.
        interval: f64,
    },
    /// The adaptive method would take more than [`MAX_DOPRI_STEPS`] steps.
    Stiff {
        /// The adaptive method.
        method: Method,
        /// The steps it would take.
        projected: f64,
        /// The final time.
        t_end: f64,
        /// The steps taken.
        used: usize,
        /// The time reached.
        t: f64,
        /// Its step there.
        h: f64,
    },
}

impl SimError {
    /// The message in the given words.
    pub fn message(&self, w: Words) -> String {
        let (dt, mu0) = (w.dt(), w.mu0());
        match self {
            SimError::Step { dt: v } => format!("{dt} must be a positive number, got {v}"),
            SimError::End { t_end } => format!(
                "{} must be a non-negative number, got {t_end}",
                w.pick("t_end", "--t-end")
            ),
            SimError::InitialLength {
                given,
                system,
                coordinates,
            } => format!(
                "{mu0} has {given} values but `{system}` has {} coordinates ({})",
                coordinates.len(),
                coordinates.join(", ")
            ),
            SimError::InitialNotFinite { coordinate } => {
                format!("{mu0}: the value for {coordinate} is not a finite number")
            }
            SimError::TooManySteps { steps } => format!(
                "{} = {steps:e} steps; the limit is 10⁹, take a larger {dt}",
                w.pick("t_end / dt", "t-end / dt")
            ),
            SimError::TooManyRuns { runs } => format!(
                "{runs} runs keep at least {} rows together, over the limit of {}; run fewer \
                 at a time",
                2 * runs,
                super::MAX_ROWS
            ),
            SimError::TooManyCrossings { t } => format!(
                "the section has more than {} crossings by t = {t}; take a shorter {}",
                super::MAX_CROSSINGS,
                w.pick("t_end", "--t-end")
            ),
            SimError::TooManyRows { rows, limit, every } => format!(
                "the output would have {rows:e} rows; the limit is {limit}: keep every k-th \
                 step with {} {every} or more",
                w.pick("every =", "--every")
            ),
            SimError::UnknownParameter {
                name,
                system,
                parameters,
            } => format!(
                "`{name}` is not a parameter of `{system}`; its parameters are {}",
                if parameters.is_empty() {
                    "none".to_string()
                } else {
                    parameters.join(", ")
                }
            ),
            SimError::ParameterTwice { name } => format!(
                "{} {name} is given twice; give each parameter once",
                w.pick("the parameter", "--param")
            ),
            SimError::MissingParameter { name } => match w {
                Words::Fields => format!("give the parameter {name} a value in `params`"),
                Words::Flags => format!("give the parameter with --param {name}=VALUE"),
            },
            SimError::ParameterNotFinite { name } => {
                format!("the parameter {name} is not a finite number")
            }
            SimError::NeedsMass => format!(
                "a kinetic Hamiltonian needs a mass matrix: {}",
                w.pick(
                    "`Mass::Values` with the diagonal (or all entries row by row), or `Mass::Body`",
                    "--mass with the diagonal (or all entries row by row), or --body ellipse:a,b"
                )
            ),
            SimError::MassWithoutKinetic { system } => format!(
                "`{system}` has a polynomial Hamiltonian; {} apply to `hamiltonian kinetic` only",
                w.pick("masses", "--mass and --body")
            ),
            SimError::MassLength {
                given,
                dimension: n,
            } => format!(
                "{} has {given} values; give the {n} diagonal entries or all {} entries row by row",
                w.pick("the mass", "--mass"),
                n * n
            ),
            SimError::BodyNotPlanar => format!(
                "{} describes a planar body; it needs a system on se(2)",
                w.pick("`Mass::Body`", "--body")
            ),
            SimError::BodyNotFinite => {
                "the body's masses are not finite numbers; give a body of moderate size".into()
            }
            SimError::Field(e) => e.to_string(),
            SimError::Dimension { system, dimension } => format!(
                "{} handles systems of dimension 1 to 12; `{system}` has dimension {dimension}",
                w.pick("the simulation", "`lie simulate`")
            ),
            SimError::Splitting => "the splitting method applies to a system on se(2) with a \
                diagonal mass matrix and a magnetic term Γ Vx*∧Vy* only; use rk4, dopri, \
                dop853 or midpoint"
                .into(),
            SimError::NotFiniteAtStart {
                quantity,
                value,
                cause,
            } => format!(
                "{quantity} is not a finite number at the initial state ({value}): {}",
                cause.why()
            ),
            SimError::NotFinite { t } => {
                format!("the solution is no longer finite at t = {t}; take a smaller {dt}")
            }
            SimError::Drift {
                quantity,
                from,
                to,
                t,
                drift,
                method,
                dt: step,
            } => format!(
                "{quantity} went from {from} to {to} by t = {t} (relative drift {drift:.1e}, the \
                 limit is {MAX_DRIFT}): {} with {dt} {step} does not follow this motion; take a \
                 smaller {dt}{}",
                method.name(),
                if *method == Method::Midpoint {
                    String::new()
                } else {
                    format!(" or {}", w.midpoint())
                }
            ),
            SimError::StepFailed { t, error } => format!("at t = {t}: {error}"),
            SimError::Adaptive(e) => e.to_string(),
            SimError::TangentMethod { method } => format!(
                "the tangent equation is integrated by rk4, dopri or dop853 (an implicit method \
                 would need the field's second derivatives); {} is not one of them",
                method.name()
            ),
            SimError::NoTime { t_end } => format!(
                "a Lyapunov exponent needs a run of some length: {} must be a positive number, \
                 got {t_end}",
                w.pick("t_end", "--t-end")
            ),
            SimError::Interval { interval } => format!(
                "{} must be a positive number, got {interval}",
                w.pick("the interval", "--interval")
            ),
            SimError::TooManyIntervals { count, least } => format!(
                "{count:e} renormalizations; the limit is {MAX_INTERVALS}: take {} {least:e} or \
                 more",
                w.pick("an interval of", "--interval")
            ),
            SimError::TangentGrowth { t, interval } => format!(
                "the tangent vector grew past floating point within the interval ending at t = \
                 {t} (length {interval}); take a shorter {}",
                w.pick("interval", "--interval")
            ),
            SimError::TangentStiff {
                method,
                projected,
                t_end,
                t,
            } => format!(
                "{} would need about {projected:.1e} steps for the motion and its tangent to \
                 reach t = {t_end} (judged at t = {t:.3e}); the limit is {MAX_DOPRI_STEPS}: the \
                 problem is stiff at these tolerances; loosen {}, shorten {}, or use {} rk4 with \
                 a step that resolves the motion",
                method.name(),
                w.pick("tol", "--atol/--rtol"),
                w.pick("t_end", "--t-end"),
                w.pick("the method", "--method")
            ),
            SimError::Stiff {
                method,
                projected,
                t_end,
                used,
                t,
                h,
            } => format!(
                "{} would need about {projected:.1e} steps to reach t = {t_end} (it took \
                 {used} to reach t = {t:.3e}, where its step is {h:.1e}); the limit is \
                 {MAX_DOPRI_STEPS}: the problem is stiff at these tolerances; use {}, or loosen \
                 {}",
                method.name(),
                w.midpoint(),
                w.pick("tol", "--atol/--rtol")
            ),
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(Words::Fields))
    }
}

impl std::error::Error for SimError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimError::Field(e) => Some(e),
            SimError::StepFailed { error, .. } => Some(error),
            SimError::Adaptive(error) => Some(error),
            _ => None,
        }
    }
}

/// What a run warns of; it goes on.
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// The energy or a Casimir drifted past [`WARN_DRIFT`](super::WARN_DRIFT) (said once per
    /// quantity).
    Drifted {
        /// The quantity.
        quantity: String,
        /// The relative drift.
        drift: f64,
        /// The time.
        t: f64,
    },
    /// The implicit midpoint rule's step does not resolve the motion at the start: `dt·ω > 2`
    /// for ω the largest modulus of an eigenvalue of the linearization there (the rule rotates a
    /// mode of frequency ω by 2·atan(dt·ω/2) a step: past π/2, fewer than four steps a period,
    /// and towards π the states alias and flip sign, while the quadratic invariants, kept
    /// exactly, show nothing).
    Unresolved {
        /// The step.
        dt: f64,
        /// ω.
        omega: f64,
    },
}

impl Warning {
    /// The message in the given words.
    pub fn message(&self, w: Words) -> String {
        let dt = w.dt();
        match self {
            Warning::Drifted { quantity, drift, t } => format!(
                "{quantity} has drifted by {drift:.1e} (relative) by t = {t}; the results are not \
                 accurate at this {dt}"
            ),
            Warning::Unresolved { dt: step, omega } if !omega.is_finite() => format!(
                "{} with {dt} {step} does not resolve the motion: ω, the largest modulus of an \
                 eigenvalue of the linearization at the start, is beyond the range of f64 \
                 (1.8e308), so no {dt} resolves it in floating point; rescale the data",
                w.midpoint(),
            ),
            Warning::Unresolved { dt: step, omega } => format!(
                "{} with {dt} {step} does not resolve the motion: dt·ω = {:.3e} at the start (ω = \
                 {omega:.3e}, the largest modulus of an eigenvalue of the linearization there), \
                 fewer than four steps a period; the states alias while H and the Casimirs stay \
                 exact; take {dt} below 2/ω = {:.3e}",
                w.midpoint(),
                step * omega,
                2.0 / omega
            ),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(Words::Fields))
    }
}
