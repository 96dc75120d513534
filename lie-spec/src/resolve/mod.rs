//! From the syntax tree to lie-core objects: every name resolved, every algebra, cocycle and
//! system checked, and every mistake reported with the span of the token it is about. Errors are
//! gathered, so a declaration with three wrong brackets shows three errors.

use std::collections::BTreeMap;

use crate::token::{Ident, Span};
use lie_core::{
    Algebra, AlgebraError, Cocycle, Equations, Hamiltonian, Monomial, ParametricAlgebra,
    ParametricVec, PoissonTensor, Polynomial, Rational, Sign, SparseVec, TwoForm,
};

use crate::ast::{
    AlgExpr, AlgebraDecl, ComposeDecl, Expr, ExtendDecl, HamiltonianDecl, Item, ItemKind, MulOp,
    PairDecl, Rep, Spec, SystemDecl,
};
use lie_core::families::Family;
use lie_core::linalg::Matrix;

mod algebra;
mod blocks;
mod expr;
mod extension;
mod family;
mod scope;
mod system;

use algebra::*;
use blocks::*;
use expr::*;
pub use expr::{MAX_DEGREE, MAX_EXPANSION_WORK, MAX_TERMS};
use extension::*;
use family::*;
use scope::*;
use system::*;

/// A mistake in a spec, at a place.
#[derive(Clone, Debug)]
pub struct SpecError {
    /// Where.
    pub span: Span,
    /// What is wrong and what would be right.
    pub message: String,
}

impl std::fmt::Display for SpecError {
    /// The message (the place is the span's; [`crate::Diagnostic`] resolves it to a line and
    /// column).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SpecError {}

impl SpecError {
    fn new(span: Span, message: impl Into<String>) -> SpecError {
        SpecError {
            span,
            message: message.into(),
        }
    }
}

/// A checked algebra of a spec.
#[derive(Clone, Debug)]
pub struct AlgebraModel {
    /// The item's name.
    pub name: String,
    /// Doc comments.
    pub docs: Vec<String>,
    /// The algebra.
    pub algebra: Algebra,
    /// The names of the dual coordinates.
    pub dual: Vec<String>,
    /// For an extension: the base, the cocycles (one per central element) and whether it splits.
    pub extension: Option<ExtensionModel>,
    /// The defining matrices (one per basis element), for an algebra built from a family, from
    /// `matrices`, or as a direct sum of such: what `semidirect(…, standard)` acts by.
    pub matrices: Option<Vec<lie_core::linalg::Matrix>>,
}

/// A checked algebra with parameters in its brackets (`param h; [e3, e2] = h*e2;`): a family of
/// Lie algebras, the Jacobi identity holding identically in the parameters.
#[derive(Clone, Debug)]
pub struct FamilyModel {
    /// The item's name.
    pub name: String,
    /// Doc comments.
    pub docs: Vec<String>,
    /// The family.
    pub family: ParametricAlgebra,
    /// The names of the dual coordinates.
    pub dual: Vec<String>,
}

/// How an extension item was built.
#[derive(Clone, Debug)]
pub struct ExtensionModel {
    /// The name of the base algebra item.
    pub base: String,
    /// The cocycle of each central element, on the base (checked).
    pub cocycles: Vec<Cocycle>,
    /// True when every cocycle is a coboundary.
    pub split: bool,
}

/// A checked system of a spec.
#[derive(Clone, Debug)]
pub struct SystemModel {
    /// The item's name (the algebra's name for the implicit system of an algebra).
    pub name: String,
    /// Doc comments.
    pub docs: Vec<String>,
    /// The algebra item it lives on.
    pub on: String,
    /// The Poisson tensor, with its magnetic term.
    pub tensor: PoissonTensor,
    /// The Hamiltonian.
    pub hamiltonian: Hamiltonian,
}

impl SystemModel {
    /// The equations of motion.
    pub fn equations(&self) -> Equations {
        Equations::derive(&self.tensor, &self.hamiltonian)
    }

