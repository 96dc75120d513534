//! A machine check of the claims of "The Dynamics of a Rigid Body in Potential Flow with
//! Circulation" (Vankerschaver, Kanso, Marsden).
//!
//! Each claim is stated as data in the toolkit's own terms — the formula as printed, not as it
//! should be — and checked mechanically: exactly where the claim is algebraic (brackets, Poisson
//! tensors, equations), numerically at deterministic pseudo-random points where it involves the
//! groups (group laws, cocycles, the affine action). A failing claim reports the residual and the
//! corrected form the toolkit derives.

use lie::dynamics::groups::{
    algebra_cocycle_of, circulation_psi, group_cocycle_defect, j, omega, oscillator_cocycle,
    rotate, Se2Element,
};
use lie::dynamics::AffineCoadjoint;
use lie::exact::{
    check_cocycle, coboundary_potential, families, Algebra, Equations, Hamiltonian, PoissonTensor,
    Polynomial, Rational, Sign, Symbols, TwoForm,
};

/// A verdict on one claim.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// The claim's label in the paper.
    pub label: &'static str,
    /// `None` when the claim holds; otherwise what fails, the residual and the corrected form.
    pub failure: Option<String>,
}

impl Claim {
    /// True when the claim holds.
    pub fn holds(&self) -> bool {
        self.failure.is_none()
    }
}

impl std::fmt::Display for Claim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.failure {
            None => write!(f, "{}: holds", self.label),
            Some(why) => write!(f, "{}: FAILS — {why}", self.label),
        }
    }
}

/// A deterministic generator of sample points in [−1, 1).
struct Lcg(lie::exact::random::Lcg);

impl Lcg {
    fn next(&mut self) -> f64 {
        lie::numeric::symmetric(&mut self.0)
    }
    fn rational(&mut self) -> Rational {
        Rational::new((self.next() * 20.0).round() as i64, 4).expect("non-zero denominator")
    }
    fn group(&mut self) -> Se2Element {
        Se2Element::new(3.0 * self.next(), [2.0 * self.next(), 2.0 * self.next()])
    }
}

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

fn var(i: usize) -> Polynomial {
    Polynomial::var(i)
}

fn num(n: i64, d: i64) -> Polynomial {
    Polynomial::constant(Rational::new(n, d).expect("non-zero denominator"))
}

/// The paper's objects in the toolkit's terms.
struct Setup {
    se2: Algebra,
    /// The minus Lie–Poisson tensor on se(2)*: Pi, Px, Py | − | Omega, Vx, Vy.
    lp: PoissonTensor,
    /// The magnetic tensor with B = curvB = Γ e_x* ∧ e_y*: Pi, Px, Py | Gamma | Omega, Vx, Vy.
    circ: PoissonTensor,
    /// osc = se(2) extended by algcocycle C = 2 e_x* ∧ e_y*, central coordinate p:
    /// Pi, Px, Py, p | − | Omega, Vx, Vy, A.
    osc: PoissonTensor,
}

fn setup() -> Setup {
    let se2 = families::se2();
    let dual = names(&["Pi", "Px", "Py"]);
    let lp = PoissonTensor::lie_poisson(&se2, Sign::Minus, dual.clone())
        .expect("one dual name per basis element");
    let circ = lp
        .clone()
        .with_magnetic(
            names(&["Gamma"]),
            vec![TwoForm::wedge(3, 1, 2)],
            TwoForm::zero(3),
        )
        .expect("one form per parameter");
    let c = TwoForm::zero(3).add_scaled(&Rational::from(2), &TwoForm::wedge(3, 1, 2));
    let osc_alg = se2
        .central_extension(&["A"], &[c])
        .expect("2 e_x*∧e_y* is a cocycle")
        .algebra;
    let osc = PoissonTensor::lie_poisson(&osc_alg, Sign::Minus, names(&["Pi", "Px", "Py", "p"]))
        .expect("one dual name per basis element");
    Setup { se2, lp, circ, osc }
}

/// Sample functions on se(2)* (and the parameter or central coordinate at index 3).
fn samples() -> Vec<(Polynomial, Polynomial)> {
    let (pi, px, py, z) = (var(0), var(1), var(2), var(3));
    vec![
        (
            &pi * &px + &num(2, 1) * &(&py * &py),
            &(&px * &py) - &(&pi * &pi),
        ),
        (
            &(&pi * &pi) * &py + &num(3, 2) * &px,
            &(&px * &px) + &(&z * &pi),
        ),
        (&px + &(&z * &py), &(&pi * &px) * &py - &num(1, 3) * &py),
    ]
}

