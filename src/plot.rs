//! Figures of a simulation, as SVG, antialiased PNG and PDF (plotters; the PNG is drawn at twice
//! the size and averaged down, the PDF by [`crate::pdf`]). For every system: the coordinates against time, and the relative drift
//! of H and of every Casimir. For a system on se(2) also the body's path in the plane with its
//! outline at intervals, and, when its magnetic term is a circulation Γ e_x*∧e_y*, the symplectic
//! leaves 2ΓΠ + ‖P‖² = C (surfaces of revolution about the Π axis) in the (‖P‖, Π) half-plane, on
//! which the motion lies on its own leaf. Legends stand beside the data, never over it.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_backend::{BackendColor, BackendCoord, DrawingErrorKind};

use crate::pdf::PdfBackend;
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
    /// For a system on se(2) whose magnetic term is Γ e_x*∧e_y* (Γ = 0 without one): Γ, which
    /// gives the leaves figure. `None` draws no leaves.
    pub gamma: Option<f64>,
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
    let size = lo.abs().max(hi.abs());
    if size > 0.0 && hi - lo <= 1e-12 * size {
        // A non-zero constant (to round-off): a window of ±5 % about it, whose ticks read as
        // distinct numbers.
        return (lo - 0.05 * size, hi + 0.05 * size);
    }
    // A drift within 10⁻¹² (relative to the values' size) is drawn flat in a window that wide.
    let pad = ((hi - lo) * 0.05).max(1e-12 * (1.0 + hi.abs()));
    (lo - pad, hi + pad)
}

/// A tick label: `0` for a value that is zero to the axis' resolution (never `-2.0e-28`), else
/// three significant digits, more where the ticks (about a tenth of `span` apart) need them to
/// differ, in scientific notation when small or large.
fn tick(v: f64, span: f64) -> String {
    if v.abs() <= span * 1e-9 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    let step = (span / 10.0).log10().floor() as i32;
    if v.abs() < 1e-3 || v.abs() >= 1e4 {
        let digits = (magnitude - step).clamp(2, 15) as usize;
        format!("{v:.digits$e}")
    } else {
        let digits = (2 - magnitude).max(-step).clamp(0, 15) as usize;
        format!("{v:.digits$}")
    }
}

/// The colours of up to 12 series, distinct and printable.
const COLORS: [RGBColor; 12] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(0, 0, 0),
    RGBColor(70, 70, 160),
];

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
enum Mark {
    Line,
    Dot,
}

/// A legend in its own area (beside the chart): one row per entry.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, RGBColor, Mark)],
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    let k = k as i32;
    let font = ("sans-serif", 15 * k).into_font();
    for (row, (label, color, mark)) in entries.iter().enumerate() {
        let y = (40 + 24 * row as i32) * k;
        let x = 8 * k;
        match mark {
            Mark::Line => area
                .draw(&PathElement::new(
                    vec![(x, y), (x + 22 * k, y)],
                    color.stroke_width(2 * k as u32),
                ))
                .map_err(err)?,
            Mark::Dot => area
                .draw(&Circle::new((x + 11 * k, y), 3 * k, color.filled()))
                .map_err(err)?,
        }
        area.draw(&Text::new(
            label.clone(),
            (x + 30 * k, y - 8 * k),
            font.clone(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// Splits off a legend column of `width` pixels (times `k`) at the right.
fn with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    width: u32,
    k: u32,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    let w = area.dim_in_pixel().0;
    area.split_horizontally(w.saturating_sub(width * k))
}

/// The intervals of time a run is thinned to for its figures
/// ([`lie::dynamics::simulate::Simulation::run_decimated`]):
/// more than the pixel columns of the widest plot (1100 px at twice the scale, less the legend).
pub const COLUMNS: usize = 2000;

/// A time series thinned for a plot of [`COLUMNS`] columns: in each interval of time the points
/// of its least and greatest value, in time order, and the series' first and last points; every
/// point where an interval holds two or fewer.
fn thin(time: &[f64], v: &[f64]) -> Vec<(f64, f64)> {
    let (Some(&t0), Some(&t1)) = (time.first(), time.last()) else {
        return Vec::new();
    };
    let span = t1 - t0;
    let column = |t: f64| {
        let f = if span > 0.0 { (t - t0) / span } else { 0.0 };
        ((f * COLUMNS as f64) as usize).min(COLUMNS - 1)
    };
    let mut keep: Vec<usize> = vec![0];
    let mut i = 0;
    while i < time.len() {
        let c = column(time[i]);
        let (mut lo, mut hi, mut j) = (i, i, i);
        while j < time.len() && column(time[j]) == c {
            if v[j] < v[lo] {
                lo = j;
            }
            if v[j] > v[hi] {
                hi = j;
            }
            j += 1;
        }
        keep.extend([lo.min(hi), lo.max(hi)]);
        i = j;
    }
    keep.push(time.len() - 1);
    keep.dedup();
    keep.into_iter().map(|k| (time[k], v[k])).collect()
}

/// The poses' `x`, `y` and `θ`.
fn path(t: &Trajectory) -> Result<[Vec<f64>; 3], String> {
    let poses = t
        .poses()
        .ok_or("the trajectory has no poses: the path needs a system on se(2)")?;
    Ok([
        poses.iter().map(|g| g.x[0]).collect(),
        poses.iter().map(|g| g.x[1]).collect(),
        poses.iter().map(|g| g.theta).collect(),
    ])
}

fn draw_trajectory<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (plot, side) = with_legend(root, 230, k);
    let [x, y, th] = path(t)?;
    let r = info.outline.as_ref().map_or(0.0, |o| {
        o.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max)
    });
    let (x0, x1) = range(x.iter().map(|v| v - r).chain(x.iter().map(|v| v + r)));
    let (y0, y1) = range(y.iter().map(|v| v - r).chain(y.iter().map(|v| v + r)));
    // Equal scales on both axes.
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let half = ((x1 - x0).max(y1 - y0)) / 2.0;
    let mut chart = ChartBuilder::on(&plot)
        .caption(
            format!("The body's path in the plane — {}", info.title),
            ("sans-serif", 20 * k),
        )
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(55 * k)
        .build_cartesian_2d((cx - half)..(cx + half), (cy - half)..(cy + half))
        .map_err(err)?;
    let span = 2.0 * half;
    chart
        .configure_mesh()
        .x_desc("x (inertial frame)")
        .y_desc("y (inertial frame)")
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, span))
        .y_label_formatter(&|v| tick(*v, span))
        .draw()
        .map_err(err)?;
    let mut entries = Vec::new();
    if let Some(outline) = &info.outline {
        let step = (x.len() / 12).max(1);
        for i in (0..x.len()).step_by(step) {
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
                .draw_series(std::iter::once(PathElement::new(
                    pts,
                    RGBColor(110, 110, 110).stroke_width(k),
                )))
                .map_err(err)?;
        }
        entries.push((
            "body outline at intervals".to_string(),
            RGBColor(110, 110, 110),
            Mark::Line,
        ));
    }
    chart
        .draw_series(LineSeries::new(
            x.iter().copied().zip(y.iter().copied()),
            COLORS[1].stroke_width(2 * k),
        ))
        .map_err(err)?;
    entries.push((
        "path of the conformal centre".to_string(),
        COLORS[1],
        Mark::Line,
    ));
    legend(&side, &entries, k)?;
    root.present().map_err(err)
}

