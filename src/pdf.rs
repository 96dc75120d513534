//! A PDF drawing backend for plotters: vector lines, fills and text in one page of the figure's
//! size (one pixel is one point), written without any PDF library. Text is set in the standard
//! fonts every PDF reader has (Helvetica, and Symbol for Greek letters), so nothing is embedded;
//! characters neither has are written as `?`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};

/// A figure drawn into one PDF page, written to `path` on `present`.
pub struct PdfBackend {
    path: PathBuf,
    size: (u32, u32),
    content: String,
    /// The opacities used, by thousandths, each an `ExtGState` of the page.
    alphas: BTreeMap<u32, usize>,
    saved: bool,
}

/// Why a PDF could not be written.
#[derive(Debug)]
pub struct PdfError(std::io::Error);

impl std::fmt::Display for PdfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "cannot write the PDF: {}", self.0)
    }
}

impl std::error::Error for PdfError {}

type Result<T = ()> = std::result::Result<T, DrawingErrorKind<PdfError>>;

impl PdfBackend {
    /// A page of `size` points to be written to `path`.
    pub fn new(path: &Path, size: (u32, u32)) -> PdfBackend {
        PdfBackend {
            path: path.to_path_buf(),
            size,
            content: String::new(),
            alphas: BTreeMap::new(),
            saved: false,
        }
    }

    /// Sets the stroke or fill colour (and the opacity, through a graphics state).
    fn color(&mut self, c: BackendColor, stroke: bool) {
        let (r, g, b) = c.rgb;
        let f = |x: u8| f64::from(x) / 255.0;
        let op = if stroke { "RG" } else { "rg" };
        let _ = writeln!(self.content, "{:.3} {:.3} {:.3} {op}", f(r), f(g), f(b));
        let a = (c.alpha.clamp(0.0, 1.0) * 1000.0).round() as u32;
        let next = self.alphas.len();
        let k = *self.alphas.entry(a).or_insert(next);
        let _ = writeln!(self.content, "/GA{k} gs");
    }

    /// The point in PDF coordinates (origin at the bottom left).
    fn at(&self, (x, y): BackendCoord) -> (f64, f64) {
        (f64::from(x), f64::from(self.size.1) - f64::from(y))
    }

    fn path<I: IntoIterator<Item = BackendCoord>>(&mut self, points: I) -> bool {
        let mut any = false;
        for (k, p) in points.into_iter().enumerate() {
            let (x, y) = self.at(p);
            let op = if k == 0 { "m" } else { "l" };
            let _ = writeln!(self.content, "{x} {y} {op}");
            any = true;
        }
        any
    }

    /// The whole file: catalog, page tree, page, fonts, graphics states and the content stream,
    /// with the cross-reference table of byte offsets.
    fn document(&self) -> Vec<u8> {
        let (w, h) = self.size;
        // The graphics states follow the six fixed objects, in the order of their opacities.
        let gs: String = self
            .alphas
            .values()
            .enumerate()
            .map(|(p, k)| format!("/GA{k} {} 0 R ", 7 + p))
            .collect();
        let mut objects: Vec<String> = vec![
            "<< /Type /Catalog /Pages 2 0 R >>".into(),
            "<< /Type /Pages /Kids [3 0 R] /Count 1 >>".into(),
            format!(
                "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 {w} {h}] /Contents 4 0 R \
                 /Resources << /Font << /F1 5 0 R /F2 6 0 R >> /ExtGState << {gs}>> >> >>"
            ),
            format!(
                "<< /Length {} >>\nstream\n{}endstream",
                // One byte per character (see `latin1`).
                self.content.chars().count(),
                self.content
            ),
            "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>"
                .into(),
            "<< /Type /Font /Subtype /Type1 /BaseFont /Symbol >>".into(),
        ];
        for a in self.alphas.keys() {
            let a = f64::from(*a) / 1000.0;
            objects.push(format!("<< /Type /ExtGState /CA {a} /ca {a} >>"));
        }
        let mut out: Vec<u8> = b"%PDF-1.4\n%\xe2\xe3\xcf\xd3\n".to_vec();
        let mut offsets = Vec::new();
        for (k, o) in objects.iter().enumerate() {
            offsets.push(out.len());
            out.extend_from_slice(format!("{} 0 obj\n", k + 1).as_bytes());
            out.extend_from_slice(&latin1(o));
            out.extend_from_slice(b"\nendobj\n");
        }
        let xref = out.len();
        let mut table = format!("xref\n0 {}\n0000000000 65535 f \n", objects.len() + 1);
        for o in offsets {
            let _ = writeln!(table, "{o:010} 00000 n ");
        }
        let _ = write!(
            table,
            "trailer\n<< /Size {} /Root 1 0 R >>\nstartxref\n{xref}\n%%EOF\n",
            objects.len() + 1
        );
        out.extend_from_slice(table.as_bytes());
        out
    }
}

