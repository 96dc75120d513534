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
        Equations {
            coords,
            lie_poisson,
            magnetic,
            gradient,
            in_gradient,
            hamiltonian: h.clone(),
        }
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
                s = &s + &(&d * &self.rhs(i));
            }
        }
        s
    }

    /// `{H, H} = Σ_i ∂H/∂μ_i μ̇_i`, which must vanish exactly: the energy is conserved.
    pub fn energy_rate(&self) -> Polynomial {
        let mut s = Polynomial::zero();
        for i in 0..self.len() {
            s = &s + &(&self.gradient[i] * &self.rhs(i));
        }
        s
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
