//! Window metrics of MODEL.md section 5 and the lateral / torsional state classifier.
//!
//! [`MetricsWindow`] keeps a ring buffer of compact samples of fixed capacity (allocated once,
//! at construction): pushing a sample never allocates, memory is bounded whatever the run
//! length, and [`MetricsWindow::metrics`] summarises the samples currently held.

use crate::dynamics::Sample;
use crate::math::{atan2, floor, sqrt, wrap_deg};
use alloc::vec::Vec;
use core::f64::consts::PI;
use core::fmt;

/// |slip velocity| below which a contact sample counts as rolling without slip (m/s).
pub const ROLL_SLIP_THRESHOLD: f64 = 5e-3;
/// Spin revolutions in a window below which [`Metrics::whirl_ratio`] and
/// [`Metrics::whirl_ratio_axis`] are 0.
pub const MIN_SPIN_REVS: f64 = 0.1;
/// Bit speed below which a sample counts as bit stick (rad/s).
pub const BIT_STICK_THRESHOLD: f64 = 0.1;

/// The mean period of the bit's stick-slip in a record of `(t, bit speed)` samples in time
/// order (s, rad/s): the mean time between the starts of its sticks (the speed falling below
/// [`BIT_STICK_THRESHOLD`]); `None` with fewer than two starts.
pub fn stick_slip_period_s(samples: impl IntoIterator<Item = (f64, f64)>) -> Option<f64> {
    let (mut first, mut last, mut starts) = (0.0, 0.0, 0u32);
    // A record that opens stuck has not seen that stick start.
    let mut stuck = true;
    for (t, phi_dot) in samples {
        let now = phi_dot < BIT_STICK_THRESHOLD;
        if now && !stuck {
            if starts == 0 {
                first = t;
            }
            last = t;
            starts += 1;
        }
        stuck = now;
    }
    (starts >= 2).then(|| (last - first) / f64::from(starts - 1))
}

/// One sample as the window keeps it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct WindowSample {
    beta_deg: f32,
    in_contact: bool,
    rolling: bool,
    /// Position of the centre (m; f32 resolves far below a micrometre at these sizes).
    x: f32,
    y: f32,
    phi: f64,
    phi_dot: f64,
    abs_wall_torque: f64,
    psi_unwrapped: f64,
}

/// A sliding window of samples with bounded memory.
#[derive(Clone, Debug)]
pub struct MetricsWindow {
    buf: Vec<WindowSample>,
    capacity: usize,
    head: usize,
    len: usize,
    last_psi: Option<f64>,
    psi_unwrapped: f64,
    clearance: f64,
    set_speed: f64,
}

/// The section-5 metrics over a window.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Metrics {
    /// Number of samples summarised.
    pub samples: usize,
    /// Share of samples with F_n > 0.
    pub contact_fraction: f64,
    /// Share of contact samples with |v_slip| < 5 mm/s (0 when there is no contact). A
    /// collar that does not turn (bit stuck) has no slip either, so it counts here.
    pub roll_fraction: f64,
    /// Share of contact samples rolling without slip *while the collar turns* (φ̇ at least
    /// [`BIT_STICK_THRESHOLD`]): real rolling, not standing still with a stuck bit.
    pub turning_roll_fraction: f64,
    /// 98th minus 2nd percentile of β over contact samples (°; 0 without contact).
    pub fan_span_deg: f64,
    /// Median of β over contact samples (°; 0 without contact).
    pub fan_center_deg: f64,
    /// 2nd percentile of β over contact samples (°; 0 without contact): the fan's low edge.
    pub fan_low_deg: f64,
    /// 98th percentile of β over contact samples (°; 0 without contact): the fan's high edge.
    pub fan_high_deg: f64,
    /// Net whirl revolutions of the centre, positive with the spin, counted the way the
    /// classifier counts them: off the wall (contact under [`CONTACT_NONE`]) the turns of the
    /// centre about its own mean position over the window, which is where an orbit that never
    /// touches the wall goes round (a sagging collar's orbit does not enclose the hole axis);
    /// otherwise the net change of the unwrapped angle ψ about the hole axis / 2π, the
    /// rolling kinematics of motion on the wall.
    pub whirl_revs: f64,
    /// Share of samples with φ̇ < 0.1 rad/s.
    pub bit_stick_fraction: f64,
    /// Stick-slip index (max φ̇ − min φ̇) / (2 mean φ̇); 0 when mean φ̇ ≤ 0.
    pub ssi: f64,
    /// Mean bit speed (rad/s).
    pub mean_phi_dot: f64,
    /// Minimum bit speed (rad/s).
    pub min_phi_dot: f64,
    /// Maximum bit speed (rad/s).
    pub max_phi_dot: f64,
    /// Mean |wall friction torque| (N·m).
    pub mean_abs_wall_torque: f64,
    /// Mean distance of the centre from its own mean position, over the radial clearance
    /// (0: the centre stays put, even when it sags off the hole axis; about 0.5: an orbit of
    /// half the clearance).
    pub orbit_mean: f64,
    /// Net spin revolutions of the collar in the window (φ change / 2π).
    pub spin_revs: f64,
    /// Whirl revolutions per spin revolution, `whirl_revs / |spin_revs|`: + with the spin
    /// (1 for a synchronous forward whirl, about −R/δ for rolling backward whirl); 0 when the
    /// collar turns less than [`MIN_SPIN_REVS`] in the window (a ratio of two small numbers
    /// would be noise). The ratio the classifier reads: about the orbit's mean centre off the
    /// wall, about the hole axis otherwise (see [`Metrics::whirl_revs`]).
    pub whirl_ratio: f64,
    /// Turns of the centre about the hole axis (ψ) per spin revolution, whatever the contact,
    /// with the same sign and guard as [`Metrics::whirl_ratio`] (equal to it unless the collar
    /// is off the wall). Off the wall this is about 0 for an orbit round a sagged rest position,
    /// which does not go round the axis.
    pub whirl_ratio_axis: f64,
    /// The top drive's speed set point Ω when the window was summarised (rad/s).
    pub set_speed: f64,
}

