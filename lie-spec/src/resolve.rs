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

fn names_of(v: &[Ident]) -> Vec<String> {
    v.iter().map(|i| i.to_string()).collect()
}

fn check_unique(ids: &[&Ident], what: &str, errs: &mut Vec<SpecError>) {
    let mut seen = crate::token::NameMap::default();
    seen.reserve(ids.len());
    for id in ids {
        if seen.insert(id.as_str(), ()).is_some() {
            errs.push(SpecError::new(
                id.span(),
                format!("`{id}` is used twice as a {what} name; names must be distinct"),
            ));
        }
    }
}

fn dual_names(
    basis: &[String],
    dual: Option<&crate::ast::NameList>,
    errs: &mut Vec<SpecError>,
) -> Vec<String> {
    match dual {
        None => basis.iter().map(|b| format!("mu_{b}")).collect(),
        Some(d) => {
            if d.names.len() != basis.len() {
                errs.push(SpecError::new(
                    d.span,
                    format!(
                        "`dual` names {} coordinates but the basis has {} elements ({}); give one dual name per basis element",
                        d.names.len(),
                        basis.len(),
                        basis.join(", ")
                    ),
                ));
            }
            for n in &d.names {
                if basis.iter().any(|b| n == b) {
                    errs.push(SpecError::new(
                        n.span(),
                        format!(
                            "the dual coordinate `{n}` has the name of a basis element; the gradient components are named after the basis, so use another name (say `mu_{n}`)"
                        ),
                    ));
                }
            }
            names_of(&d.names)
        }
    }
}

/// A resolved pair declaration: the two indices, the right-hand side, and the declaration's index.
type ResolvedPair = (usize, usize, SparseVec, usize);

/// The declared brackets as vectors, one by one as they are read (a large algebra's are not
/// held twice): each declaration with its names resolved, or its errors pushed to `errs`, with
/// `tags` given the index of the declaration each error is about.
fn resolve_pairs_to_vectors<'a>(
    decls: &'a [PairDecl],
    basis: &'a [String],
    rhs_names: &'a [String],
    rhs_what: &'a str,
    errs: &'a mut Vec<SpecError>,
    tags: &'a mut Vec<usize>,
) -> impl Iterator<Item = ResolvedPair> + 'a {
    let base = errs.len();
    // Hashed indices (the first of repeated names, as a scan would find): E8 has 7 757 brackets.
    fn index_of(names: &[String]) -> crate::token::NameMap<'_, usize> {
        let mut m = crate::token::NameMap::default();
        for (i, n) in names.iter().enumerate() {
            m.entry(n.as_str()).or_insert(i);
        }
        m
    }
    let (basis_index, rhs_index) = (index_of(basis), index_of(rhs_names));
    decls.iter().enumerate().filter_map(move |(k, d)| {
        let mut ok = true;
        let mut idx = |id: &Ident| {
            let s = id.as_str();
            let i = basis_index.get(s).copied();
            if i.is_none() {
                ok = false;
                errs.push(SpecError::new(
                    id.span(),
                    format!(
                        "`{s}` is not a basis element; the basis is {}",
                        basis.join(", ")
                    ),
                ));
            }
            i
        };
        let (i, j) = (idx(&d.a), idx(&d.b));
        let mut terms = Vec::with_capacity(d.rhs.terms.len());
        for t in &d.rhs.terms {
            match &t.name {
                Some(n) => {
                    let s = n.as_str();
                    match rhs_index.get(s).copied() {
                        Some(p) => terms.push((p, t.coef.clone())),
                        None => {
                            ok = false;
                            errs.push(SpecError::new(
                                n.span(),
                                format!(
                                    "`{s}` is not {rhs_what}; the basis is {}",
                                    rhs_names.join(", ")
                                ),
                            ))
                        }
                    }
                }
                None if t.coef.is_zero() => {}
                None => {
                    ok = false;
                    errs.push(SpecError::new(
                        t.span,
                        format!(
                            "a bracket is an element of the algebra, not a number; write the right-hand side as a combination of {} like `2*{}`",
                            rhs_names.join(", "),
                            rhs_names.first().map_or("e1", |s| s.as_str())
                        ),
                    ))
                }
            }
        }
        tags.resize(errs.len() - base, k);
        match (i, j, ok) {
            (Some(i), Some(j), true) => Some((i, j, lie_core::linalg::canonicalize(terms), k)),
            _ => None,
        }
    })
}

/// The basis and dual names of an algebra declared bracket by bracket, each list checked for
/// repeats; `None` (reported) without a `basis`.
fn basis_and_dual(
    item: &Item,
    d: &AlgebraDecl,
    errs: &mut Vec<SpecError>,
) -> Option<(Vec<String>, Vec<String>)> {
    let Some(basis_list) = &d.basis else {
        errs.push(SpecError::new(
            item.name.span(),
            format!(
                "the algebra `{}` has no `basis`; declare one like `basis e1, e2, e3;`",
                item.name
            ),
        ));
        return None;
    };
    let ids: Vec<&Ident> = basis_list.names.iter().collect();
    check_unique(&ids, "basis", errs);
    let basis = names_of(&basis_list.names);
    let dual = dual_names(&basis, d.dual.as_ref(), errs);
    if let Some(dl) = &d.dual {
        let ids: Vec<&Ident> = dl.names.iter().collect();
        check_unique(&ids, "dual", errs);
    }
    Some((basis, dual))
}

fn resolve_algebra(
    item: &Item,
    d: &AlgebraDecl,
    errs: &mut Vec<SpecError>,
) -> Option<AlgebraModel> {
    let before = errs.len();
    let (basis, dual) = basis_and_dual(item, d, errs)?;
    for b in d.brackets.iter().filter(|b| b.expr.is_some()) {
        errs.push(SpecError::new(
            b.rhs.span,
            format!(
                "this right-hand side is not a combination like `2*e1 - 1/2*e2`; to give brackets with parameters (`h*e2`), declare them in `{}` with `param h;`",
                item.name
            ),
        ));
    }
    let first = errs.len();
    let mut tags = Vec::new();
    let brackets = resolve_pairs_to_vectors(
        &d.brackets,
        &basis,
        &basis,
        "a basis element",
        errs,
        &mut tags,
    );
    // Self brackets, contradicting repeats and the Jacobi identity are lie-core's checks; each
    // error comes back with the index of the declaration it is about.
    let result =
        Algebra::from_brackets_at_within(basis.clone(), brackets, lie_core::MAX_EXACT_WORK);
    // With names already refused (reported here with their spans), lie-core's errors about the
    // basis as a whole would repeat them: only those at a declaration are added.
    let names_failed = errs.len() > before;
    // The errors at declarations, by declaration, so that they come in the order of the text.
    let mut at_decl: Vec<(usize, SpecError)> = tags.into_iter().zip(errs.drain(first..)).collect();
    let model = match result {
        Ok(_) if names_failed => None,
        Ok(algebra) => Some(AlgebraModel {
            name: item.name.to_string(),
            docs: item.docs.clone(),
            algebra,
            dual,
            extension: None,
            matrices: None,
        }),
        Err(es) => {
            for e in es {
                if names_failed && e.origin.is_none() {
                    continue;
                }
                let msg = match &e.error {
                    AlgebraError::Jacobi(j) => format!(
                        "in `{}`: {j}; fix the brackets among {}",
                        item.name,
                        j.triple.join(", ")
                    ),
                    other => format!("in `{}`: {other}", item.name),
                };
                match e.origin {
                    Some(k) => at_decl.push((k, SpecError::new(d.brackets[k].span, msg))),
                    None => errs.push(SpecError::new(item.name.span(), msg)),
                }
            }
            None
        }
    };
    at_decl.sort_by_key(|(k, _)| *k);
    errs.extend(at_decl.into_iter().map(|(_, e)| e));
    model
}

