//! Instantaneous motion phase: where in the creep / slip-back / impact cycle the rotor is,
//! for every sample, so the cycle the source paper describes can be followed live.
//!
//! Rules, applied to each sample in time order by a [`PhaseTracker`]:
//!
//! | phase | rule |
//! |---|---|
//! | off the wall | F_n = 0 |
//! | impact | contact regained after at least [`IMPACT_MIN_FLIGHT_S`] off the wall, for the first [`IMPACT_HOLD_S`] of contact, while F_n exceeds [`IMPACT_FORCE_RATIO`] × the quasi-static wall load (the normal-force spike) |
//! | resting | on the wall, \|v_slip\| < 5 mm/s, \|φ̇\| < [`RESTING_MAX_SPIN`] and \|u\| < [`CREEP_MIN_SPEED`]: no slip because nothing moves (a stopped drive) |
//! | creeping | on the wall, \|v_slip\| < 5 mm/s, the centre moving along the wall slower than [`CREEP_MAX_SPEED`]: rolling up the wall without slip, slowly |
//! | rolling | on the wall, \|v_slip\| < 5 mm/s, the centre moving along the wall at [`CREEP_MAX_SPEED`] or faster: rolling round the wall (a backward whirl rolls at about R Ω, metres per second) |
//! | slipping back | on the wall, slipping, the centre moving back toward the low side (β·u < 0 with \|u\| ≥ [`SLIP_BACK_MIN_SPEED`], u the tangential centre speed), in a well that has a low side (inclination at least [`LOW_SIDE_MIN_INCLINATION_DEG`]) |
//! | sliding | on the wall, slipping, not moving back |

use crate::derived::Derived;
use crate::dynamics::Sample;
use crate::metrics::ROLL_SLIP_THRESHOLD;
use core::fmt;

/// Minimum flight time before a new contact counts as an impact (s).
pub const IMPACT_MIN_FLIGHT_S: f64 = 2e-3;
/// How long after contact onset a sample can still be an impact (s).
pub const IMPACT_HOLD_S: f64 = 0.02;
/// Normal force over the quasi-static wall load that makes a contact an impact.
pub const IMPACT_FORCE_RATIO: f64 = 1.5;
/// Tangential centre speed above which slipping counts as moving back (m/s).
pub const SLIP_BACK_MIN_SPEED: f64 = 1e-3;
/// Tangential centre speed below which a collar on the wall that does not slip and does not
/// turn (|φ̇| < [`RESTING_MAX_SPIN`]) is resting, not creeping (m/s): 0.1 mm/s, 1 mm in
/// 10 s. The creep of the horizontal preset's stick phase is 0.5–1 mm/s at φ̇ of
/// 0.006–0.012 rad/s (docs/MODEL-NOTES.md, "Resting and creeping").
pub const CREEP_MIN_SPEED: f64 = 1e-4;
/// Spin below which a collar on the wall that does not slip or move is resting (rad/s):
/// 0.01 rpm.
pub const RESTING_MAX_SPIN: f64 = 1e-3;
/// Tangential centre speed from which a collar rolling on the wall without slip is rolling
/// round it rather than creeping (m/s): 1 cm/s, ten times the fastest creep of the
/// horizontal preset's stick phase (1 mm/s) and far below a backward whirl's roll (R Ω,
/// about 2 m/s at 250 rpm).
pub const CREEP_MAX_SPEED: f64 = 1e-2;
/// Inclination below which the well has no low side for the collar to slip back to (°): the
/// weight across the hole is under 9 % of the span's (sin 5°), and a vertical well has none.
pub const LOW_SIDE_MIN_INCLINATION_DEG: f64 = 5.0;

/// The instantaneous motion phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MotionPhase {
    /// Not touching the wall.
    OffWall,
    /// Rolling up the wall without slip, slowly (centre speed under [`CREEP_MAX_SPEED`]).
    Creeping,
    /// Slipping and falling back toward the low side.
    SlippingBack,
    /// Slipping along the wall without falling back.
    Sliding,
    /// Contact just regained with a normal-force spike.
    Impact,
    /// On the wall, not slipping, not turning and not moving (|φ̇| below
    /// [`RESTING_MAX_SPIN`], centre speed below [`CREEP_MIN_SPEED`]): no slip, no rolling.
    Resting,
    /// Rolling round the wall without slip, fast (centre speed [`CREEP_MAX_SPEED`] or more):
    /// the kinematics of a backward whirl.
    Rolling,
}

impl MotionPhase {
    /// How many phases there are.
    pub const COUNT: usize = 7;

