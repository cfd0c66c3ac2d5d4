//! The crew's corrective actions and the field's standard playbook: which action answers
//! which dysfunction. What an action *does* is a change of the drilling parameters at a
//! fixed simulated time; whether it *works* is for the simulation to say, not this table.

use downhole_model::{DriveTuning, Dysfunction, Params};

/// Seconds the string stands still, off bottom, in [`CrewAction::OffBottomRestart`].
pub const RESTART_PAUSE_S: f64 = 5.0;

/// A corrective action the driller can take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CrewAction {
    /// Change nothing.
    KeepDrilling,
    /// Rotary speed up by half (at most the top drive's 300 rpm).
    RaiseRpm,
    /// Weight on bit down by 40 %.
    ReduceWob,
    /// Tune the top drive as a soft-torque system.
    SoftTorque,
    /// Rotary speed down by 40 %.
    ReduceRpm,
    /// Pick up off bottom and stop the rotary; after [`RESTART_PAUSE_S`], restart at half
    /// the speed with half as much WOB again.
    OffBottomRestart,
}

impl CrewAction {
    /// Every action, in the order the quiz offers them.
    pub const ALL: [CrewAction; 6] = [
        Self::KeepDrilling,
        Self::RaiseRpm,
        Self::ReduceWob,
        Self::SoftTorque,
        Self::ReduceRpm,
        Self::OffBottomRestart,
    ];

    /// What the button says.
    pub const fn label(self) -> &'static str {
        match self {
            Self::KeepDrilling => "keep drilling, change nothing",
            Self::RaiseRpm => "raise rotary speed (+50 %)",
            Self::ReduceWob => "reduce WOB (−40 %)",
            Self::SoftTorque => "switch the top drive to soft torque",
            Self::ReduceRpm => "reduce rotary speed (−40 %)",
            Self::OffBottomRestart => {
                "pick up off bottom, stop, restart at half speed with more WOB"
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
            Self::OffBottomRestart => "off_bottom_restart",
        }
    }

    /// The action with this id.
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.id() == id)
    }

    /// The parameter changes of this action on `p`: `(seconds after the decision, the
    /// parameters from then on)`, in time order; empty for [`CrewAction::KeepDrilling`].
    pub fn changes(self, p: &Params) -> Vec<(f64, Params)> {
        let now = |q: Params| vec![(0.0, q)];
        match self {
            Self::KeepDrilling => Vec::new(),
            Self::RaiseRpm => now(Params { rpm: (p.rpm * 1.5).min(300.0).round(), ..*p }),
            Self::ReduceWob => now(Params { wob_kn: (p.wob_kn * 0.6).round(), ..*p }),
            Self::SoftTorque => {
                let (kp, ki) = DriveTuning::SoftTorque.gains(p);
                now(Params { kp, ki, ..*p })
            }
            Self::ReduceRpm => now(Params { rpm: (p.rpm * 0.6).round(), ..*p }),
            Self::OffBottomRestart => vec![
                (0.0, Params { rpm: 0.0, wob_kn: 0.0, ..*p }),
                (
                    RESTART_PAUSE_S,
                    Params {
                        rpm: (p.rpm * 0.5).round(),
                        wob_kn: (p.wob_kn * 1.5).min(400.0).round(),
                        ..*p
                    },
                ),
            ],
        }
    }
}

/// The playbook's answers to a dysfunction, first choice first.
pub fn playbook(d: Dysfunction) -> &'static [CrewAction] {
    use CrewAction as A;
    match d {
        Dysfunction::None => &[A::KeepDrilling],
        Dysfunction::StickSlip => &[A::RaiseRpm, A::ReduceWob, A::SoftTorque],
        Dysfunction::TorsionalOscillation => &[A::SoftTorque, A::RaiseRpm],
        Dysfunction::ForwardWhirl => &[A::ReduceRpm],
        Dysfunction::BackwardWhirl => &[A::OffBottomRestart],
        Dysfunction::Tumbling => &[A::ReduceRpm, A::ReduceWob],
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

    #[test]
    fn actions_change_what_they_say_and_stay_valid() {
        let p = Params::default(); // 60 rpm, 100 kN
        let only = |a: CrewAction| a.changes(&p)[0].1;
        assert_eq!(only(CrewAction::RaiseRpm).rpm, 90.0);
        assert_eq!(only(CrewAction::ReduceRpm).rpm, 36.0);
        assert_eq!(only(CrewAction::ReduceWob).wob_kn, 60.0);
        assert_eq!(DriveTuning::of(&only(CrewAction::SoftTorque)), Some(DriveTuning::SoftTorque));
        let restart = CrewAction::OffBottomRestart.changes(&p);
        assert_eq!((restart[0].1.rpm, restart[0].1.wob_kn), (0.0, 0.0));
        assert_eq!(restart[1].0, RESTART_PAUSE_S);
        assert_eq!((restart[1].1.rpm, restart[1].1.wob_kn), (30.0, 150.0));
        assert!(CrewAction::KeepDrilling.changes(&p).is_empty());
        let fast = Params { rpm: 250.0, ..p };
        assert_eq!(CrewAction::RaiseRpm.changes(&fast)[0].1.rpm, 300.0, "capped at 300 rpm");
        for a in CrewAction::ALL {
            for (_, q) in a.changes(&fast) {
                assert!(q.validate().is_ok(), "{a:?}: {:?}", q.validate());
            }
        }
    }
}
