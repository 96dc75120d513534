//! Systems: a Poisson tensor (the algebra's, a magnetic term) and a Hamiltonian.

use super::*;

/// The Lie–Poisson tensor of the algebra or family a system lives on, its dual names, and the
/// algebra (none for a family); `None` (reported) when `on` names neither.
fn system_base<'m>(
    d: &SystemDecl,
    model: &'m Model,
    errs: &mut Vec<SpecError>,
) -> Option<(PoissonTensor, Vec<String>, Option<&'m Algebra>)> {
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
        let names: Vec<String> = model
            .algebras
            .iter()
            .map(|a| a.name.clone())
            .chain(model.families.iter().map(|a| a.name.clone()))
            .collect();
        Scope::algebras(&names, "system").find(&d.on, errs);
        return None;
    };
    let base = base.expect("an algebra model has one dual name per basis element");
    Some((base, dual, algebra))
}

/// The system's parameters: the family's (they come first), those declared with `param`, then
/// the names in magnetic right-hand sides, then those of a polynomial Hamiltonian, each in order
/// of first appearance.
fn system_parameters(
    d: &SystemDecl,
    on: &str,
    base: &PoissonTensor,
    basis: &[String],
    dual: &[String],
    errs: &mut Vec<SpecError>,
) -> Vec<String> {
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
    params
}

/// A magnetic term's parts: a form per parameter, a constant one, and one per other monomial in
/// the parameters, with the origins of the declared pairs.
struct MagneticParts {
    per_param: Vec<TwoForm>,
    constant: TwoForm,
    monomials: BTreeMap<Monomial, TwoForm>,
    origins: lie_core::PairOrigins<Span>,
}

/// The magnetic declarations of a system as forms, every mistake reported.
fn magnetic_parts(
    d: &SystemDecl,
    on: &str,
    basis: &[String],
    params: &[String],
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> MagneticParts {
    let n = basis.len();
    let scope = Scope::basis(basis, on);
    let mut per_param = vec![TwoForm::zero(n); params.len()];
    let mut constant = TwoForm::zero(n);
    let mut monomials: BTreeMap<Monomial, TwoForm> = BTreeMap::new();
    let mut seen: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut origins = lie_core::PairOrigins::new();
    for (k, decl) in d.magnetic.iter().enumerate() {
        let (ia, ib) = (scope.find(&decl.a, errs), scope.find(&decl.b, errs));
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
    MagneticParts {
        per_param,
        constant,
        monomials,
        origins,
    }
}

/// The Hamiltonian: kinetic, or a polynomial in the coordinates and the parameters; `None`
/// (reported) where it does not expand.
fn hamiltonian(
    d: &SystemDecl,
    tensor: &PoissonTensor,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<Hamiltonian> {
    Some(match &d.hamiltonian {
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
    })
}

/// Reports every triple where the magnetic term fails the cocycle condition; true when none
/// does.
fn magnetic_is_cocycle(
    item: &Item,
    d: &SystemDecl,
    on: &str,
    tensor: &PoissonTensor,
    algebra: Option<&Algebra>,
    origins: &lie_core::PairOrigins<Span>,
    errs: &mut Vec<SpecError>,
) -> bool {
    let basis = tensor.basis();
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
        return false;
    }
    true
}

pub(super) fn resolve_system(
    item: &Item,
    d: &SystemDecl,
    model: &Model,
    errs: &mut Vec<SpecError>,
    work: &mut u64,
) -> Option<SystemModel> {
    let on = d.on.to_string();
    let (base, dual, algebra) = system_base(d, model, errs)?;
    let before = errs.len();
    let basis = base.basis().to_vec();
    let params = system_parameters(d, &on, &base, &basis, &dual, errs);
    let parts = magnetic_parts(d, &on, &basis, &params, errs, work);
    let tensor = match base
        .with_magnetic(params.clone(), parts.per_param, parts.constant)
        .and_then(|t| t.with_magnetic_monomials(parts.monomials.into_iter().collect()))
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
    let hamiltonian = hamiltonian(d, &tensor, errs, work)?;
    if errs.len() > before {
        return None;
    }
    if !magnetic_is_cocycle(item, d, &on, &tensor, algebra, &parts.origins, errs) {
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
