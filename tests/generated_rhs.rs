//! The Rust source that `lie derive --format rust` prints compiles and computes the exact
//! equations: the files in `tests/generated/` are included here, checked against what the
//! renderer prints now, and evaluated against the exact polynomials at sample points.
//!
//! To regenerate: `cargo run -- derive examples/specs/circulation.lie --system Circulation
//! --format rust > tests/generated/circulation_rhs.rs` (and likewise for `so3.lie`, `RigidBody`).

mod generated {
    include!("generated/circulation_rhs.rs");
    include!("generated/rigid_body_rhs.rs");
}

fn system(spec: &str, name: &str) -> lie::spec_file::SystemModel {
    let path = format!("{}/examples/specs/{spec}.lie", env!("CARGO_MANIFEST_DIR"));
    let model = lie::spec_file::load(&std::fs::read_to_string(path).unwrap()).unwrap();
    model.system(name).unwrap()
}

#[test]
fn generated_files_are_current() {
    for (spec, name, file) in [
        ("circulation", "Circulation", "circulation_rhs.rs"),
        ("so3", "RigidBody", "rigid_body_rhs.rs"),
    ] {
        let now = system(spec, name)
            .equations()
            .render(name, lie::render::Format::Rust);
        let path = format!("{}/tests/generated/{file}", env!("CARGO_MANIFEST_DIR"));
        assert_eq!(
            std::fs::read_to_string(path).unwrap(),
            now,
            "regenerate {file}"
        );
    }
}

#[test]
fn generated_rhs_matches_the_exact_equations() {
    let circ = system("circulation", "Circulation").equations();
    let rb = system("so3", "RigidBody").equations();
    for k in 0..20 {
        let t = k as f64 * 0.37 - 3.0;
        let mu = [t.sin(), 0.5 * t, t.cos() * 2.0];
        let grad = [0.3 * t, -t.cos(), 1.0 + t * t];
        let gamma = [0.25 + t];
        let got = generated::circulation_rhs(&mu, &grad, &gamma);
        // Layout: mu, then parameters, then gradient.
        let point: Vec<f64> = mu.iter().chain(&gamma).chain(&grad).copied().collect();
        for (i, g) in got.iter().enumerate() {
            let exact = circ.rhs(i).eval_f64(&point).unwrap();
            assert!((g - exact).abs() <= 1e-12 * (1.0 + exact.abs()));
        }
        let got = generated::rigid_body_rhs(&mu, &[]);
        for (i, g) in got.iter().enumerate() {
            let exact = rb.rhs(i).eval_f64(&mu).unwrap();
            assert!((g - exact).abs() <= 1e-12 * (1.0 + exact.abs()));
        }
    }
}
