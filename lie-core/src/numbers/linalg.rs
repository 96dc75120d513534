//! Exact linear algebra over ℚ: sparse vectors, an incremental row-echelon form, kernels, and
//! dense matrices.
//!
//! Everything here is exact. The echelon form is the workhorse of the crate: subspaces (centres,
//! derived algebras, series), kernels (cocycles, Casimirs) and coordinates (closure of a matrix
//! span) are all computed by inserting sparse rows into an [`Echelon`].

use std::fmt;

use crate::Rational;

/// A sparse vector: `(index, value)` pairs sorted by index, with no zero values.
pub type SparseVec = Vec<(usize, Rational)>;

/// `a + f * b` for sparse vectors.
pub fn axpy(a: &[(usize, Rational)], f: &Rational, b: &[(usize, Rational)]) -> SparseVec {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        if j == b.len() || (i < a.len() && a[i].0 < b[j].0) {
            out.push(a[i].clone());
            i += 1;
        } else if i == a.len() || b[j].0 < a[i].0 {
            out.push((b[j].0, f * &b[j].1));
            j += 1;
        } else {
            let mut v = a[i].1.clone();
            v.add_mul(f, &b[j].1);
            if !v.is_zero() {
                out.push((a[i].0, v));
            }
            i += 1;
            j += 1;
        }
    }
    out
}

/// `f * a` for a sparse vector.
pub fn scale(a: &[(usize, Rational)], f: &Rational) -> SparseVec {
    if f.is_zero() {
        return Vec::new();
    }
    a.iter().map(|(i, v)| (*i, v * f)).collect()
}

/// The sparse form of a dense vector.
pub fn sparse_from_dense(v: &[Rational]) -> SparseVec {
    v.iter()
        .enumerate()
        .filter(|(_, x)| !x.is_zero())
        .map(|(i, x)| (i, x.clone()))
        .collect()
}

/// The dense form of a sparse vector of length `n`.
pub fn dense_from_sparse(v: &[(usize, Rational)], n: usize) -> Vec<Rational> {
    let mut out = vec![Rational::ZERO; n];
    for (i, x) in v {
        out[*i] = x.clone();
    }
    out
}

/// The coefficients a sparse vector may carry: rationals, and polynomials in parameters
/// ([`crate::Polynomial`]).
pub trait Coefficient: Clone + PartialEq {
    /// Whether this is zero.
    fn is_zero(&self) -> bool;
    /// `self += other`.
    fn add_assign_ref(&mut self, other: &Self);
    /// `-self`.
    fn negated(&self) -> Self;
}

impl Coefficient for Rational {
    fn is_zero(&self) -> bool {
        Rational::is_zero(self)
    }
    fn add_assign_ref(&mut self, other: &Self) {
        *self += other;
    }
    fn negated(&self) -> Self {
        -self
    }
}

/// Sums duplicate indices of an unsorted list of entries and drops zeros.
pub fn canonicalize(v: Vec<(usize, Rational)>) -> SparseVec {
    canonical_terms(v)
}

/// [`canonicalize`] for any [`Coefficient`]: the entries sorted by index, duplicate indices
/// summed, zeros dropped.
pub fn canonical_terms<C: Coefficient>(mut v: Vec<(usize, C)>) -> Vec<(usize, C)> {
    // Already canonical, as most given vectors are: kept as it is.
    if v.windows(2).all(|w| w[0].0 < w[1].0) && v.iter().all(|e| !e.1.is_zero()) {
        return v;
    }
    v.sort_by_key(|e| e.0);
    let mut out: Vec<(usize, C)> = Vec::with_capacity(v.len());
    for (i, x) in v {
        match out.last_mut() {
            Some((j, y)) if *j == i => y.add_assign_ref(&x),
            _ => out.push((i, x)),
        }
        if out.last().is_some_and(|e| e.1.is_zero()) {
            out.pop();
        }
    }
    out
}

/// `-v`, entry by entry.
pub fn negated_terms<C: Coefficient>(v: &[(usize, C)]) -> Vec<(usize, C)> {
    v.iter().map(|(k, c)| (*k, c.negated())).collect()
}

/// An incremental row-echelon form over ℚ.
///
/// Rows are inserted one at a time; each stored row has a leading entry 1 in a column no other row
/// leads in. With tracking on, every stored row also carries its expression as a combination of the
/// inserted vectors, so that a vector in the span can be written in terms of them.
#[derive(Clone, Debug)]
pub struct Echelon {
    ncols: usize,
    rows: Vec<SparseVec>,
    tags: Vec<SparseVec>,
    pivot_row: Vec<Option<usize>>,
    tracking: bool,
    inserted: usize,
    /// Word operations spent so far, and the most allowed ([`Echelon::with_work_limit`]).
    work: std::cell::Cell<u64>,
    limit: u64,
}

