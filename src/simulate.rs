//! Simulation of a system read from a spec file: integrate the momentum equations, reconstruct the
//! body's path on SE(2) (for systems on se(2)), and tabulate energy and Casimirs.

use lie_core::{families, Hamiltonian, Polynomial};
use lie_dynamics::field::CompiledField;
use lie_dynamics::groups::{spatial_momentum, Se2Element};
use lie_dynamics::integrate::{dopri, midpoint_step, rk4_step, CirculationSplitting, DopriOptions};
use lie_spec::SystemModel;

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
    Shape(lie_bodies::Shape),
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
}

/// The result of a run: the coordinates' names and one [`Sample`] per kept time.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The names of the coordinates of μ.
    pub coordinates: Vec<String>,
    /// True when every sample has a pose (the system is on se(2)).
    pub has_pose: bool,
    /// How many Casimirs every sample carries (named `C1`, `C2`, …).
    pub casimir_count: usize,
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
        c.push("H".into());
        c.extend((1..=self.casimir_count).map(|k| format!("C{k}")));
        c
    }

    /// One sample as a row of the table, in the order of [`Trajectory::columns`].
    pub fn row(&self, s: &Sample) -> Vec<f64> {
        let mut r = vec![s.t];
        r.extend_from_slice(&s.mu);
        if let Some(g) = s.pose.filter(|_| self.has_pose) {
            r.extend([g.x[0], g.x[1], g.theta]);
        }
        r.push(s.energy);
        r.extend_from_slice(&s.casimirs);
        r
    }

    /// CSV with a header line.
    pub fn to_csv(&self) -> String {
        let mut out = self.columns().join(",");
        out.push('\n');
        for s in &self.samples {
            let cells: Vec<String> = self.row(s).iter().map(|x| format!("{x}")).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// JSON: `{"columns": [..], "rows": [[..], ..]}`.
    pub fn to_json(&self) -> String {
        let cols: Vec<String> = self
            .columns()
            .iter()
            .map(|c| lie_core::render::json_string(c))
            .collect();
        let rows: Vec<String> = self
            .samples
            .iter()
            .map(|s| {
                let cells: Vec<String> = self
                    .row(s)
                    .iter()
                    .map(|x| {
                        if x.is_finite() {
                            format!("{x}")
                        } else {
                            "null".into()
                        }
                    })
                    .collect();
                format!("[{}]", cells.join(", "))
            })
            .collect();
        format!(
            "{{\"columns\": [{}], \"rows\": [{}]}}\n",
            cols.join(", "),
            rows.join(", ")
        )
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

    /// The poses, for a system on se(2).
    pub fn poses(&self) -> Option<Vec<Se2Element>> {
        self.samples.iter().map(|s| s.pose).collect()
    }
}

/// True when the system lives on se(2) in the basis `Omega, Vx, Vy` (up to the names).
pub fn on_se2(s: &SystemModel) -> bool {
    s.tensor
        .algebra()
        .renamed(["Omega", "Vx", "Vy"])
        .is_ok_and(|a| a == families::se2())
}

/// The circulation Γ of a system on se(2) whose magnetic term is Γ e_x*∧e_y*, at the given
/// parameter values; `None` when the term has other components.
fn circulation_of(s: &SystemModel, params: &[f64]) -> Option<f64> {
    let m = s.tensor.magnetic();
    let at = |i: usize, j: usize| {
        m.constant.get(i, j).to_f64()
            + m.per_parameter
                .iter()
                .zip(params)
                .map(|(f, p)| f.get(i, j).to_f64() * p)
                .sum::<f64>()
    };
    (at(0, 1) == 0.0 && at(0, 2) == 0.0).then(|| at(1, 2))
}

/// Runs a simulation; the error says what is wrong with the request.
pub fn simulate(o: &SimOptions) -> Result<Trajectory, String> {
    let n = o.system.tensor.dim();
    macro_rules! dispatch {
        ($($k:literal),*) => {
            match n {
                $($k => run::<$k>(o),)*
                _ => Err(format!("`lie simulate` handles systems of dimension 1 to 8; `{}` has dimension {n}", o.system.name)),
            }
        };
    }
    dispatch!(1, 2, 3, 4, 5, 6, 7, 8)
}

fn run<const N: usize>(o: &SimOptions) -> Result<Trajectory, String> {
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
    // Parameters, in the system's order.
    for (name, _) in &o.params {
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
    }
    let params: Vec<f64> = coords
        .parameters
        .iter()
        .map(|p| {
            o.params
                .iter()
                .rev()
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
            Some(std::array::from_fn(|i| std::array::from_fn(|k| m[i][k])))
        }
    };
    let eq = s.equations();
    let field = CompiledField::<N>::new(&eq, &params, mass.as_ref()).map_err(|e| e.to_string())?;
    let casimirs: Vec<Polynomial> = s.tensor.casimirs(2).unwrap_or_default();
    let se2 = on_se2(s) && N == 3;
    let gamma = if se2 {
        circulation_of(s, &params)
    } else {
        None
    };
    let mut samples = Vec::new();
    let mut g = Se2Element::IDENTITY;
    let record = |t: f64, mu: &[f64; N], g: &Se2Element, samples: &mut Vec<Sample>| {
        let x = field.layout_point(mu);
        samples.push(Sample {
            t,
            mu: mu.to_vec(),
            pose: se2.then_some(*g),
            energy: field.energy(mu),
            casimirs: casimirs
                .iter()
                .map(|c| c.eval_f64(&x).unwrap_or(f64::NAN))
                .collect(),
            spatial_momentum: gamma
                .filter(|_| se2)
                .map(|gm| spatial_momentum(gm, g, [mu[0], mu[1], mu[2]])),
        });
    };
    let every = o.every.max(1);
    let total = steps_f as usize;
    let advance_g = |g: &mut Se2Element, a: &[f64; N], b: &[f64; N], h: f64| {
        if se2 {
            let mid: [f64; N] = std::array::from_fn(|i| 0.5 * (a[i] + b[i]));
            let xi = field.gradient(&mid);
            *g = g.compose(&Se2Element::exp([h * xi[0], h * xi[1], h * xi[2]]));
        }
    };
    record(0.0, &mu0, &g, &mut samples);
    match o.method {
        Method::Dopri => {
            let times: Vec<f64> = (1..=total)
                .map(|k| (k as f64 * o.dt).min(o.t_end))
                .collect();
            let opts = DopriOptions {
                atol: o.tol.0,
                rtol: o.tol.1,
                h_init: o.dt.min(1e-2),
                ..DopriOptions::default()
            };
            // Integrate output interval by output interval so that the path can follow.
            let mut y = mu0;
            let mut t = 0.0;
            for (k, &tk) in times.iter().enumerate() {
                let res = dopri(&field, &y, t, &[tk], &opts).map_err(|e| e.to_string())?;
                let next = res.states[0];
                advance_g(&mut g, &y, &next, tk - t);
                y = next;
                t = tk;
                if (k + 1) % every == 0 || k + 1 == total {
                    record(t, &y, &g, &mut samples);
                }
                if let Some(p) = o.progress {
                    if k % 1000 == 0 {
                        p(k as f64 / total as f64);
                    }
                }
            }
        }
        Method::Splitting | Method::Rk4 | Method::Midpoint => {
            let split = if o.method == Method::Splitting {
                let m = mass.ok_or("the splitting method needs a kinetic Hamiltonian")?;
                let diagonal = (0..N).all(|i| (0..N).all(|k| i == k || m[i][k] == 0.0));
                let Some(gm) = gamma.filter(|_| diagonal && N == 3) else {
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
            let step = |y: &[f64; N], h: f64| -> Result<[f64; N], String> {
                match (&split, o.method) {
                    (Some(sp), _) => {
                        let y3 = sp.step(&[y[0], y[1], y[2]], h);
                        Ok(std::array::from_fn(|i| y3[i]))
                    }
                    (None, Method::Rk4) => Ok(rk4_step(&field, y, h)),
                    _ => midpoint_step(&field, y, h, 1e-15).map_err(|e| e.to_string()),
                }
            };
            let mut y = mu0;
            for k in 1..=total {
                let h = if k == total {
                    o.t_end - (total - 1) as f64 * o.dt
                } else {
                    o.dt
                };
                let next =
                    step(&y, h).map_err(|e| format!("at t = {}: {e}", (k - 1) as f64 * o.dt))?;
                if let Some(i) = next.iter().position(|v| !v.is_finite()) {
                    return Err(format!(
                        "the solution is no longer finite at t = {} ({} blew up); take a smaller --dt",
                        k as f64 * o.dt,
                        coords.dual[i]
                    ));
                }
                advance_g(&mut g, &y, &next, h);
                y = next;
                if k % every == 0 || k == total {
                    record((k as f64 * o.dt).min(o.t_end), &y, &g, &mut samples);
                }
                if let Some(p) = o.progress {
                    if k % 10_000 == 0 {
                        p(k as f64 / total as f64);
                    }
                }
            }
        }
    }
    Ok(Trajectory {
        coordinates: coords.dual.clone(),
        has_pose: se2,
        casimir_count: casimirs.len(),
        samples,
    })
}
