//! The grammar of numbers, names, expressions, algebra expressions and matrices.

use super::*;

/// Reads an unsigned integer literal exactly, rejecting suffixes and floats with a message that
/// says what to write instead.
pub(super) fn parse_int(input: &mut Cursor) -> Result<(Rational, Span)> {
    let expected = "expected a number (an integer like `3` or a fraction like `3/2`)";
    // `-2` is one negative literal, as a macro's tokens may hold it (and a sign
    // written before a number reads the same).
    let negative: String;
    let (text, string, span, tokens) = match (input.peek_lit(), input.peek2_lit()) {
        (Some((text, string, span)), _) => (text, string, span, 1),
        (None, Some((lit, lspan))) if input.peek_punct('-') => {
            negative = format!("-{lit}");
            let minus = input.span();
            (
                negative.as_str(),
                None,
                minus.join(lspan).unwrap_or(minus),
                2,
            )
        }
        _ => return Err(err(input.span(), expected)),
    };
    // Measured on the raw token first, before any arithmetic on its digits.
    let digits = text
        .trim_start_matches(['0', '_'])
        .bytes()
        .filter(u8::is_ascii_digit)
        .count();
    if digits > MAX_DIGITS {
        return Err(err(
            span,
            format!("this number has {digits} digits; numbers may have at most {MAX_DIGITS}"),
        ));
    }
    // The common case: decimal digits alone.
    if text.bytes().all(|b| b.is_ascii_digit() || b == b'_') {
        input.bump();
        let r: Rational = text
            .replace('_', "")
            .parse()
            .map_err(|e| err(span, format!("{e}")))?;
        return Ok((r, span));
    }
    if string.is_some() {
        return Err(err(span, expected));
    }
    let (digits, suffix) = match number(text) {
        Number::Float => {
            return Err(err(
                span,
                format!(
                    "`{text}` is not an exact number; write an integer like `3` or a fraction like `3/2`"
                ),
            ))
        }
        Number::Int { suffix, .. } if !suffix.is_empty() => (number(text).decimal(), suffix),
        Number::Int { .. } => (None, ""),
        Number::Other => return Err(err(span, expected)),
    };
    if !suffix.is_empty() {
        let hint = match digits {
            Some(d) if suffix.starts_with(|c: char| c.is_alphabetic()) => {
                let sign = if text.starts_with('-') { "-" } else { "" };
                format!("; to multiply, write `{sign}{d}*{suffix}`")
            }
            _ => String::new(),
        };
        return Err(err(span, format!("`{text}` is not a number{hint}")));
    }
    // A macro's input can hold `-2` as one negative literal (`a + -2*b`): the sign is the
    // literal's, as it would be a separate `-`.
    let unsigned = text.strip_prefix('-').unwrap_or(text);
    if unsigned.is_empty() || !unsigned.bytes().all(|b| b.is_ascii_digit() || b == b'_') {
        return Err(err(
            span,
            format!("`{text}` is not a decimal integer; write the number in decimal digits"),
        ));
    }
    let r: Rational = text
        .replace('_', "")
        .parse()
        .map_err(|e| err(span, format!("{e}")))?;
    for _ in 0..tokens {
        input.bump();
    }
    Ok((r, span))
}

/// Reads `p` or `p/q` (unsigned).
pub(super) fn parse_number(input: &mut Cursor) -> Result<(Rational, Span)> {
    let (p, span) = parse_int(input)?;
    if input.peek_punct('/') {
        let slash = input.punct('/')?;
        if input.is_empty() || input.peek_punct(';') {
            return Err(err(
                slash,
                format!("`{p}/` has no denominator; write a fraction like `{p}/2`"),
            ));
        }
        let (q, qspan) = parse_int(input)?;
        let v = p.checked_div(&q).ok_or_else(|| {
            err(
                qspan,
                format!("`{p}/0` divides by zero; the denominator must be non-zero"),
            )
        })?;
        return Ok((v, span.join(qspan).unwrap_or(span)));
    }
    Ok((p, span))
}

/// A name: any identifier, keywords included; a raw identifier `r#match` is the name `match`.
pub(super) fn parse_name(input: &mut Cursor) -> Result<Ident> {
    input.name()
}

