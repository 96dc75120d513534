//! The simply-laced simple Lie algebras A_n, D_n, E_6, E_7, E_8 in a Chevalley basis, built from
//! the root system by the Frenkel–Kac sign cocycle (Kac, *Infinite-dimensional Lie algebras*,
//! §7.8), and checked as any algebra is (antisymmetry and Jacobi) when built.
//!
//! The basis is `e1, …, eN` (root vectors of the positive roots, by height and then by their
//! coefficients on the simple roots), `f1, …, fN` (the negative roots, in the same order) and
//! `h1, …, hr` (the simple coroots), with `[e_α, f_α] = h_α`, `[h_i, e_α] = ⟨α, α_i⟩ e_α`,
//! `[h_i, f_α] = −⟨α, α_i⟩ f_α` and `[e_α, e_β] = ±e_{α+β}` when `α + β` is a root: every
//! structure constant is an integer, and every `h_i` acts diagonally, so the basis is graded by
//! the root lattice.

use std::collections::BTreeMap;

use crate::linalg::{canonicalize, SparseVec};
use crate::{Algebra, Rational};

/// A simply-laced Cartan type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SimplyLaced {
    /// A_n = sl(n + 1), n ≥ 1.
    A(usize),
    /// D_n = so(2n), n ≥ 4.
    D(usize),
    /// E_6, E_7, E_8 (the field is 6, 7 or 8).
    E(usize),
}

impl SimplyLaced {
    /// The rank, or `None` when the type does not exist (`D(3)`, `E(9)`, `A(0)`).
    pub fn rank(&self) -> Option<usize> {
        match *self {
            SimplyLaced::A(n) if n >= 1 => Some(n),
            SimplyLaced::D(n) if n >= 4 => Some(n),
            SimplyLaced::E(n) if (6..=8).contains(&n) => Some(n),
            _ => None,
        }
    }

    /// The edges of the Dynkin diagram (Bourbaki's numbering, from 0).
    fn edges(&self) -> Vec<(usize, usize)> {
        match *self {
            SimplyLaced::A(n) => (1..n).map(|i| (i - 1, i)).collect(),
            SimplyLaced::D(n) => {
                let mut e: Vec<(usize, usize)> = (1..n - 1).map(|i| (i - 1, i)).collect();
                e.push((n - 3, n - 1));
                e
            }
            SimplyLaced::E(n) => {
                // 1 – 3 – 4 – 5 – 6 (– 7 – 8), and 2 – 4.
                let mut e = vec![(0, 2), (1, 3)];
                e.extend((3..n).map(|i| (i - 1, i)));
                e
            }
        }
    }

    /// The Cartan matrix (symmetric: the type is simply laced).
    pub fn cartan_matrix(&self) -> Option<Vec<Vec<i64>>> {
        let r = self.rank()?;
        let mut a = vec![vec![0i64; r]; r];
        for (i, row) in a.iter_mut().enumerate() {
            row[i] = 2;
        }
        for (i, j) in self.edges() {
            a[i][j] = -1;
            a[j][i] = -1;
        }
        Some(a)
    }
}

fn form(a: &[Vec<i64>], x: &[i64], y: &[i64]) -> i64 {
    let r = x.len();
    (0..r)
        .map(|i| (0..r).map(|j| x[i] * a[i][j] * y[j]).sum::<i64>())
        .sum()
}

/// Roots (coefficients on the simple roots) by height, then lexicographically.
fn by_height(x: &[i64], y: &[i64]) -> std::cmp::Ordering {
    (x.iter().sum::<i64>(), x).cmp(&(y.iter().sum::<i64>(), y))
}

/// The positive roots of a simply-laced root system, as coefficients on the simple roots, by
/// height and then lexicographically: the lattice vectors of norm 2 reached from the simple roots
/// by adding simple roots (in a simply-laced system these are all the positive roots).
pub fn positive_roots(cartan: &[Vec<i64>]) -> Vec<Vec<i64>> {
    let r = cartan.len();
    let mut found: Vec<Vec<i64>> = (0..r)
        .map(|i| (0..r).map(|j| i64::from(i == j)).collect())
        .collect();
    let mut seen: std::collections::BTreeSet<Vec<i64>> = found.iter().cloned().collect();
    let mut next = 0;
    while next < found.len() {
        let b = found[next].clone();
        next += 1;
        for i in 0..r {
            let mut c = b.clone();
            c[i] += 1;
            if form(cartan, &c, &c) == 2 && seen.insert(c.clone()) {
                found.push(c);
            }
        }
    }
    found.sort_by(|x, y| by_height(x, y));
    found
}

