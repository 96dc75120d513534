//! The second cohomology H²(g, ℝ) of an algebra with trivial coefficients, by exact linear algebra.
//!
//! `Z²` is the kernel of `δ : C² → C³`, `B²` the image of `δ : C¹ → C²` (`δλ(a, b) = λ([a, b])`),
//! and `H² = Z² / B²`. The basis returned is canonical: each class is represented by the cocycle
//! that vanishes on the pivot pairs of `B²`, found by reducing a basis of `Z²` modulo `B²`.

use crate::cocycle::{coboundary_row, coboundary_space, for_each_active_triple, TwoForm};
use crate::linalg::Echelon;
use crate::Algebra;

/// The word operations the spec language and the `lie` command allow one exact check or
/// computation on an algebra (the Jacobi identity, H²): about 3 s of elimination on coefficients of
/// a hundred digits. The standard families need far less (so(8), gl(6): under 10⁴).
pub const MAX_EXACT_WORK: u64 = 100_000_000;

/// The second cohomology of an algebra: dimensions and an explicit basis of classes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SecondCohomology {
    /// The dimension of the space of 2-cocycles `Z²`.
    pub dim_cocycles: usize,
    /// The dimension of the space of 2-coboundaries `B²`.
    pub dim_coboundaries: usize,
    /// One cocycle per class of a basis of `H²`, each normalised so that its first non-zero value
    /// (in pair order) is 1.
    pub basis: Vec<TwoForm>,
}

impl SecondCohomology {
    /// `dim H² = dim Z² - dim B²`.
    pub fn dim(&self) -> usize {
        self.basis.len()
    }
}

impl Algebra {
    /// The space of 2-cocycles `Z²`, as a basis of two-forms.
    pub fn cocycle_space(&self) -> Vec<TwoForm> {
        self.cocycle_echelon()
            .kernel()
            .iter()
            .map(|v| TwoForm::from_pair_vector(self.dim(), v))
            .collect()
    }

    fn cocycle_echelon(&self) -> Echelon {
        self.cocycle_echelon_within(u64::MAX)
    }

    fn cocycle_echelon_within(&self, limit: u64) -> Echelon {
        let n = self.dim();
        let np = n * n.saturating_sub(1) / 2;
        let mut e = Echelon::new(np).with_work_limit(limit);
        for_each_active_triple(self, |i, j, k| {
            if e.exhausted() {
                return;
            }
            let row = coboundary_row(self, i, j, k);
            if !row.is_empty() {
                e.insert(row);
            }
        });
        e
    }

    /// [`Algebra::second_cohomology`] within a budget of `limit` word operations of exact
    /// elimination (each row operation costs, per entry, the square of the words its factors
    /// take); past it, the work spent so far is returned as the error. Algebras with short
    /// coefficients need little: se(2) a few hundred, gl(4) a few tens of thousands.
    pub fn second_cohomology_within(&self, limit: u64) -> Result<SecondCohomology, u64> {
        let e = self.cocycle_echelon_within(limit);
        if e.exhausted() {
            return Err(e.work());
        }
        // The rest (the kernel of an echelon form already found, and B², of dimension at most
        // dim g) costs at most as much again; it is charged to the same budget.
        let z = e.kernel();
        let dim_cocycles = z.len();
        let mut b = coboundary_space(self).with_work_limit(limit.saturating_sub(e.work()));
        let dim_coboundaries = b.rank();
        let mut basis = Vec::new();
        for v in z {
            let r = b.reduce(&v);
            if b.exhausted() {
                return Err(e.work().saturating_add(b.work()));
            }
            if r.is_empty() {
                continue;
            }
            let lead = r[0].1.recip().expect("no zero entries");
            let r = crate::linalg::scale(&r, &lead);
            b.insert(r.clone());
            basis.push(TwoForm::from_pair_vector(self.dim(), &r));
        }
        Ok(SecondCohomology {
            dim_cocycles,
            dim_coboundaries,
            basis,
        })
    }

    /// The second cohomology `H²(g, ℝ)`: its dimension and a basis of cocycle classes.
    ///
    /// ```
    /// use lie_core::families;
    /// let h = families::se2().second_cohomology();
    /// assert_eq!(h.dim(), 1);
    /// assert_eq!(h.basis[0].display_wedges(families::se2().names()), "Vx*∧Vy*");
    /// ```
    pub fn second_cohomology(&self) -> SecondCohomology {
        let z = self.cocycle_echelon().kernel();
        let dim_cocycles = z.len();
        let mut b = coboundary_space(self);
        let dim_coboundaries = b.rank();
        let mut basis = Vec::new();
        for v in z {
            let r = b.reduce(&v);
            if r.is_empty() {
                continue;
            }
            let lead = r[0].1.recip().expect("no zero entries");
            let r = crate::linalg::scale(&r, &lead);
            b.insert(r.clone());
            basis.push(TwoForm::from_pair_vector(self.dim(), &r));
        }
        SecondCohomology {
            dim_cocycles,
            dim_coboundaries,
            basis,
        }
    }
}
