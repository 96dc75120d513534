//! The cohomology layer: 2-forms and 2-cocycles, the second cohomology H²(g, ℝ), central
//! extensions.

pub(crate) mod cocycle;
pub(crate) mod cohomology;
pub(crate) mod extension;
