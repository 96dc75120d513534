//! Multivariate polynomials over ℚ in indexed variables.
//!
//! A [`Polynomial`] is always canonical: terms are kept in a `BTreeMap` under the graded order of
//! [`Monomial`] and no coefficient is zero, so two equal polynomials have equal representations and
//! print byte for byte alike. Variables are indices; their names live in a [`Symbols`] table that
//! is passed when printing, so the arithmetic never touches strings.

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use crate::Rational;

/// A monomial: `(variable, exponent)` pairs sorted by variable, every exponent non-zero.
///
/// An exponent may be negative: a parameter in a denominator (`M1^2/I1` is `M1² · I1⁻¹`), so
/// the coefficients of a [`Polynomial`] in the coordinates are Laurent polynomials in the
/// parameters. The layers above allow negative exponents only on parameters (variables that are
/// never differentiated or solved for); [`Monomial::is_polynomial`] tells the two apart.
///
/// Monomials are ordered by degree (the sum of the positive exponents, higher first), then
/// lexicographically with lower variable indices first and higher powers first, which is the
/// order terms are printed in.
#[derive(Clone, PartialEq, Eq, Hash, Default, Debug)]
pub struct Monomial(Vec<(usize, i32)>);

impl Monomial {
    /// The constant monomial 1.
    pub fn one() -> Monomial {
        Monomial(Vec::new())
    }

    /// The monomial `x_var`.
    pub fn var(var: usize) -> Monomial {
        Monomial(vec![(var, 1)])
    }

    /// A monomial from `(variable, exponent)` pairs in any order (exponents of one variable are
    /// added; zero exponents dropped).
    ///
    /// # Panics
    ///
    /// If the exponents of one variable add up beyond the range of `i32`.
    pub fn from_pairs(pairs: impl IntoIterator<Item = (usize, i32)>) -> Monomial {
        let mut m: BTreeMap<usize, i32> = BTreeMap::new();
        for (v, e) in pairs {
            let x = m.entry(v).or_insert(0);
            *x = x
                .checked_add(e)
                .expect("a monomial exponent beyond the range of i32");
        }
        Monomial(m.into_iter().filter(|(_, e)| *e != 0).collect())
    }

    /// The degree: the sum of the positive exponents (a factor in a denominator counts 0).
    ///
    /// # Panics
    ///
    /// If it passes `u32::MAX`.
    pub fn degree(&self) -> u32 {
        self.0
            .iter()
            .filter(|(_, e)| *e > 0)
            .try_fold(0u32, |d, (_, e)| d.checked_add(e.unsigned_abs()))
            .expect("a monomial degree above u32::MAX")
    }

    /// The `(variable, exponent)` pairs.
    pub fn factors(&self) -> &[(usize, i32)] {
        &self.0
    }

    /// The exponent of `var` (0 when it does not occur).
    pub fn exponent(&self, var: usize) -> i32 {
        self.0
            .iter()
            .find(|(v, _)| *v == var)
            .map_or(0, |(_, e)| *e)
    }

    /// True when no exponent is negative.
    pub fn is_polynomial(&self) -> bool {
        self.0.iter().all(|(_, e)| *e > 0)
    }

