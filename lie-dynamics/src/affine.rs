//! Affine coadjoint actions, for any algebra with a cocycle: the coadjoint action of the central
//! extension, restricted to the hyperplane where the central coordinates are fixed,
//! `g · μ = Ad*_{g⁻¹} μ + ψ(g)`. Its orbits are the symplectic leaves of the magnetic bracket.
//!
//! Numerically, `g = exp(ξ)` acts on `ν = (μ, c)` by `ν ↦ exp(−ad_ξ)ᵀ ν` (the matrix exponential of
//! nalgebra), which is `⟨Ad*_{g⁻¹} ν, η⟩ = ⟨ν, Ad_{g⁻¹} η⟩`.

use nalgebra::DMatrix;

use lie_core::Algebra;
use lie_core::{CentralValue, PoissonTensor};

/// The affine coadjoint action of an algebra with a cocycle, through its central extension.
#[derive(Clone, Debug)]
pub struct AffineCoadjoint {
    base_dim: usize,
    ad: Vec<DMatrix<f64>>,
    central: Vec<f64>,
}

impl AffineCoadjoint {
    /// The action for the extension `ext` whose first `base_dim` basis elements span the base and
    /// whose remaining ones are central, with the central coordinates fixed at `central`.
    /// `None` when the counts do not match.
    pub fn new(ext: &Algebra, base_dim: usize, central: &[f64]) -> Option<AffineCoadjoint> {
        let m = ext.dim();
        if base_dim + central.len() != m {
            return None;
        }
        let ad = (0..m)
            .map(|i| {
                let a = ext.ad_basis(i);
                DMatrix::from_fn(m, m, |r, c| a.get(r, c).to_f64())
            })
            .collect();
        Some(AffineCoadjoint {
            base_dim,
            ad,
            central: central.to_vec(),
        })
    }

    /// The action whose orbits are the symplectic leaves of a magnetic Poisson tensor, for given
    /// parameter values; `None` when the magnetic term is not a cocycle or a length is wrong.
    pub fn for_tensor(t: &PoissonTensor, params: &[f64]) -> Option<AffineCoadjoint> {
        if params.len() != t.coordinates().parameters.len() {
            return None;
        }
        let (ext, values) = t.central_extension()?;
        let central: Vec<f64> = values
            .iter()
            .map(|v| match v {
                CentralValue::Parameter(r) => params[*r],
                CentralValue::One => 1.0,
            })
            .collect();
        AffineCoadjoint::new(&ext, t.dim(), &central)
    }

    /// The dimension of the base algebra.
    pub fn dim(&self) -> usize {
        self.base_dim
    }

    fn ad_of(&self, xi: &[f64]) -> DMatrix<f64> {
        let m = self.ad.len();
        let mut a = DMatrix::zeros(m, m);
        for (x, ad) in xi.iter().zip(&self.ad) {
            a += ad * *x;
        }
        a
    }

    /// `(μ, c)`: μ on the hyperplane of the fixed central coordinates.
    fn lift(&self, mu: &[f64]) -> DMatrix<f64> {
        let mut nu = DMatrix::zeros(self.ad.len(), 1);
        for (k, x) in mu.iter().take(self.base_dim).enumerate() {
            nu[k] = *x;
        }
        for (k, c) in self.central.iter().enumerate() {
            nu[self.base_dim + k] = *c;
        }
        nu
    }

    /// `exp(ξ) · μ = Ad*_{exp(−ξ)} μ + ψ(exp ξ)` for `ξ` in the base algebra (length `dim`), or in
    /// the extension (its central part acts trivially).
    pub fn act(&self, xi: &[f64], mu: &[f64]) -> Vec<f64> {
        let nu = self.lift(mu);
        let e = (-self.ad_of(xi)).exp();
        let out = e.transpose() * nu;
        (0..self.base_dim).map(|k| out[k]).collect()
    }

    /// The affine part `ψ(exp ξ)`: the action on `μ = 0`.
    pub fn psi(&self, xi: &[f64]) -> Vec<f64> {
        self.act(xi, &vec![0.0; self.base_dim])
    }

    /// The infinitesimal generator of the action along the basis element `e_i` at `μ`:
    /// `d/dt exp(t e_i) · μ` at `t = 0`, that is `−ad_{e_i}ᵀ (μ, c)` on the base.
    pub fn generator(&self, i: usize, mu: &[f64]) -> Vec<f64> {
        let nu = self.lift(mu);
        let g = -(self.ad[i].transpose() * nu);
        (0..self.base_dim).map(|k| g[k]).collect()
    }
}

/// The rank of a set of vectors (of one length), by an SVD with relative tolerance `tol`;
/// `None` where an entry is not finite or the lengths differ.
pub fn numeric_rank(vectors: &[Vec<f64>], tol: f64) -> Option<usize> {
    if vectors.is_empty() {
        return Some(0);
    }
    let n = vectors[0].len();
    if vectors.iter().any(|v| v.len() != n) {
        return None;
    }
    let m = DMatrix::from_fn(vectors.len(), n, |r, c| vectors[r][c]);
    let sv = crate::equilibria::svd(m, false, false)?.singular_values;
    let max = sv.iter().cloned().fold(0.0, f64::max);
    Some(sv.iter().filter(|s| **s > tol * max.max(1e-300)).count())
}
