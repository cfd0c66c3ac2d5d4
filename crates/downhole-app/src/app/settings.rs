//! The app's small groups of state besides the lab and the map: how things are shown
//! ([`DisplaySettings`]), what this session has to tell the user ([`Session`]) and how fast
//! the frames run ([`FrameStats`]).

use std::collections::BTreeMap;

use crate::state::saved::Prefs;
use crate::units::Units;
use crate::views::{CrossOptions, Projection};

/// How things are shown: nothing here changes the physics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplaySettings {
    /// Display units.
    pub units: Units,
    /// Dark theme.
    pub dark: bool,
    /// Projector mode (larger zoom).
    pub projector: bool,
    /// Touch-sized controls (a touch screen was used, or the screen is narrow).
    pub touch: bool,
    /// Projection of the phase portrait.
    pub projection: Projection,
    /// Cross-section options.
    pub cross: CrossOptions,
    /// Trace window (s).
    pub trace_window_s: f64,
    /// Which traces are drawn.
    pub trace_set: crate::views::TraceSet,
    /// The help window (shortcuts) is open.
    pub show_help: bool,
}

impl Default for DisplaySettings {
    fn default() -> Self {
        Self {
            units: Units::Si,
            dark: true,
            projector: false,
            touch: false,
            projection: Projection::Orbit,
            cross: CrossOptions::default(),
            trace_window_s: 10.0,
            trace_set: crate::views::TraceSet::All,
            show_help: false,
        }
    }
}

impl DisplaySettings {
    /// The preferences kept with the saved settings.
    pub fn prefs(&self) -> Prefs {
        Prefs { units: self.units, dark: self.dark, projector: self.projector }
    }

    /// Take the saved preferences.
    pub fn set_prefs(&mut self, p: Prefs) {
        self.units = p.units;
        self.dark = p.dark;
        self.projector = p.projector;
    }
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
