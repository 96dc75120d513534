//! The lexer of the common text: ASCII names, decimal integers, punctuation and comments, in one
//! pass with line and column.

use super::*;

/// A token's index, as an opening bracket keeps it (a text of at most a mebibyte, or a macro's
/// input, has fewer than 2³² tokens).
pub(super) fn index(at: usize) -> u32 {
    u32::try_from(at).expect("fewer than 2³² tokens")
}

/// A place in 32 bits (saturated: a text of at most a mebibyte never reaches it).
fn narrow(x: usize) -> u32 {
    u32::try_from(x).unwrap_or(u32::MAX)
}

/// The lexer's state: the text, the tokens so far, the open brackets, the names seen, and the
/// position (byte, line, column). Each method reads one kind of token at the position, or
/// returns `None` where the text needs the full tokenizer.
struct Fast<'t> {
    text: &'t str,
    b: &'t [u8],
    lx: Lexed,
    open: Vec<usize>,
    names: Interner<'t>,
    i: usize,
    line: usize,
    col: usize,
}

impl<'t> Fast<'t> {
    /// A token on the current line at column `col`.
    #[inline]
    fn at(&self, tok: Tok, col: usize) -> Token {
        Token {
            tok,
            line: narrow(self.line),
            column: narrow(col),
        }
    }

    /// `// …` to the end of the line; `/// …` is `#[doc = " …"]`, every token at the comment
    /// (a group's brackets are the first and the last character of its span).
    fn line_comment(&mut self) -> Option<()> {
        let (b, i) = (self.b, self.i);
        let end = b[i..]
            .iter()
            .position(|&x| x == b'\n')
            .map_or(b.len(), |p| i + p);
        let body = &self.text[i..end];
        if body.contains('\r') || body.starts_with("//!") {
            return None;
        }
        if body.starts_with("///") && !body.starts_with("////") {
            let width = body.chars().count();
            let first = self.lx.toks.len();
            let doc = self.names.name(&mut self.lx, "doc");
            let value = body[3..].to_string();
            let lit = self
                .lx
                .lit(format!("{value:?}"), Some(value.into_boxed_str()));
            let doc = Tok::Ident {
                name: doc,
                raw: false,
            };
            let open = Tok::Open(Delim::Bracket, index(first + 5));
            for tok in [Tok::Punct('#'), open, doc, Tok::Punct('='), Tok::Lit(lit)] {
                let t = self.at(tok, self.col);
                self.lx.toks.push(t);
            }
            let t = self.at(Tok::Close, self.col + width - 1);
            self.lx.toks.push(t);
            for k in [0, 2, 3, 4] {
                self.lx.wide.push((index(first + k), narrow(width)));
            }
        }
        self.col += body.chars().count();
        self.i = end;
        Some(())
    }

    /// `/* … */`, nested; doc block comments go to the full tokenizer.
    fn block_comment(&mut self) -> Option<()> {
        let rest = &self.text[self.i..];
        if rest.starts_with("/**/") {
            self.i += 4;
            self.col += 4;
            return Some(());
        }
        if (rest.starts_with("/**") && !rest.starts_with("/***")) || rest.starts_with("/*!") {
            return None;
        }
        let b = self.b;
        let mut depth = 0usize;
        loop {
            if self.i >= b.len() {
                return None;
            }
            if b[self.i..].starts_with(b"/*") {
                depth += 1;
                self.i += 2;
                self.col += 2;
            } else if b[self.i..].starts_with(b"*/") {
                depth -= 1;
                self.i += 2;
                self.col += 2;
                if depth == 0 {
                    return Some(());
                }
            } else {
                match b[self.i] {
                    b'\n' => {
                        self.line += 1;
                        self.col = 0;
                    }
                    b'\r' => return None,
                    x if x & 0xc0 != 0x80 => self.col += 1,
                    _ => {}
                }
                self.i += 1;
            }
        }
    }

