//! Stability conditions in closed form: at a point whose entries are polynomials in names (the
//! system's free parameters and the point's own), the equilibrium conditions (the residual's
//! entries), the characteristic polynomial of the linearization on the symplectic leaf, and the
//! spectral stability condition as sign conditions on its coefficients, factored where
//! [`factor`](crate::factor) can.
//!
//! The leaf's polynomial is `charpoly(J) / λ^c`, `J` the Jacobian at the point and `c` the
//! corank of Λ there for generic values of the names: at an equilibrium every Casimir's gradient
//! annihilates the image of `J`, so `J` maps into the leaf's tangent space. Being Hamiltonian on
//! the leaf, the polynomial is `q(λ²)`, and the point is spectrally stable exactly when every
//! root of `q` is real and not positive: for `q` monic of degree 1, 2 or 3, when its
//! coefficients are non-negative and (degree 2 and 3) its discriminant is too.
//!
//! ```
//! use lie_core::conditions::{point_conditions, Condition};
//! use lie_core::{families, Equations, Hamiltonian, Polynomial, PoissonTensor, Rational, Sign};
//! // The rigid body H = m1²/2 + m2²/4 + m3²/6 about the axis of m1 at (w, 0, 0): stable for
//! // every w (the least moment of inertia's axis).
//! let t = PoissonTensor::lie_poisson(&families::so3(), Sign::Minus, vec!["m1".into(), "m2".into(), "m3".into()]).unwrap();
//! let h = Polynomial::from_terms((0..3).map(|i| (lie_core::Monomial::from_pairs([(i, 2)]), Rational::new(1, 2 * (i as i64 + 1)).unwrap())));
//! let eq = Equations::derive(&t, &Hamiltonian::Polynomial(h));
//! // The point's name w is the variable after the layout (μ, parameters, ∂H/∂μ): 6.
//! let w = Polynomial::var(6);
//! let c = point_conditions(&t, &eq, &[w, Polynomial::zero(), Polynomial::zero()], 1).unwrap();
//! assert!(c.residual.iter().all(Polynomial::is_zero));
//! assert_eq!(c.leaf_dimension, 2);
//! assert_eq!(c.spectral, Ok(Condition::True));
//! ```

use crate::factor::{factor, sqrt, Factors};
use crate::{Equations, Matrix, Monomial, PoissonTensor, Polynomial, Rational};

/// How a polynomial compares with 0 in an atom of a [`Condition`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// `> 0`.
    Gt,
    /// `≥ 0`.
    Ge,
    /// `< 0`.
    Lt,
    /// `≤ 0`.
    Le,
    /// `= 0`.
    Eq,
    /// `≠ 0`.
    Ne,
}

impl Relation {
    /// The relation of `−p` where `self` is that of `p`.
    fn flipped(self) -> Relation {
        match self {
            Relation::Gt => Relation::Lt,
            Relation::Ge => Relation::Le,
            Relation::Lt => Relation::Gt,
            Relation::Le => Relation::Ge,
            r => r,
        }
    }
}

/// A condition on the names: true, false, a factored polynomial compared with 0, or all or any
/// of several conditions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Condition {
    /// Always.
    True,
    /// Never.
    False,
    /// The product of the factors compared with 0 (the unit is ±1).
    Atom(Factors, Relation),
    /// All of them.
    All(Vec<Condition>),
    /// Any of them.
    Any(Vec<Condition>),
}

impl Condition {
    fn all(parts: Vec<Condition>) -> Condition {
        let mut out = Vec::new();
        for p in parts {
            match p {
                Condition::True => {}
                Condition::False => return Condition::False,
                Condition::All(q) => out.extend(q),
                p => out.push(p),
            }
        }
        match out.len() {
            0 => Condition::True,
            1 => out.pop().expect("one"),
            _ => Condition::All(out),
        }
    }

    fn any(parts: Vec<Condition>) -> Condition {
        let mut out = Vec::new();
        for p in parts {
            match p {
                Condition::False => {}
                Condition::True => return Condition::True,
                Condition::Any(q) => out.extend(q),
                p => out.push(p),
            }
        }
        match out.len() {
            0 => Condition::False,
            1 => out.pop().expect("one"),
            _ => Condition::Any(out),
        }
    }

