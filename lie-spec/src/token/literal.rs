//! What a literal token says: the value of a string literal, and the kind of a number literal,
//! read by Rust's lexical rules from the token's text (a token the tokenizer produced, so
//! well-formed as a token).

/// The value of a string literal (`"…"` with Rust's escapes, `r"…"`, `r#"…"#`); `None` for any
/// other literal, a string with a suffix, or an escape Rust does not have.
pub(crate) fn string_value(text: &str) -> Option<String> {
    if let Some(raw) = text.strip_prefix('r') {
        let hashes = raw.bytes().take_while(|b| *b == b'#').count();
        let body = raw[hashes..].strip_prefix('"')?;
        let end = body.len().checked_sub(hashes + 1)?;
        let (inner, close) = body.split_at(end);
        return (close.strip_prefix('"')? == &raw[..hashes]).then(|| inner.to_string());
    }
    let inner = text.strip_prefix('"')?.strip_suffix('"')?;
    let mut out = String::with_capacity(inner.len());
    let mut chars = inner.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '"' {
            return None;
        }
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next()? {
            'n' => out.push('\n'),
            'r' => out.push('\r'),
            't' => out.push('\t'),
            '\\' => out.push('\\'),
            '0' => out.push('\0'),
            '\'' => out.push('\''),
            '"' => out.push('"'),
            'x' => {
                let hex: String = [chars.next()?, chars.next()?].iter().collect();
                let v = u8::from_str_radix(&hex, 16).ok().filter(|v| *v < 0x80)?;
                out.push(char::from(v));
            }
            'u' => {
                if chars.next()? != '{' {
                    return None;
                }
                let mut hex = String::new();
                loop {
                    match chars.next()? {
                        '}' => break,
                        '_' => {}
                        d if d.is_ascii_hexdigit() && hex.len() < 6 => hex.push(d),
                        _ => return None,
                    }
                }
                out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
            }
            '\n' | '\r' => {
                // A line continuation: the line break and the whitespace after it are skipped.
                while chars
                    .next_if(|c| matches!(c, ' ' | '\t' | '\n' | '\r'))
                    .is_some()
                {}
            }
            _ => return None,
        }
    }
    Some(out)
}

/// The kind of a number literal (its sign, if any, stripped first).
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Number<'a> {
    /// An integer: its digits as written (underscores kept), their radix, and a suffix (empty
    /// when there is none).
    Int {
        /// The digits after any `0x`, `0o` or `0b`.
        digits: &'a str,
        /// 10, 16, 8 or 2.
        radix: u32,
        /// What follows the digits (`u8`, or the `x` of `2x`).
        suffix: &'a str,
    },
    /// A floating-point literal (`1.5`, `2.`, `1e3`, `1.5f64`).
    Float,
    /// Not a number (a string, a character, a byte).
    Other,
}

impl Number<'_> {
    /// The value in decimal digits of an integer, if it fits in 128 bits.
    pub(crate) fn decimal(&self) -> Option<String> {
        match self {
            Number::Int { digits, radix, .. } => {
                let clean: String = digits.chars().filter(|c| *c != '_').collect();
                u128::from_str_radix(&clean, *radix)
                    .ok()
                    .map(|v| v.to_string())
            }
            _ => None,
        }
    }
}

/// The kind of the number literal `text` (a leading `-` is ignored).
pub(crate) fn number(text: &str) -> Number<'_> {
    let text = text.strip_prefix('-').unwrap_or(text);
    if !text.starts_with(|c: char| c.is_ascii_digit()) {
        return Number::Other;
    }
    let (radix, body) = match text.get(..2) {
        Some("0x") => (16, &text[2..]),
        Some("0o") => (8, &text[2..]),
        Some("0b") => (2, &text[2..]),
        _ => (10, text),
    };
    let is_digit = |c: char| c == '_' || c.is_digit(radix);
    let end = body.find(|c: char| !is_digit(c)).unwrap_or(body.len());
    let (digits, rest) = body.split_at(end);
    if radix == 10 {
        let exponent = |s: &str| {
            s.strip_prefix(['e', 'E'])
                .map(|e| e.trim_start_matches(['+', '-']))
                .is_some_and(|e| {
                    e.trim_start_matches('_')
                        .starts_with(|c: char| c.is_ascii_digit())
                })
        };
        // `1f64` is a float as Rust reads it.
        if rest.starts_with('.') || exponent(rest) || rest == "f32" || rest == "f64" {
            return Number::Float;
        }
    }
    Number::Int {
        digits,
        radix,
        suffix: rest,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_read_with_their_escapes() {
        assert_eq!(string_value(r#""a\tb\n""#).as_deref(), Some("a\tb\n"));
        assert_eq!(
            string_value(r#""\x41\u{3b1}\u{1_F600}\"\\""#).as_deref(),
            Some("Aα😀\"\\")
        );
        assert_eq!(
            string_value("\"one \\\n    two\"").as_deref(),
            Some("one two")
        );
        assert_eq!(
            string_value(r####"r#"a "quoted" b"#"####).as_deref(),
            Some("a \"quoted\" b")
        );
        assert_eq!(string_value(r#"r"\n""#).as_deref(), Some("\\n"));
        assert_eq!(string_value(r#""\q""#), None);
        assert_eq!(string_value(r#""\x80""#), None);
        assert_eq!(string_value(r#""a"x"#), None);
        assert_eq!(string_value("'a'"), None);
        assert_eq!(string_value("r#\"a\"##"), None);
    }

    #[test]
    fn numbers_are_told_apart_as_rust_tells_them() {
        let int = |digits, radix, suffix| Number::Int {
            digits,
            radix,
            suffix,
        };
        assert_eq!(number("12_3"), int("12_3", 10, ""));
        assert_eq!(number("-7"), int("7", 10, ""));
        assert_eq!(number("3u8"), int("3", 10, "u8"));
        assert_eq!(number("2x"), int("2", 10, "x"));
        assert_eq!(number("0x1F"), int("1F", 16, ""));
        assert_eq!(number("0b101i32"), int("101", 2, "i32"));
        for f in ["1.5", "2.", "1e3", "1E-3", "1.5f64", "2e_1", "1f32"] {
            assert_eq!(number(f), Number::Float, "{f}");
        }
        assert_eq!(number("'a'"), Number::Other);
        assert_eq!(number("\"1\""), Number::Other);
        assert_eq!(number("0x1Fu8").decimal().as_deref(), Some("31"));
        assert_eq!(number("1_000").decimal().as_deref(), Some("1000"));
    }
}
