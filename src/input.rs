//! Reading the command's inputs: text files under a size limit (`-` is standard input), spec
//! files, the systems named on the command line, lists of numbers, bodies and polygons.

use lie::Rational;
use std::io::Read;

use lie::body::Shape;
use lie::spec_file::{Model, SystemModel};

use crate::error::{invalid, CliError};

/// Reads a UTF-8 text file of at most `limit` bytes (`-` reads standard input); `what` names the
/// limit in the refusal (`the limit for a spec file is N bytes`).
pub fn read_text(file: &str, limit: u64, what: &str) -> Result<String, CliError> {
    let unreadable = |e: std::io::Error| CliError::Unreadable {
        file: file.to_string(),
        reason: e.to_string(),
    };
    let too_large = |bytes: u64| CliError::TooLarge {
        file: file.to_string(),
        bytes,
        limit: what.to_string(),
    };
    let bytes = if file == "-" {
        // Read one byte past the limit, so that a longer input is refused without reading it all.
        let mut bytes = Vec::new();
        std::io::stdin()
            .lock()
            .take(limit + 1)
            .read_to_end(&mut bytes)
            .map_err(unreadable)?;
        if bytes.len() as u64 > limit {
            return Err(too_large(bytes.len() as u64));
        }
        bytes
    } else {
        let meta = std::fs::metadata(file).map_err(unreadable)?;
        if meta.len() > limit {
            return Err(too_large(meta.len()));
        }
        std::fs::read(file).map_err(unreadable)?
    };
    String::from_utf8(bytes).map_err(|e| CliError::NotUtf8 {
        file: file.to_string(),
        offset: e.utf8_error().valid_up_to(),
    })
}

/// Reads and loads a spec file; its errors are rendered as compiler-style diagnostics.
pub fn load(file: &str) -> Result<Model, CliError> {
    load_with_tree(file).map(|(_, model)| model)
}

/// [`load`], with the syntax tree the model was resolved from (see [`lie::spec_file::load_with_tree`]).
pub fn load_with_tree(file: &str) -> Result<(lie::spec_file::ast::Spec, Model), CliError> {
    let limit = lie::spec_file::MAX_SPEC_BYTES;
    let text = read_text(
        file,
        limit as u64,
        &format!("the limit for a spec file is {limit} bytes"),
    )?;
    lie::spec_file::load_with_tree(&text).map_err(|error| {
        let mut report = String::new();
        for err in error.errors() {
            report.push_str(&lie::spec_file::diag::render(file, &text, err));
        }
        let n = error.errors().len();
        report.push_str(&format!(
            "{n} error{} in {file}\n",
            if n == 1 { "" } else { "s" }
        ));
        CliError::Spec { error, report }
    })
}

/// The systems a command works on: the one named, or the file's default systems.
pub fn pick_systems(model: &Model, name: Option<&str>) -> Result<Vec<SystemModel>, CliError> {
    match name {
        None => {
            let s = model.default_systems();
            if s.is_empty() {
                return Err(invalid("the file declares no algebra or system"));
            }
            Ok(s)
        }
        Some(n) => model.system(n).map(|s| vec![s]).ok_or_else(|| {
            let mut known: Vec<String> = model.systems.iter().map(|s| s.name.clone()).collect();
            known.extend(model.algebras.iter().map(|a| a.name.clone()));
            known.extend(model.families.iter().map(|a| a.name.clone()));
            invalid(format!(
                "no system or algebra named `{n}`; the file declares {}",
                known.join(", ")
            ))
        }),
    }
}

/// Comma-separated numbers as `f64`; `what` names the option in the refusal. Each is read exactly
/// first (the one number syntax, [`exact_numbers`]) and then rounded to the nearest `f64`; a value
/// beyond the range of `f64`, or not zero but below its smallest, is refused.
pub fn numbers(what: &str, text: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|x| number_f64(x.trim()).map_err(|why| invalid(format!("{what}: {why}"))))
        .collect()
}

/// One number as the nearest `f64`, or why it cannot be one (see [`numbers`]).
pub fn number_f64(x: &str) -> Result<f64, String> {
    lie::exact::read::read_f64(x).map_err(|e| e.0)
}

/// A command-line value read as [`number_f64`] (for clap's `value_parser`).
pub fn f64_arg(x: &str) -> Result<f64, String> {
    number_f64(x.trim())
}