impl MetricsWindow {
    /// A window holding at most `capacity` samples (at least 1).
    pub fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            // Reserved, not filled: the pages are touched only as samples arrive (a settled
            // run's 10 s cycle windows often hold a few seconds).
            buf: Vec::with_capacity(capacity),
            capacity,
            head: 0,
            len: 0,
            last_psi: None,
            psi_unwrapped: 0.0,
            clearance: 1.0,
            set_speed: 0.0,
        }
    }

    /// The radial clearance δ that [`Metrics::orbit_mean`] is measured in and the top drive's
    /// set point Ω reported in [`Metrics::set_speed`] (the [`crate::Recorder`] sets both from
    /// its model).
    pub fn set_scales(&mut self, clearance: f64, set_speed: f64) {
        self.clearance = clearance;
        self.set_speed = set_speed;
    }

    /// Capacity in samples.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Samples currently held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when no sample is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Forget every sample.
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
        self.last_psi = None;
        self.psi_unwrapped = 0.0;
    }

    /// Add a sample, dropping the oldest when full. The whirl angle is unwrapped between
    /// consecutive pushes, so push often enough that ψ moves less than half a turn between
    /// two of them.
    pub fn push(&mut self, s: &Sample) {
        if let Some(last) = self.last_psi {
            let mut d = s.psi - last;
            d -= 2.0 * PI * floor((d + PI) / (2.0 * PI));
            self.psi_unwrapped += d;
        } else {
            self.psi_unwrapped = s.psi;
        }
        self.last_psi = Some(s.psi);
        let in_contact = s.in_contact();
        let w = WindowSample {
            beta_deg: s.beta.to_degrees() as f32,
            in_contact,
            rolling: in_contact && s.slip_velocity.abs() < ROLL_SLIP_THRESHOLD,
            x: s.state.x as f32,
            y: s.state.y as f32,
            phi: s.state.phi,
            phi_dot: s.state.phi_dot,
            abs_wall_torque: s.wall_torque.abs(),
            psi_unwrapped: self.psi_unwrapped,
        };
        let idx = (self.head + self.len) % self.capacity;
        // Until the buffer is first full, head is 0 and idx is at most its length.
        if idx < self.buf.len() {
            self.buf[idx] = w;
        } else {
            self.buf.push(w);
        }
        if self.len < self.capacity {
            self.len += 1;
        } else {
            self.head = (self.head + 1) % self.capacity;
        }
    }

    fn iter(&self) -> impl Iterator<Item = &WindowSample> + '_ {
        (0..self.len).map(move |i| &self.buf[(self.head + i) % self.capacity])
    }

    /// Net turns (counter-clockwise positive) of the centre about the point (`mx`, `my`) from
    /// the oldest sample held to the newest: the angle between consecutive samples' offsets
    /// from that point, each taken in (−π, π] and summed (samples 1 ms apart move far less
    /// than half a turn). A sample exactly at the point has no angle and is skipped.
    fn turns_about(&self, mx: f64, my: f64) -> f64 {
        let mut last: Option<(f64, f64)> = None;
        let mut angle = 0.0;
        for w in self.iter() {
            let (dx, dy) = (f64::from(w.x) - mx, f64::from(w.y) - my);
            if dx == 0.0 && dy == 0.0 {
                continue;
            }
            if let Some((px, py)) = last {
                angle += atan2(px * dy - py * dx, px * dx + py * dy);
            }
            last = Some((dx, dy));
        }
        angle / (2.0 * PI)
    }

    /// Summarise the samples held. Allocates one scratch buffer for the percentiles.
    pub fn metrics(&self) -> Metrics {
        if self.len == 0 {
            return Metrics::default();
        }
        let n = self.len as f64;
        let mut contact = 0usize;
        let mut rolling = 0usize;
        let mut turning_rolling = 0usize;
        let mut stick = 0usize;
        let mut sum_w = 0.0;
        let mut min_w = f64::INFINITY;
        let mut max_w = f64::NEG_INFINITY;
        let mut sum_wall = 0.0;
        let (mut sum_x, mut sum_y) = (0.0, 0.0);
        let mut betas: Vec<f32> = Vec::with_capacity(self.len);
        for w in self.iter() {
            sum_x += f64::from(w.x);
            sum_y += f64::from(w.y);
            if w.in_contact {
                contact += 1;
                betas.push(w.beta_deg);
                if w.rolling {
                    rolling += 1;
                    if w.phi_dot >= BIT_STICK_THRESHOLD {
                        turning_rolling += 1;
                    }
                }
            }
            if w.phi_dot < BIT_STICK_THRESHOLD {
                stick += 1;
            }
            sum_w += w.phi_dot;
            min_w = min_w.min(w.phi_dot);
            max_w = max_w.max(w.phi_dot);
            sum_wall += w.abs_wall_torque;
        }
        let mean_w = sum_w / n;
        let (first, last) =
            (&self.buf[self.head], &self.buf[(self.head + self.len - 1) % self.capacity]);
        let spin_sign = if mean_w < 0.0 { -1.0 } else { 1.0 };
        let axis_revs = spin_sign * (last.psi_unwrapped - first.psi_unwrapped) / (2.0 * PI);
        let spin_revs = (last.phi - first.phi) / (2.0 * PI);
        let (mx, my) = (sum_x / n, sum_y / n);
        let contact_fraction = contact as f64 / n;
        let whirl_revs = if contact_fraction < CONTACT_NONE {
            spin_sign * self.turns_about(mx, my)
        } else {
            axis_revs
        };
        let per_spin_rev = |revs: f64| {
            if spin_revs.abs() >= MIN_SPIN_REVS { revs / spin_revs.abs() } else { 0.0 }
        };
        let distance = |w: &WindowSample| {
            let (dx, dy) = (f64::from(w.x) - mx, f64::from(w.y) - my);
            sqrt(dx * dx + dy * dy)
        };
        let orbit = self.iter().map(distance).sum::<f64>() / n;
        let (fan_low_deg, fan_high_deg, fan_center_deg) = if betas.is_empty() {
            (0.0, 0.0, 0.0)
        } else {
            betas.sort_unstable_by(f32::total_cmp);
            unwrap_at_largest_gap(&mut betas);
            let p = |q: f64| f64::from(percentile_sorted(&betas, q));
            (p(0.02), p(0.98), wrap_deg(p(0.5)))
        };
        Metrics {
            samples: self.len,
            contact_fraction,
            roll_fraction: if contact > 0 { rolling as f64 / contact as f64 } else { 0.0 },
            turning_roll_fraction: if contact > 0 {
                turning_rolling as f64 / contact as f64
            } else {
                0.0
            },
            fan_span_deg: fan_high_deg - fan_low_deg,
            fan_center_deg,
            fan_low_deg,
            fan_high_deg,
            whirl_revs,
            bit_stick_fraction: stick as f64 / n,
            ssi: if mean_w > 1e-9 { (max_w - min_w) / (2.0 * mean_w) } else { 0.0 },
            mean_phi_dot: mean_w,
            min_phi_dot: min_w,
            max_phi_dot: max_w,
            mean_abs_wall_torque: sum_wall / n,
            orbit_mean: orbit / self.clearance,
            spin_revs,
            whirl_ratio: per_spin_rev(whirl_revs),
            whirl_ratio_axis: per_spin_rev(axis_revs),
            set_speed: self.set_speed,
        }
    }
}

