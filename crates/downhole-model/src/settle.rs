//! Settled runs: the test that lets a batch run (a map or sweep cell) stop once its motion
//! has settled, instead of integrating to its full length.
//!
//! A [`SettleDetector`] watches the samples a run keeps (one per metrics interval, from
//! t = 0) and cuts them into windows of two kinds:
//!
//! - **steady windows** of [`STEADY_WINDOW_S`], back to back;
//! - **cycles** of the bit's rotation: from one upward crossing of the set speed Ω by the bit
//!   speed φ̇ to the next, re-armed only once φ̇ has dropped below [`CYCLE_ARM`] · Ω (so a
//!   small wobble around Ω is not a cycle), at most [`MAX_CYCLE_S`] long. This is the
//!   stick-slip limit cycle, and any torsional oscillation large enough to matter.
//!
//! The run is **settled** ([`SettleKind`]) at the first of:
//!
//! - **steady**: three steady windows in a row, each agreeing with the one before
//!   ([`windows_agree`]: every section-5 metric the classifier reads within its tolerance,
//!   the same states, the mean pipe torque within [`TORQUE_TOL`], since a bit stuck while the
//!   pipe winds up looks still but its torque grows, and no drift that would cross a threshold
//!   before the end, [`no_drift_across`]). Three, not two, so that a pattern two or three
//!   windows long is not taken for a steady state;
//! - **periodic**: two consecutive cycles agree ([`cycles_agree`], periods within
//!   [`PERIOD_TOL`]): a limit cycle repeating itself;
//! - **stuck to the end**: two steady windows with the bit stuck and the collar still, before
//!   half the run, and the pipe torque so far below the bit's breakout torque that even a
//!   wind-up [`WIND_UP_MARGIN`] faster than `k_tors · Ω` cannot reach it before the end.
//!
//! The settled window is the last one; its metrics are what the run reports (see
//! [`crate::BatchRun::with_settle`] for how they are combined with the run's own window).
//!
//! Invariant: the detector only reads samples; it never changes the trajectory. A run with
//! settling on is, up to the time it stops, bit-identical to the same run with it off.
//! docs/MODEL-NOTES.md ("Settled cells") gives the tolerances' reasons and the agreement
//! measured on the standard maps.

use crate::dynamics::{Model, Sample};
use crate::metrics::{BIT_STICK_THRESHOLD, Metrics, MetricsWindow, SET_SPEED_STOPPED};

/// Length of a steady window (s).
pub const STEADY_WINDOW_S: f64 = 1.0;
/// Longest cycle followed (s); a longer one is no limit cycle the detector can confirm.
pub const MAX_CYCLE_S: f64 = 10.0;
/// A new cycle starts at an upward crossing of Ω by φ̇ only after φ̇ has been below this
/// share of Ω.
pub const CYCLE_ARM: f64 = 0.9;
/// Tolerance on the mean, smallest and largest bit speed, as a share of the speed scale
/// (Ω, at least 1 rad/s).
pub const SPEED_TOL: f64 = 0.01;
/// Tolerance on the shares of samples (contact, roll, turning roll, bit stick).
pub const FRACTION_TOL: f64 = 0.02;
/// Tolerance on the fan's span and centre (°).
pub const FAN_TOL_DEG: f64 = 2.0;
/// Tolerance on the orbit, in clearances.
pub const ORBIT_TOL: f64 = 0.02;
/// Tolerance on the whirl ratio.
pub const WHIRL_RATIO_TOL: f64 = 0.02;
/// Relative tolerance on the mean pipe (string) torque, of at least [`TORQUE_FLOOR`].
pub const TORQUE_TOL: f64 = 0.01;
/// Torque below which [`TORQUE_TOL`] is taken of this floor instead (N·m).
pub const TORQUE_FLOOR: f64 = 100.0;
/// Relative tolerance on the period of two consecutive cycles.
pub const PERIOD_TOL: f64 = 0.03;
/// Relative tolerance on the mean pipe torque of two consecutive cycles.
pub const CYCLE_TORQUE_TOL: f64 = 0.03;

/// How much faster than `k_tors · Ω` the pipe torque of a stuck bit is allowed to grow when
/// the detector bounds the time to breakout (a share: 0.25 is 25 % faster).
pub const WIND_UP_MARGIN: f64 = 0.25;

/// Which test a settled run passed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SettleKind {
    /// Two consecutive steady windows agree.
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
}

/// What a window holds, as the settled test compares it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowStats {
    /// The section-5 metrics of the window.
    pub metrics: Metrics,
    /// Mean pipe torque over the window (N·m).
    pub mean_string_torque: f64,
    /// Time covered by the window (s).
    pub duration_s: f64,
}