/// The content stream keeps text bytes as `char`s below 256 (Latin-1); the file holds the bytes.
fn latin1(s: &str) -> Vec<u8> {
    s.chars()
        .map(|c| u8::try_from(u32::from(c)).unwrap_or(b'?'))
        .collect()
}

/// Helvetica's advance widths (thousandths of an em) for the printable ASCII characters.
const HELVETICA: [u16; 95] = [
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667, 611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584,
];

/// One character as (font, byte, width in thousandths of an em): Helvetica in WinAnsi for ASCII
/// and the Latin-1 signs the figures use, Symbol for Greek letters and a few mathematical signs.
fn glyph(c: char) -> Vec<(u8, u8, u16)> {
    const GREEK: &str = "ΑΒΧΔΕΦΓΗΙϑΚΛΜΝΟΠΘΡΣΤΥςΩΞΨΖαβχδεφγηιϕκλμνοπθρστυϖωξψζ";
    const SYMBOL: &str = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
    if (' '..='~').contains(&c) {
        let b = c as u8;
        return vec![(1, b, HELVETICA[usize::from(b - b' ')])];
    }
    if let Some(k) = GREEK.chars().position(|g| g == c) {
        let b = SYMBOL.as_bytes()[k];
        return vec![(2, b, 600)];
    }
    match c {
        '·' => vec![(1, 0xB7, 278)],
        '²' => vec![(1, 0xB2, 333)],
        '³' => vec![(1, 0xB3, 333)],
        '×' => vec![(1, 0xD7, 584)],
        '—' => vec![(1, 0x97, 1000)],
        '–' => vec![(1, 0x96, 556)],
        '−' => vec![(1, b'-', 584)],
        '‖' => vec![(1, b'|', 260), (1, b'|', 260)],
        '∂' => vec![(2, 0xB6, 494)],
        '≤' => vec![(2, 0xA3, 549)],
        '≥' => vec![(2, 0xB3, 549)],
        '∧' => vec![(2, 0xD9, 603)],
        '∞' => vec![(2, 0xA5, 713)],
        '≈' => vec![(2, 0xBB, 549)],
        '√' => vec![(2, 0xD6, 549)],
        '±' => vec![(1, 0xB1, 584)],
        '°' => vec![(1, 0xB0, 400)],
        _ => {
            if let Some(g) = WIN_ANSI.iter().find(|g| g.0 == c) {
                return vec![(1, g.1, g.2)];
            }
            if let Ok(b @ 0xA0..=0xFF) = u8::try_from(u32::from(c)) {
                return vec![(1, b, LATIN1[usize::from(b - 0xA0)])];
            }
            // No glyph in the two fonts: the plain letter of a mathematical one, else `U+XXXX`.
            let plain = crate::glyphs::plain(c)
                .map_or_else(|| format!("U+{:04X}", u32::from(c)), String::from);
            plain.chars().flat_map(glyph).collect()
        }
    }
}

/// The characters of WinAnsi's 0x80–0x9F that the figures' texts may hold (`…` in particular),
/// with Helvetica's widths.
const WIN_ANSI: [(char, u8, u16); 27] = [
    ('€', 0x80, 556),
    ('‚', 0x82, 222),
    ('ƒ', 0x83, 556),
    ('„', 0x84, 333),
    ('…', 0x85, 1000),
    ('†', 0x86, 556),
    ('‡', 0x87, 556),
    ('ˆ', 0x88, 333),
    ('‰', 0x89, 1000),
    ('Š', 0x8A, 667),
    ('‹', 0x8B, 333),
    ('Œ', 0x8C, 1000),
    ('Ž', 0x8E, 611),
    ('‘', 0x91, 222),
    ('’', 0x92, 222),
    ('“', 0x93, 333),
    ('”', 0x94, 333),
    ('•', 0x95, 350),
    ('–', 0x96, 556),
    ('—', 0x97, 1000),
    ('˜', 0x98, 333),
    ('™', 0x99, 1000),
    ('š', 0x9A, 500),
    ('›', 0x9B, 333),
    ('œ', 0x9C, 944),
    ('ž', 0x9E, 500),
    ('Ÿ', 0x9F, 667),
];

