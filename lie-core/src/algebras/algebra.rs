//! Finite-dimensional real Lie algebras given by rational structure constants.
//!
//! An [`Algebra`] is always valid once built: names are distinct identifiers, the bracket is
//! antisymmetric, and the Jacobi identity holds. Every constructor that takes user data returns a
//! `Result` whose error names the offending basis element, pair or triple, and the residual.

use std::fmt;

use crate::declare::{declare, indices_found, Declared, Rules};
use crate::linalg::{axpy, canonicalize, sparse_from_dense, Echelon, Matrix, SparseVec};
use crate::origin::{indices_of, Located};
use crate::table::{Table, Upper};
use crate::Rational;

/// A finite-dimensional Lie algebra over ℝ with rational structure constants
/// `[e_i, e_j] = Σ_k c_ij^k e_k` in a named basis.
///
/// ```
/// use lie_core::Algebra;
/// // se(2): [Ω, e_x] = e_y, [Ω, e_y] = -e_x.
/// let se2 = Algebra::builder(["Omega", "Vx", "Vy"])
///     .bracket("Omega", "Vx", &[("Vy", 1)])
///     .bracket("Omega", "Vy", &[("Vx", -1)])
///     .build()
///     .unwrap();
/// assert_eq!(se2.dim(), 3);
/// assert_eq!(se2.display_element(&se2.bracket_basis(1, 0)).to_string(), "-Vy");
/// assert!(se2.is_solvable() && !se2.is_nilpotent());
/// ```
#[derive(Clone, PartialEq, Eq)]
pub struct Algebra {
    names: Vec<String>,
    /// `[e_i, e_j]` for every ordered pair, in one array; shared by the clones (a tensor holds its
    /// algebra, a model both), as it never changes.
    table: std::sync::Arc<Table>,
}

/// One way in which a declared algebra is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AlgebraError {
    /// A basis name is empty or not an identifier.
    BadName {
        /// The name as given.
        name: String,
    },
    /// Two basis elements share a name.
    DuplicateName {
        /// The repeated name.
        name: String,
    },
    /// A bracket or right-hand side names an element that is not in the basis.
    UnknownName {
        /// The unknown name.
        name: String,
        /// The basis, for the message.
        basis: Vec<String>,
    },
    /// A bracket `[a, a]` was given a non-zero value.
    SelfBracket {
        /// The element.
        name: String,
        /// The value given.
        value: String,
    },
    /// A pair was given two values that contradict each other (`[a, b]` and `[b, a]` must be
    /// negatives of each other).
    ConflictingBracket {
        /// First element of the pair.
        a: String,
        /// Second element of the pair.
        b: String,
        /// The value of `[a, b]` given first.
        first: String,
        /// The value of `[a, b]` implied by the second declaration.
        second: String,
    },
    /// Structure constants that are not antisymmetric: `[a, b] ≠ -[b, a]`.
    NotAntisymmetric {
        /// First element.
        a: String,
        /// Second element.
        b: String,
        /// `[a, b] + [b, a]`, which must vanish.
        residual: String,
    },
    /// The Jacobi identity fails on a triple.
    Jacobi(JacobiFailure),
    /// Checking the Jacobi identity would take more than `limit` word operations (long
    /// coefficients cost the square of their length).
    TooMuchWork {
        /// The budget.
        limit: u64,
    },
    /// Data of the wrong size (structure-constant arrays, matrices, elements).
    Shape {
        /// What was being read.
        what: String,
        /// The size expected.
        expected: usize,
        /// The size found.
        found: usize,
    },
    /// A basis matrix is a linear combination of the ones before it.
    LinearlyDependent {
        /// The dependent element.
        name: String,
    },
    /// Matrices given as a representation fail `ρ([a, b]) = [ρ(a), ρ(b)]`.
    NotARepresentation {
        /// First element.
        a: String,
        /// Second element.
        b: String,
        /// The first element's index in the basis.
        i: usize,
        /// The second element's index in the basis.
        j: usize,
    },
    /// The commutator of two basis matrices leaves their span.
    NotClosed {
        /// First element.
        a: String,
        /// Second element.
        b: String,
    },
}

