//! The look of the app: dark or light theme, the text sizes, touch-sized controls and the
//! projector's zoom, applied to egui's context only when they change.

use egui::vec2;

use crate::app::settings::DisplaySettings;

/// Zoom factor of the projector mode: 1280×720 then lays out as 1024×576 points, still the
/// wide layout (above [`crate::app::layout::NARROW_WIDTH`]) with the traces readable
/// (checked by a snapshot).
pub const PROJECTOR_ZOOM: f32 = 1.25;
/// Row height of the controls on a touch screen or a narrow screen (points).
pub const TOUCH_ROW_HEIGHT: f32 = 40.0;

/// The style last applied: (dark, projector, touch).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Theme {
    applied: Option<(bool, bool, bool)>,
}

impl Theme {
    /// Apply the theme, text sizes and zoom of `s` to `ctx`, unless already done.
    pub fn apply(&mut self, ctx: &egui::Context, s: &DisplaySettings) {
        let key = (s.dark, s.projector, s.touch);
        if self.applied == Some(key) {
            return;
        }
        self.applied = Some(key);
        ctx.set_theme(if s.dark { egui::Theme::Dark } else { egui::Theme::Light });
        let touch = s.touch;
        ctx.all_styles_mut(|s| {
            use egui::{FontFamily, FontId, TextStyle};
            s.text_styles = [
                (TextStyle::Small, FontId::new(12.5, FontFamily::Proportional)),
                (TextStyle::Body, FontId::new(15.5, FontFamily::Proportional)),
                (TextStyle::Button, FontId::new(15.5, FontFamily::Proportional)),
                (TextStyle::Heading, FontId::new(21.0, FontFamily::Proportional)),
                (TextStyle::Monospace, FontId::new(14.5, FontFamily::Monospace)),
            ]
            .into();
            s.spacing.slider_width = 150.0;
            s.spacing.interact_size.y = 26.0;
            s.spacing.button_padding = vec2(8.0, 4.0);
            if touch {
                // A finger needs about 9 mm: taller rows, fatter slider handles and rails.
                s.spacing.interact_size.y = TOUCH_ROW_HEIGHT;
                s.spacing.button_padding = vec2(12.0, 9.0);
                s.spacing.item_spacing.y = 8.0;
                s.spacing.slider_rail_height = 10.0;
            }
        });
        ctx.set_zoom_factor(if s.projector { PROJECTOR_ZOOM } else { 1.0 });
    }
}
