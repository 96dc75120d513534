//! A position in a token list, and the grammar's reading of it.

use super::*;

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