    /// Every phase, in the order of [`MotionPhase::index`].
    pub const ALL: [MotionPhase; Self::COUNT] = [
        Self::OffWall,
        Self::Creeping,
        Self::SlippingBack,
        Self::Sliding,
        Self::Impact,
        Self::Resting,
        Self::Rolling,
    ];

    /// Label for display and output.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::OffWall => "off the wall",
            Self::Creeping => "creeping",
            Self::SlippingBack => "slipping back",
            Self::Sliding => "sliding",
            Self::Impact => "impact",
            Self::Resting => "resting",
            Self::Rolling => "rolling",
        }
    }

    /// Index into [`MotionPhase::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for MotionPhase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Tracks contact onsets to tell impacts from steady contact.
#[derive(Clone, Copy, Debug)]
pub struct PhaseTracker {
    /// Quasi-static wall load used to recognise a spike (N).
    reference_load: f64,
    /// The well has a low side to slip back to.
    low_side: bool,
    last_contact_end: f64,
    contact_start: Option<f64>,
    in_impact: bool,
}

impl PhaseTracker {
    /// A tracker for a wall whose quasi-static load is about `reference_load` (N); use the
    /// in-plane gravity load W_s sin α, floored so a vertical well still has a scale.
    pub fn new(reference_load: f64) -> Self {
        Self {
            reference_load: reference_load.max(1.0),
            low_side: true,
            last_contact_end: f64::NEG_INFINITY,
            contact_start: None,
            in_impact: false,
        }
    }

    /// A tracker for the model with these derived quantities: the in-plane gravity load
    /// W_s sin α as the reference, and a low side only from
    /// [`LOW_SIDE_MIN_INCLINATION_DEG`].
    pub fn for_model(d: &Derived) -> Self {
        let mut t = Self::new(d.gravity_load);
        t.low_side = has_low_side(d);
        t
    }

    /// Forget the contact history.
    pub fn reset(&mut self) {
        *self = Self { low_side: self.low_side, ..Self::new(self.reference_load) };
    }

    /// Change the reference load, keeping the history and the low side.
    pub fn set_reference_load(&mut self, reference_load: f64) {
        self.reference_load = reference_load.max(1.0);
    }

    /// Follow a live parameter change (reference load, low side), keeping the history.
    pub fn set_model(&mut self, d: &Derived) {
        self.set_reference_load(d.gravity_load);
        self.low_side = has_low_side(d);
    }

    /// Classify the next sample (samples must come in time order).
    pub fn update(&mut self, s: &Sample) -> MotionPhase {
        if !s.in_contact() {
            if self.contact_start.take().is_some() {
                self.last_contact_end = s.t;
            }
            self.in_impact = false;
            return MotionPhase::OffWall;
        }
        let start = match self.contact_start {
            Some(t0) => t0,
            None => {
                self.contact_start = Some(s.t);
                self.in_impact = s.t - self.last_contact_end >= IMPACT_MIN_FLIGHT_S;
                s.t
            }
        };
        if self.in_impact {
            if s.t - start <= IMPACT_HOLD_S
                && s.normal_force > IMPACT_FORCE_RATIO * self.reference_load
            {
                return MotionPhase::Impact;
            }
            if s.t - start > IMPACT_HOLD_S {
                self.in_impact = false;
            }
        }
        // Tangential centre speed u = t·v with t = (−y, x)/r; β grows with u.
        let u =
            if s.r > 0.0 { (s.state.vy * s.state.x - s.state.vx * s.state.y) / s.r } else { 0.0 };
        if s.slip_velocity.abs() < ROLL_SLIP_THRESHOLD {
            // No slip: creeping while the centre rolls along the wall (however slowly: the
            // creep of the stick phase is at about 0.01 rad/s), resting when it neither
            // turns nor moves.
            if s.state.phi_dot.abs() < RESTING_MAX_SPIN && u.abs() < CREEP_MIN_SPEED {
                return MotionPhase::Resting;
            }
            if u.abs() >= CREEP_MAX_SPEED {
                return MotionPhase::Rolling;
            }
            return MotionPhase::Creeping;
        }
        if self.low_side && s.beta * u < 0.0 && u.abs() >= SLIP_BACK_MIN_SPEED {
            MotionPhase::SlippingBack
        } else {
            MotionPhase::Sliding
        }
    }
}

/// Whether the well of `d` has a low side: inclination at least
/// [`LOW_SIDE_MIN_INCLINATION_DEG`].
fn has_low_side(d: &Derived) -> bool {
    d.sin_alpha.abs() >= crate::math::sin_cos(LOW_SIDE_MIN_INCLINATION_DEG.to_radians()).0
}
