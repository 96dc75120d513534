//! Antisymmetric bilinear forms on an algebra, the 2-cocycle condition, and coboundaries.
//!
//! A [`TwoForm`] `C` on an n-dimensional algebra is stored by its values `C(e_i, e_j)` for
//! `i < j`. It is a 2-cocycle when `C([a,b],c) + C([b,c],a) + C([c,a],b) = 0` for all `a, b, c`,
//! and a coboundary when `C(a, b) = λ([a, b])` for some `λ ∈ g*`. Wedges follow the determinant
//! convention: `(e_x* ∧ e_y*)(a, b) = a_x b_y - a_y b_x`.

use std::collections::BTreeMap;
use std::fmt;

use crate::algebra::format_sparse;
use crate::linalg::{Echelon, SparseVec};
use crate::origin::{indices_of, Located, PairOrigins};
use crate::{Algebra, Rational};

/// The index of the pair `(i, j)`, `i < j`, among the `n(n-1)/2` pairs in lexicographic order.
pub fn pair_index(i: usize, j: usize, n: usize) -> usize {
    debug_assert!(i < j && j < n);
    i * n - i * (i + 1) / 2 + (j - i - 1)
}

/// The pairs `(i, j)`, `i < j`, in the order of [`pair_index`].
pub fn pairs(n: usize) -> Vec<(usize, usize)> {
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .collect()
}

/// An antisymmetric bilinear form on an n-dimensional algebra.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct TwoForm {
    dim: usize,
    /// `C(e_i, e_j)` for `i < j`, non-zero values only.
    values: BTreeMap<(usize, usize), Rational>,
}

/// Why a two-form could not be built or is not a cocycle.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CocycleError {
    /// A pair names an element that is not in the basis.
    UnknownName {
        /// The unknown name.
        name: String,
        /// The basis, for the message.
        basis: Vec<String>,
    },
    /// `C(a, a)` was given a non-zero value; a two-form is antisymmetric.
    SelfPair {
        /// The element.
        name: String,
    },
    /// A pair was given two values that contradict each other.
    Conflicting {
        /// First element.
        a: String,
        /// Second element.
        b: String,
        /// The value given first, printed.
        first: String,
        /// The value implied by the second declaration, printed.
        second: String,
    },
    /// The form lives on an algebra of another dimension.
    Dimension {
        /// The algebra's dimension.
        expected: usize,
        /// The form's dimension.
        found: usize,
    },
    /// The cocycle condition fails on a triple.
    NotCocycle {
        /// The three basis elements, in increasing basis order.
        triple: [String; 3],
        /// `C([a,b],c) + C([b,c],a) + C([c,a],b)`, which must be 0.
        residual: Rational,
    },
}

impl fmt::Display for CocycleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CocycleError::UnknownName { name, basis } => write!(
                f,
                "`{name}` is not a basis element; the basis is {}",
                basis.join(", ")
            ),
            CocycleError::SelfPair { name } => write!(
                f,
                "({name}, {name}) is given a non-zero value, but a cocycle is antisymmetric: C(a, a) = 0"
            ),
            CocycleError::Conflicting { a, b, first, second } => write!(
                f,
                "({a}, {b}) is given twice with different values: {first} and {second} (remember C({b}, {a}) = -C({a}, {b}))"
            ),
            CocycleError::Dimension { expected, found } => write!(
                f,
                "the form is defined on a {found}-dimensional space, but the algebra has dimension {expected}"
            ),
            CocycleError::NotCocycle { triple: [a, b, c], residual } => write!(
                f,
                "not a cocycle: C([{a}, {b}], {c}) + C([{b}, {c}], {a}) + C([{c}, {a}], {b}) = {residual} (it must be 0)"
            ),
        }
    }
}

impl std::error::Error for CocycleError {}

impl TwoForm {
    /// The zero form on an n-dimensional space.
    pub fn zero(dim: usize) -> TwoForm {
        TwoForm {
            dim,
            values: BTreeMap::new(),
        }
    }

