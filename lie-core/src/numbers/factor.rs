//! Light factoring of polynomials over ℚ, enough to write sign conditions readably: the rational
//! and monomial content, exact square roots, and the split of a factor that is quadratic in one
//! variable with a monomial leading coefficient and a perfect-square discriminant. What it
//! returns is always an exact factorization; it is not always a complete one (a factor it cannot
//! split is kept whole).

use num_traits::Signed;

use super::poly::{Monomial, Polynomial};
use super::rational::Rational;

/// A factorization `unit · monomial · Π factorᵉ` of a polynomial: `unit` a non-zero rational,
/// `monomial` a product of variables (exponents of any sign), each factor primitive (integer
/// coefficients without a common divisor, no monomial content, its first term positive) and of
/// at least two terms.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Factors {
    /// The rational factor.
    pub unit: Rational,
    /// The monomial factor.
    pub monomial: Monomial,
    /// The other factors with their multiplicities.
    pub factors: Vec<(Polynomial, u32)>,
}

/// The square root of a rational, when it is the square of one.
fn rational_sqrt(r: &Rational) -> Option<Rational> {
    if r.is_negative() {
        return None;
    }
    let b = r.to_big_rational();
    let (n, d) = (b.numer().clone(), b.denom().clone());
    let (sn, sd) = (n.sqrt(), d.sqrt());
    (&sn * &sn == n && &sd * &sd == d)
        .then(|| Rational::from(num_rational::BigRational::new(sn, sd)))
}

/// The leading term of `p` in the graded lexicographic order (total degree, then the exponents
/// variable by variable), a term order.
fn leading(p: &Polynomial) -> Option<(Monomial, Rational)> {
    p.terms()
        .max_by(|(a, _), (b, _)| lex_graded(a, b))
        .map(|(m, c)| (m.clone(), c.clone()))
}

/// Lexicographic comparison of exponent vectors (a higher exponent of a lower-numbered variable
/// is greater).
fn lex(a: &Monomial, b: &Monomial) -> std::cmp::Ordering {
    let mut vars: Vec<usize> = a
        .factors()
        .iter()
        .chain(b.factors())
        .map(|(v, _)| *v)
        .collect();
    vars.sort_unstable();
    vars.dedup();
    for v in vars {
        match a.exponent(v).cmp(&b.exponent(v)) {
            std::cmp::Ordering::Equal => continue,
            o => return o,
        }
    }
    std::cmp::Ordering::Equal
}

/// `p = s²` exactly: `s` (with a positive leading term), or `None` when `p` is no square of a
/// polynomial (Laurent polynomials too: the order is one on exponent vectors of any sign).
pub fn sqrt(p: &Polynomial) -> Option<Polynomial> {
    if p.is_zero() {
        return Some(Polynomial::zero());
    }
    let (m, c) = leading(p)?;
    let half: Vec<(usize, i32)> = m
        .factors()
        .iter()
        .map(|&(v, e)| (e % 2 == 0).then_some((v, e / 2)))
        .collect::<Option<_>>()?;
    let lead = Polynomial::term(rational_sqrt(&c)?, Monomial::from_pairs(half));
    let (lead_m, lead_c) = leading(&lead)?;
    let twice = lead_c.clone() + lead_c.clone();
    let mut s = lead;
    // Each step fixes the next term of s from the leading term of p − s², which it must divide
    // by 2·lead(s); at most one step per term of p.
    for _ in 0..=p.len() {
        let rest = p - &(&s * &s);
        let Some((rm, rc)) = leading(&rest) else {
            return Some(s);
        };
        let t = rm.mul(&lead_m.inverse());
        if lex_graded(&t, &lead_m) != std::cmp::Ordering::Less {
            return None;
        }
        s = &s + &Polynomial::term(rc.checked_div(&twice)?, t);
    }
    None
}

/// The graded lexicographic order of [`leading`] on two monomials.
fn lex_graded(a: &Monomial, b: &Monomial) -> std::cmp::Ordering {
    a.degree().cmp(&b.degree()).then_with(|| lex(a, b))
}

/// The content of `p`: a positive rational and the monomial of the least exponent of each
/// variable, and the primitive rest (integer coefficients, their gcd 1, no monomial content,
/// its leading term positive; the sign goes to the returned rational).
pub fn content(p: &Polynomial) -> (Rational, Monomial, Polynomial) {
    if p.is_zero() {
        return (Rational::ZERO, Monomial::one(), Polynomial::zero());
    }
    let mut vars: Vec<usize> = p.variables();
    vars.sort_unstable();
    let least = Monomial::from_pairs(vars.iter().filter_map(|&v| {
        let e = p.terms().map(|(m, _)| m.exponent(v)).min().unwrap_or(0);
        (e != 0).then_some((v, e))
    }));
    let q = p.mul_monomial(&least.inverse());
    // The rational content: gcd of numerators over lcm of denominators.
    let (mut g, mut l) = (num_bigint::BigInt::from(0), num_bigint::BigInt::from(1));
    for (_, c) in q.terms() {
        let b = c.to_big_rational();
        g = num_integer::Integer::gcd(&g, b.numer());
        l = num_integer::Integer::lcm(&l, b.denom());
    }
    let mut unit = Rational::from(num_rational::BigRational::new(g.abs(), l));
    if leading(&q).is_some_and(|(_, c)| c.is_negative()) {
        unit = -unit;
    }
    let prim = q.scale(&unit.recip().expect("a non-zero content"));
    (unit, least, prim)
}