/// The coordinates against time, and the relative drift of H and of every Casimir.
/// The path in space of a body on se(3), `x(t) = ∫ R v dt`.
fn draw_path3<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (plot, side) = with_legend(root, 230, k);
    let poses = t
        .poses3()
        .ok_or("the trajectory has no poses in space: the path needs a system on se(3)")?;
    let pts: Vec<[f64; 3]> = poses.iter().map(|g| g.x).collect();
    let r: Vec<(f64, f64)> = (0..3).map(|i| range(pts.iter().map(|p| p[i]))).collect();
    // Equal scales on the three axes.
    let half = r.iter().map(|(a, b)| (b - a) / 2.0).fold(1e-9, f64::max);
    let c: Vec<f64> = r.iter().map(|(a, b)| (a + b) / 2.0).collect();
    let mut chart = ChartBuilder::on(&plot)
        .caption(
            format!("The body's path in space — {}", info.title),
            ("sans-serif", 20 * k),
        )
        .margin(12 * k)
        .build_cartesian_3d(
            (c[0] - half)..(c[0] + half),
            (c[2] - half)..(c[2] + half),
            (c[1] - half)..(c[1] + half),
        )
        .map_err(err)?;
    chart.with_projection(|mut pb| {
        pb.yaw = 0.6;
        pb.pitch = 0.35;
        pb.scale = 0.85;
        pb.into_matrix()
    });
    let span = 2.0 * half;
    chart
        .configure_axes()
        .label_style(("sans-serif", 12 * k))
        .x_formatter(&|v| tick(*v, span))
        .y_formatter(&|v| tick(*v, span))
        .z_formatter(&|v| tick(*v, span))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            pts.iter().map(|p| (p[0], p[2], p[1])),
            COLORS[1].stroke_width(2 * k),
        ))
        .map_err(err)?;
    legend(
        &side,
        &[
            (
                "x across, y in depth, z up".to_string(),
                RGBColor(255, 255, 255),
                Mark::Dot,
            ),
            ("x(t) = ∫ R v dt".to_string(), COLORS[1], Mark::Line),
        ],
        k,
    )?;
    root.present().map_err(err)
}

fn draw_coordinates<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let panels = root.split_evenly((2, 1));
    let time = t.times();
    let (t0, t1) = (time[0], *time.last().unwrap_or(&1.0));
    let t1 = t1.max(t0 + 1e-12);
    let n = t.coordinates.len();
    let series: Vec<Vec<f64>> = (0..n).map(|i| t.coordinate(i)).collect();
    let (y0, y1) = range(series.iter().flatten().copied());
    let (plot, side) = with_legend(&panels[0], 200, k);
    let mut chart = ChartBuilder::on(&plot)
        .caption(
            format!("The coordinates against time — {}", info.title),
            ("sans-serif", 20 * k),
        )
        .margin(10 * k)
        .x_label_area_size(35 * k)
        .y_label_area_size(60 * k)
        .build_cartesian_2d(t0..t1, y0..y1)
        .map_err(err)?;
    let (ts, ys) = (t1 - t0, y1 - y0);
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("coordinate")
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, ts))
        .y_label_formatter(&|v| tick(*v, ys))
        .draw()
        .map_err(err)?;
    let mut entries = Vec::new();
    for (i, s) in series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        chart
            .draw_series(LineSeries::new(thin(&time, s), c.stroke_width(2 * k)))
            .map_err(err)?;
        entries.push((t.coordinates[i].clone(), c, Mark::Line));
    }
    legend(&side, &entries, k)?;

    let mut drifts = vec![("H".to_string(), t.energies())];
    for c in 0..t.casimir_count {
        if let Some(v) = t.casimir(c) {
            drifts.push((format!("{} (Casimir)", t.casimir_names[c]), v));
        }
    }
    let rel: Vec<(String, Vec<f64>)> = drifts
        .into_iter()
        .map(|(n, v)| {
            let v0 = v[0];
            if v0.abs() > 0.0 {
                (n, v.iter().map(|x| (x - v0) / v0.abs()).collect())
            } else {
                // Nothing to divide by: the drift itself, and the legend says so.
                (format!("{n} (X(0) = 0: X(t))"), v.clone())
            }
        })
        .collect();
    let (d0, d1) = range(rel.iter().flat_map(|(_, v)| v.iter().copied()));
    let (plot, side) = with_legend(&panels[1], 200, k);
    let what = if t.casimir_count == 0 {
        "the energy H".to_string()
    } else {
        format!(
            "H and the Casimir{} {}",
            if t.casimir_count > 1 { "s" } else { "" },
            t.casimir_names.join(", ")
        )
    };
    let mut chart = ChartBuilder::on(&plot)
        .caption(
            format!("Relative drift of {what}, (X(t) − X(0)) / |X(0)|"),
            ("sans-serif", 20 * k),
        )
        .margin(10 * k)
        .x_label_area_size(35 * k)
        .y_label_area_size(80 * k)
        .build_cartesian_2d(t0..t1, d0..d1)
        .map_err(err)?;
    let ds = d1 - d0;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("relative drift")
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, ts))
        .y_label_formatter(&|v| tick(*v, ds))
        .draw()
        .map_err(err)?;
    let mut entries = Vec::new();
    for (i, (label, v)) in rel.iter().enumerate() {
        let c = if i == 0 {
            RGBColor(0, 0, 0)
        } else {
            COLORS[(i - 1) % COLORS.len()]
        };
        chart
            .draw_series(LineSeries::new(thin(&time, v), c.stroke_width(2 * k)))
            .map_err(err)?;
        entries.push((label.clone(), c, Mark::Line));
    }
    legend(&side, &entries, k)?;
    root.present().map_err(err)
}

