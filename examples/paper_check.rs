//! The machine check of the paper: one line per claim, `LABEL: holds` or `LABEL: FAILS — …`, then
//! a summary. Exits 0 whatever the verdicts.
//!
//! Run with `cargo run --release --example paper_check`.

fn main() {
    print!("{}", lie_cli::paper::report(&lie_cli::paper::check()));
}
