//! The URL query, read and written in this one place: the parameter set it asks for (plus
//! the notices to show for anything that could not be used), the well it describes
//! (`depth_m=`, `pipe_od_m=`, `pipe_id_m=`, `bha_length_m=`: [`downhole_model::Well`], which
//! derives `k_tors` and `j_bha`), the query that restores a parameter set and its well, the driller's view's telemetry (`mwd=`, `mwd_frame_s=`), the `test_hooks`
//! key, the origins allowed to drive an embedded app (`embed=`) and whether a query sets
//! anything at all. Pure functions, tested natively.

use downhole_model::{
    PARAM_SPECS, Params, TELEMETRY_FRAME_MAX_S, TELEMETRY_FRAME_MIN_S, TELEMETRY_FRAME_S,
    WELL_SPECS, Well, preset, spec, well_spec,
};

/// The parameters a well derives: a query that sets one of them by hand does not use a well.
const WELL_DERIVED: [&str; 2] = ["k_tors", "j_bha"];

/// What a URL query asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// The parameters to start with (defaults or the preset, with the valid overrides; with
    /// a well, its `k_tors` and `j_bha`).
    pub params: Params,
    /// The well the query describes, if it gave a well key and the well could be used.
    pub well: Option<Well>,
    /// The preset named by `preset=`, if it exists.
    pub preset: Option<&'static str>,
    /// The lesson named by `lesson=` (checked by the app, which knows the lessons).
    pub lesson: Option<String>,
    /// The crew quiz's seed, `quiz=SEED` (a whole number).
    pub quiz: Option<u64>,
    /// The view named by `view=` (checked by the app, which knows the views).
    pub view: Option<String>,
    /// What the rig's MWD sends up, `mwd=vibration|none`.
    pub mwd: Option<Mwd>,
    /// The telemetry frame length, `mwd_frame_s=` whole seconds from [`MWD_FRAME_MIN_S`] to
    /// [`MWD_FRAME_MAX_S`].
    pub mwd_frame_s: Option<u32>,
    /// One plain-language notice per key or value that was not used.
    pub notices: Vec<String>,
}

/// Query keys that are not parameters: what the app opens (`preset`, `lesson`, `quiz`,
/// `view`), the driller's view's telemetry (`mwd`, `mwd_frame_s`) and the page's embedding
/// allow-list (`embed`, read by [`embed_origins`]).
pub const APP_KEYS: [&str; 7] = ["preset", "lesson", "quiz", "view", "mwd", "mwd_frame_s", "embed"];

/// What the rig's measurement-while-drilling tool sends up to the driller's view.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Mwd {
    /// A vibration MWD tool: the mud-pulse frames of downhole vibration (stick-slip, lateral
    /// vibration, whirl).
    #[default]
    Vibration,
    /// No vibration MWD, the harder level: the crew reads the surface torque and rpm only.
    NoVibration,
}

impl Mwd {
    /// Every level, the default first.
    pub const ALL: [Mwd; 2] = [Self::Vibration, Self::NoVibration];

    /// The value of `mwd=` and of the saved settings: `vibration` or `none`.
    pub const fn id(self) -> &'static str {
        match self {
            Self::Vibration => "vibration",
            Self::NoVibration => "none",
        }
    }

    /// The level called `id` ([`Mwd::id`]).
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.id() == id)
    }
}

/// The telemetry frame length by default, whole seconds (the model's
/// [`TELEMETRY_FRAME_S`]).
pub const MWD_FRAME_DEFAULT_S: u32 = TELEMETRY_FRAME_S as u32;
/// Shortest telemetry frame accepted (s).
pub const MWD_FRAME_MIN_S: u32 = TELEMETRY_FRAME_MIN_S as u32;
/// Longest telemetry frame accepted (s).
pub const MWD_FRAME_MAX_S: u32 = TELEMETRY_FRAME_MAX_S as u32;

/// Read an MWD level, `vibration` or `none`. The error names the key, the value and what is
/// allowed.
pub fn parse_mwd(v: &str) -> Result<Mwd, String> {
    Mwd::from_id(v.trim()).ok_or_else(|| {
        let ids: Vec<&str> = Mwd::ALL.iter().map(|m| m.id()).collect();
        format!("mwd '{}' is not one of {}", clip(v), ids.join(", "))
    })
}