    /// The factors with a positive exponent (the numerator).
    pub fn numerator(&self) -> impl Iterator<Item = (usize, u32)> + '_ {
        self.0
            .iter()
            .filter(|(_, e)| *e > 0)
            .map(|(v, e)| (*v, e.unsigned_abs()))
    }

    /// The factors with a negative exponent, as positive powers (the denominator).
    pub fn denominator(&self) -> impl Iterator<Item = (usize, u32)> + '_ {
        self.0
            .iter()
            .filter(|(_, e)| *e < 0)
            .map(|(v, e)| (*v, e.unsigned_abs()))
    }

    /// The inverse monomial (every exponent negated).
    ///
    /// # Panics
    ///
    /// If an exponent is `i32::MIN`.
    pub fn inverse(&self) -> Monomial {
        Monomial(
            self.0
                .iter()
                .map(|(v, e)| (*v, e.checked_neg().expect("an exponent of i32::MIN")))
                .collect(),
        )
    }

    /// The product of two monomials.
    ///
    /// # Panics
    ///
    /// If an exponent would leave the range of `i32` (never silently wrapped). Specs cannot
    /// reach this: their Hamiltonians have degree at most 256.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() || j < b.len() {
            if j == b.len() || (i < a.len() && a[i].0 < b[j].0) {
                out.push(a[i]);
                i += 1;
            } else if i == a.len() || b[j].0 < a[i].0 {
                out.push(b[j]);
                j += 1;
            } else {
                let e = a[i].1.checked_add(b[j].1);
                let e = e.expect("a monomial exponent beyond the range of i32");
                if e != 0 {
                    out.push((a[i].0, e));
                }
                i += 1;
                j += 1;
            }
        }
        Monomial(out)
    }

    /// The monomial with the exponent of `var` lowered by one, and that exponent (the factor
    /// of the derivative); `None` when `var` does not occur.
    pub fn lower(&self, var: usize) -> Option<(Monomial, i32)> {
        let pos = self.0.iter().position(|(v, _)| *v == var)?;
        let e = self.0[pos].1;
        let mut m = self.0.clone();
        if e == 1 {
            m.remove(pos);
        } else {
            m[pos].1 = e.checked_sub(1)?;
        }
        Some((Monomial(m), e))
    }

    /// True when the largest variable index is below `n`.
    pub fn vars_below(&self, n: usize) -> bool {
        self.0.last().is_none_or(|(v, _)| *v < n)
    }
}

impl Ord for Monomial {
    fn cmp(&self, other: &Monomial) -> Ordering {
        other.degree().cmp(&self.degree()).then_with(|| {
            for (a, b) in self.0.iter().zip(&other.0) {
                if a.0 != b.0 {
                    return a.0.cmp(&b.0);
                }
                if a.1 != b.1 {
                    return b.1.cmp(&a.1);
                }
            }
            other.0.len().cmp(&self.0.len())
        })
    }
}

impl PartialOrd for Monomial {
    fn partial_cmp(&self, other: &Monomial) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The names of a polynomial's variables, by index.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Symbols {
    names: Vec<String>,
}

impl Symbols {
    /// A table from names in index order.
    pub fn new<S: Into<String>>(names: impl IntoIterator<Item = S>) -> Symbols {
        Symbols {
            names: names.into_iter().map(Into::into).collect(),
        }
    }

    /// The name of variable `i` (`x<i>` when the table has no name for it).
    pub fn name(&self, i: usize) -> String {
        self.names
            .get(i)
            .cloned()
            .unwrap_or_else(|| format!("x{i}"))
    }

    /// The index of `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The number of named variables.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// True when no variable is named.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The names, in index order.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}

/// A polynomial over ℚ in indexed variables, always in canonical form.
///
/// ```
/// use lie_core::{Polynomial, Rational, Symbols};
/// let x = Polynomial::var(0);
/// let y = Polynomial::var(1);
/// let p = &(&x * &x) - &(&Polynomial::constant(Rational::from(2)) * &y);
/// let names = Symbols::new(["Px", "Py"]);
/// assert_eq!(p.display(&names).to_string(), "Px^2 - 2*Py");
/// assert_eq!(p.derivative(0).display(&names).to_string(), "2*Px");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Polynomial {
    terms: BTreeMap<Monomial, Rational>,
}

impl Polynomial {
    /// The zero polynomial.
    pub fn zero() -> Polynomial {
        Polynomial::default()
    }

    /// A constant.
    pub fn constant(c: Rational) -> Polynomial {
        Polynomial::term(c, Monomial::one())
    }

    /// The variable `x_i`.
    pub fn var(i: usize) -> Polynomial {
        Polynomial::term(Rational::ONE, Monomial::var(i))
    }