/// A run found settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settled {
    /// Time of the last sample of the settled window (s).
    pub t: f64,
    /// Which test passed.
    pub kind: SettleKind,
    /// The settled window (the later of the two that agree).
    pub window: WindowStats,
}

/// True when two consecutive windows agree within the tolerances of this module (see the
/// module docs) and no classifier metric drifts toward a threshold fast enough to reach it
/// in `steps` more windows ([`no_drift_across`]). `speed_scale` is Ω, at least 1 rad/s.
pub fn windows_agree(a: &WindowStats, b: &WindowStats, speed_scale: f64, steps: f64) -> bool {
    let (m, n) = (&a.metrics, &b.metrics);
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol;
    let speed = SPEED_TOL * speed_scale;
    let torque_tol =
        TORQUE_TOL * a.mean_string_torque.abs().max(b.mean_string_torque.abs()).max(TORQUE_FLOOR);
    lateral_agree(m, n)
        && close(m.turning_roll_fraction, n.turning_roll_fraction, FRACTION_TOL)
        && close(m.bit_stick_fraction, n.bit_stick_fraction, FRACTION_TOL)
        && (m.bit_stick_fraction > 0.0) == (n.bit_stick_fraction > 0.0)
        && close(m.mean_phi_dot, n.mean_phi_dot, speed)
        && close(m.min_phi_dot, n.min_phi_dot, speed)
        && close(m.max_phi_dot, n.max_phi_dot, speed)
        && close(a.mean_string_torque, b.mean_string_torque, torque_tol)
        && m.torsional_state() == n.torsional_state()
        && no_drift_across(m, n, steps)
}

/// True when every metric the classifier reads (contact, roll, fan span, orbit, |mean φ̇|,
/// SSI, whirl ratio) changed from `m` to the later `n` by less than `n`'s margin to that
/// metric's nearest threshold divided by `steps` (at least 1): carried on at the same rate
/// for `steps` more windows, the change would still not cross a threshold. A slow drift (an
/// orbit growing by 0.005 clearances a second, 30 s before the end) is no settled state even
/// when each step is within tolerance. The whirl ratio counts only where it is defined, and
/// for an orbit off the wall its sign is a threshold too (it names the orbit's direction).
pub fn no_drift_across(m: &Metrics, n: &Metrics, steps: f64) -> bool {
    use crate::metrics::{
        AT_REST_SPEED, CONTACT_FULL, CONTACT_NONE, FAN_TUMBLING_DEG, ORBIT_THRESHOLD, ROLL_SLIDING,
        SSI_SMOOTH,
    };
    let steps = if steps.is_finite() { steps.max(1.0) } else { 1.0 };
    let margin = |x: f64, thresholds: &[f64]| {
        thresholds.iter().map(|t| (x - t).abs()).fold(f64::INFINITY, f64::min)
    };
    let within = |x: f64, y: f64, thresholds: &[f64]| (x - y).abs() * steps < margin(y, thresholds);
    within(m.contact_fraction, n.contact_fraction, &[CONTACT_NONE, CONTACT_FULL])
        && within(m.roll_fraction, n.roll_fraction, &[ROLL_SLIDING])
        && within(m.fan_span_deg, n.fan_span_deg, &[FAN_TUMBLING_DEG])
        && within(m.orbit_mean, n.orbit_mean, &[ORBIT_THRESHOLD])
        && within(m.mean_phi_dot.abs(), n.mean_phi_dot.abs(), &[AT_REST_SPEED])
        && within(m.ssi, n.ssi, &[SSI_SMOOTH])
        && (!whirl_defined(m, n) || within(m.whirl_ratio, n.whirl_ratio, whirl_thresholds(n)))
}

/// The whirl ratio is defined in both windows (the collar turns at least
/// [`crate::MIN_SPIN_REVS`] in each; otherwise the classifier reads it as 0).
fn whirl_defined(m: &Metrics, n: &Metrics) -> bool {
    use crate::metrics::MIN_SPIN_REVS;
    m.spin_revs.abs() >= MIN_SPIN_REVS && n.spin_revs.abs() >= MIN_SPIN_REVS
}

