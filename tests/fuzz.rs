//! A mutation fuzzer for the spec parser and everything `lie check` and `lie derive` run on what it
//! accepts. Inputs are the spec files of `examples/specs/` mutated at random (tokens and characters
//! inserted, deleted, replaced, duplicated), up to 64 KiB, now and then with a long run of one token (deep
//! nesting, long sums, long numbers). No input may panic or take longer than 20 seconds. Such an
//! input is written to `tests/fuzz/crashes/` and every file there is replayed as a regression test.
//! The run reports the slowest input and the peak memory of the process. A stack overflow aborts
//! the run before the input can be saved; the run is deterministic for its seed, so run it again
//! with `LIE_FUZZ_TRACE=FILE` to keep each input in FILE before it runs.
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

/// Everything the command does with an input; returns normally unless something panics.
fn exercise(text: &str) {
    let Ok(model) = lie::spec_file::load(text) else {
        return;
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
            let _ = eq.render(&s.name, f);
        }
        if let Ok(c) = s.tensor.casimirs(2) {
            let _ = s.tensor.special_values(2, &c);
        }
    }
}

/// What a fuzzing run saw: how many inputs, and the slowest one.
struct Run {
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
        if outcome.is_err() {
            let name = save("crash", seed, runs, &input);
            panic!("input panicked; saved as {name}");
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
    Run {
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
        "fuzz: seed {seed}, {} inputs in {secs} s, no panic; slowest input {:?} ({} bytes, kept in {}); peak memory {memory}",
        run.inputs, run.slowest, run.slowest_len, run.slowest_path
    );
    assert!(run.inputs > 0);
}

#[test]
fn the_crash_corpus_stays_fixed() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz/crashes");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "lie") {
            let text = std::fs::read_to_string(&p).unwrap();
            let began = Instant::now();
            exercise(&text);
            let took = began.elapsed();
            // A saved slow input stays fast: `slow-2-93762.lie` (a 63 000-digit number in a name
            // list) took 23 s when every literal was read through syn.
            assert!(took < SLOW, "{} took {took:?}", p.display());
        }
    }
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

    const BASES: [&str; 12] = [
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

    const SWAPS: [&str; 18] = [
        "--conserved",
        "M3",
        "rk4",
        "dopri",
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
        match (at("--t-end"), at("--dt")) {
            (Some(t), Some(h)) if h > 0.0 => t / h,
            _ => 0.0,
        }
    }

    /// Runs the command line through the command's own dispatcher; an accepted run must print
    /// only finite numbers (a CSV or JSON trajectory, verdicts, masses).
    fn exercise(args: &[String]) {
        let argv = std::iter::once("lie".to_string()).chain(args.iter().cloned());
        let Ok(cli) = Cli::try_parse_from(argv) else {
            return;
        };
        match &cli.command {
            Some(Command::Simulate(_)) if steps(args) > 1e5 => return,
            Some(
                Command::Simulate(_)
                | Command::Stability(_)
                | Command::Equilibria(_)
                | Command::Body(_),
            ) => {}
            _ => return,
        }
        let simulate = matches!(cli.command, Some(Command::Simulate(_)));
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
                !out.contains("NaN") && !out.contains("inf"),
                "a non-finite answer was accepted: {out}"
            );
        }
    }

    #[test]
    fn fuzz_the_numeric_arguments() {
        let secs = env_u64("LIE_FUZZ_NUMERIC_SECONDS", 10);
        let seed = env_u64("LIE_FUZZ_SEED", 0x5eed);
        std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).unwrap();
        let mut rng = Rng(seed | 1);
        let start = Instant::now();
        let (mut runs, mut slowest) = (0usize, (Duration::ZERO, String::new()));
        while start.elapsed() < Duration::from_secs(secs) {
            let base = BASES[rng.below(BASES.len())];
            let args = mutate(&mut rng, base);
            let line = args.join(" ");
            let began = Instant::now();
            let outcome = catch_unwind(AssertUnwindSafe(|| exercise(&args)));
            let took = began.elapsed();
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
