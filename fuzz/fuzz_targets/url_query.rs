//! Fuzz the app's URL query parser: `cargo +nightly fuzz run url_query`. The body and its
//! invariants are `downhole_app::state::fuzz_bodies::url_query`; the app's plain-data state
//! files are compiled here on their own (no egui), with the same module paths.
#![no_main]

#[allow(dead_code)]
#[path = "../../crates/downhole-app/src/units.rs"]
pub mod units;
#[allow(dead_code)]
#[path = "../../crates/downhole-app/src/state/fuzz_bodies.rs"]
pub mod fuzz_bodies;
#[allow(dead_code)]
#[path = "../../crates/downhole-app/src/state/saved.rs"]
pub mod saved;
#[allow(dead_code)]
#[path = "../../crates/downhole-app/src/state/url.rs"]
pub mod url;
/// The app's module paths (`crate::state::url`, ...), as those files name them.
mod state {
    pub use super::{fuzz_bodies, saved, url};
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| state::fuzz_bodies::url_query(data));
