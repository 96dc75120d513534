//! Polynomials in one variable over ℚ, and what the exact stability analysis asks of them: the
//! characteristic polynomial of a rational matrix (by a similarity to Hessenberg form), gcds and
//! square-free parts, exact real-root counting by Sturm sequences, real roots isolated and refined
//! to the nearest `f64` at any scale, and whether any root has a positive real part (the
//! Routh–Hurwitz count by the Cauchy index, with the roots symmetric about the origin split off).

use std::fmt;

use crate::{Matrix, Rational};

/// A polynomial `Σ c_k x^k` over ℚ, its coefficients from the constant term up, with no zero
/// leading coefficient (the zero polynomial has none).
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct UPoly {
    coeffs: Vec<Rational>,
}

impl UPoly {
    /// The polynomial with these coefficients, constant term first.
    pub fn new(mut coeffs: Vec<Rational>) -> UPoly {
        while coeffs.last().is_some_and(Rational::is_zero) {
            coeffs.pop();
        }
        UPoly { coeffs }
    }

    /// A polynomial from integer coefficients, constant term first.
    pub fn from_i64(coeffs: &[i64]) -> UPoly {
        UPoly::new(coeffs.iter().map(|&c| Rational::from(c)).collect())
    }

    /// The constant `c`.
    pub fn constant(c: Rational) -> UPoly {
        UPoly::new(vec![c])
    }

    /// `x − a`.
    pub fn linear_root(a: &Rational) -> UPoly {
        UPoly::new(vec![-a, Rational::ONE])
    }

    /// The coefficients, constant term first.
    pub fn coeffs(&self) -> &[Rational] {
        &self.coeffs
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    fn deg(&self) -> usize {
        self.coeffs.len().saturating_sub(1)
    }

    /// The leading coefficient (0 for the zero polynomial).
    pub fn leading(&self) -> Rational {
        self.coeffs.last().cloned().unwrap_or(Rational::ZERO)
    }

    /// The coefficient of `x^k`.
    pub fn coeff(&self, k: usize) -> Rational {
        self.coeffs.get(k).cloned().unwrap_or(Rational::ZERO)
    }

    /// `self + other`.
    pub fn add(&self, other: &UPoly) -> UPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        UPoly::new((0..n).map(|k| self.coeff(k) + other.coeff(k)).collect())
    }