/// The word operations one row operation `v − f·row` costs: per entry of the row, the square of
/// the words the factors take (schoolbook multiplication and the gcd of the result).
fn row_op_cost(f: &Rational, row: &[(usize, Rational)]) -> u64 {
    let fw = 1 + f.words();
    row.iter()
        .map(|(_, x)| {
            let w = fw + x.words();
            w.saturating_mul(w)
        })
        .fold(0u64, u64::saturating_add)
}

impl Echelon {
    /// An empty echelon form for vectors of length `ncols`.
    pub fn new(ncols: usize) -> Echelon {
        Echelon {
            ncols,
            rows: Vec::new(),
            tags: Vec::new(),
            pivot_row: vec![None; ncols],
            tracking: false,
            inserted: 0,
            work: std::cell::Cell::new(0),
            limit: u64::MAX,
        }
    }

    /// The same form with a budget of `limit` word operations: past it, every further reduction
    /// stops at once and [`Echelon::exhausted`] is true, so that the caller refuses instead of
    /// computing without bound (long coefficients make each operation cost their length squared).
    /// Results read after exhaustion are meaningless.
    pub fn with_work_limit(mut self, limit: u64) -> Echelon {
        self.limit = limit;
        self
    }

    /// The word operations spent so far.
    pub fn work(&self) -> u64 {
        self.work.get()
    }

    /// True when the budget of [`Echelon::with_work_limit`] is spent.
    pub fn exhausted(&self) -> bool {
        self.work.get() > self.limit
    }

    /// An empty echelon form that records each row as a combination of the inserted vectors.
    pub fn with_tracking(ncols: usize) -> Echelon {
        Echelon {
            tracking: true,
            ..Echelon::new(ncols)
        }
    }

    /// The length of the vectors.
    pub fn ncols(&self) -> usize {
        self.ncols
    }

    /// The dimension of the span of the inserted vectors.
    pub fn rank(&self) -> usize {
        self.rows.len()
    }

    /// The pivot columns, in increasing order.
    pub fn pivots(&self) -> Vec<usize> {
        (0..self.ncols)
            .filter(|c| self.pivot_row[*c].is_some())
            .collect()
    }

    /// Reduces `v` against the stored rows. With `full`, every pivot column is cleared; otherwise
    /// reduction stops at the first entry whose column has no pivot. Returns the remainder and, with
    /// tracking, the combination of inserted vectors that was subtracted.
    fn reduce_impl(&self, mut v: SparseVec, full: bool) -> (SparseVec, SparseVec) {
        let mut comb: SparseVec = Vec::new();
        let mut i = 0;
        while i < v.len() {
            let c = v[i].0;
            if let Some(r) = self.pivot_row[c] {
                let f = v[i].1.clone();
                if self.limit != u64::MAX {
                    let spent = self
                        .work
                        .get()
                        .saturating_add(row_op_cost(&f, &self.rows[r]));
                    self.work.set(spent);
                    if spent > self.limit {
                        break;
                    }
                }
                v = axpy(&v, &-&f, &self.rows[r]);
                if self.tracking {
                    comb = axpy(&comb, &f, &self.tags[r]);
                }
            } else if full {
                i += 1;
            } else {
                break;
            }
        }
        (v, comb)
    }

    /// The remainder of `v` after clearing every pivot column: zero exactly when `v` is in the span.
    /// The remainder is the canonical representative of `v` modulo the span.
    pub fn reduce(&self, v: &[(usize, Rational)]) -> SparseVec {
        self.reduce_impl(v.to_vec(), true).0
    }

    /// True when `v` lies in the span.
    pub fn contains(&self, v: &[(usize, Rational)]) -> bool {
        self.reduce_impl(v.to_vec(), false).0.is_empty()
    }

    /// Writes `v` as a combination of the inserted vectors (requires tracking), or `None` when `v`
    /// is not in the span. The combination is sparse, indexed by insertion order.
    pub fn coordinates(&self, v: &[(usize, Rational)]) -> Option<SparseVec> {
        assert!(
            self.tracking,
            "coordinates need an Echelon built with tracking"
        );
        let (rem, comb) = self.reduce_impl(v.to_vec(), false);
        rem.is_empty().then_some(comb)
    }

