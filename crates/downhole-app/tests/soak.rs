//! Soak test: the app's simulation loop ([`Lab`]), headless, for one simulated hour at the
//! horizontal preset, stepped with the lab's own API in fixed frames of model steps (no wall
//! clock). Asserts that the trace buffers stop growing after the first minute and that the
//! metrics still classify the preset correctly at the end. Prints the figures.

use std::time::Instant;

use downhole_app::lab::Lab;
use downhole_model::preset;

/// Simulated duration (s).
const DURATION_S: f64 = 3600.0;
/// Simulated time per "frame" (s): the longest frame the app makes up for
/// ([`downhole_app::lab::MAX_FRAME_S`]); the metrics are refreshed once per frame, as in the
/// app.
const FRAME_S: f64 = downhole_app::lab::MAX_FRAME_S;

#[test]
fn one_simulated_hour_at_the_horizontal_preset_keeps_buffers_bounded() {
    let p = preset("horizontal").expect("the horizontal preset").params();
    let (mut lab, err) = Lab::new(p);
    assert!(err.is_none(), "{err:?}");
    let steps_per_frame = (FRAME_S / p.dt).round() as u64;
    let frames = (DURATION_S / FRAME_S).round() as u64;
    let start = Instant::now();
    let mut at_minute = None;
    let mut max_bytes = 0;
    let mut max_cap = 0;
    for f in 1..=frames {
        let a = lab.advance_steps(steps_per_frame);
        assert_eq!(a.steps, steps_per_frame);
        if f % 4 == 0 {
            // Once per simulated second: what the buffers hold.
            let (_, cap) = lab.trace_len_capacity();
            if lab.time() >= 60.0 {
                let m = *at_minute.get_or_insert((lab.buffer_bytes(), cap));
                max_bytes = max_bytes.max(lab.buffer_bytes());
                max_cap = max_cap.max(cap);
                assert!(lab.buffer_bytes() <= m.0, "buffers grew at t = {} s", lab.time());
            }
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let (len, cap) = lab.trace_len_capacity();
    let (bytes_min, cap_min) = at_minute.expect("past one minute");
    println!(
        "soak: {:.0} s simulated ({} model steps) in {wall:.1} s wall; trace buffer {} bytes \
         (capacity {cap_min}) at 1 min, {} bytes (capacity {cap}, {len} samples) at 60 min; \
         metrics window {} samples; lateral '{}', torsional '{}'",
        lab.time(),
        lab.sim().steps(),
        bytes_min,
        lab.buffer_bytes(),
        lab.window_capacity(),
        lab.lateral_state().as_str(),
        lab.torsional_state().as_str()
    );
    assert!((lab.time() - DURATION_S).abs() < 1e-6, "{}", lab.time());
    assert_eq!(lab.failure(), None);
    assert_eq!(lab.buffer_bytes(), bytes_min, "trace buffer bytes after the first minute");
    assert_eq!(max_bytes, bytes_min);
    assert_eq!(max_cap, cap_min);
    assert_eq!(len, 40_000, "40 s of trace at 1 ms");
    assert_eq!(lab.window_capacity(), 5_000);
    assert_eq!(lab.lateral_state().as_str(), "stick-slip");
    assert_eq!(lab.torsional_state().as_str(), "bit stick-slip");
    assert!(lab.latest().state.is_finite());
}
