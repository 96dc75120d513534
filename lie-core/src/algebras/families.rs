//! Standard families of Lie algebras, each built from a basis of matrices by
//! [`Algebra::from_matrices`], so that the structure constants are computed rather than typed in.
//!
//! Names of matrix units use 1-based indices: `E12` is the matrix with a 1 in row 1, column 2
//! (`E1_12` style with an underscore once an index has two digits).

use crate::linalg::Matrix;
use crate::{Algebra, Rational};

fn unit(m: usize, entries: &[(usize, usize, i64)]) -> Matrix {
    let mut a = Matrix::zeros(m, m);
    for &(i, j, v) in entries {
        let cur = a.get(i, j).clone();
        a.set(i, j, &cur + &Rational::from(v));
    }
    a
}

fn pair_name(prefix: &str, i: usize, j: usize, n: usize) -> String {
    if n < 10 {
        format!("{prefix}{}{}", i + 1, j + 1)
    } else {
        format!("{prefix}{}_{}", i + 1, j + 1)
    }
}

fn build(names: Vec<String>, mats: Vec<Matrix>) -> Algebra {
    match Algebra::from_matrices(names, &mats) {
        Ok(a) => a,
        // The families below are closed and linearly independent by construction; the tests in
        // this module and in tests/ build every one of them.
        Err(e) => unreachable!("a standard family failed to build: {e}"),
    }
}

/// gl(n): all n × n matrices, basis `E_ij` (row by row), with `[E_ij, E_kl] = δ_jk E_il − δ_li
/// E_kj` written down directly (the other families are computed from their matrices; a test
/// checks that this is what the matrices give).
pub fn gl(n: usize) -> Algebra {
    let names: Vec<String> = (0..n)
        .flat_map(|i| (0..n).map(move |j| pair_name("E", i, j, n)))
        .collect();
    let e = |i: usize, j: usize| i * n + j;
    let mut brackets = Vec::new();
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                for l in 0..n {
                    let (a, b) = (e(i, j), e(k, l));
                    if a >= b {
                        continue;
                    }
                    let mut v = Vec::new();
                    if j == k {
                        v.push((e(i, l), Rational::ONE));
                    }
                    if l == i {
                        v.push((e(k, j), Rational::from(-1)));
                    }
                    let v = crate::linalg::canonicalize(v);
                    if !v.is_empty() {
                        brackets.push((a, b, v));
                    }
                }
            }
        }
    }
    match Algebra::from_brackets(names, brackets) {
        Ok(a) => a,
        Err(e) => unreachable!("gl(n) failed to build: {e}"),
    }
}

fn gl_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in 0..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    (names, mats)
}

/// sl(n): traceless n × n matrices, basis `E_ij` (i ≠ j) and `H_i = E_ii - E_{i+1,i+1}`.
pub fn sl(n: usize) -> Algebra {
    let (names, mats) = sl_matrices(n);
    build(names, mats)
}

fn sl_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if i != j {
                names.push(pair_name("E", i, j, n));
                mats.push(unit(n, &[(i, j, 1)]));
            }
        }
    }
    for i in 0..n.saturating_sub(1) {
        names.push(format!("H{}", i + 1));
        mats.push(unit(n, &[(i, i, 1), (i + 1, i + 1, -1)]));
    }
    (names, mats)
}

/// sl(2, ℝ) with its standard basis `H, E, F`: `[H, E] = 2E`, `[H, F] = -2F`, `[E, F] = H`.
pub fn sl2() -> Algebra {
    let (names, mats) = sl2_matrices();
    build(names, mats)
}

fn sl2_matrices() -> (Vec<String>, Vec<Matrix>) {
    (
        vec!["H".into(), "E".into(), "F".into()],
        vec![
            unit(2, &[(0, 0, 1), (1, 1, -1)]),
            unit(2, &[(0, 1, 1)]),
            unit(2, &[(1, 0, 1)]),
        ],
    )
}

