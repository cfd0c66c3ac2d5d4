//! Wall friction, MODEL.md section 3:
//! `mu(v) = [mu_k + (mu_s − mu_k) exp(−|v| / v_stribeck)] · tanh(v / v_reg)`.
//!
//! Invariant: the coefficient is zero at rest, reaches about tanh(1) of the static value at the
//! regularisation speed, has decayed by e⁻¹ of the static excess at the Stribeck speed, is the
//! kinetic value at large speed, is odd in v and never exceeds mu_s. Values below are worked by
//! hand from the formula with the defaults (mu_s 0.5, mu_k 0.3, v_stribeck 0.05 m/s,
//! v_reg 1e-3 m/s).

use crate::{assert_close, central_difference};
use downhole_model::WallLaw;

/// The default wall law's friction constants (contact constants do not enter mu).
pub fn law() -> WallLaw {
    WallLaw {
        clearance: 0.0254,
        collar_r: 0.082_55,
        k_wall: 2e7,
        c_wall: 1000.0,
        mu_s: 0.5,
        mu_k: 0.3,
        v_stribeck: 0.05,
        v_reg: 1e-3,
    }
}

/// e⁻⁰·⁰² (|v|/v_stribeck at v = v_reg = 1e-3 m/s).
const EXP_M0_02: f64 = 0.980_198_673_306_755_3;
/// e⁻¹.
const EXP_M1: f64 = 0.367_879_441_171_442_33;
/// tanh(1).
const TANH_1: f64 = 0.761_594_155_955_764_9;

#[test]
fn friction_is_zero_when_nothing_slips() {
    // tanh(0) = 0: no slip, no friction (the regularised law has no stick force at v = 0).
    assert_eq!(law().friction_coefficient(0.0), 0.0);
}

#[test]
fn at_the_regularisation_speed_friction_is_tanh_1_of_the_stribeck_value() {
    // mu(v_reg) = [0.3 + 0.2 e^(−0.001/0.05)] tanh(1) = (0.3 + 0.2 · 0.980199) · 0.761594
    //           = 0.496040 · 0.761594 = 0.377781.
    let want = (0.3 + 0.2 * EXP_M0_02) * TANH_1;
    assert_close("mu(v_reg)", law().friction_coefficient(1e-3), want, 1e-12);
    assert_close("want", want, 0.377_780_963_039_933, 1e-12);
}

#[test]
fn at_the_stribeck_speed_the_static_excess_has_decayed_by_e() {
    // mu(v_stribeck) = [0.3 + 0.2 e^(−1)] tanh(50) = 0.3 + 0.2 · 0.367879 = 0.373576
    // (tanh(50) is 1 to double precision).
    let want = 0.3 + 0.2 * EXP_M1;
    assert_close("mu(v_stribeck)", law().friction_coefficient(0.05), want, 1e-12);
    assert_close("want", want, 0.373_575_888_234_288, 1e-12);
}

#[test]
fn at_large_speed_friction_is_kinetic() {
    // mu(10 m/s) = 0.3 + 0.2 e^(−200) = 0.3 (e^(−200) ≈ 1e-87).
    assert_close("mu(10 m/s)", law().friction_coefficient(10.0), 0.3, 1e-15);
    // Still on the way down at 0.5 m/s: 0.3 + 0.2 e^(−10) = 0.300 009 08.
    assert_close("mu(0.5 m/s)", law().friction_coefficient(0.5), 0.300_009_079_985_952_5, 1e-12);
}

#[test]
fn friction_is_odd_in_the_slip_and_bounded_by_the_static_coefficient() {
    let l = law();
    for v in [1e-5, 3e-4, 1e-3, 2e-3, 0.01, 0.05, 0.2, 3.0] {
        let (up, down) = (l.friction_coefficient(v), l.friction_coefficient(-v));
        assert_eq!(up, -down, "mu(−v) = −mu(v) at {v}");
        assert!(up > 0.0 && up <= l.mu_s, "0 < mu({v}) = {up} ≤ mu_s");
    }
}

#[test]
fn slope_at_rest_is_the_static_coefficient_over_the_regularisation_speed() {
    // d/dv [S(v) tanh(v/v_reg)] at 0 = S(0)/v_reg = mu_s / v_reg = 0.5 / 1e-3 = 500 s/m.
    assert_close("mu'(0)", law().friction_slope(0.0), 500.0, 1e-12);
}

#[test]
fn slope_on_the_stribeck_branch_is_the_decay_of_the_static_excess() {
    // Where tanh = 1: mu' = −(mu_s − mu_k)/v_stribeck · e^(−|v|/v_stribeck) · sign v;
    // at v = v_stribeck: −0.2/0.05 · e^(−1) = −4 · 0.367879 = −1.471518 s/m.
    let l = law();
    assert_close("mu'(v_s)", l.friction_slope(0.05), -4.0 * EXP_M1, 1e-12);
    // mu is odd, so its slope is even.
    assert_close("mu'(−v_s)", l.friction_slope(-0.05), -4.0 * EXP_M1, 1e-12);
}

#[test]
fn slope_is_the_derivative_of_the_coefficient() {
    // The slope is what the linear stability analysis uses: it must be dmu/dv everywhere
    // (checked against a central difference, on both branches and both signs).
    let l = law();
    for v in [3e-4_f64, 1e-3, 2.5e-3, 0.01, 0.05, 0.2] {
        for v in [v, -v] {
            let h = 1e-4 * v.abs().min(l.v_reg);
            let fd = central_difference(|x| l.friction_coefficient(x), v, h);
            let got = l.friction_slope(v);
            assert!(
                (got - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                "mu'({v}) = {got}, central difference {fd}"
            );
        }
    }
}

/// The sliding friction torque of a normal force is R · mu_k · F_n: 0.082 55 m · 0.3 · 1 kN
/// = 24.765 N·m, linear in F_n and in mu_k (not mu_s), and the size of the wall torque of a
/// contact sliding fast at that normal force.
#[test]
fn the_sliding_friction_torque_is_radius_times_kinetic_coefficient_times_normal_force() {
    assert_close("R mu_k F_n", law().sliding_friction_torque(1000.0), 24.765, 1e-12);
    assert_close("at 3 kN", law().sliding_friction_torque(3000.0), 74.295, 1e-12);
    let rough = WallLaw { mu_k: 0.4, ..law() };
    assert_close("mu_k 0.4", rough.sliding_friction_torque(1000.0), 33.02, 1e-12);
    let fat = WallLaw { collar_r: 0.1, ..law() };
    assert_close("R 0.1 m", fat.sliding_friction_torque(1000.0), 30.0, 1e-12);
    assert_eq!(law().sliding_friction_torque(0.0), 0.0);
    // Far on the kinetic branch mu(v) = mu_k, so R mu(v) F_n is the sliding torque.
    let v = 10.0;
    assert_close(
        "R mu(v) F_n",
        law().collar_r * law().friction_coefficient(v) * 1000.0,
        law().sliding_friction_torque(1000.0),
        1e-9,
    );
}