fn draw_leaves<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    t: &Trajectory,
    info: &FigureInfo,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let g = info.gamma.unwrap_or(0.0);
    let (pi, px, py) = (t.coordinate(0), t.coordinate(1), t.coordinate(2));
    // ρ = ‖P‖: the leaves 2ΓΠ + ρ² = C are surfaces of revolution about the Π axis, so the
    // half-plane (ρ, Π) shows each as one curve, and the motion lies on the curve of its own C.
    let rho: Vec<f64> = px.iter().zip(&py).map(|(a, b)| a.hypot(*b)).collect();
    let c_now = 2.0 * g * pi[0] + rho[0] * rho[0];
    let rmax = rho.iter().copied().fold(0.0, f64::max).max(1e-3) * 1.5;
    let step = 0.35 * rmax * rmax;
    // Levels around the motion's; with Γ = 0 the leaves are the cylinders ρ = √C, so only C > 0.
    let levels: Vec<f64> = (-3..=3)
        .map(|q| c_now + q as f64 * step)
        .filter(|c| g != 0.0 || *c > 0.0)
        .collect();
    let curves: Vec<(f64, Vec<(f64, f64)>)> = levels
        .iter()
        .map(|&c| {
            let pts = if g != 0.0 {
                (0..=200)
                    .map(|q| {
                        let r = rmax * q as f64 / 200.0;
                        (r, (c - r * r) / (2.0 * g))
                    })
                    .collect()
            } else {
                Vec::new()
            };
            (c, pts)
        })
        .collect();
    let (q0, q1) = range(
        curves
            .iter()
            .flat_map(|(_, v)| v.iter().map(|p| p.1))
            .chain(pi.iter().copied()),
    );
    let (plot, side) = with_legend(root, 300, k);
    let title = if g != 0.0 {
        format!(
            "Symplectic leaves 2ΓΠ + ‖P‖² = C in the (‖P‖, Π) half-plane — {}",
            info.title
        )
    } else {
        format!(
            "Symplectic leaves ‖P‖² = C (Γ = 0: cylinders about the Π axis) — {}",
            info.title
        )
    };
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, ("sans-serif", 18 * k))
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(60 * k)
        .build_cartesian_2d(0.0..rmax, q0..q1)
        .map_err(err)?;
    let qs = q1 - q0;
    chart
        .configure_mesh()
        .x_desc("‖P‖ = √(Px² + Py²)")
        .y_desc("Π")
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, rmax))
        .y_label_formatter(&|v| tick(*v, qs))
        .draw()
        .map_err(err)?;
    let mut entries = Vec::new();
    for (i, (c, pts)) in curves.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        if g != 0.0 {
            chart
                .draw_series(LineSeries::new(
                    pts.iter().copied(),
                    color.stroke_width(2 * k),
                ))
                .map_err(err)?;
        } else {
            let r = c.sqrt();
            chart
                .draw_series(LineSeries::new(
                    [(r, q0), (r, q1)],
                    color.stroke_width(2 * k),
                ))
                .map_err(err)?;
        }
        entries.push((format!("leaf C = {}", tick(*c, step)), color, Mark::Line));
    }
    chart
        .draw_series(
            rho.iter()
                .zip(&pi)
                .step_by((rho.len() / 400).max(1))
                .map(|(a, b)| Circle::new((*a, *b), 2 * k, BLACK.filled())),
        )
        .map_err(err)?;
    entries.push((
        format!("the motion (‖P‖, Π), C = {}", tick(c_now, step)),
        RGBColor(0, 0, 0),
        Mark::Dot,
    ));
    legend(&side, &entries, k)?;
    root.present().map_err(err)
}

/// Draws a figure as an antialiased PNG: at twice the size into memory, averaged down 2 × 2.
/// Whether the figures' built-in font (DejaVu Sans) has a glyph for `c`.
fn font_has(c: char) -> bool {
    static FONT: std::sync::OnceLock<Option<ab_glyph::FontRef<'static>>> =
        std::sync::OnceLock::new();
    FONT.get_or_init(|| ab_glyph::FontRef::try_from_slice(dejavu::sans::regular()).ok())
        .as_ref()
        .is_some_and(|f| ab_glyph::Font::glyph_id(f, c).0 != 0)
}

/// A bitmap whose text is what its font can draw ([`crate::glyphs::shown`]): a name the font has
/// no glyph for is written in plain letters or `U+XXXX`, not as boxes. Everything else is the
/// bitmap's own drawing.
struct Shown<'a>(BitMapBackend<'a>);

