//! Simulation of a system read from a spec file: integrate the momentum equations, reconstruct the
//! body's path on SE(2) (for systems on se(2)), and tabulate energy and Casimirs.

use std::ops::ControlFlow;

use lie::dynamics::field::CompiledField;
use lie::dynamics::groups::{spatial_momentum, Se2Element};
use lie::dynamics::integrate::{
    dopri_until, midpoint_step, rk4_step, CirculationSplitting, DopriOptions,
};
use lie::exact::{families, Hamiltonian, Polynomial};
use lie::spec_file::SystemModel;

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Classic RK4, fixed step.
    Rk4,
    /// Adaptive Dormand–Prince 5(4), output every `dt`.
    Dopri,
    /// Implicit midpoint, fixed step.
    Midpoint,
    /// The exact-subflow splitting (circulation on se(2) with a diagonal mass matrix).
    Splitting,
}

/// How the mass matrix is given.
#[derive(Clone, Debug, PartialEq)]
pub enum MassSpec {
    /// None given.
    None,
    /// Diagonal entries, or all `n²` entries row by row.
    Values(Vec<f64>),
    /// A neutrally buoyant body of this shape in a fluid of density 1 (systems on se(2)).
    Shape(lie::body::Shape),
}

/// What to simulate.
#[derive(Clone, Debug)]
pub struct SimOptions {
    /// The system.
    pub system: SystemModel,
    /// The initial momentum.
    pub mu0: Vec<f64>,
    /// The final time.
    pub t_end: f64,
    /// The step (the output interval for the adaptive method).
    pub dt: f64,
    /// The method.
    pub method: Method,
    /// Parameter values by name.
    pub params: Vec<(String, f64)>,
    /// The mass matrix.
    pub mass: MassSpec,
    /// Keep every `every`-th step.
    pub every: usize,
    /// Tolerances of the adaptive method.
    pub tol: (f64, f64),
    /// Called with the fraction done, now and then.
    pub progress: Option<fn(f64)>,
}

