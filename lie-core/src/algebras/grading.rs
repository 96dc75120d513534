//! Gradings of an algebra compatible with its basis, and the diagonal elements of the basis.
//!
//! A grading assigns each basis element a weight `w_k` in ℤʳ with `[e_i, e_j] ∈ span{e_k : w_k =
//! w_i + w_j}`. The finest one is found from the support of the structure constants alone: the
//! weights are the solutions of `w_k = w_i + w_j` for every non-zero `c_ij^k`, a linear system over
//! ℚ whose solution space has a basis of integer vectors (one component of the weight per basis
//! vector). A Chevalley basis gets the root lattice; so(n) in its basis `L_ij` gets nothing (its
//! only ℤ-grading is the trivial one).
//!
//! Exact searches split by weight: a polynomial on g* (a product of coordinates `μ_k`, each of
//! weight `w_k`) or a cochain has a weight, the Lie–Poisson bracket and the coboundary preserve
//! weights, so a Casimir is a sum of Casimirs of one weight each and `H²` a sum of the cohomologies
//! of the weight blocks of the cochains.
//!
//! A basis element `h` whose bracket with every basis element is a multiple of it, `[h, e_k] =
//! λ_k e_k`, acts diagonally; its eigenvalues grade everything too, and more is known about them:
//! a Casimir is killed by `{μ_h, ·}`, which multiplies a monomial `μ^a` by `±Σ a_k λ_k`, so only
//! monomials with `Σ a_k λ_k = 0` can enter one; and `h` acts on cochains by a Lie derivative that
//! is homotopic to zero (Cartan's formula `L_h = δ ι_h + ι_h δ`), so the cochains on which it acts
//! by a non-zero scalar form an acyclic complex and `H²` lies in the weight where every `λ`
//! vanishes. (Without diagonal elements nothing is dropped: the Heisenberg algebra's Casimir `Z`
//! has weight `w_X + w_Y ≠ 0` in its finest grading.)

use num_integer::Integer;

use crate::linalg::SparseVec;
use crate::{Algebra, Rational};

/// A grading of an algebra's basis by ℤʳ (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grading {
    rank: usize,
    weights: Vec<Vec<i64>>,
}

impl Grading {
    /// The number of components of a weight (0 for the trivial grading).
    pub fn rank(&self) -> usize {
        self.rank
    }

    /// The weight of basis element `k`.
    pub fn weight(&self, k: usize) -> &[i64] {
        &self.weights[k]
    }

    /// The weights of all basis elements, in basis order.
    pub fn weights(&self) -> &[Vec<i64>] {
        &self.weights
    }

    /// Whether every weight is zero.
    pub fn is_trivial(&self) -> bool {
        self.rank == 0
    }

    /// The weight of a product of basis elements with the given exponents `(k, a_k)`, or `None`
    /// when it does not fit in an `i64`.
    pub fn weight_of(&self, factors: impl IntoIterator<Item = (usize, i64)>) -> Option<Vec<i64>> {
        let mut w = vec![0i64; self.rank];
        for (k, a) in factors {
            for (x, y) in w.iter_mut().zip(&self.weights[k]) {
                *x = x.checked_add(a.checked_mul(*y)?)?;
            }
        }
        Some(w)
    }
}

/// A primitive integer vector on the same line as `v` (entries divided by their gcd), or `None`
/// when an entry does not fit in an `i64`.
fn integer_vector(v: &[Rational]) -> Option<Vec<i64>> {
    let mut lcm = num_bigint::BigInt::from(1);
    for x in v {
        lcm = lcm.lcm(x.to_big_rational().denom());
    }
    let mut ints: Vec<num_bigint::BigInt> = v
        .iter()
        .map(|x| {
            let r = x.to_big_rational();
            r.numer() * (&lcm / r.denom())
        })
        .collect();
    let mut g = num_bigint::BigInt::from(0);
    for x in &ints {
        g = g.gcd(x);
    }
    if g != num_bigint::BigInt::from(0) {
        for x in &mut ints {
            *x = &*x / &g;
        }
    }
    ints.iter().map(|x| i64::try_from(x).ok()).collect()
}

