//! Compiler-style diagnostics for spec files: the message, then the file, line and column, the
//! source line and a caret under the offending token.

use crate::{Diagnostic, Location};

/// Renders one diagnostic of `source` (the text given to [`crate::load`]) in the style of rustc.
pub fn render(file: &str, source: &str, d: &Diagnostic) -> String {
    render_at(file, source, d.location, &d.message)
}

/// Renders a message at a place of `source`.
pub fn render_at(file: &str, source: &str, at: Location, message: &str) -> String {
    let line = at.line.max(1) as usize;
    let text = source.lines().nth(line - 1).unwrap_or("");
    let width = if at.end_line == at.line && at.end_column > at.column {
        (at.end_column - at.column) as usize
    } else {
        1
    };
    let num = line.to_string();
    let pad = " ".repeat(num.len());
    let (shown, column, width) = window(text, at.column as usize, width);
    let lead: String = shown
        .chars()
        .take(column)
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    format!(
        "error: {message}\n{pad}--> {file}:{line}:{col}\n{pad} |\n{num} | {shown}\n{pad} | {lead}{carets}\n",
        col = at.column as usize + 1,
        carets = "^".repeat(width)
    )
}

/// The most characters of a source line a diagnostic shows; a longer line is cut to a window
/// around the error, marked with `…` where it was cut.
pub const MAX_SHOWN: usize = 120;

/// The part of `text` to show for an error at character `column` spanning `width` characters,
/// the error's column in it, and the width of the carets.
fn window(text: &str, column: usize, width: usize) -> (String, usize, usize) {
    let chars: Vec<char> = text.chars().collect();
    if chars.len() <= MAX_SHOWN {
        return (text.to_string(), column, width);
    }
    let width = width.min(MAX_SHOWN / 2);
    let from = column.saturating_sub(MAX_SHOWN / 2).min(chars.len());
    let to = (from + MAX_SHOWN).min(chars.len());
    let mut shown = String::new();
    let mut at = column - from;
    if from > 0 {
        shown.push('…');
        at += 1;
    }
    shown.extend(&chars[from..to]);
    if to < chars.len() {
        shown.push('…');
    }
    (shown, at, width)
}
