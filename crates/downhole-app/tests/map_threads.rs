//! The desktop app's regime map on background threads: the same cells as the UI thread's
//! frame-budget path (and so as `downhole sweep`), a cancel that stops progress even though
//! the threads finish the cells they hold, and a restart that completes the map.

use std::time::Duration;

use downhole_app::map::MapPanel;
use downhole_app::map::model::{CellResult, MapSpec, Resolution};
use downhole_app::platform;
use downhole_model::Params;

/// A panel computing the coarse map of 4 s cells with `threads` threads (0: on the UI
/// thread), started around `live`.
fn started(threads: usize, live: &Params) -> MapPanel {
    let mut panel = MapPanel::new(threads, platform::start_cell_pool, platform::now_s);
    panel.spec = MapSpec { resolution: Resolution::Coarse, cell_s: 4.0, ..MapSpec::default() };
    panel.start(live);
    panel
}

/// Call `advance` like frames do (every 2 ms) until `done`. No time limit: the cells
/// always finish (the panel computes them itself once no thread is left), so a bug shows up
/// as a hang, never as a bound that a slow machine misses.
fn frames(panel: &mut MapPanel, live: &Params, done: impl Fn(&MapPanel) -> bool) {
    while !done(panel) {
        panel.advance(live);
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// Call `advance` for `n` frames (every 2 ms).
fn frame_count(panel: &mut MapPanel, live: &Params, n: usize) {
    for _ in 0..n {
        panel.advance(live);
        std::thread::sleep(Duration::from_millis(2));
    }
}

fn results(panel: &MapPanel) -> Vec<CellResult> {
    panel.map.as_ref().expect("map").cells().iter().map(|c| c.result.clone()).collect()
}

fn complete(p: &MapPanel) -> bool {
    p.map.as_ref().is_some_and(|m| m.is_complete())
}

#[test]
fn threads_compute_the_same_cells_as_the_ui_thread() {
    let live = Params::default();
    let mut threaded = started(2, &live);
    frames(&mut threaded, &live, complete);
    assert_eq!(threaded.workers(), 2);
    assert_eq!(threaded.map.as_ref().expect("map").compute_s(), 0.0, "nothing on the UI thread");

    let mut inline = started(0, &live);
    frames(&mut inline, &live, complete);
    assert_eq!(inline.workers(), 0);
    assert_eq!(results(&threaded), results(&inline));
    assert!(results(&inline).iter().all(|r| matches!(r, CellResult::Done { .. })));
}

/// A cancel stops progress: results reach the map only inside `advance`, so a map cancelled
/// right after its first frame (which queued every cell and could not yet have received a
/// result) has no cell done, and keeps none done over the next 500 frames while the threads
/// finish the cells they hold (their late results are of the old generation and dropped).
/// Start then resumes it and finishes it with the threads. Counted in frames and cells, not
/// in wall time, so a slow or loaded machine gives the same outcome.
#[test]
fn cancel_stops_progress_and_start_finishes_the_map() {
    let live = Params::default();
    let mut panel = started(2, &live);
    frame_count(&mut panel, &live, 1);
    assert_eq!(panel.workers(), 2);
    panel.cancel();
    assert!(!panel.is_running());
    assert_eq!(panel.map.as_ref().expect("map").cells_done(), 0, "no result before a pump");
    frame_count(&mut panel, &live, 500);
    assert_eq!(panel.map.as_ref().expect("map").cells_done(), 0, "no progress after Cancel");
    panel.start(&live);
    assert!(panel.is_running());
    frames(&mut panel, &live, complete);
    assert_eq!(panel.map.as_ref().expect("map").compute_s(), 0.0, "all of it by the threads");
}
