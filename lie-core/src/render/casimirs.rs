//! Casimirs in every format.

use super::*;

/// Renders a list of Casimirs (polynomials in the layout of `coords`) in a format.
pub fn render_casimirs(
    name: &str,
    coords: &Coordinates,
    degree: u32,
    casimirs: &[Polynomial],
    format: Format,
) -> String {
    let mut out = String::new();
    let expr =
        |p: &Polynomial, style: Style| render_polynomial(p, style, &styled_vars(coords, style));
    match format {
        Format::Text => {
            let _ = writeln!(
                out,
                "{name}: {} polynomial Casimir{} of degree ≤ {degree}",
                casimirs.len(),
                if casimirs.len() == 1 { "" } else { "s" }
            );
            for (k, p) in casimirs.iter().enumerate() {
                let _ = writeln!(out, "C{} = {}", k + 1, expr(p, Style::Text));
            }
        }
        Format::Latex => {
            let _ = writeln!(out, "% {name}: Casimirs of degree at most {degree}");
            let _ = writeln!(out, "\\[");
            let _ = writeln!(out, "\\begin{{aligned}}");
            for (k, p) in casimirs.iter().enumerate() {
                let end = if k + 1 < casimirs.len() { " \\\\" } else { "" };
                let _ = writeln!(out, "  C_{{{}}} &= {}{end}", k + 1, expr(p, Style::Latex));
            }
            let _ = writeln!(out, "\\end{{aligned}}");
            let _ = writeln!(out, "\\]");
        }
        Format::Sympy => {
            let names = coords.symbols();
            let list: Vec<&str> = names.names()[..coords.dual.len() + coords.parameters.len()]
                .iter()
                .map(|s| s.as_str())
                .collect();
            let _ = writeln!(
                out,
                "# {name}: polynomial Casimirs of degree at most {degree}, exact, for SymPy."
            );
            let _ = writeln!(out, "from sympy import Rational, symbols");
            let _ = writeln!(out);
            let py = python_names(names.names());
            let _ = writeln!(
                out,
                "{} = symbols(\"{}\")",
                py[..list.len()].join(", "),
                list.join(" ")
            );
            let _ = writeln!(out);
            let _ = writeln!(out, "casimirs = [");
            for p in casimirs {
                let _ = writeln!(out, "    {},", sympy_exact(p, coords));
            }
            let _ = writeln!(out, "]");
        }
        Format::Json => {
            let v: Vec<String> = casimirs.iter().map(|p| expr(p, Style::Sympy)).collect();
            let _ = writeln!(
                out,
                "{{\"system\": {}, \"degree\": {degree}, \"coordinates\": {}, \"parameters\": {}, \"symbols\": {}, \"casimirs\": {}}}",
                json_string(name),
                json_list(&coords.dual),
                json_list(&coords.parameters),
                json_symbols(&symbol_kinds(coords)),
                json_list(&v)
            );
        }
        Format::Rust => {
            let f = snake_case(name);
            let n = coords.dual.len();
            let p = coords.parameters.len();
            let _ = writeln!(
                out,
                "/// The polynomial Casimirs of `{name}` of degree at most {degree}."
            );
            let _ = writeln!(out, "///");
            let _ = writeln!(out, "/// `mu` = [{}]", coords.dual.join(", "));
            if p > 0 {
                let _ = writeln!(out, "/// `params` = [{}]", coords.parameters.join(", "));
            }
            let _ = writeln!(
                out,
                "#[allow(unused_variables, clippy::all)]\npub fn {f}_casimirs(mu: &[f64; {n}], params: &[f64; {p}]) -> [f64; {}] {{",
                casimirs.len()
            );
            let _ = writeln!(out, "    [");
            for c in casimirs {
                let _ = writeln!(out, "        {},", expr(c, Style::Rust));
            }
            let _ = writeln!(out, "    ]");
            let _ = writeln!(out, "}}");
        }
        Format::Julia => {
            let f = snake_case(name);
            let names = julia_names(coords.symbols().names());
            let _ = writeln!(
                out,
                "# {name}: polynomial Casimirs of degree at most {degree}, for Julia."
            );
            let _ = writeln!(out, "# u = [{}]", coords.dual.join(", "));
            let _ = writeln!(out, "# p = [{}]", coords.parameters.join(", "));
            let _ = writeln!(out, "function {f}_casimirs(u, p)");
            julia_unpack(&mut out, &names, coords.dual.len(), coords.parameters.len());
            let v: Vec<String> = casimirs.iter().map(|c| julia_expr(c, &names)).collect();
            let _ = writeln!(out, "    return [{}]", v.join(", "));
            let _ = writeln!(out, "end");
        }
    }
    out
}
