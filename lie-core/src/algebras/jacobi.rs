//! The Jacobi identity of a bracket table, checked as `ad` being a homomorphism:
//! `[e_i, [e_j, e_k]] - [e_j, [e_i, e_k]] - [[e_i, e_j], e_k] = 0` for every `i < j < k`.
//!
//! First, where it pays, by generators: the elements whose `ad` is a derivation form a
//! subalgebra, so the identity holds once `ad_s` is a derivation for each `s` of a set that
//! generates the algebra (a root basis: its simple root vectors, 16 of E8's 248 elements), a check
//! of `|S| n` rows instead of `n² / 2` pairs (see [`by_generators`]). It can only prove the
//! identity: when a defect is not zero, the pair loop below finds and reports every failing
//! triple, as it does for every table where no small generating set is found.
//!
//! For each pair `i < j` the three terms are expanded product by product straight from the
//! non-zero structure constants, into one accumulator indexed by `(k, m)`, so only the triples
//! that contribute are visited and no candidate `k` is tried in vain: the two terms
//! `[e_i, [e_j, e_k]]` and `[e_j, [e_i, e_k]]` run over the `e_l` found by intersecting two bit
//! sets (the elements that bracket non-trivially with `e_i`, and those that occur in some
//! `[e_j, e_k]`) and reach the `k` through the transposed table. The accumulator holds, for each
//! `k`, the first `m` its products reach and their sum, in two arrays of `n` entries that stay
//! in the cache; in a graded basis the three terms of a triple land on one `m` (the element of
//! the weight `w_i + w_j + w_k`), and the products at another `m` are set aside and summed when
//! the pair is done. A table whose constants
//! are small (after clearing their common denominator, every sum of products provably fits a
//! machine word) is checked in `i64` (its constants kept in 32 bits); any other table in exact
//! rationals. In the integer check, the triples holding an element that acts diagonally on the
//! basis (a Cartan element of a root basis, a central element) are checked as that element's
//! `ad` being a derivation, one condition per structure constant, and left out of the pair loop
//! (see [`diagonal`]). Very large algebras,
//! where an `n × n` accumulator would not pay, go through the column-by-column loop instead;
//! the two give the same failures (tested).

use std::borrow::Cow;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};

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
    // What the check by generators spent, when it does not prove the identity, is taken from
    // the pair loop's budget.
    let rest = |spent: u64| limit.saturating_sub(spent);
    let spent_too = |spent: u64| move |work: u64| work.saturating_add(spent);
    if let Some((mut flat, d)) = Flat::integers(table) {
        let Err(spent) = by_generators(&mut flat, limit) else {
            return Ok(Vec::new());
        };
        // The table was scaled by d, the defect (quadratic) by d².
        let unscale = Rational::new(1, d).expect("d > 0");
        let unscale = &unscale * &unscale;
        let raw = by_pair(&mut flat, rest(spent)).map_err(spent_too(spent))?;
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
    let mut flat = Flat::rationals(table);
    let Err(spent) = by_generators(&mut flat, limit) else {
        return Ok(Vec::new());
    };
    Ok(report(
        by_pair(&mut flat, rest(spent)).map_err(spent_too(spent))?,
    ))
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
        &mut Flat::new(n, table.iter().map(Vec::as_slice), None, Clone::clone),
        limit,
    )
}

/// A failing triple and its residual.
pub(crate) type Raw<T> = ([usize; 3], Vec<(usize, T)>);

/// The arithmetic the pair loop needs of a structure constant, and of the sums it forms.
trait Coef: Clone + Default + Send + Sync {
    /// A sum of products.
    type Sum: Clone + Default + Send + Sync;
    fn is_zero(sum: &Self::Sum) -> bool;
    /// `sum += a b`.
    fn add_mul(sum: &mut Self::Sum, a: &Self, b: &Self);
    /// `sum -= a b`.
    fn sub_mul(sum: &mut Self::Sum, a: &Self, b: &Self);
    /// The budget's price of the product `a b`.
    fn cost(a: &Self, b: &Self) -> u64;
    /// `-sum`.
    fn negated(sum: &Self::Sum) -> Self::Sum;
    /// `sum += x`.
    fn add(sum: &mut Self::Sum, x: Self::Sum);
}

/// Integer constants are kept in 32 bits and summed in 64: `Flat::integers` admits a table only
/// when every sum is bounded by `3 n B²` < 2⁶³, so `B` < 2³¹.
impl Coef for i32 {
    type Sum = i64;
    fn is_zero(sum: &i64) -> bool {
        *sum == 0
    }
    fn add_mul(sum: &mut i64, a: &i32, b: &i32) {
        *sum += i64::from(*a) * i64::from(*b);
    }
    fn sub_mul(sum: &mut i64, a: &i32, b: &i32) {
        *sum -= i64::from(*a) * i64::from(*b);
    }
    fn cost(_: &i32, _: &i32) -> u64 {
        1
    }
    fn negated(sum: &i64) -> i64 {
        -sum
    }
    fn add(sum: &mut i64, x: i64) {
        *sum += x;
    }
}

impl Coef for Rational {
    type Sum = Rational;
    fn is_zero(sum: &Rational) -> bool {
        Rational::is_zero(sum)
    }
    fn add_mul(sum: &mut Rational, a: &Rational, b: &Rational) {
        Rational::add_mul(sum, a, b);
    }
    fn sub_mul(sum: &mut Rational, a: &Rational, b: &Rational) {
        Rational::add_mul(sum, &-a, b);
    }
    fn cost(a: &Rational, b: &Rational) -> u64 {
        let w = 1 + a.words() + b.words();
        w * w
    }
    fn negated(sum: &Rational) -> Rational {
        -sum
    }
    fn add(sum: &mut Rational, x: Rational) {
        *sum += &x;
    }
}