/// The whirl-ratio thresholds the classifier applies to `n`: ±0.2, and the sign (0) too for
/// an orbit off the wall, whose direction alone names the whirl.
fn whirl_thresholds(n: &Metrics) -> &'static [f64] {
    use crate::metrics::{CONTACT_NONE, ORBIT_THRESHOLD, WHIRL_RATIO_THRESHOLD};
    if n.contact_fraction < CONTACT_NONE && n.orbit_mean >= ORBIT_THRESHOLD {
        &[-WHIRL_RATIO_THRESHOLD, 0.0, WHIRL_RATIO_THRESHOLD]
    } else {
        &[-WHIRL_RATIO_THRESHOLD, WHIRL_RATIO_THRESHOLD]
    }
}

/// True when two consecutive windows agree on the lateral metrics (contact, roll, fan,
/// orbit, whirl ratio) within the tolerances of [`windows_agree`].
fn lateral_agree(m: &Metrics, n: &Metrics) -> bool {
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol;
    close(m.contact_fraction, n.contact_fraction, FRACTION_TOL)
        && close(m.roll_fraction, n.roll_fraction, FRACTION_TOL)
        && close(m.fan_span_deg, n.fan_span_deg, FAN_TOL_DEG)
        && close(m.fan_center_deg, n.fan_center_deg, FAN_TOL_DEG)
        && close(m.orbit_mean, n.orbit_mean, ORBIT_TOL)
        && close(m.whirl_ratio, n.whirl_ratio, WHIRL_RATIO_TOL)
        && m.lateral_state() == n.lateral_state()
}

/// True when two consecutive cycles agree for the classifier: the same lateral and torsional
/// state, the bit stuck in both or in neither, the mean pipe torque within
/// [`CYCLE_TORQUE_TOL`], and no classifier metric drifting across a threshold within `steps`
/// more cycles ([`no_drift_across`]).
pub fn cycles_agree(a: &WindowStats, b: &WindowStats, steps: f64) -> bool {
    let (m, n) = (&a.metrics, &b.metrics);
    let torque_tol = CYCLE_TORQUE_TOL
        * a.mean_string_torque.abs().max(b.mean_string_torque.abs()).max(TORQUE_FLOOR);
    m.lateral_state() == n.lateral_state()
        && m.torsional_state() == n.torsional_state()
        && (m.bit_stick_fraction > 0.0) == (n.bit_stick_fraction > 0.0)
        && no_drift_across(m, n, steps)
        && (a.mean_string_torque - b.mean_string_torque).abs() <= torque_tol
}

/// What a window holds that is cheap to keep as samples arrive: the bit speed's sum and
/// extremes, the pipe torque's sum, the times of the first and last samples. The settled
/// tests compare these first and summarise the windows' metrics (a sort of the contact
/// angles) only for pairs that pass: the comparisons are the same as in [`windows_agree`]
/// and [`cycles_agree`], so this changes no verdict, only the cost.
#[derive(Clone, Copy, Debug)]
struct Quick {
    n: usize,
    sum_w: f64,
    min_w: f64,
    max_w: f64,
    torque_sum: f64,
    first_t: f64,
    last_t: f64,
}

impl Quick {
    const EMPTY: Self = Self {
        n: 0,
        sum_w: 0.0,
        min_w: f64::INFINITY,
        max_w: f64::NEG_INFINITY,
        torque_sum: 0.0,
        first_t: 0.0,
        last_t: 0.0,
    };

