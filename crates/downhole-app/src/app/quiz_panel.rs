//! The crew quiz panel: the scenario's story and where the question stands, the two answers
//! (what is happening downhole, what to do), the procedure's steps as they run, the verdict
//! with the three-part score (the name, the playbook's action, the outcome in the model) and
//! the numbers of the run, the score. It draws a [`QuizRun`] and returns [`QuizAction`]s;
//! only the simulation decides what worked.

use downhole_model::Dysfunction;
use egui::{RichText, Ui};

use crate::colors;
use crate::lab::Lab;
use crate::quiz::{CrewAction, Procedure, QuizAction, QuizRun, Stage, StepState};

/// Draw the quiz panel; returns what was asked for.
pub fn quiz_panel(
    ui: &mut Ui,
    quiz: &QuizRun,
    named: Option<Dysfunction>,
    lab: &Lab,
    dark: bool,
    units: crate::units::Units,
) -> Vec<QuizAction> {
    let mut actions = Vec::new();
    let accent = colors::text(colors::FAN, dark);
    let (index, total) = quiz.position();
    let (score, max) = quiz.score();
    let timing = quiz.timing();
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.set_width(ui.available_width());
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Crew quiz").strong().size(17.0));
            ui.label(format!("question {} of {total} · score {score} / {max}", index + 1));
            if ui.small_button("Close quiz").clicked() {
                actions.push(QuizAction::Close);
            }
        });
        ui.label(
            RichText::new(format!(
                "quiz {} · the same link gives a class the same run",
                quiz.seed()
            ))
            .small()
            .weak(),
        );
        ui.add_space(4.0);
        story(ui, quiz, units);
        match quiz.stage() {
            Stage::Observing => {
                ui.label(
                    "You are on the rig floor: watch the surface trends, and the downhole \
                     telemetry where the rig has vibration MWD.",
                );
                let frac = (lab.time() / timing.decision_s).clamp(0.0, 1.0) as f32;
                ui.add(egui::ProgressBar::new(frac).text(format!(
                    "{:.0} of {:.0} s: the run stops for your call once two telemetry frames \
                     after the change have arrived",
                    lab.time(),
                    timing.decision_s
                )));
            }
            Stage::Answering => answering(ui, timing.decision_s, named, &mut actions),
            Stage::Acting => {
                if let Some(a) = quiz.current_answer() {
                    ui.label(format!(
                        "Your call: {}; doing: {}.",
                        a.named.as_str(),
                        a.action.label()
                    ));
                    steps(ui, &a.procedure, accent, units);
                    if let Some(v) = a.verdict_s {
                        let end = a.procedure.finished_s().unwrap_or(v);
                        let frac = ((lab.time() - end) / (v - end).max(1e-9)).clamp(0.0, 1.0);
                        ui.add(egui::ProgressBar::new(frac as f32).text(format!(
                            "watching the motion settle: {:.0} of {:.0} s to the verdict",
                            (lab.time() - end).max(0.0),
                            v - end
                        )));
                    }
                }
            }
            Stage::Verdict => {
                if let Some(a) = quiz.current_answer() {
                    let pts = a.points();
                    ui.label(
                        RichText::new(format!(
                            "the name: {} · the playbook's action: {} · the outcome in the \
                             model: {} · {pts} point{} · the downhole views are revealed",
                            if a.named_right() { "right" } else { "wrong" },
                            if a.playbook_action() { "yes" } else { "no" },
                            if a.cured() == Some(true) {
                                "no dysfunction at the verdict"
                            } else {
                                "a dysfunction at the verdict"
                            },
                            if pts == 1 { "" } else { "s" }
                        ))
                        .color(accent)
                        .strong(),
                    );
                    for line in quiz.explanation(units) {
                        ui.label(line);
                    }
                    egui::CollapsingHeader::new("The procedure, step by step")
                        .id_salt(("quiz_steps", index))
                        .show(ui, |ui| steps(ui, &a.procedure, accent, units));
                }
                let last = index + 1 == total;
                let next = if last { "See the score" } else { "Next question" };
                if ui.button(next).clicked() {
                    actions.push(QuizAction::Next);
                }
            }
            Stage::Finished => finished(ui, quiz, &mut actions, accent),
        }
    });
    actions
}