/// The most rows a simulation keeps (about 100 MB of CSV); `every` thins longer runs.
pub const MAX_ROWS: usize = 1_000_000;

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
    /// The value of each degree-2 Casimir, in the order `lie casimirs` lists them.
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
        use lie::dynamics::groups::LieGroup;
        let q = lie::dynamics::groups::So3 { r: self.r };
        let w = q.log();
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
    /// The columns of the table: `t, <coordinates>, [x, y, theta,] H, C1, …`.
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

    /// The CSV header line, with its newline.
    pub fn csv_header(&self) -> String {
        format!("{}\n", self.columns().join(","))
    }

    /// One sample as a CSV line, with its newline.
    pub fn csv_line(&self, s: &Sample) -> String {
        let cells: Vec<String> = self
            .row(s)
            .iter()
            .map(|x| crate::input::format_f64(*x))
            .collect();
        format!("{}\n", cells.join(","))
    }

    /// CSV with a header line.
    pub fn to_csv(&self) -> String {
        let mut out = self.csv_header();
        for s in &self.samples {
            out.push_str(&self.csv_line(s));
        }
        out
    }

    /// The start of the JSON document, up to the first row: `{"columns": [..], "rows": [`.
    pub fn json_head(&self) -> String {
        let cols: Vec<String> = self
            .columns()
            .iter()
            .map(|c| lie::exact::render::json_string(c))
            .collect();
        format!("{{\"columns\": [{}], \"rows\": [", cols.join(", "))
    }

    /// One sample as a JSON array (a non-finite value is `null`).
    pub fn json_row(&self, s: &Sample) -> String {
        let cells: Vec<String> = self
            .row(s)
            .iter()
            .map(|x| {
                if x.is_finite() {
                    crate::input::format_f64(*x)
                } else {
                    "null".into()
                }
            })
            .collect();
        format!("[{}]", cells.join(", "))
    }

    /// The end of the JSON document.
    pub const JSON_TAIL: &'static str = "]}\n";

    /// JSON: `{"columns": [..], "rows": [[..], ..]}`.
    pub fn to_json(&self) -> String {
        let rows: Vec<String> = self.samples.iter().map(|s| self.json_row(s)).collect();
        format!("{}{}{}", self.json_head(), rows.join(", "), Self::JSON_TAIL)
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

/// True when the system lives on se(2) in the basis `Omega, Vx, Vy` (up to the names).
pub fn on_se2(s: &SystemModel) -> bool {
    s.tensor
        .algebra()
        .is_some_and(|a| a.renamed(["Omega", "Vx", "Vy"]) == Ok(families::se2()))
}

/// True when the system lives on se(3) in the basis of rotations `e1, e2, e3` and translations
/// `t1, t2, t3` (up to the names): `[e_i, e_j] = ε_ijk e_k`, `[e_i, t_j] = ε_ijk t_k`.
pub fn on_se3(s: &SystemModel) -> bool {
    s.tensor
        .algebra()
        .is_some_and(|a| a.renamed(["e1", "e2", "e3", "t1", "t2", "t3"]) == Ok(families::se3()))
}

/// The circulation Γ of a system on se(2) whose magnetic term is Γ e_x*∧e_y*, at the given
/// parameter values; `None` when the term has other components.
pub fn circulation_of(s: &SystemModel, params: &[f64]) -> Option<f64> {
    let m = s.tensor.magnetic();
    let at = |i: usize, j: usize| m.eval_f64(i, j, params);
    (at(0, 1)? == 0.0 && at(0, 2)? == 0.0)
        .then(|| at(1, 2))
        .flatten()
}

/// Where the samples of a run go as they are made: collected into a [`Trajectory`], or written out
/// as they come (so that `lie simulate … | head` stops the run early).
pub trait Sink {
    /// Called once, before the first sample, with the run's layout (a trajectory with no samples).
    fn start(&mut self, layout: &Trajectory) -> ControlFlow<()>;
    /// Called with each kept sample; `Break` stops the run (not an error).
    fn sample(&mut self, layout: &Trajectory, s: &Sample) -> ControlFlow<()>;
    /// A warning about the run (a drift past [`WARN_DRIFT`]).
    fn warning(&mut self, message: &str);
}

/// Collects the samples; warnings go to `warnings`.
#[derive(Default)]
struct Collect {
    samples: Vec<Sample>,
    warnings: Vec<String>,
}

impl Sink for Collect {
    fn start(&mut self, _: &Trajectory) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    fn sample(&mut self, _: &Trajectory, s: &Sample) -> ControlFlow<()> {
        self.samples.push(s.clone());
        ControlFlow::Continue(())
    }
    fn warning(&mut self, message: &str) {
        self.warnings.push(message.to_string());
    }
}

/// Runs a simulation and keeps every sample; the error says what is wrong with the request or
/// why the run was stopped. Warnings are returned with the trajectory.
pub fn simulate(o: &SimOptions) -> Result<(Trajectory, Vec<String>), String> {
    let mut c = Collect::default();
    let mut t = simulate_into(o, &mut c)?;
    t.samples = c.samples;
    Ok((t, c.warnings))
}

/// Runs a simulation, handing each kept sample to `sink`; returns the layout (no samples).
pub fn simulate_into(o: &SimOptions, sink: &mut dyn Sink) -> Result<Trajectory, String> {
    let n = o.system.tensor.dim();
    if n == 3 && on_se2(&o.system) {
        return run_se2(o, sink);
    }
    if n == 6 && on_se3(&o.system) {
        return run_se3(o, sink);
    }
    macro_rules! dispatch {
        ($($k:literal),*) => {
            match n {
                $($k => run::<$k>(o, sink),)*
                _ => Err(format!("`lie simulate` handles systems of dimension 1 to 12; `{}` has dimension {n}", o.system.name)),
            }
        };
    }
    dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
}

/// A relative drift of the energy or a Casimir past which a run is stopped (exit 1): the
/// solution is no longer that of the equations.
pub const MAX_DRIFT: f64 = 0.5;

/// A relative drift past which a run warns (once per quantity).
pub const WARN_DRIFT: f64 = 1e-3;

/// The most steps the adaptive method takes in a run.
pub const MAX_DOPRI_STEPS: usize = 1_000_000;

/// The steps the adaptive method takes between two judgements of its pace.
const DOPRI_SLICE: usize = 20_000;

/// The checked request: the compiled field, the initial state, the Casimirs and the layout.
struct Prepared<const N: usize> {
    field: CompiledField<N>,
    mu0: [f64; N],
    mass: Option<[[f64; N]; N]>,
    casimirs: Vec<Polynomial>,
    casimir_names: Vec<String>,
    params: Vec<f64>,
    steps: usize,
}

fn prepare<const N: usize>(o: &SimOptions) -> Result<Prepared<N>, String> {
    let s = &o.system;
    let coords = s.tensor.coordinates().clone();
    if !(o.dt.is_finite() && o.dt > 0.0) {
        return Err(format!("--dt must be a positive number, got {}", o.dt));
    }
    if !(o.t_end.is_finite() && o.t_end >= 0.0) {
        return Err(format!(
            "--t-end must be a non-negative number, got {}",
            o.t_end
        ));
    }
    if o.mu0.len() != N {
        return Err(format!(
            "--mu0 has {} values but `{}` has {N} coordinates ({})",
            o.mu0.len(),
            s.name,
            coords.dual.join(", ")
        ));
    }
    if let Some(k) = o.mu0.iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "--mu0: the value for {} is not a finite number",
            coords.dual[k]
        ));
    }
    let steps_f = (o.t_end / o.dt).ceil();
    if steps_f > 1e9 {
        return Err(format!(
            "t-end / dt = {steps_f:e} steps; the limit is 10⁹, take a larger --dt"
        ));
    }
    let rows_f = (steps_f / o.every.max(1) as f64).ceil() + 1.0;
    if rows_f > MAX_ROWS as f64 {
        return Err(format!(
            "the output would have {rows_f:e} rows; the limit is {MAX_ROWS}: keep every k-th step \
             with --every {} or more",
            (steps_f / MAX_ROWS as f64).ceil() as u64 + 1
        ));
    }
    let mu0: [f64; N] = std::array::from_fn(|i| o.mu0[i]);
    // Parameters, in the system's order, each given once.
    for (k, (name, _)) in o.params.iter().enumerate() {
        if !coords.parameters.contains(name) {
            return Err(format!(
                "`{name}` is not a parameter of `{}`; its parameters are {}",
                s.name,
                if coords.parameters.is_empty() {
                    "none".to_string()
                } else {
                    coords.parameters.join(", ")
                }
            ));
        }
        if o.params[..k].iter().any(|(n, _)| n == name) {
            return Err(format!(
                "--param {name} is given twice; give each parameter once"
            ));
        }
    }
    let params: Vec<f64> = coords
        .parameters
        .iter()
        .map(|p| {
            o.params
                .iter()
                .find(|(n, _)| n == p)
                .map(|(_, v)| *v)
                .ok_or_else(|| format!("give the parameter with --param {p}=VALUE"))
        })
        .collect::<Result<_, _>>()?;
    if let Some(k) = params.iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "the parameter {} is not a finite number",
            coords.parameters[k]
        ));
    }
    let kinetic = matches!(s.hamiltonian, Hamiltonian::Kinetic);
    let mass: Option<[[f64; N]; N]> = match (&o.mass, kinetic) {
        (MassSpec::None, true) => {
            return Err(
                "a kinetic Hamiltonian needs a mass matrix: --mass with the diagonal (or all entries row by row), or --body ellipse:a,b"
                    .into(),
            )
        }
        (MassSpec::None, false) => None,
        (_, false) => {
            return Err(format!(
                "`{}` has a polynomial Hamiltonian; --mass and --body apply to `hamiltonian kinetic` only",
                s.name
            ))
        }
        (MassSpec::Values(v), true) if v.len() == N => Some(std::array::from_fn(|i| {
            std::array::from_fn(|k| if i == k { v[i] } else { 0.0 })
        })),
        (MassSpec::Values(v), true) if v.len() == N * N => {
            Some(std::array::from_fn(|i| std::array::from_fn(|k| v[i * N + k])))
        }
        (MassSpec::Values(v), true) => {
            return Err(format!(
                "--mass has {} values; give the {N} diagonal entries or all {} entries row by row",
                v.len(),
                N * N
            ))
        }
        (MassSpec::Shape(shape), true) => {
            if N != 3 || !on_se2(s) {
                return Err("--body describes a planar body; it needs a system on se(2)".into());
            }
            let m = shape.masses(1.0, 1.0).map_err(|e| e.to_string())?.total();
            if m.iter().flatten().any(|x| !x.is_finite()) {
                return Err("the body's masses are not finite numbers; give a body of moderate size".into());
            }
            Some(std::array::from_fn(|i| std::array::from_fn(|k| m[i][k])))
        }
    };
    let eq = s.equations();
    let field = CompiledField::<N>::new(&eq, &params, mass.as_ref()).map_err(|e| e.to_string())?;
    // The degree counts the parameters of Λ: a family's quadratic Casimirs (`eps*m1^2 + m2^2`)
    // are of degree 2 plus their parameters'.
    let extra = s.tensor.family().map_or(0, |f| f.parameters().len() as u32);
    let all: Vec<Polynomial> = s.tensor.casimirs(2 + extra).unwrap_or_default();
    // The generators only (no products of lower ones), named by their place in `lie casimirs`.
    let casimirs = lie::casimir_generators(&all, &coords, 2 + extra);
    let casimir_names = casimirs
        .iter()
        .map(|g| {
            all.iter()
                .position(|c| c == g)
                .map_or_else(|| "C?".to_string(), |i| format!("C{}", i + 1))
        })
        .collect();
    Ok(Prepared {
        field,
        mu0,
        mass,
        casimirs,
        casimir_names,
        params,
        steps: steps_f as usize,
    })
}

