//! Downhole vibration data as mud-pulse telemetry brings it to the rig floor.
//!
//! A measurement-while-drilling tool in the collar summarises what it measures over a
//! frame of [`TELEMETRY_FRAME_S`] and pulses a few numbers up the mud column; they reach the
//! surface [`TELEMETRY_DELAY_S`] after the frame closes. The driller never sees the collar's
//! motion, only these numbers, late. [`MudPulse`] is that tool: push every recorded sample,
//! read the frames that have *arrived* by the sample's time.
//!
//! What a frame carries, and the levels (documented in docs/MODEL-NOTES.md, "Driller's
//! view"):
//! - **stick-slip severity**: the stick-slip index of the bit speed over the frame,
//!   (max − min) / (2 mean), the quantity [`crate::Metrics::ssi`] uses. Its level is the
//!   torsional classifier's rule on the frame: **high** when the bit stopped (speed under
//!   [`BIT_STICK_THRESHOLD`]) at least once, **medium** when it did not stop but the index is
//!   [`SSI_SMOOTH`] or more, **low** otherwise. A frame in which the bit did not turn at all
//!   (mean under [`AT_REST_SPEED`]) has no level.
//! - **lateral vibration**: the RMS of the collar centre's lateral acceleration over the
//!   frame, in g, from the equations of motion (gravity's static pull is not in it: a collar
//!   lying still on the wall reads 0). Levels: **low** under
//!   [`LATERAL_MEDIUM_G`], **high** from [`LATERAL_HIGH_G`].
//! - **whirl ratio**: whirl turns of the centre per spin turn over the frame, counted as
//!   [`crate::Metrics::whirl_ratio`] counts them (about +1: forward whirl, about −R/δ:
//!   backward whirl): about the hole axis when the collar touched the wall in the frame
//!   (contact share from [`CONTACT_NONE`] on), and off the wall about the centre's mean
//!   position, which the tool knows only as the mean *so far* in the frame (it cannot wait for
//!   the frame's end to unwrap): for a steady orbit that differs from the count about the
//!   frame's final mean by under half a turn in the frame. Sent only when the lateral level is
//!   medium or high: below that the centre barely moves (a vertical well's collar wobbling a
//!   millimetre round the axis reads +1.6 to +2) and the ratio of its wobble would only
//!   mislead.

use crate::dynamics::{Model, Sample};
use crate::math::{atan2, floor, sqrt};
use crate::metrics::{AT_REST_SPEED, BIT_STICK_THRESHOLD, CONTACT_NONE, MIN_SPIN_REVS, SSI_SMOOTH};
use core::f64::consts::PI;
use core::fmt;

/// Length of one telemetry frame: the tool measures over this long (s).
pub const TELEMETRY_FRAME_S: f64 = 10.0;
/// Time from the end of a frame until its numbers reach the surface (s).
pub const TELEMETRY_DELAY_S: f64 = 4.0;
/// RMS lateral acceleration from which the lateral level is medium (g).
pub const LATERAL_MEDIUM_G: f64 = 0.3;
/// RMS lateral acceleration from which the lateral level is high (g).
pub const LATERAL_HIGH_G: f64 = 2.0;
/// Standard gravity used for the g unit (m/s²).
const G0: f64 = 9.80665;
/// Frames kept after they arrive, newest last.
pub const TELEMETRY_HISTORY: usize = 8;

/// A severity level as the rig floor display shows it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Severity {
    /// Within normal drilling.
    Low,
    /// Worth watching.
    Medium,
    /// Act on it.
    High,
}

