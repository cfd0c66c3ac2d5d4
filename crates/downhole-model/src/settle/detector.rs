//! The detector: samples in, a settled verdict out.

use crate::dynamics::{Model, Sample};
use crate::metrics::{BIT_STICK_THRESHOLD, Metrics, MetricsWindow, SET_SPEED_STOPPED};
use crate::settle::extrema::Extrema;
use crate::settle::ring::{Filling, Quick, quick_agree, quick_cycles_agree};
use crate::settle::tolerances::*;

/// Which test a settled run passed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SettleKind {
    /// Three consecutive steady windows, each agreeing with the one before.
    Steady,
    /// Two consecutive cycles of the bit agree: a limit cycle of this period (s).
    Periodic {
        /// The period of the last cycle (s).
        period_s: f64,
    },
    /// The bit is stuck and cannot break free before the run ends.
    StuckToEnd {
        /// The earliest time the bit could break free (s), past the run's end.
        breakout_after_s: f64,
    },
    /// A decaying torsional oscillation with the collar laterally steady: the rest of the
    /// window stays inside extremes already seen (see the module docs).
    Converging {
        /// Bounds on the SSI of the whole window, whatever the bit's mean speed over the
        /// rest of it: both on the same side of [`crate::SSI_SMOOTH`].
        ssi_bounds: (f64, f64),
    },
}

/// A run found settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settled {
    /// Time of the last sample of the settled window (s).
    pub t: f64,
    /// Which test passed.
    pub kind: SettleKind,
    /// The settled window: the later of the two that agree (for the converging and stuck
    /// tests, the last complete steady window).
    pub window: WindowStats,
}

/// Watches a run's samples for a settled state (see the module docs).
#[derive(Clone, Debug)]
pub struct SettleDetector {
    omega: f64,
    /// Pipe torsional stiffness (N·m/rad).
    k_tors: f64,
    /// The largest torque the bit's friction law gives (N·m): a stuck bit stays stuck while
    /// the pipe's torque is below it.
    breakout_torque: f64,
    /// End of the run (s).
    end_s: f64,
    speed_scale: f64,
    interval_s: f64,
    /// The steady windows: the current one and the last three.
    steady: Filling<4>,
    /// The last two steady windows agreed.
    steady_pair_agreed: bool,
    cycle: Filling<2>,
    /// A cycle is being filled (one upward crossing seen).
    in_cycle: bool,
    /// φ̇ has been below [`CYCLE_ARM`] · Ω since the cycle started.
    armed: bool,
    /// Start of the classifier's window (s): the run's second half.
    window_start_s: f64,
    /// The spin above which the fluid's swirl drives a forward whirl (rad/s,
    /// [`crate::Derived::swirl_whirl_speed`]; infinite without swirl).
    swirl_whirl_speed: f64,
    /// The bit speed since the window's start.
    in_window: Quick,
    /// When the window's metrics so far were last summarised (s).
    summarised_at_s: f64,
    /// The bit speed's peaks and troughs.
    extrema: Extrema,
    settled: Option<Settled>,
}

impl SettleDetector {
    /// A detector for samples `interval_s` apart of a run of `model` that ends at `end_s` and
    /// is classified over its samples at or after `window_start_s` (its second half; give a
    /// time between the window's first sample and the sample before it).
    pub fn new(model: &Model, interval_s: f64, window_start_s: f64, end_s: f64) -> Self {
        let interval_s = if interval_s.is_finite() && interval_s > 0.0 { interval_s } else { 1e-3 };
        let samples = |s: f64| ((s / interval_s) as usize).max(2);
        let (omega, clearance) = (model.derived.omega, model.derived.clearance);
        // The peak of the regularised friction law, on a grid up to 100 regularisation speeds
        // (the peak is within a few): a grid can only miss some of the peak, which makes
        // the breakout bound earlier, never later.
        let w_reg = model.params.w_reg;
        let breakout_torque =
            (0..=1000).map(|k| model.bit.torque(w_reg * f64::from(k) / 10.0)).fold(0.0, f64::max);
        let speed_scale = omega.abs().max(1.0);
        Self {
            omega,
            k_tors: model.params.k_tors,
            breakout_torque,
            end_s,
            speed_scale,
            interval_s,
            steady: Filling::new(samples(STEADY_WINDOW_S), clearance, omega),
            steady_pair_agreed: false,
            cycle: Filling::new(samples(MAX_CYCLE_S), clearance, omega),
            in_cycle: false,
            armed: false,
            window_start_s,
            swirl_whirl_speed: model.derived.swirl_whirl_speed(model.params.fluid_swirl),
            in_window: Quick::EMPTY,
            summarised_at_s: f64::NEG_INFINITY,
            extrema: Extrema::new(EXTREMUM_HYSTERESIS * speed_scale),
            settled: None,
        }
    }