    /// `self − other`.
    pub fn sub(&self, other: &UPoly) -> UPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        UPoly::new((0..n).map(|k| self.coeff(k) - other.coeff(k)).collect())
    }

    /// `self · other`.
    pub fn mul(&self, other: &UPoly) -> UPoly {
        if self.is_zero() || other.is_zero() {
            return UPoly::default();
        }
        let mut c = vec![Rational::ZERO; self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in other.coeffs.iter().enumerate() {
                c[i + j].add_mul(a, b);
            }
        }
        UPoly::new(c)
    }

    /// `f · self`.
    pub fn scale(&self, f: &Rational) -> UPoly {
        UPoly::new(self.coeffs.iter().map(|c| c * f).collect())
    }

    /// The monic multiple (the zero polynomial stays zero).
    pub fn monic(&self) -> UPoly {
        match self.leading().recip() {
            Some(r) => self.scale(&r),
            None => UPoly::default(),
        }
    }

    /// `d/dx`.
    pub fn derivative(&self) -> UPoly {
        UPoly::new(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * &Rational::from(k as i64))
                .collect(),
        )
    }

    /// `p(−x)`.
    pub fn reflect(&self) -> UPoly {
        UPoly::new(
            self.coeffs
                .iter()
                .enumerate()
                .map(|(k, c)| if k % 2 == 1 { -c } else { c.clone() })
                .collect(),
        )
    }

    /// `p(x²)`.
    pub fn compose_square(&self) -> UPoly {
        let mut c = vec![Rational::ZERO; 2 * self.coeffs.len()];
        for (k, a) in self.coeffs.iter().enumerate() {
            c[2 * k] = a.clone();
        }
        UPoly::new(c)
    }

    /// `q` with `p(x) = q(x²)`, when `p` has only even powers.
    pub fn in_square(&self) -> Option<UPoly> {
        if self.coeffs.iter().skip(1).step_by(2).any(|c| !c.is_zero()) {
            return None;
        }
        Some(UPoly::new(self.coeffs.iter().step_by(2).cloned().collect()))
    }

    /// `(k, q)` with `p = x^k q` and `q(0) ≠ 0` (`p` non-zero).
    pub fn split_zero_root(&self) -> (usize, UPoly) {
        let k = self.coeffs.iter().take_while(|c| c.is_zero()).count();
        (k, UPoly::new(self.coeffs[k..].to_vec()))
    }

    /// Quotient and remainder of the division by a non-zero `d`.
    pub fn div_rem(&self, d: &UPoly) -> (UPoly, UPoly) {
        let dl = d
            .leading()
            .recip()
            .expect("division by the zero polynomial");
        let mut r = self.coeffs.clone();
        let dd = d.deg();
        if r.len() < d.coeffs.len() {
            return (UPoly::default(), self.clone());
        }
        let mut q = vec![Rational::ZERO; r.len() - dd];
        for k in (0..q.len()).rev() {
            let f = &r[k + dd] * &dl;
            if !f.is_zero() {
                for (j, c) in d.coeffs.iter().enumerate() {
                    r[k + j] -= &(&f * c);
                }
            }
            q[k] = f;
        }
        r.truncate(dd);
        (UPoly::new(q), UPoly::new(r))
    }

    /// The remainder of the division by a non-zero `d`.
    pub fn rem(&self, d: &UPoly) -> UPoly {
        self.div_rem(d).1
    }

    /// The monic greatest common divisor (zero when both are zero).
    pub fn gcd(&self, other: &UPoly) -> UPoly {
        let (mut a, mut b) = (self.clone(), other.clone());
        while !b.is_zero() {
            let r = a.rem(&b).monic();
            a = b;
            b = r;
        }
        a.monic()
    }

    /// The square-free part: the monic product of the distinct irreducible factors.
    pub fn squarefree(&self) -> UPoly {
        if self.deg() == 0 {
            return self.monic();
        }
        let g = self.gcd(&self.derivative());
        self.div_rem(&g).0.monic()
    }

    /// Yun's square-free factorization: monic, pairwise coprime, square-free `f_1, f_2, …` with
    /// `p = c · Π f_i^i` (`f_i` is 1 where no root has multiplicity `i`). Empty for constants.
    pub fn squarefree_factors(&self) -> Vec<UPoly> {
        if self.deg() == 0 {
            return Vec::new();
        }
        let one = UPoly::constant(Rational::ONE);
        let d = self.derivative();
        let a0 = self.gcd(&d);
        let mut b = self.div_rem(&a0).0;
        let mut c = d.div_rem(&a0).0;
        let mut out = Vec::new();
        loop {
            let dd = c.sub(&b.derivative());
            let a = b.gcd(&dd);
            out.push(a.clone());
            b = b.div_rem(&a).0;
            if b.deg() == 0 {
                break;
            }
            c = dd.div_rem(&a).0;
        }
        while out.last() == Some(&one) {
            out.pop();
        }
        out
    }

    /// The value at `x`, exactly (Horner).
    pub fn eval(&self, x: &Rational) -> Rational {
        let mut v = Rational::ZERO;
        for c in self.coeffs.iter().rev() {
            v = &v * x;
            v += c;
        }
        v
    }

    /// `p(M)` for a square matrix, exactly (Horner).
    pub fn eval_matrix(&self, m: &Matrix) -> Matrix {
        let n = m.nrows();
        let mut v = Matrix::zeros(n, n);
        for c in self.coeffs.iter().rev() {
            v = v.mul(m).expect("square");
            for i in 0..n {
                let d = v.get(i, i) + c;
                v.set(i, i, d);
            }
        }
        v
    }

    /// The sign of `p` at `x` (`None`: at −∞, `Some`: at a point; `at_plus` for +∞ when `x` is
    /// `None`).
    fn sign_at(&self, x: Option<&Rational>, at_plus: bool) -> i32 {
        match x {
            Some(x) => self.eval(x).signum(),
            None => {
                let s = self.leading().signum();
                if at_plus || self.deg() % 2 == 0 {
                    s
                } else {
                    -s
                }
            }
        }
    }

    /// The signed remainder sequence `p, q, −rem(p, q), …`, up to the last non-zero term.
    fn signed_remainders(p: &UPoly, q: &UPoly) -> Vec<UPoly> {
        let mut seq = vec![p.clone()];
        if q.is_zero() {
            return seq;
        }
        seq.push(q.clone());
        loop {
            let n = seq.len();
            let r = seq[n - 2].rem(&seq[n - 1]);
            if r.is_zero() {
                return seq;
            }
            // Positive rescaling keeps the signs and the coefficients small.
            let l = r.leading().abs();
            seq.push(r.scale(&-l.recip().expect("non-zero")));
        }
    }

    fn variations(seq: &[UPoly], x: Option<&Rational>, at_plus: bool) -> i64 {
        let mut last = 0;
        let mut v = 0;
        for p in seq {
            let s = p.sign_at(x, at_plus);
            if s != 0 {
                if last != 0 && s != last {
                    v += 1;
                }
                last = s;
            }
        }
        v
    }

    /// The number of distinct real roots in `(lo, hi]` (`None` bounds are −∞ and +∞), by
    /// Sturm's theorem. The zero polynomial has none counted.
    pub fn count_real_roots(&self, lo: Option<&Rational>, hi: Option<&Rational>) -> usize {
        if self.deg() == 0 {
            return 0;
        }
        let seq = UPoly::signed_remainders(self, &self.derivative());
        let a = UPoly::variations(&seq, lo, false);
        let b = UPoly::variations(&seq, hi, true);
        (a - b).max(0) as usize
    }

    /// The Cauchy index of `q / p` over ℝ (the jumps from −∞ to +∞ less those from +∞ to −∞),
    /// by the signed remainder sequence of `p` and `q mod p`.
    fn cauchy_index(q: &UPoly, p: &UPoly) -> i64 {
        let q = q.rem(p);
        let seq = UPoly::signed_remainders(p, &q);
        UPoly::variations(&seq, None, false) - UPoly::variations(&seq, None, true)
    }

    /// The number of roots, with multiplicity, in the open right half-plane, for a polynomial
    /// with no two roots `z`, `−z` (so none on the imaginary axis): the argument principle along
    /// the imaginary axis, `n_left − n_right = Δ arg p(iy) / π`, the change of argument
    /// written as a Cauchy index.
    fn right_half_plane_unpaired(&self) -> usize {
        let d = self.deg();
        if d == 0 {
            return 0;
        }
        // p(iy) = A(y) + i B(y).
        let mut a = vec![Rational::ZERO; d + 1];
        let mut b = vec![Rational::ZERO; d + 1];
        for (k, c) in self.coeffs.iter().enumerate() {
            match k % 4 {
                0 => a[k] = c.clone(),
                1 => b[k] = c.clone(),
                2 => a[k] = -c,
                _ => b[k] = -c,
            }
        }
        let (a, b) = (UPoly::new(a), UPoly::new(b));
        if b.is_zero() {
            // Only even powers; unpaired roots then force degree 0 (handled above).
            return 0;
        }
        // θ = φ + π·(index), φ = arccot(A/B) ∈ (0, π): φ changes by −π·sign(A/B at +∞) when
        // deg A − deg B is odd and positive, by 0 otherwise.
        let (da, db) = (a.deg() as i64, b.deg() as i64);
        let dphi = if !a.is_zero() && da > db && (da - db) % 2 == 1 {
            -i64::from(a.leading().signum() * b.leading().signum())
        } else {
            0
        };
        let left_minus_right = dphi + UPoly::cauchy_index(&a, &b);
        ((d as i64 - left_minus_right) / 2).max(0) as usize
    }

    /// True when some root (complex) has a positive real part, decided exactly: the roots that
    /// come in pairs `z`, `−z` are split off as `h = gcd(p(x), p(−x)) = x^k q(x²)`, and such a
    /// pair leaves the imaginary axis exactly when `q` has a root off `(−∞, 0)`; the rest has
    /// no such pair and is counted by [`UPoly`]'s Routh–Hurwitz count.
    pub fn has_root_in_right_half_plane(&self) -> bool {
        if self.deg() == 0 {
            return false;
        }
        let h = self.gcd(&self.reflect());
        let (rest, _) = self.div_rem(&h);
        if rest.right_half_plane_unpaired() > 0 {
            return true;
        }
        let (_, even) = h.split_zero_root();
        let q = even.in_square().expect("gcd(p(x), p(−x)) is even or odd");
        let s = q.squarefree();
        let negative = s.count_real_roots(None, Some(&Rational::ZERO));
        negative < s.deg()
    }

    /// A bound on the moduli of the roots (Cauchy's: `1 + max |c_k / c_n|`), a power of two.
    fn root_bound(&self) -> Rational {
        let l = self.leading().abs();
        let mut m = Rational::ZERO;
        for c in &self.coeffs[..self.deg()] {
            let r = c.abs().checked_div(&l).expect("non-zero");
            if r > m {
                m = r;
            }
        }
        let b = m + Rational::ONE;
        let mut p = Rational::ONE;
        let two = Rational::from(2);
        while p < b {
            p = &p * &two;
        }
        p
    }

    /// The distinct real roots, increasing, each as the nearest `f64` (within one unit in the
    /// last place, at any scale: an isolating interval is narrowed exactly, first by halving
    /// the exponent, then by bisection, until its ends round to the same `f64`); a root beyond
    /// the range of `f64` is ±∞. The zero polynomial has none.
    pub fn real_roots(&self) -> Vec<f64> {
        if self.deg() == 0 {
            return Vec::new();
        }
        let s = self.squarefree();
        let mut out = Vec::new();
        let (k, rest) = s.split_zero_root();
        let b = rest.root_bound();
        // Negative roots: those of rest(−x), positive, negated.
        let neg = rest.reflect();
        let mut negs: Vec<f64> = positive_roots(&neg, &b)
            .into_iter()
            .map(|x| (-x).to_f64())
            .collect();
        negs.reverse();
        out.extend(negs);
        if k > 0 {
            out.push(0.0);
        }
        out.extend(positive_roots(&rest, &b).iter().map(Rational::to_f64));
        out
    }

    /// The polynomial written in the variable `var`, highest power first, with exact
    /// coefficients: `lambda^4 + 5/4*lambda^2 - 3`.
    pub fn display_in(&self, var: &str) -> String {
        self.written(var, "^")
    }

    /// [`UPoly::display_in`] in SymPy's syntax: `lam**4 + 5/4*lam**2 - 3`.
    ///
    /// ```
    /// use lie_core::UPoly;
    /// let p = UPoly::from_i64(&[-3, 0, 1]);
    /// assert_eq!(p.display_sympy("lambda_"), "lambda_**2 - 3");
    /// ```
    pub fn display_sympy(&self, var: &str) -> String {
        self.written(var, "**")
    }

    fn written(&self, var: &str, pow: &str) -> String {
        if self.is_zero() {
            return "0".into();
        }
        let mut out = String::new();
        for (k, c) in self.coeffs.iter().enumerate().rev() {
            if c.is_zero() {
                continue;
            }
            let neg = c.is_negative();
            let a = c.abs();
            if out.is_empty() {
                if neg {
                    out.push('-');
                }
            } else {
                out.push_str(if neg { " - " } else { " + " });
            }
            let power = match k {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}{pow}{k}"),
            };
            if k == 0 {
                out.push_str(&a.to_string());
            } else if a.is_one() {
                out.push_str(&power);
            } else {
                out.push_str(&format!("{a}*{power}"));
            }
        }
        out
    }

    /// The characteristic polynomial `det(x I − A)` of a square rational matrix, exactly: `A` is
    /// brought to upper Hessenberg form by a similarity (Gaussian elimination), whose
    /// characteristic polynomial follows from a recurrence on its leading blocks.
    pub fn characteristic(a: &Matrix) -> UPoly {
        let n = a.nrows();
        let mut h: Vec<Vec<Rational>> = (0..n).map(|i| a.row(i).to_vec()).collect();
        for m in 1..n.saturating_sub(1) {
            let Some(i) = (m..n).find(|&i| !h[i][m - 1].is_zero()) else {
                continue;
            };
            if i != m {
                h.swap(i, m);
                for row in h.iter_mut() {
                    row.swap(i, m);
                }
            }
            let pivot = h[m][m - 1].recip().expect("non-zero");
            for j in m + 1..n {
                let u = &h[j][m - 1] * &pivot;
                if u.is_zero() {
                    continue;
                }
                // row_j −= u·row_m, then col_m += u·col_j (the inverse on the right).
                let (top, bottom) = h.split_at_mut(j);
                for (x, y) in bottom[0].iter_mut().zip(&top[m]) {
                    *x -= &(y * &u);
                }
                for row in h.iter_mut() {
                    let v = &row[j] * &u;
                    row[m] += &v;
                }
            }
        }
        let mut p: Vec<UPoly> = vec![UPoly::constant(Rational::ONE)];
        for m in 0..n {
            let mut pm = p[m].mul(&UPoly::linear_root(&h[m][m]));
            let mut t = Rational::ONE;
            for i in (0..m).rev() {
                t = &t * &h[i + 1][i];
                if t.is_zero() {
                    break;
                }
                let f = &t * &h[i][m];
                pm = pm.sub(&p[i].scale(&f));
            }
            p.push(pm);
        }
        p.pop().expect("one")
    }
}

