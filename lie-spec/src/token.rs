//! The tokens the grammar reads, from spec text or from a macro's token stream.
//!
//! Spec text is tokenised as Rust tokenises it (so `//` comments and `///` doc comments work): a
//! lexer of its own reads the text specs are made of (ASCII names, decimal integers, punctuation,
//! comments and doc comments, in one pass with line and column); any other text (string or
//! character literals, raw names, numbers with suffixes or points, non-ASCII names, carriage
//! returns, mismatched brackets) goes through `proc_macro2`'s tokenizer, the one a macro's input
//! comes from, so both read every text the same way. A macro's input keeps the spans of the
//! user's source.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::Arc;

use proc_macro2::{Delimiter, TokenStream, TokenTree};

use crate::{Location, SpecError};

/// A place in spec text or in a macro's input.
#[derive(Clone, Copy, Debug)]
pub enum Span {
    /// A line and column range of spec text.
    Text(Location),
    /// A token of a procedural macro's input (or of text read by `proc_macro2`).
    Tokens(proc_macro2::Span),
}

impl Span {
    /// The place of the whole input (the start of a text).
    pub fn call_site() -> Span {
        Span::Tokens(proc_macro2::Span::call_site())
    }

    /// The place of the start of a text: line 1, column 0.
    pub(crate) fn text_start() -> Span {
        Span::Text(Location {
            line: 1,
            column: 0,
            end_line: 1,
            end_column: 0,
        })
    }

    /// From the start of `self` to the end of `other`, when both are places of one source.
    pub fn join(self, other: Span) -> Option<Span> {
        match (self, other) {
            (Span::Text(a), Span::Text(b)) => Some(Span::Text(Location {
                line: a.line,
                column: a.column,
                end_line: b.end_line,
                end_column: b.end_column,
            })),
            (Span::Tokens(a), Span::Tokens(b)) => a.join(b).map(Span::Tokens),
            _ => None,
        }
    }

    /// The line and column of the place (of a macro's token: as `proc_macro2` reports it).
    pub fn location(self) -> Location {
        match self {
            Span::Text(l) => l,
            Span::Tokens(s) => Location::of(s),
        }
    }

    /// The span to give the compiler for an error at this place (the call site for text).
    pub fn unwrap(self) -> proc_macro2::Span {
        match self {
            Span::Tokens(s) => s,
            Span::Text(_) => proc_macro2::Span::call_site(),
        }
    }
}

/// A name in a spec (a raw identifier `r#match` is the name `match`), with its place.
#[derive(Clone, Debug)]
pub struct Ident {
    name: Arc<str>,
    span: Span,
}

impl Ident {
    /// A name at a place.
    pub fn new(name: impl Into<String>, span: Span) -> Ident {
        Ident {
            name: name.into().into(),
            span,
        }
    }

    /// A name shared with the token it was read from.
    fn shared(name: &Arc<str>, span: Span) -> Ident {
        Ident {
            name: Arc::clone(name),
            span,
        }
    }

    /// Where the name stands.
    pub fn span(&self) -> Span {
        self.span
    }

    /// The name.
    pub fn as_str(&self) -> &str {
        &self.name
    }

    /// The name as a Rust identifier at its place in the macro's input.
    pub fn to_proc(&self) -> proc_macro2::Ident {
        proc_macro2::Ident::new(&self.name, self.span.unwrap())
    }
}

impl std::fmt::Display for Ident {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name)
    }
}

impl PartialEq for Ident {
    fn eq(&self, other: &Ident) -> bool {
        self.name == other.name
    }
}

impl Eq for Ident {}

impl<T: AsRef<str> + ?Sized> PartialEq<T> for Ident {
    fn eq(&self, other: &T) -> bool {
        *self.name == *other.as_ref()
    }
}

/// The kinds of bracket.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Delim {
    /// `( … )`
    Paren,
    /// `[ … ]`
    Bracket,
    /// `{ … }`
    Brace,
}

