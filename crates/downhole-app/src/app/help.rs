//! The help window: the keyboard shortcuts, how to use the lab, and what a screen reader
//! finds.

use egui::{RichText, vec2};

use crate::app::action::Action;

/// The keyboard shortcuts, shown in the help window.
pub const SHORTCUTS: [(&str, &str); 9] = [
    ("Space", "play / pause"),
    ("R", "reset to t = 0"),
    ("?  or  F1", "this help (Esc closes it)"),
    ("Tab / Shift+Tab", "move between the controls, top bar first, then the panel"),
    ("Enter", "press the focused button, open the focused menu, pick the focused item"),
    ("Left / Right", "move the focused slider one step"),
    ("Esc", "close the help or a menu, leave a text field"),
    ("Ctrl + / Ctrl -", "zoom (or use Projector)"),
    ("Screen reader", "controls, state and metrics are in the page; state changes are spoken"),
];

/// Draw the help window; returns [`Action::CloseHelp`] when it was closed.
pub fn help_window(ctx: &egui::Context) -> Option<Action> {
    let mut open = true;
    egui::Window::new("Help")
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, vec2(0.0, 0.0))
        .show(ctx, |ui| {
            ui.label(RichText::new("Keyboard shortcuts").strong());
            egui::Grid::new("shortcuts").num_columns(2).spacing([24.0, 6.0]).show(ui, |ui| {
                for (k, what) in SHORTCUTS {
                    ui.label(RichText::new(k).monospace().strong());
                    ui.label(what);
                    ui.end_row();
                }
            });
            ui.add_space(6.0);
            ui.label(
                "Move the sliders on the right and watch the cross-section: the state \
                 label and its explanation change with the motion. Units: SI or Field \
                 (oilfield) in the top bar; Projector makes everything larger. In the \
                 browser a screen reader reads every control, the state and the metrics, \
                 and a one-line summary of each plot; a new state is announced once it has \
                 held for 2 s of simulated time. The focused control has an orange ring.",
            );
        });
    (!open).then_some(Action::CloseHelp)
}
