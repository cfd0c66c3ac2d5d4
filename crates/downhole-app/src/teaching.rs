//! Plain-language explanations of the states the model reports: this is where the teaching
//! happens, so each paragraph says what is happening and which slider moves it.

use downhole_model::{LateralState, MotionPhase, TorsionalState};

/// What the lateral state means.
pub fn lateral(s: LateralState) -> &'static str {
    match s {
        LateralState::PureRotation => {
            "The collar turns in the middle of the hole and never touches the wall. Nothing \
             pushes it sideways: in a vertical well gravity pulls along the hole, not across \
             it. Raise the inclination and the weight lays the collar on the low side."
        }
        LateralState::ForwardWhirl => {
            "The centre of the collar circles the hole in the same direction as the rotation. \
             A swirling mud flow or the unbalance feeds the orbit, and the collar rubs the \
             wall all the way round. More damping or less swirl calms it."
        }
        LateralState::BackwardWhirl => {
            "The collar rolls round the whole hole against the rotation, like a gear inside a \
             ring. This is fast and violent and fatigues the BHA. More friction, more clearance \
             or lower speed make it rarer."
        }
        LateralState::Tumbling => {
            "The collar lifts off the wall, flies across the hole and hits it again: contact is \
             intermittent, with impacts (see the normal-force spikes). It happens where gravity \
             only just holds the span down, at low and medium inclination."
        }
        LateralState::StickSlip => {
            "The collar rolls up the wall while friction grips the contact point (stick), \
             until gravity wins; then it slips back to the low side and starts again. The blue \
             arc shows how far up it travels. Inclination presses it on the wall, rotary speed \
             and WOB change how hard the string winds up."
        }
        LateralState::Creeping => {
            "The collar rolls on the wall like a wheel, without slipping, and creeps up the side \
             of the hole opposite to the rotation. Friction holds it there; when friction is \
             lower or the well steeper it slips back instead."
        }
        LateralState::Sliding => {
            "The collar lies near the low side and its surface slides over the wall all the \
             time: kinetic friction brakes the rotation and wears the low side of the hole \
             (see the wear bars). Faster rotation keeps it sliding steadily."
        }
    }
}

/// What the torsional state means.
pub fn torsional(s: TorsionalState) -> &'static str {
    match s {
        TorsionalState::BitStickSlip => {
            "Bit stick-slip: the bit stops while the top drive keeps turning and winds the drill \
             pipe up like a spring; when the torque beats bit friction the bit spins free, far \
             above the set speed. More rotary speed or less WOB cures it."
        }
        TorsionalState::Smooth => {
            "Smooth: the bit turns at a steady speed, within about ±20 % of its mean. This is \
             what the driller wants."
        }
        TorsionalState::TorsionalOscillation => {
            "Torsional oscillation: the bit speed swings around the set point but never stops. \
             It is the step before bit stick-slip; lower WOB or higher speed steadies it."
        }
    }
}

/// One line for the instantaneous motion phase.
pub fn phase(p: MotionPhase) -> &'static str {
    match p {
        MotionPhase::OffWall => "not touching the wall",
        MotionPhase::Creeping => "rolling up the wall without slip",
        MotionPhase::SlippingBack => "slipping back toward the low side",
        MotionPhase::Sliding => "slipping along the wall",
        MotionPhase::Impact => "hitting the wall",
    }
}
