//! The driller's view: what the rig floor shows. The surface readings and trends
//! ([`views::surface_readings`], [`views::surface_trends`]), the mud-pulse telemetry
//! ([`views::mud_pulse_readout`]; on the harder level, a rig without vibration MWD, none)
//! and the driller's controls with the rig's telemetry settings; the downhole views (the
//! cross-section and the classifier's states) only behind "Reveal downhole", and during a
//! quiz question not before its verdict. Wide and narrow layouts, as the lab view's.

use egui::{RichText, Slider, Ui, vec2};

use crate::app::action::Action;
use crate::app::controls::{driller_controls, lesson};
use crate::app::layout::narrow_column;
use crate::app::quiz_panel::quiz_panel;
use crate::app::screen::Screen;
use crate::colors;
use crate::state::url::{MWD_FRAME_MAX_S, MWD_FRAME_MIN_S, Mwd};
use crate::views;

/// The label of an MWD level's choice.
pub const fn mwd_label(mwd: Mwd) -> &'static str {
    match mwd {
        Mwd::Vibration => "vibration MWD",
        Mwd::NoVibration => "no vibration MWD",
    }
}

/// The rig's telemetry: whether it has a vibration MWD tool (without one, the harder level,
/// the crew reads the surface only) and the length of its frames. Set before a quiz (or by
/// the URL's `mwd=` and `mwd_frame_s=`); a quiz's questions run with what was set.
fn telemetry_settings(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let d = s.settings;
    let mut actions = Vec::new();
    ui.label(RichText::new("Rig telemetry").strong());
    ui.horizontal_wrapped(|ui| {
        for (mwd, hover) in [
            (Mwd::Vibration, "A vibration MWD tool pulses its frames up the mud column"),
            (Mwd::NoVibration, "The harder level: read the surface torque and rpm only"),
        ] {
            if ui.radio(d.mwd == mwd, mwd_label(mwd)).on_hover_text(hover).clicked() {
                actions.push(Action::SetMwd(mwd));
            }
        }
    });
    let mut frame_s = d.mwd_frame_s;
    let slider = Slider::new(&mut frame_s, MWD_FRAME_MIN_S..=MWD_FRAME_MAX_S)
        .text("frame length")
        .suffix(" s");
    let r = ui.add_enabled(d.mwd == Mwd::Vibration, slider).on_hover_text(
        "How long each telemetry frame measures downhole; a rig's mud pulses bring one every \
         20–30 s",
    );
    if r.changed() {
        actions.push(Action::SetMwdFrame(frame_s));
    }
    actions
}

/// The quiz panel (or the lesson panel) and the driller's controls, as the right panel has
/// them; no controls while a quiz runs (its questions run as drawn).
fn side(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    match s.quiz.run() {
        Some(quiz) => actions.extend(quiz_actions(ui, s, quiz)),
        None => {
            actions.extend(lesson(ui, s));
            actions.extend(driller_controls(ui, s));
            ui.separator();
            actions.extend(telemetry_settings(ui, s));
        }
    }
    actions
}

/// The quiz panel of `quiz`, its requests as the app's.
fn quiz_actions(ui: &mut Ui, s: &Screen<'_>, quiz: &crate::quiz::QuizRun) -> Vec<Action> {
    let d = s.settings;
    let asked = quiz_panel(ui, quiz, s.quiz.named(), s.lab, d.dark, d.units);
    asked.into_iter().map(Action::Quiz).collect()
}

/// The "Reveal downhole" switch (refused during a quiz question until its verdict).
fn reveal_button(ui: &mut Ui, s: &Screen<'_>) -> Option<Action> {
    let locked = s.quiz.hides_downhole();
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
                // Without vibration MWD the trends are all the rig floor has: give them the room.
                let share = if d.mwd == Mwd::Vibration { 0.5 } else { 0.8 };
                let trend_h = (avail.y * share).max(200.0);
                views::surface_trends(ui, s.lab, d.units, vec2(left_w, trend_h));
                ui.add_space(6.0);
                views::mud_pulse_readout(ui, s.lab, d.units, d.dark, d.mwd);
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
    let d = s.settings;
    narrow_column(ui, s, |ui, actions| {
        if let Some(quiz) = s.quiz.run() {
            actions.extend(quiz_actions(ui, s, quiz));
        } else {
            actions.extend(lesson(ui, s));
        }
        let w = ui.available_width();
        views::surface_readings(ui, s.lab, d.units);
        views::surface_trends(ui, s.lab, d.units, vec2(w, 300.0));
        views::mud_pulse_readout(ui, s.lab, d.units, d.dark, d.mwd);
        actions.extend(reveal_button(ui, s));
        if d.revealed {
            downhole(ui, s, w, w.min(420.0));
        }
        if !s.quiz.is_running() {
            ui.separator();
            actions.extend(driller_controls(ui, s));
            ui.separator();
            actions.extend(telemetry_settings(ui, s));
        }
    })
}
