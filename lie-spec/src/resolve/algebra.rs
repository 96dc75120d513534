//! An algebra declared bracket by bracket.

use super::*;

pub(super) fn resolve_algebra(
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
    let scope = Scope::basis(&basis, item.name.as_str());
    let brackets = resolve_pairs_to_vectors(&d.brackets, &scope, &scope, errs, &mut tags);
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
