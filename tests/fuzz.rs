//! A mutation fuzzer for the spec parser and everything `lie check` and `lie derive` run on what it
//! accepts. Inputs are the spec files of `examples/specs/` mutated at random (tokens and characters
//! inserted, deleted, replaced, duplicated), up to 64 KiB, now and then with a long run of one token (deep
//! nesting, long sums, long numbers). No input may panic or take longer than 20 seconds. Such an
//! input is written to `tests/fuzz/crashes/` and every file there is replayed as a regression test.
//! The run reports the slowest input and the peak memory of the process. A stack overflow aborts
//! the run before the input can be saved; the run is deterministic for its seed, so run it again
//! with `LIE_FUZZ_TRACE=FILE` to keep each input in FILE before it runs.
//!
//! A uniform sample of the accepted inputs goes through the export oracle at the end (`exports`
//! below): each one's JSON parses, its SymPy module runs and lambdifies, its standalone LaTeX
//! compiles, where Python and pdflatex are installed. The numeric mode checks every PDF figure.
//!
//! `cargo test --test fuzz` fuzzes for 10 seconds; `LIE_FUZZ_SECONDS=N` sets the budget and
//! `LIE_FUZZ_SEED=N` the seed.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use lie::render::Format;

const TOKENS: [&str; 44] = [
    "algebra",
    "system",
    "extend",
    "basis",
    "dual",
    "central",
    "cocycle",
    "bracket",
    "magnetic",
    "hamiltonian",
    "kinetic",
    "minus",
    "plus",
    "on",
    "Omega",
    "Vx",
    "Vy",
    "Pi",
    "Gamma",
    "{",
    "}",
    "[",
    "]",
    "(",
    ")",
    ",",
    ";",
    "=",
    "+",
    "-",
    "*",
    "/",
    "^",
    "0",
    "1",
    "2",
    "3/2",
    "1/0",
    "1e5",
    "123456789012345678901234567890",
    "///doc\n",
    "// c\n",
    "pub",
    "^64",
];

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn seeds() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/specs");
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    v.sort();
    v
}

/// The longest input the fuzzer makes.
const MAX_INPUT: usize = 64 * 1024;

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut s: Vec<char> = text.chars().collect();
    for _ in 0..1 + rng.below(6) {
        let at = rng.below(s.len() + 1);
        match rng.below(7) {
            0 if !s.is_empty() => {
                let end = (at + 1 + rng.below(12)).min(s.len());
                s.drain(at.min(s.len())..end);
            }
            1 => {
                let t = TOKENS[rng.below(TOKENS.len())];
                s.splice(at..at, format!(" {t} ").chars());
            }
            2 if at < s.len() => {
                s[at] = char::from(b" ;,=[](){}+-*/^0123456789abcXYZ_"[rng.below(32)]);
            }
            3 if !s.is_empty() => {
                let a = rng.below(s.len());
                let b = (a + rng.below(40)).min(s.len());
                let chunk: Vec<char> = s[a..b].to_vec();
                s.splice(at..at, chunk);
            }
            4 => s.insert(
                at,
                char::from_u32(rng.next() as u32 % 0x3000).unwrap_or('?'),
            ),
            // A long run of one token or character: deep nesting, long sums and products, runs
            // of signs, long numbers. Rare, as such inputs are slow to run.
            5 if rng.below(64) == 0 => {
                let runs = [
                    "(",
                    "[",
                    "{",
                    "-",
                    "+",
                    "9",
                    "mu_a+",
                    "x*",
                    "(Pi+1)^64*",
                    ")",
                ];
                let unit = runs[rng.below(runs.len())];
                let n = 1 + rng.below(MAX_INPUT / unit.len());
                s.splice(at..at, unit.repeat(n).chars());
            }
            _ => {}
        }
        s.truncate(MAX_INPUT);
    }
    s.into_iter().collect()
}

