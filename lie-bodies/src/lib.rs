//! Rigid bodies in the plane and their masses, in the body frame and the basis order (Ω, V_x, V_y)
//! of se(2): the fluid's added-mass tensor (closed forms, the exterior conformal map's Laurent
//! coefficients, or a boundary-element solution for a polygon), the conformal centre, and the
//! body's own mass and inertia.
//!
//! The body frame is placed at the conformal centre, as the paper's equations assume.

use std::f64::consts::PI;
use std::fmt;

use nalgebra::{DMatrix, DVector};

/// A 3 × 3 matrix in the basis (Ω, V_x, V_y).
pub type Mass = [[f64; 3]; 3];

fn add(a: &Mass, b: &Mass) -> Mass {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] + b[i][j]))
}

/// A complex number, as (re, im), for the conformal maps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct C64(pub f64, pub f64);

impl C64 {
    fn mul(self, o: C64) -> C64 {
        C64(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn conj(self) -> C64 {
        C64(self.0, -self.1)
    }
    fn add(self, o: C64) -> C64 {
        C64(self.0 + o.0, self.1 + o.1)
    }
    fn scale(self, s: f64) -> C64 {
        C64(self.0 * s, self.1 * s)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
    fn div(self, o: C64) -> C64 {
        let d = o.0 * o.0 + o.1 * o.1;
        C64(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
}

/// Why a body description was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum BodyError {
    /// A size that must be positive is not.
    NotPositive {
        /// What.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A polygon with more points than the panel method takes ([`MAX_POINTS`]).
    TooManyPoints {
        /// How many were given.
        count: usize,
    },
    /// A polygon with fewer than three distinct points.
    TooFewPoints {
        /// How many were given.
        count: usize,
    },
    /// Two consecutive points coincide.
    RepeatedPoint {
        /// The index (from 1) of the repeated point.
        index: usize,
    },
    /// Points that are all on one line (zero area).
    Degenerate,
    /// A panel count outside the range the method takes.
    Panels {
        /// The count asked for.
        count: usize,
        /// The fewest.
        min: usize,
        /// The most.
        max: usize,
    },
    /// Two edges cross.
    SelfIntersecting {
        /// First edge (from 1; edge k joins point k and point k + 1).
        a: usize,
        /// Second edge.
        b: usize,
    },
    /// A coordinate is not a finite number.
    NotFinite {
        /// The point (from 1).
        index: usize,
    },
    /// A conformal map whose leading coefficient is zero, or whose series does not converge.
    BadMap(String),
    /// A polygon file could not be read.
    File(String),
}

impl fmt::Display for BodyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BodyError::NotPositive { what, value } => {
                write!(f, "{what} must be a positive number, got {value}")
            }
            BodyError::TooManyPoints { count } => write!(
                f,
                "the polygon has {count} points; the panel method takes at most {MAX_POINTS} \
                 (its dense matrices grow as the square of the number of panels: {count} points \
                 would need about {} MB); resample the outline to fewer points",
                (*count as u64).pow(2) * 24 / 1_000_000
            ),
            BodyError::TooFewPoints { count } => write!(
                f,
                "a polygon needs at least 3 distinct points, got {count}"
            ),
            BodyError::RepeatedPoint { index } => write!(
                f,
                "point {index} repeats the point before it; remove it (the outline closes by itself)"
            ),
            BodyError::Panels { count, min, max } => write!(
                f,
                "{count} panels (with every edge split for the fine solve); the panel method takes {min} to {max}: ask for fewer, or resample the outline with fewer points"
            ),
            BodyError::Degenerate => write!(
                f,
                "the points are collinear: the outline encloses no area"
            ),
            BodyError::SelfIntersecting { a, b } => write!(
                f,
                "the outline crosses itself: edge {a} meets edge {b}; give the points in order around the body"
            ),
            BodyError::NotFinite { index } => {
                write!(f, "point {index} has a coordinate that is not a finite number")
            }
            BodyError::BadMap(m) => write!(f, "{m}"),
            BodyError::File(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for BodyError {}

fn positive(what: &'static str, value: f64) -> Result<f64, BodyError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(BodyError::NotPositive { what, value })
    }
}

/// A body's outline.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A circle of radius r.
    Circle {
        /// Radius.
        r: f64,
    },
    /// An ellipse with semi-axes a (along x) and b.
    Ellipse {
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
    },
    /// A flat plate of half-length c along x.
    Plate {
        /// Half-length.
        c: f64,
    },
    /// The Joukowski airfoil: the image under z = w + 1/w of the circle through w = 1 with centre
    /// (−ε, δ).
    Joukowski {
        /// Thickness parameter ε ≥ 0.
        epsilon: f64,
        /// Camber parameter δ.
        delta: f64,
    },
    /// The Kármán–Trefftz airfoil: z = n ((w+1)ⁿ + (w−1)ⁿ) / ((w+1)ⁿ − (w−1)ⁿ), n = 2 − τ/π,
    /// of the circle through w = 1 with centre (−ε, δ); τ is the trailing-edge angle.
    KarmanTrefftz {
        /// Thickness parameter ε ≥ 0.
        epsilon: f64,
        /// Camber parameter δ.
        delta: f64,
        /// Trailing-edge angle τ in radians, 0 ≤ τ < π.
        tau: f64,
    },
    /// An exterior conformal map z = c₁ζ + c₀ + Σ_{k≥1} c₋ₖ ζ⁻ᵏ of |ζ| > 1, by its coefficients
    /// `[c₁, c₀, c₋₁, c₋₂, …]`.
    Laurent(Vec<C64>),
    /// A closed polygon, points in order (counter-clockwise; a clockwise one is reversed).
    Polygon(Vec<[f64; 2]>),
}

/// What the toolkit knows of a body: its masses in the frame at its conformal centre.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyMasses {
    /// The fluid's added-mass tensor.
    pub added: Mass,
    /// The body's own mass matrix about the conformal centre.
    pub body: Mass,
    /// The conformal centre, in the coordinates the shape was given in.
    pub conformal_centre: [f64; 2],
    /// The area.
    pub area: f64,
    /// The body's mass.
    pub mass: f64,
    /// The body's moment of inertia about the conformal centre.
    pub inertia: f64,
    /// How the added mass was found: `closed form`, `conformal map` or `panels (N)`.
    pub method: String,
    /// For the panel method: an estimate of the error of each entry of `added`, the change from
    /// half the panels (see [`polygon_masses`]); `None` where the added mass is exact up to
    /// round-off (closed forms, conformal maps).
    pub error: Option<Mass>,
}

impl BodyMasses {
    /// `M = M_body + M_fluid`.
    pub fn total(&self) -> Mass {
        add(&self.added, &self.body)
    }
}

/// The closed-form masses of an elliptic cylinder (kept for the main job's default body).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// Semi-axis along the body x-axis.
    pub a: f64,
    /// Semi-axis along the body y-axis.
    pub b: f64,
    /// Density of the fluid.
    pub fluid_density: f64,
    /// Density of the body (equal to the fluid's for neutral buoyancy).
    pub body_density: f64,
}

impl Ellipse {
    /// A neutrally buoyant elliptic cylinder.
    pub fn neutrally_buoyant(a: f64, b: f64, density: f64) -> Ellipse {
        Ellipse {
            a,
            b,
            fluid_density: density,
            body_density: density,
        }
    }

    /// The area πab.
    pub fn area(&self) -> f64 {
        PI * self.a * self.b
    }

    /// The fluid's added-mass tensor (Lamb): diag(ρπ(a² − b²)²/8, ρπb², ρπa²).
    pub fn added_mass(&self) -> Mass {
        let (a, b, r) = (self.a, self.b, self.fluid_density);
        let d = a * a - b * b;
        [
            [r * PI * d * d / 8.0, 0.0, 0.0],
            [0.0, r * PI * b * b, 0.0],
            [0.0, 0.0, r * PI * a * a],
        ]
    }

    /// The body's own mass matrix: diag(m(a² + b²)/4, m, m) with m = ρ_body πab.
    pub fn body_mass(&self) -> Mass {
        let m = self.body_density * self.area();
        let i = m * (self.a * self.a + self.b * self.b) / 4.0;
        [[i, 0.0, 0.0], [0.0, m, 0.0], [0.0, 0.0, m]]
    }

    /// `M = M_body + M_fluid`.
    pub fn mass_matrix(&self) -> Mass {
        add(&self.added_mass(), &self.body_mass())
    }
}

/// The added-mass tensor from the Laurent coefficients `[c₁, c₀, c₋₁, …]` of the exterior map,
/// about the origin of z: with the complex potentials W = Σ_{m≥1} w_m ζ⁻ᵐ of unit rotation and
/// translations (from the boundary conditions ψ = −Ω|z|²/2 and ψ = Im(Ū z) on |ζ| = 1), the fluid's
/// kinetic energy is (ρπ/2) Σ m |w_m|², so `M_kl = ρπ Σ_m m Re(w_m⁽ᵏ⁾ conj w_m⁽ˡ⁾)`.
pub fn added_mass_from_laurent(coeffs: &[C64], rho: f64) -> Mass {
    // f_k for k = 1, 0, −1, …: index i ↦ power 1 − i.
    let k_max = coeffs.len().saturating_sub(2); // highest negative power
    let f = |power: i64| -> C64 {
        let i = 1 - power;
        if i < 0 || i as usize >= coeffs.len() {
            C64(0.0, 0.0)
        } else {
            coeffs[i as usize]
        }
    };
    let c1 = f(1);
    let n = k_max.max(2) + 2;
    // Rotation: |f|² = Σ d_m ζᵐ on the circle; d_{−m} = Σ_l f_{l−m} conj(f_l); w_m = −i d_{−m}.
    let rot: Vec<C64> = (1..=n)
        .map(|m| {
            let m = m as i64;
            let mut d = C64(0.0, 0.0);
            for l in -(k_max as i64)..=1 {
                d = d.add(f(l - m).mul(f(l).conj()));
            }
            d.mul(C64(0.0, -1.0))
        })
        .collect();
    // Translation along x (U = 1) and y (U = i): W = −U conj(c₁)/ζ + conj(U) Σ a_k ζ⁻ᵏ.
    let tx: Vec<C64> = (1..=n)
        .map(|m| {
            let a = f(-(m as i64));
            if m == 1 {
                c1.conj().scale(-1.0).add(a)
            } else {
                a
            }
        })
        .collect();
    let ty: Vec<C64> = (1..=n)
        .map(|m| {
            let a = f(-(m as i64));
            let i = C64(0.0, 1.0);
            if m == 1 {
                i.mul(c1.conj()).scale(-1.0).add(a.mul(i).scale(-1.0))
            } else {
                a.mul(i).scale(-1.0)
            }
        })
        .collect();
    let w = [rot, tx, ty];
    std::array::from_fn(|k| {
        std::array::from_fn(|l| {
            rho * PI
                * (0..n)
                    .map(|m| (m + 1) as f64 * w[k][m].mul(w[l][m].conj()).0)
                    .sum::<f64>()
        })
    })
}

/// The Laurent coefficients `[c₁, c₀, c₋₁, …]` of the Joukowski airfoil's exterior map, to
/// round-off: z = w + 1/w with w = Rζ + w₀, w₀ = (−ε, δ), R = |1 − w₀|.
pub fn joukowski_laurent(epsilon: f64, delta: f64) -> Vec<C64> {
    let w0 = C64(-epsilon, delta);
    let r = C64(1.0, 0.0).add(w0.scale(-1.0)).abs();
    // 1/(Rζ + w₀) = (1/(Rζ)) Σ_k (−w₀/(Rζ))ᵏ.
    let q = w0.scale(-1.0 / r);
    let mut out = vec![C64(r, 0.0), w0];
    let mut p = C64(1.0 / r, 0.0);
    for _ in 0..2000 {
        out.push(p);
        p = p.mul(q);
        if p.abs() < 1e-17 {
            break;
        }
    }
    out
}

/// Laurent coefficients of an exterior map sampled on a circle |ζ| = ρ > 1, by a discrete Fourier
/// transform of `n` samples: `[c₁, c₀, c₋₁, …, c₋ₖ]`.
fn laurent_by_sampling(map: impl Fn(C64) -> C64, rho: f64, n: usize, k: usize) -> Vec<C64> {
    let samples: Vec<C64> = (0..n)
        .map(|j| {
            let t = 2.0 * PI * j as f64 / n as f64;
            map(C64(rho * t.cos(), rho * t.sin()))
        })
        .collect();
    // c_p = (1/n) Σ z_j e^{−ipθ_j} ρ^{−p}.
    let coeff = |p: i64| -> C64 {
        let mut s = C64(0.0, 0.0);
        for (j, z) in samples.iter().enumerate() {
            let t = -(p as f64) * 2.0 * PI * j as f64 / n as f64;
            s = s.add(z.mul(C64(t.cos(), t.sin())));
        }
        s.scale(rho.powi(-(p as i32)) / n as f64)
    };
    (0..=k + 1).map(|i| coeff(1 - i as i64)).collect()
}

/// The Kármán–Trefftz map of the circle through w = 1 with centre w₀ = (−ε, δ).
fn karman_trefftz_map(epsilon: f64, delta: f64, tau: f64) -> impl Fn(C64) -> C64 {
    let w0 = C64(-epsilon, delta);
    let r = C64(1.0, 0.0).add(w0.scale(-1.0)).abs();
    let n = 2.0 - tau / PI;
    move |zeta: C64| {
        let w = zeta.scale(r).add(w0);
        let pw = |z: C64| {
            let (m, a) = (z.abs(), z.1.atan2(z.0));
            let mn = m.powf(n);
            C64(mn * (n * a).cos(), mn * (n * a).sin())
        };
        let p = pw(w.add(C64(1.0, 0.0)));
        let q = pw(w.add(C64(-1.0, 0.0)));
        p.add(q).div(p.add(q.scale(-1.0))).scale(n)
    }
}

/// Evaluates an exterior map from its Laurent coefficients at ζ.
pub fn eval_laurent(coeffs: &[C64], zeta: C64) -> C64 {
    let mut z = C64(0.0, 0.0);
    let inv = C64(1.0, 0.0).div(zeta);
    let mut p = zeta;
    for c in coeffs {
        z = z.add(c.mul(p));
        p = p.mul(inv);
    }
    z
}

/// The outline of a map sampled at `n` points of the unit circle, counter-clockwise.
pub fn outline_of_map(coeffs: &[C64], n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|j| {
            let t = 2.0 * PI * j as f64 / n as f64;
            let z = eval_laurent(coeffs, C64(t.cos(), t.sin()));
            [z.0, z.1]
        })
        .collect()
}

/// Area, centroid and polar second moment about the origin of a counter-clockwise polygon.
fn polygon_moments(p: &[[f64; 2]]) -> (f64, [f64; 2], f64) {
    let n = p.len();
    let (mut a, mut cx, mut cy, mut j) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..n {
        let (x0, y0) = (p[i][0], p[i][1]);
        let (x1, y1) = (p[(i + 1) % n][0], p[(i + 1) % n][1]);
        let cr = x0 * y1 - x1 * y0;
        a += cr;
        cx += (x0 + x1) * cr;
        cy += (y0 + y1) * cr;
        j += cr * (x0 * x0 + x0 * x1 + x1 * x1 + y0 * y0 + y0 * y1 + y1 * y1);
    }
    let area = a / 2.0;
    (area, [cx / (6.0 * area), cy / (6.0 * area)], j / 12.0)
}

/// Checks a polygon and returns it counter-clockwise, without a repeated closing point.
pub fn check_polygon(points: &[[f64; 2]]) -> Result<Vec<[f64; 2]>, BodyError> {
    if let Some(i) = points
        .iter()
        .position(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(BodyError::NotFinite { index: i + 1 });
    }
    let mut p: Vec<[f64; 2]> = points.to_vec();
    if p.len() > 1 && p.first() == p.last() {
        p.pop();
    }
    if p.len() < 3 {
        return Err(BodyError::TooFewPoints { count: p.len() });
    }
    if p.len() > MAX_POINTS {
        return Err(BodyError::TooManyPoints { count: p.len() });
    }
    for i in 1..p.len() {
        if p[i] == p[i - 1] {
            return Err(BodyError::RepeatedPoint { index: i + 1 });
        }
    }
    // Every test is made about the middle of the bounding box and relative to the body's size,
    // so that a body far from the origin is judged as the same body at the origin.
    let (lo, hi) = p.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), q| {
            (
                [lo[0].min(q[0]), lo[1].min(q[1])],
                [hi[0].max(q[0]), hi[1].max(q[1])],
            )
        },
    );
    let mid = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let size = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    if size <= 0.0 {
        return Err(BodyError::Degenerate);
    }
    // Points relative to the middle, with their place in the file (from 1).
    let mut q: Vec<(usize, [f64; 2])> = p
        .iter()
        .enumerate()
        .map(|(i, x)| (i + 1, [x[0] - mid[0], x[1] - mid[1]]))
        .collect();
    let cross = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let len = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
    // Merge points that lie on the straight line through their neighbours: one edge, not two.
    // A point where the outline turns straight back is a fold, which crosses itself.
    let mut k = 0;
    while k < q.len() && q.len() > 3 {
        let m = q.len();
        let (a, b, c) = (q[(k + m - 1) % m].1, q[k].1, q[(k + 1) % m].1);
        let straight = cross(a, b, c).abs() <= 1e-12 * len(a, b) * len(b, c);
        let forward = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) > 0.0;
        if straight && !forward {
            return Err(BodyError::SelfIntersecting {
                a: q[(k + m - 1) % m].0,
                b: q[k].0,
            });
        }
        if straight {
            q.remove(k);
            k = k.saturating_sub(1);
        } else {
            k += 1;
        }
    }
    let mut r: Vec<[f64; 2]> = q.iter().map(|x| x.1).collect();
    let (area, _, _) = polygon_moments(&r);
    if area.abs() <= 1e-12 * size * size {
        return Err(BodyError::Degenerate);
    }
    if area < 0.0 {
        r.reverse();
        q.reverse();
    }
    // Edge crossings (O(n²); edges sharing a vertex are skipped). Edges on one line cross only
    // where they overlap.
    let n = r.len();
    let on_segment = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        c[0] >= a[0].min(b[0])
            && c[0] <= a[0].max(b[0])
            && c[1] >= a[1].min(b[1])
            && c[1] <= a[1].max(b[1])
    };
    for i in 0..n {
        let (a, b) = (r[i], r[(i + 1) % n]);
        for k in i + 2..n {
            if i == 0 && k == n - 1 {
                continue;
            }
            let (c, d) = (r[k], r[(k + 1) % n]);
            let (o1, o2) = (cross(a, b, c), cross(a, b, d));
            let (o3, o4) = (cross(c, d, a), cross(c, d, b));
            let proper = o1 * o2 < 0.0 && o3 * o4 < 0.0;
            let touching = (o1 == 0.0 && on_segment(a, b, c))
                || (o2 == 0.0 && on_segment(a, b, d))
                || (o3 == 0.0 && on_segment(c, d, a))
                || (o4 == 0.0 && on_segment(c, d, b));
            if proper || touching {
                return Err(BodyError::SelfIntersecting {
                    a: q[i].0.min(q[k].0),
                    b: q[i].0.max(q[k].0),
                });
            }
        }
    }
    Ok(r.iter().map(|x| [x[0] + mid[0], x[1] + mid[1]]).collect())
}