/// Helvetica's widths for Latin-1's 0xA0–0xFF, which WinAnsi encodes as themselves.
const LATIN1: [u16; 96] = [
    278, 333, 556, 556, 556, 556, 260, 556, 333, 737, 370, 556, 584, 333, 737, 333, 400, 584, 333,
    333, 333, 556, 537, 278, 333, 333, 365, 556, 834, 834, 834, 611, 667, 667, 667, 667, 667, 667,
    1000, 722, 667, 667, 667, 667, 278, 278, 278, 278, 722, 722, 778, 778, 778, 778, 778, 584, 778,
    722, 722, 722, 722, 667, 667, 611, 556, 556, 556, 556, 556, 556, 889, 500, 556, 556, 556, 556,
    278, 278, 278, 278, 556, 556, 556, 556, 556, 556, 556, 584, 611, 556, 556, 556, 556, 500, 556,
    500,
];

/// The runs of one font in a text, and its width in ems.
fn runs(text: &str) -> (Vec<(u8, Vec<u8>)>, f64) {
    let mut out: Vec<(u8, Vec<u8>)> = Vec::new();
    let mut width = 0u32;
    for c in text.chars() {
        for (font, b, w) in glyph(c) {
            width += u32::from(w);
            match out.last_mut() {
                Some((f, bytes)) if *f == font => bytes.push(b),
                _ => out.push((font, vec![b])),
            }
        }
    }
    (out, f64::from(width) / 1000.0)
}

/// A PDF string literal of bytes (parentheses and backslashes escaped).
fn literal(bytes: &[u8]) -> String {
    let mut s = String::from("(");
    for &b in bytes {
        match b {
            b'(' | b')' | b'\\' => {
                s.push('\\');
                s.push(b as char);
            }
            _ => s.push(char::from(b)),
        }
    }
    s.push(')');
    s
}

impl DrawingBackend for PdfBackend {
    type ErrorType = PdfError;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result {
        Ok(())
    }

