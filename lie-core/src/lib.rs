//! The exact engine of `lie`: rational arithmetic that never overflows, polynomials, Lie algebras
//! given by structure constants, 2-cocycles, second cohomology and central extensions.
//!
//! ```
//! use lie_core::{families, TwoForm};
//! // se(2) has H² of dimension 1, spanned by Vx*∧Vy*; extending by it gives the oscillator algebra.
//! let se2 = families::se2();
//! let h2 = se2.second_cohomology();
//! assert_eq!(h2.dim(), 1);
//! let osc = se2.central_extension(&["A"], &h2.basis).unwrap();
//! assert!(!osc.is_split());
//! assert_eq!(osc.algebra.dim(), 4);
//! ```
//!
//! Architecture invariant: this crate does no floating-point arithmetic. `f64` appears only in the
//! explicit conversions for numerics (`Rational::to_f64`, `Polynomial::eval_f64`), whose arithmetic
//! lives in one private module; everywhere else `#![deny(clippy::float_arithmetic)]` holds the line.
#![warn(missing_docs)]
#![deny(clippy::float_arithmetic)]

mod algebras;
mod extensions;
mod mechanics;
mod numbers;
pub mod render;

// The layers' modules, at the paths they have always had.
use algebras::{algebra, declare, declared, jacobi, origin, parametric, table};
pub use algebras::{chevalley, families, grading};
use extensions::{cocycle, cohomology, extension};
use mechanics::{casimirs, equations, poisson};
pub use mechanics::{conditions, stability};
pub use numbers::{factor, linalg, random, read, upoly};
use numbers::{float, poly, rational};

pub use algebra::{
    is_identifier, Algebra, AlgebraBuilder, AlgebraError, AlgebraErrors, JacobiFailure,
};
pub use casimirs::{
    casimir_generators, primitive, CasimirError, InvariantCount, SpecialValue, MAX_CASIMIRS,
    MAX_CASIMIR_MONOMIALS, MAX_CASIMIR_UNKNOWNS,
};
pub use cocycle::{
    check_cocycle, coboundary, coboundary_potential, format_dual, pair_index, pairs, two_forms_at,
    Cocycle, CocycleError, TwoForm,
};
pub use cohomology::{SecondCohomology, MAX_EXACT_WORK};
pub use declared::{
    algebra_from_constants, family_from_constants, polynomial_from_constants,
    two_form_from_constants, DeclaredAlgebra,
};
pub use equations::{Conserved, Equations, Hamiltonian, MassError, MAX_RATE_WORK};
pub use extension::{CentralExtension, ExtensionError};
pub use grading::Grading;
pub use linalg::{Matrix, SparseVec};
pub use origin::{Located, PairOrigins};
pub use parametric::{ParametricAlgebra, ParametricVec};
pub use poisson::{
    monomial_count, CentralValue, Coordinates, Magnetic, PoissonError, PoissonTensor,
    SchoutenFailure, Sign,
};
pub use poly::{Monomial, PolyDisplay, Polynomial, Symbols};
pub use rational::{ParseRationalError, Rational};
pub use upoly::UPoly;
