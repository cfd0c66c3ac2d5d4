//! The regime map: a grid over two operating parameters classified cell by cell
//! ([`model`], the computation), the panel's state kept in the app ([`panel`]), the window
//! that draws it and returns the user's requests ([`window`], [`grid`], [`legend`],
//! [`palette`]), and the one interface of the pools that compute cells away from the UI
//! thread ([`pool`]; the Web Worker and thread pools themselves are in `crate::platform`).
//! The grids, the palette and the worker protocol are the `downhole-map` crate's.

pub mod grid;
pub mod legend;
pub mod model;
pub mod palette;
pub mod panel;
pub mod pool;
pub mod window;

pub use model::{CellResult, RegimeMap};
pub use panel::{MAP_BUDGET_S, MapPanel};
pub use pool::CellPool;
pub use window::{MapAction, MapWindowOutput};
