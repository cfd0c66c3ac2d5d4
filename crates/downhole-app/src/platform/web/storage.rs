//! The saved settings in browser storage (`localStorage["downhole.v1"]`, format in
//! [`crate::state::saved`]): written when they change, read at start when the URL has no
//! parameters. An unreadable entry is removed and a notice says the defaults are used.

use crate::state::saved::{self, Prefs, STORAGE_KEY, Saved};
use crate::state::url::to_query_with_well;

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// Write the saved settings (errors such as a full or disabled storage are ignored).
pub fn store_settings(saved: &Saved) {
    if let Some(s) = storage() {
        let _ = s.set_item(STORAGE_KEY, &saved::to_json(saved));
    }
}

/// The saved settings to start with, when the URL has no parameters: `(query, prefs)` for a
/// readable entry; an unreadable one is removed and its notice pushed to `notices`.
pub fn restore_settings(notices: &mut Vec<String>) -> Option<(String, Prefs)> {
    let s = storage()?;
    let text = s.get_item(STORAGE_KEY).ok().flatten()?;
    match saved::parse(&text) {
        Ok(saved) => Some((to_query_with_well(&saved.params, saved.well.as_ref()), saved.prefs)),
        Err(why) => {
            log::warn!("saved settings ignored: {why}");
            let _ = s.remove_item(STORAGE_KEY);
            notices.push(saved::notice(&why));
            None
        }
    }
}

/// Keep the lesson progress in browser storage; where storage is refused (an embedded page,
/// private mode) it stays in memory for this visit, and the lesson panel says so.
pub fn store_progress(json: &str) -> crate::lessons::Keeping {
    match storage().map(|s| s.set_item(crate::lessons::PROGRESS_KEY, json)) {
        Some(Ok(())) => crate::lessons::Keeping::Browser,
        _ => crate::lessons::Keeping::ThisVisit,
    }
}

/// The lesson progress kept in browser storage, and whether storage can be used.
pub fn load_progress() -> (Option<String>, crate::lessons::Keeping) {
    match storage() {
        Some(s) => match s.get_item(crate::lessons::PROGRESS_KEY) {
            Ok(v) => (v, crate::lessons::Keeping::Browser),
            Err(_) => (None, crate::lessons::Keeping::ThisVisit),
        },
        None => (None, crate::lessons::Keeping::ThisVisit),
    }
}
