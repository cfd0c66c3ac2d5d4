//! The app's small groups of state besides the lab and the panels: how things are shown
//! ([`DisplaySettings`]), the screen's own state of the frame ([`UiState`]), what this
//! session has to tell the user ([`Session`]) and how fast the frames run ([`FrameStats`]).

use std::collections::BTreeMap;

use crate::state::saved::Prefs;
use crate::state::url::{MWD_FRAME_DEFAULT_S, Mwd};
use crate::units::Units;
use crate::views::{CrossOptions, Projection};

pub use downhole_settings::view::ViewMode;

/// How things are shown: nothing here changes the physics. The preferences saved with the
/// settings are [`DisplaySettings::prefs`]; the rest lasts the visit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplaySettings {
    /// Display units.
    pub units: Units,
    /// Dark theme.
    pub dark: bool,
    /// Projector mode (larger zoom).
    pub projector: bool,
    /// Projection of the phase portrait.
    pub projection: Projection,
    /// Cross-section options.
    pub cross: CrossOptions,
    /// Trace window (s).
    pub trace_window_s: f64,
    /// Which traces are drawn.
    pub trace_set: crate::views::TraceSet,
    /// Which screen is shown.
    pub view: ViewMode,
    /// In the driller's view: the downhole views are shown.
    pub revealed: bool,
    /// The units of the lab view, kept while the driller's view shows oilfield units.
    pub lab_units: Option<Units>,
    /// The frame timings (fps, physics and UI ms) are shown in the top bar.
    pub show_timings: bool,
    /// What the rig's MWD sends up to the driller's view (vibration frames, or nothing: the
    /// harder level).
    pub mwd: Mwd,
    /// The telemetry frame length (s), mirrored into the lab's [`crate::lab::Lab`]
    /// telemetry wherever it is set.
    pub mwd_frame_s: u32,
}

impl Default for DisplaySettings {
    fn default() -> Self {
        Self {
            units: Units::Si,
            dark: true,
            projector: false,
            projection: Projection::Orbit,
            cross: CrossOptions::default(),
            trace_window_s: 10.0,
            trace_set: crate::views::TraceSet::All,
            view: ViewMode::Lab,
            revealed: false,
            lab_units: None,
            show_timings: false,
            mwd: Mwd::default(),
            mwd_frame_s: MWD_FRAME_DEFAULT_S,
        }
    }
}

impl DisplaySettings {
    /// The preferences kept with the saved settings.
    pub fn prefs(&self) -> Prefs {
        Prefs {
            units: self.units,
            dark: self.dark,
            projector: self.projector,
            mwd: self.mwd,
            mwd_frame_s: self.mwd_frame_s,
        }
    }

    /// Switch to `view`: the driller's view starts with the downhole hidden and in oilfield
    /// units (the lab view's units come back when leaving it).
    pub fn set_view(&mut self, view: ViewMode) {
        if view == self.view {
            return;
        }
        match view {
            ViewMode::Driller => {
                self.lab_units = Some(self.units);
                self.units = Units::Field;
                self.revealed = false;
            }
            ViewMode::Lab => {
                if let Some(u) = self.lab_units.take() {
                    self.units = u;
                }
            }
        }
        self.view = view;
    }

    /// Take the saved preferences.
    pub fn set_prefs(&mut self, p: Prefs) {
        self.units = p.units;
        self.dark = p.dark;
        self.projector = p.projector;
        self.mwd = p.mwd;
        self.mwd_frame_s = p.mwd_frame_s;
    }
}

/// The screen's own state, set by the frame or a click and never saved: how the controls are
/// sized, and what is open.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UiState {
    /// Touch-sized controls (a touch screen was used, or the screen is narrow), set every
    /// frame.
    pub touch: bool,
    /// On a narrow screen: the top bar's menu is open.
    pub menu_open: bool,
    /// The help window (shortcuts) is open.
    pub show_help: bool,
}

/// What this session has to tell the user, and the preset it started from.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Session {
    /// Selected preset (kept after the user changed parameters off it: shown as changed).
    pub preset: Option<&'static str>,
    /// Notices shown in the banner (URL and parameter problems).
    pub notices: Vec<String>,
    /// Last error per parameter from the advanced panel or the sliders.
    pub param_errors: BTreeMap<&'static str, String>,
    /// Last status line of an action (export, share).
    pub action_note: String,
}

/// Frame timing, smoothed (wall-clock figures stay 0 in test mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Frames rendered.
    pub frames: u64,
    /// Smoothed frames per second.
    pub fps: f64,
    /// Smoothed real-time factor.
    pub realtime_factor: f64,
    /// Smoothed physics time per frame (ms).
    pub physics_ms: f64,
    /// Smoothed UI time per frame (ms), without rendering.
    pub ui_ms: f64,
}
