//! The top bar: the time controls (play / pause, step, reset, speed), the preset, the view
//! (lab or driller's), units, projector and theme, the map, share and export buttons, the
//! lessons and the crew quiz, help, the frame timings (behind a toggle), and the status line
//! of the last action. On a narrow screen ([`narrow_top_bar`]) one row, with everything but
//! play and reset folded into a menu that opens below it.

use downhole_model::{PRESETS, preset};
use egui::{RichText, Ui};

use crate::app::action::Action;
use crate::app::screen::Screen;
use crate::app::settings::ViewMode;
use crate::app::well_panel::case_description;
use crate::lab::StringCase;
use crate::lessons::LessonAction;
use crate::quiz::QuizAction;
use crate::units::Units;

/// Draw the top bar; returns what was asked for.
pub fn top_bar(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let lab = s.lab;
    ui.horizontal_wrapped(|ui| {
        ui.heading(RichText::new("Downhole").strong());
        ui.label(RichText::new(format!("t = {:.2} s", lab.time())).monospace().strong());
        ui.separator();
        play_and_reset(ui, s, &mut actions);
        more_time_controls(ui, s, &mut actions);
        ui.separator();
        view_switch(ui, s, &mut actions);
        display_switches(ui, s, &mut actions);
        exports(ui, &mut actions);
        lessons_menu(ui, s, &mut actions);
        help_and_timings(ui, s, &mut actions);
    });
    action_note(ui, s, &mut actions);
    actions
}

/// The narrow top bar: the title, the time, play and reset and a "Menu" switch; the rest of
/// the bar below it while the menu is open.
pub fn narrow_top_bar(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let open = s.ui.menu_open;
    ui.horizontal_wrapped(|ui| {
        ui.heading(RichText::new("Downhole").strong());
        ui.label(RichText::new(format!("t = {:.1} s", s.lab.time())).monospace().strong());
        play_and_reset(ui, s, &mut actions);
        let label = if open { "Close menu" } else { "Menu" };
        if ui.selectable_label(open, label).on_hover_text("Every other control").clicked() {
            actions.push(Action::ToggleMenu);
        }
    });
    if open {
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.horizontal_wrapped(|ui| more_time_controls(ui, s, &mut actions));
            ui.horizontal_wrapped(|ui| {
                view_switch(ui, s, &mut actions);
                display_switches(ui, s, &mut actions);
            });
            ui.horizontal_wrapped(|ui| {
                exports(ui, &mut actions);
                lessons_menu(ui, s, &mut actions);
                help_and_timings(ui, s, &mut actions);
            });
        });
    }
    action_note(ui, s, &mut actions);
    actions
}

/// The lab and the driller's view.
fn view_switch(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    let view = s.settings.view;
    for v in ViewMode::ALL {
        let hover = match v {
            ViewMode::Lab => {
                "Everything the model knows: the collar in the hole, its motion, the \
                              traces"
            }
            ViewMode::Driller => {
                "What the rig floor shows: surface torque and speed and, where \
                                  the rig has vibration MWD, the downhole telemetry, late"
            }
        };
        if ui.selectable_label(view == v, v.label()).on_hover_text(hover).clicked() && view != v {
            actions.push(Action::SetView(v));
        }
    }
    ui.separator();
}

/// Help, and the frame timings (for developers: off unless switched on).
fn help_and_timings(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    if ui.button("?").on_hover_text("Keyboard shortcuts and help (? or F1)").clicked() {
        actions.push(Action::ToggleHelp);
    }
    let on = s.settings.show_timings;
    if ui
        .selectable_label(on, RichText::new("timings").small())
        .on_hover_text("Frame rate and the time physics and UI take per frame")
        .clicked()
    {
        actions.push(Action::ToggleTimings);
    }
    if on {
        match s.stats {
            Some(f) => ui.label(
                RichText::new(format!(
                    "{:.0} fps · {:.2}× real time · physics {:.1} ms · UI {:.1} ms",
                    f.fps, f.realtime_factor, f.physics_ms, f.ui_ms
                ))
                .small(),
            ),
            None => ui.label(RichText::new("test clock").small()),
        };
    }
}

/// The status line of the last action, with its close button.
fn action_note(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    let note = &s.session.action_note;
    if !note.is_empty() {
        ui.horizontal(|ui| {
            ui.label(RichText::new(note).small());
            if ui.small_button("close").clicked() {
                actions.push(Action::CloseActionNote);
            }
        });
    }
}

