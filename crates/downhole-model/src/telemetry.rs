//! Downhole vibration data as mud-pulse telemetry brings it to the rig floor.
//!
//! A measurement-while-drilling tool in the collar summarises what it measures over a
//! frame of [`TELEMETRY_FRAME_S`] (adjustable, [`TELEMETRY_FRAME_MIN_S`] to
//! [`TELEMETRY_FRAME_MAX_S`]) and pulses a few numbers up the mud column; they reach the
//! surface [`TELEMETRY_DELAY_S`] after the frame closes. The driller never sees the collar's
//! motion, only these numbers, late. [`MudPulse`] is that tool: push every recorded sample,
//! read the frames that have *arrived* by the sample's time.
//!
//! Why 20 s (docs/MODEL-NOTES.md, "Driller's view"): mud-pulse telemetry runs at about 0.5 to
//! 3 bit/s; a vibration frame is a few words (here three values and a flag, some 15 to 30
//! bits with synchronisation and parity), which share the pulse sequence with the toolface
//! and survey words. The sequence takes tens of seconds, so a rig sees a vibration update
//! every 20 to 30 s; 20 s is the short end, and three frames make the one-minute start-up.
//!
//! What a frame carries, and the levels (documented in docs/MODEL-NOTES.md, "Driller's
//! view"):
//! - **stick-slip**: the lowest and highest bit speed over the frame, so the
//!   **peak-to-peak downhole rpm** ([`TelemetryFrame::bit_speed_peak_to_peak`], max − min),
//!   and the stick-slip index SSI = (max − min) / (2 · mean), the quantity
//!   [`crate::Metrics::ssi`] uses. Its level is the torsional classifier's rule on the frame:
//!   **high** when the bit stopped (speed under [`BIT_STICK_THRESHOLD`]) at least once,
//!   **medium** when it did not stop but the index is [`SSI_SMOOTH`] or more, **low**
//!   otherwise. A frame in which the bit did not turn at all (mean under [`AT_REST_SPEED`])
//!   has no level.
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
//! - **start-up**: the frame overlaps the first [`DRILLING_STARTUP_S`] after the rotary started
//!   turning or the bit tagged bottom, which the crew does not read as drilling data
//!   (PLAYBOOK.md, "How the crew sees a dysfunction"). The tool sees both on the driller's
//!   set points it is pushed with: the rotary starts when the speed set point rises from 0
//!   (or at the run's first sample when the string is at rest and the set point is not 0);
//!   the bit tags bottom when the WOB set rises from under [`ON_BOTTOM_WOB_KN`] to it or
//!   more.

use crate::dynamics::{Model, Sample};
use crate::math::{atan2, floor, sqrt};
use crate::metrics::{AT_REST_SPEED, BIT_STICK_THRESHOLD, CONTACT_NONE, MIN_SPIN_REVS, SSI_SMOOTH};
use core::f64::consts::PI;
use core::fmt;

/// Length of one telemetry frame by default: the tool measures over this long (s).
pub const TELEMETRY_FRAME_S: f64 = 20.0;
/// Shortest frame the app offers (s): a fast, shallow telemetry sending little else.
pub const TELEMETRY_FRAME_MIN_S: f64 = 5.0;
/// Longest frame the app offers (s): a slow, deep telemetry or a long survey sequence.
pub const TELEMETRY_FRAME_MAX_S: f64 = 60.0;
/// Time from the end of a frame until its numbers reach the surface (s).
pub const TELEMETRY_DELAY_S: f64 = 4.0;
/// How long a start-up lasts after the rotary starts turning or the bit tags bottom (s).
pub const DRILLING_STARTUP_S: f64 = 60.0;
/// The bit is on bottom when the WOB set is this much or more (kN).
pub const ON_BOTTOM_WOB_KN: f64 = 1.0;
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
    /// Stick-slip index of the bit speed, SSI = (max − min) / (2 · mean); 0 when the mean is
    /// not positive.
    pub stick_slip_index: f64,
    /// The stick-slip level; `None` when the bit did not turn in the frame.
    pub stick_slip_level: Option<Severity>,
    /// RMS lateral acceleration of the collar centre (g).
    pub lateral_accel_rms_g: f64,
    /// Its level.
    pub lateral_level: Severity,
    /// Whirl turns per spin turn; `None` when the lateral level is low (the centre barely
    /// moves) or the collar turned less than [`MIN_SPIN_REVS`].
    pub whirl_ratio: Option<f64>,
    /// The frame overlaps a start-up: the first [`DRILLING_STARTUP_S`] after the rotary started
    /// turning or the bit tagged bottom. Its numbers are not drilling data.
    pub startup: bool,
}

