//! The parsers at the exact edges of what they accept: each test names an edge (a length
//! limit, a port range, a duplicate, an allowed set of values) and checks both sides of it,
//! so that moving the edge by one, or dropping a rule, fails.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::Params;
use downhole_settings::saved::{self, MAX_LEN, Prefs, Saved};
use downhole_settings::url::{clip, embed_origins};

fn origins(list: &str) -> Vec<String> {
    embed_origins(&format!("embed={list}")).0
}

/// An origin is allowed once, however often (and in whatever spelling) the query names it.
#[test]
fn an_origin_named_twice_is_allowed_once() {
    let o = origins("https://a.example,https://A.example/,https://a.example:443");
    assert_eq!(o, ["https://a.example"]);
    let (o, n) = embed_origins("embed=http://x.example&embed=http://x.example");
    assert_eq!((o, n.len()), (vec!["http://x.example".to_owned()], 0));
}

/// Ports: 1 to 65 535, written with one to five digits and nothing else (no sign, no leading
/// run of zeros past five digits).
#[test]
fn ports_are_one_to_five_digits_up_to_65535() {
    assert_eq!(origins("http://h:65535"), ["http://h:65535"]);
    assert_eq!(origins("http://h:1"), ["http://h:1"]);
    assert_eq!(origins("http://h:08080"), ["http://h:8080"]);
    for bad in [
        "http://h:65536",
        "http://h:000080",
        "http://h:+80",
        "http://h:+8",
        "http://h:",
        "http://h:8a",
    ] {
        assert!(origins(bad).is_empty(), "{bad} allowed");
    }
}

/// An IPv6 host is hexadecimal digits and colons inside brackets, not empty.
#[test]
fn an_ipv6_host_is_hex_and_colons() {
    assert_eq!(origins("http://[fe80::1]"), ["http://[fe80::1]"]);
    for bad in ["http://[zz]", "http://[]", "http://[::g]:80", "http://[::1]x"] {
        assert!(origins(bad).is_empty(), "{bad} allowed");
    }
}

/// A notice quotes at most 40 characters of user text: exactly 40 stay whole, 41 are cut to
/// 40 and an ellipsis.
#[test]
fn clipping_starts_past_40_characters() {
    let forty = "é".repeat(40);
    assert_eq!(clip(&forty), forty);
    let clipped = clip(&format!("{forty}x"));
    assert_eq!(clipped, format!("{forty}…"));
}

/// A stored entry of up to `MAX_LEN` bytes is read; one byte more is refused for its length,
/// and the reason says so.
#[test]
fn a_stored_entry_is_read_up_to_max_len_bytes() {
    let json =
        saved::to_json(&Saved { params: Params::default(), well: None, prefs: Prefs::default() });
    let padded = |len: usize| format!("{json}{}", " ".repeat(len - json.len()));
    assert!(saved::parse(&padded(MAX_LEN)).is_ok());
    let err = saved::parse(&padded(MAX_LEN + 1)).unwrap_err();
    assert!(err.contains(&format!("{} bytes", MAX_LEN + 1)), "{err}");
}

/// The units preference is "SI" or "Field", and the reason for anything else says so (it is
/// a known preference with a bad value, not an unknown one).
#[test]
fn a_bad_units_value_is_named_with_the_allowed_ones() {
    let json =
        saved::to_json(&Saved { params: Params::default(), well: None, prefs: Prefs::default() });
    for bad in ["\"si\"", "\"Imperial\"", "1", "true", "[\"SI\"]"] {
        let text = json.replace("\"units\":\"SI\"", &format!("\"units\":{bad}"));
        assert_ne!(text, json);
        let err = saved::parse(&text).unwrap_err();
        assert!(err.contains("'units'") && err.contains("\"SI\" or \"Field\""), "{bad}: {err}");
    }
}
