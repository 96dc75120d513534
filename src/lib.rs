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

pub use lie_core::{
    check_cocycle, coboundary, coboundary_potential, families, format_dual, is_identifier, linalg,
    pair_index, pairs, Algebra, AlgebraBuilder, AlgebraError, AlgebraErrors, CentralExtension,
    Cocycle, CocycleError, ExtensionError, JacobiFailure, Matrix, Monomial, ParseRationalError,
    PolyDisplay, Polynomial, Rational, SecondCohomology, SparseVec, Symbols, TwoForm,
};

/// Paths that generated code names; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use lie_core;
}
