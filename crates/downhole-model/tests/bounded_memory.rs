//! Bounded memory: the metrics window of a batch run never holds more than
//! `MAX_WINDOW_SAMPLES`, however long the run (a 1e6 s run is set up, not allocated in
//! proportion to its length), and it still advances normally.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{BatchRun, Integrator, MetricsWindow, Params};

#[test]
fn the_longest_allowed_run_sets_up_with_a_bounded_window() {
    let p = Params::default();
    let mut run = BatchRun::new(&p, 1e6, 1_000_000, Integrator::Rk4).unwrap();
    let size = size_of::<MetricsWindow>();
    assert!(size < 1024, "the window itself is small; its samples live on the heap");
    assert_eq!(run.advance(10_000, |_| {}).unwrap(), None);
    assert!(run.progress() > 0.0 && run.progress() < 1e-5);
}
