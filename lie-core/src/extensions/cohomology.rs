//! The second cohomology H²(g, ℝ) of an algebra with trivial coefficients, by exact linear algebra.
//!
//! `Z²` is the kernel of `δ : C² → C³`, `B²` the image of `δ : C¹ → C²` (`δλ(a, b) = λ([a, b])`),
//! and `H² = Z² / B²`. The basis returned is canonical: each class is represented by the cocycle
//! that vanishes on the pivot pairs of `B²`, found by reducing a basis of `Z²` modulo `B²`.

use std::collections::BTreeMap;

use crate::cocycle::{coboundary_row, coboundary_space, for_each_active_triple, pairs, TwoForm};
use crate::grading::neutral;
use crate::linalg::{Echelon, SparseVec};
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

    /// The echelon form of δ : C² → C³ on every pair (the whole complex; its kernel is `Z²`).
    fn cocycle_echelon(&self) -> Echelon {
        let n = self.dim();
        let mut e = Echelon::new(n * n.saturating_sub(1) / 2);
        for_each_active_triple(self, |i, j, k| {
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
    ///
    /// The cochains are split by weight ([`crate::grading`]): the coboundary preserves the
    /// weight of the finest grading, so `Z²` is found block by block, and when the basis has
    /// diagonal elements only the blocks where all their eigenvalues vanish are solved (the
    /// others are acyclic). The answer, basis included, is the one the whole complex gives: the
    /// kernel of a block-diagonal system is the union of its blocks' kernels, and reducing a class
    /// modulo `B²` uses only the coboundaries of its own block.
    pub fn second_cohomology_within(&self, limit: u64) -> Result<SecondCohomology, u64> {
        let n = self.dim();
        let grading = self.finest_grading();
        let diag = self.diagonal_weights();
        // The pairs that can carry a class, by block, each block in increasing pair order.
        let mut blocks: BTreeMap<Vec<i64>, Vec<usize>> = BTreeMap::new();
        for (p, (i, j)) in pairs(n).into_iter().enumerate() {
            if neutral(&diag, &[(i, 1), (j, 1)]) {
                let w = grading
                    .weight_of([(i, 1), (j, 1)])
                    .unwrap_or_else(|| vec![i64::MIN; grading.rank()]);
                blocks.entry(w).or_default().push(p);
            }
        }
        let blocks: Vec<Vec<usize>> = blocks.into_values().collect();
        let mut place: Vec<Option<(usize, usize)>> = vec![None; n * n.saturating_sub(1) / 2];
        for (b, cols) in blocks.iter().enumerate() {
            for (local, &p) in cols.iter().enumerate() {
                place[p] = Some((b, local));
            }
        }
        let mut z_forms: Vec<Echelon> = blocks
            .iter()
            .map(|c| Echelon::new(c.len()).with_work_limit(limit))
            .collect();
        let mut work: u64 = 0;
        let mut over = false;
        for_each_active_triple(self, |i, j, k| {
            if over || !neutral(&diag, &[(i, 1), (j, 1), (k, 1)]) {
                return;
            }
            let row = coboundary_row(self, i, j, k);
            // A row is homogeneous: its first pair names its block.
            let Some(&Some((b, _))) = row.first().map(|(p, _)| &place[*p]) else {
                return;
            };
            let local: SparseVec = row
                .into_iter()
                .filter_map(|(p, x)| place[p].map(|(_, l)| (l, x)))
                .collect();
            let e = &mut z_forms[b];
            let before = e.work();
            e.insert(local);
            work = work.saturating_add(e.work() - before);
            over = e.exhausted() || work > limit;
        });
        if over {
            return Err(work);
        }
        let mut z: Vec<SparseVec> = Vec::new();
        for (e, cols) in z_forms.iter().zip(&blocks) {
            for v in e.kernel() {
                z.push(v.into_iter().map(|(l, x)| (cols[l], x)).collect());
            }
        }
        // One vector per free column, its last entry: the whole complex's order.
        z.sort_by_key(|v| v.last().map(|e| e.0));
        // The rest (the kernel of an echelon form already found, and B², of dimension at most
        // dim g) costs at most as much again; it is charged to the same budget.
        let mut b = coboundary_space(self).with_work_limit(limit.saturating_sub(work));
        let dim_coboundaries = b.rank();
        let mut basis = Vec::new();
        for v in z {
            let r = b.reduce(&v);
            if b.exhausted() {
                return Err(work.saturating_add(b.work()));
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
            // B² ⊂ Z² and H² = Z² / B².
            dim_cocycles: dim_coboundaries + basis.len(),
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
        match self.second_cohomology_within(u64::MAX) {
            Ok(h) => h,
            Err(_) => unreachable!("no budget to exhaust"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chevalley::{chevalley, SimplyLaced};
    use crate::families;

    /// The whole complex, every pair an unknown: the reference for the graded computation.
    fn whole(alg: &Algebra) -> SecondCohomology {
        let z = alg.cocycle_echelon().kernel();
        let dim_cocycles = z.len();
        let mut b = coboundary_space(alg);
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
            basis.push(TwoForm::from_pair_vector(alg.dim(), &r));
        }
        SecondCohomology {
            dim_cocycles,
            dim_coboundaries,
            basis,
        }
    }

    /// Block by block, and with the acyclic blocks of the diagonal elements left out, the
    /// dimensions and the basis are the whole complex's: on algebras with diagonal elements and
    /// classes (the upper-triangular and Borel algebras, direct sums with a Heisenberg algebra),
    /// with a grading and no diagonal element (Heisenberg, se(n)), and with neither (so(n)).
    #[test]
    fn the_graded_cohomology_is_the_whole_complexs() {
        let sum = |a: Algebra, b: Algebra| a.direct_sum(&b).unwrap();
        let cases = [
            families::upper_triangular(3),
            families::upper_triangular(4),
            families::strictly_upper_triangular(4),
            families::gl(3),
            families::sl2(),
            families::sp(2),
            families::heisenberg(2),
            families::h3(),
            families::se2(),
            families::se(3),
            families::so(4),
            families::oscillator(),
            sum(families::upper_triangular(2), families::h3()),
            sum(families::gl(2), families::se2()),
            sum(families::sl2(), families::so3()),
            chevalley(SimplyLaced::A(2)).unwrap(),
            chevalley(SimplyLaced::D(4)).unwrap(),
        ];
        let mut with_classes = 0;
        for alg in cases {
            let want = whole(&alg);
            assert_eq!(alg.second_cohomology(), want, "{:?}", alg.names());
            if !alg.diagonal_elements().is_empty() && want.dim() > 0 {
                with_classes += 1;
            }
        }
        // The comparison reaches the case the diagonal elements change: classes to keep.
        assert!(with_classes >= 3, "{with_classes}");
    }
}