/// A triple on which the Jacobi identity fails, with the residual
/// `[[a,b],c] + [[b,c],a] + [[c,a],b]` written in the basis.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JacobiFailure {
    /// The three basis elements, in increasing basis order.
    pub triple: [String; 3],
    /// The residual, printed in the basis (never `0`).
    pub residual: String,
}

impl fmt::Display for JacobiFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = &self.triple;
        write!(
            f,
            "the Jacobi identity fails for ({a}, {b}, {c}): [[{a}, {b}], {c}] + [[{b}, {c}], {a}] + [[{c}, {a}], {b}] = {} (it must be 0)",
            self.residual
        )
    }
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::BadName { name } => write!(
                f,
                "`{name}` is not a valid basis name; use an identifier like `e1` or `Omega`"
            ),
            AlgebraError::DuplicateName { name } => {
                write!(f, "the basis name `{name}` is used twice; names must be distinct")
            }
            AlgebraError::UnknownName { name, basis } => write!(
                f,
                "`{name}` is not a basis element; the basis is {}",
                basis.join(", ")
            ),
            AlgebraError::SelfBracket { name, value } => write!(
                f,
                "[{name}, {name}] is given as {value}, but the bracket of an element with itself is 0"
            ),
            AlgebraError::ConflictingBracket { a, b, first, second } => write!(
                f,
                "[{a}, {b}] is given twice with different values: {first} and {second} (remember [{b}, {a}] = -[{a}, {b}])"
            ),
            AlgebraError::NotAntisymmetric { a, b, residual } => write!(
                f,
                "the structure constants are not antisymmetric: [{a}, {b}] + [{b}, {a}] = {residual} (it must be 0)"
            ),
            AlgebraError::Jacobi(j) => write!(f, "{j}"),
            AlgebraError::TooMuchWork { limit } => write!(
                f,
                "checking the Jacobi identity would take more than {limit} word operations (exact products of coefficients cost the square of their length); declare the algebra in a basis with shorter coefficients"
            ),
            AlgebraError::Shape {
                what,
                expected,
                found,
            } => write!(f, "{what} has size {found}, expected {expected}"),
            AlgebraError::LinearlyDependent { name } => write!(
                f,
                "the matrix of `{name}` is a linear combination of the matrices before it; a basis must be linearly independent"
            ),
            AlgebraError::NotARepresentation { a, b, .. } => write!(
                f,
                "the matrices are not a representation: ρ([{a}, {b}]) differs from [ρ({a}), ρ({b})]"
            ),
            AlgebraError::NotClosed { a, b } => write!(
                f,
                "the commutator of the matrices of `{a}` and `{b}` is not in their span; the matrices do not close under the commutator"
            ),
        }
    }
}

impl std::error::Error for AlgebraError {}

/// All the errors found in a declaration, in the order they were found (several mistakes are
/// reported together).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AlgebraErrors(pub Vec<AlgebraError>);

impl AlgebraErrors {
    /// The errors.
    pub fn errors(&self) -> &[AlgebraError] {
        &self.0
    }
}

impl fmt::Display for AlgebraErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for AlgebraErrors {}

impl From<AlgebraError> for AlgebraErrors {
    fn from(e: AlgebraError) -> AlgebraErrors {
        AlgebraErrors(vec![e])
    }
}

/// True for an identifier: a letter or `_`, then letters, digits or `_`.
pub fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_alphanumeric() || ch == '_')
}

pub(crate) fn check_names(names: &[String]) -> Vec<AlgebraError> {
    let mut errs = Vec::new();
    for (i, n) in names.iter().enumerate() {
        if !is_identifier(n) {
            errs.push(AlgebraError::BadName { name: n.clone() });
        } else if names[..i].contains(n) {
            errs.push(AlgebraError::DuplicateName { name: n.clone() });
        }
    }
    errs
}

/// Prints a sparse vector in a named basis: `2*Vx - 1/2*Vy`, or `0`.
pub(crate) fn format_sparse(v: &[(usize, Rational)], names: &[String]) -> String {
    if v.is_empty() {
        return "0".to_string();
    }
    let mut s = String::new();
    for (k, (i, c)) in v.iter().enumerate() {
        let a = c.abs();
        if k == 0 {
            if c.is_negative() {
                s.push('-');
            }
        } else if c.is_negative() {
            s.push_str(" - ");
        } else {
            s.push_str(" + ");
        }
        if !a.is_one() {
            s.push_str(&format!("{a}*"));
        }
        s.push_str(&names[*i]);
    }
    s
}

