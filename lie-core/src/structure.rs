//! Structure theory of an [`Algebra`]: the Killing form, the centre, the derived algebra, the lower
//! central and derived series, nilpotency, solvability, semisimplicity, and direct sums.
//!
//! Subspaces are returned as bases in reduced row-echelon form (sparse coordinate vectors in the
//! algebra's basis), which makes them canonical: equal subspaces have equal bases.

use crate::algebra::{check_names, AlgebraError, AlgebraErrors};
use crate::linalg::{Echelon, Matrix, SparseVec};
use crate::{Algebra, Rational};

impl Algebra {
    /// The Killing form `K(e_i, e_j) = tr(ad_{e_i} ad_{e_j})`.
    pub fn killing_form(&self) -> Matrix {
        let n = self.dim();
        let mut k = Matrix::zeros(n, n);
        for i in 0..n {
            for j in i..n {
                let mut s = Rational::ZERO;
                // tr(ad_i ad_j) = Σ_k Σ_l c_il^k c_jk^l
                for kk in 0..n {
                    for (l, a) in self.bracket_basis(j, kk) {
                        let b = self.structure_constant(i, *l, kk);
                        if !b.is_zero() {
                            s.add_mul(a, &b);
                        }
                    }
                }
                k.set(i, j, s.clone());
                k.set(j, i, s);
            }
        }
        k
    }

    /// The centre `{ x : [x, y] = 0 for all y }`, as a basis in reduced echelon form.
    pub fn center(&self) -> Vec<SparseVec> {
        let n = self.dim();
        // Unknown x (n coordinates); equations: Σ_i x_i c_ij^k = 0 for every (j, k).
        let mut rows: Vec<Vec<(usize, Rational)>> = vec![Vec::new(); n * n];
        for i in 0..n {
            for j in 0..n {
                for (k, c) in self.bracket_basis(i, j) {
                    rows[j * n + k].push((i, c.clone()));
                }
            }
        }
        let mut e = Echelon::new(n);
        for r in rows {
            if !r.is_empty() {
                e.insert(r);
            }
        }
        e.kernel()
    }

    /// The span of `[x, y]` for `x` in `a` and `y` in `b` (bases given as sparse vectors), as a
    /// basis in reduced echelon form.
    pub fn bracket_of_subspaces(&self, a: &[SparseVec], b: &[SparseVec]) -> Vec<SparseVec> {
        let mut e = Echelon::new(self.dim());
        for x in a {
            for y in b {
                let v = self.bracket_sparse(x, y);
                if !v.is_empty() {
                    e.insert(v);
                }
            }
        }
        e.rref()
    }

    /// The whole algebra as a subspace (the standard basis).
    pub fn full_subspace(&self) -> Vec<SparseVec> {
        (0..self.dim()).map(|i| vec![(i, Rational::ONE)]).collect()
    }

    /// The derived algebra `[g, g]`.
    pub fn derived_algebra(&self) -> Vec<SparseVec> {
        let mut e = Echelon::new(self.dim());
        for (_, _, v) in self.nonzero_brackets() {
            e.insert(v.to_vec());
        }
        e.rref()
    }

    /// The series `s₀ = g, s_{k+1} = next(s_k)` up to the first term equal to its successor (or
    /// zero).
    fn series(&self, next: impl Fn(&[SparseVec]) -> Vec<SparseVec>) -> Vec<Vec<SparseVec>> {
        let mut series = vec![self.full_subspace()];
        loop {
            let last = series.last().expect("non-empty");
            let n = next(last);
            if n.len() == last.len() {
                return series;
            }
            let done = n.is_empty();
            series.push(n);
            if done {
                return series;
            }
        }
    }

    /// The lower central series `g = g¹ ⊇ g² = [g, g¹] ⊇ …`, up to and including the first term
    /// equal to its successor (the series stabilises there).
    pub fn lower_central_series(&self) -> Vec<Vec<SparseVec>> {
        let g = self.full_subspace();
        self.series(|last| self.bracket_of_subspaces(&g, last))
    }

    /// The derived series `g = g⁽⁰⁾ ⊇ g⁽¹⁾ = [g⁽⁰⁾, g⁽⁰⁾] ⊇ …`, up to the first term equal to its
    /// successor.
    pub fn derived_series(&self) -> Vec<Vec<SparseVec>> {
        self.series(|last| self.bracket_of_subspaces(last, last))
    }

    /// True when every bracket vanishes.
    pub fn is_abelian(&self) -> bool {
        self.nonzero_brackets().next().is_none()
    }

    /// True when the lower central series reaches zero.
    pub fn is_nilpotent(&self) -> bool {
        self.lower_central_series()
            .last()
            .is_some_and(|s| s.is_empty())
    }

    /// True when the derived series reaches zero.
    pub fn is_solvable(&self) -> bool {
        self.derived_series().last().is_some_and(|s| s.is_empty())
    }

    /// True when the Killing form is non-degenerate (Cartan's criterion). The zero algebra counts
    /// as semisimple.
    pub fn is_semisimple(&self) -> bool {
        self.killing_form().rank() == self.dim()
    }

