//! The numbers layer: exact rationals that never overflow, polynomials in indexed variables and
//! in one variable, their light factoring, exact linear algebra, and the one module where floating
//! point is met.

pub mod factor;
pub(crate) mod float;
pub mod linalg;
pub(crate) mod poly;
pub mod random;
pub(crate) mod rational;
pub mod read;
pub mod upoly;
