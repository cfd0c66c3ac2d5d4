//! The driller's view and the crew quiz on screen. Invariants: the driller's view shows no
//! downhole truth (no state, no cross-section) until "Reveal downhole"; its telemetry gives
//! stick-slip as peak-to-peak downhole rpm with the SSI's definition, marks the start-up
//! frames and has no legend naming a whirl from its number; without vibration MWD (the
//! harder level) it shows no downhole number at all; a quiz question keeps the downhole
//! hidden until its verdict and cannot be revealed early; the verdict reveals it; the small
//! screens put the cross-section (lab) or the quiz (driller's view) first. Snapshots of the
//! driller's view (with and without vibration MWD), a quiz question and a verdict, a phone
//! and a tablet.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_app::app::Action;
use downhole_app::quiz::Stage;
use downhole_app::state::url::Mwd;
use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};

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

/// Labels of the telemetry readout that carry a downhole number or its definition.
const DOWNHOLE_LABELS: [&str; 7] =
    ["Downhole vibration", "downhole rpm", "p-p", "SSI", "lateral (RMS)", "whirl ratio", " g"];

/// No text on screen reads a whirl from its number ("+1 forward whirl, about −3 rolling
/// backward whirl" was such a legend): the quiz asks exactly that.
fn no_whirl_legend(h: &Harness<'static, DownholeApp>) -> bool {
    ["forward whirl", "backward whirl", "rolling"]
        .iter()
        .all(|w| h.query_all_by_label_contains(w).next().is_none())
}