/// Make sorted contact angles (degrees, in (−180°, 180°]) one unbroken arc: cut the circle
/// at the largest gap between neighbouring samples instead of at ±180°. When that gap is the
/// one across ±180° (contact anywhere but the high side: the usual case) nothing changes;
/// otherwise the angles below the gap are moved up by 360° and the slice stays sorted, so
/// its percentiles describe the arc even when it straddles the high side (`fan_high_deg`
/// may then exceed 180°). See docs/MODEL-NOTES.md.
fn unwrap_at_largest_gap(sorted: &mut [f32]) {
    let n = sorted.len();
    if n < 2 {
        return;
    }
    let mut cut = n - 1; // the gap after sorted[cut]; n − 1 is the gap across ±180°
    let mut widest = sorted[0] + 360.0 - sorted[n - 1];
    for i in 0..n - 1 {
        let gap = sorted[i + 1] - sorted[i];
        if gap > widest {
            widest = gap;
            cut = i;
        }
    }
    if cut < n - 1 {
        for b in &mut sorted[..=cut] {
            *b += 360.0;
        }
        sorted.rotate_left(cut + 1);
    }
}

/// Nearest-rank percentile of a sorted, non-empty slice, `q` in [0, 1].
fn percentile_sorted(sorted: &[f32], q: f64) -> f32 {
    let idx = floor(q * (sorted.len() - 1) as f64 + 0.5) as usize;
    sorted[idx.min(sorted.len() - 1)]
}

