//! The crew's procedures: what a corrective action *does*, step by step, as the driller's
//! hands do it (docs/MODEL-NOTES.md, "The crew quiz"). A [`Procedure`] is a list of
//! [`Step`]s: ramps of the rotary speed and the WOB over seconds, holds, a switch of the top
//! drive's tuning, and checks of what the rig floor sees (the surface torque's swing) or of
//! the string coming to rest, which decide the steps that follow.
//!
//! A procedure runs on the lab's stop times: [`Procedure::advance`] is called when the lab
//! stands at its stop, applies what is due then and returns the next stop. A ramp is the
//! lab's own ([`Lab::ramp_params`]: the parameters move on every recorded sample, as smooth
//! as a driller's hands, with no torque kick from a step of the set point); a check looks
//! every [`CHECK_S`]. Every time is a fixed simulated
//! time, so what a procedure does does not depend on the frame rate or on when anyone clicks.
//! The same engine runs a scenario's change while the question is observed
//! ([`Procedure::change`]).

use downhole_model::{BIT_STICK_THRESHOLD, Derived, DriveTuning, Params};

use crate::lab::Lab;
use crate::units::Units;

/// A waiting check looks this often (s).
pub const CHECK_S: f64 = 1.0;

/// The surface torque "still swings" while its swing over the last
/// [`TORQUE_SWING_WINDOW_S`], (max − min) / (2 |mean|), is at least this (±25 %).
/// docs/MODEL-NOTES.md ("The crew quiz") gives the swings measured in the pool.
pub const TORQUE_SWING_LIMIT: f64 = 0.25;
/// The surface torque's swing is read over this much of the trend (s): more than one
/// torsional period of the default string (5 s).
pub const TORQUE_SWING_WINDOW_S: f64 = 6.0;

/// `raise_rpm`: each raise (rpm).
pub const RAISE_STEP_RPM: f64 = 20.0;
/// `raise_rpm`: raises come this far apart (s): ramp, then watch the torque.
pub const RAISE_EVERY_S: f64 = 10.0;
/// `raise_rpm`: at most this much above the speed at the decision (rpm).
pub const RAISE_MAX_RPM: f64 = 60.0;
/// A change of the rotary speed ramps over this long (s).
pub const RPM_RAMP_S: f64 = 4.0;

/// `reduce_wob`: the WOB comes down by this share (the playbook: 10–30 %).
pub const REDUCE_WOB_SHARE: f64 = 0.3;
/// `reduce_wob`: the WOB comes down over this long (s).
pub const WOB_DOWN_S: f64 = 5.0;
/// `reduce_wob`: the longest wait for the bit to turn steadily before building the WOB back.
pub const STEADY_WAIT_MAX_S: f64 = 30.0;
/// WOB is built back (`reduce_wob`, the restart's tag-bottom) over this long (s).
pub const WOB_BUILD_S: f64 = 20.0;

/// `reduce_rpm`: the rotary speed comes down by this share (the playbook: 15–30 %).
pub const REDUCE_RPM_SHARE: f64 = 0.25;

/// `increase_wob`: the WOB goes up by this share.
pub const INCREASE_WOB_SHARE: f64 = 0.2;
/// `increase_wob`: over this long (s).
pub const WOB_UP_S: f64 = 10.0;

/// The restart: picking up off bottom takes this long (WOB to zero, s).
pub const PICK_UP_S: f64 = 3.0;
/// The restart: the rotary is brought to a stop over this long (s).
pub const ROTARY_STOP_S: f64 = 5.0;
/// The restart: wait at least this long for the string to come to rest (s).
pub const REST_MIN_S: f64 = 10.0;
/// The restart: and at most this long (s); the string is restarted then in any case.
pub const REST_MAX_S: f64 = 60.0;
/// The string is at rest when, over the last this long (s), the bit and the top drive turn
/// slower than the bit-stick threshold and the collar's centre moves slower than
/// [`REST_LATERAL_SPEED`].
pub const AT_REST_FOR_S: f64 = 2.0;
/// The collar's centre is still below this speed (m/s).
pub const REST_LATERAL_SPEED: f64 = 1e-3;
/// The restart speed, as a share of the lateral critical speed at the WOB being built
/// back (below the resonance band of the span: docs/MODEL-NOTES.md, "The crew quiz").
pub const RESTART_SHARE_OF_CRITICAL: f64 = 0.55;
/// The restart ramps the rotary up over this long (s).
pub const RESTART_RAMP_S: f64 = 10.0;
/// The restart turns off bottom this long before tagging bottom (s).
pub const OFF_BOTTOM_TURN_S: f64 = 5.0;

