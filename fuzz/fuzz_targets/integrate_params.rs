//! Fuzz the integrator over random valid parameter sets: `cargo +nightly fuzz run integrate_params`.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| downhole_cli::fuzz_bodies::integrate_params(data));