/// The panel method splits a polygon's edges until it has at least this many panels.
pub const MIN_PANELS: usize = 400;

/// The most panels of one solve: a dense matrix of 4400² entries is 155 MB, and a dense LU where
/// GMRES does not converge takes seconds.
pub const MAX_PANELS: usize = 4400;

/// The most points a polygon may have: each edge is at least one panel of the coarse solve and two
/// of the fine one, so with the default resolution the fine solve has at most [`MAX_PANELS`].
pub const MAX_POINTS: usize = 2000;

/// A corner where the outline turns by more than this many radians is sharp: the panels of the
/// edges that meet there are graded toward it.
pub const SHARP_TURN: f64 = 0.3;

/// The grading exponent toward sharp corners: the node at fraction s of an edge sits at s^2 of it
/// from a sharp end (and symmetrically when both ends are sharp).
pub const GRADING: f64 = 2.0;

/// Splits the edges of a counter-clockwise polygon into panels, at least `n` in all, each edge's
/// share in proportion to its length. Toward a sharp corner ([`SHARP_TURN`]) the panels are
/// graded by [`GRADING`], where the potential's derivatives are singular; an edge of fewer than
/// four panels, or between two smooth corners, is split equally. Every vertex is kept.
pub fn refine_graded(p: &[[f64; 2]], n: usize) -> Vec<[f64; 2]> {
    let counts = panel_counts(p, n);
    let grade: Vec<bool> = counts.iter().map(|&k| k >= 4).collect();
    graded_nodes(p, &counts, &grade)
}

