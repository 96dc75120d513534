//! `lie lyapunov`: the largest Lyapunov exponent of a run by Benettin's method, with its
//! convergence.

use crate::cli::{LyapunovArgs, LyapunovFormat, SimArgs, SimMethod};
use crate::commands::simulate::sim_options;
use crate::error::{invalid, CliError};
use crate::input::format_f64;

/// The rows the text output shows of the convergence: the estimate at about this many times,
/// spaced evenly in log t.
const SHOWN: usize = 12;

/// `lie lyapunov`: the estimate, its settling over the second half of the run, and the estimate
/// after each renormalization (text, CSV `t,estimate`, or JSON).
pub fn lyapunov(a: &LyapunovArgs) -> Result<String, CliError> {
    if !(a.interval.is_finite() && a.interval > 0.0) {
        return Err(invalid(format!(
            "--interval must be a positive number, got {}",
            a.interval
        )));
    }
    let adaptive = matches!(a.method, SimMethod::Dopri | SimMethod::Dop853);
    let run = SimArgs {
        file: a.file.clone(),
        system: a.system.clone(),
        mu0: Some(a.mu0.clone()),
        ensemble: None,
        t_end: a.t_end,
        // The adaptive methods choose their steps; dt only bounds the first.
        dt: a.dt.unwrap_or(if adaptive {
            a.interval
        } else {
            a.interval / 100.0
        }),
        method: a.method,
        params: a.params.clone(),
        mass: a.mass.clone(),
        body: a.body.clone(),
        every: 1,
        atol: adaptive.then(|| a.atol.unwrap_or(1e-10)),
        rtol: adaptive.then(|| a.rtol.unwrap_or(1e-10)),
        no_pose: true,
    };
    if !adaptive && (a.atol.is_some() || a.rtol.is_some()) {
        eprintln!("warning: --atol and --rtol apply to --method dopri and dop853; rk4 takes --dt");
    }
    if adaptive && a.dt.is_some() {
        eprintln!("warning: --dt applies to --method rk4; dopri and dop853 choose their steps");
    }
    let (opts, _) = sim_options(&run)?;
    let l = opts.lyapunov(a.interval)?;
    let how = if adaptive {
        format!(
            "{} at atol {:e}, rtol {:e}",
            opts.method.name(),
            opts.tol.0,
            opts.tol.1
        )
    } else {
        format!("rk4 with steps of at most {}", format_f64(run.dt))
    };
    let (lo, hi) = l.spread();
    Ok(match a.format {
        LyapunovFormat::Text => {
            let mut out = format!(
                "system {}: largest Lyapunov exponent {} (Benettin's method, the tangent \
                 equation with the exact Jacobian, {how}; renormalized every {} to t = {})\n",
                opts.name,
                short(l.exponent()),
                format_f64(l.interval),
                format_f64(opts.t_end),
            );
            out.push_str(&format!(
                "convergence: over the second half of the run (t ≥ {}) the estimate stays within \
                 [{}, {}]\n",
                format_f64(opts.t_end / 2.0),
                short(lo),
                short(hi)
            ));
            out.push_str("  t  estimate\n");
            for k in shown(&l.times) {
                out.push_str(&format!(
                    "  {}  {}\n",
                    format_f64(l.times[k]),
                    short(l.estimates[k])
                ));
            }
            out
        }
        LyapunovFormat::Csv => {
            let mut out = String::from("t,estimate\n");
            for (t, e) in l.times.iter().zip(&l.estimates) {
                out.push_str(&format!("{},{}\n", format_f64(*t), format_f64(*e)));
            }
            out
        }
        LyapunovFormat::Json => {
            #[derive(serde::Serialize)]
            struct Estimate {
                t: f64,
                estimate: f64,
            }
            #[derive(serde::Serialize)]
            struct Document<'a> {
                format_version: u32,
                system: &'a str,
                method: &'a str,
                interval: f64,
                t_end: f64,
                exponent: f64,
                spread: [f64; 2],
                end: &'a [f64],
                convergence: Vec<Estimate>,
            }
            let doc = Document {
                format_version: crate::commands::derive::JSON_FORMAT_VERSION,
                system: &opts.name,
                method: opts.method.name(),
                interval: l.interval,
                t_end: opts.t_end,
                exponent: l.exponent(),
                spread: [lo, hi],
                end: &l.end,
                convergence: l
                    .times
                    .iter()
                    .zip(&l.estimates)
                    .map(|(&t, &estimate)| Estimate { t, estimate })
                    .collect(),
            };
            format!("{}\n", crate::json::to_string(&doc))
        }
    })
    .and_then(|out| {
        if let Some(dir) = &a.out {
            let figure = crate::plot::ConvergenceFigure {
                title: format!(
                    "{}: largest Lyapunov exponent {} ({how})",
                    opts.name,
                    short(l.exponent())
                ),
                times: l.times.clone(),
                estimates: l.estimates.clone(),
            };
            for p in
                crate::plot::write_lyapunov(std::path::Path::new(dir), &figure).map_err(invalid)?
            {
                eprintln!("wrote {}", p.display());
            }
        }
        Ok(out)
    })
}

/// About [`SHOWN`] indices of `times`, evenly spaced in log t, the last one included.
fn shown(times: &[f64]) -> Vec<usize> {
    let n = times.len();
    if n <= SHOWN {
        return (0..n).collect();
    }
    let (t0, t1) = (times[0].ln(), times[n - 1].ln());
    let mut picked: Vec<usize> = (0..SHOWN)
        .map(|k| {
            let target = t0 + (t1 - t0) * k as f64 / (SHOWN - 1) as f64;
            times.partition_point(|t| t.ln() < target).min(n - 1)
        })
        .collect();
    picked.dedup();
    picked
}

/// Six significant digits, for reading (CSV and JSON keep every digit).
fn short(v: f64) -> String {
    if v != 0.0 && v.abs() < 1e-3 {
        format!("{v:.5e}")
    } else {
        let digits = if v == 0.0 {
            0
        } else {
            (5 - v.abs().log10().floor() as i32).max(0) as usize
        };
        format!("{v:.digits$}")
    }
}
