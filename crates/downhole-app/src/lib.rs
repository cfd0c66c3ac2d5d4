//! # downhole-app
//!
//! The Downhole teaching lab: an eframe/egui app that runs natively and in the browser
//! (Trunk, WebGL2 or WebGPU). It shows what the `downhole-model` crate computes: a
//! cross-section of the hole (looking downhole, high side up, +x to the left), a phase
//! portrait, torque and speed traces, the window metrics and the motion state, with the
//! operating parameters on live sliders, and a regime map over two of them.
//!
//! Modules, from the top down (each uses only those below it; `tests/module_layers.rs`
//! checks it):
//! - [`app`]: the frame loop, the top bar, the control panel, the banners, the help window,
//!   the look; the panels return actions that the frame loop applies in one place.
//! - [`platform`]: what differs between the desktop app and the web page (clock, files,
//!   page address, browser storage, the map's thread or Web Worker pool, and on the web the
//!   entry point and the whole JS API `window.downhole`).
//! - [`map`]: the regime map: its computation, the panel's state, the window, and the
//!   interface of the pools that compute its cells.
//! - [`state`]: the status and command queue shared with the JS API, and (re-exported from
//!   the `downhole-settings` crate, which parses them without egui) the URL query and the
//!   saved settings.
//! - [`quiz`]: the crew quiz (scenarios from steady drilling, the playbook's procedures, the
//!   verdict).
//! - [`lessons`]: the guided lessons (data in `assets/lessons.toml`), their live checks and
//!   the text templates that quote numbers in the display units.
//! - [`views`]: the cross-section, phase portrait, traces, telemetry and their summaries.
//! - [`lab`] (the running experiment: stepping, trace, metrics window), [`teaching`] (what
//!   each state means, in words), [`units`] (the display units, from `downhole-settings`),
//!   [`colors`].

pub mod app;
pub mod colors;
pub mod lab;
pub mod lessons;
pub mod map;
pub mod platform;
pub mod quiz;
pub mod state;
pub mod teaching;
pub use downhole_settings::units;
pub mod views;

pub use app::{AppOptions, DownholeApp};