/// Mean bit speed below which the collar does not turn (rad/s): [`LateralState::AtRest`].
pub const AT_REST_SPEED: f64 = BIT_STICK_THRESHOLD;
/// [`Metrics::orbit_mean`] from which the centre orbits rather than turning in place.
pub const ORBIT_THRESHOLD: f64 = 0.3;
/// |[`Metrics::whirl_ratio`]| from which the centre whirls, with the collar on the wall or
/// touching it (contact from [`CONTACT_NONE`] on). A synchronous forward whirl (unbalance) is
/// 1, the fluid-driven whirl above the swirl threshold is sub-synchronous (0.37–0.44: the
/// centre goes round at the span's natural frequency), rolling backward whirl is about −R/δ
/// (−3.25 with the default geometry); stick-slip, sliding and tumbling stay under 0.01.
pub const WHIRL_RATIO_THRESHOLD: f64 = 0.2;
/// |[`Metrics::whirl_ratio`]| (about the orbit's mean centre) from which an orbit off the wall
/// is a whirl; a large orbit off the wall that goes round less than this is
/// [`LateralState::LateralVibration`]. The unbalance whirl off the wall goes round at about
/// 1; docs/MODEL-NOTES.md gives the orbits that do not go round.
pub const OFF_WALL_WHIRL_RATIO_THRESHOLD: f64 = 0.3;
/// [`Metrics::contact_fraction`] below which the collar is off the wall.
pub const CONTACT_NONE: f64 = 0.01;
/// [`Metrics::contact_fraction`] from which the collar stays on the wall.
pub const CONTACT_FULL: f64 = 0.9;
/// [`Metrics::fan_span_deg`] above which contact sweeps too wide to be a fan (°).
pub const FAN_TUMBLING_DEG: f64 = 90.0;
/// [`Metrics::roll_fraction`] below which the contact point slips all the time.
pub const ROLL_SLIDING: f64 = 0.05;
/// [`Metrics::set_speed`] below which the top drive is stopped (rad/s).
pub const SET_SPEED_STOPPED: f64 = 0.1;

/// Lateral motion state over a window (MODEL.md section 5 as refined in docs/MODEL-NOTES.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LateralState {
    /// The collar does not turn (mean bit speed under 0.1 rad/s) and its centre stays put:
    /// the top drive is stopped, or the bit is stuck for the whole window.
    AtRest,
    /// Off the wall (contact < 0.01) and the centre stays near its mean position
    /// (orbit < 0.3 of the clearance): the collar turns in place.
    PureRotation,
    /// The centre goes round with the spin: off the wall, an orbit of at least 0.3 of the
    /// clearance turning at least 0.3 times per spin turn about its mean centre; touching the
    /// wall, a whirl ratio about the hole axis of at least 0.2.
    ForwardWhirl,
    /// The centre goes round against the spin: the same rules with the ratio at most −0.3 off
    /// the wall or −0.2 touching it (rolling round the wall).
    BackwardWhirl,
    /// Off the wall, the centre swings over at least 0.3 of the clearance about its mean
    /// position without going round (|whirl ratio about that centre| under 0.3): an orbit with
    /// no sense of circling, which names neither whirl.
    LateralVibration,
    /// Contact comes and goes (0.01 ≤ contact < 0.9), or sweeps more than 90°.
    Tumbling,
    /// On the wall, the contact point sticks (rolls, or stands still with a stuck bit) for
    /// 5 % or more of the contact time and slips the rest.
    StickSlip,
    /// On the wall, slipping more than 95 % of the time.
    Sliding,
}

impl LateralState {
    /// Every lateral state, in classification order.
    pub const ALL: [LateralState; 8] = [
        Self::AtRest,
        Self::PureRotation,
        Self::ForwardWhirl,
        Self::BackwardWhirl,
        Self::LateralVibration,
        Self::Tumbling,
        Self::StickSlip,
        Self::Sliding,
    ];

