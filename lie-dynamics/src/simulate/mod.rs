//! Simulation of a Lie–Poisson system with its path: the momentum equations integrated by a
//! chosen method, the body's pose reconstructed on SE(2) or SE(3) by Lie-group steps, the energy
//! and the Casimirs watched on every kept sample, and every refusal a typed [`SimError`].
//!
//! ```
//! use lie_dynamics::simulate::{Mass, Method, Simulation};
//! use lie_core::{families, Hamiltonian, PoissonTensor, Sign};
//! // A free rigid body, H = ½ μᵀ I⁻¹ μ with I = diag(1, 2, 3).
//! let g = families::so3();
//! let tensor = PoissonTensor::lie_poisson(&g, Sign::Minus, vec!["m1".into(), "m2".into(), "m3".into()])
//!     .unwrap();
//! let mut run = Simulation::new("Body", tensor, Hamiltonian::Kinetic);
//! run.mu0 = vec![1.0, 0.1, 0.0];
//! run.mass = Mass::Values(vec![1.0, 2.0, 3.0]);
//! run.t_end = 10.0;
//! run.method = Method::Midpoint;
//! let (trajectory, warnings) = run.run().unwrap();
//! assert!(warnings.is_empty());
//! // The implicit midpoint rule keeps H and the Casimir |m|² to round-off.
//! let h = trajectory.energies();
//! assert!((h[h.len() - 1] - h[0]).abs() < 1e-13);
//! assert_eq!(trajectory.casimir_names, ["C1"]);
//! ```

use std::ops::ControlFlow;

use lie_core::{families, Hamiltonian, PoissonTensor};

use crate::groups::{LieGroup, Se2Element, So3};

mod decimate;
mod error;
pub mod leaf;
mod lyapunov;
mod pose;
mod run;
mod section;

pub use decimate::Decimate;
pub use error::{SimError, StartCause, Warning, Words};
pub use lyapunov::{Lyapunov, MAX_INTERVALS};
pub use run::{DynField, EnsembleRun, Start};
pub use section::{Crossing, Direction, MAX_CROSSINGS};

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Classic RK4, fixed step; on SE(3) the pose by RKMK4 on the same stages.
    Rk4,
    /// Adaptive Dormand–Prince 5(4), output every `dt`; on SE(3) the attitude as a unit
    /// quaternion.
    Dopri,
    /// Adaptive Dormand–Prince 8(5,3) (Hairer's DOP853), as [`Method::Dopri`] otherwise: the
    /// method for tight tolerances.
    Dop853,
    /// Implicit midpoint, fixed step, Newton on the exact Jacobian; on SE(3) the pose by the
    /// Cayley map of the midpoint velocity (the rule itself, written on the group).
    Midpoint,
    /// The exact-subflow splitting (circulation on se(2) with a diagonal mass matrix).
    Splitting,
}

impl Method {
    /// The method's name as the `lie` command spells it: `rk4`, `dopri`, `dop853`,
    /// `midpoint`, `splitting`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri => "dopri",
            Method::Dop853 => "dop853",
            Method::Midpoint => "midpoint",
            Method::Splitting => "splitting",
        }
    }

    /// Whether the method chooses its own steps (dopri, dop853), `dt` being the output interval.
    pub fn is_adaptive(self) -> bool {
        matches!(self, Method::Dopri | Method::Dop853)
    }
}

/// How the mass matrix of a kinetic Hamiltonian is given.
#[derive(Clone, Debug, PartialEq)]
pub enum Mass {
    /// None given (a polynomial Hamiltonian needs none).
    None,
    /// Diagonal entries, or all `n²` entries row by row.
    Values(Vec<f64>),
    /// The total masses `M = M_body + M_fluid` of a planar body (nine entries row by row, in the
    /// basis (Ω, Vx, Vy)): refused on a system not on se(2).
    Body(Vec<f64>),
}

