//! The Poisson and analysis layers: Lie–Poisson tensors with magnetic terms, Hamiltonians and
//! the equations of motion, Casimirs, the exact stability analysis of a point, and stability
//! conditions in closed form.

pub(crate) mod casimirs;
pub mod conditions;
pub(crate) mod equations;
pub(crate) mod poisson;
pub mod stability;