    /// A form from values `C(e_a, e_b)` given by basis names of `alg`; pairs may come in either
    /// order, pairs not given are zero.
    pub fn from_names(
        alg: &Algebra,
        values: &[(&str, &str, Rational)],
    ) -> Result<TwoForm, CocycleError> {
        let idx = |n: &str| {
            alg.index(n).ok_or_else(|| CocycleError::UnknownName {
                name: n.to_string(),
                basis: alg.names().to_vec(),
            })
        };
        let mut form = TwoForm::zero(alg.dim());
        let mut seen: BTreeMap<(usize, usize), Rational> = BTreeMap::new();
        for (a, b, v) in values {
            let (i, j) = (idx(a)?, idx(b)?);
            if i == j {
                if !v.is_zero() {
                    return Err(CocycleError::SelfPair {
                        name: a.to_string(),
                    });
                }
                continue;
            }
            let (key, val) = if i < j {
                ((i, j), v.clone())
            } else {
                ((j, i), -v)
            };
            if let Some(old) = seen.get(&key) {
                if *old != val {
                    let (first, second) = if i < j {
                        (old.to_string(), val.to_string())
                    } else {
                        ((-old).to_string(), v.to_string())
                    };
                    return Err(CocycleError::Conflicting {
                        a: a.to_string(),
                        b: b.to_string(),
                        first,
                        second,
                    });
                }
            }
            seen.insert(key, val.clone());
            form.set(key.0, key.1, val);
        }
        Ok(form)
    }

    /// A form from a vector indexed by pairs (see [`pair_index`]).
    pub fn from_pair_vector(dim: usize, v: &[(usize, Rational)]) -> TwoForm {
        let ps = pairs(dim);
        let mut f = TwoForm::zero(dim);
        for (p, c) in v {
            let (i, j) = ps[*p];
            f.set(i, j, c.clone());
        }
        f
    }

    /// The vector of values indexed by pairs (see [`pair_index`]).
    pub fn to_pair_vector(&self) -> SparseVec {
        self.values
            .iter()
            .map(|(&(i, j), c)| (pair_index(i, j, self.dim), c.clone()))
            .collect()
    }

    /// The wedge `e_i* ∧ e_j*`: value 1 on `(e_i, e_j)`, -1 on `(e_j, e_i)`.
    pub fn wedge(dim: usize, i: usize, j: usize) -> TwoForm {
        let mut f = TwoForm::zero(dim);
        if i != j && i < dim && j < dim {
            f.set(i, j, Rational::ONE);
        }
        f
    }

    /// Sets `C(e_i, e_j) = v` (and so `C(e_j, e_i) = -v`); ignored for `i == j`.
    pub fn set(&mut self, i: usize, j: usize, v: Rational) {
        let (key, v) = match i.cmp(&j) {
            std::cmp::Ordering::Less => ((i, j), v),
            std::cmp::Ordering::Greater => ((j, i), -v),
            std::cmp::Ordering::Equal => return,
        };
        if v.is_zero() {
            self.values.remove(&key);
        } else {
            self.values.insert(key, v);
        }
    }

    /// The dimension of the space the form lives on.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// `C(e_i, e_j)`.
    pub fn get(&self, i: usize, j: usize) -> Rational {
        match i.cmp(&j) {
            std::cmp::Ordering::Less => self.values.get(&(i, j)).cloned().unwrap_or_default(),
            std::cmp::Ordering::Greater => -self.values.get(&(j, i)).cloned().unwrap_or_default(),
            std::cmp::Ordering::Equal => Rational::ZERO,
        }
    }

    /// The non-zero values `C(e_i, e_j)`, `i < j`, in order.
    pub fn values(&self) -> impl Iterator<Item = (usize, usize, &Rational)> {
        self.values.iter().map(|(&(i, j), c)| (i, j, c))
    }

