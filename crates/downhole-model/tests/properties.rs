//! Property tests over random valid parameters and initial states: the state stays finite,
//! the wall never pulls, friction never exceeds the static limit, the penalty penetration
//! stays within what a wall of stiffness k_wall allows the collar's motion (a small part of
//! the clearance on the operating envelope), and the metrics stay in their ranges. The
//! error-controlled integrators (Dormand–Prince and BDF) either finish with physical rows
//! on the fixed-step time grid or report a divergence; they never panic. Invalid
//! parameters are rejected and never integrated.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    Integrator, MetricsWindow, PARAM_SPECS, ParamError, Params, RunError, Simulation, State, run,
    run_with,
};
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, TestCaseError};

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

/// How deep a penalty wall of stiffness `k_wall` can let the collar in, given the motion seen
/// so far (docs/MODEL-NOTES.md, "Decisions", row "Penetration": a penalty wall is only as
/// rigid as k_wall).
///
/// In the radial direction the collar is a mass `M_l` on the wall's spring `k_wall`, pushed
/// outward by at most `L = M_l v²/δ` (the centripetal load of a centre moving at `v` on a
/// circle of radius at least δ: the whirl MODEL.md section 3 warns about) `+ W_s sin α`
/// (gravity) `+ m e φ̇²` (the unbalance). Everything else in the radial direction (k_eff,
/// contact damping, fluid drag) pulls back or dissipates, and friction and the swirl force
/// are tangential. A spring compressed by a load of at most `L`, entering at radial speed at
/// most `v`, stops within `d = L/k + sqrt((L/k)² + M_l v²/k)` (from ½ k d² ≤ L d + ½ M_l v²).
/// `v` and `φ̇` are the largest seen so far; the bound is taken 25 % wider for what happens
/// between two samples (every 5 steps) and for the unbalance's inertial coupling `m e φ̈`.
///
/// On the operating envelope (default wall, |v| ≲ 0.2 m/s) this is about a tenth of the
/// clearance, tighter than the 0.25 δ this test asserted before; it is looser only where the
/// motion is violent for the wall, e.g. a collar spun at 19 rad/s against a soft (1e7 N/m)
/// undamped wall, which whirls backward and presses 6.4 mm deep (the pinned counterexample
/// below).
struct WallDepthBound {
    lateral_mass: f64,
    clearance: f64,
    k_wall: f64,
    gravity_load: f64,
    me: f64,
    speed: f64,
    spin: f64,
}

impl WallDepthBound {
    fn new(model: &downhole_model::Model) -> Self {
        let d = &model.derived;
        Self {
            lateral_mass: d.lateral_mass,
            clearance: d.clearance,
            k_wall: model.params.k_wall,
            gravity_load: d.gravity_load,
            me: d.me,
            speed: 0.0,
            spin: 0.0,
        }
    }

    fn observe(&mut self, s: &downhole_model::Sample) {
        self.speed = self.speed.max(s.state.vx.hypot(s.state.vy));
        self.spin = self.spin.max(s.state.phi_dot.abs());
    }

    fn bound(&self) -> f64 {
        let m_v2 = self.lateral_mass * self.speed * self.speed;
        let load = m_v2 / self.clearance + self.gravity_load + self.me * self.spin * self.spin;
        let quasi_static = load / self.k_wall;
        1.25 * (quasi_static + (quasi_static * quasi_static + m_v2 / self.k_wall).sqrt())
    }
}