/// The coefficient of `v^k` in `p`, a polynomial free of `v`.
fn coefficient_in(p: &Polynomial, v: usize, k: i32) -> Polynomial {
    Polynomial::from_terms(p.terms().filter(|(m, _)| m.exponent(v) == k).map(|(m, c)| {
        (
            Monomial::from_pairs(m.factors().iter().copied().filter(|(w, _)| *w != v)),
            c.clone(),
        )
    }))
}

/// Factors `p` as far as [`Factors`] says: the content, then square roots and splits of
/// quadratics, recursively.
pub fn factor(p: &Polynomial) -> Factors {
    let (unit, monomial, prim) = content(p);
    let mut out = Factors {
        unit,
        monomial,
        factors: Vec::new(),
    };
    if prim.is_zero() {
        return out;
    }
    split(&prim, 1, &mut out);
    out
}

/// Adds the factors of the primitive `p` (each to the power `e`) to `out`.
fn split(p: &Polynomial, e: u32, out: &mut Factors) {
    if p.len() <= 1 {
        // A constant or a monomial: into the unit and the monomial.
        for (m, c) in p.terms() {
            out.unit = out.unit.clone() * c.pow(e);
            out.monomial = out.monomial.mul(&pow_monomial(m, e));
        }
        return;
    }
    if let Some(s) = sqrt(p).filter(|s| s.len() > 1) {
        let (u, m, s) = content(&s);
        out.unit = out.unit.clone() * u.pow(2 * e);
        out.monomial = out.monomial.mul(&pow_monomial(&m, 2 * e));
        return split(&s, 2 * e, out);
    }
    for v in p.variables() {
        let degree = p.terms().map(|(m, _)| m.exponent(v)).max().unwrap_or(0);
        if degree != 2 || p.terms().any(|(m, _)| m.exponent(v) < 0) {
            continue;
        }
        let (a, b, c) = (
            coefficient_in(p, v, 2),
            coefficient_in(p, v, 1),
            coefficient_in(p, v, 0),
        );
        if a.len() != 1 {
            continue;
        }
        let disc = &(&b * &b) - &(&a * &c).scale(&Rational::integer(4));
        let Some(s) = sqrt(&disc) else { continue };
        // 4a·p = (2a v + b − s)(2a v + b + s), a a monomial.
        let lin = &a.scale(&Rational::integer(2)) * &Polynomial::var(v);
        let (f1, f2) = (&(&lin + &b) - &s, &(&lin + &b) + &s);
        let (u1, m1, f1) = content(&f1);
        let (u2, m2, f2) = content(&f2);
        let (ua, ma) = a
            .terms()
            .next()
            .map(|(m, c)| (c.clone(), m.clone()))
            .expect("one term");
        let four = Rational::integer(4) * ua;
        let u = (u1 * u2)
            .checked_div(&four)
            .expect("a non-zero leading coefficient");
        out.unit = out.unit.clone() * u.pow(e);
        out.monomial = out
            .monomial
            .mul(&pow_monomial(&m1.mul(&m2).mul(&ma.inverse()), e));
        split(&f1, e, out);
        split(&f2, e, out);
        return;
    }
    match out.factors.iter_mut().find(|(f, _)| f == p) {
        Some((_, k)) => *k += e,
        None => out.factors.push((p.clone(), e)),
    }
}

fn pow_monomial(m: &Monomial, e: u32) -> Monomial {
    Monomial::from_pairs(m.factors().iter().map(|&(v, x)| (v, x * e as i32)))
}

impl Factors {
    /// The product again.
    pub fn product(&self) -> Polynomial {
        let mut p = Polynomial::term(self.unit.clone(), self.monomial.clone());
        for (f, e) in &self.factors {
            for _ in 0..*e {
                p = &p * f;
            }
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Rational {
        Rational::integer(n)
    }

    #[test]
    fn squares_and_split_quadratics_come_apart_and_multiply_back() {
        let (x, y, z) = (Polynomial::var(0), Polynomial::var(1), Polynomial::var(2));
        // (x + 2y − z)² has that root; x² + y is no square.
        let s = &(&x + &y.scale(&q(2))) - &z;
        let p = &s * &s;
        assert_eq!(sqrt(&p).map(|r| &r * &r), Some(p.clone()));
        assert_eq!(sqrt(&(&(&x * &x) + &y)), None);
        // 3/5 x² y (x − 2y)(x + 3y): the content, then a quadratic in x with the discriminant
        // 25 y².
        let (f1, f2) = (&x - &y.scale(&q(2)), &x + &y.scale(&q(3)));
        let p = (&(&(&x * &x) * &y) * &(&f1 * &f2)).scale(&Rational::new(3, 5).unwrap());
        let f = factor(&p);
        assert_eq!(f.product(), p);
        assert_eq!(f.unit, Rational::new(3, 5).unwrap());
        assert_eq!(f.monomial, Monomial::from_pairs([(0, 2), (1, 1)]));
        assert_eq!(f.factors.len(), 2, "{f:?}");
        assert!(
            f.factors.contains(&(f1, 1)) && f.factors.contains(&(f2, 1)),
            "{f:?}"
        );
        // −y³ (2x + z)² / x: a square under a monomial of any sign.
        let g = &x.scale(&q(2)) + &z;
        let p = (&g * &g)
            .mul_monomial(&Monomial::from_pairs([(0, -1), (1, 3)]))
            .scale(&q(-1));
        let f = factor(&p);
        assert_eq!(f.product(), p);
        assert_eq!(f.factors, vec![(g, 2)]);
        assert_eq!(f.unit, q(-1));
    }
}