/// `[a, b] = Σ c * e` as declared: the two names and the `(name, coefficient)` terms.
type DeclaredBracket = (String, String, Vec<(String, Rational)>);

/// A declaration of an algebra by its brackets, checked when built (see [`Algebra::builder`]).
#[derive(Clone, Debug)]
pub struct AlgebraBuilder {
    names: Vec<String>,
    brackets: Vec<DeclaredBracket>,
}

impl AlgebraBuilder {
    /// Declares `[a, b] = Σ c * e` from `(name, coefficient)` pairs with integer coefficients.
    pub fn bracket(mut self, a: &str, b: &str, rhs: &[(&str, i64)]) -> AlgebraBuilder {
        self.brackets.push((
            a.to_string(),
            b.to_string(),
            rhs.iter()
                .map(|(n, c)| (n.to_string(), Rational::from(*c)))
                .collect(),
        ));
        self
    }

    /// Declares `[a, b] = Σ c * e` with rational coefficients.
    pub fn bracket_rational(
        mut self,
        a: &str,
        b: &str,
        rhs: impl IntoIterator<Item = (String, Rational)>,
    ) -> AlgebraBuilder {
        self.brackets
            .push((a.to_string(), b.to_string(), rhs.into_iter().collect()));
        self
    }

    /// Checks the declaration (names, antisymmetry, agreement of repeated brackets, Jacobi) and
    /// builds the algebra, or returns every error found.
    pub fn build(self) -> Result<Algebra, AlgebraErrors> {
        let mut errs = check_names(&self.names);
        let index = |n: &str, errs: &mut Vec<AlgebraError>| -> Option<usize> {
            let i = self.names.iter().position(|x| x == n);
            if i.is_none() {
                errs.push(AlgebraError::UnknownName {
                    name: n.to_string(),
                    basis: self.names.clone(),
                });
            }
            i
        };
        let mut given: Vec<(usize, usize, SparseVec)> = Vec::new();
        for (a, b, rhs) in &self.brackets {
            let (ia, ib) = (index(a, &mut errs), index(b, &mut errs));
            let mut terms = Vec::new();
            let mut ok = true;
            for (n, c) in rhs {
                match index(n, &mut errs) {
                    Some(k) => terms.push((k, c.clone())),
                    None => ok = false,
                }
            }
            if let (Some(i), Some(j), true) = (ia, ib, ok) {
                given.push((i, j, canonicalize(terms)));
            }
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        Algebra::from_brackets(self.names, given)
    }
}

impl Algebra {
    /// Starts a declaration over the given basis names.
    pub fn builder<S: Into<String>>(names: impl IntoIterator<Item = S>) -> AlgebraBuilder {
        AlgebraBuilder {
            names: names.into_iter().map(Into::into).collect(),
            brackets: Vec::new(),
        }
    }

    /// An algebra from brackets `(i, j, [e_i, e_j])` by index; pairs not given bracket to zero.
    /// A pair may be given in either order; given twice, the values must agree.
    pub fn from_brackets(
        names: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, SparseVec)>,
    ) -> Result<Algebra, AlgebraErrors> {
        Algebra::from_brackets_at(names, brackets.into_iter().map(|(i, j, v)| (i, j, v, ())))
            .map_err(|e| AlgebraErrors(e.into_iter().map(|l| l.error).collect()))
    }

