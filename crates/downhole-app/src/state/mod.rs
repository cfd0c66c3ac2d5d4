//! The app's state that is plain data, shared with the outside or kept across sessions: the
//! status and command queue of the JS API ([`status`], [`shared`]), and the URL query
//! ([`url`]) and the settings saved in the browser ([`saved`]), which live in the
//! `downhole-settings` crate (parsed, fuzzed and mutation-tested there without egui) and are
//! re-exported here under the paths the app uses. No drawing and no platform code:
//! everything here is tested natively.

pub use downhole_settings::{saved, url};
pub mod shared;
pub mod status;
