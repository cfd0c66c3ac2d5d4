//! The backward-whirl preset rolls round the hole against the spin. The invariant: rolling
//! without slip on a wall at radius r = δ + penetration turns the centre by −R/r radians per
//! radian of spin, so the whirl rate over the spin rate is −R/r (within 10 %).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{LateralState, Model, preset, run};

#[test]
fn the_collar_rolls_round_the_hole_backward_at_minus_r_over_r() {
    let p = preset("backward_whirl").unwrap().params();
    let model = Model::new(&p);
    let mut penetration = Vec::new();
    let s = run(&p, 20.0, 50, |s| {
        if s.t > 10.0 {
            penetration.push(s.penetration.max(0.0));
        }
    })
    .unwrap();
    let mean_pen = penetration.iter().sum::<f64>() / penetration.len() as f64;
    let expected = -model.derived.collar_r / (model.derived.clearance + mean_pen);
    let m = s.metrics;
    eprintln!(
        "whirl ratio {:.3}, −R/r {expected:.3} (mean penetration {:.2} mm)",
        m.whirl_ratio,
        mean_pen * 1e3
    );
    assert_eq!(s.lateral_state, LateralState::BackwardWhirl, "{m:?}");
    assert!(m.contact_fraction > 0.99 && m.roll_fraction > 0.95, "rolls on the wall: {m:?}");
    assert!((m.whirl_ratio / expected - 1.0).abs() < 0.1, "{} vs {expected}", m.whirl_ratio);
    // Rolling without slip is not sliding: the penetration stays below the clearance.
    assert!(s.max_penetration < 0.5 * model.derived.clearance, "{}", s.max_penetration);
}
