//! Following the branch: pseudo-arclength steps bounded by the range, by the table's density and
//! by how far the eigenvalues move, past folds, until the branch leaves the range, meets a pole
//! or closes on itself.

use nalgebra::DVector;

use super::path::{Sample, SampleError, System};
use super::{ContinuationError, MAX_POINTS, RESOLUTION};

/// How a branch's trace ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Ending {
    /// At the end of the range.
    Reached,
    /// Back at the start of the range, after a fold.
    LeftAtStart,
    /// Back at its start point: a closed branch.
    Closed,
    /// Before the value where a denominator vanishes.
    Undefined(f64),
    /// At this value, where the eigenvalues are not resolved in floating point: they move by
    /// as much however short the step.
    Unresolved(f64),
    /// The steps ran out, or the corrector failed at every step length.
    Stalled,
}

/// A branch's samples in the order followed and how it ended.
pub(super) struct Trace {
    pub(super) samples: Vec<Sample>,
    pub(super) ending: Ending,
}

/// The largest modulus of `ev`.
fn radius(ev: &[(f64, f64)]) -> f64 {
    ev.iter().map(|p| p.0.hypot(p.1)).fold(0.0, f64::max)
}

/// Whether the eigenvalues moved little enough from `a` to `b`: each of either set is within a
/// quarter of the room of its nearest in `a` (of itself, for one of `a`), the room of an
/// eigenvalue the least distance from it to 0 and to another of `a`, counting only distances
/// above [`RESOLUTION`] of `rho` (the largest spectral radius on the branch), or within that
/// resolution. Eigenvalues leaving 0 (a degenerate point) move freely.
pub(super) fn moved_little(a: &[(f64, f64)], b: &[(f64, f64)], rho: f64) -> bool {
    let d = |p: &(f64, f64), q: &(f64, f64)| (p.0 - q.0).hypot(p.1 - q.1);
    let rho = rho.max(radius(a)).max(radius(b));
    if a.len() != b.len() || rho == 0.0 {
        return true;
    }
    let floor = RESOLUTION * rho;
    let room = |p: &(f64, f64)| {
        a.iter()
            .map(|q| d(p, q))
            .chain(std::iter::once(p.0.hypot(p.1)))
            .filter(|v| *v > floor)
            .fold(f64::INFINITY, f64::min)
    };
    let nearest = |p: &(f64, f64), set: &[(f64, f64)]| {
        set.iter()
            .min_by(|x, y| d(p, x).total_cmp(&d(p, y)))
            .copied()
            .expect("not empty")
    };
    let close = |p: &(f64, f64), q: &(f64, f64), owner: &(f64, f64)| {
        d(p, q) <= (0.25 * room(owner)).max(floor)
    };
    a.iter().all(|p| close(p, &nearest(p, b), p))
        && b.iter().all(|q| {
            let p = nearest(q, a);
            close(q, &p, &p)
        })
}

/// The farthest any eigenvalue of either set is from the nearest of the other.
fn farthest(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    let d = |p: &(f64, f64), q: &(f64, f64)| (p.0 - q.0).hypot(p.1 - q.1);
    let nearest = |p: &(f64, f64), set: &[(f64, f64)]| {
        set.iter().map(|q| d(p, q)).fold(f64::INFINITY, f64::min)
    };
    a.iter()
        .map(|p| nearest(p, b))
        .chain(b.iter().map(|q| nearest(q, a)))
        .fold(0.0, f64::max)
}

/// The parameters of one trace.
pub(super) struct Bounds {
    /// The start of the range.
    pub(super) from: f64,
    /// Its end.
    pub(super) to: f64,
    /// The table's density: at least this many steps across the range.
    pub(super) steps: usize,
    /// Whether the varied parameter stands in a denominator (the branch stops before 0).
    pub(super) pole: bool,
}