fn show(p: &Polynomial, s: &Symbols) -> String {
    p.display(s).to_string()
}

/// Compares printed polynomials with derived ones; the message lists each difference.
fn compare(
    what: &str,
    printed: &[(String, Polynomial)],
    derived: &[Polynomial],
    s: &Symbols,
) -> Option<String> {
    let diffs: Vec<String> = printed
        .iter()
        .zip(derived)
        .filter(|((_, p), d)| p != *d)
        .map(|((name, p), d)| {
            format!(
                "{name}: printed {}, derived {} (residual {})",
                show(p, s),
                show(d, s),
                show(&(p - d), s)
            )
        })
        .collect();
    (!diffs.is_empty()).then(|| format!("{what}: {}", diffs.join("; ")))
}

fn matse(rng: &mut Lcg, st: &Setup) -> Option<String> {
    let mul = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| {
        let mut c = [[0.0; 3]; 3];
        for (i, row) in c.iter_mut().enumerate() {
            for (k, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|m| a[i][m] * b[m][k]).sum();
            }
        }
        c
    };
    let mut worst = 0.0f64;
    for _ in 0..20 {
        let (g, h) = (rng.group(), rng.group());
        let prod = mul(g.matrix(), h.matrix());
        let printed = g.compose(&h).matrix();
        let inv = mul(g.matrix(), g.inverse().matrix());
        for i in 0..3 {
            for k in 0..3 {
                worst = worst.max((prod[i][k] - printed[i][k]).abs());
                let id = if i == k { 1.0 } else { 0.0 };
                worst = worst.max((inv[i][k] - id).abs());
            }
        }
    }
    if worst > 1e-12 {
        return Some(format!(
            "matrix multiplication differs from the printed group law by {worst:.3e}"
        ));
    }
    // The matrices of e_Ω, e_x, e_y give [e_Ω, e_x] = e_y and [e_Ω, e_y] = −e_x.
    let want = Algebra::builder(["Omega", "Vx", "Vy"])
        .bracket("Omega", "Vx", &[("Vy", 1)])
        .bracket("Omega", "Vy", &[("Vx", -1)])
        .build()
        .expect("se(2)");
    (st.se2 != want).then(|| format!("the commutators of the matrices give {}", st.se2))
}

fn appendix_bracket(rng: &mut Lcg, st: &Setup) -> Option<String> {
    // Printed: [(Ω1, V1), (Ω2, V2)] = (0, −Ω1 J V2 + Ω2 J V2).
    let jq = |v: [Rational; 2]| [v[1].clone(), -&v[0]];
    for _ in 0..10 {
        let x: Vec<Rational> = (0..3).map(|_| rng.rational()).collect();
        let y: Vec<Rational> = (0..3).map(|_| rng.rational()).collect();
        let derived = st.se2.bracket(&x, &y).expect("lengths");
        let (v1, v2) = ([x[1].clone(), x[2].clone()], [y[1].clone(), y[2].clone()]);
        let (j1, j2) = (jq(v1), jq(v2));
        let printed = [
            Rational::ZERO,
            &(-&(&x[0] * &j2[0])) + &(&y[0] * &j2[0]),
            &(-&(&x[0] * &j2[1])) + &(&y[0] * &j2[1]),
        ];
        let corrected = [
            Rational::ZERO,
            &(-&(&x[0] * &j2[0])) + &(&y[0] * &j1[0]),
            &(-&(&x[0] * &j2[1])) + &(&y[0] * &j1[1]),
        ];
        if printed[..] != derived[..] {
            let res: Vec<String> = (0..3)
                .map(|k| (&printed[k] - &derived[k]).to_string())
                .collect();
            let ok = corrected[..] == derived[..];
            return Some(format!(
                "the bracket of the appendix, (0, −Ω1 J V2 + Ω2 J V2), at ξ1 = ({}), ξ2 = ({}) gives ({}) but the matrix commutator gives ({}); residual ({}) = Ω2 J (V2 − V1); corrected: (0, −Ω1 J V2 + Ω2 J V1){}",
                x.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", "),
                y.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", "),
                printed.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", "),
                derived.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", "),
                res.join(", "),
                if ok { ", which agrees exactly" } else { " (which also disagrees)" }
            ));
        }
    }
    None
}

