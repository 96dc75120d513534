//! The command line, as clap reads it: the sub-commands and their arguments.
//!
//! The doc comments are the help text `lie --help` prints, so they are written for the terminal
//! (`<coordinates>` is a placeholder there, not an HTML tag).
#![allow(rustdoc::invalid_html_tags)]

use clap::{Parser, Subcommand, ValueEnum};
use lie::render::Format;

/// Geometric mechanics on Lie algebras, exactly.
#[derive(Parser, Debug)]
#[command(
    name = "lie",
    version,
    about,
    long_about = "Geometric mechanics on Lie algebras, exactly.\n\nWith no sub-command, runs the main job: the planar rigid body in potential flow with circulation (an elliptic cylinder a = 1, b = 0.5, neutrally buoyant in a fluid of density 1, circulation Γ = 1): its derived equations, Casimir and the machine check of the paper."
)]
pub struct Cli {
    /// The sub-command; none runs the main job.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The output formats of `derive` and `casimirs`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum OutFormat {
    /// Plain text with Unicode names (Π, Ω, Γ).
    Text,
    /// LaTeX (\dot{\Pi} = …).
    Latex,
    /// A Python module building the expressions with SymPy.
    Sympy,
    /// JSON, expressions in SymPy syntax.
    Json,
    /// Rust source for a right-hand-side function.
    Rust,
    /// A Julia file: `<name>_rhs!(du, u, p, t)` for DifferentialEquations.jl, the energy, and
    /// the names of `u` and `p`.
    Julia,
}

impl From<OutFormat> for Format {
    fn from(f: OutFormat) -> Format {
        match f {
            OutFormat::Text => Format::Text,
            OutFormat::Latex => Format::Latex,
            OutFormat::Sympy => Format::Sympy,
            OutFormat::Json => Format::Json,
            OutFormat::Rust => Format::Rust,
            OutFormat::Julia => Format::Julia,
        }
    }
}

/// The output formats of the commands that write text or one JSON document (`cohomology`,
/// `stability`, `equilibria`, `continue`).
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum CohomologyFormat {
    /// Plain text.
    Text,
    /// One JSON document (the command's help gives its keys).
    Json,
}

/// The output formats of `lie body`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum BodyFormat {
    /// Plain text, matrices at fixed precision.
    Text,
    /// One JSON object: {"shape": .., "added_mass": [[..], ..], "mass_matrix": [[..], ..], ..}.
    Json,
}

/// The integration methods of `simulate` and `plot`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SimMethod {
    /// Classic RK4, fixed step.
    Rk4,
    /// Adaptive Dormand–Prince 5(4).
    Dopri,
    /// Adaptive Dormand–Prince 8(5,3) (DOP853): fewer steps at tight tolerances.
    Dop853,
    /// Implicit midpoint (keeps quadratic invariants).
    Midpoint,
    /// Exact-subflow Lie–Poisson splitting (circulation on se(2), diagonal mass).
    Splitting,
}

/// The output formats of `simulate`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SimFormat {
    /// Comma-separated values with a header line.
    Csv,
    /// {"columns": [..], "rows": [[..], ..]}.
    Json,
}

/// The shapes `lie body` knows.
#[derive(Subcommand, Clone, Debug)]
pub enum BodyShape {
    /// A circle of radius r.
    Circle {
        /// The radius.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        r: f64,
    },
    /// An ellipse with semi-axes a (along x) and b (closed form).
    Ellipse {
        /// The semi-axis along x.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        a: f64,
        /// The semi-axis along y.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        b: f64,
    },
    /// A flat plate of half-length c along x (closed form).
    Plate {
        /// The half-length.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        c: f64,
    },
    /// The Joukowski airfoil of the circle through 1 with centre (−ε, δ) (conformal map).
    Joukowski {
        /// The thickness parameter ε ≥ 0.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        epsilon: f64,
        /// The camber parameter δ.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        delta: f64,
    },
    /// The Kármán–Trefftz airfoil, trailing-edge angle τ (conformal map).
    KarmanTrefftz {
        /// The thickness parameter ε ≥ 0.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        epsilon: f64,
        /// The camber parameter δ.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        delta: f64,
        /// The trailing-edge angle τ in radians, 0 ≤ τ < π.
        #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
        tau: f64,
    },
    /// A closed polygon from a CSV file of `x,y` lines (panel method).
    Polygon {
        /// The CSV file.
        file: String,
        /// The panels of the fine solve (at least; graded toward the corners). The method also
        /// solves with half as many and reports the difference as the error estimate.
        #[arg(long, default_value_t = 400)]
        panels: usize,
    },
}

