//! `lie check`: validate every item of a spec file and say what was checked.

use lie::spec_file::verdict::{algebra_verdict, family_verdict, system_verdict};
use lie::spec_file::Model;

/// The verdicts on every item of a file.
pub fn check(model: &Model) -> String {
    let mut out = String::new();
    let lines = (model.algebras.iter().map(algebra_verdict))
        .chain(model.families.iter().map(family_verdict))
        .chain(model.systems.iter().map(system_verdict));
    for line in lines {
        out.push_str(&line);
        out.push('\n');
    }
    let n = model.algebras.len() + model.families.len() + model.systems.len();
    out.push_str(&format!(
        "{n} item{} checked, all valid\n",
        if n == 1 { "" } else { "s" }
    ));
    out
}