    /// Inserts `v`; returns true when it was independent of the rows already there.
    pub fn insert(&mut self, v: SparseVec) -> bool {
        let id = self.inserted;
        self.inserted += 1;
        let (rem, comb) = self.reduce_impl(v, false);
        if rem.is_empty() || self.exhausted() {
            return false;
        }
        let lead = rem[0].1.recip().expect("sparse vectors hold no zeros");
        let row = scale(&rem, &lead);
        if self.tracking {
            // row = lead * (v - comb) in terms of the inserted vectors.
            let tag = axpy(&[(id, Rational::ONE)], &Rational::from(-1), &comb);
            self.tags.push(scale(&tag, &lead));
        }
        self.pivot_row[row[0].0] = Some(self.rows.len());
        self.rows.push(row);
        true
    }

    /// The reduced row-echelon form: one row per pivot, in increasing pivot order, with zeros in
    /// every other pivot column.
    pub fn rref(&self) -> Vec<SparseVec> {
        let mut order: Vec<usize> = (0..self.rows.len()).collect();
        order.sort_by_key(|r| self.rows[*r].first().map(|e| e.0));
        let mut done = self.clone();
        done.tracking = false;
        // Reading off the reduced form is not charged: it costs no more than building the form.
        done.limit = u64::MAX;
        for &r in order.iter().rev() {
            let row = done.rows[r].clone();
            let head = row[0].clone();
            let (tail, _) = done.reduce_impl(row[1..].to_vec(), true);
            let mut full = vec![head];
            full.extend(tail);
            done.rows[r] = full;
        }
        order.into_iter().map(|r| done.rows[r].clone()).collect()
    }

    /// A basis of the kernel { x : row · x = 0 for every row }, one vector per free column, in
    /// increasing order of the free column (where each basis vector has its entry 1).
    pub fn kernel(&self) -> Vec<SparseVec> {
        let rref = self.rref();
        let mut basis: Vec<Option<SparseVec>> = (0..self.ncols)
            .map(|c| {
                if self.pivot_row[c].is_some() {
                    None
                } else {
                    Some(Vec::new())
                }
            })
            .collect();
        for row in &rref {
            let p = row[0].0;
            for (c, a) in &row[1..] {
                if let Some(v) = basis[*c].as_mut() {
                    v.push((p, -a));
                }
            }
        }
        basis
            .into_iter()
            .enumerate()
            .filter_map(|(c, v)| {
                v.map(|mut v| {
                    v.push((c, Rational::ONE));
                    v.sort_by_key(|e| e.0);
                    v
                })
            })
            .collect()
    }

    /// The stored rows (each with leading entry 1), in insertion order.
    pub fn rows(&self) -> &[SparseVec] {
        &self.rows
    }
}

/// The prime `2⁶¹ − 1` that [`rank_mod_prime`] works modulo.
pub const RANK_PRIME: u64 = (1 << 61) - 1;

fn mul_mod(a: u64, b: u64) -> u64 {
    // 2⁶¹ ≡ 1: fold the high bits of the product onto the low ones (a, b < p, so one fold and one
    // subtraction reduce it).
    let x = u128::from(a) * u128::from(b);
    let r = (x as u64 & RANK_PRIME) + (x >> 61) as u64;
    if r >= RANK_PRIME {
        r - RANK_PRIME
    } else {
        r
    }
}

fn sub_mod(a: u64, b: u64) -> u64 {
    if a >= b {
        a - b
    } else {
        a + RANK_PRIME - b
    }
}

fn pow_mod(mut a: u64, mut e: u64) -> u64 {
    let mut r = 1;
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(r, a);
        }
        a = mul_mod(a, a);
        e >>= 1;
    }
    r
}

/// A rational modulo [`RANK_PRIME`], or `None` when the prime divides its denominator.
fn rational_mod_prime(x: &Rational) -> Option<u64> {
    use num_traits::{Signed, ToPrimitive};
    if let Some((n, d)) = x.small_parts() {
        let m = |v: i64| {
            let r = v.unsigned_abs() % RANK_PRIME;
            if v < 0 && r != 0 {
                RANK_PRIME - r
            } else {
                r
            }
        };
        let d = m(d);
        if d == 0 {
            return None;
        }
        let n = m(n);
        return Some(if d == 1 {
            n
        } else {
            mul_mod(n, pow_mod(d, RANK_PRIME - 2))
        });
    }
    let r = x.to_big_rational();
    let p = num_bigint::BigInt::from(RANK_PRIME);
    let m = |v: &num_bigint::BigInt| -> u64 {
        let mut v = v % &p;
        if v.is_negative() {
            v += &p;
        }
        v.to_u64().expect("reduced modulo a 61-bit prime")
    };
    let d = m(r.denom());
    if d == 0 {
        return None;
    }
    Some(mul_mod(m(r.numer()), pow_mod(d, RANK_PRIME - 2)))
}

