//! The crew quiz panel: where the question stands, the two answers (what is happening
//! downhole, what to do), the verdict with the numbers of the run, the score. It draws a
//! [`QuizRun`] and returns actions; only the simulation decides what worked.

use downhole_model::Dysfunction;
use egui::{RichText, Ui};

use crate::app::action::Action;
use crate::colors;
use crate::lab::Lab;
use crate::quiz::{CrewAction, DECISION_S, OUTCOME_S, QuizRun, Stage};

/// Draw the quiz panel; returns what was asked for.
pub fn quiz_panel(
    ui: &mut Ui,
    quiz: &QuizRun,
    named: Option<Dysfunction>,
    lab: &Lab,
    dark: bool,
) -> Vec<Action> {
    let mut actions = Vec::new();
    let accent = colors::text(colors::FAN, dark);
    let (index, total) = quiz.position();
    let (score, max) = quiz.score();
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.set_width(ui.available_width());
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Crew quiz").strong().size(17.0));
            ui.label(format!("question {} of {total} · score {score} / {max}", index + 1));
            if ui.small_button("Close quiz").clicked() {
                actions.push(Action::CloseQuiz);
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
        match quiz.stage() {
            Stage::Observing => {
                ui.label(
                    "You are on the rig floor: watch the surface trends and the downhole \
                     telemetry.",
                );
                let frac = (lab.time() / DECISION_S).clamp(0.0, 1.0) as f32;
                ui.add(egui::ProgressBar::new(frac).text(format!(
                    "{:.0} of {DECISION_S:.0} s: the run stops for your call",
                    lab.time()
                )));
            }
            Stage::Answering => answering(ui, named, &mut actions),
            Stage::Acting => {
                if let Some(a) = quiz.current_answer() {
                    ui.label(format!(
                        "Your call: {}; doing: {}.",
                        a.named.as_str(),
                        a.action.label()
                    ));
                }
                let frac = ((lab.time() - DECISION_S) / OUTCOME_S).clamp(0.0, 1.0) as f32;
                ui.add(egui::ProgressBar::new(frac).text(format!(
                    "{:.0} of {OUTCOME_S:.0} s after the decision",
                    (lab.time() - DECISION_S).max(0.0)
                )));
            }
            Stage::Verdict => {
                if let Some(a) = quiz.current_answer() {
                    let pts = a.points();
                    ui.label(
                        RichText::new(format!(
                            "{pts} point{} · the downhole views are revealed",
                            if pts == 1 { "" } else { "s" }
                        ))
                        .color(accent)
                        .strong(),
                    );
                }
                for line in quiz.explanation() {
                    ui.label(line);
                }
                let last = index + 1 == total;
                let next = if last { "See the score" } else { "Next question" };
                if ui.button(next).clicked() {
                    actions.push(Action::QuizNext);
                }
            }
            Stage::Finished => finished(ui, quiz, &mut actions, accent),
        }
    });
    actions
}

/// The two questions at the decision time.
fn answering(ui: &mut Ui, named: Option<Dysfunction>, actions: &mut Vec<Action>) {
    ui.label(
        RichText::new(format!("Stopped at {DECISION_S:.0} s. What is happening downhole?"))
            .strong(),
    );
    ui.horizontal_wrapped(|ui| {
        for d in Dysfunction::ALL {
            if ui.selectable_label(named == Some(d), d.as_str()).clicked() {
                actions.push(Action::QuizName(d));
            }
        }
    });
    ui.add_space(4.0);
    ui.label(RichText::new("What do you do?").strong());
    ui.add_enabled_ui(named.is_some(), |ui| {
        for a in CrewAction::ALL {
            if ui.button(a.label()).clicked() {
                actions.push(Action::QuizAct(a));
            }
        }
    });
    if named.is_none() {
        ui.label(RichText::new("name it first").small().weak());
    }
}

/// The score and every answer.
fn finished(ui: &mut Ui, quiz: &QuizRun, actions: &mut Vec<Action>, accent: egui::Color32) {
    let (score, max) = quiz.score();
    ui.label(RichText::new(format!("Score: {score} of {max}")).size(20.0).strong().color(accent));
    egui::Grid::new("quiz_answers").num_columns(4).striped(true).show(ui, |ui| {
        for h in ["", "the run showed", "you named", "your action"] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for (i, a) in quiz.answers().iter().enumerate() {
            ui.label(format!("{}", i + 1));
            ui.label(a.found.dysfunction.as_str());
            ui.label(format!("{} {}", a.named.as_str(), if a.named_right() { "✓" } else { "✗" }));
            let worked = a.action_worked() == Some(true);
            ui.label(format!("{} {}", a.action.label(), if worked { "✓" } else { "✗" }));
            ui.end_row();
        }
    });
    ui.horizontal_wrapped(|ui| {
        if ui.button("Again, same questions").clicked() {
            actions.push(Action::StartQuiz(Some(quiz.seed())));
        }
        if ui.button("New quiz").clicked() {
            actions.push(Action::StartQuiz(None));
        }
    });
}
