//! The look of the app: dark or light theme, the text sizes, touch-sized controls, the
//! projector's zoom, a focus ring that shows, and the user's display preferences
//! ([`crate::platform::user_prefs`]: the high-contrast look for `prefers-contrast: more`,
//! still trails for `prefers-reduced-motion`), applied to egui's context only when they
//! change.

use egui::{Color32, Stroke, vec2};

use crate::app::settings::DisplaySettings;
use crate::platform::{self, a11y::UserPrefs};

/// Zoom factor of the projector mode: 1280×720 then lays out as 1024×576 points, still the
/// wide layout (above [`crate::app::layout::NARROW_WIDTH`]) with the traces readable
/// (checked by a snapshot).
pub const PROJECTOR_ZOOM: f32 = 1.25;
/// Row height of the controls on a touch screen or a narrow screen (points).
pub const TOUCH_ROW_HEIGHT: f32 = 40.0;
/// The keyboard focus ring (and the pressed look): a 2-point outline in this colour, which
/// stands out on both themes (about 8:1 on the dark panel, 3.6:1 on the light one).
pub const FOCUS_RING: Color32 = Color32::from_rgb(0xFF, 0xB0, 0x00);

/// The style last applied: (dark, projector, touch) and the user's preferences.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Theme {
    applied: Option<(bool, bool, bool, UserPrefs)>,
    /// The user's preferences (read once from the platform, or set by a test).
    prefs: Option<UserPrefs>,
}

impl Theme {
    /// A theme with these preferences instead of the platform's (tests).
    pub fn with_prefs(prefs: UserPrefs) -> Self {
        Self { applied: None, prefs: Some(prefs) }
    }

    /// Apply the theme, text sizes and zoom of `s` to `ctx` (touch-sized controls with
    /// `touch`), unless already done.
    pub fn apply(&mut self, ctx: &egui::Context, s: &DisplaySettings, touch: bool) {
        let prefs = *self.prefs.get_or_insert_with(platform::user_prefs);
        let key = (s.dark, s.projector, touch, prefs);
        if self.applied == Some(key) {
            return;
        }
        self.applied = Some(key);
        ctx.set_theme(if s.dark { egui::Theme::Dark } else { egui::Theme::Light });
        crate::views::set_reduced_motion(ctx, prefs.reduced_motion);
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
            // egui draws the focused widget with its "active" look: make it a ring.
            s.visuals.widgets.active.bg_stroke = Stroke::new(2.0, FOCUS_RING);
            s.visuals.widgets.active.expansion = 1.0;
            if prefs.reduced_motion {
                s.animation_time = 0.0;
            }
        });
        if prefs.more_contrast {
            ctx.style_mut_of(egui::Theme::Dark, |s| high_contrast(&mut s.visuals, true));
            ctx.style_mut_of(egui::Theme::Light, |s| high_contrast(&mut s.visuals, false));
        }
        ctx.set_zoom_factor(if s.projector { PROJECTOR_ZOOM } else { 1.0 });
    }
}

/// The high-contrast look: black or white backgrounds, text and outlines in the opposite,
/// every control outlined, slider rails a mid grey.
pub fn high_contrast(v: &mut egui::Visuals, dark: bool) {
    let (bg, fg) =
        if dark { (Color32::BLACK, Color32::WHITE) } else { (Color32::WHITE, Color32::BLACK) };
    v.override_text_color = Some(fg);
    v.panel_fill = bg;
    v.window_fill = bg;
    v.extreme_bg_color = bg;
    v.faint_bg_color = bg;
    v.window_stroke = Stroke::new(2.0, fg);
    v.hyperlink_color = fg;
    v.selection.stroke = Stroke::new(2.0, fg);
    let w = &mut v.widgets;
    for look in [&mut w.noninteractive, &mut w.inactive, &mut w.hovered, &mut w.open] {
        look.fg_stroke = Stroke::new(1.5, fg);
        look.bg_stroke = Stroke::new(1.5, fg);
    }
    w.noninteractive.bg_stroke = Stroke::new(1.0, fg);
    // Buttons on the panel's own black or white; slider rails and check boxes (the strong
    // fill) a grey that stands out from both the panel and the text.
    w.inactive.weak_bg_fill = bg;
    w.inactive.bg_fill = Color32::from_gray(if dark { 110 } else { 125 });
    w.active.fg_stroke = Stroke::new(2.0, fg);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_preferences_are_applied() {
        let ctx = egui::Context::default();
        let mut plain = Theme::with_prefs(UserPrefs::default());
        plain.apply(&ctx, &DisplaySettings::default(), false);
        assert!(!crate::views::reduced_motion(&ctx));
        let dark_panel = ctx.style_of(egui::Theme::Dark).visuals.panel_fill;
        assert_ne!(dark_panel, Color32::BLACK, "the plain look is not the high-contrast one");

        let ctx = egui::Context::default();
        let prefs = UserPrefs { reduced_motion: true, more_contrast: true };
        Theme::with_prefs(prefs).apply(&ctx, &DisplaySettings::default(), false);
        assert!(crate::views::reduced_motion(&ctx), "the trails stand still");
        assert!(ctx.global_style().animation_time <= 0.0, "no egui animations");
        for (theme, bg, fg) in [
            (egui::Theme::Dark, Color32::BLACK, Color32::WHITE),
            (egui::Theme::Light, Color32::WHITE, Color32::BLACK),
        ] {
            let v = ctx.style_of(theme).visuals.clone();
            assert_eq!((v.panel_fill, v.override_text_color), (bg, Some(fg)), "{theme:?}");
            let rail = v.widgets.inactive.bg_fill;
            assert!(rail != bg && rail != fg, "the slider rail shows on {theme:?}");
        }
        assert_eq!(
            ctx.style_of(egui::Theme::Dark).visuals.widgets.active.bg_stroke.color,
            FOCUS_RING
        );
    }
}
