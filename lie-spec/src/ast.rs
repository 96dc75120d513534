//! The typed syntax tree of the spec language and its grammar, read from the tokens of the
//! crate's lexer (or of a macro's input) so that every name and number keeps its span (a line and
//! column in a file, or a place in the user's Rust source). Spec text and a macro's input go
//! through the same grammar.

use lie_core::Rational;

use crate::token::{Cursor, Delim};
pub use crate::token::{Ident, Span};
use crate::SpecError;

type Result<T> = std::result::Result<T, SpecError>;

fn err(span: Span, message: impl Into<String>) -> SpecError {
    SpecError {
        span,
        message: message.into(),
    }
}

/// A whole spec: a sequence of items.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The items, in source order.
    pub items: Vec<Item>,
}

/// One item, with its doc comments and visibility (the visibility matters to the macro only).
#[derive(Clone, Debug)]
pub struct Item {
    /// The text of each `///` doc comment line.
    pub docs: Vec<String>,
    /// `pub`, `pub(crate)` or nothing.
    pub vis: syn::Visibility,
    /// The item's name.
    pub name: Ident,
    /// What the item declares.
    pub kind: ItemKind,
}

/// The kinds of item.
#[derive(Clone, Debug)]
pub enum ItemKind {
    /// `algebra NAME { basis …; dual …; [a, b] = …; }`
    Algebra(AlgebraDecl),
    /// `algebra NAME = extend BASE { central …; dual …; cocycle (a, b) = …; }`
    Extend(ExtendDecl),
    /// `system NAME on ALGEBRA { bracket …; magnetic (a, b) = …; hamiltonian …; }`
    System(SystemDecl),
    /// `algebra NAME = <building blocks> [{ basis …; dual …; X = [[…]]; }]`: a family, a direct
    /// sum, a semidirect product or an algebra of matrices.
    Compose(ComposeDecl),
}

/// An algebra built from blocks, with its optional renaming and matrices.
#[derive(Clone, Debug)]
pub struct ComposeDecl {
    /// The construction.
    pub expr: AlgExpr,
    /// `basis a, b, …;`: new names for the whole basis, in order.
    pub basis: Option<NameList>,
    /// `dual x, y, …;`
    pub dual: Option<NameList>,
    /// `X = [[…], …];`: the matrix of a basis element (of `matrices`, or the representation of
    /// `semidirect(…, matrices)`), in source order.
    pub matrices: Vec<MatrixDecl>,
}

/// `NAME = [[a, b], [c, d]];`
#[derive(Clone, Debug)]
pub struct MatrixDecl {
    /// The basis element.
    pub name: Ident,
    /// The rows, each entry with its span.
    pub rows: Vec<Vec<(Rational, Span)>>,
    /// The span of the matrix.
    pub span: Span,
}

/// A building-block expression: `A + B + …` of terms.
#[derive(Clone, Debug)]
pub enum AlgExpr {
    /// An algebra declared before, by name.
    Name(Ident),
    /// A family `so(3)`, `heisenberg(5)`, `oscillator`: its name and argument.
    Family(Ident, Option<(usize, Span)>),
    /// `A + B + …`: the direct sum, bases side by side.
    Sum(Vec<AlgExpr>),
    /// `semidirect(G, REP)`: `G ⋉ V` for a representation of `G` on `V`.
    Semidirect(Box<AlgExpr>, Rep, Span),
    /// `matrices`: the algebra spanned by the matrices given in the braces.
    Matrices(Span),
}

/// The representation of a semidirect product.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rep {
    /// `standard`: the defining matrices of a family (or of a `matrices` algebra).
    Standard,
    /// `adjoint`: `ρ(x) = ad_x` on a copy of the algebra.
    Adjoint,
    /// `coadjoint`: `ρ(x) = −ad_xᵀ` on a copy of the dual.
    Coadjoint,
    /// `matrices`: the matrices given in the braces, one per basis element of `G` (an element
    /// not given acts as 0).
    Matrices,
}

/// A list of names after a keyword, with the keyword's span.
#[derive(Clone, Debug)]
pub struct NameList {
    /// The keyword's span.
    pub span: Span,
    /// The names.
    pub names: Vec<Ident>,
}

/// An algebra given by its basis and brackets.
#[derive(Clone, Debug)]
pub struct AlgebraDecl {
    /// `basis a, b, c;`
    pub basis: Option<NameList>,
    /// `dual x, y, z;`
    pub dual: Option<NameList>,
    /// The brackets, in source order.
    pub brackets: Vec<PairDecl>,
    /// `param h, k;`: the parameters the brackets may take, in this order.
    pub params: Option<NameList>,
}

