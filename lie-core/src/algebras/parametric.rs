//! Lie algebras whose structure constants depend on parameters: `[e_i, e_j] = Σ_k c_ij^k(p) e_k`
//! with each `c_ij^k` a Laurent polynomial in the parameters `p` (`h`, `2*h - 1`, `1/I`).
//!
//! A [`ParametricAlgebra`] is a family of Lie algebras, one for each value of the parameters
//! where the constants are defined: the Jacobi identity is checked *identically* in the
//! parameters (as polynomials), so every value gives a Lie algebra ([`ParametricAlgebra::at`]).
//! The Bianchi family `[e3, e1] = e1, [e3, e2] = h e2`, or the contraction `[e1, e2] = e3,
//! [e2, e3] = ε e1, [e3, e1] = e2` that is so(3) at ε = 1 and se(2) at ε = 0, are examples.
//!
//! Polynomials here are in the parameters alone: variable `r` is parameter `r`.

use std::fmt;

use crate::algebra::JacobiFailure;
use crate::declare::{declare, indices_found, Declared, Rules};
use crate::linalg::{canonical_terms, negated_terms};
use crate::origin::Located;
use crate::poly::{Monomial, Symbols};
use crate::{Algebra, AlgebraError, Polynomial, Rational, TwoForm};

/// An element with coefficients polynomial in the parameters: `(basis index, coefficient)`,
/// increasing in the index, no zero coefficient.
pub type ParametricVec = Vec<(usize, Polynomial)>;

/// A Lie algebra with structure constants that are Laurent polynomials in named parameters,
/// antisymmetric and satisfying the Jacobi identity identically in the parameters.
///
/// ```
/// use lie_core::{ParametricAlgebra, Polynomial, Rational};
/// // [e1, e2] = e3, [e2, e3] = eps e1, [e3, e1] = e2: so(3) at eps = 1, se(2) at eps = 0.
/// let one = |k| vec![(k, Polynomial::constant(Rational::ONE))];
/// let g = ParametricAlgebra::from_brackets(
///     ["e1", "e2", "e3"].map(String::from).to_vec(),
///     vec!["eps".to_string()],
///     vec![(0, 1, one(2)), (1, 2, vec![(0, Polynomial::var(0))]), (2, 0, one(1))],
/// )
/// .unwrap();
/// assert_eq!(g.to_string().lines().nth(2).unwrap(), "[e2, e3] = eps*e1;");
/// let se2 = g.at(&[Rational::ZERO]).unwrap();
/// assert!(se2.is_solvable());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParametricAlgebra {
    names: Vec<String>,
    parameters: Vec<String>,
    /// `table[i * n + j]` is `[e_i, e_j]`.
    table: Vec<ParametricVec>,
}

