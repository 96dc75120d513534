//! The Jacobi identity of a bracket table, checked as `ad` being a homomorphism:
//! `[e_i, [e_j, e_k]] - [e_j, [e_i, e_k]] - [[e_i, e_j], e_k] = 0` for every `i < j < k`.
//!
//! For each pair `i < j` the three terms are expanded product by product straight from the
//! non-zero structure constants, into one accumulator indexed by `(k, m)`, so only the triples
//! that contribute are visited and no candidate `k` is tried in vain: the two terms
//! `[e_i, [e_j, e_k]]` and `[e_j, [e_i, e_k]]` run over the `e_l` found by intersecting two bit
//! sets (the elements that bracket non-trivially with `e_i`, and those that occur in some
//! `[e_j, e_k]`) and reach the `k` through the transposed table; the rows of the accumulator are
//! laid out in the order their `k` is first met, so a pair's work stays in a few cache lines. A table whose constants
//! are small (after clearing their common denominator, every sum of products provably fits a
//! machine word) is checked in `i64`; any other table in exact rationals. Very large algebras,
//! where an `n × n` accumulator would not pay, go through the column-by-column loop instead;
//! the two give the same failures (tested).

use std::borrow::Cow;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::algebra::{format_sparse, JacobiFailure};
use crate::linalg::SparseVec;
use crate::table::{Table, TOO_MANY};
use crate::{Polynomial, Rational};

/// The largest dimension checked pair by pair (the accumulator has `n²` entries).
const PAIR_LIMIT: usize = 2048;

/// Every triple `i < j < k` on which the identity fails, ordered by `(i, j, k)`, within a budget
/// of `limit` word operations (each product of structure constants costs the square of one plus
/// the words its factors take, 1 for machine-word constants); past it, the work spent.
pub(crate) fn failures(
    names: &[String],
    table: &Table,
    limit: u64,
) -> Result<Vec<JacobiFailure>, u64> {
    let n = names.len();
    if n > PAIR_LIMIT {
        return by_column(names, table, limit);
    }
    let report = |raw: Vec<Raw<Rational>>| {
        raw.into_iter()
            .map(|(t, res)| failure(names, t, &res))
            .collect()
    };
    if let Some((flat, d)) = Flat::integers(table) {
        // The table was scaled by d, the defect (quadratic) by d².
        let unscale = Rational::new(1, d).expect("d > 0");
        let unscale = &unscale * &unscale;
        let raw = by_pair(&flat, limit)?;
        return Ok(report(
            raw.into_iter()
                .map(|(t, res)| {
                    let res = res
                        .into_iter()
                        .map(|(m, v)| (m, &Rational::integer(v) * &unscale))
                        .collect();
                    (t, res)
                })
                .collect(),
        ));
    }
    Ok(report(by_pair(&Flat::rationals(table), limit)?))
}

/// The triples `i < j < k` on which the identity fails, each with its residual
/// `[[e_i, e_j], e_k] + [[e_j, e_k], e_i] + [[e_k, e_i], e_j]` (the coefficients Laurent
/// polynomials in the parameters), ordered by `(i, j, k)`: the identity checked identically in the
/// parameters. Past `limit` word operations, the work spent.
pub(crate) fn polynomial_failures(
    n: usize,
    table: &[Vec<(usize, Polynomial)>],
    limit: u64,
) -> Result<Vec<Raw<Polynomial>>, u64> {
    by_pair(
        &Flat::new(n, table.iter().map(Vec::as_slice), None, Clone::clone),
        limit,
    )
}

/// A failing triple and its residual.
pub(crate) type Raw<T> = ([usize; 3], Vec<(usize, T)>);

/// The arithmetic the pair loop needs of a structure constant.
trait Coef: Clone + Default + Send + Sync {
    fn is_zero(&self) -> bool;
    /// `self += a b`.
    fn add_mul(&mut self, a: &Self, b: &Self);
    /// `self -= a b`.
    fn sub_mul(&mut self, a: &Self, b: &Self);
    /// The budget's price of the product `a b`.
    fn cost(a: &Self, b: &Self) -> u64;
    /// `-self`.
    fn negated(&self) -> Self;
}

