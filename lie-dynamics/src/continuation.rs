//! Branches of equilibria followed through a parameter or a coordinate by pseudo-arclength
//! continuation, each point judged as `lie stability` judges a point in floating point, and the
//! points where the verdict can change located on the branch.
//!
//! An equilibrium on a level set of the Casimirs is a critical point of `H + Σ λᵢ Cᵢ` there:
//! `∇H + Σ λᵢ ∇Cᵢ = 0`, `Cᵢ = ℓᵢ` (the unknowns μ and λ). Varying a parameter keeps every level;
//! varying a coordinate `μⱼ = s` frees one level (the first that leaves the system regular at the
//! start), so the branch is the family of equilibria on which that coordinate takes each value.
//! The curve `E(μ, λ, s) = 0` is followed by pseudo-arclength steps (a tangent from the bordered
//! Jacobian, a predictor, Newton's corrector on the step's hyperplane), so folds are passed.
//!
//! Three test functions are watched between consecutive points, each located where it changes
//! sign by the Illinois method on the segment (every trial point corrected onto the branch):
//! the determinant of the linearization on the leaf (an eigenvalue through 0: a fold or a branch
//! point), the discriminant of `q` in `p(λ) = q(λ²)` (two pairs of eigenvalues meeting: where
//! they leave the imaginary axis, a Hamiltonian–Hopf point), and the determinant of the second
//! variation on the leaf (where it changes definiteness, the energy–Casimir verdict changes).

use lie_core::conditions::point_conditions_casimirs;
use lie_core::stability::Verdict;
use lie_core::{Equations, Hamiltonian, PoissonTensor, Polynomial, Rational};
use nalgebra::{DMatrix, DVector};

use crate::equilibria::{judged, Problem, Tests};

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
    /// An eigenvalue of the linearization on the leaf passes through 0 (a fold or a branch
    /// point: a pair of eigenvalues moves between the real and the imaginary axis).
    ZeroEigenvalue,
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
    /// The kind's name in the command's output.
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::ZeroEigenvalue => "zero eigenvalue (fold or branch point)",
            Kind::HamiltonianHopf => "Hamiltonian–Hopf (Krein collision)",
            Kind::Collision => "collision of two pairs off the imaginary axis",
            Kind::Definiteness => "change of definiteness of the second variation",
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
    /// The points located between them where a test function changes sign.
    pub bifurcations: Vec<Bifurcation>,
    /// The Casimir whose level is free along a branch in a coordinate.
    pub freed: Option<usize>,
    /// Whether the branch reached the end of the range (`false`: it turned back at a fold
    /// towards the start, the steps ran out, or the equations are undefined ahead).
    pub complete: bool,
    /// The value of the varied parameter ahead of the last point where a denominator vanishes
    /// (the branch stops before it).
    pub undefined: Option<f64>,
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
    /// The number of steps the range is first cut into.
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
        }
    }
}

impl std::error::Error for ContinuationError {}

/// The most points a branch keeps, whatever `steps` says.
pub const MAX_POINTS: usize = 100_000;

/// `∂/∂p` of ∇H, of each ∇Cᵢ and of each Cᵢ.
type ParameterDerivatives = (Vec<Polynomial>, Vec<Vec<Polynomial>>, Vec<Polynomial>);

/// The branch's equations `E(y) = 0` in `y = (μ, λ, s)` and their derivatives.
struct System<'a> {
    prob: Problem<'a>,
    n: usize,
    k: usize,
    vary: Vary,
    freed: Option<usize>,
    /// `∂/∂p` of ∇H, of each ∇Cᵢ and of each Cᵢ (a parameter varied).
    dp: Option<ParameterDerivatives>,
}