impl Coef for Polynomial {
    type Sum = Polynomial;
    fn is_zero(sum: &Polynomial) -> bool {
        Polynomial::is_zero(sum)
    }
    fn add_mul(sum: &mut Polynomial, a: &Polynomial, b: &Polynomial) {
        sum.add_product(a, b);
    }
    fn sub_mul(sum: &mut Polynomial, a: &Polynomial, b: &Polynomial) {
        sum.add_product(&-a, b);
    }
    // One product of terms per pair of terms, each priced as a product of rationals.
    fn cost(a: &Polynomial, b: &Polynomial) -> u64 {
        let words = |p: &Polynomial| p.terms().map(|(_, c)| c.words()).max().unwrap_or(0);
        let w = 1 + words(a) + words(b);
        (a.len() * b.len()) as u64 * w * w
    }
    fn negated(sum: &Polynomial) -> Polynomial {
        -sum
    }
    fn add(sum: &mut Polynomial, x: Polynomial) {
        *sum = &*sum + &x;
    }
}

/// The table flattened (its offsets those of the [`Table`] where it is one): the bracket
/// `[e_a, e_b]` is `entries[offsets[a n + b]..offsets[a n + b + 1]]`,
/// and `nbrs[a]` lists, increasing, the `b` with `[e_a, e_b] ≠ 0`. For the pair loop, two bit
/// sets per element (`words` words each): `nb` holds the `b` with `[e_a, e_b] ≠ 0`, `img` the `l`
/// that occur in some `[e_a, e_k]` with `k > a` (the pair loop only looks above its pair); and
/// the transposed table: `[e_a, e_k]` has `e_l` in it for exactly the `(k, c_ak^l)` of
/// `transposed[t_offsets[a n + l]..t_offsets[a n + l + 1]]`, `k` decreasing (the constants are
/// kept beside their `k`, so that the loop reads one place, not two). `skip` marks the elements
/// whose triples the pair loop leaves out, checked another way (see [`diagonal`]): `nbrs`,
/// `img` and the transposed table hold no marked `k`.
struct Flat<'a, T> {
    n: usize,
    offsets: Cow<'a, [u32]>,
    entries: Vec<(u32, T)>,
    nbrs: Vec<Vec<u32>>,
    words: usize,
    nb: Vec<u64>,
    img: Vec<u64>,
    skip: Vec<bool>,
    t_offsets: Vec<u32>,
    transposed: Vec<(u32, T)>,
}

