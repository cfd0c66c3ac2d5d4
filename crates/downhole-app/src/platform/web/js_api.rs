//! The whole JS API, `window.downhole`, attached once the app has started, and the one table
//! ([`CALLS`]) that both `window.downhole` and the embedding bridge dispatch through. Every
//! call reads the shared status or queues a command ([`crate::state::shared`]); the app
//! applies the commands at the start of its next frame.
//!
//! Status calls return JSON strings; command calls return `null` when queued, else the error
//! text (which names the value and what is allowed). `map_start` returns `""` when queued.
//!
//! Each call, its arguments and the keys of the JSON it returns are documented once, in
//! `docs/EMBEDDING.md` (a test checks that page against [`CALLS`] and the status types).
//!
//! Test hook, installed only when the page is opened with `?test_hooks=1` (the key is taken
//! out of the query before the app reads it):
//! - `test_panic()`: the app panics inside its next frame, to test the panic page.
//! - `test_advance(s)`: integrate `s` simulated seconds (at most 60) at once in the next
//!   frame, never past the lab's stop (a quiz's decision, step or verdict).

use wasm_bindgen::prelude::*;

use downhole_map::MapSpec;

use crate::state::shared::{Shared, SharedHandle};
use crate::state::status::map_status_json;

/// The arguments of one call (JS passes `undefined` for the ones not given).
type Args = [JsValue; 3];

