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

#[test]
fn near_buckling_preset_is_flagged_and_pressed_into_the_wall() {
    let p = preset("near_buckling").unwrap().params();
    let m = downhole_model::Model::new(&p);
    assert!(m.derived.k_eff < 0.3 * m.derived.k0);
    let s = run(&p, 10.0, 1000, |_| {}).unwrap();
    assert!(s.metrics.contact_fraction > 0.99);
}