/// The checks every kept sample passes: finite values, and the energy and Casimirs within
/// [`MAX_DRIFT`] of their initial values (a warning past [`WARN_DRIFT`]).
struct Watch {
    names: Vec<String>,
    initial: Vec<f64>,
    scale: Vec<f64>,
    warned: Vec<bool>,
    method: Method,
    dt: f64,
}

impl Watch {
    fn new(first: &Sample, casimir_names: &[String], o: &SimOptions) -> Result<Watch, String> {
        let mut names = vec!["the energy H".to_string()];
        names.extend(casimir_names.iter().map(|k| format!("the Casimir {k}")));
        let mut initial = vec![first.energy];
        initial.extend_from_slice(&first.casimirs);
        if let Some(k) = initial.iter().position(|x| !x.is_finite()) {
            let big = first.mu.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let tiny = o
                .params
                .iter()
                .filter(|(_, v)| *v != 0.0 && v.abs() < 1e-100)
                .map(|(n, v)| format!("{n} = {v:e}"))
                .collect::<Vec<_>>();
            let why = if !tiny.is_empty() {
                format!(
                    "a parameter is so small that dividing by it leaves floating point ({}); scale the system",
                    tiny.join(", ")
                )
            } else if big > 1e100 {
                format!("the initial momentum is too large for floating point (|μ| up to {big:e}); scale it down")
            } else {
                "a value of the system there is beyond the range of floating point (about 1.8e308); scale the system".to_string()
            };
            return Err(format!(
                "{} is not a finite number at the initial state ({}): {why}",
                names[k], initial[k]
            ));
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

    fn check(&mut self, s: &Sample, sink: &mut dyn Sink) -> Result<(), String> {
        let method = format!("{:?}", self.method).to_lowercase();
        let values = std::iter::once(s.energy).chain(s.casimirs.iter().copied());
        let pose = s.pose.map_or(Vec::new(), |g| vec![g.x[0], g.x[1], g.theta]);
        if s.mu.iter().chain(&pose).any(|x| !x.is_finite()) {
            return Err(format!(
                "the solution is no longer finite at t = {}; take a smaller --dt",
                s.t
            ));
        }
        for (k, v) in values.enumerate() {
            let drift = (v - self.initial[k]).abs() / self.scale[k];
            if !drift.is_finite() || drift > MAX_DRIFT {
                return Err(format!(
                    "{} went from {} to {} by t = {} (relative drift {drift:.1e}, the limit is {MAX_DRIFT}): \
                     {method} with --dt {} does not follow this motion; take a smaller --dt{}",
                    self.names[k],
                    self.initial[k],
                    v,
                    s.t,
                    self.dt,
                    if self.method == Method::Midpoint { "" } else { " or --method midpoint" }
                ));
            }
            if drift > WARN_DRIFT && !self.warned[k] {
                self.warned[k] = true;
                sink.warning(&format!(
                    "{} has drifted by {drift:.1e} (relative) by t = {}; the results are not accurate at this --dt",
                    self.names[k], s.t
                ));
            }
        }
        Ok(())
    }
}

/// The body's velocity ξ = ∇H(μ) carries the pose: `θ̇ = Ω`, `ẋ₀ = R_θ V`. This field integrates
/// the momentum and the pose together, so the path has the order of the method.
struct WithPath<'a> {
    field: &'a CompiledField<3>,
}

impl lie::dynamics::VectorField<6> for WithPath<'_> {
    fn rhs(&self, y: &[f64; 6]) -> [f64; 6] {
        let mu = [y[0], y[1], y[2]];
        let f = self.field.rhs(&mu);
        let xi = self.field.gradient(&mu);
        let (s, c) = y[3].sin_cos();
        [
            f[0],
            f[1],
            f[2],
            xi[0],
            c * xi[1] - s * xi[2],
            s * xi[1] + c * xi[2],
        ]
    }

