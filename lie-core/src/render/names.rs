//! Names as each output language writes them: display names (Greek letters, subscripts), LaTeX
//! commands pdflatex sets, Python and Julia identifiers that no builtin or helper takes.

use super::*;

pub(super) const GREEK: [(&str, &str, &str); 35] = [
    ("alpha", "α", "\\alpha"),
    ("beta", "β", "\\beta"),
    ("gamma", "γ", "\\gamma"),
    ("delta", "δ", "\\delta"),
    ("epsilon", "ε", "\\epsilon"),
    ("zeta", "ζ", "\\zeta"),
    ("eta", "η", "\\eta"),
    ("theta", "θ", "\\theta"),
    ("iota", "ι", "\\iota"),
    ("kappa", "κ", "\\kappa"),
    ("lambda", "λ", "\\lambda"),
    ("mu", "μ", "\\mu"),
    ("nu", "ν", "\\nu"),
    ("xi", "ξ", "\\xi"),
    ("pi", "π", "\\pi"),
    ("rho", "ρ", "\\rho"),
    ("sigma", "σ", "\\sigma"),
    ("tau", "τ", "\\tau"),
    ("upsilon", "υ", "\\upsilon"),
    ("phi", "φ", "\\phi"),
    ("chi", "χ", "\\chi"),
    ("psi", "ψ", "\\psi"),
    ("omega", "ω", "\\omega"),
    ("Gamma", "Γ", "\\Gamma"),
    ("Delta", "Δ", "\\Delta"),
    ("Theta", "Θ", "\\Theta"),
    ("Lambda", "Λ", "\\Lambda"),
    ("Xi", "Ξ", "\\Xi"),
    ("Pi", "Π", "\\Pi"),
    ("Sigma", "Σ", "\\Sigma"),
    ("Upsilon", "Υ", "\\Upsilon"),
    ("Phi", "Φ", "\\Phi"),
    ("Psi", "Ψ", "\\Psi"),
    ("Omega", "Ω", "\\Omega"),
    ("Chi", "Χ", "\\Chi"),
];

/// Splits a name into a Greek letter (when it starts with one, followed by nothing, a digit or
/// `_`) and the rest.
pub(super) fn split_greek(name: &str) -> Option<(&'static str, &'static str, &str)> {
    let mut best: Option<(&'static str, &'static str, &str)> = None;
    for (word, uni, tex) in GREEK {
        if let Some(rest) = name.strip_prefix(word) {
            let ok = rest.is_empty()
                || rest.starts_with('_')
                || rest.starts_with(|c: char| c.is_ascii_digit());
            let longer = best.is_none_or(|(_, _, r)| rest.len() < r.len());
            if ok && longer {
                best = Some((uni, tex, rest));
            }
        }
    }
    best
}