impl DrawingBackend for Shown<'_> {
    type ErrorType = <BitMapBackend<'static> as DrawingBackend>::ErrorType;
    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_pixel(point, color)
    }
    fn draw_line<S: plotters_backend::BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_line(from, to, style)
    }
    fn draw_rect<S: plotters_backend::BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }
    /// A line wider than a pixel is drawn segment by segment, each its own quadrilateral with a
    /// disc at every joint: plotters makes one polygon of the whole path, whose inner corner at a
    /// sharp turn lies far along the turn (a thinned series turns almost back on itself in every
    /// pixel column, and those corners streaked the whole image).
    fn draw_path<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let width = style.stroke_width();
        let color = style.color();
        if width <= 1 || color.alpha == 0.0 {
            return self.0.draw_path(path, style);
        }
        let points: Vec<BackendCoord> = path.into_iter().collect();
        let r = f64::from(width) / 2.0;
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
            let length = dx.hypot(dy);
            if length == 0.0 {
                continue;
            }
            let (nx, ny) = (-dy / length * r, dx / length * r);
            let corner = |p: BackendCoord, side: f64| {
                (
                    (f64::from(p.0) + side * nx).round() as i32,
                    (f64::from(p.1) + side * ny).round() as i32,
                )
            };
            let quad = [
                corner(a, 1.0),
                corner(b, 1.0),
                corner(b, -1.0),
                corner(a, -1.0),
            ];
            self.0.fill_polygon(quad, &color)?;
        }
        if points.len() > 2 {
            for p in &points[1..points.len() - 1] {
                self.0.draw_circle(*p, width / 2, &color, true)?;
            }
        }
        Ok(())
    }
    fn draw_circle<S: plotters_backend::BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.fill_polygon(vert, style)
    }
    fn draw_text<TStyle: plotters_backend::BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0
            .draw_text(&crate::glyphs::shown(text, font_has), style, pos)
    }
    fn estimate_text_size<TStyle: plotters_backend::BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        self.0
            .estimate_text_size(&crate::glyphs::shown(text, font_has), style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.blit_bitmap(pos, size, src)
    }
}

/// Draws one figure into `dir/NAME.svg`, `NAME.png` (at twice the scale) and `NAME.pdf`; the
/// expression draws on `area` at scale `k`. Evaluates to the three paths; `?` on failure.
macro_rules! three_formats {
    ($dir:expr, $name:expr, $size:expr, |$area:ident, $k:ident| $draw:expr) => {{
        let (dir, name, size): (&Path, String, (u32, u32)) = ($dir, $name, $size);
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
        register_fonts();
        let svg = dir.join(format!("{name}.svg"));
        {
            let $area = &SVGBackend::new(&svg, size).into_drawing_area();
            let $k = 1;
            $draw?;
        }
        let png_path = dir.join(format!("{name}.png"));
        png(&png_path, size, |$area| {
            let $k = 2;
            $draw
        })?;
        let pdf = dir.join(format!("{name}.pdf"));
        {
            let $area = &PdfBackend::new(&pdf, size).into_drawing_area();
            let $k = 1;
            $draw?;
        }
        vec![svg, png_path, pdf]
    }};
}

fn png(path: &Path, (w, h): (u32, u32), draw: impl Fn(&DrawingArea<Shown, Shift>) -> Res) -> Res {
    let mut big = vec![0u8; (4 * w * h * 3) as usize];
    {
        let area = Shown(BitMapBackend::with_buffer(&mut big, (2 * w, 2 * h))).into_drawing_area();
        draw(&area)?;
    }
    let mut small = vec![0u8; (w * h * 3) as usize];
    let row = (2 * w * 3) as usize;
    for y in 0..h as usize {
        for x in 0..w as usize {
            for c in 0..3 {
                let at =
                    |dy: usize, dx: usize| big[(2 * y + dy) * row + (2 * x + dx) * 3 + c] as u32;
                let s = at(0, 0) + at(0, 1) + at(1, 0) + at(1, 1);
                small[(y * w as usize + x) * 3 + c] = ((s + 2) / 4) as u8;
            }
        }
    }
    write_png(path, (w, h), &small)
}

