//! Hamiltonians and the Lie–Poisson equations of motion `μ̇_i = Σ_j Λ_ij(μ) ∂H/∂μ_j`.

use std::fmt;

use crate::poisson::{Coordinates, PoissonTensor};
use crate::{Matrix, Polynomial, Rational};

/// A Hamiltonian on g*.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Hamiltonian {
    /// The kinetic energy `H = ½ μᵀ M⁻¹ μ` for a symmetric positive-definite mass matrix `M`. The
    /// equations are written in the gradient `∂H/∂μ_j` (for se(2): `Omega, Vx, Vy`), as papers
    /// write them, so they hold for every `M`.
    Kinetic,
    /// A polynomial in the dual coordinates (and possibly the parameters), in the layout of
    /// [`Coordinates`]; the equations are expanded in `μ`.
    Polynomial(Polynomial),
}

/// Why a kinetic Hamiltonian could not be formed from a mass matrix.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MassError {
    /// The matrix is not `n × n`.
    Shape {
        /// The dimension required.
        expected: usize,
        /// The rows and columns found.
        found: (usize, usize),
    },
    /// `M_ij ≠ M_ji`.
    NotSymmetric {
        /// Row.
        i: usize,
        /// Column.
        j: usize,
    },
    /// The leading principal minor of this order is not positive (so `M` is singular or
    /// indefinite).
    NotPositiveDefinite {
        /// The order of the first non-positive leading minor.
        order: usize,
        /// Its value.
        minor: Rational,
    },
}

impl fmt::Display for MassError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MassError::Shape { expected, found } => write!(
                f,
                "the mass matrix is {}×{}, expected {expected}×{expected}",
                found.0, found.1
            ),
            MassError::NotSymmetric { i, j } => write!(
                f,
                "the mass matrix is not symmetric: entry ({}, {}) differs from ({}, {})",
                i + 1,
                j + 1,
                j + 1,
                i + 1
            ),
            MassError::NotPositiveDefinite { order, minor } => write!(
                f,
                "the mass matrix is not positive definite: its leading minor of order {order} is {minor} (all must be > 0)"
            ),
        }
    }
}

impl std::error::Error for MassError {}

impl Hamiltonian {
    /// `½ μᵀ M⁻¹ μ` as a polynomial in the dual coordinates, for a symmetric positive-definite `M`
    /// (checked by Sylvester's criterion, exactly).
    pub fn kinetic_polynomial(mass: &Matrix, n: usize) -> Result<Polynomial, MassError> {
        if mass.nrows() != n || mass.ncols() != n {
            return Err(MassError::Shape {
                expected: n,
                found: (mass.nrows(), mass.ncols()),
            });
        }
        for i in 0..n {
            for j in i + 1..n {
                if mass.get(i, j) != mass.get(j, i) {
                    return Err(MassError::NotSymmetric { i, j });
                }
            }
        }
        for k in 1..=n {
            let minor = Matrix::from_rows(
                (0..k)
                    .map(|i| (0..k).map(|j| mass.get(i, j).clone()).collect())
                    .collect(),
            )
            .and_then(|m| m.determinant())
            .unwrap_or(Rational::ZERO);
            if minor <= Rational::ZERO {
                return Err(MassError::NotPositiveDefinite { order: k, minor });
            }
        }
        let inv = mass
            .inverse()
            .expect("positive definite matrices are invertible");
        let half = Rational::new(1, 2).expect("non-zero denominator");
        let mut h = Polynomial::zero();
        for i in 0..n {
            for j in 0..n {
                let c = &half * inv.get(i, j);
                h = &h + &(&Polynomial::term(c, crate::Monomial::var(i)) * &Polynomial::var(j));
            }
        }
        Ok(h)
    }
}

/// The most products of terms the printed rate checks (`{H, H}`, `{C, H}`) expand; beyond it
/// they are decided from the structure instead (see [`Conserved::ByStructure`]).
pub const MAX_RATE_WORK: u64 = 10_000_000;

/// How a conservation law `dC/dt = {C, H} = 0` was decided.
#[derive(Clone, Debug, PartialEq)]
pub enum Conserved {
    /// The rate expanded exactly: conserved when it is zero.
    Expanded(Polynomial),
    /// Too large to expand (`work` products of terms), and zero for a structural reason checked
    /// exactly instead: `Λ` antisymmetric (for `{H, H}`), or `{C, μ_j} = 0` for every `j` (for a
    /// Casimir `C`), either of which makes the rate vanish for every `H`.
    ByStructure {
        /// The products of terms the expansion would take.
        work: u64,
    },
    /// Too large to expand, and no structural reason holds: not decided.
    Undecided {
        /// The products of terms the expansion would take.
        work: u64,
    },
}

