//! The driller's view and the crew quiz on screen. Invariants: the driller's view shows no
//! downhole truth (no state, no cross-section) until "Reveal downhole"; a quiz question keeps
//! it hidden until its verdict and cannot be revealed early; the verdict reveals it; the
//! small screens put the cross-section (lab) or the quiz (driller's view) first. Snapshots of
//! the driller's view, a quiz question and a verdict, a phone and a tablet.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_app::quiz::Stage;
use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// 100 model steps a frame: 10 ms of simulated time.
const STEPS: u64 = 100;

fn harness(query: &str, size: [f32; 2]) -> Harness<'static, DownholeApp> {
    let query = query.to_owned();
    Harness::builder().with_size(size).wgpu().build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { query, fixed_steps_per_frame: Some(STEPS), ..Default::default() },
        )
    })
}

/// Advance the simulation `steps` model steps at once (never past a stop time), then draw.
fn fast_forward(h: &mut Harness<'static, DownholeApp>, steps: u64) {
    h.state_mut().lab.advance_steps(steps);
    h.run_steps(3);
}

/// No downhole truth on screen.
fn downhole_hidden(h: &Harness<'static, DownholeApp>) -> bool {
    h.query_by_label_contains("DOWNHOLE:").is_none()
        && h.query_by_label_contains("STATE:").is_none()
}

#[test]
fn the_drillers_view_hides_the_downhole_until_revealed() {
    let mut h = harness("?view=driller", [1280.0, 720.0]);
    h.run_steps(2);
    fast_forward(&mut h, 250_000); // 25 s: two telemetry frames have arrived
    assert!(downhole_hidden(&h), "the rig floor cannot see the collar");
    assert!(h.query_by_label_contains("klbf").is_some(), "oilfield units in this view");
    assert!(
        h.query_all_by_label_contains("HIGH (").next().is_some(),
        "the telemetry reports stick-slip"
    );
    h.state_mut().lab.paused = true;
    h.run_steps(2);
    h.snapshot("driller");
    h.get_by_label("Reveal downhole").click();
    h.run_steps(3);
    assert!(h.query_by_label_contains("DOWNHOLE: stick-slip").is_some());
    h.snapshot("driller_revealed");
    h.get_by_label("Hide downhole").click();
    h.run_steps(2);
    assert!(downhole_hidden(&h));
    // Back to the lab: its units and its state readout come back.
    h.get_by_label("Lab view").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("STATE:").is_some());
    assert_eq!(h.state().settings.units, downhole_app::units::Units::Si);
}

#[test]
fn a_quiz_question_stays_hidden_until_its_verdict() {
    let mut h = harness("?quiz=11", [1280.0, 720.0]);
    h.run_steps(2);
    assert!(h.state().quiz.is_some(), "the link starts the quiz");
    assert_eq!(h.state().settings.view, downhole_app::app::ViewMode::Driller);
    assert!(h.state().lab.stop_at().is_some());
    // To the decision time, stop by stop (the scenario's change ramps in steps).
    while h.state().quiz.as_ref().unwrap().stage() == Stage::Observing {
        assert!(h.state().lab.stop_at().is_some());
        fast_forward(&mut h, u64::MAX / 4);
    }
    assert_eq!(h.state().quiz.as_ref().unwrap().stage(), Stage::Answering);
    assert!(downhole_hidden(&h));
    // The reveal button is there but refuses; so does a reset.
    h.get_by_label("Reveal downhole").click();
    h.run_steps(2);
    assert!(downhole_hidden(&h), "no peeking before the answer");
    h.snapshot("quiz_question");
    let found = h.state().lab.metrics().dysfunction();
    h.get_by_label(found.as_str()).click();
    h.run_steps(2);
    h.get_by_label(downhole_app::quiz::playbook(found)[0].label()).click();
    h.run_steps(2);
    assert_eq!(h.state().quiz.as_ref().unwrap().stage(), Stage::Acting);
    // To each stop of the procedure and the verdict; never without one, which would run
    // forever.
    while h.state().quiz.as_ref().unwrap().stage() == Stage::Acting {
        assert!(h.state().lab.stop_at().is_some());
        fast_forward(&mut h, u64::MAX / 4);
    }
    let quiz = h.state().quiz.as_ref().unwrap();
    assert_eq!(quiz.stage(), Stage::Verdict);
    assert!(quiz.score().0 >= 1, "named right: {:?}", quiz.score());
    assert!(h.query_by_label_contains("DOWNHOLE:").is_some(), "the verdict reveals it");
    assert!(h.query_by_label_contains("the classifier named").is_some());
    h.snapshot("quiz_verdict");
    h.get_by_label("Next question").click();
    h.run_steps(2);
    assert!(downhole_hidden(&h), "the next question is hidden again");
    assert!(h.state().lab.time() < 0.1);
}

#[test]
fn a_phone_folds_the_controls_into_a_menu() {
    small_screen([390.0, 844.0], "phone_390x844");
}

#[test]
fn a_tablet_folds_the_controls_into_a_menu() {
    small_screen([820.0, 1180.0], "tablet_820x1180");
}

fn small_screen(size: [f32; 2], name: &str) {
    {
        let mut h = harness("", size);
        h.run_steps(2);
        fast_forward(&mut h, 60_000);
        h.state_mut().lab.paused = true;
        h.run_steps(2);
        assert!(h.query_by_label("Preset").is_none(), "{name}: folded away");
        assert!(h.query_by_label_contains("physics").is_none(), "{name}: no timings by default");
        h.snapshot(name);
        h.get_by_label("Menu").click();
        h.run_steps(2);
        assert!(h.query_by_label("Preset").is_some(), "{name}: in the menu");
        h.get_by_label("timings").click();
        h.run_steps(2);
        assert!(h.query_by_label_contains("test clock").is_some(), "{name}: timings on demand");
    }
}