/// so(n): antisymmetric n × n matrices, basis `L_ij = E_ij - E_ji` for i < j.
pub fn so(n: usize) -> Algebra {
    let (names, mats) = so_matrices(n);
    build(names, mats)
}

fn so_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            names.push(pair_name("L", i, j, n));
            mats.push(unit(n, &[(i, j, 1), (j, i, -1)]));
        }
    }
    (names, mats)
}

/// so(3) in the basis of infinitesimal rotations about the axes, `[e1, e2] = e3` and cyclic
/// (the hat map of the free rigid body).
pub fn so3() -> Algebra {
    let (names, mats) = so3_matrices();
    build(names, mats)
}

fn so3_matrices() -> (Vec<String>, Vec<Matrix>) {
    (
        vec!["e1".into(), "e2".into(), "e3".into()],
        vec![
            unit(3, &[(2, 1, 1), (1, 2, -1)]),
            unit(3, &[(0, 2, 1), (2, 0, -1)]),
            unit(3, &[(1, 0, 1), (0, 1, -1)]),
        ],
    )
}

/// sp(2n, ℝ): matrices X with Xᵀ J + J X = 0 for J = [[0, I], [-I, 0]], that is
/// X = [[A, B], [C, -Aᵀ]] with B, C symmetric. Basis `A_ij`, `B_ij` (i ≤ j), `C_ij` (i ≤ j).
pub fn sp(n: usize) -> Algebra {
    let (names, mats) = sp_matrices(n);
    build(names, mats)
}

fn sp_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let m = 2 * n;
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in 0..n {
            names.push(pair_name("A", i, j, n));
            mats.push(unit(m, &[(i, j, 1), (n + j, n + i, -1)]));
        }
    }
    for i in 0..n {
        for j in i..n {
            names.push(pair_name("B", i, j, n));
            mats.push(if i == j {
                unit(m, &[(i, n + i, 1)])
            } else {
                unit(m, &[(i, n + j, 1), (j, n + i, 1)])
            });
        }
    }
    for i in 0..n {
        for j in i..n {
            names.push(pair_name("C", i, j, n));
            mats.push(if i == j {
                unit(m, &[(n + i, i, 1)])
            } else {
                unit(m, &[(n + i, j, 1), (n + j, i, 1)])
            });
        }
    }
    (names, mats)
}

/// se(n): the Euclidean algebra, (n+1) × (n+1) matrices [[ω, v], [0, 0]] with ω in so(n).
/// Basis `L_ij` (rotations, i < j) then `T_i` (translations).
pub fn se(n: usize) -> Algebra {
    let (names, mats) = se_matrices(n);
    build(names, mats)
}

fn se_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let m = n + 1;
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            names.push(pair_name("L", i, j, n));
            mats.push(unit(m, &[(i, j, 1), (j, i, -1)]));
        }
    }
    for i in 0..n {
        names.push(format!("T{}", i + 1));
        mats.push(unit(m, &[(i, n, 1)]));
    }
    (names, mats)
}

/// se(2) in the paper's basis `Omega, Vx, Vy` and matrix representation:
/// `[Omega, Vx] = Vy`, `[Omega, Vy] = -Vx`, `[Vx, Vy] = 0`.
pub fn se2() -> Algebra {
    let (names, mats) = se2_matrices();
    build(names, mats)
}

fn se2_matrices() -> (Vec<String>, Vec<Matrix>) {
    (
        vec!["Omega".into(), "Vx".into(), "Vy".into()],
        vec![
            unit(3, &[(0, 1, -1), (1, 0, 1)]),
            unit(3, &[(0, 2, 1)]),
            unit(3, &[(1, 2, 1)]),
        ],
    )
}

/// se(3) in the basis of rotations `e1, e2, e3` (as in [`so3`]) and translations `t1, t2, t3`.
pub fn se3() -> Algebra {
    let (names, mats) = se3_matrices();
    build(names, mats)
}

