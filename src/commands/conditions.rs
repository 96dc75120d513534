//! `lie stability` at a point written in names (`--at 0,0,L,0,0,1`, parameters left free or
//! given as expressions): the stability conditions in closed form.

use lie::render::{render_condition, render_polynomial, styled_names, Style};
use lie::spec_file::SystemModel;
use lie::stability::{point_conditions_casimirs, Condition, PointConditions};
use lie::Polynomial;
use serde::Serialize;

use crate::cli::{CohomologyFormat, StabilityArgs};
use crate::error::{invalid, CliError};

/// The identifiers of `text`: runs of letters, digits and `_` that do not start with a digit
/// (so the `e` of `2e-3` is none), other than the spellings of non-finite numbers (`NaN`, `inf`,
/// `infinity`: the exact reader refuses those as numbers).
pub fn identifiers(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| {
            w.chars()
                .next()
                .is_some_and(|c| c.is_alphabetic() || c == '_')
        })
        .filter(|w| !["nan", "inf", "infinity"].contains(&w.to_ascii_lowercase().as_str()))
        .map(str::to_string)
        .collect()
}

/// Whether `lie stability` is asked for conditions rather than a verdict: the point names
/// something, a parameter is given an expression, or a parameter is not given.
pub fn is_symbolic(a: &StabilityArgs, parameters: &[String]) -> bool {
    let given: Vec<&str> = a
        .params
        .iter()
        .filter_map(|p| p.split_once('=').map(|(n, _)| n.trim()))
        .collect();
    !identifiers(&a.at).is_empty()
        || a.params.iter().any(|p| {
            p.split_once('=')
                .is_some_and(|(_, v)| !identifiers(v).is_empty())
        })
        || parameters.iter().any(|p| !given.contains(&p.as_str()))
}

/// The names of the layout (coordinates, parameters, gradient) and then the point's own, and the
/// point's entries and the parameters' values parsed in them.
struct Parsed {
    names: Vec<String>,
    own: Vec<String>,
    point: Vec<Polynomial>,
    values: Vec<(usize, Polynomial)>,
}

fn parse(a: &StabilityArgs, s: &SystemModel) -> Result<Parsed, CliError> {
    let c = s.tensor.coordinates();
    let entries: Vec<&str> = a.at.split(',').map(str::trim).collect();
    if entries.len() != c.dual.len() {
        return Err(invalid(format!(
            "--at has {} entries but `{}` has {} coordinates ({})",
            entries.len(),
            s.name,
            c.dual.len(),
            c.dual.join(", ")
        )));
    }
    let mut own: Vec<String> = Vec::new();
    let texts = entries
        .iter()
        .map(|e| ("--at".to_string(), *e))
        .chain(a.params.iter().filter_map(|p| {
            p.split_once('=')
                .map(|(n, v)| (format!("--param {}", n.trim()), v.trim()))
        }));
    for (flag, text) in texts {
        let words = text.split(|c: char| !(c.is_alphanumeric() || c == '_'));
        if let Some(w) = words
            .into_iter()
            .find(|w| ["nan", "inf", "infinity"].contains(&w.to_ascii_lowercase().as_str()))
        {
            return Err(invalid(format!(
                "{flag} `{text}`: `{w}` is not a finite number; give numbers like 1.5 or 3/2, or \
                 names"
            )));
        }
        for name in identifiers(text) {
            if c.dual.contains(&name) || c.gradient.contains(&name) {
                return Err(invalid(format!(
                    "{flag} `{text}` names the coordinate {name}; write the point in parameters \
                     and names of its own, like {}",
                    if name == "L" { "K" } else { "L" }
                )));
            }
            if !c.parameters.contains(&name) && !own.contains(&name) {
                own.push(name);
            }
        }
    }
    let mut names: Vec<String> = c.dual.clone();
    names.extend(c.parameters.iter().cloned());
    names.extend(c.gradient.iter().cloned());
    names.extend(own.iter().cloned());
    let read = |what: &str, text: &str| {
        lie::spec_file::parse_polynomial(text, &names).map_err(|e| {
            invalid(format!(
                "{what} `{text}`: {}; write a polynomial in numbers, the parameters and names of \
                 the point's own",
                lie::spec_file::expression_error(&e)
            ))
        })
    };
    let point = entries
        .iter()
        .map(|e| read("--at", e))
        .collect::<Result<Vec<_>, _>>()?;
    let mut values: Vec<(usize, Polynomial)> = Vec::new();
    for p in &a.params {
        let (n, v) = p
            .split_once('=')
            .ok_or_else(|| invalid(format!("--param `{p}`: write NAME=VALUE, like I2=I1")))?;
        let n = n.trim();
        let r = c.parameters.iter().position(|q| q == n).ok_or_else(|| {
            invalid(format!(
                "`{n}` is not a parameter; the parameters are {}",
                if c.parameters.is_empty() {
                    "none".to_string()
                } else {
                    c.parameters.join(", ")
                }
            ))
        })?;
        let var = c.param(r);
        if values.iter().any(|(v, _)| *v == var) {
            return Err(invalid(format!(
                "--param {n} is given twice; give each parameter once"
            )));
        }
        let value = read(&format!("--param {n}"), v.trim())?;
        if value.variables().contains(&var) {
            return Err(invalid(format!(
                "--param {n}={}: a parameter's value cannot name the parameter itself",
                v.trim()
            )));
        }
        values.push((var, value));
    }
    Ok(Parsed {
        names,
        own,
        point,
        values,
    })
}

