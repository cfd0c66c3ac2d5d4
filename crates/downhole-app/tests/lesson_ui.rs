//! A lesson taken by keyboard alone, from the Lessons menu to the goal, and a snapshot of the
//! lesson panel. The invariant: the goal is met only when the simulation meets it, and every
//! step is reachable with Tab and Enter.

use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// 100 model steps a frame: 10 ms of simulated time.
const STEPS: u64 = 100;

fn harness(query: &str, wgpu: bool) -> Harness<'static, DownholeApp> {
    let query = query.to_owned();
    let b = Harness::builder().with_size([1280.0, 720.0]);
    let b = if wgpu { b.wgpu() } else { b };
    b.build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { query, fixed_steps_per_frame: Some(STEPS), ..Default::default() },
        )
    })
}

/// Press Tab until the widget labelled `label` has the keyboard focus, then Enter.
fn tab_to_and_press(h: &mut Harness<'static, DownholeApp>, label: &str) {
    for _ in 0..120 {
        if h.query_by_label(label).is_some_and(|n| n.is_focused()) {
            h.key_press(egui::Key::Enter);
            h.run_steps(2);
            return;
        }
        h.key_press(egui::Key::Tab);
        h.run_steps(1);
    }
    panic!("Tab never reached '{label}'");
}

/// Run until `done` or `seconds` of simulated time have passed.
fn run_until(
    h: &mut Harness<'static, DownholeApp>,
    seconds: f64,
    done: impl Fn(&DownholeApp) -> bool,
) {
    for _ in 0..(seconds / 0.01) as usize {
        if done(h.state()) {
            return;
        }
        h.run_steps(1);
    }
}

#[test]
fn the_hysteresis_lesson_by_keyboard_alone() {
    let mut h = harness("", false);
    h.run_steps(2);
    tab_to_and_press(&mut h, "Lessons");
    tab_to_and_press(&mut h, "Hysteresis: stick-slip that started from rest survives");
    assert_eq!(h.state().lesson().run().map(|l| l.lesson().id.as_str()), Some("hysteresis"));
    assert!(h.state().lab.time() < 0.1, "the lesson restarts the run from its starting state");
    tab_to_and_press(&mut h, "Yes: it can fall into stick-slip and stay there");
    assert_eq!(h.state().lesson().run().and_then(|l| l.prediction()), Some(1));
    // Step 1 is met only by the simulation: stick-slip above the critical speed.
    run_until(&mut h, 40.0, |a| a.lesson().run().is_some_and(|l| l.waiting()));
    assert!(h.state().lesson().run().is_some_and(|l| l.waiting()), "step 1 met");
    tab_to_and_press(&mut h, "Next step");
    tab_to_and_press(&mut h, "steady drilling");
    run_until(&mut h, 30.0, |a| a.lesson().run().is_some_and(|l| l.goal_met()));
    let lesson = h.state().lesson().run().expect("lesson");
    assert!(lesson.goal_met(), "goal met at step {}", lesson.step());
    assert!(h.state().lesson().progress().is_done("hysteresis"));
    assert!(h.query_by_label_contains("Goal met").is_some());
}

#[test]
fn a_lesson_link_opens_it_and_a_wrong_id_says_what_is_known() {
    let mut h = harness("?lesson=tumbling", false);
    h.run_steps(2);
    assert_eq!(h.state().lesson().run().map(|l| l.lesson().id.as_str()), Some("tumbling"));
    assert!(h.query_by_label_contains("First, predict:").is_some());
    let mut h = harness("?lesson=flying", false);
    h.run_steps(2);
    assert!(h.state().lesson().run().is_none());
    let notice = h.state().session().notices.join(" ");
    assert!(notice.contains("'flying'") && notice.contains("hysteresis"), "{notice}");
}

#[test]
fn snapshot_lesson_panel() {
    let mut h = harness("?lesson=bit_stick_slip", true);
    h.run_steps(2);
    h.get_by_label("More rotary speed, or less WOB").click();
    h.run_steps(1);
    run_until(&mut h, 20.0, |a| a.lesson().run().is_some_and(|l| l.waiting()));
    h.state_mut().lab.paused = true;
    h.run_steps(3);
    h.snapshot("lesson_panel");
}
