//! Added masses from shapes: the panel method converges to the closed form, agrees with the
//! conformal-map formula, and transforms as it must under moving and rotating the outline.

use lie::body::{
    added_mass_from_laurent, check_polygon, joukowski_laurent, outline_of_map, rotate_mass,
    BodyError, Ellipse, Mass, Shape, C64,
};

fn ellipse_points(a: f64, b: f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|j| {
            let t = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
            [a * t.cos(), b * t.sin()]
        })
        .collect()
}

/// The closed-form added mass of the ellipse with semi-axes `a`, `b` in a fluid of density `rho`.
fn ellipse_added_mass(a: f64, b: f64, rho: f64) -> Mass {
    Ellipse {
        a,
        b,
        fluid_density: rho,
        body_density: 0.0,
    }
    .added_mass()
}

fn max_diff(a: &Mass, b: &Mass) -> f64 {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (a[i][j] - b[i][j]).abs())
        .fold(0.0, f64::max)
}

fn is_spd(m: &Mass) -> bool {
    let sym =
        (0..3).all(|i| (0..3).all(|j| (m[i][j] - m[j][i]).abs() <= 1e-12 * (1.0 + m[i][j].abs())));
    let d1 = m[0][0];
    let d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    sym && d1 > 0.0 && d2 > 0.0 && d3 > 0.0
}

#[test]
fn panels_converge_to_the_ellipse_closed_form_at_second_order() {
    let (a, b) = (1.0, 0.5);
    let exact = ellipse_added_mass(a, b, 1.0);
    let mut pts = Vec::new();
    for n in [32, 64, 128, 256] {
        let m = Shape::Polygon(ellipse_points(a, b, n))
            .masses(1.0, 0.0)
            .unwrap();
        pts.push((n as f64, max_diff(&m.added, &exact)));
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0.ln()).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1.ln()).sum::<f64>() / n;
    let slope = pts
        .iter()
        .map(|p| (p.0.ln() - mx) * (p.1.ln() - my))
        .sum::<f64>()
        / pts.iter().map(|p| (p.0.ln() - mx).powi(2)).sum::<f64>();
    assert!(slope < -1.8, "error ∝ N^{slope:.2}: {pts:?}");
    assert!(pts[3].1 < 5e-4, "{pts:?}");
}

#[test]
fn the_laurent_formula_gives_the_closed_forms() {
    let (a, b) = (1.3, 0.4);
    let (c, d) = ((a + b) / 2.0, (a - b) / 2.0);
    let exact = ellipse_added_mass(a, b, 2.0);
    let m = added_mass_from_laurent(&[C64(c, 0.0), C64(0.0, 0.0), C64(d, 0.0)], 2.0);
    assert!(max_diff(&m, &exact) < 1e-14);
    // A flat plate of half-length h: c = d = h/2.
    let plate = Shape::Plate { c: 0.8 }.masses(1.0, 0.0).unwrap().added;
    let map = added_mass_from_laurent(&[C64(0.4, 0.0), C64(0.0, 0.0), C64(0.4, 0.0)], 1.0);
    assert!(max_diff(&plate, &map) < 1e-14);
}

#[test]
fn panels_agree_with_the_conformal_map_for_a_joukowski_airfoil() {
    let map = Shape::Joukowski {
        epsilon: 0.1,
        delta: 0.05,
    }
    .masses(1.0, 1.0)
    .unwrap();
    // The trailing edge is a cusp: near it the upper and lower panels nearly touch, and the error
    // does not fall monotonically with N (800 panels are worse than 400 here); it does fall from
    // 400 to 1600 panels by an order of magnitude.
    let mut errs = Vec::new();
    for n in [400, 1600] {
        let outline = outline_of_map(&joukowski_laurent(0.1, 0.05), n);
        let p = Shape::Polygon(outline).masses(1.0, 1.0).unwrap();
        let scale = map.added[2][2];
        errs.push(max_diff(&p.added, &map.added) / scale);
        assert!(
            (p.conformal_centre[0] + 0.1).abs() < 1e-3
                && (p.conformal_centre[1] - 0.05).abs() < 1e-3
        );
    }
    assert!(errs[1] < 5e-4, "{errs:?}");
    assert!(errs[1] < errs[0] / 5.0, "{errs:?}");
    assert!(is_spd(&map.total()) && is_spd(&map.added));
    // The Kármán–Trefftz airfoil with τ = 0 is the Joukowski airfoil.
    let kt = Shape::KarmanTrefftz {
        epsilon: 0.1,
        delta: 0.05,
        tau: 0.0,
    }
    .masses(1.0, 1.0)
    .unwrap();
    assert!(
        max_diff(&kt.added, &map.added) / map.added[2][2] < 1e-2,
        "{:?} vs {:?}",
        kt.added,
        map.added
    );
}

