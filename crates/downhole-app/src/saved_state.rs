//! Settings saved in the browser (`localStorage["downhole.v1"]`): every parameter plus the
//! display preferences, as one JSON object. Pure functions, tested natively; the web glue is
//! in [`crate::failsafe`] and [`crate::web`].
//!
//! Format (version 1):
//! `{"version":1,"params":{"alpha_deg":90,...},"prefs":{"units":"SI","dark":true,"projector":false}}`
//!
//! Reading is strict: anything that is not exactly this shape (not JSON, a wrong type, an
//! unknown or missing parameter, a value out of range or contradicting another) rejects the
//! whole entry, with the reason; the caller then uses the defaults and says so. Values go
//! through the model's one parsing path ([`downhole_model::ParamSpec::parse`]) and the set
//! through [`Params::validate`].

use downhole_model::{PARAM_SPECS, Params, spec};

use crate::units::Units;

/// The `localStorage` key.
pub const STORAGE_KEY: &str = "downhole.v1";
/// The format version written and accepted.
pub const VERSION: u32 = 1;
/// The notice shown when the stored entry cannot be used (followed by the reason).
pub const UNREADABLE_NOTICE: &str =
    "saved settings were unreadable and were ignored; defaults used";
/// Longest stored text accepted (bytes): a real entry is about 1 kB.
pub const MAX_LEN: usize = 64 * 1024;

/// Display preferences kept with the parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Prefs {
    /// Display units.
    pub units: Units,
    /// Dark theme.
    pub dark: bool,
    /// Projector mode (larger text).
    pub projector: bool,
}

impl Default for Prefs {
    fn default() -> Self {
        Self { units: Units::Si, dark: true, projector: false }
    }
}

/// What was saved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saved {
    /// Every parameter (validated).
    pub params: Params,
    /// Display preferences.
    pub prefs: Prefs,
}

fn units_name(u: Units) -> &'static str {
    match u {
        Units::Si => "SI",
        Units::Field => "Field",
    }
}

/// The JSON text to store for these settings (every parameter, so a later change of a
/// default does not change a saved set).
pub fn to_json(saved: &Saved) -> String {
    let params: Vec<String> =
        PARAM_SPECS.iter().map(|s| format!("\"{}\":{}", s.name, s.get(&saved.params))).collect();
    format!(
        "{{\"version\":{VERSION},\"params\":{{{}}},\"prefs\":{{\"units\":\"{}\",\"dark\":{},\
         \"projector\":{}}}}}",
        params.join(","),
        units_name(saved.prefs.units),
        saved.prefs.dark,
        saved.prefs.projector
    )
}

/// Read a stored entry. `Err` carries the reason in plain words (for the notice).
pub fn parse(text: &str) -> Result<Saved, String> {
    if text.len() > MAX_LEN {
        return Err(format!("the entry is {} bytes long", text.len()));
    }
    let v = json::parse(text).map_err(|e| format!("not JSON: {e}"))?;
    let obj = v.as_object().ok_or("not a JSON object")?;
    for (k, _) in obj {
        if !matches!(k.as_str(), "version" | "params" | "prefs") {
            return Err(format!("unknown key '{}'", clip(k)));
        }
    }
    match get(obj, "version") {
        Some(json::Value::Number(n)) if n.trim() == VERSION.to_string() => {}
        Some(json::Value::Number(n)) => return Err(format!("unknown version {}", clip(n))),
        Some(_) => return Err("'version' is not a number".into()),
        None => return Err("no 'version'".into()),
    }
    let pobj = match get(obj, "params") {
        Some(p) => p.as_object().ok_or("'params' is not an object")?,
        None => return Err("no 'params'".into()),
    };
    let mut params = Params::default();
    let mut seen = Vec::new();
    for (name, value) in pobj {
        let s = spec(name).ok_or_else(|| format!("unknown parameter '{}'", clip(name)))?;
        let json::Value::Number(text) = value else {
            return Err(format!("parameter '{}' is not a number", s.name));
        };
        let v = s.parse(text).map_err(|e| e.to_string())?;
        params.set_unchecked_relations(s.name, v).map_err(|e| e.to_string())?;
        if seen.contains(&s.name) {
            return Err(format!("parameter '{}' appears twice", s.name));
        }
        seen.push(s.name);
    }
    if let Some(missing) = PARAM_SPECS.iter().find(|s| !seen.contains(&s.name)) {
        return Err(format!("parameter '{}' is missing", missing.name));
    }
    params.validate().map_err(|e| e.to_string())?;

    let mut prefs = Prefs::default();
    if let Some(p) = get(obj, "prefs") {
        let p = p.as_object().ok_or("'prefs' is not an object")?;
        for (k, v) in p {
            match (k.as_str(), v) {
                ("units", json::Value::String(u)) if u == "SI" => prefs.units = Units::Si,
                ("units", json::Value::String(u)) if u == "Field" => prefs.units = Units::Field,
                ("units", _) => return Err("'units' is not \"SI\" or \"Field\"".into()),
                ("dark", json::Value::Bool(b)) => prefs.dark = *b,
                ("projector", json::Value::Bool(b)) => prefs.projector = *b,
                ("dark" | "projector", _) => return Err(format!("'{k}' is not true or false")),
                _ => return Err(format!("unknown preference '{}'", clip(k))),
            }
        }
    }
    Ok(Saved { params, prefs })
}

