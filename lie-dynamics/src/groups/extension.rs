//! The central extension `G ×_B ℝ` of a Lie group by a real-valued group 2-cocycle `B`:
//! `(g, a)(h, b) = (gh, a + b + B(g, h))`. Its Lie algebra is the central extension of `g` by the
//! Lie algebra cocycle of `B`, `C(ξ, η) = ∂²/∂s∂t [B(exp tξ, exp sη) − B(exp sη, exp tξ)]` at 0;
//! its coadjoint orbits at a fixed central value are the leaves of the magnetic bracket.
//!
//! The exponential of `(ξ, α)` is `(exp ξ, α + I(ξ))` with `I(ξ) = ∫₀¹ ∂_h B(exp tξ, exp hξ)|₀ dt`
//! (the one-parameter subgroup's central part solves `a′(t) = α + ∂_h B(g(t), exp hξ)|₀`); the
//! integral is taken by Gauss–Legendre quadrature and the derivatives by central differences, so
//! exp, log, Ad and the bracket are accurate to about 10⁻⁹ (the shared test suite checks them at
//! that tolerance), where the other groups here are exact to round-off.

use std::fmt::Debug;
use std::ops::{Index, IndexMut};

use super::{oscillator_cocycle, LieGroup, Se2Element, Tangent};

/// A real-valued group 2-cocycle, normalised: `B(e, g) = B(g, e) = 0` and
/// `B(g, h) + B(gh, k) = B(g, hk) + B(h, k)`.
pub trait GroupCocycle<G: LieGroup>: Copy + Debug + Default {
    /// `B(g, h)`.
    fn value(&self, g: &G, h: &G) -> f64;
}

/// The oscillator group's cocycle on SE(2), `B((R_θ, x₀), (R_ψ, y₀)) = ω(x₀, R_θ y₀)`
/// ([`oscillator_cocycle`]); its Lie algebra cocycle is `2 V_x* ∧ V_y*`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OscillatorCocycle;

impl GroupCocycle<Se2Element> for OscillatorCocycle {
    fn value(&self, g: &Se2Element, h: &Se2Element) -> f64 {
        oscillator_cocycle(g, h)
    }
}

/// The oscillator group: SE(2) centrally extended by [`OscillatorCocycle`].
pub type OscElement = Extension<Se2Element, OscillatorCocycle>;

/// Coordinates on the extended algebra: the base's, then the central one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extended<V> {
    /// The base part.
    pub base: V,
    /// The central part.
    pub central: f64,
}

impl<V: Tangent> Index<usize> for Extended<V> {
    type Output = f64;
    fn index(&self, i: usize) -> &f64 {
        if i < V::DIM {
            &self.base[i]
        } else {
            &self.central
        }
    }
}

impl<V: Tangent> IndexMut<usize> for Extended<V> {
    fn index_mut(&mut self, i: usize) -> &mut f64 {
        if i < V::DIM {
            &mut self.base[i]
        } else {
            &mut self.central
        }
    }
}

impl<V: Tangent> Tangent for Extended<V> {
    const DIM: usize = V::DIM + 1;
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        Extended {
            base: V::from_fn(&mut f),
            central: f(V::DIM),
        }
    }
}

/// An element `(g, a)` of the central extension of `G` by the cocycle `B`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extension<G, B> {
    /// The part in `G`.
    pub g: G,
    /// The central part.
    pub a: f64,
    /// The cocycle (a zero-sized type for the cocycles here).
    pub cocycle: B,
}

impl<G: LieGroup, B: GroupCocycle<G>> Extension<G, B> {
    /// `(g, a)`.
    pub fn new(g: G, a: f64) -> Self {
        Extension {
            g,
            a,
            cocycle: B::default(),
        }
    }

    /// `I(ξ) = ∫₀¹ ∂_h B(exp tξ, exp hξ)|₀ dt`, the central part that `exp(ξ, 0)` acquires.
    fn twist(xi: &G::Tangent) -> f64 {
        let b = B::default();
        let d = |t: f64| {
            let g = G::exp(&xi.scaled(t));
            (b.value(&g, &G::exp(&xi.scaled(STEP))) - b.value(&g, &G::exp(&xi.scaled(-STEP))))
                / (2.0 * STEP)
        };
        gauss_legendre(d)
    }
}

/// The step of the central differences.
const STEP: f64 = 1e-5;

/// `∫₀¹ f` by 8-point Gauss–Legendre on four panels.
fn gauss_legendre(f: impl Fn(f64) -> f64) -> f64 {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let panels = 4;
    let h = 1.0 / panels as f64;
    let mut s = 0.0;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for k in 0..4 {
            let dx = X[k] * h / 2.0;
            s += W[k] * (f(mid - dx) + f(mid + dx));
        }
    }
    s * h / 2.0
}

impl<G: LieGroup, B: GroupCocycle<G>> LieGroup for Extension<G, B> {
    type Tangent = Extended<G::Tangent>;
    fn identity() -> Self {
        Extension::new(G::identity(), 0.0)
    }
    /// `(g, a)(h, b) = (gh, a + b + B(g, h))`.
    fn compose(&self, h: &Self) -> Self {
        Extension::new(
            self.g.compose(&h.g),
            self.a + h.a + self.cocycle.value(&self.g, &h.g),
        )
    }
    /// `(g, a)⁻¹ = (g⁻¹, −a − B(g, g⁻¹))`.
    fn inverse(&self) -> Self {
        let gi = self.g.inverse();
        Extension::new(gi, -self.a - self.cocycle.value(&self.g, &gi))
    }
    fn exp(xi: &Self::Tangent) -> Self {
        Extension::new(G::exp(&xi.base), xi.central + Self::twist(&xi.base))
    }
    fn log(&self) -> Self::Tangent {
        let base = self.g.log();
        Extended {
            base,
            central: self.a - Self::twist(&base),
        }
    }
    /// `Ad_(g, a)(η, β) = (Ad_g η, β + d/dt [B(g, exp tη) + B(g exp tη, g⁻¹)]|₀)`.
    fn adjoint(&self, xi: &Self::Tangent) -> Self::Tangent {
        let gi = self.g.inverse();
        let c = |t: f64| {
            let e = G::exp(&xi.base.scaled(t));
            self.cocycle.value(&self.g, &e) + self.cocycle.value(&self.g.compose(&e), &gi)
        };
        Extended {
            base: self.g.adjoint(&xi.base),
            central: xi.central + (c(STEP) - c(-STEP)) / (2.0 * STEP),
        }
    }
    /// `[(ξ, α), (η, β)] = ([ξ, η], C(ξ, η))`, `C` the Lie algebra cocycle of `B`.
    fn bracket(x: &Self::Tangent, y: &Self::Tangent) -> Self::Tangent {
        let b = B::default();
        let eps = 1e-4;
        let f = |t: f64, s: f64| {
            let g = G::exp(&x.base.scaled(t));
            let h = G::exp(&y.base.scaled(s));
            b.value(&g, &h) - b.value(&h, &g)
        };
        Extended {
            base: G::bracket(&x.base, &y.base),
            central: (f(eps, eps) - f(eps, -eps) - f(-eps, eps) + f(-eps, -eps))
                / (4.0 * eps * eps),
        }
    }
}