#[test]
fn moving_and_rotating_the_outline_transforms_the_tensor() {
    let base: Vec<[f64; 2]> = vec![[0.0, 0.0], [2.0, 0.2], [2.3, 1.0], [0.8, 1.5], [-0.4, 0.9]];
    let m0 = Shape::Polygon(base.clone()).masses(1.0, 1.0).unwrap();
    assert!(is_spd(&m0.added) && is_spd(&m0.total()));
    // Moving it: the same tensor (about the conformal centre), the centre moves along.
    let moved: Vec<[f64; 2]> = base.iter().map(|p| [p[0] + 3.0, p[1] - 2.0]).collect();
    let m1 = Shape::Polygon(moved).masses(1.0, 1.0).unwrap();
    assert!(max_diff(&m0.added, &m1.added) < 1e-9);
    assert!((m1.conformal_centre[0] - m0.conformal_centre[0] - 3.0).abs() < 1e-9);
    // Rotating it about the origin by α: M′ = R M Rᵀ.
    let alpha: f64 = 0.7;
    let (s, c) = alpha.sin_cos();
    let rotated: Vec<[f64; 2]> = base
        .iter()
        .map(|p| [c * p[0] - s * p[1], s * p[0] + c * p[1]])
        .collect();
    let m2 = Shape::Polygon(rotated).masses(1.0, 1.0).unwrap();
    assert!(max_diff(&m2.added, &rotate_mass(&m0.added, alpha)) < 1e-9);
    assert!(max_diff(&m2.body, &rotate_mass(&m0.body, alpha)) < 1e-9);
    // Clockwise input is reoriented: the same answer.
    let mut cw = base.clone();
    cw.reverse();
    let m3 = Shape::Polygon(cw).masses(1.0, 1.0).unwrap();
    assert!(max_diff(&m3.added, &m0.added) < 1e-12);
}

#[test]
fn bad_polygons_are_refused() {
    assert_eq!(
        check_polygon(&[[0.0, 0.0], [1.0, 0.0]]),
        Err(BodyError::TooFewPoints { count: 2 })
    );
    assert_eq!(
        check_polygon(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
        Err(BodyError::RepeatedPoint { index: 3 })
    );
    assert_eq!(
        check_polygon(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]),
        Err(BodyError::Degenerate)
    );
    assert!(matches!(
        check_polygon(&[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 1.0]]),
        Err(BodyError::SelfIntersecting { .. })
    ));
    assert_eq!(
        check_polygon(&[[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]),
        Err(BodyError::NotFinite { index: 2 })
    );
    // A closing point equal to the first is accepted and dropped.
    assert_eq!(
        check_polygon(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
            .unwrap()
            .len(),
        3
    );
    assert!(Shape::Ellipse { a: -1.0, b: 1.0 }.masses(1.0, 1.0).is_err());
}

#[test]
fn polygons_up_to_the_point_limit_are_solved_and_larger_ones_refused() {
    use lie::body::MAX_POINTS;
    let (a, b) = (1.0, 0.5);
    let exact = ellipse_added_mass(a, b, 1.0);
    let m = Shape::Polygon(ellipse_points(a, b, MAX_POINTS))
        .masses(1.0, 0.0)
        .unwrap();
    // Second order from 5e-4 at 256 points: far below it at 2000.
    assert!(max_diff(&m.added, &exact) < 1e-5, "{:?}", m.added);
    let e = Shape::Polygon(ellipse_points(a, b, MAX_POINTS + 1))
        .masses(1.0, 0.0)
        .unwrap_err();
    assert_eq!(
        e,
        BodyError::TooManyPoints {
            count: MAX_POINTS + 1
        }
    );
    let msg = e.to_string();
    assert!(
        msg.contains("at most 2000") && msg.contains("resample"),
        "{msg}"
    );
}

fn polygon_masses(points: &[[f64; 2]]) -> lie::body::BodyMasses {
    Shape::Polygon(points.to_vec()).masses(1.0, 1.0).unwrap()
}

fn relative(a: &Mass, b: &Mass) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    max_diff(a, b) / scale
}