/// One token. A bracketed group is its opening token, its contents and its closing token; the
/// opening one knows where the group ends.
#[derive(Clone, Debug)]
pub(crate) enum Tok {
    /// A name (its index in [`Lexed::names`]), `raw` for `r#name`.
    Ident { name: u32, raw: bool },
    /// One punctuation character.
    Punct(char),
    /// A literal (its index in [`Lexed::lits`]).
    Lit(u32),
    /// An opening bracket: the index of its closing token.
    Open(Delim, u32),
    /// A closing bracket.
    Close,
}

/// A token and, in text the lexer of the common text read, the line and column it starts at
/// (its end follows from what it is: see [`Lexed::span`]).
#[derive(Clone, Debug)]
pub(crate) struct Token {
    pub(crate) tok: Tok,
    line: u32,
    column: u32,
}

/// The tokens of a text or of a macro's input, with what they name: 16 bytes a token (a large
/// spec has a hundred thousand), the strings apart (the lexer of the common text keeps each
/// distinct name and number once) and the places computed when asked for.
#[derive(Debug, Default)]
pub(crate) struct Lexed {
    pub(crate) toks: Vec<Token>,
    /// The names, shared with the syntax tree's [`Ident`]s.
    names: Vec<Arc<str>>,
    /// Each literal as written, with its value when it is a string.
    lits: Vec<(Box<str>, Option<Box<str>>)>,
    /// The tokens wider than what they read, by increasing index, with their width: those a doc
    /// comment stands for, each at the whole comment.
    wide: Vec<(u32, u32)>,
    /// For tokens the full tokenizer read (or a macro's), each token's place (of an opening
    /// bracket, its whole group) and its own (of an opening bracket, the bracket); empty when
    /// the lexer of the common text read them.
    full: Vec<(Span, Span)>,
}

impl Lexed {
    /// The place of token `at`; of an opening bracket, its whole group, to the closing one.
    pub(crate) fn span(&self, at: usize) -> Span {
        if let Some((s, _)) = self.full.get(at) {
            return *s;
        }
        let t = &self.toks[at];
        let (end_line, end_column) = match t.tok {
            Tok::Open(_, close) => {
                let c = &self.toks[close as usize];
                (c.line, c.column.saturating_add(1))
            }
            _ => (t.line, t.column.saturating_add(self.width(at))),
        };
        Span::Text(Location {
            line: t.line,
            column: t.column,
            end_line,
            end_column,
        })
    }

    /// The place of token `at` itself; of an opening bracket, the bracket alone.
    fn own(&self, at: usize) -> Span {
        if let Some((_, o)) = self.full.get(at) {
            return *o;
        }
        let t = &self.toks[at];
        match t.tok {
            Tok::Open(..) => Span::Text(Location {
                line: t.line,
                column: t.column,
                end_line: t.line,
                end_column: t.column.saturating_add(1),
            }),
            _ => self.span(at),
        }
    }

    /// The width in characters of a token the lexer of the common text read (its names and
    /// numbers are ASCII).
    fn width(&self, at: usize) -> u32 {
        if !self.wide.is_empty() {
            if let Ok(k) = self.wide.binary_search_by_key(&index(at), |w| w.0) {
                return self.wide[k].1;
            }
        }
        let len = match self.toks[at].tok {
            Tok::Ident { name, .. } => self.names[name as usize].len(),
            Tok::Lit(lit) => self.lits[lit as usize].0.len(),
            _ => 1,
        };
        u32::try_from(len).unwrap_or(u32::MAX)
    }

    /// Appends a token of the full tokenizer with its place and its own.
    fn push_full(&mut self, tok: Tok, span: Span, own: Span) {
        self.toks.push(Token {
            tok,
            line: 0,
            column: 0,
        });
        self.full.push((span, own));
    }

    fn name(&mut self, name: impl Into<Arc<str>>) -> u32 {
        self.names.push(name.into());
        index(self.names.len() - 1)
    }

    fn lit(&mut self, text: impl Into<Box<str>>, string: Option<Box<str>>) -> u32 {
        self.lits.push((text.into(), string));
        index(self.lits.len() - 1)
    }
}

/// FNV-1a, for the interner and the name indices: a spec's names and numbers are short, and
/// hashing them is most of what a lookup costs.
#[derive(Default)]
pub(crate) struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for b in bytes {
            h = (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
        self.0 = h;
    }
}

