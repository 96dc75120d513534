//! Branches of equilibria followed through a parameter or a coordinate by pseudo-arclength
//! continuation, each point judged as `lie stability` judges a point in floating point, and
//! every point where the verdict can change located on the branch.
//!
//! An equilibrium on a level set of the Casimirs is a critical point of `H + Σ λᵢ Cᵢ` there:
//! `∇H + Σ λᵢ ∇Cᵢ = 0`, `Cᵢ = ℓᵢ` (the unknowns μ and λ). Varying a parameter keeps every level;
//! varying a coordinate `μⱼ = s` frees one level (the first that leaves the system regular at the
//! start), so the branch is the family of equilibria on which that coordinate takes each value.
//! The curve `E(μ, λ, s) = 0` is followed by pseudo-arclength steps (a tangent from the bordered
//! Jacobian, a predictor, Newton's corrector on the step's hyperplane), so folds are passed; it
//! is followed until it leaves the range at either end, meets a pole or closes on itself.
//!
//! The steps (`trace.rs`) are bounded by the range (at least 64 across it, or `steps`) and by
//! how far the eigenvalues of the linearization on the leaf move: no more than a quarter of
//! their distance to one another and to 0, or 10⁻³ of the spectral radius, so a window of
//! instability is not stepped over. Between consecutive points (`events.rs`) five test
//! functions are watched, each located where it changes sign by the Illinois method on the
//! chord (every trial point corrected onto the branch): the determinant of the linearization
//! on the leaf (an eigenvalue through 0), the varied quantity's entry of the tangent (a fold),
//! the determinant of the bordered Jacobian (a branch point), the discriminant of `q` in
//! `p(λ) = q(λ²)` (two pairs of eigenvalues meeting) and the determinant of the second
//! variation. And the integer invariants — the numbers of eigenvalues in the right half-plane,
//! on the imaginary axis and on the real axis, and the inertia of the second variation — are
//! compared: where they differ and no test changes sign (a double zero: two pairs through 0 at
//! once), the change is located by bisection. A change of verdict between two points that no
//! located change explains is reported as unlocated, and the branch as incomplete.

use lie_core::stability::Verdict;
use lie_core::{Equations, Hamiltonian, PoissonTensor, Polynomial};
use nalgebra::{DMatrix, DVector};

use crate::equilibria::Problem;
use path::System;

mod events;
mod exact;
mod path;
mod trace;

pub use exact::{branch_casimirs, exact_value, exact_values, ExactRoot, ExactValue, WrittenValue};

/// What a branch varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vary {
    /// The parameter of this index (in the tensor's coordinates).
    Parameter(usize),
    /// The coordinate of this index.
    Coordinate(usize),
}

impl Vary {
    /// The parameter or else the coordinate of `c` named `name`; the error (of the system
    /// `system`) lists the names there are.
    pub fn named(c: &lie_core::Coordinates, name: &str, system: &str) -> Result<Vary, String> {
        if let Some(r) = c.parameters.iter().position(|p| p == name) {
            return Ok(Vary::Parameter(r));
        }
        if let Some(j) = c.dual.iter().position(|p| p == name) {
            return Ok(Vary::Coordinate(j));
        }
        Err(format!(
            "`{name}` is not a parameter or a coordinate of `{system}`; its parameters are {}, \
             its coordinates {}",
            if c.parameters.is_empty() {
                "none".to_string()
            } else {
                c.parameters.join(", ")
            },
            c.dual.join(", ")
        ))
    }
}

/// What kind of point a bifurcation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The branch turns back in the varied quantity (an eigenvalue through 0, the tangent
    /// perpendicular to the varied quantity).
    Fold,
    /// Another branch crosses this one (an eigenvalue through 0, the bordered Jacobian
    /// singular): a pitchfork or a transcritical point, or several pairs through 0 at once.
    BranchPoint,
    /// Two pairs of imaginary eigenvalues meet and leave the imaginary axis, or return to it
    /// (a Krein collision).
    HamiltonianHopf,
    /// Two pairs of eigenvalues meet off the imaginary axis: the stability does not change.
    Collision,
    /// The second variation on the leaf changes definiteness: the energy–Casimir verdict
    /// changes.
    Definiteness,
}