/// The panels of each edge for at least `n` in all, in proportion to the edges' lengths.
fn panel_counts(p: &[[f64; 2]], n: usize) -> Vec<usize> {
    let m = p.len();
    let edge = |i: usize| {
        let b = p[(i + 1) % m];
        (b[0] - p[i][0]).hypot(b[1] - p[i][1])
    };
    let perimeter: f64 = (0..m).map(edge).sum();
    let h = perimeter / n.max(1) as f64;
    (0..m)
        .map(|i| ((edge(i) / h).ceil() as usize).max(1))
        .collect()
}

/// The nodes of `counts[i]` panels on each edge `i`, graded toward its sharp ends where
/// `grade[i]`.
fn graded_nodes(p: &[[f64; 2]], counts: &[usize], grade: &[bool]) -> Vec<[f64; 2]> {
    let m = p.len();
    let sharp = |v: usize| {
        let (a, b, c) = (p[(v + m - 1) % m], p[v], p[(v + 1) % m]);
        let (u, w) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
        let turn = (u[0] * w[1] - u[1] * w[0]).atan2(u[0] * w[0] + u[1] * w[1]);
        turn.abs() > SHARP_TURN
    };
    let mut out = Vec::new();
    for i in 0..m {
        let b = p[(i + 1) % m];
        let k = counts[i];
        let (start, end) = (grade[i] && sharp(i), grade[i] && sharp((i + 1) % m));
        let g = |s: f64| match (start, end) {
            (true, true) if s <= 0.5 => 0.5 * (2.0 * s).powf(GRADING),
            (true, true) => 1.0 - 0.5 * (2.0 * (1.0 - s)).powf(GRADING),
            (true, false) => s.powf(GRADING),
            (false, true) => 1.0 - (1.0 - s).powf(GRADING),
            (false, false) => s,
        };
        for q in 0..k {
            let t = g(q as f64 / k as f64);
            out.push([
                p[i][0] + t * (b[0] - p[i][0]),
                p[i][1] + t * (b[1] - p[i][1]),
            ]);
        }
    }
    out
}

