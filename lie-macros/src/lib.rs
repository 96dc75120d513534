//! Procedural macros of `lie`. Use them through the facade (`lie-mechanics`), whose `spec!`
//! hands its own `$crate` path to [`spec_impl!`], so generated code finds the facade under whatever
//! name the user's Cargo.toml gives it.
//!
//! The macro parses the spec language with the same parser as the `lie` command (`lie-spec`) and
//! checks every declaration with `lie-core` at compile time, so the two cannot disagree.
#![warn(missing_docs)]

mod expand;

/// Declares Lie algebras, central extensions and Lie–Poisson systems in the spec language,
/// checked at compile time. The input is `<path to the facade>; <spec>`.
///
/// Use it as the facade's `spec!` (`lie::spec!` with the facade renamed to `lie`), which supplies
/// the path; the facade's documentation of it has a full example.
#[proc_macro]
pub fn spec_impl(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand::expand_with_crate(input.into()).into()
}
