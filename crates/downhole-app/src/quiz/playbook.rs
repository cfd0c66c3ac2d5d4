//! The crew's corrective actions and the field's playbook (PLAYBOOK.md): which action
//! answers which dysfunction, first choice first. What an action *does* is a procedure of
//! timed steps and ramps ([`crate::quiz::procedure`]); whether it *works* is for the
//! simulation to say, not this table.

use downhole_model::Dysfunction;

/// A corrective action the driller can take: each one a procedure of PLAYBOOK.md
/// ([`crate::quiz::Procedure::for_action`] has its steps).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CrewAction {
    /// Change nothing.
    KeepDrilling,
    /// Raise the rotary speed in steps of 20 rpm every 10 s while the surface torque still
    /// swings, at most +60 rpm.
    RaiseRpm,
    /// Reduce the WOB by 30 %; build it back once the bit turns steadily.
    ReduceWob,
    /// Tune the top drive as a soft-torque system.
    SoftTorque,
    /// Reduce the rotary speed by 25 %, keeping the WOB.
    ReduceRpm,
    /// Increase the WOB by 20 %.
    IncreaseWob,
    /// Pick up off bottom, stop the rotary until the string is at rest, restart off bottom
    /// below the lateral critical speed, tag bottom and build the WOB back.
    OffBottomRestart,
}

impl CrewAction {
    /// Every action, in the order the quiz offers them.
    pub const ALL: [CrewAction; 7] = [
        Self::KeepDrilling,
        Self::RaiseRpm,
        Self::ReduceWob,
        Self::SoftTorque,
        Self::ReduceRpm,
        Self::IncreaseWob,
        Self::OffBottomRestart,
    ];

    /// What the button says.
    pub const fn label(self) -> &'static str {
        match self {
            Self::KeepDrilling => "keep drilling, change nothing",
            Self::RaiseRpm => "raise the rotary speed in steps of 20 rpm",
            Self::ReduceWob => "reduce the WOB by 30 %, build it back once steady",
            Self::SoftTorque => "switch the top drive to soft torque",
            Self::ReduceRpm => "reduce the rotary speed by 25 %",
            Self::IncreaseWob => "increase the WOB by 20 %",
            Self::OffBottomRestart => {
                "pick up off bottom, stop, restart slow off bottom, build WOB back"
            }
        }
    }

    /// A short machine name (`snake_case`, the JS API's).
    pub const fn id(self) -> &'static str {
        match self {
            Self::KeepDrilling => "keep_drilling",
            Self::RaiseRpm => "raise_rpm",
            Self::ReduceWob => "reduce_wob",
            Self::SoftTorque => "soft_torque",
            Self::ReduceRpm => "reduce_rpm",
            Self::IncreaseWob => "increase_wob",
            Self::OffBottomRestart => "off_bottom_restart",
        }
    }

    /// The action with this id.
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.id() == id)
    }
}

/// The playbook's answers to a dysfunction, first choice first (PLAYBOOK.md, "The
/// responses").
pub fn playbook(d: Dysfunction) -> &'static [CrewAction] {
    use CrewAction as A;
    match d {
        Dysfunction::None => &[A::KeepDrilling],
        Dysfunction::StickSlip => &[A::RaiseRpm, A::ReduceWob, A::SoftTorque, A::OffBottomRestart],
        // "soft torque / active damping; or move the rpm away from the oscillation's band":
        // in this model the band lies at and below the critical speed of steady drilling
        // (docs/MODEL-NOTES.md, "The crew quiz"), so away is up.
        Dysfunction::TorsionalOscillation => &[A::SoftTorque, A::RaiseRpm],
        Dysfunction::ForwardWhirl => &[A::ReduceRpm],
        Dysfunction::BackwardWhirl => &[A::OffBottomRestart],
        Dysfunction::Tumbling => &[A::ReduceRpm, A::IncreaseWob, A::OffBottomRestart],
        // PLAYBOOK.md, "Lateral shocks" and "Forward whirl near a lateral critical speed":
        // reduce the rotary speed.
        Dysfunction::LateralVibration => &[A::ReduceRpm],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dysfunction_has_a_playbook_answer_and_ids_round_trip() {
        for d in Dysfunction::ALL {
            assert!(!playbook(d).is_empty(), "{d}");
        }
        for a in CrewAction::ALL {
            assert_eq!(CrewAction::from_id(a.id()), Some(a));
        }
    }
}