/// The rank of a matrix of rationals modulo the prime [`RANK_PRIME`] (dense elimination in machine
/// words), or `None` when the prime divides a denominator. It never exceeds the rank over ℚ (a
/// minor that is non-zero modulo p is non-zero), and equals it unless p divides every non-zero
/// maximal minor.
pub fn rank_mod_prime(rows: &[Vec<Rational>]) -> Option<usize> {
    let mut m: Vec<Vec<u64>> = rows
        .iter()
        .map(|r| r.iter().map(rational_mod_prime).collect())
        .collect::<Option<_>>()?;
    let ncols = m.first().map_or(0, Vec::len);
    let mut rank = 0;
    for c in 0..ncols {
        let Some(p) = (rank..m.len()).find(|&r| m[r][c] != 0) else {
            continue;
        };
        m.swap(rank, p);
        let inv = pow_mod(m[rank][c], RANK_PRIME - 2);
        let pivot: Vec<u64> = m[rank].iter().map(|x| mul_mod(*x, inv)).collect();
        for row in m.iter_mut().skip(rank + 1) {
            let f = row[c];
            if f == 0 {
                continue;
            }
            for (x, y) in row.iter_mut().zip(&pivot).skip(c) {
                *x = sub_mod(*x, mul_mod(f, *y));
            }
        }
        m[rank] = pivot;
        rank += 1;
    }
    Some(rank)
}

/// A basis of the kernel `{ x : row · x = 0 for every row }` of sparse rows of length `ncols`:
/// exactly the basis of [`Echelon::kernel`] (one vector per free column, entry 1 there, 0 at the
/// other free columns), found modulo [`RANK_PRIME`] and proved over ℚ.
///
/// The reduced row-echelon form is computed in machine words modulo p, its kernel basis lifted to
/// rationals (rational reconstruction), and every lifted vector checked against every row in
/// exact arithmetic. The check makes the answer exact: the lifted vectors lie in the kernel over ℚ
/// and are independent, and there are as many as the kernel modulo p has, which is at least the
/// kernel over ℚ (a rank never grows modulo p); so they span it, and a basis of the kernel with
/// the entry 1 at each of its free columns and 0 at the others is unique. Where a step fails
/// (the prime divides a denominator, an entry does not lift, a lifted vector misses a row — the
/// prime was unlucky — or the form grows past a budget), the kernel is computed exactly instead.
pub(crate) fn kernel_of_rows(ncols: usize, rows: &[SparseVec]) -> Vec<SparseVec> {
    if let Some(k) = modular_kernel(ncols, rows) {
        return k;
    }
    let mut e = Echelon::new(ncols);
    for r in rows {
        if e.rank() == ncols {
            break;
        }
        e.insert(r.clone());
    }
    e.kernel()
}

/// The most entries the modular row-echelon form may hold before the exact path takes over.
const MODULAR_ENTRIES: usize = 1 << 24;

