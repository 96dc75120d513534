//! `lie simulate` and `lie plot`: integrate a system of a spec file, print the trajectory, or
//! draw its figures.

use crate::cli::{
    PlotArgs, SectionArgs, SectionDirection, SimArgs, SimFormat, SimMethod, SimulateArgs,
};
use crate::commands::body::body_outline;
use crate::error::{invalid, CliError};
use crate::input::{load, numbers, parse_body, pick_systems};
use crate::plot::FigureInfo;
use std::io::Write;
use std::ops::ControlFlow;

use crate::simulate::{
    body_mass, simulation, Mass, Method, Sample, Simulation, Sink, Start, Table, Trajectory,
    Warning, Words, JSON_TAIL,
};

/// The simulation a command line asks for, and what its figures should say.
pub fn sim_options(a: &SimArgs) -> Result<(Simulation, FigureInfo), CliError> {
    let model = load(&a.file)?;
    let sys = pick_systems(&model, Some(&a.system))?.remove(0);
    let mu0 = match &a.mu0 {
        Some(m) => numbers("--mu0", m)?,
        None => Vec::new(),
    };
    let params = a
        .params
        .iter()
        .map(|p| {
            let (n, v) = p
                .split_once('=')
                .ok_or_else(|| invalid(format!("--param `{p}`: write NAME=VALUE, like Gamma=1")))?;
            let v = crate::input::number_f64(v.trim())
                .map_err(|why| invalid(format!("--param `{p}`: {why}")))?;
            Ok((n.trim().to_string(), v))
        })
        .collect::<Result<Vec<_>, CliError>>()?;
    let mut outline = None;
    let mass = match (&a.mass, &a.body) {
        (Some(m), _) => Mass::Values(numbers("--mass", m)?),
        (None, Some(b)) => {
            let shape = parse_body(b)?;
            outline = body_outline(&shape);
            body_mass(&shape)?
        }
        (None, None) => Mass::None,
    };
    if (a.atol.is_some() || a.rtol.is_some())
        && !matches!(a.method, SimMethod::Dopri | SimMethod::Dop853)
    {
        eprintln!(
            "warning: --atol and --rtol apply to --method dopri and dop853; {} takes the fixed \
             step --dt",
            format!("{:?}", a.method).to_lowercase()
        );
    }
    let method = match a.method {
        SimMethod::Rk4 => Method::Rk4,
        SimMethod::Dopri => Method::Dopri,
        SimMethod::Dop853 => Method::Dop853,
        SimMethod::Midpoint => Method::Midpoint,
        SimMethod::Splitting => Method::Splitting,
    };
    use std::io::IsTerminal;
    let progress: Option<fn(f64)> = if std::io::stderr().is_terminal() {
        Some(|f| {
            let done = ((f * 40.0) as usize).min(40);
            eprint!(
                "\r[{}{}] {:3.0}%",
                "#".repeat(done),
                " ".repeat(40 - done),
                f * 100.0
            );
        })
    } else {
        None
    };
    let values: Vec<f64> = sys
        .tensor
        .coordinates()
        .parameters
        .iter()
        .map(|p| params.iter().find(|(n, _)| n == p).map_or(0.0, |(_, v)| *v))
        .collect();
    let gamma = crate::simulate::on_se2(&sys.tensor)
        .then(|| crate::simulate::circulation_of(&sys.tensor, &values))
        .flatten();
    let shown: Vec<String> = params.iter().map(|(n, v)| format!("{n} = {v}")).collect();
    let info = FigureInfo {
        title: if shown.is_empty() {
            sys.name.clone()
        } else {
            format!("{}, {}", sys.name, shown.join(", "))
        },
        outline,
        prefix: String::new(),
        gamma,
    };
    Ok((
        Simulation {
            mu0,
            t_end: a.t_end,
            dt: a.dt,
            method,
            params,
            mass,
            every: a.every as usize,
            tol: (a.atol.unwrap_or(1e-10), a.rtol.unwrap_or(1e-10)),
            progress,
            pose: !a.no_pose,
            ..simulation(&sys)
        },
        info,
    ))
}

/// Runs a simulation and keeps the samples its figures draw (every extreme of every quantity
/// in each of [`crate::plot::COLUMNS`] intervals of time: memory bounded whatever the run's
/// length), with a progress bar on a terminal; warnings go to standard error.
pub fn run_simulation(opts: &Simulation) -> Result<Trajectory, CliError> {
    let result = opts.run_decimated(crate::plot::COLUMNS);
    clear_progress(opts);
    let (traj, warnings) = result?;
    for w in warnings {
        eprintln!("warning: {}", w.message(Words::Flags));
    }
    Ok(traj)
}