/// Comma-separated exact numbers: decimals with an optional exponent (`1.5`, `-2e-3`) or
/// fractions (`3/2`), each read as the rational it denotes.
pub fn exact_numbers(what: &str, text: &str) -> Result<Vec<Rational>, CliError> {
    text.split(',')
        .map(|x| exact_number(x.trim()).map_err(|why| invalid(format!("{what}: {why}"))))
        .collect()
}

/// One exact number (see [`exact_numbers`]), or what is wrong with it.
fn exact_number(x: &str) -> Result<Rational, String> {
    lie::exact::read::read_number(x).map_err(|e| e.0)
}

/// An `f64` for output, shortest round-trip: positional between 10⁻⁵ and 10¹⁶, in exponent
/// notation beyond (`1e-300`, not three hundred digits). Valid in CSV and JSON.
pub fn format_f64(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&a) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `ellipse:a,b`, `circle:r`, `joukowski:ε,δ`, `karman-trefftz:ε,δ,τ` or `polygon:FILE.csv`.
pub fn parse_body(b: &str) -> Result<Shape, CliError> {
    let (kind, rest) = b.split_once(':').ok_or_else(|| {
        invalid(format!(
            "--body `{b}`: write KIND:PARAMETERS, like ellipse:1,0.5, circle:1, joukowski:0.1,0.05, karman-trefftz:0.1,0.05,0.2 or polygon:outline.csv"
        ))
    })?;
    let want = |v: &[f64], n: usize, what: &str| -> Result<(), CliError> {
        if v.len() == n {
            Ok(())
        } else {
            Err(invalid(format!(
                "--body {kind}:{what} takes {n} number(s), got {}",
                v.len()
            )))
        }
    };
    Ok(match kind {
        "ellipse" => {
            let v = numbers("--body ellipse", rest)?;
            want(&v, 2, "a,b")?;
            Shape::Ellipse { a: v[0], b: v[1] }
        }
        "circle" => {
            let v = numbers("--body circle", rest)?;
            want(&v, 1, "r")?;
            Shape::Circle { r: v[0] }
        }
        "joukowski" => {
            let v = numbers("--body joukowski", rest)?;
            want(&v, 2, "epsilon,delta")?;
            Shape::Joukowski { epsilon: v[0], delta: v[1] }
        }
        "karman-trefftz" => {
            let v = numbers("--body karman-trefftz", rest)?;
            want(&v, 3, "epsilon,delta,tau")?;
            Shape::KarmanTrefftz { epsilon: v[0], delta: v[1], tau: v[2] }
        }
        "polygon" => Shape::Polygon(read_polygon(rest)?),
        other => {
            return Err(invalid(format!(
                "--body: `{other}` is not a known body; use ellipse, circle, joukowski, karman-trefftz or polygon"
            )))
        }
    })
}

/// The largest polygon CSV file read: far more than `lie::body::MAX_POINTS` lines need.
pub const MAX_CSV_BYTES: u64 = 16 << 20;

/// Reads a polygon from a CSV file of `x,y` lines.
pub fn read_polygon(file: &str) -> Result<Vec<[f64; 2]>, CliError> {
    let text = read_text(
        file,
        MAX_CSV_BYTES,
        &format!(
            "a polygon file may have at most {MAX_CSV_BYTES} bytes (and {} points)",
            lie::body::MAX_POINTS
        ),
    )?;
    lie::body::polygon_from_csv(&text).map_err(|e| CliError::Polygon {
        file: file.to_string(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod number_tests {
    use super::*;

    #[test]
    fn floats_are_printed_shortest_and_in_exponent_form_at_the_extremes() {
        assert_eq!(format_f64(0.25), "0.25");
        assert_eq!(format_f64(0.0), "0");
        assert_eq!(format_f64(1e-300), "1e-300");
        assert_eq!(format_f64(-1.87e150), "-1.87e150");
        assert_eq!(format_f64(123456.0), "123456");
        assert_eq!(format_f64(1e-5), "0.00001");
        for x in [1e-300, 3.0e-7, 0.1, 2.5e17, f64::MAX, f64::MIN_POSITIVE] {
            assert_eq!(format_f64(x).parse::<f64>().unwrap(), x);
        }
    }
}
