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
//!   wind-up [`WIND_UP_MARGIN`] faster than `k_tors · Ω` cannot reach it before the end;
//! - **converging**: inside the classifier's window (the run's second half), a torsional
//!   oscillation that decays, with the collar laterally steady. The bit speed's peaks and
//!   troughs ([`EXTREMUM_HYSTERESIS`]) swing less each time ([`DECAY_MIN`], over the last
//!   three swings), the last peak and trough are inside the window, and the lateral state is
//!   robust ([`lateral_robust`]) over the window so far and the last three steady windows.
//!   Then every later sample lies between that peak and trough, so the window's extremes are
//!   already known, the bit does not stop later, and the SSI of the full window is bounded
//!   whatever the mean of the rest: the run stops when both bounds fall on the same side of
//!   [`crate::SSI_SMOOTH`]. Not past
//!   the swirl's whirl threshold ([`crate::Derived::swirl_whirl_speed`]), where a whirl can
//!   grow out of a collar that looks steady.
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

/// Hysteresis of the bit speed's peaks and troughs, as a share of the speed scale (Ω, at least
/// 1 rad/s): a peak counts once φ̇ has fallen this far below it, a trough once φ̇ has risen
/// this far above it, so ripple smaller than this is not a swing.
pub const EXTREMUM_HYSTERESIS: f64 = 0.005;
/// A swing of the bit speed (peak to trough, or trough to peak) is decaying when it is smaller
/// than the swing before it by at least this share.
pub const DECAY_MIN: f64 = 0.02;

/// How much faster than `k_tors · Ω` the pipe torque of a stuck bit is allowed to grow when
/// the detector bounds the time to breakout (a share: 0.25 is 25 % faster).
pub const WIND_UP_MARGIN: f64 = 0.25;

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
    /// The settled window: the later of the two that agree (for the converging and stuck
    /// tests, the last complete steady window).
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
/// when each step is within tolerance. The whirl ratio counts only where it is defined and
/// the classifier reads it (see the private `whirl_read`), against the classifier's thresholds for `n`
/// (±0.3 off the wall, where it is about the orbit's mean centre; ±0.2 otherwise).
pub fn no_drift_across(m: &Metrics, n: &Metrics, steps: f64) -> bool {
    use crate::metrics::{AT_REST_SPEED, SSI_SMOOTH};
    let steps = drift_steps(steps);
    no_lateral_drift_across(m, n, steps)
        && drift_within(m.mean_phi_dot.abs(), n.mean_phi_dot.abs(), &[AT_REST_SPEED], steps)
        && drift_within(m.ssi, n.ssi, &[SSI_SMOOTH], steps)
}

/// The lateral part of [`no_drift_across`]: contact, roll, fan span, orbit and whirl ratio.
pub fn no_lateral_drift_across(m: &Metrics, n: &Metrics, steps: f64) -> bool {
    use crate::metrics::{
        CONTACT_FULL, CONTACT_NONE, FAN_TUMBLING_DEG, ORBIT_THRESHOLD, ROLL_SLIDING,
    };
    let steps = drift_steps(steps);
    let within = |x: f64, y: f64, thresholds: &[f64]| drift_within(x, y, thresholds, steps);
    within(m.contact_fraction, n.contact_fraction, &[CONTACT_NONE, CONTACT_FULL])
        && within(m.roll_fraction, n.roll_fraction, &[ROLL_SLIDING])
        && within(m.fan_span_deg, n.fan_span_deg, &[FAN_TUMBLING_DEG])
        && within(m.orbit_mean, n.orbit_mean, &[ORBIT_THRESHOLD])
        && (!whirl_defined(m, n)
            || !whirl_read(n)
            || within(m.whirl_ratio, n.whirl_ratio, whirl_thresholds(n)))
}

/// The number of windows left, as the drift rule reads it: at least 1 (also for NaN).
fn drift_steps(steps: f64) -> f64 {
    if steps.is_finite() { steps.max(1.0) } else { 1.0 }
}