impl Coef for i64 {
    fn is_zero(&self) -> bool {
        *self == 0
    }
    // No overflow: `Flat::integers` admits a table only when every accumulated sum is bounded
    // by `3 n B²` < 2⁶³.
    fn add_mul(&mut self, a: &i64, b: &i64) {
        *self += a * b;
    }
    fn sub_mul(&mut self, a: &i64, b: &i64) {
        *self -= a * b;
    }
    fn cost(_: &i64, _: &i64) -> u64 {
        1
    }
    fn negated(&self) -> i64 {
        -self
    }
}

impl Coef for Rational {
    fn is_zero(&self) -> bool {
        Rational::is_zero(self)
    }
    fn add_mul(&mut self, a: &Rational, b: &Rational) {
        Rational::add_mul(self, a, b);
    }
    fn sub_mul(&mut self, a: &Rational, b: &Rational) {
        Rational::add_mul(self, &-a, b);
    }
    fn cost(a: &Rational, b: &Rational) -> u64 {
        let w = 1 + a.words() + b.words();
        w * w
    }
    fn negated(&self) -> Rational {
        -self
    }
}

impl Coef for Polynomial {
    fn is_zero(&self) -> bool {
        Polynomial::is_zero(self)
    }
    fn add_mul(&mut self, a: &Polynomial, b: &Polynomial) {
        self.add_product(a, b);
    }
    fn sub_mul(&mut self, a: &Polynomial, b: &Polynomial) {
        self.add_product(&-a, b);
    }
    // One product of terms per pair of terms, each priced as a product of rationals.
    fn cost(a: &Polynomial, b: &Polynomial) -> u64 {
        let words = |p: &Polynomial| p.terms().map(|(_, c)| c.words()).max().unwrap_or(0);
        let w = 1 + words(a) + words(b);
        (a.len() * b.len()) as u64 * w * w
    }
    fn negated(&self) -> Polynomial {
        -self
    }
}

/// The table flattened (its offsets those of the [`Table`] where it is one): the bracket
/// `[e_a, e_b]` is `entries[offsets[a n + b]..offsets[a n + b + 1]]`,
/// and `nbrs[a]` lists, increasing, the `b` with `[e_a, e_b] ≠ 0`. For the pair loop, two bit
/// sets per element (`words` words each): `nb` holds the `b` with `[e_a, e_b] ≠ 0`, `img` the `l`
/// that occur in some `[e_a, e_k]` with `k > a` (the pair loop only looks above its pair); and
/// the transposed table: `[e_a, e_k]` has `e_l` in it for exactly the `(k, at)` of `transposed[t_offsets[a n + l]..t_offsets[a n + l + 1]]`, `k`
/// decreasing, the constant at `entries[at]`.
struct Flat<'a, T> {
    n: usize,
    offsets: Cow<'a, [u32]>,
    entries: Vec<(u32, T)>,
    nbrs: Vec<Vec<u32>>,
    words: usize,
    nb: Vec<u64>,
    img: Vec<u64>,
    t_offsets: Vec<u32>,
    transposed: Vec<(u32, u32)>,
}

