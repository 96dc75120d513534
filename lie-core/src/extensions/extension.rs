//! Central extensions of an algebra by 2-cocycles.
//!
//! The extension of `g` by cocycles `C_1, …, C_m` has the basis of `g` followed by central
//! elements `z_1, …, z_m` and the bracket `[(a, α), (b, β)] = ([a, b], C_1(a, b), …, C_m(a, b))`.
//! It is a Lie algebra exactly when every `C_r` is a cocycle, and it splits (is isomorphic to
//! `g ⊕ ℝᵐ`) exactly when every `C_r` is a coboundary.

use std::fmt;

use crate::algebra::{check_names, AlgebraError};
use crate::cocycle::{check_cocycle, coboundary_potential, CocycleError, TwoForm};
use crate::linalg::canonicalize;
use crate::{Algebra, Rational};

/// A central extension, with what is known about how it was built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CentralExtension {
    /// The extended algebra: the base basis, then the central elements.
    pub algebra: Algebra,
    /// The dimension of the base algebra.
    pub base_dim: usize,
    /// For each cocycle, `Some(λ)` with `C(a, b) = λ([a, b])` when it is a coboundary (that
    /// central direction splits off), `None` when its class in H² is non-zero.
    pub potentials: Vec<Option<Vec<Rational>>>,
}

impl CentralExtension {
    /// True when the extension is trivial (split): every cocycle is a coboundary, so the extension
    /// is isomorphic to the direct sum of the base and an abelian algebra.
    pub fn is_split(&self) -> bool {
        self.potentials.iter().all(Option::is_some)
    }

    /// The names of the central elements.
    pub fn central_names(&self) -> &[String] {
        &self.algebra.names()[self.base_dim..]
    }
}

/// Why a central extension could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExtensionError {
    /// A central name is not an identifier or clashes with another name.
    Name(AlgebraError),
    /// The number of names and of cocycles differ.
    Count {
        /// Names given.
        names: usize,
        /// Cocycles given.
        cocycles: usize,
    },
    /// A form is not a cocycle (or has the wrong dimension); `central` names the central element
    /// it was meant for.
    NotCocycle {
        /// The central element the form was given for.
        central: String,
        /// What fails.
        error: CocycleError,
    },
}

impl fmt::Display for ExtensionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExtensionError::Name(e) => write!(f, "{e}"),
            ExtensionError::Count { names, cocycles } => write!(
                f,
                "{names} central names for {cocycles} cocycles; give one name per cocycle"
            ),
            ExtensionError::NotCocycle { central, error } => write!(
                f,
                "cannot extend by the form for `{central}`: {error}; only a 2-cocycle gives a Lie algebra"
            ),
        }
    }
}

impl std::error::Error for ExtensionError {}

impl Algebra {
    /// The central extension by the given cocycles, one central element per cocycle, named by
    /// `central`. Each form is checked; a coboundary is accepted and reported as split.
    ///
    /// ```
    /// use lie_core::{families, TwoForm};
    /// let se2 = families::se2();
    /// let c = TwoForm::wedge(3, 1, 2); // Vx* ∧ Vy*
    /// let osc = se2.central_extension(&["A"], &[c]).unwrap();
    /// assert!(!osc.is_split());
    /// assert_eq!(osc.algebra.to_string().lines().last().unwrap(), "[Vx, Vy] = A;");
    /// ```
    pub fn central_extension(
        &self,
        central: &[&str],
        cocycles: &[TwoForm],
    ) -> Result<CentralExtension, Vec<ExtensionError>> {
        let mut errs = Vec::new();
        if central.len() != cocycles.len() {
            errs.push(ExtensionError::Count {
                names: central.len(),
                cocycles: cocycles.len(),
            });
        }
        let names: Vec<String> = self
            .names()
            .iter()
            .cloned()
            .chain(central.iter().map(|s| s.to_string()))
            .collect();
        errs.extend(check_names(&names).into_iter().map(ExtensionError::Name));
        for (name, form) in central.iter().zip(cocycles) {
            match check_cocycle(self, form) {
                Err(error) => errs.push(ExtensionError::NotCocycle {
                    central: name.to_string(),
                    error,
                }),
                Ok(fails) => {
                    errs.extend(fails.into_iter().map(|error| ExtensionError::NotCocycle {
                        central: name.to_string(),
                        error,
                    }))
                }
            }
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        let n = self.dim();
        let mut brackets = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let mut v = self.bracket_basis(i, j).to_vec();
                for (r, form) in cocycles.iter().enumerate() {
                    let c = form.get(i, j);
                    if !c.is_zero() {
                        v.push((n + r, c));
                    }
                }
                if !v.is_empty() {
                    brackets.push((i, j, canonicalize(v)));
                }
            }
        }
        // Jacobi holds because every form passed the cocycle check.
        let algebra = Algebra::from_brackets_unchecked(names, brackets);
        let potentials = cocycles
            .iter()
            .map(|f| coboundary_potential(self, f))
            .collect();
        Ok(CentralExtension {
            algebra,
            base_dim: n,
            potentials,
        })
    }
}
