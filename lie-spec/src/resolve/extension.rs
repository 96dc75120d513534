//! Central extensions by a cocycle with numbers for values.

use super::*;

/// The algebra an extension extends; `None` (reported) when it is not declared before.
pub(super) fn extension_base<'k>(
    d: &ExtendDecl,
    known: &'k [AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<&'k AlgebraModel> {
    let names: Vec<String> = known.iter().map(|a| a.name.clone()).collect();
    Scope::algebras(&names, "item")
        .find(&d.base, errs)
        .map(|i| &known[i])
}

/// An extension's `central` list; `None` (reported) without one.
pub(super) fn extension_central<'d>(
    item: &Item,
    d: &'d ExtendDecl,
    errs: &mut Vec<SpecError>,
) -> Option<&'d crate::ast::NameList> {
    if d.central.is_none() {
        errs.push(SpecError::new(
            item.name.span(),
            format!(
                "the extension `{}` has no `central` element; declare one like `central A;`",
                item.name
            ),
        ));
    }
    d.central.as_ref()
}

/// A declared cocycle value with numbers: the pair's indices, the value on each central element
/// and the declaration's span.
type NumericValue = (usize, usize, Vec<Rational>, Span);

/// The cocycle values of an extension with numbers for values: a number (one central element) or
/// a combination of central names; every mistake reported.
fn numeric_values(
    d: &ExtendDecl,
    base: &AlgebraModel,
    cnames: &[String],
    errs: &mut Vec<SpecError>,
) -> Vec<NumericValue> {
    let basis = Scope::basis(base.algebra.names(), d.base.as_str());
    let central = Scope::new(
        cnames,
        "a central element",
        format!("the central elements are {}", cnames.join(", ")),
    );
    let m = cnames.len();
    let mut declared = Vec::new();
    for decl in &d.cocycles {
        let (ia, ib) = (basis.find(&decl.a, errs), basis.find(&decl.b, errs));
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
                Some(n) => match central.find(n, errs) {
                    Some(r) => vals[r] += &t.coef,
                    None => ok = false,
                },
            }
        }
        let (Some(i), Some(j), true) = (ia, ib, ok) else {
            continue;
        };
        declared.push((i, j, vals, decl.span));
    }
    declared
}

/// The cocycles of the declared values: antisymmetry, agreement of repeats and the cocycle
/// condition are lie-core's checks; each error comes back at the declaration it is about.
fn checked_cocycles(
    item: &Item,
    base: &AlgebraModel,
    central: &crate::ast::NameList,
    cnames: &[String],
    declared: Vec<NumericValue>,
    errs: &mut Vec<SpecError>,
) -> Option<Vec<Cocycle>> {
    let basis = base.algebra.names().to_vec();
    let (forms, origins) = match lie_core::two_forms_at(&basis, cnames, declared) {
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
    Some(cocycles)
}

pub(super) fn resolve_extend(
    item: &Item,
    d: &ExtendDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<AlgebraModel> {
    let base_name = d.base.to_string();
    let base = extension_base(d, known, errs)?;
    let central = extension_central(item, d, errs)?;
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
    let declared = numeric_values(d, base, &cnames, errs);
    if errs.len() > before {
        return None;
    }
    let cocycles = checked_cocycles(item, base, central, &cnames, declared, errs)?;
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
