//! The algebra layer: Lie algebras by their structure constants (the bracket table, the checks of
//! a declaration, the Jacobi identity), their structure theory, the standard families and the
//! simple algebras, algebras with parameters, gradings, and the constructors generated code calls.

#[allow(clippy::module_inception)]
pub(crate) mod algebra;
pub mod chevalley;
pub(crate) mod declare;
pub(crate) mod declared;
pub mod families;
pub mod grading;
pub(crate) mod jacobi;
pub(crate) mod origin;
pub(crate) mod parametric;
pub(crate) mod structure;
pub(crate) mod table;