/// True when the change from `x` to the later `y`, carried on for `steps` more windows, stays
/// short of `y`'s nearest threshold.
fn drift_within(x: f64, y: f64, thresholds: &[f64], steps: f64) -> bool {
    let margin = thresholds.iter().map(|t| (y - t).abs()).fold(f64::INFINITY, f64::min);
    (x - y).abs() * steps < margin
}

/// The whirl ratio is defined in both windows (the collar turns at least
/// [`crate::MIN_SPIN_REVS`] in each; otherwise the classifier reads it as 0).
fn whirl_defined(m: &Metrics, n: &Metrics) -> bool {
    use crate::metrics::MIN_SPIN_REVS;
    m.spin_revs.abs() >= MIN_SPIN_REVS && n.spin_revs.abs() >= MIN_SPIN_REVS
}

/// True when the classifier reads the whirl ratio of `m`: not off the wall with an orbit
/// under [`crate::ORBIT_THRESHOLD`] (pure rotation, or at rest), where only the orbit and the
/// contact name the state. There the ratio about the small orbit's mean centre may wander
/// from one window to the next without meaning anything; the orbit's and the contact's own
/// checks see a crossing into a state that reads it.
fn whirl_read(m: &Metrics) -> bool {
    use crate::metrics::{CONTACT_NONE, ORBIT_THRESHOLD};
    !(m.contact_fraction < CONTACT_NONE && m.orbit_mean < ORBIT_THRESHOLD)
}

/// The whirl-ratio thresholds the classifier applies to `n`: ±0.3 off the wall (the ratio
/// about the orbit's mean centre), ±0.2 otherwise (about the hole axis).
fn whirl_thresholds(n: &Metrics) -> &'static [f64] {
    use crate::metrics::{CONTACT_NONE, OFF_WALL_WHIRL_RATIO_THRESHOLD, WHIRL_RATIO_THRESHOLD};
    if n.contact_fraction < CONTACT_NONE {
        &[-OFF_WALL_WHIRL_RATIO_THRESHOLD, OFF_WALL_WHIRL_RATIO_THRESHOLD]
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
        && ((!whirl_read(m) && !whirl_read(n))
            || close(m.whirl_ratio, n.whirl_ratio, WHIRL_RATIO_TOL))
        && m.lateral_state() == n.lateral_state()
}

