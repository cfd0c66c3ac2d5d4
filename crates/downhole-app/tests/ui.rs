//! UI tests of the Downhole app with egui_kittest: controls found by their labels drive the
//! simulation; snapshots (wgpu on lavapipe) of the whole screen after a fixed simulated time.

use downhole_app::units::Units;
use downhole_app::{AppOptions, DownholeApp};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};

/// Model steps per frame in test mode: 10 ms of simulated time at the default dt.
const STEPS: u64 = 100;

fn harness(query: &str) -> Harness<'static, DownholeApp> {
    Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query: query.to_owned(),
                fixed_steps_per_frame: Some(STEPS),
                ..Default::default()
            },
        )
    })
}

#[test]
fn the_three_sliders_exist_by_label_and_change_the_simulation() {
    let mut h = harness("");
    h.run_steps(2);
    for (label, name, value) in [
        ("Inclination", "alpha_deg", 45.0),
        ("WOB", "wob_kn", 180.0),
        ("Rotary speed", "rpm", 120.0),
    ] {
        h.get_by_role_and_label(Role::Slider, label).set_value_accesskit(value);
        h.run_steps(2);
        let p = *h.state().lab.params();
        assert_eq!(p.get(name).unwrap(), value, "slider {label} sets {name}");
    }
    // The change is live: the motion carries on (time is not reset).
    assert!(h.state().lab.time() > 0.05);
}

#[test]
fn pause_step_and_reset_behave() {
    let mut h = harness("");
    let t_start = h.state().lab.time();
    h.run_steps(5);
    let t_running = h.state().lab.time() - t_start;
    assert!((t_running - 5.0 * STEPS as f64 * 1e-4).abs() < 1e-9, "{t_running}");

    h.get_by_label("Pause").click();
    h.run_steps(3);
    let t_paused = h.state().lab.time();
    h.run_steps(5);
    assert!(h.state().lab.paused);
    assert_eq!(h.state().lab.time(), t_paused, "time stands still while paused");

    h.get_by_label("Step").click();
    h.run_steps(1);
    assert!((h.state().lab.time() - t_paused - 0.01).abs() < 1e-9, "Step advances 10 ms");

    h.get_by_label("Reset").click();
    h.run_steps(1);
    assert_eq!(h.state().lab.time(), 0.0);
    assert_eq!(h.state().lab.trace().len(), 1);

    h.get_by_label("Play").click();
    h.run_steps(3);
    assert!(h.state().lab.time() > 0.0);
    assert!(!h.state().lab.paused);
}

#[test]
fn keyboard_space_pauses_and_r_resets() {
    let mut h = harness("");
    h.run_steps(3);
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(h.state().lab.paused);
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(h.state().lab.time(), 0.0);
}

#[test]
fn the_help_window_lists_the_shortcuts_and_tab_walks_the_controls() {
    let mut h = harness("");
    h.run_steps(2);
    h.get_by_label("?").click();
    h.run_steps(2);
    assert!(h.state().ui_state().show_help);
    assert!(h.query_by_label_contains("Tab / Shift+Tab").is_some(), "shortcuts listed");
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(!h.state().ui_state().show_help, "Esc closes the help");
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    assert!(h.state().ui_state().show_help, "F1 opens it");
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    assert!(!h.state().ui_state().show_help);
    // Tab moves the keyboard focus from control to control.
    let mut seen = std::collections::HashSet::new();
    for _ in 0..16 {
        h.key_press(egui::Key::Tab);
        h.run_steps(1);
        if let Some(id) = h.ctx.memory(|m| m.focused()) {
            seen.insert(id);
        }
    }
    assert!(seen.len() >= 12, "Tab reached {} controls", seen.len());
}

#[test]
fn a_preset_loads_its_parameters() {
    let mut h = harness("");
    h.run_steps(1);
    h.get_by_role_and_label(Role::ComboBox, "Preset").click();
    h.run_steps(2);
    h.get_by_label("Vertical well").click();
    h.run_steps(2);
    let p = *h.state().lab.params();
    assert_eq!(p, downhole_model::preset("vertical").unwrap().params());
    assert_eq!(p.alpha_deg, 0.0);
    assert_eq!(h.state().session().preset, Some("vertical"));
}

