//! The typed syntax tree of the spec language and its grammar, read from the tokens of the
//! crate's lexer (or of a macro's input) so that every name and number keeps its span (a line and
//! column in a file, or a place in the user's Rust source). Spec text and a macro's input go
//! through the same grammar.

use lie_core::Rational;

use crate::token::literal::{number, Number};
use crate::token::{Cursor, Delim};
pub use crate::token::{Ident, Span};
use crate::SpecError;
mod expr;
mod item;

pub use expr::PolyExpr;
use expr::*;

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

/// An item's visibility, as the macro writes it back on what it generates.
#[derive(Clone, Debug)]
pub enum Visibility {
    /// No visibility written: private.
    Inherited,
    /// `pub`, at the place of the keyword.
    Public(Span),
    /// `pub(…)`: the words inside, `["crate"]`, `["super"]` or `["in", "crate", "a"]` for
    /// `pub(in crate::a)`.
    Restricted(Span, Vec<String>),
}

/// One item, with its doc comments and visibility (the visibility matters to the macro only).
#[derive(Clone, Debug)]
pub struct Item {
    /// The text of each `///` doc comment line.
    pub docs: Vec<String>,
    /// `pub`, `pub(crate)` or nothing.
    pub vis: Visibility,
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
