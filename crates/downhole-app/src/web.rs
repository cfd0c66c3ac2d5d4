//! The web entry point: start eframe on the page's canvas, hide the loading indicator,
//! show a readable message if the app cannot start or panics, and expose `window.downhole`.
//!
//! JS API (available once the app has started):
//! - `downhole.status()` → JSON string: `t`, `alpha_deg`, `wob_kn`, `rpm`, `lateral_state`,
//!   `torsional_state`, `motion_phase`, `fps`, `realtime_factor`, `paused`, `notices`,
//!   `failure` (the numerical failure that stopped the run, or `null`), `frames`.
//! - `downhole.set(name, value)` → `null`, or the model's error text.
//! - `downhole.pause()`, `downhole.play()`, `downhole.reset()` (reset also clears a
//!   numerical failure; the run then stays paused until `play()`).
//!
//! Test hook, installed only when the page is opened with `?test_hooks=1` (the key is taken
//! out of the query before the app reads it):
//! - `downhole.test_panic()`: the app panics inside its next frame, to test the panic page.
//!
//! Saved settings: the parameters and display preferences are written to
//! `localStorage["downhole.v1"]` when they change ([`crate::saved_state`]) and restored at
//! start when the URL has no parameters (the URL wins). An unreadable entry is removed and
//! a notice says the defaults are used.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::shared::SharedHandle;
use crate::{AppOptions, DownholeApp};

/// Id of the canvas in `index.html`.
pub const CANVAS_ID: &str = "the_canvas_id";

fn set_text(id: &str, text: &str, show: bool) {
    if let Some(el) =
        web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id(id))
    {
        el.set_text_content(Some(text));
        if let Ok(h) = el.dyn_into::<web_sys::HtmlElement>() {
            let _ = h.style().set_property("display", if show { "block" } else { "none" });
        }
    }
}

fn hide(id: &str) {
    if let Some(el) =
        web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id(id))
        && let Ok(h) = el.dyn_into::<web_sys::HtmlElement>()
    {
        let _ = h.style().set_property("display", "none");
    }
}

/// Show a message in place of the app (start failure, panic), with the page's Reload button
/// (`#error_message` holds `#error_text` and `#reload_button`, see `web/index.html`).
pub fn show_error(msg: &str) {
    hide("loading");
    set_text("error_text", msg, true);
    if let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("error_message"))
        && let Ok(h) = el.dyn_into::<web_sys::HtmlElement>()
    {
        let _ = h.style().set_property("display", "block");
    }
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// Write the saved settings (errors such as a full or disabled storage are ignored).
pub fn store_settings(json: &str) {
    if let Some(s) = storage() {
        let _ = s.set_item(crate::saved_state::STORAGE_KEY, json);
    }
}

/// The saved settings to start with, when the URL has no parameters: `(query, prefs)` for a
/// readable entry; an unreadable one is removed and its notice pushed to `notices`.
fn restore_settings(notices: &mut Vec<String>) -> Option<(String, crate::saved_state::Prefs)> {
    let s = storage()?;
    let text = s.get_item(crate::saved_state::STORAGE_KEY).ok().flatten()?;
    match crate::saved_state::parse(&text) {
        Ok(saved) => Some((crate::url_params::to_query(&saved.params), saved.prefs)),
        Err(why) => {
            log::warn!("saved settings ignored: {why}");
            let _ = s.remove_item(crate::saved_state::STORAGE_KEY);
            notices.push(crate::saved_state::notice(&why));
            None
        }
    }
}