/// An algebra with `param`: its brackets are polynomials in the basis and the parameters, each
/// term a basis element times a coefficient in the parameters (Laurent: parameters may stand in
/// denominators).
fn resolve_family(
    item: &Item,
    d: &AlgebraDecl,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<FamilyModel> {
    let before = errs.len();
    let (basis, dual) = basis_and_dual(item, d, errs)?;
    let param_list = d.params.as_ref().expect("a family declares `param`");
    let ids: Vec<&Ident> = param_list.names.iter().collect();
    check_unique(&ids, "parameter", errs);
    let params = names_of(&param_list.names);
    for id in &param_list.names {
        let s = id.to_string();
        if basis.contains(&s) || dual.contains(&s) {
            errs.push(SpecError::new(
                id.span(),
                format!("`{s}` is a basis or coordinate name of `{}`; a parameter needs a name of its own", item.name),
            ));
        }
    }
    let n = basis.len();
    let mut vars = BTreeMap::new();
    for (i, b) in basis.iter().enumerate() {
        vars.insert(b.clone(), i);
    }
    for (r, p) in params.iter().enumerate() {
        vars.entry(p.clone()).or_insert(n + r);
    }
    let listing = format!(
        "the basis is {}; the parameters are {}",
        basis.join(", "),
        params.join(", ")
    );
    let mut brackets: Vec<(usize, usize, ParametricVec, usize)> = Vec::new();
    for (k, decl) in d.brackets.iter().enumerate() {
        let mut ok = true;
        let mut idx = |id: &Ident| {
            let i = basis.iter().position(|b| id == b);
            if i.is_none() {
                ok = false;
                errs.push(SpecError::new(
                    id.span(),
                    format!(
                        "`{id}` is not a basis element; the basis is {}",
                        basis.join(", ")
                    ),
                ));
            }
            i
        };
        let (i, j) = (idx(&decl.a), idx(&decl.b));
        // The right-hand side as a polynomial in the basis (variables 0..n) and the parameters.
        let value = match &decl.expr {
            Some(e) => {
                let what = format!("a basis element nor a parameter of `{}`", item.name);
                let hint = format!("{listing} (declare a parameter with `param`)");
                let p = expand_known(e, &vars, n, &what, &hint, errs, work);
                ok &= p.is_some();
                p
            }
            None => {
                let mut p = Polynomial::zero();
                for t in &decl.rhs.terms {
                    match &t.name {
                        Some(id) => match vars.get(&id.to_string()) {
                            Some(v) if *v < n => p.add_term(Monomial::var(*v), &t.coef),
                            _ => {
                                ok = false;
                                errs.push(SpecError::new(
                                    id.span(),
                                    format!("`{id}` is not a basis element; a bracket is a combination of basis elements with coefficients in the parameters, like `h*{}`; {listing}", basis[0]),
                                ));
                            }
                        },
                        None if t.coef.is_zero() => {}
                        None => {
                            ok = false;
                            errs.push(SpecError::new(
                                t.span,
                                format!("a bracket is an element of the algebra, not a number; write the right-hand side as a combination like `2*{}`", basis[0]),
                            ));
                        }
                    }
                }
                Some(p)
            }
        };
        let Some(value) = value else {
            continue;
        };
        // Each term: one basis element to the first power, times numbers and parameters.
        let span = decl.expr.as_ref().map_or(decl.rhs.span, |e| e.span());
        let shown: Vec<String> = basis.iter().chain(&params).cloned().collect();
        let Some(v) = linear_terms(&value, n, &shown, span, errs) else {
            continue;
        };
        if let (Some(i), Some(j), true) = (i, j, ok) {
            brackets.push((i, j, v, k));
        }
    }
    if errs.len() > before {
        return None;
    }
    match ParametricAlgebra::from_brackets_at(basis, params, brackets, lie_core::MAX_EXACT_WORK) {
        Ok(family) => Some(FamilyModel {
            name: item.name.to_string(),
            docs: item.docs.clone(),
            family,
            dual,
        }),
        Err(es) => {
            let mut at_decl = Vec::new();
            for e in es {
                let msg = match &e.error {
                    AlgebraError::Jacobi(j) => format!(
                        "in `{}`: {j}, identically in the parameters; fix the brackets among {}",
                        item.name,
                        j.triple.join(", ")
                    ),
                    other => format!("in `{}`: {other}", item.name),
                };
                match e.origin {
                    Some(k) => at_decl.push((k, SpecError::new(d.brackets[k].span, msg))),
                    None => errs.push(SpecError::new(item.name.span(), msg)),
                }
            }
            at_decl.sort_by_key(|(k, _)| *k);
            errs.extend(at_decl.into_iter().map(|(_, e)| e));
            None
        }
    }
}

/// The terms of `value` (a polynomial in `n` element variables, then the parameters) as
/// elements with coefficients in the parameters: each term must be one element variable to the
/// first power times numbers and parameters; `names` names all variables, for the message.
fn linear_terms(
    value: &Polynomial,
    n: usize,
    names: &[String],
    span: Span,
    errs: &mut Vec<SpecError>,
) -> Option<ParametricVec> {
    let mut v: ParametricVec = Vec::new();
    let mut ok = true;
    for (m, c) in value.terms() {
        let (inside, outside): (Vec<_>, Vec<_>) = m.factors().iter().partition(|(x, _)| *x < n);
        match inside.as_slice() {
            [(b, 1)] => {
                let coef = Monomial::from_pairs(outside.iter().map(|(x, e)| (x - n, *e)));
                v.push((*b, Polynomial::term(c.clone(), coef)));
            }
            _ => {
                ok = false;
                errs.push(SpecError::new(
                    span,
                    format!(
                        "the term `{}` is not an element times a coefficient; each term is one of {} times numbers and parameters, like `h*{}`",
                        Polynomial::term(c.clone(), m.clone())
                            .display(&lie_core::Symbols::new(names.iter().cloned())),
                        names[..n].join(", "),
                        names[0]
                    ),
                ));
            }
        }
    }
    ok.then_some(v)
}

/// An extension whose cocycle values take parameters (`param c; cocycle (Vx, Vy) = c*A;`): a
/// family, the base's brackets plus the cocycle's central parts, whose Jacobi identity
/// (identically in the parameters) is the cocycle condition.
fn resolve_family_extend(
    item: &Item,
    d: &ExtendDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<FamilyModel> {
    let base_name = d.base.to_string();
    let Some(base) = known.iter().find(|a| a.name == base_name) else {
        errs.push(SpecError::new(
            d.base.span(),
            format!("`{base_name}` is not an algebra declared before this item; declare it first"),
        ));
        return None;
    };
    let Some(central) = &d.central else {
        errs.push(SpecError::new(
            item.name.span(),
            format!(
                "the extension `{}` has no `central` element; declare one like `central A;`",
                item.name
            ),
        ));
        return None;
    };
    let before = errs.len();
    let basis = base.algebra.names().to_vec();
    let n = basis.len();
    let cnames = names_of(&central.names);
    let m = cnames.len();
    let all: Vec<&Ident> = central.names.iter().collect();
    check_unique(&all, "central", errs);
    let param_list = d
        .params
        .as_ref()
        .expect("a family extension declares `param`");
    let pids: Vec<&Ident> = param_list.names.iter().collect();
    check_unique(&pids, "parameter", errs);
    let params = names_of(&param_list.names);
    let cdual = dual_names(&cnames, d.dual.as_ref(), errs);
    let mut dual = base.dual.clone();
    dual.extend(cdual);
    for id in central.names.iter().chain(&param_list.names) {
        let s = id.to_string();
        let clash =
            basis.contains(&s) || dual.contains(&s) || (cnames.contains(&s) && params.contains(&s));
        if clash {
            errs.push(SpecError::new(
                id.span(),
                format!("`{s}` is already a name of `{base_name}` or of this extension; give it a name of its own"),
            ));
        }
    }
    // Variables: the central elements 0..m, then the parameters.
    let mut vars = BTreeMap::new();
    for (r, c) in cnames.iter().enumerate() {
        vars.insert(c.clone(), r);
    }
    for (r, p) in params.iter().enumerate() {
        vars.entry(p.clone()).or_insert(m + r);
    }
    let listing = format!(
        "the central elements are {}; the parameters are {}",
        cnames.join(", "),
        params.join(", ")
    );
    let shown: Vec<String> = cnames.iter().chain(&params).cloned().collect();
    let mut values: BTreeMap<(usize, usize), (ParametricVec, usize)> = BTreeMap::new();
    for (k, decl) in d.cocycles.iter().enumerate() {
        let ia = base.algebra.index(&decl.a.to_string());
        let ib = base.algebra.index(&decl.b.to_string());
        for (id, i) in [(&decl.a, ia), (&decl.b, ib)] {
            if i.is_none() {
                errs.push(SpecError::new(
                    id.span(),
                    format!(
                        "`{id}` is not a basis element of `{base_name}`; the basis is {}",
                        basis.join(", ")
                    ),
                ));
            }
        }
        let value = match &decl.expr {
            Some(e) => {
                let what = format!("a central element nor a parameter of `{}`", item.name);
                let Some(p) = expand_known(e, &vars, m, &what, &listing, errs, work) else {
                    continue;
                };
                Some(p)
            }
            None => {
                let mut p = Polynomial::zero();
                for t in &decl.rhs.terms {
                    match t.name.as_ref().map(|id| (id, vars.get(&id.to_string()))) {
                        Some((_, Some(v))) if *v < m => p.add_term(Monomial::var(*v), &t.coef),
                        // A parameter alone stands for itself times the only central element.
                        Some((_, Some(v))) if m == 1 => p.add_term(
                            Monomial::from_pairs([(0, 1), (*v, 1)]),
                            &t.coef,
                        ),
                        None if m == 1 => p.add_term(Monomial::var(0), &t.coef),
                        Some((id, _)) => errs.push(SpecError::new(
                            id.span(),
                            format!("`{id}` is not a central element; {listing}"),
                        )),
                        None => errs.push(SpecError::new(
                            t.span,
                            format!("with several central elements, give the value as a combination of them, like `2*{}`", cnames[0]),
                        )),
                    }
                }
                Some(p)
            }
        };
        let Some(value) = value else { continue };
        // With one central element, a value in the parameters alone multiplies it.
        let value = if m == 1 && value.terms().any(|(mono, _)| mono.exponent(0) == 0) {
            let mut q = Polynomial::zero();
            for (mono, c) in value.terms() {
                let mono = if mono.exponent(0) == 0 {
                    mono.mul(&Monomial::var(0))
                } else {
                    mono.clone()
                };
                q.add_term(mono, c);
            }
            q
        } else {
            value
        };
        let span = decl.expr.as_ref().map_or(decl.rhs.span, |e| e.span());
        let Some(v) = linear_terms(&value, m, &shown, span, errs) else {
            continue;
        };
        let (Some(i), Some(j)) = (ia, ib) else {
            continue;
        };
        if i == j {
            errs.push(SpecError::new(
                decl.span,
                format!(
                    "({0}, {0}) must not be given: a cocycle is antisymmetric",
                    basis[i]
                ),
            ));
            continue;
        }
        let (key, v) = if i < j {
            ((i, j), v)
        } else {
            ((j, i), v.into_iter().map(|(r, c)| (r, -c)).collect())
        };
        match values.get(&key) {
            Some((old, _)) if *old != v => errs.push(SpecError::new(
                decl.span,
                format!(
                    "the cocycle on ({}, {}) is given twice with different values; give each pair once",
                    basis[key.0], basis[key.1]
                ),
            )),
            Some(_) => {}
            None => {
                values.insert(key, (v, k));
            }
        }
    }
    if errs.len() > before {
        return None;
    }
    // The extension's brackets: the base's, then each cocycle value on the central elements
    // (indices n..n + m). The origin is the declaration (a base bracket has none).
    let mut brackets: Vec<(usize, usize, ParametricVec, Option<usize>)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let mut v: ParametricVec = base
                .algebra
                .bracket_basis(i, j)
                .iter()
                .map(|(k, c)| (*k, Polynomial::constant(c.clone())))
                .collect();
            let mut origin = None;
            if let Some((c, k)) = values.get(&(i, j)) {
                v.extend(c.iter().map(|(r, p)| (n + r, p.clone())));
                origin = Some(*k);
            }
            if !v.is_empty() {
                brackets.push((i, j, v, origin));
            }
        }
    }
    let names: Vec<String> = basis.iter().chain(&cnames).cloned().collect();
    match ParametricAlgebra::from_brackets_at(names, params, brackets, lie_core::MAX_EXACT_WORK) {
        Ok(family) => Some(FamilyModel {
            name: item.name.to_string(),
            docs: item.docs.clone(),
            family,
            dual,
        }),
        Err(es) => {
            for e in es {
                let msg = match &e.error {
                    AlgebraError::Jacobi(j) => format!(
                        "in `{}`: the cocycle condition fails identically in the parameters: {j}; only a 2-cocycle extends to a Lie algebra",
                        item.name
                    ),
                    other => format!("in `{}`: {other}", item.name),
                };
                let span = e
                    .origin
                    .flatten()
                    .map_or_else(|| item.name.span(), |k| d.cocycles[k].span);
                errs.push(SpecError::new(span, msg));
            }
            None
        }
    }
}