/// The display form of a variable or basis name in a style.
///
/// ```
/// use lie_core::render::{display_name, Style};
/// assert_eq!(display_name("Pi", Style::Text), "Π");
/// assert_eq!(display_name("Pi", Style::Latex), "\\Pi");
/// assert_eq!(display_name("Px", Style::Latex), "P_{x}");
/// assert_eq!(display_name("mu_Omega", Style::Latex), "\\mu_{\\Omega}");
/// assert_eq!(display_name("Gamma", Style::Sympy), "Gamma");
/// ```
pub fn display_name(name: &str, style: Style) -> String {
    match style {
        Style::Sympy | Style::Rust => name.to_string(),
        Style::Text => match split_greek(name) {
            Some((uni, _, rest)) => {
                let rest = rest.strip_prefix('_').map_or(rest.to_string(), |r| {
                    format!("_{}", display_name(r, Style::Text))
                });
                format!("{uni}{rest}")
            }
            None => match name.split_once('_') {
                Some((a, b)) if !a.is_empty() && !b.is_empty() => {
                    format!("{a}_{}", display_name(b, Style::Text))
                }
                _ => name.to_string(),
            },
        },
        Style::Latex if !name.is_ascii() => latex_unicode(name),
        Style::Latex if !latex_shaped(name) => latex_mathrm(name),
        Style::Latex => {
            let (head, rest) = match split_greek(name) {
                Some((_, tex, rest)) => (tex.to_string(), rest),
                None => {
                    let mut it = name.char_indices();
                    let first_len = it.next().map_or(0, |(_, c)| c.len_utf8());
                    let (h, r) = name.split_at(first_len);
                    // `Px` is P_x and `P12` is P_{12}; a longer word (`eps`, `end`) is
                    // upright, whatever other names stand beside it, with a trailing index as a
                    // subscript (`eps1`).
                    let one_more = r.chars().count() == 1;
                    let digits = !r.is_empty() && r.chars().all(|c| c.is_ascii_digit());
                    if r.starts_with('_') || r.is_empty() || one_more || digits {
                        (h.to_string(), r)
                    } else {
                        let word = name.trim_end_matches(|c: char| c.is_ascii_digit());
                        let index = &name[word.len()..];
                        let upright = format!("\\mathrm{{{}}}", word.replace('_', "\\_"));
                        return if index.is_empty() || word.ends_with('_') {
                            latex_mathrm(name)
                        } else {
                            format!("{upright}_{{{index}}}")
                        };
                    }
                }
            };
            let rest = rest.strip_prefix('_').unwrap_or(rest);
            if rest.is_empty() {
                head
            } else if rest.chars().all(|c| c.is_ascii_digit()) {
                // An index: `P12` is `P_{12}`, not `P_{1_{2}}`.
                format!("{head}_{{{rest}}}")
            } else {
                format!("{head}_{{{}}}", display_name(rest, Style::Latex))
            }
        }
    }
}

/// A name with characters beyond ASCII, for pdflatex: Greek letters as their commands (`α`
/// `\\alpha`, `µ` `\\mu`), `ℏ` as `\\hbar`, mathematical bold letters as `\\mathbf`, any other
/// character spelled by its code point; ASCII kept (underscores escaped), a trailing index as a
/// subscript.
pub(super) fn latex_unicode(name: &str) -> String {
    let word = name.trim_end_matches(|c: char| c.is_ascii_digit());
    let index = &name[word.len()..];
    let mut out = String::new();
    for c in word.chars() {
        let s = c.to_string();
        if let Some((_, _, tex)) = GREEK.iter().find(|(_, uni, _)| *uni == s) {
            out.push_str(tex);
            out.push(' ');
            continue;
        }
        let code = c as u32;
        match c {
            'µ' => out.push_str("\\mu "),
            'ℏ' => out.push_str("\\hbar "),
            '_' => out.push_str("\\_"),
            c if c.is_ascii() => out.push(c),
            _ if (0x1D400..0x1D41A).contains(&code) => out.push_str(&format!(
                "\\mathbf{{{}}}",
                char::from(b'A' + (code - 0x1D400) as u8)
            )),
            _ if (0x1D41A..0x1D434).contains(&code) => out.push_str(&format!(
                "\\mathbf{{{}}}",
                char::from(b'a' + (code - 0x1D41A) as u8)
            )),
            _ => out.push_str(&format!("\\mathrm{{u{code:x}}}")),
        }
    }
    let out = format!("{{{}}}", out.trim_end());
    if index.is_empty() {
        out
    } else {
        format!("{out}_{{{index}}}")
    }
}

/// True when a name's underscores all separate non-empty parts (`P_x`, `mu_Omega`), the shape the
/// LaTeX style turns into subscripts; `P__x`, `_a`, `x__`, `b_` are not.
pub(super) fn latex_shaped(name: &str) -> bool {
    !name.is_empty() && name.split('_').all(|part| !part.is_empty())
}

/// A name as upright text, underscores escaped: always valid TeX, and distinct for distinct names.
pub(super) fn latex_mathrm(name: &str) -> String {
    format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
}

/// The LaTeX forms of a list of names that appear together: [`display_name`]'s, except that names
/// whose forms would coincide (`P_12` and `P12` both give `P_{12}`) are written upright in full,
/// so that distinct names stay distinct.
pub fn latex_names(names: &[String]) -> Vec<String> {
    let forms: Vec<String> = names
        .iter()
        .map(|n| display_name(n, Style::Latex))
        .collect();
    forms
        .iter()
        .zip(names)
        .map(|(f, n)| {
            if forms.iter().filter(|g| *g == f).count() > 1 {
                latex_mathrm(n)
            } else {
                f.clone()
            }
        })
        .collect()
}

