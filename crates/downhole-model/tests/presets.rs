//! Presets are valid parameter sets and show what their descriptions promise.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{LateralState, PRESETS, TorsionalState, preset, run};

#[test]
fn every_preset_is_valid_and_unique() {
    for (i, p) in PRESETS.iter().enumerate() {
        p.params().validate().unwrap_or_else(|e| panic!("preset {}: {e}", p.id));
        for &(name, _) in p.overrides {
            assert!(downhole_model::spec(name).is_some(), "preset {}: unknown {name}", p.id);
        }
        assert!(PRESETS[i + 1..].iter().all(|q| q.id != p.id), "duplicate id {}", p.id);
    }
    assert_eq!(PRESETS[0].id, "horizontal");
}

#[test]
fn forward_whirl_preset_whirls_forward() {
    let s = run(&preset("swirl_whirl").unwrap().params(), 20.0, 1000, |_| {}).unwrap();
    assert_eq!(s.lateral_state, LateralState::ForwardWhirl, "{:?}", s.metrics);
}

#[test]
fn smooth_preset_is_smooth_and_vertical_preset_is_centred() {
    let s = run(&preset("smooth").unwrap().params(), 20.0, 1000, |_| {}).unwrap();
    assert_eq!(s.torsional_state, TorsionalState::Smooth, "{:?}", s.metrics);
    let v = run(&preset("vertical").unwrap().params(), 20.0, 1000, |_| {}).unwrap();
    assert_eq!(v.lateral_state, LateralState::PureRotation);
}

/// The near-buckling preset's WOB is at least 0.95 of its span's Euler load and below it, so
/// the flag is raised and the lateral stiffness sits on its floor of 0.05 k0 (MODEL.md
/// section 2: `k_eff = k0 · max(0.05, 1 − WOB / P_cr)`, flag `WOB ≥ 0.95 P_cr`); the collar
/// lies on the wall.
#[test]
fn near_buckling_preset_is_flagged_and_pressed_into_the_wall() {
    let p = preset("near_buckling").unwrap().params();
    let m = downhole_model::Model::new(&p);
    let d = m.derived;
    let wob = p.wob_kn * 1e3;
    assert!(
        wob >= 0.95 * d.euler_load && wob < d.euler_load,
        "WOB {wob} N, P_cr {} N",
        d.euler_load
    );
    assert!(d.near_buckling, "{d:?}");
    assert_eq!(d.k_eff, 0.05 * d.k0, "k_eff on its floor");
    assert!(d.k_eff < 0.3 * d.k0);
    let s = run(&p, 10.0, 1000, |_| {}).unwrap();
    assert!(s.metrics.contact_fraction > 0.99);
}