/// The positive roots of a square-free `p` with `p(0) ≠ 0` whose roots are all below `bound`,
/// increasing, each as a rational within the same nearest `f64` as the root.
fn positive_roots(p: &UPoly, bound: &Rational) -> Vec<Rational> {
    let mut out = Vec::new();
    let zero = Rational::ZERO;
    if p.count_real_roots(Some(&zero), Some(bound)) == 0 {
        return out;
    }
    let seq = UPoly::signed_remainders(p, &p.derivative());
    let count = |lo: &Rational, hi: &Rational| {
        (UPoly::variations(&seq, Some(lo), false) - UPoly::variations(&seq, Some(hi), true)).max(0)
            as usize
    };
    // Intervals (2^e0, 2^e1] by exponents, split at the middle exponent while they are wider
    // than a factor 2; a lower end below every root starts it.
    let two = Rational::from(2);
    let pow2 = |e: i64| -> Rational {
        let p = two.pow(e.unsigned_abs() as u32);
        if e >= 0 {
            p
        } else {
            p.recip().expect("non-zero")
        }
    };
    // The smallest positive root is at least 1 / bound(p reversed).
    let rev = UPoly::new(p.coeffs.iter().rev().cloned().collect());
    let lower = rev.root_bound().recip().expect("non-zero");
    let exp_of = |r: &Rational| -> i64 {
        // r is a power of two.
        let mut e = 0i64;
        let mut x = r.clone();
        while x > Rational::ONE {
            x = &x / &two;
            e += 1;
        }
        while x < Rational::ONE {
            x = &x * &two;
            e -= 1;
        }
        e
    };
    let (e_lo, e_hi) = (exp_of(&lower) - 1, exp_of(bound));
    let mut stack = vec![(e_lo, e_hi)];
    let mut intervals: Vec<(Rational, Rational)> = Vec::new();
    while let Some((a, b)) = stack.pop() {
        let (lo, hi) = (pow2(a), pow2(b));
        let c = count(&lo, &hi);
        if c == 0 {
            continue;
        }
        if c == 1 || b - a <= 1 {
            intervals.push((lo, hi));
            continue;
        }
        let mid = (a + b) / 2;
        stack.push((mid, b));
        stack.push((a, mid));
    }
    intervals.sort();
    for (lo, hi) in intervals {
        isolate(p, &count, lo, hi, &mut out);
    }
    out
}