impl ParametricAlgebra {
    /// A family from brackets `(i, j, [e_i, e_j])` by index (pairs not given bracket to zero),
    /// checked as [`Algebra::from_brackets`] checks, the Jacobi identity identically in the
    /// parameters.
    pub fn from_brackets(
        names: Vec<String>,
        parameters: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, ParametricVec)>,
    ) -> Result<ParametricAlgebra, crate::AlgebraErrors> {
        ParametricAlgebra::from_brackets_at(
            names,
            parameters,
            brackets.into_iter().map(|(i, j, v)| (i, j, v, ())),
            u64::MAX,
        )
        .map_err(|e| crate::AlgebraErrors(e.into_iter().map(|l| l.error).collect()))
    }

    /// [`ParametricAlgebra::from_brackets`] with the caller's origin of each declared bracket
    /// (errors located as in [`Algebra::from_brackets_at`]) and the Jacobi check held to `limit`
    /// word operations. Parameter names must be identifiers distinct from each other and from
    /// the basis names.
    pub fn from_brackets_at<O: Clone>(
        names: Vec<String>,
        parameters: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, ParametricVec, O)>,
        limit: u64,
    ) -> Result<ParametricAlgebra, Vec<Located<AlgebraError, O>>> {
        let n = names.len();
        let all: Vec<String> = names.iter().chain(&parameters).cloned().collect();
        let r = parameters.len();
        let symbols = Symbols::new(parameters.iter().cloned());
        let shape = |i: usize, j: usize, v: &[(usize, Polynomial)]| {
            let bad_var = v.iter().any(|(_, c)| c.variables().iter().any(|x| *x >= r));
            let bad_index = i >= n || j >= n || v.iter().any(|(k, _)| *k >= n);
            (bad_index || bad_var).then(|| AlgebraError::Shape {
                what: if bad_var {
                    "a parameter index"
                } else {
                    "a bracket index"
                }
                .to_string(),
                expected: if bad_var { r } else { n },
                found: indices_found(i, j, v),
            })
        };
        let format = |v: &[(usize, Polynomial)]| format_element(v, &names, &symbols);
        let rules = Rules {
            basis: &names,
            names: &all,
            shape: &shape,
            format: &format,
        };
        let Declared { upper, firsts } = declare(&rules, brackets)?;
        let mut table: Vec<ParametricVec> = vec![Vec::new(); n * n];
        for (i, j, v) in upper.into_pairs() {
            table[j * n + i] = negated_terms(&v);
            table[i * n + j] = v;
        }
        let alg = ParametricAlgebra {
            names,
            parameters,
            table,
        };
        let fails = crate::jacobi::polynomial_failures(n, &alg.table, limit).map_err(|_| {
            vec![Located {
                error: AlgebraError::TooMuchWork { limit },
                origin: None,
            }]
        })?;
        if fails.is_empty() {
            return Ok(alg);
        }
        Err(firsts.locate(fails.into_iter().map(|(t, res)| {
            let error = AlgebraError::Jacobi(JacobiFailure {
                triple: t.map(|i| alg.names[i].clone()),
                residual: format_element(&res, &alg.names, &symbols),
            });
            (Some(t), error)
        })))
    }

    /// The dimension.
    pub fn dim(&self) -> usize {
        self.names.len()
    }

    /// The basis names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The parameter names (variable `r` of the coefficients is parameter `r`).
    pub fn parameters(&self) -> &[String] {
        &self.parameters
    }

    /// The index of a basis element by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// `[e_i, e_j]`, its coefficients polynomials in the parameters.
    pub fn bracket_basis(&self, i: usize, j: usize) -> &[(usize, Polynomial)] {
        &self.table[i * self.dim() + j]
    }

    /// The parameters that occur in a denominator of some structure constant (where the value 0
    /// is not allowed), increasing.
    pub fn denominator_parameters(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .table
            .iter()
            .flatten()
            .flat_map(|(_, c)| c.denominator_variables())
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// The algebra at the given parameter values (one per parameter); `None` when the number of
    /// values is wrong or a parameter in a denominator is 0. Always a Lie algebra: the identity
    /// holds identically in the parameters.
    pub fn at(&self, values: &[Rational]) -> Option<Algebra> {
        if values.len() != self.parameters.len() {
            return None;
        }
        let n = self.dim();
        let mut brackets = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let mut v = Vec::new();
                for (k, c) in self.bracket_basis(i, j) {
                    v.push((*k, c.eval(values)?));
                }
                brackets.push((i, j, v));
            }
        }
        Some(Algebra::from_brackets_unchecked(
            self.names.clone(),
            brackets,
        ))
    }

    /// The same family with the parameter `r` replaced by the polynomial `value` (in the
    /// parameters); `None` when `r` is out of range or stands in a denominator. The family stays
    /// a Lie algebra identically in the parameters.
    pub fn substitute(&self, r: usize, value: &Polynomial) -> Option<ParametricAlgebra> {
        if r >= self.parameters.len() || self.denominator_parameters().contains(&r) {
            return None;
        }
        let table = self
            .table
            .iter()
            .map(|v| {
                canonical_terms(
                    v.iter()
                        .map(|(k, c)| (*k, c.substitute(r, value)))
                        .collect(),
                )
            })
            .collect();
        Some(ParametricAlgebra {
            names: self.names.clone(),
            parameters: self.parameters.clone(),
            table,
        })
    }

    /// The same family with the parameter `r` set to the number `value` (it stays in the list of
    /// parameters, unused); `None` when `r` is out of range, or `value` is 0 and `r` stands in a
    /// denominator. A family is a Lie algebra at every value, so this one is too.
    pub fn with_value(&self, r: usize, value: &Rational) -> Option<ParametricAlgebra> {
        if r >= self.parameters.len() {
            return None;
        }
        let table = self
            .table
            .iter()
            .map(|v| {
                v.iter()
                    .map(|(k, c)| Some((*k, c.with_value(r, value)?)))
                    .collect::<Option<Vec<_>>>()
                    .map(canonical_terms)
            })
            .collect::<Option<Vec<_>>>()?;
        Some(ParametricAlgebra {
            names: self.names.clone(),
            parameters: self.parameters.clone(),
            table,
        })
    }

    /// The triples `i < j < k` on which a two-form `B`, with values polynomials in the
    /// parameters (`b(i, j)`, antisymmetric), fails the cocycle condition
    /// `B([e_i, e_j], e_k) + B([e_j, e_k], e_i) + B([e_k, e_i], e_j) = 0` identically in the
    /// parameters, with the residual.
    pub fn cocycle_failures(
        &self,
        b: &dyn Fn(usize, usize) -> Polynomial,
    ) -> Vec<([usize; 3], Polynomial)> {
        let n = self.dim();
        let mut out = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let mut s = Polynomial::zero();
                    for (x, y, z) in [(i, j, k), (j, k, i), (k, i, j)] {
                        for (l, c) in self.bracket_basis(x, y) {
                            s.add_product(c, &b(*l, z));
                        }
                    }
                    if !s.is_zero() {
                        out.push(([i, j, k], s));
                    }
                }
            }
        }
        out
    }

    /// The cocycle condition for a form with rational values whose coefficient is the polynomial
    /// `coef` (`coef · C`): [`ParametricAlgebra::cocycle_failures`] of that product.
    pub fn form_failures(
        &self,
        form: &TwoForm,
        coef: &Polynomial,
    ) -> Vec<([usize; 3], Polynomial)> {
        self.cocycle_failures(&|i, j| coef.scale(&form.get(i, j)))
    }
}

