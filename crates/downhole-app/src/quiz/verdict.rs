//! The verdict of an answered question, in sentences a trainee and a driller can check
//! against the run: what the classifier named at the decision and why, whether the action
//! is the playbook's, what the procedure did, and what the run showed at the verdict.
//!
//! The verdict never says that the playbook is wrong. Where the run does not show a
//! playbook response working, it says what the run shows, with its numbers, and where that
//! is one of the limits PLAYBOOK.md lists ("What this model cannot show"), it names that
//! limit in plain words ([`model_limit`]).

use crate::units::{Quantity, Units};
use downhole_model::{CriticalSpeed, Dysfunction};

use crate::quiz::playbook::{CrewAction, playbook};
use crate::quiz::procedure::{StepKind, StepState};
use crate::quiz::run::{Answer, Reading};

/// The numbers behind a reading, in a clause.
pub fn evidence(r: &Reading) -> String {
    let m = &r.metrics;
    let states =
        format!("collar: {}, bit: {}", m.lateral_state().as_str(), m.torsional_state().as_str());
    let numbers = match r.dysfunction {
        Dysfunction::StickSlip => format!(
            "the bit stood still {:.0} % of the last 5 s, stick-slip index {:.2}",
            100.0 * m.bit_stick_fraction,
            m.ssi
        ),
        Dysfunction::TorsionalOscillation => {
            format!("bit speed swinging by ±{:.0} % without stopping", 100.0 * m.ssi)
        }
        Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl => format!(
            "the collar's centre goes round the hole {:+.2} times per turn of the collar, orbit \
             {:.0} % of the clearance, touching the wall {:.0} % of the time",
            m.whirl_ratio,
            100.0 * m.orbit_mean,
            100.0 * m.contact_fraction
        ),
        Dysfunction::LateralVibration => format!(
            "the collar swings {:.0} % of the clearance off the wall without going round \
             ({:+.2} turns per turn of the collar)",
            100.0 * m.orbit_mean,
            m.whirl_ratio
        ),
        Dysfunction::Tumbling => format!(
            "the collar touches the wall {:.0} % of the time, its centre moving {:.0} % of the \
             clearance",
            100.0 * m.contact_fraction,
            100.0 * m.orbit_mean
        ),
        Dysfunction::None => format!(
            "bit speed steady within ±{:.0} %, the centre moving {:.0} % of the clearance",
            (100.0 * m.ssi).max(1.0),
            100.0 * m.orbit_mean
        ),
    };
    format!("{states}; {numbers}")
}

/// The trainee's action against the playbook's responses to `d`, in a sentence.
fn chose_text(a: &Answer, d: Dysfunction) -> String {
    let book = playbook(d);
    let first = book[0].label();
    let only = book.len() == 1;
    let others: Vec<&str> =
        book.iter().skip(1).filter(|b| **b != a.action).map(|b| b.label()).collect();
    let then =
        if others.is_empty() { String::new() } else { format!("; then: {}", others.join("; ")) };
    let label = a.action.label();
    if a.first_response() {
        let which = if only { "response" } else { "first response" };
        format!("You chose: {label}: the playbook's {which} to {d}{then}.")
    } else if a.playbook_action() {
        format!(
            "You chose: {label}: one of the playbook's responses to {d}, not its first, which \
             is: {first}."
        )
    } else {
        let which = if only { "response" } else { "first response" };
        format!("You chose: {label}: not in the playbook for {d}, whose {which} is: {first}.")
    }
}

/// What the procedure did, in a sentence: each step that changed something, with its time.
fn procedure_text(a: &Answer, units: Units) -> String {
    let done: Vec<String> = a
        .procedure
        .steps()
        .iter()
        .filter(|s| s.state == StepState::Done && !matches!(s.kind, StepKind::Hold(_)))
        .map(|s| {
            let at = s.ended_s.or(s.started_s).unwrap_or(0.0);
            match &s.note {
                // A check or a wait: what it found.
                Some(n) => format!("{at:.0} s: {n}"),
                None => format!("{:.0} s: {}", s.started_s.unwrap_or(at), s.text(units)),
            }
        })
        .collect();
    if done.is_empty() {
        "Nothing was changed.".to_owned()
    } else {
        format!("What was done: {}.", done.join("; "))
    }
}

