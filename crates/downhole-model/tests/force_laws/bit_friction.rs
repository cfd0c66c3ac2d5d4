//! Bit–rock friction, MODEL.md section 3:
//! `mu_b(w) = [mu_cb + (mu_sb − mu_cb) exp(−gamma_b |w|)] · tanh(w / w_reg)` and
//! `T_bit = WOB · bit_r · mu_b(phi_dot)`.
//!
//! Invariant: zero torque at rest, about tanh(1) of the static value at the regularisation
//! speed, the static excess decayed by e⁻¹ at w = 1/gamma_b (the bit's "Stribeck" speed), the
//! Coulomb value at large speed, odd in w; the torque is WOB × radius × mu_b. Values below are
//! worked by hand with the defaults (mu_sb 0.8, mu_cb 0.5, gamma_b 0.9 s/rad, w_reg 0.01 rad/s).

use crate::{assert_close, central_difference};
use downhole_model::BitLaw;

/// The default bit law at the default 100 kN on the 0.108 m bit: WOB · r_b = 10 800 N·m.
pub fn law() -> BitLaw {
    BitLaw { wob_times_radius: 100e3 * 0.108, mu_sb: 0.8, mu_cb: 0.5, gamma_b: 0.9, w_reg: 0.01 }
}

/// e⁻⁰·⁰⁰⁹ (gamma_b |w| at w = w_reg = 0.01 rad/s).
const EXP_M0_009: f64 = 0.991_040_378_772_883_6;
/// e⁻¹.
const EXP_M1: f64 = 0.367_879_441_171_442_33;
/// tanh(1).
const TANH_1: f64 = 0.761_594_155_955_764_9;

#[test]
fn a_bit_at_rest_feels_no_torque() {
    assert_eq!(law().coefficient(0.0), 0.0);
    assert_eq!(law().torque(0.0), 0.0);
}

#[test]
fn at_the_regularisation_speed_the_coefficient_is_tanh_1_of_the_weakening_value() {
    // mu_b(w_reg) = [0.5 + 0.3 e^(−0.9 · 0.01)] tanh(1) = (0.5 + 0.3 · 0.991040) · 0.761594
    //             = 0.797312 · 0.761594 = 0.607228.
    let want = (0.5 + 0.3 * EXP_M0_009) * TANH_1;
    assert_close("mu_b(w_reg)", law().coefficient(0.01), want, 1e-12);
    assert_close("want", want, 0.607_228_246_214_767, 1e-12);
}

#[test]
fn at_one_over_gamma_the_static_excess_has_decayed_by_e() {
    // mu_b(1/0.9 rad/s) = [0.5 + 0.3 e^(−1)] tanh(111.1) = 0.5 + 0.3 · 0.367879 = 0.610364.
    let w = 1.0 / 0.9;
    assert_close("mu_b(1/gamma_b)", law().coefficient(w), 0.5 + 0.3 * EXP_M1, 1e-12);
    // T_bit = 10 800 · 0.610364 = 6 591.93 N·m.
    assert_close("T_bit", law().torque(w), 10_800.0 * (0.5 + 0.3 * EXP_M1), 1e-12);
}

#[test]
fn at_large_speed_the_coefficient_is_coulomb() {
    // mu_b(100 rad/s) = 0.5 + 0.3 e^(−90) = 0.5 (e^(−90) ≈ 8e-40).
    assert_close("mu_b(100)", law().coefficient(100.0), 0.5, 1e-15);
    assert_close("T_bit(100)", law().torque(100.0), 5_400.0, 1e-15);
}

#[test]
fn the_torque_is_odd_in_the_bit_speed_and_bounded_by_the_static_coefficient() {
    let l = law();
    for w in [1e-4, 5e-3, 0.01, 0.1, 1.0, 6.0, 30.0] {
        assert_eq!(l.torque(w), -l.torque(-w), "T(−w) = −T(w) at {w}");
        let mu = l.coefficient(w);
        assert!(mu > 0.0 && mu <= l.mu_sb, "0 < mu_b({w}) = {mu} ≤ mu_sb");
        assert_close("T = WOB r_b mu_b", l.torque(w), 10_800.0 * mu, 1e-14);
    }
}

#[test]
fn without_weight_on_bit_there_is_no_bit_torque() {
    let l = BitLaw { wob_times_radius: 0.0, ..law() };
    for w in [-3.0, 0.0, 0.01, 5.0] {
        assert_eq!(l.torque(w), 0.0);
    }
}

#[test]
fn the_slope_at_rest_and_on_the_weakening_branch() {
    let l = law();
    // At 0: mu_sb / w_reg = 0.8 / 0.01 = 80 s/rad.
    assert_close("mu_b'(0)", l.coefficient_slope(0.0), 80.0, 1e-12);
    // At 1/gamma_b, where tanh = 1: −gamma_b (mu_sb − mu_cb) e^(−1) = −0.27 · 0.367879
    // = −0.099327 s/rad: negative damping (Brett 1992).
    let w = 1.0 / 0.9;
    assert_close("mu_b'(1/gamma_b)", l.coefficient_slope(w), -0.27 * EXP_M1, 1e-12);
    assert_close("mu_b'(−1/gamma_b)", l.coefficient_slope(-w), -0.27 * EXP_M1, 1e-12);
}

#[test]
fn the_slope_is_the_derivative_of_the_coefficient() {
    let l = law();
    for w in [3e-3_f64, 0.01, 0.025, 0.3, 1.0, 4.0] {
        for w in [w, -w] {
            let h = 1e-4 * w.abs().min(l.w_reg);
            let fd = central_difference(|x| l.coefficient(x), w, h);
            let got = l.coefficient_slope(w);
            assert!(
                (got - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                "mu_b'({w}) = {got}, central difference {fd}"
            );
        }
    }
}

/// The static torque a stuck bit holds is WOB · r_b · mu_sb: 10 800 N·m · 0.8 = 8 640 N·m, the
/// limit of the torque as the rotation speed goes to zero on the weakening branch (above
/// every dynamic torque), and it scales with the WOB.
#[test]
fn the_static_torque_is_wob_times_radius_times_the_static_coefficient() {
    assert_close("T_static", law().static_torque(), 8_640.0, 1e-12);
    let half = BitLaw { wob_times_radius: 5_400.0, ..law() };
    assert_close("T_static at half the WOB", half.static_torque(), 4_320.0, 1e-12);
    let coulomb = BitLaw { mu_sb: 0.5, ..law() };
    assert_close("T_static with mu_sb = mu_cb", coulomb.static_torque(), 5_400.0, 1e-12);
    for w in [0.01, 0.1, 1.0, 10.0] {
        assert!(law().torque(w) < law().static_torque(), "w = {w}");
    }
}