fn clear_progress(opts: &Simulation) {
    if opts.progress.is_some() {
        eprint!("\r{}\r", " ".repeat(48));
    }
}

/// Writes samples to the output as they come, as CSV or JSON; a closed pipe stops the run.
struct Stream<'o> {
    out: std::io::BufWriter<&'o mut dyn Write>,
    format: SimFormat,
    rows: usize,
    /// The reader closed the pipe: stop quietly.
    broken: bool,
    error: Option<std::io::Error>,
}

impl Stream<'_> {
    fn write(&mut self, text: &str) -> ControlFlow<()> {
        match self.out.write_all(text.as_bytes()) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                if e.kind() == std::io::ErrorKind::BrokenPipe {
                    self.broken = true;
                } else {
                    self.error = Some(e);
                }
                ControlFlow::Break(())
            }
        }
    }
}

impl Sink for Stream<'_> {
    fn start(&mut self, layout: &Trajectory) -> ControlFlow<()> {
        match self.format {
            SimFormat::Csv => self.write(&layout.csv_header()),
            SimFormat::Json => self.write(&layout.json_head()),
        }
    }
    fn sample(&mut self, layout: &Trajectory, s: &Sample) -> ControlFlow<()> {
        let text = match self.format {
            SimFormat::Csv => layout.csv_line(s),
            SimFormat::Json if self.rows == 0 => layout.json_row(s),
            SimFormat::Json => format!(", {}", layout.json_row(s)),
        };
        self.rows += 1;
        self.write(&text)
    }
    fn warning(&mut self, warning: &Warning) {
        eprintln!("warning: {}", warning.message(Words::Flags));
    }
}

/// `lie simulate`: the trajectory as CSV or JSON, written to `out` as it is computed (so `| head`
/// stops the run); the output is complete only when the exit code is 0.
pub fn simulate(a: &SimulateArgs, out: &mut dyn Write) -> Result<String, CliError> {
    let (run, format) = (&a.run, a.format);
    let (opts, _) = sim_options(run)?;
    if let Some(file) = &run.ensemble {
        return ensemble(&opts, file, format, out);
    }
    let mut sink = Stream {
        out: std::io::BufWriter::new(out),
        format,
        rows: 0,
        broken: false,
        error: None,
    };
    let result = opts.run_into(&mut sink);
    clear_progress(&opts);
    result?;
    if let Some(e) = sink.error.take() {
        return Err(CliError::Output(e));
    }
    if matches!(format, SimFormat::Json) && !sink.broken {
        let _ = sink.write(JSON_TAIL);
    }
    match sink.out.flush() {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
        _ => Ok(String::new()),
    }
}

/// `lie plot`: the figures, written to `out`.
pub fn plot(a: &PlotArgs) -> Result<String, CliError> {
    let (run, out, portrait) = (&a.run, a.out.as_str(), a.portrait);
    let (opts, info) = sim_options(run)?;
    let traj = run_simulation(&opts)?;
    let mut written = crate::plot::write_figures(std::path::Path::new(out), &traj, &info)
        .map_err(|e| invalid(e.to_string()))?;
    if portrait {
        let p = crate::portrait::portrait(run)?;
        written.extend(
            crate::plot::write_portrait(std::path::Path::new(out), &info.prefix, &p)
                .map_err(|e| invalid(e.to_string()))?,
        );
    }
    Ok(written
        .iter()
        .map(|p| format!("wrote {}\n", p.display()))
        .collect())
}

/// The most runs an ensemble file may hold.
const MAX_RUNS: usize = 100_000;

/// `lie simulate --ensemble FILE`: the runs from each row of `file`, one CSV with a first column
/// `run` (the row, from 1), the runs in the file's order.
fn ensemble(
    opts: &Simulation,
    file: &str,
    format: SimFormat,
    out: &mut dyn Write,
) -> Result<String, CliError> {
    if matches!(format, SimFormat::Json) {
        return Err(invalid(
            "--ensemble writes one CSV with a column `run`; drop --format json",
        ));
    }
    let (starts, at) = read_starts(opts, file)?;
    // The rows of every run together stay within the one run's limit.
    opts.check_ensemble_rows(starts.len())?;
    let runs = opts.run_ensemble_of(&starts);
    let mut w = std::io::BufWriter::new(out);
    let mut header_written = false;
    for (k, r) in runs.iter().enumerate() {
        let (t, warnings) = r.as_ref().map_err(|e| {
            invalid(format!(
                "run {} (line {} of {file}): {}",
                k + 1,
                at[k],
                e.message(Words::Flags)
            ))
        })?;
        for warning in warnings {
            eprintln!("warning: run {}: {}", k + 1, warning.message(Words::Flags));
        }
        let mut text = String::new();
        if !header_written {
            text.push_str("run,");
            text.push_str(&t.csv_header());
            header_written = true;
        }
        for s in &t.samples {
            text.push_str(&format!("{},{}", k + 1, t.csv_line(s)));
        }
        if let Err(e) = w.write_all(text.as_bytes()) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                return Ok(String::new());
            }
            return Err(CliError::Output(e));
        }
    }
    match w.flush() {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
        _ => Ok(String::new()),
    }
}