/// Read a telemetry frame length: a whole number of seconds from [`MWD_FRAME_MIN_S`] to
/// [`MWD_FRAME_MAX_S`]. The error names the key, the value and the range.
pub fn parse_mwd_frame_s(v: &str) -> Result<u32, String> {
    v.trim()
        .parse::<u32>()
        .ok()
        .filter(|s| (MWD_FRAME_MIN_S..=MWD_FRAME_MAX_S).contains(s))
        .ok_or_else(|| {
            format!(
                "mwd_frame_s '{}' is not a whole number of seconds from {MWD_FRAME_MIN_S} to \
                 {MWD_FRAME_MAX_S}",
                clip(v)
            )
        })
}

/// The query pairs (without `?`) that restore the driller's view's telemetry: only what
/// differs from the default (vibration MWD, [`MWD_FRAME_DEFAULT_S`]), so empty by default.
pub fn telemetry_query(mwd: Mwd, frame_s: u32) -> String {
    let mut parts = Vec::new();
    if mwd != Mwd::default() {
        parts.push(format!("mwd={}", mwd.id()));
    }
    if frame_s != MWD_FRAME_DEFAULT_S {
        parts.push(format!("mwd_frame_s={frame_s}"));
    }
    parts.join("&")
}

/// The origins allowed to drive the app through the embedding bridge: every `embed=` value,
/// each a comma-separated list of origins such as `https://school.example` or
/// `http://127.0.0.1:8000` (scheme `http` or `https`, a host, an optional port, no path).
/// Origins are written as browsers report them (lower case, no default port). Returns the
/// origins and one notice per value that is not an origin, naming the key, the value and
/// the form allowed.
pub fn embed_origins(query: &str) -> (Vec<String>, Vec<String>) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let (mut origins, mut notices) = (Vec::new(), Vec::new());
    for part in q.split('&') {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        if percent_decode(k).trim() != "embed" {
            continue;
        }
        for item in percent_decode(v).split(',').map(str::trim) {
            match normalise_origin(item) {
                Some(o) if !origins.contains(&o) => origins.push(o),
                Some(_) => {}
                None => notices.push(format!(
                    "URL: embed '{}' is not an origin like https://host or http://host:port \
                     (scheme http or https, no path); messages from it are ignored",
                    clip(item)
                )),
            }
        }
    }
    (origins, notices)
}

/// Query `q` with the `embed=` pairs of `current` (the page's query) appended as written, so
/// that rewriting the address keeps the embedding allow-list.
pub fn with_embed_of(q: &str, current: &str) -> String {
    let embed =
        current.strip_prefix('?').unwrap_or(current).split('&').filter(|p| {
            p.split_once('=').is_some_and(|(k, _)| percent_decode(k).trim() == "embed")
        });
    let mut out = q.to_owned();
    for part in embed {
        if !out.is_empty() {
            out.push('&');
        }
        out.push_str(part);
    }
    out
}

/// `scheme://host[:port]` in the form a browser's `MessageEvent.origin` has, or `None`.
fn normalise_origin(s: &str) -> Option<String> {
    let s = s.strip_suffix('/').unwrap_or(s);
    let (scheme, rest) = s.split_once("://")?;
    let scheme = scheme.to_ascii_lowercase();
    let default_port = match scheme.as_str() {
        "http" => "80",
        "https" => "443",
        _ => return None,
    };
    // An IPv6 host is bracketed (`[::1]:9000`); any other host has no ':'.
    let (host, port) = match rest.find(']') {
        Some(end) if rest.starts_with('[') => match &rest[end + 1..] {
            "" => (&rest[..=end], None),
            tail => (&rest[..=end], Some(tail.strip_prefix(':')?)),
        },
        _ => match rest.split_once(':') {
            Some((h, p)) => (h, Some(p)),
            None => (rest, None),
        },
    };
    let host_ok = |h: &str| {
        let inner = h.strip_prefix('[').and_then(|h| h.strip_suffix(']'));
        match inner {
            Some(v6) => !v6.is_empty() && v6.chars().all(|c| c.is_ascii_hexdigit() || c == ':'),
            None => {
                !h.is_empty()
                    && h.chars().all(|c| c.is_ascii_alphanumeric() || c == '.' || c == '-')
            }
        }
    };
    if !host_ok(host) {
        return None;
    }
    let host = host.to_ascii_lowercase();
    match port {
        None => Some(format!("{scheme}://{host}")),
        Some(p) if !p.is_empty() && p.len() <= 5 && p.bytes().all(|b| b.is_ascii_digit()) => {
            let n: u32 = p.parse().ok()?;
            if n == 0 || n > 65_535 {
                None
            } else if p == default_port {
                Some(format!("{scheme}://{host}"))
            } else {
                Some(format!("{scheme}://{host}:{n}"))
            }
        }
        Some(_) => None,
    }
}

