//! A monotonic wall clock in seconds that works natively and in the browser
//! (`std::time::Instant` is not available on `wasm32-unknown-unknown`).

/// Seconds since an arbitrary start.
#[cfg(not(target_arch = "wasm32"))]
pub fn now_s() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// Seconds since an arbitrary start.
#[cfg(target_arch = "wasm32")]
pub fn now_s() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map(|p| p.now() * 1e-3).unwrap_or(0.0)
}
