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

use crate::units::{Quantity, Units};

/// How close to the span's lateral natural frequency the set speed must be (as a share of
/// it) for the unbalance's resonance to be named as what throws the collar round: within
/// ±15 %, the band where a lightly damped span's response to its unbalance is several times
/// the static one.
pub const RESONANCE_BAND: f64 = 0.15;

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
    /// The top drive's tuning, if it is one of the two (on the live string).
    pub tuning: Option<DriveTuning>,
    /// Display units.
    pub units: Units,
}

impl Context<'_> {
    fn pct(v: f64) -> String {
        format!("{:.0} %", 100.0 * v)
    }

    fn length(&self, m: f64) -> String {
        self.units.text(Quantity::SmallLength, m)
    }

    fn torque(&self, nm: f64) -> String {
        self.units.text(Quantity::Torque, nm)
    }

    fn force(&self, n: f64) -> String {
        self.units.text(Quantity::Force, n)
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
                 {:.2} times per turn of the collar, at {} of the clearance from {from}",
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
            let lateral = c.derived.lateral_frequency();
            let near_resonance = (c.derived.omega / lateral - 1.0).abs() <= RESONANCE_BAND;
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
                let unbalance = c.derived.me * c.derived.omega * c.derived.omega;
                if near_resonance {
                    format!(
                        " The unbalance drives it: the span's lateral natural frequency is {} \
                         here, and this close to it even a {} unbalance throws the collar \
                         round.{swirl} Crews move the speed away from it, normally down by \
                         15–30 %, keeping the WOB steady.",
                        c.rpm(lateral),
                        c.length(c.params.ecc)
                    )
                } else if c.derived.gravity_load < unbalance {
                    let hold = if c.params.alpha_deg < 0.5 {
                        "in a vertical well nothing holds the collar to one side".to_owned()
                    } else {
                        format!(
                            "the weight that holds the collar to the low side is only {}",
                            c.force(c.derived.gravity_load)
                        )
                    };
                    format!(
                        " The unbalance drives it: at {:.0} rpm the {} unbalance pushes the \
                         collar outward with {} that turns with it, and {hold}.{swirl} Crews \
                         slow the rotation, normally by 15–30 %, keeping the WOB steady.",
                        c.params.rpm,
                        c.length(c.params.ecc),
                        c.force(unbalance)
                    )
                } else {
                    format!(
                        " The collar's unbalance turns with it and drags the centre round \
                         with the rotation.{swirl} Crews slow the rotation, normally by \
                         15–30 %, keeping the WOB steady."
                    )
                }
            };
            format!("{path}{contact}{cause}")
        }
        LateralState::BackwardWhirl => format!(
            "The collar rolls round the wall against the rotation, like a gear inside a ring: \
             its centre goes round {:.1} times for each turn of the collar (rolling without \
             slip gives R/δ = {:.2}). The contact point does not slip ({} of the contact time \
             without slip), so the wall's friction drives it round, and the collar is pressed \
             hard into the wall (see the contact force) and bent fast: this fatigues the BHA. \
             Crews are taught to cure it off bottom: pick up, stop the rotary until the string \
             is at rest, restart at a lower speed (below the span's lateral critical speed, {} \
             here), tag bottom and build the WOB back, then raise the speed in steps, staying \
             below the speed at which it started. In this model more WOB does not damp the \
             whirl the way bit engagement does in a well: it has no lateral support at the bit.",
            m.whirl_ratio.abs(),
            c.derived.collar_r / c.derived.clearance,
            Context::pct(m.roll_fraction),
            c.rpm(c.derived.lateral_frequency())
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
        LateralState::Tumbling => {
            let note = "(The source paper says \"tumble\" for the sudden fall back after the \
                        collar has crept up the wall; in this lab that is the \"slipping back\" \
                        phase of stick-slip.)";
            if m.contact_fraction < downhole_model::CONTACT_FULL {
                format!(
                    "Tumbling here means contact that comes and goes: the collar is thrown off \
                     the low side and falls back onto it, on the wall {} of the time; each \
                     landing is an impact (the spikes of the contact force). It happens where \
                     gravity only just holds the span down: at {:.0}° its sag ({}) is close to \
                     the clearance ({}). {note}",
                    Context::pct(m.contact_fraction),
                    c.params.alpha_deg,
                    c.length(c.derived.free_sag()),
                    c.length(c.derived.clearance)
                )
            } else {
                format!(
                    "Tumbling: the collar stays on the wall ({} of the time) but is swung far \
                     round it, over {:.0}° of the hole, instead of keeping to a fan at the low \
                     side; each swing loads the wall with a shifting, uneven force (see the \
                     contact force). {note}",
                    Context::pct(m.contact_fraction),
                    m.fan_span_deg
                )
            }
        }
        LateralState::StickSlip => {
            let bit = if m.bit_stick_fraction > 0.0 {
                format!(
                    " While the bit is stuck ({} of the time) the collar creeps slowly up the \
                     wall without slipping, a few degrees, as the winding string turns it a \
                     little; when the bit breaks free its surface slips over the wall and the \
                     unbalance swings it to and fro while it spins fast; when the bit sticks \
                     again it falls back and the creep starts over.",
                    Context::pct(m.bit_stick_fraction)
                )
            } else {
                String::new()
            };
            format!(
                "Stick-slip at the wall: the collar stays on the low side and its contact point \
                 alternately grips the wall ({} of the contact time without slip) and slips \
                 over it.{bit} The blue arc is the range it covers: {:.0}°.",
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
                     stick-slip. Just passing {rc:.0} rpm is not enough once it runs: \
                     stick-slip that has started survives well above it (hysteresis). Crews \
                     raise the speed in steps of 10–20 rpm, watching the torque swing, or take \
                     off some WOB."
                ),
                CriticalSpeed::AboveRange => " At this WOB steady drilling is unstable at every \
                     speed the top drive offers: less WOB cures it."
                    .to_owned(),
                CriticalSpeed::Never => " Crews raise the speed in steps of 10–20 rpm, \
                     watching the torque swing, or take off some WOB."
                    .to_owned(),
            };
            basic + &why
        }
        TorsionalState::Smooth => {
            let lateral_too = if m.dysfunction() == downhole_model::Dysfunction::None {
                " This is what the driller wants."
            } else {
                " The bit is fine, but the collar is not: see its state."
            };
            let smooth = format!(
                "Smooth: the bit turns at a steady {}, within ±{:.0} % of its mean.{lateral_too}",
                c.rpm(m.mean_phi_dot),
                100.0 * m.ssi
            );
            match (c.tuning, c.critical.rpm(), c.critical_stiff.rpm()) {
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
             is the step before bit stick-slip. Crews steady it with the soft-torque drive, or \
             move the rotary speed out of the band where it swings.",
            c.rpm(m.min_phi_dot),
            c.rpm(m.max_phi_dot)
        ),
    }
}

