//! The expansion of a spec: checked items become types with exact data and straight-line numeric
//! code. Returns a `proc_macro2::TokenStream`, so it can be tested without a compiler.

use lie_core::{Equations, Hamiltonian, Polynomial, Rational};
use lie_spec::ast::{ItemKind, Spec, Visibility};
use lie_spec::{AlgebraModel, FamilyModel, Model, SystemModel};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// Expands the input of the facade's `spec!`, which is `$crate; <spec>`: generated code names every
/// path through the `$crate` it is handed, so it finds the facade under whatever name the user's
/// Cargo.toml gives it.
pub fn expand_with_crate(input: TokenStream) -> TokenStream {
    let mut tokens = input.into_iter();
    let mut krate = TokenStream::new();
    for t in tokens.by_ref() {
        match &t {
            proc_macro2::TokenTree::Punct(p) if p.as_char() == ';' => {
                return expand(krate, tokens.collect());
            }
            _ => krate.extend([t]),
        }
    }
    quote! {
        ::core::compile_error!("`spec_impl!` takes `$crate; <spec>`; use the facade's `spec!` macro");
    }
}

/// Expands macro input: parse, check with lie-core, generate. Errors become `compile_error!`s at
/// the offending tokens, followed by a stub item per declared name so that no cascade follows.
/// Generated paths start with `krate` (the facade).
pub fn expand(krate: TokenStream, input: TokenStream) -> TokenStream {
    let spec: Spec = match lie_spec::parse_tokens(input) {
        Ok(s) => s,
        Err(e) => return syn::Error::new(e.span.unwrap(), e.message).to_compile_error(),
    };
    match lie_spec::resolve(&spec) {
        Ok(model) => generate(&krate, &spec, &model),
        Err(errs) => with_stubs(
            &spec,
            errs.into_iter()
                .map(|e| syn::Error::new(e.span.unwrap(), e.message)),
        ),
    }
}

/// The most terms the straight-line code of one system may have (its `rhs`, `jacobian` and
/// `gradient`); so(12) with a kinetic Hamiltonian would have 94 116, which took the compiler past
/// 8 GB of memory.
const MAX_GENERATED_TERMS: usize = 50_000;

/// The number of terms the straight-line code of a system has: the right-hand side, its Jacobian
/// (through `g = M⁻¹ μ`, a sum over `j` for every entry, in the kinetic case) and the gradient.
fn generated_terms(s: &SystemModel) -> usize {
    let eq = s.equations();
    let c = s.tensor.coordinates();
    let n = c.dual.len();
    let kinetic = matches!(s.hamiltonian, Hamiltonian::Kinetic);
    let mut total = if kinetic { n * n } else { 0 };
    for i in 0..n {
        let f = eq.rhs(i);
        total += f.terms().count();
        for k in 0..n {
            total += f.derivative(c.mu(k)).terms().count();
        }
        if kinetic {
            for j in 0..n {
                total += n * f.derivative(c.grad(j)).terms().count();
            }
        }
    }
    total
}

/// The errors as `compile_error!`s, then a stub item per declared name so that no cascade follows.
fn with_stubs(spec: &Spec, errs: impl IntoIterator<Item = syn::Error>) -> TokenStream {
    let mut out = TokenStream::new();
    for e in errs {
        out.extend(e.to_compile_error());
    }
    for item in &spec.items {
        let (name, vis) = (item.name.to_proc(), visibility(&item.vis));
        let text = name.to_string();
        if KEYWORDS.contains(&text.as_str()) || NOT_RAW.contains(&text.as_str()) {
            // No stub can carry this name; the error above says so.
            continue;
        }
        out.extend(quote! {
            #[allow(dead_code, non_camel_case_types)]
            #vis struct #name;
        });
    }
    out
}

/// Rust's keywords: a parameter so named becomes a raw identifier (`r#type`).
const KEYWORDS: &[&str] = &[
    "abstract", "as", "async", "await", "become", "box", "break", "const", "continue", "do", "dyn",
    "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if", "impl", "in", "let",
    "loop", "macro", "match", "mod", "move", "mut", "override", "priv", "pub", "ref", "return",
    "static", "struct", "trait", "true", "try", "type", "typeof", "unsafe", "unsized", "use",
    "virtual", "where", "while", "yield",
];

/// The keywords that cannot be raw identifiers.
const NOT_RAW: &[&str] = &["self", "Self", "super", "crate", "_"];