    /// The settled state found, if any.
    pub fn settled(&self) -> Option<&Settled> {
        self.settled.as_ref()
    }

    /// Take the next sample; returns the settled state once found (and from then on).
    /// `window` is the run's classifier window so far (its second half, this sample
    /// included), which the converging test reads.
    pub fn push(&mut self, s: &Sample, window: &MetricsWindow) -> Option<&Settled> {
        if self.settled.is_some() {
            return self.settled.as_ref();
        }
        let rotated = self.push_steady(s);
        if self.settled.is_none() && self.omega.abs() >= SET_SPEED_STOPPED {
            self.push_cycle(s);
        }
        if self.settled.is_none() && self.omega.abs() >= SET_SPEED_STOPPED {
            self.push_in_window(s, rotated, window);
        }
        self.settled.as_ref()
    }

    /// The converging test (module docs), on a newly confirmed extremum or a completed
    /// steady window inside the classifier's window. The bit speed is
    /// checked first, on the cheap sums of `in_window`; the window's metrics so far (a sort
    /// of its contact angles) are summarised only when that passes, at most once per
    /// steady window.
    fn push_in_window(&mut self, s: &Sample, rotated: bool, window: &MetricsWindow) {
        let new_extremum = self.extrema.push(s.state.phi_dot, s.t);
        let start = self.window_start_s;
        if s.t < start {
            return;
        }
        self.in_window.push(s);
        // At least a steady window of it, so that the run reports its own window so far.
        if !((new_extremum || rotated) && s.t >= start + STEADY_WINDOW_S) {
            return;
        }
        // Spinning past the swirl's whirl threshold, the centred collar is unstable: a whirl
        // can grow out of a motion that looks steady (a 220 rpm cell read "pure rotation"
        // at 14 s whirls by the end). No converging there.
        let spin = self.omega.abs().max(self.in_window.max_w.abs()).max(self.in_window.min_w.abs());
        if spin >= self.swirl_whirl_speed {
            return;
        }
        let Some(ssi_bounds) = self.converging_ssi_bounds(start) else { return };
        let Some(recent) = self.recent_windows() else { return };
        let windows_left = (self.end_s - s.t) / STEADY_WINDOW_S;
        if !lateral_robust(&recent[2], &recent[..2], windows_left)
            || s.t < self.summarised_at_s + STEADY_WINDOW_S - 0.5 * self.interval_s
        {
            return;
        }
        self.summarised_at_s = s.t;
        let so_far = window.metrics();
        if so_far.bit_stick_fraction > 0.0 || !lateral_robust(&so_far, &recent, windows_left) {
            return;
        }
        let Some(last) = self.steady.stats(1, self.interval_s) else { return };
        let kind = SettleKind::Converging { ssi_bounds };
        self.settled = Some(Settled { t: s.t, kind, window: last });
    }

    /// The converging test's torsional part: the last three swings of the bit speed decay,
    /// its last peak and trough are inside the window (which starts at `start`), and the
    /// SSI bounds of the whole window fall on one side of [`crate::SSI_SMOOTH`].
    fn converging_ssi_bounds(&self, start: f64) -> Option<(f64, f64)> {
        let [_, _, e2, e3] = self.extrema.four()?;
        if !(self.extrema.decaying() && e2.t >= start) {
            return None;
        }
        let (low, high) = (e2.value.min(e3.value), e2.value.max(e3.value));
        let bounds = self.ssi_bounds(low, high)?;
        let smooth = |x: f64| x < crate::metrics::SSI_SMOOTH;
        (smooth(bounds.0) == smooth(bounds.1) && low >= BIT_STICK_THRESHOLD).then_some(bounds)
    }

    /// The last three complete steady windows' metrics (oldest first), once there are
    /// three and the bit turned throughout each (a window with a stop in it is no part of a
    /// converging oscillation). Summarised here, when the converging test needs them.
    fn recent_windows(&mut self) -> Option<[Metrics; 3]> {
        let turning =
            (1..=3).all(|k| self.steady.quick(k).is_some_and(|q| q.min_w >= BIT_STICK_THRESHOLD));
        if !turning {
            return None;
        }
        let mut m = |k| self.steady.stats(k, self.interval_s).map(|w| w.metrics);
        Some([m(3)?, m(2)?, m(1)?])
    }

