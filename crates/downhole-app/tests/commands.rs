//! One way to change the app's state: every command of the JS API is applied as the panels'
//! requests ([`Action::of_command`]), through the same `apply`, the same quiz guard and the
//! same place for errors. Each command is sent both ways, through the JS API's queue and as
//! the actions a panel returns, to two apps in the same state; they must end alike.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use downhole_app::app::Action;
use downhole_app::app::ViewMode;
use downhole_app::quiz::CrewAction;
use downhole_app::state::shared::Command;
use downhole_app::{AppOptions, DownholeApp};
use downhole_map::MapSpec;
use downhole_model::Dysfunction;
use egui_kittest::Harness;

fn harness(query: &str) -> Harness<'static, DownholeApp> {
    let query = query.to_owned();
    Harness::builder().with_size([1280.0, 720.0]).build_eframe(move |cc| {
        DownholeApp::new(
            &cc.egui_ctx,
            AppOptions { query, fixed_steps_per_frame: Some(10), ..Default::default() },
        )
    })
}

/// What a command can change, and what it says back.
fn observed(app: &DownholeApp) -> String {
    format!(
        "params {:?}\nwell {:?}\npaused {} speed {}\nview {:?} revealed {}\nlesson {:?} prediction {:?}\n\
         quiz {:?}\nmap open {} spec {:?} running {}\nnotices {:?}\nparam errors {:?}",
        app.lab.params(),
        app.lab.well(),
        app.lab.paused,
        app.lab.speed,
        app.settings.view,
        app.settings.revealed,
        app.lesson().run().map(|l| l.lesson().id.clone()),
        app.lesson().run().map(|l| l.status().prediction_given),
        app.quiz.run().map(|q| (q.seed(), q.stage(), q.answers().len())),
        app.map.open,
        app.map.spec,
        app.map.map.is_some(),
        app.session().notices,
        app.session().param_errors,
    )
}

/// Both ways from the state `query` gives: the same state and the same errors.
fn both_ways(query: &str, command: fn() -> Command) {
    let mut by_js = harness(query);
    let mut by_panel = harness(query);
    by_js.run_steps(2);
    by_panel.run_steps(2);
    by_js.state().shared().borrow_mut().commands.push(command());
    let ctx = by_panel.ctx.clone();
    let actions = Action::of_command(command()).expect("a request");
    by_panel.state_mut().apply(&ctx, actions);
    by_js.run_steps(1);
    by_panel.run_steps(1);
    assert_eq!(
        observed(by_js.state()),
        observed(by_panel.state()),
        "{:?} from {query:?}",
        command()
    );
}

/// A starting page and a command to send from there.
type Case = (&'static str, fn() -> Command);

#[test]
fn every_command_is_the_panels_request() {
    let cases: &[Case] = &[
        ("", || Command::Set("rpm", 120.0)),
        ("", || Command::Set("collar_od", 0.3)), // bigger than the hole: an error, both ways
        ("", || Command::Set("depth_m", 4500.0)), // a key of the well: the Well section's
        ("?depth_m=600", || Command::Set("bha_length_m", 700.0)), // longer than the well
        ("", || Command::Pause),
        ("", || Command::Play),
        ("?alpha_deg=30", || Command::Reset),
        ("", || Command::MapStart(MapSpec::default())),
        ("", || Command::LessonStart("hysteresis")),
        ("?lesson=hysteresis", || Command::LessonAnswer(1)),
        ("?lesson=hysteresis", || Command::LessonNext),
        ("", || Command::View(ViewMode::Driller)),
        ("?view=driller", || Command::Reveal(true)),
        ("", || Command::Speed(5.0)),
        ("", || Command::QuizStart(7)),
        ("?quiz=7", || Command::QuizNext),
        // Before the decision: refused with the same words both ways.
        ("?quiz=7", || Command::QuizAnswer(Dysfunction::StickSlip, CrewAction::RaiseRpm)),
        // A quiz keeps its questions as drawn, whichever side asks.
        ("?quiz=7", || Command::Set("rpm", 120.0)),
        ("?quiz=7", || Command::Set("depth_m", 4500.0)),
        ("?quiz=7", || Command::Reset),
        ("?quiz=7", || Command::LessonStart("hysteresis")),
        ("?quiz=7", || Command::Reveal(true)),
    ];
    for &(query, command) in cases {
        both_ways(query, command);
    }
}

/// The guard is one: a refused command leaves a notice and changes nothing.
#[test]
fn a_quiz_refuses_a_parameter_change_from_the_js_api_with_a_notice() {
    let mut h = harness("?quiz=7");
    h.run_steps(2);
    let before = *h.state().lab.params();
    h.state().shared().borrow_mut().commands.push(Command::Set("rpm", 120.0));
    h.run_steps(1);
    assert_eq!(*h.state().lab.params(), before);
    assert!(
        h.state().session().notices.iter().any(|n| n.contains("refused while a quiz runs")),
        "{:?}",
        h.state().session().notices
    );
}