    /// The condition at a point of the names (`None` where a denominator vanishes).
    pub fn holds_at(&self, point: &[Rational]) -> Option<bool> {
        Some(match self {
            Condition::True => true,
            Condition::False => false,
            Condition::Atom(f, r) => {
                let v = f.product().eval(point)?;
                let s = v.signum();
                match r {
                    Relation::Gt => s > 0,
                    Relation::Ge => s >= 0,
                    Relation::Lt => s < 0,
                    Relation::Le => s <= 0,
                    Relation::Eq => s == 0,
                    Relation::Ne => s != 0,
                }
            }
            Condition::All(v) => {
                let mut all = true;
                for c in v {
                    all &= c.holds_at(point)?;
                }
                all
            }
            Condition::Any(v) => {
                let mut any = false;
                for c in v {
                    any |= c.holds_at(point)?;
                }
                any
            }
        })
    }
}

/// What the conditions of a point are.
#[derive(Clone, Debug, PartialEq)]
pub struct PointConditions {
    /// The residual `f(μ)` at the point, one entry per coordinate: the point is an equilibrium
    /// where all vanish.
    pub residual: Vec<Polynomial>,
    /// The leaf's dimension for generic values of the names.
    pub leaf_dimension: usize,
    /// The coefficients of the linearization's characteristic polynomial on the leaf, that of
    /// `λ^k` at `k` (monic); empty where it was not derived.
    pub characteristic: Vec<Polynomial>,
    /// The spectral stability condition, or why it was not derived.
    pub spectral: Result<Condition, String>,
    /// The variables assumed positive: the parameters that stand in a denominator.
    pub positive: Vec<usize>,
}

/// Why the conditions of a point could not be derived.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConditionsError {
    /// The point has the wrong number of entries.
    Length {
        /// Entries given.
        given: usize,
        /// Coordinates.
        expected: usize,
    },
    /// An entry of the point names a coordinate or a gradient symbol.
    NotFree {
        /// The entry.
        index: usize,
    },
    /// A parameter's value cannot be given: it names a coordinate or the parameter itself, or
    /// the parameter stands in a denominator and the value has more than one term (or is 0).
    Value {
        /// The parameter's variable.
        var: usize,
    },
}

impl std::fmt::Display for ConditionsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ConditionsError::Length { given, expected } => write!(
                f,
                "the point has {given} entries; the system has {expected} coordinates"
            ),
            ConditionsError::NotFree { index } => write!(
                f,
                "entry {} of the point is written in the coordinates; write it in parameters and \
                 names of its own",
                index + 1
            ),
            ConditionsError::Value { var } => write!(
                f,
                "the value of variable {var} cannot be substituted: a value is a polynomial in \
                 the other parameters and names, and one of a single non-zero term where the \
                 parameter stands in a denominator"
            ),
        }
    }
}

impl std::error::Error for ConditionsError {}

/// The characteristic polynomial `det(λ − A)` of a square matrix of polynomials by
/// Faddeev–LeVerrier (exact over ℚ): the coefficient of `λ^k` at `k`.
pub fn characteristic_polynomial(a: &[Vec<Polynomial>]) -> Vec<Polynomial> {
    let n = a.len();
    let mut c = vec![Polynomial::zero(); n + 1];
    c[n] = Polynomial::constant(Rational::ONE);
    let mut m: Vec<Vec<Polynomial>> = vec![vec![Polynomial::zero(); n]; n];
    for k in 1..=n {
        // M_k = A M_{k-1} + c_{n-k+1} I; c_{n-k} = −tr(A M_k) / k.
        let mut next = vec![vec![Polynomial::zero(); n]; n];
        for (i, row) in next.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                for (l, ml) in m.iter().enumerate() {
                    if !a[i][l].is_zero() && !ml[j].is_zero() {
                        e.add_product(&a[i][l], &ml[j]);
                    }
                }
                if i == j {
                    *e = &*e + &c[n - k + 1];
                }
            }
        }
        m = next;
        let mut trace = Polynomial::zero();
        for (i, ai) in a.iter().enumerate() {
            for (l, ail) in ai.iter().enumerate() {
                if !ail.is_zero() && !m[l][i].is_zero() {
                    trace.add_product(ail, &m[l][i]);
                }
            }
        }
        c[n - k] = trace.scale(&Rational::new(-1, k as i64).expect("k > 0"));
    }
    c
}

