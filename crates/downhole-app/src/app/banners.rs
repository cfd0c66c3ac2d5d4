//! The banners above the play area: the numerical failure that stopped the run (what
//! happened, the model's likely cause, and Reset) and the notices (URL, parameter and saved
//! settings problems) with Dismiss.

use egui::{Color32, RichText, Ui};

use crate::app::action::Action;
use crate::colors;

/// Banner fill colour of a numerical failure.
pub const FAILURE_FILL: Color32 = Color32::from_rgb(0x5a, 0x1e, 0x14);
/// Banner text colour of a numerical failure.
pub const FAILURE_TEXT: Color32 = Color32::from_rgb(0xff, 0xe0, 0xd0);
/// Notice text colour on the light theme (the notice yellow is too pale there).
pub const NOTICE_TEXT_LIGHT: Color32 = Color32::from_rgb(0x80, 0x50, 0);

/// The banner of a numerical failure `why` that stopped the run at `t` (s): what happened,
/// the model's likely cause, and Reset.
pub fn failure_banner(ui: &mut Ui, why: &str, t: f64) -> Option<Action> {
    let mut action = None;
    let frame = egui::Frame::new().fill(FAILURE_FILL).inner_margin(8.0);
    egui::Panel::top("numerical_failure").frame(frame).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!("Simulation stopped at t = {t:.3} s: numerical failure."))
                    .color(FAILURE_TEXT)
                    .strong()
                    .size(17.0),
            );
            ui.label(RichText::new(format!("Likely cause: {why}.")).color(FAILURE_TEXT));
            ui.label(
                RichText::new("Change the parameters if needed, then Reset and Play.")
                    .color(FAILURE_TEXT),
            );
            if ui
                .button(RichText::new("Reset").strong())
                .on_hover_text("Back to t = 0 with the same parameters")
                .clicked()
            {
                action = Some(Action::Reset);
            }
        });
    });
    action
}

/// The notices banner (on the `dark` theme or not); returns [`Action::DismissNotices`] when
/// dismissed.
pub fn notices_banner(ui: &mut Ui, notices: &[String], dark: bool) -> Option<Action> {
    let mut action = None;
    egui::Panel::top("notices").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Notice:").color(colors::NOTICE).strong());
            ui.vertical(|ui| {
                for n in notices {
                    let colour = if dark { colors::NOTICE } else { NOTICE_TEXT_LIGHT };
                    ui.label(RichText::new(n).color(colour));
                }
            });
            if ui.button("Dismiss").clicked() {
                action = Some(Action::DismissNotices);
            }
        });
    });
    action
}
