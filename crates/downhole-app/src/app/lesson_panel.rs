//! The lesson panel: the goal, the prediction question, one instruction at a time with its
//! live check, the explanations with the numbers measured, and the learner's progress. It
//! draws a [`LessonRun`] of the [`LessonPanel`] and returns [`LessonAction`]s; the lesson
//! advances only by the simulation.

use egui::{RichText, Ui};

use crate::colors;
use crate::lessons::{Keeping, LessonAction, LessonPanel, LessonRun, vars::Vars};

/// Draw the lesson panel for `run` of `panel` (the live values in `vars`); returns what was
/// asked for.
pub fn lesson_panel(
    ui: &mut Ui,
    run: &LessonRun,
    vars: &Vars,
    panel: &LessonPanel,
    dark: bool,
) -> Vec<LessonAction> {
    let mut actions = Vec::new();
    let lesson = run.lesson();
    // The lesson's own texts quote quantities in the display units too ({80 kN}).
    let fill = |text: &str| crate::lessons::template::fill(text, vars);
    let accent = colors::text(colors::FAN, dark);
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.set_width(ui.available_width());
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(format!("Lesson: {}", lesson.title)).strong().size(17.0));
            if ui.small_button("Close lesson").clicked() {
                actions.push(LessonAction::Close);
            }
        });
        ui.label(RichText::new(format!("Goal: {}", fill(&lesson.goal))).italics());
        ui.add_space(4.0);
        let p = &lesson.prediction;
        match run.prediction() {
            None => {
                ui.label(RichText::new("First, predict:").strong());
                ui.label(fill(&p.question));
                for (i, choice) in p.choices.iter().enumerate() {
                    if ui.button(fill(choice)).clicked() {
                        actions.push(LessonAction::AnswerPrediction(i));
                    }
                }
            }
            Some(i) => {
                let said = p.choices.get(i).map_or(String::new(), |c| fill(c));
                ui.label(RichText::new(format!("You predicted: {said}")).small());
                ui.label(RichText::new(fill(&p.reply)).small());
            }
        }
        let n = lesson.steps.len();
        for (k, text) in run.explained().iter().enumerate() {
            ui.add_space(4.0);
            ui.label(RichText::new(format!("Step {} of {n}: done", k + 1)).color(accent).strong());
            ui.label(text);
        }
        if run.waiting() && ui.button("Next step").clicked() {
            actions.push(LessonAction::Next);
        }
        if let Some(instruction) = run.instruction(vars)
            && !run.waiting()
        {
            ui.add_space(4.0);
            ui.label(RichText::new(format!("Step {} of {n}", run.step() + 1)).strong());
            ui.label(instruction);
            let (held, need) = run.held();
            let text = if held > 0.0 {
                format!("the model agrees: {held:.1} of {need:.0} s")
            } else {
                "watching the simulation…".to_owned()
            };
            let frac = if need > 0.0 { (held / need) as f32 } else { 0.0 };
            ui.add(egui::ProgressBar::new(frac.clamp(0.0, 1.0)).text(text));
        }
        if run.goal_met() {
            ui.add_space(4.0);
            ui.label(RichText::new("Goal met: the simulation did it.").color(accent).strong());
            let expected = p.choices.get(p.expected).map_or(String::new(), |c| fill(c));
            let verdict = if run.prediction() == Some(p.expected) {
                "as you predicted".to_owned()
            } else {
                format!("you predicted otherwise; the model says: {expected}")
            };
            ui.label(RichText::new(verdict).small());
        }
        let total = crate::lessons::all().len();
        let kept = match panel.keeping() {
            Keeping::Browser => "kept in this browser",
            Keeping::ThisVisit => "kept for this visit only",
        };
        ui.label(
            RichText::new(format!("{} of {total} lessons done ({kept})", panel.progress().count()))
                .small()
                .weak(),
        );
    });
    actions
}