/// Bisects `(lo, hi]` into intervals of one root each and refines them to `f64` precision.
fn isolate(
    p: &UPoly,
    count: &dyn Fn(&Rational, &Rational) -> usize,
    lo: Rational,
    hi: Rational,
    out: &mut Vec<Rational>,
) {
    let two = Rational::from(2);
    let mut stack = vec![(lo, hi)];
    let mut found: Vec<(Rational, Rational)> = Vec::new();
    while let Some((lo, hi)) = stack.pop() {
        match count(&lo, &hi) {
            0 => {}
            1 => found.push((lo, hi)),
            _ => {
                let mid = (&lo + &hi) / &two;
                stack.push((mid.clone(), hi));
                stack.push((lo, mid));
            }
        }
    }
    found.sort();
    for (mut lo, mut hi) in found {
        // p changes sign across the root (square-free); the root is in (lo, hi].
        if p.eval(&hi).is_zero() {
            out.push(hi);
            continue;
        }
        let s_hi = p.eval(&hi).signum();
        let mut steps = 0;
        while lo.to_f64() != hi.to_f64() && steps < 4096 {
            let mid = (&lo + &hi) / &two;
            let v = p.eval(&mid);
            if v.is_zero() {
                hi = mid;
                break;
            }
            if v.signum() == s_hi {
                hi = mid;
            } else {
                lo = mid;
            }
            steps += 1;
        }
        out.push(hi);
    }
}

