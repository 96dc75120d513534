//! The body's pose with its momentum: on SE(2) the angle and position integrated with μ by the
//! same method (θ is a coordinate of the whole circle, so `R_θ` is a rotation at every step); on
//! SE(3) by Lie-group steps, so `R` stays a rotation to round-off: RKMK4 on RK4's stages, the
//! Cayley map of the midpoint velocity for the implicit midpoint rule, a unit quaternion under
//! the adaptive method.

use std::ops::ControlFlow;

use super::run::{drive, fixed_step, midpoint_resolution, prepare, Prepared, Watch};
use super::{circulation_of, Method, Pose3, SimError, Simulation, Sink, Trajectory};
use crate::field::CompiledField;
use crate::groups::{spatial_momentum, LieGroup, Se2Element, Se3, So3};
use crate::integrate::{midpoint_step, CirculationSplitting};
use crate::VectorField;

/// The body's velocity ξ = ∇H(μ) carries the pose: `θ̇ = Ω`, `ẋ₀ = R_θ V`. This field integrates
/// the momentum and the pose together, so the path has the order of the method.
struct WithPath<'a> {
    field: &'a CompiledField<3>,
}

impl VectorField<6> for WithPath<'_> {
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

/// The splitting of a system on se(2) with a diagonal mass matrix and a circulation term.
fn splitting(
    o: &Simulation,
    mass: Option<[[f64; 3]; 3]>,
    gamma: Option<f64>,
) -> Result<Option<CirculationSplitting>, SimError> {
    if o.method != Method::Splitting {
        return Ok(None);
    }
    let m = mass.ok_or(SimError::Splitting)?;
    let diagonal = (0..3).all(|i| (0..3).all(|k| i == k || m[i][k] == 0.0));
    let gamma = gamma.filter(|_| diagonal).ok_or(SimError::Splitting)?;
    Ok(Some(CirculationSplitting {
        inertia: m[0][0],
        m1: m[1][1],
        m2: m[2][2],
        gamma,
    }))
}

/// A system on se(2): the momentum and the body's pose, integrated together.
pub(super) fn run_se2(o: &Simulation, sink: &mut dyn Sink) -> Result<Trajectory, SimError> {
    run_se2_prepared(o, prepare::<3>(o)?, sink)
}

