//! One benchmark and one trajectory hash of the Downhole model, compiled both natively
//! (`src/bin/native-bench.rs`) and to WebAssembly (exported with wasm-bindgen for Node), so a
//! test can check that both give the same bits and report the wasm/native speed ratio
//! (`tests/wasm/`).

use downhole_model::{Params, Simulation};

/// FNV-1a over the bits of every state component, sampled every 10 steps of a run of
/// `seconds` at the given operating point from the default initial state. Returns 0 for
/// invalid parameters (or a failed step, which RK4 never has).
pub fn trajectory_hash(alpha_deg: f64, rpm: f64, wob_kn: f64, seconds: f64) -> u64 {
    let p = Params { alpha_deg, rpm, wob_kn, ..Params::default() };
    let Ok(mut sim) = Simulation::new(p) else { return 0 };
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let samples = (seconds / p.dt / 10.0).round() as u64;
    for _ in 0..samples {
        if sim.step_n(10).is_err() {
            return 0;
        }
        for v in sim.state().to_array() {
            for b in v.to_bits().to_le_bytes() {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

/// Integrate `steps` RK4 steps of the default scenario from rest; returns the final bit
/// speed (so the work cannot be optimised away). Time it from outside.
pub fn run_default_steps(steps: u32) -> f64 {
    match Simulation::new(Params::default()) {
        Ok(mut sim) => match sim.step_n(u64::from(steps)) {
            Ok(()) => sim.state().phi_dot,
            Err(_) => f64::NAN,
        },
        Err(_) => f64::NAN,
    }
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use wasm_bindgen::prelude::wasm_bindgen;

    /// [`super::trajectory_hash`] as a decimal string (a JS number cannot hold 64 bits).
    #[wasm_bindgen]
    pub fn trajectory_hash(alpha_deg: f64, rpm: f64, wob_kn: f64, seconds: f64) -> String {
        super::trajectory_hash(alpha_deg, rpm, wob_kn, seconds).to_string()
    }

    /// [`super::run_default_steps`].
    #[wasm_bindgen]
    pub fn run_default_steps(steps: u32) -> f64 {
        super::run_default_steps(steps)
    }
}