impl<'a, T: Clone + Default> Flat<'a, T> {
    /// The `n²` cells in the order of `a n + b`, with their offsets where the table has them.
    fn new<'c, C: 'c>(
        n: usize,
        cells: impl Iterator<Item = &'c [(usize, C)]>,
        offsets: Option<&'a [u32]>,
        value: impl FnMut(&C) -> T,
    ) -> Flat<'a, T> {
        Flat::build(n, cells, offsets, value, |_| None)
    }

    /// [`Flat::new`], with `skip` choosing from the flattened constants the elements whose
    /// triples the pair loop leaves out (their triples checked otherwise).
    fn build<'c, C: 'c>(
        n: usize,
        cells: impl Iterator<Item = &'c [(usize, C)]>,
        offsets: Option<&'a [u32]>,
        mut value: impl FnMut(&C) -> T,
        skip: impl FnOnce(&Flat<'a, T>) -> Option<Vec<bool>>,
    ) -> Flat<'a, T> {
        let words = n.div_ceil(64);
        let mut own = Vec::new();
        if offsets.is_none() {
            own.reserve(n * n + 1);
            own.push(0);
        }
        let mut entries = Vec::with_capacity(offsets.map_or(0, |o| o[n * n] as usize));
        let mut nb = vec![0u64; n * words];
        let (mut a, mut b) = (0, 0);
        for cell in cells {
            if !cell.is_empty() {
                nb[a * words + b / 64] |= 1 << (b % 64);
                entries.extend(cell.iter().map(|(l, c)| (*l as u32, value(c))));
            }
            if offsets.is_none() {
                own.push(u32::try_from(entries.len()).expect(TOO_MANY));
            }
            b += 1;
            if b == n {
                (a, b) = (a + 1, 0);
            }
        }
        let mut t = Flat {
            n,
            offsets: offsets.map_or(Cow::Owned(own), Cow::Borrowed),
            entries,
            nbrs: Vec::new(),
            words,
            nb,
            img: Vec::new(),
            skip: Vec::new(),
            t_offsets: Vec::new(),
            transposed: Vec::new(),
        };
        t.skip = skip(&t).unwrap_or_else(|| vec![false; n]);
        let mut nbrs = vec![Vec::new(); n];
        for (a, list) in nbrs.iter_mut().enumerate() {
            let row = &t.nb[a * words..a * words + words];
            for_each_bit(row.iter().copied(), |b| {
                if !t.skip[b] {
                    list.push(b as u32);
                }
            });
        }
        t.nbrs = nbrs;
        t
    }

    /// The index the pair loop needs besides the table (see [`Flat`]): `img` and the transposed
    /// table. Built apart, since the check by generators does without it.
    fn index(&mut self) {
        let (n, words) = (self.n, self.words);
        // The index of the third elements `k` of the triples the loop visits: first the count
        // of each `(a, l)`, then the end of its run in `transposed`, then, filled downwards,
        // its start.
        let mut t_offsets = vec![0u32; n * n + 1];
        let mut img = vec![0u64; n * words];
        for (a, ks) in self.nbrs.iter().enumerate() {
            for &b in ks {
                let b = b as usize;
                for (l, _) in self.cell(a, b) {
                    let l = *l as usize;
                    if b > a {
                        img[a * words + l / 64] |= 1 << (l % 64);
                    }
                    t_offsets[a * n + l] += 1;
                }
            }
        }
        for at in 1..t_offsets.len() {
            t_offsets[at] += t_offsets[at - 1];
        }
        // Filled downwards with `k` increasing: each run ends up with `k` decreasing.
        let mut transposed = vec![(0u32, T::default()); t_offsets[n * n] as usize];
        for (a, ks) in self.nbrs.iter().enumerate() {
            for &k in ks {
                let k = k as usize;
                for (l, c) in self.cell(a, k) {
                    let slot = &mut t_offsets[a * n + *l as usize];
                    *slot -= 1;
                    transposed[*slot as usize] = (k as u32, c.clone());
                }
            }
        }
        self.img = img;
        self.transposed = transposed;
        self.t_offsets = t_offsets;
    }

    #[inline]
    fn cell(&self, a: usize, b: usize) -> &[(u32, T)] {
        let at = a * self.n + b;
        &self.entries[self.offsets[at] as usize..self.offsets[at + 1] as usize]
    }

    /// The neighbours `k > j` of `a`.
    #[inline]
    fn above(&self, a: usize, j: usize) -> &[u32] {
        let v = &self.nbrs[a];
        &v[v.partition_point(|&k| k as usize <= j)..]
    }

    /// The `(k, c_ak^l)` with `e_l` in `[e_a, e_k]`, `k` decreasing.
    fn containing(&self, a: usize, l: usize) -> &[(u32, T)] {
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

impl<'a> Flat<'a, i32> {
    /// The table times the common denominator `d` of its constants, when every sum the check
    /// forms stays below 2⁶³: each accumulated entry is a sum of at most `3 n` products of two
    /// scaled constants, so `3 n B² < 2⁶³` for the largest scaled magnitude `B` suffices.
    fn integers(table: &'a Table) -> Option<(Flat<'a, i32>, i64)> {
        let n = table.dim();
        let fits = |bound: u128| {
            bound
                .checked_mul(bound)
                .and_then(|b| b.checked_mul(3 * n.max(1) as u128))
                .is_some_and(|w| w < i64::MAX as u128)
        };
        // Integer constants, the common case: one pass over the table.
        let (mut integral, mut bound) = (true, 0u64);
        let flat = Flat::build(
            n,
            table.cells(),
            Some(table.offsets()),
            |c| match c
                .small_parts()
                .and_then(|(p, q)| Some((i32::try_from(p).ok()?, q)))
            {
                Some((p, 1)) => {
                    bound = bound.max(u64::from(p.unsigned_abs()));
                    p
                }
                _ => {
                    integral = false;
                    0
                }
            },
            diagonal,
        );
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
        let flat = Flat::build(
            n,
            table.cells(),
            Some(table.offsets()),
            |c| {
                let (p, q) = c.small_parts().expect("checked above");
                // Below 2³¹: `3 n B²` < 2⁶³ bounds `B` so.
                i32::try_from(p * (d / q)).expect("checked above")
            },
            diagonal,
        );
        Some((flat, d))
    }
}

/// The most `(constant, element)` checks [`diagonal`] makes; past them, no element is left out.
const DIAGONAL_WORK: usize = 1 << 26;

/// The elements `h` whose `ad` is diagonal in the basis (`[e_h, e_k] = λ_k e_k` for every `k`:
/// the Cartan elements of a root basis, central elements), when `ad_h` is a derivation for each
/// of them: `λ_m = λ_a + λ_b` for every `e_m` in every `[e_a, e_b]`. The residual of the Jacobi
/// identity on `(h, a, b)` is `Σ_m (λ_m - λ_a - λ_b) c_ab^m e_m`, so these conditions are the
/// identity on every triple holding `h`, and the pair loop need not expand those triples.
/// `None` when there is no such element, or when a condition fails: the loop then visits every
/// triple and reports the failures as it reports any other.
fn diagonal(t: &Flat<'_, i32>) -> Option<Vec<bool>> {
    let (n, w) = (t.n, t.words);
    let hs: Vec<usize> = (0..n)
        .filter(|&h| {
            let mut diagonal = true;
            for_each_bit(t.nb[h * w..h * w + w].iter().copied(), |k| {
                let c = t.cell(h, k);
                diagonal &= c.len() == 1 && c[0].0 as usize == k;
            });
            diagonal
        })
        .collect();
    let d = hs.len();
    if d == 0 || d.saturating_mul(t.entries.len()) > DIAGONAL_WORK {
        return None;
    }
    // `lambda[k d + q]`: the eigenvalue of `ad_{h_q}` on `e_k`.
    let mut lambda = vec![0i64; n * d];
    for (q, &h) in hs.iter().enumerate() {
        for_each_bit(t.nb[h * w..h * w + w].iter().copied(), |k| {
            lambda[k * d + q] = i64::from(t.cell(h, k)[0].1);
        });
    }
    let mut holds = true;
    for a in 0..n {
        let la = &lambda[a * d..a * d + d];
        for_each_bit(t.nb[a * w..a * w + w].iter().copied(), |b| {
            if b <= a || !holds {
                return;
            }
            let lb = &lambda[b * d..b * d + d];
            for (m, _) in t.cell(a, b) {
                let lm = &lambda[*m as usize * d..*m as usize * d + d];
                holds &= lm
                    .iter()
                    .zip(la.iter().zip(lb))
                    .all(|(m, (a, b))| *m == a + b);
            }
        });
        if !holds {
            return None;
        }
    }
    let mut skip = vec![false; n];
    for h in hs {
        skip[h] = true;
    }
    Some(skip)
}

/// A set `S` of basis elements that generates the algebra, found greedily: the elements checked
/// as derivations by [`diagonal`] (the `skip` marks) count as generated, then each basis element
/// not generated by those before it joins `S`, those that brackets yield least often first. An
/// element counts as generated when
/// it is one of these, or when some `[e_a, e_b]` of generated `e_a`, `e_b` has it as its only
/// element outside the generated ones (so a multiple of it lies in the subalgebra they
/// generate). Linear in the size of the table.
fn generating_set<T: Clone + Default>(t: &Flat<'_, T>) -> Vec<usize> {
    let (n, w) = (t.n, t.words);
    // The non-zero cells `a < b`, and for each element the cells it occurs in (as `a`, `b` or
    // in the bracket), each cell with the count of its occurrences not yet generated.
    let mut cells: Vec<(u32, u32)> = Vec::new();
    let mut open: Vec<u32> = Vec::new();
    let mut start = vec![0u32; n + 1];
    // How often each element is a term of a bracket of two elements that are not given: the
    // candidates are tried rarest first (an element no bracket yields must be a generator, and
    // one many brackets yield is likely generated), in basis order among equals.
    let mut yielded = vec![0u32; n];
    for a in 0..n {
        for_each_bit(t.nb[a * w..a * w + w].iter().copied(), |b| {
            if b > a {
                let c = t.cell(a, b);
                cells.push((a as u32, b as u32));
                open.push(2 + c.len() as u32);
                start[a] += 1;
                start[b] += 1;
                for (l, _) in c {
                    start[*l as usize] += 1;
                    if !t.skip[a] && !t.skip[b] {
                        yielded[*l as usize] += 1;
                    }
                }
            }
        });
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&x| (yielded[x], x));
    let mut total = 0;
    for x in start.iter_mut() {
        total += std::mem::replace(x, total);
    }
    let mut fill = start.clone();
    let mut index = vec![0u32; total as usize];
    for (id, &(a, b)) in cells.iter().enumerate() {
        let c = t.cell(a as usize, b as usize);
        for x in [a, b].into_iter().chain(c.iter().map(|(l, _)| *l)) {
            index[fill[x as usize] as usize] = id as u32;
            fill[x as usize] += 1;
        }
    }
    let mut generated = vec![false; n];
    let mut queue: Vec<usize> = Vec::new();
    let mut set = Vec::new();
    let seeds = (0..n).filter(|&x| t.skip[x]);
    for x in seeds.chain(order.iter().map(|&x| x + n)) {
        let x = if x >= n {
            let x = x - n;
            if generated[x] {
                continue;
            }
            set.push(x);
            x
        } else {
            x
        };
        generated[x] = true;
        queue.push(x);
        while let Some(y) = queue.pop() {
            for &id in &index[start[y] as usize..start[y + 1] as usize] {
                let id = id as usize;
                open[id] -= 1;
                let (a, b) = (cells[id].0 as usize, cells[id].1 as usize);
                if open[id] == 1 && generated[a] && generated[b] {
                    let rest = t.cell(a, b).iter().find(|(l, _)| !generated[*l as usize]);
                    if let Some(&(l, _)) = rest {
                        generated[l as usize] = true;
                        queue.push(l as usize);
                    }
                }
            }
        }
    }
    set
}

/// Whether the identity is shown to hold by checking `ad_s` to be a derivation,
/// `[e_s, [e_y, e_z]] = [[e_s, e_y], e_z] + [e_y, [e_s, e_z]]`, for the `s` of a generating set
/// only (see [`generating_set`]): the elements whose `ad` is a derivation form a subalgebra
/// (`ad_{[x, y]} = [ad_x, ad_y]` once `ad_x` is a derivation, and the commutator of two
/// derivations is one), so it is the whole algebra once it holds the generators. The defect of
/// the derivation rule on `(s, y, z)` is the Jacobiator of that triple, which vanishes once
/// either of `y`, `z` is known to act as a derivation: those are left out. `Ok` when it holds;
/// otherwise the work spent: when the set is too large to pay (none), when a defect is not zero
/// (the pair loop then finds and reports every failure) or past `limit`.
fn by_generators<T: Coef>(t: &mut Flat<'_, T>, limit: u64) -> Result<(), u64> {
    let n = t.n;
    let set = generating_set(t);
    // Each `s` costs a row per `y`, about what a row of pairs `(i, ·)` costs the pair loop.
    if set.len() * GENERATORS_SHARE > n {
        return Err(0);
    }
    if t.t_offsets.is_empty() {
        t.index();
    }
    let t = &*t;
    // The position of each generator in `set` (later ones are checked after it).
    let mut rank = vec![u32::MAX; n];
    for (r, &s) in set.iter().enumerate() {
        rank[s] = r as u32;
    }
    let rows = set.len() * n;
    let threads = if n < THREADS_FROM {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |p| p.get().min(8))
    };
    let next = AtomicUsize::new(0);
    let work = AtomicU64::new(0);
    let failed = std::sync::atomic::AtomicBool::new(false);
    let part = || generators_part(t, &set, &rank, rows, limit, &next, &work, &failed);
    if threads == 1 {
        part();
    } else {
        std::thread::scope(|s| {
            for _ in 1..threads {
                s.spawn(part);
            }
            part();
        });
    }
    if failed.load(Ordering::Relaxed) {
        Err(work.load(Ordering::Relaxed))
    } else {
        Ok(())
    }
}