/// The limit of the model PLAYBOOK.md lists that bears on `action` against `d`, in plain
/// words, when the run did not show it working.
pub fn model_limit(action: CrewAction, d: Dysfunction) -> Option<&'static str> {
    let lateral =
        matches!(d, Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl | Dysfunction::Tumbling);
    match action {
        CrewAction::IncreaseWob if lateral => Some(
            "This model cannot show it: it has one BHA span between two stabilisers and no \
             lateral hold at the bit, so more WOB acts on the collar only by softening the \
             span; it does not damp the lateral motion the way bit engagement does in a well.",
        ),
        CrewAction::SoftTorque
            if matches!(d, Dysfunction::StickSlip | Dysfunction::TorsionalOscillation) =>
        {
            Some(
                "A limit of this model bears on it: its drill pipe is one torsional spring, so \
                 the torsional waves along the string that a soft-torque system absorbs are \
                 outside it, and its soft-torque tuning is only their lumped equivalent.",
            )
        }
        _ => None,
    }
}

/// A critical speed next to a set speed: one decimal when they would round alike.
fn rpm_pair(rpm: f64, c: f64) -> String {
    if (rpm - c).abs() < 1.0 { format!("{c:.1} rpm") } else { format!("{c:.0} rpm") }
}

/// Why the run looks as it does at the verdict, from what the model knows: a sentence, or
/// none when there is nothing more to say than the numbers.
fn why(o: &Reading, units: Units) -> Option<String> {
    let p = &o.params;
    let wob = units.text(Quantity::Force, p.wob_kn * 1e3);
    let lateral_critical = o.lateral_critical_rpm;
    match o.dysfunction {
        Dysfunction::StickSlip => Some(match o.critical {
            CriticalSpeed::Rpm(c) if p.rpm < c => format!(
                "At {:.0} rpm and {} the rotary runs below the critical speed of these \
                 parameters ({}), where even steady drilling is unstable, so the bit keeps \
                 sticking.",
                p.rpm,
                wob,
                rpm_pair(p.rpm, c)
            ),
            CriticalSpeed::Rpm(c) => format!(
                "{:.0} rpm is above the critical speed of these parameters ({}), where steady \
                 drilling, once reached, is stable; but stick-slip that is running keeps going \
                 well above it (the hysteresis of the lesson of that name), and here it had not \
                 stopped.",
                p.rpm,
                rpm_pair(p.rpm, c)
            ),
            CriticalSpeed::AboveRange => "Steady drilling is unstable at every speed the top \
                                          drive has at these parameters."
                .to_owned(),
            CriticalSpeed::Never => "Steady drilling is stable at these parameters, but the \
                                     stick-slip that was running had not died out."
                .to_owned(),
        }),
        Dysfunction::Tumbling => {
            let lift_off = downhole_model::Derived::new(p).lift_off_inclination_deg();
            Some(format!(
                "At {:.0}° the well is within a few degrees of the inclination at which the \
                 span's sag equals the clearance ({lift_off:.0}° at {}), so the collar \
                 hangs just off the low side and its unbalance, turning at {:.0} rpm (the \
                 span's lateral critical speed is {lateral_critical:.0} rpm), throws it against \
                 the wall now and then.",
                p.alpha_deg, wob, p.rpm
            ))
        }
        Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl => {
            let near = (p.rpm - lateral_critical).abs() / lateral_critical;
            Some(if near < 0.2 {
                format!(
                    "At {:.0} rpm the collar turns within 20 % of the span's lateral critical \
                     speed ({lateral_critical:.0} rpm at {}), where its unbalance drives \
                     it hardest.",
                    p.rpm, wob
                )
            } else if p.rpm > lateral_critical {
                format!(
                    "At {:.0} rpm the collar turns above the span's lateral critical speed \
                     ({lateral_critical:.0} rpm at {}), and the whirl, once on the wall, \
                     keeps going there.",
                    p.rpm, wob
                )
            } else {
                format!(
                    "The span's lateral critical speed is {lateral_critical:.0} rpm at {}; \
                     at {:.0} rpm the collar still whirls.",
                    wob, p.rpm
                )
            })
        }
        Dysfunction::TorsionalOscillation => Some(match o.critical {
            CriticalSpeed::Rpm(c) if p.rpm < c => format!(
                "At {:.0} rpm the rotary runs just below the critical speed of these parameters \
                 ({}): steady drilling is unstable there, and the bit's speed swings without \
                 stopping.",
                p.rpm,
                rpm_pair(p.rpm, c)
            ),
            _ => {
                "The bit no longer stops, but its speed still swings by more than ±20 %.".to_owned()
            }
        }),
        Dysfunction::LateralVibration => Some(format!(
            "At {:.0} rpm the collar still swings across the hole; the span's lateral critical \
             speed is {lateral_critical:.0} rpm.",
            p.rpm
        )),
        Dysfunction::None => None,
    }
}

