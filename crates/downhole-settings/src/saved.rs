//! Settings saved in the browser (`localStorage["downhole.v1"]`): every parameter plus the
//! display preferences, as one JSON object. Pure functions, tested natively; the browser
//! storage itself is in the app's `platform` module (web), and the app writes the settings
//! back when they change.
//!
//! Format (version 1):
//! `{"version":1,"params":{"alpha_deg":90,...},"prefs":{"units":"SI","dark":true,"projector":false,"mwd":"vibration","mwd_frame_s":20}}`
//! (each preference may be missing, then it keeps its default: entries written before
//! `mwd` and `mwd_frame_s` existed still read), and, when the string comes from a well,
//! `"well":{"depth_m":…,"pipe_od_m":…,"pipe_id_m":…,"bha_length_m":…}` after the
//! parameters (all four keys; `k_tors` and `j_bha` are then derived from it again on reading).
//!
//! Reading is strict: anything that is not exactly this shape (not JSON, a wrong type, an
//! unknown or missing parameter, a value out of range or contradicting another) rejects the
//! whole entry, with the reason; the caller then uses the defaults and says so. Values go
//! through the model's one parsing path ([`downhole_model::ParamSpec::parse`]) and the set
//! through [`Params::validate`].

use downhole_model::{PARAM_SPECS, ParamSpec, Params, WELL_SPECS, Well};

use crate::units::Units;
use crate::url::{MWD_FRAME_DEFAULT_S, Mwd, parse_mwd_frame_s};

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
    /// What the rig's MWD sends up to the driller's view.
    pub mwd: Mwd,
    /// The telemetry frame length (whole seconds, [`crate::url::MWD_FRAME_MIN_S`] to
    /// [`crate::url::MWD_FRAME_MAX_S`]).
    pub mwd_frame_s: u32,
}

impl Default for Prefs {
    fn default() -> Self {
        Self {
            units: Units::Si,
            dark: true,
            projector: false,
            mwd: Mwd::default(),
            mwd_frame_s: MWD_FRAME_DEFAULT_S,
        }
    }
}

/// What was saved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saved {
    /// Every parameter (validated).
    pub params: Params,
    /// The well the string comes from, if it does.
    pub well: Option<Well>,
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
    let well = saved.well.map_or_else(String::new, |w| {
        let keys: Vec<String> =
            WELL_SPECS.iter().map(|s| format!("\"{}\":{}", s.name, s.get(&w))).collect();
        format!(",\"well\":{{{}}}", keys.join(","))
    });
    format!(
        "{{\"version\":{VERSION},\"params\":{{{}}}{well},\"prefs\":{{\"units\":\"{}\",\"dark\":{},\
         \"projector\":{},\"mwd\":\"{}\",\"mwd_frame_s\":{}}}}}",
        params.join(","),
        units_name(saved.prefs.units),
        saved.prefs.dark,
        saved.prefs.projector,
        saved.prefs.mwd.id(),
        saved.prefs.mwd_frame_s
    )
}

/// Read a stored entry. `Err` carries the reason in plain words (for the notice).
pub fn parse(text: &str) -> Result<Saved, String> {
    if text.len() > MAX_LEN {
        return Err(format!("the entry is {} bytes long", text.len()));
    }
    let obj = json::parse_object(text)?;
    for (k, _) in obj.iter() {
        if !matches!(k, "version" | "params" | "prefs" | "well") {
            return Err(format!("unknown key '{}'", clip(k)));
        }
    }
    match obj.get("version") {
        Some(json::Value::Number(n)) if n == VERSION.to_string() => {}
        Some(json::Value::Number(n)) => return Err(format!("unknown version {}", clip(&n))),
        Some(_) => return Err("'version' is not a number".into()),
        None => return Err("no 'version'".into()),
    }
    let pobj = match obj.get("params") {
        Some(json::Value::Object(p)) => p,
        Some(_) => return Err("'params' is not an object".into()),
        None => return Err("no 'params'".into()),
    };
    let mut params: Params = read_table(&pobj, PARAM_SPECS, "parameter")?;
    params.validate().map_err(|e| e.to_string())?;
    let well = match obj.get("well") {
        None => None,
        Some(json::Value::Object(w)) => {
            let well: Well = read_table(&w, WELL_SPECS, "well key")?;
            params = well.apply(&params).map_err(|e| format!("the well: {e}"))?;
            Some(well)
        }
        Some(_) => return Err("'well' is not an object".into()),
    };

    let mut prefs = Prefs::default();
    if let Some(p) = obj.get("prefs") {
        let json::Value::Object(p) = p else {
            return Err("'prefs' is not an object".into());
        };
        for (k, v) in p.iter() {
            match (k, v) {
                ("units", json::Value::String(u)) if u == "SI" => prefs.units = Units::Si,
                ("units", json::Value::String(u)) if u == "Field" => prefs.units = Units::Field,
                ("units", _) => return Err("'units' is not \"SI\" or \"Field\"".into()),
                ("dark", json::Value::Bool(b)) => prefs.dark = b,
                ("projector", json::Value::Bool(b)) => prefs.projector = b,
                ("dark" | "projector", _) => return Err(format!("'{k}' is not true or false")),
                ("mwd", json::Value::String(m)) => {
                    prefs.mwd = Mwd::from_id(&m).ok_or_else(|| {
                        format!(
                            "preference 'mwd' = '{}' is not \"vibration\" or \"none\"",
                            clip(&m)
                        )
                    })?;
                }
                ("mwd", _) => {
                    return Err("preference 'mwd' is not \"vibration\" or \"none\"".into());
                }
                ("mwd_frame_s", json::Value::Number(n)) => {
                    prefs.mwd_frame_s = parse_mwd_frame_s(&n)?
                }
                ("mwd_frame_s", _) => {
                    return Err("preference 'mwd_frame_s' is not a whole number of seconds".into());
                }
                _ => return Err(format!("unknown preference '{}'", clip(k))),
            }
        }
    }
    Ok(Saved { params, well, prefs })
}

