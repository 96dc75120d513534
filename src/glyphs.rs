//! Text that a figure's font can show. A character the font has is kept; a letter or digit of
//! Unicode's mathematical alphanumeric symbols (`𝐱`, `𝑦`, `𝟙`) becomes the plain letter or digit
//! it is styled from; any other character the font lacks is spelled `U+XXXX`. So no label of a
//! figure shows a box or a question mark for a name.

/// The plain letter or digit a mathematical alphanumeric symbol (U+1D400–U+1D7FF) is styled
/// from: `𝐱` (bold small x) is `x`, `𝟑` is `3`; `None` for any other character.
pub fn plain(c: char) -> Option<char> {
    let u = u32::from(c);
    match u {
        // Thirteen Latin alphabets of 52 letters each: A–Z then a–z.
        0x1D400..=0x1D6A3 => {
            let k = (u - 0x1D400) % 52;
            let base = if k < 26 {
                u32::from(b'A') + k
            } else {
                u32::from(b'a') + k - 26
            };
            char::from_u32(base)
        }
        // Five styles of the digits 0–9.
        0x1D7CE..=0x1D7FF => char::from_u32(u32::from(b'0') + (u - 0x1D7CE) % 10),
        _ => None,
    }
}

/// `text` with each character `has` refuses replaced by its plain letter (when `has` has that)
/// or spelled `U+XXXX`.
pub fn shown(text: &str, has: impl Fn(char) -> bool) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match plain(c) {
            _ if has(c) => out.push(c),
            Some(p) if has(p) => out.push(p),
            _ => out.push_str(&format!("U+{:04X}", u32::from(c))),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mathematical_letters_are_plain_and_the_rest_spelled() {
        assert_eq!(plain('𝐱'), Some('x'));
        assert_eq!(plain('𝐀'), Some('A'));
        assert_eq!(plain('𝑦'), Some('y'));
        assert_eq!(plain('𝔤'), Some('g'));
        assert_eq!(plain('𝟑'), Some('3'));
        assert_eq!(plain('x'), None);
        let ascii = |c: char| c.is_ascii();
        assert_eq!(shown("𝐱1 + ж", ascii), "x1 + U+0436");
        assert_eq!(shown("plain", ascii), "plain");
    }
}
