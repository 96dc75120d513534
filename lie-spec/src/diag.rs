//! Compiler-style diagnostics for spec files: the message, then the file, line and column, the
//! source line and a caret under the offending token.

use proc_macro2::Span;

/// Renders one diagnostic for a span of `source` (the text given to [`crate::load`]).
pub fn render(file: &str, source: &str, span: Span, message: &str) -> String {
    let start = span.start();
    let end = span.end();
    let line = start.line.max(1);
    let text = source.lines().nth(line - 1).unwrap_or("");
    let width = if end.line == start.line && end.column > start.column {
        end.column - start.column
    } else {
        1
    };
    let num = line.to_string();
    let pad = " ".repeat(num.len());
    let lead: String = text
        .chars()
        .take(start.column)
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    format!(
        "error: {message}\n{pad}--> {file}:{line}:{col}\n{pad} |\n{num} | {text}\n{pad} | {lead}{carets}\n",
        col = start.column + 1,
        carets = "^".repeat(width)
    )
}
