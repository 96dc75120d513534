//! Where a branch changes: the test functions' sign changes located by the Illinois method, the
//! changes of the integer invariants located by bisection (so a double zero, which no test sees,
//! is found), each change classified by the points just before and after it, and every change
//! of verdict between two points explained or reported as unlocated.

use nalgebra::DVector;

use super::path::{Invariants, Sample, System};
use super::{Bifurcation, Kind};

/// The test functions, in the order their locations are preferred.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Test {
    /// The determinant of the linearization on the leaf.
    Det,
    /// The varied quantity's entry of the unit tangent (0 at a fold).
    Fold,
    /// The bordered Jacobian's determinant (it changes sign at a simple branch point).
    Bordered,
    /// The discriminant of q in p(λ) = q(λ²).
    Disc,
    /// The determinant of the second variation on the leaf.
    Second,
}

const TESTS: [Test; 5] = [
    Test::Det,
    Test::Fold,
    Test::Bordered,
    Test::Disc,
    Test::Second,
];

/// A test's value at a sample, 0 within its rounding; `None` where it is undefined.
fn value(s: &Sample, test: Test) -> Option<f64> {
    let m = s.y.len() - 1;
    match test {
        Test::Det => Some(s.tests.det),
        Test::Fold => Some(if s.t[m].abs() <= 1e-12 { 0.0 } else { s.t[m] }),
        Test::Bordered => Some(s.bordered),
        Test::Disc => s.tests.disc,
        Test::Second => Some(s.tests.second),
    }
    .filter(|v| v.is_finite())
}

/// A test's value before rounding, for the root finder.
fn raw(s: &Sample, test: Test) -> f64 {
    let m = s.y.len() - 1;
    match test {
        Test::Det => s.tests.raw[0],
        Test::Fold => s.t[m],
        Test::Bordered => s.bordered,
        Test::Disc => s.tests.raw[1],
        Test::Second => s.tests.raw[2],
    }
}

/// A change found on the chord from sample `a` to sample `b`.
struct Event {
    /// The test whose sign changes there (`None`: the invariants change).
    test: Option<Test>,
    a: usize,
    b: usize,
    /// Where on the chord, from 0 at `a` to 1 at `b`.
    sigma: f64,
    /// The point there.
    at: Sample,
}

/// The point on the chord `ya → yb` at `sigma`, corrected onto the branch and sampled (with
/// its eigenvalues where `eigen`).
fn on_chord(
    sys: &mut System,
    ya: &DVector<f64>,
    yb: &DVector<f64>,
    sigma: f64,
    eigen: bool,
) -> Option<Sample> {
    let d = (yb - ya).normalize();
    sys.probe(&(ya + (yb - ya) * sigma), &d, eigen)
}

/// Where on the chord between samples `a` and `b` the test `test` vanishes (it has opposite
/// signs there), by the Illinois method to 10⁻¹² of the chord, every trial corrected onto the
/// branch; `None` where its sign changes through a pole.
fn locate(sys: &mut System, samples: &[Sample], a: usize, b: usize, test: Test) -> Option<Event> {
    let (ya, yb) = (samples[a].y.clone(), samples[b].y.clone());
    let (fa, fb) = match test {
        // The tangent's orientation along the chord, as at the trials.
        Test::Fold | Test::Bordered => (
            raw(&on_chord(sys, &ya, &yb, 0.0, false)?, test),
            raw(&on_chord(sys, &ya, &yb, 1.0, false)?, test),
        ),
        _ => (raw(&samples[a], test), raw(&samples[b], test)),
    };
    if fa * fb >= 0.0 || !(fa * fb).is_finite() {
        return None;
    }
    let ends = fa.abs().min(fb.abs());
    let (sigma, size) = crate::numeric::illinois(
        |sigma| {
            on_chord(sys, &ya, &yb, sigma, false)
                .map(|s| raw(&s, test))
                .filter(|v| v.is_finite())
        },
        (0.0, fa),
        (1.0, fb),
        1e-12,
    )?;
    // A sign change through a pole is no root: the test grows there instead of vanishing.
    if size >= ends && !matches!(test, Test::Fold | Test::Bordered) {
        return None;
    }
    let at = on_chord(sys, &ya, &yb, sigma, false)?;
    Some(Event {
        test: Some(test),
        a,
        b,
        sigma,
        at,
    })
}