impl System<'_> {
    fn set(&mut self, s: f64) {
        if let Vary::Parameter(r) = self.vary {
            self.prob.params[r] = s;
        }
    }

    /// `E(y)` and its Jacobian `(n + k) × (n + k + 1)`.
    fn eval(&mut self, y: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let (n, k) = (self.n, self.k);
        self.set(y[n + k]);
        let (mut f, jx) = self.prob.system(&y[..n + k]);
        let mut jac = DMatrix::zeros(n + k, n + k + 1);
        jac.view_mut((0, 0), (n + k, n + k)).copy_from(&jx);
        let at = self.prob.point(&y[..n]);
        if let Some((dh, dc, dcas)) = &self.dp {
            for j in 0..n {
                let mut v = Problem::ev(&dh[j], &at);
                for i in 0..k {
                    v += y[n + i] * Problem::ev(&dc[i][j], &at);
                }
                jac[(j, n + k)] = v;
            }
            for i in 0..k {
                jac[(n + i, n + k)] = Problem::ev(&dcas[i], &at);
            }
        }
        if let (Vary::Coordinate(j), Some(i)) = (self.vary, self.freed) {
            // The freed level's row: μⱼ − s.
            f[n + i] = y[j] - y[n + k];
            for c in 0..n + k + 1 {
                jac[(n + i, c)] = 0.0;
            }
            jac[(n + i, j)] = 1.0;
            jac[(n + i, n + k)] = -1.0;
        }
        (f, jac)
    }

    /// The unit tangent at `y` oriented along `previous`.
    fn tangent(&mut self, y: &[f64], previous: &DVector<f64>) -> Option<DVector<f64>> {
        let m = self.n + self.k;
        let (_, jac) = self.eval(y);
        let mut b = DMatrix::zeros(m + 1, m + 1);
        b.view_mut((0, 0), (m, m + 1)).copy_from(&jac);
        for c in 0..=m {
            b[(m, c)] = previous[c];
        }
        let mut rhs = DVector::zeros(m + 1);
        rhs[m] = 1.0;
        let t = b.lu().solve(&rhs)?;
        let norm = t.norm();
        (norm.is_finite() && norm > 0.0).then(|| t / norm)
    }

    /// Whether each equation at `y` holds to `tol` of its size: `|Eᵢ| ≤ tol·‖∇Eᵢ‖·s`, with s
    /// the size of the point and the varied quantity (not of the multipliers, which can be
    /// large: a weight of 10¹⁵), so each row is judged as a distance.
    fn holds(&self, f: &DVector<f64>, jac: &DMatrix<f64>, y: &DVector<f64>, tol: f64) -> bool {
        let (n, k) = (self.n, self.k);
        let size = y
            .iter()
            .take(n)
            .chain(std::iter::once(&y[n + k]))
            .fold(1.0f64, |m, v| m.max(v.abs()));
        f.iter().all(|v| v.is_finite())
            && (0..n + k).all(|i| f[i].abs() <= tol * jac.row(i).norm() * size)
    }

    /// Newton's corrector from `guess` on `E(y) = 0` and `d·(y − guess) = 0`.
    fn correct(&mut self, guess: &DVector<f64>, d: &DVector<f64>) -> Option<DVector<f64>> {
        let m = self.n + self.k;
        let mut y = guess.clone();
        let scale = guess.amax().max(1.0);
        for _ in 0..30 {
            let (f, jac) = self.eval(y.as_slice());
            if !f.iter().chain(jac.iter()).all(|v| v.is_finite()) {
                return None;
            }
            // Converged: the equations at round-off (near a branch point, where the bordered
            // Jacobian is nearly singular, Newton's steps stop shrinking fast).
            if self.holds(&f, &jac, &y, 1e-13) && (d.dot(&(&y - guess))).abs() <= 1e-13 * scale {
                return Some(y);
            }
            let mut b = DMatrix::zeros(m + 1, m + 1);
            b.view_mut((0, 0), (m, m + 1)).copy_from(&jac);
            let mut r = DVector::zeros(m + 1);
            r.rows_mut(0, m).copy_from(&f);
            for c in 0..=m {
                b[(m, c)] = d[c];
            }
            r[m] = d.dot(&(&y - guess));
            let step = b.lu().solve(&(-r))?;
            y += &step;
            if !y.iter().all(|v| v.is_finite()) {
                return None;
            }
            if step.amax() <= 1e-13 * scale {
                let (f, jac) = self.eval(y.as_slice());
                return self.holds(&f, &jac, &y, 1e-9).then_some(y);
            }
        }
        let (f, jac) = self.eval(y.as_slice());
        self.holds(&f, &jac, &y, 1e-10).then_some(y)
    }

    /// The verdict and the test functions at `y`.
    fn judge(
        &mut self,
        tensor: &PoissonTensor,
        eq: &Equations,
        y: &[f64],
    ) -> Option<(BranchPoint, Tests)> {
        let (n, k) = (self.n, self.k);
        self.set(y[n + k]);
        let (s, tests) = judged(tensor, eq, &self.prob, &y[..n + k])?;
        Some((
            BranchPoint {
                value: y[n + k],
                point: y[..n].to_vec(),
                verdict: s.verdict,
                eigenvalues: s.eigenvalues,
            },
            tests,
        ))
    }
}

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
    let mut sys = System {
        prob,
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
    let direction = if req.to >= from { 1.0 } else { -1.0 };
    let m = n + k;
    let mut e_s = DVector::zeros(m + 1);
    e_s[m] = direction;
    let mut y = DVector::from_vec(y0.clone());
    let mut t = sys
        .tangent(y.as_slice(), &e_s)
        .ok_or(ContinuationError::Singular)?;
    let span = (req.to - from).abs();
    let ds = span / req.steps.max(1) as f64;
    // The first step advances the varied quantity by about a step of the range, whatever the
    // multipliers' size.
    let mut h = ds / t[m].abs().max(1e-300);
    let h_max = 4.0 * h;
    let (first, mut tests) = sys
        .judge(req.tensor, req.eq, y.as_slice())
        .ok_or(ContinuationError::BeyondF64)?;
    let mut points = vec![first];
    let mut states = vec![y.clone()];
    let mut all_tests = vec![tests];
    let mut complete = span == 0.0;
    let mut undefined = None;
    let limit = (10 * req.steps.max(1) + 100).min(MAX_POINTS);
    while !complete && points.len() < limit && h > 1e-12 * h_max {
        let guess = &y + &t * h;
        let Some(mut next) = sys.correct(&guess, &t) else {
            h *= 0.5;
            continue;
        };
        let s = next[m];
        if matches!(req.vary, Vary::Parameter(r) if in_denominator[r])
            && (s == 0.0 || (s < 0.0) != (y[m] < 0.0))
        {
            // The equations are undefined at 0: the branch ends before it.
            undefined = Some(0.0);
            break;
        }
        if (s - req.to) * direction >= 0.0 {
            // Past the end: land on s = to exactly.
            let mut land = next.clone();
            land[m] = req.to;
            match sys.correct(&land, &e_s) {
                Some(end) => next = end,
                None => {
                    h *= 0.5;
                    continue;
                }
            }
            complete = true;
        } else if (s - from) * direction < -ds {
            // Turned back at a fold, past the start.
            break;
        }
        let Some((point, tst)) = sys.judge(req.tensor, req.eq, next.as_slice()) else {
            return Err(ContinuationError::BeyondF64);
        };
        let Some(tn) = sys.tangent(next.as_slice(), &t) else {
            h *= 0.5;
            continue;
        };
        t = tn;
        y = next;
        tests = tst;
        points.push(point);
        states.push(y.clone());
        all_tests.push(tests);
        h = (h * 1.3).min(h_max);
    }
    let mut bifurcations = Vec::new();
    for which in 0..3u8 {
        let value = |t: &Tests| match which {
            0 => Some(t.det),
            1 => t.disc,
            _ => Some(t.second),
        };
        // Between the last point where the test had a sign and the next where it has the other.
        let mut last: Option<(usize, f64)> = None;
        for (w, t) in all_tests.iter().enumerate() {
            let Some(v) = value(t).filter(|v| *v != 0.0 && v.is_finite()) else {
                continue;
            };
            if let Some((a, va)) = last.filter(|(_, va)| va * v < 0.0) {
                let found = locate(&mut sys, req, &states[a], &states[w], which, va, v);
                let (pa, pb) = (&points[a], &points[w]);
                let kind = match which {
                    0 => Some(Kind::ZeroEigenvalue),
                    1 if unstable(pa) != unstable(pb) => Some(Kind::HamiltonianHopf),
                    1 => Some(Kind::Collision),
                    _ => (definite(pa) != definite(pb)).then_some(Kind::Definiteness),
                };
                if let (Some(found), Some(kind)) = (found, kind) {
                    bifurcations.push(Bifurcation {
                        value: found[m],
                        kind,
                        point: found.as_slice()[..n].to_vec(),
                    });
                }
            }
            last = Some((w, v));
        }
    }
    bifurcations.sort_by(|a, b| (a.value * direction).total_cmp(&(b.value * direction)));
    // A change of definiteness where an eigenvalue passes through 0 is that event's: one entry.
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-8 * a.abs().max(1.0);
    let zeros: Vec<f64> = bifurcations
        .iter()
        .filter(|f| f.kind == Kind::ZeroEigenvalue)
        .map(|f| f.value)
        .collect();
    bifurcations
        .retain(|f| f.kind != Kind::Definiteness || !zeros.iter().any(|z| near(*z, f.value)));
    Ok(Branch {
        points,
        bifurcations,
        freed: sys.freed,
        complete,
        undefined,
    })
}