/// The finest ℤ-grading of `n` basis elements for which every `(i, j, k)` of `support` (`e_k`
/// appears in `[e_i, e_j]`) has `w_k = w_i + w_j`. A component whose integer form would not fit in
/// an `i64` is left out (the grading is then coarser, and still a grading).
pub(crate) fn finest_grading_of(
    n: usize,
    support: impl IntoIterator<Item = (usize, usize, usize)>,
) -> Grading {
    grading_of_relations(
        n,
        support
            .into_iter()
            .map(|(i, j, k)| vec![(k, 1), (i, -1), (j, -1)]),
    )
}

/// The finest ℤ-grading of `n` variables whose weights satisfy every relation
/// `Σ_v r_v w_v = 0` given (each a sparse vector of integer coefficients), components that do not
/// fit in an `i64` left out.
pub(crate) fn grading_of_relations(
    n: usize,
    relations: impl IntoIterator<Item = Vec<(usize, i64)>>,
) -> Grading {
    graded(n, relations, false).0
}

/// [`grading_of_relations`], and with it the finest grading by `(ℤ/2)ˢ` the relations allow
/// (`s ≤ 64`): the weights solved modulo 2, each variable's weight a bit mask (bit `c` its
/// component `c`). It splits what no ℤ-grading can: so(n) in its basis `L_ij` has no
/// ℤ-grading, but `L_ij` ↦ `e_i + e_j` modulo 2 grades it by `(ℤ/2)ⁿ⁻¹`. A grading by any
/// abelian group makes a system of weights block-diagonal, so either grading splits the same
/// searches.
pub(crate) fn gradings_of_relations(
    n: usize,
    relations: impl IntoIterator<Item = Vec<(usize, i64)>>,
) -> (Grading, Vec<u64>) {
    graded(n, relations, true)
}

/// The ℤ-grading of the relations and, when `parity` is asked for, the grading modulo 2 (else
/// every mask 0).
fn graded(
    n: usize,
    relations: impl IntoIterator<Item = Vec<(usize, i64)>>,
    parity: bool,
) -> (Grading, Vec<u64>) {
    let mut rows: Vec<Vec<(usize, i64)>> = Vec::new();
    for mut r in relations {
        r.sort_unstable_by_key(|e| e.0);
        let mut out: Vec<(usize, i64)> = Vec::with_capacity(r.len());
        for (v, c) in r {
            match out.last_mut() {
                Some((w, d)) if *w == v => *d += c,
                _ => out.push((v, c)),
            }
            if out.last().is_some_and(|e| e.1 == 0) {
                out.pop();
            }
        }
        if !out.is_empty() {
            rows.push(out);
        }
    }
    // The same relation comes from many brackets (both orders of a pair, every term of a
    // weight); the kernel does not depend on the order of the rows.
    rows.sort_unstable();
    rows.dedup();
    let parity = if parity {
        parity_of_rows(n, &rows)
    } else {
        vec![0; n]
    };
    let rows: Vec<SparseVec> = rows
        .into_iter()
        .map(|r| r.into_iter().map(|(v, c)| (v, Rational::from(c))).collect())
        .collect();
    let components: Vec<Vec<i64>> = crate::linalg::kernel_of_rows(n, &rows)
        .iter()
        .filter_map(|v| integer_vector(&crate::linalg::dense_from_sparse(v, n)))
        .collect();
    let grading = Grading {
        rank: components.len(),
        weights: (0..n)
            .map(|k| components.iter().map(|c| c[k]).collect())
            .collect(),
    };
    (grading, parity)
}