    /// An ASCII name; non-ASCII name characters, raw names and prefixed literals go to the full
    /// tokenizer.
    #[inline]
    fn name(&mut self) -> Option<()> {
        let (b, start) = (self.b, self.i);
        let mut i = start;
        while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
            i += 1;
        }
        if matches!(b.get(i), Some(&x) if x >= 0x80 || x == b'#' || x == b'"' || x == b'\'') {
            return None;
        }
        self.i = i;
        let name = &self.text[start..i];
        let id = self.names.name(&mut self.lx, name);
        let tok = Tok::Ident {
            name: id,
            raw: false,
        };
        let t = self.at(tok, self.col);
        self.lx.toks.push(t);
        self.col += name.len();
        Some(())
    }

    /// A decimal integer; suffixes, points, exponents and other bases go to the full tokenizer.
    #[inline]
    fn number(&mut self) -> Option<()> {
        let (b, start) = (self.b, self.i);
        let mut i = start;
        while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'_') {
            i += 1;
        }
        if matches!(b.get(i), Some(&x) if x >= 0x80 || x == b'.' || x.is_ascii_alphabetic()) {
            return None;
        }
        self.i = i;
        let lit = &self.text[start..i];
        let id = self.names.number(&mut self.lx, lit);
        let t = self.at(Tok::Lit(id), self.col);
        self.lx.toks.push(t);
        self.col += lit.len();
        Some(())
    }

    /// An opening bracket; past the nesting limit the tokenizer's path says so, at its place.
    #[inline]
    fn open(&mut self, d: Delim) -> Option<()> {
        if self.open.len() == crate::MAX_TEXT_NESTING {
            return None;
        }
        self.open.push(self.lx.toks.len());
        let t = self.at(Tok::Open(d, 0), self.col);
        self.lx.toks.push(t);
        self.i += 1;
        self.col += 1;
        Some(())
    }

    /// A closing bracket, which must match the last one open (it learns where its group ends).
    #[inline]
    fn close(&mut self, d: Delim) -> Option<()> {
        let from = self.open.pop()?;
        let Tok::Open(od, _) = self.lx.toks[from].tok else {
            return None;
        };
        if od != d {
            return None;
        }
        self.lx.toks[from].tok = Tok::Open(d, index(self.lx.toks.len()));
        let t = self.at(Tok::Close, self.col);
        self.lx.toks.push(t);
        self.i += 1;
        self.col += 1;
        Some(())
    }
}

/// The lexer of the common text, or `None` where the text needs the full tokenizer.
pub(super) fn fast(text: &str) -> Option<Lexed> {
    // Room for a token every two bytes (a large spec has one every 2.7): the vector then never
    // grows, which would copy it; pages reserved and not written cost nothing.
    let mut f = Fast {
        text,
        b: text.as_bytes(),
        lx: Lexed {
            toks: Vec::with_capacity(text.len() / 2 + 16),
            ..Lexed::default()
        },
        open: Vec::new(),
        names: Interner::default(),
        i: 0,
        line: 1,
        col: 0,
    };
    let b = f.b;
    while f.i < b.len() {
        let c = b[f.i];
        match c {
            b'\n' => {
                f.i += 1;
                f.line += 1;
                f.col = 0;
            }
            b' ' | b'\t' | 0x0b | 0x0c => {
                f.i += 1;
                f.col += 1;
            }
            b'/' if b.get(f.i + 1) == Some(&b'/') => f.line_comment()?,
            b'/' if b.get(f.i + 1) == Some(&b'*') => f.block_comment()?,
            b'a'..=b'z' | b'A'..=b'Z' | b'_' => f.name()?,
            b'0'..=b'9' => f.number()?,
            b'(' => f.open(Delim::Paren)?,
            b'[' => f.open(Delim::Bracket)?,
            b'{' => f.open(Delim::Brace)?,
            b')' => f.close(Delim::Paren)?,
            b']' => f.close(Delim::Bracket)?,
            b'}' => f.close(Delim::Brace)?,
            b'~' | b'!' | b'@' | b'#' | b'$' | b'%' | b'^' | b'&' | b'*' | b'-' | b'=' | b'+'
            | b'|' | b';' | b':' | b',' | b'<' | b'.' | b'>' | b'/' | b'?' => {
                let t = f.at(Tok::Punct(c as char), f.col);
                f.lx.toks.push(t);
                f.i += 1;
                f.col += 1;
            }
            _ => return None,
        }
    }
    f.open.is_empty().then_some(f.lx)
}
