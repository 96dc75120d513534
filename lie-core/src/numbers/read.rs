//! Numbers read from text, exactly: decimals with an optional exponent (`1.5`, `-2e-3`) and
//! fractions of them (`3/2`, `1/2e1`), each the rational it denotes, under limits that keep a
//! reading small; and the same reading rounded once to the nearest `f64`.

use std::fmt;

use crate::Rational;

/// The most digits a number may have.
pub const MAX_NUMBER_DIGITS: usize = 400;
/// The largest exponent (in absolute value) a number may have.
pub const MAX_NUMBER_EXPONENT: i32 = 400;

/// Why a text is not a number: the message says what was given, what is wrong and what would be
/// right (`` `1e-401`: the exponent -401 is beyond the limit ±400 ``).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NumberError(pub String);

impl fmt::Display for NumberError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NumberError {}

/// One number, exactly: `1.5`, `-2e-3`, `3/2` (a fraction of two such numbers); at most
/// [`MAX_NUMBER_DIGITS`] digits and exponents within ±[`MAX_NUMBER_EXPONENT`].
pub fn read_number(x: &str) -> Result<Rational, NumberError> {
    let x = x.trim();
    let example = "give numbers like 1.5, 3/2 or 2e-3";
    let fail = |m: String| Err(NumberError(m));
    if let Some((p, q)) = x.split_once('/') {
        let (p, q) = (read_number(p)?, read_number(q)?);
        return p
            .checked_div(&q)
            .ok_or_else(|| NumberError(format!("`{x}` divides by zero")));
    }
    let bare = x.trim_start_matches(['-', '+']).to_ascii_lowercase();
    if ["nan", "inf", "infinity"].contains(&bare.as_str()) {
        return fail(format!("`{x}` is not a finite number; {example}"));
    }
    let (mantissa, exp) = match x.split_once(['e', 'E']) {
        Some((m, e)) => {
            let Ok(e) = e.parse::<i32>() else {
                return fail(format!(
                    "`{x}` is not a number: its exponent `{e}` is not an integer; {example}"
                ));
            };
            if e.abs() > MAX_NUMBER_EXPONENT {
                return fail(format!(
                    "`{x}`: the exponent {e} is beyond the limit ±{MAX_NUMBER_EXPONENT}"
                ));
            }
            (m, e)
        }
        None => (x, 0),
    };
    let (negative, digits) = match mantissa.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
    };
    let (int, frac) = digits.split_once('.').unwrap_or((digits, ""));
    if int.is_empty() && frac.is_empty()
        || !int.bytes().chain(frac.bytes()).all(|b| b.is_ascii_digit())
    {
        return fail(format!("`{x}` is not a number; {example}"));
    }
    if int.len() + frac.len() > MAX_NUMBER_DIGITS {
        let head: String = x.chars().take(12).collect();
        return fail(format!(
            "`{head}…` has {} digits; the limit is {MAX_NUMBER_DIGITS}",
            int.len() + frac.len()
        ));
    }
    let Ok(m) = format!("{int}{frac}").parse::<Rational>() else {
        return fail(format!("`{x}` is not a number; {example}"));
    };
    let shift = exp - frac.len() as i32;
    let ten = Rational::from(10).pow(shift.unsigned_abs());
    let v = if shift >= 0 {
        &m * &ten
    } else {
        m.checked_div(&ten).expect("a power of ten is not zero")
    };
    Ok(if negative { -v } else { v })
}

/// One number read as [`read_number`] reads it, rounded once to the nearest `f64`; refused when
/// it is beyond the range of `f64` or a non-zero value below its smallest number.
pub fn read_f64(x: &str) -> Result<f64, NumberError> {
    let r = read_number(x)?;
    let v = r.to_f64();
    let x = x.trim();
    if !v.is_finite() {
        return Err(NumberError(format!(
            "`{x}` is beyond the range of floating point (about ±1.8e308)"
        )));
    }
    if v == 0.0 && !r.is_zero() {
        return Err(NumberError(format!(
            "`{x}` is below the smallest floating-point number (about 4.9e-324) and would be read as 0"
        )));
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_number_syntax_with_its_limits_named() {
        let q = |n, d| Rational::new(n, d).unwrap();
        let msg = |x: &str| read_number(x).unwrap_err().0;
        assert_eq!(read_number("3/2"), Ok(q(3, 2)));
        assert_eq!(read_number(" -2.5e-3 "), Ok(q(-1, 400)));
        assert_eq!(read_number("1/2e1"), Ok(q(1, 20)));
        assert!(msg("1e-401").contains("beyond the limit ±400"));
        assert!(msg("NaN").contains("not a finite number"));
        assert!(msg("-inf").contains("not a finite number"));
        assert!(msg("1/0").contains("divides by zero"));
        assert!(msg("x").contains("`x` is not a number"));
        assert!(msg(&"9".repeat(401)).contains("the limit is 400"));
        assert_eq!(read_f64("1/4"), Ok(0.25));
        assert!(read_f64("1e309")
            .unwrap_err()
            .0
            .contains("beyond the range"));
        assert!(read_f64("1e-330")
            .unwrap_err()
            .0
            .contains("below the smallest"));
        assert_eq!(read_f64("0e-330"), Ok(0.0));
    }
}