/// The kernel modulo 2 of integer relations on `n` variables, as one bit mask per variable (bit
/// `c` is the variable's entry in the `c`-th kernel vector; the first 64 vectors are kept, a
/// coarser grading and still one). Gaussian elimination over GF(2) on bit rows, kept reduced.
fn parity_of_rows(n: usize, rows: &[Vec<(usize, i64)>]) -> Vec<u64> {
    let words = n.div_ceil(64);
    let mut pivot: Vec<Option<Vec<u64>>> = vec![None; n];
    let mut pivot_mask = vec![0u64; words];
    let mut pivots: Vec<usize> = Vec::new();
    for r in rows {
        let mut bits = vec![0u64; words];
        for (v, c) in r {
            if c % 2 != 0 {
                bits[v / 64] ^= 1 << (v % 64);
            }
        }
        // A reduced pivot row holds no other pivot column: clear the pivots the row has.
        for w in 0..words {
            let mut hits = bits[w] & pivot_mask[w];
            while hits != 0 {
                let c = w * 64 + hits.trailing_zeros() as usize;
                hits &= hits - 1;
                let p = pivot[c].as_ref().expect("a pivot column has its row");
                for (x, y) in bits.iter_mut().zip(p) {
                    *x ^= y;
                }
            }
        }
        let Some(w) = bits.iter().position(|x| *x != 0) else {
            continue;
        };
        let lead = w * 64 + bits[w].trailing_zeros() as usize;
        for &pc in &pivots {
            let p = pivot[pc].as_mut().expect("a pivot row");
            if p[lead / 64] >> (lead % 64) & 1 == 1 {
                for (x, y) in p.iter_mut().zip(&bits) {
                    *x ^= y;
                }
            }
        }
        pivot_mask[lead / 64] |= 1 << (lead % 64);
        pivot[lead] = Some(bits);
        pivots.push(lead);
    }
    // One kernel vector per free column f: f itself and every pivot whose row holds f.
    let mut masks = vec![0u64; n];
    let mut c = 0;
    for f in 0..n {
        if pivot[f].is_some() {
            continue;
        }
        if c == 64 {
            break;
        }
        masks[f] |= 1 << c;
        for &pc in &pivots {
            let p = pivot[pc].as_ref().expect("a pivot row");
            if p[f / 64] >> (f % 64) & 1 == 1 {
                masks[pc] |= 1 << c;
            }
        }
        c += 1;
    }
    masks
}

/// The eigenvalue vectors of the diagonal elements, scaled to integers: `diag[c][k]` is the
/// eigenvalue of the `c`-th diagonal element on basis element `k` (times a positive integer of
/// its own). `eigen(h)` gives, for each basis element `h`, `Some(λ)` (its eigenvalues on every
/// basis element) when `h` acts diagonally and `None` otherwise. Elements acting by zero and
/// eigenvalue vectors that do not fit in an `i64` are left out.
pub(crate) fn diagonal_weights(
    n: usize,
    eigen: impl Fn(usize) -> Option<Vec<Rational>>,
) -> Vec<Vec<i64>> {
    let mut out: Vec<Vec<i64>> = Vec::new();
    for h in 0..n {
        let Some(lam) = eigen(h) else { continue };
        if lam.iter().all(|x| x.is_zero()) {
            continue;
        }
        if let Some(v) = integer_vector(&lam) {
            if !out.contains(&v) {
                out.push(v);
            }
        }
    }
    out
}

/// Whether the total eigenvalue `Σ a_k λ_k` of a product with exponents `(k, a_k)` vanishes for
/// every diagonal element (an overflowing sum counts as non-zero only if it is non-zero, so it is
/// kept: keeping a monomial or cochain is always safe).
pub(crate) fn neutral(diag: &[Vec<i64>], factors: &[(usize, i64)]) -> bool {
    diag.iter().all(|lam| {
        let mut s: i128 = 0;
        for (k, a) in factors {
            s += i128::from(lam[*k]) * i128::from(*a);
        }
        s == 0
    })
}