impl Kind {
    /// The kind's name in the command's output: `fold`, `branch point`, `Hamiltonian–Hopf`,
    /// `collision off the axis`, `definiteness`.
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Fold => "fold",
            Kind::BranchPoint => "branch point",
            Kind::HamiltonianHopf => "Hamiltonian–Hopf",
            Kind::Collision => "collision off the axis",
            Kind::Definiteness => "definiteness",
        }
    }

    /// What the kind means, for a reader of the text output.
    pub fn description(self) -> &'static str {
        match self {
            Kind::Fold => "the branch turns back (an eigenvalue through 0)",
            Kind::BranchPoint => "another branch crosses (an eigenvalue through 0)",
            Kind::HamiltonianHopf => "a Krein collision: two pairs meet on the imaginary axis",
            Kind::Collision => "two pairs of eigenvalues meet off the imaginary axis",
            Kind::Definiteness => "the second variation changes definiteness",
        }
    }
}

/// One point of a branch.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchPoint {
    /// The varied quantity's value.
    pub value: f64,
    /// The equilibrium.
    pub point: Vec<f64>,
    /// Its verdict.
    pub verdict: Verdict,
    /// The eigenvalues of its linearization on the leaf, largest real part first.
    pub eigenvalues: Vec<(f64, f64)>,
}

/// A point where the verdict can change, located on the branch.
#[derive(Clone, Debug, PartialEq)]
pub struct Bifurcation {
    /// The varied quantity's value there.
    pub value: f64,
    /// Its kind.
    pub kind: Kind,
    /// The equilibrium there.
    pub point: Vec<f64>,
}

/// A branch followed.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    /// Its points in the order followed.
    pub points: Vec<BranchPoint>,
    /// The points located between them where the verdict can change, in the order followed.
    pub bifurcations: Vec<Bifurcation>,
    /// The Casimir whose level is free along a branch in a coordinate.
    pub freed: Option<usize>,
    /// Whether the branch was followed to where it leaves the range (at its end, or at its
    /// start after a fold) or closes on itself, with every change between its points located
    /// (`false`: the steps ran out, the equations are undefined ahead, the eigenvalues are not
    /// resolved, or a change is unlocated).
    pub complete: bool,
    /// Whether the branch closed on itself: its last point is its first.
    pub closed: bool,
    /// The value of the varied parameter ahead of the last point where a denominator vanishes
    /// (the branch stops before it).
    pub undefined: Option<f64>,
    /// The values of consecutive points between which the integer invariants or the verdict
    /// change and the change could not be located.
    pub unlocated: Vec<(f64, f64)>,
    /// The value where the branch stops because the eigenvalues of its points are not resolved
    /// in floating point (they change by as much however short the step: the linearization is
    /// too ill-conditioned for its rounding).
    pub unresolved: Option<f64>,
}

/// A request for a branch.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    /// The Poisson tensor.
    pub tensor: &'a PoissonTensor,
    /// The equations (a polynomial Hamiltonian).
    pub eq: &'a Equations,
    /// The Casimirs whose levels hold the branch on its leaves.
    pub casimirs: &'a [Polynomial],
    /// Every parameter's value; the varied one's is the start of the range.
    pub params: Vec<f64>,
    /// The equilibrium the branch starts from.
    pub mu0: Vec<f64>,
    /// What it varies.
    pub vary: Vary,
    /// The end of the range.
    pub to: f64,
    /// The density of the points: at least this many steps across the range (from 1 to
    /// [`MAX_POINTS`]); the steps are shorter where the eigenvalues move fast, and the
    /// bifurcations found do not depend on it.
    pub steps: usize,
}

/// Why a branch could not be followed.
#[derive(Clone, Debug, PartialEq)]
pub enum ContinuationError {
    /// The Hamiltonian is kinetic: give its mass matrix first.
    Kinetic,
    /// The start has the wrong length, or a value is not finite.
    Start,
    /// The start is no equilibrium.
    NotAnEquilibrium {
        /// The largest |fᵢ| there.
        residual: f64,
    },
    /// The equations are singular at the start: no branch through it in this quantity.
    Singular,
    /// Varying a coordinate needs a Casimir whose level can change along the branch.
    NoCasimir,
    /// A parameter in a denominator is 0 at the start.
    Undefined,
    /// A value left floating point.
    BeyondF64,
    /// The range is empty: its ends are equal.
    EmptyRange,
    /// `steps` is 0 or above [`MAX_POINTS`].
    Steps(usize),
}