/// Half a step of slack on time comparisons: the lab's clock is a sum of steps.
fn reached(now: f64, at: f64, dt: f64) -> bool {
    now + 0.5 * dt >= at
}

/// The lateral critical speed of a span loaded with `wob_kn` (rpm): the rotary speed at which
/// the unbalance spins at the span's lateral natural frequency ([`Derived::lateral_frequency`]).
pub fn lateral_critical_rpm(p: &Params, wob_kn: f64) -> f64 {
    let d = Derived::new(&Params { wob_kn, ..*p });
    d.lateral_frequency() * 60.0 / core::f64::consts::TAU
}

/// The surface torque's swing over the last `window_s` of the lab's trace: (max − min) /
/// (2 |mean|) of the top-drive torque, the rig floor's own reading (0 without samples).
pub fn torque_swing(lab: &Lab, window_s: f64) -> f64 {
    let t_end = lab.time();
    let (mut lo, mut hi, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0usize);
    for r in lab.trace().iter().rev().take_while(|r| r.s.t >= t_end - window_s) {
        let q = r.s.motor_torque;
        lo = lo.min(q);
        hi = hi.max(q);
        sum += q;
        n += 1;
    }
    if n == 0 {
        return 0.0;
    }
    let mean = (sum / n as f64).abs();
    if mean > 0.0 { (hi - lo) / (2.0 * mean) } else { 0.0 }
}

/// True when nothing has moved over the last [`AT_REST_FOR_S`] of the trace (see there).
pub fn string_at_rest(lab: &Lab) -> bool {
    let t_end = lab.time();
    let mut n = 0usize;
    for r in lab.trace().iter().rev().take_while(|r| r.s.t >= t_end - AT_REST_FOR_S) {
        let st = &r.s.state;
        let lateral = (st.vx * st.vx + st.vy * st.vy).sqrt();
        if st.phi_dot.abs() >= BIT_STICK_THRESHOLD
            || st.theta_dot.abs() >= BIT_STICK_THRESHOLD
            || lateral >= REST_LATERAL_SPEED
        {
            return false;
        }
        n += 1;
    }
    n > 0 && t_end >= AT_REST_FOR_S
}

/// What a step does.
#[derive(Clone, Debug, PartialEq)]
pub enum StepKind {
    /// Move each named parameter linearly from its value when the step starts to the target,
    /// over `over_s` (at once when 0), by the lab's ramp.
    Ramp {
        /// (public parameter name, target value).
        to: Vec<(&'static str, f64)>,
        /// Length of the ramp (s).
        over_s: f64,
    },
    /// Switch the top drive's tuning (a switch on the drive's panel: at once).
    Tune(DriveTuning),
    /// Carry on unchanged for this long (s).
    Hold(f64),
    /// Wait until the string is at rest ([`string_at_rest`]), at least [`REST_MIN_S`], at
    /// most [`REST_MAX_S`].
    UntilAtRest,
    /// `raise_rpm`'s check: while the surface torque swings ([`TORQUE_SWING_LIMIT`]) and
    /// the raises so far are under [`RAISE_MAX_RPM`], another raise follows.
    RaiseAgainIfSwinging {
        /// The rotary speed at the decision (rpm).
        base_rpm: f64,
    },
    /// `reduce_wob`'s wait: until the surface torque stops swinging (at most
    /// [`STEADY_WAIT_MAX_S`]); then the WOB is built back to `wob_kn` over
    /// [`WOB_BUILD_S`], else it stays reduced.
    BuildBackOnceSteady {
        /// The WOB to build back to (kN).
        wob_kn: f64,
    },
}

/// Where a step stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepState {
    /// Not started.
    Pending,
    /// Running now.
    Running,
    /// Done.
    Done,
}