fn modular_kernel(ncols: usize, rows: &[SparseVec]) -> Option<Vec<SparseVec>> {
    // The pivot rows of the reduced form: `pivots[c]` is the row (sorted, leading entry 1 at c,
    // no entry in another pivot column) whose pivot is column c.
    let mut pivots: Vec<Option<Vec<(u32, u64)>>> = vec![None; ncols];
    let mut pivot_cols: Vec<usize> = Vec::new();
    let mut dense = vec![0u64; ncols];
    let mut touched: Vec<usize> = Vec::new();
    let mut stored = 0usize;
    for row in rows {
        if pivot_cols.len() == ncols {
            break;
        }
        touched.clear();
        for (c, x) in row {
            let v = rational_mod_prime(x)?;
            if v != 0 {
                if dense[*c] == 0 {
                    touched.push(*c);
                }
                dense[*c] = (dense[*c] + v) % RANK_PRIME;
            }
        }
        // Clear the pivot columns; a pivot row adds entries only in free columns.
        let mut at = 0;
        while at < touched.len() {
            let c = touched[at];
            at += 1;
            let f = dense[c];
            if f == 0 {
                continue;
            }
            if let Some(p) = &pivots[c] {
                for &(k, y) in p {
                    let k = k as usize;
                    if dense[k] == 0 && k != c {
                        touched.push(k);
                    }
                    dense[k] = sub_mod(dense[k], mul_mod(f, y));
                }
            }
        }
        touched.sort_unstable();
        touched.dedup();
        let mut rem: Vec<(u32, u64)> = Vec::new();
        for &c in &touched {
            let v = std::mem::take(&mut dense[c]);
            if v != 0 {
                rem.push((c as u32, v));
            }
        }
        let Some(&(lead, lv)) = rem.first() else {
            continue;
        };
        let inv = pow_mod(lv, RANK_PRIME - 2);
        for e in &mut rem {
            e.1 = mul_mod(e.1, inv);
        }
        // Clear the new pivot column from the rows already there.
        for &pc in &pivot_cols {
            let p = pivots[pc].as_mut().expect("a pivot column has its row");
            let Ok(i) = p.binary_search_by_key(&lead, |e| e.0) else {
                continue;
            };
            let f = p[i].1;
            let mut merged = Vec::with_capacity(p.len() + rem.len());
            let (mut a, mut b) = (0, 0);
            while a < p.len() || b < rem.len() {
                let take_a = b == rem.len() || (a < p.len() && p[a].0 < rem[b].0);
                let take_b = a == p.len() || (b < rem.len() && rem[b].0 < p[a].0);
                if take_a {
                    merged.push(p[a]);
                    a += 1;
                } else if take_b {
                    merged.push((rem[b].0, sub_mod(0, mul_mod(f, rem[b].1))));
                    b += 1;
                } else {
                    let v = sub_mod(p[a].1, mul_mod(f, rem[b].1));
                    if v != 0 {
                        merged.push((p[a].0, v));
                    }
                    a += 1;
                    b += 1;
                }
            }
            stored = stored + merged.len() - p.len();
            *p = merged;
        }
        stored += rem.len();
        if stored > MODULAR_ENTRIES {
            return None;
        }
        pivots[lead as usize] = Some(rem);
        pivot_cols.push(lead as usize);
    }
    // The kernel: for each free column f, 1 at f and minus its entry in each pivot row.
    let mut basis: Vec<Option<Vec<(usize, Rational)>>> = (0..ncols)
        .map(|c| pivots[c].is_none().then(Vec::new))
        .collect();
    pivot_cols.sort_unstable();
    for &pc in &pivot_cols {
        for &(c, a) in &pivots[pc].as_ref().expect("a pivot row")[1..] {
            let v = basis[c as usize].as_mut().expect("a free column");
            v.push((pc, lift(sub_mod(0, a))?));
        }
    }
    let kernel: Vec<SparseVec> = basis
        .into_iter()
        .enumerate()
        .filter_map(|(c, v)| {
            v.map(|mut v| {
                v.push((c, Rational::ONE));
                v
            })
        })
        .collect();
    // The proof over ℚ: every row times every vector, through the vectors' entries by column;
    // in integers (each row and each vector times the common denominator of its entries) while
    // they fit, in rationals otherwise.
    if let Some(ok) = integer_check(ncols, rows, &kernel) {
        return ok.then_some(kernel);
    }
    let mut by_col: Vec<Vec<(usize, &Rational)>> = vec![Vec::new(); ncols];
    for (f, v) in kernel.iter().enumerate() {
        for (c, a) in v {
            by_col[*c].push((f, a));
        }
    }
    let mut sums = vec![Rational::ZERO; kernel.len()];
    let mut hit: Vec<usize> = Vec::new();
    for row in rows {
        for (c, a) in row {
            for (f, x) in &by_col[*c] {
                if sums[*f].is_zero() {
                    hit.push(*f);
                }
                sums[*f].add_mul(a, x);
            }
        }
        for f in hit.drain(..) {
            if !std::mem::take(&mut sums[f]).is_zero() {
                return None;
            }
        }
    }
    Some(kernel)
}

/// A sparse vector times the common denominator of its entries, when everything fits in `i64`.
fn scaled_to_integers(v: &[(usize, Rational)]) -> Option<Vec<(usize, i64)>> {
    let d = crate::rational::common_denominator(v.iter().map(|(_, x)| x))?;
    v.iter()
        .map(|(c, x)| {
            let (p, q) = x.small_parts()?;
            Some((*c, p.checked_mul(d / q)?))
        })
        .collect()
}

/// Whether every row times every kernel vector vanishes, computed in `i128` on the rows and
/// vectors scaled to integers (a zero product is unchanged by the positive scales); `None` when a
/// scale or a sum does not fit.
fn integer_check(ncols: usize, rows: &[SparseVec], kernel: &[SparseVec]) -> Option<bool> {
    let mut by_col: Vec<Vec<(usize, i64)>> = vec![Vec::new(); ncols];
    for (f, v) in kernel.iter().enumerate() {
        for (c, a) in scaled_to_integers(v)? {
            by_col[c].push((f, a));
        }
    }
    let mut sums = vec![0i128; kernel.len()];
    let mut hit: Vec<usize> = Vec::new();
    for row in rows {
        for (c, a) in scaled_to_integers(row)? {
            for &(f, x) in &by_col[c] {
                if sums[f] == 0 {
                    hit.push(f);
                }
                sums[f] = sums[f].checked_add(i128::from(a) * i128::from(x))?;
            }
        }
        for f in hit.drain(..) {
            if std::mem::take(&mut sums[f]) != 0 {
                return Some(false);
            }
        }
    }
    Some(true)
}

