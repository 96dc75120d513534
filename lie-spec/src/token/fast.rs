//! The lexer of the common text: ASCII names, decimal integers, punctuation and comments, in one
//! pass with line and column.

use super::*;

/// A token's index, as an opening bracket keeps it (a text of at most a mebibyte, or a macro's
/// input, has fewer than 2³² tokens).
pub(super) fn index(at: usize) -> u32 {
    u32::try_from(at).expect("fewer than 2³² tokens")
}

/// The lexer of the common text, or `None` where the text needs the full tokenizer.
pub(super) fn fast(text: &str) -> Option<Lexed> {
    let b = text.as_bytes();
    // Room for a token every two bytes (a large spec has one every 2.7): the vector then never
    // grows, which would copy it; pages reserved and not written cost nothing.
    let mut lx = Lexed {
        toks: Vec::with_capacity(text.len() / 2 + 16),
        ..Lexed::default()
    };
    let mut open: Vec<usize> = Vec::new();
    let mut names = Interner::default();
    let (mut i, mut line, mut col) = (0usize, 1usize, 0usize);
    let narrow = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
    let at = |tok: Tok, line: usize, col: usize| Token {
        tok,
        line: narrow(line),
        column: narrow(col),
    };
    while i < b.len() {
        let c = b[i];
        match c {
            b'\n' => {
                i += 1;
                line += 1;
                col = 0;
            }
            b' ' | b'\t' | 0x0b | 0x0c => {
                i += 1;
                col += 1;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                let end = b[i..]
                    .iter()
                    .position(|&x| x == b'\n')
                    .map_or(b.len(), |p| i + p);
                let body = &text[i..end];
                if body.contains('\r') || body.starts_with("//!") {
                    return None;
                }
                if body.starts_with("///") && !body.starts_with("////") {
                    // `/// x` is `#[doc = " x"]`, every token at the comment; a group's brackets
                    // are the first and the last character of its span.
                    let width = body.chars().count();
                    let first = lx.toks.len();
                    let doc = names.name(&mut lx, "doc");
                    let value = body[3..].to_string();
                    let lit = lx.lit(format!("{value:?}"), Some(value.into_boxed_str()));
                    let doc = Tok::Ident {
                        name: doc,
                        raw: false,
                    };
                    let open = Tok::Open(Delim::Bracket, index(first + 5));
                    for tok in [Tok::Punct('#'), open, doc, Tok::Punct('='), Tok::Lit(lit)] {
                        lx.toks.push(at(tok, line, col));
                    }
                    lx.toks.push(at(Tok::Close, line, col + width - 1));
                    for k in [0, 2, 3, 4] {
                        lx.wide.push((index(first + k), narrow(width)));
                    }
                }
                col += body.chars().count();
                i = end;
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let rest = &text[i..];
                if rest.starts_with("/**/") {
                    i += 4;
                    col += 4;
                    continue;
                }
                if (rest.starts_with("/**") && !rest.starts_with("/***")) || rest.starts_with("/*!")
                {
                    return None;
                }
                let mut depth = 0usize;
                loop {
                    if i >= b.len() {
                        return None;
                    }
                    if b[i..].starts_with(b"/*") {
                        depth += 1;
                        i += 2;
                        col += 2;
                    } else if b[i..].starts_with(b"*/") {
                        depth -= 1;
                        i += 2;
                        col += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        match b[i] {
                            b'\n' => {
                                line += 1;
                                col = 0;
                            }
                            b'\r' => return None,
                            x if x & 0xc0 != 0x80 => col += 1,
                            _ => {}
                        }
                        i += 1;
                    }
                }
            }
            b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
                let start = i;
                while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                    i += 1;
                }
                // Non-ASCII name characters, raw names and prefixed literals: the full tokenizer.
                if matches!(b.get(i), Some(&x) if x >= 0x80 || x == b'#' || x == b'"' || x == b'\'')
                {
                    return None;
                }
                let name = &text[start..i];
                let id = names.name(&mut lx, name);
                let tok = Tok::Ident {
                    name: id,
                    raw: false,
                };
                lx.toks.push(at(tok, line, col));
                col += name.len();
            }
            b'0'..=b'9' => {
                let start = i;
                while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'_') {
                    i += 1;
                }
                // Suffixes, points, exponents, other bases: the full tokenizer.
                if matches!(b.get(i), Some(&x) if x >= 0x80 || x == b'.' || x.is_ascii_alphabetic())
                {
                    return None;
                }
                let lit = &text[start..i];
                let id = names.number(&mut lx, lit);
                lx.toks.push(at(Tok::Lit(id), line, col));
                col += lit.len();
            }
            b'(' | b'[' | b'{' => {
                let d = match c {
                    b'(' => Delim::Paren,
                    b'[' => Delim::Bracket,
                    _ => Delim::Brace,
                };
                if open.len() == crate::MAX_TEXT_NESTING {
                    // Too deep: the tokenizer's path says so, at its place.
                    return None;
                }
                open.push(lx.toks.len());
                lx.toks.push(at(Tok::Open(d, 0), line, col));
                i += 1;
                col += 1;
            }
            b')' | b']' | b'}' => {
                let d = match c {
                    b')' => Delim::Paren,
                    b']' => Delim::Bracket,
                    _ => Delim::Brace,
                };
                let from = open.pop()?;
                let Tok::Open(od, _) = lx.toks[from].tok else {
                    return None;
                };
                if od != d {
                    return None;
                }
                lx.toks[from].tok = Tok::Open(d, index(lx.toks.len()));
                lx.toks.push(at(Tok::Close, line, col));
                i += 1;
                col += 1;
            }
            b'~' | b'!' | b'@' | b'#' | b'$' | b'%' | b'^' | b'&' | b'*' | b'-' | b'=' | b'+'
            | b'|' | b';' | b':' | b',' | b'<' | b'.' | b'>' | b'/' | b'?' => {
                lx.toks.push(at(Tok::Punct(c as char), line, col));
                i += 1;
                col += 1;
            }
            _ => return None,
        }
    }
    open.is_empty().then_some(lx)
}