    /// The label, as MODEL.md spells it.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::AtRest => "at rest",
            Self::PureRotation => "pure rotation",
            Self::ForwardWhirl => "forward whirl",
            Self::BackwardWhirl => "backward whirl",
            Self::LateralVibration => "lateral vibration",
            Self::Tumbling => "tumbling",
            Self::StickSlip => "stick-slip",
            Self::Sliding => "sliding",
        }
    }

    /// Classify window metrics, rules in the order of [`LateralState::ALL`] (see each
    /// variant). MODEL.md's `creeping` (roll > 95 % of the contact time) is not a window
    /// state here: rolling without slip while the collar turns moves the centre round the
    /// wall at −R/δ times the spin, which is a backward whirl by the whirl-ratio rule, and
    /// a collar that rolls without turning is standing still. Creeping is the instantaneous
    /// motion phase ([`crate::MotionPhase::Creeping`]) inside stick-slip. docs/MODEL-NOTES.md
    /// gives the evidence.
    pub fn classify(m: &Metrics) -> Self {
        if m.mean_phi_dot.abs() < AT_REST_SPEED && m.orbit_mean < ORBIT_THRESHOLD {
            Self::AtRest
        } else if m.contact_fraction < CONTACT_NONE {
            // Off the wall `whirl_ratio` is about the orbit's own mean centre.
            if m.orbit_mean < ORBIT_THRESHOLD {
                Self::PureRotation
            } else if m.whirl_ratio >= OFF_WALL_WHIRL_RATIO_THRESHOLD {
                Self::ForwardWhirl
            } else if m.whirl_ratio <= -OFF_WALL_WHIRL_RATIO_THRESHOLD {
                Self::BackwardWhirl
            } else {
                Self::LateralVibration
            }
        } else if m.whirl_ratio >= WHIRL_RATIO_THRESHOLD {
            Self::ForwardWhirl
        } else if m.whirl_ratio <= -WHIRL_RATIO_THRESHOLD {
            Self::BackwardWhirl
        } else if m.contact_fraction < CONTACT_FULL || m.fan_span_deg > FAN_TUMBLING_DEG {
            Self::Tumbling
        } else if m.roll_fraction < ROLL_SLIDING {
            Self::Sliding
        } else {
            Self::StickSlip
        }
    }
}

impl fmt::Display for LateralState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Torsional state of the bit over a window (MODEL.md section 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TorsionalState {
    /// Nothing turns: the top drive is stopped (set point under 0.1 rad/s) and so is the bit.
    AtRest,
    /// The bit stops (φ̇ < 0.1 rad/s) at least once in the window.
    BitStickSlip,
    /// Bit speed varies by less than ±20 % of its mean (SSI < 0.2).
    Smooth,
    /// Bit speed varies more than that, without stopping.
    TorsionalOscillation,
}

/// SSI below which the bit turns smoothly.
pub const SSI_SMOOTH: f64 = 0.2;

impl TorsionalState {
    /// Every torsional state.
    pub const ALL: [TorsionalState; 4] =
        [Self::AtRest, Self::BitStickSlip, Self::Smooth, Self::TorsionalOscillation];

    /// The label, as MODEL.md spells it.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::AtRest => "at rest",
            Self::BitStickSlip => "bit stick-slip",
            Self::Smooth => "smooth",
            Self::TorsionalOscillation => "torsional oscillation",
        }
    }

    /// Classify window metrics.
    pub fn classify(m: &Metrics) -> Self {
        if m.set_speed.abs() < SET_SPEED_STOPPED && m.mean_phi_dot.abs() < AT_REST_SPEED {
            Self::AtRest
        } else if m.bit_stick_fraction > 0.0 {
            Self::BitStickSlip
        } else if m.ssi < SSI_SMOOTH {
            Self::Smooth
        } else {
            Self::TorsionalOscillation
        }
    }
}

impl fmt::Display for TorsionalState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Metrics {
    /// The MODEL.md section-5 metrics by name, in MODEL.md order (the columns of a sweep).
    pub const MODEL_NAMES: [&'static str; 7] = [
        "contact_fraction",
        "roll_fraction",
        "fan_span_deg",
        "fan_center_deg",
        "whirl_revs",
        "bit_stick_fraction",
        "ssi",
    ];

    /// The values of [`Metrics::MODEL_NAMES`], in the same order.
    pub fn model_values(&self) -> [f64; 7] {
        [
            self.contact_fraction,
            self.roll_fraction,
            self.fan_span_deg,
            self.fan_center_deg,
            self.whirl_revs,
            self.bit_stick_fraction,
            self.ssi,
        ]
    }

    /// Lateral state of these metrics.
    pub fn lateral_state(&self) -> LateralState {
        LateralState::classify(self)
    }

