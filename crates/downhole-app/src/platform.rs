//! The few things that differ between the native app and the web page: the address to
//! share, saving a file, and keeping the URL in step with the parameters.

/// A link that restores the parameters of query `q`.
#[cfg(not(target_arch = "wasm32"))]
pub fn share_url(q: &str) -> String {
    format!("http://127.0.0.1:8080/?{q}")
}

/// A link that restores the parameters of query `q`.
#[cfg(target_arch = "wasm32")]
pub fn share_url(q: &str) -> String {
    let base = web_sys::window()
        .and_then(|w| {
            let l = w.location();
            Some(format!("{}{}", l.origin().ok()?, l.pathname().ok()?))
        })
        .unwrap_or_default();
    format!("{base}?{q}")
}

/// Save text to a file (native: in `dir`). Returns a note for the user.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_text(dir: &std::path::Path, name: &str, text: &str) -> String {
    let name = dir.join(name);
    let name = name.display();
    match std::fs::write(name.to_string(), text) {
        Ok(()) => format!("saved {name} ({} bytes)", text.len()),
        Err(e) => format!("could not save {name}: {e}"),
    }
}

/// Save text to a file (web: a download). Returns a note for the user.
#[cfg(target_arch = "wasm32")]
pub fn save_text(_dir: &std::path::Path, name: &str, text: &str) -> String {
    download(name, "text/csv", &js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text)))
}

/// Encode an RGBA screenshot as PNG.
pub fn encode_png(img: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = img.size;
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(img.as_raw()).map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Save binary data to a file (native: in `dir`). Returns a note for the user.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_bytes(dir: &std::path::Path, name: &str, _mime: &str, bytes: &[u8]) -> String {
    let name = dir.join(name);
    let name = name.display();
    match std::fs::write(name.to_string(), bytes) {
        Ok(()) => format!("saved {name} ({} bytes)", bytes.len()),
        Err(e) => format!("could not save {name}: {e}"),
    }
}

/// Save binary data to a file (web: a download). Returns a note for the user.
#[cfg(target_arch = "wasm32")]
pub fn save_bytes(_dir: &std::path::Path, name: &str, mime: &str, bytes: &[u8]) -> String {
    let arr = js_sys::Uint8Array::from(bytes);
    download(name, mime, &js_sys::Array::of1(&arr))
}

#[cfg(target_arch = "wasm32")]
fn download(name: &str, mime: &str, parts: &js_sys::Array) -> String {
    use wasm_bindgen::JsCast;
    let go = || -> Option<()> {
        let bag = web_sys::BlobPropertyBag::new();
        bag.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(parts, &bag).ok()?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).ok()?;
        let doc = web_sys::window()?.document()?;
        let a: web_sys::HtmlAnchorElement = doc.create_element("a").ok()?.dyn_into().ok()?;
        a.set_href(&url);
        a.set_download(name);
        a.click();
        web_sys::Url::revoke_object_url(&url).ok()?;
        Some(())
    };
    match go() {
        Some(()) => format!("downloaded {name}"),
        None => format!("could not download {name}"),
    }
}

/// Keep the page address in step with the parameters (web only).
#[cfg(not(target_arch = "wasm32"))]
pub fn replace_url_query(_q: &str) {}

/// Keep the page address in step with the parameters (`history.replaceState`).
#[cfg(target_arch = "wasm32")]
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