impl Algebra {
    /// The finest grading of the basis by ℤʳ (see [`crate::grading`]).
    ///
    /// ```
    /// use lie_core::families;
    /// // The Heisenberg algebra [X, Y] = Z: w_Z = w_X + w_Y, two free components.
    /// let g = families::h3().finest_grading();
    /// assert_eq!(g.rank(), 2);
    /// let sum: Vec<i64> = (0..2).map(|c| g.weight(0)[c] + g.weight(1)[c]).collect();
    /// assert_eq!(g.weight(2), sum);
    /// // so(3) has no grading but the trivial one.
    /// assert!(families::so3().finest_grading().is_trivial());
    /// ```
    pub fn finest_grading(&self) -> Grading {
        let support = self
            .nonzero_brackets()
            .flat_map(|(i, j, v)| v.iter().map(move |(k, _)| (i, j, *k)));
        finest_grading_of(self.dim(), support)
    }

    /// The basis elements that act diagonally on the basis (`[h, e_k] = λ_k e_k` for every `k`),
    /// each with its eigenvalues `λ_k` in basis order; elements acting by zero are left out.
    ///
    /// ```
    /// use lie_core::{families, Rational};
    /// let sl2 = families::sl2(); // H, E, F with [H, E] = 2E, [H, F] = −2F
    /// let d = sl2.diagonal_elements();
    /// assert_eq!(d.len(), 1);
    /// assert_eq!(d[0].0, 0);
    /// assert_eq!(d[0].1, [0, 2, -2].map(Rational::from).to_vec());
    /// ```
    pub fn diagonal_elements(&self) -> Vec<(usize, Vec<Rational>)> {
        (0..self.dim())
            .filter_map(|h| {
                self.diagonal_eigenvalues(h)
                    .filter(|l| l.iter().any(|x| !x.is_zero()))
                    .map(|l| (h, l))
            })
            .collect()
    }

    fn diagonal_eigenvalues(&self, h: usize) -> Option<Vec<Rational>> {
        (0..self.dim())
            .map(|k| match self.bracket_basis(h, k) {
                [] => Some(Rational::ZERO),
                [(l, c)] if *l == k => Some(c.clone()),
                _ => None,
            })
            .collect()
    }

    /// The eigenvalue vectors of the diagonal elements, as integers.
    pub(crate) fn diagonal_weights(&self) -> Vec<Vec<i64>> {
        diagonal_weights(self.dim(), |h| self.diagonal_eigenvalues(h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chevalley::{chevalley, SimplyLaced};
    use crate::families;

    /// Checks that `g` is a grading: every bracket is homogeneous of the summed weight.
    fn is_grading(alg: &Algebra, g: &Grading) -> bool {
        alg.nonzero_brackets().all(|(i, j, v)| {
            v.iter()
                .all(|(k, _)| g.weight_of([(i, 1), (j, 1)]).as_deref() == Some(g.weight(*k)))
        })
    }

    #[test]
    fn finest_gradings_of_the_families() {
        for alg in [
            families::gl(3),
            families::sl(3),
            families::so(4),
            families::se(3),
            families::heisenberg(2),
            families::upper_triangular(3),
            families::oscillator(),
        ] {
            assert!(is_grading(&alg, &alg.finest_grading()));
        }
        // gl(n): E_ij has weight ε_i − ε_j (E_ii weight 0), a lattice of rank n − 1.
        assert_eq!(families::gl(3).finest_grading().rank(), 2);
        assert_eq!(families::so(5).finest_grading().rank(), 0);
        // The root lattice of E8: rank 8, and the Cartan elements have weight 0.
        let e8 = chevalley(SimplyLaced::E(8)).unwrap();
        let g = e8.finest_grading();
        assert!(is_grading(&e8, &g));
        assert_eq!(g.rank(), 8);
        assert!((240..248).all(|k| g.weight(k).iter().all(|x| *x == 0)));
        let distinct: std::collections::BTreeSet<&Vec<i64>> = g.weights().iter().collect();
        assert_eq!(distinct.len(), 241);
        assert_eq!(e8.diagonal_elements().len(), 8);
        assert!(families::so(4).diagonal_elements().is_empty());
    }
}
