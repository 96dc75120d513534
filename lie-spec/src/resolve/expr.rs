//! Expressions to polynomials: names looked up, powers and products expanded within the
//! language's limits, division by monomials.

use super::*;

/// Expands an expression in elements (variables `0..elements`) and parameters (the rest, which
/// alone may stand in denominators), after reporting each name that is not in `vars` as neither
/// `what`; `None` when a name is unknown or the expansion fails (both reported).
pub(super) fn expand_known(
    e: &Expr,
    vars: &BTreeMap<String, usize>,
    elements: usize,
    what: &str,
    hint: &str,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    let mut names = Vec::new();
    expression_names(e, &mut names);
    let mut known = true;
    for id in names {
        if !vars.contains_key(&id.to_string()) {
            known = false;
            errs.push(SpecError::new(
                id.span(),
                format!("`{id}` is neither {what}; {hint}"),
            ));
        }
    }
    if !known {
        return None;
    }
    poly_of(e, vars, &|v| v >= elements, hint, errs, work)
}

/// `a / x`: `x` must be a non-zero number times a product of powers of variables that may stand
/// in a denominator (`divisible`: the parameters), so the quotient is exact and the coefficients
/// stay Laurent polynomials in the parameters.
pub(super) fn divide(
    a: &Polynomial,
    x: &Polynomial,
    span: Span,
    divisible: &dyn Fn(usize) -> bool,
    errs: &mut Vec<SpecError>,
) -> Option<Polynomial> {
    let mut terms = x.terms();
    let (Some((m, c)), None) = (terms.next(), terms.next()) else {
        errs.push(SpecError::new(
            span,
            if x.is_zero() {
                "division by zero; divide by a non-zero number".to_string()
            } else {
                "a denominator must be a number times a product of parameters, like `M1^2/(2*I1)`; \
                 a sum there is not taken (declare it as one parameter, `J` for `I1 + I2`)"
                    .to_string()
            },
        ));
        return None;
    };
    if m.factors().iter().any(|(v, _)| !divisible(*v)) {
        errs.push(SpecError::new(
            span,
            "a coordinate may not stand in a denominator: a Hamiltonian is a polynomial in the \
             coordinates, with parameters (and only they) also in denominators, like `M1^2/I1`",
        ));
        return None;
    }
    let inv = c.recip().expect("a term's coefficient is non-zero");
    Some(a.scale(&inv).mul_monomial(&m.inverse()))
}

pub(super) fn poly_of(
    e: &Expr,
    vars: &BTreeMap<String, usize>,
    divisible: &dyn Fn(usize) -> bool,
    listing: &str,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    Some(match e {
        Expr::Num(r, _) => Polynomial::constant(r.clone()),
        Expr::Var(id) => match vars.get(&id.to_string()) {
            Some(v) => Polynomial::var(*v),
            None => {
                errs.push(SpecError::new(
                    id.span(),
                    format!("`{id}` is not a coordinate of this system; a Hamiltonian is a polynomial in {listing} (a basis element is a velocity ∂H/∂μ, not a coordinate; any other name is a parameter)"),
                ));
                return None;
            }
        },
        Expr::Neg(a) => -poly_of(a, vars, divisible, listing, errs, work)?,
        Expr::Sum(first, rest) => {
            let mut acc = poly_of(first, vars, divisible, listing, errs, work);
            for (minus, e) in rest {
                let x = poly_of(e, vars, divisible, listing, errs, work);
                if let (Some(a), Some(x)) = (acc.as_mut(), x) {
                    let sign = if *minus {
                        -Rational::ONE
                    } else {
                        Rational::ONE
                    };
                    a.add_scaled(&sign, &x);
                } else {
                    acc = None;
                }
            }
            acc?
        }
        Expr::Product(first, rest) => {
            let mut acc = poly_of(first, vars, divisible, listing, errs, work);
            for (op, e) in rest {
                let x = poly_of(e, vars, divisible, listing, errs, work);
                let (Some(a), Some(x)) = (acc.as_ref(), x) else {
                    acc = None;
                    continue;
                };
                acc = match op {
                    MulOp::Mul => checked_product(a, &x, e.span(), errs, work),
                    MulOp::Div(span) => divide(a, &x, *span, divisible, errs),
                };
            }
            acc?
        }
        Expr::Pow(a, n, span) => {
            let x = poly_of(a, vars, divisible, listing, errs, work)?;
            let mut p = Polynomial::constant(Rational::ONE);
            for _ in 0..*n {
                p = checked_product(&p, &x, *span, errs, work)?;
            }
            p
        }
    })
}