    /// True for the zero form.
    pub fn is_zero(&self) -> bool {
        self.values.is_empty()
    }

    /// `C(x, y)` on sparse elements.
    pub fn eval_sparse(&self, x: &[(usize, Rational)], y: &[(usize, Rational)]) -> Rational {
        let mut s = Rational::ZERO;
        for (i, a) in x {
            for (j, b) in y {
                let c = self.get(*i, *j);
                if !c.is_zero() {
                    s += &(&(a * b) * &c);
                }
            }
        }
        s
    }

    /// `C(x, y)` on elements given by their coordinates.
    pub fn eval(&self, x: &[Rational], y: &[Rational]) -> Rational {
        self.eval_sparse(
            &crate::linalg::sparse_from_dense(x),
            &crate::linalg::sparse_from_dense(y),
        )
    }

    /// `self + f * other`.
    pub fn add_scaled(&self, f: &Rational, other: &TwoForm) -> TwoForm {
        let mut out = self.clone();
        for (i, j, c) in other.values() {
            out.set(i, j, &self.get(i, j) + &(f * c));
        }
        out
    }

    /// Prints the form as a sum of wedges in the names of `alg`: `Vx*∧Vy* - 2 Omega*∧Vx*`.
    pub fn display_wedges(&self, names: &[String]) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut s = String::new();
        for (k, (i, j, c)) in self.values().enumerate() {
            let a = c.abs();
            if k == 0 {
                if c.is_negative() {
                    s.push('-');
                }
            } else {
                s.push_str(if c.is_negative() { " - " } else { " + " });
            }
            if !a.is_one() {
                s.push_str(&format!("{a} "));
            }
            s.push_str(&format!("{}*∧{}*", names[i], names[j]));
        }
        s
    }

    /// The values as `(a, b) = c` entries in the names given, as the spec language writes them.
    pub fn display_pairs(&self, names: &[String]) -> Vec<String> {
        self.values()
            .map(|(i, j, c)| format!("({}, {}) = {c}", names[i], names[j]))
            .collect()
    }
}

/// `C([e_i,e_j],e_k) + C([e_j,e_k],e_i) + C([e_k,e_i],e_j)` as a linear functional of the pair
/// vector of `C` (see [`pair_index`]).
pub(crate) fn coboundary_row(alg: &Algebra, i: usize, j: usize, k: usize) -> SparseVec {
    let n = alg.dim();
    let mut entries = Vec::new();
    for (a, b, c) in [(i, j, k), (j, k, i), (k, i, j)] {
        for (l, x) in alg.bracket_basis(a, b) {
            // C(e_l, e_c)
            match l.cmp(&c) {
                std::cmp::Ordering::Less => entries.push((pair_index(*l, c, n), x.clone())),
                std::cmp::Ordering::Greater => entries.push((pair_index(c, *l, n), -x)),
                std::cmp::Ordering::Equal => {}
            }
        }
    }
    crate::linalg::canonicalize(entries)
}

/// Calls `f(i, j, k)` for every triple `i < j < k` on which some bracket of two of the three
/// elements is non-zero (on the others every cocycle condition holds trivially).
pub(crate) fn for_each_active_triple(alg: &Algebra, mut f: impl FnMut(usize, usize, usize)) {
    let n = alg.dim();
    for i in 0..n {
        for j in i + 1..n {
            let ij = !alg.bracket_basis(i, j).is_empty();
            for k in j + 1..n {
                if ij || !alg.bracket_basis(j, k).is_empty() || !alg.bracket_basis(i, k).is_empty()
                {
                    f(i, j, k);
                }
            }
        }
    }
}

/// A 2-cocycle on an algebra: a [`TwoForm`] that has passed the cocycle check.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Cocycle {
    form: TwoForm,
}