impl std::fmt::Display for ContinuationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ContinuationError::Kinetic => {
                write!(f, "a kinetic Hamiltonian needs its mass matrix")
            }
            ContinuationError::Start => write!(
                f,
                "the start needs one finite value per coordinate and per parameter"
            ),
            ContinuationError::NotAnEquilibrium { residual } => write!(
                f,
                "the start is not an equilibrium (the largest entry of the right-hand side is \
                 {residual:e}); start the branch at an equilibrium"
            ),
            ContinuationError::Singular => write!(
                f,
                "the equations of the branch are singular at the start (a bifurcation point, or \
                 a family of equilibria the quantity does not parametrize); start elsewhere"
            ),
            ContinuationError::NoCasimir => write!(
                f,
                "a branch in a coordinate frees the level of a Casimir, and this system has none \
                 that can change along it; vary a parameter"
            ),
            ContinuationError::Undefined => write!(
                f,
                "the equations are undefined at the start: a parameter in a denominator is 0"
            ),
            ContinuationError::BeyondF64 => write!(
                f,
                "a value on the branch is beyond the range of floating point; scale the system"
            ),
            ContinuationError::EmptyRange => write!(
                f,
                "the range is empty: its ends are equal; give A..B with A ≠ B"
            ),
            ContinuationError::Steps(steps) => write!(
                f,
                "{steps} steps: give from 1 to {MAX_POINTS} (the steps set the density of the \
                 table; the bifurcations are the same for any)"
            ),
        }
    }
}

impl std::error::Error for ContinuationError {}

/// The search's resolution: in one step an eigenvalue of the linearization on the leaf moves
/// by at most a quarter of its distance to the others and to 0, and never needs to move less
/// than this fraction of the largest spectral radius on the branch so far. A change whose
/// eigenvalues leave and return within one step by less than that is beyond the search.
pub const RESOLUTION: f64 = 1e-2;

/// The most points a branch keeps, whatever `steps` says.
pub const MAX_POINTS: usize = 100_000;

/// The multipliers λ with `∇H + Σ λᵢ ∇Cᵢ = 0` at the start, by least squares.
fn multipliers(prob: &Problem, mu: &[f64]) -> Option<Vec<f64>> {
    let (n, k) = (prob.n, prob.cas.len());
    if k == 0 {
        return Some(Vec::new());
    }
    let at = prob.point(mu);
    let g = DMatrix::from_fn(n, k, |j, i| Problem::ev(&prob.grad_c[i][j], &at));
    let gh = DVector::from_fn(n, |j, _| -Problem::ev(&prob.grad_h[j], &at));
    let svd = crate::equilibria::svd(g, true, true)?;
    Some(svd.solve(&gh, 1e-12).ok()?.iter().copied().collect())
}

