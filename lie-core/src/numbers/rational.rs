//! Exact rational numbers that never overflow.
//!
//! A [`Rational`] is a machine-word fraction (`Ratio<i64>`) while its numerator and denominator fit
//! in an `i64`, and a big fraction (`BigRational`) otherwise. Every operation on the small form is
//! done in `i128` and checked; a result that does not fit is promoted to the big form, and a big
//! result that fits again is demoted. The representation is canonical (lowest terms, positive
//! denominator, small whenever possible), so derived equality, ordering and hashing are exact.

use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use std::str::FromStr;

use num_bigint::BigInt;
use num_rational::{BigRational, Ratio};
use num_traits::{One, Signed, ToPrimitive, Zero};

/// An exact rational number.
///
/// ```
/// use lie_core::Rational;
/// let a = Rational::new(3, 4).unwrap();
/// let b: Rational = "-1/4".parse().unwrap();
/// assert_eq!(&a + &b, Rational::new(1, 2).unwrap());
/// // Arithmetic never overflows: i64::MAX squared is exact.
/// let m = Rational::from(i64::MAX);
/// assert_eq!((&m * &m).to_string(), "85070591730234615847396907784232501249");
/// ```
#[derive(Clone)]
pub struct Rational(Repr);

#[derive(Clone)]
enum Repr {
    /// Lowest terms, denominator > 0, numerator > i64::MIN (so negation is always safe).
    Small(i64, i64),
    /// Lowest terms; never representable as `Small`.
    Big(Box<BigRational>),
}

/// Why a string could not be read as a rational number.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ParseRationalError {
    /// The text is empty.
    Empty,
    /// The text is not of the form `p` or `p/q` with decimal integers `p`, `q`.
    Malformed(String),
    /// The denominator is zero.
    ZeroDenominator(String),
}

impl fmt::Display for ParseRationalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseRationalError::Empty => write!(f, "expected a number, found nothing"),
            ParseRationalError::Malformed(s) => write!(
                f,
                "`{s}` is not a rational number; write an integer like `3` or a fraction like `-3/2`"
            ),
            ParseRationalError::ZeroDenominator(s) => {
                write!(f, "`{s}` divides by zero; the denominator must be non-zero")
            }
        }
    }
}

impl std::error::Error for ParseRationalError {}

fn fits(v: i128) -> bool {
    v > i64::MIN as i128 && v <= i64::MAX as i128
}

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if (a | b) >> 64 == 0 {
        return gcd_u64(a as u64, b as u64) as u128;
    }
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

/// Stein's binary gcd (no division); `gcd(0, b) = b`.
fn gcd_u64(a: u64, b: u64) -> u64 {
    if a == 0 || b == 0 {
        return a | b;
    }
    let shift = (a | b).trailing_zeros();
    let (mut a, mut b) = (a >> a.trailing_zeros(), b);
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// The least common multiple of the values' denominators, when every value is held in machine
/// words and the multiple fits in an `i64`.
pub(crate) fn common_denominator<'a>(
    values: impl IntoIterator<Item = &'a Rational>,
) -> Option<i64> {
    let mut d: i64 = 1;
    for x in values {
        let (_, q) = x.small_parts()?;
        if d % q != 0 {
            d = d.checked_mul(q / gcd_u64(d as u64, q as u64) as i64)?;
        }
    }
    Some(d)
}

impl Rational {
    /// Zero.
    pub const ZERO: Rational = Rational(Repr::Small(0, 1));
    /// One.
    pub const ONE: Rational = Rational(Repr::Small(1, 1));

    /// The fraction `numer / denom`, or `None` when `denom` is zero.
    pub fn new(numer: i64, denom: i64) -> Option<Rational> {
        if denom == 0 {
            return None;
        }
        Some(Self::from_i128(numer as i128, denom as i128))
    }

    /// The integer `n`.
    pub fn integer(n: i64) -> Rational {
        if n == i64::MIN {
            Self::from_i128(n as i128, 1)
        } else {
            Rational(Repr::Small(n, 1))
        }
    }

