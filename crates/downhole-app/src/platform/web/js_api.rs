//! The whole JS API, `window.downhole`, attached once the app has started. Every function
//! reads the shared status or queues a command ([`crate::state::shared`]); the app applies
//! the commands at the start of its next frame.
//!
//! - `downhole.status()` → JSON string: `t`, `alpha_deg`, `wob_kn`, `rpm`, `lateral_state`,
//!   `torsional_state`, `motion_phase`, `fps`, `realtime_factor`, `paused`, `notices`,
//!   `physics_ms`, `ui_ms`, `failure` (the numerical failure that stopped the run, or
//!   `null`), `frames`.
//! - `downhole.set(name, value)` → `null`, or the model's error text.
//! - `downhole.pause()`, `downhole.play()`, `downhole.reset()` (reset also clears a
//!   numerical failure; the run then stays paused until `play()`).
//! - `downhole.map_start(resolution?, cell_s?, axes?)` opens the regime map and starts it
//!   (arguments as [`MapSpec::from_names`]); returns "" or the error.
//! - `downhole.map_status()` → JSON string `{"progress":…,"cells":…,"done":…,
//!   "elapsed_s":…,"compute_s":…,"running":…,"workers":…,"x":…,"y":…,"columns":…,
//!   "lateral":[…]}` (progress `null` without a map; `compute_s` counts only the time
//!   computed on the UI thread, `workers` the Web Workers computing cells; `x`, `y` the axis
//!   names, `lateral` every cell's label row by row from the bottom), see
//!   [`crate::state::status::map_status_json`].
//!
//! Test hook, installed only when the page is opened with `?test_hooks=1` (the key is taken
//! out of the query before the app reads it):
//! - `downhole.test_panic()`: the app panics inside its next frame, to test the panic page.

use wasm_bindgen::prelude::*;

use downhole_map::MapSpec;

use crate::state::shared::{Shared, SharedHandle};
use crate::state::status::map_status_json;

/// `set(name, value)`: numbers as they are, text through the model's one parsing path;
/// `null` when queued, else the error text.
fn set(shared: &SharedHandle, name: JsValue, value: JsValue) -> JsValue {
    let Some(name) = name.as_string() else {
        return JsValue::from_str("set(name, value): name must be a string");
    };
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
            return JsValue::from_str(&format!("set('{name}', value): value must be a number"));
        }
    };
    match shared.borrow_mut().set(&name, v) {
        Ok(()) => JsValue::NULL,
        Err(e) => JsValue::from_str(&e),
    }
}

/// `map_start(resolution?, cell_s?, axes?)`: returns "" when queued, else the error.
fn map_start(shared: &SharedHandle, resolution: JsValue, cell_s: JsValue, axes: JsValue) -> String {
    let text = |v: &JsValue| v.as_string();
    let cell_s = match (cell_s.is_undefined() || cell_s.is_null(), cell_s.as_f64()) {
        (true, _) => None,
        (false, Some(t)) => Some(t),
        (false, None) => return "map cell_s must be a number of seconds".to_owned(),
    };
    match MapSpec::from_names(text(&resolution).as_deref(), cell_s, text(&axes).as_deref()) {
        Ok(spec) => {
            shared.borrow_mut().map_start(spec);
            String::new()
        }
        Err(e) => e,
    }
}

/// A JS function without arguments that queues a command: its name and what it does.
type NamedCommand = (&'static str, fn(&mut Shared));

/// Attach `window.downhole` (with the test hooks when `test_hooks`).
pub fn install(shared: &SharedHandle, test_hooks: bool) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let api = js_sys::Object::new();
    let put = |key: &str, f: JsValue| js_sys::Reflect::set(&api, &key.into(), &f).map(|_| ());

    let sh = shared.clone();
    let status = Closure::<dyn Fn() -> String>::new(move || sh.borrow().status.to_json());
    put("status", status.into_js_value())?;

    let sh = shared.clone();
    let f = Closure::<dyn Fn(JsValue, JsValue) -> JsValue>::new(move |n, v| set(&sh, n, v));
    put("set", f.into_js_value())?;

    let mut commands: Vec<NamedCommand> =
        vec![("pause", Shared::pause), ("play", Shared::play), ("reset", Shared::reset)];
    if test_hooks {
        commands.push(("test_panic", Shared::test_panic));
    }
    for (key, command) in commands {
        let sh = shared.clone();
        let c = Closure::<dyn Fn()>::new(move || command(&mut sh.borrow_mut()));
        put(key, c.into_js_value())?;
    }

    let sh = shared.clone();
    let start = Closure::<dyn Fn(JsValue, JsValue, JsValue) -> String>::new(move |r, t, a| {
        map_start(&sh, r, t, a)
    });
    put("map_start", start.into_js_value())?;

    let sh = shared.clone();
    let status = Closure::<dyn Fn() -> String>::new(move || {
        map_status_json(sh.borrow().map_status.as_ref())
    });
    put("map_status", status.into_js_value())?;

    js_sys::Reflect::set(&window, &"downhole".into(), &api)?;
    Ok(())
}