/// Several two-forms on the algebra with basis `names`, declared pair by pair with the caller's
/// origin of each declaration: one form per name in `forms` (the central elements of an
/// extension, say), so a pair's value is one rational per form. Pairs may come in either order;
/// every mistake is gathered, each at its declaration: `(a, a)` given a non-zero value
/// ([`CocycleError::SelfPair`]), a pair given twice with different values
/// ([`CocycleError::Conflicting`], values printed in the names of `forms` when there are
/// several). Returns the forms and the origin of each declared non-zero pair, for
/// [`Cocycle::check_at`].
#[allow(clippy::type_complexity)]
pub fn two_forms_at<O: Clone>(
    names: &[String],
    forms: &[String],
    values: impl IntoIterator<Item = (usize, usize, Vec<Rational>, O)>,
) -> Result<(Vec<TwoForm>, PairOrigins<O>), Vec<Located<CocycleError, O>>> {
    let (n, m) = (names.len(), forms.len());
    let mut out = vec![TwoForm::zero(n); m];
    let mut origins = PairOrigins::new();
    let mut seen: BTreeMap<(usize, usize), Vec<Rational>> = BTreeMap::new();
    let mut errs = Vec::new();
    let show = |v: &[Rational]| {
        if m == 1 {
            v[0].to_string()
        } else {
            let terms: SparseVec = v
                .iter()
                .enumerate()
                .filter(|(_, c)| !c.is_zero())
                .map(|(r, c)| (r, c.clone()))
                .collect();
            format_sparse(&terms, forms)
        }
    };
    for (i, j, mut vals, origin) in values {
        vals.resize(m, Rational::ZERO);
        if i >= n || j >= n {
            errs.push(Located {
                error: CocycleError::Dimension {
                    expected: n,
                    found: i.max(j) + 1,
                },
                origin: Some(origin),
            });
            continue;
        }
        if i == j {
            if vals.iter().any(|v| !v.is_zero()) {
                errs.push(Located {
                    error: CocycleError::SelfPair {
                        name: names[i].clone(),
                    },
                    origin: Some(origin),
                });
            }
            continue;
        }
        let (key, val) = if i < j {
            ((i, j), vals.clone())
        } else {
            ((j, i), vals.iter().map(|v| -v).collect())
        };
        if let Some(old) = seen.get(&key) {
            if *old != val {
                let first: Vec<Rational> = if i < j {
                    old.clone()
                } else {
                    old.iter().map(|v| -v).collect()
                };
                errs.push(Located {
                    error: CocycleError::Conflicting {
                        a: names[i].clone(),
                        b: names[j].clone(),
                        first: show(&first),
                        second: show(&vals),
                    },
                    origin: Some(origin),
                });
            }
            continue;
        }
        if val.iter().any(|v| !v.is_zero()) {
            origins.insert(i, j, origin);
        }
        for (r, v) in val.iter().enumerate() {
            out[r].set(key.0, key.1, v.clone());
        }
        seen.insert(key, val);
    }
    if errs.is_empty() {
        Ok((out, origins))
    } else {
        Err(errs)
    }
}

impl Cocycle {
    /// Checks the cocycle condition of `form` on `alg`, every failing triple located by the
    /// origins of the declared pairs (see [`PairOrigins::of_triple`]).
    pub fn check_at<O: Clone>(
        alg: &Algebra,
        form: TwoForm,
        origins: &PairOrigins<O>,
    ) -> Result<Cocycle, Vec<Located<CocycleError, O>>> {
        let fails = check_cocycle(alg, &form).map_err(|error| {
            vec![Located {
                error,
                origin: None,
            }]
        })?;
        if fails.is_empty() {
            return Ok(Cocycle { form });
        }
        Err(fails
            .into_iter()
            .map(|error| Located {
                origin: match &error {
                    CocycleError::NotCocycle { triple, .. } => {
                        indices_of(alg.names(), triple).and_then(|t| origins.of_triple(t))
                    }
                    _ => None,
                },
                error,
            })
            .collect())
    }

