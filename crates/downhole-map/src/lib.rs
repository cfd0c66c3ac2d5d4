//! # downhole-map
//!
//! The regime map, without any UI: the standard grids ([`grid`]), the colour of each state
//! ([`palette`]), one cell's computation ([`cell`]) and the message protocol of the Web
//! Workers that compute cells off the UI thread ([`protocol`]). `no_std` (with `alloc`), so
//! the worker's wasm module holds only the model and this crate.
//!
//! ## Worker protocol
//!
//! The app ([`downhole-app`]'s `platform/web/workers.rs`) starts one Web Worker per core. Each worker
//! loads this crate's binary (a small wasm module with the model only) and then answers one
//! [`CellJob`] at a time with one [`CellReply`]:
//!
//! - on start the worker posts the text [`READY`];
//! - a job is a `Float64Array`: `[generation, cell, cell_s, rtol, value_1, …, value_n]`, the
//!   parameter values in the order of [`downhole_model::PARAM_SPECS`] (exact, no text);
//! - a reply is text: `ok <generation> <cell> <lateral> <torsional>` (indices into
//!   [`downhole_model::LateralState::ALL`] and [`downhole_model::TorsionalState::ALL`]) or `err <generation> <cell> <message>`.
//!
//! The generation lets the app drop replies for a map it has since cancelled or replaced.
//! A cell is classified exactly like a row of `downhole sweep`: one adaptive run of `cell_s`
//! simulated seconds, metrics over its second half.
//!
//! [`downhole-app`]: https://example.invalid/downhole

#![cfg_attr(not(test), no_std)]

extern crate alloc;

pub mod cell;
pub mod grid;
pub mod palette;
pub mod protocol;

pub use cell::{CellOutcome, CellRun, classify_cell};
pub use grid::{Axis, CELL_TIMES_S, DEFAULT_CELL_S, MAP_RTOL, MapAxes, MapSpec, Resolution};
pub use palette::{FAILED_COLOR, LATERAL_COLORS, Rgb, lateral_color, marker_color};
pub use protocol::{CellJob, CellReply, READY};