    fn push(&mut self, s: &Sample) {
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

    fn mean_torque(&self) -> f64 {
        self.torque_sum / self.n.max(1) as f64
    }

    fn duration_s(&self, interval_s: f64) -> f64 {
        self.last_t - self.first_t + interval_s
    }

    /// The bit stuck throughout (|φ̇| below [`BIT_STICK_THRESHOLD`]).
    fn stuck(&self) -> bool {
        self.n > 0
            && self.max_w.abs() < BIT_STICK_THRESHOLD
            && self.min_w.abs() < BIT_STICK_THRESHOLD
    }
}

/// The speed and torque comparisons of [`windows_agree`].
fn quick_agree(a: &Quick, b: &Quick, speed_scale: f64) -> bool {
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
fn quick_cycles_agree(a: &Quick, b: &Quick, interval_s: f64) -> bool {
    let (pa, pb) = (a.duration_s(interval_s), b.duration_s(interval_s));
    let (ta, tb) = (a.mean_torque(), b.mean_torque());
    (pa - pb).abs() <= PERIOD_TOL * pa.max(pb)
        && (ta - tb).abs() <= CYCLE_TORQUE_TOL * ta.abs().max(tb.abs()).max(TORQUE_FLOOR)
}

/// Back-to-back windows being filled: the window filling now and the one before it (kept
/// until this one is complete, so that a pair that passes the quick test can be summarised).
#[derive(Clone, Debug)]
struct Filling {
    current: MetricsWindow,
    quick: Quick,
    previous: MetricsWindow,
    previous_quick: Option<Quick>,
}

impl Filling {
    fn new(capacity: usize, clearance: f64, omega: f64) -> Self {
        let mut current = MetricsWindow::new(capacity);
        current.set_scales(clearance, omega);
        let previous = current.clone();
        Self { current, quick: Quick::EMPTY, previous, previous_quick: None }
    }

    fn push(&mut self, s: &Sample) {
        self.current.push(s);
        self.quick.push(s);
    }

    fn is_full(&self) -> bool {
        self.current.len() == self.current.capacity()
    }

    fn stats(window: &MetricsWindow, quick: &Quick, interval_s: f64) -> WindowStats {
        WindowStats {
            metrics: window.metrics(),
            mean_string_torque: quick.mean_torque(),
            duration_s: quick.duration_s(interval_s),
        }
    }

    /// The stats of the window before and of the current one.
    fn pair(&self, interval_s: f64) -> Option<(WindowStats, WindowStats)> {
        let pq = self.previous_quick.as_ref()?;
        Some((
            Self::stats(&self.previous, pq, interval_s),
            Self::stats(&self.current, &self.quick, interval_s),
        ))
    }

    /// The current window becomes the one before; a new one starts.
    fn rotate(&mut self) {
        core::mem::swap(&mut self.current, &mut self.previous);
        self.current.clear();
        self.previous_quick = Some(self.quick);
        self.quick = Quick::EMPTY;
    }

    /// Forget both windows.
    fn reset(&mut self) {
        self.current.clear();
        self.previous.clear();
        self.quick = Quick::EMPTY;
        self.previous_quick = None;
    }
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
    steady: Filling,
    /// The last two steady windows agreed.
    steady_pair_agreed: bool,
    cycle: Filling,
    /// A cycle is being filled (one upward crossing seen).
    in_cycle: bool,
    /// φ̇ has been below [`CYCLE_ARM`] · Ω since the cycle started.
    armed: bool,
    settled: Option<Settled>,
}

impl SettleDetector {
    /// A detector for samples `interval_s` apart of a run of `model` that ends at `end_s`.
    pub fn new(model: &Model, interval_s: f64, end_s: f64) -> Self {
        let interval_s = if interval_s.is_finite() && interval_s > 0.0 { interval_s } else { 1e-3 };
        let samples = |s: f64| ((s / interval_s) as usize).max(2);
        let (omega, clearance) = (model.derived.omega, model.derived.clearance);
        // The peak of the regularised friction law, on a grid up to 100 regularisation speeds
        // (the peak is within a few): a grid can only miss some of the peak, which makes
        // the breakout bound earlier, never later.
        let w_reg = model.params.w_reg;
        let breakout_torque =
            (0..=1000).map(|k| model.bit.torque(w_reg * f64::from(k) / 10.0)).fold(0.0, f64::max);
        Self {
            omega,
            k_tors: model.params.k_tors,
            breakout_torque,
            end_s,
            speed_scale: omega.abs().max(1.0),
            interval_s,
            steady: Filling::new(samples(STEADY_WINDOW_S), clearance, omega),
            steady_pair_agreed: false,
            cycle: Filling::new(samples(MAX_CYCLE_S), clearance, omega),
            in_cycle: false,
            armed: false,
            settled: None,
        }
    }

    /// The settled state found, if any.
    pub fn settled(&self) -> Option<&Settled> {
        self.settled.as_ref()
    }

    /// Take the next sample; returns the settled state once found (and from then on).
    pub fn push(&mut self, s: &Sample) -> Option<&Settled> {
        if self.settled.is_some() {
            return self.settled.as_ref();
        }
        self.push_steady(s);
        if self.settled.is_none() && self.omega.abs() >= SET_SPEED_STOPPED {
            self.push_cycle(s);
        }
        self.settled.as_ref()
    }

    fn push_steady(&mut self, s: &Sample) {
        self.steady.push(s);
        if !self.steady.is_full() {
            return;
        }
        let mut agreed = false;
        if let Some(pq) = self.steady.previous_quick {
            let q = self.steady.quick;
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
                let passes = self
                    .cycle
                    .previous_quick
                    .is_some_and(|pq| quick_cycles_agree(&pq, &self.cycle.quick, self.interval_s));
                if passes
                    && let Some((prev, last)) = self.cycle.pair(self.interval_s)
                    && cycles_agree(&prev, &last, (self.end_s - s.t) / last.duration_s)
                {
                    let kind = SettleKind::Periodic { period_s: last.duration_s };
                    let t = self.cycle.quick.last_t;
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
