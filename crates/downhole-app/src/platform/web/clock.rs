//! The web app's wall clock: `performance.now()` in seconds (`std::time::Instant` is not
//! available on `wasm32-unknown-unknown`).

/// Seconds since an arbitrary start.
pub fn now_s() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map(|p| p.now() * 1e-3).unwrap_or(0.0)
}