impl<'a, T> Flat<'a, T> {
    /// The `n²` cells in the order of `a n + b`, with their offsets where the table has them.
    fn new<'c, C: 'c>(
        n: usize,
        cells: impl Iterator<Item = &'c [(usize, C)]>,
        offsets: Option<&'a [u32]>,
        mut value: impl FnMut(&C) -> T,
    ) -> Flat<'a, T> {
        let words = n.div_ceil(64);
        let mut own = Vec::new();
        if offsets.is_none() {
            own.reserve(n * n + 1);
            own.push(0);
        }
        let mut entries = Vec::with_capacity(offsets.map_or(0, |o| o[n * n] as usize));
        let mut nbrs: Vec<Vec<u32>> = vec![Vec::new(); n];
        let mut nb = vec![0u64; n * words];
        let mut img = vec![0u64; n * words];
        // First the count of each `(a, l)`, then the end of its run in `transposed`, then,
        // filled downwards, its start.
        let mut t_offsets = vec![0u32; n * n + 1];
        for (at, cell) in cells.enumerate() {
            if !cell.is_empty() {
                let (a, b) = (at / n, at % n);
                nbrs[a].push(b as u32);
                nb[a * words + b / 64] |= 1 << (b % 64);
                for (l, c) in cell {
                    if b > a {
                        img[a * words + l / 64] |= 1 << (l % 64);
                    }
                    t_offsets[a * n + l] += 1;
                    entries.push((*l as u32, value(c)));
                }
            }
            if offsets.is_none() {
                own.push(u32::try_from(entries.len()).expect(TOO_MANY));
            }
        }
        let offsets = offsets.map_or(Cow::Owned(own), Cow::Borrowed);
        for at in 1..t_offsets.len() {
            t_offsets[at] += t_offsets[at - 1];
        }
        // Filled downwards with `k` increasing: each run ends up with `k` decreasing.
        let mut transposed = vec![(0u32, 0u32); entries.len()];
        for (a, ks) in nbrs.iter().enumerate() {
            for &k in ks {
                let k = k as usize;
                for at in offsets[a * n + k] as usize..offsets[a * n + k + 1] as usize {
                    let slot = &mut t_offsets[a * n + entries[at].0 as usize];
                    *slot -= 1;
                    transposed[*slot as usize] = (k as u32, at as u32);
                }
            }
        }
        Flat {
            n,
            offsets,
            entries,
            nbrs,
            words,
            nb,
            img,
            t_offsets,
            transposed,
        }
    }

    fn cell(&self, a: usize, b: usize) -> &[(u32, T)] {
        let at = a * self.n + b;
        &self.entries[self.offsets[at] as usize..self.offsets[at + 1] as usize]
    }

    /// The neighbours `k > j` of `a`.
    fn above(&self, a: usize, j: usize) -> &[u32] {
        let v = &self.nbrs[a];
        &v[v.partition_point(|&k| k as usize <= j)..]
    }

    /// The `(k, at)` with `e_l` in `[e_a, e_k]` (the constant at `entries[at]`), `k` decreasing.
    fn containing(&self, a: usize, l: usize) -> &[(u32, u32)] {
        let at = a * self.n + l;
        &self.transposed[self.t_offsets[at] as usize..self.t_offsets[at + 1] as usize]
    }

    /// The `l` that occur in some `[e_b, e_k]` with `k > b`, as a bit set.
    fn img(&self, b: usize) -> &[u64] {
        &self.img[b * self.words..(b + 1) * self.words]
    }

    /// Calls `f(l)` for every `l` with `[e_a, e_l] ≠ 0` in the bit set `ib`.
    fn meet(&self, a: usize, ib: &[u64], f: impl FnMut(usize)) {
        let w = self.words;
        let na = &self.nb[a * w..a * w + w];
        for_each_bit(na.iter().zip(ib).map(|(p, q)| p & q), f);
    }
}