/// The simple Lie algebra of a simply-laced type in its Chevalley basis (see the module
/// documentation), or `None` when the type does not exist. E_8 has dimension 248.
///
/// ```
/// use lie_core::chevalley::{chevalley, SimplyLaced};
/// let g2 = chevalley(SimplyLaced::A(2)).unwrap(); // sl(3)
/// assert_eq!(g2.dim(), 8);
/// assert!(g2.is_semisimple());
/// assert_eq!(chevalley(SimplyLaced::E(8)).unwrap().dim(), 248);
/// ```
pub fn chevalley(kind: SimplyLaced) -> Option<Algebra> {
    let a = kind.cartan_matrix()?;
    let r = a.len();
    let pos = positive_roots(&a);
    let np = pos.len();
    // Index of each root (positive i, negative np + i) and of the Cartan elements 2 np + i.
    let mut index: BTreeMap<Vec<i64>, usize> = BTreeMap::new();
    for (i, p) in pos.iter().enumerate() {
        index.insert(p.clone(), i);
        index.insert(p.iter().map(|x| -x).collect(), np + i);
    }
    let root = |k: usize| -> Vec<i64> {
        if k < np {
            pos[k].clone()
        } else {
            pos[k - np].iter().map(|x| -x).collect()
        }
    };
    // ε(α, β) = Π ε(α_i, α_j)^{a_i b_j}: −1 on the diagonal, (−1)^{A_ij} for i < j, 1 for i > j.
    let eps = |x: &[i64], y: &[i64]| -> i64 {
        let mut e = 0i64;
        for i in 0..r {
            for j in i..r {
                let s = if i == j { 1 } else { a[i][j].rem_euclid(2) };
                e += x[i] * y[j] * s;
            }
        }
        if e.rem_euclid(2) == 0 {
            1
        } else {
            -1
        }
    };
    // The basis element of a root is s E_α with s = 1 for positive roots and s = −1 for negative
    // ones (f_α = −E_{−α}), so that [e_α, f_α] = h_α.
    let sign = |k: usize| if k < np { 1 } else { -1 };
    let mut names: Vec<String> = (1..=np).map(|i| format!("e{i}")).collect();
    names.extend((1..=np).map(|i| format!("f{i}")));
    names.extend((1..=r).map(|i| format!("h{i}")));
    let mut brackets: Vec<(usize, usize, SparseVec)> = Vec::new();
    for x in 0..2 * np {
        let ax = root(x);
        for y in x + 1..2 * np {
            let ay = root(y);
            let sum: Vec<i64> = ax.iter().zip(&ay).map(|(p, q)| p + q).collect();
            let s = sign(x) * sign(y);
            if sum.iter().all(|v| *v == 0) {
                // [E_α, E_{−α}] = −α, so [s_x E_α, s_y E_{−α}] = −s_x s_y Σ a_i h_i.
                let v = ax
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| **c != 0)
                    .map(|(i, c)| (2 * np + i, Rational::from(-s * c)))
                    .collect();
                brackets.push((x, y, canonicalize(v)));
            } else if let Some(&z) = index.get(&sum) {
                let c = s * eps(&ax, &ay) * sign(z);
                brackets.push((x, y, vec![(z, Rational::from(c))]));
            }
        }
        for i in 0..r {
            let simple: Vec<i64> = (0..r).map(|j| i64::from(i == j)).collect();
            let w = form(&a, &ax, &simple);
            if w != 0 {
                brackets.push((2 * np + i, x, vec![(x, Rational::from(w))]));
            }
        }
    }
    match Algebra::from_brackets(names, brackets) {
        Ok(g) => Some(g),
        // The Frenkel–Kac cocycle gives a Lie algebra for every simply-laced type; the tests build
        // each type and compare it with its classical form.
        Err(e) => unreachable!("the Chevalley basis of {kind:?} failed to build: {e}"),
    }
}

