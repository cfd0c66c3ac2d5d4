//! The keyboard shortcuts (listed in the help window, [`crate::app::help::SHORTCUTS`]):
//! Space plays or pauses, R resets, ? or F1 toggles the help and Esc closes it.

use egui::Ui;

use crate::app::action::Action;

/// The shortcuts pressed this frame, as actions (none while a text field has the keyboard).
pub fn shortcuts(ui: &Ui) -> Vec<Action> {
    if ui.ctx().egui_wants_keyboard_input() {
        return Vec::new();
    }
    let (space, r, help, esc) = ui.input_mut(|i| {
        (
            i.consume_key(egui::Modifiers::NONE, egui::Key::Space),
            i.consume_key(egui::Modifiers::NONE, egui::Key::R),
            i.consume_key(egui::Modifiers::NONE, egui::Key::F1)
                || i.consume_key(egui::Modifiers::SHIFT, egui::Key::Questionmark)
                || i.consume_key(egui::Modifiers::NONE, egui::Key::Questionmark),
            i.key_pressed(egui::Key::Escape),
        )
    });
    let keys = [
        (help, Action::ToggleHelp),
        (esc, Action::CloseHelp),
        (space, Action::TogglePause),
        (r, Action::Reset),
    ];
    keys.into_iter().filter(|(pressed, _)| *pressed).map(|(_, a)| a).collect()
}
