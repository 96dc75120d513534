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
    /// Whether `self` (an atom `q ≠ 0`) follows from `other` (an atom `p > 0` or `p < 0`
    /// with every factor of q among p's).
    fn implied_by(&self, other: &Condition) -> bool {
        let (Condition::Atom(q, Relation::Ne), Condition::Atom(p, rel)) = (self, other) else {
            return false;
        };
        matches!(rel, Relation::Gt | Relation::Lt)
            && q.factors
                .iter()
                .all(|(f, _)| p.factors.iter().any(|(g, _)| g == f))
            && q.monomial
                .factors()
                .iter()
                .all(|(v, _)| p.monomial.factors().iter().any(|(w, _)| w == v))
    }

    fn all(parts: Vec<Condition>) -> Condition {
        let parts = Self::join(parts, true);
        let Condition::All(v) = parts else {
            return parts;
        };
        // `q ≠ 0` beside `q·… > 0` says nothing more.
        let kept: Vec<Condition> = v
            .iter()
            .filter(|c| !v.iter().any(|o| c.implied_by(o)))
            .cloned()
            .collect();
        match kept.len() {
            1 => kept.into_iter().next().expect("one"),
            _ => Condition::All(kept),
        }
    }

    fn any(parts: Vec<Condition>) -> Condition {
        Self::join(parts, false)
    }

    /// All (`all`) or any of `parts`, flattened, each once, the constants absorbed.
    fn join(parts: Vec<Condition>, all: bool) -> Condition {
        // The neutral element and the absorbing one.
        let (unit, zero) = if all {
            (Condition::True, Condition::False)
        } else {
            (Condition::False, Condition::True)
        };
        let mut out: Vec<Condition> = Vec::new();
        for p in parts {
            if p == unit {
                continue;
            }
            if p == zero {
                return zero;
            }
            let inner = match p {
                Condition::All(q) if all => q,
                Condition::Any(q) if !all => q,
                p => vec![p],
            };
            for c in inner {
                if !out.contains(&c) {
                    out.push(c);
                }
            }
        }
        match out.len() {
            0 => unit,
            1 => out.pop().expect("one"),
            _ if all => Condition::All(out),
            _ => Condition::Any(out),
        }
    }

    /// The distinct non-constant factors of the atoms (and the variables of their monomials).
    pub fn factors(&self) -> Vec<Polynomial> {
        let mut out = Vec::new();
        self.collect_factors(&mut out);
        out
    }

    fn collect_factors(&self, out: &mut Vec<Polynomial>) {
        match self {
            Condition::True | Condition::False => {}
            Condition::Atom(f, _) => {
                let vars = f
                    .monomial
                    .factors()
                    .iter()
                    .map(|&(v, _)| Polynomial::var(v));
                for q in f.factors.iter().map(|(q, _)| q.clone()).chain(vars) {
                    if !out.contains(&q) {
                        out.push(q);
                    }
                }
            }
            Condition::All(v) | Condition::Any(v) => {
                for c in v {
                    c.collect_factors(out);
                }
            }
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
    /// The energy–Casimir conditions, or why they were not derived.
    pub energy_casimir: Result<EnergyCasimirConditions, String>,
}

/// The energy–Casimir conditions of a point written in names: the multipliers with
/// `∇H + Σ λᵢ ∇Cᵢ = 0` as rational functions `λᵢ = Nᵢ / D`, and the second variation of
/// `H + Σ λᵢ Cᵢ` on the tangent space of the leaf (spanned by columns of Λ at the point), times
/// `D`, tested by its leading principal minors (Sylvester): it is definite exactly where every
/// minor is positive, or where they alternate in sign starting negative.
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyCasimirConditions {
    /// The multipliers' numerators `Nᵢ`, one per Casimir.
    pub numerators: Vec<Polynomial>,
    /// Their common denominator `D` (a minor of the Casimirs' gradients; 1 without Casimirs),
    /// assumed non-zero.
    pub denominator: Polynomial,
    /// The columns of Λ whose values at the point span the leaf's tangent space (assumed
    /// independent: their Gram determinant non-zero).
    pub columns: Vec<usize>,
    /// The Gram determinant of those columns, assumed non-zero.
    pub gram: Polynomial,
    /// The leading principal minors of `D` times the second variation in that basis, of orders
    /// 1 to the leaf's dimension.
    pub minors: Vec<Polynomial>,
    /// Where the second variation on the leaf is definite (either sign): the energy–Casimir
    /// test proves nonlinear stability there.
    pub definite: Condition,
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
/// (`(variable, value)`; a parameter in a denominator takes a value of one term). Without
/// Casimirs, the energy–Casimir conditions are derived only on a leaf that is all of g*; use
/// [`point_conditions_casimirs`] to give them.
pub fn point_conditions_with(
    tensor: &PoissonTensor,
    eq: &Equations,
    point: &[Polynomial],
    names: usize,
    values: &[(usize, Polynomial)],
) -> Result<PointConditions, ConditionsError> {
    point_conditions_casimirs(tensor, eq, &[], point, names, values)
}

/// The determinant of a square matrix of polynomials (1 for the empty one).
fn determinant(a: &[Vec<Polynomial>]) -> Polynomial {
    let n = a.len();
    if n == 0 {
        return Polynomial::constant(Rational::ONE);
    }
    let p = characteristic_polynomial(a);
    if n % 2 == 0 {
        p[0].clone()
    } else {
        p[0].scale(&Rational::integer(-1))
    }
}

/// [`point_conditions_with`] with the Casimirs the energy–Casimir conditions use (one per
/// dimension of the leaf's codimension, their gradients independent at the point).
pub fn point_conditions_casimirs(
    tensor: &PoissonTensor,
    eq: &Equations,
    casimirs: &[Polynomial],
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
    let energy_casimir = if spectral.is_err() && !characteristic.is_empty() {
        Err("the spectral conditions were not derived".to_string())
    } else if characteristic.is_empty() {
        Err("the point is not an equilibrium identically".to_string())
    } else {
        let lambda_at: Vec<Vec<Polynomial>> = (0..n)
            .map(|i| (0..n).map(|j| at(&tensor.entry(i, j))).collect())
            .collect::<Result<_, _>>()?;
        let h = match eq.hamiltonian() {
            crate::Hamiltonian::Polynomial(h) => Some(h.clone()),
            _ => None,
        };
        match h {
            None => Err("the Hamiltonian is kinetic: give its mass matrix".to_string()),
            Some(h) => energy_casimir_conditions(
                &h,
                casimirs,
                &at,
                &lambda_at,
                leaf_dimension,
                &generic,
                &positive,
            )?,
        }
    };
    Ok(PointConditions {
        residual,
        leaf_dimension,
        characteristic,
        spectral,
        positive,
        energy_casimir,
    })
}

/// The energy–Casimir conditions (see [`EnergyCasimirConditions`]); `at` substitutes the point
/// and the given values, `lambda` is Λ there, `generic` a generic value of every variable.
#[allow(clippy::too_many_arguments)]
fn energy_casimir_conditions(
    h: &Polynomial,
    casimirs: &[Polynomial],
    at: &dyn Fn(&Polynomial) -> Result<Polynomial, ConditionsError>,
    lambda: &[Vec<Polynomial>],
    leaf_dimension: usize,
    generic: &[Rational],
    positive: &[usize],
) -> Result<Result<EnergyCasimirConditions, String>, ConditionsError> {
    let n = lambda.len();
    let k = casimirs.len();
    let corank = n - leaf_dimension;
    if k != corank {
        return Ok(Err(format!(
            "the leaf has codimension {corank} and {k} Casimirs were given; the energy–Casimir \
             conditions take one Casimir per dimension of the codimension"
        )));
    }
    let nonzero = |p: &Polynomial| p.eval(generic).is_some_and(|v| !v.is_zero());
    let grad_h: Vec<Polynomial> = (0..n)
        .map(|j| at(&h.derivative(j)))
        .collect::<Result<_, _>>()?;
    let grad_c: Vec<Vec<Polynomial>> = casimirs
        .iter()
        .map(|c| (0..n).map(|j| at(&c.derivative(j))).collect())
        .collect::<Result<_, _>>()?;
    // k coordinates on which the Casimirs' gradients are independent: D, their minor there.
    let mut rows: Option<(Vec<usize>, Polynomial)> = None;
    let mut choice: Vec<usize> = (0..k).collect();
    loop {
        let g: Vec<Vec<Polynomial>> = choice
            .iter()
            .map(|&j| (0..k).map(|i| grad_c[i][j].clone()).collect())
            .collect();
        let d = determinant(&g);
        if nonzero(&d) {
            rows = Some((choice.clone(), d));
            break;
        }
        // The next k-subset of 0..n in lexicographic order.
        let Some(i) = (0..k).rev().find(|&i| choice[i] < n - k + i) else {
            break;
        };
        choice[i] += 1;
        for j in i + 1..k {
            choice[j] = choice[j - 1] + 1;
        }
    }
    let Some((rows, mut denominator)) = rows else {
        return Ok(Err(
            "the Casimirs' gradients are dependent at the point for generic values of the names"
                .to_string(),
        ));
    };
    // Cramer's rule on those rows: Nᵢ = det(G with column i replaced by −∇H).
    let numerators: Vec<Polynomial> = (0..k)
        .map(|i| {
            let g: Vec<Vec<Polynomial>> = rows
                .iter()
                .map(|&j| {
                    (0..k)
                        .map(|c| {
                            if c == i {
                                grad_h[j].scale(&Rational::integer(-1))
                            } else {
                                grad_c[c][j].clone()
                            }
                        })
                        .collect()
                })
                .collect();
            determinant(&g)
        })
        .collect();
    // A constant denominator divides the numerators: D = 1.
    let mut numerators = numerators;
    if denominator.variables().is_empty() {
        let d = denominator.eval(&[]).unwrap_or(Rational::ONE);
        if let Some(inv) = d.recip() {
            for nu in &mut numerators {
                *nu = nu.scale(&inv);
            }
            denominator = Polynomial::constant(Rational::ONE);
        }
    }
    // D ∇H + Σ Nᵢ ∇Cᵢ vanishes in every coordinate, not only on the rows chosen.
    for j in 0..n {
        let mut r = &grad_h[j] * &denominator;
        for i in 0..k {
            r = &r + &(&numerators[i] * &grad_c[i][j]);
        }
        if !r.is_zero() {
            return Ok(Err(
                "∇H is not a combination of the Casimirs' gradients at the point identically"
                    .to_string(),
            ));
        }
    }
    // The tangent space: columns of Λ independent for generic values, greedily.
    let value = |p: &Polynomial| p.eval(generic).unwrap_or(Rational::ZERO);
    let mut columns: Vec<usize> = Vec::new();
    for c in 0..n {
        let mut trial = columns.clone();
        trial.push(c);
        let rows: Vec<Vec<Rational>> = (0..n)
            .map(|i| trial.iter().map(|&t| value(&lambda[i][t])).collect())
            .collect();
        if Matrix::from_rows(rows).is_some_and(|m| m.rank() == trial.len()) {
            columns = trial;
        }
        if columns.len() == leaf_dimension {
            break;
        }
    }
    if columns.len() != leaf_dimension {
        return Ok(Err(
            "the columns of Λ at the point do not span the leaf's tangent space".to_string(),
        ));
    }
    let r = leaf_dimension;
    let t = |i: usize, a: usize| &lambda[i][columns[a]];
    let gram_matrix: Vec<Vec<Polynomial>> = (0..r)
        .map(|a| {
            (0..r)
                .map(|b| (0..n).fold(Polynomial::zero(), |acc, i| &acc + &(t(i, a) * t(i, b))))
                .collect()
        })
        .collect();
    let gram = determinant(&gram_matrix);
    // D times the Hessian of H + Σ λᵢ Cᵢ at the point, then on the tangent space.
    let hessian: Vec<Vec<Polynomial>> = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    let mut q = &at(&h.derivative(a).derivative(b))? * &denominator;
                    for (i, c) in casimirs.iter().enumerate() {
                        q = &q + &(&numerators[i] * &at(&c.derivative(a).derivative(b))?);
                    }
                    Ok(q)
                })
                .collect::<Result<Vec<_>, ConditionsError>>()
        })
        .collect::<Result<_, _>>()?;
    let second: Vec<Vec<Polynomial>> = (0..r)
        .map(|a| {
            (0..r)
                .map(|b| {
                    let mut q = Polynomial::zero();
                    for (i, row) in hessian.iter().enumerate() {
                        for (j, h) in row.iter().enumerate() {
                            if !h.is_zero() {
                                q = &q + &(&(t(i, a) * h) * t(j, b));
                            }
                        }
                    }
                    q
                })
                .collect()
        })
        .collect();
    let minors: Vec<Polynomial> = (1..=r)
        .map(|m| {
            let sub: Vec<Vec<Polynomial>> =
                second[..m].iter().map(|row| row[..m].to_vec()).collect();
            determinant(&sub)
        })
        .collect();
    // Definite of either sign (Sylvester): positive definite where every leading minor is
    // positive, negative definite where Δₖ has the sign of (−1)ᵏ; together, every minor of even
    // order positive and every one of odd order of the sign of Δ₁ (Δ₁·Δₖ > 0; Δ₁ ≠ 0 follows
    // from Δ₂ > 0 on a leaf of dimension 2 or more). On a point leaf there is no minor: true.
    let gt = |p: &Polynomial| atom(p, Relation::Gt, positive);
    let mut parts = Vec::new();
    for (m, d) in minors.iter().enumerate() {
        let order = m + 1;
        if order % 2 == 0 {
            parts.push(gt(d));
        } else if order > 1 {
            parts.push(product_atom(
                &[minors[0].clone(), d.clone()],
                Relation::Gt,
                positive,
            ));
        } else if r == 1 {
            parts.push(atom(d, Relation::Ne, positive));
        }
    }
    let definite = Condition::all(parts);
    Ok(Ok(EnergyCasimirConditions {
        numerators,
        denominator,
        columns,
        gram,
        minors,
        definite,
    }))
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