/// The arguments of a simulation.
#[derive(clap::Args, Debug)]
pub struct SimArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// The initial momentum, comma-separated (one value per coordinate).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "ensemble")]
    pub mu0: Option<String>,
    /// `lie simulate` from each row of a CSV file instead of --mu0: a header naming the
    /// coordinates, then one initial momentum per row. The system is derived and compiled once
    /// and the runs share every core; the CSV output gains a first column, `run` (the row, from 1).
    #[arg(long, conflicts_with = "mu0")]
    pub ensemble: Option<String>,
    /// The final time.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub t_end: f64,
    /// The step (the output interval for dopri and dop853).
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub dt: f64,
    /// The method.
    #[arg(long, value_enum, default_value = "rk4")]
    pub method: SimMethod,
    /// A parameter value, like Gamma=1 (repeat for several).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian: the diagonal (I,m1,m2) or all entries row by row.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (neutrally buoyant, fluid density 1): ellipse:a,b, circle:r,
    /// joukowski:epsilon,delta, karman-trefftz:epsilon,delta,tau or polygon:FILE.csv.
    #[arg(long)]
    pub body: Option<String>,
    /// Keep every K-th step (K ≥ 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    pub every: u32,
    /// Absolute tolerance of dopri and dop853 [default: 1e-10]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub atol: Option<f64>,
    /// Relative tolerance of dopri and dop853 [default: 1e-10]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub rtol: Option<f64>,
    /// On se(2) and se(3), integrate the momentum alone: no pose columns and no path figure.
    #[arg(long)]
    pub no_pose: bool,
}

