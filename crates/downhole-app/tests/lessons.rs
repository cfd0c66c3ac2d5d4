//! Every lesson can be completed the way a learner would, by moving the controls, and the
//! wrong way does not complete it: the live checks read the simulation, so a goal is met
//! only when the physics meets it. The invariant: for each lesson, a scripted right path
//! meets the goal within a stated simulated time and a scripted wrong path does not.

use downhole_app::lab::Lab;
use downhole_app::lessons::{LessonRun, find, start_lab, vars::Vars};
use downhole_model::{DriveTuning, Params, Start};

/// What the learner does at a step: a change to the lab.
type Move = fn(&mut Lab);

/// Take `id`: answer the prediction, then for each step do its move and run until the step
/// is met (at most `budget_s` simulated seconds each, in 50 ms frames). Returns the run and
/// the simulated time used.
fn take(id: &str, moves: &[Move], budget_s: f64) -> (LessonRun, f64) {
    let lesson = find(id).unwrap_or_else(|| panic!("no lesson {id}"));
    let (mut lab, _) = Lab::new(Params::default());
    start_lab(&mut lab, lesson).expect("starts");
    let mut run = LessonRun::new(lesson);
    run.answer(0).expect("any answer");
    let t0 = lab.time();
    for (k, m) in moves.iter().enumerate() {
        m(&mut lab);
        let until = lab.time() + budget_s;
        while run.step() == k && !run.waiting() && lab.time() < until {
            lab.advance_steps((0.05 / lab.params().dt).round() as u64);
            run.update(&Vars::of_lab(&lab, downhole_app::units::Units::Si));
        }
        if run.waiting() {
            run.next();
        }
        if run.step() == k {
            break; // not met within the budget
        }
    }
    (run, lab.time() - t0)
}

fn nothing(_: &mut Lab) {}

fn set(lab: &mut Lab, name: &str, v: f64) {
    lab.set_param(name, v).unwrap_or_else(|e| panic!("{e}"));
}

/// Set the well's depth, the rest of the well kept.
fn deeper_only(lab: &mut Lab, depth_m: f64) {
    let mut w = lab.string().shown_well();
    w.set("depth_m", depth_m).unwrap_or_else(|e| panic!("{e}"));
    lab.set_well(w).unwrap_or_else(|e| panic!("{e}"));
}

/// Set the depth and start again from rest, as the lesson says.
fn deeper(lab: &mut Lab, depth_m: f64) {
    deeper_only(lab, depth_m);
    let _ = lab.reset();
}

#[test]
fn every_lesson_is_completed_the_right_way_and_not_the_wrong_way() {
    let cases: [(&str, &[Move], &[Move]); 8] = [
        (
            "low_side",
            &[|l| set(l, "alpha_deg", 60.0), |l| set(l, "alpha_deg", 10.0)],
            &[nothing, |l| set(l, "alpha_deg", 60.0)],
        ),
        (
            "bit_stick_slip",
            &[nothing, |l| set(l, "rpm", 130.0)],
            &[nothing, |l| set(l, "wob_kn", 60.0)],
        ),
        (
            "hysteresis",
            &[nothing, |l| l.set_start(Start::SteadyDrilling).expect("steady")],
            &[nothing, nothing],
        ),
        (
            "depth",
            &[nothing, |l| set(l, "rpm", 90.0), |l| deeper(l, 6000.0), |l| set(l, "rpm", 120.0)],
            // Deeper but not started again from rest: the bit keeps drilling smoothly.
            &[nothing, |l| set(l, "rpm", 90.0), |l| deeper_only(l, 6000.0), nothing],
        ),
        ("creep_fan", &[nothing, |l| set(l, "ecc", 0.0)], &[nothing, |l| set(l, "ecc", 0.004)]),
        ("tumbling", &[|l| set(l, "alpha_deg", 30.0)], &[|l| set(l, "alpha_deg", 60.0)]),
        ("whirl", &[|l| set(l, "rpm", 260.0)], &[|l| set(l, "rpm", 180.0)]),
        (
            "soft_torque",
            &[
                nothing,
                |l| {
                    let (kp, ki) = DriveTuning::SoftTorque.gains(l.params());
                    set(l, "kp", kp);
                    set(l, "ki", ki);
                },
                nothing,
            ],
            &[nothing, |l| set(l, "rpm", 50.0)],
        ),
    ];
    for (id, right, wrong) in cases {
        let (run, used) = take(id, right, 60.0);
        println!("{id}: met in {used:.1} s; {}", run.explained().join(" | "));
        assert!(run.goal_met(), "{id}: the right way did not meet the goal (step {})", run.step());
        assert_eq!(run.explained().len(), run.lesson().steps.len());
        assert!(!run.explained().iter().any(|e| e.contains('{')), "{id}: unfilled text");
        let (run, _) = take(id, wrong, 60.0);
        assert!(!run.goal_met(), "{id}: the wrong way met the goal");
    }
}