impl Severity {
    /// The level's name.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Low => "low",
            Self::Medium => "medium",
            Self::High => "high",
        }
    }
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The numbers of one telemetry frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TelemetryFrame {
    /// Start of the frame, simulated time (s).
    pub measured_from_s: f64,
    /// End of the frame (s).
    pub measured_to_s: f64,
    /// When the frame reaches the surface (s).
    pub arrives_at_s: f64,
    /// Mean bit speed over the frame (rad/s).
    pub mean_bit_speed: f64,
    /// Lowest bit speed in the frame (rad/s).
    pub min_bit_speed: f64,
    /// Highest bit speed in the frame (rad/s).
    pub max_bit_speed: f64,
    /// Stick-slip index of the bit speed, (max − min) / (2 mean); 0 when the mean is not
    /// positive.
    pub stick_slip_severity: f64,
    /// Its level; `None` when the bit did not turn in the frame.
    pub stick_slip_level: Option<Severity>,
    /// RMS lateral acceleration of the collar centre (g).
    pub lateral_accel_rms_g: f64,
    /// Its level.
    pub lateral_level: Severity,
    /// Whirl turns per spin turn; `None` when the lateral level is low (the centre barely
    /// moves) or the collar turned less than [`MIN_SPIN_REVS`].
    pub whirl_ratio: Option<f64>,
}

/// Sums over the frame being measured.
#[derive(Clone, Copy, Debug)]
struct Accumulator {
    index: i64,
    n: u64,
    sum_w: f64,
    min_w: f64,
    max_w: f64,
    sum_a2: f64,
    stopped: bool,
    psi_start: f64,
    phi_start: f64,
    phi_last: f64,
    /// Samples in contact with the wall.
    contact: u64,
    /// Sums of the centre's position, for its mean so far.
    sum_x: f64,
    sum_y: f64,
    /// The last offset of the centre from the mean so far that was not zero.
    last_offset: Option<(f64, f64)>,
    /// Net turns of the centre about the mean so far (counter-clockwise positive).
    turns_about_mean: f64,
}

impl Accumulator {
    fn new(index: i64, s: &Sample, psi_unwrapped: f64) -> Self {
        Self {
            index,
            n: 0,
            sum_w: 0.0,
            min_w: f64::INFINITY,
            max_w: f64::NEG_INFINITY,
            sum_a2: 0.0,
            stopped: false,
            psi_start: psi_unwrapped,
            phi_start: s.state.phi,
            phi_last: s.state.phi,
            contact: 0,
            sum_x: 0.0,
            sum_y: 0.0,
            last_offset: None,
            turns_about_mean: 0.0,
        }
    }
}

/// The measurement-while-drilling tool and the mud column: push samples in time order, read
/// the frames that have arrived. Fixed size, never allocates.
#[derive(Clone, Debug)]
pub struct MudPulse {
    frame_s: f64,
    delay_s: f64,
    acc: Option<Accumulator>,
    psi_last: Option<f64>,
    psi_unwrapped: f64,
    in_transit: Option<TelemetryFrame>,
    arrived: [Option<TelemetryFrame>; TELEMETRY_HISTORY],
    arrived_len: usize,
}

impl Default for MudPulse {
    fn default() -> Self {
        Self::new(TELEMETRY_FRAME_S, TELEMETRY_DELAY_S)
    }
}

impl MudPulse {
    /// A tool measuring over frames of `frame_s` whose numbers arrive `delay_s` after each
    /// frame closes. `frame_s` is at least 0.1 s and `delay_s` is clamped to
    /// [0, `frame_s`], so at most one frame is on its way at a time.
    pub fn new(frame_s: f64, delay_s: f64) -> Self {
        let frame_s = if frame_s.is_finite() { frame_s.max(0.1) } else { TELEMETRY_FRAME_S };
        let delay_s = if delay_s.is_finite() { delay_s.clamp(0.0, frame_s) } else { 0.0 };
        Self {
            frame_s,
            delay_s,
            acc: None,
            psi_last: None,
            psi_unwrapped: 0.0,
            in_transit: None,
            arrived: [None; TELEMETRY_HISTORY],
            arrived_len: 0,
        }
    }

    /// Frame length (s).
    pub fn frame_s(&self) -> f64 {
        self.frame_s
    }