    /// [`Algebra::from_brackets`] with the caller's origin of each declared bracket (a span, a
    /// line): every error comes back with the origin of the declaration it is about. A self
    /// bracket, a conflicting repeat or an index out of range is located at its own declaration;
    /// a Jacobi failure on `(a, b, c)` at the first declared of `[a, b]`, `[b, c]`, `[a, c]`
    /// (see [`crate::PairOrigins::of_triple`]); a bad basis name at none.
    pub fn from_brackets_at<O: Clone>(
        names: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, SparseVec, O)>,
    ) -> Result<Algebra, Vec<Located<AlgebraError, O>>> {
        Algebra::from_brackets_at_within(names, brackets, u64::MAX)
    }

    /// [`Algebra::from_brackets_at`] with the Jacobi check held to `limit` word operations
    /// ([`Algebra::check_jacobi_within`]); past it, [`AlgebraError::TooMuchWork`].
    pub fn from_brackets_at_within<O: Clone>(
        names: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, SparseVec, O)>,
        limit: u64,
    ) -> Result<Algebra, Vec<Located<AlgebraError, O>>> {
        let n = names.len();
        let shape = |i: usize, j: usize, v: &[(usize, Rational)]| {
            (i >= n || j >= n || v.iter().any(|(k, _)| *k >= n)).then(|| AlgebraError::Shape {
                what: "a bracket index".to_string(),
                expected: n,
                found: indices_found(i, j, v),
            })
        };
        let format = |v: &[(usize, Rational)]| format_sparse(v, &names);
        let rules = Rules {
            basis: &names,
            names: &names,
            shape: &shape,
            format: &format,
        };
        let Declared { upper, firsts } = declare(&rules, brackets)?;
        let alg = Algebra {
            names,
            table: std::sync::Arc::new(upper.into_table()),
        };
        let fails = alg.check_jacobi_within(limit).map_err(|_| {
            vec![Located {
                error: AlgebraError::TooMuchWork { limit },
                origin: None,
            }]
        })?;
        if fails.is_empty() {
            return Ok(alg);
        }
        Err(firsts.locate(
            fails
                .into_iter()
                .map(|j| (indices_of(&alg.names, &j.triple), AlgebraError::Jacobi(j))),
        ))
    }

    /// An algebra from a dense array `c[i][j][k] = c_ij^k`, checked for antisymmetry and Jacobi.
    pub fn from_structure_constants(
        names: Vec<String>,
        c: &[Vec<Vec<Rational>>],
    ) -> Result<Algebra, AlgebraErrors> {
        let n = names.len();
        let mut errs = check_names(&names);
        if c.len() != n
            || c.iter()
                .any(|r| r.len() != n || r.iter().any(|v| v.len() != n))
        {
            errs.push(AlgebraError::Shape {
                what: "the structure-constant array".to_string(),
                expected: n,
                found: c.len(),
            });
            return Err(AlgebraErrors(errs));
        }
        let mut upper = Upper::new(n, 0);
        for i in 0..n {
            for j in i..n {
                let v = sparse_from_dense(&c[i][j]);
                let s = axpy(&v, &Rational::ONE, &sparse_from_dense(&c[j][i]));
                if !s.is_empty() {
                    errs.push(AlgebraError::NotAntisymmetric {
                        a: names[i].clone(),
                        b: names[j].clone(),
                        residual: format_sparse(&s, &names),
                    });
                } else if i < j && !v.is_empty() {
                    upper.set(i, j, v);
                }
            }
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        Algebra {
            names,
            table: std::sync::Arc::new(upper.into_table()),
        }
        .validated()
    }

    /// The algebra spanned by the given square matrices under the commutator `[X, Y] = XY - YX`.
    /// The structure constants are found exactly; it is an error when the matrices are linearly
    /// dependent or their span does not close.
    pub fn from_matrices(
        names: Vec<String>,
        matrices: &[Matrix],
    ) -> Result<Algebra, AlgebraErrors> {
        let n = names.len();
        let mut errs = check_names(&names);
        if matrices.len() != n {
            errs.push(AlgebraError::Shape {
                what: "the list of matrices".to_string(),
                expected: n,
                found: matrices.len(),
            });
        }
        let m = matrices.first().map_or(0, Matrix::nrows);
        for (k, a) in matrices.iter().enumerate() {
            if a.nrows() != m || a.ncols() != m {
                errs.push(AlgebraError::Shape {
                    what: format!("the matrix of `{}`", names.get(k).map_or("?", |s| s)),
                    expected: m,
                    found: a.nrows().max(a.ncols()),
                });
            }
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        // Sparse forms (row, col, value) of each matrix and flattened vectors.
        let sparse: Vec<Vec<(usize, usize, Rational)>> = matrices
            .iter()
            .map(|a| {
                let mut v = Vec::new();
                for i in 0..m {
                    for j in 0..m {
                        let x = a.get(i, j);
                        if !x.is_zero() {
                            v.push((i, j, x.clone()));
                        }
                    }
                }
                v
            })
            .collect();
        let mut span = Echelon::with_tracking(m * m);
        for (k, a) in matrices.iter().enumerate() {
            if !span.insert(sparse_from_dense(a.as_slice())) {
                errs.push(AlgebraError::LinearlyDependent {
                    name: names[k].clone(),
                });
            }
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        let mut brackets = Vec::new();
        // Index of the nonzero entries of each matrix by row, for the products.
        for i in 0..n {
            for j in i + 1..n {
                let mut entries = Vec::new();
                for (r, c, x) in &sparse[i] {
                    for (r2, c2, y) in &sparse[j] {
                        if c == r2 {
                            entries.push((r * m + c2, x * y));
                        }
                        if c2 == r {
                            entries.push((r2 * m + c, -(x * y)));
                        }
                    }
                }
                let comm = canonicalize(entries);
                if comm.is_empty() {
                    continue;
                }
                match span.coordinates(&comm) {
                    Some(coords) => brackets.push((i, j, coords)),
                    None => errs.push(AlgebraError::NotClosed {
                        a: names[i].clone(),
                        b: names[j].clone(),
                    }),
                }
            }
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        // A matrix commutator satisfies Jacobi; the check is kept as a guard all the same.
        Algebra::from_brackets(names, brackets)
    }

    /// An algebra from brackets by index without the Jacobi check (antisymmetry is still imposed:
    /// only the pairs `i < j` are read). For callers that have already checked the data, such as
    /// constructions that preserve the Jacobi identity; [`Algebra::check_jacobi`] verifies it.
    pub fn from_brackets_unchecked(
        names: Vec<String>,
        brackets: impl IntoIterator<Item = (usize, usize, SparseVec)>,
    ) -> Algebra {
        let mut upper = Upper::new(names.len(), 0);
        for (i, j, v) in brackets {
            if i < j {
                upper.set(i, j, canonicalize(v));
            }
        }
        Algebra {
            names,
            table: std::sync::Arc::new(upper.into_table()),
        }
    }

    fn validated(self) -> Result<Algebra, AlgebraErrors> {
        let fails = self.check_jacobi();
        if fails.is_empty() {
            Ok(self)
        } else {
            Err(AlgebraErrors(
                fails.into_iter().map(AlgebraError::Jacobi).collect(),
            ))
        }
    }

    /// The dimension.
    pub fn dim(&self) -> usize {
        self.names.len()
    }

    /// The basis names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The index of a basis element by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// `[e_i, e_j]` as a sparse vector. Panics when an index is out of range.
    pub fn bracket_basis(&self, i: usize, j: usize) -> &[(usize, Rational)] {
        self.table.cell(i, j)
    }

    /// The table: `[e_i, e_j]` for every ordered pair.
    pub(crate) fn table(&self) -> &Table {
        &self.table
    }

    /// The structure constant `c_ij^k`.
    pub fn structure_constant(&self, i: usize, j: usize, k: usize) -> Rational {
        self.bracket_basis(i, j)
            .iter()
            .find(|(l, _)| *l == k)
            .map_or(Rational::ZERO, |(_, c)| c.clone())
    }

    /// The non-zero brackets `[e_i, e_j]` with `i < j`.
    pub fn nonzero_brackets(&self) -> impl Iterator<Item = (usize, usize, &[(usize, Rational)])> {
        let n = self.dim();
        (0..n).flat_map(move |i| {
            (i + 1..n).filter_map(move |j| {
                let v = self.bracket_basis(i, j);
                (!v.is_empty()).then_some((i, j, v))
            })
        })
    }

    /// The bracket of two sparse elements.
    pub fn bracket_sparse(&self, x: &[(usize, Rational)], y: &[(usize, Rational)]) -> SparseVec {
        let mut acc = Vec::new();
        for (i, a) in x {
            for (j, b) in y {
                if i == j {
                    continue;
                }
                let ab = a * b;
                for (k, c) in self.bracket_basis(*i, *j) {
                    acc.push((*k, &ab * c));
                }
            }
        }
        canonicalize(acc)
    }

    /// The bracket of two elements given by their coordinates; `None` when a length is wrong.
    pub fn bracket(&self, x: &[Rational], y: &[Rational]) -> Option<Vec<Rational>> {
        let n = self.dim();
        if x.len() != n || y.len() != n {
            return None;
        }
        let mut out = vec![Rational::ZERO; n];
        for (k, v) in self.bracket_sparse(&sparse_from_dense(x), &sparse_from_dense(y)) {
            out[k] = v;
        }
        Some(out)
    }

    /// The matrix of `ad_x = [x, ·]` in the basis (column `j` is `[x, e_j]`); `None` when the
    /// length of `x` is wrong.
    pub fn ad(&self, x: &[Rational]) -> Option<Matrix> {
        let n = self.dim();
        if x.len() != n {
            return None;
        }
        let mut m = Matrix::zeros(n, n);
        for (i, a) in x.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for j in 0..n {
                for (k, c) in self.bracket_basis(i, j) {
                    let mut v = m.get(*k, j).clone();
                    v.add_mul(a, c);
                    m.set(*k, j, v);
                }
            }
        }
        Some(m)
    }

    /// The matrix of `ad_{e_i}`.
    pub fn ad_basis(&self, i: usize) -> Matrix {
        let mut e = vec![Rational::ZERO; self.dim()];
        e[i] = Rational::ONE;
        self.ad(&e).expect("length matches")
    }

    /// The matrix of `e_i` in the coadjoint representation, `−ad_{e_i}ᵀ` (on the dual basis).
    pub fn coad_basis(&self, i: usize) -> Matrix {
        let t = self.ad_basis(i).transpose();
        let n = self.dim();
        let mut m = Matrix::zeros(n, n);
        for r in 0..n {
            for c in 0..n {
                m.set(r, c, -t.get(r, c));
            }
        }
        m
    }

    /// Every triple `i < j < k` on which the Jacobi identity fails, with its residual.
    ///
    /// The identity is checked as `ad` being a homomorphism: for each pair `i < j` and each
    /// `k > j` that can contribute, `[e_i, [e_j, e_k]] - [e_j, [e_i, e_k]] - [[e_i, e_j], e_k]`
    /// must vanish. The terms are expanded from the non-zero structure constants alone, so the
    /// cost follows the number of non-zero products rather than `n³`; a table of small
    /// constants is checked in machine integers (after clearing denominators, with a proven bound
    /// on every sum), any other in exact rationals.
    pub fn check_jacobi(&self) -> Vec<JacobiFailure> {
        self.check_jacobi_within(u64::MAX)
            .expect("an unlimited check always finishes")
    }

    /// [`Algebra::check_jacobi`] within a budget of `limit` word operations (each product of
    /// structure constants costs the square of the words its factors take); past it, the work
    /// spent so far is returned as the error. Short coefficients cost 1 per product.
    pub fn check_jacobi_within(&self, limit: u64) -> Result<Vec<JacobiFailure>, u64> {
        crate::jacobi::failures(&self.names, &self.table, limit)
    }

    /// A printable form of an element given as a sparse vector (`2*Vx - Vy`, or `0`).
    pub fn display_element<'a>(&'a self, x: &'a [(usize, Rational)]) -> impl fmt::Display + 'a {
        struct D<'a>(&'a [(usize, Rational)], &'a [String]);
        impl fmt::Display for D<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(&format_sparse(self.0, self.1))
            }
        }
        D(x, &self.names)
    }

    /// The same algebra with its basis renamed; the names are checked.
    pub fn renamed<S: Into<String>>(
        &self,
        names: impl IntoIterator<Item = S>,
    ) -> Result<Algebra, AlgebraErrors> {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        let mut errs = check_names(&names);
        if names.len() != self.dim() {
            errs.push(AlgebraError::Shape {
                what: "the list of new names".to_string(),
                expected: self.dim(),
                found: names.len(),
            });
        }
        if !errs.is_empty() {
            return Err(AlgebraErrors(errs));
        }
        Ok(Algebra {
            names,
            table: self.table.clone(),
        })
    }
}

impl fmt::Debug for Algebra {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self}")
    }
}

/// Prints the algebra as its basis and non-zero brackets, one per line.
impl fmt::Display for Algebra {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "basis {};", self.names.join(", "))?;
        for (i, j, v) in self.nonzero_brackets() {
            writeln!(
                f,
                "[{}, {}] = {};",
                self.names[i],
                self.names[j],
                format_sparse(v, &self.names)
            )?;
        }
        Ok(())
    }
}
