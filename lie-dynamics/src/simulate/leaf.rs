//! Sampling a symplectic leaf of a three-dimensional system, for its phase portrait: points of
//! the level set `C = c` of a Casimir inside a box, found by moving random points of the box onto
//! it along ∇C, and motions on it run by RK4 until they leave the box.

use lie_core::{Coordinates, Polynomial};

use crate::field::CompiledField;
use crate::integrate::rk4_step;

/// The leaf `C = level` of a three-dimensional system inside a box.
#[derive(Clone, Debug)]
pub struct Leaf<'a> {
    /// The Casimir, a polynomial in the system's layout (coordinates, then parameters).
    pub casimir: &'a Polynomial,
    /// Its value on the leaf.
    pub level: f64,
    /// The system's coordinates (the layout of the Casimir's variables).
    pub coordinates: &'a Coordinates,
    /// The parameters' values, in the system's order.
    pub params: &'a [f64],
    /// The box, per coordinate.
    pub bounds: [(f64, f64); 3],
}

impl Leaf<'_> {
    /// The layout point of `x`: the coordinates, the parameters, zeros for the gradient.
    fn at(&self, x: &[f64; 3]) -> Vec<f64> {
        let len = 3 + self.coordinates.parameters.len() + self.coordinates.gradient.len();
        let mut p = x.to_vec();
        p.extend_from_slice(self.params);
        p.resize(len, 0.0);
        p
    }

    /// True when `x` is inside the box.
    pub fn inside(&self, x: &[f64; 3]) -> bool {
        (0..3).all(|k| x[k] >= self.bounds[k].0 && x[k] <= self.bounds[k].1)
    }

    /// `x` moved onto the leaf along ∇C by Newton's iteration on `C = level`; `None` where ∇C
    /// vanishes or the iteration does not settle in 40 steps.
    pub fn project(&self, mut x: [f64; 3]) -> Option<[f64; 3]> {
        let grad: Vec<Polynomial> = (0..3)
            .map(|j| self.casimir.derivative(self.coordinates.mu(j)))
            .collect();
        for _ in 0..40 {
            let p = self.at(&x);
            let r = self.casimir.eval_f64(&p)? - self.level;
            let g: Vec<f64> = grad.iter().map(|q| q.eval_f64(&p).unwrap_or(0.0)).collect();
            let g2: f64 = g.iter().map(|v| v * v).sum();
            if g2 < 1e-300 {
                return None;
            }
            if r.abs() < 1e-12 * (1.0 + self.level.abs()) {
                return Some(x);
            }
            for k in 0..3 {
                x[k] -= r / g2 * g[k];
            }
        }
        None
    }

    /// Up to `n` points of the leaf inside the box, from at most `4 n` pseudo-random points of
    /// the box (the same every run).
    pub fn sample(&self, n: usize) -> Vec<[f64; 3]> {
        let mut rng = lie_core::random::Lcg::new(0x853c_49e6_748f_ea9b);
        let mut uniform = || crate::numeric::unit(&mut rng);
        let b = self.bounds;
        let mut cloud = Vec::new();
        for _ in 0..n * 4 {
            let x: [f64; 3] = std::array::from_fn(|k| b[k].0 + (b[k].1 - b[k].0) * uniform());
            if let Some(y) = self.project(x).filter(|y| self.inside(y)) {
                cloud.push(y);
                if cloud.len() == n {
                    break;
                }
            }
        }
        cloud
    }

    /// The motion from `start` by RK4 with step `dt`, for at most `steps` steps, until it leaves
    /// the box or floating point.
    pub fn motion(
        &self,
        field: &CompiledField<3>,
        start: [f64; 3],
        dt: f64,
        steps: usize,
    ) -> Vec<[f64; 3]> {
        let mut y = start;
        let mut pts = vec![y];
        for _ in 0..steps {
            y = rk4_step(field, &y, dt);
            if !y.iter().all(|v| v.is_finite()) || !self.inside(&y) {
                break;
            }
            pts.push(y);
        }
        pts
    }
}
