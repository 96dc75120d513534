//! What can go wrong in a run of the `lie` command, and the exit code of each.

use std::fmt;

use lie::spec_file::LoadError;

/// Why a command failed. The exit code comes from the variant: 2 when the input cannot be read
/// or parsed (or the output cannot be written), 1 when it is read but describes something
/// invalid.
#[derive(Debug)]
pub enum CliError {
    /// A file could not be read (exit 2).
    Unreadable {
        /// The file as given.
        file: String,
        /// The system's reason.
        reason: String,
    },
    /// A file is longer than its limit (exit 2).
    TooLarge {
        /// The file as given.
        file: String,
        /// Its length in bytes.
        bytes: u64,
        /// The limit, in words (`the limit for a spec file is N bytes`).
        limit: String,
    },
    /// A file is not UTF-8 text (exit 2).
    NotUtf8 {
        /// The file as given.
        file: String,
        /// The offset of the first invalid byte.
        offset: usize,
    },
    /// A spec file does not parse (exit 2) or declares something invalid (exit 1).
    Spec {
        /// The errors, located.
        error: LoadError,
        /// The compiler-style diagnostics of every error, and a count.
        report: String,
    },
    /// A polygon file does not give a polygon (exit 2).
    Polygon {
        /// The file as given.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// The input is read but asks for something invalid or impossible (exit 1): an unknown
    /// system, a bad argument value, a simulation that fails.
    Invalid(String),
    /// A simulation was refused or stopped (exit 1), said in the command's flags.
    Simulation(lie::dynamics::simulate::SimError),
    /// A body's masses could not be computed (exit 1).
    Body(lie::body::BodyError),
    /// The numeric field of a system could not be built (exit 1).
    Field(lie::field::FieldError),
    /// A point could not be analysed (exit 1).
    Stability(lie::stability::StabilityError),
    /// The equilibria could not be searched (exit 1).
    Equilibria(lie::stability::EquilibriaError),
    /// The output could not be written (exit 2).
    Output(std::io::Error),
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Unreadable { .. }
            | CliError::TooLarge { .. }
            | CliError::NotUtf8 { .. }
            | CliError::Polygon { .. }
            | CliError::Output(_) => 2,
            CliError::Spec { error, .. } => match error {
                LoadError::Parse(_) => 2,
                LoadError::Invalid(_) => 1,
            },
            CliError::Invalid(_)
            | CliError::Simulation(_)
            | CliError::Body(_)
            | CliError::Field(_)
            | CliError::Stability(_)
            | CliError::Equilibria(_) => 1,
        }
    }

    /// What the command prints on standard error: the diagnostics of a spec, or `error: …`.
    pub fn report(&self) -> String {
        match self {
            CliError::Spec { report, .. } => report.clone(),
            other => format!("error: {other}\n"),
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Unreadable { file, reason } => write!(f, "cannot read `{file}`: {reason}"),
            CliError::TooLarge { file, bytes, limit } => {
                write!(f, "`{file}` is {bytes} bytes long; {limit}")
            }
            CliError::NotUtf8 { file, offset } => write!(
                f,
                "`{file}` is not UTF-8 text (invalid byte at offset {offset})"
            ),
            CliError::Spec { error, .. } => write!(f, "{error}"),
            CliError::Polygon { file, message } => write!(f, "{file}: {message}"),
            CliError::Invalid(message) => f.write_str(message),
            CliError::Simulation(e) => {
                f.write_str(&e.message(lie::dynamics::simulate::Words::Flags))
            }
            CliError::Body(e) => write!(f, "{e}"),
            CliError::Field(e) => write!(f, "{e}"),
            CliError::Stability(e) => write!(f, "{e}"),
            CliError::Equilibria(e) => write!(f, "{e}"),
            CliError::Output(e) => write!(f, "could not write the output: {e}"),
        }
    }
}

impl std::error::Error for CliError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CliError::Spec { error, .. } => Some(error),
            CliError::Output(e) => Some(e),
            CliError::Simulation(e) => Some(e),
            CliError::Body(e) => Some(e),
            CliError::Field(e) => Some(e),
            CliError::Stability(e) => Some(e),
            CliError::Equilibria(e) => Some(e),
            _ => None,
        }
    }
}

macro_rules! from_library {
    ($($variant:ident($error:ty)),* $(,)?) => {
        $(impl From<$error> for CliError {
            fn from(e: $error) -> Self {
                CliError::$variant(e)
            }
        })*
    };
}

from_library!(
    Simulation(lie::dynamics::simulate::SimError),
    Body(lie::body::BodyError),
    Field(lie::field::FieldError),
    Stability(lie::stability::StabilityError),
    Equilibria(lie::stability::EquilibriaError),
);

impl From<lie::stability::OnLeafError> for CliError {
    fn from(e: lie::stability::OnLeafError) -> Self {
        match e {
            lie::stability::OnLeafError::Stability(e) => CliError::Stability(e),
            lie::stability::OnLeafError::Equilibria(e) => CliError::Equilibria(e),
        }
    }
}

/// An invalid request (exit 1) with a message.
pub fn invalid(message: impl Into<String>) -> CliError {
    CliError::Invalid(message.into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes_come_from_the_variant() {
        let parse = lie::spec_file::load("algebra X { basis a b; }").unwrap_err();
        let bad = lie::spec_file::load("algebra X { basis a; [a, a] = a; }").unwrap_err();
        let spec = |error| CliError::Spec {
            error,
            report: String::new(),
        };
        assert_eq!(spec(parse).exit_code(), 2);
        assert_eq!(spec(bad).exit_code(), 1);
        assert_eq!(invalid("x").exit_code(), 1);
        assert_eq!(invalid("x").report(), "error: x\n");
        let e = CliError::NotUtf8 {
            file: "f".into(),
            offset: 3,
        };
        assert_eq!(e.exit_code(), 2);
        assert_eq!(
            e.report(),
            "error: `f` is not UTF-8 text (invalid byte at offset 3)\n"
        );
    }
}