/// Whether [`by_generators`] proves the identity.
#[cfg(test)]
fn holds_by_generators<T: Coef>(t: &mut Flat<'_, T>, limit: u64) -> bool {
    by_generators(t, limit).is_ok()
}

/// How many times the generating set must fit in the dimension for [`by_generators`] to
/// be tried.
const GENERATORS_SHARE: usize = 3;

/// [`by_generators`] on the rows `(s, y)` it takes from `next` (row `r` is generator
/// `set[r / n]` and `y = r % n`), until none is left or `failed` is set; sets `failed` on a
/// non-zero defect or past `limit`.
#[allow(clippy::too_many_arguments)]
fn generators_part<T: Coef>(
    t: &Flat<'_, T>,
    set: &[usize],
    rank: &[u32],
    rows: usize,
    limit: u64,
    next: &AtomicUsize,
    shared: &AtomicU64,
    failed: &std::sync::atomic::AtomicBool,
) {
    let n = t.n;
    let mut acc = Acc::<T::Sum>::new(n);
    let mut work: u64 = 0;
    // The entry `(z, m)` of the row's defect `+= a b` (with `$op`).
    macro_rules! add {
        ($z:expr, $m:expr, $op:path, $a:expr, $b:expr) => {{
            work = work.saturating_add(T::cost($a, $b));
            acc.add($z, *$m, |sum| $op(sum, $a, $b));
        }};
    }
    // The rows are taken a block at a time, and the work published once a block: one row is
    // about a microsecond, two atomic operations on shared lines a noticeable share of it.
    let mut block = 0..0;
    loop {
        let Some(r) = block.next() else {
            if failed.load(Ordering::Relaxed)
                || shared
                    .fetch_add(work, Ordering::Relaxed)
                    .saturating_add(work)
                    > limit
            {
                failed.store(true, Ordering::Relaxed);
                return;
            }
            work = 0;
            let at = next.fetch_add(ROW_BLOCK, Ordering::Relaxed);
            if at >= rows {
                return;
            }
            block = at..(at + ROW_BLOCK).min(rows);
            continue;
        };
        let (k, y) = (r / n, r % n);
        let s = set[k];
        // `y` or `z` acting as a derivation already: a diagonal element, or a generator checked
        // before `s` (the defect is the Jacobiator, alternating, and vanishes on those).
        let known = |x: usize| t.skip[x] || (rank[x] as usize) <= k;
        if known(y) {
            continue;
        }
        let ny = &t.nb[y * t.words..(y + 1) * t.words];
        // [e_s, [e_y, e_z]]: through the `e_l` of some `[e_y, e_z]`, `z > y`, that bracket
        // non-trivially with `e_s`, and the transposed table.
        t.meet(s, t.img(y), |l| {
            let sl = t.cell(s, l);
            for (z, c) in t.containing(y, l) {
                let z = *z as usize;
                if z <= y {
                    break;
                }
                if known(z) {
                    continue;
                }
                for (m, d) in sl {
                    add!(z, m, T::add_mul, c, d);
                }
            }
        });
        // - [[e_s, e_y], e_z]
        for (l, a) in t.cell(s, y) {
            let l = *l as usize;
            for &z in t.above(l, y) {
                let z = z as usize;
                if known(z) {
                    continue;
                }
                for (m, b) in t.cell(l, z) {
                    add!(z, m, T::sub_mul, a, b);
                }
            }
        }
        // - [e_y, [e_s, e_z]]
        for &z in t.above(s, y) {
            let z = z as usize;
            if known(z) {
                continue;
            }
            for (l, a) in t.cell(s, z) {
                let l = *l as usize;
                if ny[l / 64] & (1 << (l % 64)) == 0 {
                    continue;
                }
                for (m, b) in t.cell(y, l) {
                    add!(z, m, T::sub_mul, a, b);
                }
            }
        }
        let mut clean = true;
        acc.drain(T::add, |_, v| clean &= T::is_zero(&v));
        if !clean {
            failed.store(true, Ordering::Relaxed);
            return;
        }
    }
}