fn lpbracket(st: &Setup) -> Option<String> {
    // −⟨π, [δF/δπ, δG/δπ]⟩ from the structure constants, against ∇Fᵀ Λ ∇G.
    for (f, g) in samples() {
        let mut direct = Polynomial::zero();
        for (i, jj, v) in st.se2.nonzero_brackets() {
            for (k, c) in v {
                // c_ij^k (∂_i F ∂_j G − ∂_j F ∂_i G), times −μ_k.
                let t = &(&f.derivative(i) * &g.derivative(jj))
                    - &(&f.derivative(jj) * &g.derivative(i));
                direct = &direct - &(&t * &var(*k)).scale(c);
            }
        }
        let via = st.lp.bracket(&f, &g);
        if direct != via {
            let s = st.lp.coordinates().symbols();
            return Some(format!(
                "−⟨π, [δF, δG]⟩ = {} but ∇Fᵀ Λ ∇G = {}",
                show(&direct, &s),
                show(&via, &s)
            ));
        }
    }
    None
}

/// The entries where a printed matrix of polynomials differs from the derived one.
fn matrix_diffs(
    printed: &[Vec<Polynomial>],
    derived: &[Vec<Polynomial>],
    s: &Symbols,
) -> Vec<String> {
    let mut diffs = Vec::new();
    for (i, (pr, dr)) in printed.iter().zip(derived).enumerate() {
        for (k, (p, d)) in pr.iter().zip(dr).enumerate() {
            if p != d {
                diffs.push(format!(
                    "entry ({}, {}) printed {}, derived {} (residual {})",
                    s.name(i),
                    s.name(k),
                    show(p, s),
                    show(d, s),
                    show(&(p - d), s)
                ));
            }
        }
    }
    diffs
}

fn liepoisson(st: &Setup) -> Option<String> {
    let (px, py) = (var(1), var(2));
    let z = Polynomial::zero();
    let printed = vec![
        vec![z.clone(), -&py, px.clone()],
        vec![py.clone(), z.clone(), z.clone()],
        vec![-&px, z.clone(), z.clone()],
    ];
    let diffs = matrix_diffs(&printed, &st.lp.matrix(), &st.lp.coordinates().symbols());
    (!diffs.is_empty()).then(|| diffs.join("; "))
}

fn eucpoisson(st: &Setup) -> Option<String> {
    let gamma = var(3);
    for (f, g) in samples() {
        let f = f.substitute(3, &Polynomial::zero());
        let g = g.substitute(3, &Polynomial::zero());
        let mag = &(&f.derivative(1) * &g.derivative(2)) - &(&f.derivative(2) * &g.derivative(1));
        let printed = &st.lp.bracket(&f, &g) - &(&gamma * &mag);
        let derived = st.circ.bracket(&f, &g);
        if printed != derived {
            let s = st.circ.coordinates().symbols();
            return Some(format!(
                "printed {} but the magnetic bracket with B = Γ e_x*∧e_y* gives {}",
                show(&printed, &s),
                show(&derived, &s)
            ));
        }
    }
    None
}

fn pbcoord(st: &Setup) -> Option<String> {
    let (pi, px, py, gamma) = (var(0), var(1), var(2), var(3));
    let printed = [
        ("{Px, Py}".to_string(), -&gamma),
        ("{Pi, Px}".to_string(), -&py),
        ("{Pi, Py}".to_string(), px.clone()),
    ];
    let derived = [
        st.circ.bracket(&px, &py),
        st.circ.bracket(&pi, &px),
        st.circ.bracket(&pi, &py),
    ];
    compare(
        "coordinate brackets",
        &printed,
        &derived,
        &st.circ.coordinates().symbols(),
    )
}

fn eom(st: &Setup) -> Option<String> {
    // Π̇ = (P × V)·b₃, Ṗ = P × Ω b₃ + Γ b₃ × V, in Pi Px Py | Gamma | Omega Vx Vy.
    let (px, py, gamma, om, vx, vy) = (var(1), var(2), var(3), var(4), var(5), var(6));
    let printed = [
        ("Pi'".to_string(), &(&px * &vy) - &(&py * &vx)),
        ("Px'".to_string(), &(&py * &om) - &(&gamma * &vy)),
        ("Py'".to_string(), &(-&(&px * &om)) + &(&gamma * &vx)),
    ];
    let eq = Equations::derive(&st.circ, &Hamiltonian::Kinetic);
    let derived: Vec<Polynomial> = (0..3).map(|i| eq.rhs(i)).collect();
    compare(
        "equations of motion",
        &printed,
        &derived,
        &st.circ.coordinates().symbols(),
    )
}

