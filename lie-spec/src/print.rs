//! Prints algebras back as spec text that parses again to the same algebra.

use lie_core::Algebra;

/// The spec text of an algebra item: its basis, dual coordinates and non-zero brackets.
///
/// ```
/// let se2 = lie_core::families::se2();
/// let text = lie_spec::print_algebra("Se2", &se2, &["Pi".into(), "Px".into(), "Py".into()], &[]);
/// assert_eq!(text, "algebra Se2 {\n    basis Omega, Vx, Vy;\n    dual Pi, Px, Py;\n    [Omega, Vx] = Vy;\n    [Omega, Vy] = -Vx;\n}\n");
/// ```
pub fn print_algebra(name: &str, algebra: &Algebra, dual: &[String], docs: &[String]) -> String {
    let mut out = String::new();
    for d in docs {
        out.push_str(&format!("///{d}\n"));
    }
    out.push_str(&format!("algebra {name} {{\n"));
    out.push_str(&format!("    basis {};\n", algebra.names().join(", ")));
    if !dual.is_empty() {
        out.push_str(&format!("    dual {};\n", dual.join(", ")));
    }
    for (i, j, v) in algebra.nonzero_brackets() {
        out.push_str(&format!(
            "    [{}, {}] = {};\n",
            algebra.names()[i],
            algebra.names()[j],
            algebra.display_element(v)
        ));
    }
    out.push_str("}\n");
    out
}