/// One JS call: its name and what it does with the shared state and its arguments.
pub type Call = (&'static str, fn(&SharedHandle, &Args) -> JsValue);

/// Every call of the JS API, by name, in the order the README lists them.
pub const CALLS: &[Call] = &[
    ("status", |sh, _| JsValue::from_str(&sh.borrow().status.to_json())),
    ("set", |sh, a| set(sh, &a[0], &a[1])),
    ("pause", |sh, _| queued(sh, |s| s.pause())),
    ("play", |sh, _| queued(sh, |s| s.play())),
    ("reset", |sh, _| queued(sh, |s| s.reset())),
    ("speed", |sh, a| match a[0].as_f64() {
        Some(x) => outcome(sh.borrow_mut().speed(x)),
        None => JsValue::from_str("speed(x): x must be a number"),
    }),
    ("map_start", |sh, a| JsValue::from_str(&map_start(sh, &a[0], &a[1], &a[2]))),
    ("map_status", |sh, _| JsValue::from_str(&map_status_json(sh.borrow().map_status.as_ref()))),
    ("lessons", |sh, _| JsValue::from_str(&sh.borrow().lesson.catalogue_json)),
    ("lesson_start", |sh, a| match a[0].as_string() {
        Some(id) => outcome(sh.borrow_mut().lesson_start(&id)),
        None => JsValue::from_str("lesson_start(id): id must be a string"),
    }),
    ("lesson_status", |sh, _| JsValue::from_str(&sh.borrow().lesson.lesson_json)),
    ("lesson_answer", |sh, a| match a[0].as_f64() {
        Some(choice) => outcome(sh.borrow_mut().lesson_answer(choice)),
        None => JsValue::from_str("lesson_answer(choice): choice must be a number"),
    }),
    ("lesson_next", |sh, _| outcome(sh.borrow_mut().lesson_next())),
    ("view", |sh, a| match a[0].as_string() {
        Some(name) => outcome(sh.borrow_mut().view(&name)),
        None => JsValue::from_str("view(name): name must be a string"),
    }),
    ("reveal", |sh, a| match a[0].as_bool() {
        Some(on) => queued(sh, |s| s.reveal(on)),
        None => JsValue::from_str("reveal(on): on must be true or false"),
    }),
    ("quiz_start", |sh, a| match seed(&a[0]) {
        Ok(seed) => queued(sh, |s| s.quiz_start(seed)),
        Err(e) => JsValue::from_str(&e),
    }),
    ("quiz_status", |sh, _| JsValue::from_str(&sh.borrow().quiz.quiz_json)),
    ("quiz_answer", |sh, a| match (a[0].as_string(), a[1].as_string()) {
        (Some(state), Some(action)) => outcome(sh.borrow_mut().quiz_answer(&state, &action)),
        _ => JsValue::from_str("quiz_answer(state, action): both must be strings"),
    }),
    ("quiz_next", |sh, _| outcome(sh.borrow_mut().quiz_next())),
];

/// The calls added with `?test_hooks=1`.
const TEST_CALLS: &[Call] = &[
    ("test_panic", |sh, _| queued(sh, |s| s.test_panic())),
    ("test_advance", |sh, a| match a[0].as_f64() {
        Some(s) => outcome(sh.borrow_mut().test_advance(s)),
        None => JsValue::from_str("test_advance(seconds): seconds must be a number"),
    }),
];

/// Queue a command that cannot fail; `null`.
fn queued(shared: &SharedHandle, command: impl FnOnce(&mut Shared)) -> JsValue {
    command(&mut shared.borrow_mut());
    JsValue::NULL
}

/// `null` when queued, else the error text.
fn outcome(r: Result<(), String>) -> JsValue {
    match r {
        Ok(()) => JsValue::NULL,
        Err(e) => JsValue::from_str(&e),
    }
}

/// A quiz seed: a whole number from 0 to 2^53 (what a JS number holds exactly).
fn seed(v: &JsValue) -> Result<u64, String> {
    const MAX: f64 = 9_007_199_254_740_992.0;
    match v.as_f64() {
        Some(s) if s.is_finite() && s >= 0.0 && s.fract() == 0.0 && s <= MAX => Ok(s as u64),
        Some(s) => Err(format!("quiz_start: seed {s} is not a whole number from 0 to 2^53")),
        None => Err("quiz_start(seed): seed must be a number".to_owned()),
    }
}

/// `set(name, value)`: numbers as they are, text through the model's one parsing path;
/// `null` when queued, else the error text.
fn set(shared: &SharedHandle, name: &JsValue, value: &JsValue) -> JsValue {
    let Some(name) = name.as_string() else {
        return JsValue::from_str("set(name, value): name must be a string");
    };
    let v = match (value.as_f64(), value.as_string()) {
        (Some(v), _) => v,
        // A parameter or a key of the well, through its spec's one parsing path.
        (None, Some(text)) => {
            let parsed = match (downhole_model::spec(&name), downhole_model::well_spec(&name)) {
                (Some(s), _) => s.parse(&text),
                (None, Some(w)) => w.parse(&text),
                (None, None) => Err(downhole_model::ParamError::Unknown {
                    name: downhole_model::NameBuf::new(&name),
                }),
            };
            match parsed {
                Ok(v) => v,
                Err(e) => return JsValue::from_str(&e.to_string()),
            }
        }
        (None, None) => {
            return JsValue::from_str(&format!("set('{name}', value): value must be a number"));
        }
    };
    outcome(shared.borrow_mut().set(&name, v))
}

/// `map_start(resolution?, cell_s?, axes?)`: returns "" when queued, else the error.
fn map_start(
    shared: &SharedHandle,
    resolution: &JsValue,
    cell_s: &JsValue,
    axes: &JsValue,
) -> String {
    let text = |v: &JsValue| v.as_string();
    let cell_s = match (cell_s.is_undefined() || cell_s.is_null(), cell_s.as_f64()) {
        (true, _) => None,
        (false, Some(t)) => Some(t),
        (false, None) => return "map cell_s must be a number of seconds".to_owned(),
    };
    match MapSpec::from_names(text(resolution).as_deref(), cell_s, text(axes).as_deref()) {
        Ok(spec) => {
            shared.borrow_mut().map_start(spec);
            String::new()
        }
        Err(e) => e,
    }
}

/// The calls this page offers: [`CALLS`], and [`TEST_CALLS`] with `test_hooks`.
pub fn calls(test_hooks: bool) -> impl Iterator<Item = &'static Call> {
    CALLS.iter().chain(TEST_CALLS.iter().filter(move |_| test_hooks))
}

/// Run the call `name` with `args`; `None` when no call has that name.
pub fn dispatch(
    shared: &SharedHandle,
    test_hooks: bool,
    name: &str,
    args: &Args,
) -> Option<JsValue> {
    calls(test_hooks).find(|(n, _)| *n == name).map(|(_, f)| f(shared, args))
}

/// Attach `window.downhole` (with the test hooks when `test_hooks`).
pub fn install(shared: &SharedHandle, test_hooks: bool) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let api = js_sys::Object::new();
    for &(name, f) in calls(test_hooks) {
        let sh = shared.clone();
        let js = Closure::<dyn Fn(JsValue, JsValue, JsValue) -> JsValue>::new(move |a, b, c| {
            f(&sh, &[a, b, c])
        });
        js_sys::Reflect::set(&api, &name.into(), &js.into_js_value())?;
    }
    js_sys::Reflect::set(&window, &"downhole".into(), &api)?;
    Ok(())
}
