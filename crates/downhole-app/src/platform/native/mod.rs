//! The desktop app's side of [`crate::platform`]: the `Instant` clock, files written to a
//! folder, a local share link, no browser storage, and the regime map's cells on threads.

mod case_dialog;
mod clock;
mod files;
mod page;
mod prefs;
mod storage;
pub mod threads;

pub use case_dialog::{open_case_file, receive_dropped, take_opened};
pub use clock::now_s;
pub use files::save_file;
pub use page::{replace_url_query, share_url};
pub use prefs::user_prefs;
pub use storage::{load_progress, store_progress, store_settings};
pub use threads::{MapThreads, start_cell_pool};
