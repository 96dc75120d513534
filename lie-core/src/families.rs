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

/// gl(n): all n × n matrices, basis `E_ij`.
pub fn gl(n: usize) -> Algebra {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in 0..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    build(names, mats)
}

/// sl(n): traceless n × n matrices, basis `E_ij` (i ≠ j) and `H_i = E_ii - E_{i+1,i+1}`.
pub fn sl(n: usize) -> Algebra {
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
    build(names, mats)
}

/// sl(2, ℝ) with its standard basis `H, E, F`: `[H, E] = 2E`, `[H, F] = -2F`, `[E, F] = H`.
pub fn sl2() -> Algebra {
    build(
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
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            names.push(pair_name("L", i, j, n));
            mats.push(unit(n, &[(i, j, 1), (j, i, -1)]));
        }
    }
    build(names, mats)
}

/// so(3) in the basis of infinitesimal rotations about the axes, `[e1, e2] = e3` and cyclic
/// (the hat map of the free rigid body).
pub fn so3() -> Algebra {
    build(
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
    build(names, mats)
}

/// se(n): the Euclidean algebra, (n+1) × (n+1) matrices [[ω, v], [0, 0]] with ω in so(n).
/// Basis `L_ij` (rotations, i < j) then `T_i` (translations).
pub fn se(n: usize) -> Algebra {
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
    build(names, mats)
}

/// se(2) in the paper's basis `Omega, Vx, Vy` and matrix representation:
/// `[Omega, Vx] = Vy`, `[Omega, Vy] = -Vx`, `[Vx, Vy] = 0`.
pub fn se2() -> Algebra {
    build(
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
    build(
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
    build(names, mats)
}

/// The three-dimensional Heisenberg algebra h3 with basis `X, Y, Z` and `[X, Y] = Z`.
pub fn h3() -> Algebra {
    build(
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
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    build(names, mats)
}

/// The strictly upper-triangular n × n matrices n(n), basis `E_ij` for i < j (nilpotent).
pub fn strictly_upper_triangular(n: usize) -> Algebra {
    let mut names = Vec::new();
    let mut mats = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            names.push(pair_name("E", i, j, n));
            mats.push(unit(n, &[(i, j, 1)]));
        }
    }
    build(names, mats)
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
}