#[test]
fn the_unit_switch_converts_the_display_not_the_physics() {
    let mut h = harness("");
    h.run_steps(20);
    let before = *h.state().lab.params();
    assert!(h.query_by_label_contains("hole 215.9 mm").is_some(), "SI geometry shown");
    assert!(h.query_all_by_label_contains(" kN·m").next().is_some(), "SI torque in the readout");
    h.get_by_label("Field").click();
    h.run_steps(2);
    assert_eq!(h.state().settings.units, Units::Field);
    assert_eq!(*h.state().lab.params(), before, "physics unchanged");
    // The geometry now reads in inches: the 8.5 in hole of the defaults.
    assert!(h.query_by_label_contains("hole 8.50 in").is_some(), "geometry shown in inches");
    assert!(h.query_by_label_contains("clearance 1.00 in").is_some());
    assert!(h.query_by_label_contains("hole 215.9 mm").is_none());
    // The metrics readout: forces in klbf, torques in kft·lbf, nothing left in SI.
    // (The traces' text alternative names klbf too: look for the readout's label.)
    assert!(
        h.query_all_by_label_contains(" klbf").any(|n| n.accesskit_node().role() != Role::Image),
        "force readout in klbf"
    );
    assert!(
        h.query_all_by_label_contains(" kft·lbf").next().is_some(),
        "torque readout in kft·lbf"
    );
    assert!(h.query_all_by_label_contains(" kN·m").next().is_none());
    // The plot axes follow (egui_plot paints its axis labels, so ask the views' labels).
    assert_eq!(downhole_app::views::torque_axis_label(Units::Field), "torque (kft·lbf)");
    let (x, y) = downhole_app::views::portrait_axis_labels(
        downhole_app::views::Projection::BetaSlip,
        Units::Field,
    );
    assert_eq!((x.as_str(), y.as_str()), ("β from low side (°)", "slip velocity (ft/s)"));
    h.get_by_label("SI").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("hole 8.50 in").is_none());
    assert!(h.query_by_label_contains("hole 215.9 mm").is_some());
    assert_eq!(*h.state().lab.params(), before);
}

#[test]
fn url_notices_are_shown_and_the_app_keeps_running() {
    let mut h = harness("?rpm=abc&alpha_deg=60");
    h.run_steps(3);
    assert_eq!(h.state().lab.params().alpha_deg, 60.0);
    assert_eq!(h.state().lab.params().rpm, 60.0);
    assert_eq!(h.state().session().notices.len(), 1);
    assert!(h.query_by_label_contains("'abc'").is_some(), "notice visible");
    assert!(h.state().lab.time() > 0.0);
    let status = h.state().shared().borrow().status.to_json();
    assert!(status.contains("\"notices\":[\"URL: parameter 'rpm' = 'abc'"), "{status}");
    h.get_by_label("Dismiss").click();
    h.run_steps(1);
    assert!(h.state().session().notices.is_empty());
}

/// The near_buckling preset (WOB at 97 % of the 15 m span's Euler load) shows the
/// near-buckling warning under the sliders; the default (20 % of the 12 m span's) does not.
#[test]
fn the_near_buckling_preset_shows_its_warning() {
    let mut h = harness("?preset=near_buckling");
    h.run_steps(2);
    assert!(h.state().lab.sim().model().derived.near_buckling);
    assert!(h.query_by_label_contains("Near buckling: the WOB is 97 %").is_some());
    let mut h = harness("");
    h.run_steps(2);
    assert!(h.query_by_label_contains("Near buckling").is_none());
}

#[test]
fn commands_from_the_js_api_are_applied() {
    let mut h = harness("");
    h.run_steps(2);
    let shared = h.state().shared();
    assert!(shared.borrow_mut().set("rpm", 150.0).is_ok());
    assert!(shared.borrow_mut().set("rpm", 1000.0).is_err());
    shared.borrow_mut().pause();
    h.run_steps(2);
    assert_eq!(h.state().lab.params().rpm, 150.0);
    assert!(h.state().lab.paused);
    let s = shared.borrow().status.to_json();
    assert!(s.contains("\"rpm\":150") && s.contains("\"paused\":true"), "{s}");
}

fn snapshot_after(query: &str, name: &str, seconds: f64) {
    snapshot_with(query, name, seconds, |_| {});
}

/// Like [`snapshot_after`], with a change to the app (theme, projector mode) made first.
fn snapshot_with(query: &str, name: &str, seconds: f64, setup: impl FnOnce(&mut DownholeApp)) {
    let mut h = Harness::builder().with_size([1280.0, 720.0]).wgpu().build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query: query.to_owned(),
                fixed_steps_per_frame: Some(STEPS),
                ..Default::default()
            },
        )
    });
    setup(h.state_mut());
    let frames = (seconds / (STEPS as f64 * 1e-4)).round() as usize;
    // Fixed steps per frame: the same simulated time on every machine.
    h.run_steps(frames);
    h.state_mut().lab.paused = true;
    h.run_steps(3);
    h.snapshot(name);
}

#[test]
fn snapshot_horizontal_preset() {
    snapshot_after("?preset=horizontal", "horizontal", 6.0);
}

/// The horizontal case once the fan has built, at 14.3 s, as the bit breaks free and the
/// collar is thrown 21° up the wall: the picture a crew checks against "looking downhole,
/// high side up": the spin arrow clockwise, the collar and the fan arc up the right wall.
#[test]
fn snapshot_horizontal_climb() {
    snapshot_after("?preset=horizontal", "horizontal_climb", 14.3);
}

#[test]
fn snapshot_vertical_preset() {
    snapshot_after("?preset=vertical", "vertical", 6.0);
}