    /// True when floating-point code can evaluate the system ([`Equations::fits_f64`]).
    pub fn fits_f64(&self) -> bool {
        self.equations().fits_f64()
    }

    /// The Casimirs up to `degree` of the tensor at the parameter values `p` (in the order of
    /// its parameters): those of the algebra there, so the degree counts the coordinates alone.
    /// The error is a message: a parameter in a denominator is 0, or the search's own.
    pub fn casimirs_at(&self, p: &[Rational], degree: u32) -> Result<Vec<Polynomial>, String> {
        self.tensor
            .at_parameters(p)
            .ok_or_else(|| "a parameter in a denominator is 0".to_string())?
            .casimirs(degree)
            .map_err(|e| format!("in `{}`: {e}", self.name))
    }

    /// Reads the quantities a user says are conserved (polynomials in the coordinates and
    /// parameters, as [`parse_polynomial`] reads them); `given` names where they were given
    /// (`--conserved`) in the message of one that does not read.
    pub fn conserved(&self, texts: &[String], given: &str) -> Result<Vec<Polynomial>, String> {
        let c = self.tensor.coordinates();
        texts
            .iter()
            .map(|text| read_in(c, text, text, given))
            .collect()
    }

    /// The message for a quantity `text`, given as conserved (in `given`), whose rate of change
    /// {J, H} is `rate`, not 0.
    pub fn not_conserved(&self, given: &str, text: &str, rate: &Polynomial) -> String {
        use lie_core::render::{render_polynomial, styled_vars, Style};
        let vars = styled_vars(self.tensor.coordinates(), Style::Text);
        format!(
            "{given} `{text}` is not a first integral of `{}`: {{J, H}} = {} at these parameter values, not 0",
            self.name,
            render_polynomial(rate, Style::Text, &vars)
        )
    }
}

/// Everything a spec declares, checked.
#[derive(Clone, Debug, Default)]
pub struct Model {
    /// The algebras, in source order.
    pub algebras: Vec<AlgebraModel>,
    /// The algebras with parameters in their brackets, in source order.
    pub families: Vec<FamilyModel>,
    /// The systems, in source order.
    pub systems: Vec<SystemModel>,
}

impl Model {
    /// The algebra item with this name.
    pub fn algebra(&self, name: &str) -> Option<&AlgebraModel> {
        self.algebras.iter().find(|a| a.name == name)
    }

    /// The algebra item with parameters in its brackets with this name.
    pub fn family(&self, name: &str) -> Option<&FamilyModel> {
        self.families.iter().find(|a| a.name == name)
    }

    /// The system with this name; an algebra's name gives its plain Lie–Poisson system with the
    /// kinetic Hamiltonian.
    pub fn system(&self, name: &str) -> Option<SystemModel> {
        if let Some(s) = self.systems.iter().find(|s| s.name == name) {
            return Some(s.clone());
        }
        self.algebra(name)
            .map(implicit_system)
            .or_else(|| self.family(name).map(implicit_family_system))
    }