/// The rational `a/b` with `|a|, b < 2³⁰` congruent to `x` modulo [`RANK_PRIME`], when there is
/// one (rational reconstruction: the extended Euclidean algorithm on `(p, x)` stopped at the first
/// remainder below the bound). Any such fraction is unique, since `2 · 2³⁰ · 2³⁰ < p`.
fn lift(x: u64) -> Option<Rational> {
    const BOUND: i128 = 1 << 30;
    let (mut r0, mut r1) = (i128::from(RANK_PRIME), i128::from(x));
    let (mut t0, mut t1) = (0i128, 1i128);
    while r1 >= BOUND {
        let q = r0 / r1;
        (r0, r1) = (r1, r0 - q * r1);
        (t0, t1) = (t1, t0 - q * t1);
    }
    if t1 == 0 || t1.abs() >= BOUND {
        return None;
    }
    let (num, den) = if t1 < 0 { (-r1, -t1) } else { (r1, t1) };
    Rational::new(num as i64, den as i64)
}

/// A dense matrix over ℚ, stored by rows.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<Rational>,
}

impl Matrix {
    /// The zero matrix of the given shape.
    pub fn zeros(rows: usize, cols: usize) -> Matrix {
        Matrix {
            rows,
            cols,
            data: vec![Rational::ZERO; rows * cols],
        }
    }

    /// A matrix from its entries by rows (`data.len() == rows * cols`).
    pub(crate) fn from_data(rows: usize, cols: usize, data: Vec<Rational>) -> Matrix {
        debug_assert_eq!(data.len(), rows * cols);
        Matrix { rows, cols, data }
    }

