//! The six macro instances: their equations (snapshots, reviewed against the paper), the generated
//! `rhs` and Jacobian against the exact equations at pseudo-random points, the generated bracket
//! against the exact one, and `algebra()` against what the `lie` command builds from spec text.

#[path = "../examples/common/instances.rs"]
mod instances;

use instances::*;
use lie::{DeclaredAlgebra, Equations, Rational, VectorField};

/// A small deterministic generator of points in [-1, 1).
struct Lcg(lie::exact::random::Lcg);

impl Lcg {
    fn next(&mut self) -> f64 {
        lie::numeric::symmetric(&mut self.0)
    }
    fn point<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.next())
    }
}

/// A random symmetric positive-definite matrix: AᵀA + N·I.
fn spd<const N: usize>(rng: &mut Lcg) -> [[f64; N]; N] {
    let a: [[f64; N]; N] = std::array::from_fn(|_| rng.point());
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let s: f64 = (0..N).map(|k| a[k][i] * a[k][j]).sum();
            s + if i == j { N as f64 } else { 0.0 }
        })
    })
}

fn inverse<const N: usize>(m: &[[f64; N]; N]) -> [[f64; N]; N] {
    lie::numeric::spd_inverse(m).unwrap()
}

/// The exact equations evaluated at μ, with parameters and (kinetic case) gradient M⁻¹μ.
fn exact_rhs<const N: usize>(
    eq: &Equations,
    mu: &[f64; N],
    params: &[f64],
    minv: Option<&[[f64; N]; N]>,
) -> [f64; N] {
    let mut point: Vec<f64> = mu.to_vec();
    point.extend_from_slice(params);
    if let Some(mi) = minv {
        for row in mi {
            point.push((0..N).map(|k| row[k] * mu[k]).sum());
        }
    }
    std::array::from_fn(|i| eq.rhs(i).eval_f64(&point).unwrap())
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-11 * (1.0 + a.abs().max(b.abs()))
}

/// rhs against the exact equations, and the Jacobian against central differences of rhs.
fn check_field<const N: usize, F: VectorField<N>>(
    f: &F,
    eq: &Equations,
    params: &[f64],
    minv: Option<&[[f64; N]; N]>,
    rng: &mut Lcg,
) {
    for _ in 0..50 {
        let mu: [f64; N] = rng.point();
        let got = f.rhs(&mu);
        let want = exact_rhs(eq, &mu, params, minv);
        for i in 0..N {
            assert!(
                close(got[i], want[i]),
                "rhs[{i}]: {} vs {}",
                got[i],
                want[i]
            );
        }
        let jac = f.jacobian(&mu);
        let h = 1e-6;
        for k in 0..N {
            let (mut a, mut b) = (mu, mu);
            a[k] += h;
            b[k] -= h;
            let (fa, fb) = (f.rhs(&a), f.rhs(&b));
            for i in 0..N {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                assert!(
                    (jac[i][k] - fd).abs() < 1e-7,
                    "J[{i}][{k}]: {} vs {fd}",
                    jac[i][k]
                );
            }
        }
    }
}

#[test]
fn circulation() {
    let mut rng = Lcg(lie::exact::random::Lcg::new(1));
    let m = spd::<3>(&mut rng);
    let body = Circulation::new(0.7, m).unwrap();
    check_field(
        &body,
        &Circulation::equations(),
        &[0.7],
        Some(&inverse(&m)),
        &mut rng,
    );
    insta::assert_snapshot!(
        "macro_circulation",
        Circulation::equations().render("Circulation", lie::render::Format::Text)
    );
    let c = Circulation::casimirs(2).unwrap();
    let s = Circulation::tensor().coordinates().symbols();
    assert_eq!(c[0].display(&s).to_string(), "2*Pi*Gamma + Px^2 + Py^2");
    // Γ → 0 gives Kirchhoff's equations in the plane.
    let k = Kirchhoff2::new(m).unwrap();
    let still = Circulation::new(0.0, m).unwrap();
    for _ in 0..10 {
        let mu: [f64; 3] = rng.point();
        assert_eq!(still.rhs(&mu), k.rhs(&mu));
    }
    // The energy is conserved along the flow: dH/dt = ∇H · rhs = 0.
    for _ in 0..10 {
        let mu: [f64; 3] = rng.point();
        let g = body.gradient(&mu);
        let f = body.rhs(&mu);
        assert!((0..3).map(|i| g[i] * f[i]).sum::<f64>().abs() < 1e-14);
    }
}

