//! A tour of the exact core: the standard families, their structure and second cohomology, and
//! the oscillator algebra as the central extension of se(2).
//!
//! Run with `cargo run --release --example tour`.

use lie::{families, Algebra, TwoForm};

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn main() {
    let rows: Vec<(&str, Algebra)> = vec![
        ("se(2)", families::se2()),
        ("so(3)", families::so3()),
        ("sl(2,R)", families::sl2()),
        ("h3", families::h3()),
        ("osc", families::oscillator()),
        ("se(3)", families::se3()),
        ("gl(3)", families::gl(3)),
        ("sp(4)", families::sp(2)),
        ("b(3)", families::upper_triangular(3)),
        ("n(4)", families::strictly_upper_triangular(4)),
        ("h5", families::heisenberg(2)),
    ];
    println!(
        "{:<8} {:>4} {:>7} {:>8} {:>9} {:>9} {:>10} {:>11}",
        "algebra", "dim", "centre", "[g,g]", "nilpotent", "solvable", "semisimple", "dim H^2"
    );
    for (name, g) in &rows {
        println!(
            "{:<8} {:>4} {:>7} {:>8} {:>9} {:>9} {:>10} {:>11}",
            name,
            g.dim(),
            g.center().len(),
            g.derived_algebra().len(),
            yes(g.is_nilpotent()),
            yes(g.is_solvable()),
            yes(g.is_semisimple()),
            g.second_cohomology().dim()
        );
    }

    let se2 = families::se2();
    println!("\nse(2):\n{se2}");
    let h2 = se2.second_cohomology();
    let classes: Vec<String> = h2
        .basis
        .iter()
        .map(|c| c.display_wedges(se2.names()))
        .collect();
    println!(
        "H^2(se(2)) has dimension {}, basis: {}",
        h2.dim(),
        classes.join(", ")
    );
    let ext = se2
        .central_extension(&["A"], &[TwoForm::wedge(3, 1, 2)])
        .expect("Vx*∧Vy* is a cocycle");
    println!(
        "\nthe oscillator algebra, se(2) extended by Vx*∧Vy* ({}):\n{}",
        if ext.is_split() { "split" } else { "not split" },
        ext.algebra
    );

    let bad = Algebra::builder(["a", "b", "c"])
        .bracket("a", "b", &[("c", 1)])
        .bracket("b", "c", &[("b", 1)])
        .build();
    if let Err(e) = bad {
        println!("a wrong declaration is refused:\n  {e}");
    }
}
