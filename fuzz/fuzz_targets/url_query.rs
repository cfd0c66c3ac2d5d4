//! Fuzz the app's URL query parser: `cargo +nightly fuzz run url_query`. The body and its
//! invariants are `downhole_settings::fuzz_bodies::url_query`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| downhole_settings::fuzz_bodies::url_query(data));