#[test]
fn oscillator_geodesics() {
    let mut rng = Lcg(lie::exact::random::Lcg::new(2));
    let m = spd::<4>(&mut rng);
    let s = OscGeodesic::new(m).unwrap();
    check_field(
        &s,
        &OscGeodesic::equations(),
        &[],
        Some(&inverse(&m)),
        &mut rng,
    );
    insta::assert_snapshot!(
        "macro_osc_geodesic",
        OscGeodesic::equations().render("OscGeodesic", lie::render::Format::Text)
    );
}

#[test]
fn free_rigid_body() {
    let mut rng = Lcg(lie::exact::random::Lcg::new(3));
    let inertia = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]];
    let b = RigidBody::new(inertia).unwrap();
    check_field(
        &b,
        &RigidBody::equations(),
        &[],
        Some(&inverse(&inertia)),
        &mut rng,
    );
    // Euler: ṁ1 = (1/I3 − 1/I2) m2 m3.
    let mu = [0.3, -0.5, 0.7];
    assert!(close(b.rhs(&mu)[0], (1.0 / 3.0 - 0.5) * mu[1] * mu[2]));
    insta::assert_snapshot!(
        "macro_rigid_body",
        RigidBody::equations().render("RigidBody", lie::render::Format::Text)
    );
}

#[test]
fn charged_particle_and_kaluza_klein() {
    let mut rng = Lcg(lie::exact::random::Lcg::new(4));
    let p = Charged::new(1.5);
    check_field(&p, &Charged::equations(), &[1.5], None, &mut rng);
    let kk = ChargedKaluzaKlein::new();
    check_field(&kk, &ChargedKaluzaKlein::equations(), &[], None, &mut rng);
    // On the level set e = B the Kaluza–Klein flow is the magnetic one: ṗ has the same form with
    // the charge coordinate in place of B.
    let mu = [0.2, -0.4, 1.5];
    let f = kk.rhs(&mu);
    let g = p.rhs(&[0.2, -0.4]);
    assert!(close(f[0], g[0]) && close(f[1], g[1]) && f[2] == 0.0);
    insta::assert_snapshot!(
        "macro_charged",
        Charged::equations().render("Charged", lie::render::Format::Text)
    );
    insta::assert_snapshot!(
        "macro_charged_kk",
        ChargedKaluzaKlein::equations().render("ChargedKaluzaKlein", lie::render::Format::Text)
    );
}

#[test]
fn kirchhoff_in_three_dimensions() {
    let mut rng = Lcg(lie::exact::random::Lcg::new(5));
    let m = spd::<6>(&mut rng);
    let k = Kirchhoff::new(m).unwrap();
    check_field(
        &k,
        &Kirchhoff::equations(),
        &[],
        Some(&inverse(&m)),
        &mut rng,
    );
    // Π̇ = Π × Ω + P × V, Ṗ = P × Ω with (Ω, V) = M⁻¹ (Π, P).
    let mu: [f64; 6] = rng.point();
    let w = k.gradient(&mu);
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let (pi, p) = ([mu[0], mu[1], mu[2]], [mu[3], mu[4], mu[5]]);
    let (om, v) = ([w[0], w[1], w[2]], [w[3], w[4], w[5]]);
    let (a, b, c) = (cross(pi, om), cross(p, v), cross(p, om));
    let f = k.rhs(&mu);
    for i in 0..3 {
        assert!(close(f[i], a[i] + b[i]));
        assert!(close(f[3 + i], c[i]));
    }
    insta::assert_snapshot!(
        "macro_kirchhoff",
        Kirchhoff::equations().render("Kirchhoff", lie::render::Format::Text)
    );
}

