//! The web entry point: start eframe on the page's canvas, hide the loading indicator,
//! show a readable message if the app cannot start or panics, and attach `window.downhole`
//! ([`crate::platform::web::js_api`]), and register the DOM mirror of the accessibility tree
//! ([`egui_dom_a11y`]) so screen readers see and operate the app.
//!
//! Saved settings: the parameters and display preferences are written to
//! `localStorage["downhole.v1"]` when they change ([`crate::state::saved`]) and restored at
//! start when the URL has no parameters (the URL wins). An unreadable entry is removed and
//! a notice says the defaults are used.

use egui_dom_a11y::DomA11yPlugin;
use egui_dom_a11y::web::WebHost;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::platform::web::{case_input, embed, js_api, storage, workers};
use crate::state::shared::SharedHandle;
use crate::state::url::{embed_origins, has_params, split_test_hooks};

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

/// What the page gives the app it starts.
pub struct Startup {
    /// The URL query without the `test_hooks` key, or the saved settings' query when the URL
    /// has no parameters.
    pub query: String,
    /// The state shared with the JS API (with the startup notices and restored
    /// preferences).
    pub shared: SharedHandle,
    /// Web Workers for the regime map: one per core the browser reports.
    pub map_workers: usize,
}

/// Makes the app from eframe's creation context and what the page gives it.
pub type MakeApp = Box<dyn FnOnce(&eframe::CreationContext<'_>, Startup) -> Box<dyn eframe::App>>;

/// Start the app made by `make_app` on the page (called from `main` on wasm32).
pub fn start(make_app: MakeApp) {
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
        let (mut query, test_hooks) = split_test_hooks(&search);
        let shared: SharedHandle = Default::default();
        let (embedders, embed_notices) = embed_origins(&query);
        shared.borrow_mut().startup_notices = embed_notices;
        if !has_params(&query) {
            let mut notices = std::mem::take(&mut shared.borrow_mut().startup_notices);
            if let Some((q, prefs)) = storage::restore_settings(&mut notices) {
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
                    // Screen readers: the accessibility tree mirrored into the page.
                    cc.egui_ctx.add_plugin(DomA11yPlugin::new(WebHost::new(CANVAS_ID)));
                    sh.borrow_mut().repaint = Some(cc.egui_ctx.clone());
                    let map_workers = workers::browser_cores();
                    Ok(make_app(cc, Startup { query, shared: sh, map_workers }))
                }),
            )
            .await;
        match result {
            Ok(()) => {
                hide("loading");
                if let Err(e) = js_api::install(&shared, test_hooks) {
                    log::error!("could not install window.downhole: {e:?}");
                }
                if let Err(e) = case_input::install(&shared) {
                    log::error!("could not add the case file input: {e:?}");
                }
                if !embedders.is_empty()
                    && let Err(e) = embed::install(&shared, test_hooks, embedders)
                {
                    log::error!("could not install the embedding bridge: {e:?}");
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
            // The stopped app's widgets must not stay in the accessibility tree.
            egui_dom_a11y::web::unmount();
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
