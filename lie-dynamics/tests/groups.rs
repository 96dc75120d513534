//! One test suite for every Lie group (as sophus-rs tests every group): the group laws, exp and
//! log, the adjoint and coadjoint actions, and the bracket, checked against each other, against
//! finite differences, and against the exact structure constants of lie-core's families.

use lie_core::{families, Algebra, Rational, TwoForm};
use lie_dynamics::groups::{
    Extension, GroupCocycle, Heisenberg, LieGroup, OscElement, Rn, Se2Element, Se3, So3, Tangent,
};

/// A deterministic pseudo-random sequence in [−1, 1).
struct Lcg(lie_core::random::Lcg);

impl Lcg {
    fn next(&mut self) -> f64 {
        lie_dynamics::numeric::symmetric(&mut self.0)
    }
    fn tangent<T: Tangent>(&mut self, scale: f64) -> T {
        T::from_fn(|_| scale * self.next())
    }
}

/// `|a − b|` in the group: the size of `log(a⁻¹ b)`.
fn distance<G: LieGroup>(a: &G, b: &G) -> f64 {
    a.inverse().compose(b).log().max_abs()
}

fn assert_close<T: Tangent>(what: &str, a: &T, b: &T, tol: f64) {
    let d = a.axpy(-1.0, b).max_abs();
    assert!(d <= tol, "{what}: {a:?} vs {b:?} (difference {d:e})");
}

/// The laws every group passes, at `samples` random algebra elements of size at most `scale`
/// (small enough that log is the inverse of exp), to tolerance `tol`.
fn group_laws<G: LieGroup>(name: &str, seed: u64, scale: f64, tol: f64) {
    let mut rng = Lcg(lie_core::random::Lcg::new(seed));
    let n = G::Tangent::DIM;
    for _ in 0..20 {
        let (xi, eta, zeta): (G::Tangent, G::Tangent, G::Tangent) =
            (rng.tangent(scale), rng.tangent(scale), rng.tangent(scale));
        let (g, h, k) = (G::exp(&xi), G::exp(&eta), G::exp(&zeta));
        let e = G::identity();
        let d = |what: &str, a: &G, b: &G| {
            let d = distance(a, b);
            assert!(d <= tol, "{name}: {what}: {a:?} vs {b:?} ({d:e})");
        };
        d("g e = g", &g.compose(&e), &g);
        d("e g = g", &e.compose(&g), &g);
        d("g g⁻¹ = e", &g.compose(&g.inverse()), &e);
        d("g⁻¹ g = e", &g.inverse().compose(&g), &e);
        d(
            "(gh)k = g(hk)",
            &g.compose(&h).compose(&k),
            &g.compose(&h.compose(&k)),
        );
        assert_close(&format!("{name}: log exp ξ = ξ"), &g.log(), &xi, tol);
        d("exp log g = g", &G::exp(&g.log()), &g);
        d(
            "exp(sξ) exp(tξ) = exp((s+t)ξ)",
            &G::exp(&xi.scaled(0.3)).compose(&G::exp(&xi.scaled(0.45))),
            &G::exp(&xi.scaled(0.75)),
        );
        d(
            "g exp(η) g⁻¹ = exp(Ad_g η)",
            &g.compose(&G::exp(&eta)).compose(&g.inverse()),
            &G::exp(&g.adjoint(&eta)),
        );
        assert_close(
            &format!("{name}: Ad_gh = Ad_g Ad_h"),
            &g.compose(&h).adjoint(&zeta),
            &g.adjoint(&h.adjoint(&zeta)),
            tol,
        );
        // The bracket is the derivative of Ad: d/dt Ad_{exp tξ} η at 0.
        let s = 1e-5;
        let dad = G::exp(&xi.scaled(s))
            .adjoint(&eta)
            .axpy(-1.0, &G::exp(&xi.scaled(-s)).adjoint(&eta))
            .scaled(1.0 / (2.0 * s));
        assert_close(
            &format!("{name}: d/dt Ad_exp(tξ) η = [ξ, η]"),
            &dad,
            &G::bracket(&xi, &eta),
            1e-6,
        );
        // The coadjoint action is dual to the adjoint one, and a left action.
        let mu: G::Tangent = rng.tangent(1.0);
        let lhs = g.coadjoint(&mu).dot(&eta);
        let rhs = mu.dot(&g.inverse().adjoint(&eta));
        assert!(
            (lhs - rhs).abs() <= tol,
            "{name}: ⟨Ad*_g⁻¹ μ, η⟩ = ⟨μ, Ad_g⁻¹ η⟩: {lhs} vs {rhs}"
        );
        assert_close(
            &format!("{name}: Ad*_(gh)⁻¹ = Ad*_g⁻¹ Ad*_h⁻¹"),
            &g.compose(&h).coadjoint(&mu),
            &g.coadjoint(&h.coadjoint(&mu)),
            tol,
        );
    }
    assert!(n > 0);
}