/// `lie section`: the crossings of `--where EXPR=VALUE`, as CSV `t,<coordinates>` or JSON.
pub fn section(a: &SectionArgs) -> Result<String, CliError> {
    if a.dt.is_none() && !(a.t_end.is_finite() && a.t_end > 0.0) {
        return Err(invalid(format!(
            "--t-end must be a positive number, got {}",
            a.t_end
        )));
    }
    let run = SimArgs {
        file: a.file.clone(),
        system: a.system.clone(),
        mu0: a.mu0.clone(),
        ensemble: None,
        t_end: a.t_end,
        dt: a.dt.unwrap_or(a.t_end / 100.0),
        method: SimMethod::Dopri,
        params: a.params.clone(),
        mass: a.mass.clone(),
        body: a.body.clone(),
        every: 1,
        atol: Some(a.atol.unwrap_or(1e-12)),
        rtol: Some(a.rtol.unwrap_or(1e-12)),
        no_pose: true,
    };
    let (opts, _) = sim_options(&run)?;
    let coords = opts.tensor.coordinates().clone();
    let g = lie::spec_file::parse_level(&a.level, &coords, "--where").map_err(invalid)?;
    let direction = match a.direction {
        SectionDirection::Up => lie::dynamics::simulate::Direction::Up,
        SectionDirection::Down => lie::dynamics::simulate::Direction::Down,
        SectionDirection::Both => lie::dynamics::simulate::Direction::Both,
    };
    // One run, or one per row of the ensemble file (then numbered from 1 in the output).
    let runs: Vec<Vec<lie::dynamics::simulate::Crossing>> = match &a.ensemble {
        None => vec![opts.section(&g, direction)?],
        Some(file) => {
            let (starts, at) = read_starts(&opts, file)?;
            opts.section_ensemble_of(&g, direction, &starts)
                .into_iter()
                .enumerate()
                .map(|(k, r)| {
                    r.map_err(|e| {
                        invalid(format!(
                            "run {} (line {} of {file}): {}",
                            k + 1,
                            at[k],
                            e.message(Words::Flags)
                        ))
                    })
                })
                .collect::<Result<_, _>>()?
        }
    };
    let numbered = a.ensemble.is_some();
    let count: usize = runs.iter().map(Vec::len).sum();
    if let Some(dir) = &a.out {
        let n = coords.dual.len();
        let named = g.variables();
        let axes: Vec<usize> = match &a.axes {
            Some(text) => text
                .split(',')
                .map(|name| {
                    coords
                        .dual
                        .iter()
                        .position(|c| c == name.trim())
                        .ok_or_else(|| {
                            invalid(format!(
                                "--axes `{text}`: `{}` is not a coordinate; the coordinates are {}",
                                name.trim(),
                                coords.dual.join(", ")
                            ))
                        })
                })
                .collect::<Result<_, _>>()?,
            None => (0..n)
                .filter(|i| !named.contains(i))
                .chain(0..n)
                .take(2)
                .collect(),
        };
        let [u, v] = axes[..] else {
            return Err(invalid(format!(
                "--axes names two coordinates, like {}",
                coords
                    .dual
                    .iter()
                    .take(2)
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(",")
            )));
        };
        if count == 0 {
            return Err(invalid(format!(
                "no run crosses {} by t = {}: nothing to draw",
                a.level, a.t_end
            )));
        }
        let figure = crate::plot::SectionFigure {
            title: format!(
                "{}: the section {} ({} crossings{})",
                opts.name,
                a.level,
                count,
                if numbered {
                    format!(" of {} orbits", runs.len())
                } else {
                    String::new()
                }
            ),
            axes: [coords.dual[u].clone(), coords.dual[v].clone()],
            points: runs
                .iter()
                .map(|r| r.iter().map(|c| (c.point[u], c.point[v])).collect())
                .collect(),
        };
        for p in crate::plot::write_section(std::path::Path::new(dir), &figure).map_err(invalid)? {
            eprintln!("wrote {}", p.display());
        }
    }
    Ok(match a.format {
        SimFormat::Csv => {
            let run_col = if numbered { "run," } else { "" };
            let mut out = format!("{run_col}t,{}\n", coords.dual.join(","));
            for (k, crossings) in runs.iter().enumerate() {
                for c in crossings {
                    let mut cells: Vec<String> = Vec::new();
                    if numbered {
                        cells.push((k + 1).to_string());
                    }
                    cells.extend(
                        std::iter::once(c.t)
                            .chain(c.point.iter().copied())
                            .map(crate::input::format_f64),
                    );
                    out.push_str(&cells.join(","));
                    out.push('\n');
                }
            }
            out
        }
        SimFormat::Json => {
            #[derive(serde::Serialize)]
            struct Point<'a> {
                #[serde(skip_serializing_if = "Option::is_none")]
                run: Option<usize>,
                t: f64,
                point: &'a [f64],
            }
            #[derive(serde::Serialize)]
            struct Document<'a> {
                format_version: u32,
                system: &'a str,
                #[serde(rename = "where")]
                level: &'a str,
                crossings: Vec<Point<'a>>,
            }
            let doc = Document {
                format_version: crate::commands::derive::JSON_FORMAT_VERSION,
                system: &opts.name,
                level: &a.level,
                crossings: runs
                    .iter()
                    .enumerate()
                    .flat_map(|(k, r)| {
                        r.iter().map(move |c| Point {
                            run: numbered.then_some(k + 1),
                            t: c.t,
                            point: &c.point,
                        })
                    })
                    .collect(),
            };
            format!("{}\n", crate::json::to_string(&doc))
        }
    })
}