    /// Checks the cocycle condition of `form` on `alg`; the error names the first failing triple.
    pub fn new(alg: &Algebra, form: TwoForm) -> Result<Cocycle, CocycleError> {
        match check_cocycle(alg, &form)?.into_iter().next() {
            Some(e) => Err(e),
            None => Ok(Cocycle { form }),
        }
    }

    /// The underlying form.
    pub fn form(&self) -> &TwoForm {
        &self.form
    }

    /// The underlying form, by value.
    pub fn into_form(self) -> TwoForm {
        self.form
    }
}

/// Every triple on which `form` fails the cocycle condition on `alg` (empty when it is a cocycle).
/// An error is returned at once when the dimensions differ.
pub fn check_cocycle(alg: &Algebra, form: &TwoForm) -> Result<Vec<CocycleError>, CocycleError> {
    if form.dim() != alg.dim() {
        return Err(CocycleError::Dimension {
            expected: alg.dim(),
            found: form.dim(),
        });
    }
    let v = form.to_pair_vector();
    if v.is_empty() {
        return Ok(Vec::new());
    }
    let dense = crate::linalg::dense_from_sparse(&v, alg.dim() * alg.dim().saturating_sub(1) / 2);
    let mut fails = Vec::new();
    for_each_active_triple(alg, |i, j, k| {
        let row = coboundary_row(alg, i, j, k);
        let mut s = Rational::ZERO;
        for (p, c) in &row {
            if !dense[*p].is_zero() {
                s.add_mul(c, &dense[*p]);
            }
        }
        if !s.is_zero() {
            let names = alg.names();
            fails.push(CocycleError::NotCocycle {
                triple: [names[i].clone(), names[j].clone(), names[k].clone()],
                residual: s,
            });
        }
    });
    Ok(fails)
}

/// The coboundary `δλ(a, b) = λ([a, b])` of a linear form `λ ∈ g*` (coordinates in the dual basis).
pub fn coboundary(alg: &Algebra, lambda: &[Rational]) -> TwoForm {
    let mut f = TwoForm::zero(alg.dim());
    for (i, j, v) in alg.nonzero_brackets() {
        let mut s = Rational::ZERO;
        for (k, c) in v {
            if let Some(l) = lambda.get(*k) {
                s.add_mul(c, l);
            }
        }
        f.set(i, j, s);
    }
    f
}

/// The echelon form of the space of coboundaries, with tracking (inserted vector `k` is `δe_k*`).
pub(crate) fn coboundary_space(alg: &Algebra) -> Echelon {
    let n = alg.dim();
    let np = n * n.saturating_sub(1) / 2;
    let mut rows: Vec<SparseVec> = vec![Vec::new(); n];
    for (i, j, v) in alg.nonzero_brackets() {
        for (k, c) in v {
            rows[*k].push((pair_index(i, j, n), c.clone()));
        }
    }
    let mut e = Echelon::with_tracking(np);
    for r in rows {
        e.insert(r);
    }
    e
}

/// When `form` is a coboundary, a `λ ∈ g*` with `form(a, b) = λ([a, b])` (coordinates in the dual
/// basis; λ is determined up to the annihilator of `[g, g]`, and the one returned is zero on a
/// complement of it); `None` otherwise.
pub fn coboundary_potential(alg: &Algebra, form: &TwoForm) -> Option<Vec<Rational>> {
    if form.dim() != alg.dim() {
        return None;
    }
    let e = coboundary_space(alg);
    let coords = e.coordinates(&form.to_pair_vector())?;
    Some(crate::linalg::dense_from_sparse(&coords, alg.dim()))
}

/// Prints a residual or potential in the dual basis (`2*Vx* - Vy*`).
pub fn format_dual(v: &[Rational], names: &[String]) -> String {
    let dual: Vec<String> = names.iter().map(|n| format!("{n}*")).collect();
    format_sparse(&crate::linalg::sparse_from_dense(v), &dual)
}
