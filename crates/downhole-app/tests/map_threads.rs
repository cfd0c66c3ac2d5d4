//! The desktop app's regime map on background threads: the same cells as the UI thread's
//! frame-budget path (and so as `downhole sweep`), a cancel that stops progress even though
//! the threads finish the cells they hold, and a restart that completes the map.

use std::time::{Duration, Instant};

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

/// Call `advance` like frames do (every 2 ms) until `done` or 120 s.
fn frames(panel: &mut MapPanel, live: &Params, done: impl Fn(&MapPanel) -> bool) {
    frames_for(panel, live, done, Duration::from_secs(120));
}

fn frames_for(
    panel: &mut MapPanel,
    live: &Params,
    done: impl Fn(&MapPanel) -> bool,
    limit: Duration,
) {
    let t0 = Instant::now();
    while !done(panel) && t0.elapsed() < limit {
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
    assert!(complete(&threaded), "the threaded map finished");
    assert_eq!(threaded.workers(), 2);
    assert_eq!(threaded.map.as_ref().expect("map").compute_s(), 0.0, "nothing on the UI thread");

    let mut inline = started(0, &live);
    frames(&mut inline, &live, complete);
    assert_eq!(inline.workers(), 0);
    assert_eq!(results(&threaded), results(&inline));
    assert!(results(&inline).iter().all(|r| matches!(r, CellResult::Done { .. })));
}

#[test]
fn cancel_stops_progress_and_start_finishes_the_map() {
    let live = Params::default();
    let mut panel = started(2, &live);
    frames(&mut panel, &live, |p| p.map.as_ref().is_some_and(|m| m.cells_done() >= 10));
    panel.cancel();
    let done = panel.map.as_ref().expect("map").cells_done();
    assert!((10..90).contains(&done), "{done}");
    // The threads finish the cells they hold; their results are of the old generation.
    frames_for(&mut panel, &live, |_| false, Duration::from_secs(1));
    assert_eq!(panel.map.as_ref().expect("map").cells_done(), done, "no progress after Cancel");
    panel.start(&live);
    frames(&mut panel, &live, complete);
    assert!(complete(&panel));
}
