//! The settled tests' tolerances and the predicates that compare two windows or two
//! cycles with them.

use crate::metrics::Metrics;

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
pub(super) fn drift_steps(steps: f64) -> f64 {
    if steps.is_finite() { steps.max(1.0) } else { 1.0 }
}

/// True when the change from `x` to the later `y`, carried on for `steps` more windows, stays
/// short of `y`'s nearest threshold.
pub(super) fn drift_within(x: f64, y: f64, thresholds: &[f64], steps: f64) -> bool {
    let margin = thresholds.iter().map(|t| (y - t).abs()).fold(f64::INFINITY, f64::min);
    (x - y).abs() * steps < margin
}

/// The whirl ratio is defined in both windows (the collar turns at least
/// [`crate::MIN_SPIN_REVS`] in each; otherwise the classifier reads it as 0).
pub(super) fn whirl_defined(m: &Metrics, n: &Metrics) -> bool {
    use crate::metrics::MIN_SPIN_REVS;
    m.spin_revs.abs() >= MIN_SPIN_REVS && n.spin_revs.abs() >= MIN_SPIN_REVS
}

/// True when the classifier reads the whirl ratio of `m`: not off the wall with an orbit
/// under [`crate::ORBIT_THRESHOLD`] (pure rotation, or at rest), where only the orbit and the
/// contact name the state. There the ratio about the small orbit's mean centre may wander
/// from one window to the next without meaning anything; the orbit's and the contact's own
/// checks see a crossing into a state that reads it.
pub(super) fn whirl_read(m: &Metrics) -> bool {
    use crate::metrics::{CONTACT_NONE, ORBIT_THRESHOLD};
    !(m.contact_fraction < CONTACT_NONE && m.orbit_mean < ORBIT_THRESHOLD)
}

/// The whirl-ratio thresholds the classifier applies to `n`: ±0.3 off the wall (the ratio
/// about the orbit's mean centre), ±0.2 otherwise (about the hole axis).
pub(super) fn whirl_thresholds(n: &Metrics) -> &'static [f64] {
    use crate::metrics::{CONTACT_NONE, OFF_WALL_WHIRL_RATIO_THRESHOLD, WHIRL_RATIO_THRESHOLD};
    if n.contact_fraction < CONTACT_NONE {
        &[-OFF_WALL_WHIRL_RATIO_THRESHOLD, OFF_WALL_WHIRL_RATIO_THRESHOLD]
    } else {
        &[-WHIRL_RATIO_THRESHOLD, WHIRL_RATIO_THRESHOLD]
    }
}

/// True when two consecutive windows agree on the lateral metrics (contact, roll, fan,
/// orbit, whirl ratio) within the tolerances of [`windows_agree`].
pub(super) fn lateral_agree(m: &Metrics, n: &Metrics) -> bool {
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
