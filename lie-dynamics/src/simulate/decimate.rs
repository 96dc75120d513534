//! A trajectory thinned for drawing: of the samples in each of a fixed number of equal intervals
//! of time, the first, the last, and those at which a quantity a figure draws (a coordinate, the
//! pose, H, a Casimir) takes its least or greatest value there. A figure whose pixel columns are
//! no finer than the intervals draws the same extremes in every column as from every sample,
//! and the memory is bounded by the number of intervals, not by the length of the run.

use std::ops::ControlFlow;

use super::{Sample, Sink, Trajectory, Warning};

/// The values of a sample that a figure draws, in a fixed order.
fn drawn(s: &Sample) -> impl Iterator<Item = f64> + '_ {
    let pose = s.pose.iter().flat_map(|g| [g.x[0], g.x[1], g.theta]);
    let pose3 = s.pose3.iter().flat_map(|g| g.x);
    s.mu.iter()
        .copied()
        .chain(pose)
        .chain(pose3)
        .chain(std::iter::once(s.energy))
        .chain(s.casimirs.iter().copied())
}

/// `dst = src`, reusing `dst`'s vectors.
fn copy_into(dst: &mut Sample, src: &Sample) {
    dst.t = src.t;
    dst.mu.clone_from(&src.mu);
    dst.pose = src.pose;
    dst.energy = src.energy;
    dst.casimirs.clone_from(&src.casimirs);
    dst.spatial_momentum = src.spatial_momentum;
    dst.pose3 = src.pose3;
}

/// The samples of the interval being filled: the first and last, and for each drawn quantity
/// the sample of its least and of its greatest value.
struct Interval {
    index: usize,
    first: Sample,
    last: Sample,
    low: Vec<(f64, Sample)>,
    high: Vec<(f64, Sample)>,
}

/// A [`Sink`] that keeps a trajectory thinned for drawing (see the module's text); with
/// [`Decimate::finish`], at most `2 + 2 m` samples per interval for `m` drawn quantities.
pub struct Decimate {
    intervals: usize,
    t_end: f64,
    kept: Vec<Sample>,
    open: Option<Interval>,
    warnings: Vec<Warning>,
}

impl Decimate {
    /// Thins a run to `t_end` over `intervals` equal intervals of time (at least one).
    pub fn new(intervals: usize, t_end: f64) -> Decimate {
        Decimate {
            intervals: intervals.max(1),
            t_end,
            kept: Vec::new(),
            open: None,
            warnings: Vec::new(),
        }
    }

    /// The interval of time `t`: `t / t_end` of the way, the last one at and past `t_end`.
    fn interval_of(&self, t: f64) -> usize {
        let f = if self.t_end > 0.0 {
            t / self.t_end
        } else {
            0.0
        };
        ((f * self.intervals as f64).max(0.0) as usize).min(self.intervals - 1)
    }

    /// Moves the open interval's samples, in time order and each once, to the kept ones.
    fn close(&mut self) {
        let Some(open) = self.open.take() else {
            return;
        };
        let mut chosen: Vec<Sample> = vec![open.first];
        chosen.extend(open.low.into_iter().map(|(_, s)| s));
        chosen.extend(open.high.into_iter().map(|(_, s)| s));
        chosen.push(open.last);
        chosen.sort_by(|a, b| a.t.total_cmp(&b.t));
        chosen.dedup_by(|a, b| a.t == b.t);
        self.kept.extend(chosen);
    }

    /// The thinned samples and the run's warnings, once the run has ended.
    pub fn finish(mut self) -> (Vec<Sample>, Vec<Warning>) {
        self.close();
        (self.kept, self.warnings)
    }
}

impl Sink for Decimate {
    fn start(&mut self, _: &Trajectory) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }

    fn max_rows(&self) -> Option<usize> {
        None
    }

    fn sample(&mut self, _: &Trajectory, s: &Sample) -> ControlFlow<()> {
        let index = self.interval_of(s.t);
        if self.open.as_ref().is_some_and(|o| o.index != index) {
            self.close();
        }
        let Some(open) = self.open.as_mut() else {
            let values: Vec<(f64, Sample)> = drawn(s).map(|v| (v, s.clone())).collect();
            self.open = Some(Interval {
                index,
                first: s.clone(),
                last: s.clone(),
                low: values.clone(),
                high: values,
            });
            return ControlFlow::Continue(());
        };
        copy_into(&mut open.last, s);
        for (k, v) in drawn(s).enumerate() {
            // A NaN is kept where it first shows (it ends the run's drawing).
            if let Some(low) = open.low.get_mut(k) {
                if v < low.0 || (v.is_nan() && !low.0.is_nan()) {
                    low.0 = v;
                    copy_into(&mut low.1, s);
                }
            }
            if let Some(high) = open.high.get_mut(k) {
                if v > high.0 {
                    high.0 = v;
                    copy_into(&mut high.1, s);
                }
            }
        }
        ControlFlow::Continue(())
    }

    fn warning(&mut self, warning: &Warning) {
        self.warnings.push(warning.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, x: f64) -> Sample {
        Sample {
            t,
            mu: vec![x, -x],
            pose: None,
            energy: 1.0,
            casimirs: vec![],
            spatial_momentum: None,
            pose3: None,
        }
    }

    #[test]
    fn each_interval_keeps_its_ends_and_extremes_in_time_order() {
        let layout = Trajectory {
            coordinates: vec!["a".into(), "b".into()],
            has_pose: false,
            has_pose3: false,
            casimir_count: 0,
            casimir_names: vec![],
            samples: vec![],
        };
        let mut d = Decimate::new(10, 1.0);
        let n = 100_000;
        let f = |t: f64| (40.0 * t).sin() + 0.001 * (7919.0 * t).sin();
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let _ = d.sample(&layout, &sample(t, f(t)));
        }
        let (kept, _) = d.finish();
        // Ten intervals of at most first, last and the extremes of two series (a and −a, whose
        // extremes coincide with a's) and H (constant: its first sample).
        assert!(kept.len() <= 10 * 4, "{}", kept.len());
        assert!(kept.windows(2).all(|w| w[0].t < w[1].t));
        assert_eq!(kept[0].t, 0.0);
        assert_eq!(kept.last().unwrap().t, 1.0);
        // The extremes of every interval are among the kept samples, exactly.
        let interval = |i: usize| ((i as f64 / n as f64 * 10.0) as usize).min(9);
        for k in 0..10 {
            let vals = (0..=n)
                .filter(|i| interval(*i) == k)
                .map(|i| f(i as f64 / n as f64));
            let max = vals.clone().fold(f64::NEG_INFINITY, f64::max);
            let min = vals.fold(f64::INFINITY, f64::min);
            assert!(kept.iter().any(|s| s.mu[0] == max), "interval {k}");
            assert!(kept.iter().any(|s| s.mu[0] == min), "interval {k}");
        }
    }
}
