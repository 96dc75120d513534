//! The Poisson and analysis layers: Lie–Poisson tensors with magnetic terms, Hamiltonians and
//! the equations of motion, Casimirs, and the exact stability analysis of a point.

pub(crate) mod casimirs;
pub(crate) mod equations;
pub(crate) mod poisson;
pub mod stability;
