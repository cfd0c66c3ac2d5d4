//! UI test of the regime map window with egui_kittest: open it from the top bar, compute a
//! tiny map (coarse grid of 4 s cells, here narrowed to a few cells) by stepping frames,
//! click a cell and check that the live simulation took that cell's parameters. Writes a
//! picture of the window to `$CARGO_TARGET_TMPDIR/map_window.png` for a look (not compared).

use downhole_app::map::MapPanel;
use downhole_app::map::model::{MapSpec, RegimeMap, Resolution};
use downhole_app::platform;
use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn app() -> Harness<'static, DownholeApp> {
    Harness::builder().with_size([1280.0, 800.0]).build_eframe(|cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { fixed_steps_per_frame: Some(20), ..Default::default() },
        )
    })
}

fn click_at(h: &Harness<'static, DownholeApp>, p: egui::Pos2) {
    h.event(egui::Event::PointerMoved(p));
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
}

#[test]
fn map_computes_progressively_and_a_click_loads_the_cell() {
    let mut h = app();
    h.run_steps(2);
    assert!(h.query_by_label("Regime map").is_none(), "closed at start");
    h.get_by_label("Map").click();
    h.run_steps(2);
    h.get_by_label_contains("Press Start");
    // A coarse map of 4 s cells (10 × 9 cells) keeps the test short.
    h.state_mut().map.spec =
        MapSpec { resolution: Resolution::Coarse, cell_s: 4.0, ..MapSpec::default() };
    h.get_by_label("Start").click();
    h.run_steps(1);
    let mut frames = 0;
    let mut partial_seen = false;
    while h.state().map.map.as_ref().is_some_and(RegimeMap::is_running) && frames < 5000 {
        h.run_steps(1);
        let m = h.state().map.map.as_ref().map(|m| (m.cells_done(), m.cells().len()));
        if let Some((done, all)) = m {
            partial_seen |= done > 0 && done < all;
        }
        frames += 1;
    }
    let map = h.state().map.map.as_ref().expect("a map").clone();
    assert!(map.is_complete(), "finished within {frames} frames");
    assert!(partial_seen, "cells appear progressively, over several frames");
    assert_eq!(map.cells().len(), 10 * 9);
    h.run_steps(2);
    h.get_by_label_contains("90 / 90 cells");

    // Click cell (i, j) = (3, 6): alpha 30°, rpm 120 (the live default is 90°, 60 rpm).
    let grid = h.state().map.grid_rect.expect("grid drawn");
    let (nx, ny) = (10.0, 9.0);
    let cw = grid.width() / nx;
    let ch = grid.height() / ny;
    let p = egui::pos2(grid.left() + 3.5 * cw, grid.bottom() - 6.5 * ch);
    let before = *h.state().lab.params();
    assert_eq!((before.alpha_deg, before.rpm), (90.0, 60.0));
    h.ctx.all_styles_mut(|s| {
        s.interaction.tooltip_delay = 0.0;
        s.interaction.show_tooltips_only_when_still = false;
    });
    h.hover_at(p);
    h.run_steps(3);
    h.get_by_label_contains("alpha_deg = 30 deg");
    // The tooltip says whether the cell stopped early, as the cell's result has it.
    let cell = map.cells().iter().find(|c| (c.x, c.y) == (30.0, 120.0)).expect("cell");
    let stopped = match &cell.result {
        downhole_app::map::CellResult::Done { settled_s, .. } => settled_s.is_some(),
        other => panic!("cell not done: {other:?}"),
    };
    h.get_by_label_contains(if stopped {
        "its state had settled"
    } else {
        "ran the full cell time"
    });
    let img = h.render().expect("render");
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("map_tooltip.png");
    img.save(&path).expect("save");
    click_at(&h, p);
    h.run_steps(2);
    let after = *h.state().lab.params();
    assert_eq!((after.alpha_deg, after.rpm), (30.0, 120.0), "the cell's parameters are live");
    assert_eq!(after.wob_kn, before.wob_kn, "the others unchanged");
    assert_eq!(h.state().map.loaded, Some(("alpha_deg", 30.0, "rpm", 120.0)));
    h.run_steps(3);
    let img = h.render().expect("render");
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("map_window.png");
    img.save(&path).expect("save");
    println!("map window picture: {}", path.display());
}