#[test]
fn snapshot_projector_mode() {
    snapshot_with("?preset=horizontal", "projector", 6.0, |app| app.settings.projector = true);
}

#[test]
fn snapshot_light_theme() {
    snapshot_with("?preset=horizontal", "light", 6.0, |app| app.settings.dark = false);
}

#[test]
fn a_narrow_screen_reflows_into_one_column() {
    let mut h = Harness::builder().with_size([420.0, 900.0]).wgpu().build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                query: "?preset=build30".to_owned(),
                fixed_steps_per_frame: Some(STEPS),
                ..Default::default()
            },
        )
    });
    h.run_steps(100);
    h.state_mut().lab.paused = true;
    h.run_steps(3);
    // Every control is still there and works.
    h.get_by_role_and_label(Role::Slider, "Rotary speed").set_value_accesskit(90.0);
    h.run_steps(2);
    assert_eq!(h.state().lab.params().rpm, 90.0);
    assert!(h.query_by_label_contains("STATE:").is_some());
    h.snapshot("narrow");
}

#[test]
fn export_menu_writes_csv_and_png() {
    let dir = std::env::temp_dir().join(format!("downhole-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let d = dir.clone();
    let mut h = Harness::builder().with_size([1280.0, 720.0]).wgpu().build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions {
                fixed_steps_per_frame: Some(STEPS),
                export_dir: Some(d),
                ..Default::default()
            },
        )
    });
    h.run_steps(10);
    h.get_by_label("Export").click();
    h.run_steps(2);
    h.get_by_label("Trace as CSV").click();
    h.run_steps(2);
    let csv = std::fs::read_to_string(dir.join("downhole-trace.csv")).unwrap();
    assert!(csv.starts_with("t,x,y,phi,theta,vx,vy,phi_dot,theta_dot,xi,normal_force"));
    assert!(csv.lines().count() > 50);
    h.get_by_label("Export").click();
    h.run_steps(2);
    h.get_by_label("View as PNG").click();
    h.run_steps(5);
    let png = std::fs::read(dir.join("downhole-view.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

/// The native frame-time figures (reported, not asserted): physics and UI milliseconds per
/// frame at 1× speed and 60 frames/s (1/60 s of simulated time per frame), default scenario,
/// 1280×720, after 3 s of simulated time. UI = the app's `ui()` (layout and painting into
/// shapes) without tessellation and GPU rendering. Run with
/// `cargo test --release -p downhole-app --test ui frame_time -- --ignored --nocapture`.
#[test]
#[ignore = "a timing figure, not a test: run it by hand with --ignored --nocapture"]
fn frame_time_figures() {
    use std::time::Instant;
    let steps_per_frame = (1.0 / 60.0 / 1e-4_f64).round() as u64;
    let mut h = harness("");
    h.run_steps(300); // 3 s of simulated time at 100 steps a frame
    let frames = 300;
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut phys = Vec::with_capacity(frames);
    let mut ui = Vec::with_capacity(frames);
    h.state_mut().lab.paused = true;
    for _ in 0..frames {
        let t = Instant::now();
        let _ = h.state_mut().lab.advance_steps(steps_per_frame);
        phys.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        h.step();
        ui.push(t.elapsed().as_secs_f64() * 1e3);
    }
    println!(
        "{{\"native_frame_at_1x\":{{\"steps_per_frame\":{steps_per_frame},\"frames\":{frames},\
         \"physics_ms_median\":{:.3},\"ui_ms_median\":{:.3}}}}}",
        median(phys),
        median(ui)
    );
}

#[test]
fn the_drive_and_start_controls_cure_and_restart() {
    let mut h = harness("");
    h.run_steps(2);
    // Soft torque: the derived gains of the model, at the same WOB and speed.
    h.get_by_label("soft torque").click();
    h.run_steps(2);
    let p = *h.state().lab.params();
    let (kp, ki) = downhole_model::DriveTuning::SoftTorque.gains(&p);
    assert_eq!((p.kp, p.ki), (kp, ki));
    assert_eq!((p.wob_kn, p.rpm), (100.0, 60.0), "WOB and speed untouched");
    assert!(h.query_by_label_contains("steady drilling stable above 34 rpm").is_some());
    // Reset to steady drilling: t = 0 with the bit at the set speed and the pipe twisted.
    h.get_by_label("steady drilling").click();
    h.run_steps(1);
    let lab = &h.state().lab;
    assert_eq!(lab.start(), downhole_model::Start::SteadyDrilling);
    let first = lab.trace()[0].s;
    assert_eq!(first.t, 0.0);
    assert!((first.state.phi_dot - 60.0 * std::f64::consts::TAU / 60.0).abs() < 1e-9);
    assert!(first.state.theta - first.state.phi > 1.0, "the pipe starts twisted");
    // Back to the stiff drive.
    h.get_by_label("stiff").click();
    h.run_steps(2);
    assert_eq!(h.state().lab.params().kp, 5000.0);
}