/// A map keyed by names, hashed by [`Fnv`].
pub(crate) type NameMap<'t, V> = HashMap<&'t str, V, BuildHasherDefault<Fnv>>;

/// The index of each distinct name and number of a text in its [`Lexed`] tables.
#[derive(Default)]
struct Interner<'t> {
    names: NameMap<'t, u32>,
    numbers: NameMap<'t, u32>,
}

impl<'t> Interner<'t> {
    fn name(&mut self, lx: &mut Lexed, s: &'t str) -> u32 {
        *self.names.entry(s).or_insert_with(|| lx.name(s))
    }

    fn number(&mut self, lx: &mut Lexed, s: &'t str) -> u32 {
        *self.numbers.entry(s).or_insert_with(|| lx.lit(s, None))
    }
}

/// The tokens of spec text; a text whose brackets nest deeper than
/// [`crate::MAX_TEXT_NESTING`] is refused before the recursive tokenizer reads it.
pub(crate) fn lex(text: &str) -> Result<Lexed, SpecError> {
    if let Some(t) = fast(text) {
        return Ok(t);
    }
    crate::check_nesting(text)?;
    proc_macro2::extra::invalidate_current_thread_spans();
    let ts: TokenStream = text.parse().map_err(|e: proc_macro2::LexError| {
        let at = Location::of(e.span());
        // The tokenizer says only "cannot parse string into token stream": say what it cannot
        // read, from the text at its place.
        let rest = text
            .lines()
            .nth(at.line.saturating_sub(1) as usize)
            .map(|l| l.chars().skip(at.column as usize).collect::<String>())
            .unwrap_or_default();
        let message = if let Some(raw) = rest.strip_prefix("r#") {
            let word: String = raw
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            format!("`r#{word}` cannot be a raw name (`self`, `Self`, `super`, `crate` and `_` cannot be raw); choose another name")
        } else if rest.starts_with('"') || rest.starts_with("/*") {
            "this string or comment is not closed; close it (`\"` or `*/`)".to_string()
        } else {
            format!(
                "the text here cannot be read as tokens{}; write names, numbers and the punctuation of the spec language",
                rest.chars()
                    .next()
                    .map_or(String::new(), |c| format!(" (at `{c}`)"))
            )
        };
        SpecError {
            span: Span::Text(at),
            message,
        }
    })?;
    let mut out = Lexed::default();
    convert(ts, true, &mut out);
    Ok(out)
}

/// The tokens of a macro's input.
pub(crate) fn from_tokens(ts: TokenStream) -> Lexed {
    let mut out = Lexed::default();
    convert(ts, false, &mut out);
    out
}

fn convert(ts: TokenStream, text: bool, out: &mut Lexed) {
    let span = |s: proc_macro2::Span| {
        if text {
            Span::Text(Location::of(s))
        } else {
            Span::Tokens(s)
        }
    };
    for tt in ts {
        match tt {
            TokenTree::Group(g) => {
                let delim = match g.delimiter() {
                    Delimiter::Parenthesis => Delim::Paren,
                    Delimiter::Bracket => Delim::Bracket,
                    Delimiter::Brace => Delim::Brace,
                    Delimiter::None => {
                        convert(g.stream(), text, out);
                        continue;
                    }
                };
                let at = out.toks.len();
                out.push_full(Tok::Open(delim, 0), span(g.span()), span(g.span_open()));
                convert(g.stream(), text, out);
                let close = out.toks.len();
                let s = span(g.span_close());
                out.push_full(Tok::Close, s, s);
                out.toks[at].tok = Tok::Open(delim, index(close));
            }
            TokenTree::Ident(i) => {
                let s = i.to_string();
                let tok = match s.strip_prefix("r#") {
                    Some(name) => Tok::Ident {
                        name: out.name(name),
                        raw: true,
                    },
                    None => Tok::Ident {
                        name: out.name(s),
                        raw: false,
                    },
                };
                let s = span(i.span());
                out.push_full(tok, s, s);
            }
            TokenTree::Punct(p) => {
                let s = span(p.span());
                out.push_full(Tok::Punct(p.as_char()), s, s);
            }
            TokenTree::Literal(l) => {
                let s = span(l.span());
                let text = l.to_string();
                // Only a string (`"…"`, `r"…"`, `r#"…"#`) has a value to read; syn reads long
                // numbers in time quadratic in their length, so nothing else goes to it here.
                let string = if text.starts_with('"') || text.starts_with('r') {
                    match syn::Lit::new(l) {
                        syn::Lit::Str(v) => Some(v.value().into_boxed_str()),
                        _ => None,
                    }
                } else {
                    None
                };
                let lit = out.lit(text, string);
                out.push_full(Tok::Lit(lit), s, s);
            }
        }
    }
}