/// Everything the command does with an input; returns normally unless something panics, with
/// whether the input was accepted with a system whose exports the run's sample may take.
fn exercise(text: &str) -> bool {
    let Ok(model) = lie::spec_file::load(text) else {
        return false;
    };
    for a in &model.algebras {
        let printed = lie::spec_file::print_algebra(&a.name, &a.algebra, &a.dual, &a.docs);
        // A sum of large blocks can print past the spec size limit; below it, it parses back.
        if printed.len() <= lie::spec_file::MAX_SPEC_BYTES {
            let again = lie::spec_file::load(&printed).expect("printed specs parse");
            assert_eq!(again.algebras[0].algebra, a.algebra);
        }
        let _ = a.algebra.second_cohomology();
    }
    for f in &model.families {
        let printed = lie::spec_file::print_family(&f.name, &f.family, &f.dual, &f.docs);
        if printed.len() <= lie::spec_file::MAX_SPEC_BYTES {
            let again = lie::spec_file::load(&printed).expect("printed families parse");
            assert_eq!(again.families[0].family, f.family);
        }
    }
    for s in model.default_systems() {
        let eq = s.equations();
        for f in [
            Format::Text,
            Format::Latex,
            Format::Sympy,
            Format::Json,
            Format::Rust,
        ] {
            let out = eq.render(&s.name, f);
            if matches!(f, Format::Json) {
                if let Err(e) = serde_json::from_str::<serde_json::Value>(&out) {
                    panic!("the JSON of `{}` does not parse: {e}", s.name);
                }
            }
        }
        if let Ok(c) = s.tensor.casimirs(2) {
            let _ = s.tensor.special_values(2, &c);
        }
    }
    !model.default_systems().is_empty()
}

/// What a fuzzing run saw: how many inputs, and the slowest one.
struct Run {
    exports: String,
    inputs: usize,
    slowest: Duration,
    slowest_len: usize,
    slowest_path: String,
}

/// No single input may take longer than this (a hang, or work without bound). The limit is far
/// above what any input needs, to leave room for a debug build on a slow machine.
const SLOW: Duration = Duration::from_secs(20);

fn save(kind: &str, seed: u64, runs: usize, input: &str) -> String {
    let name = format!(
        "{}/tests/fuzz/crashes/{kind}-{seed}-{runs}.lie",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::write(&name, input).unwrap();
    name
}

fn fuzz_for(budget: Duration, seed: u64) -> Run {
    let seeds = seeds();
    let mut rng = Rng(seed | 1);
    let start = Instant::now();
    let mut runs = 0;
    let mut slowest = Duration::ZERO;
    let mut slowest_len = 0;
    let mut slowest_input = String::new();
    let trace = std::env::var_os("LIE_FUZZ_TRACE");
    let cap = exports::sample_size(budget);
    let mut pick = Rng(seed.rotate_left(32) | 1);
    let (mut sample, mut accepted_count) = (Vec::new(), 0usize);
    while start.elapsed() < budget {
        let base = &seeds[rng.below(seeds.len())];
        let mut input = mutate(&mut rng, base);
        if rng.below(4) == 0 {
            input = mutate(&mut rng, &input);
        }
        if let Some(path) = &trace {
            // A stack overflow aborts the process, past any `catch_unwind`: with
            // `LIE_FUZZ_TRACE=FILE`, the input about to run is always in FILE.
            std::fs::write(path, &input).unwrap();
        }
        let began = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| exercise(&input)));
        let took = began.elapsed();
        let Ok(accepted) = outcome else {
            let name = save("crash", seed, runs, &input);
            panic!("input panicked; saved as {name}");
        };
        if accepted {
            // A uniform sample of the accepted inputs (reservoir), for the export oracle.
            if sample.len() < cap {
                sample.push((runs, input.clone()));
            } else {
                let r = pick.below(accepted_count + 1);
                if r < cap {
                    sample[r] = (runs, input.clone());
                }
            }
            accepted_count += 1;
        }
        if took > SLOW {
            let name = save("slow", seed, runs, &input);
            panic!("input took {took:?} (limit {SLOW:?}); saved as {name}");
        }
        if took > slowest {
            slowest = took;
            slowest_len = input.len();
            slowest_input = input;
        }
        runs += 1;
    }
    let keep = std::env::temp_dir().join(format!("lie-fuzz-slowest-{seed}.lie"));
    let _ = std::fs::write(&keep, slowest_input);
    let texts: Vec<String> = sample.iter().map(|(_, t)| t.clone()).collect();
    let checked = exports::check(&texts, &format!("fuzz-{seed}"));
    if let Err((k, why)) = &checked.failure {
        let name = save("export", seed, sample[*k].0, &sample[*k].1);
        panic!("an export of an accepted input does not run: {why}; saved as {name}");
    }
    Run {
        exports: checked.summary,
        inputs: runs,
        slowest,
        slowest_len,
        slowest_path: keep.display().to_string(),
    }
}