    fn jacobian(&self, y: &[f64; 6]) -> [[f64; 6]; 6] {
        let mu = [y[0], y[1], y[2]];
        let jf = self.field.jacobian(&mu);
        let xi = self.field.gradient(&mu);
        // ∂ξ/∂μ, the Hessian of H, by central differences (exact for a kinetic Hamiltonian up to
        // round-off; Newton's iteration only needs it approximately).
        let mut hess = [[0.0; 3]; 3];
        for k in 0..3 {
            let e = 1e-6 * (1.0 + mu[k].abs());
            let (mut a, mut b) = (mu, mu);
            a[k] += e;
            b[k] -= e;
            let (ga, gb) = (self.field.gradient(&a), self.field.gradient(&b));
            for i in 0..3 {
                hess[i][k] = (ga[i] - gb[i]) / (2.0 * e);
            }
        }
        let (s, c) = y[3].sin_cos();
        let mut j = [[0.0; 6]; 6];
        for i in 0..3 {
            j[i][..3].copy_from_slice(&jf[i]);
        }
        for k in 0..3 {
            j[3][k] = hess[0][k];
            j[4][k] = c * hess[1][k] - s * hess[2][k];
            j[5][k] = s * hess[1][k] + c * hess[2][k];
        }
        j[4][3] = -s * xi[1] - c * xi[2];
        j[5][3] = c * xi[1] - s * xi[2];
        j
    }
}

