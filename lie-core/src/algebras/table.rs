//! The bracket table of an algebra in one array: every `[e_i, e_j]` as a run of the same vector
//! of entries, found through one offset per ordered pair.

use crate::linalg::SparseVec;
use crate::Rational;

/// The table indexes its constants in 32 bits: 2³² constants would take 128 GiB as entries
/// before the table is built.
pub(crate) const TOO_MANY: &str = "fewer than 2³² non-zero structure constants";

/// `[e_i, e_j]` for every ordered pair of an `n`-dimensional algebra: the cell `at = i n + j` is
/// `entries[offsets[at]..offsets[at + 1]]`, sorted by index and without zeros; antisymmetric,
/// empty on the diagonal. Equal tables are equal as data.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Table {
    n: usize,
    offsets: Vec<u32>,
    entries: Vec<(usize, Rational)>,
}

impl Table {
    /// The dimension.
    pub(crate) fn dim(&self) -> usize {
        self.n
    }

    /// `[e_i, e_j]`.
    pub(crate) fn cell(&self, i: usize, j: usize) -> &[(usize, Rational)] {
        let at = i * self.n + j;
        &self.entries[self.offsets[at] as usize..self.offsets[at + 1] as usize]
    }

    /// The `n² + 1` offsets of the cells into [`Table::entries`].
    pub(crate) fn offsets(&self) -> &[u32] {
        &self.offsets
    }

    /// Every cell's entries, cell after cell in the order of `at`.
    pub(crate) fn entries(&self) -> &[(usize, Rational)] {
        &self.entries
    }

    /// The `n²` cells in the order of `at`.
    pub(crate) fn cells(&self) -> impl Iterator<Item = &[(usize, Rational)]> + '_ {
        self.offsets
            .windows(2)
            .map(|w| &self.entries[w[0] as usize..w[1] as usize])
    }
}

/// The brackets of the pairs `i < j` as they are declared, one place per pair: a dense index
/// of the pairs beside the list of the values given. The index is the table's offsets to be:
/// the place of pair `at` in the list, plus one, is kept at `at + 1` (zero until the pair is
/// given, so untouched pages of it cost nothing), where the table later counts its entries.
pub(crate) struct Upper<V = SparseVec> {
    n: usize,
    slot: Vec<u32>,
    cells: Vec<(u32, u32, V)>,
}

impl<V> Upper<V> {
    /// No pair given yet; room for `pairs` of them.
    pub(crate) fn new(n: usize, pairs: usize) -> Upper<V> {
        Upper {
            n,
            slot: vec![0; n * n + 1],
            cells: Vec::with_capacity(pairs.min(n * n / 2)),
        }
    }

    /// The value given for `[e_i, e_j]`, `i < j`.
    pub(crate) fn get(&self, i: usize, j: usize) -> Option<&V> {
        match self.slot[i * self.n + j + 1] {
            0 => None,
            s => Some(&self.cells[s as usize - 1].2),
        }
    }

    /// Gives `[e_i, e_j] = v`, `i < j`, `v` canonical (sorted, no zeros); a value given before
    /// for the pair is replaced.
    pub(crate) fn set(&mut self, i: usize, j: usize, v: V) {
        debug_assert!(i < j && j < self.n);
        let at = i * self.n + j + 1;
        match self.slot[at] {
            0 => {
                // Indices below n < 2³² (the n² slots exist).
                self.cells.push((i as u32, j as u32, v));
                self.slot[at] = u32::try_from(self.cells.len()).expect(TOO_MANY);
            }
            s => self.cells[s as usize - 1].2 = v,
        }
    }

    /// The pairs given, `(i, j, [e_i, e_j])` with `i < j`, in the order first given.
    pub(crate) fn into_pairs(self) -> impl Iterator<Item = (usize, usize, V)> {
        self.cells
            .into_iter()
            .map(|(i, j, v)| (i as usize, j as usize, v))
    }
}

impl Upper<SparseVec> {
    /// The table: each value at its pair and, negated, at the transposed pair.
    pub(crate) fn into_table(self) -> Table {
        let n = self.n;
        // Every slot in use is overwritten by its pair's count: the rest are zero.
        let mut offsets = self.slot;
        let mut total: u32 = 0;
        for (i, j, v) in &self.cells {
            let (i, j) = (*i as usize, *j as usize);
            let len = u32::try_from(v.len()).expect(TOO_MANY);
            offsets[i * n + j + 1] = len;
            offsets[j * n + i + 1] = len;
            total = len
                .checked_mul(2)
                .and_then(|l| total.checked_add(l))
                .expect(TOO_MANY);
        }
        for at in 1..offsets.len() {
            offsets[at] += offsets[at - 1];
        }
        let mut entries = vec![(0, Rational::ZERO); total as usize];
        for (i, j, v) in self.cells {
            let (i, j) = (i as usize, j as usize);
            let lower = offsets[j * n + i] as usize;
            for (x, (k, c)) in v.iter().enumerate() {
                entries[lower + x] = (*k, -c);
            }
            let upper = offsets[i * n + j] as usize;
            for (x, e) in v.into_iter().enumerate() {
                entries[upper + x] = e;
            }
        }
        Table {
            n,
            offsets,
            entries,
        }
    }
}
