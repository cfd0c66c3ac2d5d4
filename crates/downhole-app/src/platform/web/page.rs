//! The page's address: the link that restores the parameters, and keeping the address bar in
//! step with them (`history.replaceState`).

/// A link that restores the parameters of query `q`.
pub fn share_url(q: &str) -> String {
    let base = web_sys::window()
        .and_then(|w| {
            let l = w.location();
            Some(format!("{}{}", l.origin().ok()?, l.pathname().ok()?))
        })
        .unwrap_or_default();
    format!("{base}?{q}")
}

/// Keep the page address in step with the parameters (`history.replaceState`).
pub fn replace_url_query(q: &str) {
    if let Some(w) = web_sys::window()
        && let Ok(h) = w.history()
    {
        let path = w.location().pathname().unwrap_or_default();
        let _ = h.replace_state_with_url(
            &wasm_bindgen::JsValue::NULL,
            "",
            Some(&format!("{path}?{q}")),
        );
    }
}
