//! `lie`: geometric mechanics on Lie algebras.
//!
//! Declare a finite-dimensional real Lie algebra by its structure constants; check it (Jacobi,
//! cocycle conditions) with errors that say exactly what is wrong; compute its structure, its second
//! cohomology and its central extensions, all in exact rational arithmetic.
//!
//! This crate is the facade: it re-exports the exact engine [`lie_core`] and the procedural macros
//! of `lie-macros`, so a user depends on `lie` alone.
//!
#![doc = include_str!("../examples/tour.md")]
#![warn(missing_docs)]

pub use lie_core::render;
pub use lie_core::{
    check_cocycle, coboundary, coboundary_potential, families, format_dual, is_identifier, linalg,
    monomial_count, pair_index, pairs, primitive, Algebra, AlgebraBuilder, AlgebraError,
    AlgebraErrors, CasimirError, CentralExtension, CentralValue, Cocycle, CocycleError,
    Coordinates, Equations, ExtensionError, Hamiltonian, JacobiFailure, Magnetic, MassError,
    Matrix, Monomial, ParseRationalError, PoissonTensor, PolyDisplay, Polynomial, Rational,
    SchoutenFailure, SecondCohomology, Sign, SparseVec, Symbols, TwoForm, MAX_CASIMIR_UNKNOWNS,
};

/// Paths that generated code names; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use lie_core;
}
