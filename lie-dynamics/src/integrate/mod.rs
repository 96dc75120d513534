//! Integrators for any [`VectorField`]: classic RK4, the adaptive Dormand–Prince 5(4) and
//! 8(5,3) pairs with absolute and relative tolerances, the implicit midpoint rule (Newton on the Jacobian), which
//! keeps every quadratic invariant to round-off, and an exact-subflow Lie–Poisson splitting for
//! the circulation system on se(2)* with a diagonal mass matrix.

use std::fmt;

use crate::VectorField;

mod dop853;

/// Why one step of the implicit midpoint rule failed: Newton's iteration did not converge. A step
/// knows no time; the integrators that take steps say when ([`IntegrateError::NewtonFailed`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonFailure {
    /// The last correction's size.
    pub residual: f64,
}

impl fmt::Display for NewtonFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the implicit midpoint rule's Newton iteration did not converge (last correction {:e}); take a smaller step",
            self.residual
        )
    }
}

impl std::error::Error for NewtonFailure {}

/// Why an integration stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrateError {
    /// The step or the end time is not a positive finite number.
    BadStep {
        /// The value given.
        value: f64,
        /// What it was.
        what: &'static str,
    },
    /// The initial state has a NaN or infinite component.
    NotFinite {
        /// The component.
        index: usize,
    },
    /// Newton's iteration of the implicit midpoint rule did not converge.
    NewtonFailed {
        /// The time at the start of the step.
        t: f64,
        /// The last correction's size.
        residual: f64,
    },
    /// The adaptive method needed a step below its minimum.
    StepTooSmall {
        /// The time reached.
        t: f64,
        /// The step it would need.
        h: f64,
    },
    /// The adaptive method took more steps than allowed.
    TooManySteps {
        /// The time reached.
        t: f64,
        /// The limit.
        limit: usize,
    },
}

impl fmt::Display for IntegrateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrateError::BadStep { value, what } => {
                write!(f, "{what} must be a positive finite number, got {value}")
            }
            IntegrateError::NotFinite { index } => write!(
                f,
                "the initial state's component {} is not a finite number",
                index + 1
            ),
            IntegrateError::NewtonFailed { t, residual } => write!(
                f,
                "the implicit midpoint rule's Newton iteration did not converge at t = {t} (last correction {residual:e}); take a smaller step"
            ),
            IntegrateError::StepTooSmall { t, h } => write!(
                f,
                "the adaptive step fell to {h:e} at t = {t}; the solution may blow up there, or loosen the tolerances"
            ),
            IntegrateError::TooManySteps { t, limit } => write!(
                f,
                "more than {limit} steps were needed (t = {t} reached); loosen the tolerances or raise the limit"
            ),
        }
    }
}

impl std::error::Error for IntegrateError {}

fn axpy<const N: usize>(y: &[f64; N], h: f64, k: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|i| y[i] + h * k[i])
}

fn check_state<const N: usize>(y: &[f64; N]) -> Result<(), IntegrateError> {
    match y.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(IntegrateError::NotFinite { index }),
        None => Ok(()),
    }
}