/// One step of a procedure, with what became of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// What it does.
    pub kind: StepKind,
    /// What it does, in the driller's words, with its numbers; forces as `{100 kN}`
    /// placeholders ([`Step::text`] shows them in the display units).
    template: String,
    /// Where it stands.
    pub state: StepState,
    /// Simulated time it started (s).
    pub started_s: Option<f64>,
    /// Simulated time it ended (s).
    pub ended_s: Option<f64>,
    /// What a check found, in words (e.g. the torque swing read).
    pub note: Option<String>,
    /// Values of the ramped parameters when the step started.
    from: Vec<f64>,
}

impl Step {
    fn new(kind: StepKind, template: String) -> Self {
        Self {
            kind,
            template,
            state: StepState::Pending,
            started_s: None,
            ended_s: None,
            note: None,
            from: Vec::new(),
        }
    }

    /// What it does, in the driller's words, with its numbers in `units`.
    pub fn text(&self, units: Units) -> String {
        crate::lessons::template::quantities(&self.template, units)
    }
}

/// A ramp of the rotary speed to `rpm` over `over_s`.
fn rpm_ramp(rpm: f64, over_s: f64, text: String) -> Step {
    Step::new(StepKind::Ramp { to: vec![("rpm", rpm)], over_s }, text)
}

/// A ramp of the WOB to `wob_kn` over `over_s`.
fn wob_ramp(wob_kn: f64, over_s: f64, text: String) -> Step {
    Step::new(StepKind::Ramp { to: vec![("wob_kn", wob_kn)], over_s }, text)
}

/// The steps of one raise of `raise_rpm`, from `rpm` to `to`.
fn raise_steps(to: f64, base_rpm: f64) -> [Step; 3] {
    [
        rpm_ramp(to, RPM_RAMP_S, format!("raise the rotary to {to:.0} rpm over {RPM_RAMP_S:.0} s")),
        Step::new(
            StepKind::Hold(RAISE_EVERY_S - RPM_RAMP_S),
            format!("watch the surface torque for {:.0} s", RAISE_EVERY_S - RPM_RAMP_S),
        ),
        Step::new(
            StepKind::RaiseAgainIfSwinging { base_rpm },
            format!(
                "torque still swinging (±{:.0} % or more)? raise again, at most +{RAISE_MAX_RPM:.0} \
                 rpm in all",
                100.0 * TORQUE_SWING_LIMIT
            ),
        ),
    ]
}

/// A procedure being carried out.
#[derive(Clone, Debug, PartialEq)]
pub struct Procedure {
    steps: Vec<Step>,
    index: usize,
    finished_s: Option<f64>,
    /// The restart speed of an off-bottom restart (rpm).
    restart_rpm: Option<f64>,
}

impl Procedure {
    /// A procedure of these steps.
    pub fn of_steps(steps: Vec<Step>) -> Self {
        Self { steps, index: 0, finished_s: None, restart_rpm: None }
    }