impl TelemetryFrame {
    /// Peak-to-peak bit speed over the frame, highest − lowest (rad/s): the
    /// "peak-to-peak downhole rpm" of the rig floor, once shown in rpm.
    pub fn bit_speed_peak_to_peak(&self) -> f64 {
        self.max_bit_speed - self.min_bit_speed
    }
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
    startup: bool,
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
            startup: false,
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

/// The driller's set points as the tool last saw them: rotary turning, bit on bottom.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Drilling {
    rotating: bool,
    on_bottom: bool,
}

/// The measurement-while-drilling tool and the mud column: push samples in time order, read
/// the frames that have arrived. Fixed size, never allocates.
#[derive(Clone, Debug)]
pub struct MudPulse {
    frame_s: f64,
    delay_s: f64,
    /// Where frame 0 starts (s): the first sample after a start or a reset, or the time of
    /// a change of the frame length.
    origin_s: Option<f64>,
    acc: Option<Accumulator>,
    psi_last: Option<f64>,
    psi_unwrapped: f64,
    /// The set points at the previous sample.
    drilling: Option<Drilling>,
    /// The latest start-up: (began, ends) (s).
    startup: Option<(f64, f64)>,
    in_transit: Option<TelemetryFrame>,
    arrived: [Option<TelemetryFrame>; TELEMETRY_HISTORY],
    arrived_len: usize,
}

impl Default for MudPulse {
    fn default() -> Self {
        Self::new(TELEMETRY_FRAME_S, TELEMETRY_DELAY_S)
    }
}

/// A frame length as [`MudPulse`] takes it: at least 0.1 s; the default when not finite.
fn frame_length(frame_s: f64) -> f64 {
    if frame_s.is_finite() { frame_s.max(0.1) } else { TELEMETRY_FRAME_S }
}