/// `p` with the variable `var` replaced by `value`; a variable in a denominator takes a value of
/// one term only (`None` otherwise, or where that term is 0).
pub fn substitute_value(p: &Polynomial, var: usize, value: &Polynomial) -> Option<Polynomial> {
    if !p.terms().any(|(m, _)| m.exponent(var) < 0) {
        return Some(p.substitute(var, value));
    }
    let mut terms = value.terms();
    let (m, c) = terms.next()?;
    if terms.next().is_some() {
        return None;
    }
    let (m, c) = (m.clone(), c.clone());
    let mut out = Polynomial::zero();
    for (tm, tc) in p.terms() {
        let e = tm.exponent(var);
        let rest = Monomial::from_pairs(tm.factors().iter().copied().filter(|(v, _)| *v != var));
        let power = if e >= 0 {
            c.pow(e as u32)
        } else {
            c.recip()?.pow((-e) as u32)
        };
        let mono = Monomial::from_pairs(m.factors().iter().map(|&(v, x)| (v, x * e)));
        out.add_term(rest.mul(&mono), &(tc.clone() * power));
    }
    Some(out)
}

/// A deterministic assignment of non-zero rationals to `count` variables, for generic ranks.
fn generic_values(count: usize) -> Vec<Rational> {
    (0..count)
        .map(|i| Rational::new(7 + 13 * i as i64, 3 + (i as i64 % 5)).expect("non-zero"))
        .collect()
}

/// The conditions of the point `point` (one polynomial per coordinate, in the layout's
/// parameters and in variables after the layout, the point's own names; `names` of those).
pub fn point_conditions(
    tensor: &PoissonTensor,
    eq: &Equations,
    point: &[Polynomial],
    names: usize,
) -> Result<PointConditions, ConditionsError> {
    point_conditions_with(tensor, eq, point, names, &[])
}

/// [`point_conditions`] with some parameters given values, polynomials in the other names
/// (`(variable, value)`; a parameter in a denominator takes a value of one term).
pub fn point_conditions_with(
    tensor: &PoissonTensor,
    eq: &Equations,
    point: &[Polynomial],
    names: usize,
    values: &[(usize, Polynomial)],
) -> Result<PointConditions, ConditionsError> {
    let n = tensor.dim();
    let coords = tensor.coordinates();
    let k = coords.parameters.len();
    if point.len() != n {
        return Err(ConditionsError::Length {
            given: point.len(),
            expected: n,
        });
    }
    let free = |v: usize| (n..n + k).contains(&v) || v >= 2 * n + k;
    if let Some(index) = point
        .iter()
        .position(|p| !p.variables().into_iter().all(free))
    {
        return Err(ConditionsError::NotFree { index });
    }
    for (var, value) in values {
        if !free(*var)
            || value.variables().contains(var)
            || !value.variables().into_iter().all(free)
        {
            return Err(ConditionsError::Value { var: *var });
        }
    }
    let given = |p: &Polynomial| -> Result<Polynomial, ConditionsError> {
        let mut q = p.clone();
        for (var, value) in values {
            q = substitute_value(&q, *var, value).ok_or(ConditionsError::Value { var: *var })?;
        }
        Ok(q)
    };
    let point: Vec<Polynomial> = point.iter().map(given).collect::<Result<_, _>>()?;
    let at = |p: &Polynomial| -> Result<Polynomial, ConditionsError> {
        let mut q = given(p)?;
        for (i, v) in point.iter().enumerate() {
            if q.variables().contains(&i) {
                q = q.substitute(i, v);
            }
        }
        Ok(q)
    };
    let rhs: Vec<Polynomial> = (0..n).map(|i| eq.rhs(i)).collect();
    let residual: Vec<Polynomial> = rhs.iter().map(at).collect::<Result<_, _>>()?;
    let jacobian: Vec<Vec<Polynomial>> = rhs
        .iter()
        .map(|f| (0..n).map(|j| at(&f.derivative(j))).collect())
        .collect::<Result<_, _>>()?;
    // The leaf's dimension: the rank of Λ at the point for generic values of the names.
    let generic = generic_values(2 * n + k + names);
    let lambda: Vec<Vec<Rational>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    at(&tensor.entry(i, j))
                        .ok()
                        .and_then(|e| e.eval(&generic))
                        .unwrap_or(Rational::ZERO)
                })
                .collect()
        })
        .collect();
    let leaf_dimension = Matrix::from_rows(lambda).map_or(0, |m| m.rank());
    let mut positive: Vec<usize> = rhs
        .iter()
        .map(given)
        .collect::<Result<Vec<_>, _>>()?
        .iter()
        .flat_map(Polynomial::denominator_variables)
        .collect();
    positive.sort_unstable();
    positive.dedup();
    let full = characteristic_polynomial(&jacobian);
    let corank = n - leaf_dimension;
    let (characteristic, spectral) = if let Some(j) = (0..corank).find(|&j| !full[j].is_zero()) {
        (
            Vec::new(),
            Err(format!(
                "the linearization's polynomial has λ^{j} where the leaf's corank is {corank}: \
                 the point is not an equilibrium identically; give a point that is (solve the \
                 equilibrium conditions for a name)"
            )),
        )
    } else {
        let p: Vec<Polynomial> = full[corank..].to_vec();
        let spectral = spectral_condition(&p, &positive);
        (p, spectral)
    };
    Ok(PointConditions {
        residual,
        leaf_dimension,
        characteristic,
        spectral,
        positive,
    })
}

