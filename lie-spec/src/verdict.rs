//! The verdict on each checked item of a spec, one line each, as `lie check` prints them: what
//! was checked and that it holds (a model exists only when every check passed).

use crate::{AlgebraModel, FamilyModel, SystemModel};

/// `algebra so3: dimension 3, antisymmetric, Jacobi identity holds`, or for an extension the
/// cocycle condition and whether it splits.
pub fn algebra_verdict(a: &AlgebraModel) -> String {
    match &a.extension {
        None => format!(
            "algebra {}: dimension {}, antisymmetric, Jacobi identity holds",
            a.name,
            a.algebra.dim()
        ),
        Some(e) => {
            let central = &a.algebra.names()[a.algebra.dim() - e.cocycles.len()..];
            format!(
                "algebra {} = extend {} by {}: dimension {}, cocycle condition holds, {}",
                a.name,
                e.base,
                central.join(", "),
                a.algebra.dim(),
                if e.split {
                    "split (every cocycle is a coboundary)"
                } else {
                    "not split (a non-zero class in H²)"
                }
            )
        }
    }
}

/// The verdict on an algebra with parameters in its brackets: Jacobi identically in them.
pub fn family_verdict(f: &FamilyModel) -> String {
    format!(
        "algebra {}: dimension {}, parameters {}, antisymmetric, Jacobi identity holds identically in the parameters",
        f.name,
        f.family.dim(),
        f.family.parameters().join(", ")
    )
}

/// The verdict on a system: its bracket, magnetic term, why it is Poisson, and its Hamiltonian.
pub fn system_verdict(s: &SystemModel) -> String {
    use lie_core::{Hamiltonian, Polynomial, Rational, Sign, Symbols};
    let c = s.tensor.coordinates();
    let sign = match s.tensor.sign() {
        Sign::Minus => "minus",
        Sign::Plus => "plus",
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
        let params = Symbols::new(c.parameters.iter().cloned());
        for (m, f) in &s.tensor.magnetic().monomials {
            let m = Polynomial::term(Rational::ONE, m.clone());
            parts.push(format!(
                "{}·({})",
                m.display(&params),
                f.display_wedges(names)
            ));
        }
        format!(", magnetic term {}", parts.join(" + "))
    };
    let ham = match &s.hamiltonian {
        Hamiltonian::Kinetic => "kinetic Hamiltonian".to_string(),
        Hamiltonian::Polynomial(p) => format!("Hamiltonian {}", p.display(&c.symbols())),
    };
    let why = if s.tensor.magnetic().is_zero() {
        "Poisson (the Jacobi identity of the algebra)"
    } else {
        "Poisson (the Jacobi identity of the algebra, and the magnetic term a 2-cocycle)"
    };
    format!(
        "system {} on {}: {sign} bracket{mag}, {why}, {ham}",
        s.name, s.on
    )
}