fn unstable(p: &BranchPoint) -> bool {
    p.verdict == Verdict::Unstable
}

fn definite(p: &BranchPoint) -> bool {
    p.verdict == Verdict::NonlinearlyStable
}

/// The point between `ya` and `yb` on the branch where test function `which` (0 the
/// determinant, 1 the discriminant, 2 the second variation's determinant) vanishes, by the
/// Illinois method on the segment, every trial corrected onto the branch; to 10⁻¹² of the
/// segment.
fn locate(
    sys: &mut System,
    req: &Request,
    ya: &DVector<f64>,
    yb: &DVector<f64>,
    which: u8,
    fa: f64,
    fb: f64,
) -> Option<DVector<f64>> {
    let d = (yb - ya).normalize();
    let test = |sys: &mut System, sigma: f64| -> Option<(f64, DVector<f64>)> {
        let guess = ya + (yb - ya) * sigma;
        let y = sys.correct(&guess, &d)?;
        let (_, t) = sys.judge(req.tensor, req.eq, y.as_slice())?;
        let v = t.raw[which as usize];
        v.is_finite().then_some((v, y))
    };
    let ends = fa.abs().min(fb.abs());
    let (sigma, size) = crate::numeric::illinois(
        |sigma| test(sys, sigma).map(|(v, _)| v),
        (0.0, fa),
        (1.0, fb),
        1e-12,
    )?;
    // A sign change through a pole is no root: the test grows there instead of vanishing.
    if size >= ends {
        return None;
    }
    test(sys, sigma).map(|(_, y)| y)
}