/// The peak resident memory of this process in KiB, where the system reports it.
fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// A number from the environment, or `default`.
fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn fuzz_the_parser_and_the_command_path() {
    let secs = env_u64("LIE_FUZZ_SECONDS", 10);
    let seed = env_u64("LIE_FUZZ_SEED", 0x5eed);
    let run = fuzz_for(Duration::from_secs(secs), seed);
    let memory = peak_memory_kib().map_or("unknown".to_string(), |k| format!("{} MiB", k / 1024));
    eprintln!(
        "fuzz: seed {seed}, {} inputs in {secs} s, no panic; slowest input {:?} ({} bytes, kept in {}); peak memory {memory}; exports of a sample: {}",
        run.inputs, run.slowest, run.slowest_len, run.slowest_path, run.exports
    );
    assert!(run.inputs > 0);
}

#[test]
fn the_crash_corpus_stays_fixed() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz/crashes");
    let mut corpus = Vec::new();
    let mut paths: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .collect();
    paths.sort_by_key(|e| e.path());
    for e in paths {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "lie") {
            let text = std::fs::read_to_string(&p).unwrap();
            let began = Instant::now();
            if exercise(&text) {
                corpus.push(text);
            }
            let took = began.elapsed();
            // A saved slow input stays fast: `slow-2-93762.lie` (a 63 000-digit number in a name
            // list) took 23 s when every literal was read through syn.
            assert!(took < SLOW, "{} took {took:?}", p.display());
        }
    }
    // The saved inputs' exports run too (an `export-…` input was one whose export did not).
    let checked = exports::check(&corpus, "corpus");
    if let Err((k, why)) = checked.failure {
        panic!(
            "an export of a saved input does not run: {why}\n{}",
            corpus[k]
        );
    }
    eprintln!("exports of the corpus: {}", checked.summary);
}

/// The numeric mode: the arguments of `lie simulate` and `lie body`, mutated (numbers replaced by
/// extreme, tiny, negative, non-finite or scaled values; methods, shapes and options swapped,
/// dropped or repeated), run in process. Beyond no panic and no input over 20 s, an accepted run
/// must hand out only finite samples and a body only finite masses: a wrong answer with exit 0 is
/// a failure. Runs longer than 10⁵ steps are skipped (the documented limit is 10⁹ steps; such a
/// run is slow by request, not by fault).
mod numeric {
    use super::*;
    use clap::Parser;
    use lie_cli::cli::{Cli, Command};

    const BASES: [&str; 20] = [
        "continue examples/specs/heavy_top.lie --system HeavyTop --param I1=1 --param I2=1 --param I3=1/2 --param m=1 --param g=1 --param l=1 --at 0,0,1,0,0,1 --vary M3=1..3 --steps 20 --format json",
        "continue examples/specs/circulation.lie --system Circulation --mass 1,2,4 --param Gamma=1 --at 0.05,0,0 --vary Pi=0.05..0.8 --steps 20",
        "stability examples/specs/circulation.lie --system Circulation --mass 1,2,4 --at w,0,0 --region w=0..1,Gamma=0..2",
        "stability examples/specs/heavy_top.lie --system HeavyTop --at 0,0,L,0,0,1 --param I2=I1 --param I3=1/2 --format json",
        "lyapunov examples/specs/heavy_top.lie --system HeavyTop --param I1=1 --param I2=1 --param I3=1/2 --param m=1 --param g=1 --param l=1 --mu0 0.1,0.2,3,0,0.6,0.8 --t-end 20 --interval 1 --format json",
        "lyapunov examples/specs/so3.lie --system So3 --mass 1,2,3 --mu0 0,1,0 --t-end 10 --interval 0.5 --method rk4 --dt 0.01 --format csv",
        "plot examples/specs/circulation.lie --system Circulation --param Gamma=1 --body ellipse:1,0.5 --mu0 0.142353,2.356194,0 --t-end 1 --dt 0.01 --portrait",
        "plot examples/specs/heavy_top.lie --system HeavyTop --param I1=1 --param I2=1 --param I3=2 --param m=1 --param g=1 --param l=1 --mu0 0.1,0.2,3,0,0.6,0.8 --t-end 2 --dt 0.01",
        "stability examples/specs/heavy_top.lie --system HeavyTop --at 0,0,3,0,0,1 --param I1=1 --param I2=1 --param I3=2 --param m=1 --param g=1 --param l=1 --format json",
        "stability examples/specs/heavy_top.lie --system HeavyTop --at 0,0,2.1,0,0,1 --param I1=1 --param I2=1 --param I3=1/2 --param m=1 --param g=1 --param l=1 --conserved M3 --format json",
        "stability examples/specs/so3.lie --system RigidBody --at 0,0,0 --conserved m1^2+m2^2+m3^2",
        "stability examples/specs/circulation.lie --system Circulation --at 1/4,0,0 --mass 1,2,4 --param Gamma=1 --format json",
        "equilibria examples/specs/circulation.lie --system Circulation --casimir 1 --param Gamma=0 --mass 1,1,4 --format json",
        "simulate examples/specs/kirchhoff.lie --system Ellipsoid --param I1=1 --param I2=2 --param I3=3 --param m1=1 --param m2=2 --param m3=3 --mu0 1,0.5,0.2,1,0.3,2 --t-end 2 --dt 0.01 --method midpoint",
        "simulate examples/specs/circulation.lie --system Circulation --param Gamma=1 --body ellipse:1,0.5 --mu0 0.142353,2.356194,0 --t-end 2 --dt 0.01",
        "simulate examples/specs/circulation.lie --system Circulation --param Gamma=1 --mass 1,2,3 --mu0 0.1,1,0 --t-end 2 --dt 0.05 --method midpoint",
        "simulate examples/specs/circulation.lie --system Circulation --param Gamma=1 --mass 1,2,3 --mu0 0.1,1,0 --t-end 5 --dt 0.5 --method dopri",
        "simulate examples/specs/so3.lie --system So3 --mass 1,2,3 --mu0 1,0.1,0.2 --t-end 3 --dt 0.1 --method splitting",
        "body polygon tests/bodies/pentagon.csv --panels 100",
        "body joukowski --epsilon 0.1 --delta 0.05 --format json",
    ];

