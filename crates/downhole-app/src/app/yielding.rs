//! Yielding the CPU to the regime map: while the map's cells are computed on Web Workers
//! (or desktop threads), the live view draws one frame every [`MAP_FRAME_INTERVAL_S`], and
//! the map window says so. A map computed on the UI thread (no workers) is not yielded to:
//! its cells are computed in the frames.
//!
//! Why a fixed interval and not one measured from the frame's cost: with Chromium's default
//! flags the page draws WebGL2 through ANGLE on SwiftShader's Vulkan, and the rendering runs
//! in the GPU process after the frame has returned, at a higher priority than the page's
//! workers: about 0.9 CPU-seconds per frame, none of it visible to the page's clock. Measured
//! on the 2-core test machine (standard map, 2 workers, `tests/e2e/measure_yield_probe.js`):
//! redrawing at 1.6 frames/s the map took 60–69 s, at 1 frame/s 32 s, at one frame every 2 s
//! 9.5–11.5 s, against 13–15 s under the SwiftShader-GL flags of the e2e tests (issue 13).
//! The live physics keeps going between frames: each frame steps up to its time budget.

/// The live view's frame interval while a map computes off the UI thread (s).
pub const MAP_FRAME_INTERVAL_S: f64 = 2.0;

/// Whether the live view yields to a map now, and so how long the next frame waits.
#[derive(Clone, Copy, Debug, Default)]
pub struct LiveYield {
    /// Whether the last frame yielded.
    active: bool,
}

impl LiveYield {
    /// The wait before the next frame (s): [`MAP_FRAME_INTERVAL_S`] while `map_off_thread`
    /// (a map computes on workers or threads), else 0.
    pub fn next_wait(&mut self, map_off_thread: bool) -> f64 {
        self.active = map_off_thread;
        if map_off_thread { MAP_FRAME_INTERVAL_S } else { 0.0 }
    }

    /// Whether the live view is yielding to a map now.
    pub fn active(&self) -> bool {
        self.active
    }

    /// The live view's frame rate while yielding (frames/s).
    pub fn fps(&self) -> f64 {
        1.0 / MAP_FRAME_INTERVAL_S
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// While a map computes off the UI thread the next frame waits the interval; without one
    /// nothing waits, and the yielding state follows the map.
    #[test]
    fn the_live_view_waits_only_while_a_map_computes_off_thread() {
        let mut y = LiveYield::default();
        assert_eq!(y.next_wait(false), 0.0);
        assert!(!y.active());
        assert_eq!(y.next_wait(true), MAP_FRAME_INTERVAL_S);
        assert!(y.active());
        assert_eq!(y.fps(), 0.5);
        assert_eq!(y.next_wait(false), 0.0);
        assert!(!y.active(), "the map is done: full rate again");
    }
}
