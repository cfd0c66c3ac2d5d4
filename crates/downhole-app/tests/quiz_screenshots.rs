//! Screenshots of the quiz's verdicts, one per dysfunction of the pool (and one of a
//! playbook response the model cannot show working), read sentence by sentence for
//! docs/MODEL-NOTES.md ("The crew quiz"). Not a test that can fail (nothing is compared):
//! run it by hand to regenerate `docs/screenshots/quiz_*.png`, then look at every one.
//!
//! `cargo test -p downhole-app --test quiz_screenshots -- --ignored --nocapture`

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_app::app::ViewMode;
use downhole_app::quiz::{CrewAction, POOL, Question, Stage};
use downhole_app::{AppOptions, DownholeApp};
use egui_kittest::Harness;

fn out(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/screenshots");
    std::fs::create_dir_all(&dir).expect("screenshot folder");
    dir.join(format!("{name}.png"))
}

/// Take the pool's question `id` with `action` (named as the classifier names it) and save
/// the verdict's screen as `name`.
fn verdict(name: &str, id: &str, action: CrewAction) {
    let mut h = Harness::builder().with_size([1280.0, 900.0]).wgpu().build_eframe(|cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { fixed_steps_per_frame: Some(100), ..Default::default() },
        )
    });
    h.run_steps(2);
    let scenario = POOL.iter().find(|s| s.id == id).expect("in the pool");
    {
        let app = h.state_mut();
        app.settings.view = ViewMode::Driller;
        app.quiz.start_with(1, vec![Question::of(scenario)], &mut app.lab).unwrap();
    }
    let stage = |h: &Harness<'static, DownholeApp>| h.state().quiz.run().unwrap().stage();
    while stage(&h) != Stage::Verdict {
        if stage(&h) == Stage::Answering {
            let found = h.state().lab.metrics().dysfunction();
            let app = h.state_mut();
            app.quiz.answer(&mut app.lab, found, action).unwrap();
        }
        h.state_mut().lab.advance_steps(u64::MAX / 4); // never past the stop
        h.run_steps(1);
    }
    h.run_steps(3);
    let quiz = h.state().quiz.run().unwrap();
    let a = &quiz.answers()[0];
    println!(
        "{name}: {}\n  {}\n",
        a.points(),
        quiz.explanation(downhole_app::units::Units::Si).join("\n  ")
    );
    h.render().expect("render").save(out(name)).expect("save");
}

#[test]
#[ignore = "regenerates docs/screenshots/quiz_*.png; run by hand and look at the pictures"]
fn a_verdict_of_each_dysfunction() {
    verdict("quiz_stick_slip", "rpm_cut_horizontal", CrewAction::RaiseRpm);
    verdict("quiz_torsional_oscillation", "rpm_cut_slow_weakening", CrewAction::SoftTorque);
    verdict("quiz_forward_whirl", "rpm_into_critical", CrewAction::ReduceRpm);
    verdict("quiz_tumbling", "angle_built_30", CrewAction::ReduceRpm);
    verdict("quiz_tumbling_more_wob", "angle_built_30", CrewAction::IncreaseWob);
    verdict("quiz_no_dysfunction_wrong", "wob_up_horizontal", CrewAction::ReduceRpm);
    verdict("quiz_backward_whirl", "rpm_jump_hard_rock", CrewAction::OffBottomRestart);
}
