//! The windows being filled, in a ring, and the cheap running sums the settled tests
//! compare first.

use crate::dynamics::Sample;
use crate::metrics::MetricsWindow;
use crate::metrics::{BIT_STICK_THRESHOLD, Metrics};
use crate::settle::tolerances::*;

/// What a window holds that is cheap to keep as samples arrive: the bit speed's sum and
/// extremes, the pipe torque's sum, the times of the first and last samples. The settled
/// tests compare these first and summarise the windows' metrics (a sort of the contact
/// angles) only for pairs that pass: the comparisons are the same as in [`windows_agree`]
/// and [`cycles_agree`], so this changes no verdict, only the cost.
#[derive(Clone, Copy, Debug)]
pub(super) struct Quick {
    pub(super) n: usize,
    pub(super) sum_w: f64,
    pub(super) min_w: f64,
    pub(super) max_w: f64,
    pub(super) torque_sum: f64,
    pub(super) first_t: f64,
    pub(super) last_t: f64,
}

impl Quick {
    pub(super) const EMPTY: Self = Self {
        n: 0,
        sum_w: 0.0,
        min_w: f64::INFINITY,
        max_w: f64::NEG_INFINITY,
        torque_sum: 0.0,
        first_t: 0.0,
        last_t: 0.0,
    };

    pub(super) fn push(&mut self, s: &Sample) {
        if self.n == 0 {
            self.first_t = s.t;
        }
        self.n += 1;
        self.last_t = s.t;
        let w = s.state.phi_dot;
        self.sum_w += w;
        self.min_w = self.min_w.min(w);
        self.max_w = self.max_w.max(w);
        self.torque_sum += s.string_torque;
    }

    pub(super) fn mean_torque(&self) -> f64 {
        self.torque_sum / self.n.max(1) as f64
    }

    pub(super) fn duration_s(&self, interval_s: f64) -> f64 {
        self.last_t - self.first_t + interval_s
    }

    /// The bit stuck throughout (|φ̇| below [`BIT_STICK_THRESHOLD`]).
    pub(super) fn stuck(&self) -> bool {
        self.n > 0
            && self.max_w.abs() < BIT_STICK_THRESHOLD
            && self.min_w.abs() < BIT_STICK_THRESHOLD
    }
}

/// The speed and torque comparisons of [`windows_agree`].
pub(super) fn quick_agree(a: &Quick, b: &Quick, speed_scale: f64) -> bool {
    let speed = SPEED_TOL * speed_scale;
    let (ta, tb) = (a.mean_torque(), b.mean_torque());
    let torque_tol = TORQUE_TOL * ta.abs().max(tb.abs()).max(TORQUE_FLOOR);
    let na = a.n.max(1) as f64;
    let nb = b.n.max(1) as f64;
    (a.sum_w / na - b.sum_w / nb).abs() <= speed
        && (a.min_w - b.min_w).abs() <= speed
        && (a.max_w - b.max_w).abs() <= speed
        && (ta - tb).abs() <= torque_tol
}

/// The period and torque comparisons of the cycle test.
pub(super) fn quick_cycles_agree(a: &Quick, b: &Quick, interval_s: f64) -> bool {
    let (pa, pb) = (a.duration_s(interval_s), b.duration_s(interval_s));
    let (ta, tb) = (a.mean_torque(), b.mean_torque());
    (pa - pb).abs() <= PERIOD_TOL * pa.max(pb)
        && (ta - tb).abs() <= CYCLE_TORQUE_TOL * ta.abs().max(tb.abs()).max(TORQUE_FLOOR)
}

/// Back-to-back windows being filled: the window filling now and the `N − 1` complete ones
/// before it, in a ring (so that a pair that passes the quick test, or the last three steady
/// windows, can be summarised when a test needs them, and each only once).
#[derive(Clone, Debug)]
pub(super) struct Filling<const N: usize> {
    pub(super) windows: [MetricsWindow; N],
    pub(super) quick: [Quick; N],
    /// Each window's metrics, once summarised (the current one's cleared by the next sample).
    pub(super) metrics: [Option<Metrics>; N],
    /// The slot of the window filling now.
    pub(super) current: usize,
    /// How many complete windows the ring holds (at most `N − 1`).
    pub(super) complete: usize,
}

impl<const N: usize> Filling<N> {
    pub(super) fn new(capacity: usize, clearance: f64, omega: f64) -> Self {
        let mut window = MetricsWindow::new(capacity);
        window.set_scales(clearance, omega);
        Self {
            windows: core::array::from_fn(|_| window.clone()),
            quick: [Quick::EMPTY; N],
            metrics: [None; N],
            current: 0,
            complete: 0,
        }
    }

    pub(super) fn push(&mut self, s: &Sample) {
        let c = self.current;
        self.windows[c].push(s);
        self.quick[c].push(s);
        self.metrics[c] = None;
    }

    pub(super) fn is_full(&self) -> bool {
        let w = &self.windows[self.current];
        w.len() == w.capacity()
    }

    /// The slot `back` windows before the current one (0: the current), if held.
    pub(super) fn slot(&self, back: usize) -> Option<usize> {
        (back == 0 || back <= self.complete).then(|| (self.current + N - back) % N)
    }

    /// The quick sums of the window `back` windows before the current one.
    pub(super) fn quick(&self, back: usize) -> Option<&Quick> {
        Some(&self.quick[self.slot(back)?])
    }

    /// The stats of the window `back` windows before the current one (summarised once).
    pub(super) fn stats(&mut self, back: usize, interval_s: f64) -> Option<WindowStats> {
        let k = self.slot(back)?;
        let window = &self.windows[k];
        let metrics = *self.metrics[k].get_or_insert_with(|| window.metrics());
        let quick = &self.quick[k];
        Some(WindowStats {
            metrics,
            mean_string_torque: quick.mean_torque(),
            duration_s: quick.duration_s(interval_s),
        })
    }

    /// The stats of the window before and of the current one.
    pub(super) fn pair(&mut self, interval_s: f64) -> Option<(WindowStats, WindowStats)> {
        let previous = self.stats(1, interval_s)?;
        Some((previous, self.stats(0, interval_s)?))
    }

    /// The current window becomes the last complete one; a new one starts in the oldest slot.
    pub(super) fn rotate(&mut self) {
        self.current = (self.current + 1) % N;
        let c = self.current;
        self.windows[c].clear();
        self.quick[c] = Quick::EMPTY;
        self.metrics[c] = None;
        self.complete = (self.complete + 1).min(N - 1);
    }

    /// Forget every window.
    pub(super) fn reset(&mut self) {
        for k in 0..N {
            self.windows[k].clear();
            self.quick[k] = Quick::EMPTY;
            self.metrics[k] = None;
        }
        self.complete = 0;
    }
}
