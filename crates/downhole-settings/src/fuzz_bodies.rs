//! The bodies of the fuzz targets for the app's untrusted inputs, the URL query
//! (`fuzz/fuzz_targets/url_query.rs`) and the settings saved in the browser
//! (`fuzz/fuzz_targets/saved_settings.rs`), kept here so that the stable test suite runs the
//! same checks over the saved inputs in `fuzz/regressions/` and over random inputs
//! (`tests/untrusted_inputs.rs`). Each body panics only when it finds a bug: a parser that
//! panics, or a result that breaks one of the invariants below.

use crate::saved::{self, Saved};
use crate::url::{parse_query, percent_decode, to_query_with_well};
use downhole_model::{PARAM_SPECS, Params, preset};

/// Percent-encode every byte except unreserved ASCII (RFC 3986), so that [`percent_decode`]
/// must give the text back.
fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(3 * s.len());
    for &b in s.as_bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// A notice is one line of bounded length (user text in it is clipped).
fn check_notice(n: &str, what: &str) {
    assert!(!n.is_empty(), "{what}: empty notice");
    assert!(!n.chars().any(char::is_control), "{what}: control character in notice {n:?}");
    assert!(n.len() <= 600, "{what}: notice of {} bytes: {n:?}", n.len());
}

/// The URL query, any text (`location.search`; bytes that are not UTF-8 are replaced).
///
/// Invariants: [`parse_query`] never panics; the parameters it returns validate; each is the
/// base value (the preset's, else the default) or a value that the query gave for that very
/// key (`k_tors` and `j_bha` with a well: the well's); when there is no notice, each
/// parameter key's last value in the query is the value used; every notice starts with
/// `URL:` and is one short line; the query that [`to_query_with_well`] writes for the result
/// reads back to the same parameters and well without a notice; and [`percent_decode`]
/// inverts percent-encoding of the text.
pub fn url_query(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let q = parse_query(&text);
    if let Err(e) = q.params.validate() {
        panic!("{text:?}: parse_query returned an invalid set: {e}");
    }
    let base = match q.preset {
        Some(id) => {
            preset(id).unwrap_or_else(|| panic!("preset {id} reported but unknown")).params()
        }
        None => Params::default(),
    };
    let body = text.strip_prefix('?').unwrap_or(&text);
    let pairs: Vec<(String, String)> = body
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|part| {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            (percent_decode(k).trim().to_owned(), percent_decode(v).trim().to_owned())
        })
        .collect();
    let derived = q.well.map(|w| w.torsion(&q.params));
    for s in PARAM_SPECS {
        let (v, b) = (s.get(&q.params), s.get(&base));
        if let Some(t) = derived.filter(|_| matches!(s.name, "k_tors" | "j_bha")) {
            let want = if s.name == "k_tors" { t.k_tors } else { t.j_bha };
            assert_eq!(v.to_bits(), want.to_bits(), "{text:?}: {} is not the well's", s.name);
            continue;
        }
        if v.to_bits() != b.to_bits() {
            assert!(
                pairs.iter().any(|(k, t)| k == s.name && s.parse(t).ok() == Some(v)),
                "{text:?}: {} = {v} is neither the base value {b} nor a value of the query",
                s.name
            );
        }
    }
    if q.notices.is_empty() {
        for s in PARAM_SPECS {
            if let Some((_, t)) = pairs.iter().rev().find(|(k, _)| k == s.name) {
                assert_eq!(
                    s.parse(t).ok(),
                    Some(s.get(&q.params)),
                    "{text:?}: no notice, yet {}'s last value {t:?} was not used",
                    s.name
                );
            }
        }
    }
    for n in &q.notices {
        assert!(n.starts_with("URL: "), "{text:?}: notice {n:?}");
        check_notice(n, &text);
    }
    let again = parse_query(&to_query_with_well(&q.params, q.well.as_ref()));
    assert_eq!(again.params, q.params, "{text:?}: to_query does not read back");
    assert_eq!(again.well, q.well, "{text:?}: the well does not read back");
    assert!(again.notices.is_empty(), "{text:?}: to_query reads back with {:?}", again.notices);
    assert_eq!(percent_decode(&percent_encode(&text)), text, "percent-encoding of {text:?}");
}

/// The saved-settings entry, any bytes (stored text is a string; bytes that are not UTF-8
/// are replaced).
///
/// Invariants: [`saved::parse`] never panics; what it accepts validates, has every
/// parameter in its range, and is written by [`saved::to_json`] as text that reads back to
/// the same settings; what it rejects comes with a reason of one short line; an entry it
/// accepts, with any one parameter removed, is rejected naming that parameter.
pub fn saved_settings(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match saved::parse(&text) {
        Ok(s) => {
            if let Err(e) = s.params.validate() {
                panic!("{text:?}: accepted an invalid set: {e}");
            }
            for p in PARAM_SPECS {
                assert!(p.check(p.get(&s.params)).is_ok(), "{text:?}: {} out of range", p.name);
            }
            let json = saved::to_json(&s);
            let back: Saved = saved::parse(&json)
                .unwrap_or_else(|e| panic!("{text:?}: to_json gives {json:?}, rejected: {e}"));
            assert_eq!(back, s, "{text:?}: to_json does not read back");
            // Each parameter is required.
            let i = data.len() % PARAM_SPECS.len();
            let name = PARAM_SPECS[i].name;
            let needle = format!("\"{name}\":{}", PARAM_SPECS[i].get(&s.params));
            let with_comma = format!("{needle},");
            let without = if json.contains(&with_comma) {
                json.replacen(&with_comma, "", 1)
            } else {
                json.replacen(&format!(",{needle}"), "", 1)
            };
            assert_ne!(without, json, "{needle} not found in {json:?}");
            match saved::parse(&without) {
                Err(e) => assert!(e.contains(name), "{without:?}: rejected for {e}, not {name}"),
                Ok(_) => panic!("{without:?}: accepted without '{name}'"),
            }
        }
        Err(reason) => check_notice(&saved::notice(&reason), &text),
    }
}
