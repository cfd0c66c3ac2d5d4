//! Property tests over random valid parameters and initial states: the state stays finite,
//! the wall never pulls, friction never exceeds the static limit, the penalty penetration
//! stays a small part of the clearance, and the metrics stay in their ranges. The
//! error-controlled integrators (Dormand–Prince and BDF) either finish with physical rows
//! on the fixed-step time grid or report a divergence; they never panic. Invalid
//! parameters are rejected and never integrated.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    Integrator, MetricsWindow, PARAM_SPECS, ParamError, Params, RunError, Simulation, State, run,
    run_with,
};
use proptest::prelude::*;

/// Random parameters over the operating envelope the app and CLI expose, plus the friction,
/// contact and fluid parameters that shape the contact.
fn params() -> impl Strategy<Value = Params> {
    (
        (0.0..=90.0f64, 0.0..=300.0f64, 0.0..=250.0f64),
        (0.0..=1.0f64, 0.0..=1.0f64, 1e7..=1e8f64, 0.0..=0.5f64),
        (0.0..=0.006f64, 0.0..=0.5f64, 0.0..=0.3f64, 800.0..=2000.0f64),
        (0.3..=1.2f64, 0.0..=1.0f64, 0.0..=2.0f64),
    )
        .prop_map(
            |(
                (alpha, wob, rpm),
                (mu_s, mu_k_frac, k_wall, zeta_wall),
                (ecc, swirl, zeta_lat, rho_mud),
                (mu_sb, mu_cb_frac, gamma_b),
            )| {
                Params {
                    alpha_deg: alpha,
                    wob_kn: wob,
                    rpm,
                    mu_s,
                    mu_k: mu_s * mu_k_frac,
                    k_wall,
                    zeta_wall,
                    ecc,
                    fluid_swirl: swirl,
                    zeta_lat,
                    rho_mud,
                    mu_sb,
                    mu_cb: mu_sb * mu_cb_frac,
                    gamma_b,
                    ..Params::default()
                }
            },
        )
}

