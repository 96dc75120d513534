//! Structure theory of an [`Algebra`]: the Killing form, the centre, the derived algebra, the lower
//! central and derived series, nilpotency, solvability, semisimplicity, and direct sums.
//!
//! Subspaces are returned as bases in reduced row-echelon form (sparse coordinate vectors in the
//! algebra's basis), which makes them canonical: equal subspaces have equal bases.

use crate::algebra::{check_names, AlgebraError, AlgebraErrors};
use crate::linalg::{Echelon, Matrix, SparseVec};
use crate::table::Table;
use crate::{Algebra, Rational};

impl Algebra {
    /// The Killing form `K(e_i, e_j) = tr(ad_{e_i} ad_{e_j}) = Σ_{k,l} c_ik^l c_jl^k`.
    ///
    /// Computed from the non-zero structure constants alone: each `c_ik^l` meets the `c_jl^k`
    /// through an index of the table by (second element, result), so the work is the number of
    /// non-zero products, not `dim⁴`. Constants with a common denominator `d` whose scaled
    /// magnitudes keep every sum below 2⁶³ are summed as machine integers (exactly: the bound is
    /// checked first), others as rationals.
    pub fn killing_form(&self) -> Matrix {
        let n = self.dim();
        let table = self.table();
        let offsets = table.offsets();
        if let Some((d, entries)) = integer_cells(table).or_else(|| scaled_cells(table)) {
            let sums = killing_sums(n, offsets, &entries, 0i64, |s, a, b| *s += a * b);
            let data = if d == 1 {
                sums.into_iter().map(Rational::integer).collect()
            } else {
                let d2 = d * d;
                sums.into_iter()
                    .map(|s| Rational::new(s, d2).expect("a non-zero denominator"))
                    .collect()
            };
            return Matrix::from_data(n, n, data);
        }
        let entries: Vec<(u32, Rational)> = table
            .entries()
            .iter()
            .map(|(k, c)| (*k as u32, c.clone()))
            .collect();
        let sums = killing_sums(n, offsets, &entries, Rational::ZERO, |s, a, b| {
            s.add_mul(a, b)
        });
        Matrix::from_data(n, n, sums)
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
                        i,
                        j,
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

/// When every constant is an integer of magnitude `B` with `n² B² < 2⁶³` (see
/// [`scaled_cells`]), the table's entries as `(1, entries)`.
fn integer_cells(table: &Table) -> Option<(i64, Vec<(u32, i64)>)> {
    let mut entries = Vec::with_capacity(table.entries().len());
    let mut bound: u64 = 0;
    for (k, c) in table.entries() {
        let (p, 1) = c.small_parts()? else {
            return None;
        };
        bound = bound.max(p.unsigned_abs());
        entries.push((*k as u32, p));
    }
    let n = table.dim();
    let fits = (bound as u128)
        .checked_mul(bound as u128)
        .and_then(|b| b.checked_mul((n * n).max(1) as u128))
        .is_some_and(|w| w < i64::MAX as u128);
    fits.then_some((1, entries))
}

/// The constants scaled by their common denominator `d`, as `(d, entries)` in the flattened
/// table's order, when every Killing-form sum stays in an `i64`: an entry sums at most `n²`
/// products of two scaled constants, so `n² B² < 2⁶³` for the largest scaled magnitude `B`, and
/// `d² < 2⁶³`, suffice.
fn scaled_cells(table: &Table) -> Option<(i64, Vec<(u32, i64)>)> {
    let d = crate::rational::common_denominator(table.entries().iter().map(|(_, c)| c))?;
    d.checked_mul(d)?;
    let mut bound: u128 = 0;
    let mut entries = Vec::new();
    for (k, v) in table.entries() {
        let (p, q) = v.small_parts().expect("checked above");
        let s = if q == d { p } else { p.checked_mul(d / q)? };
        bound = bound.max(s.unsigned_abs() as u128);
        entries.push((*k as u32, s));
    }
    let n = table.dim();
    let worst = bound
        .checked_mul(bound)?
        .checked_mul((n * n).max(1) as u128)?;
    (worst < i64::MAX as u128).then_some((d, entries))
}

/// `K_ij = Σ_k Σ_{l ∈ [e_i, e_k]} c_ik^l c_jl^k` from the cells
/// `entries[offsets[i n + k]..offsets[i n + k + 1]]` (the `(l, c_ik^l)`): the `(j, c_jl^k)` are
/// found by an index of the cells by `(l, k)`, laid out in increasing `j`.
fn killing_sums<T: Clone>(
    n: usize,
    offsets: &[u32],
    entries: &[(u32, T)],
    zero: T,
    add_mul: impl Fn(&mut T, &T, &T),
) -> Vec<T> {
    let cell = |at: usize| &entries[offsets[at] as usize..offsets[at + 1] as usize];
    let mut start = vec![0u32; n * n + 1];
    for at in 0..n * n {
        let l = at % n;
        for (k, _) in cell(at) {
            start[l * n + *k as usize + 1] += 1;
        }
    }
    for at in 1..start.len() {
        start[at] += start[at - 1];
    }
    let mut fill = start.clone();
    let mut index: Vec<(u32, T)> = vec![(0, zero.clone()); entries.len()];
    for at in 0..n * n {
        let (j, l) = (at / n, at % n);
        for (k, c) in cell(at) {
            let slot = &mut fill[l * n + *k as usize];
            index[*slot as usize] = (j as u32, c.clone());
            *slot += 1;
        }
    }
    // Every j, though the form is symmetric: the lists are short (in a root basis, one `j` or
    // the Cartan elements), and skipping to `j ≥ i` by a search cost more than the products.
    let mut acc = vec![zero; n * n];
    for i in 0..n {
        let row = &mut acc[i * n..i * n + n];
        for k in 0..n {
            for (l, a) in cell(i * n + k) {
                let at = *l as usize * n + k;
                for (j, b) in &index[start[at] as usize..start[at + 1] as usize] {
                    add_mul(&mut row[*j as usize], a, b);
                }
            }
        }
    }
    acc
}
