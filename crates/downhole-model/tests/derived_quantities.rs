//! The derived quantities of MODEL.md section 2, recomputed here from its formulas for a
//! parameter set unlike the defaults (so that no two inputs coincide), and the force laws the
//! model builds from them.
//!
//! Invariant: every derived constant is the closed-form expression of MODEL.md section 2
//! (relative error at rounding level); WOB softens the span as `k0 · max(0.05, 1 − WOB /
//! P_cr)` and the near-buckling flag is `WOB ≥ 0.95 P_cr`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{BitLaw, Derived, FluidLaw, G, Model, Params, TopDrive, WallLaw};
use std::f64::consts::PI;

fn odd_params() -> Params {
    Params {
        alpha_deg: 35.0,
        wob_kn: 150.0,
        rpm: 75.0,
        hole_d: 0.31,
        collar_od: 0.2,
        collar_id: 0.08,
        span: 9.0,
        youngs: 2.0e11,
        rho_steel: 7800.0,
        rho_mud: 1500.0,
        drag_cd: 1.2,
        zeta_lat: 0.07,
        ecc: 0.004,
        k_wall: 5e7,
        zeta_wall: 0.3,
        j_bha: 250.0,
        j_td: 800.0,
        bit_r: 0.15,
        ..Params::default()
    }
}

#[track_caller]
fn close(what: &str, got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-12 * want.abs(), "{what}: got {got:e}, want {want:e}");
}

#[test]
fn every_derived_quantity_is_its_model_md_formula() {
    let p = odd_params();
    let d = Derived::new(&p);
    let (rh, r, ri, l) = (p.hole_d / 2.0, p.collar_od / 2.0, p.collar_id / 2.0, p.span);
    close("R_h", d.hole_r, 0.155);
    close("R", d.collar_r, 0.1);
    close("delta = R_h − R", d.clearance, rh - r);
    let area = PI * (r * r - ri * ri);
    let ei = p.youngs * PI / 4.0 * (r.powi(4) - ri.powi(4));
    close("EI", d.ei, ei);
    let m = p.rho_steel * area * l / 2.0;
    close("m = rho A L / 2", d.modal_mass, m);
    let k0 = PI.powi(4) * ei / (2.0 * l.powi(3));
    close("k0 = π⁴ EI / (2 L³)", d.k0, k0);
    let p_cr = PI * PI * ei / (l * l);
    close("P_cr = π² EI / L²", d.euler_load, p_cr);
    close("WOB", d.wob, 150e3);
    close("k_eff = k0 (1 − WOB/P_cr)", d.k_eff, k0 * (1.0 - 150e3 / p_cr));
    assert!(!d.near_buckling, "150 kN is {} of P_cr", 150e3 / p_cr);
    let cm = (rh * rh + r * r) / (rh * rh - r * r);
    close("C_m", d.added_mass_coeff, cm);
    let m_f = p.rho_mud * PI * r * r * (l / 2.0) * cm;
    let m_i = p.rho_mud * PI * ri * ri * (l / 2.0);
    let ml = m + m_f + m_i;
    close("M_l = m + m_f + m_i", d.lateral_mass, ml);
    close("1 / M_l", d.inv_lateral_mass, 1.0 / ml);
    let ws = 4.0 / PI * m * G * (1.0 - p.rho_mud / p.rho_steel);
    close("W_s", d.buoyed_weight, ws);
    let sin_a = 35f64.to_radians().sin();
    close("sin α", d.sin_alpha, sin_a);
    close("W_s sin α", d.gravity_load, ws * sin_a);
    close("c_l = 2 zeta_lat sqrt(k0 M_l)", d.c_lat, 2.0 * 0.07 * (k0 * ml).sqrt());
    close("c_h = 2/(3π) rho_mud C_d 2R L", d.c_drag, 2.0 / (3.0 * PI) * 1500.0 * 1.2 * 0.2 * 9.0);
    close("c_w = 2 zeta_wall sqrt(k_wall M_l)", d.c_wall, 2.0 * 0.3 * (5e7 * ml).sqrt());
    close("m e", d.me, m * 0.004);
    close("J_phi = j_bha + m e²", d.j_phi, 250.0 + m * 0.004 * 0.004);
    let reduced = 250.0 + m * 0.004 * 0.004 - (m * 0.004).powi(2) / ml;
    close("1 / (J_phi − (m e)²/M_l)", d.inv_reduced_j_phi, 1.0 / reduced);
    close("1 / J_t", d.inv_j_td, 1.0 / 800.0);
    close("Omega = rpm 2π/60", d.omega, 75.0 * 2.0 * PI / 60.0);
    close("free sag W_s sin α / k_eff", d.free_sag(), ws * sin_a / d.k_eff);
}

