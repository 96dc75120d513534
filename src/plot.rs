//! Figures of a simulation, as SVG and PNG (plotters): the body's path in the plane with its
//! outline at intervals; the momentum components and the relative drift of H and of the Casimir;
//! the intersections of the symplectic leaves with the (Π, Px)-plane, with the trajectory's
//! projection (the paper's missing `fig:orbits`).

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::simulate::Trajectory;

/// What the figures need to know beyond the table.
#[derive(Clone, Debug)]
pub struct FigureInfo {
    /// A title for the run, like `Circulation, ellipse a = 1, b = 0.5, Γ = 1`.
    pub title: String,
    /// The body's outline in the body frame (about the conformal centre), if known.
    pub outline: Option<Vec<[f64; 2]>>,
    /// A prefix for the file names (`""` gives trajectory.svg, …).
    pub prefix: String,
    /// The circulation Γ (for the leaves; 0 draws the cylinders ‖P‖ = const).
    pub gamma: f64,
}

type Res = Result<(), String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v {
        if x.is_finite() {
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-12 * (1.0 + hi.abs()));
    (lo - pad, hi + pad)
}

/// The poses' `x`, `y` and `θ`; the figures of a body need a system on se(2).
fn path(t: &Trajectory) -> Result<[Vec<f64>; 3], String> {
    let poses = t
        .poses()
        .ok_or("the trajectory has no poses: the figures need a system on se(2)")?;
    Ok([
        poses.iter().map(|g| g.x[0]).collect(),
        poses.iter().map(|g| g.x[1]).collect(),
        poses.iter().map(|g| g.theta).collect(),
    ])
}

/// The three momentum components (Π, Px, Py) of a system on se(2).
fn momentum(t: &Trajectory) -> Result<[Vec<f64>; 3], String> {
    if t.coordinates.len() != 3 {
        return Err("the figures need a system on se(2)".into());
    }
    Ok([t.coordinate(0), t.coordinate(1), t.coordinate(2)])
}

fn draw_trajectory<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let [x, y, th] = path(t)?;
    let r = info.outline.as_ref().map_or(0.0, |o| {
        o.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max)
    });
    let (x0, x1) = range(x.iter().map(|v| v - r).chain(x.iter().map(|v| v + r)));
    let (y0, y1) = range(y.iter().map(|v| v - r).chain(y.iter().map(|v| v + r)));
    // Equal scales on both axes.
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let half = ((x1 - x0).max(y1 - y0)) / 2.0;
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!("Body path in the plane — {}", info.title),
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d((cx - half)..(cx + half), (cy - half)..(cy + half))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x (inertial frame)")
        .y_desc("y (inertial frame)")
        .draw()
        .map_err(err)?;
    if let Some(outline) = &info.outline {
        let k = (x.len() / 12).max(1);
        for i in (0..x.len()).step_by(k) {
            let (s, c) = th[i].sin_cos();
            let pts: Vec<(f64, f64)> = outline
                .iter()
                .chain(outline.first())
                .map(|p| {
                    let (u, v) = (p[0], p[1]);
                    (x[i] + c * u - s * v, y[i] + s * u + c * v)
                })
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(pts, BLACK.mix(0.5))))
                .map_err(err)?;
        }
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(err)?
            .label("body outline at intervals")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5)));
    }
    chart
        .draw_series(LineSeries::new(
            x.iter().copied().zip(y.iter().copied()),
            BLUE.stroke_width(2),
        ))
        .map_err(err)?
        .label("path of the conformal centre")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

