//! The drilling dysfunction a crew would name, from the classifier's two states.
//!
//! One rule, in this order (the first that applies wins; docs/MODEL-NOTES.md, "Dysfunction
//! rule"), each rank with its own reason:
//! 1. **backward whirl** (lateral): the collar rolls round the wall at several times the rpm,
//!    bending back and forth several times per turn and pressed hard into the wall: the
//!    fastest fatigue of the BHA (PLAYBOOK.md: "the most damaging"); its procedure, the
//!    off-bottom restart, also clears a stick-slip underneath it.
//! 2. **stick-slip** (torsional: the bit stops): field measurements with in-bit sensors found
//!    it, more than whirl, behind most PDC bit damage (Ledgerwood et al., SPE-134488), and its
//!    slow sawtooth of surface torque is what the rig floor sees.
//! 3. **forward whirl** (lateral): the centre goes round with the rotation; a synchronous
//!    forward whirl bends the collar steadily (the same side faces out), so it wears that
//!    side and the wall rather than fatiguing the collar, and little of it shows at surface.
//! 4. **torsional oscillation** (the bit speed swings by more than ±20 % without stopping):
//!    the step before stick-slip, seen as smaller torque swings.
//! 5. **lateral vibration** (off the wall, the collar swings over a large orbit without going
//!    round) and **tumbling** (lateral: contact comes and goes, or sweeps round the hole): the
//!    lateral shocks a crew meets with a lower rotary speed, seen as erratic torque spikes;
//!    named after the torsional states because a collar shaking over a swinging bit shows
//!    the bit's swing at surface.
//!
//! Anything else is **no dysfunction**: pure rotation, the collar sliding or creeping and
//! slipping back on the low side with a smooth bit, or a string at rest.

use crate::metrics::{LateralState, Metrics, TorsionalState};
use core::fmt;

/// A drilling dysfunction, or none.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dysfunction {
    /// Drilling as it should: nothing to correct.
    None,
    /// The bit stops and breaks free again (torsional).
    StickSlip,
    /// The bit speed swings without the bit stopping (torsional).
    TorsionalOscillation,
    /// The collar's centre orbits the hole with the rotation (lateral).
    ForwardWhirl,
    /// The collar rolls round the wall against the rotation (lateral).
    BackwardWhirl,
    /// Wall contact comes and goes, or sweeps round the hole (lateral).
    Tumbling,
    /// Off the wall, the collar swings across the hole without going round (lateral).
    LateralVibration,
}

impl Dysfunction {
    /// Every dysfunction, none first.
    pub const ALL: [Dysfunction; 7] = [
        Self::None,
        Self::StickSlip,
        Self::TorsionalOscillation,
        Self::ForwardWhirl,
        Self::BackwardWhirl,
        Self::Tumbling,
        Self::LateralVibration,
    ];

    /// The name a crew would use.
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::None => "no dysfunction",
            Self::StickSlip => "stick-slip",
            Self::TorsionalOscillation => "torsional oscillation",
            Self::ForwardWhirl => "forward whirl",
            Self::BackwardWhirl => "backward whirl",
            Self::Tumbling => "tumbling",
            Self::LateralVibration => "lateral vibration",
        }
    }

    /// A short machine name (`snake_case`).
    pub const fn id(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::StickSlip => "stick_slip",
            Self::TorsionalOscillation => "torsional_oscillation",
            Self::ForwardWhirl => "forward_whirl",
            Self::BackwardWhirl => "backward_whirl",
            Self::Tumbling => "tumbling",
            Self::LateralVibration => "lateral_vibration",
        }
    }

    /// The dysfunction with this [`Dysfunction::id`] or [`Dysfunction::as_str`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|d| d.id() == name || d.as_str() == name)
    }

    /// The rule of the module docs.
    pub fn of(lateral: LateralState, torsional: TorsionalState) -> Self {
        match (lateral, torsional) {
            (LateralState::BackwardWhirl, _) => Self::BackwardWhirl,
            (_, TorsionalState::BitStickSlip) => Self::StickSlip,
            (LateralState::ForwardWhirl, _) => Self::ForwardWhirl,
            (_, TorsionalState::TorsionalOscillation) => Self::TorsionalOscillation,
            (LateralState::LateralVibration, _) => Self::LateralVibration,
            (LateralState::Tumbling, _) => Self::Tumbling,
            _ => Self::None,
        }
    }
}

impl fmt::Display for Dysfunction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Metrics {
    /// The dysfunction of these metrics' two states ([`Dysfunction::of`]).
    pub fn dysfunction(&self) -> Dysfunction {
        Dysfunction::of(self.lateral_state(), self.torsional_state())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backward_whirl_outranks_stick_slip_which_outranks_forward_whirl_and_tumbling() {
        use LateralState as L;
        use TorsionalState as T;
        assert_eq!(Dysfunction::of(L::BackwardWhirl, T::BitStickSlip), Dysfunction::BackwardWhirl);
        assert_eq!(Dysfunction::of(L::ForwardWhirl, T::BitStickSlip), Dysfunction::StickSlip);
        assert_eq!(
            Dysfunction::of(L::ForwardWhirl, T::TorsionalOscillation),
            Dysfunction::ForwardWhirl
        );
        assert_eq!(Dysfunction::of(L::Tumbling, T::BitStickSlip), Dysfunction::StickSlip);
        assert_eq!(
            Dysfunction::of(L::Tumbling, T::TorsionalOscillation),
            Dysfunction::TorsionalOscillation
        );
        assert_eq!(Dysfunction::of(L::Tumbling, T::Smooth), Dysfunction::Tumbling);
        // A large orbit off the wall that does not go round is not a whirl: it ranks with
        // tumbling, after what the bit does.
        assert_eq!(Dysfunction::of(L::LateralVibration, T::Smooth), Dysfunction::LateralVibration);
        assert_eq!(
            Dysfunction::of(L::LateralVibration, T::TorsionalOscillation),
            Dysfunction::TorsionalOscillation
        );
        assert_eq!(Dysfunction::of(L::PureRotation, T::BitStickSlip), Dysfunction::StickSlip);
        for l in [L::AtRest, L::PureRotation, L::StickSlip, L::Sliding] {
            assert_eq!(Dysfunction::of(l, T::Smooth), Dysfunction::None, "{l}");
        }
        assert_eq!(Dysfunction::of(L::AtRest, T::AtRest), Dysfunction::None);
    }

    #[test]
    fn names_round_trip() {
        for d in Dysfunction::ALL {
            assert_eq!(Dysfunction::from_name(d.id()), Some(d));
            assert_eq!(Dysfunction::from_name(d.as_str()), Some(d));
        }
        assert_eq!(Dysfunction::from_name("wobble"), None);
    }
}
