//! Everything that differs between the desktop app (`native`) and the web page (`web`),
//! behind one set of names: the wall clock ([`now_s`]), saving an export ([`save_file`]), opening a case file
//! ([`open_case_file`], [`receive_dropped`], [`take_opened`]: the file input on the web,
//! the system's dialog natively), the
//! link that restores the parameters ([`share_url`]) and keeping the page address in step
//! ([`replace_url_query`]), writing the saved settings ([`store_settings`]), and starting
//! the pool that computes the regime map's cells ([`start_cell_pool`]: threads natively, Web
//! Workers on the web), the user's display preferences ([`user_prefs`]) and what is said to
//! assistive technology ([`a11y`]). The web side also holds the page's entry point, the
//! whole JS API and the DOM mirror of the accessibility tree (the `egui-dom-a11y` crate).
//!
//! This is the only module that asks which platform it is built for.

pub mod a11y;

/// A case file the user opened (file picker, dialog): its name and its text, or why it
/// could not be read.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenedFile {
    /// The file's name (its extension gives the format).
    pub name: String,
    /// Its text, or the error reading it.
    pub text: Result<String, String>,
}

#[cfg(not(target_arch = "wasm32"))]
pub mod native;
#[cfg(not(target_arch = "wasm32"))]
pub use native::{
    load_progress, now_s, open_case_file, receive_dropped, replace_url_query, save_file, share_url,
    start_cell_pool, store_progress, store_settings, take_opened, user_prefs,
};

#[cfg(target_arch = "wasm32")]
pub mod web;
#[cfg(target_arch = "wasm32")]
pub use web::{
    load_progress, now_s, open_case_file, receive_dropped, replace_url_query, save_file, share_url,
    start_cell_pool, store_progress, store_settings, take_opened, user_prefs,
};