fn se3_matrices() -> (Vec<String>, Vec<Matrix>) {
    (
        ["e1", "e2", "e3", "t1", "t2", "t3"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        vec![
            unit(4, &[(2, 1, 1), (1, 2, -1)]),
            unit(4, &[(0, 2, 1), (2, 0, -1)]),
            unit(4, &[(1, 0, 1), (0, 1, -1)]),
            unit(4, &[(0, 3, 1)]),
            unit(4, &[(1, 3, 1)]),
            unit(4, &[(2, 3, 1)]),
        ],
    )
}

/// The Heisenberg algebra h(2k+1): basis `P_i, Q_i, Z` with `[P_i, Q_j] = δ_ij Z`, as strictly
/// upper-triangular (k+2) × (k+2) matrices.
pub fn heisenberg(k: usize) -> Algebra {
    let (names, mats) = heisenberg_matrices(k);
    build(names, mats)
}

fn heisenberg_matrices(k: usize) -> (Vec<String>, Vec<Matrix>) {
    let m = k + 2;
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..k {
        names.push(format!("P{}", i + 1));
        mats.push(unit(m, &[(0, i + 1, 1)]));
    }
    for i in 0..k {
        names.push(format!("Q{}", i + 1));
        mats.push(unit(m, &[(i + 1, m - 1, 1)]));
    }
    names.push("Z".into());
    mats.push(unit(m, &[(0, m - 1, 1)]));
    (names, mats)
}

/// The three-dimensional Heisenberg algebra h3 with basis `X, Y, Z` and `[X, Y] = Z`.
pub fn h3() -> Algebra {
    let (names, mats) = h3_matrices();
    build(names, mats)
}

fn h3_matrices() -> (Vec<String>, Vec<Matrix>) {
    (
        vec!["X".into(), "Y".into(), "Z".into()],
        vec![
            unit(3, &[(0, 1, 1)]),
            unit(3, &[(1, 2, 1)]),
            unit(3, &[(0, 2, 1)]),
        ],
    )
}

/// The upper-triangular n × n matrices b(n), basis `E_ij` for i ≤ j (solvable, not nilpotent).
pub fn upper_triangular(n: usize) -> Algebra {
    let (names, mats) = upper_triangular_matrices(n);
    build(names, mats)
}

fn upper_triangular_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    (names, mats)
}

/// The strictly upper-triangular n × n matrices n(n), basis `E_ij` for i < j (nilpotent).
pub fn strictly_upper_triangular(n: usize) -> Algebra {
    let (names, mats) = strictly_upper_triangular_matrices(n);
    build(names, mats)
}

fn strictly_upper_triangular_matrices(n: usize) -> (Vec<String>, Vec<Matrix>) {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    (names, mats)
}

/// The oscillator algebra: se(2) (basis `Omega, Vx, Vy`) centrally extended by `Vx* ∧ Vy*`, with
/// central element `A`: `[Vx, Vy] = A`.
pub fn oscillator() -> Algebra {
    let se2 = se2();
    match se2.central_extension(&["A"], &[crate::TwoForm::wedge(3, 1, 2)]) {
        Ok(e) => e.algebra,
        Err(e) => unreachable!("Vx*∧Vy* is a cocycle on se(2): {e:?}"),
    }
}

/// The largest matrix size the spec language's families take (`gl(12)`, dimension 144): building a
/// family computes every commutator of its basis matrices exactly, which grows as the seventh
/// power of the size (gl(n) is written down directly), and an algebra much larger than gl(12)
/// printed back as spec text would pass the spec size limit.
pub const MAX_FAMILY_SIZE: usize = 12;