/// What the crew knows of the question: how the run started and what changed.
fn story(ui: &mut Ui, quiz: &QuizRun, units: crate::units::Units) {
    if quiz.stage() == Stage::Finished {
        return;
    }
    let q = quiz.question();
    let p = &q.params;
    let timing = quiz.timing();
    ui.label(format!(
        "Steady drilling: {:.0}° inclination, {:.0} rpm, {} on bit. At {:.0} s: {}.",
        p.alpha_deg,
        p.rpm,
        units.text(crate::units::Quantity::Force, p.wob_kn * 1e3),
        timing.change_s,
        crate::lessons::template::quantities(q.scenario.change.what, units)
    ));
    if quiz.revealed() {
        ui.label(
            RichText::new(format!(
                "scenario: {}",
                crate::lessons::template::quantities(q.scenario.title, units)
            ))
            .small()
            .weak(),
        );
    }
}

/// The steps of a procedure: done (with their time and what a check found), running, to
/// come.
fn steps(ui: &mut Ui, procedure: &Procedure, accent: egui::Color32, units: crate::units::Units) {
    for s in procedure.steps() {
        let at = |t: Option<f64>| t.map_or(String::new(), |t| format!(" at {t:.0} s"));
        match s.state {
            StepState::Done => {
                let note = s.note.as_ref().map_or(String::new(), |n| format!(" — {n}"));
                ui.label(
                    RichText::new(format!("done{}: {}{note}", at(s.started_s), s.text(units)))
                        .small(),
                );
            }
            StepState::Running => {
                ui.label(
                    RichText::new(format!(
                        "now, from{}: {}",
                        at(s.started_s).trim_start_matches(" at"),
                        s.text(units)
                    ))
                    .color(accent)
                    .strong(),
                );
            }
            StepState::Pending => {
                ui.label(RichText::new(format!("next: {}", s.text(units))).small().weak());
            }
        }
    }
}

/// The two questions at the decision time.
fn answering(
    ui: &mut Ui,
    decision_s: f64,
    named: Option<Dysfunction>,
    actions: &mut Vec<QuizAction>,
) {
    ui.label(
        RichText::new(format!("Stopped at {decision_s:.0} s. What is happening downhole?"))
            .strong(),
    );
    ui.horizontal_wrapped(|ui| {
        for d in Dysfunction::ALL {
            if ui.selectable_label(named == Some(d), d.as_str()).clicked() {
                actions.push(QuizAction::Name(d));
            }
        }
    });
    ui.add_space(4.0);
    ui.label(RichText::new("What do you do?").strong());
    ui.add_enabled_ui(named.is_some(), |ui| {
        for a in CrewAction::ALL {
            if ui.button(a.label()).clicked() {
                actions.push(QuizAction::Act(a));
            }
        }
    });
    if named.is_none() {
        ui.label(RichText::new("name it first").small().weak());
    }
}

/// The score and every answer, the three parts apart.
fn finished(ui: &mut Ui, quiz: &QuizRun, actions: &mut Vec<QuizAction>, accent: egui::Color32) {
    let (score, max) = quiz.score();
    ui.label(RichText::new(format!("Score: {score} of {max}")).size(20.0).strong().color(accent));
    let tick = |b: bool| if b { "(yes)" } else { "(no)" };
    egui::Grid::new("quiz_answers").num_columns(5).striped(true).show(ui, |ui| {
        for h in ["", "the run showed", "you named", "your action", "outcome in the model"] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for (i, a) in quiz.answers().iter().enumerate() {
            ui.label(format!("{}", i + 1));
            ui.label(a.found.dysfunction.as_str());
            ui.label(format!("{} {}", a.named.as_str(), tick(a.named_right())));
            ui.label(format!("{} {}", a.action.label(), tick(a.playbook_action())));
            let outcome = a.outcome.map_or("", |o| o.dysfunction.as_str());
            ui.label(format!("{outcome} {}", tick(a.cured() == Some(true))));
            ui.end_row();
        }
    });
    ui.horizontal_wrapped(|ui| {
        if ui.button("Again, same questions").clicked() {
            actions.push(QuizAction::Start(Some(quiz.seed())));
        }
        if ui.button("New quiz").clicked() {
            actions.push(QuizAction::Start(None));
        }
    });
}