    /// Builds from an `i128` fraction with non-zero denominator.
    fn from_i128(n: i128, d: i128) -> Rational {
        debug_assert!(d != 0);
        let (na, da) = (n.unsigned_abs(), d.unsigned_abs());
        if (na | da) >> 63 == 0 {
            // Both magnitudes below 2⁶³: reduced in u64, and the result is small.
            let g = gcd_u64(na as u64, da as u64);
            if na == 0 {
                return Rational::ZERO;
            }
            let (nu, du) = ((na as u64 / g) as i64, (da as u64 / g) as i64);
            return Rational(Repr::Small(if (n < 0) != (d < 0) { -nu } else { nu }, du));
        }
        // Both fit in i128; reduce with unsigned magnitudes to avoid overflow at i128::MIN.
        let g = gcd_u128(n.unsigned_abs(), d.unsigned_abs());
        let (nu, du) = (n.unsigned_abs() / g, d.unsigned_abs() / g);
        let neg = (n < 0) != (d < 0) && nu != 0;
        if nu == 0 {
            return Rational::ZERO;
        }
        if nu <= i64::MAX as u128 && du <= i64::MAX as u128 {
            let mut ni = nu as i64;
            if neg {
                ni = -ni;
            }
            return Rational(Repr::Small(ni, du as i64));
        }
        let mut bn = BigInt::from(nu);
        if neg {
            bn = -bn;
        }
        Rational(Repr::Big(Box::new(Ratio::new_raw(bn, BigInt::from(du)))))
    }

    fn from_big(r: BigRational) -> Rational {
        // `r` is in lowest terms with positive denominator (num-rational guarantees it).
        if let (Some(n), Some(d)) = (r.numer().to_i64(), r.denom().to_i64()) {
            if n != i64::MIN {
                return Rational(Repr::Small(n, d));
            }
        }
        Rational(Repr::Big(Box::new(r)))
    }

    fn to_big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(n, d) => Ratio::new_raw(BigInt::from(*n), BigInt::from(*d)),
            Repr::Big(r) => (**r).clone(),
        }
    }

    /// True for zero.
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }

    /// The numerator and denominator when the value is held in machine words.
    pub(crate) fn small_parts(&self) -> Option<(i64, i64)> {
        match &self.0 {
            Repr::Small(n, d) => Some((*n, *d)),
            Repr::Big(_) => None,
        }
    }

    /// True for one.
    pub fn is_one(&self) -> bool {
        matches!(self.0, Repr::Small(1, 1))
    }

    /// True when the value is an integer.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, d) => *d == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }

    /// True when the value is negative.
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n < 0,
            Repr::Big(r) => r.is_negative(),
        }
    }

    /// True when the value is held in machine words (no big-integer arithmetic needed).
    pub fn is_small(&self) -> bool {
        matches!(self.0, Repr::Small(..))
    }

    /// The number of 64-bit words a big value's numerator and denominator take together; 0 for a
    /// value held in machine words. A measure of what arithmetic on it costs.
    pub fn words(&self) -> u64 {
        match &self.0 {
            Repr::Small(..) => 0,
            Repr::Big(r) => r.numer().bits().div_ceil(64) + r.denom().bits().div_ceil(64),
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Rational {
        if self.is_negative() {
            -self
        } else {
            self.clone()
        }
    }

    /// The numerator, as a decimal string.
    pub fn numer_string(&self) -> String {
        match &self.0 {
            Repr::Small(n, _) => n.to_string(),
            Repr::Big(r) => r.numer().to_string(),
        }
    }

    /// The (positive) denominator, as a decimal string.
    pub fn denom_string(&self) -> String {
        match &self.0 {
            Repr::Small(_, d) => d.to_string(),
            Repr::Big(r) => r.denom().to_string(),
        }
    }

    /// The multiplicative inverse, or `None` for zero.
    pub fn recip(&self) -> Option<Rational> {
        match &self.0 {
            Repr::Small(0, _) => None,
            Repr::Small(n, d) => Some(Self::from_i128(*d as i128, *n as i128)),
            Repr::Big(r) => Some(Self::from_big(r.recip())),
        }
    }

    /// `self / other`, or `None` when `other` is zero.
    pub fn checked_div(&self, other: &Rational) -> Option<Rational> {
        other.recip().map(|r| self * &r)
    }

    /// The nearest `f64` (for numerics only; exact work never goes through floats).
    pub fn to_f64(&self) -> f64 {
        match &self.0 {
            Repr::Small(n, d) => crate::float::quotient(*n, *d),
            Repr::Big(r) => crate::float::big_quotient(r),
        }
    }

    /// The exact value of a finite `f64` (every finite float is a dyadic rational); `None` for
    /// NaN and ±∞. Read from the bits, with no floating-point arithmetic.
    pub fn from_f64(x: f64) -> Option<Rational> {
        let bits = x.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1u64 << 52) - 1);
        if exp == 0x7ff {
            return None;
        }
        let (mant, e) = if exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), exp - 1075)
        };
        let m = Rational::from(mant as i64);
        let p = Rational::from(2).pow(e.unsigned_abs() as u32);
        let v = if e >= 0 { &m * &p } else { m.checked_div(&p)? };
        Some(if bits >> 63 == 1 { -v } else { v })
    }

    /// The value as a `num-rational` big fraction.
    pub fn to_big_rational(&self) -> BigRational {
        self.to_big()
    }

    /// The sign: -1, 0 or 1.
    pub fn signum(&self) -> i32 {
        match self.cmp(&Rational::ZERO) {
            Ordering::Less => -1,
            Ordering::Equal => 0,
            Ordering::Greater => 1,
        }
    }

    /// `self` raised to a non-negative integer power.
    pub fn pow(&self, e: u32) -> Rational {
        let mut acc = Rational::ONE;
        let mut base = self.clone();
        let mut e = e;
        while e > 0 {
            if e & 1 == 1 {
                acc = &acc * &base;
            }
            e >>= 1;
            if e > 0 {
                base = &base * &base;
            }
        }
        acc
    }

    /// `self += a * b`, the fused update of the linear-algebra hot path.
    pub fn add_mul(&mut self, a: &Rational, b: &Rational) {
        if let (Repr::Small(x, y), Repr::Small(an, ad), Repr::Small(bn, bd)) = (&self.0, &a.0, &b.0)
        {
            if *y == 1 && *ad == 1 && *bd == 1 {
                let p = *an as i128 * *bn as i128 + *x as i128;
                if fits(p) {
                    self.0 = Repr::Small(p as i64, 1);
                    return;
                }
            }
        }
        let p = a * b;
        *self += &p;
    }
}