impl<'a> Flat<'a, Rational> {
    fn rationals(table: &'a Table) -> Flat<'a, Rational> {
        Flat::new(
            table.dim(),
            table.cells(),
            Some(table.offsets()),
            Clone::clone,
        )
    }
}

impl<'a> Flat<'a, i64> {
    /// The table times the common denominator `d` of its constants, when every sum the check
    /// forms stays below 2⁶³: each accumulated entry is a sum of at most `3 n` products of two
    /// scaled constants, so `3 n B² < 2⁶³` for the largest scaled magnitude `B` suffices.
    fn integers(table: &'a Table) -> Option<(Flat<'a, i64>, i64)> {
        let n = table.dim();
        let fits = |bound: u128| {
            bound
                .checked_mul(bound)
                .and_then(|b| b.checked_mul(3 * n.max(1) as u128))
                .is_some_and(|w| w < i64::MAX as u128)
        };
        // Integer constants, the common case: one pass over the table.
        let (mut integral, mut bound) = (true, 0u64);
        let flat = Flat::new(n, table.cells(), Some(table.offsets()), |c| {
            match c.small_parts() {
                Some((p, 1)) => {
                    bound = bound.max(p.unsigned_abs());
                    p
                }
                _ => {
                    integral = false;
                    0
                }
            }
        });
        if integral {
            return fits(bound as u128).then_some((flat, 1));
        }
        let d = crate::rational::common_denominator(table.entries().iter().map(|(_, c)| c))?;
        let mut bound: u128 = 0;
        for (_, c) in table.entries() {
            let (p, q) = c.small_parts()?;
            let scaled = (p as i128) * (d / q) as i128;
            bound = bound.max(scaled.unsigned_abs());
        }
        if !fits(bound) {
            return None;
        }
        let flat = Flat::new(n, table.cells(), Some(table.offsets()), |c| {
            let (p, q) = c.small_parts().expect("checked above");
            if q == d {
                p
            } else {
                p * (d / q)
            }
        });
        Some((flat, d))
    }
}

/// Calls `f(l)` for every bit `l` set in the words.
fn for_each_bit(words: impl IntoIterator<Item = u64>, mut f: impl FnMut(usize)) {
    for (x, mut bits) in words.into_iter().enumerate() {
        while bits != 0 {
            f(x * 64 + bits.trailing_zeros() as usize);
            bits &= bits - 1;
        }
    }
}

/// The smallest dimension whose check is shared among threads (below it, starting them costs
/// more than the check).
const THREADS_FROM: usize = 96;

/// The pair-by-pair loop: the failing triples with their residuals, ordered by `(i, j, k)`.
/// The pairs are dealt to the available cores by their first index (`i` modulo the number of
/// threads), each thread with its own accumulator and one shared count of the work.
fn by_pair<T: Coef>(t: &Flat<'_, T>, limit: u64) -> Result<Vec<Raw<T>>, u64> {
    let threads = if t.n < THREADS_FROM {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |p| p.get().min(8))
    };
    let work = AtomicU64::new(0);
    if threads == 1 {
        return by_pair_part(t, limit, &work, 0, 1);
    }
    let parts: Vec<Result<Vec<Raw<T>>, u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|first| {
                let work = &work;
                s.spawn(move || by_pair_part(t, limit, work, first, threads))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a Jacobi thread does not panic"))
            .collect()
    });
    let mut fails = Vec::new();
    for p in parts {
        fails.extend(p?);
    }
    fails.sort_by_key(|(t, _)| *t);
    Ok(fails)
}