/// The most changes of the invariants one step may hold.
const MAX_CHANGES: usize = 16;

/// The points on the chord `ya → yb` between `lo` and `hi` (each a place on it and the sample
/// there) where the invariants change, by bisection to 10⁻¹⁰ of the chord; `false` where a
/// trial could not be corrected onto the branch or there are more than [`MAX_CHANGES`].
fn split(
    sys: &mut System,
    (ya, yb): (&DVector<f64>, &DVector<f64>),
    lo: (f64, &Sample),
    hi: (f64, &Sample),
    out: &mut Vec<(f64, Sample)>,
) -> bool {
    if out.len() > MAX_CHANGES {
        return false;
    }
    if hi.0 - lo.0 <= 1e-10 {
        out.push((hi.0, hi.1.clone()));
        return true;
    }
    let mid = 0.5 * (lo.0 + hi.0);
    let Some(s) = on_chord(sys, ya, yb, mid, true) else {
        return false;
    };
    (s.inv == lo.1.inv || split(sys, (ya, yb), lo, (mid, &s), out))
        && (s.inv == hi.1.inv || split(sys, (ya, yb), (mid, &s), hi, out))
}

/// One change: its events (the preferred location first), its kinds (`None`: at an end of the
/// branch) and the invariants just before and after it.
struct Group {
    events: Vec<Event>,
    kinds: Option<Vec<Kind>>,
    before: Option<Invariants>,
    after: Option<Invariants>,
}

/// Gathers `found` into changes at one place (whichever tests saw them), each classified.
fn gather(sys: &mut System, samples: &[Sample], found: Vec<Event>, groups: &mut Vec<Group>) {
    let chord = |e: &Event| (&samples[e.b].y - &samples[e.a].y).norm();
    let mut fresh: Vec<Vec<Event>> = Vec::new();
    for e in found {
        // Within 10⁻⁶ of their chords or 10⁻⁸ of the point's size (near a branch point the
        // corrector is ill-conditioned and the tests' roots part by more than their tolerance).
        let scale = e.at.y.amax().max(1.0);
        let close = |f: &Event| {
            (&e.at.y - &f.at.y).norm() <= (1e-6 * (chord(&e) + chord(f))).max(1e-8 * scale)
        };
        if let Some(g) = groups.iter_mut().find(|g| g.events.iter().any(close)) {
            g.events.push(e);
        } else if let Some(g) = fresh.iter_mut().find(|g| g.iter().any(close)) {
            g.push(e);
        } else {
            fresh.push(vec![e]);
        }
    }
    for mut events in fresh {
        // A test's root first; of changes of the invariants alone (each at the edge of a
        // tolerance, on either side of the change), the middle one.
        events.sort_by(|e, f| e.sigma.total_cmp(&f.sigma));
        let middle = events.len() / 2;
        events.swap(0, middle);
        events.sort_by_key(|e| e.test.map_or(TESTS.len(), |t| t as usize));
        let (kinds, before, after) = match classify(sys, samples, &events) {
            Some((kinds, before, after)) => (Some(kinds), before, after),
            None => (None, None, None),
        };
        groups.push(Group {
            events,
            kinds,
            before,
            after,
        });
    }
}