    const VALUES: [&str; 16] = [
        "0",
        "-0",
        "-1",
        "1e-300",
        "1e300",
        "1e308",
        "-1e308",
        "NaN",
        "inf",
        "-inf",
        "1e-9",
        "3",
        "1e9",
        "0.5",
        "2.5e-7",
        "12345678901234567890",
    ];

    const SWAPS: [&str; 20] = [
        "--interval",
        "--conserved",
        "M3",
        "rk4",
        "dopri",
        "dop853",
        "midpoint",
        "splitting",
        "--every",
        "--atol",
        "--rtol",
        "--param",
        "Gamma=1e8",
        "circle:1",
        "ellipse:1,1e-9",
        "joukowski:0.1,0.05",
        "karman-trefftz:0.1,0.05,3",
        "--body",
        "--mass",
        "--format",
    ];

    fn mutate_number(rng: &mut Rng, x: &str) -> String {
        match rng.below(4) {
            0 => VALUES[rng.below(VALUES.len())].to_string(),
            1 => x.parse::<f64>().map_or(x.to_string(), |v| {
                format!("{}", v * 10f64.powi(rng.below(61) as i32 - 30))
            }),
            2 => format!("-{x}"),
            _ => x.to_string(),
        }
    }

    fn mutate(rng: &mut Rng, base: &str) -> Vec<String> {
        let mut args: Vec<String> = base.split(' ').map(String::from).collect();
        for _ in 0..1 + rng.below(3) {
            let k = 1 + rng.below(args.len() - 1);
            match rng.below(5) {
                // A number inside the argument (lists like 0.1,1,0 and KIND:a,b too).
                0 | 1 => {
                    let (head, list) = match args[k].split_once(':') {
                        Some((h, l)) => (format!("{h}:"), l.to_string()),
                        None => (String::new(), args[k].clone()),
                    };
                    let mut parts: Vec<String> = list.split(',').map(String::from).collect();
                    let p = rng.below(parts.len());
                    let (name, value) = match parts[p].split_once('=') {
                        Some((n, v)) => (format!("{n}="), v.to_string()),
                        None => (String::new(), parts[p].clone()),
                    };
                    parts[p] = format!("{name}{}", mutate_number(rng, &value));
                    args[k] = format!("{head}{}", parts.join(","));
                }
                2 => args[k] = SWAPS[rng.below(SWAPS.len())].to_string(),
                3 => {
                    args.remove(k);
                }
                _ => {
                    let a = args[k].clone();
                    args.insert(k, a);
                }
            }
        }
        args
    }

    fn steps(args: &[String]) -> f64 {
        let at = |flag: &str| {
            args.iter()
                .position(|a| a == flag)
                .and_then(|i| args.get(i + 1))
                .and_then(|v| v.parse::<f64>().ok())
        };
        let step = match (at("--dt"), at("--interval")) {
            (Some(h), Some(i)) => h.min(i),
            (h, i) => h.or(i).unwrap_or(0.0),
        };
        match at("--t-end") {
            Some(t) if step > 0.0 => t / step,
            _ => 0.0,
        }
    }

