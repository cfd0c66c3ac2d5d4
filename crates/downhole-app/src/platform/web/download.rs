//! Exports in the web app: a download of a Blob through a temporary link.

use wasm_bindgen::JsCast;

/// Save `bytes` as a download called `name` of type `mime` (the folder `_dir` matters only
/// natively). Returns a note for the user.
pub fn save_file(_dir: &std::path::Path, name: &str, mime: &str, bytes: &[u8]) -> String {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let go = || -> Option<()> {
        let bag = web_sys::BlobPropertyBag::new();
        bag.set_type(mime);
        let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &bag).ok()?;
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
