//! Procedural macros of `lie`. Use them through the `lie` crate, which re-exports them.
//!
//! The macro parses the spec language with the same parser as the `lie` command (`lie-spec`) and
//! checks every declaration with `lie-core` at compile time, so the two cannot disagree.
#![warn(missing_docs)]

mod expand;

/// Declares Lie algebras, central extensions and Lie–Poisson systems in the spec language,
/// checked at compile time.
///
/// Every item of the spec language is accepted, with doc comments and `pub`/`pub(crate)`.
/// Use it as `lie::spec!`; the `lie` crate's documentation of it has a full example.
#[proc_macro]
pub fn spec(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand::expand(input.into()).into()
}