/// A central extension of another algebra.
#[derive(Clone, Debug)]
pub struct ExtendDecl {
    /// The algebra extended.
    pub base: Ident,
    /// `central z, …;`
    pub central: Option<NameList>,
    /// `dual p, …;` (coordinates of the central elements)
    pub dual: Option<NameList>,
    /// `cocycle (a, b) = …;`
    pub cocycles: Vec<PairDecl>,
    /// `param c, …;`: parameters the cocycle values may take (the extension is then a family).
    pub params: Option<NameList>,
}

/// A Lie–Poisson system on an algebra.
#[derive(Clone, Debug)]
pub struct SystemDecl {
    /// The algebra.
    pub on: Ident,
    /// `bracket minus;` or `bracket plus;` with its span.
    pub bracket: Option<(lie_core::Sign, Span)>,
    /// `magnetic (a, b) = …;`
    pub magnetic: Vec<PairDecl>,
    /// `hamiltonian …;`
    pub hamiltonian: Option<HamiltonianDecl>,
    /// `param a, b;`: parameters declared, in this order, before those found in the values.
    pub params: Option<NameList>,
}

/// `[a, b] = rhs` or `(a, b) = rhs`.
#[derive(Clone, Debug)]
pub struct PairDecl {
    /// The span of the whole left-hand side.
    pub span: Span,
    /// First element.
    pub a: Ident,
    /// Second element.
    pub b: Ident,
    /// The right-hand side.
    pub rhs: LinComb,
    /// A right-hand side that is not a plain combination with number coefficients (a bracket's
    /// `h*e2`, `(1 + h)*e3 - e1/I`; a magnetic value's `rho*Gamma`, `Gamma/m`): the expression.
    /// `rhs` is then empty. Boxed: most declarations have none.
    pub expr: Option<Box<Expr>>,
}

/// A sum of terms `[sign] [coefficient *] name` or `[sign] coefficient`.
#[derive(Clone, Debug)]
pub struct LinComb {
    /// The span of the whole expression.
    pub span: Span,
    /// The terms.
    pub terms: Vec<Term>,
}

/// One term of a [`LinComb`].
#[derive(Clone, Debug)]
pub struct Term {
    /// The coefficient, sign included.
    pub coef: Rational,
    /// The name, or `None` for a constant term.
    pub name: Option<Ident>,
    /// The span of the term.
    pub span: Span,
}

/// A Hamiltonian.
#[derive(Clone, Debug)]
pub enum HamiltonianDecl {
    /// `hamiltonian kinetic;`
    Kinetic(Span),
    /// `hamiltonian <polynomial>;`
    Polynomial(Expr),
}

/// A polynomial expression. Sums and products are flat lists, so a long expression is a wide tree,
/// not a deep one; depth comes only from parentheses, which are limited to [`MAX_NESTING`] levels.
#[derive(Clone, Debug)]
pub enum Expr {
    /// A rational number.
    Num(Rational, Span),
    /// A coordinate or parameter.
    Var(Ident),
    /// `-e`
    Neg(Box<Expr>),
    /// `t0 ± t1 ± …`: the first term, then each further one with `true` where it is subtracted.
    Sum(Box<Expr>, Vec<(bool, Expr)>),
    /// `f0 * f1 / f2 …`: the first factor, then each further one with its operator.
    Product(Box<Expr>, Vec<(MulOp, Expr)>),
    /// `a ^ n`
    Pow(Box<Expr>, u32, Span),
}

/// The operator before a factor of an [`Expr::Product`].
#[derive(Clone, Copy, Debug)]
pub enum MulOp {
    /// `*`
    Mul,
    /// `/`, at this span; the divisor must be a non-zero constant.
    Div(Span),
}

/// The most digits an integer literal (a numerator or a denominator) may have. Exact arithmetic
/// stays exact at any length, but its cost grows with the square of it: two numbers of 100 000
/// digits already make a three-dimensional H² take a minute.
pub const MAX_DIGITS: usize = 10_000;

/// How deeply parentheses may nest in an expression. Real Hamiltonians need a handful of levels;
/// the limit keeps the recursive descent (and the work after it) within a small, fixed stack.
pub const MAX_NESTING: usize = 64;