/// The notice for an unusable entry.
pub fn notice(reason: &str) -> String {
    format!("{UNREADABLE_NOTICE} ({reason})")
}

fn get<'a>(obj: &'a [(String, json::Value)], key: &str) -> Option<&'a json::Value> {
    obj.iter().find(|(k, _)| k == key).map(|(_, v)| v)
}

/// Shorten stored text quoted in a notice (the same rule as for URL text).
use crate::url_params::clip;

/// A small strict JSON reader (RFC 8259 values; numbers kept as their text so the model's
/// parser reads them), with a nesting limit.
mod json {
    /// A JSON value.
    #[derive(Clone, Debug, PartialEq)]
    pub enum Value {
        Null,
        Bool(bool),
        /// The number's text as written.
        Number(String),
        String(String),
        Array(Vec<Value>),
        /// Members in order (duplicates kept).
        Object(Vec<(String, Value)>),
    }

    impl Value {
        pub fn as_object(&self) -> Option<&[(String, Value)]> {
            match self {
                Value::Object(o) => Some(o),
                _ => None,
            }
        }
    }

    const MAX_DEPTH: usize = 16;

    struct P<'a> {
        b: &'a [u8],
        i: usize,
    }

    pub fn parse(text: &str) -> Result<Value, String> {
        let mut p = P { b: text.as_bytes(), i: 0 };
        let v = p.value(0)?;
        p.ws();
        if p.i != p.b.len() {
            return Err(format!("unexpected text at byte {}", p.i));
        }
        Ok(v)
    }

    impl P<'_> {
        fn ws(&mut self) {
            while self.i < self.b.len() && matches!(self.b[self.i], b' ' | b'\t' | b'\n' | b'\r') {
                self.i += 1;
            }
        }

        fn peek(&self) -> Option<u8> {
            self.b.get(self.i).copied()
        }

        fn err<T>(&self, what: &str) -> Result<T, String> {
            Err(format!("{what} at byte {}", self.i))
        }

        fn lit(&mut self, word: &str, v: Value) -> Result<Value, String> {
            if self.b[self.i..].starts_with(word.as_bytes()) {
                self.i += word.len();
                Ok(v)
            } else {
                self.err("unexpected character")
            }
        }

        fn value(&mut self, depth: usize) -> Result<Value, String> {
            if depth > MAX_DEPTH {
                return self.err("nested too deeply");
            }
            self.ws();
            match self.peek() {
                None => self.err("unexpected end"),
                Some(b'{') => self.object(depth),
                Some(b'[') => self.array(depth),
                Some(b'"') => Ok(Value::String(self.string()?)),
                Some(b't') => self.lit("true", Value::Bool(true)),
                Some(b'f') => self.lit("false", Value::Bool(false)),
                Some(b'n') => self.lit("null", Value::Null),
                Some(c) if c == b'-' || c.is_ascii_digit() => self.number(),
                Some(_) => self.err("unexpected character"),
            }
        }

        fn number(&mut self) -> Result<Value, String> {
            let start = self.i;
            if self.peek() == Some(b'-') {
                self.i += 1;
            }
            let digits = |p: &mut Self| {
                let s = p.i;
                while p.peek().is_some_and(|c| c.is_ascii_digit()) {
                    p.i += 1;
                }
                p.i - s
            };
            let int_start = self.i;
            let n = digits(self);
            if n == 0 || (n > 1 && self.b[int_start] == b'0') {
                return self.err("bad number");
            }
            if self.peek() == Some(b'.') {
                self.i += 1;
                if digits(self) == 0 {
                    return self.err("bad number");
                }
            }
            if matches!(self.peek(), Some(b'e' | b'E')) {
                self.i += 1;
                if matches!(self.peek(), Some(b'+' | b'-')) {
                    self.i += 1;
                }
                if digits(self) == 0 {
                    return self.err("bad number");
                }
            }
            let text = core::str::from_utf8(&self.b[start..self.i]).unwrap_or("");
            Ok(Value::Number(text.to_owned()))
        }

        fn string(&mut self) -> Result<String, String> {
            self.i += 1; // opening quote
            let mut out: Vec<u8> = Vec::new();
            loop {
                let Some(c) = self.peek() else { return self.err("unterminated string") };
                self.i += 1;
                match c {
                    b'"' => break,
                    b'\\' => {
                        let Some(e) = self.peek() else { return self.err("bad escape") };
                        self.i += 1;
                        let ch = match e {
                            b'"' => '"',
                            b'\\' => '\\',
                            b'/' => '/',
                            b'b' => '\u{8}',
                            b'f' => '\u{c}',
                            b'n' => '\n',
                            b'r' => '\r',
                            b't' => '\t',
                            b'u' => {
                                let hex = self.b.get(self.i..self.i + 4).unwrap_or(b"");
                                let hex = core::str::from_utf8(hex).unwrap_or("");
                                let Ok(code) = u32::from_str_radix(hex, 16) else {
                                    return self.err("bad \\u escape");
                                };
                                self.i += 4;
                                char::from_u32(code).unwrap_or('\u{fffd}')
                            }
                            _ => return self.err("bad escape"),
                        };
                        let mut buf = [0u8; 4];
                        out.extend_from_slice(ch.encode_utf8(&mut buf).as_bytes());
                    }
                    c if c < 0x20 => return self.err("control character in string"),
                    c => out.push(c),
                }
            }
            String::from_utf8(out).or_else(|_| self.err("invalid UTF-8"))
        }

        fn array(&mut self, depth: usize) -> Result<Value, String> {
            self.i += 1;
            let mut items = Vec::new();
            self.ws();
            if self.peek() == Some(b']') {
                self.i += 1;
                return Ok(Value::Array(items));
            }
            loop {
                items.push(self.value(depth + 1)?);
                self.ws();
                match self.peek() {
                    Some(b',') => self.i += 1,
                    Some(b']') => {
                        self.i += 1;
                        return Ok(Value::Array(items));
                    }
                    _ => return self.err("expected ',' or ']'"),
                }
            }
        }

        fn object(&mut self, depth: usize) -> Result<Value, String> {
            self.i += 1;
            let mut members = Vec::new();
            self.ws();
            if self.peek() == Some(b'}') {
                self.i += 1;
                return Ok(Value::Object(members));
            }
            loop {
                self.ws();
                if self.peek() != Some(b'"') {
                    return self.err("expected a key");
                }
                let k = self.string()?;
                self.ws();
                if self.peek() != Some(b':') {
                    return self.err("expected ':'");
                }
                self.i += 1;
                let v = self.value(depth + 1)?;
                members.push((k, v));
                self.ws();
                match self.peek() {
                    Some(b',') => self.i += 1,
                    Some(b'}') => {
                        self.i += 1;
                        return Ok(Value::Object(members));
                    }
                    _ => return self.err("expected ',' or '}'"),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn valid() -> Saved {
        let mut params = Params::default();
        params.set("rpm", 123.5).unwrap();
        params.set("k_wall", 3.5e8).unwrap();
        params.set("dt", 2.5e-5).unwrap();
        Saved { params, prefs: Prefs { units: Units::Field, dark: false, projector: true } }
    }

    #[test]
    fn valid_entries_round_trip_exactly() {
        let s = valid();
        let text = to_json(&s);
        assert!(text.starts_with("{\"version\":1,\"params\":{\"alpha_deg\":90,"), "{text}");
        assert_eq!(parse(&text), Ok(s));
        let d = Saved { params: Params::default(), prefs: Prefs::default() };
        assert_eq!(parse(&to_json(&d)), Ok(d));
        // White space and missing prefs are fine.
        let spaced = to_json(&d).replace(',', " ,\n ").replace(",\n  \"prefs\"", "");
        assert!(parse(&spaced).is_ok(), "{spaced}: {:?}", parse(&spaced));
    }

    #[test]
    fn garbage_is_rejected_with_a_reason() {
        for text in [
            "",
            "{not json",
            "null",
            "[]",
            "42",
            "\"x\"",
            "{",
            "{}}",
            "{\"version\":1,}",
            "\u{0}\u{1}",
            "{\"version\":1",
            "{'version':1}",
            "{\"a\":01}",
        ] {
            let e = parse(text).unwrap_err();
            assert!(!e.is_empty(), "{text:?}");
        }
        assert!(parse("{not json").unwrap_err().starts_with("not JSON"));
        let deep = "[".repeat(10_000);
        assert!(parse(&deep).unwrap_err().contains("nested too deeply"));
        assert!(parse(&" ".repeat(MAX_LEN + 1)).is_err());
        let text = to_json(&valid());
        for cut in [1, text.len() / 2, text.len() - 1] {
            assert!(parse(&text[..cut]).is_err(), "truncated at {cut}");
        }
    }

    #[test]
    fn wrong_types_are_rejected() {
        let good = to_json(&valid());
        let cases = [
            (good.replace("\"rpm\":123.5", "\"rpm\":\"123.5\""), "'rpm' is not a number"),
            (good.replace("\"rpm\":123.5", "\"rpm\":null"), "'rpm' is not a number"),
            (good.replace("\"rpm\":123.5", "\"rpm\":[1]"), "'rpm' is not a number"),
            (good.replace("\"version\":1", "\"version\":\"1\""), "'version' is not a number"),
            (good.replace("\"version\":1", "\"version\":2"), "unknown version 2"),
            (good.replace("\"dark\":false", "\"dark\":0"), "'dark' is not true or false"),
            (good.replace("\"Field\"", "\"furlongs\""), "'units'"),
            ("{\"version\":1,\"params\":[]}".to_owned(), "'params' is not an object"),
            ("{\"version\":1}".to_owned(), "no 'params'"),
            (good.replace("\"rpm\":123.5,", ""), "'rpm' is missing"),
            (good.replace("\"rpm\":123.5", "\"rpm\":1,\"rpm\":2"), "'rpm' appears twice"),
            (good.replace("\"rpm\":123.5", "\"rpm\":1,\"bogus\":2"), "unknown parameter 'bogus'"),
            (good.replace("{\"version\"", "{\"extra\":1,\"version\""), "unknown key 'extra'"),
        ];
        for (text, want) in cases {
            let e = parse(&text).unwrap_err();
            assert!(e.contains(want), "{text}: {e} (wanted {want})");
        }
    }

    #[test]
    fn out_of_range_and_inconsistent_values_use_the_model_text() {
        let good = to_json(&valid());
        let e = parse(&good.replace("\"rpm\":123.5", "\"rpm\":1e9")).unwrap_err();
        assert!(e.contains("'rpm'") && e.contains("0 to 300 rpm"), "{e}");
        let e = parse(&good.replace("\"rpm\":123.5", "\"rpm\":-1")).unwrap_err();
        assert!(e.contains("0 to 300 rpm"), "{e}");
        let e = parse(&good.replace("\"collar_od\":0.1651", "\"collar_od\":0.3")).unwrap_err();
        assert!(e.contains("collar_od < hole_d"), "{e}");
        // A step too large for the stiffest mode is named by the model.
        let e = parse(&good.replace("\"dt\":0.000025", "\"dt\":0.001")).unwrap_err();
        assert!(e.contains("dt"), "{e}");
        // Huge exponents are not numbers the model accepts.
        let e = parse(&good.replace("\"rpm\":123.5", "\"rpm\":1e999")).unwrap_err();
        assert!(e.contains("'rpm'"), "{e}");
        assert!(notice(&e).starts_with(UNREADABLE_NOTICE));
    }
}