    /// Runs the command line through the command's own dispatcher; an accepted run must print
    /// only finite numbers (a CSV or JSON trajectory, verdicts, masses).
    fn exercise(args: &[String]) {
        // A figure goes to a scratch folder, named after the mutation (which cannot drop it).
        let figures = std::env::temp_dir().join(format!("lie-fuzz-plot-{}", std::process::id()));
        let mut argv: Vec<String> = std::iter::once("lie".to_string())
            .chain(args.iter().cloned())
            .collect();
        let region = args.iter().any(|a| a == "--region");
        if args[0] == "plot" || region {
            let _ = std::fs::remove_dir_all(&figures);
            argv.extend(["--out".to_string(), figures.display().to_string()]);
        }
        let Ok(cli) = Cli::try_parse_from(argv) else {
            return;
        };
        match &cli.command {
            Some(Command::Simulate(_)) if steps(args) > 1e5 => return,
            Some(Command::Plot(_) | Command::Lyapunov(_)) if steps(args) > 1e4 => return,
            Some(Command::Continue(c)) if c.steps > 1000 => return,
            Some(
                Command::Simulate(_)
                | Command::Plot(_)
                | Command::Stability(_)
                | Command::Equilibria(_)
                | Command::Lyapunov(_)
                | Command::Continue(_)
                | Command::Body(_),
            ) => {}
            _ => return,
        }
        if matches!(cli.command, Some(Command::Plot(_))) || region {
            if lie_cli::commands::run_to(cli, &mut std::io::sink()).is_ok() {
                check_figures(&figures, &args.join(" "));
            }
            return;
        }
        let simulate = matches!(cli.command, Some(Command::Simulate(_)));
        // A Lyapunov or branch document has no field that may be null.
        let no_null = matches!(
            cli.command,
            Some(Command::Lyapunov(_) | Command::Continue(_))
        );
        let mut streamed = Vec::new();
        let Ok(out) = lie_cli::commands::run_to(cli, &mut streamed) else {
            return;
        };
        if simulate {
            let text = String::from_utf8(streamed).expect("UTF-8 output");
            if text.starts_with('{') {
                assert!(
                    !text.contains("null"),
                    "a non-finite sample was accepted: lie {}",
                    args.join(" ")
                );
            } else {
                for line in text.lines().skip(1) {
                    for cell in line.split(',') {
                        let x: f64 = cell.parse().expect("a number");
                        assert!(x.is_finite(), "a non-finite sample was accepted: {line}");
                    }
                }
            }
        } else {
            assert!(
                !(out.contains("NaN") || out.contains("inf") || no_null && out.contains("null")),
                "a non-finite answer was accepted: lie {}\n{out}",
                args.join(" ")
            );
        }
    }

    /// Every PDF `lie plot` wrote parses: its header, its cross-reference table (each object at
    /// the offset the table gives), its trailer; and where MuPDF's `mutool` is installed, it
    /// renders the first page without a complaint.
    fn check_figures(dir: &std::path::Path, line: &str) {
        let mut pdfs = 0;
        for e in std::fs::read_dir(dir).expect("the figures' folder") {
            let path = e.unwrap().path();
            if path.extension().is_none_or(|x| x != "pdf") {
                continue;
            }
            let bytes = std::fs::read(&path).unwrap();
            if let Err(why) = pdf_structure(&bytes) {
                panic!("{} does not parse ({why}): lie {line}", path.display());
            }
            if let Ok(r) = std::process::Command::new("mutool")
                .args(["draw", "-F", "png", "-o"])
                .arg(dir.join("page.png"))
                .arg(&path)
                .arg("1")
                .output()
            {
                let complaints = String::from_utf8_lossy(&r.stderr);
                let complaints: Vec<&str> = complaints
                    .lines()
                    .filter(|l| {
                        !l.contains("ICC support is not available") && !l.starts_with("page ")
                    })
                    .collect();
                assert!(
                    r.status.success() && complaints.is_empty(),
                    "mutool on {}: {complaints:?}: lie {line}",
                    path.display()
                );
            }
            pdfs += 1;
        }
        // `lie plot` writes two figures or more, a region one.
        let least = if line.contains("--region") { 1 } else { 2 };
        assert!(pdfs >= least, "wrote {pdfs} PDF files: lie {line}");
    }

