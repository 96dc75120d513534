//! The grammar of items: attributes, visibility, and one function per kind of item.

use super::*;

/// The outer attributes before an item: the text of each doc comment (`#[doc = "…"]`), or the
/// error at any other attribute.
pub(super) fn parse_docs(input: &mut Cursor) -> Result<Vec<String>> {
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
pub(super) fn parse_vis(input: &mut Cursor) -> Result<Visibility> {
    if !input.peek_keyword("pub") {
        return Ok(Visibility::Inherited);
    }
    let span = input.keyword("pub")?;
    let restricted = input.peek_group(Delim::Paren) && {
        let mut ahead = *input;
        let (inner, _) = ahead.group(Delim::Paren)?;
        ["crate", "self", "super", "in"]
            .iter()
            .any(|k| inner.peek_keyword(k))
    };
    if !restricted {
        return Ok(Visibility::Public(span));
    }
    let (mut inner, _) = input.group(Delim::Paren)?;
    let expected = "expected `crate`, `self`, `super` or `in` and a path, as in `pub(crate)` or `pub(in crate::a)`";
    let first = inner.name()?;
    let mut path = vec![first.as_str().to_string()];
    if first.as_str() == "in" {
        loop {
            path.push(inner.name()?.as_str().to_string());
            if inner.is_empty() {
                break;
            }
            if !(inner.peek_punct(':') && inner.peek2_punct(':')) {
                return Err(inner.error(expected));
            }
            inner.punct(':')?;
            inner.punct(':')?;
        }
    } else if !inner.is_empty() {
        return Err(inner.error(expected));
    }
    Ok(Visibility::Restricted(span, path))
}

/// After `algebra NAME =`, the building blocks: an algebra expression, then `;` or a block of
/// `basis`, `dual` and matrices.
fn parse_compose(input: &mut Cursor) -> Result<ComposeDecl> {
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
                return Err(
                    content.error("expected `basis …;`, `dual …;` or a matrix `X = [[…], …];`")
                );
            }
        }
    } else {
        return Err(input.error("expected `;` or `{ basis …; dual …; }` after the building blocks"));
    }
    Ok(d)
}

/// After `algebra NAME = extend`, the base's name and the extension's block.
fn parse_extend(input: &mut Cursor) -> Result<ExtendDecl> {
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
    Ok(d)
}

/// After `algebra NAME`, the block of an algebra declared bracket by bracket.
fn parse_algebra(input: &mut Cursor) -> Result<AlgebraDecl> {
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
    Ok(d)
}

/// After `system NAME on ALGEBRA`, the system's block.
fn parse_system(input: &mut Cursor, on: Ident) -> Result<SystemDecl> {
    let (mut content, _) = input.group(Delim::Brace)?;
    let mut d = SystemDecl {
        on,
        bracket: None,
        magnetic: Vec::new(),
        hamiltonian: None,
        params: None,
    };
    while !content.is_empty() {
        system_entry(&mut content, &mut d)?;
    }
    Ok(d)
}

/// One entry of a system's block: `bracket`, `magnetic`, `param` or `hamiltonian`.
fn system_entry(content: &mut Cursor, d: &mut SystemDecl) -> Result<()> {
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
        end(content)?;
        d.bracket = Some((sign, span));
    } else if content.peek_keyword("magnetic") {
        content.keyword("magnetic")?;
        d.magnetic.push(pair(content, false, true)?);
    } else if content.peek_keyword("param") && !content.peek2_punct('=') {
        content.keyword("param")?;
        name_list(content, span, &mut d.params, "param")?;
    } else if content.peek_keyword("hamiltonian") {
        content.keyword("hamiltonian")?;
        if d.hamiltonian.is_some() {
            return Err(err(span, "`hamiltonian` is given twice; give it once"));
        }
        let h = if content.peek_keyword("kinetic") && content.peek2_punct(';') {
            let k = content.keyword("kinetic")?;
            HamiltonianDecl::Kinetic(k)
        } else {
            HamiltonianDecl::Polynomial(parse_expr(content, 0)?)
        };
        end(content)?;
        d.hamiltonian = Some(h);
    } else {
        return Err(content.error(
            "expected `bracket`, `param …;`, `magnetic (a, b) = …;` or `hamiltonian` in a system",
        ));
    }
    Ok(())
}

impl Item {
    fn parse(input: &mut Cursor) -> Result<Item> {
        let docs = parse_docs(input)?;
        let vis = parse_vis(input)?;
        let item = |name, kind| Item {
            docs,
            vis,
            name,
            kind,
        };
        if input.peek_keyword("algebra") {
            input.keyword("algebra")?;
            let name = parse_name(input)?;
            if !input.peek_punct('=') {
                return Ok(item(name, ItemKind::Algebra(parse_algebra(input)?)));
            }
            input.punct('=')?;
            if !input.peek_keyword("extend") {
                return Ok(item(name, ItemKind::Compose(parse_compose(input)?)));
            }
            input.keyword("extend")?;
            return Ok(item(name, ItemKind::Extend(parse_extend(input)?)));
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
            return Ok(item(name, ItemKind::System(parse_system(input, on)?)));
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
