//! The errors of loading spec text: resolved places (line and column), so that they outlive the
//! parse, cross threads, and go into `Box<dyn Error + Send + Sync>` with `?`.

use std::fmt;

use proc_macro2::Span;

use crate::SpecError;

/// A place in spec text: the line (from 1) and column (in characters, from 0) where the offending
/// token starts and ends, as the tokenizer counts them. In 32 bits each (a spec text is at most
/// [`crate::MAX_SPEC_BYTES`] long; a macro input's place past 2³² saturates), so that a syntax
/// tree of a large spec, a place on every name, stays small.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Location {
    /// The line of the first character, from 1.
    pub line: u32,
    /// The column of the first character, in characters from 0.
    pub column: u32,
    /// The line of the end.
    pub end_line: u32,
    /// The column just past the last character.
    pub end_column: u32,
}

impl Location {
    /// The place of a `proc_macro2` span (of the text most recently tokenised by `proc_macro2`
    /// on this thread, outside a macro).
    pub fn of(span: Span) -> Location {
        let (start, end) = (span.start(), span.end());
        Location {
            line: narrow(start.line.max(1)),
            column: narrow(start.column),
            end_line: narrow(end.line.max(1)),
            end_column: narrow(end.column),
        }
    }

    /// The place of the characters `column..end_column` of one line.
    pub(crate) fn on_line(line: usize, column: usize, end_column: usize) -> Location {
        Location {
            line: narrow(line),
            column: narrow(column),
            end_line: narrow(line),
            end_column: narrow(end_column),
        }
    }
}

/// A line or column in 32 bits, saturating.
fn narrow(x: usize) -> u32 {
    u32::try_from(x).unwrap_or(u32::MAX)
}

impl fmt::Display for Location {
    /// `line:column`, both from 1, as editors and compilers print them.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column + 1)
    }
}

/// One mistake in spec text: where it is and what is wrong (and what would be right).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Where.
    pub location: Location,
    /// What is wrong and what would be right.
    pub message: String,
}

impl Diagnostic {
    /// Resolves the place of a spec error.
    pub fn of(e: &SpecError) -> Diagnostic {
        Diagnostic {
            location: e.span.location(),
            message: e.message.clone(),
        }
    }
}

impl fmt::Display for Diagnostic {
    /// `line:column: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.message)
    }
}

impl std::error::Error for Diagnostic {}

/// Why spec text could not be turned into a model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LoadError {
    /// The text does not parse (exit code 2 in the `lie` command).
    Parse(Vec<Diagnostic>),
    /// The text parses but declares something invalid (exit code 1).
    Invalid(Vec<Diagnostic>),
}

impl LoadError {
    /// The errors, in the order of the text.
    pub fn errors(&self) -> &[Diagnostic] {
        match self {
            LoadError::Parse(e) | LoadError::Invalid(e) => e,
        }
    }

    pub(crate) fn parse(error: SpecError) -> LoadError {
        LoadError::Parse(vec![Diagnostic::of(&error)])
    }

    pub(crate) fn invalid(errors: &[SpecError]) -> LoadError {
        LoadError::Invalid(errors.iter().map(Diagnostic::of).collect())
    }
}

impl fmt::Display for LoadError {
    /// A headline, then one `line:column: message` per error.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, errors) = match self {
            LoadError::Parse(e) => ("the spec does not parse", e),
            LoadError::Invalid(e) => ("the spec is invalid", e),
        };
        let n = errors.len();
        write!(f, "{what} ({n} error{}):", if n == 1 { "" } else { "s" })?;
        for e in errors {
            write!(f, "\n{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadError {
    /// The first error.
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.errors()
            .first()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync_error<E: std::error::Error + Send + Sync + 'static>() {}

    #[test]
    fn load_errors_are_located_send_sync_errors() {
        assert_send_sync_error::<LoadError>();
        assert_send_sync_error::<Diagnostic>();
        let text = "algebra X {\n    basis a, b, c;\n    [a, b] = c;\n    [b, c] = b;\n}\n";
        let e = crate::load(text).unwrap_err();
        assert!(matches!(e, LoadError::Invalid(_)));
        // The place survives the next parse on this thread (spans would not).
        crate::load("algebra Y { basis u; }").unwrap();
        let d = &e.errors()[0];
        assert_eq!((d.location.line, d.location.column), (3, 4), "{e}");
        assert!(
            e.to_string()
                .starts_with("the spec is invalid (1 error):\n3:5: in `X`"),
            "{e}"
        );
        assert!(e.to_string().contains("Jacobi"), "{e}");
        let boxed: Box<dyn std::error::Error + Send + Sync> = Box::new(e.clone());
        assert_eq!(boxed.source().unwrap().to_string(), d.to_string());
        // `?` into a boxed error works.
        fn load(text: &str) -> Result<usize, Box<dyn std::error::Error + Send + Sync>> {
            Ok(crate::load(text)?.algebras.len())
        }
        assert!(load("algebra X { basis a; [a, a] = a; }").is_err());
    }

    #[test]
    fn parse_errors_say_where() {
        let e = crate::load("algebra X {\n  basis a b;\n}").unwrap_err();
        assert!(matches!(e, LoadError::Parse(_)));
        assert_eq!(e.errors()[0].location.line, 2, "{e}");
        let e = crate::load("// only a comment\n").unwrap_err();
        assert!(e.to_string().contains("the spec is empty"), "{e}");
    }
}