/// Splits the edges of a polygon into equal panels of length at most perimeter / `n`, keeping
/// every vertex.
pub fn refine(p: &[[f64; 2]], n: usize) -> Vec<[f64; 2]> {
    graded_nodes(p, &panel_counts(p, n), &vec![false; p.len()])
}

/// The result of the boundary-element solution for a polygon.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelSolution {
    /// The added-mass tensor about the origin of the given coordinates.
    pub added: Mass,
    /// The centroid of the equilibrium charge density: the conformal centre.
    pub conformal_centre: [f64; 2],
}

/// The boundary-element (panel) solution for a counter-clockwise polygon: constant-strength
/// panels with collocation at the midpoints, exact panel integrals of the Green's function
/// G = ln r / 2π and of its normal derivative. Solves the three Kirchhoff–Neumann problems
/// ∂φ_k/∂n = n_k (n_Ω = X n_y − Y n_x, n out of the body) of the exterior boundary integral
/// equation ½φ + ∮ φ ∂G/∂n = ∮ G ∂φ/∂n, and gives M_kl = −ρ ∮ φ_k n_l ds; and the equilibrium charge
/// density (∮ G σ = const, ∮ σ = 1), whose centroid is the conformal centre.
pub fn panel_solution(p: &[[f64; 2]], rho: f64) -> PanelSolution {
    let n = p.len();
    let mid: Vec<[f64; 2]> = (0..n)
        .map(|j| {
            let b = p[(j + 1) % n];
            [(p[j][0] + b[0]) / 2.0, (p[j][1] + b[1]) / 2.0]
        })
        .collect();
    let len: Vec<f64> = (0..n)
        .map(|j| {
            let b = p[(j + 1) % n];
            (b[0] - p[j][0]).hypot(b[1] - p[j][1])
        })
        .collect();
    // Counter-clockwise: the outward normal is the tangent turned clockwise.
    let tan: Vec<[f64; 2]> = (0..n)
        .map(|j| {
            let b = p[(j + 1) % n];
            [(b[0] - p[j][0]) / len[j], (b[1] - p[j][1]) / len[j]]
        })
        .collect();
    let nor: Vec<[f64; 2]> = tan.iter().map(|t| [t[1], -t[0]]).collect();
    let inv2pi = 1.0 / (2.0 * PI);
    let mut a = DMatrix::<f64>::zeros(n, n);
    let mut s = DMatrix::<f64>::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let (l, t, nn) = (len[j], tan[j], nor[j]);
            let dx = [mid[i][0] - p[j][0], mid[i][1] - p[j][1]];
            let u = dx[0] * t[0] + dx[1] * t[1];
            let v = dx[0] * nn[0] + dx[1] * nn[1];
            let (d, g) = if i == j {
                let h = l / 2.0;
                (0.0, inv2pi * (l * h.ln() - l))
            } else {
                let f = |w: f64| {
                    let r2 = w * w + v * v;
                    let base = 0.5 * w * r2.ln() - w;
                    if v.abs() > 1e-300 {
                        base + v * (w / v).atan()
                    } else {
                        base
                    }
                };
                let d = if v.abs() > 1e-300 {
                    -inv2pi * (((l - u) / v).atan() + (u / v).atan())
                } else {
                    0.0
                };
                (d, inv2pi * (f(l - u) - f(-u)))
            };
            a[(i, j)] = if i == j { 0.5 } else { 0.0 } + d;
            s[(i, j)] = g;
        }
    }
    // Right-hand sides: Σ_j S_ij (∂φ/∂n)_j. The second-kind system is well conditioned: GMRES
    // converges in a few iterations on smooth outlines, O(N²) each, and in about 200 at a cusp.
    let dn: [Vec<f64>; 3] = [
        (0..n)
            .map(|j| mid[j][0] * nor[j][1] - mid[j][1] * nor[j][0])
            .collect(),
        (0..n).map(|j| nor[j][0]).collect(),
        (0..n).map(|j| nor[j][1]).collect(),
    ];
    let phi: Vec<DVector<f64>> = dn
        .iter()
        .map(|q| {
            let rhs = &s * DVector::from_column_slice(q);
            gmres(&a, &rhs, 1e-13, 600)
        })
        .collect();
    let added: Mass = std::array::from_fn(|k| {
        std::array::from_fn(|l| -rho * (0..n).map(|j| phi[k][j] * dn[l][j] * len[j]).sum::<f64>())
    });
    // Symmetrise: the discrete tensor is symmetric up to the discretisation error.
    let added: Mass =
        std::array::from_fn(|k| std::array::from_fn(|l| 0.5 * (added[k][l] + added[l][k])));
    // Equilibrium density: [S −1; Lᵀ 0] [σ; V] = [0; 1], solved for the panels' charges
    // q_j = σ_j l_j (the columns of S divided by the lengths: on a mesh graded toward a corner
    // the density's columns differ in scale by the ratio of the panels' lengths, the charges'
    // do not, and GMRES converges in a few hundred iterations instead of stalling).
    let mut e = DMatrix::<f64>::zeros(n + 1, n + 1);
    for i in 0..n {
        for j in 0..n {
            e[(i, j)] = s[(i, j)] / len[j];
        }
        e[(i, n)] = -1.0;
        e[(n, i)] = 1.0;
    }
    let mut rhs = DVector::<f64>::zeros(n + 1);
    rhs[n] = 1.0;
    let charge = gmres(&e, &rhs, 1e-13, 2000);
    let mut c = [0.0, 0.0];
    for j in 0..n {
        c[0] += charge[j] * mid[j][0];
        c[1] += charge[j] * mid[j][1];
    }
    PanelSolution {
        added,
        conformal_centre: c,
    }
}