/// Follows the branch of `req` from its start to `req.to`.
pub fn follow(req: &Request) -> Result<Branch, ContinuationError> {
    let Hamiltonian::Polynomial(h) = req.eq.hamiltonian() else {
        return Err(ContinuationError::Kinetic);
    };
    let (n, k) = (req.tensor.dim(), req.casimirs.len());
    let c = req.tensor.coordinates();
    if req.mu0.len() != n
        || req.params.len() != c.parameters.len()
        || !req.mu0.iter().chain(&req.params).all(|v| v.is_finite())
        || !req.to.is_finite()
    {
        return Err(ContinuationError::Start);
    }
    if req.steps == 0 || req.steps > MAX_POINTS {
        return Err(ContinuationError::Steps(req.steps));
    }
    let mut prob = Problem::new(
        req.tensor,
        req.eq,
        h,
        req.casimirs,
        req.params.clone(),
        vec![0.0; k],
    );
    let at = prob.point(&req.mu0);
    let entries: Vec<f64> = (0..n)
        .map(|i| Problem::ev(&req.eq.rhs(i), &at).abs())
        .collect();
    // The parameters in a denominator of H, of the equations or of a Casimir.
    let mut in_denominator = vec![false; req.params.len()];
    for p in std::iter::once(h.clone())
        .chain((0..n).map(|i| req.eq.rhs(i)))
        .chain(req.casimirs.iter().cloned())
    {
        for (m, _) in p.terms() {
            for &(v, e) in m.factors() {
                if e < 0 && v >= n && v - n < in_denominator.len() {
                    in_denominator[v - n] = true;
                }
            }
        }
    }
    if entries.iter().any(|v| v.is_nan())
        || (0..req.params.len()).any(|r| in_denominator[r] && req.params[r] == 0.0)
    {
        return Err(ContinuationError::Undefined);
    }
    let residual = entries.into_iter().fold(0.0, f64::max);
    let scale = req.mu0.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    if !residual.is_finite() {
        return Err(ContinuationError::BeyondF64);
    }
    if residual > 1e-9 * scale {
        return Err(ContinuationError::NotAnEquilibrium { residual });
    }
    prob.levels = req
        .casimirs
        .iter()
        .map(|cas| Problem::ev(cas, &at))
        .collect();
    let lam = multipliers(&prob, &req.mu0).ok_or(ContinuationError::BeyondF64)?;
    let from = match req.vary {
        Vary::Parameter(r) => req.params[r],
        Vary::Coordinate(j) => req.mu0[j],
    };
    let dp = match req.vary {
        Vary::Parameter(r) => {
            let p = c.param(r);
            Some((
                prob.grad_h.iter().map(|g| g.derivative(p)).collect(),
                prob.grad_c
                    .iter()
                    .map(|gc| gc.iter().map(|g| g.derivative(p)).collect())
                    .collect(),
                req.casimirs.iter().map(|cas| cas.derivative(p)).collect(),
            ))
        }
        Vary::Coordinate(_) => None,
    };
    if from == req.to {
        return Err(ContinuationError::EmptyRange);
    }
    let mut sys = System {
        prob,
        tensor: req.tensor,
        eq: req.eq,
        n,
        k,
        vary: req.vary,
        freed: None,
        dp,
    };
    let mut y0: Vec<f64> = req.mu0.clone();
    y0.extend(&lam);
    y0.push(from);
    // The branch's equations must be regular at the start: in a coordinate, free the first
    // level that makes them so.
    let regular = |sys: &mut System| {
        let (f, mut jac) = sys.eval(&y0);
        if !f.iter().chain(jac.iter()).all(|v| v.is_finite()) {
            return false;
        }
        // Rows and columns scaled to unit length first: the multipliers' scale is no rank.
        for mut row in jac.row_iter_mut() {
            let norm = row.norm();
            if norm > 0.0 {
                row /= norm;
            }
        }
        for mut col in jac.column_iter_mut() {
            let norm = col.norm();
            if norm > 0.0 {
                col /= norm;
            }
        }
        let Some(svd) = crate::equilibria::svd(jac, false, false) else {
            return false;
        };
        let sv = svd.singular_values;
        let (lo, hi) = (sv.min(), sv.max());
        sv.len() == n + k && lo > 1e-10 * hi.max(1e-300)
    };
    match req.vary {
        Vary::Parameter(_) => {
            if !regular(&mut sys) {
                return Err(ContinuationError::Singular);
            }
        }
        Vary::Coordinate(j) => {
            if k == 0 {
                return Err(ContinuationError::NoCasimir);
            }
            // The Casimirs that change most with μⱼ first (|∂C/∂μⱼ| / ‖∇C‖ at the start): along
            // the family, the level of the one that moves with the coordinate is the one freed.
            let at = sys.prob.point(&req.mu0);
            let score = |i: usize| {
                let g: Vec<f64> = (0..n)
                    .map(|l| Problem::ev(&sys.prob.grad_c[i][l], &at))
                    .collect();
                let norm = g.iter().map(|v| v * v).sum::<f64>().sqrt();
                if norm > 0.0 {
                    g[j].abs() / norm
                } else {
                    0.0
                }
            };
            let mut order: Vec<usize> = (0..k).collect();
            order.sort_by(|&a, &b| score(b).total_cmp(&score(a)).then(a.cmp(&b)));
            sys.freed = order.into_iter().find(|&i| {
                sys.freed = Some(i);
                regular(&mut sys)
            });
            if sys.freed.is_none() {
                return Err(ContinuationError::Singular);
            }
        }
    }
    let y0 = DVector::from_vec(y0);
    let bounds = trace::Bounds {
        from,
        to: req.to,
        steps: req.steps,
        pole: matches!(req.vary, Vary::Parameter(r) if in_denominator[r]),
    };
    let trace::Trace { samples, ending } = trace::trace(&mut sys, &y0, &bounds)?;
    // A closed branch's changes are found on its cycle: the last point is the first, and the
    // step after it the first step.
    let (bifurcations, unlocated) = if ending == trace::Ending::Closed && samples.len() > 2 {
        let mut cycle = samples[1..].to_vec();
        cycle.push(samples[1].clone());
        events::events(&mut sys, &cycle)
    } else {
        events::events(&mut sys, &samples)
    };
    let complete = matches!(
        ending,
        trace::Ending::Reached | trace::Ending::LeftAtStart | trace::Ending::Closed
    ) && unlocated.is_empty();
    Ok(Branch {
        points: samples.into_iter().map(|s| s.point).collect(),
        bifurcations,
        freed: sys.freed,
        complete,
        closed: ending == trace::Ending::Closed,
        undefined: match ending {
            trace::Ending::Undefined(v) => Some(v),
            _ => None,
        },
        unresolved: match ending {
            trace::Ending::Unresolved(v) => Some(v),
            _ => None,
        },
        unlocated,
    })
}
