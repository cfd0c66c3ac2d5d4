//! Which screen the app shows: the lab or the driller's view (`?view=`, the JS API's
//! `view(name)`, the saved settings).

/// Which screen is shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ViewMode {
    /// The lab: the downhole views, the traces and every control.
    #[default]
    Lab,
    /// The driller's view: what the rig floor shows (surface trends, mud-pulse telemetry),
    /// the downhole views behind "Reveal downhole".
    Driller,
}

impl ViewMode {
    /// Every view.
    pub const ALL: [ViewMode; 2] = [Self::Lab, Self::Driller];

    /// The machine name (`?view=`, the JS API's `view(name)`).
    pub const fn id(self) -> &'static str {
        match self {
            Self::Lab => "lab",
            Self::Driller => "driller",
        }
    }

    /// The label of its button.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Lab => "Lab view",
            Self::Driller => "Driller's view",
        }
    }

    /// The view with this id.
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.id() == id)
    }
}