/// Expands an expression in elements (variables `0..elements`) and parameters (the rest, which
/// alone may stand in denominators), after reporting each name that is not in `vars` as neither
/// `what`; `None` when a name is unknown or the expansion fails (both reported).
fn expand_known(
    e: &Expr,
    vars: &BTreeMap<String, usize>,
    elements: usize,
    what: &str,
    hint: &str,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    let mut names = Vec::new();
    expression_names(e, &mut names);
    let mut known = true;
    for id in names {
        if !vars.contains_key(&id.to_string()) {
            known = false;
            errs.push(SpecError::new(
                id.span(),
                format!("`{id}` is neither {what}; {hint}"),
            ));
        }
    }
    if !known {
        return None;
    }
    poly_of(e, vars, &|v| v >= elements, hint, errs, work)
}

fn basis_names_of(a: &AlgebraModel) -> &[String] {
    a.algebra.names()
}

/// The algebra names a building-block expression refers to (bounded by the parser's nesting
/// limit).
fn block_names<'a>(e: &'a AlgExpr, out: &mut Vec<&'a Ident>) {
    match e {
        AlgExpr::Name(id) => out.push(id),
        AlgExpr::Family(..) | AlgExpr::Matrices(_) => {}
        AlgExpr::Sum(v) => v.iter().for_each(|x| block_names(x, out)),
        AlgExpr::Semidirect(b, ..) => block_names(b, out),
    }
}

