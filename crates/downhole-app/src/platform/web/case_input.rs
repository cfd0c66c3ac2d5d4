//! Opening a case file on the web: a hidden `<input type="file" id="downhole-case-file">`
//! added to the page at start, clicked by "Open case…"; the file it is given is read as text
//! and queued for the app ([`take_opened`]), which is woken up; so are the files dropped on
//! the canvas ([`receive_dropped`]).

use std::cell::RefCell;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

use crate::platform::OpenedFile;
use crate::state::shared::SharedHandle;

/// The id of the page's file input (the e2e tests hand it a file).
pub const INPUT_ID: &str = "downhole-case-file";

thread_local! {
    static OPENED: RefCell<Vec<OpenedFile>> = const { RefCell::new(Vec::new()) };
    /// Wakes the app when a file has been read.
    static WAKE: RefCell<Option<SharedHandle>> = const { RefCell::new(None) };
}

/// Queue a file read and wake the app.
fn arrived(file: OpenedFile) {
    OPENED.with(|o| o.borrow_mut().push(file));
    WAKE.with(|w| {
        if let Some(sh) = &*w.borrow() {
            sh.borrow().wake();
        }
    });
}

/// Read the files dropped on the canvas (the browser reads them asynchronously); they arrive
/// through [`take_opened`].
pub fn receive_dropped(files: Vec<egui::DroppedFileHandle>) {
    for f in files {
        wasm_bindgen_futures::spawn_local(async move {
            let name = f.path().file_name().map(|n| n.to_string_lossy().into_owned());
            let text = f
                .bytes_async()
                .await
                .and_then(|b| String::from_utf8(b).map_err(|_| "it is not text".to_owned()));
            arrived(OpenedFile { name: name.unwrap_or_default(), text });
        });
    }
}

/// Add the file input to the page; a file chosen in it is queued and wakes the app.
pub fn install(shared: &SharedHandle) -> Result<(), wasm_bindgen::JsValue> {
    let doc = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let input: web_sys::HtmlInputElement = doc.create_element("input")?.dyn_into()?;
    input.set_type("file");
    input.set_id(INPUT_ID);
    input.set_accept(".toml,.json");
    input.set_attribute("aria-label", "Open a case file (TOML or JSON)")?;
    input.style().set_property("display", "none")?;
    WAKE.with(|w| *w.borrow_mut() = Some(shared.clone()));
    let reader = input.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || {
        let Some(file) = reader.files().and_then(|f| f.get(0)) else { return };
        let name = file.name();
        // The same file chosen twice still fires `change`.
        reader.set_value("");
        wasm_bindgen_futures::spawn_local(async move {
            let text = wasm_bindgen_futures::JsFuture::from(file.text()).await;
            let text = match text {
                Ok(t) => t.as_string().ok_or_else(|| "it is not text".to_owned()),
                Err(e) => Err(e.as_string().unwrap_or_else(|| format!("{e:?}"))),
            };
            arrived(OpenedFile { name, text });
        });
    });
    input.add_event_listener_with_callback("change", on_change.as_ref().unchecked_ref())?;
    on_change.forget();
    doc.body().ok_or("no body")?.append_child(&input)?;
    Ok(())
}

/// Show the browser's file picker (the input's click, within the user's gesture).
pub fn open_case_file() -> Option<String> {
    let input = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(INPUT_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
    match input {
        Some(i) => {
            i.click();
            None
        }
        None => Some("cannot open a file: the page has no file input".to_owned()),
    }
}

/// The files opened since the last call.
pub fn take_opened() -> Vec<OpenedFile> {
    OPENED.with(|o| std::mem::take(&mut *o.borrow_mut()))
}