/// Attach `window.downhole` (with the test hooks when `test_hooks`).
fn install_api(shared: SharedHandle, test_hooks: bool) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let api = js_sys::Object::new();

    let sh = shared.clone();
    let status = Closure::<dyn Fn() -> String>::new(move || sh.borrow().status.to_json());
    js_sys::Reflect::set(&api, &"status".into(), &status.into_js_value())?;

    let sh = shared.clone();
    let set = Closure::<dyn Fn(JsValue, JsValue) -> JsValue>::new(
        move |name: JsValue, value: JsValue| {
            let Some(name) = name.as_string() else {
                return JsValue::from_str("set(name, value): name must be a string");
            };
            // Numbers as they are; text through the model's one parsing path.
            let v = match (value.as_f64(), value.as_string()) {
                (Some(v), _) => v,
                (None, Some(text)) => match downhole_model::spec(&name) {
                    Some(s) => match s.parse(&text) {
                        Ok(v) => v,
                        Err(e) => return JsValue::from_str(&e.to_string()),
                    },
                    None => {
                        let e = downhole_model::ParamError::Unknown {
                            name: downhole_model::NameBuf::new(&name),
                        };
                        return JsValue::from_str(&e.to_string());
                    }
                },
                (None, None) => {
                    return JsValue::from_str(&format!(
                        "set('{name}', value): value must be a number"
                    ));
                }
            };
            match sh.borrow_mut().set(&name, v) {
                Ok(()) => JsValue::NULL,
                Err(e) => JsValue::from_str(&e),
            }
        },
    );
    js_sys::Reflect::set(&api, &"set".into(), &set.into_js_value())?;

    for (key, f) in [
        ("pause", (|s: &mut crate::shared::Shared| s.pause()) as fn(&mut crate::shared::Shared)),
        ("play", |s| s.play()),
        ("reset", |s| s.reset()),
    ] {
        let sh = shared.clone();
        let c = Closure::<dyn Fn()>::new(move || f(&mut sh.borrow_mut()));
        js_sys::Reflect::set(&api, &key.into(), &c.into_js_value())?;
    }
    if test_hooks {
        let sh = shared.clone();
        let c = Closure::<dyn Fn()>::new(move || {
            let mut s = sh.borrow_mut();
            s.test_panic = true;
            s.wake();
        });
        js_sys::Reflect::set(&api, &"test_panic".into(), &c.into_js_value())?;
    }
    js_sys::Reflect::set(&window, &"downhole".into(), &api)?;
    Ok(())
}

/// Start the app on the page (called from `main` on wasm32).
pub fn start() {
    let _ = eframe::WebLogger::init(log::LevelFilter::Info);
    let runner = eframe::WebRunner::new();
    wasm_bindgen_futures::spawn_local(async move {
        let Some(window) = web_sys::window() else { return };
        let Some(document) = window.document() else { return };
        let Some(canvas) = document
            .get_element_by_id(CANVAS_ID)
            .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_error("Downhole: the page has no canvas to draw on.");
            return;
        };
        let search = window.location().search().unwrap_or_default();
        let (mut query, test_hooks) = crate::failsafe::split_test_hooks(&search);
        let shared: SharedHandle = Default::default();
        if !crate::failsafe::has_params(&query) {
            let mut notices = Vec::new();
            if let Some((q, prefs)) = restore_settings(&mut notices) {
                query = q;
                shared.borrow_mut().restore_prefs = Some(prefs);
            }
            shared.borrow_mut().startup_notices = notices;
        }
        let sh = shared.clone();
        let result = runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    sh.borrow_mut().repaint = Some(cc.egui_ctx.clone());
                    let opts = AppOptions {
                        query,
                        shared: Some(sh),
                        map_workers: crate::map_workers::browser_cores(),
                        ..Default::default()
                    };
                    Ok(Box::new(DownholeApp::new(&cc.egui_ctx, opts)))
                }),
            )
            .await;
        match result {
            Ok(()) => {
                hide("loading");
                if let Err(e) = install_api(shared, test_hooks) {
                    log::error!("could not install window.downhole: {e:?}");
                }
                watch_for_panic(runner);
            }
            Err(e) => {
                let detail = e.as_string().unwrap_or_else(|| format!("{e:?}"));
                show_error(&format!(
                    "Downhole could not start: this lab needs WebGL2 (or WebGPU) to draw, and \
                     this browser did not provide it. Try an up-to-date Chrome, Edge, Firefox \
                     or Safari with hardware acceleration enabled.\n\n(Technical detail: \
                     {detail})"
                ));
            }
        }
    });
}

/// Poll the runner for a panic and replace the canvas by a message if one happened.
fn watch_for_panic(runner: eframe::WebRunner) {
    let Some(window) = web_sys::window() else { return };
    let mut shown = false;
    let cb = Closure::<dyn FnMut()>::new(move || {
        if !shown && runner.has_panicked() {
            shown = true;
            let msg = runner.panic_summary().map(|s| s.message()).unwrap_or_default();
            hide(CANVAS_ID);
            show_error(&format!(
                "Downhole stopped because of an internal error (panic): {msg}. Reload the \
                 page to start again (your parameters are in the address bar)."
            ));
        }
    });
    let _ = window
        .set_interval_with_callback_and_timeout_and_arguments_0(cb.as_ref().unchecked_ref(), 1000);
    cb.forget();
}
