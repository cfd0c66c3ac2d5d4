//! The regime map's Web Worker (wasm32): posts [`downhole_map::READY`], then answers every
//! [`downhole_map::CellJob`] message with its [`downhole_map::CellReply`] text. See the library for
//! the protocol.

#[cfg(target_arch = "wasm32")]
fn main() {
    use downhole_map::{CellJob, CellReply, READY};
    use wasm_bindgen::JsCast;
    use wasm_bindgen::prelude::{Closure, JsValue};

    let scope: web_sys::DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    let reply_to = scope.clone();
    let on_message =
        Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |ev: web_sys::MessageEvent| {
            let job = ev
                .data()
                .dyn_into::<js_sys::Float64Array>()
                .map_err(|_| "map job is not a Float64Array".to_owned())
                .and_then(|numbers| CellJob::decode(&numbers.to_vec()));
            let reply = match job {
                Ok(job) => job.compute(),
                Err(e) => CellReply { generation: 0, cell: u32::MAX, outcome: Err(e) },
            }
            .encode();
            // Posting a string to the page cannot fail in a dedicated worker.
            let _ = reply_to.post_message(&JsValue::from_str(&reply));
        });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    on_message.forget();
    let _ = scope.post_message(&JsValue::from_str(READY));
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "downhole-map-worker is a Web Worker for the browser app; Trunk builds it for wasm32. \
         Natively, use `downhole sweep` for regime maps."
    );
    std::process::exit(2);
}