/// The rows of [`generators_part`] a thread takes at a time.
const ROW_BLOCK: usize = 16;

/// The accumulator of one pair's (or one row's) defect, entries `(k, m)`: for each `k`, the
/// first `m` its products reach (`u32::MAX` while none has) and their sum, in two arrays of `n`
/// that stay in the cache (in a graded basis the products of a `k` land on one `m`); products at
/// any other `m` of that `k` are set aside in `spill` and summed when drained.
struct Acc<S> {
    n: usize,
    first_m: Vec<u32>,
    first_v: Vec<S>,
    ks: Vec<u32>,
    spill: Vec<(u32, S)>,
}

impl<S: Clone + Default> Acc<S> {
    fn new(n: usize) -> Acc<S> {
        Acc {
            n,
            first_m: vec![u32::MAX; n],
            first_v: vec![S::default(); n],
            ks: Vec::new(),
            spill: Vec::new(),
        }
    }

    /// Adds to entry `(k, m)` with `op` (a product, added or subtracted).
    #[inline(always)]
    fn add(&mut self, k: usize, m: u32, op: impl FnOnce(&mut S)) {
        let fm = self.first_m[k];
        if fm == m {
            op(&mut self.first_v[k]);
        } else if fm == u32::MAX {
            self.first_m[k] = m;
            self.ks.push(k as u32);
            op(&mut self.first_v[k]);
        } else {
            let mut p = S::default();
            op(&mut p);
            self.spill.push(((k * self.n + m as usize) as u32, p));
        }
    }