fn curvb(rng: &mut Lcg, st: &Setup) -> Option<String> {
    let b = TwoForm::wedge(3, 1, 2);
    if !check_cocycle(&st.se2, &b).expect("dimensions").is_empty() {
        return Some("e_x*∧e_y* is not a 2-cocycle of se(2)".into());
    }
    if coboundary_potential(&st.se2, &b).is_some() {
        return Some("e_x*∧e_y* is a coboundary, so the magnetic term could be removed".into());
    }
    if !st.circ.check_jacobi().is_empty() {
        return Some("the magnetic bracket fails the Jacobi identity".into());
    }
    // The proof's value −Γ U1 U2 sin(α1 − α2) against Γ e_x*∧e_y* on V_i = U_i (cos α_i, sin α_i).
    for _ in 0..20 {
        let (gamma, u1, u2, a1, a2) = (
            rng.next(),
            rng.next(),
            rng.next(),
            3.0 * rng.next(),
            3.0 * rng.next(),
        );
        let v1 = [u1 * a1.cos(), u1 * a1.sin()];
        let v2 = [u2 * a2.cos(), u2 * a2.sin()];
        let wedge = gamma * (v1[0] * v2[1] - v1[1] * v2[0]);
        let proof = -gamma * u1 * u2 * (a1 - a2).sin();
        if (wedge - proof).abs() > 1e-12 {
            return Some(format!(
                "Γ e_x*∧e_y* = {wedge} but the proof's −Γ U1 U2 sin(α1 − α2) = {proof}"
            ));
        }
    }
    None
}

