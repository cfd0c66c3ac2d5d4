//! Yielding the CPU to the regime map: while the map's cells are computed on Web Workers
//! (or desktop threads), the live view's frames are spaced out so that drawing them takes at
//! most [`FRAME_SHARE`] of the time, and the screen says so. On a weak GPU or a software
//! renderer a frame can cost 0.3–0.5 s of CPU; redrawing flat out would take the cores the
//! workers need (issue 13: the standard map took 97 s instead of 15 s that way).
//!
//! The cost of a frame is measured as the time from one frame's start to the next one's,
//! less the wait this module asked for: the UI, the physics and the rendering together. The
//! wait is `cost × (1/FRAME_SHARE − 1)`, within [`MIN_WAIT_S`] and [`MAX_WAIT_S`]. A map
//! computed on the UI thread (no workers) is not yielded to: its cells are computed in the
//! frames.

/// Share of the time the live view may take while a map computes off the UI thread.
pub const FRAME_SHARE: f64 = 0.2;
/// The shortest wait between frames while yielding (s): at most 20 frames/s.
pub const MIN_WAIT_S: f64 = 0.05;
/// The longest wait between frames while yielding (s), so the view still moves.
pub const MAX_WAIT_S: f64 = 2.0;

/// The frame spacing while a map computes; see the module documentation.
#[derive(Clone, Copy, Debug, Default)]
pub struct LiveYield {
    /// Start of the previous frame (s, the app's clock).
    last_start: Option<f64>,
    /// The wait asked for after the previous frame (s).
    last_wait: f64,
    /// Smoothed cost of a frame (s).
    cost_s: f64,
    /// Whether the last frame yielded.
    active: bool,
}

impl LiveYield {
    /// Note the start of a frame at `now` (s): measures the previous frame's cost.
    pub fn frame_start(&mut self, now: f64) {
        if let Some(t) = self.last_start {
            let interval = now - t;
            // A frame brought forward by input (or the first after a pause) says nothing
            // about the cost; skip it.
            if interval >= self.last_wait && interval < 10.0 {
                let cost = interval - self.last_wait;
                self.cost_s += 0.3 * (cost - self.cost_s);
            }
        }
        self.last_start = Some(now);
    }

    /// The wait before the next frame (s): 0 unless `map_off_thread` (a map computes on
    /// workers or threads), then the spacing that keeps the live view to [`FRAME_SHARE`].
    pub fn next_wait(&mut self, map_off_thread: bool) -> f64 {
        self.active = map_off_thread;
        self.last_wait = if map_off_thread {
            (self.cost_s * (1.0 / FRAME_SHARE - 1.0)).clamp(MIN_WAIT_S, MAX_WAIT_S)
        } else {
            0.0
        };
        self.last_wait
    }

    /// Whether the live view is yielding to a map now.
    pub fn active(&self) -> bool {
        self.active
    }

    /// The live view's frame rate while yielding (frames/s).
    pub fn fps(&self) -> f64 {
        1.0 / (self.cost_s + self.last_wait).max(1e-3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frames that cost 0.4 s of CPU are spaced by 4 × 0.4 s, capped at MAX_WAIT_S, so the
    /// live view takes at most a fifth of the time; cheap frames wait at least MIN_WAIT_S.
    #[test]
    fn the_wait_keeps_the_live_view_to_its_share() {
        let mut y = LiveYield::default();
        let mut t = 0.0;
        for _ in 0..40 {
            y.frame_start(t);
            let wait = y.next_wait(true);
            t += 0.4 + wait; // the frame costs 0.4 s, then the wait
        }
        assert!((y.cost_s - 0.4).abs() < 1e-3, "{}", y.cost_s);
        assert!((y.next_wait(true) - 1.6).abs() < 1e-3);
        assert!(y.active());
        let share = y.cost_s / (y.cost_s + y.last_wait);
        assert!((share - FRAME_SHARE).abs() < 1e-3, "{share}");

        let mut cheap = LiveYield::default();
        let mut t = 0.0;
        for _ in 0..40 {
            cheap.frame_start(t);
            t += 0.002 + cheap.next_wait(true);
        }
        assert_eq!(cheap.next_wait(true), MIN_WAIT_S);
        let mut slow = LiveYield { cost_s: 3.0, ..LiveYield::default() };
        assert_eq!(slow.next_wait(true), MAX_WAIT_S);
    }

    /// Without a map off the UI thread nothing waits, and a frame brought forward by input
    /// does not lower the measured cost.
    #[test]
    fn no_map_no_wait_and_early_frames_are_not_costs() {
        let mut y = LiveYield::default();
        assert_eq!(y.next_wait(false), 0.0);
        assert!(!y.active());
        let mut y = LiveYield { cost_s: 0.4, ..LiveYield::default() };
        y.frame_start(0.0);
        let wait = y.next_wait(true);
        y.frame_start(0.1); // input woke it before the wait was over
        assert_eq!(y.cost_s, 0.4);
        assert!(wait > 0.1);
    }
}