impl LinComb {
    fn parse(input: &mut Cursor) -> Result<LinComb> {
        let start = input.span();
        // Most right-hand sides are one term: room for one, not the four a first push makes.
        let mut terms = Vec::with_capacity(1);
        let mut first = true;
        loop {
            if input.is_empty() || input.peek_punct(';') {
                if first {
                    return Err(err(
                        input.span(),
                        "expected a right-hand side like `2*e1 - 1/2*e2` or `0`",
                    ));
                }
                break;
            }
            let tstart = input.span();
            let mut sign = Rational::ONE;
            if input.peek_punct('-') {
                input.punct('-')?;
                sign = -sign;
            } else if input.peek_punct('+') {
                input.punct('+')?;
            } else if !first {
                return Err(err(input.span(), "expected `+`, `-` or `;` between terms"));
            }
            first = false;
            if input.is_empty() || input.peek_punct(';') {
                return Err(err(
                    tstart,
                    "a sign with nothing after it; write a term like `2*e1` after `+` or `-`",
                ));
            }
            if input.peek_ident() {
                let name = parse_name(input)?;
                terms.push(Term {
                    coef: sign,
                    span: name.span(),
                    name: Some(name),
                });
                continue;
            }
            let (c, cspan) = parse_number(input)?;
            let coef = &sign * &c;
            if input.peek_punct('*') {
                input.punct('*')?;
                let name = parse_name(input)
                    .map_err(|e| err(e.span, "expected a name after `*`, like `2*e1`"))?;
                let span = cspan.join(name.span()).unwrap_or(cspan);
                terms.push(Term {
                    coef,
                    name: Some(name),
                    span,
                });
            } else {
                terms.push(Term {
                    coef,
                    name: None,
                    span: cspan,
                });
            }
        }
        Ok(LinComb { span: start, terms })
    }
}

pub(super) fn parse_names(input: &mut Cursor) -> Result<Vec<Ident>> {
    let mut names = vec![parse_name(input)?];
    while input.peek_punct(',') {
        input.punct(',')?;
        if input.peek_punct(';') {
            break;
        }
        names.push(parse_name(input)?);
    }
    Ok(names)
}

pub(super) fn end(input: &mut Cursor) -> Result<()> {
    input
        .punct(';')
        .map(|_| ())
        .map_err(|e| err(e.span, "expected `;` at the end of the statement"))
}

pub(super) fn name_list(
    input: &mut Cursor,
    span: Span,
    slot: &mut Option<NameList>,
    what: &str,
) -> Result<()> {
    if slot.is_some() {
        return Err(err(span, format!("`{what}` is given twice; give it once")));
    }
    let names = parse_names(input)?;
    end(input)?;
    *slot = Some(NameList { span, names });
    Ok(())
}

pub(super) fn pair(input: &mut Cursor, square: bool, general: bool) -> Result<PairDecl> {
    let (mut content, span) = input.group(if square { Delim::Bracket } else { Delim::Paren })?;
    let a = parse_name(&mut content)?;
    content.punct(',')?;
    let b = parse_name(&mut content)?;
    if !content.is_empty() {
        return Err(content.error("expected two names, like `(Vx, Vy)`"));
    }
    input
        .punct('=')
        .map_err(|e| err(e.span, "expected `=` after the pair"))?;
    if !general {
        let rhs = LinComb::parse(input)?;
        end(input)?;
        return Ok(PairDecl {
            span,
            a,
            b,
            rhs,
            expr: None,
        });
    }
    // A bracket or a cocycle value: a plain combination, else an expression with parameters
    // (`h*e2`); when neither reads, the combination's error, which says what a right-hand side
    // looks like.
    let mut fork = *input;
    let plain = LinComb::parse(&mut fork).and_then(|rhs| end(&mut fork).map(|()| rhs));
    match plain {
        Ok(rhs) => {
            *input = fork;
            Ok(PairDecl {
                span,
                a,
                b,
                rhs,
                expr: None,
            })
        }
        Err(plain_error) => {
            let start = input.span();
            let mut general = *input;
            let Ok(e) = parse_expr(&mut general, 0).and_then(|e| end(&mut general).map(|()| e))
            else {
                return Err(plain_error);
            };
            // Only a product of names (or a power or quotient of one) needs the expression; any
            // other mistake is the combination's, with its message.
            if !has_product_of_names(&e) {
                return Err(plain_error);
            }
            *input = general;
            Ok(PairDecl {
                span,
                a,
                b,
                rhs: LinComb {
                    span: start,
                    terms: Vec::new(),
                },
                expr: Some(Box::new(e)),
            })
        }
    }
}

/// Whether a name occurs in the expression.
pub(super) fn has_name(e: &Expr) -> bool {
    match e {
        Expr::Num(..) => false,
        Expr::Var(_) => true,
        Expr::Neg(a) | Expr::Pow(a, ..) => has_name(a),
        Expr::Sum(a, rest) => has_name(a) || rest.iter().any(|(_, x)| has_name(x)),
        Expr::Product(a, rest) => has_name(a) || rest.iter().any(|(_, x)| has_name(x)),
    }
}