/// A standard family by the name the spec language gives it, with its argument.
///
/// The argument is the size of the defining matrices (`gl(3)`: 3 × 3 matrices; `sp(4)`: sp(4, ℝ),
/// 4 × 4 matrices), except for `heisenberg(d)` and `abelian(d)`, where it is the dimension.
/// Where the crate has a named low-dimensional form its basis is used, being the one mechanics
/// writes: `so(3)` is [`so3`] (`e1, e2, e3`, the hat map), `se(2)` is [`se2`] (`Omega, Vx, Vy`),
/// `se(3)` is [`se3`], `sl(2)` is [`sl2`] (`H, E, F`), `heisenberg(3)` is [`h3`] (`X, Y, Z`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Family {
    /// gl(n), [`gl`].
    Gl(usize),
    /// sl(n), [`sl`] (or [`sl2`]).
    Sl(usize),
    /// so(n), [`so`] (or [`so3`]).
    So(usize),
    /// sp(2n, ℝ) of `2n × 2n` matrices; the field holds `2n`. [`sp`].
    Sp(usize),
    /// se(n), [`se`] (or [`se2`], [`se3`]).
    Se(usize),
    /// The Heisenberg algebra of odd dimension `2k + 1`; the field holds the dimension.
    /// [`heisenberg`] (or [`h3`]).
    Heisenberg(usize),
    /// Upper-triangular n × n matrices, [`upper_triangular`].
    Upper(usize),
    /// Strictly upper-triangular n × n matrices, [`strictly_upper_triangular`].
    StrictlyUpper(usize),
    /// The oscillator algebra, [`oscillator`] (no argument).
    Oscillator,
    /// The abelian algebra ℝⁿ with basis `a1, …, an`; its matrices are the diagonal units.
    Abelian(usize),
    /// A simple Lie algebra by its Cartan type, in a basis of root vectors
    /// ([`crate::chevalley::simple`]): `a(n)`, `b(n)`, `c(n)`, `d(n)` for the rank n, `e(6)`,
    /// `e(7)`, `e(8)`, `f(4)`, `g(2)`. No defining matrices.
    Simple(crate::chevalley::CartanType),
}

/// Why a family could not be named.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FamilyError {
    /// No family has this name.
    Unknown {
        /// The name given.
        name: String,
    },
    /// The argument is missing, superfluous, or not one the family takes.
    Argument {
        /// The family.
        family: String,
        /// What the family takes, in words.
        expected: String,
    },
}

impl std::fmt::Display for FamilyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FamilyError::Unknown { name } => write!(
                f,
                "`{name}` is not a family; the families are {}",
                Family::NAMES.join(", ")
            ),
            FamilyError::Argument { family, expected } => {
                write!(f, "`{family}` takes {expected}")
            }
        }
    }
}

impl std::error::Error for FamilyError {}

impl Family {
    /// The names the spec language knows, each with its argument.
    pub const NAMES: [&'static str; 17] = [
        "gl(n)",
        "sl(n)",
        "so(n)",
        "sp(2n)",
        "se(n)",
        "heisenberg(2k+1)",
        "upper(n)",
        "strictly_upper(n)",
        "oscillator",
        "abelian(n)",
        "a(rank)",
        "b(rank)",
        "c(rank)",
        "d(rank)",
        "e(6|7|8)",
        "f(4)",
        "g(2)",
    ];