/// The instantaneous motion phase as the readout names it, and one line for what it means,
/// given the lateral state of the window: while the collar goes round the hole (a whirl)
/// there is no fall back to the low side, so a sample moving toward it is named for what it
/// is, slipping along the wall.
pub fn phase(p: MotionPhase, lateral: LateralState) -> (&'static str, &'static str) {
    let whirling = matches!(lateral, LateralState::ForwardWhirl | LateralState::BackwardWhirl);
    match p {
        MotionPhase::SlippingBack if whirling => {
            (MotionPhase::Sliding.as_str(), "slipping along the wall as it goes round")
        }
        MotionPhase::OffWall => (p.as_str(), "not touching the wall"),
        MotionPhase::Creeping => (p.as_str(), "rolling slowly up the wall without slip"),
        MotionPhase::Rolling => (p.as_str(), "rolling round the wall without slip"),
        MotionPhase::SlippingBack => (p.as_str(), "slipping back toward the low side"),
        MotionPhase::Sliding => (p.as_str(), "slipping along the wall"),
        MotionPhase::Impact => (p.as_str(), "hitting the wall"),
        MotionPhase::Resting => (p.as_str(), "lying still on the wall"),
    }
}

/// The warning shown under the operating sliders while the WOB is at least 95 % of the span's
/// Euler load ([`Derived::near_buckling`]): how close to the load it is, and what that does
/// to the span. `None` otherwise.
pub fn near_buckling(params: &Params, derived: &Derived, units: Units) -> Option<String> {
    if !derived.near_buckling {
        return None;
    }
    Some(format!(
        "Near buckling: the WOB is {:.0} % of this {} span's Euler load ({}), so the span has \
         almost no lateral stiffness left and the collar is pressed into the wall",
        100.0 * params.wob_kn * 1e3 / derived.euler_load,
        units.text(Quantity::Length, params.span),
        units.text(Quantity::Force, derived.euler_load)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sentences of `lateral` and `torsional` for metrics `m` at parameters `p`.
    fn say(m: &Metrics, p: &Params, units: Units) -> String {
        let d = Derived::new(p);
        let c = Context {
            metrics: m,
            params: p,
            derived: &d,
            static_bit_torque: 8_600.0,
            critical: CriticalSpeed::Rpm(38.0),
            critical_stiff: CriticalSpeed::Rpm(38.0),
            tuning: DriveTuning::of(p),
            units,
        };
        format!("{} {}", lateral(m.lateral_state(), &c), torsional(m.torsional_state(), &c))
    }

    fn on_the_wall() -> Metrics {
        Metrics {
            samples: 5000,
            contact_fraction: 1.0,
            roll_fraction: 0.4,
            fan_span_deg: 40.0,
            mean_phi_dot: 6.0,
            max_phi_dot: 7.0,
            min_phi_dot: 5.0,
            mean_abs_wall_torque: 450.0,
            spin_revs: 5.0,
            set_speed: 6.3,
            ..Metrics::default()
        }
    }

    /// Tumbling by the fan rule (always on the wall, sweeping over 90°) is not described as
    /// contact that comes and goes.
    #[test]
    fn tumbling_on_the_wall_is_not_called_contact_that_comes_and_goes() {
        let p = Params::default();
        let m = Metrics { fan_span_deg: 140.0, ..on_the_wall() };
        assert_eq!(m.lateral_state(), LateralState::Tumbling);
        let text = say(&m, &p, Units::Si);
        assert!(!text.contains("comes and goes") && text.contains("over 140°"), "{text}");
        let m = Metrics { contact_fraction: 0.6, ..on_the_wall() };
        assert!(say(&m, &p, Units::Si).contains("comes and goes"));
    }

    /// The unbalance's resonance is named only within ±15 % of the lateral frequency.
    #[test]
    fn the_resonance_is_named_only_near_the_lateral_frequency() {
        let base = Params { alpha_deg: 0.0, ..Params::default() };
        let lateral_rpm = Derived::new(&base).lateral_frequency() * 60.0 / core::f64::consts::TAU;
        let whirl = Metrics {
            contact_fraction: 0.0,
            orbit_mean: 0.5,
            whirl_ratio: 1.0,
            roll_fraction: 0.0,
            ..on_the_wall()
        };
        assert_eq!(whirl.lateral_state(), LateralState::ForwardWhirl);
        let near = say(&whirl, &Params { rpm: lateral_rpm * 1.05, ..base }, Units::Si);
        assert!(near.contains("this close to it"), "{near}");
        for far in [0.6, 1.3] {
            let text = say(&whirl, &Params { rpm: lateral_rpm * far, ..base }, Units::Si);
            assert!(!text.contains("close to it") && !text.contains("near it"), "{far}: {text}");
            assert!(text.contains("unbalance"), "{far}: names what drives it: {text}");
        }
    }

    /// Issue 19: off the wall the forward whirl's sentence quotes the ratio about the orbit's
    /// own centre and says the centre goes round that position, not the hole. At 13°, 100 rpm
    /// (30 s from rest, second half) the collar hangs off the wall and circles its sagged
    /// position once per turn; about the hole axis the count is about 0, and the screen once
    /// said it "circles the hole … 0.0 times per turn".
    #[test]
    fn an_off_wall_whirl_is_said_to_go_round_its_mean_position_at_its_own_ratio() {
        let p = Params { alpha_deg: 13.0, rpm: 100.0, ..Params::default() };
        let s = downhole_model::run(&p, 30.0, u64::MAX / 2, |_| {}).expect("runs");
        let m = s.metrics;
        assert_eq!(s.lateral_state, LateralState::ForwardWhirl, "{m:?}");
        assert!(m.contact_fraction < CONTACT_NONE && m.whirl_ratio > 0.9, "{m:?}");
        assert!(m.whirl_ratio_axis.abs() < 0.05, "{m:?}");
        let text = say(&m, &p, Units::Si);
        assert!(text.contains("goes round its mean position in the hole"), "{text}");
        assert!(text.contains(&format!("{:.2} times per turn", m.whirl_ratio)), "{text}");
        assert!(!text.contains("circles the hole"), "{text}");
    }

    /// The lateral vibration's sentence quotes the orbit and the ratio with the 0.3 a whirl
    /// needs; when the collar hardly turns it says the motion is left from before.
    #[test]
    fn a_lateral_vibration_is_said_not_to_go_round() {
        let p = Params { alpha_deg: 13.0, ..Params::default() };
        let m = Metrics {
            contact_fraction: 0.0,
            roll_fraction: 0.0,
            orbit_mean: 0.5,
            whirl_ratio: -0.01,
            ..on_the_wall()
        };
        assert_eq!(m.lateral_state(), LateralState::LateralVibration);
        let text = say(&m, &p, Units::Si);
        assert!(text.contains("does not go round it: -0.01 turns per turn"), "{text}");
        assert!(text.contains("at least 0.3 times") && !text.contains("hardly turns"), "{text}");
        let still = Metrics { spin_revs: 0.05, whirl_ratio: 0.0, mean_phi_dot: 0.05, ..m };
        assert_eq!(still.lateral_state(), LateralState::LateralVibration);
        let text = say(&still, &p, Units::Si);
        assert!(text.contains("hardly turns") && !text.contains("turns per turn"), "{text}");
    }

    /// "What the driller wants" is said only when there is no dysfunction at all.
    #[test]
    fn a_smooth_bit_under_a_whirling_collar_is_not_what_the_driller_wants() {
        let p = Params::default();
        let smooth_sliding = Metrics { roll_fraction: 0.0, ssi: 0.05, ..on_the_wall() };
        assert!(say(&smooth_sliding, &p, Units::Si).contains("what the driller wants"));
        let whirling =
            Metrics { whirl_ratio: -3.0, roll_fraction: 1.0, ssi: 0.05, ..on_the_wall() };
        assert_eq!(whirling.lateral_state(), LateralState::BackwardWhirl);
        let text = say(&whirling, &p, Units::Si);
        assert!(!text.contains("what the driller wants"), "{text}");
    }

    /// In field units no sentence of any state quotes an SI length, force or torque.
    #[test]
    fn field_units_sentences_quote_no_si_unit() {
        let p = Params::default();
        let cases = [
            on_the_wall(),
            Metrics { roll_fraction: 0.0, ..on_the_wall() },
            Metrics { contact_fraction: 0.5, ..on_the_wall() },
            Metrics { whirl_ratio: -3.0, roll_fraction: 1.0, ..on_the_wall() },
            Metrics { contact_fraction: 0.0, orbit_mean: 0.5, whirl_ratio: 1.0, ..on_the_wall() },
            Metrics { contact_fraction: 0.0, orbit_mean: 0.1, ..on_the_wall() },
            Metrics {
                mean_phi_dot: 0.0,
                set_speed: 6.3,
                contact_fraction: 1.0,
                ..Metrics::default()
            },
            Metrics { bit_stick_fraction: 0.3, ssi: 1.2, ..on_the_wall() },
        ];
        for m in cases {
            let text = say(&m, &p, Units::Field);
            for si in [" mm", " kN", "N·m", " m span"] {
                assert!(!text.contains(si), "{:?}: '{si}' in {text}", m.lateral_state());
            }
        }
        // And a small wall torque keeps its digits in SI.
        let text = say(&Metrics { roll_fraction: 0.0, ..on_the_wall() }, &p, Units::Si);
        assert!(text.contains("(450 N·m on average)"), "{text}");
    }

    /// While the collar whirls round the hole there is no fall back to the low side.
    #[test]
    fn slipping_back_is_not_named_while_the_collar_goes_round() {
        let (name, _) = phase(MotionPhase::SlippingBack, LateralState::ForwardWhirl);
        assert_eq!(name, "sliding");
        let (name, text) = phase(MotionPhase::SlippingBack, LateralState::StickSlip);
        assert_eq!((name, text), ("slipping back", "slipping back toward the low side"));
        assert_eq!(phase(MotionPhase::Rolling, LateralState::BackwardWhirl).0, "rolling");
    }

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
        assert!(field.contains(" klbf)") && field.contains("this 49 ft span"), "{field}");
        let q = Params { wob_kn: 0.94 * d.euler_load / 1e3, ..p };
        assert_eq!(near_buckling(&q, &Derived::new(&q), Units::Si), None, "under 95 %");
        let def = Params::default();
        assert_eq!(near_buckling(&def, &Derived::new(&def), Units::Si), None);
    }
}