/// A table of numbers (the parameters, the well): every key of `specs` once, each a number
/// in its range (relations are checked by the caller); `kind` names a key in the errors.
fn read_table<T: Default>(
    members: &json::Members,
    specs: &[ParamSpec<T>],
    kind: &str,
) -> Result<T, String> {
    let mut table = T::default();
    let mut seen = Vec::new();
    for (name, value) in members.iter() {
        let s = specs
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| format!("unknown {kind} '{}'", clip(name)))?;
        let json::Value::Number(text) = value else {
            return Err(format!("{kind} '{}' is not a number", s.name));
        };
        let v = s.parse(&text).map_err(|e| e.to_string())?;
        s.write_unchecked(&mut table, v);
        if seen.contains(&s.name) {
            return Err(format!("{kind} '{}' appears twice", s.name));
        }
        seen.push(s.name);
    }
    if let Some(missing) = specs.iter().find(|s| !seen.contains(&s.name)) {
        return Err(format!("{kind} '{}' is missing", missing.name));
    }
    Ok(table)
}

/// The notice for an unusable entry.
pub fn notice(reason: &str) -> String {
    crate::url::one_line(&format!("{UNREADABLE_NOTICE} ({reason})"))
}

/// Shorten stored text quoted in a notice (the same rule as for URL text).
use crate::url::clip;