    /// The identity matrix.
    pub fn identity(n: usize) -> Matrix {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            m.data[i * n + i] = Rational::ONE;
        }
        m
    }

    /// A matrix from its rows; `None` when the rows have different lengths.
    pub fn from_rows(rows: Vec<Vec<Rational>>) -> Option<Matrix> {
        let r = rows.len();
        let c = rows.first().map_or(0, |x| x.len());
        if rows.iter().any(|x| x.len() != c) {
            return None;
        }
        Some(Matrix {
            rows: r,
            cols: c,
            data: rows.into_iter().flatten().collect(),
        })
    }

    /// The `n × n` matrix of `entries`: its `n` diagonal entries, or all `n²` row by row (as a
    /// mass matrix is given); `None` for any other count.
    pub fn square_from_entries(entries: &[Rational], n: usize) -> Option<Matrix> {
        if entries.len() == n * n {
            return Some(Matrix::from_data(n, n, entries.to_vec()));
        }
        if entries.len() != n {
            return None;
        }
        let mut m = Matrix::zeros(n, n);
        for (i, v) in entries.iter().enumerate() {
            m.data[i * n + i] = v.clone();
        }
        Some(m)
    }

    /// A matrix from integer rows (a convenience for tests and families).
    pub fn from_i64(rows: &[&[i64]]) -> Option<Matrix> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|x| Rational::from(*x)).collect())
                .collect(),
        )
    }

    /// The number of rows.
    pub fn nrows(&self) -> usize {
        self.rows
    }

    /// The number of columns.
    pub fn ncols(&self) -> usize {
        self.cols
    }

    /// The entry at row `i`, column `j`.
    pub fn get(&self, i: usize, j: usize) -> &Rational {
        &self.data[i * self.cols + j]
    }

    /// Sets the entry at row `i`, column `j`.
    pub fn set(&mut self, i: usize, j: usize, v: Rational) {
        self.data[i * self.cols + j] = v;
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[Rational] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// The entries row by row.
    pub fn as_slice(&self) -> &[Rational] {
        &self.data
    }

    /// The block-diagonal matrices of representations side by side: for each part (a list of
    /// square matrices of one size), each of its matrices placed in that part's diagonal block,
    /// zero elsewhere; the parts in order.
    pub fn block_diagonal(parts: &[Vec<Matrix>]) -> Vec<Matrix> {
        let size: usize = parts
            .iter()
            .map(|p| p.first().map_or(0, Matrix::nrows))
            .sum();
        let mut out = Vec::new();
        let mut off = 0;
        for p in parts {
            let m = p.first().map_or(0, Matrix::nrows);
            for x in p {
                let mut big = Matrix::zeros(size, size);
                for r in 0..m {
                    for c in 0..m {
                        big.set(off + r, off + c, x.get(r, c).clone());
                    }
                }
                out.push(big);
            }
            off += m;
        }
        out
    }

    /// The transpose.
    pub fn transpose(&self) -> Matrix {
        let mut t = Matrix::zeros(self.cols, self.rows);
        for i in 0..self.rows {
            for j in 0..self.cols {
                t.data[j * self.rows + i] = self.get(i, j).clone();
            }
        }
        t
    }

    /// The product `self * other`; `None` when the shapes do not match.
    pub fn mul(&self, other: &Matrix) -> Option<Matrix> {
        if self.cols != other.rows {
            return None;
        }
        let mut p = Matrix::zeros(self.rows, other.cols);
        for i in 0..self.rows {
            for k in 0..self.cols {
                let a = self.get(i, k);
                if a.is_zero() {
                    continue;
                }
                for j in 0..other.cols {
                    let b = other.get(k, j);
                    if !b.is_zero() {
                        p.data[i * other.cols + j].add_mul(a, b);
                    }
                }
            }
        }
        Some(p)
    }

    /// `self * v` for a column vector `v`; `None` when the length does not match.
    pub fn apply(&self, v: &[Rational]) -> Option<Vec<Rational>> {
        if v.len() != self.cols {
            return None;
        }
        Some(
            (0..self.rows)
                .map(|i| {
                    let mut s = Rational::ZERO;
                    for (a, b) in self.row(i).iter().zip(v) {
                        if !a.is_zero() && !b.is_zero() {
                            s.add_mul(a, b);
                        }
                    }
                    s
                })
                .collect(),
        )
    }

    /// The sum of the diagonal entries of a square matrix.
    pub fn trace(&self) -> Rational {
        (0..self.rows.min(self.cols))
            .map(|i| self.get(i, i).clone())
            .sum()
    }

    /// The rank.
    pub fn rank(&self) -> usize {
        let mut e = Echelon::new(self.cols);
        for i in 0..self.rows {
            e.insert(sparse_from_dense(self.row(i)));
        }
        e.rank()
    }

    /// The determinant of a square matrix (`None` when not square), by exact elimination.
    pub fn determinant(&self) -> Option<Rational> {
        if self.rows != self.cols {
            return None;
        }
        let n = self.rows;
        let mut a = self.data.clone();
        let mut det = Rational::ONE;
        for c in 0..n {
            let Some(p) = (c..n).find(|r| !a[r * n + c].is_zero()) else {
                return Some(Rational::ZERO);
            };
            if p != c {
                for j in 0..n {
                    a.swap(p * n + j, c * n + j);
                }
                det = -det;
            }
            let piv = a[c * n + c].clone();
            det *= &piv;
            let inv = piv.recip().expect("pivot is non-zero");
            for r in c + 1..n {
                let f = &a[r * n + c] * &inv;
                if f.is_zero() {
                    continue;
                }
                for j in c..n {
                    let t = &f * &a[c * n + j];
                    a[r * n + j] -= &t;
                }
            }
        }
        Some(det)
    }

    /// The inverse of a square matrix, or `None` when it is singular or not square.
    pub fn inverse(&self) -> Option<Matrix> {
        if self.rows != self.cols {
            return None;
        }
        let n = self.rows;
        let mut e = Echelon::with_tracking(n);
        for i in 0..n {
            if !e.insert(sparse_from_dense(self.row(i))) {
                return None;
            }
        }
        // Row i of the inverse's transpose... solve x A = e_j: coordinates of e_j in the rows of A.
        let mut inv = Matrix::zeros(n, n);
        for j in 0..n {
            let coords = e.coordinates(&[(j, Rational::ONE)])?;
            // e_j = Σ_i coords_i A_i, so (A^{-1})_{j,i} = coords_i.
            for (i, v) in coords {
                inv.set(j, i, v);
            }
        }
        Some(inv)
    }
}

