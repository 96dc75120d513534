//! A mutation fuzzer for the spec parser and everything `lie check` and `lie derive` run on what it
//! accepts. Inputs are the spec files of `examples/specs/` mutated at random (tokens and characters
//! inserted, deleted, replaced, duplicated), up to 4 KiB. No input may panic. A panicking input is
//! written to `tests/fuzz/crashes/` and every file there is replayed as a regression test.
//!
//! `cargo test --test fuzz` fuzzes for 10 seconds; `LIE_FUZZ_SECONDS=N` sets the budget.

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

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut s: Vec<char> = text.chars().collect();
    for _ in 0..1 + rng.below(6) {
        let at = rng.below(s.len() + 1);
        match rng.below(6) {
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
            _ => {}
        }
        s.truncate(4096);
    }
    s.into_iter().collect()
}

/// Everything the command does with an input; returns normally unless something panics.
fn exercise(text: &str) {
    let Ok(model) = lie_spec::load(text) else {
        return;
    };
    for a in &model.algebras {
        let printed = lie_spec::print_algebra(&a.name, &a.algebra, &a.dual, &a.docs);
        let again = lie_spec::load(&printed).expect("printed specs parse");
        assert_eq!(again.algebras[0].algebra, a.algebra);
        let _ = a.algebra.second_cohomology();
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
        let _ = s.tensor.casimirs(2);
    }
}

fn fuzz_for(budget: Duration, seed: u64) -> usize {
    let seeds = seeds();
    let mut rng = Rng(seed | 1);
    let start = Instant::now();
    let mut runs = 0;
    while start.elapsed() < budget {
        let base = &seeds[rng.below(seeds.len())];
        let mut input = mutate(&mut rng, base);
        if rng.below(4) == 0 {
            input = mutate(&mut rng, &input);
        }
        let outcome = catch_unwind(AssertUnwindSafe(|| exercise(&input)));
        if outcome.is_err() {
            let name = format!(
                "{}/tests/fuzz/crashes/crash-{seed}-{runs}.lie",
                env!("CARGO_MANIFEST_DIR")
            );
            std::fs::write(&name, &input).unwrap();
            panic!("input panicked; saved as {name}");
        }
        runs += 1;
    }
    runs
}

#[test]
fn fuzz_the_parser_and_the_command_path() {
    let secs: u64 = std::env::var("LIE_FUZZ_SECONDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10);
    let seed: u64 = std::env::var("LIE_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x5eed);
    let runs = fuzz_for(Duration::from_secs(secs), seed);
    eprintln!("fuzz: {runs} inputs in {secs} s, no panic");
    assert!(runs > 0);
}

#[test]
fn the_crash_corpus_stays_fixed() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz/crashes");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "lie") {
            let text = std::fs::read_to_string(&p).unwrap();
            exercise(&text);
        }
    }
}