    /// Bounds on the SSI of the whole window when every sample after now lies in
    /// `[low, high]` (inside the extremes seen so far): the window's extremes are those seen
    /// so far, its mean between the means with the rest at `low` and at `high`. `None` when
    /// a mean could be at rest.
    fn ssi_bounds(&self, low: f64, high: f64) -> Option<(f64, f64)> {
        let w = &self.in_window;
        let n = w.n as f64;
        let total =
            (crate::math::floor((self.end_s - self.window_start_s) / self.interval_s) + 1.0).max(n);
        let rest = total - n;
        let mean_low = (w.sum_w + rest * low) / total;
        let mean_high = (w.sum_w + rest * high) / total;
        let inside = w.min_w <= low && high <= w.max_w;
        if !(inside && mean_low >= crate::metrics::AT_REST_SPEED) {
            return None;
        }
        let range = w.max_w - w.min_w;
        Some((range / (2.0 * mean_high), range / (2.0 * mean_low)))
    }

    /// Take the sample into the steady windows; true when it completed one.
    fn push_steady(&mut self, s: &Sample) -> bool {
        self.steady.push(s);
        if !self.steady.is_full() {
            return false;
        }
        let mut agreed = false;
        if let (Some(&pq), Some(&q)) = (self.steady.quick(1), self.steady.quick(0)) {
            let steady = quick_agree(&pq, &q, self.speed_scale);
            if (steady || (pq.stuck() && q.stuck()))
                && let Some((prev, last)) = self.steady.pair(self.interval_s)
            {
                let steps = (self.end_s - s.t) / last.duration_s;
                agreed = steady && windows_agree(&prev, &last, self.speed_scale, steps);
                if agreed && self.steady_pair_agreed {
                    let kind = SettleKind::Steady;
                    self.settled = Some(Settled { t: s.t, kind, window: last });
                } else if let Some(breakout_after_s) = self.stuck_to_end(&prev, &last, s) {
                    let kind = SettleKind::StuckToEnd { breakout_after_s };
                    self.settled = Some(Settled { t: s.t, kind, window: last });
                }
            }
        }
        self.steady_pair_agreed = agreed;
        self.steady.rotate();
        true
    }

    /// The earliest time the stuck bit could break free, when it is past the run's end:
    /// both windows stuck (φ̇ below [`BIT_STICK_THRESHOLD`] throughout) with the collar
    /// still, before half the run (so the whole of the run's second-half window would be
    /// stuck), and the pipe torque `s.string_torque` unable to reach the breakout torque
    /// before the end even growing at `(1 + WIND_UP_MARGIN) · max(k_tors · Ω, the rate
    /// measured between the windows)`.
    fn stuck_to_end(&self, prev: &WindowStats, last: &WindowStats, s: &Sample) -> Option<f64> {
        let stuck = |w: &WindowStats| {
            w.metrics.max_phi_dot.abs() < BIT_STICK_THRESHOLD
                && w.metrics.min_phi_dot.abs() < BIT_STICK_THRESHOLD
        };
        if !(stuck(prev) && stuck(last) && lateral_agree(&prev.metrics, &last.metrics)) {
            return None;
        }
        // Half a sample of slack: t is a sum of steps and may land a rounding past half.
        if s.t > 0.5 * (self.end_s + self.interval_s) || self.omega.abs() < SET_SPEED_STOPPED {
            return None;
        }
        let measured = (last.mean_string_torque - prev.mean_string_torque).abs() / last.duration_s;
        let rate = (1.0 + WIND_UP_MARGIN) * (self.k_tors * self.omega.abs()).max(measured);
        let breakout = s.t + (self.breakout_torque - s.string_torque.abs()) / rate;
        (breakout > self.end_s).then_some(breakout)
    }

    fn push_cycle(&mut self, s: &Sample) {
        let w = s.state.phi_dot * self.omega.signum();
        let omega = self.omega.abs();
        if w < CYCLE_ARM * omega {
            self.armed = true;
        }
        if self.armed && w >= omega {
            // An upward crossing: the cycle filled so far (if any) ends before this sample.
            if self.in_cycle {
                let passes = match (self.cycle.quick(1), self.cycle.quick(0)) {
                    (Some(pq), Some(q)) => quick_cycles_agree(pq, q, self.interval_s),
                    _ => false,
                };
                if passes
                    && let Some((prev, last)) = self.cycle.pair(self.interval_s)
                    && cycles_agree(&prev, &last, (self.end_s - s.t) / last.duration_s)
                {
                    let kind = SettleKind::Periodic { period_s: last.duration_s };
                    let t = self.cycle.quick(0).map_or(s.t, |q| q.last_t);
                    self.settled = Some(Settled { t, kind, window: last });
                    return;
                }
                self.cycle.rotate();
            }
            self.in_cycle = true;
            self.armed = false;
        }
        if self.in_cycle {
            if self.cycle.is_full() {
                // Longer than any cycle followed: forget it and wait for the next crossing.
                self.cycle.reset();
                self.in_cycle = false;
                return;
            }
            self.cycle.push(s);
        }
    }
}