/// Encodes RGB pixels as a PNG file (8 bits per channel, no other chunks, so the same pixels give
/// the same bytes).
fn write_png(path: &Path, (w, h): (u32, u32), rgb: &[u8]) -> Res {
    let cannot = |e: &dyn std::fmt::Display| format!("cannot write `{}`: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| cannot(&e))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    // Each row filtered as suits it best: a figure is mostly flat colour, and the files are a
    // fifth to a seventh of the size with one filter for every row, at about the same speed.
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    encoder.set_compression(png::Compression::Default);
    let mut writer = encoder.write_header().map_err(|e| cannot(&e))?;
    writer.write_image_data(rgb).map_err(|e| cannot(&e))?;
    writer.finish().map_err(|e| cannot(&e))
}

/// Makes the figures' one font family, `sans-serif`, DejaVu Sans, built into the program: the
/// figures look the same on every machine and need no font installed. The figures use its regular
/// style only; another style asked for falls back to it.
fn register_fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font, checked by a test.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// Writes the figures of a run as SVG, PNG and PDF into `dir`; returns the paths: `coordinates` for
/// every system, and for a system on se(2) `trajectory` and (with `info.gamma`) `leaves`.
pub fn write_figures(
    dir: &Path,
    t: &Trajectory,
    info: &FigureInfo,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    register_fonts();
    let mut written = Vec::new();
    macro_rules! emit {
        ($name:literal, $size:expr, $draw:ident) => {{
            let name = format!("{}{}", info.prefix, $name);
            written.extend(three_formats!(dir, name, $size, |area, k| $draw(
                area, t, info, k
            )));
        }};
    }
    emit!("coordinates", (1100, 900), draw_coordinates);
    if t.has_pose3 {
        emit!("trajectory", (1100, 900), draw_path3);
    }
    if t.has_pose {
        emit!("trajectory", (1100, 900), draw_trajectory);
        if info.gamma.is_some() && t.coordinates.len() == 3 {
            emit!("leaves", (1200, 800), draw_leaves);
        }
    }
    Ok(written)
}

fn verdict_color(v: &str) -> RGBColor {
    match v {
        "nonlinearly stable" => RGBColor(44, 160, 44),
        "spectrally stable" => RGBColor(31, 119, 180),
        "unstable" => RGBColor(214, 39, 40),
        _ => RGBColor(127, 127, 127),
    }
}

fn draw_portrait<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &crate::portrait::Portrait,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (plot, side) = with_legend(root, 260, k);
    // The first coordinate stands up (plotters' y axis), the second runs across, the third in
    // depth: the circulation leaves, paraboloids about the Π axis, open downwards.
    let [(u0, u1), (x0, x1), (z0, z1)] = p.bounds;
    let mut chart = ChartBuilder::on(&plot)
        .caption(&p.title, ("sans-serif", 18 * k))
        .margin(10 * k)
        .build_cartesian_3d(x0..x1, u0..u1, z0..z1)
        .map_err(err)?;
    chart.with_projection(|mut pb| {
        pb.yaw = 0.6;
        pb.pitch = 0.35;
        pb.scale = 0.85;
        pb.into_matrix()
    });
    let (xs, us, zs) = (x1 - x0, u1 - u0, z1 - z0);
    chart
        .configure_axes()
        .label_style(("sans-serif", 12 * k))
        .x_formatter(&|v| tick(*v, xs))
        .y_formatter(&|v| tick(*v, us))
        .z_formatter(&|v| tick(*v, zs))
        .draw()
        .map_err(err)?;
    let to = |q: &[f64; 3]| (q[1], q[0], q[2]);
    chart
        .draw_series(
            p.cloud
                .iter()
                .map(|q| Circle::new(to(q), k, RGBColor(160, 160, 160).mix(0.5).filled())),
        )
        .map_err(err)?;
    for (i, c) in p.curves.iter().enumerate() {
        let color = if i == 0 {
            RGBColor(0, 0, 0)
        } else {
            RGBColor(70, 70, 160)
        };
        chart
            .draw_series(LineSeries::new(
                c.iter().map(to),
                color.stroke_width(if i == 0 { 2 * k } else { k }),
            ))
            .map_err(err)?;
    }
    chart
        .draw_series(
            p.equilibria
                .iter()
                .map(|(q, v)| Circle::new(to(q), 5 * k, verdict_color(v).filled())),
        )
        .map_err(err)?;
    let mut entries = vec![
        (
            format!(
                "{} up, {} across, {} in depth",
                p.names[0], p.names[1], p.names[2]
            ),
            RGBColor(255, 255, 255),
            Mark::Dot,
        ),
        (
            "the leaf (points of it)".to_string(),
            RGBColor(160, 160, 160),
            Mark::Dot,
        ),
        (
            "the motion from the initial point".to_string(),
            RGBColor(0, 0, 0),
            Mark::Line,
        ),
        (
            "other motions on the leaf".to_string(),
            RGBColor(70, 70, 160),
            Mark::Line,
        ),
    ];
    for v in ["nonlinearly stable", "spectrally stable", "unstable"] {
        let n = p.equilibria.iter().filter(|(_, w)| w == v).count();
        if n > 0 {
            entries.push((
                format!("equilibrium: {v} ({n})"),
                verdict_color(v),
                Mark::Dot,
            ));
        }
    }
    legend(&side, &entries, k)?;
    root.present().map_err(err)
}

/// Writes `portrait.svg`, `portrait.png` and `portrait.pdf` (with `prefix`) into `dir`; returns the paths.
pub fn write_portrait(
    dir: &Path,
    prefix: &str,
    p: &crate::portrait::Portrait,
) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        format!("{prefix}portrait"),
        (1200, 900),
        |area, k| draw_portrait(area, p, k)
    ))
}

/// A Poincaré section drawn: the crossings as points in two coordinates.
pub struct SectionFigure {
    /// The title: the system and the level set.
    pub title: String,
    /// The two coordinates' names, across and up.
    pub axes: [String; 2],
    /// The crossings, one set of points per run.
    pub points: Vec<Vec<(f64, f64)>>,
}

fn draw_section<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &SectionFigure, k: u32) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let all = || f.points.iter().flatten();
    let (x0, x1) = range(all().map(|p| p.0));
    let (y0, y1) = range(all().map(|p| p.1));
    let mut chart = ChartBuilder::on(root)
        .caption(&f.title, ("sans-serif", 18 * k))
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(60 * k)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    let (xs, ys) = (x1 - x0, y1 - y0);
    chart
        .configure_mesh()
        .x_desc(f.axes[0].as_str())
        .y_desc(f.axes[1].as_str())
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, xs))
        .y_label_formatter(&|v| tick(*v, ys))
        .draw()
        .map_err(err)?;
    for (r, run) in f.points.iter().enumerate() {
        let color = COLORS[r % COLORS.len()];
        chart
            .draw_series(
                run.iter()
                    .map(|&(x, y)| Circle::new((x, y), k + 1, color.filled())),
            )
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// The convergence of a Lyapunov exponent drawn: the estimate against t.
pub struct ConvergenceFigure {
    /// The title: the system, the exponent and the method.
    pub title: String,
    /// The renormalization times.
    pub times: Vec<f64>,
    /// The estimate at each.
    pub estimates: Vec<f64>,
}

fn draw_convergence<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &ConvergenceFigure,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (x0, x1) = range(f.times.iter().copied());
    let (y0, y1) = range(f.estimates.iter().copied().chain([0.0]));
    let mut chart = ChartBuilder::on(root)
        .caption(&f.title, ("sans-serif", 16 * k))
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(70 * k)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    let (xs, ys) = (x1 - x0, y1 - y0);
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("estimate")
        .label_style(("sans-serif", 13 * k))
        .axis_desc_style(("sans-serif", 15 * k))
        .x_label_formatter(&|v| tick(*v, xs))
        .y_label_formatter(&|v| tick(*v, ys))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            thin(&f.times, &f.estimates),
            COLORS[0].stroke_width(k),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            [(x0, 0.0), (x1, 0.0)],
            BLACK.mix(0.4).stroke_width(k),
        ))
        .map_err(err)?;
    root.present().map_err(err)
}

/// Writes the convergence figure as `lyapunov.svg`, `.png` and `.pdf` in `dir`.
pub fn write_lyapunov(dir: &Path, f: &ConvergenceFigure) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        "lyapunov".to_string(),
        (1000, 600),
        |area, k| draw_convergence(area, f, k)
    ))
}