/// Below this share of the window on the wall, a tumbling collar only grazes it: impacts too
/// light for the vibration MWD's MEDIUM level.
const GRAZING_CONTACT: f64 = 0.1;

/// For a tumbling collar that only grazes the wall: why the rig floor hardly saw it.
fn light_tumbling(f: &Reading) -> Option<String> {
    let contact = f.metrics.contact_fraction;
    (f.dysfunction == Dysfunction::Tumbling && contact < GRAZING_CONTACT).then(|| {
        format!(
            "The collar touched the wall only {:.0} % of the time: impacts this light can read \
             LOW on the vibration MWD (under {} g RMS) and leave the surface torque smooth, so \
             on the rig floor the clue is the hole's angle, near the inclination at which the \
             span lifts off the low side.",
            100.0 * contact,
            downhole_model::LATERAL_MEDIUM_G
        )
    })
}

/// The verdict of answer `a` in sentences (the outcome must be in).
pub fn explain(a: &Answer, units: Units) -> Vec<String> {
    let f = &a.found;
    let d = f.dysfunction;
    let mut out = vec![format!(
        "At {:.0} s the classifier named {} ({}). You named {}: {}.",
        f.t,
        d.as_str(),
        evidence(f),
        a.named.as_str(),
        if a.named_right() { "right" } else { "not what the run shows" }
    )];
    if let Some(light) = light_tumbling(f) {
        out.push(light);
    }
    out.push(chose_text(a, d));
    out.push(procedure_text(a, units));
    let Some(o) = &a.outcome else { return out };
    let end = a.procedure.finished_s().unwrap_or(f.t);
    let cured = o.dysfunction == Dysfunction::None;
    let result = match (d == Dysfunction::None, cured) {
        (true, true) => "drilling stayed free of dysfunction".to_owned(),
        (true, false) => format!("the change brought on {}", o.dysfunction.as_str()),
        (false, true) => format!("the {} is gone", d.as_str()),
        (false, false) if o.dysfunction == d => format!("the {} goes on", d.as_str()),
        (false, false) => format!("the {} gave way to {}", d.as_str(), o.dysfunction.as_str()),
    };
    out.push(format!(
        "At {:.0} s, {:.0} s after the last step, the classifier finds {} ({}): {result}.",
        o.t,
        o.t - end,
        o.dysfunction.as_str(),
        evidence(o),
    ));
    if !cured && let Some(w) = why(o, units) {
        out.push(w);
    }
    if a.playbook_action() && !cured && d != Dysfunction::None {
        if let Some(limit) = model_limit(a.action, d) {
            out.push(limit.to_owned());
        }
        if !a.first_response() {
            out.push(format!(
                "The playbook puts this after its first response; try that first: {}.",
                playbook(d)[0].label()
            ));
        }
    }
    if !a.playbook_action() && d != Dysfunction::None && cured {
        out.push(format!(
            "It is not what the playbook teaches for {}, though in this run the {} was gone by \
             the verdict.",
            d.as_str(),
            d.as_str()
        ));
    }
    if d == Dysfunction::None && a.action != CrewAction::KeepDrilling {
        out.push(
            "With no dysfunction the playbook changes nothing: an unnecessary change costs time \
             and can start a dysfunction."
                .to_owned(),
        );
    }
    let lateral =
        matches!(d, Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl | Dysfunction::Tumbling);
    if a.action == CrewAction::OffBottomRestart && cured && lateral {
        let restart = a.procedure.restart_rpm().unwrap_or(o.params.rpm);
        let how = if d == Dysfunction::Tumbling {
            "the speed at which it tumbled".to_owned()
        } else {
            format!("the speed at which the {} started", d.as_str())
        };
        out.push(format!(
            "Drill on at {restart:.0} rpm; raise the rpm again only in steps, watching the \
             downhole vibration: stay below {:.0} rpm, {how}, and well clear of the span's \
             lateral critical speed, {:.0} rpm here, near which the unbalance throws the collar \
             round the hole again.",
            f.params.rpm, o.lateral_critical_rpm
        ));
    }
    if let Some(tag) = a.procedure.tagged_bottom_s() {
        out.push(format!(
            "The bit tagged bottom at {tag:.0} s; the first minute after that is a start-up, so \
             the verdict waited until {:.0} s.",
            o.t
        ));
    }
    out
}