fn moved(p: &[[f64; 2]], d: [f64; 2]) -> Vec<[f64; 2]> {
    p.iter().map(|q| [q[0] + d[0], q[1] + d[1]]).collect()
}

#[test]
fn a_body_far_from_the_origin_is_solved_as_at_the_origin() {
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let at_origin = polygon_masses(&square);
    // Corners at 10⁶ were refused as collinear.
    let far = polygon_masses(&moved(&square, [1e6, 1e6]));
    assert!(
        relative(&far.added, &at_origin.added) < 1e-9,
        "{:?}",
        far.added
    );
    let c = far.conformal_centre;
    assert!(
        (c[0] - 1e6 - at_origin.conformal_centre[0]).abs() < 1e-6,
        "{c:?}"
    );
    // A pentagon moved by 10⁵ and 10⁶ keeps its tensor (it changed by 1e-5 and 5e-4).
    let pentagon: Vec<[f64; 2]> = (0..5)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / 5.0;
            [t.cos(), 0.7 * t.sin()]
        })
        .collect();
    let base = polygon_masses(&pentagon);
    for d in [1e5, 1e6] {
        let m = polygon_masses(&moved(&pentagon, [d, -0.5 * d]));
        assert!(
            relative(&m.added, &base.added) < 1e-9,
            "moved by {d}: {:?}",
            m.added
        );
    }
}

#[test]
fn collinear_points_are_merged_and_folds_refused() {
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    // Points along the sides were refused as "outline crosses itself".
    let with_points = [
        [0.0, 0.0],
        [0.25, 0.0],
        [0.5, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [0.0, 0.5],
    ];
    assert_eq!(check_polygon(&with_points).unwrap().len(), 4);
    let a = polygon_masses(&with_points);
    let b = polygon_masses(&square);
    assert_eq!(a.added, b.added, "the same four edges, the same panels");
    // An outline that turns straight back on itself.
    let fold = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.0], [0.5, 1.0]];
    assert!(matches!(
        check_polygon(&fold),
        Err(BodyError::SelfIntersecting { .. })
    ));
}

/// The largest entrywise difference relative to the largest entry of `reference`, and the largest
/// error estimate relative to the same scale.
fn against(m: &lie::body::BodyMasses, reference: &Mass) -> (f64, f64) {
    let scale = reference
        .iter()
        .flatten()
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let est = m
        .error
        .unwrap()
        .iter()
        .flatten()
        .fold(0.0f64, |a, x| a.max(*x));
    (max_diff(&m.added, reference) / scale, est / scale)
}

#[test]
fn a_square_to_1e_4_with_an_honest_error_estimate() {
    let square = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]];
    let converged = lie::body::polygon_masses(&square, 1600, 1.0, 1.0).unwrap();
    // Its own estimate is small (the reference is good to a few 1e-6; the estimate is
    // conservative).
    assert!(against(&converged, &converged.added).1 < 6e-5);
    // The default resolution (400 panels, graded, with Richardson) is within 1e-4 of it; uniform
    // panels were 0.72 % off at 400. The time is in `cargo bench -p lie-bodies --bench bodies`.
    let m = polygon_masses(&square);
    let (err, est) = against(&m, &converged.added);
    assert!(err < 1e-4, "relative error {err:e}");
    assert!(
        est >= err,
        "the estimate {est:e} must bound the error {err:e}"
    );
    for n in [100, 200, 800] {
        let m = lie::body::polygon_masses(&square, n, 1.0, 1.0).unwrap();
        let (err, est) = against(&m, &converged.added);
        assert!(
            est >= err,
            "{n} panels: the estimate {est:e} must bound the error {err:e}"
        );
    }
    // The user may ask for a resolution within the method's range.
    assert!(matches!(
        lie::body::polygon_masses(&square, 10, 1.0, 1.0),
        Err(BodyError::Panels { .. })
    ));
}

#[test]
fn the_error_estimate_bounds_the_error_on_ellipse_polygons() {
    for n in [24, 48, 96] {
        let pts = ellipse_points(1.0, 0.5, n);
        let converged = lie::body::polygon_masses(&pts, 1600, 1.0, 1.0).unwrap();
        for panels in [100, 200, 400] {
            let m = lie::body::polygon_masses(&pts, panels, 1.0, 1.0).unwrap();
            let (err, est) = against(&m, &converged.added);
            assert!(
                est >= err,
                "{n} points, {panels} panels: the estimate {est:e} must bound the error {err:e}"
            );
        }
    }
}