/// A branch of equilibria drawn: a coordinate against the varied quantity coloured by verdict,
/// the real and the imaginary parts of the eigenvalues below, the bifurcations marked and named.
pub struct BranchFigure<'a> {
    /// The title.
    pub title: String,
    /// The varied quantity's name.
    pub parameter: String,
    /// The branch.
    pub branch: &'a lie::dynamics::continuation::Branch,
    /// The coordinates' names.
    pub coordinates: &'a [String],
}

fn draw_branch<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &BranchFigure, k: u32) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let b = f.branch;
    let (x0, x1) = range(b.points.iter().map(|p| p.value));
    let n = f.coordinates.len();
    // The coordinate that changes most along the branch (the first on a tie), other than the
    // varied one where another changes at all.
    let spread = |i: usize| {
        let (lo, hi) = b
            .points
            .iter()
            .map(|p| p.point[i])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let d = hi - lo;
        // A change within round-off of the values is none.
        if d > 1e-9 * lo.abs().max(hi.abs()) {
            d
        } else {
            0.0
        }
    };
    let most = |skip: Option<usize>| {
        (0..n)
            .filter(|&i| Some(i) != skip)
            .max_by(|&i, &j| spread(i).total_cmp(&spread(j)).then(j.cmp(&i)))
    };
    let varied = f.coordinates.iter().position(|c| *c == f.parameter);
    let shown = match most(varied) {
        Some(i) if varied.is_none() || spread(i) > 0.0 => i,
        _ => most(None).unwrap_or(0),
    };
    let panels = root
        .margin(8 * k, 0, 0, 0)
        .titled(&f.title, ("sans-serif", 16 * k))
        .map_err(err)?
        .split_evenly((3, 1));
    let values: [Vec<(f64, f64, RGBColor)>; 3] = [
        b.points
            .iter()
            .map(|p| (p.value, p.point[shown], verdict_color(p.verdict.as_str())))
            .collect(),
        b.points
            .iter()
            .flat_map(|p| {
                let c = verdict_color(p.verdict.as_str());
                p.eigenvalues.iter().map(move |e| (p.value, e.0, c))
            })
            .collect(),
        b.points
            .iter()
            .flat_map(|p| {
                let c = verdict_color(p.verdict.as_str());
                p.eigenvalues.iter().map(move |e| (p.value, e.1, c))
            })
            .collect(),
    ];
    let labels = [
        f.coordinates[shown].clone(),
        "Re λ".to_string(),
        "Im λ".to_string(),
    ];
    for (panel, (series, label)) in panels.iter().zip(values.iter().zip(&labels)) {
        let (y0, y1) = range(series.iter().map(|v| v.1).chain([0.0]));
        let mut chart = ChartBuilder::on(panel)
            .margin(10 * k)
            .x_label_area_size(30 * k)
            .y_label_area_size(70 * k)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        chart
            .configure_mesh()
            .x_desc(f.parameter.as_str())
            .y_desc(label.as_str())
            .label_style(("sans-serif", 12 * k))
            .axis_desc_style(("sans-serif", 14 * k))
            .x_label_formatter(&|v| tick(*v, xs))
            .y_label_formatter(&|v| tick(*v, ys))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(
                series
                    .iter()
                    .map(|&(x, y, c)| Circle::new((x, y), k + 1, c.filled())),
            )
            .map_err(err)?;
        for bif in &b.bifurcations {
            chart
                .draw_series(LineSeries::new(
                    [(bif.value, y0), (bif.value, y1)],
                    BLACK.mix(0.5).stroke_width(k),
                ))
                .map_err(err)?;
        }
        if label == &labels[0] {
            // Changes at one place (a fold that is a branch point) share one label.
            let mut labelled: Vec<(f64, Vec<&str>)> = Vec::new();
            for bif in &b.bifurcations {
                match labelled
                    .iter_mut()
                    .find(|(v, _)| (v - bif.value).abs() <= 1e-9 * xs.max(f64::MIN_POSITIVE))
                {
                    Some((_, names)) => names.push(bif.kind.as_str()),
                    None => labelled.push((bif.value, vec![bif.kind.as_str()])),
                }
            }
            for (value, names) in labelled {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{} at {}", names.join(", "), tick(value, xs / 100.0)),
                        (value, y1),
                        ("sans-serif", 12 * k).into_font(),
                    )))
                    .map_err(err)?;
            }
        }
    }
    root.present().map_err(err)
}

/// Writes the branch's diagram as `branch.svg`, `.png` and `.pdf` in `dir`.
pub fn write_branch(dir: &Path, f: &BranchFigure) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        "branch".to_string(),
        (1000, 1000),
        |area, k| draw_branch(area, f, k)
    ))
}