/// The identifier of a parameter's field and argument.
fn param_ident(name: &str) -> proc_macro2::Ident {
    if KEYWORDS.contains(&name) {
        proc_macro2::Ident::new_raw(name, proc_macro2::Span::call_site())
    } else {
        format_ident!("{}", name)
    }
}

/// The span of the first mention of parameter `name` in a system's declaration.
fn param_span(item: &lie_spec::ast::Item, name: &str) -> proc_macro2::Span {
    if let ItemKind::System(d) = &item.kind {
        for m in &d.magnetic {
            for t in &m.rhs.terms {
                if let Some(id) = t.name.as_ref().filter(|id| *id == name) {
                    return id.span().unwrap();
                }
            }
        }
    }
    item.name.span().unwrap()
}

/// What generated code cannot express, as errors at the tokens they are about: coefficients past
/// the range of f64 (the numeric code computes in it) and parameter names Rust cannot take.
fn numeric_errors(spec: &Spec, model: &Model) -> Vec<syn::Error> {
    let mut errs = Vec::new();
    for item in &spec.items {
        let name = item.name.to_string();
        if KEYWORDS.contains(&name.as_str()) || NOT_RAW.contains(&name.as_str()) {
            errs.push(syn::Error::new(
                item.name.span().unwrap(),
                format!("`{name}` is a Rust keyword, and the item becomes a type of that name; rename it"),
            ));
            continue;
        }
        if let Some(f) = model.family(&name) {
            let fam = &f.family;
            let big = (0..fam.dim()).any(|i| {
                (0..fam.dim()).any(|j| fam.bracket_basis(i, j).iter().any(|(_, c)| !c.fits_f64()))
            });
            if big {
                errs.push(syn::Error::new(
                    item.name.span().unwrap(),
                    format!("`{name}` has a structure constant beyond the range of f64 (about 1.8e308), which its generated code computes in; scale the basis"),
                ));
            }
            continue;
        }
        match &item.kind {
            ItemKind::System(_) => {
                let Some(s) = model.systems.iter().find(|s| s.name == name) else {
                    continue;
                };
                for p in &s.tensor.coordinates().parameters {
                    let why = if NOT_RAW.contains(&p.as_str()) {
                        Some(format!(
                            "`{p}` cannot name a field in Rust; rename the parameter"
                        ))
                    } else if p == "mass" && matches!(s.hamiltonian, Hamiltonian::Kinetic) {
                        Some("`mass` is the mass-matrix argument of the generated `new` of a kinetic system; rename the parameter (say `m`)".to_string())
                    } else {
                        None
                    };
                    if let Some(why) = why {
                        errs.push(syn::Error::new(param_span(item, p), why));
                    }
                }
                let size = generated_terms(s);
                if size > MAX_GENERATED_TERMS {
                    errs.push(syn::Error::new(
                        item.name.span().unwrap(),
                        format!(
                            "the straight-line code of `{name}` (dimension {}) would have {size} terms; the macro generates at most {MAX_GENERATED_TERMS}. For a system this large, compile its equations at run time with `lie::field::CompiledField`",
                            s.tensor.dim()
                        ),
                    ));
                    continue;
                }
                if !s.fits_f64() {
                    errs.push(syn::Error::new(
                        item.name.span().unwrap(),
                        format!("`{name}` has a coefficient beyond the range of f64 (about 1.8e308), which its generated code computes in; scale the system"),
                    ));
                }
            }
            _ => {
                let Some(a) = model.algebra(&name) else {
                    continue;
                };
                let big = a
                    .algebra
                    .nonzero_brackets()
                    .any(|(_, _, v)| v.iter().any(|(_, c)| !c.to_f64().is_finite()));
                if big {
                    errs.push(syn::Error::new(
                        item.name.span().unwrap(),
                        format!("`{name}` has a structure constant beyond the range of f64 (about 1.8e308), which its generated bracket computes in; scale the basis"),
                    ));
                }
            }
        }
    }
    errs
}

