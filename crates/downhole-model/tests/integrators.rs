//! The integrator choice (`Integrator`, `AnyStepper`, `adaptive_atol`, `StepError`): names,
//! tolerances and their range, the per-component absolute tolerances, and that the enum of
//! steppers is exactly the stepper it wraps.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    ADAPTIVE_MAX_STEP_S, AnyStepper, BDF_MAX_STEP_S, Bdf, Dopri5, ErrorControl, Integrator, Model,
    Params, Rk4, State, StepError, Stepper, adaptive_atol,
};

#[test]
fn integrators_have_names_and_tolerances_in_range() {
    assert_eq!(Integrator::Rk4.name(), "rk4");
    assert_eq!(Integrator::Adaptive { rtol: 1e-6 }.name(), "adaptive");
    assert_eq!(Integrator::Bdf { rtol: 1e-6 }.name(), "bdf");
    assert_eq!(Integrator::Rk4.rtol(), None);
    assert_eq!(Integrator::Adaptive { rtol: 3e-7 }.rtol(), Some(3e-7));
    assert_eq!(Integrator::Bdf { rtol: 2e-4 }.rtol(), Some(2e-4));
    assert_eq!(Integrator::Rk4.check(), Ok(()));
    // 1e-10 to 1e-2, both ends included; NaN and infinities are not tolerances.
    for rtol in [1e-10, 1e-6, 1e-2] {
        assert_eq!(Integrator::Adaptive { rtol }.check(), Ok(()), "{rtol}");
        assert_eq!(Integrator::Bdf { rtol }.check(), Ok(()), "{rtol}");
    }
    for rtol in [0.99e-10, 1.01e-2, 0.0, -1e-6, f64::NAN, f64::INFINITY] {
        let e = Integrator::Adaptive { rtol }.check().unwrap_err();
        assert!(e.contains("1e-10") && e.contains("1e-2"), "{e}");
        assert!(Integrator::Bdf { rtol }.check().is_err(), "{rtol}");
    }
}

#[test]
fn absolute_tolerances_scale_with_each_component() {
    // rtol times (δ, δ, 1 rad, 1 rad, 0.1 m/s, 0.1 m/s, 1 rad/s, 1 rad/s, 1 rad).
    let a = adaptive_atol(1e-6, 0.0254);
    let want = [0.0254e-6, 0.0254e-6, 1e-6, 1e-6, 1e-7, 1e-7, 1e-6, 1e-6, 1e-6];
    for (got, want) in a.iter().zip(want) {
        assert!((got - want).abs() < 1e-12 * want, "{a:?}");
    }
}

#[test]
fn step_errors_say_what_went_wrong() {
    let under = StepError::ErrorControlUnderflow.reason();
    assert!(under.contains("adaptive") && under.contains("tolerance"), "{under}");
    let newton = StepError::NewtonUnderflow.reason();
    assert!(newton.contains("BDF") && newton.contains("Newton"), "{newton}");
    let nan = StepError::NonFinite.reason();
    assert!(nan.contains("non-finite"), "{nan}");
    for e in [StepError::ErrorControlUnderflow, StepError::NewtonUnderflow, StepError::NonFinite] {
        assert_eq!(e.to_string(), e.reason());
    }
}

/// Ten steps of the enum and of the stepper it wraps give the same bits, times, dense output
/// and counters.
#[test]
fn the_stepper_enum_is_the_stepper_it_wraps() {
    let p = Params { alpha_deg: 60.0, ..Params::default() };
    let model = Model::new(&p);
    let f = |s: &State| model.rhs(s);
    let y0 = State { y: -0.02, vx: 0.05, phi_dot: 3.0, theta_dot: 6.0, ..State::default() };
    let control = |rtol: f64, h_max: f64| ErrorControl {
        rtol,
        atol: adaptive_atol(rtol, model.derived.clearance),
        h_max,
    };
    let check =
        |any: &mut AnyStepper,
         direct: &mut dyn FnMut() -> (f64, State, State, downhole_model::StepStats)| {
            for _ in 0..10 {
                any.step(&f).unwrap();
                let (t, s, mid, stats) = direct();
                assert_eq!((any.time(), any.state(), any.stats()), (t, s, stats));
                assert_eq!(any.state_at(t - 0.3 * p.dt.min(t)), mid);
            }
        };
    let mut rk = Rk4::new(0.5, y0, p.dt);
    let mut any = AnyStepper::start(Integrator::Rk4, &model, 0.5, y0);
    check(&mut any, &mut || {
        rk.step(&f).unwrap();
        let t = rk.time();
        (t, rk.state(), rk.state_at(t - 0.3 * p.dt.min(t)), rk.stats())
    });
    let mut dp = Dopri5::new(&f, 0.5, y0, &control(1e-7, ADAPTIVE_MAX_STEP_S));
    let mut any = AnyStepper::start(Integrator::Adaptive { rtol: 1e-7 }, &model, 0.5, y0);
    check(&mut any, &mut || {
        dp.step(&f).unwrap();
        let t = dp.time();
        (t, dp.state(), dp.state_at(t - 0.3 * p.dt.min(t)), dp.stats())
    });
    let mut bdf = Bdf::new(&f, 0.5, y0, &control(1e-7, BDF_MAX_STEP_S));
    let mut any = AnyStepper::start(Integrator::Bdf { rtol: 1e-7 }, &model, 0.5, y0);
    check(&mut any, &mut || {
        bdf.step(&f).unwrap();
        let t = bdf.time();
        (t, bdf.state(), bdf.state_at(t - 0.3 * p.dt.min(t)), bdf.stats())
    });
    assert!(any.time() > 0.5 && any.state() != y0);
}

/// `rhs_evaluations` counts every call of the right-hand side, whatever the stepper does
/// with it: RK4's four stages, Dormand–Prince's six per attempt plus the first, and BDF's
/// start (f0, the step probe, the Jacobian), Newton iterations, re-evaluated Jacobians (one
/// evaluation at the prediction and one per column) and rejected attempts. Checked through
/// 1.5 s of the default case (the drop onto the wall and the first stick), where BDF
/// re-evaluates its Jacobian and rejects steps.
#[test]
fn every_right_hand_side_evaluation_is_counted() {
    use std::cell::Cell;
    let p = Params::default();
    let model = Model::new(&p);
    let calls = Cell::new(0u64);
    let f = |s: &State| {
        calls.set(calls.get() + 1);
        model.rhs(s)
    };
    let y0 = State::default();
    let control = |rtol: f64, h_max: f64| ErrorControl {
        rtol,
        atol: adaptive_atol(rtol, model.derived.clearance),
        h_max,
    };
    let mut rk = Rk4::new(0.0, y0, p.dt);
    while rk.time() < 0.2 {
        rk.step(&f).unwrap();
    }
    assert_eq!(rk.stats().rhs_evaluations, calls.get());
    calls.set(0);
    let mut dp = Dopri5::new(&f, 0.0, y0, &control(1e-6, ADAPTIVE_MAX_STEP_S));
    while dp.time() < 1.5 {
        dp.step(&f).unwrap();
    }
    assert_eq!(dp.stats().rhs_evaluations, calls.get(), "{:?}", dp.stats());
    calls.set(0);
    let mut bdf = Bdf::new(&f, 0.0, y0, &control(1e-6, BDF_MAX_STEP_S));
    while bdf.time() < 1.5 {
        bdf.step(&f).unwrap();
    }
    let s = bdf.stats();
    assert_eq!(s.rhs_evaluations, calls.get(), "{s:?}");
    assert!(s.jacobians > 1 && s.rejected > 0 && s.factorizations > s.jacobians, "{s:?}");
}