/// A token's index, as an opening bracket keeps it (a text of at most a mebibyte, or a macro's
/// input, has fewer than 2³² tokens).
fn index(at: usize) -> u32 {
    u32::try_from(at).expect("fewer than 2³² tokens")
}

/// The lexer of the common text, or `None` where the text needs the full tokenizer.
fn fast(text: &str) -> Option<Lexed> {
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

/// A position in a token list: the tokens `pos..end` of one group (or of the whole input), and
/// the span errors at its end point to (the group's closing bracket, or the input's start).
#[derive(Clone, Copy)]
pub(crate) struct Cursor<'a> {
    lx: &'a Lexed,
    toks: &'a [Token],
    pos: usize,
    end: usize,
    scope: Span,
}

impl<'a> Cursor<'a> {
    /// All of `lx`'s tokens, with `scope` for errors at the end.
    pub(crate) fn new(lx: &'a Lexed, scope: Span) -> Cursor<'a> {
        Cursor {
            lx,
            toks: &lx.toks,
            pos: 0,
            end: lx.toks.len(),
            scope,
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.pos >= self.end
    }

    fn get(&self, at: usize) -> Option<&'a Token> {
        (at < self.end).then(|| &self.toks[at])
    }

    /// The index after the token tree at `at`.
    fn after(&self, at: usize) -> usize {
        match self.toks[at].tok {
            Tok::Open(_, close) => close as usize + 1,
            _ => at + 1,
        }
    }

    /// The index of the token tree after the next one, when there is one.
    fn second_at(&self) -> Option<usize> {
        if self.is_empty() {
            return None;
        }
        let at = self.after(self.pos);
        (at < self.end).then_some(at)
    }

    /// The token tree after the next one.
    fn second(&self) -> Option<&'a Token> {
        self.second_at().map(|at| &self.toks[at])
    }

    /// The place of the next token (of a group: its opening bracket), or of the end.
    pub(crate) fn span(&self) -> Span {
        if self.is_empty() {
            self.scope
        } else {
            self.lx.own(self.pos)
        }
    }

    /// An error at the next token; at the end, at the end, saying so.
    pub(crate) fn error(&self, message: impl std::fmt::Display) -> SpecError {
        if self.is_empty() {
            SpecError {
                span: self.scope,
                message: format!("unexpected end of input, {message}"),
            }
        } else {
            SpecError {
                span: self.span(),
                message: message.to_string(),
            }
        }
    }

    pub(crate) fn peek_punct(&self, c: char) -> bool {
        matches!(self.get(self.pos), Some(Token { tok: Tok::Punct(p), .. }) if *p == c)
    }

    pub(crate) fn peek2_punct(&self, c: char) -> bool {
        matches!(self.second(), Some(Token { tok: Tok::Punct(p), .. }) if *p == c)
    }

    /// Reads the punctuation `c`, or says it was expected.
    pub(crate) fn punct(&mut self, c: char) -> Result<Span, SpecError> {
        if self.peek_punct(c) {
            let s = self.lx.span(self.pos);
            self.pos += 1;
            Ok(s)
        } else {
            Err(SpecError {
                span: self.span(),
                message: format!("expected `{c}`"),
            })
        }
    }

    /// Whether the next token is the keyword `kw` (a raw name is not a keyword).
    pub(crate) fn peek_keyword(&self, kw: &str) -> bool {
        matches!(self.get(self.pos), Some(Token { tok: Tok::Ident { name, raw: false }, .. })
            if *self.lx.names[*name as usize] == *kw)
    }