    /// The PDF's structure, read from its end: `startxref` gives the table, whose every object in
    /// use begins `k 0 obj` at its byte offset; the trailer names the catalogue.
    fn pdf_structure(b: &[u8]) -> Result<(), String> {
        let find = |hay: &[u8], needle: &[u8]| hay.windows(needle.len()).position(|w| w == needle);
        let rfind =
            |hay: &[u8], needle: &[u8]| hay.windows(needle.len()).rposition(|w| w == needle);
        let end = b.trim_ascii_end();
        if !b.starts_with(b"%PDF-1.") || !end.ends_with(b"%%EOF") {
            return Err("no %PDF- header or %%EOF end".into());
        }
        let at = rfind(b, b"startxref").ok_or("no startxref")?;
        let tail = String::from_utf8_lossy(&b[at + 9..]);
        let offset: usize = tail
            .split_whitespace()
            .next()
            .and_then(|v| v.parse().ok())
            .ok_or("no offset after startxref")?;
        let table = b.get(offset..at).ok_or("startxref past the end")?;
        let table = std::str::from_utf8(table).map_err(|_| "a table that is not ASCII")?;
        let mut lines = table.lines();
        if lines.next() != Some("xref") {
            return Err(format!("no xref at offset {offset}"));
        }
        let head: Vec<usize> = lines
            .next()
            .ok_or("no xref section")?
            .split_whitespace()
            .filter_map(|v| v.parse().ok())
            .collect();
        let [first, count] = head[..] else {
            return Err("a malformed xref section header".into());
        };
        for k in first..first + count {
            let entry = lines.next().ok_or("the xref table ends early")?;
            let parts: Vec<&str> = entry.split_whitespace().collect();
            if parts.len() != 3 {
                return Err(format!("xref entry {k} malformed: {entry:?}"));
            }
            if parts[2] == "n" {
                let at: usize = parts[0].parse().map_err(|_| format!("entry {k}"))?;
                let obj = format!("{k} 0 obj");
                if !b.get(at..).is_some_and(|t| t.starts_with(obj.as_bytes())) {
                    return Err(format!("object {k} is not at offset {at}"));
                }
            }
        }
        let trailer = find(table.as_bytes(), b"trailer").ok_or("no trailer")?;
        if find(&table.as_bytes()[trailer..], b"/Root").is_none() {
            return Err("the trailer names no /Root".into());
        }
        Ok(())
    }

    /// The PDF check can fail: a figure of `lie plot` passes it, and fails it once a byte is
    /// inserted before its objects (every offset moves) or its trailer is cut off.
    #[test]
    fn the_pdf_check_sees_a_moved_object() {
        std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).unwrap();
        let dir = std::env::temp_dir().join(format!("lie-fuzz-pdf-{}", std::process::id()));
        let argv = [
            "lie",
            "plot",
            "examples/specs/so3.lie",
            "--system",
            "RigidBody",
            "--mu0",
            "1,0.5,0.2",
            "--t-end",
            "1",
            "--dt",
            "0.1",
            "--out",
            dir.to_str().unwrap(),
        ];
        let cli = Cli::try_parse_from(argv).unwrap();
        lie_cli::commands::run_to(cli, &mut std::io::sink()).unwrap();
        let pdf = std::fs::read(dir.join("coordinates.pdf")).unwrap();
        assert_eq!(pdf_structure(&pdf), Ok(()));
        let mut moved = pdf.clone();
        moved.insert(12, b' ');
        let why = pdf_structure(&moved).unwrap_err();
        assert!(why.contains("at offset"), "{why}");
        let cut = &pdf[..pdf.len() - 40];
        assert!(pdf_structure(cut).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn fuzz_the_numeric_arguments() {
        let secs = env_u64("LIE_FUZZ_NUMERIC_SECONDS", 10);
        let seed = env_u64("LIE_FUZZ_SEED", 0x5eed);
        std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).unwrap();
        let mut rng = Rng(seed | 1);
        let start = Instant::now();
        let (mut runs, mut slowest) = (0usize, (Duration::ZERO, String::new()));
        // A figure takes a second where a run takes milliseconds: `lie plot` gets at most a
        // third of the budget.
        let mut plotting = Duration::ZERO;
        while start.elapsed() < Duration::from_secs(secs) {
            let mut base = BASES[rng.below(BASES.len())];
            let draws = |b: &str| b.starts_with("plot") || b.contains("--region");
            while draws(base) && plotting * 3 > start.elapsed() {
                base = BASES[rng.below(BASES.len())];
            }
            let args = mutate(&mut rng, base);
            let line = args.join(" ");
            let began = Instant::now();
            // On a thread of its own, so that a hang is reported with its input rather than
            // stopping the test.
            let (done, finished) = std::sync::mpsc::channel();
            let run = args.clone();
            std::thread::spawn(move || {
                let outcome = catch_unwind(AssertUnwindSafe(|| exercise(&run)));
                let _ = done.send(outcome.is_ok());
            });
            let outcome = match finished.recv_timeout(SLOW) {
                Ok(true) => Ok(()),
                Ok(false) => Err(()),
                Err(_) => panic!("numeric input ran past {SLOW:?}: lie {line}"),
            };
            let took = began.elapsed();
            if draws(base) {
                plotting += took;
            }
            if outcome.is_err() {
                panic!("numeric input panicked or was accepted wrong: lie {line}");
            }
            assert!(took <= SLOW, "numeric input took {took:?}: lie {line}");
            if took > slowest.0 {
                slowest = (took, line);
            }
            runs += 1;
        }
        eprintln!(
            "numeric fuzz: seed {seed}, {runs} inputs in {secs} s; slowest {:?}: lie {}",
            slowest.0, slowest.1
        );
        assert!(runs > 0);
    }
}