/// [`run_se2`] of a prepared request.
pub(super) fn run_se2_prepared(
    o: &Simulation,
    p: Prepared<3>,
    sink: &mut dyn Sink,
) -> Result<Trajectory, SimError> {
    let gamma = circulation_of(&o.tensor, &p.params);
    let layout = p.layout(o, true, false);
    let split = splitting(o, p.mass, gamma)?;
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    let aug = WithPath { field: &p.field };
    let step = |y: &[f64; 6], h: f64| -> Result<[f64; 6], SimError> {
        match &split {
            // The splitting is second order; the pose follows with the exponential of the
            // midpoint velocity, also second order.
            Some(sp) => {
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
            None => fixed_step(o.method, &aug, y, h),
        }
    };
    let mut watch: Option<Watch> = None;
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let mut record = |t: f64, y: &[f64; 6]| -> Result<ControlFlow<()>, SimError> {
        let mu = [y[0], y[1], y[2]];
        let g = Se2Element::new(y[3], [y[4], y[5]]);
        let mut s = p.sample(t, &mu);
        s.pose = Some(g);
        s.spatial_momentum = gamma.map(|gm| spatial_momentum(gm, &g, mu));
        Watch::check(&mut watch, &s, &p.casimir_names, o, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    let y0 = [p.mu0[0], p.mu0[1], p.mu0[2], 0.0, 0.0, 0.0];
    drive(o, &aug, y0, p.steps, &step, &mut record)?;
    Ok(layout)
}

/// `dexp⁻¹` of the left-trivialised exponential, `ξ + ½[u, ξ] + 1/12 [u, [u, ξ]]`: the velocity
/// of `u` in `g = g₀ exp(u)` under `ġ = g ξ`, to the order RKMK4 needs.
fn dexpinv(u: &[f64; 6], xi: &[f64; 6]) -> [f64; 6] {
    let a = Se3::bracket(u, xi);
    let b = Se3::bracket(u, &a);
    std::array::from_fn(|i| xi[i] + 0.5 * a[i] + b[i] / 12.0)
}

/// One step of RKMK4 for `μ̇ = f(μ)`, `ġ = g ∇H(μ)` on SE(3): RK4's stages for μ (the momentum
/// is RK4's own), the pose `g₀ exp(u)` with `u` from the same stages in the algebra.
pub(super) fn rkmk4_step(
    field: &CompiledField<6>,
    mu: &[f64; 6],
    g: &Se3,
    h: f64,
) -> ([f64; 6], Se3) {
    let add = |a: &[f64; 6], s: f64, b: &[f64; 6]| -> [f64; 6] {
        std::array::from_fn(|i| a[i] + s * b[i])
    };
    let scale = |s: f64, a: &[f64; 6]| -> [f64; 6] { std::array::from_fn(|i| s * a[i]) };
    let k1 = field.rhs(mu);
    let u1 = field.gradient(mu);
    let m2 = add(mu, 0.5 * h, &k1);
    let k2 = field.rhs(&m2);
    let u2 = dexpinv(&scale(0.5 * h, &u1), &field.gradient(&m2));
    let m3 = add(mu, 0.5 * h, &k2);
    let k3 = field.rhs(&m3);
    let u3 = dexpinv(&scale(0.5 * h, &u2), &field.gradient(&m3));
    let m4 = add(mu, h, &k3);
    let k4 = field.rhs(&m4);
    let u4 = dexpinv(&scale(h, &u3), &field.gradient(&m4));
    let mu1 =
        std::array::from_fn(|i| mu[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    let u: [f64; 6] =
        std::array::from_fn(|i| h / 6.0 * (u1[i] + 2.0 * u2[i] + 2.0 * u3[i] + u4[i]));
    (mu1, g.compose(&Se3::exp(&u)))
}

/// The implicit midpoint rule for `μ̇ = f(μ)`, `ġ = g ∇H(μ)` on SE(3), written on the group: μ by
/// the rule (Newton on the exact Jacobian of f), then `g₁ = g₀ cay(h ∇H(μ_mid))`, which is what
/// the rule does to the matrix `g`.
pub(super) fn midpoint_se3_step(
    field: &CompiledField<6>,
    mu: &[f64; 6],
    g: &Se3,
    h: f64,
) -> Result<([f64; 6], Se3), crate::integrate::NewtonFailure> {
    let mu1 = midpoint_step(field, mu, h, 1e-15)?;
    let mid: [f64; 6] = std::array::from_fn(|i| 0.5 * (mu[i] + mu1[i]));
    let xi = field.gradient(&mid);
    Ok((
        mu1,
        g.compose(&Se3::cayley(&std::array::from_fn(|i| h * xi[i]))),
    ))
}

/// On se(3) under the adaptive method: μ (6), the attitude as a quaternion q (4) with
/// `q̇ = ½ q ⊗ (0, ω)`, and the position x (3) with `ẋ = R(q) v`.
struct WithQuaternion<'a> {
    field: &'a CompiledField<6>,
}

impl VectorField<13> for WithQuaternion<'_> {
    fn rhs(&self, y: &[f64; 13]) -> [f64; 13] {
        let mu: [f64; 6] = std::array::from_fn(|i| y[i]);
        let f = self.field.rhs(&mu);
        let xi = self.field.gradient(&mu);
        let [qw, qx, qy, qz] = [y[6], y[7], y[8], y[9]];
        let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
        let r = So3::from_quaternion(&[qw, qx, qy, qz]).r;
        let mut out = [0.0; 13];
        out[..6].copy_from_slice(&f);
        out[6] = 0.5 * (-qx * w[0] - qy * w[1] - qz * w[2]);
        out[7] = 0.5 * (qw * w[0] + qy * w[2] - qz * w[1]);
        out[8] = 0.5 * (qw * w[1] + qz * w[0] - qx * w[2]);
        out[9] = 0.5 * (qw * w[2] + qx * w[1] - qy * w[0]);
        for i in 0..3 {
            out[10 + i] = (0..3).map(|k| r[i][k] * v[k]).sum();
        }
        out
    }

    fn jacobian(&self, y: &[f64; 13]) -> [[f64; 13]; 13] {
        // Only the implicit rules need it, and they do not use this field.
        let mut j = [[0.0; 13]; 13];
        for k in 0..13 {
            let e = 1e-6 * (1.0 + y[k].abs());
            let (mut a, mut b) = (*y, *y);
            a[k] += e;
            b[k] -= e;
            let (fa, fb) = (self.rhs(&a), self.rhs(&b));
            for i in 0..13 {
                j[i][k] = (fa[i] - fb[i]) / (2.0 * e);
            }
        }
        j
    }
}

/// The state of a run on se(3) as the drive sees it: μ (6), then for the fixed-step methods R
/// row by row (9) and x (3), for the adaptive one q (4), x (3) and a zero (2).
fn pose_of(method: Method, y: &[f64; 18]) -> Se3 {
    if method.is_adaptive() {
        Se3 {
            rotation: So3::from_quaternion(&[y[6], y[7], y[8], y[9]]),
            t: [y[10], y[11], y[12]],
        }
    } else {
        Se3 {
            rotation: So3 {
                r: std::array::from_fn(|i| std::array::from_fn(|j| y[6 + 3 * i + j])),
            },
            t: [y[15], y[16], y[17]],
        }
    }
}

/// The fixed-step state of μ and a pose.
fn state_of(mu: &[f64; 6], g: &Se3) -> [f64; 18] {
    let mut y = [0.0; 18];
    y[..6].copy_from_slice(mu);
    for i in 0..3 {
        y[6 + 3 * i..9 + 3 * i].copy_from_slice(&g.rotation.r[i]);
    }
    y[15..].copy_from_slice(&g.t);
    y
}

/// The adaptive method's 13 components inside the drive's 18.
struct Padded<'a>(WithQuaternion<'a>);

impl VectorField<18> for Padded<'_> {
    fn rhs(&self, y: &[f64; 18]) -> [f64; 18] {
        let f = self.0.rhs(&std::array::from_fn(|i| y[i]));
        std::array::from_fn(|i| if i < 13 { f[i] } else { 0.0 })
    }
    fn jacobian(&self, y: &[f64; 18]) -> [[f64; 18]; 18] {
        let j = self.0.jacobian(&std::array::from_fn(|i| y[i]));
        std::array::from_fn(|i| {
            std::array::from_fn(|k| if i < 13 && k < 13 { j[i][k] } else { 0.0 })
        })
    }
}

/// A system on se(3): the momentum and the body's pose in space.
pub(super) fn run_se3(o: &Simulation, sink: &mut dyn Sink) -> Result<Trajectory, SimError> {
    run_se3_prepared(o, prepare::<6>(o)?, sink)
}

/// [`run_se3`] of a prepared request.
pub(super) fn run_se3_prepared(
    o: &Simulation,
    p: Prepared<6>,
    sink: &mut dyn Sink,
) -> Result<Trajectory, SimError> {
    if o.method == Method::Splitting {
        return Err(SimError::Splitting);
    }
    let layout = p.layout(o, false, true);
    if sink.start(&layout).is_break() {
        return Ok(layout);
    }
    if let Some(w) = midpoint_resolution(o, &p.field, &p.mu0) {
        sink.warning(&w);
    }
    let step = |y: &[f64; 18], h: f64| -> Result<[f64; 18], SimError> {
        let mu: [f64; 6] = std::array::from_fn(|i| y[i]);
        let g = pose_of(o.method, y);
        let (mu1, g1) = match o.method {
            Method::Rk4 => rkmk4_step(&p.field, &mu, &g, h),
            _ => midpoint_se3_step(&p.field, &mu, &g, h)
                .map_err(|error| SimError::StepFailed { t: 0.0, error })?,
        };
        Ok(state_of(&mu1, &g1))
    };
    let mut watch: Option<Watch> = None;
    let mut record = |t: f64, y: &[f64; 18]| -> Result<ControlFlow<()>, SimError> {
        let mu: [f64; 6] = std::array::from_fn(|i| y[i]);
        let g = pose_of(o.method, y);
        let mut s = p.sample(t, &mu);
        s.pose3 = Some(Pose3 {
            r: g.rotation.r,
            x: g.t,
        });
        Watch::check(&mut watch, &s, &p.casimir_names, o, sink)?;
        Ok(sink.sample(&layout, &s))
    };
    let y0 = if o.method.is_adaptive() {
        let mut y = [0.0; 18];
        y[..6].copy_from_slice(&p.mu0);
        y[6] = 1.0;
        y
    } else {
        state_of(&p.mu0, &Se3::identity())
    };
    let field = Padded(WithQuaternion { field: &p.field });
    drive(o, &field, y0, p.steps, &step, &mut record)?;
    Ok(layout)
}

#[cfg(test)]
mod tests {
    use super::*;
    use lie_core::{families, Equations, Hamiltonian, PoissonTensor, Sign};

    fn kirchhoff() -> CompiledField<6> {
        let names = ["M1", "M2", "M3", "P1", "P2", "P3"]
            .map(String::from)
            .to_vec();
        let t = PoissonTensor::lie_poisson(&families::se3(), Sign::Minus, names).unwrap();
        let eq = Equations::derive(&t, &Hamiltonian::Kinetic);
        let m = std::array::from_fn(|i| {
            std::array::from_fn(|k| {
                if i == k {
                    [1.0, 2.0, 3.0, 1.0, 2.0, 3.0][i]
                } else {
                    0.0
                }
            })
        });
        CompiledField::new(&eq, &[], Some(&m)).unwrap()
    }

    fn orthogonality(r: &[[f64; 3]; 3]) -> f64 {
        let mut worst = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
                worst = worst.max((d - if i == j { 1.0 } else { 0.0 }).abs());
            }
        }
        worst
    }

    /// RKMK4 is of order 4 in the pose (the error falls by about 16 a halving of the step) and
    /// keeps R a rotation; the midpoint rule on the group keeps it too.
    #[test]
    fn rkmk4_is_of_order_four_and_keeps_the_rotation() {
        let f = kirchhoff();
        let mu0 = [1.0, 0.5, 0.2, 1.0, 0.3, 2.0];
        let run = |n: usize| {
            let h = 2.0 / n as f64;
            let (mut mu, mut g) = (mu0, Se3::identity());
            for _ in 0..n {
                (mu, g) = rkmk4_step(&f, &mu, &g, h);
                assert!(orthogonality(&g.rotation.r) < 1e-13);
            }
            g
        };
        let exact = run(3200);
        let err = |g: Se3| {
            g.inverse()
                .compose(&exact)
                .log()
                .iter()
                .fold(0.0f64, |a, x| a.max(x.abs()))
        };
        let (e1, e2) = (err(run(50)), err(run(100)));
        let ratio = e1 / e2;
        assert!((12.0..24.0).contains(&ratio), "{e1} {e2} {ratio}");
        let (mut mu, mut g) = (mu0, Se3::identity());
        for _ in 0..10_000 {
            (mu, g) = midpoint_se3_step(&f, &mu, &g, 0.01).unwrap();
        }
        assert!(orthogonality(&g.rotation.r) < 1e-13);
    }

    /// The Cayley map is the matrix transform `(I − ξ̂/2)⁻¹(I + ξ̂/2)`.
    #[test]
    fn the_cayley_map_is_the_matrix_transform() {
        let xi = [0.3, -0.7, 1.1, 0.5, 2.0, -1.0];
        let g = Se3::cayley(&xi).matrix();
        let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
        let a: [[f64; 4]; 4] = [
            [0.0, -w[2], w[1], v[0]],
            [w[2], 0.0, -w[0], v[1]],
            [-w[1], w[0], 0.0, v[2]],
            [0.0; 4],
        ];
        // (I − A/2) g = I + A/2.
        #[allow(clippy::needless_range_loop)]
        for i in 0..4 {
            for j in 0..4 {
                let lhs: f64 = (0..4)
                    .map(|k| ((i == k) as u8 as f64 - a[i][k] / 2.0) * g[k][j])
                    .sum();
                let rhs = (i == j) as u8 as f64 + a[i][j] / 2.0;
                assert!((lhs - rhs).abs() < 1e-14, "{i} {j}: {lhs} {rhs}");
            }
        }
    }
}
