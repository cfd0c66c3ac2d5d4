//! The user's display preferences: the desktop app asks no one, so all are off.

use crate::platform::a11y::UserPrefs;

/// All preferences off.
pub fn user_prefs() -> UserPrefs {
    UserPrefs::default()
}