/// The Lessons menu: every lesson, "(done)" after those done (the bundled fonts have no tick
/// glyph), and the crew quiz.
fn lessons_menu(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    ui.menu_button("Lessons", |ui| {
        for l in crate::lessons::all() {
            let done = if s.lesson.progress().is_done(&l.id) { " (done)" } else { "" };
            if ui.button(format!("{}{done}", l.title)).on_hover_text(&l.goal).clicked() {
                actions.push(Action::Lesson(LessonAction::Start(&l.id)));
                ui.close();
            }
        }
        ui.separator();
        if ui
            .button("Crew quiz: name the dysfunction, fix it")
            .on_hover_text("Five scenarios seen only from the rig floor")
            .clicked()
        {
            actions.push(Action::Quiz(QuizAction::Start(None)));
            ui.close();
        }
    });
}

/// Play / pause and reset.
fn play_and_reset(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    let label = if s.lab.paused { "Play" } else { "Pause" };
    if ui.button(label).on_hover_text("Space").clicked() {
        actions.push(Action::TogglePause);
    }
    if ui.button("Reset").on_hover_text("Back to t = 0 (R)").clicked() {
        actions.push(Action::Reset);
    }
}

/// Step, speed and preset.
fn more_time_controls(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    let lab = s.lab;
    if ui
        .add_enabled(lab.paused, egui::Button::new("Step"))
        .on_hover_text("Advance 10 ms of simulated time (while paused)")
        .clicked()
    {
        actions.push(Action::Step);
    }
    let mut speed = lab.speed;
    egui::ComboBox::from_label("speed").width(56.0).selected_text(format!("{speed}×")).show_ui(
        ui,
        |ui| {
            for v in crate::lab::SPEEDS {
                if ui.selectable_value(&mut speed, v, format!("{v}×")).changed() {
                    actions.push(Action::SetSpeed(v));
                }
            }
        },
    );
    let chosen_preset = s.session.preset;
    let title = match chosen_preset.and_then(preset) {
        Some(p) if p.params() == *lab.params() => p.title.to_owned(),
        Some(p) => format!("{} (changed)", p.title),
        None => "custom".to_owned(),
    };
    egui::ComboBox::from_label("Preset").selected_text(title).width(200.0).show_ui(ui, |ui| {
        for p in PRESETS {
            if ui
                .selectable_label(chosen_preset == Some(p.id), p.title)
                .on_hover_text(p.description)
                .clicked()
            {
                actions.push(Action::LoadPreset(p.id));
            }
            // The preset as a well case: "3 220 m, horizontal, 5 in pipe, …".
            let case = case_description(&p.params(), &StringCase::Presets, s.settings.units);
            ui.label(RichText::new(case).small().weak());
        }
    });
}

/// Units, projector, theme and the map window.
fn display_switches(ui: &mut Ui, s: &Screen<'_>, actions: &mut Vec<Action>) {
    let d = s.settings;
    let mut units = d.units;
    ui.selectable_value(&mut units, Units::Si, "SI");
    ui.selectable_value(&mut units, Units::Field, "Field");
    if units != d.units {
        actions.push(Action::SetUnits(units));
    }
    ui.separator();
    if ui.selectable_label(d.projector, "Projector").on_hover_text("Larger text").clicked() {
        actions.push(Action::ToggleProjector);
    }
    if ui.button(if d.dark { "Light" } else { "Dark" }).on_hover_text("Theme").clicked() {
        actions.push(Action::ToggleDark);
    }
    let mut map_open = s.map_open;
    ui.toggle_value(&mut map_open, "Map")
        .on_hover_text("Regime map (inclination or WOB × rotary speed)");
    if map_open != s.map_open {
        actions.push(Action::SetMapOpen(map_open));
    }
}

/// Share link and the export menu.
fn exports(ui: &mut Ui, actions: &mut Vec<Action>) {
    if ui.button("Share link").on_hover_text("Copy a link with these parameters").clicked() {
        actions.push(Action::ShareLink);
    }
    ui.menu_button("Export", |ui| {
        if ui.button("Trace as CSV").on_hover_text("The recorded trace (last 40 s)").clicked() {
            actions.push(Action::ExportTraceCsv);
            ui.close();
        }
        if ui.button("View as PNG").on_hover_text("A picture of the whole screen").clicked() {
            actions.push(Action::ExportViewPng);
            ui.close();
        }
    });
}