#[test]
fn the_drillers_view_hides_the_downhole_until_revealed() {
    let mut h = harness("?view=driller", [1280.0, 720.0]);
    h.run_steps(2);
    // 85 s: four 20 s frames have arrived, 4 s after each closed; the first minute from
    // rest is a start-up.
    fast_forward(&mut h, 850_000);
    assert!(downhole_hidden(&h), "the rig floor cannot see the collar");
    assert!(h.query_by_label_contains("klbf").is_some(), "oilfield units in this view");
    let stick_slip: Vec<String> = h
        .query_all_by_label_contains(" rpm p-p · SSI ")
        .filter_map(|n| n.accesskit_node().value())
        .collect();
    assert_eq!(stick_slip.len(), 4, "one stick-slip cell per frame: {stick_slip:?}");
    assert!(
        stick_slip.iter().all(|t| t.starts_with("HIGH ")),
        "the telemetry reports the stick-slip as peak-to-peak downhole rpm: {stick_slip:?}"
    );
    assert!(h.query_by_label_contains("SSI = (max − min) / (2 · mean)").is_some());
    assert!(h.query_by_label("60–80 s").is_some() && h.query_by_label("0–20 s").is_some());
    assert_eq!(
        h.query_all_by_label("start-up").count(),
        3,
        "0–20, 20–40 and 40–60 s are marked start-up; 60–80 s is drilling data"
    );
    assert!(h.query_by_label_contains("a frame every 20 s").is_some());
    assert!(no_whirl_legend(&h));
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

/// The harder level: a rig without vibration MWD. Invariants: the driller's view shows the
/// surface readings and trends and no downhole number (no telemetry readout, no rpm of the
/// bit, no g); the level comes from the URL, stays in the settings saved and in the page's
/// address, and choosing vibration MWD brings the frames back.
#[test]
fn without_vibration_mwd_the_drillers_view_shows_the_surface_only() {
    let mut h = harness("?view=driller&mwd=none", [1280.0, 720.0]);
    h.run_steps(2);
    fast_forward(&mut h, 450_000); // 45 s: two frames have arrived at the (hidden) tool
    assert_eq!(h.state().settings.mwd, Mwd::NoVibration);
    assert!(h.state().lab.telemetry().arrived().count() == 2, "the tool still measures");
    assert!(downhole_hidden(&h));
    assert!(h.query_by_label("No vibration MWD on this rig").is_some());
    for text in DOWNHOLE_LABELS {
        assert!(h.query_all_by_label_contains(text).next().is_none(), "'{text}' on screen");
    }
    assert!(h.query_by_label("surface torque").is_some(), "the surface readings stay");
    assert!(no_whirl_legend(&h));
    assert_eq!(h.state().settings.prefs().mwd, Mwd::NoVibration, "saved with the settings");
    assert!(
        h.state().page_query().ends_with("&view=driller&mwd=none"),
        "{}",
        h.state().page_query()
    );
    h.state_mut().lab.paused = true;
    h.run_steps(2);
    h.snapshot("driller_no_mwd");
    h.get_by_label("vibration MWD").click();
    h.run_steps(2);
    assert_eq!(h.state().settings.mwd, Mwd::Vibration);
    assert!(h.query_by_label_contains("Downhole vibration").is_some());
    assert!(h.query_all_by_label_contains(" rpm p-p · SSI ").next().is_some());
}

/// The frame length: from the URL into the lab's telemetry, shown on screen, kept in the
/// page's address; refused while a quiz runs (its questions run as drawn).
#[test]
fn the_frame_length_comes_from_the_url_and_a_quiz_keeps_it() {
    let mut h = harness("?view=driller&mwd_frame_s=30", [1280.0, 720.0]);
    h.run_steps(2);
    assert_eq!((h.state().settings.mwd_frame_s, h.state().lab.telemetry_frame_s()), (30, 30.0));
    fast_forward(&mut h, 345_000);
    let f = *h.state().lab.telemetry().latest().expect("the 0–30 s frame arrived at 34 s");
    assert_eq!((f.measured_from_s, f.measured_to_s), (0.0, 30.0));
    assert!(h.query_by_label_contains("a frame every 30 s").is_some());
    assert!(h.query_by_label("0–30 s").is_some());
    assert!(h.state().page_query().ends_with("&mwd_frame_s=30"), "{}", h.state().page_query());
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, [Action::SetMwdFrame(4)]);
    assert_eq!(h.state().lab.telemetry_frame_s(), 30.0, "4 s is outside 5–60 s");
    assert!(h.state().session().notices.iter().any(|n| n.contains("mwd_frame_s '4'")));
    h.state_mut().apply(&ctx, [Action::SetMwdFrame(24)]);
    assert_eq!((h.state().settings.mwd_frame_s, h.state().lab.telemetry_frame_s()), (24, 24.0));
    h.state_mut().apply(&ctx, [Action::Quiz(downhole_app::quiz::QuizAction::Start(Some(11)))]);
    h.state_mut().apply(&ctx, [Action::SetMwdFrame(40), Action::SetMwd(Mwd::NoVibration)]);
    assert_eq!(h.state().lab.telemetry_frame_s(), 24.0, "a quiz runs with the length set");
    assert_eq!(h.state().settings.mwd, Mwd::Vibration);
}

#[test]
fn a_quiz_question_stays_hidden_until_its_verdict() {
    let mut h = harness("?quiz=11", [1280.0, 720.0]);
    h.run_steps(2);
    assert!(h.state().quiz.is_running(), "the link starts the quiz");
    assert_eq!(h.state().settings.view, downhole_app::app::ViewMode::Driller);
    assert!(h.state().lab.stop_at().is_some());
    // To the decision time, stop by stop (the scenario's change ramps in steps).
    while h.state().quiz.run().unwrap().stage() == Stage::Observing {
        assert!(h.state().lab.stop_at().is_some());
        fast_forward(&mut h, u64::MAX / 4);
    }
    assert_eq!(h.state().quiz.run().unwrap().stage(), Stage::Answering);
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
    assert_eq!(h.state().quiz.run().unwrap().stage(), Stage::Acting);
    // To each stop of the procedure and the verdict; never without one, which would run
    // forever.
    while h.state().quiz.run().unwrap().stage() == Stage::Acting {
        assert!(h.state().lab.stop_at().is_some());
        fast_forward(&mut h, u64::MAX / 4);
    }
    let quiz = h.state().quiz.run().unwrap();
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
