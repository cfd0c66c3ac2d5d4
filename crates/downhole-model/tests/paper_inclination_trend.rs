//! MODEL.md 6.3: inclination 90 → 60 → 30 → 0 at 60 rpm, 100 kN. Contact fraction and mean
//! |wall torque| do not increase as the well becomes more vertical; at 0° there is no wall
//! contact (pure rotation).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::LateralState;

#[test]
fn wall_contact_and_wall_torque_fall_as_the_well_becomes_vertical() {
    let runs: Vec<_> = [90.0, 60.0, 30.0, 0.0]
        .iter()
        .map(|&a| (a, common::paper_run(&[("alpha_deg", a), ("rpm", 60.0), ("wob_kn", 100.0)])))
        .collect();
    for pair in runs.windows(2) {
        let (a0, s0) = &pair[0];
        let (a1, s1) = &pair[1];
        assert!(
            s1.metrics.contact_fraction <= s0.metrics.contact_fraction + 1e-12,
            "contact grew from {a0}° to {a1}°: {} -> {}",
            s0.metrics.contact_fraction,
            s1.metrics.contact_fraction
        );
        assert!(
            s1.metrics.mean_abs_wall_torque <= s0.metrics.mean_abs_wall_torque + 1e-9,
            "wall torque grew from {a0}° to {a1}°: {} -> {}",
            s0.metrics.mean_abs_wall_torque,
            s1.metrics.mean_abs_wall_torque
        );
    }
    let vertical = &runs[3].1;
    assert_eq!(vertical.metrics.contact_fraction, 0.0);
    assert_eq!(vertical.lateral_state, LateralState::PureRotation);
    assert!(runs[0].1.metrics.mean_abs_wall_torque > 10.0, "horizontal well has wall torque");
}