impl fmt::Debug for Matrix {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[")?;
        for i in 0..self.rows {
            if i > 0 {
                write!(f, "; ")?;
            }
            let r: Vec<String> = self.row(i).iter().map(|x| x.to_string()).collect();
            write!(f, "{}", r.join(", "))?;
        }
        write!(f, "]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Rational {
        Rational::from(n)
    }

    #[test]
    fn kernel_of_a_small_system() {
        // x + y + z = 0, y - z = 0  → kernel spanned by (-2, 1, 1).
        let mut e = Echelon::new(3);
        e.insert(vec![(0, q(1)), (1, q(1)), (2, q(1))]);
        e.insert(vec![(1, q(1)), (2, q(-1))]);
        assert_eq!(e.rank(), 2);
        let k = e.kernel();
        assert_eq!(k, vec![vec![(0, q(-2)), (1, q(1)), (2, q(1))]]);
        assert!(!e.insert(vec![(0, q(1)), (1, q(2))]));
    }

    fn exact_kernel(ncols: usize, rows: &[SparseVec]) -> Vec<SparseVec> {
        let mut e = Echelon::new(ncols);
        for r in rows {
            e.insert(r.clone());
        }
        e.kernel()
    }

    /// The modular kernel is the exact one: on random sparse systems of every rank (rows built as
    /// combinations of a few random rows, so the kernel is large), with fractions, with entries
    /// that do not lift (2⁴⁰/3 in the kernel) and with a denominator the prime divides (both go
    /// the exact way), the same basis in the same order.
    #[test]
    fn the_modular_kernel_is_the_exact_kernel() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |below: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % below
        };
        for case in 0..200 {
            let ncols = 1 + next(12) as usize;
            let base: Vec<SparseVec> = (0..1 + next(6))
                .map(|_| {
                    let mut r = Vec::new();
                    for c in 0..ncols {
                        if next(3) == 0 {
                            let x = Rational::new(next(9) as i64 - 4, 1 + next(3) as i64);
                            r.push((c, x.unwrap()));
                        }
                    }
                    canonicalize(r)
                })
                .collect();
            let rows: Vec<SparseVec> = (0..next(10))
                .map(|_| {
                    let mut r = Vec::new();
                    for b in &base {
                        let f = Rational::from(next(5) as i64 - 2);
                        r.extend(b.iter().map(|(c, x)| (*c, x * &f)));
                    }
                    canonicalize(r)
                })
                .filter(|r| !r.is_empty())
                .collect();
            assert_eq!(
                kernel_of_rows(ncols, &rows),
                exact_kernel(ncols, &rows),
                "case {case}"
            );
            assert!(modular_kernel(ncols, &rows).is_some(), "case {case}");
        }
        // x·2⁴⁰ − 3y = 0: the kernel vector (3/2⁴⁰, 1) does not lift.
        let big = Rational::from(1i64 << 40);
        let rows = vec![vec![(0, big), (1, q(-3))]];
        assert!(modular_kernel(2, &rows).is_none());
        assert_eq!(kernel_of_rows(2, &rows), exact_kernel(2, &rows));
        // A denominator the prime divides.
        let rows = vec![vec![
            (0, q(1)),
            (1, Rational::new(1, RANK_PRIME as i64).unwrap()),
        ]];
        assert!(modular_kernel(2, &rows).is_none());
        assert_eq!(kernel_of_rows(2, &rows), exact_kernel(2, &rows));
    }

    #[test]
    fn coordinates_and_inverse() {
        let a = Matrix::from_i64(&[&[2, 1], &[1, 1]]).unwrap();
        let inv = a.inverse().unwrap();
        assert_eq!(a.mul(&inv).unwrap(), Matrix::identity(2));
        assert_eq!(a.determinant().unwrap(), q(1));
        let s = Matrix::from_i64(&[&[1, 2], &[2, 4]]).unwrap();
        assert!(s.inverse().is_none());
        assert_eq!(s.determinant().unwrap(), q(0));
        assert_eq!(s.rank(), 1);
    }

    /// The rank modulo the prime is the exact rank on matrices of every rank (products of random
    /// rational factors of chosen inner dimension), and a denominator the prime divides is seen.
    #[test]
    fn rank_modulo_the_prime_is_the_exact_rank() {
        let mut rng = crate::random::Lcg::with_increment(7, 1);
        let mut next = || {
            let state = rng.next();
            let a = ((state >> 33) % 11) as i64 - 5;
            let b = ((state >> 17) % 4) as i64 + 1;
            Rational::new(a, b).unwrap()
        };
        for (rows, cols, inner) in [(5, 5, 5), (6, 4, 2), (4, 7, 3), (8, 8, 1), (3, 3, 0)] {
            let a: Vec<Vec<Rational>> = (0..rows)
                .map(|_| (0..inner).map(|_| next()).collect())
                .collect();
            let b: Vec<Vec<Rational>> = (0..inner)
                .map(|_| (0..cols).map(|_| next()).collect())
                .collect();
            let m: Vec<Vec<Rational>> = (0..rows)
                .map(|i| {
                    (0..cols)
                        .map(|j| {
                            let mut s = Rational::ZERO;
                            for k in 0..inner {
                                s.add_mul(&a[i][k], &b[k][j]);
                            }
                            s
                        })
                        .collect()
                })
                .collect();
            let mut e = Echelon::new(cols);
            for r in &m {
                e.insert(sparse_from_dense(r));
            }
            assert_eq!(
                rank_mod_prime(&m),
                Some(e.rank()),
                "{rows}×{cols}, inner {inner}"
            );
        }
        let p = Rational::new(1, RANK_PRIME as i64).unwrap();
        assert_eq!(rank_mod_prime(&[vec![p]]), None);
    }
}