    /// The single term `c * m`.
    pub fn term(c: Rational, m: Monomial) -> Polynomial {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(m, c);
        }
        Polynomial { terms }
    }

    /// A polynomial from terms in any order (like terms are summed, zeros dropped).
    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, Rational)>) -> Polynomial {
        let mut p = Polynomial::zero();
        for (m, c) in terms {
            p.add_term(m, &c);
        }
        p
    }

    /// A linear form Σ c_i x_i from a sparse vector.
    pub fn linear(coeffs: &[(usize, Rational)]) -> Polynomial {
        Polynomial::from_terms(coeffs.iter().map(|(i, c)| (Monomial::var(*i), c.clone())))
    }

    /// Adds `c * m` in place.
    pub fn add_term(&mut self, m: Monomial, c: &Rational) {
        if c.is_zero() {
            return;
        }
        match self.terms.entry(m) {
            std::collections::btree_map::Entry::Vacant(e) => {
                e.insert(c.clone());
            }
            std::collections::btree_map::Entry::Occupied(mut e) => {
                *e.get_mut() += c;
                if e.get().is_zero() {
                    e.remove();
                }
            }
        }
    }

    /// Adds `f * other` in place.
    pub fn add_scaled(&mut self, f: &Rational, other: &Polynomial) {
        if f.is_zero() {
            return;
        }
        for (m, c) in &other.terms {
            self.add_term(m.clone(), &(f * c));
        }
    }

    /// Adds `a * b` in place, without building the product first.
    pub fn add_product(&mut self, a: &Polynomial, b: &Polynomial) {
        for (ma, ca) in &a.terms {
            for (mb, cb) in &b.terms {
                self.add_term(ma.mul(mb), &(ca * cb));
            }
        }
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True when there are no terms (the zero polynomial).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The coefficient of `m`.
    pub fn coefficient(&self, m: &Monomial) -> Rational {
        self.terms.get(m).cloned().unwrap_or(Rational::ZERO)
    }

    /// The total degree (`None` for zero).
    pub fn degree(&self) -> Option<u32> {
        self.terms.keys().map(Monomial::degree).max()
    }

    /// The variables that occur, in increasing order.
    pub fn variables(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .terms
            .keys()
            .flat_map(|m| m.0.iter().map(|(v, _)| *v))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// `f * self`.
    pub fn scale(&self, f: &Rational) -> Polynomial {
        if f.is_zero() {
            return Polynomial::zero();
        }
        Polynomial {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), c * f)).collect(),
        }
    }

    /// The partial derivative with respect to `x_var`.
    pub fn derivative(&self, var: usize) -> Polynomial {
        let mut p = Polynomial::zero();
        for (m, c) in &self.terms {
            if let Some((low, e)) = m.lower(var) {
                p.add_term(low, &(c * &Rational::from(e as i64)));
            }
        }
        p
    }

    /// `self` with `x_var` replaced by `value`.
    ///
    /// # Panics
    ///
    /// If `x_var` occurs with a negative exponent (a polynomial cannot be substituted into a
    /// denominator).
    pub fn substitute(&self, var: usize, value: &Polynomial) -> Polynomial {
        let mut out = Polynomial::zero();
        let mut powers: Vec<Polynomial> = vec![Polynomial::constant(Rational::ONE)];
        for (m, c) in &self.terms {
            let e = usize::try_from(m.exponent(var))
                .expect("a variable in a denominator cannot be substituted");
            while powers.len() <= e {
                let next = powers.last().expect("non-empty") * value;
                powers.push(next);
            }
            let rest = Monomial(m.0.iter().copied().filter(|(v, _)| *v != var).collect());
            let t = Polynomial::term(c.clone(), rest);
            out = &out + &(&t * &powers[e]);
        }
        out
    }

    /// `self` with `x_var` set to the number `value`; a negative exponent of `x_var` takes the
    /// reciprocal. `None` when `value` is 0 and `x_var` stands in a denominator.
    ///
    /// ```
    /// use lie_core::{Monomial, Polynomial, Rational};
    /// // x0 x1 + x0² / x1 at x1 = 2: 2 x0 + x0² / 2.
    /// let p = Polynomial::from_terms([
    ///     (Monomial::from_pairs([(0, 1), (1, 1)]), Rational::ONE),
    ///     (Monomial::from_pairs([(0, 2), (1, -1)]), Rational::ONE),
    /// ]);
    /// let q = p.with_value(1, &Rational::integer(2)).unwrap();
    /// assert_eq!(q.coefficient(&Monomial::var(0)), Rational::integer(2));
    /// assert_eq!(q.coefficient(&Monomial::from_pairs([(0, 2)])), Rational::new(1, 2).unwrap());
    /// assert!(p.with_value(1, &Rational::ZERO).is_none());
    /// ```
    pub fn with_value(&self, var: usize, value: &Rational) -> Option<Polynomial> {
        let mut out = Polynomial::zero();
        for (m, c) in &self.terms {
            let e = m.exponent(var);
            let x = if e < 0 { value.recip()? } else { value.clone() };
            let rest = Monomial(m.0.iter().copied().filter(|(v, _)| *v != var).collect());
            out.add_term(rest, &(c * &x.pow(e.unsigned_abs())));
        }
        Some(out)
    }

    /// Renames variables: `x_i` becomes `x_{map(i)}`.
    pub fn map_vars(&self, map: impl Fn(usize) -> usize) -> Polynomial {
        Polynomial::from_terms(self.terms.iter().map(|(m, c)| {
            (
                Monomial::from_pairs(m.0.iter().map(|(v, e)| (map(*v), *e))),
                c.clone(),
            )
        }))
    }

    /// The exact value at a rational point (`point[i]` is the value of `x_i`); `None` when the
    /// point is too short, or a variable in a denominator is 0 there.
    pub fn eval(&self, point: &[Rational]) -> Option<Rational> {
        let mut s = Rational::ZERO;
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for (v, e) in &m.0 {
                let x = point.get(*v)?;
                let x = if *e < 0 { x.recip()? } else { x.clone() };
                t *= &x.pow(e.unsigned_abs());
            }
            s += &t;
        }
        Some(s)
    }

    /// The value at a floating-point point; `None` when the point is too short.
    pub fn eval_f64(&self, point: &[f64]) -> Option<f64> {
        crate::float::eval_sum(
            self.terms.iter().map(|(m, c)| (c.to_f64(), m.0.as_slice())),
            point,
        )
    }

    /// True when no exponent is negative (no parameter in a denominator).
    pub fn is_polynomial(&self) -> bool {
        self.terms.keys().all(Monomial::is_polynomial)
    }

    /// The variables that occur in a denominator, in increasing order.
    pub fn denominator_variables(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .terms
            .keys()
            .flat_map(|m| m.denominator().map(|(v, _)| v))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// `self · m` for a monomial `m` (exponents added; dividing by `m` is multiplying by
    /// `m.inverse()`).
    pub fn mul_monomial(&self, m: &Monomial) -> Polynomial {
        Polynomial::from_terms(self.terms.iter().map(|(t, c)| (t.mul(m), c.clone())))
    }

    /// True when floating-point code can evaluate the polynomial and its first derivatives: every
    /// coefficient, times one more than its largest exponent, is a finite `f64`. Generated code
    /// (the macro's, `--format rust`, compiled fields) refuses a polynomial that does not fit.
    pub fn fits_f64(&self) -> bool {
        crate::float::terms_fit_f64(self.terms.iter().map(|(m, c)| {
            let e = m.0.iter().map(|(_, e)| e.unsigned_abs()).max();
            (c.to_f64(), e.unwrap_or(0))
        }))
    }

    /// A printable form with variable names from `names`: terms in canonical order, `*` between
    /// factors, `^` for powers, rationals as `p/q`.
    pub fn display<'a>(&'a self, names: &'a Symbols) -> PolyDisplay<'a> {
        PolyDisplay { p: self, names }
    }
}