#[test]
fn wob_softens_the_span_down_to_a_floor_and_flags_near_buckling() {
    // Defaults: P_cr = π² EI / L² = 506.6 kN for the 12 m span.
    let p_cr = Derived::new(&Params::default()).euler_load;
    assert!((p_cr - 506_584.160_854_962).abs() < 1e-6 * p_cr, "P_cr = {p_cr}");
    let at = |wob_n: f64, span: f64| {
        Derived::new(&Params { wob_kn: wob_n / 1e3, span, ..Params::default() })
    };
    // Linear softening above the floor: half the Euler load halves the stiffness.
    let half = at(0.5 * p_cr, 12.0);
    close("k_eff at P_cr / 2", half.k_eff, 0.5 * half.k0);
    assert!(!half.near_buckling);
    // The flag is raised at 0.95 P_cr; just below it is not.
    let span = 15.0; // P_cr ∝ 1/L²: 324 kN, so 0.95 P_cr is in the WOB range
    let p_cr15 = p_cr * 144.0 / 225.0;
    assert!(!at(0.949 * p_cr15, span).near_buckling);
    let near = at(0.951 * p_cr15, span);
    assert!(near.near_buckling);
    // 1 − 0.951 = 0.049 is below the floor: k_eff = 0.05 k0, however close to P_cr or past it.
    close("floored k_eff", near.k_eff, 0.05 * near.k0);
    close("past P_cr", at(1.2 * p_cr15, span).k_eff, 0.05 * near.k0);
    // Above the floor the softening is linear: 0.94 P_cr leaves 6 %.
    close("k_eff at 0.94 P_cr", at(0.94 * p_cr15, span).k_eff, 0.06 * near.k0);
}

#[test]
fn the_model_builds_its_force_laws_from_the_parameters() {
    let p = odd_params();
    let m = Model::new(&p);
    let d = Derived::new(&p);
    assert_eq!(m.derived, d);
    assert_eq!(m.params, p);
    assert_eq!(
        m.wall,
        WallLaw {
            clearance: d.clearance,
            collar_r: d.collar_r,
            k_wall: p.k_wall,
            c_wall: d.c_wall,
            mu_s: p.mu_s,
            mu_k: p.mu_k,
            v_stribeck: p.v_stribeck,
            v_reg: p.v_reg,
        }
    );
    assert_eq!(m.fluid, FluidLaw { c_lat: d.c_lat, c_drag: d.c_drag, swirl: p.fluid_swirl });
    // WOB · r_b = 150 kN · 0.15 m = 22 500 N·m.
    close("WOB r_b", m.bit.wob_times_radius, 22_500.0);
    assert_eq!(
        m.bit,
        BitLaw {
            wob_times_radius: m.bit.wob_times_radius,
            mu_sb: p.mu_sb,
            mu_cb: p.mu_cb,
            gamma_b: p.gamma_b,
            w_reg: p.w_reg,
        }
    );
    assert_eq!(
        m.top_drive,
        TopDrive { omega: d.omega, kp: p.kp, ki: p.ki, k_tors: p.k_tors, c_tors: p.c_tors }
    );
}

/// The lift-off inclination is asin(k_eff δ / W_s): at it the free sag W_s sin α / k_eff is
/// exactly the clearance, below it the span hangs free of the wall, above it the sag exceeds
/// the clearance; when even a horizontal span hangs free (k_eff δ ≥ W_s) it is 90°.
#[test]
fn the_lift_off_inclination_is_where_the_free_sag_reaches_the_clearance() {
    let p = Params::default();
    let d = Derived::new(&p);
    let s = d.k_eff * d.clearance / d.buoyed_weight;
    assert!(s > 0.0 && s < 1.0, "the default span lies on the wall when horizontal: {s}");
    let a = d.lift_off_inclination_deg();
    assert!((a - s.asin().to_degrees()).abs() < 1e-12, "{a}");
    assert!(a > 0.0 && a < 90.0);
    let at = |alpha: f64| Derived::new(&Params { alpha_deg: alpha, ..p });
    assert!((at(a).free_sag() - d.clearance).abs() < 1e-9 * d.clearance);
    assert!(at(a - 0.5).free_sag() < d.clearance && at(a + 0.5).free_sag() > d.clearance);
    // It does not depend on the inclination the parameters hold.
    assert_eq!(at(10.0).lift_off_inclination_deg(), a);
    // A span stiff enough to hang free even horizontal: 90°.
    let short = Derived::new(&Params { span: 4.0, ..p });
    assert!(short.k_eff * short.clearance >= short.buoyed_weight);
    assert_eq!(short.lift_off_inclination_deg(), 90.0);
}

/// The lateral natural frequency is sqrt(k_eff / M_l) (about 12 rad/s, 115 rpm, with the
/// defaults: k_eff = k0 (1 − WOB/P_cr), M_l ≈ 1 437 kg); the swirl whirl speed is that
/// frequency over the swirl ratio λ, infinite for λ = 0 (no swirl, no threshold) and for a
/// negative λ.
#[test]
fn lateral_frequency_and_swirl_whirl_speed() {
    let d = Derived::new(&Params::default());
    let w = (d.k_eff / d.lateral_mass).sqrt();
    assert!((d.lateral_frequency() - w).abs() < 1e-12 * w);
    assert!(w > 10.0 && w < 14.0, "{w} rad/s");
    assert!((d.swirl_whirl_speed(0.5) - 2.0 * w).abs() < 1e-12 * w);
    assert!((d.swirl_whirl_speed(0.25) - 4.0 * w).abs() < 1e-12 * w);
    assert!((d.swirl_whirl_speed(1.0) - w).abs() < 1e-12 * w);
    assert_eq!(d.swirl_whirl_speed(0.0), f64::INFINITY);
    assert_eq!(d.swirl_whirl_speed(-0.1), f64::INFINITY);
    // A stiffer span (half the length) has a higher frequency.
    let short = Derived::new(&Params { span: 6.0, ..Params::default() });
    assert!(short.lateral_frequency() > 2.0 * w);
}