    /// Reads the keyword `kw`, or says it was expected.
    pub(crate) fn keyword(&mut self, kw: &str) -> Result<Span, SpecError> {
        if self.peek_keyword(kw) {
            let s = self.lx.span(self.pos);
            self.pos += 1;
            Ok(s)
        } else {
            Err(self.error(format!("expected `{kw}`")))
        }
    }

    /// Whether the next token is a name (keywords included).
    pub(crate) fn peek_ident(&self) -> bool {
        matches!(
            self.get(self.pos),
            Some(Token {
                tok: Tok::Ident { .. },
                ..
            })
        )
    }

    /// Reads a name (any identifier, keywords included; `r#match` is `match`).
    pub(crate) fn name(&mut self) -> Result<Ident, SpecError> {
        match self.get(self.pos) {
            Some(Token {
                tok: Tok::Ident { name, .. },
                ..
            }) => {
                let span = self.lx.span(self.pos);
                self.pos += 1;
                Ok(Ident::shared(&self.lx.names[*name as usize], span))
            }
            _ => Err(self.error("expected identifier")),
        }
    }

    /// How many of the token trees left at this level are groups in brackets `d`: a bound on
    /// the declarations they open, to size a list before reading them.
    pub(crate) fn count_groups(&self, d: Delim) -> usize {
        let (mut at, mut count) = (self.pos, 0);
        while at < self.end {
            if matches!(self.toks[at].tok, Tok::Open(x, _) if x == d) {
                count += 1;
            }
            at = self.after(at);
        }
        count
    }

    pub(crate) fn peek_group(&self, d: Delim) -> bool {
        matches!(self.get(self.pos), Some(Token { tok: Tok::Open(x, _), .. }) if *x == d)
    }

    pub(crate) fn peek2_group(&self, d: Delim) -> bool {
        matches!(self.second(), Some(Token { tok: Tok::Open(x, _), .. }) if *x == d)
    }

    /// Reads a group in brackets `d`: its contents and the span of the whole group.
    pub(crate) fn group(&mut self, d: Delim) -> Result<(Cursor<'a>, Span), SpecError> {
        if let Some(Token {
            tok: Tok::Open(x, close),
            ..
        }) = self.get(self.pos)
        {
            if *x == d {
                let span = self.lx.span(self.pos);
                let inner = Cursor {
                    lx: self.lx,
                    toks: self.toks,
                    pos: self.pos + 1,
                    end: *close as usize,
                    scope: self.lx.span(*close as usize),
                };
                self.pos = *close as usize + 1;
                return Ok((inner, span));
            }
        }
        Err(self.error(match d {
            Delim::Paren => "expected parentheses",
            Delim::Brace => "expected curly braces",
            Delim::Bracket => "expected square brackets",
        }))
    }

    /// The next token when it is a literal: its text, its value when a string, its span.
    pub(crate) fn peek_lit(&self) -> Option<(&'a str, Option<&'a str>, Span)> {
        match self.get(self.pos) {
            Some(Token {
                tok: Tok::Lit(lit), ..
            }) => {
                let (text, string) = &self.lx.lits[*lit as usize];
                Some((text, string.as_deref(), self.lx.span(self.pos)))
            }
            _ => None,
        }
    }

    /// After a `-`, the literal that follows it: its text and span (`-2` reads as one negative
    /// literal, as syn reads it).
    pub(crate) fn peek2_lit(&self) -> Option<(&'a str, Span)> {
        let at = self.second_at()?;
        match self.toks[at].tok {
            Tok::Lit(lit) => match &self.lx.lits[lit as usize] {
                (text, None) => Some((text, self.lx.span(at))),
                _ => None,
            },
            _ => None,
        }
    }

