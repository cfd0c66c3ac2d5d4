//! Plain-language explanations of the states the model reports: this is where the teaching
//! happens, so each paragraph says what the screen shows now, quotes the measured numbers,
//! and names the slider that moves it. Every number comes from the model (its metrics over
//! the window, its derived quantities, its stability analysis); this module only words them.
//! Each state's sentence was checked against a case that produces it (docs/MODEL-NOTES.md,
//! "The states on screen").

use downhole_model::{
    CONTACT_NONE, CriticalSpeed, Derived, DriveTuning, LateralState, MIN_SPIN_REVS, Metrics,
    MotionPhase, OFF_WALL_WHIRL_RATIO_THRESHOLD, Params, SET_SPEED_STOPPED, TorsionalState,
};

use crate::units::Units;

/// What a paragraph may quote: the window's metrics and the model at the current settings.
#[derive(Clone, Copy, Debug)]
pub struct Context<'a> {
    /// Metrics over the window.
    pub metrics: &'a Metrics,
    /// The parameters in use.
    pub params: &'a Params,
    /// Their derived quantities.
    pub derived: &'a Derived,
    /// The largest torque the bit's static friction holds (N·m).
    pub static_bit_torque: f64,
    /// The critical speed of steady drilling at this WOB.
    pub critical: CriticalSpeed,
    /// The critical speed at this WOB with the stiff drive (for the soft drive's sentence).
    pub critical_stiff: CriticalSpeed,
    /// Display units.
    pub units: Units,
}

impl Context<'_> {
    fn pct(v: f64) -> String {
        format!("{:.0} %", 100.0 * v)
    }

    fn length(&self, m: f64) -> String {
        let c = self.units.small_length();
        format!("{:.*} {}", self.units.small_length_decimals(), c.show(m), c.unit)
    }

    fn torque(&self, nm: f64) -> String {
        let c = self.units.torque();
        format!("{:.1} {}", c.show(nm), c.unit)
    }

    fn rpm(&self, rad_s: f64) -> String {
        format!("{:.0} rpm", self.units.rotary_speed().show(rad_s))
    }
}