/// The spectral stability condition of the monic, even polynomial `p` (its coefficients low to
/// high), the variables `positive` assumed positive.
fn spectral_condition(p: &[Polynomial], positive: &[usize]) -> Result<Condition, String> {
    if p.iter().skip(1).step_by(2).any(|c| !c.is_zero()) {
        return Err("the linearization's polynomial on the leaf is not even in λ".to_string());
    }
    let q: Vec<Polynomial> = p.iter().step_by(2).cloned().collect();
    let m = q.len() - 1;
    let ge = |p: &Polynomial| atom(p, Relation::Ge, positive);
    Ok(match m {
        0 => Condition::True,
        1 => ge(&q[0]),
        2 => {
            let (a1, a0) = (&q[1], &q[0]);
            // The discriminant a1² − 4a0, as (a1 − 2s)(a1 + 2s) where a0 = s².
            let disc = match sqrt(a0) {
                Some(s) => {
                    let two_s = s.scale(&Rational::integer(2));
                    product_atom(&[a1 - &two_s, a1 + &two_s], Relation::Ge, positive)
                }
                None => ge(&(&(a1 * a1) - &a0.scale(&Rational::integer(4)))),
            };
            Condition::all(vec![ge(a1), ge(a0), disc])
        }
        3 => {
            let (a2, a1, a0) = (&q[2], &q[1], &q[0]);
            let r = |n: i64| Rational::integer(n);
            let mut disc = &(&(a2 * a2) * &(a1 * a1)) - &(&(a1 * a1) * a1).scale(&r(4));
            disc = &disc - &(&(&(a2 * a2) * a2) * a0).scale(&r(4));
            disc = &disc + &(&(a2 * a1) * a0).scale(&r(18));
            disc = &disc - &(a0 * a0).scale(&r(27));
            Condition::all(vec![ge(a2), ge(a1), ge(a0), ge(&disc)])
        }
        m => {
            return Err(format!(
                "q(λ²) has degree {m} in λ²; the conditions are derived up to degree 3 (leaves \
                 of dimension up to 6)"
            ))
        }
    })
}

/// Whether `p` is non-negative for every value of its variables, those in `positive` positive:
/// every coefficient positive, and every variable not assumed positive at an even power.
fn nonnegative(p: &Polynomial, positive: &[usize]) -> bool {
    p.terms().all(|(m, c)| {
        !c.is_negative()
            && m.factors()
                .iter()
                .all(|(v, e)| e % 2 == 0 || positive.contains(v))
    })
}

