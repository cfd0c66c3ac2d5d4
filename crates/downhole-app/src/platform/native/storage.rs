//! Saved settings in the desktop app: none (the web app keeps them in browser storage).

use crate::state::saved::Saved;

/// Write the settings to browser storage (web only: nothing here).
pub fn store_settings(_saved: &Saved) {}

/// Keep the lesson progress (the desktop app keeps it for this run only).
pub fn store_progress(_json: &str) -> crate::lessons::Keeping {
    crate::lessons::Keeping::ThisVisit
}

/// The lesson progress kept from before (none in the desktop app).
pub fn load_progress() -> (Option<String>, crate::lessons::Keeping) {
    (None, crate::lessons::Keeping::ThisVisit)
}