thread_local! {
    /// Calls of [`slice_clock`] on this thread.
    static CLOCK_CALLS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// A wall clock that moves 1/8192 s at every call (exact in binary) instead of with time.
/// The map on the UI thread reads the clock once at the start of a frame's work and once
/// after every slice, so its 12 ms budget is exactly 98 slices per frame
/// (1 + 98 calls of 1/8192 s is the first past 0.012 s), on any machine, however loaded.
fn slice_clock() -> f64 {
    CLOCK_CALLS.with(|c| {
        let n = c.get();
        c.set(n + 1);
        n as f64 / 8192.0
    })
}

fn clock_calls() -> u64 {
    CLOCK_CALLS.with(std::cell::Cell::get)
}

/// Cancel freezes the map (no progress over later frames); Start resumes it; changing the
/// axes restarts it from the first cell. With the slice-counting clock, every frame computes
/// the same 98 slices of 0.1 s, and a 4 s cell takes 40 of them, so a map restarted one frame
/// ago has at most (clock calls since) / 40 cells finished, far fewer than before the
/// restart.
#[test]
fn cancel_stops_the_map_and_changing_the_axes_restarts_it() {
    let mut h = app();
    h.state_mut().map = MapPanel::new(0, platform::start_cell_pool, slice_clock);
    h.get_by_label("Map").click();
    h.run_steps(2);
    h.state_mut().map.spec = MapSpec { cell_s: 4.0, ..MapSpec::default() };
    let calls = clock_calls();
    h.get_by_label("Start").click();
    h.run_steps(3);
    let slices = clock_calls() - calls;
    let cells = h.state().map.map.as_ref().expect("map").cells().len();
    // At most 3 frames of 98 slices: at most 7 cells of 40 slices, and at least one frame's
    // 2 cells (the click may start the map after that frame's computation).
    let done = h.state().map.map.as_ref().expect("map").cells_done();
    assert!(
        done >= 2 && done as u64 <= slices / 40 && done < cells,
        "{done} of {cells} cells after {slices} clock calls"
    );
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    let p = h.state().map.progress().expect("map");
    h.run_steps(5);
    assert_eq!(h.state().map.progress(), Some(p), "no progress after Cancel");
    h.get_by_label("Start").click();
    h.run_steps(5);
    assert!(h.state().map.progress().is_some_and(|q| q > p), "Start resumes");
    let before = h.state().map.map.as_ref().expect("map").cells_done();
    let calls = clock_calls();
    h.state_mut().map.spec.axes = downhole_app::map::model::MapAxes::WobRpm;
    h.run_steps(1);
    let slices = clock_calls() - calls;
    let m = h.state().map.map.as_ref().expect("map");
    assert_eq!(m.x_axis().name, "wob_kn", "new axes");
    assert!(m.is_running());
    assert!(
        (m.cells_done() as u64) <= slices / 40 && m.cells_done() < before,
        "restarted from the first cell: {} cells done after {slices} clock calls, {before} before",
        m.cells_done()
    );
}

#[test]
fn map_start_from_the_js_api_opens_the_window_and_publishes_the_map_status() {
    use downhole_app::state::status::map_status_json;
    let mut h = app();
    h.run_steps(2);
    let shared = h.state().shared();
    assert_eq!(map_status_json(shared.borrow().map_status.as_ref()), "{\"progress\":null}");
    let spec = MapSpec::from_names(Some("coarse"), Some(4.0), None).expect("valid names");
    shared.borrow_mut().map_start(spec);
    h.run_steps(2);
    assert!(h.state().map.open, "map_start opens the window");
    assert_eq!(h.state().map.spec, spec);
    let json = map_status_json(shared.borrow().map_status.as_ref());
    assert!(json.starts_with("{\"progress\":"), "{json}");
    assert!(json.contains("\"cells\":90,") && json.contains("\"running\":true,"), "{json}");
    assert!(json.contains("\"x\":\"alpha_deg\",\"y\":\"rpm\",\"columns\":10,"), "{json}");
    assert!(json.ends_with("\"]}") && json.contains("\"lateral\":[\""), "{json}");
}

#[test]
#[should_panic(expected = "test hook: window.downhole.test_panic() was called")]
fn the_test_panic_hook_panics_inside_the_next_frame() {
    let mut h = app();
    h.run_steps(1);
    h.state().shared().borrow_mut().test_panic();
    h.run_steps(1);
}