    /// The family `name(arg)`; `arg` is `None` when no argument is written.
    pub fn named(name: &str, arg: Option<usize>) -> Result<Family, FamilyError> {
        let bad = |expected: String| FamilyError::Argument {
            family: name.to_string(),
            expected,
        };
        let size = |lo: usize| -> Result<usize, FamilyError> {
            match arg {
                Some(n) if (lo..=MAX_FAMILY_SIZE).contains(&n) => Ok(n),
                _ => Err(bad(format!(
                    "a matrix size from {lo} to {MAX_FAMILY_SIZE}, as in `{name}(3)`"
                ))),
            }
        };
        Ok(match name {
            "gl" => Family::Gl(size(1)?),
            "sl" => Family::Sl(size(2)?),
            "so" => Family::So(size(2)?),
            "se" => Family::Se(size(1)?),
            "upper" => Family::Upper(size(1)?),
            "strictly_upper" => Family::StrictlyUpper(size(2)?),
            "sp" => match arg {
                Some(n) if n >= 2 && n % 2 == 0 && n <= MAX_FAMILY_SIZE => Family::Sp(n),
                _ => {
                    return Err(bad(format!(
                    "an even matrix size from 2 to {MAX_FAMILY_SIZE}, as in `sp(4)` for sp(4, ℝ)"
                )))
                }
            },
            "heisenberg" => match arg {
                Some(d) if d >= 3 && d % 2 == 1 && d <= 2 * MAX_FAMILY_SIZE + 1 => {
                    Family::Heisenberg(d)
                }
                _ => {
                    return Err(bad(format!(
                        "an odd dimension from 3 to {}, as in `heisenberg(3)`",
                        2 * MAX_FAMILY_SIZE + 1
                    )))
                }
            },
            "abelian" => match arg {
                Some(d) if (1..=MAX_FAMILY_SIZE * MAX_FAMILY_SIZE).contains(&d) => {
                    Family::Abelian(d)
                }
                _ => {
                    return Err(bad(format!(
                        "a dimension from 1 to {}, as in `abelian(3)`",
                        MAX_FAMILY_SIZE * MAX_FAMILY_SIZE
                    )))
                }
            },
            "a" | "b" | "c" | "d" | "e" | "f" | "g" => {
                use crate::chevalley::CartanType as T;
                let n = arg.unwrap_or(0);
                let kind = match name {
                    "a" => T::A(n),
                    "b" => T::B(n),
                    "c" => T::C(n),
                    "d" => T::D(n),
                    "e" => T::E(n),
                    "f" => T::F(n),
                    _ => T::G(n),
                };
                let ranks = match name {
                    "a" => format!("a rank from 1 to {MAX_FAMILY_SIZE}, as in `a(2)` for sl(3)"),
                    "b" => format!("a rank from 2 to {MAX_FAMILY_SIZE}, as in `b(3)` for so(7)"),
                    "c" => format!("a rank from 2 to {MAX_FAMILY_SIZE}, as in `c(2)` for sp(4)"),
                    "d" => format!("a rank from 4 to {MAX_FAMILY_SIZE}, as in `d(4)` for so(8)"),
                    "e" => "the rank 6, 7 or 8, as in `e(8)`".to_string(),
                    "f" => "the rank 4: `f(4)`".to_string(),
                    _ => "the rank 2: `g(2)`".to_string(),
                };
                if arg.is_none() || kind.dim().is_none() || n > MAX_FAMILY_SIZE {
                    return Err(bad(ranks));
                }
                Family::Simple(kind)
            }
            "oscillator" => match arg {
                None => Family::Oscillator,
                Some(_) => return Err(bad("no argument: write `oscillator`".to_string())),
            },
            _ => {
                return Err(FamilyError::Unknown {
                    name: name.to_string(),
                })
            }
        })
    }

    /// The basis names and the defining matrices (`None` for the oscillator algebra, which is
    /// built as a central extension).
    fn parts(&self) -> Option<(Vec<String>, Vec<Matrix>)> {
        Some(match *self {
            Family::Gl(n) => gl_matrices(n),
            Family::Sl(2) => sl2_matrices(),
            Family::Sl(n) => sl_matrices(n),
            Family::So(3) => so3_matrices(),
            Family::So(n) => so_matrices(n),
            Family::Sp(m) => sp_matrices(m / 2),
            Family::Se(2) => se2_matrices(),
            Family::Se(3) => se3_matrices(),
            Family::Se(n) => se_matrices(n),
            Family::Heisenberg(3) => h3_matrices(),
            Family::Heisenberg(d) => heisenberg_matrices(d / 2),
            Family::Upper(n) => upper_triangular_matrices(n),
            Family::StrictlyUpper(n) => strictly_upper_triangular_matrices(n),
            Family::Abelian(d) => (
                (1..=d).map(|i| format!("a{i}")).collect(),
                (0..d).map(|i| unit(d, &[(i, i, 1)])).collect(),
            ),
            Family::Oscillator | Family::Simple(_) => return None,
        })
    }

