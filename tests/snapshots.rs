//! Snapshots of every renderer for the systems in `examples/specs/`: equations in every format,
//! Casimirs, H², and the printed form of every algebra, which must parse back to the same algebra.
//!
//! Snapshots are named (`<spec>_<system>_<format>`) and live in `tests/snapshots/`.

use lie::render::{render_casimirs, Format};

const SPECS: [&str; 12] = [
    "se2",
    "so3",
    "sl2",
    "h3",
    "osc",
    "circulation",
    "heavy_top",
    "galilei",
    "galilei3",
    "kirchhoff",
    "chaplygin",
    "contraction",
];

const FORMATS: [(&str, Format); 6] = [
    ("text", Format::Text),
    ("latex", Format::Latex),
    ("sympy", Format::Sympy),
    ("json", Format::Json),
    ("rust", Format::Rust),
    ("julia", Format::Julia),
];

/// The plain system of every algebra, then the declared systems.
fn systems(model: &lie::spec_file::Model) -> Vec<lie::spec_file::SystemModel> {
    let mut v: Vec<lie::spec_file::SystemModel> = model
        .algebras
        .iter()
        .map(lie::spec_file::implicit_system)
        .collect();
    v.extend(
        model
            .families
            .iter()
            .map(lie::spec_file::implicit_family_system),
    );
    v.extend(model.systems.iter().cloned());
    v
}

fn load(spec: &str) -> lie::spec_file::Model {
    let path = format!("{}/examples/specs/{spec}.lie", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    match lie::spec_file::load(&text) {
        Ok(m) => m,
        Err(e) => panic!("{path}: {:?}", e.errors()),
    }
}

#[test]
fn equations_in_every_format() {
    for spec in SPECS {
        let model = load(spec);
        for s in systems(&model) {
            let eq = s.equations();
            assert!(
                eq.energy_rate().is_zero(),
                "{spec}/{}: H not conserved",
                s.name
            );
            for (fname, f) in FORMATS {
                let out = eq.render(&s.name, f);
                if f == Format::Json {
                    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
                    assert_eq!(v["system"], s.name.as_str());
                }
                insta::assert_snapshot!(format!("{spec}_{}_{fname}", s.name), out);
            }
        }
    }
}

#[test]
fn casimirs_in_every_format() {
    for spec in SPECS {
        let model = load(spec);
        for s in systems(&model) {
            let c = s.tensor.casimirs(3).unwrap();
            let eq = s.equations();
            for x in &c {
                assert!(
                    eq.time_derivative(x).is_zero(),
                    "{spec}: a Casimir is not conserved"
                );
            }
            for (fname, f) in FORMATS {
                let out = render_casimirs(&s.name, s.tensor.coordinates(), 3, &c, f);
                if f == Format::Json {
                    let _: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
                }
                insta::assert_snapshot!(format!("{spec}_{}_casimirs_{fname}", s.name), out);
            }
        }
    }
}

#[test]
fn cohomology_of_every_algebra() {
    let mut out = String::new();
    for spec in SPECS {
        for a in load(spec).algebras {
            let h = a.algebra.second_cohomology();
            let classes: Vec<String> = h
                .basis
                .iter()
                .map(|c| c.display_wedges(a.algebra.names()))
                .collect();
            out.push_str(&format!(
                "{spec}/{}: dim H² = {} [{}]\n",
                a.name,
                h.dim(),
                classes.join(", ")
            ));
        }
    }
    insta::assert_snapshot!("cohomology", out);
}

#[test]
fn printed_algebras_parse_back_to_the_same_algebra() {
    for spec in SPECS {
        for a in load(spec).algebras {
            let text = lie::spec_file::print_algebra(&a.name, &a.algebra, &a.dual, &a.docs);
            let again =
                lie::spec_file::load(&text).unwrap_or_else(|e| panic!("{text}\n{:?}", e.errors()));
            let b = &again.algebras[0];
            assert_eq!(b.algebra, a.algebra, "{text}");
            assert_eq!(b.dual, a.dual);
            assert_eq!(b.docs, a.docs);
            assert_eq!(
                lie::spec_file::print_algebra(&b.name, &b.algebra, &b.dual, &b.docs),
                text
            );
        }
        for f in load(spec).families {
            let text = lie::spec_file::print_family(&f.name, &f.family, &f.dual, &f.docs);
            let again =
                lie::spec_file::load(&text).unwrap_or_else(|e| panic!("{text}\n{:?}", e.errors()));
            let b = &again.families[0];
            assert_eq!(b.family, f.family, "{text}");
            assert_eq!((&b.dual, &b.docs), (&f.dual, &f.docs));
            assert_eq!(
                lie::spec_file::print_family(&b.name, &b.family, &b.dual, &b.docs),
                text
            );
        }
    }
}

#[test]
fn json_and_sympy_expressions_parse_back_to_the_same_polynomials() {
    for spec in SPECS {
        let model = load(spec);
        for s in systems(&model) {
            let eq = s.equations();
            let names = s.tensor.coordinates().symbols().names().to_vec();
            let json: serde_json::Value =
                serde_json::from_str(&eq.render(&s.name, Format::Json)).unwrap();
            for (i, coord) in s.tensor.coordinates().dual.iter().enumerate() {
                let text = json["equations"][coord].as_str().unwrap();
                let back = lie::spec_file::parse_polynomial(text, &names)
                    .unwrap_or_else(|e| panic!("{spec}/{}: `{text}`: {e:?}", s.name));
                assert_eq!(back, eq.rhs(i), "{spec}/{}: {text}", s.name);
                let mag = json["magnetic"][coord].as_str().unwrap();
                assert_eq!(
                    &lie::spec_file::parse_polynomial(mag, &names).unwrap(),
                    eq.magnetic_part(i)
                );
            }
            let c = s.tensor.casimirs(3).unwrap();
            let out = render_casimirs(&s.name, s.tensor.coordinates(), 3, &c, Format::Json);
            let v: serde_json::Value = serde_json::from_str(&out).unwrap();
            for (k, text) in v["casimirs"].as_array().unwrap().iter().enumerate() {
                let back =
                    lie::spec_file::parse_polynomial(text.as_str().unwrap(), &names).unwrap();
                assert_eq!(back, c[k], "{spec}/{}", s.name);
            }
        }
    }
}