/// A bifurcation's value exactly: a root of a factor of the closed-form conditions of the
/// branch's point written in the varied name.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactValue {
    /// The factor, as a polynomial in the varied quantity alone (in the variable of the
    /// parameter, or in the variable after the layout for a coordinate).
    pub factor: Polynomial,
    /// The root.
    pub root: ExactRoot,
}

/// A root of a factor of degree 1 or 2.
#[derive(Clone, Debug, PartialEq)]
pub enum ExactRoot {
    /// A rational root.
    Rational(Rational),
    /// `(−b + sign·√disc) / (2a)` for the factor `a x² + b x + c`, `disc = b² − 4ac` no square.
    Quadratic {
        /// The leading coefficient.
        a: Rational,
        /// The linear coefficient.
        b: Rational,
        /// The discriminant (positive, no square).
        disc: Rational,
        /// +1 or −1.
        sign: i8,
    },
}

impl ExactRoot {
    /// Its value in floating point.
    pub fn to_f64(&self) -> f64 {
        match self {
            ExactRoot::Rational(r) => r.to_f64(),
            ExactRoot::Quadratic { a, b, disc, sign } => {
                (-b.to_f64() + f64::from(*sign) * disc.to_f64().sqrt()) / (2.0 * a.to_f64())
            }
        }
    }
}