/// Solves `a x = b` by Gaussian elimination with partial pivoting; `None` when `a` is singular.
#[allow(clippy::needless_range_loop)] // rows and columns are indexed together
pub fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for c in 0..N {
        let p = (c..N).max_by(|&i, &k| a[i][c].abs().total_cmp(&a[k][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..N {
            let f = a[r][c] / a[c][c];
            if f != 0.0 {
                for k in c..N {
                    a[r][k] -= f * a[c][k];
                }
                b[r] -= f * b[c];
            }
        }
    }
    let mut x = [0.0; N];
    for r in (0..N).rev() {
        let s: f64 = (r + 1..N).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// One step of the classic fourth-order Runge–Kutta method.
#[inline]
pub fn rk4_step<const N: usize, F: VectorField<N>>(f: &F, y: &[f64; N], h: f64) -> [f64; N] {
    let k1 = f.rhs(y);
    let k2 = f.rhs(&axpy(y, h / 2.0, &k1));
    let k3 = f.rhs(&axpy(y, h / 2.0, &k2));
    let k4 = f.rhs(&axpy(y, h, &k3));
    std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// A few units of round-off: the smallest relative correction Newton's iteration is asked for.
const ROUND_OFF: f64 = 8.0 * f64::EPSILON;

/// One step of the implicit midpoint rule `y₁ = y₀ + h f((y₀ + y₁)/2)`, solved by Newton's method
/// on `G(y₁) = y₁ − y₀ − h f(m)`, `G′ = I − (h/2) f′(m)`, until the correction is below
/// `max(tol, 8ε) · (1 + ‖y₁‖)`, or has stopped shrinking within 1000 units of round-off of that;
/// it keeps every quadratic invariant of the flow.
pub fn midpoint_step<const N: usize, F: VectorField<N>>(
    f: &F,
    y: &[f64; N],
    h: f64,
    tol: f64,
) -> Result<[f64; N], NewtonFailure> {
    // Start from an explicit Euler predictor.
    let mut y1 = axpy(y, h, &f.rhs(y));
    let mut last = f64::INFINITY;
    for _ in 0..50 {
        let m: [f64; N] = std::array::from_fn(|i| 0.5 * (y[i] + y1[i]));
        let fm = f.rhs(&m);
        let g: [f64; N] = std::array::from_fn(|i| y1[i] - y[i] - h * fm[i]);
        let jm = f.jacobian(&m);
        let a: [[f64; N]; N] = std::array::from_fn(|i| {
            std::array::from_fn(|k| (if i == k { 1.0 } else { 0.0 }) - 0.5 * h * jm[i][k])
        });
        let Some(d) = solve(a, g) else {
            return Err(NewtonFailure { residual: last });
        };
        let mut norm = 0.0f64;
        let mut size = 0.0f64;
        for i in 0..N {
            y1[i] -= d[i];
            norm = norm.max(d[i].abs());
            size = size.max(y1[i].abs());
        }
        // Converged: below the tolerance, which is never taken below a few units of round-off
        // (a correction of 1e-15·(1 + |y|) cannot be reached where |y₁| is large); or stalled at
        // the level of round-off, where Newton's corrections stop shrinking.
        let floor = (1.0 + size) * ROUND_OFF;
        if norm <= tol.max(ROUND_OFF) * (1.0 + size) || (norm >= 0.5 * last && norm <= 1e3 * floor)
        {
            return Ok(y1);
        }
        last = norm;
    }
    Err(NewtonFailure { residual: last })
}

// Dormand–Prince 5(4) coefficients.
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const B5: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
const B4: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// One Dormand–Prince step: the fifth-order solution and the difference to the embedded
/// fourth-order one (the local error estimate).
pub fn dopri_step<const N: usize, F: VectorField<N>>(
    f: &F,
    y: &[f64; N],
    h: f64,
) -> ([f64; N], [f64; N]) {
    let (y5, err, _) = dopri_stages(f, y, h, f.rhs(y));
    (y5, err)
}

/// One step of Dormand–Prince 8(5,3) (DOP853): the eighth-order solution and Hairer's
/// estimate of its error, in units of the tolerances `(atol, rtol)` (the step is kept at
/// most 1).
pub fn dop853_step<const N: usize, F: VectorField<N>>(
    f: &F,
    y: &[f64; N],
    h: f64,
    tol: (f64, f64),
) -> ([f64; N], f64) {
    let (y8, err5, err3, _) = dop853::stages(f, y, h, f.rhs(y));
    (y8, dop853::error(y, &y8, (&err5, &err3), h, tol))
}

/// [`dopri_step`] from the first stage `k1 = f(y)`, returning also the last, `f(y5)` (the last
/// stage is taken at the fifth-order solution itself: the first stage of the next step, "first
/// same as last").
fn dopri_stages<const N: usize, F: VectorField<N>>(
    f: &F,
    y: &[f64; N],
    h: f64,
    k1: [f64; N],
) -> ([f64; N], [f64; N], [f64; N]) {
    let mut k = [[0.0; N]; 7];
    k[0] = k1;
    for s in 1..7 {
        let ys: [f64; N] =
            std::array::from_fn(|i| y[i] + h * (0..s).map(|r| A[s][r] * k[r][i]).sum::<f64>());
        k[s] = f.rhs(&ys);
    }
    let y5: [f64; N] =
        std::array::from_fn(|i| y[i] + h * (0..7).map(|s| B5[s] * k[s][i]).sum::<f64>());
    let err: [f64; N] =
        std::array::from_fn(|i| h * (0..7).map(|s| (B5[s] - B4[s]) * k[s][i]).sum::<f64>());
    (y5, err, k[6])
}

/// The error of a Dormand–Prince step from `y` to `y5` with estimate `err`, in units of the
/// tolerance `atol + rtol·max(|y|, |y5|)` (the largest component): the step is kept at most 1.
pub(crate) fn dopri_error<const N: usize>(
    y: &[f64; N],
    y5: &[f64; N],
    err: &[f64; N],
    atol: f64,
    rtol: f64,
) -> f64 {
    (0..N)
        .map(|i| (err[i] / (atol + rtol * y[i].abs().max(y5[i].abs()))).abs())
        .fold(0.0f64, f64::max)
}

/// The factor by which the controller scales the step after an error `e` ([`dopri_error`]):
/// `0.9 e^(-1/5)` within [0.2, 5].
pub(crate) fn dopri_factor(e: f64) -> f64 {
    if e == 0.0 {
        5.0
    } else if e.is_finite() {
        (0.9 * e.powf(-0.2)).clamp(0.2, 5.0)
    } else {
        0.2
    }
}

/// The embedded Runge–Kutta pair of the adaptive method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Pair {
    /// Dormand–Prince 5(4): seven stages, six evaluations a step; the error of the
    /// fourth-order solution in the largest scaled component.
    #[default]
    Dopri5,
    /// Dormand–Prince 8(5,3) (Hairer's DOP853): twelve evaluations a step and far fewer steps
    /// at tight tolerances; the error as Hairer's code measures it (root-mean-square).
    Dop853,
}

/// Options of the adaptive Dormand–Prince method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DopriOptions {
    /// The embedded pair.
    pub pair: Pair,
    /// Absolute tolerance.
    pub atol: f64,
    /// Relative tolerance.
    pub rtol: f64,
    /// The first step tried.
    pub h_init: f64,
    /// The smallest step allowed.
    pub h_min: f64,
    /// The largest step allowed.
    pub h_max: f64,
    /// The largest number of steps.
    pub max_steps: usize,
}

impl Default for DopriOptions {
    fn default() -> DopriOptions {
        DopriOptions {
            pair: Pair::Dopri5,
            atol: 1e-10,
            rtol: 1e-10,
            h_init: 1e-3,
            h_min: 1e-14,
            h_max: f64::INFINITY,
            max_steps: 10_000_000,
        }
    }
}

/// The result of an adaptive integration: the states at the requested times and the work done.
#[derive(Clone, Debug, PartialEq)]
pub struct DopriResult<const N: usize> {
    /// The state at each requested time.
    pub states: Vec<[f64; N]>,
    /// Steps accepted.
    pub accepted: usize,
    /// Steps rejected.
    pub rejected: usize,
    /// The step the controller would try next: continue a run in pieces with it as `h_init`.
    pub h_next: f64,
}

/// Integrates from `t0` through the increasing output times `t_out` with the adaptive
/// Dormand–Prince method of `opts.pair`, stepping exactly onto each output time.
pub fn dopri<const N: usize, F: VectorField<N>>(
    f: &F,
    y0: &[f64; N],
    t0: f64,
    t_out: &[f64],
    opts: &DopriOptions,
) -> Result<DopriResult<N>, IntegrateError> {
    let p = dopri_until(f, y0, t0, t_out, opts)?;
    if p.result.states.len() < t_out.len() {
        return Err(IntegrateError::TooManySteps {
            t: p.t,
            limit: opts.max_steps,
        });
    }
    Ok(p.result)
}

/// Where [`dopri_until`] stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct DopriProgress<const N: usize> {
    /// The states at the output times reached (all of them when the budget sufficed), the step
    /// counts and the next step.
    pub result: DopriResult<N>,
    /// The time reached.
    pub t: f64,
    /// The state there.
    pub y: [f64; N],
}

/// [`dopri`] that stops when its budget of `opts.max_steps` steps is spent, returning how far it
/// got, so that a caller can judge the pace (a stiff problem) and continue or refuse.
pub fn dopri_until<const N: usize, F: VectorField<N>>(
    f: &F,
    y0: &[f64; N],
    t0: f64,
    t_out: &[f64],
    opts: &DopriOptions,
) -> Result<DopriProgress<N>, IntegrateError> {
    check_state(y0)?;
    for (v, what) in [
        (opts.atol, "the absolute tolerance"),
        (opts.rtol, "the relative tolerance"),
        (opts.h_init, "the initial step"),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(IntegrateError::BadStep { value: v, what });
        }
    }
    let mut t = t0;
    let mut y = *y0;
    let mut h = opts.h_init;
    let mut out = Vec::with_capacity(t_out.len());
    let (mut accepted, mut rejected) = (0usize, 0usize);
    let mut k1 = f.rhs(&y);
    'outputs: for &target in t_out {
        while t < target {
            if accepted + rejected >= opts.max_steps {
                break 'outputs;
            }
            let remaining = target - t;
            let step = h.min(opts.h_max).min(remaining);
            let hits = step >= remaining;
            let (y1, e, last, factor) = match opts.pair {
                Pair::Dopri5 => {
                    let (y5, err, k7) = dopri_stages(f, &y, step, k1);
                    let e = dopri_error(&y, &y5, &err, opts.atol, opts.rtol);
                    (y5, e, k7, dopri_factor(e))
                }
                Pair::Dop853 => {
                    let (y8, err5, err3, last) = dop853::stages(f, &y, step, k1);
                    let e = dop853::error(&y, &y8, (&err5, &err3), step, (opts.atol, opts.rtol));
                    (y8, e, last, dop853::factor(e))
                }
            };
            let ok = e <= 1.0 && y1.iter().all(|v| v.is_finite());
            if ok {
                t = if hits { target } else { t + step };
                y = y1;
                k1 = last;
                accepted += 1;
            } else {
                rejected += 1;
            }
            // After a rejection the step only shrinks.
            let proposal = step * if ok { factor } else { factor.min(1.0) };
            // A step shortened to land on an output time says nothing against the current h.
            h = if ok && hits {
                h.max(proposal)
            } else {
                proposal
            }
            .min(opts.h_max);
            if h < opts.h_min {
                return Err(IntegrateError::StepTooSmall { t, h });
            }
        }
        out.push(y);
    }
    Ok(DopriProgress {
        result: DopriResult {
            states: out,
            accepted,
            rejected,
            h_next: h,
        },
        t,
        y,
    })
}