/// The branch of `sys` from `y0`, within `b`.
pub(super) fn trace(
    sys: &mut System,
    y0: &DVector<f64>,
    b: &Bounds,
) -> Result<Trace, ContinuationError> {
    let m = sys.m();
    let direction = if b.to >= b.from { 1.0 } else { -1.0 };
    let span = (b.to - b.from).abs();
    let ds_max = span / b.steps.max(64) as f64;
    let t0 = sys
        .first_tangent(y0.as_slice(), direction)
        .ok_or(ContinuationError::Singular)?;
    let first = match sys.sample(y0, &t0) {
        Ok(s) => s,
        Err(SampleError::Judge) => return Err(ContinuationError::BeyondF64),
        Err(SampleError::Tangent) => return Err(ContinuationError::Singular),
    };
    let mut e_s = DVector::zeros(m + 1);
    e_s[m] = 1.0;
    // The first step advances the varied quantity by about a step of the range, whatever the
    // multipliers' size.
    let h0 = ds_max / first.t[m].abs().max(1e-12);
    // An arc is no shorter than the change of the varied quantity along it.
    let (h_max, h_min) = (4.0 * h0, 1e-12 * ds_max);
    let mut rho = radius(&first.point.eigenvalues);
    let mut h = h0;
    let limit = (20 * b.steps.max(64) + 2000).min(MAX_POINTS);
    let mut samples = vec![first];
    let mut far = 0.0f64;
    let mut ending = Ending::Stalled;
    // The spectral rejections of the current step and the eigenvalues' motion at the first.
    let (mut rejected, mut first_motion) = (0usize, None::<f64>);
    while samples.len() < limit && h > h_min {
        let cur = samples.last().expect("the start").clone();
        let guess = &cur.y + &cur.t * h;
        let Some(mut next) = sys.correct(&guess, &cur.t) else {
            h *= 0.5;
            continue;
        };
        let (s, s_cur) = (next[m], cur.y[m]);
        // A pole at 0 (the eigenvalues grow without bound there): the branch stops within
        // 10⁻⁹ of the range before it.
        if b.pole && (s == 0.0 || (s < 0.0) != (s_cur < 0.0) || s.abs() <= 1e-9 * span) {
            ending = Ending::Undefined(0.0);
            break;
        }
        if (s - s_cur).abs() > 1.5 * ds_max {
            h *= (ds_max / (s - s_cur).abs()).max(0.1);
            continue;
        }
        // Past an end of the range: land on it exactly.
        let end = if (s - b.to) * direction >= 0.0 {
            Some((b.to, Ending::Reached))
        } else if (s - b.from) * direction < 0.0 {
            Some((b.from, Ending::LeftAtStart))
        } else {
            None
        };
        if let Some((value, _)) = end {
            let mut land = next.clone();
            land[m] = value;
            match sys.correct(&land, &e_s) {
                Some(e) => next = e,
                None => {
                    h *= 0.5;
                    continue;
                }
            }
        }
        let sample = match sys.sample(&next, &cur.t) {
            Ok(s) => s,
            Err(SampleError::Judge) => return Err(ContinuationError::BeyondF64),
            Err(SampleError::Tangent) => {
                h *= 0.5;
                continue;
            }
        };
        if h > 1e-8 * ds_max
            && !moved_little(&cur.point.eigenvalues, &sample.point.eigenvalues, rho)
        {
            // A motion that does not shrink with the step is the rounding's, not the branch's.
            let motion = farthest(&cur.point.eigenvalues, &sample.point.eigenvalues);
            let first = *first_motion.get_or_insert(motion);
            rejected += 1;
            if rejected >= 6 && motion >= 0.5 * first {
                ending = Ending::Unresolved(cur.y[m]);
                break;
            }
            h *= 0.5;
            continue;
        }
        (rejected, first_motion) = (0, None);
        // Back at the start, ahead within this step and along its line: the branch is closed.
        let step = (&next - &cur.y).norm();
        let back = &samples[0].y - &cur.y;
        let ahead = back.dot(&cur.t);
        if samples.len() >= 3
            && far > 2.0 * step
            && ahead > 0.0
            && back.norm() <= step
            && (&back - &cur.t * ahead).norm() <= 0.25 * step
            && samples[0].t.dot(&cur.t) > 0.5
        {
            let y0 = samples[0].y.clone();
            match sys.sample(&y0, &cur.t) {
                Ok(start) => samples.push(start),
                Err(SampleError::Judge) => return Err(ContinuationError::BeyondF64),
                Err(SampleError::Tangent) => samples.push(samples[0].clone()),
            }
            ending = Ending::Closed;
            break;
        }
        far = far.max((&next - &samples[0].y).norm());
        rho = rho.max(radius(&sample.point.eigenvalues));
        samples.push(sample);
        if let Some((_, e)) = end {
            ending = e;
            break;
        }
        h = (h * 1.3).min(h_max);
    }
    Ok(Trace { samples, ending })
}
