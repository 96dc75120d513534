//! The trait that the `lie` macros implement for declared algebras, and the constructors generated
//! code calls to rebuild exact data from constants.

use crate::{Algebra, Rational};

/// An algebra declared at compile time: its dimension, names and exact structure constants as
/// constants, and a fast numeric bracket.
pub trait DeclaredAlgebra {
    /// The dimension.
    const DIM: usize;
    /// The basis names.
    const NAMES: &'static [&'static str];
    /// The dual coordinate names.
    const DUAL: &'static [&'static str];
    /// The non-zero structure constants `c_ij^k` for `i < j`, as `(i, j, k, "p/q")`, exactly.
    const STRUCTURE_CONSTANTS: &'static [(usize, usize, usize, &'static str)];

    /// The runtime algebra, equal to the one the `lie` command builds from the same text.
    fn algebra() -> Algebra {
        algebra_from_constants(Self::NAMES, Self::STRUCTURE_CONSTANTS)
    }

    /// `[x, y]` written into `out`, in floating point. The three slices have length `DIM`.
    fn bracket_into(x: &[f64], y: &[f64], out: &mut [f64]);
}

/// Builds an algebra from names and `(i, j, k, "p/q")` structure constants that were checked when
/// they were generated. Panics if they are not a Lie algebra, which generated data never is.
pub fn algebra_from_constants(
    names: &[&str],
    constants: &[(usize, usize, usize, &str)],
) -> Algebra {
    let mut grouped: std::collections::BTreeMap<(usize, usize), Vec<(usize, Rational)>> =
        std::collections::BTreeMap::new();
    for (i, j, k, c) in constants {
        let c: Rational = c.parse().expect("generated constants are rationals");
        grouped.entry((*i, *j)).or_default().push((*k, c));
    }
    let brackets = grouped.into_iter().map(|((i, j), v)| (i, j, v));
    Algebra::from_brackets(names.iter().map(|s| s.to_string()).collect(), brackets)
        .unwrap_or_else(|e| panic!("generated structure constants are invalid: {e}"))
}

/// Builds a two-form on an n-dimensional algebra from `(i, j, "p/q")` values for `i < j`.
pub fn two_form_from_constants(dim: usize, values: &[(usize, usize, &str)]) -> crate::TwoForm {
    let mut f = crate::TwoForm::zero(dim);
    for (i, j, c) in values {
        f.set(
            *i,
            *j,
            c.parse().expect("generated constants are rationals"),
        );
    }
    f
}

/// Builds a polynomial from `(&[(variable, exponent)], "p/q")` terms.
pub fn polynomial_from_constants(terms: &[(&[(usize, i32)], &str)]) -> crate::Polynomial {
    crate::Polynomial::from_terms(terms.iter().map(|(m, c)| {
        (
            crate::Monomial::from_pairs(m.iter().copied()),
            c.parse::<Rational>()
                .expect("generated constants are rationals"),
        )
    }))
}

/// Builds an algebra with parameters in its brackets from its names, parameter names and
/// `(i, j, k, terms)` structure constants for `i < j`, each a polynomial in the parameters as
/// [`polynomial_from_constants`] takes it; checked when they were generated. Panics if they are
/// not a Lie algebra identically in the parameters, which generated data never is.
#[allow(clippy::type_complexity)]
pub fn family_from_constants(
    names: &[&str],
    parameters: &[&str],
    constants: &[(usize, usize, usize, &[(&[(usize, i32)], &str)])],
) -> crate::ParametricAlgebra {
    let mut grouped: std::collections::BTreeMap<(usize, usize), crate::ParametricVec> =
        std::collections::BTreeMap::new();
    for (i, j, k, terms) in constants {
        grouped
            .entry((*i, *j))
            .or_default()
            .push((*k, polynomial_from_constants(terms)));
    }
    crate::ParametricAlgebra::from_brackets(
        names.iter().map(|s| s.to_string()).collect(),
        parameters.iter().map(|s| s.to_string()).collect(),
        grouped.into_iter().map(|((i, j), v)| (i, j, v)),
    )
    .unwrap_or_else(|e| panic!("generated structure constants are invalid: {e}"))
}
