//! `lie body`: the masses of a body from its shape, as text or JSON.

use lie::body::{BodyMasses, Mass, Shape};

use crate::cli::{BodyArgs, BodyFormat, BodyShape};
use crate::error::{invalid, CliError};
use crate::input::read_polygon;

/// Runs `lie body`.
pub fn body(a: &BodyArgs) -> Result<String, CliError> {
    let (rho, body_density, format) = (a.rho, a.body_density, a.format);
    let (label, shape, panels) = match a.shape.clone() {
        BodyShape::Circle { r } => (format!("circle r = {r}"), Shape::Circle { r }, None),
        BodyShape::Ellipse { a, b } => (
            format!("ellipse a = {a}, b = {b}"),
            Shape::Ellipse { a, b },
            None,
        ),
        BodyShape::Plate { c } => (format!("flat plate c = {c}"), Shape::Plate { c }, None),
        BodyShape::Joukowski { epsilon, delta } => (
            format!("Joukowski airfoil ε = {epsilon}, δ = {delta}"),
            Shape::Joukowski { epsilon, delta },
            None,
        ),
        BodyShape::KarmanTrefftz {
            epsilon,
            delta,
            tau,
        } => (
            format!("Kármán–Trefftz airfoil ε = {epsilon}, δ = {delta}, τ = {tau}"),
            Shape::KarmanTrefftz {
                epsilon,
                delta,
                tau,
            },
            None,
        ),
        BodyShape::Polygon { file, panels } => {
            let p = read_polygon(&file)?;
            (
                format!("polygon {file} ({} points)", p.len()),
                Shape::Polygon(p),
                Some(panels),
            )
        }
    };
    let density = body_density.unwrap_or(rho);
    let m = match (&shape, panels) {
        (Shape::Polygon(p), Some(n)) => lie::body::polygon_masses(p, n, rho, density),
        _ => shape.masses(rho, density),
    }?;
    // A value past the range of floating point is no answer: refuse it rather than print `inf`.
    let values = [m.area, m.mass, m.inertia]
        .into_iter()
        .chain(m.conformal_centre)
        .chain(m.added.iter().flatten().copied())
        .chain(m.body.iter().flatten().copied());
    if values.into_iter().any(|x| !x.is_finite()) {
        return Err(invalid(format!(
            "the masses are past the range of floating point (about 1.8e308) for this body at ρ = {rho:e} and body density {density:e}; scale the body or the densities down"
        )));
    }
    Ok(render_body(
        &label,
        rho,
        density,
        &m,
        matches!(format, BodyFormat::Json),
    ))
}

/// The masses as text (fixed precision) or one JSON object.
pub fn render_body(label: &str, rho: f64, density: f64, m: &BodyMasses, json: bool) -> String {
    let total = m.total();
    if json {
        /// `lie body --format json`.
        #[derive(serde::Serialize)]
        struct Document<'a> {
            shape: &'a str,
            method: &'a str,
            fluid_density: f64,
            body_density: f64,
            area: f64,
            conformal_centre: [f64; 2],
            mass: f64,
            inertia: f64,
            added_mass: &'a Mass,
            body_mass_matrix: &'a Mass,
            mass_matrix: &'a Mass,
            added_mass_error: Option<&'a Mass>,
        }
        let doc = Document {
            shape: label,
            method: &m.method,
            fluid_density: rho,
            body_density: density,
            area: m.area,
            conformal_centre: m.conformal_centre,
            mass: m.mass,
            inertia: m.inertia,
            added_mass: &m.added,
            body_mass_matrix: &m.body,
            mass_matrix: &total,
            added_mass_error: m.error.as_ref(),
        };
        return format!("{}\n", crate::json::to_string(&doc));
    }
    let mut out = String::new();
    out.push_str(&format!("body: {label} ({})\n", m.method));
    out.push_str(&format!(
        "fluid density ρ = {rho}, body density {density}\n"
    ));
    out.push_str(&format!("area: {:.9}\n", m.area));
    out.push_str(&format!(
        "conformal centre: ({:.9}, {:.9}) — the body frame's origin\n",
        m.conformal_centre[0], m.conformal_centre[1]
    ));
    out.push_str(&format!(
        "body mass m = {:.9}, moment of inertia about the conformal centre I = {:.9}\n",
        m.mass, m.inertia
    ));
    let error = m.error.unwrap_or_default();
    let mut tables = vec![("added-mass tensor M_fluid", &m.added)];
    if m.error.is_some() {
        tables.push((
            "estimated error of M_fluid (the change from half the panels)",
            &error,
        ));
    }
    for (title, a) in tables.into_iter().chain([
        ("body mass matrix M_body", &m.body),
        ("M = M_body + M_fluid", &total),
    ]) {
        out.push_str(&format!("{title} in (Ω, Vx, Vy):\n"));
        // Values below the printed precision print as 0 (not -0.000000000); JSON keeps them.
        let t = |x: f64| if x.abs() < 5e-10 { 0.0 } else { x };
        for r in a {
            out.push_str(&format!(
                "  [{:>14.9} {:>14.9} {:>14.9}]\n",
                t(r[0]),
                t(r[1]),
                t(r[2])
            ));
        }
    }
    out
}

/// The outline of a shape in the frame at its conformal centre, for the figures.
pub fn body_outline(shape: &lie::body::Shape) -> Option<Vec<[f64; 2]>> {
    let circle = |a: f64, b: f64| {
        (0..96)
            .map(|q| {
                let t = q as f64 / 96.0 * std::f64::consts::TAU;
                [a * t.cos(), b * t.sin()]
            })
            .collect()
    };
    match shape {
        Shape::Circle { r } => Some(circle(*r, *r)),
        Shape::Ellipse { a, b } => Some(circle(*a, *b)),
        Shape::Plate { c } => Some(vec![[-c, 0.0], [*c, 0.0]]),
        Shape::Joukowski { epsilon, delta } => {
            let mut co = lie::body::joukowski_laurent(*epsilon, *delta);
            co[1] = lie::body::C64(0.0, 0.0);
            Some(lie::body::outline_of_map(&co, 200))
        }
        Shape::Polygon(p) => {
            let m = shape.masses(1.0, 1.0).ok()?;
            let c = m.conformal_centre;
            Some(p.iter().map(|q| [q[0] - c[0], q[1] - c[1]]).collect())
        }
        _ => None,
    }
}