/// Read a quiz seed: a whole number from 0 to `u64::MAX`. The error names the key, the
/// value and what is allowed.
pub fn parse_quiz_seed(v: &str) -> Result<u64, String> {
    v.trim().parse::<u64>().map_err(|_| {
        format!(
            "quiz seed '{}' is not a whole number from 0 to {}; no quiz started",
            clip(v),
            u64::MAX
        )
    })
}

/// The value of one hexadecimal digit (`0-9`, `a-f`, `A-F`); `None` for any other byte.
fn hex_digit(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decode `%XX` escapes (`X` exactly two hexadecimal digits) and `+` (as a space) of one
/// query component. A `%` not followed by two hexadecimal digits is kept as written, and so
/// are the bytes after it. (Not `u8::from_str_radix`: it takes a leading `+`, so `%+5` would
/// be the byte 0x05.)
pub fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => match (
                bytes.get(i + 1).copied().and_then(hex_digit),
                bytes.get(i + 2).copied().and_then(hex_digit),
            ) {
                (Some(hi), Some(lo)) => {
                    out.push(hi << 4 | lo);
                    i += 2;
                }
                _ => out.push(b'%'),
            },
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Shorten user text for a notice, so a huge query cannot flood the screen.
pub fn clip(s: &str) -> String {
    if s.chars().count() > 40 {
        let mut c: String = s.chars().take(40).collect();
        c.push('…');
        c
    } else {
        s.to_owned()
    }
}

/// Parse a query string such as `?alpha_deg=60&rpm=80&wob_kn=120&preset=vertical`.
///
/// `preset=<id>` is applied first, then every other key, by its public parameter name.
/// Unknown keys, values that are not numbers, values outside the allowed range and values
/// that contradict another parameter each give a notice (naming the key, the value and the
/// allowed range, with the model's own error text) and leave that parameter at its default
/// (or preset) value. Never panics.
pub fn parse_query(query: &str) -> Query {
    let query = query.strip_prefix('?').unwrap_or(query);
    let mut notices = Vec::new();
    let mut pairs: Vec<(String, String)> = Vec::new();
    for part in query.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        pairs.push((percent_decode(k).trim().to_owned(), percent_decode(v).trim().to_owned()));
    }

    let mut preset_id = None;
    let mut base = Params::default();
    for (_, v) in pairs.iter().filter(|(k, _)| k == "preset") {
        match preset(v) {
            Some(p) => {
                preset_id = Some(p.id);
                base = p.params();
            }
            None => {
                let ids: Vec<&str> = downhole_model::PRESETS.iter().map(|p| p.id).collect();
                notices.push(format!(
                    "URL: unknown preset '{}' (known: {}); using the defaults",
                    clip(v),
                    ids.join(", ")
                ));
            }
        }
    }

    let mut params = base;
    let mut set_keys: Vec<&'static str> = Vec::new();
    let last = |key: &str| pairs.iter().rev().find(|(k, _)| k == key).map(|(_, v)| v.clone());
    let lesson = last("lesson");
    let view = last("view");
    let quiz = last("quiz").and_then(|v| match parse_quiz_seed(&v) {
        Ok(seed) => Some(seed),
        Err(e) => {
            notices.push(format!("URL: {e}"));
            None
        }
    });
    let mwd = last("mwd").and_then(|v| match parse_mwd(&v) {
        Ok(m) => Some(m),
        Err(e) => {
            notices.push(format!("URL: {e}; using {}", Mwd::default().id()));
            None
        }
    });
    let mwd_frame_s = last("mwd_frame_s").and_then(|v| match parse_mwd_frame_s(&v) {
        Ok(s) => Some(s),
        Err(e) => {
            notices.push(format!("URL: {e}; using {MWD_FRAME_DEFAULT_S} s"));
            None
        }
    });
    let mut well: Option<Well> = None;
    for (k, v) in pairs.iter().filter(|(k, _)| !APP_KEYS.contains(&k.as_str())) {
        if let Some(w) = well_spec(k) {
            // A well only from a value that is used: a bad one alone gives no well.
            let next = w.parse(v).and_then(|value| {
                let mut next = well.unwrap_or_default();
                next.set(w.name, value).map(|()| next)
            });
            match next {
                Ok(next) => well = Some(next),
                Err(e) => notices.push(format!("URL: {e}; using {} {}", w.default, w.unit)),
            }
            continue;
        }
        let Some(s) = spec(k) else {
            notices.push(format!(
                "URL: unknown parameter '{}' (value '{}') ignored",
                clip(k),
                clip(v)
            ));
            continue;
        };
        let value = match s.parse(v) {
            Ok(value) => value,
            Err(e) => {
                notices.push(format!("URL: {e}; using {} {}", s.get(&base), s.unit));
                continue;
            }
        };
        match params.set_unchecked_relations(s.name, value) {
            Ok(()) => set_keys.push(s.name),
            Err(e) => notices.push(format!("URL: {e}; using {} {}", s.get(&base), s.unit)),
        }
    }

    // Relations between parameters (and the step-size check): while the set is invalid,
    // give up the URL value whose removal fixes it, newest first, and name that URL key —
    // the model may blame the partner (e.g. `collar_od` for a too-small `hole_d`), which the
    // user never typed.
    // The culprit is chosen so that giving it up makes the set valid: one pass is enough.
    if let Err(e) = params.validate() {
        let culprit = set_keys.iter().rev().find_map(|&k| {
            let sk = spec(k)?;
            let mut trial = params;
            (trial.set_unchecked_relations(k, sk.get(&base)).is_ok() && trial.validate().is_ok())
                .then_some((sk, trial))
        });
        match culprit {
            Some((sk, trial)) => {
                notices.push(format!(
                    "URL: '{}' = {} not used: {e}; using {} {}",
                    sk.name,
                    sk.get(&params),
                    sk.get(&base),
                    sk.unit
                ));
                params = trial;
            }
            None => {
                notices.push(format!("URL: {e}; the URL's values were not used"));
                params = base;
            }
        }
    }
    let well = well.and_then(|w| match well_params(&w, &params, &set_keys) {
        Ok(p) => {
            params = p;
            Some(w)
        }
        Err(e) => {
            notices.push(format!("URL: {e}; the well was not used"));
            None
        }
    });
    let notices = notices.iter().map(|n| one_line(n)).collect();
    Query { params, well, preset: preset_id, lesson, quiz, view, mwd, mwd_frame_s, notices }
}