/// The exact value near `value` of a change on a branch whose point does not move but in the
/// varied coordinate: `mu` the point (exact), `params` every parameter's exact value (the varied
/// one's ignored). The point is written in the varied name, its conditions derived over ℚ(name)
/// ([`point_conditions_casimirs`]), and among the factors of the spectral and energy–Casimir
/// conditions of degree 1 or 2 the root nearest `value`, within 10⁻⁶ of it, is returned;
/// `None` where there is none.
pub fn exact_value(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    vary: Vary,
    value: f64,
) -> Option<ExactValue> {
    let c = tensor.coordinates();
    let (n, k) = (tensor.dim(), c.parameters.len());
    if mu.len() != n || params.len() != k {
        return None;
    }
    let constant = |r: &Rational| Polynomial::constant(r.clone());
    let mut point: Vec<Polynomial> = mu.iter().map(constant).collect();
    let (x, names, values): (usize, usize, Vec<(usize, Polynomial)>) = match vary {
        Vary::Parameter(r) => (
            c.param(r),
            0,
            (0..k)
                .filter(|&q| q != r)
                .map(|q| (c.param(q), constant(&params[q])))
                .collect(),
        ),
        Vary::Coordinate(j) => {
            let x = 2 * n + k;
            point[j] = Polynomial::var(x);
            (
                x,
                1,
                (0..k).map(|q| (c.param(q), constant(&params[q]))).collect(),
            )
        }
    };
    let pc = point_conditions_casimirs(tensor, eq, casimirs, &point, names, &values).ok()?;
    let mut factors: Vec<Polynomial> = Vec::new();
    for cond in [
        pc.spectral.as_ref().ok(),
        pc.energy_casimir.as_ref().ok().map(|ec| &ec.definite),
    ]
    .into_iter()
    .flatten()
    {
        for f in cond.factors() {
            if !factors.contains(&f) {
                factors.push(f);
            }
        }
    }
    let tolerance = 1e-6 * value.abs().max(1.0);
    let mut best: Option<(f64, ExactValue)> = None;
    for f in factors {
        // The coefficients in x, low to high; a factor in other variables is none of these.
        let mut coeffs = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        let mut fits = true;
        for (m, coef) in f.terms() {
            match m.factors() {
                [] => coeffs[0] = coeffs[0].clone() + coef.clone(),
                [(v, e)] if *v == x && (1..=2).contains(e) => {
                    coeffs[*e as usize] = coeffs[*e as usize].clone() + coef.clone()
                }
                _ => fits = false,
            }
        }
        if !fits {
            continue;
        }
        let [c0, c1, c2] = coeffs;
        let roots: Vec<ExactRoot> = if c2.is_zero() {
            match (c1.is_zero(), (-c0).checked_div(&c1)) {
                (false, Some(r)) => vec![ExactRoot::Rational(r)],
                _ => Vec::new(),
            }
        } else {
            let disc = c1.clone() * c1.clone() - Rational::integer(4) * c2.clone() * c0;
            if disc.is_negative() {
                Vec::new()
            } else {
                match lie_core::factor::sqrt(&Polynomial::constant(disc.clone()))
                    .and_then(|s| s.eval(&[]))
                {
                    Some(s) => [s.clone(), -s]
                        .into_iter()
                        .filter_map(|s| {
                            (s - c1.clone())
                                .checked_div(&(Rational::integer(2) * c2.clone()))
                                .map(ExactRoot::Rational)
                        })
                        .collect(),
                    None => [1i8, -1]
                        .into_iter()
                        .map(|sign| ExactRoot::Quadratic {
                            a: c2.clone(),
                            b: c1.clone(),
                            disc: disc.clone(),
                            sign,
                        })
                        .collect(),
                }
            }
        };
        for root in roots {
            let gap = (root.to_f64() - value).abs();
            if gap <= tolerance && best.as_ref().is_none_or(|(g, _)| gap < *g) {
                best = Some((
                    gap,
                    ExactValue {
                        factor: f.clone(),
                        root,
                    },
                ));
            }
        }
    }
    best.map(|(_, v)| v)
}