/// Prints an element with polynomial coefficients: `h*e2 - (1 + h)*e3`, or `0`; it reads back
/// as a bracket's right-hand side.
pub(crate) fn format_element(
    v: &[(usize, Polynomial)],
    names: &[String],
    params: &Symbols,
) -> String {
    if v.is_empty() {
        return "0".to_string();
    }
    let mut s = String::new();
    for (t, (k, c)) in v.iter().enumerate() {
        let mut terms = c.terms();
        let (coef, negative) = match (terms.next(), terms.next()) {
            (Some((m, x)), None) => {
                let neg = x.is_negative();
                let a = x.abs();
                let mono = Polynomial::term(Rational::ONE, m.clone());
                let mut f = String::new();
                if !a.is_one() {
                    f.push_str(&a.to_string());
                    f.push('*');
                }
                if *m != Monomial::one() {
                    f.push_str(&mono.display(params).to_string());
                    f.push('*');
                }
                (f, neg)
            }
            _ => (format!("({})*", c.display(params)), false),
        };
        if t == 0 {
            if negative {
                s.push('-');
            }
        } else {
            s.push_str(if negative { " - " } else { " + " });
        }
        s.push_str(&coef);
        s.push_str(&names[*k]);
    }
    s
}

impl fmt::Display for ParametricAlgebra {
    /// One non-zero bracket `[e_i, e_j] = …;` per line, `i < j`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.dim();
        let symbols = Symbols::new(self.parameters.iter().cloned());
        let mut first = true;
        for i in 0..n {
            for j in i + 1..n {
                let v = self.bracket_basis(i, j);
                if v.is_empty() {
                    continue;
                }
                if !first {
                    writeln!(f)?;
                }
                first = false;
                write!(
                    f,
                    "[{}, {}] = {};",
                    self.names[i],
                    self.names[j],
                    format_element(v, &self.names, &symbols)
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    fn c(x: i64) -> Polynomial {
        Polynomial::constant(Rational::integer(x))
    }

    /// The contraction so(3) → se(2).
    fn contraction() -> ParametricAlgebra {
        ParametricAlgebra::from_brackets(
            names(&["e1", "e2", "e3"]),
            names(&["eps"]),
            vec![
                (0, 1, vec![(2, c(1))]),
                (1, 2, vec![(0, Polynomial::var(0))]),
                (2, 0, vec![(1, c(1))]),
            ],
        )
        .unwrap()
    }

    #[test]
    fn a_contraction_is_a_lie_algebra_at_every_value() {
        let g = contraction();
        for v in [-2, 0, 1, 3] {
            let a = g.at(&[Rational::integer(v)]).unwrap();
            // The same table, now checked over the rationals.
            assert!(a.check_jacobi().is_empty());
            assert_eq!(a.is_semisimple(), v != 0, "eps = {v}");
        }
    }

    #[test]
    fn jacobi_is_checked_identically_in_the_parameters() {
        // [x, y] = y, [x, z] = eps z, [y, z] = x is a Lie algebra only at eps = -1.
        let e = ParametricAlgebra::from_brackets(
            names(&["x", "y", "z"]),
            names(&["eps"]),
            vec![
                (0, 1, vec![(1, c(1))]),
                (0, 2, vec![(2, Polynomial::var(0))]),
                (1, 2, vec![(0, c(1))]),
            ],
        )
        .unwrap_err();
        // At eps = 0 the same table is also checked over the rationals, a second way.
        let at0 = Algebra::from_brackets(
            names(&["x", "y", "z"]),
            vec![
                (0, 1, vec![(1, Rational::ONE)]),
                (1, 2, vec![(0, Rational::ONE)]),
            ],
        );
        assert!(at0.is_err());
        assert_eq!(e.0.len(), 1);
        let AlgebraError::Jacobi(j) = &e.0[0] else {
            panic!("{e:?}")
        };
        assert_eq!(j.triple.to_vec(), names(&["x", "y", "z"]));
        // [[x,y],z] + [[y,z],x] + [[z,x],y] = [y,z] + [x,x] - eps [z,y] = x + eps x.
        assert_eq!(j.residual, "(eps + 1)*x");
    }

    #[test]
    fn conflicting_and_self_brackets_are_refused_with_their_values() {
        let e = ParametricAlgebra::from_brackets(
            names(&["a", "b"]),
            names(&["h"]),
            vec![
                (0, 1, vec![(1, Polynomial::var(0))]),
                (1, 0, vec![(1, Polynomial::var(0))]),
                (0, 0, vec![(1, c(2))]),
            ],
        )
        .unwrap_err();
        assert_eq!(e.0.len(), 2);
        assert!(e.to_string().contains("h*b"), "{e}");
        let dup = ParametricAlgebra::from_brackets(names(&["a", "h"]), names(&["h"]), vec![]);
        assert!(dup.is_err());
    }

    #[test]
    fn cocycles_are_checked_identically() {
        // Bianchi VI: [e3, e1] = e1, [e3, e2] = h e2, and B(e1, e2) = 1:
        // B([e1, e2], e3) + B([e2, e3], e1) + B([e3, e1], e2) = 0 + h + 1.
        let g = ParametricAlgebra::from_brackets(
            names(&["e1", "e2", "e3"]),
            names(&["h"]),
            vec![
                (2, 0, vec![(0, c(1))]),
                (2, 1, vec![(1, Polynomial::var(0))]),
            ],
        )
        .unwrap();
        let mut f = TwoForm::zero(3);
        f.set(0, 1, Rational::ONE);
        let fails = g.form_failures(&f, &c(1));
        assert_eq!(fails.len(), 1);
        assert_eq!(fails[0].0, [0, 1, 2]);
        assert_eq!(fails[0].1, &Polynomial::var(0) + &c(1));
        // A second way, over the rationals: a cocycle at h = -1 only.
        for h in [-1, 0, 2] {
            let a = g.at(&[Rational::integer(h)]).unwrap();
            let ok = crate::check_cocycle(&a, &f).unwrap().is_empty();
            assert_eq!(ok, h == -1, "h = {h}");
        }
        // B(e1, e3) = 1 is a cocycle for every h (it is the coboundary of e1*).
        let mut f = TwoForm::zero(3);
        f.set(0, 2, Rational::ONE);
        assert!(g.form_failures(&f, &c(1)).is_empty());
    }

    #[test]
    fn substituting_zero_gives_the_contracted_algebra() {
        let k = contraction();
        let z = k.substitute(0, &Polynomial::zero()).unwrap();
        assert_eq!(z.at(&[Rational::integer(5)]), k.at(&[Rational::ZERO]));
        assert_eq!(
            k.to_string(),
            "[e1, e2] = e3;\n[e1, e3] = -e2;\n[e2, e3] = eps*e1;"
        );
    }

    #[test]
    fn the_casimirs_of_a_family_are_generic_and_change_where_it_contracts() {
        use crate::{PoissonTensor, Sign};
        let dual: Vec<String> = names(&["m1", "m2", "m3"]);
        let t =
            PoissonTensor::lie_poisson_family(&contraction(), Sign::Minus, dual.clone()).unwrap();
        let s = t.coordinates().symbols();
        let shown = |c: &[Polynomial]| -> Vec<String> {
            c.iter().map(|p| p.display(&s).to_string()).collect()
        };
        // The degree counts the parameter: eps m1² is of degree 3.
        assert!(t.casimirs(2).unwrap().is_empty());
        let found = t.casimirs(3).unwrap();
        assert_eq!(shown(&found), ["m1^2*eps + m2^2 + m3^2"]);
        // A second way: at eps = 2 the algebra has rational constants, and its Casimir is the
        // generic one there.
        let at2 = contraction().at(&[Rational::integer(2)]).unwrap();
        let t2 = PoissonTensor::lie_poisson(&at2, Sign::Minus, dual).unwrap();
        let c2 = t2.casimirs(2).unwrap();
        assert_eq!(c2.len(), 1);
        let two = found[0].substitute(t.coordinates().param(0), &c(2));
        assert_eq!(c2[0], two);
        // At eps = 0 (se(2)) the generic Casimir specializes to se(2)'s, m2² + m3², and the
        // rank stays 2: not a value where the answer changes.
        assert!(t.special_values(3, &found).is_empty());
        let at0 = contraction().at(&[Rational::ZERO]).unwrap();
        let t0 = PoissonTensor::lie_poisson(&at0, Sign::Minus, names(&["m1", "m2", "m3"]));
        let c0 = t0.unwrap().casimirs(2).unwrap();
        assert_eq!(
            c0,
            vec![found[0].substitute(t.coordinates().param(0), &c(0))]
        );
        assert_eq!(t.generic_rank(), 2);
    }
}