/// The most terms an expanded Hamiltonian (or any product on the way to it) may have.
pub const MAX_TERMS: usize = 100_000;

/// The highest total degree a Hamiltonian may have.
pub const MAX_DEGREE: u32 = 256;

/// How much work expanding the Hamiltonians of one spec may take in all, counted in products of
/// two terms, each weighted by the cost of its coefficients: `(1 + w)²` for coefficients of `w`
/// 64-bit words together (1 for machine-word coefficients). Seconds of work, not hours.
pub const MAX_EXPANSION_WORK: u64 = 10_000_000;

/// The cost of multiplying `a` by `b` term by term, in the units of [`MAX_EXPANSION_WORK`].
pub(super) fn product_cost(a: &Polynomial, b: &Polynomial) -> u64 {
    let words = |p: &Polynomial| p.terms().map(|(_, c)| c.words()).max().unwrap_or(0);
    let w = 1 + words(a) + words(b);
    (a.len() as u64)
        .saturating_mul(b.len() as u64)
        .saturating_mul(w.saturating_mul(w))
}

/// `a * b`, refused (with an error at `span`) when it would have a degree above [`MAX_DEGREE`],
/// take the spec's expansions past [`MAX_EXPANSION_WORK`], or have more than [`MAX_TERMS`]
/// terms. `work` counts the work so far; after any of these refusals, every later product of the
/// spec is refused without a second message.
pub(super) fn checked_product(
    a: &Polynomial,
    b: &Polynomial,
    span: Span,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    if *work == u64::MAX {
        return None;
    }
    let degree = a.degree().unwrap_or(0) + b.degree().unwrap_or(0);
    if degree > MAX_DEGREE {
        errs.push(SpecError::new(
            span,
            format!(
                "this product has degree {degree}; a Hamiltonian may have degree at most {MAX_DEGREE}"
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    *work = work.saturating_add(product_cost(a, b));
    if *work > MAX_EXPANSION_WORK {
        errs.push(SpecError::new(
            span,
            format!(
                "expanding the Hamiltonians of this spec takes more work than the limit of \
                 {MAX_EXPANSION_WORK} products of terms (here {} terms times {}); \
                 write them expanded, or smaller",
                a.len(),
                b.len()
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    let p = a * b;
    if p.len() > MAX_TERMS {
        errs.push(SpecError::new(
            span,
            format!(
                "this product expands to {} terms; a Hamiltonian may have at most {MAX_TERMS}",
                p.len()
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    Some(p)
}

/// The variable names of an expression, in order of appearance (with repeats). The depth is
/// bounded by the parser's nesting limit.
pub(super) fn expression_names<'a>(e: &'a Expr, out: &mut Vec<&'a Ident>) {
    match e {
        Expr::Num(..) => {}
        Expr::Var(id) => out.push(id),
        Expr::Neg(x) | Expr::Pow(x, ..) => expression_names(x, out),
        Expr::Sum(first, rest) => {
            expression_names(first, out);
            for (_, x) in rest {
                expression_names(x, out);
            }
        }
        Expr::Product(first, rest) => {
            expression_names(first, out);
            for (_, x) in rest {
                expression_names(x, out);
            }
        }
    }
}
