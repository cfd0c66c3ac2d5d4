//! Live parameter changes: inclination, WOB, rotary speed (and any other parameter) change
//! between steps without a reset; the state carries on and the new value takes effect.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{ParamError, Simulation};

#[test]
fn changing_rpm_keeps_the_state_and_moves_the_top_drive_to_the_new_speed() {
    let mut sim = Simulation::new(common::params(&[("alpha_deg", 0.0), ("wob_kn", 20.0)])).unwrap();
    sim.step_n(100_000).unwrap();
    let before = *sim.state();
    let t_before = sim.time();
    sim.set_param("rpm", 120.0).unwrap();
    assert_eq!(*sim.state(), before, "state carries on");
    assert_eq!(sim.time(), t_before, "clock carries on");
    sim.step_n(200_000).unwrap();
    let target = 120.0 * std::f64::consts::TAU / 60.0;
    assert!((sim.state().theta_dot - target).abs() < 0.05 * target, "{:?}", sim.state());
}

#[test]
fn changing_inclination_moves_the_collar_to_the_wall() {
    let mut sim = Simulation::new(common::params(&[("alpha_deg", 0.0)])).unwrap();
    sim.step_n(20_000).unwrap();
    assert_eq!(sim.sample().normal_force, 0.0);
    sim.set_param("alpha_deg", 90.0).unwrap();
    sim.set_param("wob_kn", 150.0).unwrap();
    sim.step_n(20_000).unwrap();
    assert!(sim.sample().normal_force > 0.0);
    assert_eq!(sim.params().wob_kn, 150.0);
}

#[test]
fn a_rejected_change_leaves_everything_as_it_was() {
    let mut sim = Simulation::new(common::params(&[])).unwrap();
    sim.step_n(1000).unwrap();
    let (p, s) = (*sim.params(), *sim.state());
    assert!(matches!(sim.set_param("rpm", -5.0), Err(ParamError::OutOfRange { name: "rpm", .. })));
    assert!(sim.set_param("collar_od", 0.3).is_err());
    assert_eq!((*sim.params(), *sim.state()), (p, s));
}

#[test]
fn changing_dt_keeps_the_clock_continuous() {
    let mut sim = Simulation::new(common::params(&[])).unwrap();
    sim.step_n(1000).unwrap();
    sim.set_param("dt", 5e-5).unwrap();
    sim.step_n(1000).unwrap();
    assert!((sim.time() - 0.15).abs() < 1e-12, "t = {}", sim.time());
}