/// The added-mass tensor about a new origin at `c`: n_Ω′ = n_Ω − c_x n_y + c_y n_x, so
/// φ_Ω′ = φ_Ω − c_x φ_y + c_y φ_x and M′ = T M Tᵀ with T = [[1, c_y, −c_x], [0, 1, 0], [0, 0, 1]].
pub fn move_origin(m: &Mass, c: [f64; 2]) -> Mass {
    let t = [[1.0, c[1], -c[0]], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..3)
                .map(|k| (0..3).map(|l| t[i][k] * m[k][l] * t[j][l]).sum::<f64>())
                .sum()
        })
    })
}

/// The added-mass tensor of the outline rotated by α: M′ = R M Rᵀ with R = diag(1, R_α).
pub fn rotate_mass(m: &Mass, alpha: f64) -> Mass {
    let (s, c) = alpha.sin_cos();
    let r = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..3)
                .map(|k| (0..3).map(|l| r[i][k] * m[k][l] * r[j][l]).sum::<f64>())
                .sum()
        })
    })
}

/// Solves `a x = b` by restarted GMRES (restart 300: at a cusp the Kirchhoff problems take about
/// 200 iterations, which a shorter restart turns into 500 or more) to a relative residual `tol`,
/// falling back to a dense LU when it has not converged after `max_iter` iterations.
fn gmres(a: &DMatrix<f64>, b: &DVector<f64>, tol: f64, max_iter: usize) -> DVector<f64> {
    let n = b.len();
    let bnorm = b.norm();
    if bnorm == 0.0 {
        return DVector::zeros(n);
    }
    let restart = 300.min(n);
    let mut x = DVector::<f64>::zeros(n);
    let mut iters = 0;
    while iters < max_iter {
        let r = b - a * &x;
        let beta = r.norm();
        if beta <= tol * bnorm {
            return x;
        }
        let mut v: Vec<DVector<f64>> = vec![r / beta];
        let mut h = DMatrix::<f64>::zeros(restart + 1, restart);
        let (mut cs, mut sn) = (vec![0.0; restart], vec![0.0; restart]);
        let mut g = vec![0.0; restart + 1];
        g[0] = beta;
        let mut k_used = 0;
        for k in 0..restart {
            iters += 1;
            let mut w = a * &v[k];
            for (i, vi) in v.iter().enumerate() {
                let hik = w.dot(vi);
                h[(i, k)] = hik;
                w.axpy(-hik, vi, 1.0);
            }
            let hn = w.norm();
            h[(k + 1, k)] = hn;
            for i in 0..k {
                let t = cs[i] * h[(i, k)] + sn[i] * h[(i + 1, k)];
                h[(i + 1, k)] = -sn[i] * h[(i, k)] + cs[i] * h[(i + 1, k)];
                h[(i, k)] = t;
            }
            let d = h[(k, k)].hypot(h[(k + 1, k)]);
            cs[k] = h[(k, k)] / d;
            sn[k] = h[(k + 1, k)] / d;
            h[(k, k)] = d;
            h[(k + 1, k)] = 0.0;
            g[k + 1] = -sn[k] * g[k];
            g[k] *= cs[k];
            k_used = k + 1;
            if g[k + 1].abs() <= tol * bnorm || hn == 0.0 {
                break;
            }
            v.push(w / hn);
        }
        // Back substitution for the k_used × k_used triangular system.
        let mut y = vec![0.0; k_used];
        for i in (0..k_used).rev() {
            let s: f64 = (i + 1..k_used).map(|j| h[(i, j)] * y[j]).sum();
            y[i] = (g[i] - s) / h[(i, i)];
        }
        for (i, yi) in y.iter().enumerate() {
            x.axpy(*yi, &v[i], 1.0);
        }
        if g[k_used].abs() <= tol * bnorm {
            return x;
        }
    }
    a.clone().lu().solve(b).unwrap_or(x)
}