/// What to simulate, and how. [`Simulation::new`] sets the defaults; the fields are the request.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The system's name, for messages.
    pub name: String,
    /// The Poisson tensor (the algebra's Lie–Poisson tensor, a magnetic term).
    pub tensor: PoissonTensor,
    /// The Hamiltonian.
    pub hamiltonian: Hamiltonian,
    /// The initial momentum, one value per coordinate.
    pub mu0: Vec<f64>,
    /// The final time.
    pub t_end: f64,
    /// The step (the output interval for the adaptive method).
    pub dt: f64,
    /// The method.
    pub method: Method,
    /// Parameter values by name, each parameter of the system once.
    pub params: Vec<(String, f64)>,
    /// The mass matrix, for a kinetic Hamiltonian.
    pub mass: Mass,
    /// Keep every `every`-th step.
    pub every: usize,
    /// Absolute and relative tolerances of the adaptive method.
    pub tol: (f64, f64),
    /// Called with the fraction done, now and then.
    pub progress: Option<fn(f64)>,
    /// On se(2) and se(3), the body's pose too (the default); `false` integrates the momentum
    /// alone.
    pub pose: bool,
}

impl Simulation {
    /// A request for the system `name` with `tensor` and `hamiltonian`: no initial state yet,
    /// to t = 1 with step 0.01 by RK4, no parameters or mass, every step kept, tolerances
    /// 10⁻¹⁰.
    pub fn new(name: impl Into<String>, tensor: PoissonTensor, hamiltonian: Hamiltonian) -> Self {
        Simulation {
            name: name.into(),
            tensor,
            hamiltonian,
            mu0: Vec::new(),
            t_end: 1.0,
            dt: 0.01,
            method: Method::Rk4,
            params: Vec::new(),
            mass: Mass::None,
            every: 1,
            tol: (1e-10, 1e-10),
            progress: None,
            pose: true,
        }
    }

    /// Runs the simulation and keeps every sample; the warnings come with the trajectory.
    pub fn run(&self) -> Result<(Trajectory, Vec<Warning>), SimError> {
        let mut c = Collect::default();
        let mut t = self.run_into(&mut c)?;
        t.samples = c.samples;
        Ok((t, c.warnings))
    }

    /// Runs the simulation and keeps the samples a figure of `intervals` pixel columns needs
    /// ([`Decimate`]): every sample of a short run, at most `2 + 2 m` per interval of a long one
    /// (`m` the quantities drawn), whatever its length.
    pub fn run_decimated(&self, intervals: usize) -> Result<(Trajectory, Vec<Warning>), SimError> {
        let mut d = Decimate::new(intervals, self.t_end);
        let mut t = self.run_into(&mut d)?;
        let (samples, warnings) = d.finish();
        t.samples = samples;
        Ok((t, warnings))
    }

    /// Checks that `runs` runs of this request keep at most [`MAX_ROWS`] rows together, as an
    /// ensemble collected in memory must; the error gives the `every` that fits.
    pub fn check_ensemble_rows(&self, runs: usize) -> Result<(), SimError> {
        // A step or an end that is no number is each run's to refuse, with its own message.
        if !(self.dt.is_finite() && self.dt > 0.0 && self.t_end.is_finite() && self.t_end >= 0.0) {
            return Ok(());
        }
        let steps = (self.t_end / self.dt).ceil();
        let rows = ((steps / self.every.max(1) as f64).ceil() + 1.0) * runs as f64;
        if rows <= MAX_ROWS as f64 {
            return Ok(());
        }
        // Each run keeps its start and ⌈steps / every⌉ more rows.
        let room = (MAX_ROWS / runs.max(1)).saturating_sub(1);
        if room == 0 {
            return Err(SimError::TooManyRuns { runs });
        }
        Err(SimError::TooManyRows {
            rows,
            limit: MAX_ROWS,
            every: (steps / room as f64).ceil() as u64,
        })
    }

    /// Runs the simulation from each of `starts` (one initial momentum each, in place of
    /// [`Simulation::mu0`]), the system derived, its Casimirs found and its field compiled once;
    /// with the crate's `parallel` feature, the runs share every core. The runs come back in the
    /// order of `starts`, each with its samples and warnings or the reason it was refused.
    pub fn run_ensemble(&self, starts: &[Vec<f64>]) -> Vec<EnsembleRun> {
        let starts: Vec<Start> = starts.iter().cloned().map(Start::from).collect();
        self.run_ensemble_of(&starts)
    }

