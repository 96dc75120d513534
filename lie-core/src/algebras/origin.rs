//! Where declared data came from. A caller that reads declarations (the spec language, with
//! spans) hands each one's origin to the checking constructors ([`crate::Algebra::from_brackets_at`],
//! [`crate::two_forms_at`], [`crate::Cocycle::check_at`]), and every error comes back with the origin
//! of the declaration it is about: the checks and their messages exist once, here.

use std::collections::BTreeMap;
use std::fmt;

/// An error with the origin of the declaration it is about; `None` when it is about the
/// declaration as a whole (a basis name, say) or about no single declared datum.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Located<E, O> {
    /// What is wrong.
    pub error: E,
    /// The caller's origin of the offending declaration.
    pub origin: Option<O>,
}

impl<E: fmt::Display, O> fmt::Display for Located<E, O> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.error.fmt(f)
    }
}

impl<E: std::error::Error + 'static, O: fmt::Debug> std::error::Error for Located<E, O> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// The origins of declared pairs `(i, j)` of basis elements (brackets, cocycle values), stored
/// with `i < j`; the first declaration of a pair is its origin.
#[derive(Clone, Debug)]
pub struct PairOrigins<O> {
    map: BTreeMap<(usize, usize), O>,
}

impl<O> Default for PairOrigins<O> {
    fn default() -> Self {
        PairOrigins {
            map: BTreeMap::new(),
        }
    }
}

impl<O: Clone> PairOrigins<O> {
    /// No declared pairs.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records the origin of pair `(i, j)` unless it has one.
    pub fn insert(&mut self, i: usize, j: usize, origin: O) {
        self.map.entry((i.min(j), i.max(j))).or_insert(origin);
    }

    /// The origin of pair `(i, j)`, in either order.
    pub fn get(&self, i: usize, j: usize) -> Option<&O> {
        self.map.get(&(i.min(j), i.max(j)))
    }

    /// The origin for a failure on the triple `(i, j, k)`: the first of its pairs `(i, j)`,
    /// `(j, k)`, `(i, k)` (in that order; they are the data the identity combines) that was
    /// declared; else, of the declared pairs that involve one of the three, the smallest `(a, b)`
    /// with `a < b`; else `None`. The order is that of the indices, not of the declarations.
    pub fn of_triple(&self, [i, j, k]: [usize; 3]) -> Option<O> {
        [(i, j), (j, k), (i, k)]
            .into_iter()
            .find_map(|(a, b)| self.get(a, b).cloned())
            .or_else(|| {
                self.map
                    .iter()
                    .find(|((a, b), _)| [i, j, k].iter().any(|x| x == a || x == b))
                    .map(|(_, o)| o.clone())
            })
    }
}

/// The indices of three names in `names` (which a checked algebra keeps distinct).
pub(crate) fn indices_of(names: &[String], triple: &[String; 3]) -> Option<[usize; 3]> {
    let at = |s: &String| names.iter().position(|n| n == s);
    Some([at(&triple[0])?, at(&triple[1])?, at(&triple[2])?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triple_is_located_at_its_first_declared_pair_in_index_order() {
        let mut o = PairOrigins::new();
        o.insert(3, 2, "line 1: [e3, e2]");
        o.insert(0, 1, "line 2: [e0, e1]");
        o.insert(1, 0, "line 3: [e1, e0] again");
        o.insert(4, 5, "line 4: [e4, e5]");
        o.insert(2, 1, "line 5: [e2, e1]");
        // A repeated pair keeps its first origin.
        assert_eq!(o.get(1, 0), Some(&"line 2: [e0, e1]"));
        // (1, 2) is the triple's first pair, though (2, 3) was declared before it.
        assert_eq!(o.of_triple([1, 2, 3]), Some("line 5: [e2, e1]"));
        assert_eq!(o.of_triple([2, 3, 4]), Some("line 1: [e3, e2]"));
        // None of (0, 3), (3, 7), (0, 7) is declared: of the pairs that touch 0, 3 or 7, (0, 1)
        // is the smallest.
        assert_eq!(o.of_triple([0, 3, 7]), Some("line 2: [e0, e1]"));
        assert_eq!(o.of_triple([5, 6, 7]), Some("line 4: [e4, e5]"));
        assert_eq!(o.of_triple([6, 7, 8]), None);
    }
}