/// A random initial state inside the clearance, moving at most 0.2 m/s.
fn initial_state() -> impl Strategy<Value = State> {
    (
        0.0..0.9f64,
        -3.2..3.2f64,
        -0.2..0.2f64,
        -0.2..0.2f64,
        -2.0..20.0f64,
        0.0..20.0f64,
        -10.0..10.0f64,
    )
        .prop_map(|(rf, ang, vx, vy, phi_dot, theta_dot, theta)| {
            let r = rf * 0.0254;
            State {
                x: r * ang.cos(),
                y: r * ang.sin(),
                vx,
                vy,
                phi_dot,
                theta_dot,
                theta,
                ..State::default()
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn contact_forces_and_state_stay_physical(p in params(), s0 in initial_state()) {
        let mut sim = Simulation::with_state(p, s0).unwrap();
        let clearance = sim.model().derived.clearance;
        let mut window = MetricsWindow::new(1000);
        for _ in 0..1000 {
            sim.step_n(5).unwrap();
            let s = sim.sample();
            prop_assert!(s.state.is_finite(), "non-finite state {:?}", s.state);
            prop_assert!(s.normal_force >= 0.0);
            prop_assert!(s.friction_force <= p.mu_s * s.normal_force * (1.0 + 1e-12) + 1e-12,
                "friction {} > mu_s F_n = {}", s.friction_force, p.mu_s * s.normal_force);
            prop_assert!(s.wall_torque.abs() <= p.mu_s * s.normal_force * p.collar_od / 2.0 * (1.0 + 1e-12) + 1e-12);
            prop_assert!(s.penetration < 0.25 * clearance,
                "penetration {} mm of a {} mm clearance", s.penetration * 1e3, clearance * 1e3);
            window.push(&s);
        }
        let m = window.metrics();
        for f in [m.contact_fraction, m.roll_fraction, m.bit_stick_fraction] {
            prop_assert!((0.0..=1.0).contains(&f), "{m:?}");
        }
        prop_assert!((0.0..=360.0).contains(&m.fan_span_deg), "{m:?}");
        prop_assert!(m.fan_center_deg > -180.0 && m.fan_center_deg <= 180.0, "{m:?}");
        prop_assert!(m.ssi >= 0.0 && m.whirl_revs.is_finite(), "{m:?}");
        prop_assert!(m.min_phi_dot <= m.mean_phi_dot && m.mean_phi_dot <= m.max_phi_dot);
    }

    #[test]
    fn steady_contact_penetration_is_a_few_percent_of_the_clearance(
        alpha in 0.0..=90.0f64, wob in 0.0..=300.0f64, rpm in 0.0..=250.0f64,
    ) {
        // Over the whole operating envelope with the default wall, after the start-up drop
        // (the first 2 s): the penalty wall behaves like a rigid one.
        let p = Params { alpha_deg: alpha, wob_kn: wob, rpm, ..Params::default() };
        let clearance = Simulation::new(p).unwrap().model().derived.clearance;
        let mut worst: f64 = 0.0;
        let mut sim = Simulation::new(p).unwrap();
        sim.step_n(20_000).unwrap();
        for _ in 0..2_000 {
            sim.step_n(10).unwrap();
            worst = worst.max(sim.sample().penetration);
        }
        prop_assert!(worst < 0.08 * clearance, "penetration {} mm", worst * 1e3);
    }

    #[test]
    fn error_controlled_runs_stay_physical_on_the_time_grid(
        p in params(),
        bdf in any::<bool>(),
        rtol_exp in 3.0..=9.0f64,
    ) {
        let rtol = 10f64.powf(-rtol_exp);
        let integrator = match bdf {
            #[cfg(feature = "bdf")]
            true => Integrator::Bdf { rtol },
            _ => Integrator::Adaptive { rtol },
        };
        let clearance = Simulation::new(p).unwrap().model().derived.clearance;
        let every = 50;
        let mut rows = Vec::new();
        match run_with(&p, 1.0, every, integrator, |s| rows.push(*s)) {
            Ok(summary) => {
                prop_assert_eq!(rows.len(), 201);
                prop_assert!(summary.rhs_evaluations > 0);
                for (k, s) in rows.iter().enumerate() {
                    let t = (k as u64 * every) as f64 * p.dt;
                    prop_assert_eq!(s.t, t, "row {} off the grid", k);
                    prop_assert!(s.state.is_finite(), "row {}: {:?}", k, s.state);
                    prop_assert!(s.normal_force >= 0.0);
                    prop_assert!(s.penetration < 0.25 * clearance,
                        "{:?}: penetration {} mm", integrator, s.penetration * 1e3);
                }
            }
            // A divergence is reported with the time and a reason, after good rows only.
            Err(RunError::Diverged { t, reason }) => {
                prop_assert!(t > 0.0 && t <= 1.0 && !reason.is_empty());
                prop_assert!(rows.iter().all(|s| s.state.is_finite()));
            }
            Err(e) => prop_assert!(false, "{:?}: {}", integrator, e),
        }
    }

    #[test]
    fn invalid_parameters_are_rejected_and_never_integrated(
        idx in 0..PARAM_SPECS.len(),
        kind in 0..4u8,
        offset in 1e-6..1e3f64,
    ) {
        let spec = &PARAM_SPECS[idx];
        let bad = match kind {
            0 => spec.min - offset * spec.min.abs().max(1.0),
            1 => spec.max + offset * spec.max.abs().max(1.0),
            2 => f64::NAN,
            _ => if offset > 500.0 { f64::INFINITY } else { f64::NEG_INFINITY },
        };
        let mut p = Params::default();
        let e = p.set(spec.name, bad).unwrap_err();
        let is_out_of_range = matches!(e, ParamError::OutOfRange { name, .. } if name == spec.name);
        prop_assert!(is_out_of_range);
        let text = e.to_string();
        prop_assert!(text.contains(spec.name), "{}", text);
        prop_assert_eq!(p, Params::default());
        // Forced in directly, validation still stops it before any integration.
        let mut direct = Params::default();
        spec.write_unchecked(&mut direct, bad);
        let mut rows = 0;
        prop_assert!(Simulation::new(direct).is_err());
        prop_assert!(run(&direct, 1.0, 10, |_| rows += 1).is_err());
        prop_assert_eq!(rows, 0);
    }
}