    /// The direct sum `self ⊕ other`: the bases side by side, brackets between the summands zero.
    /// The names of the two bases must be distinct.
    pub fn direct_sum(&self, other: &Algebra) -> Result<Algebra, AlgebraErrors> {
        let names: Vec<String> = self.names().iter().chain(other.names()).cloned().collect();
        let errs = check_names(&names);
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        let off = self.dim();
        let brackets = self
            .nonzero_brackets()
            .map(|(i, j, v)| (i, j, v.to_vec()))
            .chain(other.nonzero_brackets().map(|(i, j, v)| {
                (
                    i + off,
                    j + off,
                    v.iter().map(|(k, c)| (k + off, c.clone())).collect(),
                )
            }))
            .collect::<Vec<_>>();
        Ok(Algebra::from_brackets_unchecked(names, brackets))
    }

    /// The semidirect product `g ⋉_ρ V` with a representation `ρ(e_i) = rep[i]` on `V` (basis
    /// `names`): `[x, y]` as in g, `[x, v] = ρ(x) v`, `[v, w] = 0`. The matrices must have the
    /// size of `names` and form a representation, `ρ([e_i, e_j]) = [ρ(e_i), ρ(e_j)]`; the error
    /// names the first pair where they do not.
    pub fn semidirect_product<S: Into<String>>(
        &self,
        rep: &[Matrix],
        names: impl IntoIterator<Item = S>,
    ) -> Result<Algebra, AlgebraErrors> {
        let module: Vec<String> = names.into_iter().map(Into::into).collect();
        let (n, m) = (self.dim(), module.len());
        if rep.len() != n || rep.iter().any(|r| r.nrows() != m || r.ncols() != m) {
            return Err(AlgebraError::Shape {
                what: "the representation matrices".to_string(),
                expected: m,
                found: rep.first().map_or(0, Matrix::nrows),
            }
            .into());
        }
        for i in 0..n {
            for j in i + 1..n {
                let mut lhs = Matrix::zeros(m, m);
                for (k, c) in self.bracket_basis(i, j) {
                    for r in 0..m {
                        for q in 0..m {
                            let mut v = lhs.get(r, q).clone();
                            v.add_mul(c, rep[*k].get(r, q));
                            lhs.set(r, q, v);
                        }
                    }
                }
                let ab = rep[i].mul(&rep[j]).expect("square");
                let ba = rep[j].mul(&rep[i]).expect("square");
                let comm: Vec<Rational> = ab
                    .as_slice()
                    .iter()
                    .zip(ba.as_slice())
                    .map(|(x, y)| x - y)
                    .collect();
                if lhs.as_slice() != comm.as_slice() {
                    return Err(AlgebraError::NotARepresentation {
                        a: self.names()[i].clone(),
                        b: self.names()[j].clone(),
                    }
                    .into());
                }
            }
        }
        let names: Vec<String> = self.names().iter().cloned().chain(module).collect();
        let errs = check_names(&names);
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        let mut brackets: Vec<(usize, usize, SparseVec)> = self
            .nonzero_brackets()
            .map(|(i, j, v)| (i, j, v.to_vec()))
            .collect();
        for (i, r) in rep.iter().enumerate() {
            for q in 0..m {
                // [e_i, v_q] = Σ_r ρ(e_i)_{rq} v_r
                let v: SparseVec = (0..m)
                    .filter(|r2| !r.get(*r2, q).is_zero())
                    .map(|r2| (n + r2, r.get(r2, q).clone()))
                    .collect();
                if !v.is_empty() {
                    brackets.push((i, n + q, v));
                }
            }
        }
        Algebra::from_brackets(names, brackets)
    }

    /// The abelian algebra with the given basis names.
    pub fn abelian<S: Into<String>>(
        names: impl IntoIterator<Item = S>,
    ) -> Result<Algebra, AlgebraErrors> {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        Algebra::from_brackets(names, Vec::new())
    }

    /// The same algebra in a new basis `f_a = Σ_i p_ai e_i` (row `a` of `p` holds the coordinates
    /// of the new element `f_a`); `p` must be invertible.
    pub fn change_basis<S: Into<String>>(
        &self,
        names: impl IntoIterator<Item = S>,
        p: &Matrix,
    ) -> Result<Algebra, AlgebraErrors> {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        let n = self.dim();
        if p.nrows() != n || p.ncols() != n || names.len() != n {
            return Err(AlgebraError::Shape {
                what: "the change of basis".to_string(),
                expected: n,
                found: p.nrows().max(names.len()),
            }
            .into());
        }
        let Some(inv) = p.inverse() else {
            return Err(AlgebraError::LinearlyDependent {
                name: "the new basis".to_string(),
            }
            .into());
        };
        let rows: Vec<SparseVec> = (0..n)
            .map(|a| crate::linalg::sparse_from_dense(p.row(a)))
            .collect();
        let mut brackets = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                let v = self.bracket_sparse(&rows[a], &rows[b]);
                // Coordinates in the new basis: x = Σ_a y_a f_a, so y = x P^{-1}.
                let mut y = vec![Rational::ZERO; n];
                for (i, c) in &v {
                    for (cc, yy) in y.iter_mut().enumerate() {
                        let m = inv.get(*i, cc);
                        if !m.is_zero() {
                            yy.add_mul(c, m);
                        }
                    }
                }
                brackets.push((a, b, crate::linalg::sparse_from_dense(&y)));
            }
        }
        Algebra::from_brackets(names, brackets)
    }
}
