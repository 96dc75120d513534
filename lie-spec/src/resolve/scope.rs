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

/// A resolved pair declaration: the two indices, the right-hand side, and the declaration's index.
pub(super) type ResolvedPair = (usize, usize, SparseVec, usize);

/// The declared brackets as vectors, one by one as they are read (a large algebra's are not
/// held twice): each declaration with its names resolved, or its errors pushed to `errs`, with
/// `tags` given the index of the declaration each error is about.
pub(super) fn resolve_pairs_to_vectors<'a>(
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
