//! The check of a declaration that rational algebras ([`crate::Algebra`]) and families
//! ([`crate::ParametricAlgebra`]) share: the names, the indices, no bracket of an element with
//! itself, each pair given once or always alike, and where each pair was first given, to locate
//! the failures of the Jacobi identity that follows.

use crate::algebra::check_names;
use crate::linalg::{canonical_terms, negated_terms, Coefficient};
use crate::origin::{Located, PairOrigins};
use crate::table::Upper;
use crate::AlgebraError;

/// The pairs of a declaration that passed [`declare`]: each `[e_i, e_j]`, `i < j`, canonical,
/// and the origin of each pair's first non-zero declaration.
pub(crate) struct Declared<C, O> {
    /// The values given, by pair `i < j`.
    pub(crate) upper: Upper<Vec<(usize, C)>>,
    /// Where the pairs were first given.
    pub(crate) firsts: Firsts<O>,
}

/// `(i, j, origin)` in the order given, for the pairs first given non-zero.
pub(crate) struct Firsts<O>(Vec<(usize, usize, O)>);

impl<O: Clone> Firsts<O> {
    /// The failures of the identity, each at the origin of a pair of its triple
    /// ([`PairOrigins::of_triple`]; `None` for a triple not known by index).
    pub(crate) fn locate(
        self,
        failures: impl IntoIterator<Item = (Option<[usize; 3]>, AlgebraError)>,
    ) -> Vec<Located<AlgebraError, O>> {
        let mut origins = PairOrigins::new();
        for (i, j, origin) in self.0 {
            origins.insert(i, j, origin);
        }
        failures
            .into_iter()
            .map(|(t, error)| Located {
                origin: t.and_then(|t| origins.of_triple(t)),
                error,
            })
            .collect()
    }
}

/// A bracket's value: `(basis index, coefficient)` terms.
type Terms<C> = [(usize, C)];

/// The error for a bracket `(i, j, v)` out of range, if it is.
type ShapeCheck<'a, C> = &'a dyn Fn(usize, usize, &Terms<C>) -> Option<AlgebraError>;

/// How the values of a declaration are checked and written in messages.
pub(crate) struct Rules<'a, C> {
    /// The basis names.
    pub(crate) basis: &'a [String],
    /// Every name the declaration introduces (the basis and any parameters): identifiers, each
    /// once.
    pub(crate) names: &'a [String],
    /// The error for a bracket whose indices (or coefficients) are out of range, if they are.
    pub(crate) shape: ShapeCheck<'a, C>,
    /// A value as the messages write it (`2*Vx - 1/2*Vy`).
    pub(crate) format: &'a dyn Fn(&Terms<C>) -> String,
}

/// The largest index a bracket `(i, j, v)` names, plus one: the size the shape error reports.
pub(crate) fn indices_found<C>(i: usize, j: usize, v: &[(usize, C)]) -> usize {
    [i, j]
        .into_iter()
        .chain(v.iter().map(|e| e.0))
        .max()
        .unwrap_or(0)
        + 1
}

/// Checks brackets `(i, j, [e_i, e_j], origin)` against `rules`: every error found, each at the
/// origin of its bracket (the names' errors at none), or the pairs.
pub(crate) fn declare<C: Coefficient, O: Clone>(
    rules: &Rules<'_, C>,
    brackets: impl IntoIterator<Item = (usize, usize, Vec<(usize, C)>, O)>,
) -> Result<Declared<C, O>, Vec<Located<AlgebraError, O>>> {
    let names = rules.basis;
    let mut errs: Vec<Located<AlgebraError, O>> = check_names(rules.names)
        .into_iter()
        .map(|error| Located {
            error,
            origin: None,
        })
        .collect();
    let brackets = brackets.into_iter();
    let mut upper: Upper<Vec<(usize, C)>> = Upper::new(names.len(), brackets.size_hint().0);
    let mut firsts: Vec<(usize, usize, O)> = Vec::new();
    for (i, j, v, origin) in brackets {
        let mut fail = |error| {
            errs.push(Located {
                error,
                origin: Some(origin.clone()),
            })
        };
        if let Some(error) = (rules.shape)(i, j, &v) {
            fail(error);
            continue;
        }
        let v = canonical_terms(v);
        if i == j {
            if !v.is_empty() {
                fail(AlgebraError::SelfBracket {
                    name: names[i].clone(),
                    value: (rules.format)(&v),
                });
            }
            continue;
        }
        // The pair is kept as `i < j`: `[e_j, e_i] = -v`; `as_given` turns it back.
        let (lo, hi, v) = if i < j {
            (i, j, v)
        } else {
            (j, i, negated_terms(&v))
        };
        let as_given = |w: &[(usize, C)]| {
            if i < j {
                (rules.format)(w)
            } else {
                (rules.format)(&negated_terms(w))
            }
        };
        match upper.get(lo, hi) {
            Some(old) if *old != v => fail(AlgebraError::ConflictingBracket {
                a: names[i].clone(),
                b: names[j].clone(),
                first: as_given(old),
                second: as_given(&v),
            }),
            Some(_) => {}
            None => {
                if !v.is_empty() {
                    firsts.push((i, j, origin.clone()));
                }
                upper.set(lo, hi, v);
            }
        }
    }
    if errs.is_empty() {
        Ok(Declared {
            upper,
            firsts: Firsts(firsts),
        })
    } else {
        Err(errs)
    }
}