impl MudPulse {
    /// A tool measuring over frames of `frame_s` whose numbers arrive `delay_s` after each
    /// frame closes. `frame_s` is at least 0.1 s and `delay_s` is clamped to
    /// [0, `frame_s`], so at most one frame is on its way at a time.
    pub fn new(frame_s: f64, delay_s: f64) -> Self {
        let frame_s = frame_length(frame_s);
        let delay_s = if delay_s.is_finite() { delay_s.clamp(0.0, frame_s) } else { 0.0 };
        Self {
            frame_s,
            delay_s,
            origin_s: None,
            acc: None,
            psi_last: None,
            psi_unwrapped: 0.0,
            drilling: None,
            startup: None,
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

    /// Measure over frames of `frame_s` (at least 0.1 s; the delay is clamped to it),
    /// counted from `now_s`, the time of the last sample pushed: the next frame is measured
    /// from `now_s` to `now_s + frame_s`. The frame being measured is dropped; the frames
    /// that have arrived, the one on its way and the start-up carry on. The same length
    /// again changes nothing.
    pub fn set_frame_s(&mut self, frame_s: f64, now_s: f64) {
        let frame_s = frame_length(frame_s);
        if frame_s == self.frame_s {
            return;
        }
        self.frame_s = frame_s;
        self.delay_s = self.delay_s.min(frame_s);
        self.acc = None;
        self.origin_s = now_s.is_finite().then_some(now_s);
    }

    /// Forget everything (a new run starts); the frame length and the delay stay.
    pub fn reset(&mut self) {
        *self = Self::new(self.frame_s, self.delay_s);
    }

    /// The latest start-up the tool saw: when it began and when it ends (s), `None` when the
    /// run has had none (it started drilling, from steady drilling).
    pub fn startup(&self) -> Option<(f64, f64)> {
        self.startup
    }

    /// When the first `frames` whole frames measured from time `t` on have all reached the
    /// surface (s): e.g. `arrival_after(startup_end, 2)` is when a crew first has two frames
    /// of drilling data after a start-up. Frames are counted on the current frame grid
    /// (from 0 s before the first sample).
    pub fn arrival_after(&self, t: f64, frames: u32) -> f64 {
        let origin = self.origin_s.unwrap_or(0.0);
        // ceil, with a little slack for a `t` a rounding short of a frame boundary
        let first = -floor(-(t - origin) / self.frame_s + 1e-9);
        origin + (first + f64::from(frames)) * self.frame_s + self.delay_s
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
        self.watch_startup(model, s);
        self.deliver(s.t);
        let origin = *self.origin_s.get_or_insert(s.t);
        let index = floor((s.t - origin) / self.frame_s) as i64;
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
        let in_startup = self.startup.is_some_and(|(_, end)| s.t < end);
        if let Some(a) = self.acc.as_mut() {
            let w = s.state.phi_dot;
            a.n += 1;
            a.sum_w += w;
            a.min_w = a.min_w.min(w);
            a.max_w = a.max_w.max(w);
            a.stopped |= w < BIT_STICK_THRESHOLD;
            a.startup |= in_startup;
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

    /// A start-up begins at `s` when the rotary set point rises from 0 or the WOB set rises
    /// to [`ON_BOTTOM_WOB_KN`]; at the first sample, the string at rest counts as a rotary
    /// that was not turning.
    fn watch_startup(&mut self, model: &Model, s: &Sample) {
        let now = Drilling {
            rotating: model.params.rpm > 0.0,
            on_bottom: model.params.wob_kn >= ON_BOTTOM_WOB_KN,
        };
        let before = self.drilling.unwrap_or(Drilling {
            rotating: s.state.theta_dot.abs() >= AT_REST_SPEED,
            on_bottom: now.on_bottom,
        });
        if (now.rotating && !before.rotating) || (now.on_bottom && !before.on_bottom) {
            self.startup = Some((s.t, s.t + DRILLING_STARTUP_S));
        }
        self.drilling = Some(now);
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
        let origin = self.origin_s.unwrap_or(0.0);
        let from = origin + a.index as f64 * self.frame_s;
        let to = origin + (a.index + 1) as f64 * self.frame_s;
        self.in_transit = Some(TelemetryFrame {
            measured_from_s: from,
            measured_to_s: to,
            arrives_at_s: to + self.delay_s,
            mean_bit_speed: mean_w,
            min_bit_speed: a.min_w,
            max_bit_speed: a.max_w,
            stick_slip_index: ssi,
            stick_slip_level,
            lateral_accel_rms_g: rms_g,
            lateral_level,
            whirl_ratio: (spin_revs.abs() >= MIN_SPIN_REVS && lateral_level != Severity::Low)
                .then(|| whirl_revs / spin_revs.abs()),
            startup: a.startup,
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
    /// being measured; `None` before the first sample (and after a change of the frame
    /// length, until the next one).
    pub fn next_arrival_s(&self) -> Option<f64> {
        let origin = self.origin_s.unwrap_or(0.0);
        self.in_transit.map(|f| f.arrives_at_s).or_else(|| {
            self.acc.map(|a| origin + (a.index + 1) as f64 * self.frame_s + self.delay_s)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Params, Simulation, Start};

    /// rad/s to rpm.
    const RPM: f64 = 60.0 / (2.0 * PI);

    /// Run `sim` on to `until`, pushing a sample every millisecond to every tool of `tools`;
    /// `each` sees the simulation and the tools after every push.
    fn run_on(
        sim: &mut Simulation,
        until: f64,
        tools: &mut [&mut MudPulse],
        mut each: impl FnMut(&Simulation, &[&mut MudPulse]),
    ) {
        let every = (1e-3 / sim.params().dt).round() as u64;
        if sim.time() == 0.0 {
            for t in tools.iter_mut() {
                t.push(sim.model(), &sim.sample());
            }
        }
        while sim.time() < until {
            sim.step_n(every).unwrap();
            for t in tools.iter_mut() {
                t.push(sim.model(), &sim.sample());
            }
            each(sim, tools);
        }
    }

    /// Run `params` from rest for `seconds` with the default tool.
    fn run(params: Params, seconds: f64) -> MudPulse {
        let mut sim = Simulation::new(params).unwrap();
        let mut tool = MudPulse::default();
        run_on(&mut sim, seconds, &mut [&mut tool], |_, _| {});
        tool
    }

    /// Invariant: the default frame is in the 20–30 s of a rig's mud-pulse vibration
    /// updates (the value the app, its docs and the quiz's timing rely on).
    #[test]
    fn the_default_frame_is_a_rigs_cadence() {
        assert!((20.0..=30.0).contains(&TELEMETRY_FRAME_S), "{TELEMETRY_FRAME_S}");
        const { assert!(TELEMETRY_FRAME_MIN_S <= TELEMETRY_FRAME_S) };
        const { assert!(TELEMETRY_FRAME_S <= TELEMETRY_FRAME_MAX_S) };
        assert_eq!(MudPulse::default().frame_s(), TELEMETRY_FRAME_S);
    }

    #[test]
    fn frames_arrive_late_and_only_after_they_close() {
        let tool = run(Params::default(), 23.9);
        assert!(tool.latest().is_none(), "frame 0–20 s is still on its way at 23.9 s");
        assert!((tool.next_arrival_s().unwrap() - 24.0).abs() < 1e-9);
        let tool = run(Params::default(), 24.05);
        let f = tool.latest().expect("frame 0–20 s arrives at 24 s");
        assert_eq!((f.measured_from_s, f.measured_to_s, f.arrives_at_s), (0.0, 20.0, 24.0));
        assert_eq!(tool.arrived().count(), 1);
    }

    /// The horizontal stick-slip from rest to 85 s, seen by the default tool and by one of
    /// 30 s frames: every frame's arrival time and the frames themselves.
    struct FromRest {
        default: MudPulse,
        seen: Vec<(f64, TelemetryFrame)>,
        seen_30: Vec<(f64, TelemetryFrame)>,
        rpm_set: f64,
    }

    fn from_rest() -> FromRest {
        let p = crate::preset("horizontal").unwrap().params();
        let mut sim = Simulation::new(p).unwrap();
        let (mut default, mut tool_30) = (MudPulse::default(), MudPulse::default());
        tool_30.set_frame_s(30.0, 0.0);
        let (mut seen, mut seen_30) = (Vec::new(), Vec::new());
        run_on(&mut sim, 85.0, &mut [&mut default, &mut tool_30], |sim, tools| {
            for (tool, seen) in tools.iter().zip([&mut seen, &mut seen_30]) {
                if let Some(f) = tool.latest()
                    && seen.last().is_none_or(|(_, last): &(f64, TelemetryFrame)| last != f)
                {
                    seen.push((sim.time(), *f));
                }
            }
        });
        FromRest { default, seen, seen_30, rpm_set: p.rpm }
    }

    /// Invariant: frame k (measured from k·F to (k+1)·F) is on screen from (k+1)·F + delay,
    /// not a millisecond (one pushed sample) later, and not before: a new frame every F.
    #[test]
    fn frames_arrive_every_frame_length_after_the_delay() {
        let r = from_rest();
        for (seen, frame_s) in [(&r.seen, TELEMETRY_FRAME_S), (&r.seen_30, 30.0)] {
            let expected = ((85.0 - TELEMETRY_DELAY_S) / frame_s).floor() as usize;
            assert_eq!(seen.len(), expected, "{frame_s} s frames: {seen:?}");
            for (k, (t, f)) in seen.iter().enumerate() {
                let due = (k + 1) as f64 * frame_s + TELEMETRY_DELAY_S;
                assert!(*t >= due - 1e-9 && *t < due + 1.5e-3, "frame {k} seen at {t}, due {due}");
                assert!((f.measured_from_s - k as f64 * frame_s).abs() < 1e-9, "{f:?}");
                assert!((f.measured_to_s - (k + 1) as f64 * frame_s).abs() < 1e-9, "{f:?}");
                assert!((f.arrives_at_s - due).abs() < 1e-9, "{f:?}");
            }
        }
    }

    /// Invariant (PLAYBOOK.md): in stick-slip the bit speed swings from 0 to 2–3 × the
    /// surface rpm, so the peak-to-peak downhole rpm exceeds the surface rpm; the SSI is
    /// (max − min) / (2 · mean); the level is high (the bit stopped).
    #[test]
    fn stick_slip_reads_a_peak_to_peak_downhole_rpm_above_the_surface_rpm() {
        let r = from_rest();
        for (_, f) in r.seen.iter().skip(1) {
            let pp_rpm = f.bit_speed_peak_to_peak() * RPM;
            assert!(pp_rpm > 1.5 * r.rpm_set, "p-p {pp_rpm:.0} rpm at {} rpm: {f:?}", r.rpm_set);
            assert!(f.min_bit_speed < BIT_STICK_THRESHOLD, "{f:?}");
            let ssi = f.bit_speed_peak_to_peak() / (2.0 * f.mean_bit_speed);
            assert!((f.stick_slip_index - ssi).abs() < 1e-12, "{f:?}");
            assert!(f.stick_slip_index > 1.0, "{f:?}");
            assert_eq!(f.stick_slip_level, Some(Severity::High), "{f:?}");
            assert_eq!(f.lateral_level, Severity::Low, "{f:?}");
            assert_eq!(f.whirl_ratio, None, "the centre barely moves: {f:?}");
        }
    }

    /// Invariant: a run from rest starts up for a minute: the frames overlapping 0–60 s are
    /// marked start-up, the first frame measured after it (60–80 s) is not.
    #[test]
    fn a_run_from_rest_marks_its_first_minute_as_start_up() {
        let r = from_rest();
        assert_eq!(r.default.startup(), Some((0.0, DRILLING_STARTUP_S)));
        let marks: Vec<(f64, bool)> =
            r.seen.iter().map(|(_, f)| (f.measured_from_s, f.startup)).collect();
        assert_eq!(marks, [(0.0, true), (20.0, true), (40.0, true), (60.0, false)]);
        assert!(r.seen_30.iter().all(|(_, f)| f.startup == (f.measured_from_s < 60.0)));
        // The quiz's question: when are two frames of drilling data at the surface?
        assert!((r.default.arrival_after(DRILLING_STARTUP_S, 2) - 104.0).abs() < 1e-9);
        assert!((r.default.arrival_after(59.9999999999, 1) - 84.0).abs() < 1e-9);
        assert!((r.default.arrival_after(60.001, 1) - 104.0).abs() < 1e-9);
    }

    /// Invariant: a run that starts drilling (from steady drilling) has no start-up; picking
    /// up off bottom and tagging bottom again starts one at the tag, and stopping the rotary
    /// and starting it again starts one when the set point rises.
    #[test]
    fn tagging_bottom_and_starting_the_rotary_start_up() {
        let p = crate::preset("smooth").unwrap().params();
        let mut sim = Simulation::new(p).unwrap();
        sim.set_state(Start::SteadyDrilling.state(&p).unwrap());
        let mut tool = MudPulse::default();
        run_on(&mut sim, 25.0, &mut [&mut tool], |_, _| {});
        assert_eq!(tool.startup(), None, "already drilling");
        assert!(!tool.latest().unwrap().startup);
        sim.set_params(Params { wob_kn: 0.0, ..p }).unwrap(); // pick up at 25 s
        run_on(&mut sim, 30.0, &mut [&mut tool], |_, _| {});
        assert_eq!(tool.startup(), None, "picking up is not a start-up");
        sim.set_params(p).unwrap(); // tag bottom at 30 s
        run_on(&mut sim, 30.5, &mut [&mut tool], |_, _| {});
        let (from, to) = tool.startup().expect("tagging bottom starts up");
        assert!(
            (from - 30.0).abs() < 2e-3 && (to - from - DRILLING_STARTUP_S).abs() < 1e-9,
            "{from}"
        );
        sim.set_params(Params { rpm: 0.0, ..p }).unwrap(); // stop the rotary
        run_on(&mut sim, 31.0, &mut [&mut tool], |_, _| {});
        sim.set_params(p).unwrap(); // and start it again at 31 s
        run_on(&mut sim, 65.0, &mut [&mut tool], |_, _| {});
        let (from, _) = tool.startup().unwrap();
        assert!((from - 31.0).abs() < 2e-3, "{from}");
        let marks: Vec<(f64, bool)> =
            tool.arrived().map(|f| (f.measured_from_s, f.startup)).collect();
        assert_eq!(marks, [(0.0, false), (20.0, true), (40.0, true)]);
    }

    #[test]
    fn the_backward_whirl_reads_high_lateral_and_a_negative_whirl_ratio() {
        let p = crate::preset("backward_whirl").unwrap().params();
        let tool = run(p, 44.5);
        let f = tool.latest().unwrap();
        assert_eq!(f.measured_from_s, 20.0);
        assert_eq!(f.lateral_level, Severity::High, "{f:?}");
        let ratio = f.whirl_ratio.expect("a high lateral level sends the whirl ratio");
        assert!(ratio < -2.0, "rolling round the wall against the spin: {f:?}");
        assert_ne!(f.stick_slip_level, Some(Severity::High), "{f:?}");
    }

    #[test]
    fn the_fluid_forward_whirl_reads_medium_lateral_and_a_ratio_near_plus_one() {
        let p = crate::preset("swirl_whirl").unwrap().params();
        let tool = run(p, 44.5);
        let f = tool.latest().unwrap();
        assert_eq!(f.measured_from_s, 20.0);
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
        let tool = run(p, 44.5);
        let f = tool.latest().unwrap();
        assert_eq!(f.measured_from_s, 20.0, "after the fall from the centre to the low side");
        assert_eq!(f.stick_slip_level, None, "{f:?}");
        assert!(f.lateral_accel_rms_g < 1e-3, "lying still on the low side: {f:?}");
        assert_eq!(f.whirl_ratio, None);
        assert!(!f.startup, "the rotary never started");
        assert_eq!(tool.startup(), None);
    }

    /// Invariant: a new frame length counts frames from the change; what had arrived stays.
    #[test]
    fn a_new_frame_length_counts_from_the_change() {
        let p = Params { rpm: 0.0, ..Params::default() };
        let mut sim = Simulation::new(p).unwrap();
        let mut tool = MudPulse::default();
        run_on(&mut sim, 25.0, &mut [&mut tool], |_, _| {});
        assert_eq!(tool.arrived().count(), 1);
        let changed_at = sim.time();
        tool.set_frame_s(5.0, changed_at);
        assert_eq!((tool.frame_s(), tool.next_arrival_s()), (5.0, None));
        run_on(&mut sim, 34.5, &mut [&mut tool], |_, _| {});
        let froms: Vec<f64> = tool.arrived().map(|f| f.measured_from_s).collect();
        assert_eq!(froms, [0.0, changed_at], "counted from the change");
        let f = tool.latest().unwrap();
        assert!((f.measured_to_s - f.measured_from_s - 5.0).abs() < 1e-9, "{f:?}");
        assert!((f.arrives_at_s - f.measured_to_s - TELEMETRY_DELAY_S).abs() < 1e-9);
        assert!((tool.next_arrival_s().unwrap() - (f.measured_to_s + 5.0 + 4.0)).abs() < 1e-9);
    }

    /// The frames of every preset from rest to 104 s, the table of docs/MODEL-NOTES.md
    /// ("Driller's view"): `cargo test --release -p downhole-model --lib
    /// telemetry::tests::print_preset_frames -- --ignored --nocapture`.
    #[cfg(feature = "std")]
    #[test]
    #[ignore = "prints a table; run by hand"]
    fn print_preset_frames() {
        for preset in crate::PRESETS {
            let tool = run(preset.params(), 104.5);
            for f in tool.arrived() {
                std::println!(
                    "{:>14} {:>3.0}–{:<3.0} s{} p-p {:>5.1} rpm (min {:>5.1}, max {:>5.1}) SSI \
                     {:.2} {:?} | lateral {:.2} g {:?} | whirl {:?}",
                    preset.id,
                    f.measured_from_s,
                    f.measured_to_s,
                    if f.startup { " start-up" } else { "         " },
                    f.bit_speed_peak_to_peak() * RPM,
                    f.min_bit_speed * RPM,
                    f.max_bit_speed * RPM,
                    f.stick_slip_index,
                    f.stick_slip_level,
                    f.lateral_accel_rms_g,
                    f.lateral_level,
                    f.whirl_ratio.map(|r| (r * 100.0).round() / 100.0),
                );
            }
        }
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
        assert!((newest.measured_to_s - 9.5).abs() < 2e-3, "{newest:?}");
        let times: Vec<f64> = tool.arrived().map(|f| f.measured_from_s).collect();
        assert!(times.windows(2).all(|w| w[1] > w[0]), "oldest first: {times:?}");
        tool.reset();
        assert!(tool.latest().is_none() && tool.next_arrival_s().is_none());
        assert_eq!(tool.frame_s(), 0.5, "a reset keeps the frame length");
    }
}
