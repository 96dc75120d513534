//! `lie check`: validate every item of a spec file and say what was checked.

use lie::spec_file::Model;

/// The verdicts on every item of a file.
pub fn check(model: &Model) -> String {
    let mut out = String::new();
    for a in &model.algebras {
        match &a.extension {
            None => out.push_str(&format!(
                "algebra {}: dimension {}, antisymmetric, Jacobi identity holds\n",
                a.name,
                a.algebra.dim()
            )),
            Some(e) => {
                let central = &a.algebra.names()[a.algebra.dim() - e.cocycles.len()..];
                out.push_str(&format!(
                    "algebra {} = extend {} by {}: dimension {}, cocycle condition holds, {}\n",
                    a.name,
                    e.base,
                    central.join(", "),
                    a.algebra.dim(),
                    if e.split {
                        "split (every cocycle is a coboundary)"
                    } else {
                        "not split (a non-zero class in H²)"
                    }
                ));
            }
        }
    }
    for f in &model.families {
        out.push_str(&format!(
            "algebra {}: dimension {}, parameters {}, antisymmetric, Jacobi identity holds identically in the parameters\n",
            f.name,
            f.family.dim(),
            f.family.parameters().join(", ")
        ));
    }
    for s in &model.systems {
        let c = s.tensor.coordinates();
        let sign = match s.tensor.sign() {
            lie::Sign::Minus => "minus",
            lie::Sign::Plus => "plus",
        };
        let mag = if s.tensor.magnetic().is_zero() {
            String::new()
        } else {
            let names = s.tensor.basis();
            let mut parts: Vec<String> = Vec::new();
            for (r, f) in s.tensor.magnetic().per_parameter.iter().enumerate() {
                if !f.is_zero() {
                    parts.push(format!("{}·({})", c.parameters[r], f.display_wedges(names)));
                }
            }
            if !s.tensor.magnetic().constant.is_zero() {
                parts.push(s.tensor.magnetic().constant.display_wedges(names));
            }
            let params = lie::Symbols::new(c.parameters.iter().cloned());
            for (m, f) in &s.tensor.magnetic().monomials {
                let m = lie::Polynomial::term(lie::Rational::ONE, m.clone());
                parts.push(format!(
                    "{}·({})",
                    m.display(&params),
                    f.display_wedges(names)
                ));
            }
            format!(", magnetic term {}", parts.join(" + "))
        };
        let ham = match &s.hamiltonian {
            lie::Hamiltonian::Kinetic => "kinetic Hamiltonian".to_string(),
            lie::Hamiltonian::Polynomial(p) => {
                format!("Hamiltonian {}", p.display(&c.symbols()))
            }
        };
        let why = if s.tensor.magnetic().is_zero() {
            "Poisson (the Jacobi identity of the algebra)"
        } else {
            "Poisson (the Jacobi identity of the algebra, and the magnetic term a 2-cocycle)"
        };
        out.push_str(&format!(
            "system {} on {}: {sign} bracket{mag}, {why}, {ham}\n",
            s.name, s.on
        ));
    }
    let n = model.algebras.len() + model.families.len() + model.systems.len();
    out.push_str(&format!(
        "{n} item{} checked, all valid\n",
        if n == 1 { "" } else { "s" }
    ));
    out
}