impl Expr {
    /// A span for the expression (its first token).
    pub fn span(&self) -> Span {
        match self {
            Expr::Num(_, s) | Expr::Pow(_, _, s) => *s,
            Expr::Var(i) => i.span(),
            Expr::Neg(e) | Expr::Sum(e, _) | Expr::Product(e, _) => e.span(),
        }
    }
}

/// Reads an unsigned integer literal exactly, rejecting suffixes and floats with a message that
/// says what to write instead.
fn parse_int(input: &mut Cursor) -> Result<(Rational, Span)> {
    let expected = "expected a number (an integer like `3` or a fraction like `3/2`)";
    // `-2` is one negative literal, as syn reads it (the macro's input can hold one, and a sign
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
    // Measured on the raw token first: reading a long integer literal through syn takes time
    // quadratic in its length (a second for 100 000 digits).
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
    let lit = text
        .parse::<proc_macro2::Literal>()
        .map(syn::Lit::new)
        .map_err(|_| err(span, expected))?;
    let lit = match lit {
        syn::Lit::Float(f) => {
            return Err(err(
                span,
                format!(
                "`{f}` is not an exact number; write an integer like `3` or a fraction like `3/2`",
                f = f.token()
            ),
            ))
        }
        syn::Lit::Int(i) => i,
        _ => return Err(err(span, expected)),
    };
    if !lit.suffix().is_empty() {
        let tok = lit.token().to_string();
        let digits = lit.base10_digits();
        let hint = if lit.suffix().starts_with(|c: char| c.is_alphabetic()) {
            format!("; to multiply, write `{digits}*{}`", lit.suffix())
        } else {
            String::new()
        };
        return Err(err(span, format!("`{tok}` is not a number{hint}")));
    }
    let text = lit.token().to_string();
    // A macro's input can hold `-2` as one negative literal (`a + -2*b`): the sign is the
    // literal's, as it would be a separate `-`.
    let unsigned = text.strip_prefix('-').unwrap_or(&text);
    if unsigned.is_empty() || !unsigned.bytes().all(|b| b.is_ascii_digit() || b == b'_') {
        return Err(err(
            span,
            format!("`{text}` is not a decimal integer; write the number in decimal digits"),
        ));
    }
    let r: Rational = lit
        .base10_digits()
        .parse()
        .map_err(|e| err(span, format!("{e}")))?;
    for _ in 0..tokens {
        input.bump();
    }
    Ok((r, span))
}

