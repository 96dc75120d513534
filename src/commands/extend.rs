//! `lie extend`: an algebra (typically a central extension) printed as spec text that parses again.

use crate::cli::ExtendArgs;
use crate::error::{invalid, CliError};
use crate::input::load;

/// Runs the sub-command.
pub fn extend(a: &ExtendArgs) -> Result<String, CliError> {
    let (file, algebra) = (a.file.as_str(), a.algebra.as_str());
    let model = load(file)?;
    if let Some(f) = model.family(algebra) {
        return Ok(lie::spec_file::print_family(
            &f.name, &f.family, &f.dual, &f.docs,
        ));
    }
    let a = model
        .algebra(algebra)
        .ok_or_else(|| invalid(format!("no algebra named `{algebra}` in `{file}`")))?;
    Ok(lie::spec_file::print_algebra(
        &a.name, &a.algebra, &a.dual, &a.docs,
    ))
}