/// The checks of `contact_forces_and_state_stay_physical` on one case; returns the deepest
/// penetration (m).
fn stays_physical(p: Params, s0: State) -> Result<f64, TestCaseError> {
    let mut sim = Simulation::with_state(p, s0).unwrap();
    let clearance = sim.model().derived.clearance;
    let mut depth = WallDepthBound::new(sim.model());
    let mut deepest = f64::NEG_INFINITY;
    let mut window = MetricsWindow::new(1000);
    for _ in 0..1000 {
        sim.step_n(5).unwrap();
        let s = sim.sample();
        prop_assert!(s.state.is_finite(), "non-finite state {:?}", s.state);
        prop_assert!(s.normal_force >= 0.0);
        prop_assert!(
            s.friction_force <= p.mu_s * s.normal_force * (1.0 + 1e-12) + 1e-12,
            "friction {} > mu_s F_n = {}",
            s.friction_force,
            p.mu_s * s.normal_force
        );
        prop_assert!(
            s.wall_torque.abs()
                <= p.mu_s * s.normal_force * p.collar_od / 2.0 * (1.0 + 1e-12) + 1e-12
        );
        depth.observe(&s);
        prop_assert!(
            s.penetration <= depth.bound(),
            "penetration {} mm of a {} mm clearance, deeper than the {} mm a {} N/m wall \
             allows this motion",
            s.penetration * 1e3,
            clearance * 1e3,
            depth.bound() * 1e3,
            p.k_wall
        );
        deepest = deepest.max(s.penetration);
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
    Ok(deepest)
}

/// Where this file's proptest failures are saved and replayed from (committed).
fn regressions() -> Option<Box<dyn proptest::test_runner::FailurePersistence>> {
    Some(Box::new(FileFailurePersistence::Direct("proptest-regressions/properties.txt")))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 96,
        failure_persistence: regressions(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn contact_forces_and_state_stay_physical(p in params(), s0 in initial_state()) {
        stays_physical(p, s0)?;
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

/// The parameters of the pinned counterexamples: the generator's values where it shrinks them
/// (no WOB, unbalance, swirl or lateral damping, light mud, weak bit) and a soft, undamped wall.
fn soft_undamped_wall(alpha_deg: f64, mu_s: f64, mu_k: f64) -> Params {
    Params {
        alpha_deg,
        wob_kn: 0.0,
        rpm: 0.0,
        rho_mud: 800.0,
        zeta_lat: 0.0,
        fluid_swirl: 0.0,
        ecc: 0.0,
        k_wall: 1e7,
        zeta_wall: 0.0,
        mu_s,
        mu_k,
        mu_sb: 0.3,
        mu_cb: 0.0,
        gamma_b: 0.0,
        ..Params::default()
    }
}

/// Pinned counterexamples of the old claim "penetration < 0.25 δ" on unmodified code: a
/// collar spun at about 19 rad/s (the top drive idle, set point 0 rpm) drops onto a soft
/// (1e7 N/m), undamped wall, friction turns its spin into a backward whirl, and the whirl's
/// centripetal load presses it deeper than a quarter of the clearance. They are physical (a
/// penalty wall is only as rigid as k_wall), so they must pass the per-case bound, and they
/// must stay beyond 0.25 δ, or they no longer pin the case they were found for.
#[test]
fn pinned_whirl_on_a_soft_wall_cases_stay_within_the_wall_depth_bound() {
    let quarter = 0.25 * 0.0254;
    // Found by this test's generator (proptest seed in proptest-regressions/properties.txt):
    // α 47.1°, mu_s 0.558, mu_k 0.408, φ̇ 18.59 rad/s, 6.365 mm.
    let found = (
        soft_undamped_wall(
            47.093_116_948_453_12,
            0.558_320_837_181_108_7,
            0.408_266_729_264_793_57,
        ),
        State {
            theta: 3.515_759_285_891_441,
            vx: 0.136_002_232_443_526_83,
            phi_dot: 18.585_050_586_645_064,
            ..State::default()
        },
    );
    // The case of the issue: α 48°, 0 rpm, k_wall 1e7, zeta_wall 0, mu_s 0.93, φ̇ 19.6 rad/s
    // (6.357 mm); its other values were not recorded. Here with kinetic friction as high as
    // static and a lateral kick of 0.2 m/s, the harshest of that family: 11.4 mm.
    let issue = (
        soft_undamped_wall(48.0, 0.93, 0.93),
        State { vx: 0.2, phi_dot: 19.6, ..State::default() },
    );
    for (name, (p, s0)) in [("found", found), ("issue", issue)] {
        let deepest = stays_physical(p, s0).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(deepest > quarter, "{name}: {} mm no longer exceeds 0.25 δ", deepest * 1e3);
    }
}