    /// Skips the next token tree.
    pub(crate) fn bump(&mut self) {
        if !self.is_empty() {
            self.pos = self.after(self.pos);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tokens of `text` through `proc_macro2`'s tokenizer, as the fallback reads them.
    fn slow(text: &str) -> Lexed {
        proc_macro2::extra::invalidate_current_thread_spans();
        let ts: TokenStream = text.parse().expect("the text tokenises");
        let mut out = Lexed::default();
        convert(ts, true, &mut out);
        out
    }

    fn shape(lx: &Lexed) -> Vec<String> {
        lx.toks
            .iter()
            .enumerate()
            .map(|(at, t)| {
                let kind = match &t.tok {
                    Tok::Open(d, close) => {
                        let own = lx.own(at).location();
                        format!("open {d:?} to {close} at {own:?}")
                    }
                    Tok::Ident { name, raw } => {
                        format!("ident {:?} raw {raw}", lx.names[*name as usize])
                    }
                    Tok::Lit(lit) => format!("literal {:?}", lx.lits[*lit as usize]),
                    other => format!("{other:?}"),
                };
                format!("{kind} @ {:?}", lx.span(at).location())
            })
            .collect()
    }

    #[test]
    fn a_token_takes_16_bytes() {
        assert!(
            std::mem::size_of::<Token>() <= 16,
            "{}",
            std::mem::size_of::<Token>()
        );
    }

    /// The lexer of the common text gives exactly the tokens and places of the full tokenizer.
    #[test]
    fn the_fast_lexer_reads_as_the_tokenizer_does() {
        let texts = [
            "algebra Se2 {\n    basis Omega, Vx, Vy;\n    [Omega, Vx] = Vy;\n    [Omega, Vy] = -Vx;\n}\n",
            "/// The oscillator.\n/// Second line\nalgebra Osc = extend Se2 { central A; cocycle (Vx, Vy) = 1; }",
            "// a comment with Γ and ω\nsystem S on G { magnetic (a, b) = 3/2*Gamma; hamiltonian 1/2*x^2 - y*z; }",
            "algebra /* a /* nested */ comment with Γ */ X { basis a_1, _b, c9; [a_1, _b] = 10_000*c9; }",
            "algebra M = semidirect(so(3), standard) { basis a, b, c, x, y, z; }\nalgebra N = matrices { X = [[1, 0], [0, -1]]; }",
            "pub(crate) algebra P { param h; basis e1, e2; [e1, e2] = (1 + h)*e2 / 2; }",
            "~!@#$%^&*-=+|;:,<.>/? ( [ { } ] ) //// four slashes\n/**/ x",
            "\tx\u{b}y\u{c}z\n\n  w",
        ];
        for text in texts {
            let fast = fast(text).expect("common text");
            assert_eq!(shape(&fast), shape(&slow(text)), "{text}");
        }
        // Random texts of the pieces specs are made of: wherever the fast lexer takes the text
        // (its brackets balance), the same tokens at the same places.
        let pieces = [
            "algebra",
            "x",
            "_y",
            "e12",
            "[]",
            "{}",
            "()",
            ",",
            ";",
            "=",
            "-",
            "+",
            "*",
            "/",
            "^",
            "1",
            "23",
            "4_5",
            "//c Γ\n",
            "/* c /* d */ Γ */",
            "/// d ω\n",
            " ",
            "\n",
            "\t",
            "#",
            "!",
            "////\n",
            "/**/",
        ];
        let mut state = 0x853c_49e6_748f_ea9bu64;
        let mut taken = 0;
        for _ in 0..3000 {
            let mut part = || {
                let mut t = String::new();
                for _ in 0..8 {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    t.push_str(pieces[(state >> 33) as usize % pieces.len()]);
                    if state >> 62 != 0 {
                        t.push(' ');
                    }
                }
                t
            };
            let text = format!("{}[{}({})]{{{}}}", part(), part(), part(), part());
            if let Some(fast) = fast(&text) {
                taken += 1;
                assert_eq!(shape(&fast), shape(&slow(&text)), "{text:?}");
            }
        }
        assert!(taken > 1000, "{taken}");
        // Text the fast lexer leaves to the tokenizer.
        for text in [
            "x = 1.5;",
            "x = 2u8;",
            "x = r#match;",
            "\"string\"",
            "'c'",
            "x\r\ny",
            "//! inner",
            "/** block doc */ x",
            "é",
            "(]",
            "(",
            "0x10",
        ] {
            assert!(fast(text).is_none(), "{text}");
        }
    }
}
