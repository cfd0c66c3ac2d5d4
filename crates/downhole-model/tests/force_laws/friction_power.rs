//! Friction never adds energy (property test over random contact laws and states).
//!
//! The wall friction acts on the centre with the tangential force `F_t` and on the spin with
//! the torque `T_wall`; its power is `F_t (t·v) + T_wall φ̇ = −mu(v_slip) F_n v_slip`, which
//! must be ≤ 0: the friction force and torque each oppose the slip of the contact point, and
//! |mu| never exceeds mu_s. Likewise the bit torque resists the bit's rotation:
//! `T_bit φ̇ ≥ 0` (the power −T_bit φ̇ taken from the BHA is never negative), with
//! |mu_b| ≤ mu_sb.

use downhole_model::{BitLaw, WallLaw};
use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn wall_law() -> impl Strategy<Value = WallLaw> {
    (
        (0.002..0.1f64, 0.03..0.3f64, 1e5..1e9f64, 0.0..1e5f64),
        (0.0..1.5f64, 0.0..=1.0f64, 1e-4..1.0f64, 1e-6..0.1f64),
    )
        .prop_map(
            |((clearance, collar_r, k_wall, c_wall), (mu_s, k_frac, v_stribeck, v_reg))| WallLaw {
                clearance,
                collar_r,
                k_wall,
                c_wall,
                mu_s,
                mu_k: mu_s * k_frac,
                v_stribeck,
                v_reg,
            },
        )
}

/// A slip speed spread over decades: both signs, from far below v_reg to metres a second.
fn signed_speed() -> impl Strategy<Value = f64> {
    (-7.0..1.0f64, any::<bool>())
        .prop_map(|(e, neg)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/force_laws.txt"
        ))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn wall_friction_opposes_the_slip_and_never_adds_energy(
        law in wall_law(),
        angle in -3.2..3.2f64,
        depth in 0.0..0.5f64,
        (v_n, v_t) in (-0.2..2.0f64, signed_speed()),
        phi_dot in prop_oneof![-30.0..30.0f64, Just(0.0)],
    ) {
        let n = DVec2::from_angle(angle);
        let t = n.perp();
        let pos = law.clearance * (1.0 + depth) * n;
        let vel = v_n * n + v_t * t;
        let c = law.evaluate(pos, vel, phi_dot);
        prop_assume!(c.normal_force > 0.0);
        let slip = t.dot(vel) + law.collar_r * phi_dot;
        let tangential = c.force.dot(t);
        let power = tangential * t.dot(vel) + c.torque * phi_dot;
        // −mu F_n v_slip, up to rounding of its parts.
        let scale = c.normal_force * (t.dot(vel).abs() + (law.collar_r * phi_dot).abs()) * law.mu_s;
        prop_assert!(power <= 1e-12 * scale, "friction power {power} > 0: {c:?}");
        prop_assert!((power + c.mu * c.normal_force * slip).abs() <= 1e-9 * scale + 1e-300,
            "power {power} vs −mu F_n v_slip {}", -c.mu * c.normal_force * slip);
        // Each part opposes the slip on its own.
        prop_assert!(tangential * slip <= 0.0, "F_t {tangential} with slip {slip}");
        prop_assert!(c.torque * slip <= 0.0, "T_wall {} with slip {slip}", c.torque);
        prop_assert!(c.mu.abs() <= law.mu_s * (1.0 + 1e-15), "|mu| = {} > mu_s", c.mu);
        // The normal part pushes the centre back toward the axis.
        prop_assert!((c.force.dot(n) + c.normal_force).abs() <= 1e-9 * c.normal_force);
    }

    #[test]
    fn the_bit_torque_resists_the_rotation(
        wob_times_radius in 0.0..2e5f64,
        mu_sb in 0.0..2.0f64,
        cb_frac in 0.0..=1.0f64,
        gamma_b in 0.0..20.0f64,
        w_reg in 1e-4..1.0f64,
        w in signed_speed(),
    ) {
        let law = BitLaw { wob_times_radius, mu_sb, mu_cb: mu_sb * cb_frac, gamma_b, w_reg };
        let torque = law.torque(w);
        prop_assert!(torque * w >= 0.0, "T_bit {torque} at {w} rad/s drives the bit");
        prop_assert!(law.coefficient(w).abs() <= mu_sb * (1.0 + 1e-15));
        prop_assert!(torque.abs() <= wob_times_radius * mu_sb * (1.0 + 1e-15));
    }
}