/// The sub-commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Validate every item of a spec file: names, antisymmetry, the Jacobi identity, cocycle
    /// conditions, magnetic terms and Hamiltonians. Names the failing pair or triple and the
    /// residual.
    Check(CheckArgs),
    /// Derive the equations of motion of every system in the file (an algebra alone means its
    /// plain Lie–Poisson system with the kinetic Hamiltonian).
    Derive(DeriveArgs),
    /// A basis of the polynomial Casimirs of degree at most D with zero constant term.
    Casimirs(CasimirsArgs),
    /// The second cohomology H²(g, ℝ): its dimension and a basis of cocycle classes. JSON
    /// {"dim_h2": N, "basis": [{"a,b": "value", ..}, ..]}.
    Cohomology(CohomologyArgs),
    /// Integrate a system: the momentum equations, the body's path on SE(2) for systems on se(2),
    /// the energy and the Casimirs. CSV columns: t, <coordinates>, x, y, theta, H, <casimirs>.
    Simulate(SimulateArgs),
    /// A Poincaré section: the times and points where a run crosses a level set `EXPR = VALUE`
    /// of the coordinates, each located to the integrator's tolerance by a root finder on its
    /// own steps (adaptive Dormand–Prince; the momentum alone). CSV `t,<coordinates>`, or JSON
    /// {"system", "where", "crossings": [{"t", "point"}]}.
    Section(SectionArgs),
    /// The largest Lyapunov exponent of a run by Benettin's method: the motion and a tangent
    /// vector (the tangent equation with the exact Jacobian) integrated together, the vector's
    /// growth logged and its length set back to 1 every --interval. Prints the estimate, how far
    /// it stays over the second half of the run, and the estimate along the run (its
    /// convergence); CSV `t,estimate`, or JSON {"system", "method", "interval", "t_end",
    /// "exponent", "spread", "end", "convergence": [{"t", "estimate"}]}.
    Lyapunov(LyapunovArgs),
    /// Simulate as `simulate` does and write the figures as SVG, PNG and PDF: the coordinates and the
    /// drift of H and the Casimirs for any system; the path and the leaves for systems on se(2).
    Plot(PlotArgs),
    /// The masses of a body from its shape: the fluid's added-mass tensor, the conformal centre,
    /// the area, the body's mass and inertia, and M = M_body + M_fluid, in (Ω, Vx, Vy).
    Body(BodyArgs),
    /// The stability of a point, decided exactly: whether it is an equilibrium (the residual),
    /// its symplectic leaf (dimension, and whether it is singular: smaller than the generic one),
    /// the characteristic polynomial of the linearization over ℚ (on the leaf; in all of g* at a
    /// singular point) and the eigenvalues from it, the energy–Casimir test (multipliers, the
    /// definiteness of the second variation; with --conserved, energy–Casimir–momentum), the
    /// higher-order terms of H where the second variation is degenerate, and one verdict with
    /// its reason: nonlinearly stable, spectrally stable, linearly unstable, unstable,
    /// undetermined, or not an equilibrium. Exit 0 whatever the verdict.
    ///
    /// With --body the masses are rounded data: a right-hand side within 16ε·Σ|terms| of 0
    /// counts as vanishing (the tolerance is stated), and a decision the rounding could have made
    /// is undetermined.
    ///
    /// At a point written in names (--at w,0,0, or a parameter not given): the stability
    /// conditions in closed form over the rationals in those names: the equilibrium conditions,
    /// the characteristic polynomial on the leaf, and the spectral stability condition (every
    /// root of q in p(λ) = q(λ²) real and not positive: sign conditions on q's coefficients and
    /// its discriminant, factored), with their assumptions; JSON {"conditions": {"equilibrium":
    /// [...], "spectral": "...", "energy_casimir": null}, ...} in SymPy's syntax.
    ///
    /// --format json gives one object: point, exact, method ("exact"), equilibrium, residual,
    /// data_rounding, residual_tolerance, leaf_dimension, generic_rank, singular, characteristic_polynomial (a polynomial in
    /// `lambda_`, in SymPy's syntax, with exact coefficients), semisimple, eigenvalues ([re, im] pairs), growth (the
    /// largest real part), energy_casimir {multipliers, free_multipliers, space_dimension,
    /// second_variation}, higher_order {order, extremum} or null, verdict and reason.
    Stability(StabilityArgs),
    /// The equilibria on a symplectic leaf — the leaf through a point (--at) or the level set of
    /// the Casimirs' generators (--casimir) — each with its stability as `lie stability` gives it.
    /// Found by Newton's method from 64 deterministic starts; each snapped to a rational point and
    /// judged exactly where the equations vanish there exactly (by the code of `lie stability`,
    /// each point once), numerically otherwise. With --at, only equilibria on leaves of the
    /// dimension of the leaf through that point are listed; a point leaf is its own only
    /// equilibrium.
    ///
    /// --format json gives one object: format_version, system, leaf {casimirs (SymPy
    /// expressions), values (exact)}, method ("exact" when every equilibrium was verified
    /// exactly, "numeric" otherwise) and equilibria: a list of the objects `lie stability
    /// --format json` writes ("method": "exact"), or, for a point judged in floating point,
    /// {point, exact: false, method: "numeric", equilibrium, residual, leaf_dimension,
    /// eigenvalues, energy_casimir {multipliers, second_variation}, verdict}.
    Equilibria(EquilibriaArgs),
    /// A branch of equilibria followed through a parameter or a coordinate (--vary NAME=A..B) by
    /// pseudo-arclength continuation from the equilibrium --at, past folds, until it leaves the
    /// range at either end, meets a pole or closes on itself: every point judged as `lie
    /// stability` judges a point in floating point, the steps kept short where the eigenvalues
    /// move fast, and every change between two points located: the sign changes of the test
    /// functions and the changes of the integer invariants (eigenvalues in the right
    /// half-plane, on the imaginary and the real axis, the inertia of the second variation),
    /// so a double zero is found. Kinds: "fold", "branch point", "Hamiltonian–Hopf",
    /// "collision off the axis", "definiteness". JSON {"system", "parameter", "complete",
    /// "closed", "unlocated": [{"from", "to"}], "branch": [{"value", "point", "verdict",
    /// "eigenvalues"}], "bifurcations": [{"value", "kind", "point"}]}, and "undefined_at" where
    /// a denominator stops the branch; "complete" is false where a change of verdict between two
    /// points could not be located; --out DIR draws the diagram.
    Continue(ContinueArgs),
    /// Print an algebra (typically an extension) as spec text that parses again.
    Extend(ExtendArgs),
}

/// The arguments of `lie check`.
#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
}

/// The arguments of `lie derive`.
#[derive(clap::Args, Debug)]
pub struct DeriveArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// Only this system (or the plain system of this algebra).
    #[arg(long)]
    pub system: Option<String>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: OutFormat,
    /// The mass matrix of a kinetic Hamiltonian, exactly: the diagonal or all entries row by
    /// row, as decimals or fractions (1.5, 3/2, 1e-3). The equations are then expanded in the
    /// coordinates, H = ½ μᵀ M⁻¹ μ; without it they are written in the velocities ∂H/∂μ.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M, as for `lie simulate` (its entries as `lie body` prints
    /// them).
    #[arg(long)]
    pub body: Option<String>,
    /// With --format latex: a whole document (article class, amsmath) instead of the display
    /// math alone.
    #[arg(long)]
    pub standalone: bool,
}

