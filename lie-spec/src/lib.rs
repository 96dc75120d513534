//! The spec language of `lie`, one parser for the `lie` command and the proc-macros.
//!
//! ```text
//! algebra Se2 {
//!     basis Omega, Vx, Vy;
//!     dual Pi, Px, Py;
//!     [Omega, Vx] = Vy;
//!     [Omega, Vy] = -Vx;
//! }
//! algebra Osc = extend Se2 {
//!     central A;
//!     dual p;
//!     cocycle (Vx, Vy) = 1;
//! }
//! system Circulation on Se2 {
//!     bracket minus;
//!     magnetic (Vx, Vy) = Gamma;
//!     hamiltonian kinetic;
//! }
//! ```
//!
//! The text is tokenised as Rust (so `//` comments and `///` doc comments work) and parsed with
//! `syn`, which keeps a span on every token: a line and column when the text comes from a file,
//! the user's source location inside a macro. [`parse`] gives the syntax tree ([`ast`]),
//! [`resolve()`] checks it with lie-core and builds the [`Model`].
#![warn(missing_docs)]

pub mod ast;
pub mod diag;
mod print;
mod resolve;

pub use print::print_algebra;
pub use resolve::{
    implicit_system, parse_polynomial, resolve, AlgebraModel, ExtensionModel, Model, SpecError,
    SystemModel,
};

/// The largest spec text accepted, in bytes.
pub const MAX_SPEC_BYTES: usize = 1 << 20;

/// Parses spec text into its syntax tree.
///
/// Outside a procedural macro, spans carry line and column through a per-thread source map that
/// would otherwise keep every text ever parsed (and overflow its 32-bit positions after about
/// 4 GiB). Each call therefore clears it first: spans from an earlier call on the same thread are
/// no longer valid, so render an error's diagnostic before parsing the next text.
pub fn parse(text: &str) -> syn::Result<ast::Spec> {
    proc_macro2::extra::invalidate_current_thread_spans();
    if text.len() > MAX_SPEC_BYTES {
        return Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            format!(
                "the spec is {} bytes long; the limit is {MAX_SPEC_BYTES} bytes",
                text.len()
            ),
        ));
    }
    if text.trim().is_empty() {
        return Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            "the spec is empty; declare an item like `algebra Se2 { basis Omega, Vx, Vy; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }`",
        ));
    }
    syn::parse_str(text)
}

/// Why spec text could not be turned into a model.
#[derive(Debug)]
pub enum LoadError {
    /// The text does not parse (exit code 2 in the `lie` command).
    Parse(Vec<SpecError>),
    /// The text parses but declares something invalid (exit code 1).
    Invalid(Vec<SpecError>),
}

impl LoadError {
    /// The errors.
    pub fn errors(&self) -> &[SpecError] {
        match self {
            LoadError::Parse(e) | LoadError::Invalid(e) => e,
        }
    }
}

/// Parses and resolves spec text.
pub fn load(text: &str) -> Result<Model, LoadError> {
    let spec = parse(text).map_err(|e| {
        LoadError::Parse(
            e.into_iter()
                .map(|e| SpecError {
                    span: e.span(),
                    message: e.to_string(),
                })
                .collect(),
        )
    })?;
    resolve(&spec).map_err(LoadError::Invalid)
}