    /// The algebra.
    pub fn algebra(&self) -> Algebra {
        match *self {
            Family::Simple(kind) => {
                return match crate::chevalley::simple(kind) {
                    Some(a) => a,
                    None => unreachable!("Family::named admits only existing types"),
                }
            }
            Family::Gl(n) => return gl(n),
            _ => {}
        }
        match self.parts() {
            Some((names, mats)) => build(names, mats),
            None => oscillator(),
        }
    }

    /// The defining (standard) representation: one matrix per basis element, in basis order;
    /// `None` for the oscillator algebra and the simple algebras by Cartan type.
    pub fn matrices(&self) -> Option<Vec<Matrix>> {
        self.parts().map(|(_, m)| m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dimensions() {
        assert_eq!(gl(3).dim(), 9);
        assert_eq!(sl(3).dim(), 8);
        assert_eq!(so(4).dim(), 6);
        assert_eq!(sp(2).dim(), 10);
        assert_eq!(se(3).dim(), 6);
        assert_eq!(heisenberg(2).dim(), 5);
        assert_eq!(upper_triangular(3).dim(), 6);
        assert_eq!(strictly_upper_triangular(4).dim(), 6);
        assert_eq!(gl(10).names()[1], "E1_2");
    }

    #[test]
    fn gl_written_down_is_what_its_matrices_give() {
        for n in 1..=6 {
            let (names, mats) = gl_matrices(n);
            assert_eq!(gl(n), build(names, mats), "gl({n})");
        }
        assert_eq!(gl(10).names()[1], "E1_2");
    }

    #[test]
    fn named_families_are_the_constructors() {
        let f = |n: &str, a: Option<usize>| Family::named(n, a).unwrap().algebra();
        assert_eq!(f("so", Some(3)), so3());
        assert_eq!(f("so", Some(4)), so(4));
        assert_eq!(f("se", Some(2)), se2());
        assert_eq!(f("se", Some(4)), se(4));
        assert_eq!(f("sp", Some(4)), sp(2));
        assert_eq!(f("heisenberg", Some(5)), heisenberg(2));
        assert_eq!(f("heisenberg", Some(3)), h3());
        assert_eq!(f("oscillator", None), oscillator());
        assert!(f("abelian", Some(3)).is_abelian());
        // The matrices are a representation: the algebra they span is the family itself.
        for (n, a) in [
            ("so", 3),
            ("se", 3),
            ("sl", 2),
            ("gl", 2),
            ("heisenberg", 5),
        ] {
            let fam = Family::named(n, Some(a)).unwrap();
            let alg = fam.algebra();
            let m = fam.matrices().unwrap();
            let again = Algebra::from_matrices(alg.names().to_vec(), &m).unwrap();
            assert_eq!(again, alg, "{n}({a})");
        }
        for (n, a) in [
            ("sp", Some(3)),
            ("heisenberg", Some(4)),
            ("so", None),
            ("so", Some(13)),
            ("gl", Some(13)),
        ] {
            assert!(
                matches!(Family::named(n, a), Err(FamilyError::Argument { .. })),
                "{n}"
            );
        }
        // The largest sizes are accepted.
        assert_eq!(Family::named("gl", Some(12)), Ok(Family::Gl(12)));
        assert_eq!(Family::named("so", Some(12)), Ok(Family::So(12)));
        let e = Family::named("su", Some(2)).unwrap_err().to_string();
        assert!(
            e.contains("`su` is not a family") && e.contains("gl(n)"),
            "{e}"
        );
    }
}