/// On se(3): the velocity ξ = ∇H(μ) = (ω, v) in the body frame carries the pose, `Ṙ = R ω̂`,
/// `ẋ = R v`; the state is μ (6), R row by row (9) and x (3), integrated together.
struct WithPath3<'a> {
    field: &'a CompiledField<6>,
}

impl lie::dynamics::VectorField<18> for WithPath3<'_> {
    fn rhs(&self, y: &[f64; 18]) -> [f64; 18] {
        let mu: [f64; 6] = std::array::from_fn(|i| y[i]);
        let f = self.field.rhs(&mu);
        let xi = self.field.gradient(&mu);
        let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
        let r = |i: usize, j: usize| y[6 + 3 * i + j];
        let mut out = [0.0; 18];
        out[..6].copy_from_slice(&f);
        // (R ω̂)_ij = Σ_k R_ik ω̂_kj with ω̂ = [[0, −w3, w2], [w3, 0, −w1], [−w2, w1, 0]].
        let hat = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                out[6 + 3 * i + j] = (0..3).map(|k| r(i, k) * hat[k][j]).sum();
            }
            out[15 + i] = (0..3).map(|k| r(i, k) * v[k]).sum();
        }
        out
    }

    fn jacobian(&self, y: &[f64; 18]) -> [[f64; 18]; 18] {
        // By central differences: Newton's iteration of the midpoint rule needs it only
        // approximately.
        let mut j = [[0.0; 18]; 18];
        for k in 0..18 {
            let e = 1e-6 * (1.0 + y[k].abs());
            let (mut a, mut b) = (*y, *y);
            a[k] += e;
            b[k] -= e;
            let (fa, fb) = (self.rhs(&a), self.rhs(&b));
            for i in 0..18 {
                j[i][k] = (fa[i] - fb[i]) / (2.0 * e);
            }
        }
        j
    }
}