fn generate(krate: &TokenStream, spec: &Spec, model: &Model) -> TokenStream {
    let errs = numeric_errors(spec, model);
    if !errs.is_empty() {
        return with_stubs(spec, errs);
    }
    let mut out = TokenStream::new();
    for item in &spec.items {
        let name = item.name.to_string();
        match &item.kind {
            ItemKind::Algebra(_) | ItemKind::Extend(_) | ItemKind::Compose(_) => {
                match model.family(&name) {
                    Some(f) => out.extend(family_item(krate, item, f)),
                    None => {
                        let a = model.algebra(&name).expect("resolved");
                        out.extend(algebra_item(krate, item, a));
                    }
                }
            }
            ItemKind::System(_) => {
                let s = model
                    .systems
                    .iter()
                    .find(|s| s.name == name)
                    .expect("resolved");
                out.extend(system_item(krate, item, s));
            }
        }
    }
    out
}

fn f64_lit(c: &Rational) -> TokenStream {
    let v = c.to_f64();
    let lit = Literal::f64_unsuffixed(v);
    quote!(#lit)
}

fn str_lit(s: &str) -> Literal {
    Literal::string(s)
}

/// The tokens of an item's visibility, spanned at its `pub`.
fn visibility(vis: &Visibility) -> TokenStream {
    let (span, path) = match vis {
        Visibility::Inherited => return TokenStream::new(),
        Visibility::Public(span) => (span.unwrap(), None),
        Visibility::Restricted(span, path) => (span.unwrap(), Some(path)),
    };
    let public = proc_macro2::Ident::new("pub", span);
    let Some(path) = path else {
        return quote! { #public };
    };
    let mut inner = TokenStream::new();
    for (k, word) in path.iter().enumerate() {
        if k > 1 {
            inner.extend(quote! { :: });
        }
        inner.extend(std::iter::once(proc_macro2::TokenTree::Ident(
            proc_macro2::Ident::new(word, span),
        )));
    }
    quote! { #public(#inner) }
}

fn docs(item: &lie_spec::ast::Item) -> TokenStream {
    let d = item.docs.iter().map(|s| str_lit(s));
    quote!(#(#[doc = #d])*)
}

/// A sum of signed terms, each a coefficient times factors, as an f64 expression.
fn sum_expr(terms: Vec<(Rational, Vec<TokenStream>)>) -> TokenStream {
    let mut out = TokenStream::new();
    let mut first = true;
    for (c, factors) in terms {
        if c.is_zero() {
            continue;
        }
        let neg = c.is_negative();
        let a = c.abs();
        let mut prod: Vec<TokenStream> = Vec::new();
        if !a.is_one() || factors.is_empty() {
            prod.push(f64_lit(&a));
        }
        prod.extend(factors);
        let mut joined = TokenStream::new();
        for (k, f) in prod.into_iter().enumerate() {
            if k > 0 {
                joined.extend(quote!(*));
            }
            joined.extend(f);
        }
        let prod = joined;
        match (first, neg) {
            (true, true) => out.extend(quote!(-#prod)),
            (true, false) => out.extend(prod),
            (false, true) => out.extend(quote!(- #prod)),
            (false, false) => out.extend(quote!(+ #prod)),
        }
        first = false;
    }
    if first {
        quote!(0.0)
    } else {
        out
    }
}

/// A polynomial as an f64 expression; `var(i)` gives the tokens of variable `i`.
fn poly_expr(p: &Polynomial, var: &dyn Fn(usize) -> TokenStream) -> TokenStream {
    let terms = p
        .terms()
        .map(|(m, c)| {
            let mut f = Vec::new();
            for (v, e) in m.factors() {
                let x = var(*v);
                match e {
                    1 => f.push(x),
                    2 => {
                        f.push(x.clone());
                        f.push(x);
                    }
                    e => {
                        let e = *e;
                        f.push(quote!((#x).powi(#e)));
                    }
                }
            }
            (c.clone(), f)
        })
        .collect();
    sum_expr(terms)
}

/// An algebra with parameters in its brackets: a unit struct with its names and its exact
/// family (the numeric code lives in the systems on it, whose parameters include the family's).
fn family_item(krate: &TokenStream, item: &lie_spec::ast::Item, f: &FamilyModel) -> TokenStream {
    let vis = visibility(&item.vis);
    let name = item.name.to_proc();
    let doc = docs(item);
    let fam = &f.family;
    let n = fam.dim();
    let r = fam.parameters().len();
    let names = fam.names().iter().map(|s| str_lit(s));
    let dual = f.dual.iter().map(|s| str_lit(s));
    let params = fam.parameters().iter().map(|s| str_lit(s));
    let mut consts = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for (k, c) in fam.bracket_basis(i, j) {
                let terms = c.terms().map(|(m, x)| {
                    let pairs = m.factors().iter().map(|(v, e)| quote!((#v, #e)));
                    let x = str_lit(&x.to_string());
                    quote!((&[#(#pairs),*], #x))
                });
                consts.push(quote!((#i, #j, #k, &[#(#terms),*])));
            }
        }
    }
    let text = lie_spec::print_family(&f.name, fam, &f.dual, &[]);
    let spec_doc = str_lit(&format!("```text\n{text}```"));
    quote! {
        #doc
        ///
        /// Declared with `lie::spec!`; checked at compile time, the Jacobi identity identically in
        /// the parameters. As spec text:
        ///
        #[doc = #spec_doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;

        #[allow(dead_code, clippy::all)]
        impl #name {
            /// The dimension.
            pub const DIM: usize = #n;
            /// The basis names.
            pub const NAMES: [&'static str; #n] = [#(#names),*];
            /// The dual coordinate names.
            pub const DUAL: [&'static str; #n] = [#(#dual),*];
            /// The parameters of the brackets.
            pub const PARAMETERS: [&'static str; #r] = [#(#params),*];

            /// The exact family, equal to the one the `lie` command builds from the same text.
            pub fn family() -> #krate::__private::lie_core::ParametricAlgebra {
                #krate::__private::lie_core::family_from_constants(
                    &Self::NAMES,
                    &Self::PARAMETERS,
                    &[#(#consts),*],
                )
            }
        }
    }
}

fn algebra_item(krate: &TokenStream, item: &lie_spec::ast::Item, a: &AlgebraModel) -> TokenStream {
    let vis = visibility(&item.vis);
    let name = item.name.to_proc();
    let doc = docs(item);
    let alg = &a.algebra;
    let n = alg.dim();
    let names = alg.names().iter().map(|s| str_lit(s));
    let names2 = names.clone();
    let dual = a.dual.iter().map(|s| str_lit(s));
    let dual2 = dual.clone();
    let mut consts = Vec::new();
    for (i, j, v) in alg.nonzero_brackets() {
        for (k, c) in v {
            let c = str_lit(&c.to_string());
            consts.push(quote!((#i, #j, #k, #c)));
        }
    }
    // [x, y]_k = Σ_{i<j} c_ij^k (x_i y_j − x_j y_i)
    let mut comps = Vec::new();
    for k in 0..n {
        let mut terms = Vec::new();
        for (i, j, v) in alg.nonzero_brackets() {
            for (kk, c) in v {
                if *kk == k {
                    terms.push((c.clone(), vec![quote!((x[#i] * y[#j] - x[#j] * y[#i]))]));
                }
            }
        }
        comps.push(sum_expr(terms));
    }
    let comps2 = comps.clone();
    let text = lie_spec::print_algebra(&a.name, alg, &a.dual, &[]);
    let spec_doc = str_lit(&format!("```text\n{text}```"));
    quote! {
        #doc
        ///
        /// Declared with `lie::spec!`; checked at compile time. As spec text:
        ///
        #[doc = #spec_doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #name;

        #[allow(dead_code, clippy::all)]
        impl #name {
            /// The dimension.
            pub const DIM: usize = #n;
            /// The basis names.
            pub const NAMES: [&'static str; #n] = [#(#names),*];
            /// The dual coordinate names.
            pub const DUAL: [&'static str; #n] = [#(#dual),*];

            /// The runtime algebra, equal to the one the `lie` command builds from the same text.
            pub fn algebra() -> #krate::__private::lie_core::Algebra {
                <Self as #krate::__private::lie_core::DeclaredAlgebra>::algebra()
            }

            /// The bracket `[x, y]` in floating point, as straight-line code.
            #[inline]
            pub fn bracket(&self, x: &[f64; #n], y: &[f64; #n]) -> [f64; #n] {
                [#(#comps),*]
            }

            /// The bracket `[x, y]` on nalgebra vectors.
            #[inline]
            pub fn bracket_vector(
                &self,
                x: &#krate::__private::nalgebra::SVector<f64, #n>,
                y: &#krate::__private::nalgebra::SVector<f64, #n>,
            ) -> #krate::__private::nalgebra::SVector<f64, #n> {
                #krate::__private::nalgebra::SVector::<f64, #n>::from([#(#comps2),*])
            }
        }

        impl #krate::__private::lie_core::DeclaredAlgebra for #name {
            const DIM: usize = #n;
            const NAMES: &'static [&'static str] = &[#(#names2),*];
            const DUAL: &'static [&'static str] = &[#(#dual2),*];
            const STRUCTURE_CONSTANTS: &'static [(usize, usize, usize, &'static str)] = &[#(#consts),*];

            fn bracket_into(x: &[f64], y: &[f64], out: &mut [f64]) {
                let x: &[f64; #n] = x.try_into().expect("x has length DIM");
                let y: &[f64; #n] = y.try_into().expect("y has length DIM");
                out.copy_from_slice(&#name.bracket(x, y));
            }
        }
    }
}

/// The straight-line numeric code of a system: the gradient's `let`s (kinetic: g = M⁻¹ μ), the
/// right-hand side, the Jacobian's rows, the gradient and the energy.
struct NumericCode {
    grad_lets: Vec<TokenStream>,
    rhs: Vec<TokenStream>,
    jac_rows: Vec<TokenStream>,
    grad_exprs: Vec<TokenStream>,
    energy: TokenStream,
}

fn numeric_code(s: &SystemModel, eq: &Equations, params: &[proc_macro2::Ident]) -> NumericCode {
    let coords = s.tensor.coordinates();
    let n = coords.dual.len();
    let p = coords.parameters.len();
    let kinetic = matches!(s.hamiltonian, Hamiltonian::Kinetic);
    // Variable tokens in the layout: mu, then parameters, then gradient components g_j.
    let var = |v: usize| -> TokenStream {
        if v < n {
            quote!(mu[#v])
        } else if v < n + p {
            let id = &params[v - n];
            quote!(self.#id)
        } else {
            let g = format_ident!("g{}", v - n - p);
            quote!(#g)
        }
    };
    let grad_lets: Vec<TokenStream> = if kinetic {
        (0..n)
            .map(|j| {
                let g = format_ident!("g{}", j);
                let terms = (0..n).map(|k| quote!(self.__mass_inv[#j][#k] * mu[#k]));
                quote!(let #g = #(#terms)+*;)
            })
            .collect()
    } else {
        Vec::new()
    };
    let rhs: Vec<TokenStream> = (0..n).map(|i| poly_expr(&eq.rhs(i), &var)).collect();
    // Jacobian: ∂f_i/∂μ_k, through g = M⁻¹ μ in the kinetic case.
    let mut jac_rows = Vec::new();
    for i in 0..n {
        let f = eq.rhs(i);
        let mut row = Vec::new();
        for k in 0..n {
            let direct = f.derivative(coords.mu(k));
            let mut parts: Vec<TokenStream> = Vec::new();
            if !direct.is_zero() {
                parts.push(poly_expr(&direct, &var));
            }
            if kinetic {
                for j in 0..n {
                    let d = f.derivative(coords.grad(j));
                    if !d.is_zero() {
                        let de = poly_expr(&d, &var);
                        parts.push(quote!((#de) * self.__mass_inv[#j][#k]));
                    }
                }
            }
            row.push(if parts.is_empty() {
                quote!(0.0)
            } else {
                quote!(#(#parts)+*)
            });
        }
        jac_rows.push(quote!([#(#row),*]));
    }
    let grad_exprs: Vec<TokenStream> = (0..n)
        .map(|j| {
            if kinetic {
                let g = format_ident!("g{}", j);
                quote!(#g)
            } else {
                poly_expr(eq.gradient(j), &var)
            }
        })
        .collect();
    let energy = match &s.hamiltonian {
        Hamiltonian::Kinetic => {
            let terms = (0..n).map(|i| {
                let g = format_ident!("g{}", i);
                quote!(mu[#i] * #g)
            });
            quote!(0.5 * (#(#terms)+*))
        }
        Hamiltonian::Polynomial(h) => poly_expr(h, &var),
    };

    NumericCode {
        grad_lets,
        rhs,
        jac_rows,
        grad_exprs,
        energy,
    }
}

/// The exact data generated code rebuilds the runtime objects from: the dual names, the sign,
/// the magnetic forms and the Hamiltonian.
struct ExactData {
    dual: Vec<proc_macro2::Literal>,
    sign: TokenStream,
    per_param: Vec<TokenStream>,
    constant: TokenStream,
    with_monomials: TokenStream,
    ham: TokenStream,
}

fn exact_data(krate: &TokenStream, s: &SystemModel) -> ExactData {
    let coords = s.tensor.coordinates();
    let n = coords.dual.len();
    let dual = coords.dual.iter().map(|x| str_lit(x)).collect();
    let sign = match s.tensor.sign() {
        lie_core::Sign::Minus => quote!(#krate::__private::lie_core::Sign::Minus),
        lie_core::Sign::Plus => quote!(#krate::__private::lie_core::Sign::Plus),
    };
    let form_tokens = |f: &lie_core::TwoForm| {
        let vals = f.values().map(|(i, j, c)| {
            let c = str_lit(&c.to_string());
            quote!((#i, #j, #c))
        });
        quote!(#krate::__private::lie_core::two_form_from_constants(#n, &[#(#vals),*]))
    };
    let per_param: Vec<TokenStream> = s
        .tensor
        .magnetic()
        .per_parameter
        .iter()
        .map(form_tokens)
        .collect();
    let constant = form_tokens(&s.tensor.magnetic().constant);
    // The parts in products or quotients of parameters, as (monomial, form) pairs.
    let monomials: Vec<TokenStream> = s
        .tensor
        .magnetic()
        .monomials
        .iter()
        .map(|(m, f)| {
            let pairs = m.factors().iter().map(|(v, e)| quote!((#v, #e)));
            let f = form_tokens(f);
            quote!((#krate::__private::lie_core::Monomial::from_pairs([#(#pairs),*]), #f))
        })
        .collect();
    let with_monomials = if monomials.is_empty() {
        TokenStream::new()
    } else {
        quote!(.and_then(|t| t.with_magnetic_monomials(::std::vec![#(#monomials),*])))
    };
    let ham = match &s.hamiltonian {
        Hamiltonian::Kinetic => quote!(#krate::__private::lie_core::Hamiltonian::Kinetic),
        Hamiltonian::Polynomial(h) => {
            let terms = h.terms().map(|(m, c)| {
                let f = m.factors().iter().map(|(v, e)| quote!((#v, #e)));
                let c = str_lit(&c.to_string());
                quote!((&[#(#f),*], #c))
            });
            quote!(#krate::__private::lie_core::Hamiltonian::Polynomial(
                #krate::__private::lie_core::polynomial_from_constants(&[#(#terms),*])
            ))
        }
    };

    ExactData {
        dual,
        sign,
        per_param,
        constant,
        with_monomials,
        ham,
    }
}

/// The struct's fields, its constructor `new` (with the mass matrix for a kinetic Hamiltonian,
/// refusing 0 for a parameter in a denominator) and the mass accessor.
fn constructors(
    krate: &TokenStream,
    s: &SystemModel,
    eq: &Equations,
    params: &[proc_macro2::Ident],
) -> (TokenStream, TokenStream, TokenStream) {
    let coords = s.tensor.coordinates();
    let n = coords.dual.len();
    let kinetic = matches!(s.hamiltonian, Hamiltonian::Kinetic);
    if kinetic {
        (
            quote! {
                #(#[doc = "A parameter of the system."] pub #params: f64,)*
                __mass: [[f64; #n]; #n],
                __mass_inv: [[f64; #n]; #n],
            },
            quote! {
                /// The system with the given parameters and mass matrix `M` (symmetric positive
                /// definite; `H = ½ μᵀ M⁻¹ μ`).
                pub fn new(#(#params: f64,)* mass: [[f64; #n]; #n])
                    -> ::core::result::Result<Self, #krate::__private::lie_dynamics::numeric::MassMatrixError> {
                    let __inv = #krate::__private::lie_dynamics::numeric::spd_inverse(&mass)?;
                    Ok(Self { #(#params,)* __mass: mass, __mass_inv: __inv })
                }
            },
            quote! {
                /// The mass matrix `M`.
                pub fn mass(&self) -> &[[f64; #n]; #n] {
                    &self.__mass
                }
            },
        )
    } else {
        (
            quote! {
                #(#[doc = "A parameter of the system."] pub #params: f64,)*
            },
            match eq.denominator_parameters() {
                dens if !dens.is_empty() => {
                    // Parameters in denominators: a zero value is refused, not divided by.
                    let checks = dens
                        .into_iter()
                        .map(|r| {
                            let p = &params[r];
                            let name = str_lit(&coords.parameters[r]);
                            quote! {
                                if #p == 0.0 {
                                    return ::core::result::Result::Err(
                                        #krate::__private::lie_dynamics::field::FieldError::ZeroDenominator {
                                            parameter: ::std::string::String::from(#name),
                                        },
                                    );
                                }
                            }
                        });
                    quote! {
                        /// The system with the given parameters; a parameter that stands in a
                        /// denominator of the equations may not be 0.
                        pub fn new(#(#params: f64),*)
                            -> ::core::result::Result<Self, #krate::__private::lie_dynamics::field::FieldError> {
                            #(#checks)*
                            ::core::result::Result::Ok(Self { #(#params),* })
                        }
                    }
                }
                _ => quote! {
                    /// The system with the given parameters.
                    pub fn new(#(#params: f64),*) -> Self {
                        Self { #(#params),* }
                    }
                },
            },
            TokenStream::new(),
        )
    }
}

fn system_item(krate: &TokenStream, item: &lie_spec::ast::Item, s: &SystemModel) -> TokenStream {
    let vis = visibility(&item.vis);
    let name = item.name.to_proc();
    let doc = docs(item);
    let alg_ident = format_ident!("{}", s.on);
    // The Lie–Poisson tensor of the algebra, or of the family (whose parameters come first).
    let (constructor, structure) = if s.tensor.family().is_some() {
        (quote!(lie_poisson_family), quote!(#alg_ident::family()))
    } else {
        (
            quote!(lie_poisson),
            quote!(<#alg_ident as #krate::__private::lie_core::DeclaredAlgebra>::algebra()),
        )
    };
    let coords = s.tensor.coordinates();
    let n = coords.dual.len();
    let p = coords.parameters.len();
    let params: Vec<proc_macro2::Ident> =
        coords.parameters.iter().map(|x| param_ident(x)).collect();
    let param_names = coords.parameters.iter().map(|x| str_lit(x));
    let param_names2 = param_names.clone();
    let eq: Equations = s.equations();

    let NumericCode {
        grad_lets,
        rhs,
        jac_rows,
        grad_exprs,
        energy,
    } = numeric_code(s, &eq, &params);
    let ExactData {
        dual,
        sign,
        per_param,
        constant,
        with_monomials,
        ham,
    } = exact_data(krate, s);
    let (fields, ctor, mass_api) = constructors(krate, s, &eq, &params);
    let text = eq.render(&s.name, lie_core::render::Format::Text);
    let eq_doc = str_lit(&format!("```text\n{text}```"));
    let grad_lets2 = grad_lets.clone();
    let grad_lets3 = grad_lets.clone();
    let grad_lets4 = grad_lets.clone();
    quote! {
        #doc
        ///
        /// Declared with `lie::spec!`; checked at compile time. Its equations:
        ///
        #[doc = #eq_doc]
        #[allow(non_snake_case)]
        #[derive(Clone, Debug, PartialEq)]
        #vis struct #name {
            #fields
        }

        #[allow(dead_code, non_snake_case, unused_variables, clippy::all)]
        impl #name {
            /// The dimension of the phase space g*.
            pub const DIM: usize = #n;
            /// The names of the parameters, in the order of `new`.
            pub const PARAMETERS: [&'static str; #p] = [#(#param_names),*];

            #ctor
            #mass_api

            /// The exact Poisson tensor, with its magnetic term.
            pub fn tensor() -> #krate::__private::lie_core::PoissonTensor {
                #krate::__private::lie_core::PoissonTensor::#constructor(
                    &#structure,
                    #sign,
                    ::std::vec![#(::std::string::String::from(#dual)),*],
                )
                .and_then(|t| t.with_magnetic(
                    ::std::vec![#(::std::string::String::from(#param_names2)),*],
                    ::std::vec![#(#per_param),*],
                    #constant,
                ))
                #with_monomials
                .expect("the declaration's sizes were checked when it was expanded")
            }

            /// The exact Hamiltonian.
            pub fn hamiltonian() -> #krate::__private::lie_core::Hamiltonian {
                #ham
            }

            /// The exact equations of motion.
            pub fn equations() -> #krate::__private::lie_core::Equations {
                #krate::__private::lie_core::Equations::derive(&Self::tensor(), &Self::hamiltonian())
            }

            /// A basis of the polynomial Casimirs of degree at most `degree`.
            pub fn casimirs(degree: u32) -> ::core::result::Result<
                ::std::vec::Vec<#krate::__private::lie_core::Polynomial>,
                #krate::__private::lie_core::CasimirError,
            > {
                Self::tensor().casimirs(degree)
            }

            /// The gradient `∂H/∂μ`.
            #[inline]
            pub fn gradient(&self, mu: &[f64; #n]) -> [f64; #n] {
                #(#grad_lets2)*
                [#(#grad_exprs),*]
            }

            /// The energy `H(μ)`.
            #[inline]
            pub fn energy(&self, mu: &[f64; #n]) -> f64 {
                #(#grad_lets3)*
                #energy
            }

            /// The right-hand side `μ̇ = Λ(μ) ∇H(μ)`, straight-line code from the exact equations.
            #[inline]
            pub fn rhs(&self, mu: &[f64; #n]) -> [f64; #n] {
                #(#grad_lets)*
                [#(#rhs),*]
            }

            /// The Jacobian of the right-hand side, `∂(μ̇_i)/∂μ_k` in row `i`, column `k`.
            #[inline]
            pub fn jacobian(&self, mu: &[f64; #n]) -> [[f64; #n]; #n] {
                #(#grad_lets4)*
                [#(#jac_rows),*]
            }
        }

        impl #krate::__private::lie_dynamics::VectorField<#n> for #name {
            #[inline]
            fn rhs(&self, mu: &[f64; #n]) -> [f64; #n] {
                #name::rhs(self, mu)
            }
            #[inline]
            fn jacobian(&self, mu: &[f64; #n]) -> [[f64; #n]; #n] {
                #name::jacobian(self, mu)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::expand;
    use quote::quote;

    fn pretty(ts: proc_macro2::TokenStream) -> String {
        prettyplease::unparse(&syn::parse2(ts).expect("the expansion is a valid file"))
    }

    #[test]
    fn circulation_expansion() {
        let out = expand(
            quote!(::lie),
            quote! {
                /// se(2).
                pub algebra Se2 {
                    basis Omega, Vx, Vy;
                    dual Pi, Px, Py;
                    [Omega, Vx] = Vy;
                    [Omega, Vy] = -Vx;
                }
                pub system Circulation on Se2 {
                    magnetic (Vx, Vy) = Gamma;
                    hamiltonian kinetic;
                }
            },
        );
        insta::assert_snapshot!("circulation_expansion", pretty(out));
    }

    #[test]
    fn polynomial_hamiltonian_expansion() {
        let out = expand(
            quote!(::lie),
            quote! {
                algebra So3 {
                    basis e1, e2, e3;
                    dual m1, m2, m3;
                    [e1, e2] = e3;
                    [e2, e3] = e1;
                    [e3, e1] = e2;
                }
                pub(crate) system RigidBody on So3 {
                    hamiltonian 1/2*m1^2 + 1/4*m2^2 + 1/6*m3^2;
                }
            },
        );
        insta::assert_snapshot!("rigid_body_expansion", pretty(out));
    }

    #[test]
    fn visibilities_are_written_back_as_declared() {
        let out = pretty(expand(
            quote!(::lie),
            quote! {
                pub(in crate::models) algebra A { basis x, y; [x, y] = y; }
                pub(super) algebra B { basis u; }
                algebra C { basis v; }
            },
        ));
        assert!(out.contains("pub(in crate::models) struct A;"), "{out}");
        assert!(out.contains("pub(super) struct B;"), "{out}");
        assert!(
            out.contains("\nstruct C;") || out.contains(" struct C;"),
            "{out}"
        );
        assert!(!out.contains("pub struct C;"), "{out}");
        let bad = expand(
            quote!(::lie),
            quote! { pub(crate x) algebra D { basis v; } },
        );
        assert!(
            bad.to_string()
                .contains("expected `crate`, `self`, `super` or `in` and a path"),
            "{bad}"
        );
    }

    #[test]
    fn errors_expand_to_compile_errors_and_stubs() {
        let out = expand(
            quote!(::lie),
            quote! {
                algebra Bad {
                    basis a, b, c;
                    [a, b] = c;
                    [b, c] = b;
                }
            },
        )
        .to_string();
        assert!(out.contains("compile_error"));
        assert!(out.contains("the Jacobi identity fails for (a, b, c)"));
        assert!(out.contains("struct Bad"));
    }
}
