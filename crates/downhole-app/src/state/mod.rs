//! The app's state that is plain data, shared with the outside or kept across sessions: the
//! URL query ([`url`]), the settings saved in the browser ([`saved`]), and the status and
//! command queue of the JS API ([`status`], [`shared`]). No drawing and no platform code:
//! everything here is tested natively.

pub mod fuzz_bodies;
pub mod saved;
pub mod shared;
pub mod status;
pub mod url;
