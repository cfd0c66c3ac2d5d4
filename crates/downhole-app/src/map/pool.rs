//! The one interface of the pools that compute a map's cells away from the UI thread: Web
//! Workers on the web, threads in the desktop app (both in `crate::platform`). Once per frame
//! the map panel calls [`CellPool::pump`], which hands the finished cells to the
//! [`RegimeMap`] and queues its waiting cells; without a pool (or with none of its
//! computers left) the cells are computed on the UI thread within a frame budget.

use crate::map::model::RegimeMap;

/// A pool of computers of map cells.
pub trait CellPool: std::fmt::Debug {
    /// Computers still usable (started, not failed).
    fn alive(&self) -> usize;

    /// Hand the finished cells to `map` and queue its waiting cells. Call once per frame.
    /// A cancelled or replaced map has a new generation: the pool then drops the cells it
    /// queued for the old one.
    fn pump(&mut self, map: &mut RegimeMap);
}

/// Starts a pool of `n` computers: `None` for 0, or when the platform cannot start any.
pub type StartPool = fn(n: usize) -> Option<Box<dyn CellPool>>;

/// A wall clock in seconds (the platform's).
pub type Clock = fn() -> f64;