    /// The systems to derive when none is named: the declared ones, or, in a file with no
    /// system, the plain system of every algebra (those with parameters after the others).
    pub fn default_systems(&self) -> Vec<SystemModel> {
        if self.systems.is_empty() {
            self.algebras
                .iter()
                .map(implicit_system)
                .chain(self.families.iter().map(implicit_family_system))
                .collect()
        } else {
            self.systems.clone()
        }
    }
}

/// The plain Lie–Poisson system (minus bracket, kinetic Hamiltonian) of an algebra with
/// parameters in its brackets.
pub fn implicit_family_system(a: &FamilyModel) -> SystemModel {
    SystemModel {
        name: a.name.clone(),
        docs: a.docs.clone(),
        on: a.name.clone(),
        tensor: PoissonTensor::lie_poisson_family(&a.family, Sign::Minus, a.dual.clone())
            .expect("a family model has one dual name per basis element"),
        hamiltonian: Hamiltonian::Kinetic,
    }
}

/// The plain Lie–Poisson system (minus bracket, kinetic Hamiltonian) of an algebra.
pub fn implicit_system(a: &AlgebraModel) -> SystemModel {
    SystemModel {
        name: a.name.clone(),
        docs: a.docs.clone(),
        on: a.name.clone(),
        tensor: PoissonTensor::lie_poisson(&a.algebra, Sign::Minus, a.dual.clone())
            .expect("an algebra model has one dual name per basis element"),
        hamiltonian: Hamiltonian::Kinetic,
    }
}

/// Checks a parsed spec and builds its model, or returns every error found.
pub fn resolve(spec: &Spec) -> Result<Model, Vec<SpecError>> {
    let mut errs = Vec::new();
    let mut model = Model::default();
    let mut work = 0u64;
    let mut names: Vec<&Ident> = Vec::new();
    let mut failed: Vec<String> = Vec::new();
    for item in &spec.items {
        if names.iter().any(|n| **n == item.name) {
            errs.push(SpecError::new(
                item.name.span(),
                format!(
                    "an item named `{}` is declared twice; item names must be distinct",
                    item.name
                ),
            ));
            continue;
        }
        names.push(&item.name);
        // An item built on one that failed is not checked again: its error would only repeat.
        let on_failed = match &item.kind {
            ItemKind::Extend(d) => failed.contains(&d.base.to_string()),
            ItemKind::Compose(d) => {
                let mut used = Vec::new();
                block_names(&d.expr, &mut used);
                used.iter().any(|n| failed.contains(&n.to_string()))
            }
            ItemKind::System(d) => failed.contains(&d.on.to_string()),
            ItemKind::Algebra(_) => false,
        };
        if on_failed {
            failed.push(item.name.to_string());
            continue;
        }
        let before = errs.len();
        // An extension or a building block of a family would need brackets over the rationals.
        let mut uses = Vec::new();
        match &item.kind {
            ItemKind::Extend(d) => uses.push(&d.base),
            ItemKind::Compose(d) => block_names(&d.expr, &mut uses),
            _ => {}
        }
        if let Some(id) = uses
            .iter()
            .find(|id| model.family(&id.to_string()).is_some())
        {
            errs.push(SpecError::new(
                id.span(),
                format!("`{id}` has parameters in its brackets; extensions and building blocks take algebras without parameters (declare one with the values substituted)"),
            ));
            failed.push(item.name.to_string());
            continue;
        }
        match &item.kind {
            ItemKind::Algebra(d) if d.params.is_some() => {
                if let Some(a) = resolve_family(item, d, &mut errs, &mut work) {
                    model.families.push(a);
                }
            }
            ItemKind::Algebra(d) => {
                if let Some(a) = resolve_algebra(item, d, &mut errs) {
                    model.algebras.push(a);
                }
            }
            ItemKind::Extend(d) if d.params.is_some() => {
                if let Some(a) =
                    resolve_family_extend(item, d, &model.algebras, &mut errs, &mut work)
                {
                    model.families.push(a);
                }
            }
            ItemKind::Extend(d) => {
                if let Some(a) = resolve_extend(item, d, &model.algebras, &mut errs) {
                    model.algebras.push(a);
                }
            }
            ItemKind::Compose(d) => {
                if let Some(a) = resolve_compose(item, d, &model.algebras, &mut errs) {
                    model.algebras.push(a);
                }
            }
            ItemKind::System(d) => {
                if let Some(s) = resolve_system(item, d, &model, &mut errs, &mut work) {
                    model.systems.push(s);
                }
            }
        }
        if errs.len() > before {
            failed.push(item.name.to_string());
        }
    }
    if errs.is_empty() {
        Ok(model)
    } else {
        Err(errs)
    }
}

/// Reads a level set `EXPR=VALUE` (each side a polynomial in the coordinates and parameters of
/// `c`) as the polynomial `EXPR − VALUE`, whose zeros it is; `given` names where it was given
/// (`--where`) in the message when it does not read.
pub fn parse_level(
    text: &str,
    c: &lie_core::Coordinates,
    given: &str,
) -> Result<Polynomial, String> {
    let (lhs, rhs) = text.split_once('=').ok_or_else(|| {
        format!(
            "{given} `{text}`: write EXPR=VALUE, like {}=0",
            c.dual.first().map_or("x", String::as_str)
        )
    })?;
    Ok(&read_in(c, lhs, text, given)? - &read_in(c, rhs, text, given)?)
}

/// Reads `part` of the text `text` given in `given` as a polynomial in the coordinates and
/// parameters of `c`; the message says what is wrong and names the variables there are.
fn read_in(
    c: &lie_core::Coordinates,
    part: &str,
    text: &str,
    given: &str,
) -> Result<Polynomial, String> {
    let mut names = c.dual.clone();
    names.extend(c.parameters.iter().cloned());
    parse_polynomial(part, &names).map_err(|e| {
        format!(
            "{given} `{text}`: {}; write a polynomial in {}",
            expression_error(&e),
            names.join(", ")
        )
    })
}

/// An error for each name in `e` that is none of `vars`.
fn unknown_names(e: &Expr, vars: &BTreeMap<String, usize>, errs: &mut Vec<SpecError>) {
    match e {
        Expr::Num(..) => {}
        Expr::Var(id) => {
            if !vars.contains_key(&id.to_string()) {
                errs.push(SpecError::new(
                    id.span(),
                    format!("`{id}` is not one of its variables"),
                ));
            }
        }
        Expr::Neg(a) | Expr::Pow(a, ..) => unknown_names(a, vars, errs),
        Expr::Sum(first, rest) => {
            unknown_names(first, vars, errs);
            rest.iter().for_each(|(_, x)| unknown_names(x, vars, errs));
        }
        Expr::Product(first, rest) => {
            unknown_names(first, vars, errs);
            rest.iter().for_each(|(_, x)| unknown_names(x, vars, errs));
        }
    }
}

/// What is wrong with an expression [`parse_polynomial`] refused: its errors' messages, joined
/// (without the headline and the positions a spec file's errors have).
pub fn expression_error(e: &crate::LoadError) -> String {
    e.errors()
        .iter()
        .map(|d| d.message.trim_end().to_string())
        .collect::<Vec<_>>()
        .join("; ")
}

/// Parses a polynomial in the named variables (variable `i` is `names[i]`), in the grammar of a
/// Hamiltonian: `+ - * /` by numbers and products of variables (a Laurent polynomial: any variable
/// may stand in a denominator here), `^` or `**` for powers, rationals as `p/q`. This reads back
/// the expressions the SymPy and JSON renderers print.
/// Like [`crate::parse`], it clears the thread's span source map first.
pub fn parse_polynomial(text: &str, names: &[String]) -> Result<Polynomial, crate::LoadError> {
    let text = text.replace("**", "^");
    let parsed = crate::token::lex(&text).and_then(|tokens| {
        let mut c = crate::token::Cursor::new(&tokens, Span::text_start());
        crate::ast::PolyExpr::parse(&mut c)
    });
    let e: crate::ast::PolyExpr = parsed.map_err(crate::LoadError::parse)?;
    let vars: BTreeMap<String, usize> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.clone(), i))
        .collect();
    let mut errs = Vec::new();
    unknown_names(&e.0, &vars, &mut errs);
    if !errs.is_empty() {
        return Err(crate::LoadError::invalid(&errs));
    }
    match poly_of(&e.0, &vars, &|_| true, &names.join(", "), &mut errs, &mut 0) {
        Some(p) if errs.is_empty() => Ok(p),
        _ => Err(crate::LoadError::invalid(&errs)),
    }
}