/// The paper's ψ (psiexpr) at g = (R_θ, x₀).
fn psi_printed(gamma: f64, g: &Se2Element) -> [f64; 3] {
    let x = g.x;
    let jx = j(x);
    [
        -gamma / 4.0 * (x[0] * x[0] + x[1] * x[1]),
        gamma / 2.0 * jx[0],
        gamma / 2.0 * jx[1],
    ]
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn fmt3(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    format!("({})", s.join(", "))
}

fn psiexpr(rng: &mut Lcg, st: &Setup) -> Option<String> {
    let gamma = 0.8;
    let aff = AffineCoadjoint::for_tensor(&st.circ, &[gamma]).expect("a cocycle");
    let mut first: Option<String> = None;
    let mut corrected_ok = true;
    for _ in 0..20 {
        let xi = [2.0 * rng.next(), 2.0 * rng.next(), 2.0 * rng.next()];
        let g = Se2Element::exp(xi);
        let derived = aff.psi(&xi);
        let printed = psi_printed(gamma, &g);
        corrected_ok &= max_diff(&derived, &circulation_psi(gamma, &g)) < 1e-9;
        if first.is_none() && max_diff(&derived, &printed) > 1e-9 {
            let res: Vec<f64> = printed.iter().zip(&derived).map(|(p, d)| p - d).collect();
            first = Some(format!(
                "at Γ = {gamma}, g = (θ = {:.4}, x₀ = ({:.4}, {:.4})) the printed ψ = (−Γ/4 ‖x₀‖², Γ/2 J x₀) = {} but the coadjoint action of the central extension gives ψ = {}; residual {} = (Γ/4 ‖x₀‖², −Γ/2 J x₀)",
                g.theta, g.x[0], g.x[1], fmt3(&printed), fmt3(&derived), fmt3(&res)
            ));
        }
    }
    first.map(|m| {
        format!(
            "{m}; corrected: ψ(R_θ, x₀) = (−Γ/2 ‖x₀‖², Γ J x₀){}",
            if corrected_ok {
                ", which agrees to 1e-9 at every sample"
            } else {
                " (which does not agree either)"
            }
        )
    })
}

fn affactioncirc(rng: &mut Lcg, st: &Setup) -> Option<String> {
    let gamma = 0.8;
    let aff = AffineCoadjoint::for_tensor(&st.circ, &[gamma]).expect("a cocycle");
    let printed_action = |g: &Se2Element, mu: [f64; 3], psi: [f64; 3]| {
        // (Π − Pᵀ R_θᵀ J x₀ + ψ_Π, R_θ P + ψ_P): the printed formula with a given ψ.
        let p = [mu[1], mu[2]];
        let rp = rotate(g.theta, p);
        let jx = j(g.x);
        let pt_rt_jx = rp[0] * jx[0] + rp[1] * jx[1];
        [mu[0] - pt_rt_jx + psi[0], rp[0] + psi[1], rp[1] + psi[2]]
    };
    let mut corrected_ok = true;
    let mut first = None;
    for _ in 0..20 {
        let xi = [2.0 * rng.next(), 2.0 * rng.next(), 2.0 * rng.next()];
        let mu = [rng.next(), rng.next(), rng.next()];
        let g = Se2Element::exp(xi);
        let derived = aff.act(&xi, &mu);
        let printed = printed_action(&g, mu, psi_printed(gamma, &g));
        let corrected = printed_action(&g, mu, circulation_psi(gamma, &g));
        corrected_ok &= max_diff(&derived, &corrected) < 1e-9;
        if first.is_none() && max_diff(&derived, &printed) > 1e-9 {
            first = Some(format!(
                "at Γ = {gamma}, g = (θ = {:.4}, x₀ = ({:.4}, {:.4})), μ = {} the printed action gives {} but the affine coadjoint action whose orbits are the leaves gives {}",
                g.theta, g.x[0], g.x[1], fmt3(&mu), fmt3(&printed), fmt3(&derived)
            ));
        }
    }
    first.map(|m| {
        format!(
            "{m}; corrected: (R_θ, x₀)·(Π, P) = (Π − Pᵀ R_θᵀ J x₀ − Γ/2 ‖x₀‖², R_θ P + Γ J x₀){}",
            if corrected_ok {
                ", which agrees to 1e-9 at every sample"
            } else {
                " (which does not agree either)"
            }
        )
    })
}

fn orbits(st: &Setup) -> Option<String> {
    // Φ = Π + ‖P‖²/Γ is a Casimir exactly when ΓΦ = ΓΠ + Px² + Py² is.
    let (pi, px, py, gamma) = (var(0), var(1), var(2), var(3));
    let gphi = &(&gamma * &pi) + &(&(&px * &px) + &(&py * &py));
    let s = st.circ.coordinates().symbols();
    let brackets: Vec<String> = (0..3)
        .filter_map(|k| {
            let b = st.circ.bracket(&gphi, &var(k));
            (!b.is_zero()).then(|| format!("{{ΓΦ, {}}} = {}", s.name(k), show(&b, &s)))
        })
        .collect();
    if brackets.is_empty() {
        return None;
    }
    let cas = st.circ.casimirs(2).expect("small");
    let found: Vec<String> = cas.iter().map(|c| show(c, &s)).collect();
    // Why the paper found it: the printed Φ is invariant under the printed affine action.
    let gamma_v = 0.8;
    let phi = |m: &[f64; 3]| m[0] + (m[1] * m[1] + m[2] * m[2]) / gamma_v;
    let mut rng = Lcg(lie::exact::random::Lcg::new(7));
    let mut worst = 0.0f64;
    for _ in 0..20 {
        let g = rng.group();
        let mu = [rng.next(), rng.next(), rng.next()];
        let co = g.coadjoint(mu);
        let psi = psi_printed(gamma_v, &g);
        let moved = [co[0] + psi[0], co[1] + psi[1], co[2] + psi[2]];
        worst = worst.max((phi(&moved) - phi(&mu)).abs());
    }
    let why = if worst < 1e-9 {
        " (the printed Φ is invariant under the printed affine action affactioncirc, to 1e-9; both carry the factor-2 error of psiexpr)"
    } else {
        ""
    };
    Some(format!(
        "Φ = Π + ‖P‖²/Γ is not a Casimir of the bracket eucpoisson: {}; the toolkit's Casimir is {}, so the leaves are the level sets of Φ = Π + ‖P‖²/(2Γ){why}",
        brackets.join(", "),
        found.join(", ")
    ))
}

fn groupcocycle(rng: &mut Lcg) -> Option<String> {
    // Printed: B(g, h) = ω(x₀, R_θ y₀) = x₀·J R_θ x₀.
    fn closed_form(g: &Se2Element, _h: &Se2Element) -> f64 {
        let r = rotate(g.theta, g.x);
        g.x[0] * j(r)[0] + g.x[1] * j(r)[1]
    }
    let mut worst_first = 0.0f64;
    let mut worst_closed = 0.0f64;
    let mut worst_agree = 0.0f64;
    let mut corrected_ok = true;
    for _ in 0..20 {
        let (g, h, k) = (rng.group(), rng.group(), rng.group());
        worst_first = worst_first.max(group_cocycle_defect(oscillator_cocycle, &g, &h, &k).abs());
        worst_closed = worst_closed.max(group_cocycle_defect(closed_form, &g, &h, &k).abs());
        worst_agree = worst_agree.max((oscillator_cocycle(&g, &h) - closed_form(&g, &h)).abs());
        // x₀·J R_θ y₀ is ω(x₀, R_θ y₀).
        let r = rotate(g.theta, h.x);
        corrected_ok &= ((g.x[0] * j(r)[0] + g.x[1] * j(r)[1]) - omega(g.x, r)).abs() < 1e-12;
    }
    if worst_first > 1e-9 {
        return Some(format!(
            "ω(x₀, R_θ y₀) fails the group 2-cocycle identity by {worst_first:.3e}"
        ));
    }
    if worst_closed > 1e-9 || worst_agree > 1e-9 {
        return Some(format!(
            "the printed closed form x₀·J R_θ x₀ differs from ω(x₀, R_θ y₀) by up to {worst_agree:.3e} and fails the cocycle identity B(g,h) + B(gh,k) = B(g,hk) + B(h,k) by up to {worst_closed:.3e}, while ω(x₀, R_θ y₀) satisfies it to {worst_first:.1e}; corrected: B = ω(x₀, R_θ y₀) = x₀·J R_θ y₀{}",
            if corrected_ok { "" } else { " (check failed)" }
        ));
    }
    None
}

fn algcocycle(rng: &mut Lcg, st: &Setup) -> Option<String> {
    let c = TwoForm::zero(3).add_scaled(&Rational::from(2), &TwoForm::wedge(3, 1, 2));
    if !check_cocycle(&st.se2, &c).expect("dimensions").is_empty() {
        return Some("2 V1·J V2 is not a Lie algebra 2-cocycle of se(2)".into());
    }
    for _ in 0..20 {
        let xi = [rng.next(), rng.next(), rng.next()];
        let eta = [rng.next(), rng.next(), rng.next()];
        let derived = algebra_cocycle_of(oscillator_cocycle, xi, eta, 1e-4);
        let printed = 2.0 * omega([xi[1], xi[2]], [eta[1], eta[2]]);
        if (derived - printed).abs() > 1e-6 {
            return Some(format!(
                "at ξ = {}, η = {} the mixed derivative of B gives C = {derived:.8} but 2 V1·J V2 = {printed:.8}",
                fmt3(&xi),
                fmt3(&eta)
            ));
        }
    }
    None
}

fn oscbracket(st: &Setup) -> Option<String> {
    let p = var(3);
    for (f, g) in samples() {
        let se = st.lp.bracket(&f, &g);
        let c = &(&f.derivative(1) * &g.derivative(2)) - &(&f.derivative(2) * &g.derivative(1));
        let printed = &se - &(&p * &c.scale(&Rational::from(2)));
        let derived = st.osc.bracket(&f, &g);
        if printed != derived {
            let s = st.osc.coordinates().symbols();
            return Some(format!(
                "printed {} but the Lie–Poisson bracket of osc gives {}",
                show(&printed, &s),
                show(&derived, &s)
            ));
        }
    }
    None
}

fn poissosc(st: &Setup) -> Option<String> {
    let (px, py, p) = (var(1), var(2), var(3));
    let z = Polynomial::zero();
    let printed = vec![
        vec![z.clone(), -&py, px.clone(), z.clone()],
        vec![py.clone(), z.clone(), -&p, z.clone()],
        vec![-&px, p.clone(), z.clone(), z.clone()],
        vec![z.clone(), z.clone(), z.clone(), z.clone()],
    ];
    let diffs = matrix_diffs(&printed, &st.osc.matrix(), &st.osc.coordinates().symbols());
    (!diffs.is_empty()).then(|| {
        format!(
            "with C = 2 V1·J V2 (algcocycle) the Lie–Poisson tensor of osc* has {}; corrected matrix: [[0, −Py, Px, 0], [Py, 0, −2p, 0], [−Px, 2p, 0, 0], [0, 0, 0, 0]]",
            diffs.join("; ")
        )
    })
}

fn prop_inc(st: &Setup) -> Option<String> {
    // ι_Γ(π) = (π, Γ): pull back Λ_osc at p = Γ and compare with eucpoisson's Λ.
    let gamma = var(3);
    let pull = |value: &Polynomial| -> Vec<Vec<Polynomial>> {
        let m = st.osc.matrix();
        (0..3)
            .map(|i| (0..3).map(|k| m[i][k].substitute(3, value)).collect())
            .collect()
    };
    let target = st.circ.matrix();
    let at_gamma = pull(&gamma);
    if at_gamma == target {
        return None;
    }
    let s = st.circ.coordinates().symbols();
    let half = pull(&gamma.scale(&Rational::new(1, 2).expect("non-zero")));
    Some(format!(
        "at p = Γ the osc* tensor restricted to se(2)* has Λ(Px, Py) = {} but eucpoisson has {}; the inclusion is Poisson for p = Γ/2{}: corrected ι_Γ(π) = (π, Γ/2)",
        show(&at_gamma[1][2], &s),
        show(&target[1][2], &s),
        if half == target { " (checked on every entry)" } else { " (check failed)" }
    ))
}

fn eomosc(st: &Setup) -> Option<String> {
    // Pi Px Py p | − | Omega Vx Vy A.
    let (px, py, p, om, vx, vy) = (var(1), var(2), var(3), var(4), var(5), var(6));
    let printed = [
        ("Pi'".to_string(), &(&px * &vy) - &(&py * &vx)),
        ("Px'".to_string(), &(&py * &om) - &(&p * &vy)),
        ("Py'".to_string(), &(-&(&px * &om)) + &(&p * &vx)),
        ("p'".to_string(), Polynomial::zero()),
    ];
    let eq = Equations::derive(&st.osc, &Hamiltonian::Kinetic);
    let derived: Vec<Polynomial> = (0..4).map(|i| eq.rhs(i)).collect();
    compare(
        "with the bracket oscbracket (C = 2 V1·J V2) the equations are",
        &printed,
        &derived,
        &st.osc.coordinates().symbols(),
    )
    .map(|m| format!("{m}; corrected: Ṗ = P × Ω b₃ + 2p b₃ × V (the printed form holds with the tensor of poissosc, or with C = V1·J V2)"))
}

/// Checks every claim; the verdicts in the paper's order.
pub fn check() -> Vec<Claim> {
    let st = setup();
    let mut rng = Lcg(lie::exact::random::Lcg::new(20_260_101));
    vec![
        Claim {
            label: "matse",
            failure: matse(&mut rng, &st),
        },
        Claim {
            label: "appendix-bracket",
            failure: appendix_bracket(&mut rng, &st),
        },
        Claim {
            label: "lpbracket",
            failure: lpbracket(&st),
        },
        Claim {
            label: "liepoisson",
            failure: liepoisson(&st),
        },
        Claim {
            label: "eucpoisson",
            failure: eucpoisson(&st),
        },
        Claim {
            label: "pbcoord",
            failure: pbcoord(&st),
        },
        Claim {
            label: "EoM",
            failure: eom(&st),
        },
        Claim {
            label: "curvB",
            failure: curvb(&mut rng, &st),
        },
        Claim {
            label: "psiexpr",
            failure: psiexpr(&mut rng, &st),
        },
        Claim {
            label: "affactioncirc",
            failure: affactioncirc(&mut rng, &st),
        },
        Claim {
            label: "orbits",
            failure: orbits(&st),
        },
        Claim {
            label: "groupcocycle",
            failure: groupcocycle(&mut rng),
        },
        Claim {
            label: "algcocycle",
            failure: algcocycle(&mut rng, &st),
        },
        Claim {
            label: "oscbracket",
            failure: oscbracket(&st),
        },
        Claim {
            label: "poissosc",
            failure: poissosc(&st),
        },
        Claim {
            label: "prop:inc",
            failure: prop_inc(&st),
        },
        Claim {
            label: "eomosc",
            failure: eomosc(&st),
        },
    ]
}

/// The report: one line per claim, then `N claims checked, H hold, F fail`.
pub fn report(claims: &[Claim]) -> String {
    let mut out = String::new();
    for c in claims {
        out.push_str(&format!("{c}\n"));
    }
    let h = claims.iter().filter(|c| c.holds()).count();
    out.push_str(&format!(
        "{} claims checked, {h} hold, {} fail\n",
        claims.len(),
        claims.len() - h
    ));
    out
}
