//! The web app's side of [`crate::platform`]: the `performance.now()` clock, downloads, the
//! page address, browser storage, the regime map's cells on Web Workers, the page's entry
//! point (start, error page, panic watch) and the whole JS API (`window.downhole`).

pub mod case_input;
pub mod clock;
mod download;
pub mod embed;
pub mod entry;
pub mod js_api;
mod page;
mod prefs;
pub mod storage;
pub mod workers;

pub use case_input::{open_case_file, receive_dropped, take_opened};
pub use clock::now_s;
pub use download::save_file;
pub use entry::{MakeApp, Startup, start};
pub use page::{replace_url_query, share_url};
pub use prefs::user_prefs;
pub use storage::{load_progress, store_progress, store_settings};
pub use workers::{MapWorkers, start_cell_pool};