/// Whether names multiply: a product with two factors that hold names, a quotient by one, or a
/// power of one (bounded by the parser's nesting limit).
pub(super) fn has_product_of_names(e: &Expr) -> bool {
    match e {
        Expr::Num(..) | Expr::Var(_) => false,
        Expr::Neg(a) => has_product_of_names(a),
        Expr::Pow(a, ..) => has_name(a),
        Expr::Sum(a, rest) => {
            has_product_of_names(a) || rest.iter().any(|(_, x)| has_product_of_names(x))
        }
        Expr::Product(a, rest) => {
            let named = usize::from(has_name(a)) + rest.iter().filter(|(_, x)| has_name(x)).count();
            named >= 2
                || rest
                    .iter()
                    .any(|(op, x)| matches!(op, MulOp::Div(_)) && has_name(x))
                || has_product_of_names(a)
                || rest.iter().any(|(_, x)| has_product_of_names(x))
        }
    }
}

pub(super) fn parse_expr(input: &mut Cursor, depth: usize) -> Result<Expr> {
    let first = parse_product(input, depth)?;
    let mut rest = Vec::new();
    loop {
        let minus = if input.peek_punct('+') {
            input.punct('+')?;
            false
        } else if input.peek_punct('-') {
            input.punct('-')?;
            true
        } else {
            break;
        };
        rest.push((minus, parse_product(input, depth)?));
    }
    Ok(if rest.is_empty() {
        first
    } else {
        Expr::Sum(Box::new(first), rest)
    })
}

pub(super) fn parse_product(input: &mut Cursor, depth: usize) -> Result<Expr> {
    let first = parse_unary(input, depth)?;
    let mut rest = Vec::new();
    loop {
        let op = if input.peek_punct('*') {
            input.punct('*')?;
            MulOp::Mul
        } else if input.peek_punct('/') {
            MulOp::Div(input.punct('/')?)
        } else {
            break;
        };
        rest.push((op, parse_unary(input, depth)?));
    }
    Ok(if rest.is_empty() {
        first
    } else {
        Expr::Product(Box::new(first), rest)
    })
}

pub(super) fn parse_unary(input: &mut Cursor, depth: usize) -> Result<Expr> {
    // A run of signs is read in a loop: `- - - x` is one negation or none, never a deep tree.
    let mut negative = false;
    loop {
        if input.peek_punct('-') {
            input.punct('-')?;
            negative = !negative;
        } else if input.peek_punct('+') {
            input.punct('+')?;
        } else {
            break;
        }
    }
    let base = parse_atom(input, depth)?;
    let e = if input.peek_punct('^') {
        let caret = input.punct('^')?;
        if input.peek_lit().is_none() {
            return Err(err(
                input.span(),
                "expected an exponent after `^`: an integer from 0 to 64, like `x^2`",
            ));
        }
        let (e, espan) = parse_int(input)?;
        let exp = e
            .numer_string()
            .parse::<u32>()
            .ok()
            .filter(|x| *x <= 64)
            .ok_or_else(|| err(espan, "exponents must be integers from 0 to 64"))?;
        Expr::Pow(Box::new(base), exp, caret)
    } else {
        base
    };
    Ok(if negative { Expr::Neg(Box::new(e)) } else { e })
}
pub(super) fn parse_atom(input: &mut Cursor, depth: usize) -> Result<Expr> {
    if input.peek_group(Delim::Paren) {
        if depth >= MAX_NESTING {
            return Err(input.error(format!(
                "parentheses nest more than {MAX_NESTING} deep here; expand the expression"
            )));
        }
        let (mut content, _) = input.group(Delim::Paren)?;
        let e = parse_expr(&mut content, depth + 1)?;
        if !content.is_empty() {
            return Err(content.error("expected `)`"));
        }
        return Ok(e);
    }
    if input.peek_ident() {
        return Ok(Expr::Var(parse_name(input)?));
    }
    if input.is_empty() || input.peek_punct(';') {
        return Err(err(
            input.span(),
            "expected a term (a number, a coordinate or `(`…`)`)",
        ));
    }
    let (n, s) = parse_int(input)?;
    Ok(Expr::Num(n, s))
}

pub(super) fn parse_alg_sum(input: &mut Cursor, depth: usize) -> Result<AlgExpr> {
    let mut terms = vec![parse_alg_term(input, depth)?];
    while input.peek_punct('+') {
        input.punct('+')?;
        terms.push(parse_alg_term(input, depth)?);
    }
    Ok(if terms.len() == 1 {
        terms.pop().expect("one term")
    } else {
        AlgExpr::Sum(terms)
    })
}