    /// Torsional state of these metrics.
    pub fn torsional_state(&self) -> TorsionalState {
        TorsionalState::classify(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Sample;
    use crate::state::State;

    fn sample(psi: f64, contact: bool, slip: f64, phi_dot: f64) -> Sample {
        let mut beta = psi + PI / 2.0;
        if beta > PI {
            beta -= 2.0 * PI;
        }
        Sample {
            psi,
            beta,
            normal_force: if contact { 100.0 } else { 0.0 },
            slip_velocity: slip,
            state: State { phi_dot, ..State::default() },
            ..Sample::default()
        }
    }

    #[test]
    fn whirl_is_unwrapped_across_the_branch_cut_and_signed_with_the_spin() {
        let mut w = MetricsWindow::new(1000);
        // Two and a half turns backward (ψ decreasing) while spinning forward.
        for i in 0..=500 {
            let psi = -(i as f64) * (2.5 * 2.0 * PI / 500.0);
            let wrapped = psi - 2.0 * PI * ((psi + PI) / (2.0 * PI)).floor();
            let mut s = sample(wrapped, true, 0.1, 5.0);
            s.state.phi = 2.0 * PI * i as f64 / 500.0; // one spin revolution in the window
            w.push(&s);
        }
        let m = w.metrics();
        assert!((m.whirl_revs + 2.5).abs() < 1e-9, "{m:?}");
        assert!((m.spin_revs - 1.0).abs() < 1e-9 && (m.whirl_ratio + 2.5).abs() < 1e-9, "{m:?}");
        assert_eq!(m.lateral_state(), LateralState::BackwardWhirl);
    }

    #[test]
    fn fan_percentiles_and_fractions() {
        let mut w = MetricsWindow::new(10_000);
        // β uniform over −40°..0° on the wall, half of the samples rolling.
        for i in 0..=1000 {
            let beta_deg = -40.0 + 40.0 * i as f64 / 1000.0;
            let psi = (beta_deg - 90.0).to_radians();
            w.push(&sample(psi, true, if i % 2 == 0 { 0.0 } else { 0.5 }, 1.0));
        }
        let m = w.metrics();
        assert!((m.fan_span_deg - 0.96 * 40.0).abs() < 0.1, "{m:?}");
        assert!((m.fan_center_deg + 20.0).abs() < 0.1, "{m:?}");
        assert!((m.roll_fraction - 0.5).abs() < 0.01, "{m:?}");
        assert_eq!(m.contact_fraction, 1.0);
        assert_eq!(m.lateral_state(), LateralState::StickSlip);
        assert_eq!(m.torsional_state(), TorsionalState::Smooth);
    }

    #[test]
    fn a_fan_straddling_the_high_side_is_one_arc_not_a_full_circle() {
        // β uniform over 160°..200°, i.e. across ±180°: a 40° arc centred on the high side.
        let mut w = MetricsWindow::new(10_000);
        for i in 0..=1000 {
            let beta_deg = 160.0 + 40.0 * i as f64 / 1000.0;
            let psi = (beta_deg - 90.0).to_radians();
            w.push(&sample(psi, true, 0.0, 1.0));
        }
        let m = w.metrics();
        assert!((m.fan_span_deg - 0.96 * 40.0).abs() < 0.2, "{m:?}");
        assert!((m.fan_center_deg.abs() - 180.0).abs() < 0.2, "{m:?}");
        assert!((m.fan_low_deg - 160.8).abs() < 0.2 && (m.fan_high_deg - 199.2).abs() < 0.2);
        // The usual low-side fan is unchanged by the rule (cut across ±180°).
        let mut low = MetricsWindow::new(100);
        for b in [-30.0_f64, -10.0, 10.0] {
            low.push(&sample((b - 90.0).to_radians(), true, 0.0, 1.0));
        }
        let m = low.metrics();
        assert!((m.fan_low_deg + 30.0).abs() < 1e-4 && (m.fan_high_deg - 10.0).abs() < 1e-4);
    }

    #[test]
    fn ring_buffer_keeps_only_the_newest_samples() {
        let mut w = MetricsWindow::new(100);
        for _ in 0..100 {
            w.push(&sample(-PI / 2.0, true, 0.0, 0.0));
        }
        for _ in 0..100 {
            w.push(&sample(0.0, false, 0.0, 4.0));
        }
        let m = w.metrics();
        assert_eq!(w.len(), 100);
        assert_eq!(m.contact_fraction, 0.0);
        assert_eq!(m.bit_stick_fraction, 0.0);
        assert_eq!(m.lateral_state(), LateralState::PureRotation);
    }

    /// Every classifier rule at its threshold and just either side of it (ε = 1e-6): each
    /// row is one threshold of docs/MODEL-NOTES.md's table, so moving any threshold, or
    /// turning a `<` into `<=`, fails a row.
    #[test]
    fn classifier_table_at_each_threshold() {
        use LateralState::*;
        const E: f64 = 1e-6;
        // Turning on the wall, alternately sticking and slipping over a 30° fan.
        let wall = Metrics {
            contact_fraction: 1.0,
            roll_fraction: 0.5,
            fan_span_deg: 30.0,
            mean_phi_dot: 6.0,
            set_speed: 6.0,
            orbit_mean: 0.1,
            spin_revs: 10.0,
            ..Metrics::default()
        };
        let off = Metrics { contact_fraction: 0.0, roll_fraction: 0.0, fan_span_deg: 0.0, ..wall };
        let rows: [(&str, Metrics, LateralState); 26] = [
            ("on the wall", wall, StickSlip),
            ("bit speed just under 0.1", Metrics { mean_phi_dot: 0.1 - E, ..wall }, AtRest),
            ("bit speed at 0.1", Metrics { mean_phi_dot: 0.1, ..wall }, StickSlip),
            ("backward bit speed", Metrics { mean_phi_dot: -0.1 + E, ..wall }, AtRest),
            (
                "still but orbiting",
                Metrics { mean_phi_dot: 0.0, orbit_mean: 0.3, ..off },
                LateralVibration,
            ),
            (
                "still, orbit under 0.3",
                Metrics { mean_phi_dot: 0.0, orbit_mean: 0.3 - E, ..off },
                AtRest,
            ),
            ("off the wall", off, PureRotation),
            ("off, orbit just under 0.3", Metrics { orbit_mean: 0.3 - E, ..off }, PureRotation),
            (
                "off, orbit 0.3, not going round",
                Metrics { orbit_mean: 0.3, ..off },
                LateralVibration,
            ),
            (
                "off, orbit 0.3, ratio 0.3",
                Metrics { orbit_mean: 0.3, whirl_ratio: 0.3, ..off },
                ForwardWhirl,
            ),
            (
                "off, orbit 0.3, ratio under 0.3",
                Metrics { orbit_mean: 0.3, whirl_ratio: 0.3 - E, ..off },
                LateralVibration,
            ),
            (
                "off, orbit 0.3, ratio -0.3",
                Metrics { orbit_mean: 0.3, whirl_ratio: -0.3, ..off },
                BackwardWhirl,
            ),
            (
                "off, orbit 0.3, ratio over -0.3",
                Metrics { orbit_mean: 0.3, whirl_ratio: -0.3 + E, ..off },
                LateralVibration,
            ),
            (
                "off, orbit under 0.3, ratio 1",
                Metrics { orbit_mean: 0.3 - E, whirl_ratio: 1.0, ..off },
                PureRotation,
            ),
            (
                "contact just under 0.01",
                Metrics { contact_fraction: 0.01 - E, ..off },
                PureRotation,
            ),
            ("contact 0.01", Metrics { contact_fraction: 0.01, ..wall }, Tumbling),
            ("whirl ratio 0.2", Metrics { whirl_ratio: 0.2, ..wall }, ForwardWhirl),
            ("whirl ratio under 0.2", Metrics { whirl_ratio: 0.2 - E, ..wall }, StickSlip),
            ("whirl ratio -0.2", Metrics { whirl_ratio: -0.2, ..wall }, BackwardWhirl),
            ("whirl ratio over -0.2", Metrics { whirl_ratio: -0.2 + E, ..wall }, StickSlip),
            ("contact just under 0.9", Metrics { contact_fraction: 0.9 - E, ..wall }, Tumbling),
            ("contact 0.9", Metrics { contact_fraction: 0.9, ..wall }, StickSlip),
            ("fan 90", Metrics { fan_span_deg: 90.0, ..wall }, StickSlip),
            ("fan over 90", Metrics { fan_span_deg: 90.0 + E, ..wall }, Tumbling),
            ("roll just under 0.05", Metrics { roll_fraction: 0.05 - E, ..wall }, Sliding),
            ("roll 0.05", Metrics { roll_fraction: 0.05, ..wall }, StickSlip),
        ];
        for (what, m, want) in rows {
            assert_eq!(LateralState::classify(&m), want, "{what}: {m:?}");
        }
        // Rolling all the time while turning is classified by its whirl, never "creeping".
        assert_eq!(LateralState::classify(&Metrics { roll_fraction: 1.0, ..wall }), StickSlip);

        use TorsionalState as T;
        let t = |m: Metrics| TorsionalState::classify(&m);
        let stopped = Metrics { set_speed: 0.1 - E, mean_phi_dot: 0.1 - E, ..wall };
        assert_eq!(t(stopped), T::AtRest);
        assert_eq!(
            t(Metrics { set_speed: 0.1, bit_stick_fraction: 1.0, ..stopped }),
            T::BitStickSlip
        );
        assert_eq!(t(Metrics { mean_phi_dot: 0.1, ..stopped }), T::Smooth);
        assert_eq!(t(Metrics { bit_stick_fraction: E, ..wall }), T::BitStickSlip);
        assert_eq!(t(Metrics { ssi: 0.2 - E, ..wall }), T::Smooth);
        assert_eq!(t(Metrics { ssi: 0.2, ..wall }), T::TorsionalOscillation);
    }

    /// The per-sample thresholds of the window at ±ε: rolling is |slip| under 5 mm/s, a stuck
    /// bit is under 0.1 rad/s, contact is a positive normal force.
    #[test]
    fn sample_thresholds_at_plus_minus_epsilon() {
        let frac = |slip: f64, phi_dot: f64, contact: bool| {
            let mut w = MetricsWindow::new(4);
            w.push(&sample(-PI / 2.0, contact, slip, phi_dot));
            let m = w.metrics();
            (m.roll_fraction, m.bit_stick_fraction, m.contact_fraction)
        };
        assert_eq!(frac(5e-3 - 1e-9, 1.0, true).0, 1.0);
        assert_eq!(frac(5e-3, 1.0, true).0, 0.0);
        assert_eq!(frac(-5e-3 + 1e-9, 1.0, true).0, 1.0);
        assert_eq!(frac(0.0, 0.1 - 1e-9, true).1, 1.0);
        assert_eq!(frac(0.0, 0.1, true).1, 0.0);
        assert_eq!(frac(0.0, 1.0, false).2, 0.0);
        assert_eq!(frac(0.0, 1.0, false).0, 0.0, "no contact, no rolling");
    }

    /// A sample off the wall with the centre at `theta` on a circle of radius `r` about
    /// (`cx`, `cy`), the spin angle `phi` turning at `phi_dot`; ψ is the centre's angle about
    /// the hole axis, as the model gives it.
    fn orbiting(cx: f64, cy: f64, r: f64, theta: f64, phi: f64, phi_dot: f64) -> Sample {
        let (x, y) = (cx + r * theta.cos(), cy + r * theta.sin());
        let psi = y.atan2(x);
        Sample {
            psi,
            beta: psi + PI / 2.0,
            state: State { x, y, phi, phi_dot, ..State::default() },
            ..Sample::default()
        }
    }

    /// Invariant: off the wall a whirl is named only when the centre goes round its own mean
    /// position at least 0.3 times per spin turn. A large orbit (0.5 of the clearance) that
    /// goes round 5 times forward and 5.1 times back in 10 spin turns, net −0.01 times per
    /// turn, reads −0.01 and is a lateral vibration, not a backward whirl (the sign of a ratio
    /// that small names nothing).
    #[test]
    fn an_off_wall_orbit_turning_minus_a_hundredth_per_turn_is_no_backward_whirl() {
        let (clearance, r, n) = (0.02, 0.01, 20_000);
        let mut w = MetricsWindow::new(n + 1);
        w.set_scales(clearance, 6.0);
        for k in 0..=n {
            let u = k as f64 / n as f64; // 0..1 over the window
            let phi = 2.0 * PI * 10.0 * u; // 10 spin turns
            // 5 turns forward over the first half, then 5.1 turns back.
            let turns = if u <= 0.5 { 10.0 * u } else { 5.0 - 10.2 * (u - 0.5) };
            w.push(&orbiting(0.0, 0.0, r, 2.0 * PI * turns, phi, 6.0));
        }
        let m = w.metrics();
        assert_eq!(m.contact_fraction, 0.0);
        assert!((m.orbit_mean - 0.5).abs() < 0.01, "{m:?}");
        assert!((m.whirl_ratio + 0.01).abs() < 1e-3, "{m:?}");
        assert!((m.whirl_revs + 0.1).abs() < 1e-2, "{m:?}");
        assert_eq!(m.lateral_state(), LateralState::LateralVibration, "{m:?}");
    }

    /// Invariant: off the wall the whirl ratio is counted about the orbit's mean centre, on the
    /// wall about the hole axis, and `whirl_ratio_axis` is always about the axis. A collar
    /// sagged 15 mm below the axis whose centre circles that point once per spin turn (radius
    /// 8 mm, clearance 20 mm) never goes round the axis: the ratio is +1 (forward whirl) about
    /// its centre and 0 about the axis. The same orbit touching the wall is counted about the
    /// axis.
    #[test]
    fn off_the_wall_the_ratio_is_about_the_orbit_centre_and_on_it_about_the_axis() {
        let n = 10_000;
        let window = |contact: bool| {
            let mut w = MetricsWindow::new(n + 1);
            w.set_scales(0.02, 6.0);
            for k in 0..=n {
                let a = 2.0 * PI * 8.0 * k as f64 / n as f64; // 8 spin and 8 orbit turns
                let mut s = orbiting(0.0, -0.015, 0.008, a, a, 6.0);
                if contact {
                    s.normal_force = 10.0;
                }
                w.push(&s);
            }
            w.metrics()
        };
        let off = window(false);
        assert!((off.whirl_ratio - 1.0).abs() < 1e-6, "{off:?}");
        assert!((off.whirl_revs - 8.0).abs() < 1e-5, "{off:?}");
        assert!(off.whirl_ratio_axis.abs() < 1e-6, "{off:?}");
        assert_eq!(off.lateral_state(), LateralState::ForwardWhirl);
        let on = window(true);
        assert_eq!(on.whirl_ratio, on.whirl_ratio_axis);
        assert!(on.whirl_ratio.abs() < 1e-6, "{on:?}");
    }

    #[test]
    fn labels_are_spelled_as_in_model_md() {
        let lat: Vec<_> = LateralState::ALL.iter().map(|s| s.as_str()).collect();
        assert_eq!(
            lat,
            [
                "at rest",
                "pure rotation",
                "forward whirl",
                "backward whirl",
                "lateral vibration",
                "tumbling",
                "stick-slip",
                "sliding"
            ]
        );
        let tor: Vec<_> = TorsionalState::ALL.iter().map(|s| s.as_str()).collect();
        assert_eq!(tor, ["at rest", "bit stick-slip", "smooth", "torsional oscillation"]);
    }
}
