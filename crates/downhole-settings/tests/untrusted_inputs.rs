//! The app's untrusted inputs, the URL query and the saved settings, through the bodies of
//! their fuzz targets (`downhole_settings::fuzz_bodies`, whose doc comments state the
//! invariants): over every saved input in `fuzz/regressions/<target>/` and over random
//! inputs, both raw bytes and inputs built near the valid shape (real keys, numbers in and
//! out of range, escapes), where raw bytes rarely reach.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{PARAM_SPECS, Params};
use downhole_settings::fuzz_bodies::{saved_settings, url_query};
use downhole_settings::saved::{self, Prefs, Saved};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use std::path::Path;

fn each_input(target: &str, body: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/regressions").join(target);
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("regression dir") {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        let result = std::panic::catch_unwind(|| body(&data));
        assert!(result.is_ok(), "{} fails its fuzz check", path.display());
        n += 1;
    }
    n
}

/// Every saved URL input keeps the invariants of `url_query`.
#[test]
fn url_query_regressions() {
    assert!(each_input("url_query", url_query) >= 5);
}

/// Every saved settings input keeps the invariants of `saved_settings`.
#[test]
fn saved_settings_regressions() {
    assert!(each_input("saved_settings", saved_settings) >= 5);
}

/// The `%+5` bug: a sign after `%` is not a hexadecimal digit, so `rpm=%+55` is the text
/// "% 55" (rejected, the default kept), never the byte 0x05 followed by "5".
#[test]
fn a_sign_after_percent_is_not_a_hex_digit() {
    let q = downhole_settings::url::parse_query("rpm=%+55");
    assert_eq!(q.params.rpm, Params::default().rpm);
    assert_eq!(q.notices.len(), 1, "{:?}", q.notices);
    url_query(b"rpm=%+55&alpha_deg=%-5&wob_kn=%+A");
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 2000,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/untrusted_inputs.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// A value: a number in or out of a range, a special, or garbage with escapes.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-1e3f64..1e3).prop_map(|v| format!("{v}")),
        (0.0f64..1.0).prop_map(|v| format!("{v}")),
        (-1e10f64..1e10).prop_map(|v| format!("{v:e}")),
        Just("NaN".to_owned()),
        Just("-inf".to_owned()),
        Just("%2B5".to_owned()),
        Just("%+5".to_owned()),
        "[0-9a-fA-F%+. e-]{0,8}",
    ]
}

/// A key: a parameter name (sometimes escaped), a well key, an app key, or garbage.
fn key() -> impl Strategy<Value = String> {
    let names: Vec<String> = PARAM_SPECS.iter().map(|s| s.name.to_owned()).collect();
    let well: Vec<String> = downhole_model::WELL_SPECS.iter().map(|s| s.name.to_owned()).collect();
    prop_oneof![
        4 => proptest::sample::select(names.clone()),
        1 => proptest::sample::select(well),
        1 => proptest::sample::select(names).prop_map(|n| format!("%{:02x}{}", n.as_bytes()[0], &n[1..])),
        1 => proptest::sample::select(vec!["preset".to_owned(), "lesson".to_owned(), "quiz".to_owned(), "view".to_owned()]),
        1 => "[a-z_%=+]{0,6}",
    ]
}

/// A preset value: a real id or not.
fn preset_value() -> impl Strategy<Value = String> {
    let ids: Vec<String> = downhole_model::PRESETS.iter().map(|p| p.id.to_owned()).collect();
    prop_oneof![proptest::sample::select(ids), "[a-z_]{0,8}"]
}

proptest! {
    #![proptest_config(config())]

    /// Raw bytes keep the invariants of `url_query`.
    #[test]
    fn url_query_of_any_bytes(data in proptest::collection::vec(any::<u8>(), 0..200)) {
        url_query(&data);
    }

    /// Queries of real keys and near-valid values keep the invariants of `url_query`.
    #[test]
    fn url_query_of_near_valid_queries(
        pairs in proptest::collection::vec((key(), value()), 0..8),
        preset in proptest::option::of(preset_value()),
        lead in any::<bool>(),
    ) {
        let mut parts: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
        if let Some(p) = preset { parts.push(format!("preset={p}")); }
        let q = format!("{}{}", if lead { "?" } else { "" }, parts.join("&"));
        url_query(q.as_bytes());
    }

    /// Raw bytes keep the invariants of `saved_settings`.
    #[test]
    fn saved_settings_of_any_bytes(data in proptest::collection::vec(any::<u8>(), 0..200)) {
        saved_settings(&data);
    }

    /// Valid entries, and entries with one member's text replaced, keep the invariants of
    /// `saved_settings`; an unchanged valid entry is accepted.
    #[test]
    fn saved_settings_of_near_valid_entries(
        values in proptest::collection::vec(0.0f64..=1.0, PARAM_SPECS.len()),
        at in any::<proptest::sample::Index>(),
        cut in any::<proptest::sample::Index>(),
        replacement in prop_oneof![value(), Just(String::new()), Just("{".to_owned()), Just("\"x\":1,".to_owned())],
        dark in any::<bool>(),
    ) {
        let mut params = Params::default();
        for (s, u) in PARAM_SPECS.iter().zip(&values) {
            let _ = params.set_unchecked_relations(s.name, s.min + u * (s.max - s.min));
        }
        if params.validate().is_err() { params = Params::default(); }
        let entry = Saved { params, well: None, prefs: Prefs { dark, ..Prefs::default() } };
        let json = saved::to_json(&entry);
        prop_assert_eq!(saved::parse(&json), Ok(entry));
        saved_settings(json.as_bytes());
        // Replace the text after one ':' up to the next ',' or '}'.
        let colons: Vec<usize> = json.match_indices(':').map(|(i, _)| i).collect();
        let start = colons[at.index(colons.len())] + 1;
        let end = json[start..].find([',', '}']).map_or(json.len(), |e| start + e);
        let edited = format!("{}{}{}", &json[..start], replacement, &json[end..]);
        saved_settings(edited.as_bytes());
        // And the entry cut short anywhere.
        saved_settings(&json.as_bytes()[..cut.index(json.len())]);
    }
}

/// The fuzzer's seed of a valid entry (`fuzz/regressions/saved_settings/valid_default.json`)
/// is what the app writes for the defaults, and is accepted: libFuzzer mutates it into
/// entries that get past the shape checks, where random bytes rarely do.
#[test]
fn the_valid_seed_is_the_default_entry() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions/saved_settings/valid_default.json");
    let seed = std::fs::read_to_string(&path).expect("seed");
    let default = Saved { params: Params::default(), well: None, prefs: Prefs::default() };
    assert_eq!(seed, saved::to_json(&default));
    assert_eq!(saved::parse(&seed), Ok(default));
}
