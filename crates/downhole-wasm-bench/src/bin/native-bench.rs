//! Native side of the wasm comparison: prints one JSON line with the trajectory hash of a 2 s
//! default run and the RK4 steps per second of `run_default_steps` (best of 5 runs).
//!
//! `cargo run --release -p downhole-wasm-bench --bin native-bench -- [STEPS]`

use downhole_wasm_bench::{run_default_steps, trajectory_hash};
use std::time::Instant;

fn main() {
    let steps: u32 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(300_000);
    let hash = trajectory_hash(90.0, 60.0, 100.0, 2.0);
    let mut best = f64::INFINITY;
    let mut check = 0.0;
    for _ in 0..5 {
        let t0 = Instant::now();
        check = run_default_steps(steps);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    println!(
        "{{\"hash\":\"{hash}\",\"steps\":{steps},\"seconds\":{best},\"steps_per_second\":{},\"phi_dot\":{check}}}",
        f64::from(steps) / best
    );
}
