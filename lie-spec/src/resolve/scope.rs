//! Names: the basis and dual lists of a declaration, checked for repeats, and the pairs of a
//! bracket or cocycle declaration resolved to indices.

use super::*;

pub(super) fn names_of(v: &[Ident]) -> Vec<String> {
    v.iter().map(|i| i.to_string()).collect()
}

pub(super) fn check_unique(ids: &[&Ident], what: &str, errs: &mut Vec<SpecError>) {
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

pub(super) fn dual_names(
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

/// The names of one kind a declaration may use, and the one lookup of every name: its index,
/// or the error "`x` is not {what}; {listing}" at the name. The names are hashed (E8 has 7 757
/// brackets to resolve); a repeated name finds its first place, as a scan would.
pub(super) struct Scope<'a> {
    names: &'a [String],
    index: crate::token::NameMap<'a, usize>,
    what: String,
    listing: String,
}

impl<'a> Scope<'a> {
    /// A scope of `names`, each "`x` is not {what}; {listing}" when missing.
    pub(super) fn new(
        names: &'a [String],
        what: impl Into<String>,
        listing: impl Into<String>,
    ) -> Self {
        let mut index = crate::token::NameMap::default();
        for (i, n) in names.iter().enumerate() {
            index.entry(n.as_str()).or_insert(i);
        }
        Scope {
            names,
            index,
            what: what.into(),
            listing: listing.into(),
        }
    }

    /// The basis of the algebra `of`.
    pub(super) fn basis(names: &'a [String], of: &str) -> Self {
        Scope::new(
            names,
            format!("a basis element of `{of}`"),
            format!("the basis is {}", names.join(", ")),
        )
    }

    /// The algebras declared before this `item` (an item, a system).
    pub(super) fn algebras(names: &'a [String], item: &str) -> Self {
        Scope::new(
            names,
            format!("an algebra declared before this {item}"),
            if names.is_empty() {
                "declare it first".to_string()
            } else {
                format!("the algebras are {}", names.join(", "))
            },
        )
    }

    /// The names.
    pub(super) fn names(&self) -> &'a [String] {
        self.names
    }

    /// The index of `name`, if it is in scope.
    pub(super) fn index(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }

    /// The index of `id`, or `None` with the error at its span.
    pub(super) fn find(&self, id: &Ident, errs: &mut Vec<SpecError>) -> Option<usize> {
        let i = self.index(id.as_str());
        if i.is_none() {
            errs.push(SpecError::new(
                id.span(),
                format!("`{id}` is not {}; {}", self.what, self.listing),
            ));
        }
        i
    }
}

/// A resolved pair declaration: the two indices, the right-hand side, and the declaration's index.
pub(super) type ResolvedPair = (usize, usize, SparseVec, usize);

/// The declared brackets as vectors, one by one as they are read (a large algebra's are not
/// held twice): each declaration with its names resolved, or its errors pushed to `errs`, with
/// `tags` given the index of the declaration each error is about.
pub(super) fn resolve_pairs_to_vectors<'a>(
    decls: &'a [PairDecl],
    basis: &'a Scope<'a>,
    rhs: &'a Scope<'a>,
    errs: &'a mut Vec<SpecError>,
    tags: &'a mut Vec<usize>,
) -> impl Iterator<Item = ResolvedPair> + 'a {
    let base = errs.len();
    let rhs_names = rhs.names();
    decls.iter().enumerate().filter_map(move |(k, d)| {
        let (i, j) = (basis.find(&d.a, errs), basis.find(&d.b, errs));
        let mut ok = i.is_some() && j.is_some();
        let mut terms = Vec::with_capacity(d.rhs.terms.len());
        for t in &d.rhs.terms {
            match &t.name {
                Some(n) => match rhs.find(n, errs) {
                    Some(p) => terms.push((p, t.coef.clone())),
                    None => ok = false,
                },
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
pub(super) fn basis_and_dual(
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