/// The export oracle: for a sample of the accepted inputs, `lie derive`'s exports run by their
/// consumers. Every JSON document parses; every SymPy module executes and its right-hand side
/// lambdifies and evaluates at a point (where python3 with SymPy is installed; a module that takes
/// over 10 s is counted, not failed: a kinetic system's general mass matrix is inverted
/// symbolically, 13 s in dimension 6); every standalone LaTeX document compiles (where pdflatex is).
mod exports {
    use std::path::Path;
    use std::process::{Command, Output, Stdio};
    use std::time::{Duration, Instant};

    use clap::Parser;
    use lie_cli::cli::Cli;

    /// How many accepted inputs a run of this budget sends to the oracle: 3 for the default 10 s,
    /// 16 for CI's 150 s (a LaTeX compilation takes half a second, a module up to 10).
    pub fn sample_size(budget: Duration) -> usize {
        (budget.as_secs() as usize / 10 + 2).min(16)
    }

    /// What the oracle found: the first failure (the input's place in the sample and why), and a
    /// line on what it checked.
    pub struct Checked {
        pub failure: Result<(), (usize, String)>,
        pub summary: String,
    }

    /// `lie derive FILE --format F [--standalone]` through the command's dispatcher.
    fn derive(file: &Path, format: &str) -> Option<String> {
        let file = file.to_str().expect("a UTF-8 temporary path");
        let mut argv = vec!["lie", "derive", file, "--format", format];
        if format == "latex" {
            argv.push("--standalone");
        }
        let cli = Cli::try_parse_from(argv).expect("the derive command line parses");
        let mut streamed = Vec::new();
        lie_cli::commands::run_to(cli, &mut streamed).ok()
    }