impl Conserved {
    /// True when the quantity is shown conserved, by either way.
    pub fn holds(&self) -> bool {
        match self {
            Conserved::Expanded(p) => p.is_zero(),
            Conserved::ByStructure { .. } => true,
            Conserved::Undecided { .. } => false,
        }
    }
}

/// `Σ_i a_i b_i`, or the work it would take when that is over `limit`.
fn rate_within(parts: &[(Polynomial, Polynomial)], limit: u64) -> Result<Polynomial, u64> {
    let work = parts.iter().fold(0u64, |w, (a, b)| {
        w.saturating_add((a.len() as u64).saturating_mul(b.len() as u64))
    });
    if work > limit {
        return Err(work);
    }
    let mut s = Polynomial::zero();
    for (a, b) in parts {
        s.add_product(a, b);
    }
    Ok(s)
}

/// The equations of motion `μ̇_i = Σ_j Λ_ij ∂H/∂μ_j`, each right-hand side split into its
/// Lie–Poisson part and its magnetic part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Equations {
    coords: Coordinates,
    lie_poisson: Vec<Polynomial>,
    magnetic: Vec<Polynomial>,
    gradient: Vec<Polynomial>,
    in_gradient: bool,
    hamiltonian: Hamiltonian,
    antisymmetric: bool,
}

impl Equations {
    /// Derives the equations of `h` on the Poisson tensor `tensor`.
    pub fn derive(tensor: &PoissonTensor, h: &Hamiltonian) -> Equations {
        let n = tensor.dim();
        let coords = tensor.coordinates().clone();
        let (gradient, in_gradient): (Vec<Polynomial>, bool) = match h {
            Hamiltonian::Kinetic => (
                (0..n).map(|j| Polynomial::var(coords.grad(j))).collect(),
                true,
            ),
            Hamiltonian::Polynomial(p) => {
                ((0..n).map(|j| p.derivative(coords.mu(j))).collect(), false)
            }
        };
        let mut lie_poisson = Vec::with_capacity(n);
        let mut magnetic = Vec::with_capacity(n);
        for i in 0..n {
            let mut lp = Polynomial::zero();
            let mut mg = Polynomial::zero();
            for (j, g) in gradient.iter().enumerate() {
                if i == j || g.is_zero() {
                    continue;
                }
                lp.add_product(&tensor.lie_poisson_entry(i, j), g);
                mg.add_product(&tensor.magnetic_entry(i, j), g);
            }
            lie_poisson.push(lp);
            magnetic.push(mg);
        }
        let antisymmetric =
            (0..n).all(|i| (i..n).all(|j| (&tensor.entry(i, j) + &tensor.entry(j, i)).is_zero()));
        Equations {
            coords,
            lie_poisson,
            magnetic,
            gradient,
            in_gradient,
            hamiltonian: h.clone(),
            antisymmetric,
        }
    }

    /// True when the tensor the equations came from is antisymmetric, `Λ_ij = −Λ_ji` (checked
    /// exactly, entry by entry). Then `{H, H} = Σ_ij Λ_ij ∂_iH ∂_jH = 0` for every `H`: the
    /// verdict on energy when [`Equations::energy_conservation`] is too large to expand.
    pub fn tensor_is_antisymmetric(&self) -> bool {
        self.antisymmetric
    }

    /// The Hamiltonian the equations were derived from.
    pub fn hamiltonian(&self) -> &Hamiltonian {
        &self.hamiltonian
    }

    /// The variable names and layout.
    pub fn coordinates(&self) -> &Coordinates {
        &self.coords
    }

    /// True when the right-hand sides are written in the gradient components (kinetic case).
    pub fn in_gradient(&self) -> bool {
        self.in_gradient
    }

    /// The number of equations.
    pub fn len(&self) -> usize {
        self.lie_poisson.len()
    }

    /// True for a zero-dimensional system.
    pub fn is_empty(&self) -> bool {
        self.lie_poisson.is_empty()
    }

    /// The whole right-hand side of `μ̇_i`.
    pub fn rhs(&self, i: usize) -> Polynomial {
        &self.lie_poisson[i] + &self.magnetic[i]
    }

