//! The one place where the exact layer meets floating point: the conversions that numeric code
//! calls (`Rational::to_f64`, `Polynomial::eval_f64`). The rest of the crate is compiled under
//! `#![deny(clippy::float_arithmetic)]`; only this module allows it.
#![allow(clippy::float_arithmetic)]

use num_traits::ToPrimitive;

/// `n / d` as the nearest `f64` for machine-word fractions; big fractions through num-rational.
pub(crate) fn quotient(n: i64, d: i64) -> f64 {
    n as f64 / d as f64
}

/// A big fraction as an `f64` (NaN if num-rational cannot convert it).
pub(crate) fn big_quotient(r: &num_rational::BigRational) -> f64 {
    r.to_f64().unwrap_or(f64::NAN)
}

/// `Σ c · Π x_v^e` at `point`; `None` when a variable index is past the end of `point`.
pub(crate) fn eval_sum<'a>(
    terms: impl Iterator<Item = (f64, &'a [(usize, i32)])>,
    point: &[f64],
) -> Option<f64> {
    let mut s = 0.0;
    for (c, m) in terms {
        let mut t = c;
        for (v, e) in m {
            t *= point.get(*v)?.powi(*e);
        }
        s += t;
    }
    Some(s)
}

/// True when `c · (1 + e)` is a finite `f64` for every term `c · x^e…` (the coefficients of the
/// polynomial and of its first derivatives fit the range of floating point).
pub(crate) fn terms_fit_f64(terms: impl Iterator<Item = (f64, u32)>) -> bool {
    terms
        .into_iter()
        .all(|(c, e)| (c * (1.0 + f64::from(e))).is_finite())
}
