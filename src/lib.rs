//! The `lie` application: the paper check, simulations of spec systems and their figures, shared
//! by the `lie` binary, its tests and its examples. Library users depend on `lie-mechanics`.
#![warn(missing_docs)]

pub mod paper;
pub mod plot;
pub mod simulate;