    /// The playbook's procedure for `action`, from the parameters `p` at the decision.
    pub fn for_action(action: super::CrewAction, p: &Params) -> Self {
        use super::CrewAction as A;
        let mut restart_at = None;
        let steps = match action {
            A::KeepDrilling => {
                vec![Step::new(StepKind::Hold(0.0), "keep drilling: change nothing".to_owned())]
            }
            A::RaiseRpm => {
                let to = (p.rpm + RAISE_STEP_RPM).min(300.0);
                raise_steps(to, p.rpm).into()
            }
            A::ReduceWob => {
                let to = (p.wob_kn * (1.0 - REDUCE_WOB_SHARE)).round();
                vec![
                    wob_ramp(
                        to,
                        WOB_DOWN_S,
                        format!(
                            "reduce the WOB by {:.0} % to {{{to:.0} kN}} over {WOB_DOWN_S:.0} s",
                            100.0 * REDUCE_WOB_SHARE
                        ),
                    ),
                    Step::new(
                        StepKind::BuildBackOnceSteady { wob_kn: p.wob_kn },
                        format!(
                            "once the bit turns steadily (surface torque within ±{:.0} %, at most \
                             {STEADY_WAIT_MAX_S:.0} s), build the WOB back to {{{:.0} kN}} over \
                             {WOB_BUILD_S:.0} s",
                            100.0 * TORQUE_SWING_LIMIT,
                            p.wob_kn
                        ),
                    ),
                ]
            }
            A::SoftTorque => vec![Step::new(
                StepKind::Tune(DriveTuning::SoftTorque),
                "switch the top drive to soft torque".to_owned(),
            )],
            A::ReduceRpm => {
                let to = (p.rpm * (1.0 - REDUCE_RPM_SHARE)).round();
                vec![rpm_ramp(
                    to,
                    RPM_RAMP_S,
                    format!(
                        "reduce the rotary by {:.0} % to {to:.0} rpm over {RPM_RAMP_S:.0} s; keep \
                         the WOB",
                        100.0 * REDUCE_RPM_SHARE
                    ),
                )]
            }
            A::IncreaseWob => {
                let to = (p.wob_kn * (1.0 + INCREASE_WOB_SHARE)).round().min(400.0);
                vec![wob_ramp(
                    to,
                    WOB_UP_S,
                    format!(
                        "increase the WOB by {:.0} % to {{{to:.0} kN}} over {WOB_UP_S:.0} s",
                        100.0 * INCREASE_WOB_SHARE
                    ),
                )]
            }
            A::OffBottomRestart => {
                let critical = lateral_critical_rpm(p, p.wob_kn);
                let restart = restart_rpm(p);
                restart_at = Some(restart);
                vec![
                    wob_ramp(
                        0.0,
                        PICK_UP_S,
                        format!("pick up off bottom: WOB to 0 over {PICK_UP_S:.0} s"),
                    ),
                    rpm_ramp(
                        0.0,
                        ROTARY_STOP_S,
                        format!("stop the rotary over {ROTARY_STOP_S:.0} s"),
                    ),
                    Step::new(
                        StepKind::UntilAtRest,
                        format!(
                            "wait until the string is at rest (at least {REST_MIN_S:.0} s, at most \
                             {REST_MAX_S:.0} s)"
                        ),
                    ),
                    rpm_ramp(
                        restart,
                        RESTART_RAMP_S,
                        format!(
                            "restart off bottom at {restart:.0} rpm over {RESTART_RAMP_S:.0} s, \
                             below the lateral critical speed ({critical:.0} rpm at {{{:.0} kN}})",
                            p.wob_kn
                        ),
                    ),
                    Step::new(
                        StepKind::Hold(OFF_BOTTOM_TURN_S),
                        format!("turn off bottom for {OFF_BOTTOM_TURN_S:.0} s"),
                    ),
                    wob_ramp(
                        p.wob_kn,
                        WOB_BUILD_S,
                        format!(
                            "tag bottom and build the WOB back to {{{:.0} kN}} over {WOB_BUILD_S:.0} s",
                            p.wob_kn
                        ),
                    ),
                ]
            }
        };
        Self { restart_rpm: restart_at, ..Self::of_steps(steps) }
    }

    /// The restart speed, for an off-bottom restart (rpm).
    pub fn restart_rpm(&self) -> Option<f64> {
        self.restart_rpm
    }

