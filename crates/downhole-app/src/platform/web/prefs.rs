//! The user's display preferences from the browser's media queries.

use crate::platform::a11y::UserPrefs;

/// Whether the media query `q` matches now (false when it cannot be asked).
fn matches(q: &str) -> bool {
    web_sys::window().and_then(|w| w.match_media(q).ok().flatten()).is_some_and(|m| m.matches())
}

/// `prefers-reduced-motion: reduce` and `prefers-contrast: more`.
pub fn user_prefs() -> UserPrefs {
    UserPrefs {
        reduced_motion: matches("(prefers-reduced-motion: reduce)"),
        more_contrast: matches("(prefers-contrast: more)"),
    }
}