/// `lie stability` at a point written in names.
pub fn conditions(a: &StabilityArgs, s: &SystemModel) -> Result<String, CliError> {
    let p = parse(a, s)?;
    let eq = s.equations();
    let casimirs = crate::commands::continuation::casimirs_of(s)?;
    let c = point_conditions_casimirs(&s.tensor, &eq, &casimirs, &p.point, p.own.len(), &p.values)
        .map_err(|e| match e {
            lie::stability::ConditionsError::Value { var } => invalid(format!(
                "--param {}: a parameter that stands in a denominator takes a number or a single \
                 term, like I2=I1 or I2=2*I1",
                p.names[var]
            )),
            e => invalid(e.to_string()),
        })?;
    let mut figure = None;
    if let (Some(region), Some(dir)) = (&a.region, &a.out) {
        let f = region_figure(s, &p, &c, region)?;
        for path in crate::plot::write_region(std::path::Path::new(dir), &f).map_err(invalid)? {
            eprintln!("wrote {}", path.display());
        }
        figure = Some(f);
    }
    Ok(match a.format {
        CohomologyFormat::Text => text(a, s, &p, &c),
        CohomologyFormat::Json => json(s, &p, &c, figure.as_ref()),
    })
}

/// The cells of a region's grid on a side.
const REGION_CELLS: usize = 160;