/// The arguments of `lie casimirs`.
#[derive(clap::Args, Debug)]
pub struct CasimirsArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// Only this system (or the plain system of this algebra).
    #[arg(long)]
    pub system: Option<String>,
    /// The largest total degree (in the coordinates and the parameters).
    #[arg(long)]
    pub degree: u32,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: OutFormat,
}

/// The arguments of `lie cohomology`.
#[derive(clap::Args, Debug)]
pub struct CohomologyArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// Only this algebra.
    #[arg(long)]
    pub algebra: Option<String>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: CohomologyFormat,
}

/// The arguments of `lie simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// What to simulate.
    #[command(flatten)]
    pub run: SimArgs,
    /// The output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: SimFormat,
}

/// Which crossings `lie section` keeps.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SectionDirection {
    /// The expression increasing through the value.
    Up,
    /// The expression decreasing through the value.
    Down,
    /// Both.
    Both,
}

/// The arguments of `lie section`.
#[derive(clap::Args, Debug)]
pub struct SectionArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// The initial momentum, comma-separated (one value per coordinate).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "ensemble")]
    pub mu0: Option<String>,
    /// The sections of many runs instead of --mu0: a CSV file with a header naming the
    /// coordinates, then one initial momentum per row; one output with a first column `run`, and
    /// one figure with a colour per run.
    #[arg(long, conflicts_with = "mu0")]
    pub ensemble: Option<String>,
    /// The level set, `EXPR=VALUE`: a polynomial in the coordinates and parameters, like m2=0.
    #[arg(long = "where", allow_hyphen_values = true)]
    pub level: String,
    /// Which crossings: up (the expression increasing through the value), down, or both.
    #[arg(long, value_enum, default_value = "both")]
    pub direction: SectionDirection,
    /// The final time.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub t_end: f64,
    /// The largest step [default: t_end / 100].
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub dt: Option<f64>,
    /// A parameter value, like Gamma=1 (repeat for several).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian: the diagonal, or all entries row by row.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (as for `lie simulate`).
    #[arg(long)]
    pub body: Option<String>,
    /// Absolute tolerance [default: 1e-12]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub atol: Option<f64>,
    /// Relative tolerance [default: 1e-12]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub rtol: Option<f64>,
    /// The output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: SimFormat,
    /// Also draw the section into this folder (section.svg, .png, .pdf).
    #[arg(long)]
    pub out: Option<String>,
    /// The figure's two coordinates, across and up, like m1,m3 [default: the first two the level
    /// set does not name].
    #[arg(long)]
    pub axes: Option<String>,
}

/// The output formats of `lie lyapunov`.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum LyapunovFormat {
    /// The estimate, its spread and its convergence at a dozen times.
    Text,
    /// `t,estimate` after every renormalization.
    Csv,
    /// One JSON object.
    Json,
}

/// The arguments of `lie lyapunov`.
#[derive(clap::Args, Debug)]
pub struct LyapunovArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// The initial momentum, comma-separated (one value per coordinate).
    #[arg(long, allow_hyphen_values = true)]
    pub mu0: String,
    /// The final time.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub t_end: f64,
    /// The time between two renormalizations of the tangent vector.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub interval: f64,
    /// The method: rk4 (steps of --dt), dopri or dop853 (--atol, --rtol).
    #[arg(long, value_enum, default_value = "dop853")]
    pub method: SimMethod,
    /// The step of rk4 [default: interval / 100].
    #[arg(long, allow_hyphen_values = true, value_parser = crate::input::f64_arg)]
    pub dt: Option<f64>,
    /// A parameter value, like Gamma=1 (repeat for several).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian: the diagonal, or all entries row by row.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (as for `lie simulate`).
    #[arg(long)]
    pub body: Option<String>,
    /// Absolute tolerance of dopri and dop853 [default: 1e-10]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub atol: Option<f64>,
    /// Relative tolerance of dopri and dop853 [default: 1e-10]
    #[arg(long, value_parser = crate::input::f64_arg)]
    pub rtol: Option<f64>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: LyapunovFormat,
    /// Also draw the convergence into this folder (lyapunov.svg, .png, .pdf).
    #[arg(long)]
    pub out: Option<String>,
}

/// The arguments of `lie plot`.
#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    /// What to simulate.
    #[command(flatten)]
    pub run: SimArgs,
    /// The folder to write the figures to.
    #[arg(long, default_value = "out")]
    pub out: String,
    /// Also the phase portrait (three-dimensional systems with one Casimir): the leaf through
    /// --mu0, motions on it to --t-end, and its equilibria marked by their verdict. Values are
    /// read exactly (--mu0, --param, --mass).
    #[arg(long)]
    pub portrait: bool,
}