/// Whether the changes located on chords over the step ending at sample `w` account for the
/// change of the invariants across them: in the order along the branch, each starts where the
/// last ended, from the first chord's start to the last chord's end.
fn accounted(groups: &[Group], samples: &[Sample], w: usize) -> bool {
    let mut on: Vec<&Group> = groups
        .iter()
        .filter(|g| g.events[0].a < w && g.events[0].b >= w)
        .collect();
    on.sort_by(|x, y| {
        let (e, f) = (&x.events[0], &y.events[0]);
        (e.a, e.sigma).partial_cmp(&(f.a, f.sigma)).expect("finite")
    });
    let (Some(first), Some(last)) = (on.first(), on.last()) else {
        return false;
    };
    let mut inv = samples[first.events[0].a].inv;
    let end = samples[last.events[0].b].inv;
    for g in &on {
        match (g.before, g.after) {
            (Some(b), Some(a)) if Some(b) == inv => inv = Some(a),
            _ => return false,
        }
    }
    inv == end
}

/// The bifurcations of the branch through `samples`, in the order followed, and the values
/// between which a change could not be located.
pub(super) fn events(sys: &mut System, samples: &[Sample]) -> (Vec<Bifurcation>, Vec<(f64, f64)>) {
    let mut found: Vec<Event> = Vec::new();
    for test in TESTS {
        // Between the last point where the test had a sign and the next where it has the other.
        let mut last: Option<(usize, f64)> = None;
        for (w, s) in samples.iter().enumerate() {
            let Some(v) = value(s, test).filter(|v| *v != 0.0) else {
                continue;
            };
            if let Some((a, _)) = last.filter(|(_, va)| va * v < 0.0) {
                found.extend(locate(sys, samples, a, w, test));
            }
            last = Some((w, v));
        }
    }
    found.sort_by(|e, f| (e.a, e.sigma).partial_cmp(&(f.a, f.sigma)).expect("finite"));
    let mut groups: Vec<Group> = Vec::new();
    gather(sys, samples, found, &mut groups);
    // Where the invariants change across a step in a way the test functions' changes do not
    // account for (a double zero, which no test sees), the changes are found by bisection.
    let mut unlocated = Vec::new();
    for w in 1..samples.len() {
        let (a, b) = (&samples[w - 1], &samples[w]);
        if a.inv == b.inv || accounted(&groups, samples, w) {
            continue;
        }
        let mut changes = Vec::new();
        if !split(sys, (&a.y, &b.y), (0.0, a), (1.0, b), &mut changes) {
            unlocated.push((a.point.value, b.point.value));
            continue;
        }
        let found = changes
            .into_iter()
            .map(|(sigma, at)| Event {
                test: None,
                a: w - 1,
                b: w,
                sigma,
                at,
            })
            .collect();
        gather(sys, samples, found, &mut groups);
    }
    let mut bifurcations: Vec<(usize, usize, Bifurcation)> = Vec::new();
    // The steps whose change is at an end of the branch (its start, or the end of the range),
    // where it cannot be straddled: the end point is itself degenerate.
    let mut at_ends: Vec<usize> = Vec::new();
    for g in &groups {
        let e = &g.events[0];
        let Some(kinds) = &g.kinds else {
            at_ends.push(e.b);
            continue;
        };
        for &kind in kinds {
            bifurcations.push((
                e.a,
                e.b,
                Bifurcation {
                    value: e.at.point.value,
                    kind,
                    point: e.at.point.point.clone(),
                },
            ));
        }
    }
    bifurcations.sort_by(|x, y| {
        (x.0, x.1)
            .cmp(&(y.0, y.1))
            .then(x.2.value.total_cmp(&y.2.value))
    });
    // One change seen twice (at a point on either side of it), and a change of definiteness
    // within the floating-point judgement's tolerance of an eigenvalue through 0, which is
    // that event's: within 10⁻⁶ of each other, a step or two apart.
    let near = |x: &(usize, usize, Bifurcation), y: &(usize, usize, Bifurcation)| {
        let scale = x.2.value.abs().max(y.2.value.abs()).max(1.0);
        x.0.abs_diff(y.0) <= 2 && (x.2.value - y.2.value).abs() <= 1e-6 * scale
    };
    let zero = |k: Kind| matches!(k, Kind::Fold | Kind::BranchPoint);
    let mut kept: Vec<(usize, usize, Bifurcation)> = Vec::new();
    for (i, f) in bifurcations.iter().enumerate() {
        let seen = kept.iter().any(|g| g.2.kind == f.2.kind && near(f, g));
        let within = f.2.kind == Kind::Definiteness
            && bifurcations
                .iter()
                .enumerate()
                .any(|(j, g)| j != i && zero(g.2.kind) && near(f, g));
        if !seen && !within {
            kept.push(f.clone());
        }
    }
    let bifurcations = kept;
    // A change of verdict between two points that no located change explains.
    for w in 1..samples.len() {
        let (a, b) = (&samples[w - 1], &samples[w]);
        let explained =
            at_ends.contains(&w) || bifurcations.iter().any(|(i, j, _)| *i < w && *j >= w);
        let pair = (a.point.value, b.point.value);
        if a.point.verdict != b.point.verdict && !explained && !unlocated.contains(&pair) {
            unlocated.push(pair);
        }
    }
    (
        bifurcations.into_iter().map(|(_, _, f)| f).collect(),
        unlocated,
    )
}