/// A system on se(3): the momentum and the body's pose in space, integrated together.
fn run_se3(o: &SimOptions, sink: &mut dyn Sink) -> Result<Trajectory, String> {
    let p = prepare::<6>(o)?;
    if o.method == Method::Splitting {
        return Err("the splitting method applies to a system on se(2) with a diagonal mass matrix and a magnetic term Γ Vx*∧Vy* only; use rk4, dopri or midpoint".into());
    }
    let layout = Trajectory {
        coordinates: o.system.tensor.coordinates().dual.clone(),
        has_pose: false,
        has_pose3: true,
        casimir_count: p.casimirs.len(),
        casimir_names: p.casimir_names.clone(),
        samples: Vec::new(),
    };
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let aug = WithPath3 { field: &p.field };
    let step = |y: &[f64; 18], h: f64| -> Result<[f64; 18], String> {
        match o.method {
            Method::Rk4 => Ok(rk4_step(&aug, y, h)),
            _ => midpoint_step(&aug, y, h, 1e-15).map_err(|e| e.to_string()),
        }
    };
    let mut watch: Option<Watch> = None;
    let mut record = |t: f64, y: &[f64; 18]| -> Result<ControlFlow<()>, String> {
        let mu: [f64; 6] = std::array::from_fn(|i| y[i]);
        let pose = Pose3 {
            r: std::array::from_fn(|i| std::array::from_fn(|j| y[6 + 3 * i + j])),
            x: [y[15], y[16], y[17]],
        };
        let s = Sample {
            t,
            mu: mu.to_vec(),
            pose: None,
            energy: p.field.energy(&mu),
            casimirs: casimir_values(&p, &mu),
            spatial_momentum: None,
            pose3: Some(pose),
        };
        let w = match &mut watch {
            Some(w) => w,
            None => watch.insert(Watch::new(&s, &p.casimir_names, o)?),
        };
        w.check(&s, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    let mut y0 = [0.0; 18];
    y0[..6].copy_from_slice(&p.mu0);
    (y0[6], y0[10], y0[14]) = (1.0, 1.0, 1.0);
    drive(o, &aug, y0, p.steps, &step, &mut record)?;
    Ok(layout)
}

/// One fixed step `(y, h) ↦ y₁`.
type Step<'a, const M: usize> = dyn Fn(&[f64; M], f64) -> Result<[f64; M], String> + 'a;

/// Keeps the state at a time; `Break` ends the run early.
type Record<'a, const M: usize> = dyn FnMut(f64, &[f64; M]) -> Result<ControlFlow<()>, String> + 'a;

/// The output times `dt, 2 dt, …, t_end`.
fn output_time(o: &SimOptions, k: usize, total: usize) -> f64 {
    if k == total {
        o.t_end
    } else {
        k as f64 * o.dt
    }
}

/// For the implicit midpoint rule: a warning when the step does not resolve the motion at the
/// start, `dt·ω > 2` for ω the largest modulus of an eigenvalue of the linearization there (the
/// rule rotates a mode of frequency ω by 2·atan(dt·ω/2) per step: past π/2, fewer than four steps
/// a period, and towards π the states alias and flip sign, while the quadratic invariants, kept
/// exactly, show nothing).
fn midpoint_resolution<const N: usize, F: lie::dynamics::VectorField<N>>(
    o: &SimOptions,
    f: &F,
    mu0: &[f64; N],
) -> Option<String> {
    if o.method != Method::Midpoint {
        return None;
    }
    let j = f.jacobian(mu0);
    if j.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    // The eigenvalues in floating point (a bounded Schur iteration: this is a warning, not a
    // verdict); where it does not converge, the row-sum norm, which bounds every modulus.
    let m = lie::nalgebra::DMatrix::from_fn(N, N, |a, b| j[a][b]);
    let omega = match lie::nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 1000) {
        Some(schur) => schur
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max),
        None => j
            .iter()
            .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max),
    };
    let r = o.dt * omega;
    (r > 2.0).then(|| {
        format!(
            "--method midpoint with --dt {} does not resolve the motion: dt·ω = {r:.3e} at the start (ω = {omega:.3e}, the largest modulus of an eigenvalue of the linearization there), fewer than four steps a period; the states alias while H and the Casimirs stay exact; take --dt below 2/ω = {:.3e}",
            o.dt,
            2.0 / omega
        )
    })
}

