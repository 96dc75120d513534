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
mod cursor;
mod fast;
pub(crate) mod literal;

pub(crate) use cursor::Cursor;
use fast::*;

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
        } else if let Some(&(open, close)) = BRACKETS
            .iter()
            .find(|(o, c)| rest.starts_with(*o) || rest.starts_with(*c))
        {
            if rest.starts_with(open) {
                format!("this `{open}` is not closed; close it with `{close}`")
            } else {
                match open_before(text, at) {
                    Some((o, c)) => format!("this `{close}` does not match the `{o}` still open before it; close the `{o}` with `{c}` first, or remove this `{close}`"),
                    None => format!(
                        "this `{close}` closes nothing; remove it, or open it with `{open}`"
                    ),
                }
            }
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

/// The brackets, each opening one with its closing one.
const BRACKETS: [(char, char); 3] = [('(', ')'), ('[', ']'), ('{', '}')];

/// The innermost bracket pair still open before `at` in `text` (comments and strings skipped),
/// if any: what a closing bracket there does not match.
fn open_before(text: &str, at: Location) -> Option<(char, char)> {
    let mut open: Vec<(char, char)> = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line_no = k as u32 + 1;
        if line_no > at.line {
            break;
        }
        let chars: Vec<char> = line.chars().collect();
        let end = if line_no == at.line {
            (at.column as usize).min(chars.len())
        } else {
            chars.len()
        };
        let mut i = 0;
        while i < end {
            match chars[i] {
                '/' if chars.get(i + 1) == Some(&'/') => break,
                '"' => {
                    i += 1;
                    while i < end && chars[i] != '"' {
                        i += if chars[i] == '\\' { 2 } else { 1 };
                    }
                }
                c => {
                    if let Some(&pair) = BRACKETS.iter().find(|(o, _)| *o == c) {
                        open.push(pair);
                    } else if BRACKETS.iter().any(|(_, close)| *close == c) {
                        open.pop();
                    }
                }
            }
            i += 1;
        }
    }
    open.pop()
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
                // Only a string (`"…"`, `r"…"`, `r#"…"#`) has a value to read.
                let string = literal::string_value(&text).map(String::into_boxed_str);
                let lit = out.lit(text, string);
                out.push_full(Tok::Lit(lit), s, s);
            }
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
        let mut rng = lie_core::random::Lcg::new(0x853c_49e6_748f_ea9b);
        let mut taken = 0;
        for _ in 0..3000 {
            let mut part = || {
                let mut t = String::new();
                for _ in 0..8 {
                    let state = rng.next();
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
