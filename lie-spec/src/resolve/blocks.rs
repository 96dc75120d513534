//! Algebras built from blocks: known families, direct sums, semidirect products by a
//! representation, the coadjoint representation.

use super::*;

pub(super) fn basis_names_of(a: &AlgebraModel) -> &[String] {
    a.algebra.names()
}

/// The algebra names a building-block expression refers to (bounded by the parser's nesting
/// limit).
pub(super) fn block_names<'a>(e: &'a AlgExpr, out: &mut Vec<&'a Ident>) {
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
pub(super) struct Block {
    algebra: Algebra,
    names: Vec<String>,
    matrices: Option<Vec<Matrix>>,
}

pub(super) fn internal(a: &Algebra, prefix: &str) -> Algebra {
    a.renamed((0..a.dim()).map(|i| format!("{prefix}{i}")))
        .expect("positional names are distinct identifiers")
}

/// The matrices of the `X = [[…]];` lines for the basis `names` (an element not given acts as
/// 0), all square of one size; `None` after reporting a mistake.
pub(super) fn rep_matrices(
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
    let scope = Scope::new(
        names,
        "a basis element of the algebra acting",
        format!("its basis is {}", names.join(", ")),
    );
    let before = errs.len();
    let mut out: Vec<Option<Matrix>> = vec![None; names.len()];
    for m in &d.matrices {
        let s = m.name.as_str();
        let Some(i) = scope.find(&m.name, errs) else {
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

/// A block named by an algebra declared before, or by a family without an argument.
fn named_block(id: &Ident, known: &[AlgebraModel], errs: &mut Vec<SpecError>) -> Option<Block> {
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
                    if names.is_empty() {
                        String::new()
                    } else {
                        format!(" ({})", names.join(", "))
                    },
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

/// The direct sum of blocks, their matrices block-diagonal where every block has them.
fn sum_block(
    parts: &[AlgExpr],
    d: &ComposeDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<Block> {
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
    let mats: Option<Vec<Vec<Matrix>>> = blocks.iter().map(|b| b.matrices.clone()).collect();
    Some(Block {
        algebra,
        names: blocks.iter().flat_map(|b| b.names.clone()).collect(),
        matrices: mats.map(|m| Matrix::block_diagonal(&m)),
    })
}

/// `semidirect(base, rep)`: the base acting on ℝᵐ by the representation's matrices.
fn semidirect_block(
    base: &AlgExpr,
    rep: &Rep,
    span: Span,
    d: &ComposeDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<Block> {
    let b = build_block(base, d, known, errs)?;
    let n = b.algebra.dim();
    let rho: Vec<Matrix> = match rep {
        Rep::Standard => match &b.matrices {
            Some(m) => m.clone(),
            None => {
                errs.push(SpecError::new(
                    span,
                    "this algebra has no standard representation (only families, `matrices` and their sums do); use `adjoint`, `coadjoint` or `matrices`",
                ));
                return None;
            }
        },
        Rep::Adjoint => (0..n).map(|i| b.algebra.ad_basis(i)).collect(),
        Rep::Coadjoint => (0..n).map(|i| b.algebra.coad_basis(i)).collect(),
        Rep::Matrices => rep_matrices(d, &b.names, span, errs)?,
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
                    // Named by the block's own names (the algebra's are positional).
                    AlgebraError::NotARepresentation { i, j, .. } => format!(
                        "the matrices are not a representation: ρ([{0}, {1}]) ≠ [ρ({0}), ρ({1})]",
                        b.names[*i], b.names[*j]
                    ),
                    other => other.to_string(),
                })
                .collect();
            errs.push(SpecError::new(span, shown.join("; ")));
            None
        }
    }
}

/// `matrices { X = …; }`: the algebra the matrices span.
fn matrices_block(d: &ComposeDecl, span: Span, errs: &mut Vec<SpecError>) -> Option<Block> {
    let names: Vec<String> = d.matrices.iter().map(|m| m.name.to_string()).collect();
    let mats = rep_matrices(d, &names, span, errs)?;
    match Algebra::from_matrices(names.clone(), &mats) {
        Ok(a) => Some(Block {
            algebra: internal(&a, "x"),
            names,
            matrices: Some(mats),
        }),
        Err(es) => {
            for e in es.errors() {
                errs.push(SpecError::new(span, format!("{e}")));
            }
            None
        }
    }
}

/// The block an algebra expression builds; `None` after reporting every mistake.
pub(super) fn build_block(
    e: &AlgExpr,
    d: &ComposeDecl,
    known: &[AlgebraModel],
    errs: &mut Vec<SpecError>,
) -> Option<Block> {
    match e {
        AlgExpr::Name(id) => named_block(id, known, errs),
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
        AlgExpr::Sum(parts) => sum_block(parts, d, known, errs),
        AlgExpr::Semidirect(base, rep, span) => semidirect_block(base, rep, *span, d, known, errs),
        AlgExpr::Matrices(span) => matrices_block(d, *span, errs),
    }
}

pub(super) fn build_family(f: Family) -> Block {
    let a = f.algebra();
    Block {
        algebra: internal(&a, "x"),
        names: a.names().to_vec(),
        matrices: f.matrices(),
    }
}

pub(super) fn resolve_compose(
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