/// The arguments of `lie body`.
#[derive(clap::Args, Debug)]
pub struct BodyArgs {
    /// The shape.
    #[command(subcommand)]
    pub shape: BodyShape,
    /// The fluid density ρ.
    #[arg(long, default_value_t = 1.0, global = true, value_parser = crate::input::f64_arg)]
    pub rho: f64,
    /// The body's density (default: the fluid's, a neutrally buoyant body).
    #[arg(long, global = true, value_parser = crate::input::f64_arg)]
    pub body_density: Option<f64>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text", global = true)]
    pub format: BodyFormat,
}

/// The arguments of `lie stability`.
#[derive(clap::Args, Debug)]
pub struct StabilityArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// The point, one exact value per coordinate (decimals or fractions: 0,1/3,2.5); or
    /// polynomials in names (0,0,L,0,0,1): then the stability conditions in closed form, in the
    /// point's names and the parameters not given.
    #[arg(long, allow_hyphen_values = true)]
    pub at: String,
    /// A parameter value, exact, like I1=1/3, or a polynomial in the other names, like I2=I1
    /// (repeat for several); a parameter not given stays free (the conditions in closed form).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// A first integral that is not a Casimir, a polynomial in the coordinates and
    /// parameters, like M3 (repeat for several); checked exactly to Poisson-commute with H,
    /// then used in the energy–Casimir–momentum test.
    #[arg(long = "conserved", allow_hyphen_values = true)]
    pub conserved: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian, exactly (the diagonal or all entries).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (systems on se(2)).
    #[arg(long)]
    pub body: Option<String>,
    /// The largest degree of the Casimirs the energy–Casimir test uses.
    #[arg(long, default_value_t = 2)]
    pub degree: u32,
    /// At a point written in names: the plane of two free names and their ranges,
    /// X=A..B,Y=C..D (like w=0..1,Gamma=0..2), in which to draw where the point is spectrally
    /// stable, from the exact condition (with --out; every other name given a value).
    #[arg(long, requires = "out", allow_hyphen_values = true)]
    pub region: Option<String>,
    /// The folder the region's figure goes to (region.svg, .png, .pdf).
    #[arg(long, requires = "region")]
    pub out: Option<String>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: CohomologyFormat,
}

/// The arguments of `lie continue`.
#[derive(clap::Args, Debug)]
pub struct ContinueArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// The equilibrium the branch starts from, one value per coordinate.
    #[arg(long, allow_hyphen_values = true)]
    pub at: String,
    /// What the branch varies and over which range, NAME=A..B: a parameter (every other one
    /// given with --param), or a coordinate (the family of equilibria on which it takes each
    /// value).
    #[arg(long, allow_hyphen_values = true)]
    pub vary: String,
    /// The density of the points: at least this many steps across the range, and at least 64
    /// (the steps are shorter where the eigenvalues move fast; the bifurcations found do not
    /// depend on it).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub steps: u32,
    /// A parameter value, like Gamma=1 (repeat for several).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian (the diagonal or all entries).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (systems on se(2)).
    #[arg(long)]
    pub body: Option<String>,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: CohomologyFormat,
    /// Also draw the diagram into this folder (branch.svg, .png, .pdf).
    #[arg(long)]
    pub out: Option<String>,
}

/// The arguments of `lie equilibria`.
#[derive(clap::Args, Debug)]
pub struct EquilibriaArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The system (or the plain system of an algebra).
    #[arg(long)]
    pub system: String,
    /// A point of the leaf, one exact value per coordinate.
    #[arg(
        long,
        allow_hyphen_values = true,
        conflicts_with = "casimir",
        required_unless_present = "casimir"
    )]
    pub at: Option<String>,
    /// The values of the generating Casimirs (in the order `lie casimirs` lists them), exact.
    #[arg(long, allow_hyphen_values = true)]
    pub casimir: Option<String>,
    /// A parameter value, exact, like I1=1/3 (repeat for several).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// The mass matrix of a kinetic Hamiltonian, exactly (the diagonal or all entries).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "body")]
    pub mass: Option<String>,
    /// A body whose masses give M (systems on se(2)).
    #[arg(long)]
    pub body: Option<String>,
    /// The largest degree of the Casimirs.
    #[arg(long, default_value_t = 2)]
    pub degree: u32,
    /// The output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: CohomologyFormat,
}

/// The arguments of `lie extend`.
#[derive(clap::Args, Debug)]
pub struct ExtendArgs {
    /// The spec file (`-` reads standard input).
    pub file: String,
    /// The algebra to print.
    #[arg(long)]
    pub algebra: String,
}