/// Reads `p` or `p/q` (unsigned).
fn parse_number(input: &mut Cursor) -> Result<(Rational, Span)> {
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
fn parse_name(input: &mut Cursor) -> Result<Ident> {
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

fn parse_names(input: &mut Cursor) -> Result<Vec<Ident>> {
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

fn end(input: &mut Cursor) -> Result<()> {
    input
        .punct(';')
        .map(|_| ())
        .map_err(|e| err(e.span, "expected `;` at the end of the statement"))
}

fn name_list(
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

fn pair(input: &mut Cursor, square: bool, general: bool) -> Result<PairDecl> {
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
fn has_name(e: &Expr) -> bool {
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
fn has_product_of_names(e: &Expr) -> bool {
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

fn parse_expr(input: &mut Cursor, depth: usize) -> Result<Expr> {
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

fn parse_product(input: &mut Cursor, depth: usize) -> Result<Expr> {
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

fn parse_unary(input: &mut Cursor, depth: usize) -> Result<Expr> {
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
fn parse_atom(input: &mut Cursor, depth: usize) -> Result<Expr> {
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

fn parse_alg_sum(input: &mut Cursor, depth: usize) -> Result<AlgExpr> {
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

fn parse_alg_term(input: &mut Cursor, depth: usize) -> Result<AlgExpr> {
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

fn parse_entry(input: &mut Cursor) -> Result<(Rational, Span)> {
    let mut negative = false;
    while input.peek_punct('-') {
        input.punct('-')?;
        negative = !negative;
    }
    let (r, span) = parse_number(input)?;
    Ok((if negative { -r } else { r }, span))
}

fn parse_matrix(input: &mut Cursor, name: Ident) -> Result<MatrixDecl> {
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

/// The outer attributes before an item: the text of each doc comment (`#[doc = "…"]`), or the
/// error at any other attribute.
fn parse_docs(input: &mut Cursor) -> Result<Vec<String>> {
    let mut docs = Vec::new();
    while input.peek_punct('#') && !input.peek2_punct('!') {
        let pound = input.span();
        input.punct('#')?;
        let (mut content, whole) = input.group(Delim::Bracket)?;
        let span = pound.join(whole).unwrap_or(pound);
        let doc = content.peek_keyword("doc") && content.peek2_punct('=');
        if doc {
            content.bump();
            content.bump();
            if let Some((_, Some(value), _)) = content.peek_lit() {
                content.bump();
                if content.is_empty() {
                    docs.push(value.to_string());
                    continue;
                }
            }
        }
        return Err(err(
            span,
            "only doc comments (`/// …`) may stand before an item",
        ));
    }
    Ok(docs)
}

/// `pub`, `pub(crate)`, `pub(self)`, `pub(super)`, `pub(in path)` or nothing.
fn parse_vis(input: &mut Cursor) -> Result<syn::Visibility> {
    if !input.peek_keyword("pub") {
        return Ok(syn::Visibility::Inherited);
    }
    let span = input.keyword("pub")?.unwrap();
    let restricted = input.peek_group(Delim::Paren) && {
        let mut ahead = *input;
        let (inner, _) = ahead.group(Delim::Paren)?;
        ["crate", "self", "super", "in"]
            .iter()
            .any(|k| inner.peek_keyword(k))
    };
    if !restricted {
        return Ok(syn::Visibility::Public(syn::token::Pub(span)));
    }
    let (mut inner, _) = input.group(Delim::Paren)?;
    let mut text = String::from("pub(");
    while !inner.is_empty() {
        if inner.peek_ident() {
            text.push_str(inner.name()?.as_str());
            text.push(' ');
        } else if inner.peek_punct(':') {
            inner.punct(':')?;
            text.push(':');
        } else {
            return Err(inner.error("expected a path, as in `pub(crate)` or `pub(in crate::a)`"));
        }
    }
    text.push(')');
    syn::parse_str::<syn::Visibility>(&text).map_err(|e| err(Span::call_site(), e.to_string()))
}

impl Item {
    fn parse(input: &mut Cursor) -> Result<Item> {
        let docs = parse_docs(input)?;
        let vis = parse_vis(input)?;
        if input.peek_keyword("algebra") {
            input.keyword("algebra")?;
            let name = parse_name(input)?;
            if input.peek_punct('=') {
                input.punct('=')?;
                if !input.peek_keyword("extend") {
                    let expr = parse_alg_sum(input, 0)?;
                    let mut d = ComposeDecl {
                        expr,
                        basis: None,
                        dual: None,
                        matrices: Vec::new(),
                    };
                    if input.peek_punct(';') {
                        input.punct(';')?;
                    } else if input.peek_group(Delim::Brace) {
                        let (mut content, _) = input.group(Delim::Brace)?;
                        while !content.is_empty() {
                            let span = content.span();
                            if content.peek_keyword("basis") && !content.peek2_punct('=') {
                                content.keyword("basis")?;
                                name_list(&mut content, span, &mut d.basis, "basis")?;
                            } else if content.peek_keyword("dual") && !content.peek2_punct('=') {
                                content.keyword("dual")?;
                                name_list(&mut content, span, &mut d.dual, "dual")?;
                            } else if content.peek_ident() && content.peek2_punct('=') {
                                let name = parse_name(&mut content)?;
                                content.punct('=')?;
                                d.matrices.push(parse_matrix(&mut content, name)?);
                            } else {
                                return Err(content.error(
                                    "expected `basis …;`, `dual …;` or a matrix `X = [[…], …];`",
                                ));
                            }
                        }
                    } else {
                        return Err(input.error(
                            "expected `;` or `{ basis …; dual …; }` after the building blocks",
                        ));
                    }
                    return Ok(Item {
                        docs,
                        vis,
                        name,
                        kind: ItemKind::Compose(d),
                    });
                }
                input.keyword("extend")?;
                let base = parse_name(input)?;
                let (mut content, _) = input.group(Delim::Brace)?;
                let mut d = ExtendDecl {
                    base,
                    central: None,
                    dual: None,
                    cocycles: Vec::new(),
                    params: None,
                };
                while !content.is_empty() {
                    let span = content.span();
                    if content.peek_keyword("param") {
                        content.keyword("param")?;
                        name_list(&mut content, span, &mut d.params, "param")?;
                    } else if content.peek_keyword("central") {
                        content.keyword("central")?;
                        name_list(&mut content, span, &mut d.central, "central")?;
                    } else if content.peek_keyword("dual") {
                        content.keyword("dual")?;
                        name_list(&mut content, span, &mut d.dual, "dual")?;
                    } else if content.peek_keyword("cocycle") {
                        content.keyword("cocycle")?;
                        d.cocycles.push(pair(&mut content, false, true)?);
                    } else {
                        return Err(content.error(
                            "expected `central`, `dual`, `param` or `cocycle (a, b) = …;` in an extension",
                        ));
                    }
                }
                return Ok(Item {
                    docs,
                    vis,
                    name,
                    kind: ItemKind::Extend(d),
                });
            }
            let (mut content, _) = input.group(Delim::Brace)?;
            let mut d = AlgebraDecl {
                basis: None,
                dual: None,
                // Sized once: a large algebra has thousands of brackets, and a growing list
                // would be copied at each doubling.
                brackets: Vec::with_capacity(content.count_groups(Delim::Bracket)),
                params: None,
            };
            while !content.is_empty() {
                let span = content.span();
                if content.peek_keyword("basis") {
                    content.keyword("basis")?;
                    name_list(&mut content, span, &mut d.basis, "basis")?;
                } else if content.peek_keyword("dual") {
                    content.keyword("dual")?;
                    name_list(&mut content, span, &mut d.dual, "dual")?;
                } else if content.peek_keyword("param") {
                    content.keyword("param")?;
                    name_list(&mut content, span, &mut d.params, "param")?;
                } else if content.peek_group(Delim::Bracket) {
                    d.brackets.push(pair(&mut content, true, true)?);
                } else {
                    return Err(content.error(
                        "expected `basis`, `dual`, `param` or a bracket `[a, b] = …;` in an algebra",
                    ));
                }
            }
            return Ok(Item {
                docs,
                vis,
                name,
                kind: ItemKind::Algebra(d),
            });
        }
        if input.peek_keyword("system") {
            input.keyword("system")?;
            let name = parse_name(input)?;
            input.keyword("on").map_err(|e| {
                err(
                    e.span,
                    "expected `on`, as in `system Circulation on Se2 { … }`",
                )
            })?;
            let on = parse_name(input)?;
            let (mut content, _) = input.group(Delim::Brace)?;
            let mut d = SystemDecl {
                on,
                bracket: None,
                magnetic: Vec::new(),
                hamiltonian: None,
                params: None,
            };
            while !content.is_empty() {
                let span = content.span();
                if content.peek_keyword("bracket") {
                    content.keyword("bracket")?;
                    if d.bracket.is_some() {
                        return Err(err(span, "`bracket` is given twice; give it once"));
                    }
                    let sign = if content.peek_keyword("minus") {
                        content.keyword("minus")?;
                        lie_core::Sign::Minus
                    } else if content.peek_keyword("plus") {
                        content.keyword("plus")?;
                        lie_core::Sign::Plus
                    } else {
                        return Err(content.error("expected `minus` or `plus` after `bracket`"));
                    };
                    end(&mut content)?;
                    d.bracket = Some((sign, span));
                } else if content.peek_keyword("magnetic") {
                    content.keyword("magnetic")?;
                    d.magnetic.push(pair(&mut content, false, true)?);
                } else if content.peek_keyword("param") && !content.peek2_punct('=') {
                    content.keyword("param")?;
                    name_list(&mut content, span, &mut d.params, "param")?;
                } else if content.peek_keyword("hamiltonian") {
                    content.keyword("hamiltonian")?;
                    if d.hamiltonian.is_some() {
                        return Err(err(span, "`hamiltonian` is given twice; give it once"));
                    }
                    let h = if content.peek_keyword("kinetic") && content.peek2_punct(';') {
                        let k = content.keyword("kinetic")?;
                        HamiltonianDecl::Kinetic(k)
                    } else {
                        HamiltonianDecl::Polynomial(parse_expr(&mut content, 0)?)
                    };
                    end(&mut content)?;
                    d.hamiltonian = Some(h);
                } else {
                    return Err(content.error(
                        "expected `bracket`, `param …;`, `magnetic (a, b) = …;` or `hamiltonian` in a system",
                    ));
                }
            }
            return Ok(Item {
                docs,
                vis,
                name,
                kind: ItemKind::System(d),
            });
        }
        Err(input.error("expected an item: `algebra NAME { … }`, `algebra NAME = extend BASE { … }` or `system NAME on ALGEBRA { … }`"))
    }
}

impl Spec {
    /// Reads every item of `input`.
    pub(crate) fn parse(input: &mut Cursor) -> Result<Spec> {
        let mut items = Vec::new();
        while !input.is_empty() {
            items.push(Item::parse(input)?);
        }
        Ok(Spec { items })
    }
}