/// The numeric bracket on basis vectors equals the exact structure constants of `exact`.
fn bracket_is<G: LieGroup>(name: &str, exact: &Algebra, tol: f64) {
    let n = G::Tangent::DIM;
    assert_eq!(exact.dim(), n, "{name}");
    for i in 0..n {
        for j in 0..n {
            let numeric = G::bracket(&G::Tangent::basis(i), &G::Tangent::basis(j));
            let mut want = G::Tangent::zero();
            for (k, c) in exact.bracket_basis(i, j) {
                want[*k] = c.to_f64();
            }
            assert_close(
                &format!("{name}: [{}, {}]", exact.names()[i], exact.names()[j]),
                &numeric,
                &want,
                tol,
            );
        }
    }
}

#[test]
fn se2() {
    group_laws::<Se2Element>("SE(2)", 1, 2.0, 1e-12);
    bracket_is::<Se2Element>("SE(2)", &families::se2(), 0.0);
}

#[test]
fn so3() {
    group_laws::<So3>("SO(3)", 2, 1.5, 1e-12);
    bracket_is::<So3>("SO(3)", &families::so3(), 0.0);
    // log near π stays the inverse of exp.
    let w = [
        0.0,
        (std::f64::consts::PI - 1e-6) * 0.6,
        (std::f64::consts::PI - 1e-6) * 0.8,
    ];
    assert_close("SO(3) near π", &So3::exp(&w).log(), &w, 1e-6);
}

#[test]
fn se3() {
    group_laws::<Se3>("SE(3)", 3, 1.5, 1e-12);
    bracket_is::<Se3>("SE(3)", &families::se3(), 0.0);
}

#[test]
fn heisenberg() {
    group_laws::<Heisenberg>("H3", 4, 2.0, 1e-12);
    bracket_is::<Heisenberg>("H3", &families::h3(), 0.0);
}

#[test]
fn vector_groups() {
    group_laws::<Rn<4>>("R4", 5, 2.0, 1e-12);
}

#[test]
fn the_oscillator_group() {
    group_laws::<OscElement>("Osc", 6, 1.0, 1e-8);
    // Its algebra is se(2) extended by the cocycle of the group cocycle ω(x₀, R_θ y₀):
    // C(e_x, e_y) = ∂²/∂s∂t [ω(t e_x, s e_y) − ω(s e_y, t e_x)] = 2, so C = 2 Vx*∧Vy*.
    let mut c = TwoForm::zero(3);
    c.set(1, 2, Rational::from(2));
    let exact = families::se2()
        .central_extension(&["A"], &[c])
        .unwrap()
        .algebra;
    bracket_is::<OscElement>("Osc", &exact, 1e-7);
}

/// ½ the area form on ℝ², a cocycle whose extension of ℝ² is the Heisenberg group.
#[derive(Clone, Copy, Debug, Default)]
struct HalfArea;

impl GroupCocycle<Rn<2>> for HalfArea {
    fn value(&self, g: &Rn<2>, h: &Rn<2>) -> f64 {
        (g.0[0] * h.0[1] - g.0[1] * h.0[0]) / 2.0
    }
}

#[test]
fn a_central_extension_of_the_plane_is_the_heisenberg_group() {
    type Ext = Extension<Rn<2>, HalfArea>;
    group_laws::<Ext>("R2 ×_B R", 7, 2.0, 1e-8);
    bracket_is::<Ext>("R2 ×_B R", &families::h3(), 1e-7);
    // The same products as the Heisenberg group's own, in the same coordinates.
    let mut rng = Lcg(lie_core::random::Lcg::new(8));
    for _ in 0..20 {
        let [a, b]: [[f64; 3]; 2] = [rng.tangent(2.0), rng.tangent(2.0)];
        let h = Heisenberg(a).compose(&Heisenberg(b));
        let e = Ext::new(Rn([a[0], a[1]]), a[2]).compose(&Ext::new(Rn([b[0], b[1]]), b[2]));
        assert_close("product", &[e.g.0[0], e.g.0[1], e.a], &h.0, 1e-14);
        // exp agrees too: on the plane, B vanishes along a line, so exp(ξ, α) = (ξ, α).
        let x = Ext::exp(&lie_dynamics::groups::Extended {
            base: [a[0], a[1]],
            central: a[2],
        });
        assert_close(
            "exp",
            &[x.g.0[0], x.g.0[1], x.a],
            &Heisenberg::exp(&a).0,
            1e-12,
        );
    }
}
