//! MODEL.md section 8: the soft-torque tuning of the top drive (derived in
//! docs/MODEL-NOTES.md, not fitted) cures the bit stick-slip of the horizontal case at the
//! same WOB and speed, while the stiff default tuning stick-slips; the critical speed of
//! steady drilling moves little. The invariant: only the controller gains differ.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{DriveTuning, Params, critical_speed, preset, run};

#[test]
fn the_preset_uses_the_derived_gains_and_only_they_differ() {
    let soft = preset("soft_torque").unwrap().params();
    let stiff = preset("horizontal").unwrap().params();
    assert_eq!(DriveTuning::of(&soft), Some(DriveTuning::SoftTorque));
    assert_eq!(DriveTuning::of(&stiff), Some(DriveTuning::Stiff));
    let (kp, ki) = DriveTuning::SoftTorque.gains(&stiff);
    // Z = sqrt(317 × 279.8) = 297.8 N m s/rad; ki = 1000 × 1.087² = 1181.6 N m/rad.
    assert!((kp - 297.8).abs() < 0.1 && (ki - 1181.6).abs() < 0.1, "{kp} {ki}");
    assert_eq!(Params { kp: stiff.kp, ki: stiff.ki, ..soft }, stiff);
}

#[test]
fn soft_torque_cures_the_bit_stick_slip_that_the_stiff_drive_has() {
    // 60 s from rest; the summary is over the second half.
    let stiff = run(&preset("horizontal").unwrap().params(), 60.0, 1000, |_| {}).unwrap();
    let soft = run(&preset("soft_torque").unwrap().params(), 60.0, 1000, |_| {}).unwrap();
    eprintln!("stiff: {:?}\nsoft: {:?}", stiff.metrics, soft.metrics);
    assert!(stiff.metrics.bit_stick_fraction > 0.2, "the stiff drive stick-slips");
    assert_eq!(soft.metrics.bit_stick_fraction, 0.0, "the soft drive: the bit never sticks");
    assert!(soft.metrics.ssi < 0.2, "and turns smoothly: SSI {}", soft.metrics.ssi);
    // The collar stays on the low side either way.
    assert!(soft.metrics.contact_fraction > 0.9);
}

#[test]
fn the_critical_speed_moves_little() {
    let stiff = critical_speed(&preset("horizontal").unwrap().params()).rpm().unwrap();
    let soft = critical_speed(&preset("soft_torque").unwrap().params()).rpm().unwrap();
    eprintln!("critical speed: stiff {stiff:.1} rpm, soft torque {soft:.1} rpm");
    assert!((soft - stiff).abs() < 0.15 * stiff, "{stiff} vs {soft}");
}

/// On a deeper well the soft-torque drive tuned to that string (its pipe's impedance and its
/// own stick-slip frequency, `DriveTuning::gains_for`) cures the stick-slip that the stiff
/// drive has there; the figures of the presets' tuning on the same string are printed beside
/// it (docs/MODEL-NOTES.md, "Soft torque on your well").
#[test]
fn soft_torque_tuned_to_a_deep_well_cures_its_stick_slip() {
    use downhole_model::Well;
    for depth in [2000.0, 6000.0] {
        let mut w = Well::default();
        w.set("depth_m", depth).unwrap();
        let stiff = w.apply(&preset("horizontal").unwrap().params()).unwrap();
        let (kp, ki) = DriveTuning::SoftTorque.gains_for(&stiff, Some(&w));
        let (kp0, ki0) = DriveTuning::SoftTorque.gains(&stiff);
        let stuck = |p: &Params| run(p, 60.0, 1000, |_| {}).unwrap().metrics.bit_stick_fraction;
        let (s, tuned, presets) = (
            stuck(&stiff),
            stuck(&Params { kp, ki, ..stiff }),
            stuck(&Params { kp: kp0, ki: ki0, ..stiff }),
        );
        eprintln!(
            "{depth} m: stiff stuck {s:.3}; soft tuned to the well (kp {kp:.1}, ki {ki:.1}) \
             {tuned:.3}; the presets' soft gains (kp {kp0:.1}, ki {ki0:.1}) {presets:.3}"
        );
        assert!(s > 0.2, "{depth} m: the stiff drive stick-slips ({s})");
        assert_eq!(tuned, 0.0, "{depth} m: the tuned soft drive cures it");
    }
}