    /// [`Simulation::run_ensemble`] from starts that may give parameter values of their own
    /// (each in place of the request's value for that name): the system is derived and its
    /// Casimirs found once, and a field compiled for each start with values of its own.
    pub fn run_ensemble_of(&self, starts: &[Start]) -> Vec<EnsembleRun> {
        let n = self.tensor.dim();
        if self.pose && n == 3 && on_se2(&self.tensor) {
            return run::ensemble::<3>(self, starts, pose::run_se2_prepared);
        }
        if self.pose && n == 6 && on_se3(&self.tensor) {
            return run::ensemble::<6>(self, starts, pose::run_se3_prepared);
        }
        macro_rules! dispatch {
            ($($k:literal),*) => {
                match n {
                    $($k => run::ensemble::<$k>(self, starts, run::run_prepared::<$k>),)*
                    _ => starts
                        .iter()
                        .map(|_| Err(SimError::Dimension { system: self.name.clone(), dimension: n }))
                        .collect(),
                }
            };
        }
        dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }

    /// Runs the simulation, handing each kept sample to `sink` as it is made; returns the layout
    /// (a trajectory with no samples).
    pub fn run_into(&self, sink: &mut dyn Sink) -> Result<Trajectory, SimError> {
        run::rows(self, run::steps(self)?, sink.max_rows())?;
        let n = self.tensor.dim();
        if self.pose && n == 3 && on_se2(&self.tensor) {
            return pose::run_se2(self, sink);
        }
        if self.pose && n == 6 && on_se3(&self.tensor) {
            return pose::run_se3(self, sink);
        }
        macro_rules! dispatch {
            ($($k:literal),*) => {
                match n {
                    $($k => run::run::<$k>(self, sink),)*
                    _ => Err(SimError::Dimension { system: self.name.clone(), dimension: n }),
                }
            };
        }
        dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }
}

/// The most rows a simulation keeps (about 100 MB of CSV); `every` thins longer runs.
pub const MAX_ROWS: usize = 1_000_000;

/// A relative drift of the energy or a Casimir past which a run is stopped: the solution is no
/// longer that of the equations.
pub const MAX_DRIFT: f64 = 0.5;

/// A relative drift past which a run warns (once per quantity).
pub const WARN_DRIFT: f64 = 1e-3;

/// The most steps the adaptive method takes in a run.
pub const MAX_DOPRI_STEPS: usize = 1_000_000;

/// One kept time of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The time.
    pub t: f64,
    /// The momentum μ, one value per coordinate.
    pub mu: Vec<f64>,
    /// The body's pose `(R_θ, x₀)` in the plane, for systems on se(2).
    pub pose: Option<Se2Element>,
    /// The energy H(μ).
    pub energy: f64,
    /// The value of each generating Casimir, in the order of [`Trajectory::casimir_names`].
    pub casimirs: Vec<f64>,
    /// For systems on se(2) with a circulation term: the momentum in the inertial frame,
    /// `Ad*_{g⁻¹} μ + ψ(g)`, which the motion conserves.
    pub spatial_momentum: Option<[f64; 3]>,
    /// The body's pose `(R, x)` in space, for systems on se(3).
    pub pose3: Option<Pose3>,
}

/// A pose in space: the rotation `R` (body to space) and the position `x` of the body's origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3 {
    /// The rotation, row by row.
    pub r: [[f64; 3]; 3],
    /// The position.
    pub x: [f64; 3],
}

impl Pose3 {
    /// The rotation vector of `R` (axis times angle in [0, π]), by the logarithm of SO(3).
    pub fn rotation_vector(&self) -> [f64; 3] {
        let w = So3 { r: self.r }.log();
        [w[0], w[1], w[2]]
    }
}

/// The result of a run: the coordinates' names and one [`Sample`] per kept time.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The names of the coordinates of μ.
    pub coordinates: Vec<String>,
    /// True when every sample has a pose (the system is on se(2)).
    pub has_pose: bool,
    /// True when every sample has a pose in space (the system is on se(3)).
    pub has_pose3: bool,
    /// How many Casimirs every sample carries.
    pub casimir_count: usize,
    /// Their names: the generators as `lie casimirs` lists them at the degree searched (`C2` for
    /// the rigid body's |m|², the second Casimir of degree ≤ 4), in its order.
    pub casimir_names: Vec<String>,
    /// The samples, in time order.
    pub samples: Vec<Sample>,
}

