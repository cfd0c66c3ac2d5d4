//! The driller's view: what the rig floor shows. The surface readings and trends
//! ([`views::surface_readings`], [`views::surface_trends`]), the mud-pulse telemetry
//! ([`views::mud_pulse_readout`]) and the driller's controls; the downhole views (the
//! cross-section and the classifier's states) only behind "Reveal downhole", and during a
//! quiz question not before its verdict. Wide and narrow layouts, as the lab view's.

use egui::{RichText, Ui, vec2};

use crate::app::action::Action;
use crate::app::controls::{driller_controls, lesson};
use crate::app::quiz_panel::quiz_panel;
use crate::app::screen::Screen;
use crate::app::top_bar::narrow_top_bar;
use crate::colors;
use crate::views;

/// The quiz panel (or the lesson panel) and the driller's controls, as the right panel has
/// them; no controls while a quiz runs (its questions run as drawn).
fn side(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    match s.quiz {
        Some((quiz, named)) => {
            actions.extend(quiz_panel(ui, quiz, named, s.lab, s.settings.dark));
        }
        None => {
            actions.extend(lesson(ui, s));
            actions.extend(driller_controls(ui, s));
        }
    }
    actions
}

/// The "Reveal downhole" switch (refused during a quiz question until its verdict).
fn reveal_button(ui: &mut Ui, s: &Screen<'_>) -> Option<Action> {
    let locked = s.quiz.is_some_and(|(q, _)| !q.revealed());
    let revealed = s.settings.revealed;
    let text = if revealed { "Hide downhole" } else { "Reveal downhole" };
    let r = ui
        .add_enabled(!locked, egui::Button::new(RichText::new(text).strong()))
        .on_hover_text("Show what the rig floor cannot see: the collar in the hole")
        .on_disabled_hover_text("After your answer: the verdict reveals the downhole");
    r.clicked().then_some(Action::SetRevealed(!revealed))
}

/// The downhole side, once revealed: the cross-section and the classifier's states.
fn downhole(ui: &mut Ui, s: &Screen<'_>, width: f32, height: f32) {
    let lab = s.lab;
    let dark = s.settings.dark;
    let m = lab.metrics();
    ui.label(RichText::new(format!("DOWNHOLE: {}", m.dysfunction().as_str())).size(20.0).strong());
    ui.label(
        RichText::new(format!(
            "collar: {} · bit: {}",
            lab.lateral_state().as_str(),
            lab.torsional_state().as_str()
        ))
        .strong()
        .color(colors::text(colors::BIT, dark)),
    );
    views::cross_section(ui, lab, &s.settings.cross, vec2(width, height));
}

/// The wide driller's view.
pub fn wide_driller(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let d = s.settings;
    let panel_w = if d.projector { 360.0 } else { 370.0 };
    egui::Panel::right("driller_side").resizable(false).exact_size(panel_w).show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| actions.extend(side(ui, s)));
    });
    egui::CentralPanel::default().show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("RIG FLOOR").size(20.0).strong());
            actions.extend(reveal_button(ui, s));
        });
        views::surface_readings(ui, s.lab, d.units);
        let avail = ui.available_size();
        let left_w = if d.revealed { avail.x * 0.58 } else { avail.x };
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                ui.set_width(left_w);
                let trend_h = (avail.y * 0.55).max(200.0);
                views::surface_trends(ui, s.lab, d.units, vec2(left_w, trend_h));
                ui.add_space(6.0);
                views::mud_pulse_readout(ui, s.lab, d.dark);
            });
            if d.revealed {
                ui.vertical(|ui| {
                    let w = avail.x - left_w - 12.0;
                    downhole(ui, s, w, (avail.y - 70.0).min(w).max(160.0));
                });
            }
        });
    });
    actions
}

/// The narrow driller's view: one scrolling column, the quiz or lesson first.
pub fn narrow_driller(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let d = s.settings;
    egui::CentralPanel::default().show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            actions.extend(narrow_top_bar(ui, s));
            ui.separator();
            if let Some((quiz, named)) = s.quiz {
                actions.extend(quiz_panel(ui, quiz, named, s.lab, d.dark));
            } else {
                actions.extend(lesson(ui, s));
            }
            let w = ui.available_width();
            views::surface_readings(ui, s.lab, d.units);
            views::surface_trends(ui, s.lab, d.units, vec2(w, 300.0));
            views::mud_pulse_readout(ui, s.lab, d.dark);
            actions.extend(reveal_button(ui, s));
            if d.revealed {
                downhole(ui, s, w, w.min(420.0));
            }
            if s.quiz.is_none() {
                ui.separator();
                actions.extend(driller_controls(ui, s));
            }
        });
    });
    actions
}