#[test]
fn brackets_and_algebras_agree_with_the_command() {
    let load = |f: &str| {
        let text =
            std::fs::read_to_string(format!("{}/examples/specs/{f}", env!("CARGO_MANIFEST_DIR")))
                .unwrap();
        lie::spec_file::load(&text).unwrap()
    };
    assert_eq!(
        Se2::algebra(),
        load("se2.lie").algebra("Se2").unwrap().algebra
    );
    assert_eq!(
        Osc::algebra(),
        load("osc.lie").algebra("Osc").unwrap().algebra
    );
    assert_eq!(
        So3::algebra(),
        load("so3.lie").algebra("So3").unwrap().algebra
    );
    assert_eq!(H3::algebra(), load("h3.lie").algebra("H3").unwrap().algebra);
    assert_eq!(
        Se3::algebra(),
        lie::families::se3()
            .change_basis(
                ["e1", "e2", "e3", "t1", "t2", "t3"],
                &lie::Matrix::identity(6)
            )
            .unwrap()
    );
    assert_eq!(<Se2 as DeclaredAlgebra>::DUAL, &["Pi", "Px", "Py"]);
    // The numeric bracket against the exact one at pseudo-random points.
    let mut rng = Lcg(lie::exact::random::Lcg::new(6));
    let exact = Se3::algebra();
    for _ in 0..20 {
        let x: [f64; 6] = rng.point();
        let y: [f64; 6] = rng.point();
        // Exact at rational approximations of the points.
        let q = |v: &[f64; 6]| -> Vec<Rational> {
            v.iter()
                .map(|a| Rational::new((a * 1e6).round() as i64, 1_000_000).unwrap())
                .collect()
        };
        let (xq, yq) = (q(&x), q(&y));
        let xr: [f64; 6] = std::array::from_fn(|i| xq[i].to_f64());
        let yr: [f64; 6] = std::array::from_fn(|i| yq[i].to_f64());
        let want = exact.bracket(&xq, &yq).unwrap();
        let got = Se3.bracket(&xr, &yr);
        let vec = Se3.bracket_vector(&xr.into(), &yr.into());
        for i in 0..6 {
            assert!(close(got[i], want[i].to_f64()));
            assert_eq!(vec[i], got[i]);
        }
    }
}