/// Integrates `f` from `y0` with the chosen method (`step` for the fixed-step ones), calling
/// `record` at every kept time; `Break` from `record` ends the run early.
fn drive<const M: usize, F: lie::dynamics::VectorField<M>>(
    o: &SimOptions,
    f: &F,
    y0: [f64; M],
    total: usize,
    step: &Step<'_, M>,
    record: &mut Record<'_, M>,
) -> Result<(), String> {
    let every = o.every.max(1);
    if record(0.0, &y0)?.is_break() {
        return Ok(());
    }
    match o.method {
        Method::Dopri => {
            let times: Vec<f64> = (1..=total).map(|k| output_time(o, k, total)).collect();
            let mut opts = DopriOptions {
                atol: o.tol.0,
                rtol: o.tol.1,
                h_init: o.dt.min(1e-2),
                ..DopriOptions::default()
            };
            // One step budget for the whole run, spent in slices: after each, a run whose pace
            // would take it past the budget is refused at once, and the progress is shown.
            let mut used = 0usize;
            let (mut y, mut t, mut next) = (y0, 0.0, 0usize);
            while next < times.len() {
                opts.max_steps = DOPRI_SLICE.min(MAX_DOPRI_STEPS - used);
                let piece = &times[next..(next + 64).min(times.len())];
                let p = dopri_until(f, &y, t, piece, &opts).map_err(|e| e.to_string())?;
                used += p.result.accepted + p.result.rejected;
                opts.h_init = p.result.h_next;
                for state in &p.result.states {
                    next += 1;
                    if (next % every == 0 || next == total)
                        && record(times[next - 1], state)?.is_break()
                    {
                        return Ok(());
                    }
                }
                (y, t) = (p.y, p.t);
                let projected = used as f64 * o.t_end / t.max(f64::MIN_POSITIVE);
                if next < times.len()
                    && (used >= MAX_DOPRI_STEPS || projected > MAX_DOPRI_STEPS as f64)
                {
                    return Err(format!(
                        "dopri would need about {projected:.1e} steps to reach t = {} (it took {used} to reach t = {t:.3e}, where its step is {:.1e}); the limit is {MAX_DOPRI_STEPS}: the problem is stiff at these tolerances; use --method midpoint, or loosen --atol/--rtol",
                        o.t_end, p.result.h_next
                    ));
                }
                if let Some(pr) = o.progress {
                    pr(t / o.t_end.max(f64::MIN_POSITIVE));
                }
            }
        }
        Method::Splitting | Method::Rk4 | Method::Midpoint => {
            let mut y = y0;
            for k in 1..=total {
                let h = if k == total {
                    o.t_end - (total - 1) as f64 * o.dt
                } else {
                    o.dt
                };
                let next =
                    step(&y, h).map_err(|e| format!("at t = {}: {e}", (k - 1) as f64 * o.dt))?;
                if next.iter().any(|v| !v.is_finite()) {
                    return Err(format!(
                        "the solution is no longer finite at t = {}; take a smaller --dt",
                        k as f64 * o.dt
                    ));
                }
                y = next;
                if (k % every == 0 || k == total)
                    && record(output_time(o, k, total), &y)?.is_break()
                {
                    return Ok(());
                }
                if let Some(p) = o.progress {
                    if k % 10_000 == 0 {
                        p(k as f64 / total as f64);
                    }
                }
            }
        }
    }
    Ok(())
}

fn casimir_values<const N: usize>(p: &Prepared<N>, mu: &[f64; N]) -> Vec<f64> {
    let x = p.field.layout_point(mu);
    p.casimirs
        .iter()
        .map(|c| c.eval_f64(&x).unwrap_or(f64::NAN))
        .collect()
}