impl Trajectory {
    /// The columns of the table: `t, <coordinates>, [x, y, theta | x, y, z, rx, ry, rz,] H,
    /// <casimirs>`.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["t".to_string()];
        c.extend(self.coordinates.iter().cloned());
        if self.has_pose {
            c.extend(["x", "y", "theta"].map(String::from));
        }
        if self.has_pose3 {
            c.extend(["x", "y", "z", "rx", "ry", "rz"].map(String::from));
        }
        c.push("H".into());
        c.extend(self.casimir_names.iter().cloned());
        c
    }

    /// One sample as a row of the table, in the order of [`Trajectory::columns`].
    pub fn row(&self, s: &Sample) -> Vec<f64> {
        let mut r = vec![s.t];
        r.extend_from_slice(&s.mu);
        if let Some(g) = s.pose.filter(|_| self.has_pose) {
            r.extend([g.x[0], g.x[1], g.theta]);
        }
        if let Some(g) = s.pose3.filter(|_| self.has_pose3) {
            r.extend(g.x);
            r.extend(g.rotation_vector());
        }
        r.push(s.energy);
        r.extend_from_slice(&s.casimirs);
        r
    }

    /// The times.
    pub fn times(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.t).collect()
    }

    /// The values of coordinate `i` of μ.
    pub fn coordinate(&self, i: usize) -> Vec<f64> {
        self.samples.iter().map(|s| s.mu[i]).collect()
    }

    /// The energies.
    pub fn energies(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.energy).collect()
    }

    /// The values of Casimir `k` (from 0), if the run has it.
    pub fn casimir(&self, k: usize) -> Option<Vec<f64>> {
        (k < self.casimir_count).then(|| self.samples.iter().map(|s| s.casimirs[k]).collect())
    }

    /// The poses in space, for a system on se(3).
    pub fn poses3(&self) -> Option<Vec<Pose3>> {
        self.samples.iter().map(|s| s.pose3).collect()
    }

    /// The poses, for a system on se(2).
    pub fn poses(&self) -> Option<Vec<Se2Element>> {
        self.samples.iter().map(|s| s.pose).collect()
    }
}

/// True when the tensor lives on se(2) in the basis `Omega, Vx, Vy` (up to the names).
pub fn on_se2(tensor: &PoissonTensor) -> bool {
    tensor
        .algebra()
        .is_some_and(|a| a.renamed(["Omega", "Vx", "Vy"]) == Ok(families::se2()))
}

/// True when the tensor lives on se(3) in the basis of rotations `e1, e2, e3` and translations
/// `t1, t2, t3` (up to the names): `[e_i, e_j] = ε_ijk e_k`, `[e_i, t_j] = ε_ijk t_k`.
pub fn on_se3(tensor: &PoissonTensor) -> bool {
    tensor
        .algebra()
        .is_some_and(|a| a.renamed(["e1", "e2", "e3", "t1", "t2", "t3"]) == Ok(families::se3()))
}

/// The circulation Γ of a tensor on se(2) whose magnetic term is Γ e_x*∧e_y*, at the given
/// parameter values; `None` when the term has other components.
pub fn circulation_of(tensor: &PoissonTensor, params: &[f64]) -> Option<f64> {
    let m = tensor.magnetic();
    let at = |i: usize, j: usize| m.eval_f64(i, j, params);
    (at(0, 1)? == 0.0 && at(0, 2)? == 0.0)
        .then(|| at(1, 2))
        .flatten()
}

/// Where the samples of a run go as they are made: collected into a [`Trajectory`], or written out
/// as they come (so a reader that stops early stops the run).
pub trait Sink {
    /// Called once, before the first sample, with the run's layout (a trajectory with no samples).
    fn start(&mut self, layout: &Trajectory) -> ControlFlow<()>;
    /// Called with each kept sample; `Break` stops the run (not an error).
    fn sample(&mut self, layout: &Trajectory, s: &Sample) -> ControlFlow<()>;
    /// A warning about the run.
    fn warning(&mut self, warning: &Warning);
    /// The most samples this sink keeps ([`MAX_ROWS`], so a longer run is refused before it
    /// starts with the `every` that fits); `None` for a sink whose memory does not grow with the
    /// run, as [`Decimate`]'s does not.
    fn max_rows(&self) -> Option<usize> {
        Some(MAX_ROWS)
    }
}

/// Collects the samples and the warnings.
#[derive(Default)]
struct Collect {
    samples: Vec<Sample>,
    warnings: Vec<Warning>,
}

impl Sink for Collect {
    fn start(&mut self, _: &Trajectory) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    fn sample(&mut self, _: &Trajectory, s: &Sample) -> ControlFlow<()> {
        self.samples.push(s.clone());
        ControlFlow::Continue(())
    }
    fn warning(&mut self, warning: &Warning) {
        self.warnings.push(warning.clone());
    }
}