    /// Delay after a frame closes (s).
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }

    /// Forget everything (a new run starts).
    pub fn reset(&mut self) {
        *self = Self::new(self.frame_s, self.delay_s);
    }

    /// Feed the sample `s` of a run of `model`. Push often enough that the whirl angle moves
    /// less than half a turn between two pushes (every recorded millisecond does).
    pub fn push(&mut self, model: &Model, s: &Sample) {
        if !s.state.is_finite() {
            return;
        }
        if let Some(last) = self.psi_last {
            let mut d = s.psi - last;
            d -= 2.0 * PI * floor((d + PI) / (2.0 * PI));
            self.psi_unwrapped += d;
        } else {
            self.psi_unwrapped = s.psi;
        }
        self.psi_last = Some(s.psi);
        self.deliver(s.t);
        let index = floor(s.t / self.frame_s) as i64;
        match self.acc {
            Some(a) if a.index != index => {
                self.close(&a);
                self.deliver(s.t);
                self.acc = Some(Accumulator::new(index, s, self.psi_unwrapped));
            }
            None => self.acc = Some(Accumulator::new(index, s, self.psi_unwrapped)),
            _ => {}
        }
        let rate = model.rhs(&s.state);
        if let Some(a) = self.acc.as_mut() {
            let w = s.state.phi_dot;
            a.n += 1;
            a.sum_w += w;
            a.min_w = a.min_w.min(w);
            a.max_w = a.max_w.max(w);
            a.stopped |= w < BIT_STICK_THRESHOLD;
            a.sum_a2 += rate.vx * rate.vx + rate.vy * rate.vy;
            a.phi_last = s.state.phi;
            a.contact += u64::from(s.in_contact());
            a.sum_x += s.state.x;
            a.sum_y += s.state.y;
            let n = a.n as f64;
            let (dx, dy) = (s.state.x - a.sum_x / n, s.state.y - a.sum_y / n);
            if dx != 0.0 || dy != 0.0 {
                if let Some((px, py)) = a.last_offset {
                    a.turns_about_mean += atan2(px * dy - py * dx, px * dx + py * dy) / (2.0 * PI);
                }
                a.last_offset = Some((dx, dy));
            }
        }
    }

    /// Close the frame `a` (its last sample has been pushed) and send it.
    fn close(&mut self, a: &Accumulator) {
        if a.n == 0 {
            return;
        }
        let n = a.n as f64;
        let mean_w = a.sum_w / n;
        let ssi = if mean_w > 1e-9 { (a.max_w - a.min_w) / (2.0 * mean_w) } else { 0.0 };
        let stick_slip_level = if mean_w.abs() < AT_REST_SPEED {
            None
        } else if a.stopped {
            Some(Severity::High)
        } else if ssi >= SSI_SMOOTH {
            Some(Severity::Medium)
        } else {
            Some(Severity::Low)
        };
        let rms_g = sqrt(a.sum_a2 / n) / G0;
        let lateral_level = if rms_g >= LATERAL_HIGH_G {
            Severity::High
        } else if rms_g >= LATERAL_MEDIUM_G {
            Severity::Medium
        } else {
            Severity::Low
        };
        let spin_revs = (a.phi_last - a.phi_start) / (2.0 * PI);
        let spin_sign = if mean_w < 0.0 { -1.0 } else { 1.0 };
        let off_wall = (a.contact as f64) < CONTACT_NONE * n;
        let whirl_revs = spin_sign
            * if off_wall {
                a.turns_about_mean
            } else {
                (self.psi_unwrapped - a.psi_start) / (2.0 * PI)
            };
        let to = (a.index + 1) as f64 * self.frame_s;
        self.in_transit = Some(TelemetryFrame {
            measured_from_s: a.index as f64 * self.frame_s,
            measured_to_s: to,
            arrives_at_s: to + self.delay_s,
            mean_bit_speed: mean_w,
            min_bit_speed: a.min_w,
            max_bit_speed: a.max_w,
            stick_slip_severity: ssi,
            stick_slip_level,
            lateral_accel_rms_g: rms_g,
            lateral_level,
            whirl_ratio: (spin_revs.abs() >= MIN_SPIN_REVS && lateral_level != Severity::Low)
                .then(|| whirl_revs / spin_revs.abs()),
        });
    }

    /// Move the frame in transit to the arrived list once time `t` reaches its arrival.
    fn deliver(&mut self, t: f64) {
        if let Some(f) = self.in_transit
            && t >= f.arrives_at_s
        {
            self.in_transit = None;
            if self.arrived_len == TELEMETRY_HISTORY {
                self.arrived.rotate_left(1);
                self.arrived_len -= 1;
            }
            self.arrived[self.arrived_len] = Some(f);
            self.arrived_len += 1;
        }
    }

    /// The frames that have reached the surface, oldest first (at most
    /// [`TELEMETRY_HISTORY`]).
    pub fn arrived(&self) -> impl DoubleEndedIterator<Item = &TelemetryFrame> + '_ {
        self.arrived[..self.arrived_len].iter().flatten()
    }

    /// The newest frame at the surface, if any has arrived.
    pub fn latest(&self) -> Option<&TelemetryFrame> {
        self.arrived().next_back()
    }

    /// When the next frame reaches the surface (s): the frame in transit, or else the one
    /// being measured; `None` before the first sample.
    pub fn next_arrival_s(&self) -> Option<f64> {
        self.in_transit
            .map(|f| f.arrives_at_s)
            .or_else(|| self.acc.map(|a| (a.index + 1) as f64 * self.frame_s + self.delay_s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Params, Simulation};

    /// Run `params` for `seconds`, pushing a sample every millisecond.
    fn run(params: Params, seconds: f64) -> MudPulse {
        let mut sim = Simulation::new(params).unwrap();
        let every = (1e-3 / sim.params().dt).round() as u64;
        let mut tool = MudPulse::default();
        tool.push(sim.model(), &sim.sample());
        while sim.time() < seconds {
            sim.step_n(every).unwrap();
            tool.push(sim.model(), &sim.sample());
        }
        tool
    }

    #[test]
    fn frames_arrive_late_and_only_after_they_close() {
        let tool = run(Params::default(), 13.9);
        assert!(tool.latest().is_none(), "frame 0–10 s is still on its way at 13.9 s");
        assert!((tool.next_arrival_s().unwrap() - 14.0).abs() < 1e-9);
        let tool = run(Params::default(), 14.05);
        let f = tool.latest().expect("frame 0–10 s arrives at 14 s");
        assert_eq!((f.measured_from_s, f.measured_to_s, f.arrives_at_s), (0.0, 10.0, 14.0));
        assert_eq!(tool.arrived().count(), 1);
    }

    #[test]
    fn the_horizontal_stick_slip_reads_high_stick_slip_and_low_lateral() {
        // The default case: the bit stops every cycle (MODEL.md section 6).
        let tool = run(Params::default(), 25.0);
        let f = tool.latest().unwrap();
        assert_eq!(f.measured_from_s, 10.0);
        assert_eq!(f.stick_slip_level, Some(Severity::High), "{f:?}");
        assert!(f.min_bit_speed < BIT_STICK_THRESHOLD && f.stick_slip_severity > 1.0, "{f:?}");
        assert_eq!(f.lateral_level, Severity::Low, "{f:?}");
        assert_eq!(f.whirl_ratio, None, "the centre barely moves: {f:?}");
    }

    #[test]
    fn the_backward_whirl_reads_high_lateral_and_a_negative_whirl_ratio() {
        let p = crate::preset("backward_whirl").unwrap().params();
        let tool = run(p, 25.0);
        let f = tool.latest().unwrap();
        assert_eq!(f.lateral_level, Severity::High, "{f:?}");
        let ratio = f.whirl_ratio.expect("a high lateral level sends the whirl ratio");
        assert!(ratio < -2.0, "rolling round the wall against the spin: {f:?}");
        assert_ne!(f.stick_slip_level, Some(Severity::High), "{f:?}");
    }

    #[test]
    fn the_fluid_forward_whirl_reads_medium_lateral_and_a_ratio_near_plus_one() {
        let p = crate::preset("swirl_whirl").unwrap().params();
        let tool = run(p, 35.0);
        let f = tool.latest().unwrap();
        assert_eq!(f.lateral_level, Severity::Medium, "{f:?}");
        let ratio = f.whirl_ratio.expect("a medium lateral level sends the whirl ratio");
        assert!((ratio - 1.0).abs() < 0.1, "synchronous forward whirl: {f:?}");
    }

    /// Invariant: off the wall the frame's whirl ratio is counted about the centre's mean
    /// position, not the hole axis (as `Metrics::whirl_ratio`). A centre circling a point
    /// 15 mm below the axis (radius 6 mm, inside the 25.4 mm clearance, so it never goes round
    /// the axis) once per spin turn, 5 turns a second, reads +1 within the half turn the
    /// running mean may lose; about the axis it would read 0. The same orbit touching the
    /// wall is counted about the axis. (The horizontal model's gravity, unbalanced off the
    /// wall, makes the lateral level medium, so the ratio is sent.)
    #[test]
    fn off_the_wall_the_frame_counts_turns_about_the_orbit_centre() {
        let model = Model::new(&Params::default());
        let frame = |contact: bool| {
            let mut tool = MudPulse::new(1.0, 0.0);
            for k in 0..=1100 {
                let t = k as f64 * 1e-3;
                let a = 2.0 * PI * 5.0 * t;
                let (x, y) = (0.006 * a.cos(), -0.015 + 0.006 * a.sin());
                let w = 2.0 * PI * 5.0;
                let state = crate::State {
                    x,
                    y,
                    vx: -0.006 * w * a.sin(),
                    vy: 0.006 * w * a.cos(),
                    phi: a,
                    phi_dot: w,
                    ..crate::State::default()
                };
                let s = Sample {
                    t,
                    state,
                    psi: y.atan2(x),
                    normal_force: if contact { 10.0 } else { 0.0 },
                    ..Sample::default()
                };
                tool.push(&model, &s);
            }
            *tool.latest().expect("the 0–1 s frame has arrived")
        };
        let off = frame(false);
        assert_ne!(off.lateral_level, Severity::Low, "{off:?}");
        let ratio = off.whirl_ratio.expect("sent at a medium or high level");
        assert!((ratio - 1.0).abs() < 0.1, "{off:?}");
        let on = frame(true).whirl_ratio.expect("sent");
        assert!(on.abs() < 0.05, "about the axis the sagged orbit does not go round: {on}");
    }

    #[test]
    fn a_collar_at_rest_reads_no_stick_slip_level_and_zero_acceleration() {
        let p = Params { rpm: 0.0, ..Params::default() };
        let tool = run(p, 25.0);
        let f = tool.latest().unwrap();
        assert_eq!(f.stick_slip_level, None, "{f:?}");
        assert!(f.lateral_accel_rms_g < 1e-3, "lying still on the low side: {f:?}");
        assert_eq!(f.whirl_ratio, None);
    }

    #[test]
    fn the_history_is_bounded_and_reset_forgets() {
        let p = Params { rpm: 0.0, ..Params::default() };
        let mut sim = Simulation::new(p).unwrap();
        let mut tool = MudPulse::new(0.5, 0.1);
        while sim.time() < 10.0 {
            sim.step_n(10).unwrap();
            tool.push(sim.model(), &sim.sample());
        }
        assert_eq!(tool.arrived().count(), TELEMETRY_HISTORY);
        let newest = tool.latest().unwrap();
        assert!((newest.measured_to_s - 9.5).abs() < 1e-9, "{newest:?}");
        let times: Vec<f64> = tool.arrived().map(|f| f.measured_from_s).collect();
        assert!(times.windows(2).all(|w| w[1] > w[0]), "oldest first: {times:?}");
        tool.reset();
        assert!(tool.latest().is_none() && tool.next_arrival_s().is_none());
    }
}
