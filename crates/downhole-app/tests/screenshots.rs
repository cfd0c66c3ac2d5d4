//! The screenshots looked at for docs/MODEL-NOTES.md "The states on screen": one per state,
//! the two maps with the critical-speed line, and the stiff and soft drives. Not a test that
//! can fail (nothing is compared): run it by hand to regenerate the pictures in
//! `docs/screenshots/`, then look at every one.
//!
//! `cargo test --release -p downhole-app --test screenshots -- --ignored --nocapture`
//! (`SHOT=stick_slip` before it: that picture only)

use downhole_app::map::model::{MapAxes, MapSpec, RegimeMap, Resolution};
use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;

fn out(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/screenshots");
    std::fs::create_dir_all(&dir).expect("screenshot folder");
    dir.join(format!("{name}.png"))
}

fn harness(query: &str, steps_per_frame: u64) -> Harness<'static, DownholeApp> {
    let query = query.to_owned();
    Harness::builder().with_size([1280.0, 720.0]).wgpu().build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query,
                fixed_steps_per_frame: Some(steps_per_frame),
                ..Default::default()
            },
        )
    })
}

/// Run `query` for `seconds` of simulated time (10 ms a frame), then save the screen.
fn state(name: &str, query: &str, seconds: f64, setup: impl FnOnce(&mut DownholeApp)) {
    // `SHOT=name` regenerates that picture only.
    if std::env::var("SHOT").is_ok_and(|only| only != name) {
        return;
    }
    let dt = downhole_app::state::url::parse_query(query).params.dt;
    let steps = (0.01 / dt).round() as u64;
    let mut h = harness(query, steps);
    setup(h.state_mut());
    h.run_steps((seconds / 0.01).round() as usize);
    h.state_mut().lab.paused = true;
    h.run_steps(3);
    let s = h.state();
    println!(
        "{name}: t = {:.1} s, {} / {}",
        s.lab.time(),
        s.lab.lateral_state().as_str(),
        s.lab.torsional_state().as_str()
    );
    h.render().expect("render").save(out(name)).expect("save");
}

#[test]
#[ignore = "regenerates docs/screenshots; run by hand and look at the pictures"]
fn every_state_on_screen() {
    let none = |_: &mut DownholeApp| {};
    state("at_rest", "?rpm=0", 6.0, none);
    state("at_rest_stuck_bit", "?rpm=10", 25.0, none);
    state("pure_rotation", "?preset=vertical", 20.0, none);
    state("forward_whirl_unbalance", "?alpha_deg=0&rpm=105", 40.0, none);
    state("forward_whirl_swirl", "?preset=swirl_whirl", 15.0, none);
    state("backward_whirl", "?preset=backward_whirl", 10.0, none);
    state("tumbling", "?preset=build30", 20.0, none);
    state("stick_slip", "?preset=horizontal", 20.0, none);
    state("sliding", "?preset=smooth", 20.0, none);
    // The oscillation decays: at 20 s the last 5 s read smooth, at 12 s SSI about 0.5.
    state("torsional_oscillation", "?alpha_deg=0&rpm=120", 12.0, none);
    state("drive_stiff", "?preset=horizontal", 40.0, none);
    state("drive_soft_torque", "?preset=soft_torque", 40.0, none);
    state("start_steady_drilling", "?preset=horizontal", 40.0, |app| {
        app.lab.set_start(downhole_model::Start::SteadyDrilling).expect("steady drilling");
    });
}

/// Compute a map on the UI thread and save the screen with its window open.
fn map(name: &str, query: &str, axes: MapAxes) {
    let mut h = harness(query, 0);
    h.state_mut().map.open = true;
    h.state_mut().map.spec =
        MapSpec { axes, resolution: Resolution::Standard, cell_s: 20.0, settle: true };
    h.run_steps(2);
    let live = *h.state().lab.params();
    h.state_mut().map.start(&live);
    let mut frames = 0;
    while h.state().map.map.as_ref().is_some_and(RegimeMap::is_running) && frames < 200_000 {
        h.run_steps(1);
        frames += 1;
    }
    h.run_steps(3);
    println!("{name}: {frames} frames");
    h.render().expect("render").save(out(name)).expect("save");
}

#[test]
#[ignore = "regenerates docs/screenshots; run by hand and look at the pictures"]
fn the_maps_with_the_critical_speed_line() {
    map("map_wob_rpm_horizontal", "?preset=horizontal", MapAxes::WobRpm);
    map("map_stick_slip_vs_whirl", "", MapAxes::StickSlipWhirl);
}