fn body_mass_about(
    area: f64,
    centroid: [f64; 2],
    polar_origin: f64,
    density: f64,
) -> (Mass, f64, f64) {
    let m = density * area;
    let i = density * polar_origin;
    let (cx, cy) = (centroid[0], centroid[1]);
    (
        [[i, -m * cy, m * cx], [-m * cy, m, 0.0], [m * cx, 0.0, m]],
        m,
        i,
    )
}

impl Shape {
    /// The masses of the body in a fluid of density `rho`, made of a material of density
    /// `body_density`, in the frame at its conformal centre. Polygons use `panels` panels when they
    /// are sampled from a map; a given polygon uses its own edges.
    pub fn masses(&self, rho: f64, body_density: f64) -> Result<BodyMasses, BodyError> {
        positive("the fluid density", rho)?;
        if !(body_density.is_finite() && body_density >= 0.0) {
            return Err(BodyError::NotPositive {
                what: "the body density",
                value: body_density,
            });
        }
        match self {
            Shape::Circle { r } => {
                let r = positive("the radius", *r)?;
                Shape::Ellipse { a: r, b: r }.masses(rho, body_density)
            }
            Shape::Ellipse { a, b } => {
                let (a, b) = (
                    positive("the semi-axis a", *a)?,
                    positive("the semi-axis b", *b)?,
                );
                let e = Ellipse {
                    a,
                    b,
                    fluid_density: rho,
                    body_density,
                };
                let body = e.body_mass();
                Ok(BodyMasses {
                    added: e.added_mass(),
                    body,
                    conformal_centre: [0.0, 0.0],
                    area: e.area(),
                    mass: body[1][1],
                    inertia: body[0][0],
                    method: "closed form".into(),
                    error: None,
                })
            }
            Shape::Plate { c } => {
                let c = positive("the half-length", *c)?;
                Ok(BodyMasses {
                    added: [
                        [rho * PI * c.powi(4) / 8.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0],
                        [0.0, 0.0, rho * PI * c * c],
                    ],
                    body: [[0.0; 3]; 3],
                    conformal_centre: [0.0, 0.0],
                    area: 0.0,
                    mass: 0.0,
                    inertia: 0.0,
                    method: "closed form".into(),
                    error: None,
                })
            }
            Shape::Joukowski { epsilon, delta } => {
                if !(epsilon.is_finite() && *epsilon >= 0.0 && delta.is_finite()) {
                    return Err(BodyError::BadMap(format!(
                        "the Joukowski parameters need ε ≥ 0 and a finite δ, got ε = {epsilon}, δ = {delta}"
                    )));
                }
                Shape::Laurent(joukowski_laurent(*epsilon, *delta)).masses(rho, body_density)
            }
            Shape::KarmanTrefftz {
                epsilon,
                delta,
                tau,
            } => {
                if !(epsilon.is_finite()
                    && *epsilon >= 0.0
                    && delta.is_finite()
                    && *tau >= 0.0
                    && *tau < PI)
                {
                    return Err(BodyError::BadMap(format!(
                        "the Kármán–Trefftz parameters need ε ≥ 0, a finite δ and 0 ≤ τ < π, got ε = {epsilon}, δ = {delta}, τ = {tau}"
                    )));
                }
                let map = karman_trefftz_map(*epsilon, *delta, *tau);
                // The trailing edge is a singular point on |ζ| = 1; sample just outside it.
                let coeffs = laurent_by_sampling(&map, 1.0 + 1e-3, 2048, 256);
                Shape::Laurent(coeffs).masses(rho, body_density)
            }
            Shape::Laurent(coeffs) => {
                if coeffs.is_empty() || coeffs[0].abs() == 0.0 {
                    return Err(BodyError::BadMap(
                        "a conformal map z = c₁ζ + c₀ + … needs c₁ ≠ 0".into(),
                    ));
                }
                if coeffs.iter().any(|c| !(c.0.is_finite() && c.1.is_finite())) {
                    return Err(BodyError::BadMap(
                        "a Laurent coefficient is not finite".into(),
                    ));
                }
                let centre = coeffs.get(1).copied().unwrap_or(C64(0.0, 0.0));
                let mut centred = coeffs.clone();
                if centred.len() > 1 {
                    centred[1] = C64(0.0, 0.0);
                }
                let added = added_mass_from_laurent(&centred, rho);
                // The body's own mass from its outline, sampled finely.
                let outline = outline_of_map(&centred, 2048);
                let (area, centroid, polar) = polygon_moments(&outline);
                let (body, mass, inertia) =
                    body_mass_about(area.abs(), centroid, polar.abs(), body_density);
                Ok(BodyMasses {
                    added,
                    body,
                    conformal_centre: [centre.0, centre.1],
                    area: area.abs(),
                    mass,
                    inertia,
                    method: "conformal map".into(),
                    error: None,
                })
            }
            Shape::Polygon(points) => polygon_masses(points, MIN_PANELS, rho, body_density),
        }
    }
}