fn draw_momentum<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let panels = root.split_evenly((2, 1));
    let time = t.times();
    let (t0, t1) = (time[0], *time.last().unwrap_or(&1.0));
    let names = [("Pi", "Π", RED), ("Px", "Px", BLUE), ("Py", "Py", GREEN)];
    let series: Vec<Vec<f64>> = momentum(t)?.into();
    let (y0, y1) = range(series.iter().flatten().copied());
    let mut chart = ChartBuilder::on(&panels[0])
        .caption(
            format!("Momentum in the body frame — {}", info.title),
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-12), y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("momentum")
        .draw()
        .map_err(err)?;
    for ((_, label, color), s) in names.iter().zip(&series) {
        let c = *color;
        chart
            .draw_series(LineSeries::new(
                time.iter().copied().zip(s.iter().copied()),
                c.stroke_width(2),
            ))
            .map_err(err)?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;

    let h = t.energies();
    let mut drifts = vec![("H", h)];
    if let Some(c) = t.casimir(0) {
        drifts.push(("C1 (Casimir)", c));
    }
    let rel: Vec<(&str, Vec<f64>)> = drifts
        .into_iter()
        .map(|(n, v)| {
            let v0 = v[0];
            let scale = if v0.abs() > 0.0 { v0.abs() } else { 1.0 };
            (n, v.iter().map(|x| (x - v0) / scale).collect())
        })
        .collect();
    let (d0, d1) = range(rel.iter().flat_map(|(_, v)| v.iter().copied()));
    let mut chart = ChartBuilder::on(&panels[1])
        .caption(
            "Relative drift of the energy and the Casimir",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(80)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-12), d0..d1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("(X(t) − X(0)) / |X(0)|")
        .y_label_formatter(&|v| format!("{v:.1e}"))
        .draw()
        .map_err(err)?;
    for ((label, v), color) in rel.iter().zip([MAGENTA, BLACK]) {
        chart
            .draw_series(LineSeries::new(
                time.iter().copied().zip(v.iter().copied()),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

fn draw_leaves<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let [pi, px, py] = momentum(t)?;
    let g = info.gamma;
    // The Casimir C = 2ΓΠ + Px² + Py²; its level sets meet the plane Py = 0 in the parabolas
    // Π = (C − Px²) / (2Γ) (for Γ = 0: the lines Px = ±√C).
    let c_now = 2.0 * g * pi[0] + px[0] * px[0] + py[0] * py[0];
    let pmax = px
        .iter()
        .chain(&py)
        .map(|v| v.abs())
        .fold(0.0, f64::max)
        .max(1e-3)
        * 1.6;
    let levels: Vec<f64> = (-3..=3)
        .map(|k| c_now + k as f64 * 0.35 * pmax * pmax)
        .collect();
    let mut curves: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
    for &c in &levels {
        let pts: Vec<(f64, f64)> = if g != 0.0 {
            (0..=200)
                .map(|q| {
                    let p = -pmax + 2.0 * pmax * q as f64 / 200.0;
                    (p, (c - p * p) / (2.0 * g))
                })
                .collect()
        } else {
            Vec::new()
        };
        curves.push((c, pts));
    }
    let (p0, p1) = (-pmax, pmax);
    let (q0, q1) = range(
        curves
            .iter()
            .flat_map(|(_, v)| v.iter().map(|p| p.1))
            .chain(pi.iter().copied()),
    );
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "Symplectic leaves ∩ (Π, Px)-plane: 2ΓΠ + ‖P‖² = C — {}",
                info.title
            ),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(p0..p1, q0..q1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("Px")
        .y_desc("Π")
        .draw()
        .map_err(err)?;
    for (k, (c, pts)) in curves.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let s = chart
            .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
            .map_err(err)?;
        s.label(format!("leaf C = {c:.3}")).legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
        });
    }
    chart
        .draw_series(
            px.iter()
                .zip(&pi)
                .step_by((px.len() / 400).max(1))
                .map(|(a, b)| Circle::new((*a, *b), 2, BLACK.filled())),
        )
        .map_err(err)?
        .label(format!("the motion, (Px, Π) along the run, C = {c_now:.3}"))
        .legend(|(x, y)| Circle::new((x + 10, y), 3, BLACK.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

/// Writes `trajectory`, `momentum` and `leaves` as SVG and PNG into `dir`; returns the paths.
/// The figures need a system on se(2) (its poses and its three momentum components).
pub fn write_figures(
    dir: &Path,
    t: &Trajectory,
    info: &FigureInfo,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let mut written = Vec::new();
    macro_rules! emit {
        ($name:literal, $size:expr, $draw:ident) => {{
            let p = dir.join(format!("{}{}.svg", info.prefix, $name));
            $draw(&SVGBackend::new(&p, $size).into_drawing_area(), t, info)?;
            written.push(p);
            let p = dir.join(format!("{}{}.png", info.prefix, $name));
            $draw(&BitMapBackend::new(&p, $size).into_drawing_area(), t, info)?;
            written.push(p);
        }};
    }
    emit!("trajectory", (900, 900), draw_trajectory);
    emit!("momentum", (1000, 900), draw_momentum);
    emit!("leaves", (1000, 800), draw_leaves);
    Ok(written)
}