    /// Calls `f(k n + m, sum)` for every entry reached (with `add` summing the set-aside
    /// products of one entry), and empties the accumulator. The first entries come by `k` in the
    /// order reached, then the others by key: no key of the second kind is one of the first.
    fn drain(&mut self, add: impl Fn(&mut S, S), mut f: impl FnMut(u32, S)) {
        for k in self.ks.drain(..) {
            let k = k as usize;
            let v = std::mem::take(&mut self.first_v[k]);
            f((k * self.n + self.first_m[k] as usize) as u32, v);
            self.first_m[k] = u32::MAX;
        }
        if self.spill.is_empty() {
            return;
        }
        self.spill.sort_unstable_by_key(|e| e.0);
        let mut x = 0;
        while x < self.spill.len() {
            let key = self.spill[x].0;
            let mut sum = std::mem::take(&mut self.spill[x].1);
            x += 1;
            while x < self.spill.len() && self.spill[x].0 == key {
                add(&mut sum, std::mem::take(&mut self.spill[x].1));
                x += 1;
            }
            f(key, sum);
        }
        self.spill.clear();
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
/// The pairs are dealt to the available cores by their first index, each thread taking the next
/// `i` not taken when it is done with one (the rows of pairs shrink as `i` grows), each with its
/// own accumulator and one shared count of the work.
fn by_pair<T: Coef>(t: &mut Flat<'_, T>, limit: u64) -> Result<Vec<Raw<T::Sum>>, u64> {
    if t.t_offsets.is_empty() {
        t.index();
    }
    let t = &*t;
    let threads = if t.n < THREADS_FROM {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |p| p.get().min(8))
    };
    let work = AtomicU64::new(0);
    let next = AtomicUsize::new(0);
    if threads == 1 {
        return by_pair_part(t, limit, &work, &next);
    }
    let parts: Vec<Result<Vec<Raw<T::Sum>>, u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| s.spawn(|| by_pair_part(t, limit, &work, &next)))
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

/// [`by_pair`] on the pairs whose first index it takes from `next`, until none is left;
/// `shared` is the count of the work shared by every part, and past `limit` each part stops
/// with it.
fn by_pair_part<T: Coef>(
    t: &Flat<'_, T>,
    limit: u64,
    shared: &AtomicU64,
    next: &AtomicUsize,
) -> Result<Vec<Raw<T::Sum>>, u64> {
    let n = t.n;
    let mut work: u64;
    // The pair's accumulator (in a root basis, only the products landing on Cartan elements
    // are set aside).
    let mut acc = Acc::<T::Sum>::new(n);
    let mut fails = Vec::new();
    let mut found: Vec<(u32, T::Sum)> = Vec::new();
    let mut live: Vec<u64> = Vec::new();
    let mut by_max: Vec<(u32, u32)> = Vec::new();
    // The entry `(k, m)` of the pair's defect `+= a b` (with `$op`).
    macro_rules! add {
        ($k:expr, $m:expr, $op:path, $a:expr, $b:expr) => {{
            work = work.saturating_add(T::cost($a, $b));
            acc.add($k, *$m, |sum| $op(sum, $a, $b));
        }};
    }
    loop {
        let i = next.fetch_add(1, Ordering::Relaxed);
        if i >= n {
            break;
        }
        if t.skip[i] {
            continue;
        }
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
            if t.skip[j] || t.nbrs[i].is_empty() && t.nbrs[j].is_empty() {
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
                        for (k, a) in ks {
                            if *k as usize <= j {
                                break;
                            }
                            for (m, b) in xl {
                                add!(*k as usize, m, $op, a, b);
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
                        add!(k, m, T::sub_mul, a, b);
                    }
                }
                if base.saturating_add(work) > limit {
                    return Err(shared
                        .fetch_add(work, Ordering::Relaxed)
                        .saturating_add(work));
                }
            }

            acc.drain(T::add, |key, v| {
                if !T::is_zero(&v) {
                    found.push((key, v));
                }
            });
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
                    .map(|(at, v)| (*at as usize % n, T::negated(v)))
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
    struct Lcg(crate::random::Lcg);
    impl Lcg {
        fn next(&mut self, below: u64) -> u64 {
            self.0.below(below)
        }
    }

    /// An antisymmetric table with `fill` of its pairs non-zero, constants from `pick`.
    fn random_table(
        rng: &mut Lcg,
        n: usize,
        fill: u64,
        pick: &dyn Fn(&mut Lcg) -> Rational,
    ) -> Table {
        let mut table = Upper::new(n, 0);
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
        by_pair(&mut Flat::rationals(table), u64::MAX).unwrap()
    }

    fn names(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("e{i}")).collect()
    }

    #[test]
    fn every_path_finds_the_same_failures() {
        let mut rng = Lcg(crate::random::Lcg::new(7));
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
                    let rational: Vec<JacobiFailure> =
                        by_pair(&mut Flat::rationals(&table), u64::MAX)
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

    /// A graded table: `d` elements acting diagonally (`[h_q, x] = w_q(x) x`) at random places,
    /// the others of random weights in ℤ^d, and each `[x, y]` a random combination of the
    /// elements of weight `w(x) + w(y)` (the diagonal ones have weight 0); with `break_grading`,
    /// one bracket off its weight.
    fn graded_table(rng: &mut Lcg, n: usize, d: usize, break_grading: bool) -> Table {
        let mut order: Vec<usize> = (0..n).collect();
        for x in (1..n).rev() {
            order.swap(x, rng.next(x as u64 + 1) as usize);
        }
        let (hs, xs) = order.split_at(d);
        let mut weight = vec![vec![0i64; d]; n];
        for &x in xs {
            for w in weight[x].iter_mut() {
                *w = rng.next(3) as i64 - 1;
            }
        }
        let mut table = Upper::new(n, 0);
        let set = |a: usize, b: usize, v: SparseVec, table: &mut Upper| {
            if a < b {
                table.set(a, b, v);
            } else {
                table.set(b, a, v.into_iter().map(|(k, c)| (k, -c)).collect());
            }
        };
        for (q, &h) in hs.iter().enumerate() {
            for &x in xs {
                if weight[x][q] != 0 {
                    set(h, x, vec![(x, Rational::integer(weight[x][q]))], &mut table);
                }
            }
        }
        let mut broken = !break_grading;
        for (p, &x) in xs.iter().enumerate() {
            for &y in &xs[p + 1..] {
                let sum: Vec<i64> = (0..d).map(|q| weight[x][q] + weight[y][q]).collect();
                let mut v: SparseVec = Vec::new();
                for (z, wz) in weight.iter().enumerate() {
                    if *wz == sum && rng.next(2) == 0 {
                        v.push((z, Rational::integer(rng.next(5) as i64 - 2)));
                    }
                }
                if !broken && weight[xs[0]] != sum {
                    v.push((xs[0], Rational::ONE));
                    broken = true;
                }
                let v = crate::linalg::canonicalize(v);
                set(x, y, v, &mut table);
            }
        }
        table.into_table()
    }

    /// Triples holding an element that acts diagonally are checked as its `ad` being a
    /// derivation, and left out of the pair loop: the same failures as the column loop finds by
    /// expanding every triple; with the grading broken, no element is left out.
    #[test]
    fn diagonal_elements_are_checked_as_derivations() {
        let mut rng = Lcg(crate::random::Lcg::new(5));
        let mut used = 0;
        for (n, d) in [(4, 1), (6, 2), (9, 2), (12, 3), (THREADS_FROM + 4, 4)] {
            for break_grading in [false, true] {
                let table = graded_table(&mut rng, n, d, break_grading);
                let flat = Flat::integers(&table).expect("small integers").0;
                let skipped = flat.skip.iter().filter(|s| **s).count();
                if break_grading {
                    assert_eq!(
                        skipped, 0,
                        "n = {n}: a failed derivation leaves no element out"
                    );
                } else {
                    assert!(
                        skipped >= d,
                        "n = {n}: the {d} diagonal elements are left out"
                    );
                    used += 1;
                }
                let names = names(n);
                let column = by_column(&names, &table, u64::MAX).unwrap();
                assert_eq!(
                    failures(&names, &table, u64::MAX).unwrap(),
                    column,
                    "n = {n}"
                );
                if n > 4 {
                    assert!(!column.is_empty(), "n = {n}: random brackets fail Jacobi");
                }
            }
        }
        assert_eq!(used, 5);
    }

    /// Above [`THREADS_FROM`] the pairs are shared among threads: the same failures, in the same
    /// order, as the column loop finds alone.
    /// Lie algebras of several kinds and sizes (classical, solvable, nilpotent, exceptional,
    /// the threaded sizes too), each also in a basis whose first six elements have another one
    /// added with a fractional coefficient (cells of several terms, fractional constants).
    fn lie_algebras() -> Vec<crate::Algebra> {
        use crate::chevalley::{simple, CartanType};
        use crate::families;
        let mut algs = vec![
            families::so(7),
            families::gl(5),
            families::sp(3),
            families::se(5),
            families::heisenberg(3),
            simple(CartanType::G(2)).unwrap(),
            simple(CartanType::F(4)).unwrap(),
            families::so(15),
        ];
        let mut rng = Lcg(crate::random::Lcg::new(11));
        for a in algs.clone() {
            let n = a.dim();
            let mut rows = Vec::new();
            for r in 0..n {
                let mut row = vec![Rational::ZERO; n];
                row[r] = Rational::ONE;
                if r < 6 {
                    // Above the diagonal: the matrix is unipotent, so invertible.
                    let c = r + 1 + rng.next((n - r - 1) as u64) as usize;
                    row[c] = Rational::new(1 + rng.next(2) as i64, 1 + rng.next(3) as i64).unwrap();
                }
                rows.push(row);
            }
            let p = crate::Matrix::from_rows(rows).unwrap();
            algs.push(a.change_basis(a.names().to_vec(), &p).unwrap());
        }
        algs
    }

    /// The dimension of the subalgebra generated by `xs`, by exact linear algebra: each new
    /// element of the span's basis bracketed with every earlier one.
    fn generated_dimension(a: &crate::Algebra, xs: &[usize]) -> usize {
        let mut span = crate::linalg::Echelon::new(a.dim());
        let mut basis: Vec<SparseVec> = Vec::new();
        let mut todo: Vec<SparseVec> = xs.iter().map(|&x| vec![(x, Rational::ONE)]).collect();
        while let Some(v) = todo.pop() {
            if !span.insert(v.clone()) {
                continue;
            }
            for u in &basis {
                todo.push(a.bracket_sparse(u, &v));
            }
            todo.push(a.bracket_sparse(&v, &v));
            basis.push(v);
        }
        span.rank()
    }

    #[test]
    fn a_generating_set_generates() {
        let mut rng = Lcg(crate::random::Lcg::new(7));
        let mut algs: Vec<crate::Algebra> = lie_algebras()
            .into_iter()
            .filter(|a| a.dim() <= 60)
            .collect();
        // Tables that are not Lie algebras: generation does not depend on the identity.
        for (n, fill) in [(6, 50), (10, 20), (14, 10)] {
            let table = random_table(&mut rng, n, fill, &|r| {
                Rational::integer(r.next(3) as i64 - 1)
            });
            let names = names(n);
            let brackets = (0..n)
                .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
                .map(|(i, j)| (i, j, table.cell(i, j).to_vec()));
            algs.push(crate::Algebra::from_brackets_unchecked(
                names,
                brackets.collect::<Vec<_>>(),
            ));
        }
        for a in algs {
            let table = a.table();
            // The seeds (diagonal elements, in the integer index) and the set.
            let mut starts = vec![generating_set(&Flat::rationals(table))];
            if let Some((flat, _)) = Flat::integers(table) {
                let mut xs: Vec<usize> = (0..a.dim()).filter(|&x| flat.skip[x]).collect();
                xs.extend(generating_set(&flat));
                starts.push(xs);
            }
            for xs in starts {
                assert_eq!(generated_dimension(&a, &xs), a.dim(), "{:?}", a.names());
            }
        }
    }

    #[test]
    fn generators_decide_as_the_pair_loop_does() {
        let mut rng = Lcg(crate::random::Lcg::new(3));
        let mut by_generators = 0;
        for a in lie_algebras() {
            let (n, table) = (a.dim(), a.table());
            let names = names(n);
            // A Lie algebra: shown by its generators, whichever the arithmetic.
            let set = generating_set(&Flat::rationals(table));
            if set.len() * GENERATORS_SHARE <= n {
                by_generators += 1;
                assert!(
                    holds_by_generators(&mut Flat::rationals(table), u64::MAX),
                    "n = {n}"
                );
            }
            if let Some((mut flat, _)) = Flat::integers(table) {
                if generating_set(&flat).len() * GENERATORS_SHARE <= n {
                    by_generators += 1;
                    assert!(holds_by_generators(&mut flat, u64::MAX), "n = {n}");
                }
            }
            assert!(failures(&names, table, u64::MAX).unwrap().is_empty());
            // One constant changed: the generators' check must not pass what fails, and the
            // failures reported are the column loop's.
            for _ in 0..6 {
                let (i, j) = loop {
                    let (i, j) = (rng.next(n as u64) as usize, rng.next(n as u64) as usize);
                    if i < j {
                        break (i, j);
                    }
                };
                let mut brackets: Vec<(usize, usize, SparseVec)> = Vec::new();
                for x in 0..n {
                    for y in x + 1..n {
                        let mut v = table.cell(x, y).to_vec();
                        if (x, y) == (i, j) {
                            let k = rng.next(n as u64) as usize;
                            let d = Rational::integer(rng.next(3) as i64 + 1);
                            match v.iter_mut().find(|(l, _)| *l == k) {
                                Some((_, c)) => *c = &*c + &d,
                                None => v.push((k, d)),
                            }
                        }
                        brackets.push((x, y, v));
                    }
                }
                let b = crate::Algebra::from_brackets_unchecked(names.clone(), brackets);
                let column = by_column(&names, b.table(), u64::MAX).unwrap();
                if !column.is_empty() {
                    assert!(!holds_by_generators(
                        &mut Flat::rationals(b.table()),
                        u64::MAX
                    ));
                    if let Some((mut flat, _)) = Flat::integers(b.table()) {
                        assert!(!holds_by_generators(&mut flat, u64::MAX));
                    }
                }
                assert_eq!(failures(&names, b.table(), u64::MAX).unwrap(), column);
            }
        }
        assert!(
            by_generators >= 18,
            "{by_generators} algebras shown by their generators"
        );
    }

    #[test]
    fn the_threads_find_the_same_failures() {
        let mut rng = Lcg(crate::random::Lcg::new(11));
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
        let mut table = Upper::new(3, 0);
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
        let mut rng = Lcg(crate::random::Lcg::new(3));
        let table = random_table(&mut rng, 8, 100, &|r: &mut Lcg| {
            Rational::integer(r.next(5) as i64 - 2)
        });
        assert!(failures(&names(8), &table, 10).is_err());
        assert!(by_column(&names(8), &table, 10).is_err());
        // A Lie algebra that the check by generators proves: stopped by the budget too.
        let a = crate::families::so(15);
        let names = names(a.dim());
        assert!(by_generators(&mut Flat::rationals(a.table()), u64::MAX).is_ok());
        let spent = match failures(&names, a.table(), 1000) {
            Err(spent) => spent,
            Ok(f) => panic!("so(15) checked within 1000 operations: {f:?}"),
        };
        assert!(spent > 1000);
        assert!(failures(&names, a.table(), u64::MAX).unwrap().is_empty());
    }
}
