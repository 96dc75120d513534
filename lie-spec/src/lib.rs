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
//! The text is tokenised as Rust tokenises it (so `//` comments and `///` doc comments work), by a
//! lexer of its own for the common text and by `proc_macro2`'s tokenizer for the rest, and read by
//! one grammar that the macro's input goes through too. Every token keeps its [`Span`]: a line and
//! column when the text comes from a file, the user's source location inside a macro. [`parse`]
//! gives the syntax tree ([`ast`]), [`resolve()`] checks it with lie-core and builds the
//! [`Model`].
#![warn(missing_docs)]

pub mod ast;
pub mod diag;
mod error;
mod print;
mod resolve;
mod token;
pub mod verdict;

pub use ast::{MAX_DIGITS, MAX_NESTING};
pub use error::{Diagnostic, LoadError, Location};
pub use print::{print_algebra, print_family};
pub use resolve::{
    expression_error, implicit_family_system, implicit_system, parse_level, parse_polynomial,
    resolve, AlgebraModel, ExtensionModel, FamilyModel, Model, SpecError, SystemModel, MAX_DEGREE,
    MAX_EXPANSION_WORK, MAX_TERMS,
};
pub use token::{Ident, Span};

/// The largest spec text accepted, in bytes.
pub const MAX_SPEC_BYTES: usize = 1 << 20;

/// Parses spec text into its syntax tree.
///
/// The text is tokenised with a line and column on every token and read by the one grammar of
/// [`ast`], which the macro's input goes through too.
pub fn parse(text: &str) -> Result<ast::Spec, SpecError> {
    if text.len() > MAX_SPEC_BYTES {
        return Err(SpecError {
            span: Span::text_start(),
            message: format!(
                "the spec is {} bytes long; the limit is {MAX_SPEC_BYTES} bytes",
                text.len()
            ),
        });
    }
    if text.trim().is_empty() {
        return Err(empty(Span::text_start()));
    }
    let tokens = token::lex(text)?;
    let spec = ast::Spec::parse(&mut token::Cursor::new(&tokens, Span::text_start()))?;
    not_empty(spec, Span::text_start())
}

/// Parses a token stream (the input of the `spec!` macro) into its syntax tree, with exactly the
/// checks of [`parse`] that apply to tokens (the text limits apply to text before tokenising).
pub fn parse_tokens(tokens: proc_macro2::TokenStream) -> Result<ast::Spec, SpecError> {
    if tokens.is_empty() {
        return Err(empty(Span::call_site()));
    }
    let tokens = token::from_tokens(tokens);
    let spec = ast::Spec::parse(&mut token::Cursor::new(&tokens, Span::call_site()))?;
    not_empty(spec, Span::call_site())
}

fn empty(span: Span) -> SpecError {
    SpecError {
        span,
        message: "the spec is empty; declare an item like `algebra Se2 { basis Omega, Vx, Vy; [Omega, Vx] = Vy; [Omega, Vy] = -Vx; }`".into(),
    }
}

/// A spec of comments alone is as empty as an empty text.
fn not_empty(spec: ast::Spec, span: Span) -> Result<ast::Spec, SpecError> {
    if spec.items.is_empty() {
        Err(empty(span))
    } else {
        Ok(spec)
    }
}

/// How deeply brackets of any kind (`( [ {`) may nest in a spec text. The tokenizer is recursive,
/// so without a limit a text of a million `(` would overflow the stack instead of being refused.
pub const MAX_TEXT_NESTING: usize = 2 * ast::MAX_NESTING;

/// Refuses a text whose brackets nest deeper than [`MAX_TEXT_NESTING`], before the tokenizer
/// reads it (the lexer of the common text counts its own depth and leaves deeper text to it).
/// Comments and string literals are skipped, as the tokenizer skips them.
pub(crate) fn check_nesting(text: &str) -> Result<(), SpecError> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0, 0usize);
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut open = 1;
                i += 2;
                while i < b.len() && open > 0 {
                    if b[i..].starts_with(b"/*") {
                        open += 1;
                        i += 2;
                    } else if b[i..].starts_with(b"*/") {
                        open -= 1;
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_TEXT_NESTING {
                    return Err(SpecError {
                        span: span_at(text, i),
                        message: format!(
                            "brackets nest more than {MAX_TEXT_NESTING} deep here; \
                             a spec needs only a few levels"
                        ),
                    });
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

/// The span of the character at byte `at` of `text`: its line (from 1) and column (in characters).
fn span_at(text: &str, at: usize) -> Span {
    let before = &text[..at];
    let line = 1 + before.matches('\n').count();
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count());
    Span::Text(Location::on_line(line, column, column + 1))
}

/// Parses and resolves spec text.
pub fn load(text: &str) -> Result<Model, LoadError> {
    load_with_tree(text).map(|(_, model)| model)
}

/// [`load`], with the syntax tree the model was resolved from: a caller about to exit may leave
/// both to the system rather than free a large spec's tree piece by piece.
pub fn load_with_tree(text: &str) -> Result<(ast::Spec, Model), LoadError> {
    let spec = parse(text).map_err(LoadError::parse)?;
    let model = resolve(&spec).map_err(|e| LoadError::invalid(&e))?;
    Ok((spec, model))
}