impl fmt::Debug for UPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.display_in("x"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    /// The monic polynomial with roots `re ± i·im` (a real root when `im` is 0).
    fn with_roots(roots: &[(Rational, Rational)]) -> UPoly {
        let mut p = UPoly::constant(Rational::ONE);
        for (re, im) in roots {
            if im.is_zero() {
                p = p.mul(&UPoly::linear_root(re));
            } else {
                let f = UPoly::new(vec![re * re + im * im, -(re + re), Rational::ONE]);
                p = p.mul(&f);
            }
        }
        p
    }

    #[test]
    fn characteristic_polynomial_by_hessenberg() {
        let a = Matrix::from_i64(&[&[2, 1, 0], &[1, 3, 1], &[0, 1, 4]]).unwrap();
        let p = UPoly::characteristic(&a);
        // det(xI − A) = x³ − 9x² + 24x − 18.
        assert_eq!(p, UPoly::from_i64(&[-18, 24, -9, 1]));
        // Cayley–Hamilton on a matrix that needs a row swap (a zero sub-diagonal pivot).
        let b = Matrix::from_i64(&[&[1, 2, 3, 4], &[0, 1, 5, 6], &[7, 8, 1, 0], &[1, 0, 2, 3]])
            .unwrap();
        let pb = UPoly::characteristic(&b);
        assert_eq!(pb.degree(), Some(4));
        assert_eq!(pb.coeff(3), -b.trace());
        assert_eq!(pb.coeff(0), b.determinant().unwrap());
        assert!(pb.eval_matrix(&b).as_slice().iter().all(Rational::is_zero));
    }

    #[test]
    fn sturm_counts_and_refines_real_roots() {
        // (x − 1/3)(x + 2)(x² + 1)(x − 10^-30): three real roots.
        let tiny = Rational::from(10).pow(30).recip().unwrap();
        let p = with_roots(&[
            (q(1, 3), Rational::ZERO),
            (q(-2, 1), Rational::ZERO),
            (Rational::ZERO, Rational::ONE),
            (tiny.clone(), Rational::ZERO),
        ]);
        assert_eq!(p.count_real_roots(None, None), 3);
        assert_eq!(p.count_real_roots(None, Some(&Rational::ZERO)), 1);
        let r = p.real_roots();
        assert_eq!(r, vec![-2.0, 1e-30, 1.0 / 3.0]);
        // A repeated root is counted once.
        let sq = p.mul(&p);
        assert_eq!(sq.count_real_roots(None, None), 3);
        assert_eq!(sq.squarefree(), p);
        // Yun: p² · (x − 5) has factors (x − 5) once and p twice.
        let f = sq.mul(&UPoly::from_i64(&[-5, 1]));
        assert_eq!(
            f.squarefree_factors(),
            vec![UPoly::from_i64(&[-5, 1]), p.monic()]
        );
    }

    #[test]
    fn right_half_plane_by_construction() {
        let z = Rational::ZERO;
        let cases: Vec<(Vec<(Rational, Rational)>, bool)> = vec![
            (vec![(q(-1, 1), z.clone())], false),
            (vec![(q(1, 1), z.clone())], true),
            (vec![(z.clone(), q(1, 1))], false),
            (vec![(q(-1, 2), q(3, 1)), (q(-2, 1), z.clone())], false),
            (vec![(q(1, 100), q(3, 1)), (q(-2, 1), z.clone())], true),
            // Pairs ±z: a Hamiltonian quartet and a centre.
            (vec![(q(1, 2), q(1, 1)), (q(-1, 2), q(1, 1))], true),
            (vec![(z.clone(), q(2, 1)), (z.clone(), q(1, 1))], false),
            (vec![(q(-3, 1), z.clone()), (q(3, 1), z.clone())], true),
            // Zero roots, repeated centres, a lone stable root beside them.
            (
                vec![
                    (z.clone(), z.clone()),
                    (z.clone(), z.clone()),
                    (z.clone(), q(1, 1)),
                    (z.clone(), q(1, 1)),
                    (q(-5, 1), z.clone()),
                ],
                false,
            ),
            (
                vec![(q(-1, 1), q(1, 1)), (q(-1, 1), q(1, 1)), (q(2, 1), q(1, 1))],
                true,
            ),
            (
                vec![
                    (q(-1, 1), q(1, 1)),
                    (q(-1, 1), q(2, 1)),
                    (q(-1, 3), z.clone()),
                ],
                false,
            ),
        ];
        for (roots, rhp) in cases {
            let p = with_roots(&roots);
            assert_eq!(p.has_root_in_right_half_plane(), rhp, "{p:?}");
            // The count of unpaired roots agrees with the construction where no pair ±z exists.
            if p.gcd(&p.reflect()).degree() == Some(0) {
                let right = roots
                    .iter()
                    .map(|(re, im)| {
                        if *re > Rational::ZERO {
                            if im.is_zero() {
                                1
                            } else {
                                2
                            }
                        } else {
                            0
                        }
                    })
                    .sum::<usize>();
                assert_eq!(p.right_half_plane_unpaired(), right, "{p:?}");
            }
        }
    }

    #[test]
    fn right_half_plane_of_random_root_sets() {
        let mut rng = crate::random::Lcg::new(0x9e37_79b9_7f4a_7c15);
        let mut next = |m: i64| rng.below(m as u64) as i64;
        for _ in 0..300 {
            let k = 1 + next(5);
            let roots: Vec<(Rational, Rational)> = (0..k)
                .map(|_| (q(next(7) - 3, 1 + next(2)), q(next(3), 1)))
                .collect();
            let p = with_roots(&roots);
            let rhp = roots.iter().any(|(re, _)| *re > Rational::ZERO);
            assert_eq!(p.has_root_in_right_half_plane(), rhp, "{roots:?}");
            let real = {
                let mut v: Vec<Rational> = roots
                    .iter()
                    .filter(|(_, im)| im.is_zero())
                    .map(|(re, _)| re.clone())
                    .collect();
                v.sort();
                v.dedup();
                v
            };
            assert_eq!(p.count_real_roots(None, None), real.len());
            let r = p.real_roots();
            assert_eq!(r.len(), real.len());
            for (a, b) in r.iter().zip(&real) {
                assert_eq!(*a, b.to_f64());
            }
        }
    }

    #[test]
    fn display_in_a_named_variable() {
        let p = UPoly::new(vec![
            q(-3, 1),
            Rational::ZERO,
            q(5, 4),
            Rational::ZERO,
            q(1, 1),
        ]);
        assert_eq!(p.display_in("lambda"), "lambda^4 + 5/4*lambda^2 - 3");
        assert_eq!(UPoly::from_i64(&[0, -1]).display_in("lambda"), "-lambda");
    }
}