/// [`by_pair`] on the pairs whose first index is `first` modulo `step`; `work` is the count
/// shared by every part, and past `limit` each part stops with it.
fn by_pair_part<T: Coef>(
    t: &Flat<'_, T>,
    limit: u64,
    shared: &AtomicU64,
    first: usize,
    step: usize,
) -> Result<Vec<Raw<T>>, u64> {
    let n = t.n;
    let mut work: u64;
    // The rows of the pair's accumulator, in the order their `k` was first met: `acc[r n + m]`
    // for the `k = rows[r]` with `slot[k] = r`; so the rows in use stay together in the cache.
    // It grows to the most rows a pair needs.
    let mut acc: Vec<T> = Vec::new();
    let mut slot: Vec<u32> = vec![u32::MAX; n];
    let mut rows: Vec<u32> = Vec::new();
    let mut touched: Vec<u32> = Vec::new();
    let mut fails = Vec::new();
    let mut found: Vec<(u32, T)> = Vec::new();
    let mut live: Vec<u64> = Vec::new();
    let mut by_max: Vec<(u32, u32)> = Vec::new();
    // `acc[slot(k) n + m] += a b`, remembering where.
    macro_rules! add {
        ($k:expr, $m:expr, $op:path, $a:expr, $b:expr) => {{
            let k = $k;
            let mut r = slot[k];
            if r == u32::MAX {
                r = rows.len() as u32;
                slot[k] = r;
                rows.push(k as u32);
                if acc.len() < rows.len() * n {
                    acc.resize(rows.len() * n, T::default());
                }
            }
            let at = r as usize * n + $m as usize;
            // Every entry written is remembered (taking it below leaves a zero, so a repeat
            // is skipped): no test on the accumulator before the product.
            touched.push(at as u32);
            work = work.saturating_add(T::cost($a, $b));
            $op(&mut acc[at], $a, $b);
        }};
    }
    for i in (first..n).step_by(step) {
        // The work of every part as of the start of this row of pairs; this row's own work is
        // added to it at the end of the row.
        let base = shared.load(Ordering::Relaxed);
        work = 0;
        // The `l` occurring in some `[e_i, e_k]` with `k > j`, as `j` grows: `img(i)` less the
        // first `below` of `by_max[i]`.
        live.clear();
        live.extend_from_slice(t.img(i));
        // The `(k, l)` with `k` the largest index such that `e_l` occurs in `[e_i, e_k]`, for
        // the `l` of `img(i)`, by increasing `k`.
        by_max.clear();
        for_each_bit(t.img(i).iter().copied(), |l| {
            let (k, _) = t.containing(i, l)[0];
            by_max.push((k, l as u32));
        });
        by_max.sort_unstable();
        let mut below = 0;
        for j in i + 1..n {
            if t.nbrs[i].is_empty() && t.nbrs[j].is_empty() {
                continue;
            }
            // The `l` of `[e_i, e_k]` for some `k > j`.
            while let Some(&(k, l)) = by_max.get(below) {
                if k as usize > j {
                    break;
                }
                live[l as usize / 64] &= !(1 << (l % 64));
                below += 1;
            }
            // [e_i, [e_j, e_k]] and - [e_j, [e_i, e_k]]: through the `e_l` that occur in
            // `[e_j, e_k]` (in `[e_i, e_k]`) for some k > j, and bracket non-trivially with `e_i`
            // (with `e_j`).
            macro_rules! through {
                ($x:expr, $y:expr, $bits:expr, $op:path) => {{
                    let (x, y) = ($x, $y);
                    t.meet(x, $bits, |l| {
                        let ks = t.containing(y, l);
                        // Decreasing `k`: nothing above `j` unless the first is.
                        if ks.first().is_none_or(|&(k, _)| k as usize <= j) {
                            return;
                        }
                        let xl = t.cell(x, l);
                        for &(k, at) in ks {
                            if k as usize <= j {
                                break;
                            }
                            let a = &t.entries[at as usize].1;
                            for (m, b) in xl {
                                add!(k as usize, *m, $op, a, b);
                            }
                        }
                    });
                    if base.saturating_add(work) > limit {
                        return Err(shared
                            .fetch_add(work, Ordering::Relaxed)
                            .saturating_add(work));
                    }
                }};
            }
            through!(i, j, t.img(j), T::add_mul);
            through!(j, i, &live, T::sub_mul);
            // - [[e_i, e_j], e_k]
            for (l, a) in t.cell(i, j) {
                let l = *l as usize;
                for &k in t.above(l, j) {
                    let k = k as usize;
                    for (m, b) in t.cell(l, k) {
                        add!(k, *m, T::sub_mul, a, b);
                    }
                }
                if base.saturating_add(work) > limit {
                    return Err(shared
                        .fetch_add(work, Ordering::Relaxed)
                        .saturating_add(work));
                }
            }

            for &at in &touched {
                let v = std::mem::take(&mut acc[at as usize]);
                if !v.is_zero() {
                    let (r, m) = (at as usize / n, at as usize % n);
                    found.push(((rows[r] as usize * n + m) as u32, v));
                }
            }
            touched.clear();
            for k in rows.drain(..) {
                slot[k as usize] = u32::MAX;
            }
            if found.is_empty() {
                continue;
            }
            found.sort_by_key(|(at, _)| *at);
            let mut rest = &found[..];
            while let Some((first, _)) = rest.first() {
                let k = *first as usize / n;
                let len = rest.partition_point(|(at, _)| *at as usize / n == k);
                // [[a,b],c] + [[b,c],a] + [[c,a],b] = -(the homomorphism defect).
                let res = rest[..len]
                    .iter()
                    .map(|(at, v)| (*at as usize % n, v.negated()))
                    .collect();
                fails.push(([i, j, k], res));
                rest = &rest[len..];
            }
            found.clear();
        }
        shared.fetch_add(work, Ordering::Relaxed);
    }
    Ok(fails)
}

fn failure(names: &[String], [i, j, k]: [usize; 3], res: &[(usize, Rational)]) -> JacobiFailure {
    JacobiFailure {
        triple: [names[i].clone(), names[j].clone(), names[k].clone()],
        residual: format_sparse(res, names),
    }
}

/// A structure constant of the flat table with the index of its basis element.
type Entry = (u32, Rational);