    /// A scenario's change: steady drilling until `at_s`, then the named parameters ramp to
    /// their targets over `over_s`.
    pub fn change(at_s: f64, to: &[(&'static str, f64)], over_s: f64, text: String) -> Self {
        Self::of_steps(vec![
            Step::new(StepKind::Hold(at_s), "steady drilling".to_owned()),
            Step::new(StepKind::Ramp { to: to.to_vec(), over_s }, text),
        ])
    }

    /// The steps, done, running and to come.
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The step running now.
    pub fn current(&self) -> Option<&Step> {
        self.steps.get(self.index).filter(|s| s.state == StepState::Running)
    }

    /// Simulated time the bit last tagged bottom (s): the start of a WOB ramp up from zero.
    pub fn tagged_bottom_s(&self) -> Option<f64> {
        self.steps
            .iter()
            .rev()
            .filter(|s| match &s.kind {
                StepKind::Ramp { to, .. } => to
                    .iter()
                    .zip(&s.from)
                    .any(|((name, v), from)| *name == "wob_kn" && *from == 0.0 && *v > 0.0),
                _ => false,
            })
            .filter_map(|s| s.started_s)
            .next()
    }

    /// Simulated time the last step ended (s), once it has.
    pub fn finished_s(&self) -> Option<f64> {
        self.finished_s
    }

    /// At the lab's stop time (or at the start): apply what is due now and return the next
    /// time the lab must stop for this procedure, or `None` once it is finished.
    pub fn advance(&mut self, lab: &mut Lab) -> Result<Option<f64>, String> {
        let t = lab.time();
        let dt = lab.params().dt;
        loop {
            let Some(step) = self.steps.get_mut(self.index) else {
                self.finished_s.get_or_insert(t);
                return Ok(None);
            };
            if step.state == StepState::Pending {
                step.state = StepState::Running;
                step.started_s = Some(t);
                if let StepKind::Ramp { to, .. } = &step.kind {
                    step.from = to
                        .iter()
                        .map(|(name, _)| lab.params().get(name).map_err(|e| e.to_string()))
                        .collect::<Result<_, _>>()?;
                }
            }
            let start = step.started_s.unwrap_or(t);
            let elapsed = t - start;
            let mut insert: Vec<Step> = Vec::new();
            let next = match &step.kind {
                StepKind::Ramp { to, over_s } => {
                    let end = start + over_s;
                    if *over_s > 0.0 && !reached(t, end, dt) {
                        if !lab.ramping() {
                            // The step starts now: the lab moves the parameters on itself,
                            // smoothly, every recorded sample, until the step's end.
                            let mut p = *lab.params();
                            for (name, target) in to {
                                p.set(name, *target).map_err(|e| e.to_string())?;
                            }
                            lab.ramp_params(p, end - t)?;
                        }
                        Some(end)
                    } else {
                        let mut p = *lab.params();
                        for (name, target) in to {
                            p.set(name, *target).map_err(|e| e.to_string())?;
                        }
                        if p != *lab.params() {
                            lab.set_params(p)?;
                        }
                        None
                    }
                }
                StepKind::Tune(tuning) => {
                    let (kp, ki) = tuning.gains_for(lab.params(), lab.well());
                    lab.set_params(Params { kp, ki, ..*lab.params() })?;
                    None
                }
                StepKind::Hold(s) => (!reached(t, start + s, dt)).then_some(start + s),
                StepKind::UntilAtRest => {
                    let min_done = reached(t, start + REST_MIN_S, dt);
                    if min_done && string_at_rest(lab) {
                        step.note = Some(format!("at rest after {elapsed:.0} s"));
                        None
                    } else if reached(t, start + REST_MAX_S, dt) {
                        step.note =
                            Some(format!("still moving after {REST_MAX_S:.0} s: restart anyway"));
                        None
                    } else {
                        Some(t + CHECK_S)
                    }
                }
                StepKind::RaiseAgainIfSwinging { base_rpm } => {
                    let swing = torque_swing(lab, TORQUE_SWING_WINDOW_S);
                    let rpm = lab.params().rpm;
                    let room = (base_rpm + RAISE_MAX_RPM).min(300.0) - rpm;
                    let pct = 100.0 * swing;
                    if swing >= TORQUE_SWING_LIMIT && room > 0.5 {
                        let to = rpm + RAISE_STEP_RPM.min(room);
                        step.note = Some(format!("surface torque swings ±{pct:.0} %: raise again"));
                        insert.extend(raise_steps(to, *base_rpm));
                    } else if swing >= TORQUE_SWING_LIMIT {
                        step.note = Some(format!(
                            "surface torque still swings ±{pct:.0} %, but the rotary is already \
                             +{:.0} rpm: no more raises",
                            rpm - base_rpm
                        ));
                    } else {
                        step.note =
                            Some(format!("surface torque steady (±{pct:.0} %): keep {rpm:.0} rpm"));
                    }
                    None
                }
                StepKind::BuildBackOnceSteady { wob_kn } => {
                    let swing = torque_swing(lab, TORQUE_SWING_WINDOW_S);
                    let pct = 100.0 * swing;
                    // Read only once a whole swing window has passed since the WOB came down.
                    let settled_window = reached(t, start + TORQUE_SWING_WINDOW_S, dt);
                    if settled_window && swing < TORQUE_SWING_LIMIT {
                        step.note = Some(format!("surface torque steady (±{pct:.0} %)"));
                        insert.push(wob_ramp(
                            *wob_kn,
                            WOB_BUILD_S,
                            format!(
                                "build the WOB back to {{{wob_kn:.0} kN}} over {WOB_BUILD_S:.0} s"
                            ),
                        ));
                        None
                    } else if reached(t, start + STEADY_WAIT_MAX_S, dt) {
                        step.note = Some(format!(
                            "surface torque still swings ±{pct:.0} % after {STEADY_WAIT_MAX_S:.0} \
                             s: the WOB stays reduced"
                        ));
                        None
                    } else {
                        Some(t + CHECK_S)
                    }
                }
            };
            if let Some(at) = next {
                return Ok(Some(at));
            }
            step.state = StepState::Done;
            step.ended_s = Some(t);
            let at = self.index + 1;
            self.steps.splice(at..at, insert);
            self.index += 1;
        }
    }
}

/// The restart speed of the off-bottom restart from parameters `p`: a share
/// [`RESTART_SHARE_OF_CRITICAL`] of the lateral critical speed at the WOB to be built back,
/// and no faster than before, in whole 5 rpm.
pub fn restart_rpm(p: &Params) -> f64 {
    let below = RESTART_SHARE_OF_CRITICAL * lateral_critical_rpm(p, p.wob_kn);
    (below.min(p.rpm) / 5.0).floor().max(1.0) * 5.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quiz::CrewAction;

    #[test]
    fn the_restart_speed_is_below_the_lateral_critical_and_no_faster_than_before() {
        let p = Params::default(); // 60 rpm, 100 kN: lateral critical 103 rpm
        let c = lateral_critical_rpm(&p, p.wob_kn);
        assert!((c - 103.0).abs() < 1.0, "{c}");
        assert!(lateral_critical_rpm(&p, 0.0) > c, "WOB softens the span");
        assert_eq!(restart_rpm(&p), 55.0, "0.55 × 103 rpm, floored to 5 rpm");
        assert_eq!(restart_rpm(&Params { rpm: 40.0, ..p }), 40.0, "never faster than before");
        assert_eq!(restart_rpm(&Params { rpm: 250.0, ..p }), 55.0);
    }

    #[test]
    fn every_procedure_is_the_playbooks_steps_with_their_numbers() {
        let p = Params::default();
        let texts = |a: CrewAction| -> Vec<String> {
            Procedure::for_action(a, &p).steps().iter().map(|s| s.text(Units::Si)).collect()
        };
        assert_eq!(texts(CrewAction::RaiseRpm)[0], "raise the rotary to 80 rpm over 4 s");
        assert!(texts(CrewAction::ReduceWob)[0].contains("to 70 kN"));
        assert!(texts(CrewAction::ReduceRpm)[0].contains("to 45 rpm"));
        assert!(texts(CrewAction::IncreaseWob)[0].contains("to 120 kN"));
        let restart = texts(CrewAction::OffBottomRestart);
        assert_eq!(restart.len(), 6);
        assert!(restart[0].starts_with("pick up off bottom"));
        assert!(restart[3].contains("55 rpm") && restart[3].contains("103 rpm"), "{}", restart[3]);
        assert!(restart[5].starts_with("tag bottom") && restart[5].contains("100 kN"));
        // Every step quotes its forces through the display units.
        for a in CrewAction::ALL {
            for s in Procedure::for_action(a, &p).steps() {
                let t = &s.template;
                let known = crate::lessons::vars::Vars::default();
                assert!(crate::lessons::template::check(t, &known).is_ok(), "{a:?}: {t}");
            }
        }
        let field = Procedure::for_action(CrewAction::ReduceWob, &p).steps()[0].text(Units::Field);
        assert!(field.contains("to 16 klbf"), "{field}");
        for a in CrewAction::ALL {
            let pr = Procedure::for_action(a, &p);
            assert!(!pr.steps().is_empty() && pr.current().is_none() && pr.finished_s().is_none());
        }
    }

    #[test]
    fn a_fresh_lab_has_no_torque_swing_and_is_not_yet_at_rest() {
        let (lab, _) = Lab::new(Params::default());
        assert_eq!(torque_swing(&lab, TORQUE_SWING_WINDOW_S), 0.0);
        assert!(!string_at_rest(&lab), "no 2 s of record yet");
    }
}