impl From<i64> for Rational {
    fn from(n: i64) -> Rational {
        Rational::integer(n)
    }
}

impl From<i32> for Rational {
    fn from(n: i32) -> Rational {
        Rational::integer(n as i64)
    }
}

impl From<BigRational> for Rational {
    fn from(r: BigRational) -> Rational {
        Rational::from_big(r)
    }
}

impl From<BigInt> for Rational {
    fn from(n: BigInt) -> Rational {
        Rational::from_big(BigRational::from_integer(n))
    }
}

impl Default for Rational {
    fn default() -> Rational {
        Rational::ZERO
    }
}

impl PartialEq for Rational {
    fn eq(&self, other: &Rational) -> bool {
        match (&self.0, &other.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => a == c && b == d,
            (Repr::Big(a), Repr::Big(b)) => a == b,
            _ => false,
        }
    }
}

impl Eq for Rational {}

impl Hash for Rational {
    fn hash<H: Hasher>(&self, state: &mut H) {
        match &self.0 {
            Repr::Small(n, d) => {
                0u8.hash(state);
                n.hash(state);
                d.hash(state);
            }
            Repr::Big(r) => {
                1u8.hash(state);
                r.hash(state);
            }
        }
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Rational) -> Ordering {
        match (&self.0, &other.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => {
                (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128))
            }
            _ => self.to_big().cmp(&other.to_big()),
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Rational) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small(n, 1) => write!(f, "{n}"),
            Repr::Small(n, d) => write!(f, "{n}/{d}"),
            Repr::Big(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Repr::Big(r) => write!(f, "{}/{}", r.numer(), r.denom()),
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl FromStr for Rational {
    type Err = ParseRationalError;

    /// Reads `p` or `p/q` (optional sign on `p`, decimal digits of any length).
    fn from_str(s: &str) -> Result<Rational, ParseRationalError> {
        let t = s.trim();
        if t.is_empty() {
            return Err(ParseRationalError::Empty);
        }
        let (num, den) = match t.split_once('/') {
            Some((a, b)) => (a.trim(), Some(b.trim())),
            None => (t, None),
        };
        let int = |x: &str, signed: bool| -> Option<BigInt> {
            let digits = if signed {
                x.strip_prefix('-')
                    .or_else(|| x.strip_prefix('+'))
                    .unwrap_or(x)
            } else {
                x
            };
            if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                return None;
            }
            x.parse::<BigInt>().ok()
        };
        let n = int(num, true).ok_or_else(|| ParseRationalError::Malformed(t.to_string()))?;
        let d = match den {
            Some(d) => int(d, false).ok_or_else(|| ParseRationalError::Malformed(t.to_string()))?,
            None => BigInt::one(),
        };
        if d.is_zero() {
            return Err(ParseRationalError::ZeroDenominator(t.to_string()));
        }
        Ok(Rational::from_big(BigRational::new(n, d)))
    }
}

fn add_impl(a: &Rational, b: &Rational) -> Rational {
    match (&a.0, &b.0) {
        (Repr::Small(x, 1), Repr::Small(y, 1)) => match x.checked_add(*y) {
            Some(s) if s != i64::MIN => Rational(Repr::Small(s, 1)),
            _ => Rational::from_i128(*x as i128 + *y as i128, 1),
        },
        (Repr::Small(an, ad), Repr::Small(bn, bd)) => {
            if ad == bd {
                Rational::from_i128(*an as i128 + *bn as i128, *ad as i128)
            } else {
                let n = *an as i128 * *bd as i128 + *bn as i128 * *ad as i128;
                Rational::from_i128(n, *ad as i128 * *bd as i128)
            }
        }
        _ => Rational::from_big(a.to_big() + b.to_big()),
    }
}

fn mul_impl(a: &Rational, b: &Rational) -> Rational {
    match (&a.0, &b.0) {
        (Repr::Small(x, 1), Repr::Small(y, 1)) => match x.checked_mul(*y) {
            Some(p) if p != i64::MIN => Rational(Repr::Small(p, 1)),
            _ => Rational::from_i128(*x as i128 * *y as i128, 1),
        },
        (Repr::Small(an, ad), Repr::Small(bn, bd)) => {
            Rational::from_i128(*an as i128 * *bn as i128, *ad as i128 * *bd as i128)
        }
        _ => Rational::from_big(a.to_big() * b.to_big()),
    }
}

fn neg_impl(a: &Rational) -> Rational {
    match &a.0 {
        // Safe: the numerator is never i64::MIN.
        Repr::Small(n, d) => Rational(Repr::Small(-n, *d)),
        Repr::Big(r) => Rational::from_big(-(**r).clone()),
    }
}

fn div_impl(a: &Rational, b: &Rational) -> Rational {
    a.checked_div(b).expect("Rational division by zero")
}

macro_rules! binop {
    ($trait:ident, $method:ident, $imp:ident) => {
        impl $trait<&Rational> for &Rational {
            type Output = Rational;
            fn $method(self, rhs: &Rational) -> Rational {
                $imp(self, rhs)
            }
        }
        impl $trait<Rational> for &Rational {
            type Output = Rational;
            fn $method(self, rhs: Rational) -> Rational {
                $imp(self, &rhs)
            }
        }
        impl $trait<&Rational> for Rational {
            type Output = Rational;
            fn $method(self, rhs: &Rational) -> Rational {
                $imp(&self, rhs)
            }
        }
        impl $trait<Rational> for Rational {
            type Output = Rational;
            fn $method(self, rhs: Rational) -> Rational {
                $imp(&self, &rhs)
            }
        }
    };
}

fn sub_impl(a: &Rational, b: &Rational) -> Rational {
    add_impl(a, &neg_impl(b))
}

binop!(Add, add, add_impl);
binop!(Sub, sub, sub_impl);
binop!(Mul, mul, mul_impl);
// Division by zero panics, as for the primitive types; use `checked_div` on user data.
binop!(Div, div, div_impl);

impl Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        neg_impl(self)
    }
}

impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        neg_impl(&self)
    }
}

impl AddAssign<&Rational> for Rational {
    fn add_assign(&mut self, rhs: &Rational) {
        *self = add_impl(self, rhs);
    }
}

impl SubAssign<&Rational> for Rational {
    fn sub_assign(&mut self, rhs: &Rational) {
        *self = sub_impl(self, rhs);
    }
}

impl MulAssign<&Rational> for Rational {
    fn mul_assign(&mut self, rhs: &Rational) {
        *self = mul_impl(self, rhs);
    }
}

impl std::iter::Sum for Rational {
    fn sum<I: Iterator<Item = Rational>>(iter: I) -> Rational {
        iter.fold(Rational::ZERO, |a, b| &a + &b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn the_binary_gcd_is_euclids() {
        let euclid = |mut a: u128, mut b: u128| {
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a
        };
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for round in 0..20_000u64 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // Small, shared-factor, power-of-two and full-width operands.
            let (a, b) = match round % 4 {
                0 => (x % 1000, (x >> 20) % 1000),
                1 => ((x % 5000) * 360, ((x >> 32) % 5000) * 840),
                2 => (1 << (x % 64), (x >> 8) << (x % 7)),
                _ => (x, x.rotate_left(29) | 1),
            };
            assert_eq!(
                gcd_u64(a, b) as u128,
                euclid(a as u128, b as u128),
                "{a} {b}"
            );
            assert_eq!(gcd_u128(a as u128, b as u128), euclid(a as u128, b as u128));
        }
        assert_eq!(gcd_u64(0, 0), 0);
        assert_eq!(gcd_u64(0, 12), 12);
        assert_eq!(
            q(i64::MAX, i64::MAX - 1).to_string(),
            format!("{}/{}", i64::MAX, i64::MAX - 1)
        );
        assert_eq!(q(-(1 << 62), 1 << 61), Rational::integer(-2));
        assert_eq!(
            Rational::new(-7, i64::MIN).unwrap().to_string(),
            "7/9223372036854775808"
        );
    }

    #[test]
    fn canonical_form() {
        assert_eq!(q(2, 4), q(1, 2));
        assert_eq!(q(3, -6), q(-1, 2));
        assert_eq!(q(0, -5), Rational::ZERO);
        assert!(Rational::new(1, 0).is_none());
    }

    #[test]
    fn overflow_promotes_and_demotes() {
        let m = Rational::from(i64::MAX);
        let sq = &m * &m;
        assert!(!sq.is_small());
        let back = sq.checked_div(&m).unwrap();
        assert!(back.is_small());
        assert_eq!(back, m);
        let s = &m + &m;
        assert_eq!(s.to_string(), "18446744073709551614");
        assert_eq!(&s - &m, m);
        // i64::MIN is held big so that negation never overflows.
        let min = Rational::from(i64::MIN);
        assert!(!min.is_small());
        assert_eq!((-&min).to_string(), "9223372036854775808");
        let f = q(1, i64::MAX);
        let g = q(1, i64::MAX - 1);
        let h = &f + &g;
        assert_eq!(&h - &g, f);
    }

    #[test]
    fn parse_and_print() {
        assert_eq!("3/2".parse::<Rational>().unwrap(), q(3, 2));
        assert_eq!("-6/4".parse::<Rational>().unwrap().to_string(), "-3/2");
        let big = "1234567890123456789012345678901234567890";
        assert_eq!(big.parse::<Rational>().unwrap().to_string(), big);
        for bad in ["", "+", "3/", "/2", "1e5", "1.5", "--1", "1/-2"] {
            assert!(bad.parse::<Rational>().is_err(), "{bad}");
        }
        assert!(matches!(
            "1/0".parse::<Rational>(),
            Err(ParseRationalError::ZeroDenominator(_))
        ));
    }

    #[test]
    fn ordering() {
        assert!(q(1, 3) < q(1, 2));
        assert!(q(-1, 2) < Rational::ZERO);
        let big = Rational::from(i64::MAX) * Rational::from(4);
        assert!(big > Rational::from(i64::MAX));
        assert_eq!(q(2, 3).pow(3), q(8, 27));
    }
}