/// A polynomial with the names to print it with (see [`Polynomial::display`]).
pub struct PolyDisplay<'a> {
    p: &'a Polynomial,
    names: &'a Symbols,
}

impl fmt::Display for PolyDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.p.is_zero() {
            return write!(f, "0");
        }
        for (k, (m, c)) in self.p.terms.iter().enumerate() {
            let neg = c.is_negative();
            let a = c.abs();
            match (k, neg) {
                (0, true) => write!(f, "-")?,
                (0, false) => {}
                (_, true) => write!(f, " - ")?,
                (_, false) => write!(f, " + ")?,
            }
            let mut first = true;
            if !a.is_one() || m.numerator().next().is_none() {
                write!(f, "{a}")?;
                first = false;
            }
            for (v, e) in m.numerator() {
                if !first {
                    write!(f, "*")?;
                }
                first = false;
                write!(f, "{}", self.names.name(v))?;
                if e > 1 {
                    write!(f, "^{e}")?;
                }
            }
            for (v, e) in m.denominator() {
                write!(f, "/{}", self.names.name(v))?;
                if e > 1 {
                    write!(f, "^{e}")?;
                }
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Polynomial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.display(&Symbols::default()))
    }
}

fn add_impl(a: &Polynomial, b: &Polynomial) -> Polynomial {
    let (big, small) = if a.len() >= b.len() { (a, b) } else { (b, a) };
    let mut p = big.clone();
    for (m, c) in &small.terms {
        p.add_term(m.clone(), c);
    }
    p
}