/// An algebra built from blocks: positional internal names (`x0, x1, …`, so that summands with
/// the same names can be put side by side), the names it would print with, and its defining
/// matrices where it has them.
struct Block {
    algebra: Algebra,
    names: Vec<String>,
    matrices: Option<Vec<Matrix>>,
}

fn internal(a: &Algebra, prefix: &str) -> Algebra {
    a.renamed((0..a.dim()).map(|i| format!("{prefix}{i}")))
        .expect("positional names are distinct identifiers")
}

fn block_diagonal(parts: &[Vec<Matrix>]) -> Vec<Matrix> {
    let size: usize = parts
        .iter()
        .map(|p| p.first().map_or(0, Matrix::nrows))
        .sum();
    let mut out = Vec::new();
    let mut off = 0;
    for p in parts {
        let m = p.first().map_or(0, Matrix::nrows);
        for x in p {
            let mut big = Matrix::zeros(size, size);
            for r in 0..m {
                for c in 0..m {
                    big.set(off + r, off + c, x.get(r, c).clone());
                }
            }
            out.push(big);
        }
        off += m;
    }
    out
}

/// The matrices of the `X = [[…]];` lines for the basis `names` (an element not given acts as
/// 0), all square of one size; `None` after reporting a mistake.
fn rep_matrices(
    d: &ComposeDecl,
    names: &[String],
    at: Span,
    errs: &mut Vec<SpecError>,
) -> Option<Vec<Matrix>> {
    let Some(size) = d.matrices.first().map(|m| m.rows.len()) else {
        errs.push(SpecError::new(
            at,
            "no matrices are given; write one per basis element in the braces, like `J = [[0, -1], [1, 0]];`",
        ));
        return None;
    };
    let before = errs.len();
    let mut out: Vec<Option<Matrix>> = vec![None; names.len()];
    for m in &d.matrices {
        let s = m.name.to_string();
        let Some(i) = names.iter().position(|n| *n == s) else {
            errs.push(SpecError::new(
                m.name.span(),
                format!(
                    "`{s}` is not a basis element of the algebra acting; its basis is {}",
                    names.join(", ")
                ),
            ));
            continue;
        };
        if out[i].is_some() {
            errs.push(SpecError::new(
                m.name.span(),
                format!("the matrix of `{s}` is given twice; give it once"),
            ));
            continue;
        }
        if m.rows.len() != size || m.rows.iter().any(|r| r.len() != size) {
            let rows = m.rows.len();
            let lengths: Vec<String> = m.rows.iter().map(|r| r.len().to_string()).collect();
            let msg = if rows == 0 || m.rows.iter().all(|r| r.is_empty()) {
                format!("the matrix of `{s}` is empty; write its rows, like `[[0, -1], [1, 0]]`")
            } else if std::ptr::eq(m, &d.matrices[0]) {
                format!(
                    "the matrix of `{s}` has {rows} row{} of {} entries; a matrix must be square, {rows} rows of {rows} entries",
                    if rows == 1 { "" } else { "s" },
                    lengths.join(", ")
                )
            } else {
                format!(
                    "the matrix of `{s}` has {rows} row{} of {} entries, but the first one, `{}`, is {size} × {size}; every matrix must be square of one size",
                    if rows == 1 { "" } else { "s" },
                    lengths.join(", "),
                    d.matrices[0].name
                )
            };
            errs.push(SpecError::new(m.span, msg));
            continue;
        }
        let mut x = Matrix::zeros(size, size);
        for (r, row) in m.rows.iter().enumerate() {
            for (c, (v, _)) in row.iter().enumerate() {
                x.set(r, c, v.clone());
            }
        }
        out[i] = Some(x);
    }
    if errs.len() > before || size == 0 {
        if size == 0 {
            errs.push(SpecError::new(at, "a matrix must have at least one row"));
        }
        return None;
    }
    Some(
        out.into_iter()
            .map(|m| m.unwrap_or_else(|| Matrix::zeros(size, size)))
            .collect(),
    )
}

