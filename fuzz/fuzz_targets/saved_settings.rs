//! Fuzz the app's saved-settings reader (the localStorage JSON):
//! `cargo +nightly fuzz run saved_settings`. The body and its invariants are
//! `downhole_settings::fuzz_bodies::saved_settings`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| downhole_settings::fuzz_bodies::saved_settings(data));