/// What the lateral state means, for what the screen shows now.
pub fn lateral(s: LateralState, c: &Context<'_>) -> String {
    let m = c.metrics;
    match s {
        LateralState::AtRest => {
            let place = if m.contact_fraction > 0.5 {
                "on the low side of the hole"
            } else {
                "in the hole, off the wall"
            };
            if m.set_speed < SET_SPEED_STOPPED {
                format!(
                    "Nothing turns: the top drive is stopped, so the collar lies still {place}. \
                     Set a rotary speed to start drilling."
                )
            } else {
                format!(
                    "The collar barely moves {place}: the bit is stuck, so the collar turns at \
                     under 1 rpm and at most creeps slowly up the wall, while the top drive \
                     winds the drill pipe up (watch the string torque climb). It stays so until that torque beats the bit's static friction, \
                     {} here. More rotary speed, or less WOB, frees it sooner.",
                    c.torque(c.static_bit_torque)
                )
            }
        }
        LateralState::PureRotation => {
            let lie = if c.params.alpha_deg < 0.5 {
                "In a vertical well gravity pulls along the hole, not across it. Raise the \
                 inclination and the weight lays the collar on the low side."
                    .to_owned()
            } else {
                format!(
                    "At {:.0}° its sag ({}) is less than the clearance ({}), so it hangs \
                     free; more inclination or more WOB (a softer span) lays it on the low side.",
                    c.params.alpha_deg,
                    c.length(c.derived.free_sag()),
                    c.length(c.derived.clearance)
                )
            };
            format!(
                "The collar turns in place without touching the wall: its centre moves only \
                 {} of the clearance around where it sits. {lie}",
                Context::pct(m.orbit_mean)
            )
        }
        LateralState::ForwardWhirl => {
            // Off the wall the ratio is counted about the orbit's mean centre, which need not
            // be the hole's axis (a sagging collar orbits below it); touching the wall, about
            // the axis.
            let (round, from) = if m.contact_fraction < CONTACT_NONE {
                ("goes round its mean position in the hole", "that position")
            } else {
                ("circles the hole", "its mean position")
            };
            let path = format!(
                "The centre of the collar {round} in the same direction as the rotation, \
                 {:.1} times per turn of the collar, at {} of the clearance from {from}",
                m.whirl_ratio,
                Context::pct(m.orbit_mean)
            );
            let contact = if m.contact_fraction < CONTACT_NONE {
                ", without touching the wall.".to_owned()
            } else {
                format!(
                    ", rubbing the wall {} of the time as it goes round.",
                    Context::pct(m.contact_fraction)
                )
            };
            let swirl_speed = c.derived.swirl_whirl_speed(c.params.fluid_swirl);
            let cause = if c.derived.omega > swirl_speed {
                format!(
                    " The swirling mud drives it: above about {} the swirl's push round the \
                     hole (ratio {:.2}) outgrows the damping. Slow the rotation or add damping.",
                    c.rpm(swirl_speed),
                    c.params.fluid_swirl
                )
            } else {
                let swirl = if c.params.fluid_swirl > 0.0 {
                    format!(
                        " The swirling mud (ratio {:.2}) cancels part of the damping, so the \
                         orbit grows larger.",
                        c.params.fluid_swirl
                    )
                } else {
                    String::new()
                };
                format!(
                    " The unbalance drives it: the span's lateral natural frequency is {} here, \
                     and near it even a {} unbalance throws the collar round.{swirl} Move the \
                     speed away from {} to calm it.",
                    c.rpm(c.derived.lateral_frequency()),
                    c.length(c.params.ecc),
                    c.rpm(c.derived.lateral_frequency())
                )
            };
            format!("{path}{contact}{cause}")
        }
        LateralState::BackwardWhirl => format!(
            "The collar rolls round the wall against the rotation, like a gear inside a ring: \
             its centre goes round {:.1} times for each turn of the collar (rolling without \
             slip gives R/δ = {:.2}). The contact point does not slip ({} of the contact time \
             without slip), so the wall's friction drives it round, and the collar is pressed \
             hard into the wall (see the contact force) and bent fast: this fatigues the BHA. \
             Crews cure it off bottom: stop the rotation, then restart at a lower speed.",
            m.whirl_ratio.abs(),
            c.derived.collar_r / c.derived.clearance,
            Context::pct(m.roll_fraction)
        ),
        LateralState::LateralVibration => {
            let motion = if m.spin_revs.abs() < MIN_SPIN_REVS {
                format!(
                    "Its centre moves {} of the clearance from its mean position while the \
                     collar hardly turns (under a tenth of a turn in the window): this is motion \
                     left from before, and with nothing turning to drive it the lateral damping \
                     takes it out.",
                    Context::pct(m.orbit_mean)
                )
            } else {
                format!(
                    "Its centre moves {} of the clearance from its mean position but does not go \
                     round it: {:+.2} turns per turn of the collar, where a whirl goes round at \
                     least {:.1} times, so it is neither a forward nor a backward whirl. The \
                     span's lateral natural frequency is {} here; crews answer lateral \
                     vibration by reducing the rotary speed.",
                    Context::pct(m.orbit_mean),
                    m.whirl_ratio,
                    OFF_WALL_WHIRL_RATIO_THRESHOLD,
                    c.rpm(c.derived.lateral_frequency())
                )
            };
            format!(
                "Lateral vibration: the collar swings across the hole without touching the \
                 wall. {motion}"
            )
        }
        LateralState::Tumbling => format!(
            "Tumbling here means contact that comes and goes: the collar is thrown off the low \
             side and falls back onto it, on the wall {} of the time; each landing is an \
             impact (the spikes of the contact force). It happens where gravity only just holds \
             the span down: at {:.0}° its sag ({}) is close to the clearance ({}). (The source \
             paper says \"tumble\" for the sudden fall back after the collar has crept up the \
             wall; in this lab that is the \"slipping back\" phase of stick-slip.)",
            Context::pct(m.contact_fraction),
            c.params.alpha_deg,
            c.length(c.derived.free_sag()),
            c.length(c.derived.clearance)
        ),
        LateralState::StickSlip => {
            let bit = if m.bit_stick_fraction > 0.0 {
                format!(
                    " It stands still with the bit while the bit is stuck ({} of the time); \
                     when the bit breaks free the collar rolls up the wall on the side opposite \
                     the rotation, then slips and falls back.",
                    Context::pct(m.bit_stick_fraction)
                )
            } else {
                String::new()
            };
            format!(
                "Stick-slip at the wall: the collar stays on the low side and its contact point \
                 alternately grips the wall ({} of the contact time without slip) and slips \
                 over it.{bit} The blue arc is the range it covers: {:.0}°. The unbalance swings \
                 it further while the collar spins fast.",
                Context::pct(m.roll_fraction),
                m.fan_span_deg
            )
        }
        LateralState::Sliding => {
            let swing = if m.fan_span_deg >= 10.0 {
                format!(
                    " The unbalance swings it to and fro along the low side once per turn: the \
                     blue arc, {:.0}°.",
                    m.fan_span_deg
                )
            } else {
                String::new()
            };
            format!(
                "The collar stays on the wall and its surface slides over it all the time: \
                 kinetic friction brakes the rotation ({} on average) and wears the wall where \
                 it slides (the wear bars).{swing}",
                c.torque(m.mean_abs_wall_torque)
            )
        }
    }
}