/// Strict JSON reading on `serde_json`: objects as their members in document order with
/// duplicates kept (so a repeated parameter is reported, not silently overwritten), each
/// value kept as its JSON text, so numbers reach the model's own parser as written.
mod json {
    use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};
    use serde_json::value::RawValue;
    use std::fmt;

    /// A JSON value, one level deep: nested objects are read on demand.
    #[derive(Debug)]
    pub enum Value {
        /// `null` or an array: never a valid value here.
        Null,
        Bool(bool),
        /// The number's text as written.
        Number(String),
        String(String),
        /// Members in order (duplicates kept), values unread.
        Object(Members),
    }

    /// An object's members in document order, each value as its raw JSON text.
    #[derive(Debug)]
    pub struct Members(Vec<(String, Box<RawValue>)>);

    impl Members {
        /// The members, in order.
        pub fn iter(&self) -> impl Iterator<Item = (&str, Value)> {
            self.0.iter().map(|(k, v)| (k.as_str(), classify(v)))
        }

        /// The first member called `key`.
        pub fn get(&self, key: &str) -> Option<Value> {
            self.0.iter().find(|(k, _)| k == key).map(|(_, v)| classify(v))
        }
    }

    impl<'de> Deserialize<'de> for Members {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            struct MembersVisitor;
            impl<'de> Visitor<'de> for MembersVisitor {
                type Value = Members;
                fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                    f.write_str("a JSON object")
                }
                fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Members, A::Error> {
                    let mut members = Vec::new();
                    while let Some(member) = map.next_entry::<String, Box<RawValue>>()? {
                        members.push(member);
                    }
                    Ok(Members(members))
                }
            }
            d.deserialize_map(MembersVisitor)
        }
    }

    /// Read `text` as one JSON object. `Err` says whether it is not JSON at all or JSON of
    /// another kind.
    pub fn parse_object(text: &str) -> Result<Members, String> {
        serde_json::from_str::<Members>(text).map_err(|e| {
            if e.is_data() { "not a JSON object".to_owned() } else { format!("not JSON: {e}") }
        })
    }

    /// What kind of value a raw (already validated) JSON text is.
    fn classify(raw: &RawValue) -> Value {
        let text = raw.get();
        match text.as_bytes().first() {
            Some(b'{') => serde_json::from_str(text).map_or(Value::Null, Value::Object),
            Some(b'"') => serde_json::from_str(text).map_or(Value::Null, Value::String),
            Some(b't') => Value::Bool(true),
            Some(b'f') => Value::Bool(false),
            Some(b'-' | b'0'..=b'9') => Value::Number(text.to_owned()),
            _ => Value::Null,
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
        let prefs = Prefs {
            units: Units::Field,
            dark: false,
            projector: true,
            mwd: Mwd::NoVibration,
            mwd_frame_s: 30,
        };
        Saved { params, well: None, prefs }
    }

    #[test]
    fn valid_entries_round_trip_exactly() {
        let s = valid();
        let text = to_json(&s);
        assert!(text.starts_with("{\"version\":1,\"params\":{\"alpha_deg\":90,"), "{text}");
        assert_eq!(parse(&text), Ok(s));
        let d = Saved { params: Params::default(), well: None, prefs: Prefs::default() };
        assert_eq!(parse(&to_json(&d)), Ok(d));
        // White space and missing prefs are fine.
        let spaced = to_json(&d).replace(',', " ,\n ").replace(",\n  \"prefs\"", "");
        assert!(parse(&spaced).is_ok(), "{spaced}: {:?}", parse(&spaced));
    }

    /// Invariant: the telemetry preferences round-trip, an entry written before they existed
    /// still reads (with the defaults), and a bad value rejects the entry naming the key,
    /// the value and what is allowed.
    #[test]
    fn the_telemetry_preferences_round_trip_and_bad_ones_are_named() {
        let s = valid();
        let text = to_json(&s);
        assert!(text.ends_with(",\"mwd\":\"none\",\"mwd_frame_s\":30}}"), "{text}");
        assert_eq!(parse(&text).map(|p| p.prefs), Ok(s.prefs));
        let old = text.replace(",\"mwd\":\"none\",\"mwd_frame_s\":30", "");
        let read = parse(&old).expect("an entry without the telemetry preferences reads");
        assert_eq!((read.prefs.mwd, read.prefs.mwd_frame_s), (Mwd::Vibration, 20));
        assert_eq!(read.prefs.units, Units::Field);
        let cases = [
            (
                "\"mwd\":\"none\"",
                "\"mwd\":\"sonic\"",
                "preference 'mwd' = 'sonic' is not \"vibration\" or \"none\"",
            ),
            (
                "\"mwd\":\"none\"",
                "\"mwd\":true",
                "preference 'mwd' is not \"vibration\" or \"none\"",
            ),
            (
                "\"mwd_frame_s\":30",
                "\"mwd_frame_s\":90",
                "mwd_frame_s '90' is not a whole number of seconds from 5 to 60",
            ),
            (
                "\"mwd_frame_s\":30",
                "\"mwd_frame_s\":2.5",
                "mwd_frame_s '2.5' is not a whole number of seconds from 5 to 60",
            ),
            (
                "\"mwd_frame_s\":30",
                "\"mwd_frame_s\":\"30\"",
                "preference 'mwd_frame_s' is not a whole number of seconds",
            ),
        ];
        for (from, to, want) in cases {
            let e = parse(&text.replace(from, to)).unwrap_err();
            assert_eq!(e, want, "{to}");
        }
    }

    /// Invariant: a well round-trips with the string it gives, and a bad one rejects the
    /// entry naming the key.
    #[test]
    fn a_well_round_trips_and_a_bad_one_is_named() {
        let mut w = Well::default();
        w.set("depth_m", 5_000.0).unwrap();
        let s = Saved { params: w.apply(&Params::default()).unwrap(), well: Some(w), ..valid() };
        let text = to_json(&s);
        assert!(text.contains(",\"well\":{\"depth_m\":5000,"), "{text}");
        assert_eq!(parse(&text), Ok(s));
        let cases = [
            ("\"depth_m\":5000", "\"depth_m\":9000", "'depth_m' = 9000"),
            ("\"depth_m\":5000,", "", "well key 'depth_m' is missing"),
            ("\"depth_m\":5000", "\"depth\":5000", "unknown well key 'depth'"),
            ("\"depth_m\":5000", "\"depth_m\":true", "well key 'depth_m' is not a number"),
            ("\"depth_m\":5000", "\"depth_m\":150", "'depth_m' = 150"),
        ];
        for (from, to, want) in cases {
            let e = parse(&text.replace(from, to)).unwrap_err();
            assert!(e.contains(want), "{to}: {e}");
        }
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
        assert_eq!(parse(&deep).unwrap_err(), "not a JSON object");
        // Deep but balanced nesting inside the object is skipped without recursion and then
        // rejected by its type; unbalanced, it is not JSON.
        let nested = format!("{{\"version\":{}{}}}", "[".repeat(20_000), "]".repeat(20_000));
        assert_eq!(parse(&nested).unwrap_err(), "'version' is not a number");
        let open = format!("{{\"version\":{}", "[".repeat(20_000));
        assert!(parse(&open).unwrap_err().starts_with("not JSON: "));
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