/// A Cartan type, simply laced or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CartanType {
    /// A_n = sl(n + 1), n ≥ 1.
    A(usize),
    /// B_n = so(2n + 1), n ≥ 2.
    B(usize),
    /// C_n = sp(2n), n ≥ 2 (C_2 is B_2; both are accepted).
    C(usize),
    /// D_n = so(2n), n ≥ 4.
    D(usize),
    /// E_6, E_7, E_8.
    E(usize),
    /// F_4 (the field is 4).
    F(usize),
    /// G_2 (the field is 2).
    G(usize),
}

impl CartanType {
    /// The dimension of the algebra, or `None` when the type does not exist.
    pub fn dim(&self) -> Option<usize> {
        Some(match *self {
            CartanType::A(n) if n >= 1 => n * (n + 2),
            CartanType::B(n) | CartanType::C(n) if n >= 2 => n * (2 * n + 1),
            CartanType::D(n) if n >= 4 => n * (2 * n - 1),
            CartanType::E(6) => 78,
            CartanType::E(7) => 133,
            CartanType::E(8) => 248,
            CartanType::F(4) => 52,
            CartanType::G(2) => 14,
            _ => return None,
        })
    }

    /// The simply-laced type it is folded from and the orbits of the diagram automorphism on the
    /// nodes (singletons for a simply-laced type).
    fn folding(&self) -> Option<(SimplyLaced, Vec<Vec<usize>>)> {
        self.dim()?;
        let singletons = |r: usize| (0..r).map(|i| vec![i]).collect();
        Some(match *self {
            CartanType::A(n) => (SimplyLaced::A(n), singletons(n)),
            CartanType::D(n) => (SimplyLaced::D(n), singletons(n)),
            CartanType::E(n) => (SimplyLaced::E(n), singletons(n)),
            // B2 = C2: sp(4) in sl(4).
            CartanType::B(2) => return CartanType::C(2).folding(),
            // so(2n + 2) ⊃ so(2n + 1): the two end nodes of D_{n+1} swapped.
            CartanType::B(n) => {
                let mut o: Vec<Vec<usize>> = (0..n - 1).map(|i| vec![i]).collect();
                o.push(vec![n - 1, n]);
                (SimplyLaced::D(n + 1), o)
            }
            // sl(2n) ⊃ sp(2n): the diagram of A_{2n−1} flipped.
            CartanType::C(n) => {
                let mut o: Vec<Vec<usize>> = (0..n - 1).map(|i| vec![i, 2 * n - 2 - i]).collect();
                o.push(vec![n - 1]);
                (SimplyLaced::A(2 * n - 1), o)
            }
            // E6 ⊃ F4: nodes 1 ↔ 6 and 3 ↔ 5 (Bourbaki) swapped.
            CartanType::F(_) => (
                SimplyLaced::E(6),
                vec![vec![0, 5], vec![2, 4], vec![3], vec![1]],
            ),
            // so(8) ⊃ G2: triality on the three outer nodes of D4.
            CartanType::G(_) => (SimplyLaced::D(4), vec![vec![0, 2, 3], vec![1]]),
        })
    }
}