/// A stability diagram: several branches of equilibria in a plane of two of their quantities,
/// each point coloured by its verdict, and the bifurcations marked and named.
pub struct StabilityDiagram {
    /// The title.
    pub title: String,
    /// The horizontal axis's name.
    pub x_label: String,
    /// The vertical axis's name.
    pub y_label: String,
    /// Each branch's points: (x, y, verdict).
    pub branches: Vec<Vec<(f64, f64, &'static str)>>,
    /// The bifurcations: (x, y, name).
    pub marks: Vec<(f64, f64, String)>,
}

fn draw_stability<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &StabilityDiagram,
    k: u32,
) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let all = || f.branches.iter().flatten();
    let (x0, x1) = range(all().map(|p| p.0));
    let (y0, y1) = range(all().map(|p| p.1));
    let (xs, ys) = (x1 - x0, y1 - y0);
    let (x0, x1, y0, y1) = (
        x0 - 0.05 * xs,
        x1 + 0.05 * xs,
        y0 - 0.05 * ys,
        y1 + 0.05 * ys,
    );
    let mut chart = ChartBuilder::on(root)
        .caption(&f.title, ("sans-serif", 16 * k))
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(70 * k)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(f.x_label.as_str())
        .y_desc(f.y_label.as_str())
        .label_style(("sans-serif", 12 * k))
        .axis_desc_style(("sans-serif", 14 * k))
        .x_label_formatter(&|v| tick(*v, xs))
        .y_label_formatter(&|v| tick(*v, ys))
        .draw()
        .map_err(err)?;
    for b in &f.branches {
        chart
            .draw_series(b.windows(2).map(|w| {
                PathElement::new(
                    vec![(w[0].0, w[0].1), (w[1].0, w[1].1)],
                    verdict_color(w[1].2).stroke_width(2 * k),
                )
            }))
            .map_err(err)?;
        chart
            .draw_series(
                b.iter()
                    .map(|&(x, y, v)| Circle::new((x, y), k + 1, verdict_color(v).filled())),
            )
            .map_err(err)?;
    }
    for (x, y, name) in &f.marks {
        chart
            .draw_series(std::iter::once(Circle::new(
                (*x, *y),
                4 * k,
                BLACK.stroke_width(k),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                name.clone(),
                (*x + 0.01 * xs, *y + 0.03 * ys),
                ("sans-serif", 12 * k).into_font(),
            )))
            .map_err(err)?;
    }
    for (i, v) in ["nonlinearly stable", "spectrally stable", "unstable"]
        .iter()
        .enumerate()
    {
        let at = (
            x0 + 0.72 * (x1 - x0),
            y1 - (0.05 + 0.05 * i as f64) * (y1 - y0),
        );
        chart
            .draw_series(std::iter::once(Circle::new(
                at,
                3 * k,
                verdict_color(v).filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                v.to_string(),
                (at.0 + 0.02 * (x1 - x0), at.1),
                ("sans-serif", 12 * k).into_font(),
            )))
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// Writes the stability diagram as `stability.svg`, `.png` and `.pdf` in `dir`.
pub fn write_stability(dir: &Path, f: &StabilityDiagram) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        "stability".to_string(),
        (1000, 800),
        |area, k| draw_stability(area, f, k)
    ))
}

/// How a cell of a region figure is judged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Judged {
    /// The condition holds: spectrally stable.
    Stable,
    /// It fails: unstable.
    Unstable,
    /// The point is no equilibrium there.
    NoEquilibrium,
    /// Outside the condition's assumptions (a name in a denominator not positive).
    Outside,
}

/// The plane of two names, each cell shaded by its judgement, and the boundaries as curves.
pub struct RegionFigure {
    /// The title.
    pub title: String,
    /// The horizontal name.
    pub x_name: String,
    /// The vertical name.
    pub y_name: String,
    /// The horizontal range.
    pub x_range: (f64, f64),
    /// The vertical range.
    pub y_range: (f64, f64),
    /// The cells, row `j` (bottom first) and column `i`.
    pub cells: Vec<Vec<Judged>>,
    /// The boundary's segments.
    pub segments: Vec<[(f64, f64); 2]>,
}

fn judged_color(j: Judged) -> RGBColor {
    match j {
        Judged::Stable => RGBColor(186, 228, 179),
        Judged::Unstable => RGBColor(252, 187, 161),
        Judged::NoEquilibrium => RGBColor(230, 230, 230),
        Judged::Outside => RGBColor(255, 255, 255),
    }
}

fn draw_region<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &RegionFigure, k: u32) -> Res
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let ((x0, x1), (y0, y1)) = (f.x_range, f.y_range);
    let (xs, ys) = (x1 - x0, y1 - y0);
    let mut chart = ChartBuilder::on(root)
        .caption(&f.title, ("sans-serif", 16 * k))
        .margin(12 * k)
        .x_label_area_size(40 * k)
        .y_label_area_size(70 * k)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    let rows = f.cells.len().max(1);
    let cols = f.cells.first().map_or(1, |r| r.len().max(1));
    let (dx, dy) = (xs / cols as f64, ys / rows as f64);
    chart
        .draw_series(f.cells.iter().enumerate().flat_map(|(j, row)| {
            row.iter().enumerate().map(move |(i, c)| {
                let (a, b) = (x0 + i as f64 * dx, y0 + j as f64 * dy);
                Rectangle::new([(a, b), (a + dx, b + dy)], judged_color(*c).filled())
            })
        }))
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(f.x_name.as_str())
        .y_desc(f.y_name.as_str())
        .label_style(("sans-serif", 12 * k))
        .axis_desc_style(("sans-serif", 14 * k))
        .x_label_formatter(&|v| tick(*v, xs))
        .y_label_formatter(&|v| tick(*v, ys))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(
            f.segments
                .iter()
                .map(|s| PathElement::new(vec![s[0], s[1]], BLACK.stroke_width(2 * k))),
        )
        .map_err(err)?;
    let present = |j: Judged| f.cells.iter().flatten().any(|c| *c == j);
    let legend: Vec<(Judged, &str)> = [
        (Judged::Stable, "spectrally stable"),
        (Judged::Unstable, "unstable"),
        (Judged::NoEquilibrium, "not an equilibrium"),
        (Judged::Outside, "outside the assumptions"),
    ]
    .into_iter()
    .filter(|(j, _)| present(*j))
    .collect();
    for (i, (j, label)) in legend.iter().enumerate() {
        let at = (x0 + 0.03 * xs, y1 - (0.05 + 0.06 * i as f64) * ys);
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [at, (at.0 + 0.03 * xs, at.1 - 0.035 * ys)],
                judged_color(*j).filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [at, (at.0 + 0.03 * xs, at.1 - 0.035 * ys)],
                BLACK.stroke_width(k),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                label.to_string(),
                (at.0 + 0.04 * xs, at.1),
                ("sans-serif", 13 * k).into_font(),
            )))
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// Writes the region figure as `region.svg`, `.png` and `.pdf` in `dir`.
pub fn write_region(dir: &Path, f: &RegionFigure) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        "region".to_string(),
        (900, 800),
        |area, k| draw_region(area, f, k)
    ))
}