fn sub_impl(a: &Polynomial, b: &Polynomial) -> Polynomial {
    let mut p = a.clone();
    for (m, c) in &b.terms {
        p.add_term(m.clone(), &-c);
    }
    p
}

fn mul_impl(a: &Polynomial, b: &Polynomial) -> Polynomial {
    let mut p = Polynomial::zero();
    for (ma, ca) in &a.terms {
        for (mb, cb) in &b.terms {
            p.add_term(ma.mul(mb), &(ca * cb));
        }
    }
    p
}

macro_rules! poly_binop {
    ($trait:ident, $method:ident, $imp:ident) => {
        impl $trait<&Polynomial> for &Polynomial {
            type Output = Polynomial;
            fn $method(self, rhs: &Polynomial) -> Polynomial {
                $imp(self, rhs)
            }
        }
        impl $trait<Polynomial> for Polynomial {
            type Output = Polynomial;
            fn $method(self, rhs: Polynomial) -> Polynomial {
                $imp(&self, &rhs)
            }
        }
        impl $trait<&Polynomial> for Polynomial {
            type Output = Polynomial;
            fn $method(self, rhs: &Polynomial) -> Polynomial {
                $imp(&self, rhs)
            }
        }
        impl $trait<Polynomial> for &Polynomial {
            type Output = Polynomial;
            fn $method(self, rhs: Polynomial) -> Polynomial {
                $imp(self, &rhs)
            }
        }
    };
}

poly_binop!(Add, add, add_impl);
poly_binop!(Sub, sub, sub_impl);
poly_binop!(Mul, mul, mul_impl);

impl crate::linalg::Coefficient for Polynomial {
    fn is_zero(&self) -> bool {
        Polynomial::is_zero(self)
    }
    fn add_assign_ref(&mut self, other: &Self) {
        *self = &*self + other;
    }
    fn negated(&self) -> Self {
        -self
    }
}

impl Neg for &Polynomial {
    type Output = Polynomial;
    fn neg(self) -> Polynomial {
        self.scale(&Rational::from(-1))
    }
}