/// `params` with the string `w` derives: refused when the query also set `k_tors` or `j_bha`
/// by hand (naming both keys), when the well is invalid, or when its string is not one the
/// model takes.
fn well_params(w: &Well, params: &Params, set_keys: &[&str]) -> Result<Params, String> {
    if let Some(hand) = set_keys.iter().find(|k| WELL_DERIVED.contains(k)) {
        return Err(format!(
            "'{hand}' and a well key both set the string's torsion (give one or the other)"
        ));
    }
    w.apply(params).map_err(|e| e.to_string())
}

/// A notice as one line of visible text: every control character (a `%0A` newline of the
/// URL, a tab, an escape sequence), which a notice quotes from user text, becomes U+FFFD.
pub fn one_line(notice: &str) -> String {
    notice.chars().map(|c| if c.is_control() { '\u{fffd}' } else { c }).collect()
}

/// Format a value for the URL: shortest form that reads back exactly.
fn fmt_value(v: f64) -> String {
    format!("{v}")
}

/// The query string (without `?`) that restores `params`: always the three operating
/// parameters, plus every other parameter that differs from its default.
pub fn to_query(params: &Params) -> String {
    to_query_with_well(params, None)
}

/// [`to_query`] of a case with a well: its depth and the well's other keys that differ from
/// the default well, and not the `k_tors` and `j_bha` it derives.
pub fn to_query_with_well(params: &Params, well: Option<&Well>) -> String {
    let mut parts = Vec::new();
    for s in PARAM_SPECS {
        let v = s.get(params);
        let always = matches!(s.name, "alpha_deg" | "wob_kn" | "rpm");
        let derived = well.is_some() && WELL_DERIVED.contains(&s.name);
        if !derived && (always || v != s.default) {
            parts.push(format!("{}={}", s.name, fmt_value(v)));
        }
    }
    if let Some(w) = well {
        for s in WELL_SPECS {
            let v = s.get(w);
            if s.name == "depth_m" || v != s.default {
                parts.push(format!("{}={}", s.name, fmt_value(v)));
            }
        }
    }
    parts.join("&")
}