/// The column-by-column loop: for each pair, the candidates `k > j` (neighbours of `i`, of `j`
/// and of the support of `[e_i, e_j]`) one at a time, with an accumulator of `n` entries.
fn by_column(names: &[String], table: &Table, limit: u64) -> Result<Vec<JacobiFailure>, u64> {
    let n = names.len();
    let t = Flat::rationals(table);
    let mut work = 0u64;
    let mut fails = Vec::new();
    let mut pair_fails: Vec<(usize, JacobiFailure)> = Vec::new();
    let mut acc = vec![Rational::ZERO; n];
    let mut touched: Vec<usize> = Vec::new();
    let mut mark = vec![usize::MAX; n];
    let mut cand: Vec<usize> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let ij = t.cell(i, j);
            if t.nbrs[i].is_empty() && t.nbrs[j].is_empty() {
                continue;
            }
            cand.clear();
            let stamp = i * n + j;
            let mut push = |k: usize, cand: &mut Vec<usize>| {
                if mark[k] != stamp {
                    mark[k] = stamp;
                    cand.push(k);
                }
            };
            for &k in t.above(i, j).iter().chain(t.above(j, j)) {
                push(k as usize, &mut cand);
            }
            for (l, _) in ij {
                for &k in t.above(*l as usize, j) {
                    push(k as usize, &mut cand);
                }
            }
            for &k in &cand {
                let terms: [(&[Entry], usize, bool); 2] =
                    [(t.cell(j, k), i, false), (t.cell(i, k), j, true)];
                for (outer, a_of, negate) in terms {
                    for (l, a) in outer {
                        let a = if negate { -a } else { a.clone() };
                        for (m, b) in t.cell(a_of, *l as usize) {
                            let m = *m as usize;
                            if acc[m].is_zero() {
                                touched.push(m);
                            }
                            work = work.saturating_add(Rational::cost(&a, b));
                            acc[m].add_mul(&a, b);
                        }
                    }
                }
                for (l, a) in ij {
                    let na = -a;
                    for (m, b) in t.cell(*l as usize, k) {
                        let m = *m as usize;
                        if acc[m].is_zero() {
                            touched.push(m);
                        }
                        work = work.saturating_add(Rational::cost(&na, b));
                        acc[m].add_mul(&na, b);
                    }
                }
                if work > limit {
                    return Err(work);
                }
                touched.sort_unstable();
                touched.dedup();
                let res: SparseVec = touched
                    .drain(..)
                    .filter_map(|m| {
                        let v = std::mem::take(&mut acc[m]);
                        (!v.is_zero()).then(|| (m, -v))
                    })
                    .collect();
                if !res.is_empty() {
                    pair_fails.push((k, failure(names, [i, j, k], &res)));
                }
            }
            pair_fails.sort_by_key(|(k, _)| *k);
            fails.extend(pair_fails.drain(..).map(|(_, f)| f));
        }
    }
    Ok(fails)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Upper;

    /// A deterministic stream of small numbers.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self, below: u64) -> u64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 33) % below
        }
    }

    /// An antisymmetric table with `fill` of its pairs non-zero, constants from `pick`.
    fn random_table(
        rng: &mut Lcg,
        n: usize,
        fill: u64,
        pick: &dyn Fn(&mut Lcg) -> Rational,
    ) -> Table {
        let mut table = Upper::new(n);
        for i in 0..n {
            for j in i + 1..n {
                if rng.next(100) >= fill {
                    continue;
                }
                let mut v: SparseVec = Vec::new();
                for k in 0..n {
                    if rng.next(3) == 0 {
                        let c = pick(rng);
                        if !c.is_zero() {
                            v.push((k, c));
                        }
                    }
                }
                table.set(i, j, v);
            }
        }
        table.into_table()
    }

    fn rational_raw(table: &Table) -> Vec<Raw<Rational>> {
        by_pair(&Flat::rationals(table), u64::MAX).unwrap()
    }

    fn names(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("e{i}")).collect()
    }

    #[test]
    fn every_path_finds_the_same_failures() {
        let mut rng = Lcg(7);
        let small = |r: &mut Lcg| Rational::integer(r.next(5) as i64 - 2);
        let fractions =
            |r: &mut Lcg| Rational::new(r.next(7) as i64 - 3, 1 + r.next(4) as i64).unwrap();
        let huge = |r: &mut Lcg| {
            &Rational::integer(i64::MAX - r.next(3) as i64) * &Rational::new(1, 3).unwrap()
        };
        let picks: [&dyn Fn(&mut Lcg) -> Rational; 3] = [&small, &fractions, &huge];
        for (p, pick) in picks.iter().enumerate() {
            for n in [1, 2, 3, 5, 8] {
                for fill in [10, 40, 100] {
                    let table = random_table(&mut rng, n, fill, *pick);
                    let names = names(n);
                    let column = by_column(&names, &table, u64::MAX).unwrap();
                    let pair = failures(&names, &table, u64::MAX).unwrap();
                    assert_eq!(pair, column, "constants {p}, n = {n}, fill {fill}");
                    let rational: Vec<JacobiFailure> = by_pair(&Flat::rationals(&table), u64::MAX)
                        .unwrap()
                        .into_iter()
                        .map(|(t, res)| failure(&names, t, &res))
                        .collect();
                    assert_eq!(rational, column, "constants {p}, n = {n}, fill {fill}");
                    // As constant polynomials: the same triples and residuals.
                    let poly_table: Vec<Vec<(usize, Polynomial)>> = table
                        .cells()
                        .map(|c| {
                            c.iter()
                                .map(|(k, x)| (*k, Polynomial::constant(x.clone())))
                                .collect()
                        })
                        .collect();
                    let poly = polynomial_failures(n, &poly_table, u64::MAX).unwrap();
                    assert_eq!(poly.len(), column.len());
                    for ((t, res), f) in poly.iter().zip(&rational_raw(&table)) {
                        assert_eq!(t, &f.0);
                        let consts: Vec<(usize, Rational)> = res
                            .iter()
                            .map(|(m, p)| (*m, p.coefficient(&crate::Monomial::one())))
                            .collect();
                        assert_eq!(consts, f.1);
                    }
                    let empty = table.entries().is_empty();
                    assert_eq!(Flat::integers(&table).is_some(), p < 2 || empty);
                }
            }
        }
    }

    /// Above [`THREADS_FROM`] the pairs are shared among threads: the same failures, in the same
    /// order, as the column loop finds alone.
    #[test]
    fn the_threads_find_the_same_failures() {
        let mut rng = Lcg(11);
        let n = THREADS_FROM + 8;
        let small = |r: &mut Lcg| Rational::integer(r.next(5) as i64 - 2);
        let fractions =
            |r: &mut Lcg| Rational::new(r.next(7) as i64 - 3, 1 + r.next(4) as i64).unwrap();
        let picks: [&dyn Fn(&mut Lcg) -> Rational; 2] = [&small, &fractions];
        for pick in picks {
            let table = random_table(&mut rng, n, 3, pick);
            let names = names(n);
            let column = by_column(&names, &table, u64::MAX).unwrap();
            assert!(!column.is_empty());
            assert_eq!(failures(&names, &table, u64::MAX).unwrap(), column);
            assert!(failures(&names, &table, 10).is_err());
        }
    }

    #[test]
    fn a_known_failure_is_found_with_its_residual() {
        // [a, b] = c, [b, c] = a, [a, c] = a: [[a,b],c] + [[b,c],a] + [[c,a],b] = 0 + 0 - c.
        let mut table = Upper::new(3);
        table.set(0, 1, vec![(2, Rational::ONE)]);
        table.set(1, 2, vec![(0, Rational::ONE)]);
        table.set(0, 2, vec![(0, Rational::ONE)]);
        let table = table.into_table();
        let f = failures(&names(3), &table, u64::MAX).unwrap();
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].triple, ["e0", "e1", "e2"].map(String::from));
        assert_eq!(f[0].residual, "-e2");
        assert_eq!(f, by_column(&names(3), &table, u64::MAX).unwrap());
    }

    #[test]
    fn the_budget_stops_the_check() {
        let mut rng = Lcg(3);
        let table = random_table(&mut rng, 8, 100, &|r: &mut Lcg| {
            Rational::integer(r.next(5) as i64 - 2)
        });
        assert!(failures(&names(8), &table, 10).is_err());
        assert!(by_column(&names(8), &table, 10).is_err());
    }
}