impl Neg for Polynomial {
    type Output = Polynomial;
    fn neg(self) -> Polynomial {
        self.scale(&Rational::from(-1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(n: i64) -> Polynomial {
        Polynomial::constant(Rational::from(n))
    }

    #[test]
    fn canonical_order_is_stable() {
        let x = Polynomial::var(0);
        let y = Polynomial::var(1);
        let names = Symbols::new(["x", "y"]);
        let p = &(&(&y * &y) + &(&x * &y)) + &(&(&x * &x) + &c(3)) - &x;
        assert_eq!(p.display(&names).to_string(), "x^2 + x*y + y^2 - x + 3");
        // The same polynomial built in another order prints the same.
        let q = &(&c(3) - &x) + &(&(&x * &x) + &(&(&x * &y) + &(&y * &y)));
        assert_eq!(p, q);
        assert_eq!(q.display(&names).to_string(), "x^2 + x*y + y^2 - x + 3");
    }

    #[test]
    fn calculus_and_substitution() {
        let x = Polynomial::var(0);
        let y = Polynomial::var(1);
        let names = Symbols::new(["x", "y"]);
        let p = &(&x * &x) * &y; // x^2 y
        assert_eq!(p.derivative(0).display(&names).to_string(), "2*x*y");
        assert_eq!(p.derivative(1).display(&names).to_string(), "x^2");
        let s = p.substitute(0, &(&y + &c(1)));
        assert_eq!(s.display(&names).to_string(), "y^3 + 2*y^2 + y");
        let half = Rational::new(1, 2).unwrap();
        assert_eq!(
            s.eval(&[Rational::ZERO, half.clone()]).unwrap(),
            Rational::new(9, 8).unwrap()
        );
        assert!((s.eval_f64(&[0.0, 0.5]).unwrap() - 1.125).abs() < 1e-15);
        assert!((&p - &p).is_zero());
        assert_eq!(p.degree(), Some(3));
        assert_eq!(Polynomial::zero().degree(), None);
    }

    #[test]
    #[should_panic(expected = "a monomial exponent beyond the range of i32")]
    fn exponents_never_wrap() {
        let big = Monomial::from_pairs([(0, i32::MAX)]);
        let _ = big.mul(&Monomial::var(0));
    }

    #[test]
    #[should_panic(expected = "a monomial degree above u32::MAX")]
    fn degrees_never_wrap() {
        let _ = Monomial::from_pairs([(0, i32::MAX), (1, i32::MAX), (2, i32::MAX)]).degree();
    }

    #[test]
    fn laurent_monomials_in_a_denominator() {
        // H = 1/2*x^2/a with a parameter a: ∂H/∂x = x/a, and x·a⁻¹·a = x.
        let x = Polynomial::var(0);
        let inv_a = Monomial::from_pairs([(1, -1)]);
        let names = Symbols::new(["x", "a"]);
        let h = (&x * &x)
            .scale(&Rational::new(1, 2).unwrap())
            .mul_monomial(&inv_a);
        assert_eq!(h.display(&names).to_string(), "1/2*x^2/a");
        assert!(!h.is_polynomial());
        assert_eq!(h.denominator_variables(), vec![1]);
        assert_eq!(h.degree(), Some(2));
        assert_eq!(h.derivative(0).display(&names).to_string(), "x/a");
        assert_eq!(h.derivative(1).display(&names).to_string(), "-1/2*x^2/a^2");
        assert_eq!(
            h.mul_monomial(&inv_a.inverse()),
            (&x * &x).scale(&Rational::new(1, 2).unwrap())
        );
        let third = Rational::new(1, 3).unwrap();
        assert_eq!(
            h.eval(&[Rational::from(2), third]).unwrap(),
            Rational::from(6)
        );
        // At a = 0 the value is undefined, not a wrong number.
        assert_eq!(h.eval(&[Rational::from(2), Rational::ZERO]), None);
        assert!((h.eval_f64(&[2.0, 0.25]).unwrap() - 8.0).abs() < 1e-12);
        assert_eq!(
            Polynomial::term(Rational::ONE, inv_a.clone())
                .display(&names)
                .to_string(),
            "1/a"
        );
        assert_eq!(Monomial::var(1).mul(&inv_a), Monomial::one());
    }
}
