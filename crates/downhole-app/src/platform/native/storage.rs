//! Saved settings in the desktop app: none (the web app keeps them in browser storage).

use crate::state::saved::Saved;

/// Write the settings to browser storage (web only: nothing here).
pub fn store_settings(_saved: &Saved) {}