/// The simple Lie algebra of a Cartan type in a basis of root vectors: for a simply-laced type
/// the Chevalley basis of [`chevalley`]; otherwise the fixed points of a diagram automorphism of
/// the simply-laced algebra it folds from (B_n in D_{n+1}, C_n in A_{2n−1}, F_4 in E_6, G_2 in
/// D_4), generated by the orbit sums `x_o = Σ_{i∈o} e_i`, `y_o = Σ_{i∈o} f_i`. The basis is `e1, …,
/// eN` (the positive root vectors, iterated brackets `[x_o, …]` by height), `f1, …, fN` (the
/// same brackets of the `y_o`) and `h1, …, hr` (`h_o = [x_o, y_o]`); every `h_o` acts diagonally,
/// so the basis is graded by the root lattice. Outside the simply-laced types the structure
/// constants are rationals (the root vectors are not normalised to a Chevalley basis).
///
/// ```
/// use lie_core::chevalley::{simple, CartanType};
/// let g2 = simple(CartanType::G(2)).unwrap();
/// assert_eq!(g2.dim(), 14);
/// assert!(g2.is_semisimple());
/// assert_eq!(g2.diagonal_elements().len(), 2);
/// ```
pub fn simple(kind: CartanType) -> Option<Algebra> {
    let (base, orbits) = kind.folding()?;
    let g = chevalley(base)?;
    if orbits.iter().all(|o| o.len() == 1) {
        return Some(g);
    }
    let a = base.cartan_matrix()?;
    let pos = positive_roots(&a);
    let np = pos.len();
    let simple_index = |i: usize| {
        pos.iter()
            .position(|p| p.iter().enumerate().all(|(j, c)| *c == i64::from(i == j)))
            .expect("every simple root is a positive root")
    };
    let r = orbits.len();
    let sum = |shift: usize, o: &[usize]| -> SparseVec {
        canonicalize(
            o.iter()
                .map(|&i| (shift + simple_index(i), Rational::ONE))
                .collect(),
        )
    };
    let xs: Vec<SparseVec> = orbits.iter().map(|o| sum(0, o)).collect();
    let ys: Vec<SparseVec> = orbits.iter().map(|o| sum(np, o)).collect();
    // The root vectors of one sign: level by level, [x_o, v] for each v of the level before,
    // one per new weight (the root spaces of a simple algebra are lines).
    let roots = |gens: &[SparseVec]| -> Vec<(Vec<i64>, SparseVec)> {
        let unit = |o: usize| -> Vec<i64> { (0..r).map(|j| i64::from(j == o)).collect() };
        let mut all: Vec<(Vec<i64>, SparseVec)> =
            (0..r).map(|o| (unit(o), gens[o].clone())).collect();
        let mut level = all.clone();
        while !level.is_empty() {
            let mut next: Vec<(Vec<i64>, SparseVec)> = Vec::new();
            for (w, v) in &level {
                for (o, x) in gens.iter().enumerate() {
                    let u = g.bracket_sparse(x, v);
                    let w2: Vec<i64> = w.iter().zip(unit(o)).map(|(p, q)| p + q).collect();
                    if !u.is_empty()
                        && !all.iter().any(|(w, _)| *w == w2)
                        && !next.iter().any(|(w, _)| *w == w2)
                    {
                        next.push((w2, u));
                    }
                }
            }
            all.extend(next.iter().cloned());
            level = next;
        }
        all.sort_by(|x, y| by_height(&x.0, &y.0));
        all
    };
    let positive = roots(&xs);
    let negative = roots(&ys);
    let hs: Vec<SparseVec> = xs
        .iter()
        .zip(&ys)
        .map(|(x, y)| g.bracket_sparse(x, y))
        .collect();
    let basis: Vec<SparseVec> = positive
        .into_iter()
        .map(|p| p.1)
        .chain(negative.into_iter().map(|p| p.1))
        .chain(hs)
        .collect();
    let nf = basis.len();
    if Some(nf) != kind.dim() {
        unreachable!("folding {base:?} gave dimension {nf}, not that of {kind:?}");
    }
    let mut e = crate::linalg::Echelon::with_tracking(g.dim());
    for v in &basis {
        if !e.insert(v.clone()) {
            unreachable!("the root vectors of {kind:?} are linearly independent");
        }
    }
    let half = (nf - r) / 2;
    let mut names: Vec<String> = (1..=half).map(|i| format!("e{i}")).collect();
    names.extend((1..=half).map(|i| format!("f{i}")));
    names.extend((1..=r).map(|i| format!("h{i}")));
    let mut brackets: Vec<(usize, usize, SparseVec)> = Vec::new();
    for x in 0..nf {
        for y in x + 1..nf {
            let u = g.bracket_sparse(&basis[x], &basis[y]);
            if u.is_empty() {
                continue;
            }
            match e.coordinates(&u) {
                Some(c) => brackets.push((x, y, c)),
                None => unreachable!("the fixed points of {kind:?} are closed under the bracket"),
            }
        }
    }
    match Algebra::from_brackets(names, brackets) {
        Ok(h) => Some(h),
        Err(err) => unreachable!("the basis of {kind:?} failed to build: {err}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_counts_are_the_known_ones() {
        for (kind, roots, dim) in [
            (SimplyLaced::A(1), 1, 3),
            (SimplyLaced::A(4), 10, 24),
            (SimplyLaced::D(4), 12, 28),
            (SimplyLaced::D(5), 20, 45),
            (SimplyLaced::E(6), 36, 78),
            (SimplyLaced::E(7), 63, 133),
            (SimplyLaced::E(8), 120, 248),
        ] {
            let a = kind.cartan_matrix().unwrap();
            assert_eq!(positive_roots(&a).len(), roots, "{kind:?}");
            let g = chevalley(kind).unwrap();
            assert_eq!(g.dim(), dim, "{kind:?}");
        }
        assert!(chevalley(SimplyLaced::D(3)).is_none());
        assert!(chevalley(SimplyLaced::E(9)).is_none());
        // The highest root of E8 is 2α1 + 3α2 + 4α3 + 6α4 + 5α5 + 4α6 + 3α7 + 2α8 (Bourbaki).
        let e8 = positive_roots(&SimplyLaced::E(8).cartan_matrix().unwrap());
        assert_eq!(e8.last().unwrap(), &vec![2, 3, 4, 6, 5, 4, 3, 2]);
    }

    #[test]
    fn the_chevalley_basis_of_a_n_is_sl_n_plus_one() {
        // Semisimple of the right dimension, with the Killing form of sl(n + 1): the trace form
        // 2(n + 1) tr(XY) on h, which on the simple coroots is 2(n + 1) times the Cartan matrix.
        for n in 1..=4 {
            let g = chevalley(SimplyLaced::A(n)).unwrap();
            assert!(g.is_semisimple());
            let k = g.killing_form();
            let np = n * (n + 1) / 2;
            let a = SimplyLaced::A(n).cartan_matrix().unwrap();
            for (i, row) in a.iter().enumerate() {
                for (j, aij) in row.iter().enumerate() {
                    let want = Rational::from(2 * (n as i64 + 1) * aij);
                    assert_eq!(k.get(2 * np + i, 2 * np + j), &want, "A{n} ({i}, {j})");
                }
            }
        }
    }

    #[test]
    fn the_folded_types_are_the_known_algebras() {
        for kind in [
            CartanType::G(2),
            CartanType::F(4),
            CartanType::B(2),
            CartanType::B(3),
            CartanType::C(3),
            CartanType::A(3),
            CartanType::E(6),
        ] {
            let g = simple(kind).unwrap();
            assert_eq!(Some(g.dim()), kind.dim(), "{kind:?}");
            assert!(g.is_semisimple(), "{kind:?}");
            // The centre is 0 and the diagonal elements are as many as the rank.
            assert!(g.center().is_empty(), "{kind:?}");
            let rank = g.diagonal_elements().len();
            let want = match kind {
                CartanType::A(n)
                | CartanType::B(n)
                | CartanType::C(n)
                | CartanType::D(n)
                | CartanType::E(n) => n,
                CartanType::F(_) => 4,
                CartanType::G(_) => 2,
            };
            assert_eq!(rank, want, "{kind:?}");
        }
        assert!(simple(CartanType::G(3)).is_none());
        assert!(simple(CartanType::F(5)).is_none());
    }

    /// The degrees of the basic invariants (Chevalley): G2 has 2 and 6, B3 = so(7) and C3 = sp(6)
    /// have 2, 4 and 6 (here up to degree 4) — found by the Casimir search and its minimal
    /// generators.
    #[test]
    fn the_folded_types_have_the_invariants_of_their_type() {
        use crate::{casimir_generators, PoissonTensor, Sign};
        for (kind, degrees) in [
            (CartanType::G(2), vec![2, 6]),
            (CartanType::B(3), vec![2, 4]),
            (CartanType::C(3), vec![2, 4]),
        ] {
            let g = simple(kind).unwrap();
            let dual: Vec<String> = (0..g.dim()).map(|i| format!("m{i}")).collect();
            let t = PoissonTensor::lie_poisson(&g, Sign::Minus, dual).unwrap();
            let top = *degrees.last().unwrap();
            let c = t.casimirs(top).unwrap();
            let gens = casimir_generators(&c, t.coordinates(), top);
            let mut found: Vec<u32> = gens.iter().filter_map(|p| p.degree()).collect();
            found.sort();
            assert_eq!(found, degrees, "{kind:?}");
        }
    }
}
