//! Yielding the CPU to the regime map: while the map's cells are computed on Web Workers
//! (or desktop threads), the live view draws one frame every [`MAP_FRAME_INTERVAL_S`], and
//! the map window says so. A map computed on the UI thread (no workers) is not yielded to:
//! its cells are computed in the frames.
//!
//! A fixed interval, not one measured from the frame's cost: the page cannot see what its
//! frames cost the browser (the measurements: `benchmarks/README.md`, "The live view while a
//! map computes"). The live physics keeps going between frames: each frame steps up to its
//! time budget.

/// The live view's frame interval while a map computes off the UI thread (s).
pub const MAP_FRAME_INTERVAL_S: f64 = 2.0;

impl crate::app::DownholeApp {
    /// Whether the live view yields to a map now: a map computes on workers or threads (not
    /// on the UI thread), and the frames follow the clock (not a test's fixed steps).
    pub fn yields_to_map(&self) -> bool {
        self.map.is_running() && self.map.workers() > 0 && self.fixed_steps.is_none()
    }

    /// The wait before the next frame (s): [`MAP_FRAME_INTERVAL_S`] while yielding, else 0.
    pub fn next_frame_wait(&self) -> f64 {
        if self.yields_to_map() { MAP_FRAME_INTERVAL_S } else { 0.0 }
    }
}

/// The live view's frame rate while yielding (frames/s).
pub const YIELD_FPS: f64 = 1.0 / MAP_FRAME_INTERVAL_S;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::{AppOptions, DownholeApp};

    /// Without a map nothing waits; a test's fixed steps never wait either.
    #[test]
    fn no_map_no_wait() {
        let ctx = egui::Context::default();
        let app = DownholeApp::new(&ctx, AppOptions::default());
        assert!(!app.yields_to_map());
        assert_eq!(app.next_frame_wait(), 0.0);
        assert_eq!(YIELD_FPS, 0.5);
    }
}