/// The starts of an ensemble file: a header naming the coordinates of `opts`' system in order
/// and then, optionally, some of its parameters; then one row per run, its initial momentum and
/// its values of those parameters (each in place of a --param of that name); with the line of
/// each.
fn read_starts(opts: &Simulation, file: &str) -> Result<(Vec<Start>, Vec<usize>), CliError> {
    let coords = &opts.tensor.coordinates().dual;
    let parameters = &opts.tensor.coordinates().parameters;
    let text =
        std::fs::read_to_string(file).map_err(|e| invalid(format!("--ensemble {file}: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| {
        invalid(format!(
            "--ensemble {file} is empty; its first line names the coordinates ({})",
            coords.join(",")
        ))
    })?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let wanted = || {
        format!(
            "it must name the coordinates of `{}` in order: {}{}",
            opts.name,
            coords.join(","),
            if parameters.is_empty() {
                String::new()
            } else {
                format!(", then any of its parameters ({})", parameters.join(", "))
            }
        )
    };
    if names.len() < coords.len() || names[..coords.len()] != coords[..] {
        return Err(invalid(format!(
            "--ensemble {file}: the header is `{header}`; {}",
            wanted()
        )));
    }
    let columns = &names[coords.len()..];
    for (k, name) in columns.iter().enumerate() {
        if !parameters.iter().any(|p| p == name) {
            return Err(invalid(format!(
                "--ensemble {file}: `{name}` in the header is no parameter of `{}`; {}",
                opts.name,
                wanted()
            )));
        }
        if columns[..k].contains(name) {
            return Err(invalid(format!(
                "--ensemble {file}: the header names the parameter {name} twice"
            )));
        }
    }
    let (mut starts, mut at) = (Vec::new(), Vec::new());
    for (k, line) in lines {
        if starts.len() == MAX_RUNS {
            return Err(invalid(format!(
                "--ensemble {file} holds more than {MAX_RUNS} runs; split it"
            )));
        }
        let values = numbers(&format!("--ensemble {file}, line {}", k + 1), line)?;
        if values.len() != names.len() {
            return Err(invalid(format!(
                "--ensemble {file}, line {}: {} values for the {} columns {}",
                k + 1,
                values.len(),
                names.len(),
                names.join(",")
            )));
        }
        let (mu0, own) = values.split_at(coords.len());
        starts.push(Start {
            mu0: mu0.to_vec(),
            params: columns
                .iter()
                .zip(own)
                .map(|(n, v)| (n.to_string(), *v))
                .collect(),
        });
        at.push(k + 1);
    }
    if starts.is_empty() {
        return Err(invalid(format!(
            "--ensemble {file} has a header and no run"
        )));
    }
    Ok((starts, at))
}