/// A fixed-step method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixedMethod {
    /// Classic RK4.
    Rk4,
    /// Dormand–Prince 5 at a fixed step (the fifth-order solution).
    Dopri5,
    /// The implicit midpoint rule.
    Midpoint,
}

/// Integrates `steps` steps of size `h`, calling `observe(k, &y)` after step `k` (and for `k = 0`
/// before the first). The first error stops the run.
pub fn integrate_fixed<const N: usize, F: VectorField<N>>(
    f: &F,
    method: FixedMethod,
    y0: &[f64; N],
    h: f64,
    steps: usize,
    mut observe: impl FnMut(usize, &[f64; N]),
) -> Result<[f64; N], IntegrateError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(IntegrateError::BadStep {
            value: h,
            what: "the step dt",
        });
    }
    check_state(y0)?;
    let mut y = *y0;
    observe(0, &y);
    for k in 1..=steps {
        y = match method {
            FixedMethod::Rk4 => rk4_step(f, &y, h),
            FixedMethod::Dopri5 => dopri_step(f, &y, h).0,
            FixedMethod::Midpoint => {
                midpoint_step(f, &y, h, 1e-15).map_err(|e| IntegrateError::NewtonFailed {
                    t: (k - 1) as f64 * h,
                    residual: e.residual,
                })?
            }
        };
        observe(k, &y);
    }
    Ok(y)
}