/// The masses of a polygon by the panel method with at least `panels` panels (graded toward its
/// corners, [`refine_graded`]), in a fluid of density `rho`. The method is second order, so it is
/// also solved with half the panels and the two are combined by Richardson's rule,
/// `M = M_N + (M_N − M_{N/2})/3`; [`BodyMasses::error`] is `|M_N − M_{N/2}|`, which bounds the
/// error of `M` where the two resolutions are in the method's asymptotic range (by a factor of 3
/// or more; tests check it on squares and on ellipse polygons from 24 points and 100 panels up). `panels` is at least
/// [`MIN_PANELS`] / 4; the fine solve may have at most [`MAX_PANELS`].
pub fn polygon_masses(
    points: &[[f64; 2]],
    panels: usize,
    rho: f64,
    body_density: f64,
) -> Result<BodyMasses, BodyError> {
    positive("the fluid density", rho)?;
    let (lo, hi) = (MIN_PANELS / 4, MAX_PANELS);
    if !(lo..=hi).contains(&panels) {
        return Err(BodyError::Panels {
            count: panels,
            min: lo,
            max: hi,
        });
    }
    let p = check_polygon(points)?;
    // The panel method works about the centroid (a body far from the origin is solved as well as
    // one at it); the results are moved back.
    let o = p[0];
    let about_o: Vec<[f64; 2]> = p.iter().map(|q| [q[0] - o[0], q[1] - o[1]]).collect();
    let (_, g0, _) = polygon_moments(&about_o);
    let g = [g0[0] + o[0], g0[1] + o[1]];
    let local: Vec<[f64; 2]> = p.iter().map(|q| [q[0] - g[0], q[1] - g[1]]).collect();
    // Every edge of the fine mesh has exactly twice the panels of the coarse one, graded alike,
    // so that the two are one method at two resolutions.
    let half = panel_counts(&local, panels.div_ceil(2));
    let double: Vec<usize> = half.iter().map(|k| 2 * k).collect();
    let grade: Vec<bool> = half.iter().map(|&k| k >= 2).collect();
    let total: usize = double.iter().sum();
    if total > MAX_PANELS {
        return Err(BodyError::Panels {
            count: total,
            min: lo,
            max: hi,
        });
    }
    let fine = graded_nodes(&local, &double, &grade);
    let coarse = graded_nodes(&local, &half, &grade);
    let (sf, sc) = (panel_solution(&fine, rho), panel_solution(&coarse, rho));
    let about_centre = |s: &PanelSolution| move_origin(&s.added, s.conformal_centre);
    let (af, ac) = (about_centre(&sf), about_centre(&sc));
    let richardson = |f: f64, c: f64| f + (f - c) / 3.0;
    let added: Mass =
        std::array::from_fn(|i| std::array::from_fn(|j| richardson(af[i][j], ac[i][j])));
    let error: Mass = std::array::from_fn(|i| std::array::from_fn(|j| (af[i][j] - ac[i][j]).abs()));
    let c = [
        richardson(sf.conformal_centre[0], sc.conformal_centre[0]),
        richardson(sf.conformal_centre[1], sc.conformal_centre[1]),
    ];
    let shifted: Vec<[f64; 2]> = local.iter().map(|q| [q[0] - c[0], q[1] - c[1]]).collect();
    let (area, centroid, polar) = polygon_moments(&shifted);
    let (body, mass, inertia) = body_mass_about(area, centroid, polar, body_density);
    Ok(BodyMasses {
        added,
        body,
        conformal_centre: [c[0] + g[0], c[1] + g[1]],
        area,
        mass,
        inertia,
        method: format!(
            "panel method, {} and {} panels graded toward the corners, Richardson",
            fine.len(),
            coarse.len()
        ),
        error: Some(error),
    })
}

/// Reads a polygon from CSV text: one `x,y` pair per line; blank lines, `#` comments and a header
/// line that is not numeric are skipped.
pub fn polygon_from_csv(text: &str) -> Result<Vec<[f64; 2]>, BodyError> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse::<f64>().ok()).collect();
        match parsed {
            Some(v) if v.len() == 2 => out.push([v[0], v[1]]),
            None if out.is_empty() && k == 0 => continue,
            _ => {
                return Err(BodyError::File(format!(
                    "line {}: expected `x,y`, found `{l}`",
                    k + 1
                )))
            }
        }
    }
    Ok(out)
}