fn build_block(
    e: &AlgExpr,
    d: &ComposeDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<Block> {
    match e {
        AlgExpr::Name(id) => {
            let s = id.to_string();
            if let Some(a) = known.iter().find(|a| a.name == s) {
                return Some(Block {
                    algebra: internal(&a.algebra, "x"),
                    names: a.algebra.names().to_vec(),
                    matrices: a.matrices.clone(),
                });
            }
            match Family::named(&s, None) {
                Ok(f) => Some(build_family(f)),
                Err(lie_core::families::FamilyError::Unknown { .. }) => {
                    let names: Vec<&str> = known.iter().map(|a| a.name.as_str()).collect();
                    errs.push(SpecError::new(
                        id.span(),
                        format!(
                            "`{s}` is neither an algebra declared before this item{} nor a family ({})",
                            if names.is_empty() { String::new() } else { format!(" ({})", names.join(", ")) },
                            Family::NAMES.join(", ")
                        ),
                    ));
                    None
                }
                Err(err) => {
                    errs.push(SpecError::new(id.span(), err.to_string()));
                    None
                }
            }
        }
        AlgExpr::Family(id, arg) => match Family::named(&id.to_string(), arg.map(|(n, _)| n)) {
            Ok(f) => Some(build_family(f)),
            Err(err) => {
                let span = match (&err, arg) {
                    (lie_core::families::FamilyError::Argument { .. }, Some((_, s))) => *s,
                    _ => id.span(),
                };
                errs.push(SpecError::new(span, err.to_string()));
                None
            }
        },
        AlgExpr::Sum(parts) => {
            let blocks: Vec<Option<Block>> = parts
                .iter()
                .map(|p| build_block(p, d, known, errs))
                .collect();
            let blocks: Vec<Block> = blocks.into_iter().collect::<Option<_>>()?;
            let mut acc: Option<Algebra> = None;
            for (k, b) in blocks.iter().enumerate() {
                let a = internal(&b.algebra, &format!("s{k}_"));
                acc = Some(match acc {
                    None => a,
                    Some(x) => x.direct_sum(&a).expect("prefixed names are distinct"),
                });
            }
            let algebra = internal(&acc.expect("a sum has terms"), "x");
            let mats: Option<Vec<Vec<Matrix>>> =
                blocks.iter().map(|b| b.matrices.clone()).collect();
            Some(Block {
                algebra,
                names: blocks.iter().flat_map(|b| b.names.clone()).collect(),
                matrices: mats.map(|m| block_diagonal(&m)),
            })
        }
        AlgExpr::Semidirect(base, rep, span) => {
            let b = build_block(base, d, known, errs)?;
            let n = b.algebra.dim();
            let rho: Vec<Matrix> = match rep {
                Rep::Standard => match &b.matrices {
                    Some(m) => m.clone(),
                    None => {
                        errs.push(SpecError::new(
                            *span,
                            "this algebra has no standard representation (only families, `matrices` and their sums do); use `adjoint`, `coadjoint` or `matrices`",
                        ));
                        return None;
                    }
                },
                Rep::Adjoint => (0..n).map(|i| b.algebra.ad_basis(i)).collect(),
                Rep::Coadjoint => (0..n)
                    .map(|i| {
                        let t = b.algebra.ad_basis(i).transpose();
                        let mut m = Matrix::zeros(n, n);
                        for r in 0..n {
                            for c in 0..n {
                                m.set(r, c, -t.get(r, c));
                            }
                        }
                        m
                    })
                    .collect(),
                Rep::Matrices => rep_matrices(d, &b.names, *span, errs)?,
            };
            let m = rho.first().map_or(0, Matrix::nrows);
            let module: Vec<String> = (0..m).map(|q| format!("v_{q}")).collect();
            match b.algebra.semidirect_product(&rho, module) {
                Ok(a) => {
                    let mut names = b.names.clone();
                    names.extend((1..=m).map(|q| format!("v{q}")));
                    Some(Block {
                        algebra: internal(&a, "x"),
                        names,
                        matrices: None,
                    })
                }
                Err(es) => {
                    let shown: Vec<String> = es
                        .errors()
                        .iter()
                        .map(|e| match e {
                            AlgebraError::NotARepresentation { a, b: bb } => {
                                let ix = |x: &str| x[1..].parse::<usize>().ok().and_then(|i| b.names.get(i)).cloned();
                                format!(
                                    "the matrices are not a representation: ρ([{0}, {1}]) ≠ [ρ({0}), ρ({1})]",
                                    ix(a).unwrap_or_else(|| a.clone()),
                                    ix(bb).unwrap_or_else(|| bb.clone())
                                )
                            }
                            other => other.to_string(),
                        })
                        .collect();
                    errs.push(SpecError::new(*span, shown.join("; ")));
                    None
                }
            }
        }
        AlgExpr::Matrices(span) => {
            let names: Vec<String> = d.matrices.iter().map(|m| m.name.to_string()).collect();
            let mats = rep_matrices(d, &names, *span, errs)?;
            match Algebra::from_matrices(names.clone(), &mats) {
                Ok(a) => Some(Block {
                    algebra: internal(&a, "x"),
                    names,
                    matrices: Some(mats),
                }),
                Err(es) => {
                    for e in es.errors() {
                        errs.push(SpecError::new(*span, format!("{e}")));
                    }
                    None
                }
            }
        }
    }
}

fn build_family(f: Family) -> Block {
    let a = f.algebra();
    Block {
        algebra: internal(&a, "x"),
        names: a.names().to_vec(),
        matrices: f.matrices(),
    }
}

fn resolve_compose(
    item: &Item,
    d: &ComposeDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<AlgebraModel> {
    let before = errs.len();
    // Matrix lines belong to exactly one `matrices` in the expression.
    fn uses(e: &AlgExpr) -> usize {
        match e {
            AlgExpr::Matrices(_) | AlgExpr::Semidirect(_, Rep::Matrices, _) => 1,
            AlgExpr::Semidirect(b, ..) => uses(b),
            AlgExpr::Sum(v) => v.iter().map(uses).sum(),
            AlgExpr::Name(_) | AlgExpr::Family(..) => 0,
        }
    }
    match (uses(&d.expr), d.matrices.first()) {
        (0, Some(m)) => errs.push(SpecError::new(
            m.span,
            "matrices are given but nothing takes them; use `matrices` or `semidirect(G, matrices)`",
        )),
        (k, _) if k > 1 => errs.push(SpecError::new(
            item.name.span(),
            "`matrices` is used more than once in this item; declare each matrix algebra as an item of its own",
        )),
        _ => {}
    }
    if errs.len() > before {
        return None;
    }
    let b = build_block(&d.expr, d, known, errs)?;
    let basis: Vec<String> = match &d.basis {
        Some(list) => {
            let ids: Vec<&Ident> = list.names.iter().collect();
            check_unique(&ids, "basis", errs);
            if list.names.len() != b.algebra.dim() {
                errs.push(SpecError::new(
                    list.span,
                    format!(
                        "`basis` names {} elements but the algebra has dimension {} (its basis is {}); give one name per element",
                        list.names.len(),
                        b.algebra.dim(),
                        b.names.join(", ")
                    ),
                ));
            }
            names_of(&list.names)
        }
        None => {
            let mut dup: Vec<&String> = Vec::new();
            for (k, n) in b.names.iter().enumerate() {
                if b.names[..k].contains(n) && !dup.contains(&n) {
                    dup.push(n);
                }
            }
            if !dup.is_empty() {
                let dup: Vec<&str> = dup.iter().map(|s| s.as_str()).collect();
                errs.push(SpecError::new(
                    item.name.span(),
                    format!(
                        "the blocks of `{}` share the names {}; name all {} basis elements in braces, `{{ basis …; }}`",
                        item.name,
                        dup.join(", "),
                        b.algebra.dim()
                    ),
                ));
            }
            b.names.clone()
        }
    };
    let dual = dual_names(&basis, d.dual.as_ref(), errs);
    if let Some(dl) = &d.dual {
        let ids: Vec<&Ident> = dl.names.iter().collect();
        check_unique(&ids, "dual", errs);
    }
    if errs.len() > before {
        return None;
    }
    let algebra = match b.algebra.renamed(basis) {
        Ok(a) => a,
        Err(es) => {
            for e in es.errors() {
                errs.push(SpecError::new(
                    item.name.span(),
                    format!("in `{}`: {e}", item.name),
                ));
            }
            return None;
        }
    };
    Some(AlgebraModel {
        name: item.name.to_string(),
        docs: item.docs.clone(),
        algebra,
        dual,
        extension: None,
        matrices: b.matrices,
    })
}

fn resolve_extend(
    item: &Item,
    d: &ExtendDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<AlgebraModel> {
    let base_name = d.base.to_string();
    let Some(base) = known.iter().find(|a| a.name == base_name) else {
        let names: Vec<&str> = known.iter().map(|a| a.name.as_str()).collect();
        errs.push(SpecError::new(
            d.base.span(),
            if names.is_empty() {
                format!("`{base_name}` is not an algebra declared before this item; declare it first")
            } else {
                format!("`{base_name}` is not an algebra declared before this item; the algebras are {}", names.join(", "))
            },
        ));
        return None;
    };
    let Some(central) = &d.central else {
        errs.push(SpecError::new(
            item.name.span(),
            format!(
                "the extension `{}` has no `central` element; declare one like `central A;`",
                item.name
            ),
        ));
        return None;
    };
    let before = errs.len();
    let cnames = names_of(&central.names);
    let mut all: Vec<&Ident> = central.names.iter().collect();
    all.dedup();
    check_unique(&all, "central", errs);
    for c in &central.names {
        if base.algebra.index(&c.to_string()).is_some() {
            errs.push(SpecError::new(
                c.span(),
                format!("`{c}` is already a basis element of `{base_name}`; a central element needs a new name"),
            ));
        }
    }
    for c in &central.names {
        if base.dual.iter().any(|x| c == x) {
            errs.push(SpecError::new(
                c.span(),
                format!("`{c}` is a dual coordinate of `{base_name}`; the gradient components are named after the basis, so give the central element another name"),
            ));
        }
    }
    let cdual = dual_names(&cnames, d.dual.as_ref(), errs);
    if let Some(dl) = &d.dual {
        for n in &dl.names {
            if basis_names_of(base).iter().any(|b| n == b) || base.dual.iter().any(|x| n == x) {
                errs.push(SpecError::new(
                    n.span(),
                    format!("`{n}` is already a basis element or a dual coordinate of `{base_name}`; the dual of a central element needs a new name"),
                ));
            }
        }
    }
    for c in d.cocycles.iter().filter(|c| c.expr.is_some()) {
        errs.push(SpecError::new(
            c.rhs.span,
            format!(
                "this value is not a combination like `2*{}`; to give cocycle values with parameters (`c*{}`), declare them in `{}` with `param c;`",
                cnames[0], cnames[0], item.name
            ),
        ));
    }
    let basis = base.algebra.names().to_vec();
    // Cocycle values: a number (one central element) or a combination of central names.
    let m = cnames.len();
    let mut declared = Vec::new();
    for decl in &d.cocycles {
        let (a, b) = (decl.a.to_string(), decl.b.to_string());
        let ia = base.algebra.index(&a);
        let ib = base.algebra.index(&b);
        for (id, i) in [(&decl.a, ia), (&decl.b, ib)] {
            if i.is_none() {
                errs.push(SpecError::new(
                    id.span(),
                    format!(
                        "`{id}` is not a basis element of `{base_name}`; the basis is {}",
                        basis.join(", ")
                    ),
                ));
            }
        }
        let mut vals = vec![Rational::ZERO; m];
        let mut ok = true;
        for t in &decl.rhs.terms {
            match &t.name {
                None if m == 1 => vals[0] += &t.coef,
                None => {
                    ok = false;
                    errs.push(SpecError::new(
                        t.span,
                        format!("with several central elements, give the value as a combination of them, like `2*{}`", cnames[0]),
                    ));
                }
                Some(n) => match cnames.iter().position(|c| n == c) {
                    Some(r) => vals[r] += &t.coef,
                    None => {
                        ok = false;
                        errs.push(SpecError::new(
                            n.span(),
                            format!(
                                "`{n}` is not a central element; the central elements are {}",
                                cnames.join(", ")
                            ),
                        ));
                    }
                },
            }
        }
        let (Some(i), Some(j), true) = (ia, ib, ok) else {
            continue;
        };
        declared.push((i, j, vals, decl.span));
    }
    if errs.len() > before {
        return None;
    }
    // Antisymmetry, agreement of repeats and the cocycle condition are lie-core's checks; each
    // error comes back at the declaration it is about.
    let (forms, origins) = match lie_core::two_forms_at(&basis, &cnames, declared) {
        Ok(f) => f,
        Err(es) => {
            for e in es {
                errs.push(SpecError::new(
                    e.origin.unwrap_or_else(|| item.name.span()),
                    format!("in `{}`: {}", item.name, e.error),
                ));
            }
            return None;
        }
    };
    let mut cocycles = Vec::new();
    for (r, f) in forms.into_iter().enumerate() {
        match Cocycle::check_at(&base.algebra, f, &origins) {
            Ok(c) => cocycles.push(c),
            Err(es) => {
                for e in es {
                    errs.push(SpecError::new(
                        e.origin.unwrap_or_else(|| central.names[r].span()),
                        format!(
                            "in `{}`, for `{}`: {}; only a 2-cocycle extends to a Lie algebra",
                            item.name, cnames[r], e.error
                        ),
                    ));
                }
            }
        }
    }
    if errs.len() > before {
        return None;
    }
    let forms: Vec<TwoForm> = cocycles.iter().map(|c| c.form().clone()).collect();
    let refs: Vec<&str> = cnames.iter().map(String::as_str).collect();
    match base.algebra.central_extension(&refs, &forms) {
        Ok(ext) => {
            let mut dual = base.dual.clone();
            dual.extend(cdual);
            Some(AlgebraModel {
                name: item.name.to_string(),
                docs: item.docs.clone(),
                algebra: ext.algebra.clone(),
                dual,
                extension: Some(ExtensionModel {
                    base: base_name,
                    cocycles,
                    split: ext.is_split(),
                }),
                matrices: None,
            })
        }
        Err(es) => {
            for e in es {
                errs.push(SpecError::new(
                    item.name.span(),
                    format!("in `{}`: {e}", item.name),
                ));
            }
            None
        }
    }
}

/// `a / x`: `x` must be a non-zero number times a product of powers of variables that may stand
/// in a denominator (`divisible`: the parameters), so the quotient is exact and the coefficients
/// stay Laurent polynomials in the parameters.
fn divide(
    a: &Polynomial,
    x: &Polynomial,
    span: Span,
    divisible: &dyn Fn(usize) -> bool,
    errs: &mut Vec<SpecError>,
) -> Option<Polynomial> {
    let mut terms = x.terms();
    let (Some((m, c)), None) = (terms.next(), terms.next()) else {
        errs.push(SpecError::new(
            span,
            if x.is_zero() {
                "division by zero; divide by a non-zero number".to_string()
            } else {
                "a denominator must be a number times a product of parameters, like `M1^2/(2*I1)`; \
                 a sum there is not taken (declare it as one parameter, `J` for `I1 + I2`)"
                    .to_string()
            },
        ));
        return None;
    };
    if m.factors().iter().any(|(v, _)| !divisible(*v)) {
        errs.push(SpecError::new(
            span,
            "a coordinate may not stand in a denominator: a Hamiltonian is a polynomial in the \
             coordinates, with parameters (and only they) also in denominators, like `M1^2/I1`",
        ));
        return None;
    }
    let inv = c.recip().expect("a term's coefficient is non-zero");
    Some(a.scale(&inv).mul_monomial(&m.inverse()))
}

fn poly_of(
    e: &Expr,
    vars: &BTreeMap<String, usize>,
    divisible: &dyn Fn(usize) -> bool,
    listing: &str,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    Some(match e {
        Expr::Num(r, _) => Polynomial::constant(r.clone()),
        Expr::Var(id) => match vars.get(&id.to_string()) {
            Some(v) => Polynomial::var(*v),
            None => {
                errs.push(SpecError::new(
                    id.span(),
                    format!("`{id}` is not a coordinate of this system; a Hamiltonian is a polynomial in {listing} (a basis element is a velocity ∂H/∂μ, not a coordinate; any other name is a parameter)"),
                ));
                return None;
            }
        },
        Expr::Neg(a) => -poly_of(a, vars, divisible, listing, errs, work)?,
        Expr::Sum(first, rest) => {
            let mut acc = poly_of(first, vars, divisible, listing, errs, work);
            for (minus, e) in rest {
                let x = poly_of(e, vars, divisible, listing, errs, work);
                if let (Some(a), Some(x)) = (acc.as_mut(), x) {
                    let sign = if *minus {
                        -Rational::ONE
                    } else {
                        Rational::ONE
                    };
                    a.add_scaled(&sign, &x);
                } else {
                    acc = None;
                }
            }
            acc?
        }
        Expr::Product(first, rest) => {
            let mut acc = poly_of(first, vars, divisible, listing, errs, work);
            for (op, e) in rest {
                let x = poly_of(e, vars, divisible, listing, errs, work);
                let (Some(a), Some(x)) = (acc.as_ref(), x) else {
                    acc = None;
                    continue;
                };
                acc = match op {
                    MulOp::Mul => checked_product(a, &x, e.span(), errs, work),
                    MulOp::Div(span) => divide(a, &x, *span, divisible, errs),
                };
            }
            acc?
        }
        Expr::Pow(a, n, span) => {
            let x = poly_of(a, vars, divisible, listing, errs, work)?;
            let mut p = Polynomial::constant(Rational::ONE);
            for _ in 0..*n {
                p = checked_product(&p, &x, *span, errs, work)?;
            }
            p
        }
    })
}

/// The most terms an expanded Hamiltonian (or any product on the way to it) may have.
pub const MAX_TERMS: usize = 100_000;

/// The highest total degree a Hamiltonian may have.
pub const MAX_DEGREE: u32 = 256;

/// How much work expanding the Hamiltonians of one spec may take in all, counted in products of
/// two terms, each weighted by the cost of its coefficients: `(1 + w)²` for coefficients of `w`
/// 64-bit words together (1 for machine-word coefficients). Seconds of work, not hours.
pub const MAX_EXPANSION_WORK: u64 = 10_000_000;

/// The cost of multiplying `a` by `b` term by term, in the units of [`MAX_EXPANSION_WORK`].
fn product_cost(a: &Polynomial, b: &Polynomial) -> u64 {
    let words = |p: &Polynomial| p.terms().map(|(_, c)| c.words()).max().unwrap_or(0);
    let w = 1 + words(a) + words(b);
    (a.len() as u64)
        .saturating_mul(b.len() as u64)
        .saturating_mul(w.saturating_mul(w))
}

/// `a * b`, refused (with an error at `span`) when it would have a degree above [`MAX_DEGREE`],
/// take the spec's expansions past [`MAX_EXPANSION_WORK`], or have more than [`MAX_TERMS`]
/// terms. `work` counts the work so far; after any of these refusals, every later product of the
/// spec is refused without a second message.
fn checked_product(
    a: &Polynomial,
    b: &Polynomial,
    span: Span,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    if *work == u64::MAX {
        return None;
    }
    let degree = a.degree().unwrap_or(0) + b.degree().unwrap_or(0);
    if degree > MAX_DEGREE {
        errs.push(SpecError::new(
            span,
            format!(
                "this product has degree {degree}; a Hamiltonian may have degree at most {MAX_DEGREE}"
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    *work = work.saturating_add(product_cost(a, b));
    if *work > MAX_EXPANSION_WORK {
        errs.push(SpecError::new(
            span,
            format!(
                "expanding the Hamiltonians of this spec takes more work than the limit of \
                 {MAX_EXPANSION_WORK} products of terms (here {} terms times {}); \
                 write them expanded, or smaller",
                a.len(),
                b.len()
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    let p = a * b;
    if p.len() > MAX_TERMS {
        errs.push(SpecError::new(
            span,
            format!(
                "this product expands to {} terms; a Hamiltonian may have at most {MAX_TERMS}",
                p.len()
            ),
        ));
        *work = u64::MAX;
        return None;
    }
    Some(p)
}

fn resolve_system(
    item: &Item,
    d: &SystemDecl,
    model: &Model,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<SystemModel> {
    let on = d.on.to_string();
    let sign = d.bracket.map_or(Sign::Minus, |(s, _)| s);
    // The algebra or family the system lives on, its dual names and its Lie–Poisson tensor.
    let found = if let Some(a) = model.algebra(&on) {
        Some((
            PoissonTensor::lie_poisson(&a.algebra, sign, a.dual.clone()),
            a.dual.clone(),
            Some(&a.algebra),
        ))
    } else {
        model.family(&on).map(|f| {
            (
                PoissonTensor::lie_poisson_family(&f.family, sign, f.dual.clone()),
                f.dual.clone(),
                None,
            )
        })
    };
    let Some((base, dual, algebra)) = found else {
        let names: Vec<&str> = model
            .algebras
            .iter()
            .map(|a| a.name.as_str())
            .chain(model.families.iter().map(|a| a.name.as_str()))
            .collect();
        errs.push(SpecError::new(
            d.on.span(),
            if names.is_empty() {
                format!("`{on}` is not an algebra declared before this system; declare it first")
            } else {
                format!(
                    "`{on}` is not an algebra declared before this system; the algebras are {}",
                    names.join(", ")
                )
            },
        ));
        return None;
    };
    let base = base.expect("an algebra model has one dual name per basis element");
    let before = errs.len();
    let basis = base.basis().to_vec();
    let n = basis.len();
    // Parameters: the family's (they come first), those declared with `param`, then the names in
    // magnetic right-hand sides, in order of first appearance.
    let mut params: Vec<String> = base.coordinates().parameters.clone();
    if let Some(list) = &d.params {
        let ids: Vec<&Ident> = list.names.iter().collect();
        check_unique(&ids, "parameter", errs);
        for id in &list.names {
            let s = id.to_string();
            if basis.contains(&s) || dual.contains(&s) {
                errs.push(SpecError::new(
                    id.span(),
                    format!("`{s}` is a basis or coordinate name of `{on}`; a parameter needs a name of its own"),
                ));
            } else if !params.contains(&s) {
                params.push(s);
            }
        }
    }
    for decl in &d.magnetic {
        let mut names: Vec<&Ident> = decl
            .rhs
            .terms
            .iter()
            .filter_map(|t| t.name.as_ref())
            .collect();
        if let Some(e) = &decl.expr {
            expression_names(e, &mut names);
        }
        for id in names {
            {
                let s = id.to_string();
                if basis.contains(&s) || dual.contains(&s) {
                    errs.push(SpecError::new(
                        id.span(),
                        format!("`{s}` is a basis or coordinate name; a magnetic term's value is a number or a parameter like `Gamma`"),
                    ));
                } else if !params.contains(&s) {
                    params.push(s);
                }
            }
        }
    }
    // Then the names of a polynomial Hamiltonian that are neither coordinates nor basis elements
    // (a basis name there stays an error: the Hamiltonian is a function on g*), in order of first
    // appearance: a parameter may stand in the Hamiltonian alone (`1/2*a*m1^2`).
    if let Some(HamiltonianDecl::Polynomial(e)) = &d.hamiltonian {
        let mut names = Vec::new();
        expression_names(e, &mut names);
        for id in names {
            let s = id.to_string();
            if !basis.contains(&s) && !dual.contains(&s) && !params.contains(&s) {
                params.push(s);
            }
        }
    }
    let mut per_param = vec![TwoForm::zero(n); params.len()];
    let mut constant = TwoForm::zero(n);
    let mut monomials: BTreeMap<Monomial, TwoForm> = BTreeMap::new();
    let mut seen: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut origins = lie_core::PairOrigins::new();
    for (k, decl) in d.magnetic.iter().enumerate() {
        let ia = basis.iter().position(|b| decl.a == b);
        let ib = basis.iter().position(|b| decl.b == b);
        for (id, i) in [(&decl.a, ia), (&decl.b, ib)] {
            if i.is_none() {
                errs.push(SpecError::new(
                    id.span(),
                    format!(
                        "`{id}` is not a basis element of `{on}`; the basis is {}",
                        basis.join(", ")
                    ),
                ));
            }
        }
        let (Some(i), Some(j)) = (ia, ib) else {
            continue;
        };
        if i == j {
            errs.push(SpecError::new(
                decl.span,
                format!(
                    "({0}, {0}) must not be given: a magnetic term is antisymmetric",
                    basis[i]
                ),
            ));
            continue;
        }
        let key = (i.min(j), i.max(j));
        if seen.insert(key, k).is_some() {
            errs.push(SpecError::new(
                decl.span,
                format!(
                    "the magnetic term on ({}, {}) is given twice; give each pair once",
                    basis[key.0], basis[key.1]
                ),
            ));
            continue;
        }
        origins.insert(i, j, decl.span);
        if let Some(e) = &decl.expr {
            // A value with products or quotients of parameters (`rho*Gamma`, `Gamma/m`): each
            // term goes to the part of its monomial.
            let vars: BTreeMap<String, usize> = params
                .iter()
                .enumerate()
                .map(|(r, p)| (p.clone(), r))
                .collect();
            let listing = format!("the parameters {}", params.join(", "));
            let mut names = Vec::new();
            expression_names(e, &mut names);
            if names.iter().any(|id| !vars.contains_key(&id.to_string())) {
                // A basis or coordinate name, reported above.
                continue;
            }
            let Some(value) = poly_of(e, &vars, &|_| true, &listing, errs, work) else {
                continue;
            };
            for (m, c) in value.terms() {
                let target = match m.factors() {
                    [] => &mut constant,
                    [(r, 1)] => &mut per_param[*r],
                    _ => monomials
                        .entry(m.clone())
                        .or_insert_with(|| TwoForm::zero(n)),
                };
                let cur = target.get(i, j);
                target.set(i, j, &cur + c);
            }
            continue;
        }
        for t in &decl.rhs.terms {
            let target = match &t.name {
                None => &mut constant,
                Some(id) => match params.iter().position(|p| id == p) {
                    Some(r) => &mut per_param[r],
                    None => continue,
                },
            };
            let cur = target.get(i, j);
            target.set(i, j, &cur + &t.coef);
        }
    }
    let tensor = match base
        .with_magnetic(params.clone(), per_param, constant)
        .and_then(|t| t.with_magnetic_monomials(monomials.into_iter().collect()))
    {
        Ok(t) => t,
        Err(e) => {
            errs.push(SpecError::new(
                item.name.span(),
                format!("in `{}`: {e}", item.name),
            ));
            return None;
        }
    };
    let hamiltonian = match &d.hamiltonian {
        None | Some(HamiltonianDecl::Kinetic(_)) => Hamiltonian::Kinetic,
        Some(HamiltonianDecl::Polynomial(e)) => {
            let coords = tensor.coordinates();
            let mut vars = BTreeMap::new();
            for (i, name) in coords.dual.iter().enumerate() {
                vars.insert(name.clone(), coords.mu(i));
            }
            for (r, name) in coords.parameters.iter().enumerate() {
                vars.insert(name.clone(), coords.param(r));
            }
            let mut listing = coords.dual.join(", ");
            if !coords.parameters.is_empty() {
                listing.push_str(&format!(
                    " (and the parameters {})",
                    coords.parameters.join(", ")
                ));
            }
            let params = coords.param(0)..coords.param(coords.parameters.len());
            let divisible = |v: usize| params.contains(&v);
            match poly_of(e, &vars, &divisible, &listing, errs, work) {
                Some(p) => Hamiltonian::Polynomial(p),
                None => return None,
            }
        }
    };
    if errs.len() > before {
        return None;
    }
    // Poisson by construction: the Lie–Poisson tensor is Poisson because the algebra satisfies
    // Jacobi (checked when it was built), and the magnetic term B = Σ p_r C_r + C_0 keeps it so
    // exactly when every C_r and C_0 is a 2-cocycle (B is constant in μ, so [Λ, Λ] = 2 δB). The
    // failures are grouped by triple, with the residual as a combination of the parameters.
    let magnetic = tensor.magnetic();
    let mut residuals: BTreeMap<[usize; 3], Polynomial> = BTreeMap::new();
    let coords = tensor.coordinates();
    // Each part with its coefficient in the parameters (variable r is parameter r).
    let forms = magnetic.parts();
    for (coef_family, form) in forms {
        let coef = coef_family.map_vars(|v| coords.param(v));
        let Some(algebra) = algebra else {
            // On a family, identically in the parameters (the family's parameters are the
            // layout's first).
            let family = tensor.family().expect("a tensor on a family");
            for (t, res) in family.form_failures(form, &coef_family) {
                // Variable v of the family's polynomials is parameter v of the layout.
                let res = res.map_vars(|v| coords.param(v));
                let e = residuals.entry(t).or_insert_with(Polynomial::zero);
                *e = &*e + &res;
            }
            continue;
        };
        let Ok(fails) = lie_core::check_cocycle(algebra, form) else {
            continue;
        };
        for f in fails {
            if let lie_core::CocycleError::NotCocycle { triple, residual } = f {
                let idx = |x: &String| algebra.index(x).expect("a basis name");
                let t = [idx(&triple[0]), idx(&triple[1]), idx(&triple[2])];
                let term = coef.scale(&residual);
                let e = residuals.entry(t).or_insert_with(Polynomial::zero);
                *e = &*e + &term;
            }
        }
    }
    residuals.retain(|_, p| !p.is_zero());
    if !residuals.is_empty() {
        let names = coords.symbols();
        for (t, res) in &residuals {
            let span = origins
                .of_triple(*t)
                .or_else(|| d.magnetic.first().map(|m| m.span))
                .unwrap_or_else(|| item.name.span());
            let [a, b, c] = t.map(|i| basis[i].clone());
            errs.push(SpecError::new(
                span,
                format!(
                    "in `{}`: the magnetic term is not a 2-cocycle of `{on}`: B([{a}, {b}], {c}) + B([{b}, {c}], {a}) + B([{c}, {a}], {b}) = {} (it must be 0), so the bracket fails the Jacobi identity",
                    item.name,
                    res.display(&names)
                ),
            ));
        }
        return None;
    }
    Some(SystemModel {
        name: item.name.to_string(),
        docs: item.docs.clone(),
        on,
        tensor,
        hamiltonian,
    })
}

/// The variable names of an expression, in order of appearance (with repeats). The depth is
/// bounded by the parser's nesting limit.
fn expression_names<'a>(e: &'a Expr, out: &mut Vec<&'a Ident>) {
    match e {
        Expr::Num(..) => {}
        Expr::Var(id) => out.push(id),
        Expr::Neg(x) | Expr::Pow(x, ..) => expression_names(x, out),
        Expr::Sum(first, rest) => {
            expression_names(first, out);
            for (_, x) in rest {
                expression_names(x, out);
            }
        }
        Expr::Product(first, rest) => {
            expression_names(first, out);
            for (_, x) in rest {
                expression_names(x, out);
            }
        }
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
    match poly_of(&e.0, &vars, &|_| true, &names.join(", "), &mut errs, &mut 0) {
        Some(p) if errs.is_empty() => Ok(p),
        _ => Err(crate::LoadError::invalid(&errs)),
    }
}