/// The Lie–Poisson splitting of the circulation system on se(2)* with a diagonal mass matrix
/// `diag(I, m₁, m₂)`: `H = Π²/2I + P_x²/2m₁ + P_y²/2m₂`, each part's flow solved exactly (a rotation
/// of P, and two shears), composed by Strang splitting. Every sub-flow is a Hamiltonian flow of the
/// same Poisson bracket, so the method is a Poisson map that keeps the Casimir to round-off; second
/// order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CirculationSplitting {
    /// `M_ΩΩ`.
    pub inertia: f64,
    /// `M_xx`.
    pub m1: f64,
    /// `M_yy`.
    pub m2: f64,
    /// The circulation Γ.
    pub gamma: f64,
}

impl CirculationSplitting {
    fn rotate(&self, y: [f64; 3], t: f64) -> [f64; 3] {
        let w = y[0] / self.inertia;
        let (s, c) = (w * t).sin_cos();
        [y[0], y[1] * c + y[2] * s, -y[1] * s + y[2] * c]
    }

    fn shear_x(&self, y: [f64; 3], t: f64) -> [f64; 3] {
        let vx = y[1] / self.m1;
        [
            y[0] - vx * (y[2] * t + self.gamma * vx * t * t / 2.0),
            y[1],
            y[2] + self.gamma * vx * t,
        ]
    }

    fn shear_y(&self, y: [f64; 3], t: f64) -> [f64; 3] {
        let vy = y[2] / self.m2;
        [
            y[0] + vy * (y[1] * t - self.gamma * vy * t * t / 2.0),
            y[1] - self.gamma * vy * t,
            y[2],
        ]
    }

    /// One Strang step `A(h/2) B(h/2) C(h) B(h/2) A(h/2)`.
    pub fn step(&self, y: &[f64; 3], h: f64) -> [f64; 3] {
        let y = self.rotate(*y, h / 2.0);
        let y = self.shear_x(y, h / 2.0);
        let y = self.shear_y(y, h);
        let y = self.shear_x(y, h / 2.0);
        self.rotate(y, h / 2.0)
    }
}