/// Writes the section's figure as `section.svg`, `.png` and `.pdf` in `dir`.
pub fn write_section(dir: &Path, f: &SectionFigure) -> Result<Vec<PathBuf>, String> {
    Ok(three_formats!(
        dir,
        "section".to_string(),
        (1000, 900),
        |area, k| draw_section(area, f, k)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wide zig-zag, as a thinned series draws in every pixel column: each painted pixel lies
    /// within the line's half-width of the path's box. plotters' own polygon of the whole path
    /// paints far outside it (asserted too, so the test shows what it guards against).
    #[test]
    fn a_wide_line_turning_back_on_itself_stays_by_its_path() {
        let (w, h) = (200u32, 200u32);
        let path: Vec<BackendCoord> = (0..40)
            .map(|i| (60 + i / 2, if i % 2 == 0 { 90 } else { 110 }))
            .collect();
        let style = ShapeStyle::from(&BLACK).stroke_width(4);
        let outside = |buf: &[u8]| {
            (0..w as i32 * h as i32)
                .filter(|k| buf[3 * *k as usize] < 128)
                .filter(|k| {
                    let (x, y) = (k % w as i32, k / w as i32);
                    !(56..=84).contains(&x) || !(86..=114).contains(&y)
                })
                .count()
        };
        let mut ours = vec![255u8; (3 * w * h) as usize];
        {
            let mut b = Shown(BitMapBackend::with_buffer(&mut ours, (w, h)));
            b.draw_path(path.clone(), &style).unwrap();
            b.present().unwrap();
        }
        let mut theirs = vec![255u8; (3 * w * h) as usize];
        {
            let mut b = BitMapBackend::with_buffer(&mut theirs, (w, h));
            b.draw_path(path.clone(), &style).unwrap();
            b.present().unwrap();
        }
        assert_eq!(outside(&ours), 0);
        assert!(outside(&theirs) > 100, "{}", outside(&theirs));
        // And the line is drawn: every vertex is painted.
        assert!(path
            .iter()
            .all(|&(x, y)| ours[3 * (y as usize * w as usize + x as usize)] < 128));
    }

    #[test]
    fn the_built_in_font_measures_every_style_and_the_figures_symbols() {
        register_fonts();
        for style in [
            FontStyle::Normal,
            FontStyle::Bold,
            FontStyle::Oblique,
            FontStyle::Italic,
        ] {
            let font = FontDesc::new(FontFamily::SansSerif, 20.0, style);
            let (w, h) = font.box_size("2ΓΠ + ‖P‖² = C").unwrap();
            let (w1, _) = font.box_size("2ΓΠ").unwrap();
            assert!(
                w > w1 && w1 > 0 && h > 0,
                "{}: {w} × {h}, {w1}",
                style.as_str()
            );
        }
    }

    #[test]
    fn the_png_text_is_what_the_font_draws() {
        // DejaVu Sans has Latin, Greek and Cyrillic, ℏ and the figures' signs, and no
        // mathematical alphanumerics: `𝐱` is drawn as `x`.
        for c in ['x', 'Γ', 'ж', 'ℏ', '‖', '…', '²'] {
            assert!(super::font_has(c), "{c}");
        }
        assert!(!super::font_has('𝐱'));
        assert_eq!(crate::glyphs::shown("𝐱 and ℏ", super::font_has), "x and ℏ");
    }

    #[test]
    fn a_thinned_series_keeps_each_columns_extremes_in_time_order() {
        let n = 100_000;
        let time: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
        let v: Vec<f64> = time
            .iter()
            .map(|t| (300.0 * t).sin() + 0.01 * (9000.0 * t).cos())
            .collect();
        let thin = super::thin(&time, &v);
        assert!(thin.len() <= 2 * super::COLUMNS + 2, "{}", thin.len());
        assert!(thin.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!((thin[0], *thin.last().unwrap()), ((0.0, v[0]), (1.0, v[n])));
        let column = |t: f64| ((t * super::COLUMNS as f64) as usize).min(super::COLUMNS - 1);
        for c in 0..super::COLUMNS {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for (t, x) in time.iter().zip(&v).filter(|(t, _)| column(**t) == c) {
                let _ = t;
                lo = lo.min(*x);
                hi = hi.max(*x);
            }
            let kept: Vec<f64> = thin
                .iter()
                .filter(|p| column(p.0) == c)
                .map(|p| p.1)
                .collect();
            assert!(kept.contains(&lo) && kept.contains(&hi), "column {c}");
        }
        // A short series is kept whole.
        let short = super::thin(&time[..500], &v[..500]);
        assert_eq!(short.len(), 500);
    }

    #[test]
    fn ticks_of_a_constant_or_a_narrow_axis_read_as_distinct_numbers() {
        // A constant series: a window about it, not ±10⁻¹² in which every tick reads "1.00".
        let (lo, hi) = super::range([1.0, 1.0].into_iter());
        assert!(
            (lo - 0.95).abs() < 1e-12 && (hi - 1.05).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert_eq!(super::range([0.0; 3].into_iter()), (-1e-12, 1e-12));
        // A series that varies by 10⁻⁸ about 1: ticks 10⁻⁹ apart get the digits to differ.
        let span = 1e-8;
        let labels: Vec<String> = (0..5)
            .map(|k| super::tick(1.0 + k as f64 * 2e-9, span))
            .collect();
        let mut distinct = labels.clone();
        distinct.dedup();
        assert_eq!(distinct.len(), 5, "{labels:?}");
        // Ordinary axes keep their three significant digits.
        assert_eq!(super::tick(0.4, 2.0), "0.400");
        assert_eq!(super::tick(250.0, 1000.0), "250");
        assert_eq!(super::tick(2e-5, 1e-4), "2.00e-5");
        assert_eq!(super::tick(-3.0e-13, 1.0), "0");
    }

    #[test]
    fn a_png_holds_the_pixels_it_was_given() {
        let dir = std::env::temp_dir().join(format!("lie-png-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.png");
        let (w, h) = (7u32, 5u32);
        let rgb: Vec<u8> = (0..w * h * 3).map(|i| (i * 37 % 256) as u8).collect();
        write_png(&path, (w, h), &rgb).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let mut reader = png::Decoder::new(&bytes[..]).read_info().unwrap();
        let mut back = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut back).unwrap();
        assert_eq!((info.width, info.height), (w, h));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&back[..info.buffer_size()], &rgb[..]);
        // The same pixels, the same bytes.
        write_png(&path, (w, h), &rgb).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), bytes);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
