//! `docs/EMBEDDING.md` is the one description of the JS API: it names every call of
//! `window.downhole` (the table in `platform/web/js_api.rs`), every key of `status()` and
//! `quiz_status()`, and every dysfunction and action id `quiz_answer` takes. A call or key
//! added without its line there fails here.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use downhole_app::lab::Lab;
use downhole_app::quiz::{CrewAction, QuizRun};
use downhole_app::state::status::Status;
use downhole_model::{Dysfunction, Params};

fn read(path: &str) -> String {
    let full = format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"))
}

/// The names in `CALLS` of `js_api.rs` (wasm-only code, so read as text): each entry starts a
/// line with `("name",`.
fn js_calls() -> Vec<String> {
    let src = read("crates/downhole-app/src/platform/web/js_api.rs");
    let start = src.find("pub const CALLS").expect("the CALLS table");
    let end = start + src[start..].find("\n];").expect("the end of CALLS");
    src[start..end]
        .lines()
        .filter_map(|l| l.trim().strip_prefix("(\""))
        .filter_map(|l| l.split_once('"').map(|(name, _)| name.to_owned()))
        .collect()
}

/// The top-level keys of a JSON object.
fn keys(json: &str) -> Vec<String> {
    let v: serde_json::Value = serde_json::from_str(json).expect("valid JSON");
    v.as_object().expect("an object").keys().cloned().collect()
}

#[test]
fn the_embedding_page_names_every_call_key_and_id() {
    let doc = read("docs/EMBEDDING.md");
    let calls = js_calls();
    assert!(calls.len() >= 19, "the CALLS table was read: {calls:?}");
    for call in &calls {
        assert!(
            doc.contains(&format!("`{call}(")),
            "docs/EMBEDDING.md lacks the call `{call}(...)`"
        );
    }
    for key in keys(&Status::default().to_json()) {
        assert!(doc.contains(&format!("`{key}`")), "docs/EMBEDDING.md lacks status() key `{key}`");
    }
    let (mut lab, _) = Lab::new(Params::default());
    let quiz = QuizRun::start(7, &mut lab).expect("a quiz starts");
    for key in keys(&serde_json::to_string(&quiz.status()).expect("serialisable")) {
        assert!(
            doc.contains(&format!("`{key}`")),
            "docs/EMBEDDING.md lacks quiz_status() key `{key}`"
        );
    }
    for d in Dysfunction::ALL {
        assert!(
            doc.contains(&format!("`{}`", d.id())),
            "docs/EMBEDDING.md lacks dysfunction id {}",
            d.id()
        );
    }
    for a in CrewAction::ALL {
        assert!(
            doc.contains(&format!("`{}`", a.id())),
            "docs/EMBEDDING.md lacks action id {}",
            a.id()
        );
    }
}