    /// The parameters (by index) that stand in a denominator of the Hamiltonian or of a
    /// right-hand side (a family's structure constants, a magnetic `Gamma/m`), increasing: the
    /// ones numeric code must not be given the value 0.
    pub fn denominator_parameters(&self) -> Vec<usize> {
        let h = match &self.hamiltonian {
            Hamiltonian::Polynomial(h) => h.denominator_variables(),
            Hamiltonian::Kinetic => Vec::new(),
        };
        let mut v: Vec<usize> = h
            .into_iter()
            .chain((0..self.len()).flat_map(|i| self.rhs(i).denominator_variables()))
            .filter_map(|v| v.checked_sub(self.coords.param(0)))
            .filter(|r| *r < self.coords.parameters.len())
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// True when floating-point code can evaluate these equations, their Jacobian, the
    /// Hamiltonian and its gradient: every coefficient fits the range of `f64`
    /// ([`Polynomial::fits_f64`]). The generators of numeric code refuse equations that do not.
    pub fn fits_f64(&self) -> bool {
        let h = match self.hamiltonian() {
            Hamiltonian::Kinetic => true,
            Hamiltonian::Polynomial(h) => h.fits_f64(),
        };
        h && (0..self.len()).all(|i| self.rhs(i).fits_f64() && self.gradient(i).fits_f64())
    }

    /// The Lie–Poisson part of `μ̇_i`.
    pub fn lie_poisson_part(&self, i: usize) -> &Polynomial {
        &self.lie_poisson[i]
    }

    /// The magnetic part of `μ̇_i` (for circulation, the Kutta–Zhukowski force).
    pub fn magnetic_part(&self, i: usize) -> &Polynomial {
        &self.magnetic[i]
    }

    /// `∂H/∂μ_j`: the gradient symbol in the kinetic case, the derivative otherwise.
    pub fn gradient(&self, j: usize) -> &Polynomial {
        &self.gradient[j]
    }

    /// `dC/dt = Σ_i ∂C/∂μ_i μ̇_i` for a polynomial `C` in the layout's variables, exactly.
    pub fn time_derivative(&self, c: &Polynomial) -> Polynomial {
        let mut s = Polynomial::zero();
        for i in 0..self.len() {
            let d = c.derivative(self.coords.mu(i));
            if !d.is_zero() {
                s.add_product(&d, &self.rhs(i));
            }
        }
        s
    }

    /// Whether a Casimir candidate `c` of `tensor` (the tensor these equations were derived on) is
    /// conserved: `dC/dt` expanded exactly when that takes at most `limit` products of terms,
    /// otherwise `{C, μ_j} = 0` checked exactly for every coordinate `μ_j`.
    pub fn casimir_conservation(
        &self,
        tensor: &PoissonTensor,
        c: &Polynomial,
        limit: u64,
    ) -> Conserved {
        let parts: Vec<(Polynomial, Polynomial)> = (0..self.len())
            .map(|i| (c.derivative(self.coords.mu(i)), self.rhs(i)))
            .collect();
        match rate_within(&parts, limit) {
            Ok(rate) => Conserved::Expanded(rate),
            Err(work) => {
                let mu = |j| Polynomial::var(tensor.coordinates().mu(j));
                if (0..tensor.dim()).all(|j| tensor.bracket(c, &mu(j)).is_zero()) {
                    Conserved::ByStructure { work }
                } else {
                    Conserved::Undecided { work }
                }
            }
        }
    }

    /// `{H, H} = Σ_i ∂H/∂μ_i μ̇_i`, which must vanish exactly: the energy is conserved.
    pub fn energy_rate(&self) -> Polynomial {
        let mut s = Polynomial::zero();
        for i in 0..self.len() {
            s.add_product(&self.gradient[i], &self.rhs(i));
        }
        s
    }

    /// Whether the energy is conserved: `{H, H}` expanded exactly when that takes at most `limit`
    /// products of terms, otherwise the antisymmetry of `Λ`, checked exactly when the equations
    /// were derived.
    pub fn energy_conservation(&self, limit: u64) -> Conserved {
        let parts: Vec<(Polynomial, Polynomial)> = (0..self.len())
            .map(|i| (self.gradient[i].clone(), self.rhs(i)))
            .collect();
        match rate_within(&parts, limit) {
            Ok(rate) => Conserved::Expanded(rate),
            Err(work) if self.antisymmetric => Conserved::ByStructure { work },
            Err(work) => Conserved::Undecided { work },
        }
    }

    /// Plain text, one line per equation: `Pi' = Px*Vy - Py*Vx`.
    pub fn to_text(&self) -> String {
        let names = self.coords.symbols();
        let mut out = String::new();
        for i in 0..self.len() {
            out.push_str(&format!(
                "{}' = {}\n",
                self.coords.dual[i],
                self.rhs(i).display(&names)
            ));
        }
        out
    }
}