/// Python's keywords: a variable so named is a syntax error, and SymPy's parser reads `lambda` as
/// one.
const PYTHON_KEYWORDS: &[&str] = &[
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// The names a SymPy module of this crate imports or defines, besides Python's keywords: a
/// variable so named would shadow the import or the module's own name.
const PYTHON_IMPORTS: &[&str] = &[
    "Rational",
    "symbols",
    "Symbol",
    "sympy",
    "Matrix",
    // The names a module of equations or Casimirs defines.
    "H",
    "rhs",
    "coordinates",
    "parameters",
    "equations",
    "mass",
    "casimirs",
];

/// The Python variables of the names of a SymPy module: a name itself where it is an ASCII
/// identifier that is no keyword and shadows no import; otherwise a safe ASCII spelling
/// (`lambda_`; `_u1d431` for `𝐱`, since Python folds `𝐱` into `x` by NFKC), made distinct from
/// every other. The SymPy symbols keep the names as declared.
pub fn python_names(names: &[String]) -> Vec<String> {
    let reserved: Vec<&str> = python_reserved().collect();
    safe_identifiers(names, &reserved)
}

/// Python's keywords and the names a SymPy module of this crate imports: a variable so named would
/// break the module or shadow the import.
pub(super) fn python_reserved() -> impl Iterator<Item = &'static str> {
    PYTHON_KEYWORDS.iter().chain(PYTHON_IMPORTS).copied()
}

/// The names as the JSON documents' strings write them, so that SymPy's parser reads each string
/// with the document's `"symbols"` as its names: a name itself, or `lambda_` for a Python
/// keyword, made distinct from every other name.
pub(super) fn json_names(names: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(names.len());
    for n in names {
        let mut v = n.clone();
        if PYTHON_KEYWORDS.contains(&n.as_str()) {
            v.push('_');
            while out.contains(&v) || names.contains(&v) {
                v.push('_');
            }
        }
        out.push(v);
    }
    out
}

/// The names a SymPy module binds or calls besides the user's: a coordinate or parameter named
/// like one of them gets a Python variable of another name (`dict_`), its SymPy symbol keeping the
/// declared name.
pub(super) const SYMPY_MODULE_NAMES: &[&str] = &[
    "H",
    "Matrix",
    "Rational",
    "coordinates",
    "dict",
    "equations",
    "list",
    "mass",
    "momenta",
    "parameters",
    "rhs",
    "symbols",
    "velocities",
    "velocity_solution",
    "zip",
];

/// Each name as an ASCII identifier: itself when it is one and not `reserved`, `name_` when
/// reserved, non-ASCII characters spelled `_u<hex>`; then made distinct from every other name.
pub(super) fn safe_identifiers(names: &[String], reserved: &[&str]) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(names.len());
    for n in names {
        let ascii = n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !n.starts_with(|c: char| c.is_ascii_digit());
        let mut v = if !ascii {
            n.chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '_' {
                        c.to_string()
                    } else {
                        format!("_u{:x}", c as u32)
                    }
                })
                .collect()
        } else if reserved.contains(&n.as_str()) {
            format!("{n}_")
        } else {
            n.clone()
        };
        while out.contains(&v) || (v != *n && names.contains(&v)) {
            v.push('_');
        }
        out.push(v);
    }
    out
}

/// `\dot{P}_{x}` for `P_{x}`: the dot goes on the head of a subscripted name.
pub(super) fn latex_dot(name: &str) -> String {
    match name.split_once("_{") {
        Some((head, sub)) => format!("\\dot{{{head}}}_{{{sub}"),
        None => format!("\\dot{{{name}}}"),
    }
}

pub(super) fn superscript(e: u32) -> String {
    const D: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    e.to_string()
        .chars()
        .map(|c| D[c.to_digit(10).unwrap_or(0) as usize])
        .collect()
}