/// The kinds of the change `g` (its events, the preferred location first), from the points a
/// little before and after it on its chord, with their invariants; `None` where it is at an
/// end of the branch.
fn classify(
    sys: &mut System,
    samples: &[Sample],
    g: &[Event],
) -> Option<(Vec<Kind>, Option<Invariants>, Option<Invariants>)> {
    let e = &g[0];
    let (ya, yb) = (&samples[e.a].y, &samples[e.b].y);
    let mut delta = 1e-5;
    if (e.a == 0 && e.sigma < delta) || (e.b + 1 == samples.len() && e.sigma > 1.0 - delta) {
        return None;
    }
    let probe = |sys: &mut System, sigma: f64, end: usize| {
        if sigma <= 0.0 || sigma >= 1.0 {
            // The tangent oriented along the chord, as at the other probe.
            let d = (yb - ya).normalize();
            sys.sample(&samples[end].y, &d).ok()
        } else {
            on_chord(sys, ya, yb, sigma, true)
        }
    };
    // The probes stand clear of the floating-point judgement's tolerance of a zero of the
    // second variation, which a change straddles: 10⁻⁵ of the chord on either side, or up to
    // 10⁻² where the second variation is degenerate there.
    let (before, after) = loop {
        let (Some(before), Some(after)) = (
            probe(sys, e.sigma - delta, e.a),
            probe(sys, e.sigma + delta, e.b),
        ) else {
            return Some((Vec::new(), None, None));
        };
        let degenerate = |s: &Sample| s.inv.is_some_and(|i| i.inertia[1] > 0);
        if delta >= 1e-2 || !(degenerate(&before) || degenerate(&after)) {
            break (before, after);
        }
        delta *= 10.0;
    };
    let m = before.y.len() - 1;
    let has = |t: Test| g.iter().any(|e| e.test == Some(t));
    let flips = |x: f64, y: f64| x * y < 0.0;
    let fold = has(Test::Fold) || flips(before.t[m], after.t[m]);
    let branch = has(Test::Bordered) || flips(before.bordered, after.bordered);
    let (Some(ib), Some(ia)) = (before.inv, after.inv) else {
        return Some((Vec::new(), None, None));
    };
    let zero = has(Test::Det)
        || has(Test::Fold)
        || has(Test::Bordered)
        || (ib.real != ia.real && ib.axis != ia.axis);
    let mut kinds = Vec::new();
    if zero {
        if fold {
            kinds.push(Kind::Fold);
        }
        if branch || !fold {
            kinds.push(Kind::BranchPoint);
        }
    } else if ib.axis != ia.axis {
        kinds.push(Kind::HamiltonianHopf);
    } else if ib.real != ia.real {
        kinds.push(Kind::Collision);
    }
    if !zero && ib.definite() != ia.definite() {
        kinds.push(Kind::Definiteness);
    }
    Some((kinds, Some(ib), Some(ia)))
}