    /// `command` run to its end, or killed after `limit` (then `None`).
    fn run_within(command: &mut Command, limit: Duration) -> Option<Output> {
        let mut child = command
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .ok()?;
        let start = Instant::now();
        while child.try_wait().ok()?.is_none() {
            if start.elapsed() > limit {
                let _ = child.kill();
                let _ = child.wait();
                return None;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        child.wait_with_output().ok()
    }

    fn has(program: &str, args: &[&str]) -> bool {
        Command::new(program)
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    }

    /// Each module executes, and each system's `rhs` lambdifies in its coordinates (velocities,
    /// for a kinetic system) and parameters and evaluates at a point (a division by zero there is the point's, not the
    /// module's, fault). Prints `{"ok": n, "slow": n, "bad": [[k, why], …]}`.
    const SYMPY_ORACLE: &str = r#"
import json, signal, sys, types
import sympy

def over(*_):
    raise TimeoutError

signal.signal(signal.SIGALRM, over)
ok, slow, bad = 0, 0, []
for k, path in json.load(open(sys.argv[1])):
    signal.alarm(10)
    try:
        ns = {}
        exec(compile(open(path).read(), path, "exec"), ns)
        systems = ns.get("systems")
        systems = list(systems.values()) if isinstance(systems, dict) else [types.SimpleNamespace(**ns)]
        for s in systems:
            args = list(s.coordinates) + list(getattr(s, "velocities", [])) + list(s.parameters)
            f = sympy.lambdify(args, list(s.rhs))
            point = [1 + (0.6180339887 * (i + 1)) % 1 for i in range(len(args))]
            try:
                v = f(*point)
            except ZeroDivisionError:
                continue
            if len(v) != len(s.coordinates):
                raise ValueError(f"{len(v)} right-hand sides for {len(s.coordinates)} coordinates")
        ok += 1
    except TimeoutError:
        slow += 1
    except Exception as e:
        bad.append([k, f"{type(e).__name__}: {str(e)[:300]}"])
    finally:
        signal.alarm(0)
print(json.dumps({"ok": ok, "slow": slow, "bad": bad}))
"#;

    /// Runs the oracle on `texts` (accepted inputs), in a scratch folder named after `tag`.
    pub fn check(texts: &[String], tag: &str) -> Checked {
        let dir =
            std::env::temp_dir().join(format!("lie-fuzz-exports-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut modules = Vec::new();
        let mut documents = Vec::new();
        let mut failure = Ok(());
        let mut json = 0;
        for (k, text) in texts.iter().enumerate() {
            let spec = dir.join(format!("in{k}.lie"));
            std::fs::write(&spec, text).unwrap();
            if let Some(doc) = derive(&spec, "json") {
                if let Err(e) = serde_json::from_str::<serde_json::Value>(&doc) {
                    failure = failure.and(Err((k, format!("its JSON does not parse: {e}"))));
                }
                json += 1;
            }
            if let Some(module) = derive(&spec, "sympy") {
                let path = dir.join(format!("m{k}.py"));
                std::fs::write(&path, module).unwrap();
                modules.push((k, path.display().to_string()));
            }
            if let Some(doc) = derive(&spec, "latex") {
                documents.push((k, doc));
            }
        }
        let mut summary = vec![format!("{json} JSON documents parse")];
        if modules.is_empty() {
        } else if has("python3", &["-c", "import sympy"]) {
            let list = dir.join("modules.json");
            std::fs::write(&list, serde_json::to_string(&modules).unwrap()).unwrap();
            let out = run_within(
                Command::new("python3")
                    .arg("-c")
                    .arg(SYMPY_ORACLE)
                    .arg(&list),
                Duration::from_secs(30 * modules.len() as u64),
            )
            .expect("the SymPy oracle ends");
            let stdout = String::from_utf8_lossy(&out.stdout);
            let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|_| {
                panic!(
                    "the SymPy oracle failed: {}",
                    String::from_utf8_lossy(&out.stderr)
                )
            });
            if let Some(b) = v["bad"].as_array().and_then(|b| b.first()) {
                let k = b[0].as_u64().unwrap() as usize;
                failure = failure.and(Err((k, format!("its SymPy module fails: {}", b[1]))));
            }
            summary.push(format!(
                "{} SymPy modules run and lambdify ({} took over 10 s)",
                v["ok"], v["slow"]
            ));
        } else {
            summary.push("SymPy modules skipped (no python3 with sympy)".to_string());
        }
        if documents.is_empty() {
        } else if has("pdflatex", &["--version"]) {
            let mut compiled = 0;
            for (k, doc) in &documents {
                let name = format!("d{k}");
                std::fs::write(dir.join(format!("{name}.tex")), doc).unwrap();
                let out = run_within(
                    Command::new("pdflatex")
                        .args(["-interaction=nonstopmode", "-halt-on-error"])
                        .arg(format!("{name}.tex"))
                        .current_dir(&dir),
                    Duration::from_secs(60),
                );
                match out {
                    Some(o) if o.status.success() => compiled += 1,
                    Some(o) => {
                        let log = String::from_utf8_lossy(&o.stdout);
                        let error = log
                            .lines()
                            .skip_while(|l| !l.starts_with('!'))
                            .take(4)
                            .collect::<Vec<_>>()
                            .join(" / ");
                        failure =
                            failure.and(Err((*k, format!("its LaTeX does not compile: {error}"))));
                    }
                    None => {
                        failure = failure.and(Err((*k, "its LaTeX took over 60 s".to_string())));
                    }
                }
            }
            summary.push(format!("{compiled} LaTeX documents compile"));
        } else {
            summary.push("LaTeX skipped (no pdflatex)".to_string());
        }
        if failure.is_ok() {
            let _ = std::fs::remove_dir_all(&dir);
        }
        Checked {
            failure,
            summary: summary.join(", "),
        }
    }
}