/// Take the `test_hooks` key out of a URL query: `(query without it, whether it was
/// `test_hooks=1`)`. The rest of the query is kept as written.
pub fn split_test_hooks(query: &str) -> (String, bool) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let mut on = false;
    let rest: Vec<&str> = q
        .split('&')
        .filter(|part| {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            if k.trim() == "test_hooks" {
                on = v.trim() == "1";
                false
            } else {
                true
            }
        })
        .collect();
    (rest.join("&"), on)
}

/// Whether a URL query sets anything (then it wins over saved settings). The embedding
/// allow-list (`embed=`) sets nothing.
pub fn has_params(query: &str) -> bool {
    query.strip_prefix('?').unwrap_or(query).split('&').any(|p| {
        let key = p.split_once('=').map_or(p, |(k, _)| k).trim();
        !key.is_empty() && key != "embed"
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The allow-list holds origins as browsers write them; anything else is named in a
    /// notice and allowed nothing.
    #[test]
    fn embed_origins_are_normalised_and_bad_ones_named() {
        let (o, n) = embed_origins(
            "?rpm=80&embed=https://School.Example,http://127.0.0.1:8000/&embed=https%3A%2F%2Fa.b%3A443",
        );
        assert_eq!(o, ["https://school.example", "http://127.0.0.1:8000", "https://a.b"]);
        assert!(n.is_empty(), "{n:?}");
        assert_eq!(embed_origins("?embed=http://[::1]:9000").0, ["http://[::1]:9000"]);
        for bad in [
            "*",
            "ftp://x",
            "https://a.b/course",
            "http://",
            "https://a.b:0",
            "https://a.b:99999",
            "javascript:alert(1)",
            "https://a b",
        ] {
            let (o, n) = embed_origins(&format!("embed={bad}"));
            assert!(o.is_empty(), "{bad} allowed {o:?}");
            assert_eq!(n.len(), 1, "{bad}: {n:?}");
            assert!(n[0].contains("embed") && n[0].contains("origin"), "{}", n[0]);
        }
        assert!(embed_origins("?rpm=80").0.is_empty());
    }

    /// Rewriting the address keeps the allow-list and nothing else of the old query.
    #[test]
    fn the_address_keeps_embed() {
        let old = "?rpm=60&embed=https%3A%2F%2Fa.b&alpha_deg=3";
        assert_eq!(with_embed_of("rpm=80", old), "rpm=80&embed=https%3A%2F%2Fa.b");
        assert_eq!(with_embed_of("", old), "embed=https%3A%2F%2Fa.b");
        assert_eq!(with_embed_of("rpm=80", "?rpm=60"), "rpm=80");
    }

    /// `embed=` alone does not stop the saved settings from being restored, and the query
    /// parser takes it as an app key, not an unknown parameter.
    #[test]
    fn embed_is_not_a_parameter() {
        assert!(!has_params("?embed=https://a.b"));
        assert!(has_params("?embed=https://a.b&rpm=80"));
        assert!(parse_query("?embed=https://a.b").notices.is_empty());
    }

    #[test]
    fn quiz_and_view_keys_are_read_and_a_bad_seed_is_named() {
        let q = parse_query("?quiz=42&view=driller");
        assert_eq!((q.quiz, q.view.as_deref()), (Some(42), Some("driller")));
        assert!(q.notices.is_empty(), "{:?}", q.notices);
        assert_eq!(q.params, Params::default(), "not parameters");
        let q = parse_query("?quiz=-3");
        assert_eq!(q.quiz, None);
        assert_eq!(
            q.notices,
            [format!(
                "URL: quiz seed '-3' is not a whole number from 0 to {}; no quiz started",
                u64::MAX
            )]
        );
    }

    /// Invariant: the telemetry keys read back what [`telemetry_query`] writes, and a bad
    /// value is named with its key, its value and what is allowed, and not used.
    #[test]
    fn the_telemetry_keys_round_trip_and_bad_values_are_named() {
        for mwd in Mwd::ALL {
            for frame_s in [MWD_FRAME_MIN_S, MWD_FRAME_DEFAULT_S, 24, MWD_FRAME_MAX_S] {
                let text = telemetry_query(mwd, frame_s);
                let q = parse_query(&text);
                assert!(q.notices.is_empty(), "{text}: {:?}", q.notices);
                assert_eq!(q.mwd.unwrap_or_default(), mwd, "{text}");
                assert_eq!(q.mwd_frame_s.unwrap_or(MWD_FRAME_DEFAULT_S), frame_s, "{text}");
                assert_eq!(q.params, Params::default(), "{text}: not parameters");
            }
        }
        assert_eq!(telemetry_query(Mwd::Vibration, MWD_FRAME_DEFAULT_S), "");
        assert_eq!(telemetry_query(Mwd::NoVibration, 30), "mwd=none&mwd_frame_s=30");
        let q = parse_query("?mwd=none&mwd_frame_s=45&rpm=80");
        assert_eq!((q.mwd, q.mwd_frame_s, q.params.rpm), (Some(Mwd::NoVibration), Some(45), 80.0));
        assert!(q.notices.is_empty(), "{:?}", q.notices);
        for (query, want) in [
            ("mwd=acoustic", "URL: mwd 'acoustic' is not one of vibration, none; using vibration"),
            ("mwd=", "URL: mwd '' is not one of vibration, none; using vibration"),
            (
                "mwd_frame_s=4",
                "URL: mwd_frame_s '4' is not a whole number of seconds from 5 to 60; using 20 s",
            ),
            (
                "mwd_frame_s=61",
                "URL: mwd_frame_s '61' is not a whole number of seconds from 5 to 60; using 20 s",
            ),
            (
                "mwd_frame_s=20.5",
                "URL: mwd_frame_s '20.5' is not a whole number of seconds from 5 to 60; using \
                 20 s",
            ),
            (
                "mwd_frame_s=-20",
                "URL: mwd_frame_s '-20' is not a whole number of seconds from 5 to 60; using 20 s",
            ),
        ] {
            let q = parse_query(query);
            assert_eq!(q.notices, [want], "{query}");
            assert_eq!((q.mwd, q.mwd_frame_s), (None, None), "{query}");
        }
        assert_eq!(parse_mwd(" none "), Ok(Mwd::NoVibration));
        assert_eq!(parse_mwd_frame_s("5"), Ok(5));
    }

    #[test]
    fn test_hooks_key_is_taken_out_of_the_query() {
        assert_eq!(split_test_hooks("?test_hooks=1"), (String::new(), true));
        assert_eq!(
            split_test_hooks("?rpm=80&test_hooks=1&wob_kn=9"),
            ("rpm=80&wob_kn=9".into(), true)
        );
        assert_eq!(split_test_hooks("?test_hooks=0&rpm=1"), ("rpm=1".into(), false));
        assert_eq!(split_test_hooks("?rpm=1"), ("rpm=1".into(), false));
        assert!(!has_params(""));
        assert!(!has_params("?&&"));
        assert!(has_params("rpm=1"));
    }

    #[test]
    fn empty_query_gives_defaults_without_notices() {
        for q in ["", "?", "?&&"] {
            let r = parse_query(q);
            assert_eq!(r.params, Params::default());
            assert!(r.notices.is_empty(), "{q}: {:?}", r.notices);
            assert_eq!(r.preset, None);
        }
    }

    #[test]
    fn public_names_set_parameters() {
        let r = parse_query("?alpha_deg=60&rpm=80&wob_kn=120&mu_s=0.6");
        assert!(r.notices.is_empty(), "{:?}", r.notices);
        assert_eq!(r.params.alpha_deg, 60.0);
        assert_eq!(r.params.rpm, 80.0);
        assert_eq!(r.params.wob_kn, 120.0);
        assert_eq!(r.params.mu_s, 0.6);
        assert_eq!(r.params.hole_d, Params::default().hole_d);
    }

    #[test]
    fn preset_then_overrides() {
        let r = parse_query("rpm=100&preset=vertical");
        assert!(r.notices.is_empty(), "{:?}", r.notices);
        assert_eq!(r.preset, Some("vertical"));
        assert_eq!(r.params.alpha_deg, 0.0);
        assert_eq!(r.params.rpm, 100.0);
    }

    #[test]
    fn bad_values_give_notices_naming_key_value_and_range() {
        let r = parse_query("?rpm=abc&alpha_deg=120&foo=3&wob_kn=50");
        assert_eq!(r.notices.len(), 3, "{:?}", r.notices);
        let all = r.notices.join("\n");
        assert!(all.contains("'rpm'") && all.contains("'abc'") && all.contains("0 to 300 rpm"));
        assert!(all.contains("'alpha_deg' = 120") && all.contains("0 to 90 deg"), "{all}");
        assert!(all.contains("'foo'"));
        assert_eq!(r.params.rpm, 60.0);
        assert_eq!(r.params.alpha_deg, 90.0);
        assert_eq!(r.params.wob_kn, 50.0, "the good key is still used");
    }

    #[test]
    fn non_finite_and_unknown_preset_are_rejected() {
        let r = parse_query("rpm=NaN&preset=nope&wob_kn=inf");
        assert_eq!(r.notices.len(), 3, "{:?}", r.notices);
        assert_eq!(r.params, Params::default());
        assert!(r.notices[0].contains("nope"));
    }

    #[test]
    fn inconsistent_pairs_fall_back_and_stay_valid() {
        let r = parse_query("collar_od=0.3");
        assert_eq!(r.notices.len(), 1, "{:?}", r.notices);
        assert!(r.notices[0].contains("collar_od < hole_d"), "{:?}", r.notices);
        assert!(r.params.validate().is_ok());
        assert_eq!(r.params.collar_od, Params::default().collar_od);
        // The model blames collar_od, but the URL set hole_d: hole_d is named and dropped,
        // and the good rpm value is kept.
        let r = parse_query("rpm=80&hole_d=0.15");
        assert_eq!(r.notices.len(), 1, "{:?}", r.notices);
        assert!(r.notices[0].contains("'hole_d' = 0.15 not used"), "{:?}", r.notices);
        assert_eq!(r.params.rpm, 80.0);
        assert_eq!(r.params.hole_d, Params::default().hole_d);
        assert!(r.params.validate().is_ok());
        // A step too large for the URL's wall-friction regularisation: v_reg is dropped.
        let r = parse_query("v_reg=1e-6&wob_kn=120");
        assert!(r.notices.iter().any(|n| n.contains("'v_reg'")), "{:?}", r.notices);
        assert_eq!(r.params.wob_kn, 120.0);
        // Both changed together consistently: accepted in any order.
        let r = parse_query("collar_od=0.3&hole_d=0.4");
        assert!(r.notices.is_empty(), "{:?}", r.notices);
        assert_eq!(r.params.collar_od, 0.3);
    }

    #[test]
    fn percent_escapes_and_garbage_never_panic() {
        let r = parse_query("%72pm=70&%zz=1&%=&=&%e2%82=1&rpm");
        assert_eq!(r.params.rpm, 70.0, "{:?}", r.notices);
        assert!(!r.notices.is_empty());
        let long = "x".repeat(10_000);
        let r = parse_query(&format!("{long}={long}"));
        assert!(r.notices[0].len() < 200);
    }

    /// `%XX` is decoded only when both X are hexadecimal digits: a sign (`%+5`, `%-5`), a
    /// space or a single digit leaves the `%` and what follows as written; `+` is a space.
    #[test]
    fn percent_decode_takes_exactly_two_hex_digits() {
        assert_eq!(percent_decode("%+5"), "% 5", "not the byte 0x05: '+' is a space");
        assert_eq!(percent_decode("%-5"), "%-5");
        assert_eq!(percent_decode("% 5"), "% 5");
        assert_eq!(percent_decode("%5"), "%5", "one digit at the end");
        assert_eq!(percent_decode("%"), "%");
        assert_eq!(percent_decode("%5g"), "%5g");
        assert_eq!(percent_decode("%41%62%2B%2b%7e"), "Ab++~");
        assert_eq!(percent_decode("%fF%Ff"), "\u{fffd}\u{fffd}", "0xFF is not UTF-8");
        assert_eq!(percent_decode("%e2%82%ac"), "€");
        assert_eq!(percent_decode("a+b%20c"), "a b c");
        assert_eq!(percent_decode("%%41"), "%A", "the first % is kept, the second decoded");
        for b in 0..=255u8 {
            assert_eq!(
                percent_decode(&format!("%{b:02x}")).into_bytes(),
                percent_decode(&format!("%{b:02X}")).into_bytes()
            );
        }
        for b in 0..0x80u8 {
            assert_eq!(percent_decode(&format!("%{b:02x}")).as_bytes(), [b], "0x{b:02x}");
        }
        // Through the query: `rpm=%+50` is the text "% 50", not the number 0x05 then 0.
        let r = parse_query("rpm=%+50");
        assert_eq!(r.params.rpm, Params::default().rpm, "{:?}", r.notices);
        assert_eq!(r.notices.len(), 1, "{:?}", r.notices);
        assert!(r.notices[0].contains("'% 50'"), "{:?}", r.notices);
    }

    /// A notice quotes user text on one line: a newline or other control character of a
    /// key or a value is shown as U+FFFD.
    #[test]
    fn notices_are_one_line_whatever_the_query_holds() {
        // (The leading CR of the key is trimmed as white space; the ESC after it is shown.)
        let r = parse_query("wob_kn=86%0A1&%0d%1bx=1");
        assert_eq!(r.notices.len(), 2, "{:?}", r.notices);
        assert!(r.notices[0].contains("'86\u{fffd}1'"), "{:?}", r.notices);
        assert!(r.notices[1].contains("'\u{fffd}x'"), "{:?}", r.notices);
        assert!(r.notices.iter().all(|n| !n.chars().any(char::is_control)));
    }

    #[test]
    fn a_well_in_the_query_derives_the_string_and_reads_back() {
        let q = parse_query("?preset=horizontal&depth_m=4500&pipe_od_m=0.1397&pipe_id_m=0.1186");
        assert!(q.notices.is_empty(), "{:?}", q.notices);
        let w = q.well.expect("a well");
        assert_eq!((w.depth_m, w.pipe_od_m, w.bha_length_m), (4500.0, 0.1397, 192.0));
        let t = w.torsion(&q.params);
        assert_eq!((q.params.k_tors, q.params.j_bha), (t.k_tors, t.j_bha));
        let written = to_query_with_well(&q.params, Some(&w));
        assert!(written.contains("depth_m=4500") && !written.contains("k_tors"), "{written}");
        let again = parse_query(&written);
        assert_eq!((again.params, again.well), (q.params, q.well));
        // The default well's depth is written too: the string stays the well's on reading.
        let default = parse_query("depth_m=3220");
        let written = to_query_with_well(&default.params, default.well.as_ref());
        assert!(written.ends_with("&depth_m=3220"), "{written}");
        assert_eq!(parse_query(&written).params.k_tors, default.params.k_tors);
    }

    #[test]
    fn a_bad_well_or_a_hand_set_string_beside_it_is_named_and_not_used() {
        for (query, says) in [
            ("depth_m=9000", "'depth_m' = 9000 is outside the allowed range 500 to 8000 m"),
            ("depth_m=deep", "'depth_m' = 'deep' is not a number (allowed range 500 to 8000 m)"),
            ("depth_m=600&bha_length_m=700", "bha_length_m < depth_m"),
            ("k_tors=250&depth_m=4000", "'k_tors' and a well key both set the string's torsion"),
        ] {
            let q = parse_query(query);
            assert!(q.notices.iter().any(|n| n.contains(says)), "{query}: {:?}", q.notices);
            assert!(q.params.validate().is_ok(), "{query}");
        }
        assert_eq!(parse_query("depth_m=deep").well, None, "a bad value alone is no well");
        assert_eq!(parse_query("depth_m=deep").params, Params::default());
        let q = parse_query("k_tors=250&depth_m=4000");
        assert_eq!((q.params.k_tors, q.well), (250.0, None), "the hand value stays");
        let q = parse_query("depth_m=600&bha_length_m=700");
        assert_eq!((q.params.k_tors, q.well), (Params::default().k_tors, None));
    }

    #[test]
    fn to_query_round_trips() {
        let mut p = Params::default();
        p.set("rpm", 123.5).unwrap();
        p.set("zeta_lat", 0.07).unwrap();
        let q = to_query(&p);
        assert!(q.starts_with("alpha_deg=90&wob_kn=100&rpm=123.5"), "{q}");
        assert!(q.contains("zeta_lat=0.07"));
        assert_eq!(parse_query(&q).params, p);
        assert_eq!(to_query(&Params::default()), "alpha_deg=90&wob_kn=100&rpm=60");
    }
}