pub(super) fn parse_alg_term(input: &mut Cursor, depth: usize) -> Result<AlgExpr> {
    if depth >= MAX_NESTING {
        return Err(input.error(format!(
            "building blocks nest more than {MAX_NESTING} deep here; name the inner algebras"
        )));
    }
    if input.peek_group(Delim::Paren) {
        let (mut content, _) = input.group(Delim::Paren)?;
        let e = parse_alg_sum(&mut content, depth + 1)?;
        if !content.is_empty() {
            return Err(content.error("expected `)`"));
        }
        return Ok(e);
    }
    if input.peek_keyword("semidirect") && input.peek2_group(Delim::Paren) {
        let k = input.keyword("semidirect")?;
        let (mut content, _) = input.group(Delim::Paren)?;
        let base = parse_alg_sum(&mut content, depth + 1)?;
        let expected = "expected `semidirect(G, REP)` with REP one of `standard`, `adjoint`, `coadjoint`, `matrices`";
        content.punct(',').map_err(|e| err(e.span, expected))?;
        let rep = if content.peek_keyword("standard") {
            content.keyword("standard")?;
            Rep::Standard
        } else if content.peek_keyword("adjoint") {
            content.keyword("adjoint")?;
            Rep::Adjoint
        } else if content.peek_keyword("coadjoint") {
            content.keyword("coadjoint")?;
            Rep::Coadjoint
        } else if content.peek_keyword("matrices") {
            content.keyword("matrices")?;
            Rep::Matrices
        } else {
            return Err(content.error(expected));
        };
        if !content.is_empty() {
            return Err(content.error(expected));
        }
        return Ok(AlgExpr::Semidirect(Box::new(base), rep, k));
    }
    if input.peek_keyword("matrices") && !input.peek2_group(Delim::Paren) {
        let k = input.keyword("matrices")?;
        return Ok(AlgExpr::Matrices(k));
    }
    if input.peek_ident() {
        let name = parse_name(input)?;
        if input.peek_group(Delim::Paren) {
            let (mut content, _) = input.group(Delim::Paren)?;
            let (n, span) = parse_int(&mut content)?;
            let arg = n
                .numer_string()
                .parse::<usize>()
                .ok()
                .filter(|_| n.is_integer() && !n.is_negative())
                .ok_or_else(|| {
                    err(
                        span,
                        format!("`{name}` takes a whole number, like `{name}(3)`"),
                    )
                })?;
            if !content.is_empty() {
                return Err(content.error(format!(
                    "expected `)`: a family takes one number, like `{name}(3)`"
                )));
            }
            return Ok(AlgExpr::Family(name, Some((arg, span))));
        }
        return Ok(AlgExpr::Name(name));
    }
    Err(input.error(
        "expected a building block: an algebra's name, a family like `so(3)`, `A + B`, `semidirect(G, standard)` or `matrices`",
    ))
}

pub(super) fn parse_entry(input: &mut Cursor) -> Result<(Rational, Span)> {
    let mut negative = false;
    while input.peek_punct('-') {
        input.punct('-')?;
        negative = !negative;
    }
    let (r, span) = parse_number(input)?;
    Ok((if negative { -r } else { r }, span))
}

pub(super) fn parse_matrix(input: &mut Cursor, name: Ident) -> Result<MatrixDecl> {
    let span = input.span();
    let (mut outer, _) = input.group(Delim::Bracket)?;
    let mut rows = Vec::new();
    while !outer.is_empty() {
        let (mut inner, _) = outer.group(Delim::Bracket)?;
        let mut row = Vec::new();
        while !inner.is_empty() {
            row.push(parse_entry(&mut inner)?);
            if inner.is_empty() {
                break;
            }
            inner.punct(',')?;
        }
        rows.push(row);
        if outer.is_empty() {
            break;
        }
        outer.punct(',')?;
    }
    end(input)?;
    Ok(MatrixDecl { name, rows, span })
}

/// A whole polynomial expression (the grammar of a `hamiltonian` right-hand side).
#[derive(Clone, Debug)]
pub struct PolyExpr(pub Expr);

impl PolyExpr {
    /// Reads the whole of `input` as one expression.
    pub(crate) fn parse(input: &mut Cursor) -> Result<PolyExpr> {
        let e = parse_expr(input, 0)?;
        if !input.is_empty() {
            return Err(input.error("expected the end of the expression"));
        }
        Ok(PolyExpr(e))
    }
}