    fn present(&mut self) -> Result {
        if !self.saved {
            std::fs::write(&self.path, self.document())
                .map_err(|e| DrawingErrorKind::DrawingError(PdfError(e)))?;
            self.saved = true;
        }
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.color(color, false);
        let (x, y) = self.at(point);
        let _ = writeln!(self.content, "{x} {} 1 1 re f", y - 1.0);
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result {
        self.draw_path([from, to], style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.color(style.color(), !fill);
        let (x0, y0) = self.at(upper_left);
        let (x1, y1) = self.at(bottom_right);
        let op = if fill { "f" } else { "S" };
        if !fill {
            let _ = writeln!(self.content, "{} w", style.stroke_width().max(1));
        }
        let _ = writeln!(self.content, "{x0} {y1} {} {} re {op}", x1 - x0, y0 - y1);
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.color(style.color(), true);
        let _ = writeln!(self.content, "{} w 1 J 1 j", style.stroke_width());
        if self.path(path) {
            self.content.push_str("S\n");
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.color(style.color(), false);
        if self.path(path) {
            self.content.push_str("h f\n");
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.color(style.color(), !fill);
        let (cx, cy) = self.at(center);
        let r = f64::from(radius);
        // Four cubic Bézier quarters.
        let k = 0.552_284_75 * r;
        let c = &mut self.content;
        let _ = writeln!(c, "{} {cy} m", cx + r);
        let _ = writeln!(
            c,
            "{} {} {} {} {cx} {} c",
            cx + r,
            cy + k,
            cx + k,
            cy + r,
            cy + r
        );
        let _ = writeln!(
            c,
            "{} {} {} {} {} {cy} c",
            cx - k,
            cy + r,
            cx - r,
            cy + k,
            cx - r
        );
        let _ = writeln!(
            c,
            "{} {} {} {} {cx} {} c",
            cx - r,
            cy - k,
            cx - k,
            cy - r,
            cy - r
        );
        let _ = writeln!(
            c,
            "{} {} {} {} {} {cy} c",
            cx + k,
            cy - r,
            cx + r,
            cy - k,
            cx + r
        );
        if fill {
            c.push_str("f\n");
        } else {
            let _ = writeln!(c, "{} w S", style.stroke_width().max(1));
        }
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result {
        let color = style.color();
        if color.alpha == 0.0 || text.is_empty() {
            return Ok(());
        }
        // The SVG backend's sizes and anchors: the font size is the style's over 1.24.
        let size = style.size() / 1.24;
        let (runs, ems) = runs(text);
        let width = ems * size;
        let along = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Center => width / 2.0,
            HPos::Right => width,
        };
        let down = match style.anchor().v_pos {
            VPos::Top => 0.76 * size,
            VPos::Center => 0.25 * size,
            VPos::Bottom => -0.25 * size,
        };
        let phi: f64 = match style.transform() {
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
            _ => 0.0,
        };
        let (s, c) = phi.to_radians().sin_cos();
        let (s, c) = (s.round(), c.round());
        // In screen coordinates (y down): the advance (c, s), the way down (−s, c).
        let (px, py) = (f64::from(pos.0), f64::from(pos.1));
        let sx = px - along * c - down * s;
        let sy = py - along * s + down * c;
        let y = f64::from(self.size.1) - sy;
        self.color(color, false);
        let _ = writeln!(self.content, "BT {c} {} {s} {c} {sx:.2} {y:.2} Tm", -s);
        for (font, bytes) in runs {
            let _ = writeln!(self.content, "/F{font} {size:.2} Tf {} Tj", literal(&bytes));
        }
        self.content.push_str("ET\n");
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_is_a_well_formed_pdf() {
        let dir = std::env::temp_dir().join(format!("lie-pdf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.pdf");
        {
            let root = PdfBackend::new(&path, (300, 200)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            root.draw(&PathElement::new(
                vec![(10, 10), (100, 50)],
                ShapeStyle::from(&RED).stroke_width(2),
            ))
            .unwrap();
            root.draw(&Circle::new((50, 50), 5, BLUE.mix(0.5).filled()))
                .unwrap();
            root.draw(&Text::new(
                "2ΓΠ + ‖P‖² = C (x)",
                (20, 100),
                ("sans-serif", 20),
            ))
            .unwrap();
            root.present().unwrap();
        }
        let bytes = std::fs::read(&path).unwrap();
        let find = |needle: &str, from: usize| {
            bytes[from..]
                .windows(needle.len())
                .position(|w| w == needle.as_bytes())
                .map(|p| p + from)
                .unwrap()
        };
        let number = |at: usize| -> usize {
            let digits: Vec<u8> = bytes[at..]
                .iter()
                .copied()
                .take_while(u8::is_ascii_digit)
                .collect();
            String::from_utf8(digits).unwrap().parse().unwrap()
        };
        assert!(bytes.starts_with(b"%PDF-1.4"));
        assert!(bytes.ends_with(b"%%EOF\n"));
        // Each object where the cross-reference table says it is.
        let xref = find("\nxref\n", 0) + 1;
        assert_eq!(number(find("startxref\n", 0) + "startxref\n".len()), xref);
        let count = number(xref + "xref\n0 ".len());
        for k in 1..count {
            let line = xref + "xref\n0 \n".len() + count.to_string().len() + 20 * k;
            let off = number(line);
            assert!(
                bytes[off..].starts_with(format!("{k} 0 obj").as_bytes()),
                "object {k}"
            );
        }
        // The stream's length is its byte count.
        let s = find("stream\n", 0) + "stream\n".len();
        let e = find("endstream", s);
        assert_eq!(number(find("/Length ", 0) + "/Length ".len()), e - s);
        let text = String::from_utf8_lossy(&bytes);
        // Greek in Symbol (Γ is `G`, Π is `P`), the rest in Helvetica, parentheses escaped.
        assert!(text.contains("/F2 ") && text.contains("(GP) Tj"), "{text}");
        assert!(text.contains("\\(x\\)"));
        assert!(text.contains("/CA 0.5"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn every_character_is_drawn_or_spelled_never_a_question_mark() {
        let bytes =
            |s: &str| -> Vec<u8> { super::runs(s).0.into_iter().flat_map(|(_, b)| b).collect() };
        // The ellipsis and Latin-1 letters in WinAnsi, a mathematical bold x as x, Cyrillic
        // spelled; no question mark unless one was written.
        assert_eq!(bytes("…"), vec![0x85]);
        assert_eq!(bytes("é"), vec![0xE9]);
        assert_eq!(bytes("𝐱"), b"x".to_vec());
        assert_eq!(bytes("ж"), b"U+0436".to_vec());
        assert!(!bytes("a … b — ℏ 𝐱 ж ü ’").contains(&b'?'));
        // Widths follow: an ellipsis is one em, `U+0436` six Helvetica characters.
        assert_eq!(super::runs("…").1, 1.0);
        assert!((super::runs("ж").1 - super::runs("U+0436").1).abs() < 1e-12);
    }
}