/// The region figure of `--region X=A..B,Y=C..D`: each cell of a grid judged exactly at its
/// centre (spectrally stable, unstable, no equilibrium, or outside the assumptions), and the zero
/// sets of the condition's factors where they separate cells judged differently.
fn region_figure(
    s: &SystemModel,
    p: &Parsed,
    c: &PointConditions,
    region: &str,
) -> Result<crate::plot::RegionFigure, CliError> {
    use lie::Rational;
    let free = free_names(s, p);
    let axes: Vec<&str> = region.split(',').map(str::trim).collect();
    let example = || {
        let mut f = free.iter();
        match (f.next(), f.next()) {
            (Some(x), Some(y)) => format!("{x}=0..1,{y}=0..1"),
            _ => "w=0..1,Gamma=0..2".to_string(),
        }
    };
    if axes.len() != 2 {
        return Err(invalid(format!(
            "--region `{region}`: give two names and their ranges, like {}",
            example()
        )));
    }
    let mut parsed = Vec::new();
    for axis in &axes {
        let (name, range) = axis
            .split_once('=')
            .and_then(|(n, r)| r.split_once("..").map(|(a, b)| (n.trim(), (a, b))))
            .ok_or_else(|| {
                invalid(format!(
                    "--region `{axis}`: write NAME=A..B, like {}",
                    example()
                ))
            })?;
        if !free.iter().any(|f| f == name) {
            return Err(invalid(format!(
                "--region {name}: not a free name of the point; the free names are {}",
                free.join(", ")
            )));
        }
        let var = p.names.iter().position(|n| n == name).expect("a free name");
        let lo = crate::input::exact_numbers(&format!("--region {name}"), range.0)?;
        let hi = crate::input::exact_numbers(&format!("--region {name}"), range.1)?;
        if lo[0] >= hi[0] {
            return Err(invalid(format!(
                "--region {name}={}..{}: the range is empty; give A < B",
                range.0.trim(),
                range.1.trim()
            )));
        }
        parsed.push((name.to_string(), var, lo[0].clone(), hi[0].clone()));
    }
    if parsed[0].1 == parsed[1].1 {
        return Err(invalid(format!(
            "--region names {} twice; give two different names",
            parsed[0].0
        )));
    }
    let others: Vec<&String> = free
        .iter()
        .filter(|f| **f != parsed[0].0 && **f != parsed[1].0)
        .collect();
    if !others.is_empty() {
        return Err(invalid(format!(
            "--region draws a plane of two names, and {} still free; give {} a value with --param",
            others
                .iter()
                .map(|o| o.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            if others.len() == 1 { "it" } else { "each" }
        )));
    }
    let spectral = c.spectral.as_ref().map_err(|why| {
        invalid(format!(
            "--region: the spectral condition was not derived ({why})"
        ))
    })?;
    let n = REGION_CELLS;
    let at = |i: usize, j: usize, half: bool| -> Vec<Rational> {
        let mut point = vec![Rational::ZERO; p.names.len()];
        for (k, idx) in [(0usize, i), (1, j)] {
            let (_, var, lo, hi) = &parsed[k];
            let t = Rational::integer((2 * idx + usize::from(half)) as i64)
                / Rational::integer(2 * n as i64);
            point[*var] = lo.clone() + (hi.clone() - lo.clone()) * t;
        }
        point
    };
    use crate::plot::Judged;
    let judge = |point: &[Rational]| -> Judged {
        if c.positive.iter().any(|&v| point[v] <= Rational::ZERO) {
            return Judged::Outside;
        }
        if c.residual
            .iter()
            .any(|r| r.eval(point).is_none_or(|v| !v.is_zero()))
        {
            return Judged::NoEquilibrium;
        }
        match spectral.holds_at(point) {
            Some(true) => Judged::Stable,
            Some(false) => Judged::Unstable,
            None => Judged::Outside,
        }
    };
    let cells: Vec<Vec<Judged>> = (0..n)
        .map(|j| (0..n).map(|i| judge(&at(i, j, true))).collect())
        .collect();
    // The factors of the condition's atoms, and their zero sets by marching squares on the grid's
    // corners, kept in the cells beside one judged otherwise.
    let factors = spectral.factors();
    let corner =
        |i: usize, j: usize| -> Vec<f64> { at(i, j, false).iter().map(|r| r.to_f64()).collect() };
    let corners: Vec<Vec<Vec<f64>>> = (0..=n)
        .map(|j| (0..=n).map(|i| corner(i, j)).collect())
        .collect();
    let (xv, yv) = (parsed[0].1, parsed[1].1);
    let mut segments = Vec::new();
    for f in &factors {
        let v: Vec<Vec<f64>> = corners
            .iter()
            .map(|row| {
                row.iter()
                    .map(|pt| f.eval_f64(pt).unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        for j in 0..n {
            for i in 0..n {
                let here = cells[j][i];
                let differs = [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)]
                    .iter()
                    .any(|(di, dj)| {
                        let (a, b) = (i as i64 + di, j as i64 + dj);
                        (0..n as i64).contains(&a)
                            && (0..n as i64).contains(&b)
                            && cells[b as usize][a as usize] != here
                    });
                if !differs {
                    continue;
                }
                let ring = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                let mut cuts = Vec::new();
                for e in 0..4 {
                    let (a, b) = (ring[e], ring[(e + 1) % 4]);
                    let (fa, fb) = (v[a.1][a.0], v[b.1][b.0]);
                    if fa.is_finite() && fb.is_finite() && (fa < 0.0) != (fb < 0.0) {
                        let t = fa / (fa - fb);
                        let (pa, pb) = (&corners[a.1][a.0], &corners[b.1][b.0]);
                        cuts.push((
                            pa[xv] + t * (pb[xv] - pa[xv]),
                            pa[yv] + t * (pb[yv] - pa[yv]),
                        ));
                    }
                }
                for pair in cuts.chunks(2) {
                    if let [a, b] = pair {
                        segments.push([*a, *b]);
                    }
                }
            }
        }
    }
    let range = |k: usize| (parsed[k].2.to_f64(), parsed[k].3.to_f64());
    Ok(crate::plot::RegionFigure {
        title: format!(
            "{} at ({}): where it is spectrally stable",
            s.name,
            p.point
                .iter()
                .map(|e| render_polynomial(e, Style::Text, &styled_names(&p.names, Style::Text)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        x_name: parsed[0].0.clone(),
        y_name: parsed[1].0.clone(),
        x_range: range(0),
        y_range: range(1),
        cells,
        segments,
    })
}

/// The names still free: the parameters without a value and the point's own.
fn free_names(s: &SystemModel, p: &Parsed) -> Vec<String> {
    let c = s.tensor.coordinates();
    (0..c.parameters.len())
        .filter(|r| !p.values.iter().any(|(v, _)| *v == c.param(*r)))
        .map(|r| c.parameters[r].clone())
        .chain(p.own.iter().cloned())
        .collect()
}

/// The characteristic polynomial in `λ` (`lambda_` in SymPy's style).
/// The eigenvalue variable's name in `style`: `λ` (text) or `lambda_` (SymPy), with `_` added
/// until it is none of the names `vars` spells.
fn lambda_name(style: Style, vars: &[String]) -> String {
    let mut name = if style == Style::Sympy {
        "lambda_"
    } else {
        "λ"
    }
    .to_string();
    while vars.contains(&name) {
        name.push('_');
    }
    name
}

fn polynomial_in_lambda(coeffs: &[Polynomial], style: Style, vars: &[String]) -> String {
    let lambda = lambda_name(style, vars);
    let mut parts = Vec::new();
    for (k, c) in coeffs.iter().enumerate().rev() {
        if c.is_zero() {
            continue;
        }
        let power = match (k, style) {
            (0, _) => String::new(),
            (1, _) => lambda.to_string(),
            (k, Style::Sympy) => format!("{lambda}**{k}"),
            (k, _) => format!("{lambda}^{k}"),
        };
        let coeff = render_polynomial(c, style, vars);
        let times = if style == Style::Sympy { "*" } else { "·" };
        parts.push(match (k, c.len(), coeff.as_str()) {
            (0, _, _) => format!("({coeff})"),
            (_, _, "1") => power,
            (_, 1, _) => format!("{coeff}{times}{power}"),
            _ => format!("({coeff}){times}{power}"),
        });
    }
    parts.join(" + ")
}

/// `r` as it is written in `r = 0`: factored, without its rational factor.
fn vanishing(r: &Polynomial, style: Style, vars: &[String]) -> String {
    let mut f = lie::exact::factor::factor(r);
    f.unit = lie::Rational::ONE;
    lie::render::render_factors(&f, style, vars)
}

/// The assumptions the conditions hold under.
fn assumptions(p: &Parsed, c: &PointConditions, style: Style) -> Vec<String> {
    let mut out = Vec::new();
    if c.residual.iter().any(|r| !r.is_zero()) {
        out.push("the point is an equilibrium (the conditions above)".to_string());
    }
    if !c.positive.is_empty() {
        let names: Vec<String> = c.positive.iter().map(|&v| p.names[v].clone()).collect();
        out.push(format!(
            "{} > 0 (they stand in denominators)",
            names.join(", ")
        ));
    }
    out.push(format!(
        "the leaf through the point has dimension {} (its dimension for generic values of the \
         names)",
        c.leaf_dimension
    ));
    if let Ok(ec) = &c.energy_casimir {
        let vars = styled_names(&p.names, style);
        let ne = |q: &Polynomial| {
            render_condition(
                &Condition::Atom(lie::exact::factor::factor(q), lie::stability::Relation::Ne),
                style,
                &vars,
            )
        };
        if !ec.denominator.variables().is_empty() {
            out.push(format!(
                "{} (the multipliers' denominator)",
                ne(&ec.denominator)
            ));
        }
        if !ec.gram.variables().is_empty() {
            out.push(format!(
                "{} (columns {} of Λ span the leaf's tangent space)",
                ne(&ec.gram),
                ec.columns
                    .iter()
                    .map(|j| (j + 1).to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    out
}

fn text(a: &StabilityArgs, s: &SystemModel, p: &Parsed, c: &PointConditions) -> String {
    let vars = styled_names(&p.names, Style::Text);
    let mut out = format!("system {} at ({})", s.name, a.at.replace(',', ", "));
    for (v, value) in &p.values {
        out.push_str(&format!(
            ", {} = {}",
            vars[*v],
            render_polynomial(value, Style::Text, &vars)
        ));
    }
    out.push_str(&format!("; free: {}\n", free_names(s, p).join(", ")));
    let nonzero: Vec<&Polynomial> = c.residual.iter().filter(|r| !r.is_zero()).collect();
    if nonzero.is_empty() {
        out.push_str("equilibrium: identically (every entry of the residual vanishes)\n");
    } else {
        out.push_str("equilibrium: where\n");
        for r in nonzero {
            out.push_str(&format!("  {} = 0\n", vanishing(r, Style::Text, &vars)));
        }
    }
    out.push_str(&format!("leaf: dimension {}\n", c.leaf_dimension));
    if !c.characteristic.is_empty() {
        out.push_str(&format!(
            "characteristic polynomial on the leaf: {}\n",
            polynomial_in_lambda(&c.characteristic, Style::Text, &vars)
        ));
    }
    match &c.spectral {
        Ok(cond) => out.push_str(&format!(
            "spectrally stable exactly where: {}\n",
            render_condition(cond, Style::Text, &vars)
        )),
        Err(why) => out.push_str(&format!("spectral condition: not derived: {why}\n")),
    }
    match &c.energy_casimir {
        Ok(ec) => {
            let d = render_polynomial(&ec.denominator, Style::Text, &vars);
            let one = ec.denominator == Polynomial::constant(lie::Rational::ONE);
            let lambdas: Vec<String> = ec
                .numerators
                .iter()
                .enumerate()
                .map(|(i, n)| {
                    let n = render_polynomial(n, Style::Text, &vars);
                    if one {
                        format!("λ{} = {n}", i + 1)
                    } else {
                        format!("λ{} = ({n})/({d})", i + 1)
                    }
                })
                .collect();
            if !lambdas.is_empty() {
                out.push_str(&format!(
                    "energy–Casimir multipliers (∇H + Σ λᵢ ∇Cᵢ = 0): {}\n",
                    lambdas.join(", ")
                ));
            }
            out.push_str(&format!(
                "energy–Casimir: the second variation on the leaf is definite (nonlinearly \
                 stable) where: {}\n",
                render_condition(&ec.definite, Style::Text, &vars)
            ));
        }
        Err(why) => out.push_str(&format!("energy–Casimir conditions: not derived: {why}\n")),
    }
    out.push_str(&format!(
        "assuming {}\n",
        assumptions(p, c, Style::Text).join("; ")
    ));
    out
}

/// The region in JSON: the names, their ranges, and the cells' judgements row by row from the
/// bottom (`s` spectrally stable, `u` unstable, `n` no equilibrium, `o` outside the
/// assumptions), each judged exactly at its centre.
#[derive(Serialize)]
struct RegionJson<'a> {
    x: &'a str,
    y: &'a str,
    x_range: [f64; 2],
    y_range: [f64; 2],
    cells: Vec<String>,
}

fn region_json(f: &crate::plot::RegionFigure) -> RegionJson<'_> {
    use crate::plot::Judged;
    RegionJson {
        x: &f.x_name,
        y: &f.y_name,
        x_range: [f.x_range.0, f.x_range.1],
        y_range: [f.y_range.0, f.y_range.1],
        cells: f
            .cells
            .iter()
            .map(|row| {
                row.iter()
                    .map(|c| match c {
                        Judged::Stable => 's',
                        Judged::Unstable => 'u',
                        Judged::NoEquilibrium => 'n',
                        Judged::Outside => 'o',
                    })
                    .collect()
            })
            .collect(),
    }
}

fn json(
    s: &SystemModel,
    p: &Parsed,
    c: &PointConditions,
    figure: Option<&crate::plot::RegionFigure>,
) -> String {
    let vars = styled_names(&p.names, Style::Sympy);
    #[derive(Serialize)]
    struct Conditions {
        equilibrium: Vec<String>,
        spectral: Option<String>,
        energy_casimir: Option<String>,
    }
    #[derive(Serialize)]
    struct Document<'a> {
        format_version: u32,
        system: String,
        method: &'static str,
        point: Vec<String>,
        values: std::collections::BTreeMap<String, String>,
        free: Vec<String>,
        leaf_dimension: usize,
        characteristic_polynomial: Option<String>,
        conditions: Conditions,
        spectral_reason: Option<String>,
        energy_casimir_reason: Option<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        multipliers: Option<Vec<String>>,
        symbols: std::collections::BTreeMap<String, &'static str>,
        assumptions: Vec<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        region: Option<RegionJson<'a>>,
    }
    let doc = Document {
        format_version: crate::commands::derive::JSON_FORMAT_VERSION,
        system: s.name.clone(),
        method: "symbolic",
        point: p
            .point
            .iter()
            .map(|e| render_polynomial(e, Style::Sympy, &vars))
            .collect(),
        values: p
            .values
            .iter()
            .map(|(v, e)| (vars[*v].clone(), render_polynomial(e, Style::Sympy, &vars)))
            .collect(),
        free: free_names(s, p)
            .iter()
            .map(|n| vars[p.names.iter().position(|m| m == n).expect("a name")].clone())
            .collect(),
        leaf_dimension: c.leaf_dimension,
        characteristic_polynomial: (!c.characteristic.is_empty())
            .then(|| polynomial_in_lambda(&c.characteristic, Style::Sympy, &vars)),
        conditions: Conditions {
            equilibrium: c
                .residual
                .iter()
                .filter(|r| !r.is_zero())
                .map(|r| format!("Eq({}, 0)", vanishing(r, Style::Sympy, &vars)))
                .collect(),
            spectral: c
                .spectral
                .as_ref()
                .ok()
                .map(|cond: &Condition| render_condition(cond, Style::Sympy, &vars)),
            energy_casimir: c
                .energy_casimir
                .as_ref()
                .ok()
                .map(|ec| render_condition(&ec.definite, Style::Sympy, &vars)),
        },
        spectral_reason: c.spectral.as_ref().err().cloned(),
        energy_casimir_reason: c.energy_casimir.as_ref().err().cloned(),
        multipliers: c.energy_casimir.as_ref().ok().map(|ec| {
            let d = render_polynomial(&ec.denominator, Style::Sympy, &vars);
            ec.numerators
                .iter()
                .map(|n| format!("({})/({d})", render_polynomial(n, Style::Sympy, &vars)))
                .collect()
        }),
        assumptions: assumptions(p, c, Style::Sympy),
        region: figure.map(region_json),
        symbols: {
            // Every name the strings use and what it is, so a consumer parses them safely.
            let c = s.tensor.coordinates();
            let mut m = std::collections::BTreeMap::new();
            for n in free_names(s, p) {
                let i = p.names.iter().position(|m| *m == n).expect("a name");
                let kind = if c.parameters.contains(&n) {
                    "parameter"
                } else {
                    "point name"
                };
                m.insert(vars[i].clone(), kind);
            }
            for (v, value) in &p.values {
                m.insert(vars[*v].clone(), "parameter");
                for w in value.variables() {
                    m.entry(vars[w].clone()).or_insert("parameter");
                }
            }
            m.insert(lambda_name(Style::Sympy, &vars), "eigenvalue variable");
            m
        },
    };
    format!("{}\n", crate::json::to_string(&doc))
}