/// True when the lateral state of the classifier's window so far (`so_far`) is robust: the
/// same in the last steady windows (`recent`, oldest first), the same at every corner of the
/// box that spans the windows' lateral metrics widened by their spread on each side (contact,
/// roll, fan span, orbit, whirl ratio; the fan span no narrower than so far), and, off the
/// wall, no trend of the orbit from the oldest window to the newest that would reach its
/// threshold in `windows_left` more windows. A collar that vibrates on the low side (fan
/// span 15–40° from one second to the next, orbit 0.06–0.2 clearances) is robustly sliding;
/// one whose metrics straddle a threshold is not, nor an orbit growing toward 0.3. (A trend
/// rule on every metric, as [`no_lateral_drift_across`], takes such vibration for drift: it
/// kept the standard map's sliding cells running 3 s longer and changed no state.)
pub fn lateral_robust(so_far: &Metrics, recent: &[Metrics], windows_left: f64) -> bool {
    let state = so_far.lateral_state();
    if recent.iter().any(|m| m.lateral_state() != state) {
        return false;
    }
    if let (Some(first), Some(last)) = (recent.first(), recent.last())
        && recent.len() > 1
        && so_far.contact_fraction < crate::metrics::CONTACT_NONE
    {
        // Off the wall, the orbit names the state (pure rotation or whirl): no trend in it
        // that would cross its threshold before the end.
        let steps = drift_steps(windows_left / (recent.len() - 1) as f64);
        let orbit = [crate::metrics::ORBIT_THRESHOLD];
        if !drift_within(first.orbit_mean, last.orbit_mean, &orbit, steps) {
            return false;
        }
    }
    let all = || core::iter::once(so_far).chain(recent.iter());
    let range = |f: fn(&Metrics) -> f64| {
        let lo = all().map(f).fold(f64::INFINITY, f64::min);
        let hi = all().map(f).fold(f64::NEG_INFINITY, f64::max);
        let spread = hi - lo;
        [lo - spread, hi + spread]
    };
    let contact = range(|m| m.contact_fraction);
    let roll = range(|m| m.roll_fraction);
    let fan = range(|m| m.fan_span_deg);
    let orbit = range(|m| m.orbit_mean);
    let whirl = range(|m| m.whirl_ratio);
    let fan = [fan[0].max(so_far.fan_span_deg), fan[1].max(so_far.fan_span_deg)];
    (0..32u32).all(|corner| {
        let pick = |r: [f64; 2], bit: u32| r[((corner >> bit) & 1) as usize];
        let m = Metrics {
            contact_fraction: pick(contact, 0).clamp(0.0, 1.0),
            roll_fraction: pick(roll, 1).clamp(0.0, 1.0),
            fan_span_deg: pick(fan, 2).max(0.0),
            orbit_mean: pick(orbit, 3).max(0.0),
            whirl_ratio: pick(whirl, 4),
            ..*so_far
        };
        m.lateral_state() == state
    })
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

/// A peak or trough of the bit speed.
#[derive(Clone, Copy, Debug)]
struct Extremum {
    /// φ̇ there (rad/s).
    value: f64,
    /// Its time (s).
    t: f64,
}

/// The bit speed's peaks and troughs, each confirmed once φ̇ has moved back from it by the
/// hysteresis: the last four, alternating, newest last.
#[derive(Clone, Debug)]
struct Extrema {
    hysteresis: f64,
    /// The direction φ̇ moves in: `None` before it has moved by the hysteresis.
    rising: Option<bool>,
    /// The extreme value of the current run (the highest while rising, the lowest while
    /// falling); before a direction is known, the highest.
    run: Extremum,
    /// The lowest value before a direction is known.
    run_low: Extremum,
    last: [Option<Extremum>; 4],
}

impl Extrema {
    fn new(hysteresis: f64) -> Self {
        let none = Extremum { value: f64::NAN, t: 0.0 };
        Self { hysteresis, rising: None, run: none, run_low: none, last: [None; 4] }
    }

    fn confirm(&mut self, e: Extremum) {
        self.last.rotate_left(1);
        self.last[3] = Some(e);
    }

    /// Take the next sample; true when it confirmed a peak or a trough.
    fn push(&mut self, w: f64, t: f64) -> bool {
        let here = Extremum { value: w, t };
        let h = self.hysteresis;
        match self.rising {
            None => {
                if self.run.value.is_nan() || w > self.run.value {
                    self.run = here;
                }
                if self.run_low.value.is_nan() || w < self.run_low.value {
                    self.run_low = here;
                }
                if w >= self.run_low.value + h {
                    self.rising = Some(true);
                } else if w <= self.run.value - h {
                    self.rising = Some(false);
                    self.run = self.run_low;
                }
                false
            }
            Some(rising) => {
                let further = if rising { w > self.run.value } else { w < self.run.value };
                let back = if rising { w < self.run.value - h } else { w > self.run.value + h };
                if further {
                    self.run = here;
                } else if back {
                    self.confirm(self.run);
                    self.rising = Some(!rising);
                    self.run = here;
                    return true;
                }
                false
            }
        }
    }

    /// True when each of the last three swings (peak to trough or back) is smaller than the
    /// one before by at least [`DECAY_MIN`].
    fn decaying(&self) -> bool {
        let Some([e0, e1, e2, e3]) = self.four() else { return false };
        let swing = |a: Extremum, b: Extremum| (a.value - b.value).abs();
        let (s1, s2, s3) = (swing(e0, e1), swing(e1, e2), swing(e2, e3));
        s2 <= (1.0 - DECAY_MIN) * s1 && s3 <= (1.0 - DECAY_MIN) * s2
    }

    /// The last four extrema, oldest first, once there are four.
    fn four(&self) -> Option<[Extremum; 4]> {
        Some([self.last[0]?, self.last[1]?, self.last[2]?, self.last[3]?])
    }
}

/// Back-to-back windows being filled: the window filling now and the `N − 1` complete ones
/// before it, in a ring (so that a pair that passes the quick test, or the last three steady
/// windows, can be summarised when a test needs them, and each only once).
#[derive(Clone, Debug)]
struct Filling<const N: usize> {
    windows: [MetricsWindow; N],
    quick: [Quick; N],
    /// Each window's metrics, once summarised (the current one's cleared by the next sample).
    metrics: [Option<Metrics>; N],
    /// The slot of the window filling now.
    current: usize,
    /// How many complete windows the ring holds (at most `N − 1`).
    complete: usize,
}

impl<const N: usize> Filling<N> {
    fn new(capacity: usize, clearance: f64, omega: f64) -> Self {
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

    fn push(&mut self, s: &Sample) {
        let c = self.current;
        self.windows[c].push(s);
        self.quick[c].push(s);
        self.metrics[c] = None;
    }

    fn is_full(&self) -> bool {
        let w = &self.windows[self.current];
        w.len() == w.capacity()
    }

    /// The slot `back` windows before the current one (0: the current), if held.
    fn slot(&self, back: usize) -> Option<usize> {
        (back == 0 || back <= self.complete).then(|| (self.current + N - back) % N)
    }

    /// The quick sums of the window `back` windows before the current one.
    fn quick(&self, back: usize) -> Option<&Quick> {
        Some(&self.quick[self.slot(back)?])
    }

    /// The stats of the window `back` windows before the current one (summarised once).
    fn stats(&mut self, back: usize, interval_s: f64) -> Option<WindowStats> {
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
    fn pair(&mut self, interval_s: f64) -> Option<(WindowStats, WindowStats)> {
        let previous = self.stats(1, interval_s)?;
        Some((previous, self.stats(0, interval_s)?))
    }

    /// The current window becomes the last complete one; a new one starts in the oldest slot.
    fn rotate(&mut self) {
        self.current = (self.current + 1) % N;
        let c = self.current;
        self.windows[c].clear();
        self.quick[c] = Quick::EMPTY;
        self.metrics[c] = None;
        self.complete = (self.complete + 1).min(N - 1);
    }

    /// Forget every window.
    fn reset(&mut self) {
        for k in 0..N {
            self.windows[k].clear();
            self.quick[k] = Quick::EMPTY;
            self.metrics[k] = None;
        }
        self.complete = 0;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{exp, ln, sin_cos};
    use crate::params::Params;
    use crate::state::State;
    use core::f64::consts::PI;

    const OMEGA: f64 = 12.0;
    const PERIOD_S: f64 = 5.0;

    /// The bit speed of a torsional oscillation around `OMEGA` of amplitude `a0` at t = 0,
    /// multiplied by `ratio` every period (below 1 it decays).
    fn speed(t: f64, a0: f64, ratio: f64) -> f64 {
        OMEGA + a0 * exp(ln(ratio) * t / PERIOD_S) * sin_cos(2.0 * PI * t / PERIOD_S).0
    }

    /// A collar resting still on the low side, the bit at `phi_dot`.
    fn sample(t: f64, phi_dot: f64) -> Sample {
        let mut s = Sample {
            t,
            psi: -PI / 2.0,
            beta: 0.0,
            normal_force: 1000.0,
            slip_velocity: 0.1,
            string_torque: 5000.0,
            state: State { phi_dot, ..State::default() },
            ..Sample::default()
        };
        s.state.y = -0.01;
        s
    }

    /// Feed a 20 s run (window from 10 s) of the bit speed `w(t)` to a detector, with the
    /// run's own window as `BatchRun` keeps it; the settled state, if any.
    fn run(w: impl Fn(f64) -> f64) -> Option<Settled> {
        let params = Params { rpm: OMEGA * 60.0 / (2.0 * PI), ..Params::default() };
        let model = Model::new(&params);
        let mut d = SettleDetector::new(&model, 1e-3, 10.0 - 0.5e-3, 20.0);
        let mut window = MetricsWindow::new(10_002);
        window.set_scales(model.derived.clearance, model.derived.omega);
        for k in 0..=20_000 {
            let t = f64::from(k) * 1e-3;
            let s = sample(t, w(t));
            if t >= 10.0 - 0.5e-3 {
                window.push(&s);
            }
            if let Some(st) = d.push(&s, &window) {
                return Some(*st);
            }
        }
        None
    }

    /// The peaks and troughs of a sampled sine are confirmed once the speed has moved back by
    /// the hysteresis, at the sine's extremes; ripple below the hysteresis is no extremum.
    #[test]
    fn extrema_are_the_peaks_and_troughs_beyond_the_hysteresis() {
        let mut e = Extrema::new(0.1);
        let mut confirmed = 0;
        for k in 0..=10_000 {
            let t = f64::from(k) * 1e-3;
            // Ripple of 0.04 at 50 Hz on a 1 Hz sine of amplitude 1.
            let w = sin_cos(2.0 * PI * t).0 + 0.02 * sin_cos(2.0 * PI * 50.0 * t).0;
            confirmed += usize::from(e.push(w, t));
        }
        // 10 peaks and 10 troughs, the last trough (at 9.75 s) confirmed, the last peak
        // (at 9.25 s) too: 20 in all.
        assert_eq!(confirmed, 20);
        let [a, b, c, d] = e.four().unwrap();
        assert!((a.t - 8.25).abs() < 0.02 && a.value > 0.98, "{a:?}");
        assert!((b.t - 8.75).abs() < 0.02 && b.value < -0.98, "{b:?}");
        assert!((c.t - 9.25).abs() < 0.02 && (d.t - 9.75).abs() < 0.02, "{c:?} {d:?}");
        assert!(!e.decaying(), "a steady sine does not decay");
    }

    /// Decay is read from the last three swings: a sine that shrinks by 0.6 a period decays,
    /// one that grows or keeps its size does not.
    #[test]
    fn only_shrinking_swings_decay() {
        for (ratio, decays) in [(0.6, true), (0.97, false), (1.0, false), (1.3, false)] {
            let mut e = Extrema::new(0.05);
            for k in 0..=20_000 {
                let t = f64::from(k) * 1e-3;
                e.push(speed(t, 5.0, ratio), t);
            }
            assert_eq!(e.decaying(), decays, "ratio {ratio}");
        }
    }

    /// The SSI of the whole window (10 to 20 s) of [`speed`], from the signal itself.
    fn window_ssi(a0: f64, ratio: f64) -> f64 {
        let ws: Vec<f64> =
            (10_000..=20_000).map(|k| speed(f64::from(k) * 1e-3, a0, ratio)).collect();
        let min = ws.iter().copied().fold(f64::INFINITY, f64::min);
        let max = ws.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = ws.iter().sum::<f64>() / ws.len() as f64;
        (max - min) / (2.0 * mean)
    }

    /// A decaying oscillation with a still collar settles as converging inside the window,
    /// with SSI bounds around the SSI of the whole window; a sustained or growing one never
    /// does (the rest of the window could hold larger swings).
    #[test]
    fn a_decaying_oscillation_converges_and_a_sustained_one_does_not() {
        // Halving every period from 40 rad/s: the window's first peak (11.25 s) is 8.4 rad/s
        // above Ω, SSI about 0.6.
        let st = run(|t| speed(t, 40.0, 0.5)).expect("settles");
        let SettleKind::Converging { ssi_bounds: (lo, hi) } = st.kind else { panic!("{st:?}") };
        // The window's first trough is at 13.75 s: stopped once it is confirmed.
        assert!(st.t > 13.75 && st.t < 14.5, "{st:?}");
        let ssi = window_ssi(40.0, 0.5);
        assert!(lo <= ssi && ssi <= hi && lo > crate::metrics::SSI_SMOOTH, "{lo} {ssi} {hi}");
        for ratio in [1.0, 1.2] {
            let st = run(|t| speed(t, 4.0, ratio));
            let kind = st.map(|s| s.kind);
            assert!(!matches!(kind, Some(SettleKind::Converging { .. })), "{ratio}: {st:?}");
        }
    }

    /// A decaying oscillation whose window SSI sits on the smooth threshold does not
    /// converge early: its bounds straddle it, and only the rest of the window can tell.
    /// Slightly off it on either side, it does, on the right side.
    #[test]
    fn an_oscillation_on_the_smooth_threshold_runs_on() {
        // The window SSI grows with the amplitude (the mean too, a little): bisect.
        let (mut lo, mut hi) = (0.0, 40.0);
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            if window_ssi(mid, 0.5) < crate::metrics::SSI_SMOOTH { lo = mid } else { hi = mid }
        }
        let on_threshold = 0.5 * (lo + hi);
        // Only in the window's last second, when the rest can no longer move the mean, do
        // the bounds close in on one side (here, just below 0.2).
        let st = run(|t| speed(t, on_threshold, 0.5));
        let early = |s: &Settled| matches!(s.kind, SettleKind::Converging { .. }) && s.t < 19.0;
        assert!(!st.as_ref().is_some_and(early), "{st:?}");
        for (scale, smooth) in [(0.8, true), (1.25, false)] {
            let st = run(|t| speed(t, scale * on_threshold, 0.5)).expect("settles");
            let SettleKind::Converging { ssi_bounds: (lo, hi) } = st.kind else { panic!("{st:?}") };
            assert_eq!(hi < crate::metrics::SSI_SMOOTH, smooth, "{scale}: {lo} {hi}");
            assert_eq!(lo < crate::metrics::SSI_SMOOTH, smooth, "{scale}: {lo} {hi}");
        }
    }

    fn metrics(contact: f64, roll: f64, fan: f64) -> Metrics {
        Metrics {
            samples: 1000,
            contact_fraction: contact,
            roll_fraction: roll,
            fan_span_deg: fan,
            mean_phi_dot: OMEGA,
            min_phi_dot: OMEGA - 1.0,
            max_phi_dot: OMEGA + 1.0,
            orbit_mean: 0.1,
            set_speed: OMEGA,
            ..Metrics::default()
        }
    }

    /// Lateral robustness: metrics that vary from window to window but stay far from every
    /// threshold are robust; the same spread next to a threshold (roll share 0.05) is not,
    /// nor a window in another state.
    #[test]
    fn lateral_state_is_robust_only_far_from_its_thresholds() {
        let so_far = metrics(1.0, 0.0, 25.0);
        let recent = [metrics(1.0, 0.0, 15.0), metrics(1.0, 0.01, 38.0), metrics(1.0, 0.0, 22.0)];
        assert_eq!(so_far.lateral_state(), crate::LateralState::Sliding);
        assert!(lateral_robust(&so_far, &recent, 5.0));
        // Roll shares 0.03 to 0.045: widened by their spread they reach 0.06, past 0.05.
        let near = [metrics(1.0, 0.03, 20.0), metrics(1.0, 0.045, 20.0), metrics(1.0, 0.04, 20.0)];
        assert!(near.iter().all(|m| m.lateral_state() == crate::LateralState::Sliding));
        assert!(!lateral_robust(&metrics(1.0, 0.04, 20.0), &near, 5.0));
        // One window tumbling (fan over 90°).
        let other = [metrics(1.0, 0.0, 15.0), metrics(1.0, 0.0, 95.0), metrics(1.0, 0.0, 22.0)];
        assert!(!lateral_robust(&so_far, &other, 5.0));
        // An orbit off the wall growing 0.01 clearances a window, from 0.24 to 0.26: pure
        // rotation now, a whirl (0.3) in 4 more windows at that rate, not in 2.
        let orbit =
            |o: f64| Metrics { contact_fraction: 0.0, orbit_mean: o, ..metrics(0.0, 0.0, 0.0) };
        let growing = [orbit(0.24), orbit(0.25), orbit(0.26)];
        assert_eq!(orbit(0.25).lateral_state(), crate::LateralState::PureRotation);
        assert!(!lateral_robust(&orbit(0.25), &growing, 6.0));
        assert!(lateral_robust(&orbit(0.25), &growing, 2.0));
    }
}