/// The generating Casimirs a branch of `tensor` follows: those of degree ≤ 2, and for a family
/// its parameters' count more (a family's `m1² + eps·m2² + m3²` has degree 3 in its variables).
pub fn branch_casimirs(tensor: &PoissonTensor) -> Result<Vec<Polynomial>, lie_core::CasimirError> {
    let extra = tensor.family().map_or(0, |f| f.parameters().len() as u32);
    let all = tensor.casimirs(2 + extra)?;
    Ok(lie_core::casimir_generators(
        &all,
        tensor.coordinates(),
        2 + extra,
    ))
}

/// The exact value of each bifurcation of `b` ([`exact_value`], in the order of
/// `b.bifurcations`) where the branch's point does not move but in the varied coordinate, from
/// the branch's start `mu` and parameter values `params` exactly; `None` for every bifurcation
/// of a branch whose point moves.
pub fn exact_values(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
    mu: &[Rational],
    params: &[Rational],
    vary: Vary,
    b: &Branch,
) -> Vec<Option<ExactValue>> {
    let Some(first) = b.points.first().map(|p| &p.point) else {
        return b.bifurcations.iter().map(|_| None).collect();
    };
    let still = |i: usize| {
        b.points
            .iter()
            .all(|p| (p.point[i] - first[i]).abs() <= 1e-12 * first[i].abs().max(1.0))
    };
    if !(0..tensor.dim()).all(|i| vary == Vary::Coordinate(i) || still(i)) {
        return b.bifurcations.iter().map(|_| None).collect();
    }
    b.bifurcations
        .iter()
        .map(|f| exact_value(tensor, eq, casimirs, mu, params, vary, f.value))
        .collect()
}

/// An exact value written out: the root and the factor it is a root of, as text and in SymPy's
/// syntax, and the varied quantity's name in the SymPy strings.
#[derive(Clone, Debug, PartialEq)]
pub struct WrittenValue {
    /// The root, like `(-8 + √(432))/(46)`.
    pub text: String,
    /// The factor, like `23·I2² + 8·I2 − 4`.
    pub factor_text: String,
    /// The root in SymPy's syntax, like `(-8 + (432)**(1/2))/(46)` (no function a name of the
    /// system could shadow).
    pub sympy: String,
    /// The factor in SymPy's syntax.
    pub factor_sympy: String,
    /// The varied quantity's name in the SymPy strings.
    pub symbol: String,
}

impl ExactValue {
    /// The value written with the names of `c` and the varied quantity named `name` (the
    /// factor's variable for a coordinate comes after the layout's names).
    pub fn written(&self, c: &lie_core::Coordinates, name: &str) -> WrittenValue {
        use lie_core::render::{render_polynomial, styled_names, Style};
        let mut names: Vec<String> = c.dual.clone();
        names.extend(c.parameters.iter().cloned());
        names.extend(c.gradient.iter().cloned());
        names.push(name.to_string());
        let render = |style: Style| {
            let vars = styled_names(&names, style);
            let num =
                |r: &Rational| render_polynomial(&Polynomial::constant(r.clone()), style, &vars);
            let root = match &self.root {
                ExactRoot::Rational(r) => num(r),
                ExactRoot::Quadratic { a, b, disc, sign } => {
                    // SymPy's form names no function, so no name of the system can shadow it:
                    // (432)**(1/2) (sympify reads 1/2 as a Rational).
                    let root = if style == Style::Sympy {
                        format!("({})**(1/2)", num(disc))
                    } else {
                        format!("√({})", num(disc))
                    };
                    format!(
                        "({} {} {root})/({})",
                        num(&-b.clone()),
                        if *sign > 0 { "+" } else { "-" },
                        num(&(Rational::integer(2) * a.clone()))
                    )
                }
            };
            (root, render_polynomial(&self.factor, style, &vars))
        };
        let (text, factor_text) = render(Style::Text);
        let (sympy, factor_sympy) = render(Style::Sympy);
        let symbol = styled_names(&names, Style::Sympy)
            .pop()
            .expect("the varied name");
        WrittenValue {
            text,
            factor_text,
            sympy,
            factor_sympy,
            symbol,
        }
    }
}