/// What the torsional state means, for what the screen shows now.
pub fn torsional(s: TorsionalState, c: &Context<'_>) -> String {
    let m = c.metrics;
    match s {
        TorsionalState::AtRest => "The top drive is stopped and so is the bit.".to_owned(),
        TorsionalState::BitStickSlip => {
            let basic = format!(
                "Bit stick-slip: the bit stops ({} of the time) while the top drive keeps \
                 turning and winds the drill pipe up like a spring; when the torque beats the \
                 bit's friction the bit spins free, up to {} against the set {:.0} rpm.",
                Context::pct(m.bit_stick_fraction),
                c.rpm(m.max_phi_dot),
                c.params.rpm
            );
            let why = match c.critical {
                CriticalSpeed::Rpm(rc) if c.params.rpm > rc => format!(
                    " At this WOB steady drilling would be stable above {rc:.0} rpm: this \
                     stick-slip is the kind that began when the bit started from rest, and it \
                     survives above that speed (hysteresis). Start from steady drilling, or use \
                     the soft-torque drive, to see it go."
                ),
                CriticalSpeed::Rpm(rc) => format!(
                    " Below {rc:.0} rpm, this WOB's critical speed, any disturbance grows into \
                     stick-slip: more rotary speed or less WOB cures it."
                ),
                CriticalSpeed::AboveRange => " At this WOB steady drilling is unstable at every \
                     speed the top drive offers: less WOB cures it."
                    .to_owned(),
                CriticalSpeed::Never => " More rotary speed or less WOB cures it.".to_owned(),
            };
            basic + &why
        }
        TorsionalState::Smooth => {
            let smooth = format!(
                "Smooth: the bit turns at a steady {}, within ±{:.0} % of its mean. This is \
                 what the driller wants.",
                c.rpm(m.mean_phi_dot),
                100.0 * m.ssi
            );
            match (DriveTuning::of(c.params), c.critical.rpm(), c.critical_stiff.rpm()) {
                (Some(DriveTuning::SoftTorque), Some(soft), Some(stiff)) => format!(
                    "{smooth} The soft-torque drive absorbs the torsional wave instead of \
                     reflecting it. It moves the critical speed little ({soft:.0} against \
                     {stiff:.0} rpm with the stiff drive); it works by shrinking the band above \
                     that speed where stick-slip, once started, survives."
                ),
                _ => smooth,
            }
        }
        TorsionalState::TorsionalOscillation => format!(
            "Torsional oscillation: the bit speed swings between {} and {} but never stops. It \
             is the step before bit stick-slip; lower WOB or higher speed steadies it.",
            c.rpm(m.min_phi_dot),
            c.rpm(m.max_phi_dot)
        ),
    }
}

/// One line for the instantaneous motion phase.
pub fn phase(p: MotionPhase) -> &'static str {
    match p {
        MotionPhase::OffWall => "not touching the wall",
        MotionPhase::Creeping => "rolling on the wall without slip",
        MotionPhase::SlippingBack => "slipping back toward the low side",
        MotionPhase::Sliding => "slipping along the wall",
        MotionPhase::Impact => "hitting the wall",
        MotionPhase::Resting => "lying still on the wall",
    }
}

/// The warning shown under the operating sliders while the WOB is at least 95 % of the span's
/// Euler load ([`Derived::near_buckling`]): how close to the load it is, and what that does
/// to the span. `None` otherwise.
pub fn near_buckling(params: &Params, derived: &Derived, units: Units) -> Option<String> {
    if !derived.near_buckling {
        return None;
    }
    let force = units.force();
    Some(format!(
        "Near buckling: the WOB is {:.0} % of this {:.0} m span's Euler load ({:.0} {}), so the \
         span has almost no lateral stiffness left and the collar is pressed into the wall",
        100.0 * params.wob_kn * 1e3 / derived.euler_load,
        params.span,
        force.show(derived.euler_load),
        force.unit
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The near-buckling warning appears exactly when the model flags it (WOB ≥ 0.95 P_cr),
    /// and quotes the share of the Euler load, the span and the load in the display unit.
    #[test]
    fn the_near_buckling_warning_follows_the_model_flag() {
        let p = downhole_model::preset("near_buckling").expect("preset").params();
        let d = Derived::new(&p);
        assert!(d.near_buckling);
        let text = near_buckling(&p, &d, Units::Si).expect("warning");
        let pct = 100.0 * p.wob_kn * 1e3 / d.euler_load;
        assert!(pct >= 95.0 && text.contains(&format!("WOB is {pct:.0} %")), "{text}");
        assert!(text.contains(&format!("({:.0} kN)", d.euler_load / 1e3)), "{text}");
        assert!(text.contains("this 15 m span"), "{text}");
        let field = near_buckling(&p, &d, Units::Field).expect("warning");
        assert!(field.contains(" klbf)"), "{field}");
        let q = Params { wob_kn: 0.94 * d.euler_load / 1e3, ..p };
        assert_eq!(near_buckling(&q, &Derived::new(&q), Units::Si), None, "under 95 %");
        let def = Params::default();
        assert_eq!(near_buckling(&def, &Derived::new(&def), Units::Si), None);
    }
}
