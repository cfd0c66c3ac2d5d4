//! Fuzz the scenario parser (TOML and JSON): `cargo +nightly fuzz run scenario_text`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| downhole_cli::fuzz_bodies::scenario_text(data));