#[test]
fn bad_mass_matrices_are_refused() {
    assert!(Circulation::new(1.0, [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).is_err());
    assert!(RigidBody::new([[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).is_err());
}

/// The leaves of a Poisson tensor as orbits of the affine coadjoint action: at sample points the
/// action keeps every Casimir, and its generators span exactly the image of Λ(μ).
fn check_leaves(t: &lie::PoissonTensor, params: &[f64], seed: u64) {
    let aff = lie::AffineCoadjoint::for_tensor(t, params).expect("a cocycle");
    let n = t.dim();
    let casimirs = t.casimirs(2).unwrap();
    let mut rng = Lcg(lie::exact::random::Lcg::new(seed));
    for _ in 0..10 {
        let mu: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let xi: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let moved = aff.act(&xi, &mu);
        let point = |m: &[f64]| {
            let mut p = m.to_vec();
            p.extend_from_slice(params);
            p.extend(std::iter::repeat_n(0.0, n));
            p
        };
        for c in &casimirs {
            let (a, b) = (
                c.eval_f64(&point(&mu)).unwrap(),
                c.eval_f64(&point(&moved)).unwrap(),
            );
            assert!(close(a, b), "a Casimir moved along an orbit: {a} vs {b}");
        }
        let l = t.eval_f64(&mu, params).unwrap();
        let image: Vec<Vec<f64>> = (0..n).map(|k| (0..n).map(|i| l[i][k]).collect()).collect();
        let gens: Vec<Vec<f64>> = (0..n).map(|i| aff.generator(i, &mu)).collect();
        let r_image = lie::numeric_rank(&image, 1e-9).unwrap();
        let r_gens = lie::numeric_rank(&gens, 1e-9).unwrap();
        let both: Vec<Vec<f64>> = image.iter().chain(&gens).cloned().collect();
        assert_eq!(r_image, r_gens);
        assert_eq!(
            lie::numeric_rank(&both, 1e-9).unwrap(),
            r_image,
            "the orbit leaves the leaf"
        );
    }
}

#[test]
fn symplectic_leaves_are_affine_orbits() {
    check_leaves(&Circulation::tensor(), &[0.7], 11);
    check_leaves(&Circulation::tensor(), &[-2.0], 12);
    check_leaves(&Kirchhoff2::tensor(), &[], 13);
    check_leaves(&OscGeodesic::tensor(), &[], 14);
    check_leaves(&RigidBody::tensor(), &[], 15);
    check_leaves(&Charged::tensor(), &[1.5], 16);
    check_leaves(&Kirchhoff::tensor(), &[], 17);
}

mod keyword_parameters {
    lie::spec! {
        /// se(2) with a magnetic term whose parameter is named like a Rust keyword.
        pub algebra Plane {
            basis Omega, Vx, Vy;
            [Omega, Vx] = Vy;
            [Omega, Vy] = -Vx;
        }
        /// The parameters become raw identifiers: `r#type`, `r#match`.
        pub system Keyworded on Plane {
            magnetic (Vx, Vy) = type + 2*match;
            hamiltonian kinetic;
        }
    }

    #[test]
    fn a_parameter_named_like_a_keyword_is_a_raw_identifier() {
        let m = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]];
        let s = Keyworded::new(0.5, 0.25, m).unwrap();
        assert_eq!((s.r#type, s.r#match), (0.5, 0.25));
        // The magnetic term is (type + 2 match) Vx*∧Vy* = 1 · Vx*∧Vy*: Π̇ has no magnetic part, and
        // Ṗx = … + B Vy with B = 1 (the same as a circulation Γ = 1).
        let c = super::Circulation::new(1.0, m).unwrap();
        let mu = [0.3, -0.2, 0.7];
        let (a, b) = (s.rhs(&mu), c.rhs(&mu));
        for i in 0..3 {
            assert!((a[i] - b[i]).abs() < 1e-15, "{a:?} vs {b:?}");
        }
    }
}

mod hamiltonian_parameters {
    lie::spec! {
        /// so(3).
        pub algebra Body {
            basis e1, e2, e3;
            dual m1, m2, m3;
            [e1, e2] = e3;
            [e2, e3] = e1;
            [e3, e1] = e2;
        }
        /// A rigid body whose first inertia is a parameter (`a` = 1/I₁) and a torque `g` about e3:
        /// names in the Hamiltonian that are not coordinates are parameters.
        pub system Weighted on Body {
            hamiltonian 1/2*a*m1^2 + 1/2*m2^2 + 1/2*m3^2 + g*m3;
        }
    }

    #[test]
    fn a_parameter_in_the_hamiltonian_is_a_field_and_enters_the_equations() {
        let s = Weighted::new(2.0, 0.1);
        assert_eq!((s.a, s.g), (2.0, 0.1));
        let m = [1.0, 0.5, 0.2];
        // μ̇ = μ × ∇H with ∇H = (a m1, m2, m3 + g), by hand.
        let grad = [s.a * m[0], m[1], m[2] + s.g];
        let want = [
            m[1] * grad[2] - m[2] * grad[1],
            m[2] * grad[0] - m[0] * grad[2],
            m[0] * grad[1] - m[1] * grad[0],
        ];
        let got = s.rhs(&m);
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() < 1e-15, "{got:?} vs {want:?}");
        }
        assert_eq!(Weighted::tensor().coordinates().parameters, ["a", "g"]);
    }
}
