//! The resolver's tests: the spec language's building blocks, systems and families checked against
//! the core's constructors and answers reached another way, its documented limits from both
//! sides, and each stage's messages checked exactly.

mod blocks;
mod errors;
mod limits;
mod systems;

use lie_core::{Algebra, Hamiltonian, Polynomial};
use lie_spec::{LoadError, Model};

/// The model of a spec that must load.
pub fn load(text: &str) -> Model {
    match lie_spec::load(text) {
        Ok(m) => m,
        Err(e) => panic!("{:?}", e.errors()),
    }
}

/// The algebra `name` of a spec that must load.
pub fn algebra(text: &str, name: &str) -> Algebra {
    load(text).algebra(name).expect("declared").algebra.clone()
}

/// An algebra for systems to stand on: a, b with [a, b] = b (coordinates mu_a, mu_b).
pub const ALGEBRA: &str = "algebra X { basis a, b; [a, b] = b; }\n";

/// The Hamiltonian `text` of a system on [`ALGEBRA`], or the error loading it.
pub fn hamiltonian(text: &str) -> Result<Polynomial, LoadError> {
    let spec = format!("{ALGEBRA}system S on X {{ hamiltonian {text}; }}\n");
    let model = lie_spec::load(&spec)?;
    match model.system("S").expect("the system").hamiltonian {
        Hamiltonian::Polynomial(p) => Ok(p),
        Hamiltonian::Kinetic => panic!("a polynomial Hamiltonian"),
    }
}

/// Every message of a load error, one a line.
pub fn message(e: LoadError) -> String {
    e.errors()
        .iter()
        .map(|e| e.message.clone())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first coordinate of [`ALGEBRA`]'s dual.
pub fn mu_a() -> Polynomial {
    Polynomial::var(0)
}