/// Any system: the momentum alone.
fn run<const N: usize>(o: &SimOptions, sink: &mut dyn Sink) -> Result<Trajectory, String> {
    let p = prepare::<N>(o)?;
    if o.method == Method::Splitting {
        return Err("the splitting method applies to a system on se(2) with a diagonal mass matrix and a magnetic term Γ Vx*∧Vy* only; use rk4, dopri or midpoint".into());
    }
    let layout = Trajectory {
        coordinates: o.system.tensor.coordinates().dual.clone(),
        has_pose: false,
        has_pose3: false,
        casimir_count: p.casimirs.len(),
        casimir_names: p.casimir_names.clone(),
        samples: Vec::new(),
    };
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    let step = |y: &[f64; N], h: f64| -> Result<[f64; N], String> {
        match o.method {
            Method::Rk4 => Ok(rk4_step(&p.field, y, h)),
            _ => midpoint_step(&p.field, y, h, 1e-15).map_err(|e| e.to_string()),
        }
    };
    let mut watch: Option<Watch> = None;
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let mut record = |t: f64, mu: &[f64; N]| -> Result<ControlFlow<()>, String> {
        let s = Sample {
            t,
            mu: mu.to_vec(),
            pose: None,
            energy: p.field.energy(mu),
            casimirs: casimir_values(&p, mu),
            spatial_momentum: None,
            pose3: None,
        };
        let w = match &mut watch {
            Some(w) => w,
            None => watch.insert(Watch::new(&s, &p.casimir_names, o)?),
        };
        w.check(&s, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    drive(o, &p.field, p.mu0, p.steps, &step, &mut record)?;
    Ok(layout)
}

/// A system on se(2): the momentum and the body's pose, integrated together.
fn run_se2(o: &SimOptions, sink: &mut dyn Sink) -> Result<Trajectory, String> {
    let p = prepare::<3>(o)?;
    let gamma = circulation_of(&o.system, &p.params);
    let layout = Trajectory {
        coordinates: o.system.tensor.coordinates().dual.clone(),
        has_pose: true,
        has_pose3: false,
        casimir_count: p.casimirs.len(),
        casimir_names: p.casimir_names.clone(),
        samples: Vec::new(),
    };
    let split = if o.method == Method::Splitting {
        let m = p
            .mass
            .ok_or("the splitting method needs a kinetic Hamiltonian")?;
        let diagonal = (0..3).all(|i| (0..3).all(|k| i == k || m[i][k] == 0.0));
        let Some(gm) = gamma.filter(|_| diagonal) else {
            return Err("the splitting method applies to a system on se(2) with a diagonal mass matrix and a magnetic term Γ Vx*∧Vy* only; use rk4, dopri or midpoint".into());
        };
        Some(CirculationSplitting {
            inertia: m[0][0],
            m1: m[1][1],
            m2: m[2][2],
            gamma: gm,
        })
    } else {
        None
    };
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    let aug = WithPath { field: &p.field };
    let step = |y: &[f64; 6], h: f64| -> Result<[f64; 6], String> {
        match (&split, o.method) {
            // The splitting is second order; the pose follows with the exponential of the
            // midpoint velocity, also second order.
            (Some(sp), _) => {
                let (a, b) = ([y[0], y[1], y[2]], sp.step(&[y[0], y[1], y[2]], h));
                let mid: [f64; 3] = std::array::from_fn(|i| 0.5 * (a[i] + b[i]));
                let xi = p.field.gradient(&mid);
                let g = Se2Element::new(y[3], [y[4], y[5]]).compose(&Se2Element::exp([
                    h * xi[0],
                    h * xi[1],
                    h * xi[2],
                ]));
                Ok([b[0], b[1], b[2], g.theta, g.x[0], g.x[1]])
            }
            (None, Method::Rk4) => Ok(rk4_step(&aug, y, h)),
            _ => midpoint_step(&aug, y, h, 1e-15).map_err(|e| e.to_string()),
        }
    };
    let mut watch: Option<Watch> = None;
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let mut record = |t: f64, y: &[f64; 6]| -> Result<ControlFlow<()>, String> {
        let mu = [y[0], y[1], y[2]];
        let g = Se2Element::new(y[3], [y[4], y[5]]);
        let s = Sample {
            t,
            mu: mu.to_vec(),
            pose: Some(g),
            energy: p.field.energy(&mu),
            casimirs: casimir_values(&p, &mu),
            spatial_momentum: gamma.map(|gm| spatial_momentum(gm, &g, mu)),
            pose3: None,
        };
        let w = match &mut watch {
            Some(w) => w,
            None => watch.insert(Watch::new(&s, &p.casimir_names, o)?),
        };
        w.check(&s, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    let y0 = [p.mu0[0], p.mu0[1], p.mu0[2], 0.0, 0.0, 0.0];
    drive(o, &aug, y0, p.steps, &step, &mut record)?;
    Ok(layout)
}
