//! The desktop app's wall clock: seconds since the first call (`std::time::Instant`).

use std::sync::OnceLock;
use std::time::Instant;

/// Seconds since an arbitrary start.
pub fn now_s() -> f64 {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64()
}
