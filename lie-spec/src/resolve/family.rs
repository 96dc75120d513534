//! Families: algebras whose brackets, or whose extension's cocycle, take parameters.

use super::*;

/// The variables of a family's expressions: `first` (the basis, or the central elements)
/// numbered from 0, then the parameters (a parameter named like one of `first` keeps the first's
/// number: that clash is reported where the names are checked), with their listing for messages
/// ("{first_is} …; the parameters are …").
fn numbered(
    first: &[String],
    first_is: &str,
    params: &[String],
) -> (BTreeMap<String, usize>, String) {
    let mut vars = BTreeMap::new();
    for (i, b) in first.iter().enumerate() {
        vars.insert(b.clone(), i);
    }
    for (r, p) in params.iter().enumerate() {
        vars.entry(p.clone()).or_insert(first.len() + r);
    }
    let listing = format!(
        "{first_is} {}; the parameters are {}",
        first.join(", "),
        params.join(", ")
    );
    (vars, listing)
}

/// An algebra with `param`: its brackets are polynomials in the basis and the parameters, each
/// term a basis element times a coefficient in the parameters (Laurent: parameters may stand in
/// denominators).
pub(super) fn resolve_family(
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
    let (vars, listing) = numbered(&basis, "the basis is", &params);
    let mut brackets: Vec<(usize, usize, ParametricVec, usize)> = Vec::new();
    let scope = Scope::basis(&basis, item.name.as_str());
    for (k, decl) in d.brackets.iter().enumerate() {
        let mut ok = true;
        let (i, j) = (scope.find(&decl.a, errs), scope.find(&decl.b, errs));
        ok &= i.is_some() && j.is_some();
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
pub(super) fn linear_terms(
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
/// One declared cocycle value of a family extension as a polynomial in the central elements
/// (variables `0..m`) and the parameters, a value in the parameters alone multiplying the only
/// central element; `None` (reported) where it does not expand.
#[allow(clippy::too_many_arguments)]
fn cocycle_value(
    item: &Item,
    decl: &PairDecl,
    vars: &BTreeMap<String, usize>,
    m: usize,
    cnames: &[String],
    listing: &str,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Polynomial> {
    let value = match &decl.expr {
        Some(e) => {
            let what = format!("a central element nor a parameter of `{}`", item.name);
            expand_known(e, vars, m, &what, listing, errs, work)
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
    // With one central element, a value in the parameters alone multiplies it.
    let value = value?;
    Some(
        if m == 1 && value.terms().any(|(mono, _)| mono.exponent(0) == 0) {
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
        },
    )
}

/// The brackets of a family extension: the base's, then each cocycle value on the central
/// elements (indices `n..n + m`); the origin is the declaration (a base bracket has none).
#[allow(clippy::type_complexity)]
fn extension_brackets(
    base: &Algebra,
    values: &BTreeMap<(usize, usize), (ParametricVec, usize)>,
) -> Vec<(usize, usize, ParametricVec, Option<usize>)> {
    let n = base.names().len();
    let mut brackets: Vec<(usize, usize, ParametricVec, Option<usize>)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let mut v: ParametricVec = base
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
    brackets
}

pub(super) fn resolve_family_extend(
    item: &Item,
    d: &ExtendDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<FamilyModel> {
    let base_name = d.base.to_string();
    let base = super::extension::extension_base(d, known, errs)?;
    let central = super::extension::extension_central(item, d, errs)?;
    let before = errs.len();
    let basis = base.algebra.names().to_vec();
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
    let (vars, listing) = numbered(&cnames, "the central elements are", &params);
    let shown: Vec<String> = cnames.iter().chain(&params).cloned().collect();
    let mut values: BTreeMap<(usize, usize), (ParametricVec, usize)> = BTreeMap::new();
    let scope = Scope::basis(&basis, &base_name);
    for (k, decl) in d.cocycles.iter().enumerate() {
        let (ia, ib) = (scope.find(&decl.a, errs), scope.find(&decl.b, errs));
        let Some(value) = cocycle_value(item, decl, &vars, m, &cnames, &listing, errs, work) else {
            continue;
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
    let brackets = extension_brackets(&base.algebra, &values);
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
