//! The numeric layer of `lie`: vector fields in `f64`, integrators that preserve structure,
//! exact equations compiled to flat term lists, the affine coadjoint action of a central extension,
//! and the groups of the circulation problem.
//!
//! Everything here is floating point (and nalgebra); the exact work it starts from is `lie-core`'s.
#![warn(missing_docs)]

mod affine;
pub mod continuation;
pub mod equilibria;
pub mod field;
pub mod groups;
pub mod integrate;
pub mod numeric;
pub mod simulate;
pub mod stability;
mod vector_field;

pub use affine::{numeric_rank, AffineCoadjoint};
pub use vector_field::VectorField;