/// Whether `p` is positive for every value (as [`nonnegative`], with a positive constant term).
fn positive_everywhere(p: &Polynomial, positive: &[usize]) -> bool {
    nonnegative(p, positive)
        && p.terms()
            .any(|(m, c)| m.factors().is_empty() && !c.is_zero())
}

/// `p rel 0`, factored and simplified.
fn atom(p: &Polynomial, rel: Relation, positive: &[usize]) -> Condition {
    product_atom(std::slice::from_ref(p), rel, positive)
}

/// `Π parts rel 0`, each part factored, the factors of known sign taken out.
fn product_atom(parts: &[Polynomial], mut rel: Relation, positive: &[usize]) -> Condition {
    let mut unit = Rational::ONE;
    let mut monomial = Monomial::one();
    let mut factors: Vec<(Polynomial, u32)> = Vec::new();
    for p in parts {
        if p.is_zero() {
            return constant(0, rel);
        }
        let f = factor(p);
        unit = unit * f.unit;
        monomial = monomial.mul(&f.monomial);
        for (g, e) in f.factors {
            match factors.iter_mut().find(|(h, _)| *h == g) {
                Some((_, k)) => *k += e,
                None => factors.push((g, e)),
            }
        }
    }
    if unit.is_negative() {
        rel = rel.flipped();
    }
    // The monomial: a variable assumed positive or at an even power has a known sign (it is
    // not 0: the parameters in denominators are not); the others are kept, to the first power.
    let mut kept: Vec<(Polynomial, u32)> = Vec::new();
    let mut zero_alternatives: Vec<Condition> = Vec::new();
    let mut nonzero: Vec<Condition> = Vec::new();
    for &(v, e) in monomial.factors() {
        if positive.contains(&v) {
            continue;
        }
        let x = Polynomial::var(v);
        if e % 2 == 0 {
            zero_alternatives.push(equal_zero(&x));
            nonzero.push(not_zero(&x));
        } else {
            kept.push((x, 1));
        }
    }
    for (g, e) in factors {
        if positive_everywhere(&g, positive) {
            continue;
        }
        if e % 2 == 0 || nonnegative(&g, positive) {
            // A square (or a form that cannot be negative): it only decides where it vanishes.
            zero_alternatives.push(equal_zero(&g));
            nonzero.push(not_zero(&g));
        } else {
            kept.push((g, 1));
        }
    }
    let rest = if kept.is_empty() {
        constant(1, rel)
    } else {
        Condition::Atom(
            Factors {
                unit: Rational::ONE,
                monomial: Monomial::one(),
                factors: kept,
            },
            rel,
        )
    };
    match rel {
        // Where a square factor vanishes, the product is 0.
        Relation::Ge | Relation::Le | Relation::Eq => {
            zero_alternatives.push(rest);
            Condition::any(zero_alternatives)
        }
        Relation::Gt | Relation::Lt | Relation::Ne => {
            nonzero.push(rest);
            Condition::all(nonzero)
        }
    }
}

fn single(p: &Polynomial, rel: Relation) -> Condition {
    let f = factor(p);
    let rel = if f.unit.is_negative() {
        rel.flipped()
    } else {
        rel
    };
    Condition::Atom(
        Factors {
            unit: Rational::ONE,
            monomial: f.monomial,
            factors: f.factors,
        },
        rel,
    )
}

fn equal_zero(p: &Polynomial) -> Condition {
    single(p, Relation::Eq)
}

fn not_zero(p: &Polynomial) -> Condition {
    single(p, Relation::Ne)
}

/// `c rel 0` for a constant sign `c`.
fn constant(c: i32, rel: Relation) -> Condition {
    let holds = match rel {
        Relation::Gt => c > 0,
        Relation::Ge => c >= 0,
        Relation::Lt => c < 0,
        Relation::Le => c <= 0,
        Relation::Eq => c == 0,
        Relation::Ne => c != 0,
    };
    if holds {
        Condition::True
    } else {
        Condition::False
    }
}
