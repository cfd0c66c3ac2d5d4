//! The embedding bridge: a course page on another origin drives the app in its `<iframe>`
//! with `postMessage`, through the same calls as `window.downhole` ([`js_api::dispatch`], so
//! every call added there works here with no second list).
//!
//! Installed only when the page's query names the allowed origins (`?embed=ORIGIN[,ORIGIN]`,
//! read by [`crate::state::url::embed_origins`]). Messages:
//! - request `{ "call": "set", "args": ["rpm", 80], "id": 7 }` (`args` and `id` optional);
//! - reply, to the sender's window and origin only,
//!   `{ "downhole": "reply", "id": 7, "call": "set", "result": null }`, or with `"error"`
//!   instead of `"result"` when the call is not one of the API's (the error lists them);
//! - once the app runs, `{ "downhole": "ready", "calls": [...] }` to the parent page when its
//!   origin is allowed.
//!
//! A message from an origin not on the list is ignored and logged (`console.warn`).

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::platform::web::js_api;
use crate::state::shared::SharedHandle;

/// A JS object from `(key, value)` pairs.
fn object(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = js_sys::Object::new();
    for (k, v) in pairs {
        let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), v);
    }
    o.into()
}

/// The names of the calls this page offers, as a JS array.
fn call_names(test_hooks: bool) -> JsValue {
    js_api::calls(test_hooks).map(|(n, _)| JsValue::from_str(n)).collect::<js_sys::Array>().into()
}

/// Answer one request `data` (already known to come from an allowed origin).
fn reply(shared: &SharedHandle, test_hooks: bool, data: &JsValue) -> JsValue {
    let get = |k: &str| js_sys::Reflect::get(data, &JsValue::from_str(k)).unwrap_or_default();
    let (id, call) = (get("id"), get("call"));
    let args_js = get("args");
    let mut args: [JsValue; 3] = [JsValue::UNDEFINED, JsValue::UNDEFINED, JsValue::UNDEFINED];
    if let Some(list) = args_js.dyn_ref::<js_sys::Array>() {
        for (slot, v) in args.iter_mut().zip(list.iter()) {
            *slot = v;
        }
    }
    let out =
        object(&[("downhole", JsValue::from_str("reply")), ("id", id), ("call", call.clone())]);
    let name = call.as_string().unwrap_or_default();
    let (key, value) = match js_api::dispatch(shared, test_hooks, &name, &args) {
        Some(result) => ("result", result),
        None => {
            let known: Vec<&str> = js_api::calls(test_hooks).map(|(n, _)| *n).collect();
            let e = format!(
                "downhole: '{}' is not a call of the API (calls: {})",
                crate::state::url::clip(&name),
                known.join(", ")
            );
            ("error", JsValue::from_str(&e))
        }
    };
    let _ = js_sys::Reflect::set(&out, &JsValue::from_str(key), &value);
    out
}

/// The parent page's origin, when the browser tells it (`location.ancestorOrigins`, else the
/// referrer's origin).
fn parent_origin(window: &web_sys::Window) -> Option<String> {
    // `ancestorOrigins` is not in every browser (nor in web-sys's stable API): read it as a
    // plain property.
    let ancestors = js_sys::Reflect::get(&window.location(), &"ancestorOrigins".into()).ok();
    if let Some(o) = ancestors
        .filter(JsValue::is_object)
        .and_then(|a| js_sys::Reflect::get(&a, &"0".into()).ok())
        .and_then(|o| o.as_string())
    {
        return Some(o);
    }
    let referrer = window.document()?.referrer();
    web_sys::Url::new(&referrer).ok().map(|u| u.origin())
}

/// Listen for requests from `allowed` origins; tell the parent page the app is ready.
pub fn install(
    shared: &SharedHandle,
    test_hooks: bool,
    allowed: Vec<String>,
) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let sh = shared.clone();
    let list = allowed.join(", ");
    let allowed_here = allowed.clone();
    let on_message =
        Closure::<dyn Fn(web_sys::MessageEvent)>::new(move |ev: web_sys::MessageEvent| {
            let origin = ev.origin();
            let data = ev.data();
            if !allowed_here.contains(&origin) {
                web_sys::console::warn_1(&JsValue::from_str(&format!(
                    "downhole: ignored a message from {origin}: not an origin in ?embed= ({list})"
                )));
                return;
            }
            // Not a request (no `call`): some other script's message; ignore it quietly.
            let has_call = js_sys::Reflect::has(&data, &JsValue::from_str("call")).unwrap_or(false);
            if !data.is_object() || !has_call {
                return;
            }
            let answer = reply(&sh, test_hooks, &data);
            // A cross-origin WindowProxy fails `instanceof Window` in this realm, so it is
            // not checked: it has `postMessage`, which is all that is called.
            if let Some(source) = ev.source() {
                let source: web_sys::Window = source.unchecked_into();
                if let Err(e) = source.post_message(&answer, &origin) {
                    log::warn!("downhole: could not reply to {origin}: {e:?}");
                }
            }
        });
    window.add_event_listener_with_callback("message", on_message.as_ref().unchecked_ref())?;
    on_message.forget();

    if let Some(parent_origin) = parent_origin(&window).filter(|o| allowed.contains(o))
        && let Ok(Some(parent)) = window.parent()
    {
        let ready =
            object(&[("downhole", JsValue::from_str("ready")), ("calls", call_names(test_hooks))]);
        parent.post_message(&ready, &parent_origin)?;
    }
    Ok(())
}
