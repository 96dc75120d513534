//! The command's JSON documents: each is a serialisable type written by serde_json in the
//! layout `lie` prints, one line with `", "` between items and `": "` after keys, floats as in
//! CSV (shortest round-trip, exponent form beyond 10⁻⁵…10¹⁶), a non-finite float as `null`.

use std::io;

use serde::Serialize;
use serde_json::value::RawValue;

/// serde_json's compact layout with a space after each `,` and `:`, and floats as in CSV.
struct Spaced;

impl serde_json::ser::Formatter for Spaced {
    fn begin_array_value<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        if first {
            Ok(())
        } else {
            w.write_all(b", ")
        }
    }

    fn begin_object_key<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        if first {
            Ok(())
        } else {
            w.write_all(b", ")
        }
    }

    fn begin_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }

    fn write_f64<W: ?Sized + io::Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        w.write_all(crate::input::format_f64(value).as_bytes())
    }
}

/// `value` as one line of JSON in the command's layout.
pub fn to_string<T: Serialize + ?Sized>(value: &T) -> String {
    let mut out = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(&mut out, Spaced);
    value
        .serialize(&mut ser)
        .expect("the command's documents serialise (no map has a non-string key)");
    String::from_utf8(out).expect("serde_json writes UTF-8")
}

/// A JSON object whose keys keep the order they are given in.
pub use lie::documents::Ordered;

/// A document a renderer wrote (the equations of `lie derive`, the Casimirs of `lie casimirs`),
/// embedded as it is.
pub fn raw(text: &str) -> Box<RawValue> {
    RawValue::from_string(text.trim_end().to_string()).expect("the renderers write valid JSON")
}

/// The fields of an object a renderer wrote, in their order, each value as it was written.
pub fn fields(text: &str) -> Ordered<Box<RawValue>> {
    struct Fields;
    impl<'de> serde::de::Visitor<'de> for Fields {
        type Value = Vec<(String, Box<RawValue>)>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a JSON object")
        }
        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut a: A,
        ) -> Result<Self::Value, A::Error> {
            let mut v = Vec::new();
            while let Some(entry) = a.next_entry::<String, Box<RawValue>>()? {
                v.push(entry);
            }
            Ok(v)
        }
    }
    let mut de = serde_json::Deserializer::from_str(text);
    Ordered(
        serde::Deserializer::deserialize_map(&mut de, Fields)
            .expect("the renderers write a JSON object"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_is_the_commands() {
        #[derive(Serialize)]
        struct Doc<'a> {
            name: &'a str,
            values: Vec<f64>,
            none: Option<u32>,
            nested: Ordered<&'a str>,
        }
        let d = Doc {
            name: "a \"b\"",
            values: vec![1.0, 0.5, 1e-300, f64::NAN, 3e16],
            none: None,
            nested: Ordered(vec![("z".into(), "1"), ("a".into(), "2")]),
        };
        assert_eq!(
            to_string(&d),
            r#"{"name": "a \"b\"", "values": [1, 0.5, 1e-300, null, 3e16], "none": null, "nested": {"z": "1", "a": "2"}}"#
        );
        let f = fields(r#"{"b": [1, 2], "a": {"x": "y"}}"#);
        assert_eq!(to_string(&f), r#"{"b": [1, 2], "a": {"x": "y"}}"#);
    }
}
