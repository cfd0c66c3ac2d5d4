//! The app's failure paths, drawn and kept up once per frame by [`frame`] (one call from
//! the app's `ui`): the banner of a numerical failure with its Reset button, the notices and
//! display preferences that arrive from before the start (saved settings in browser
//! storage), writing the settings back to storage when they change, and the panic test hook.

use egui::{Color32, RichText, Ui};

use crate::DownholeApp;
use crate::saved_state::{Prefs, Saved};

/// Banner fill colour of a numerical failure.
pub const FAILURE_FILL: Color32 = Color32::from_rgb(0x5a, 0x1e, 0x14);
/// Banner text colour of a numerical failure.
pub const FAILURE_TEXT: Color32 = Color32::from_rgb(0xff, 0xe0, 0xd0);

/// The display preferences of the app.
pub fn prefs(app: &DownholeApp) -> Prefs {
    Prefs { units: app.units, dark: app.dark, projector: app.projector }
}

/// Per-frame glue; call after the physics of the frame and before the central panel.
///
/// Panics on purpose when the test hook asked for it (`window.downhole.test_panic()`).
pub fn frame(ui: &mut Ui, app: &mut DownholeApp) {
    let shared = app.shared();
    let (notices, restore, panic_now) = {
        let mut sh = shared.borrow_mut();
        sh.status.failure = app.lab.failure().map(str::to_owned);
        (
            std::mem::take(&mut sh.startup_notices),
            sh.restore_prefs.take(),
            std::mem::take(&mut sh.test_panic),
        )
    };
    if panic_now {
        panic!("test hook: window.downhole.test_panic() was called");
    }
    app.notices.extend(notices);
    if let Some(p) = restore {
        app.units = p.units;
        app.dark = p.dark;
        app.projector = p.projector;
    }
    if app.lab.failure().is_some() {
        failure_banner(ui, app);
    }
    let now = Saved { params: *app.lab.params(), prefs: prefs(app) };
    let changed = shared.borrow().last_saved != Some(now);
    if changed {
        store(&now);
        shared.borrow_mut().last_saved = Some(now);
    }
}

/// The banner of a numerical failure: what happened, the model's likely cause, and Reset.
fn failure_banner(ui: &mut Ui, app: &mut DownholeApp) {
    let Some(why) = app.lab.failure().map(str::to_owned) else { return };
    let t = app.lab.time();
    let frame = egui::Frame::new().fill(FAILURE_FILL).inner_margin(8.0);
    egui::Panel::top("numerical_failure").frame(frame).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!("Simulation stopped at t = {t:.3} s: numerical failure."))
                    .color(FAILURE_TEXT)
                    .strong()
                    .size(17.0),
            );
            ui.label(RichText::new(format!("Likely cause: {why}.")).color(FAILURE_TEXT));
            ui.label(
                RichText::new("Change the parameters if needed, then Reset and Play.")
                    .color(FAILURE_TEXT),
            );
            if ui
                .button(RichText::new("Reset").strong())
                .on_hover_text("Back to t = 0 with the same parameters")
                .clicked()
            {
                app.lab.reset();
                app.shared().borrow_mut().status.failure = None;
            }
        });
    });
}

/// Write the settings to browser storage (web only).
#[cfg(target_arch = "wasm32")]
fn store(saved: &Saved) {
    crate::web::store_settings(&crate::saved_state::to_json(saved));
}

/// Write the settings to browser storage (web only; nothing natively).
#[cfg(not(target_arch = "wasm32"))]
fn store(_saved: &Saved) {}

/// Take the `test_hooks` key out of a URL query: `(query without it, whether it was
/// `test_hooks=1`)`. The rest of the query is kept as written.
pub fn split_test_hooks(query: &str) -> (String, bool) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let mut on = false;
    let rest: Vec<&str> = q
        .split('&')
        .filter(|part| {
            let (k, v) = part.split_once('=').unwrap_or((part, ""));
            if k.trim() == "test_hooks" {
                on = v.trim() == "1";
                false
            } else {
                true
            }
        })
        .collect();
    (rest.join("&"), on)
}

/// Whether a URL query sets anything (then it wins over saved settings).
pub fn has_params(query: &str) -> bool {
    query.strip_prefix('?').unwrap_or(query).split('&').any(|p| !p.trim().is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_hooks_key_is_taken_out_of_the_query() {
        assert_eq!(split_test_hooks("?test_hooks=1"), (String::new(), true));
        assert_eq!(
            split_test_hooks("?rpm=80&test_hooks=1&wob_kn=9"),
            ("rpm=80&wob_kn=9".into(), true)
        );
        assert_eq!(split_test_hooks("?test_hooks=0&rpm=1"), ("rpm=1".into(), false));
        assert_eq!(split_test_hooks("?rpm=1"), ("rpm=1".into(), false));
        assert!(!has_params(""));
        assert!(!has_params("?&&"));
        assert!(has_params("rpm=1"));
    }
}
