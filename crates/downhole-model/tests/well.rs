//! The well in a driller's words (MODEL.md section 9): the default well is the description
//! of the default string (its `k_tors`, `j_bha` and period as section 9 works them out), the
//! stiffness goes as one over the pipe's length, and in runs a deeper well stick-slips more
//! slowly and keeps stick-slipping to a higher rotary speed.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    Params, Well, preset, run, stick_slip_period_s, torsional_period_s, well_spec,
};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// The horizontal preset at `rpm` with the well at `depth_m` (same pipe and BHA).
fn horizontal_at(depth_m: f64, rpm: f64) -> Params {
    let mut p = preset("horizontal").unwrap().params();
    p.set("rpm", rpm).unwrap();
    let mut w = Well::default();
    w.set("depth_m", depth_m).unwrap();
    w.apply(&p).unwrap()
}

#[test]
fn the_default_well_is_the_default_string() {
    let p = Params::default();
    let w = Well::default();
    let t = w.torsion(&p);
    // MODEL.md section 9: 317.0 N·m/rad, 200.3 kg·m², 4.99 s.
    assert!(close(t.k_tors, 317.0, 0.005), "k_tors {}", t.k_tors);
    assert!(close(t.j_bha, 200.3, 0.005), "j_bha {}", t.j_bha);
    let applied = w.apply(&p).unwrap();
    assert!(close(torsional_period_s(&applied), 4.99, 0.005));
    // ... and so the table's defaults, which stay exactly as they are.
    assert!(close(t.k_tors, p.k_tors, 0.005) && close(t.j_bha, p.j_bha, 0.005));
    assert_eq!((p.k_tors, p.j_bha), (317.0, 200.0));
    assert_eq!(well_spec("depth_m").map(|s| s.default), Some(3220.0));
}

#[test]
fn twice_the_pipe_is_half_the_stiffness() {
    let p = Params::default();
    let w = Well::default();
    let mut long = w;
    long.set("depth_m", w.bha_length_m + 2.0 * w.pipe_length_m()).unwrap();
    let (k1, k2) = (w.torsion(&p).k_tors, long.torsion(&p).k_tors);
    assert!(close(k2, 0.5 * k1, 1e-12), "{k1} {k2}");
}

#[test]
fn the_period_follows_the_depth_as_section_9_says() {
    for (depth, period) in [(2000.0, 3.47), (4500.0, 6.52), (6000.0, 8.28)] {
        let t = torsional_period_s(&horizontal_at(depth, 60.0));
        assert!(close(t, period, 0.005), "{depth} m: {t} s, section 9 says {period} s");
    }
}

#[test]
fn a_bad_well_is_refused_and_the_parameters_stay() {
    let p = Params::default();
    let mut w = Well::default();
    w.set("bha_length_m", 900.0).unwrap();
    w.set("depth_m", 800.0).unwrap();
    let e = w.apply(&p).unwrap_err().to_string();
    assert!(e.contains("bha_length_m < depth_m"), "{e}");
    let mut w = Well::default();
    w.set("pipe_id_m", 0.19).unwrap();
    assert!(w.apply(&p).unwrap_err().to_string().contains("pipe_id_m < pipe_od_m"));
}

/// Over the second half of 60 s from rest: the bit's mean stick-slip period (s, from the
/// starts of its sticks; `None` with fewer than two) and the share of the time stuck.
fn stick_slip(p: &Params) -> (Option<f64>, f64) {
    let mut speeds = Vec::new();
    let summary = run(p, 60.0, 10, |s| {
        if s.t >= 30.0 {
            speeds.push((s.t, s.state.phi_dot));
        }
    })
    .unwrap();
    (stick_slip_period_s(speeds), summary.metrics.bit_stick_fraction)
}

#[test]
fn a_deeper_well_stick_slips_more_slowly_and_to_a_higher_rpm() {
    let periods: Vec<f64> = [2000.0, 4000.0, 6000.0]
        .iter()
        .map(|&d| stick_slip(&horizontal_at(d, 60.0)).0.expect("stick-slip at 60 rpm"))
        .collect();
    assert!(periods[0] < periods[1] && periods[1] < periods[2], "periods {periods:?}");
    // MODEL.md section 9 at 90 rpm: stuck 0 % at 2 000 m, about 20 % at 4 500 m, 25 % at
    // 6 000 m; all smooth at 110 rpm.
    let stuck: Vec<f64> =
        [2000.0, 4500.0, 6000.0].iter().map(|&d| stick_slip(&horizontal_at(d, 90.0)).1).collect();
    println!(
        "stick-slip periods at 60 rpm, 2/4/6 km: {periods:?} s; stuck at 90 rpm, 2/4.5/6 km: {stuck:?}"
    );
    assert!(stuck[0] < 0.01 && stuck[1] > 0.1 && stuck[2] > stuck[1], "stuck {stuck:?}");
    assert!(stick_slip(&horizontal_at(6000.0, 110.0)).1 < 0.01, "smooth at 110 rpm");
}

/// Invariant: on a well, the soft-torque drive matches that pipe's impedance, which the
/// pipe's length does not change (so a deeper well keeps its kp), and the string's own
/// stick-slip frequency (slower with depth); on the default well it is the presets' tuning
/// within half a percent, and without a well it is exactly `DriveTuning::gains`.
#[test]
fn soft_torque_on_a_well_follows_its_pipe_and_its_period() {
    use downhole_model::{DriveTuning, STICK_SLIP_FREQUENCY, stick_slip_frequency};
    let p = Params::default();
    let well_at = |depth: f64| {
        let mut w = Well::default();
        w.set("depth_m", depth).unwrap();
        (w, w.apply(&p).unwrap())
    };
    let presets = DriveTuning::SoftTorque.gains(&p);
    assert_eq!(DriveTuning::SoftTorque.gains_for(&p, None), presets);
    assert_eq!(DriveTuning::Stiff.gains_for(&p, Some(&Well::default())), (5000.0, 1000.0));
    let (w, q) = well_at(3220.0);
    let (kp, ki) = DriveTuning::SoftTorque.gains_for(&q, Some(&w));
    assert_close("kp, default well", kp, presets.0, 5e-3);
    assert_close("ki, default well", ki, presets.1, 5e-3);
    let (w6, q6) = well_at(6000.0);
    let (kp6, ki6) = DriveTuning::SoftTorque.gains_for(&q6, Some(&w6));
    assert_close("kp does not follow the length", kp6, kp, 1e-12);
    // ω_s scales as one over the torsional period: ki as its square.
    let ratio = torsional_period_s(&q) / torsional_period_s(&q6);
    assert_close("ki follows the period", ki6, ki * ratio * ratio, 1e-9);
    assert_close("ω_s of the defaults", stick_slip_frequency(&p), STICK_SLIP_FREQUENCY, 0.0);
    // Z = I_p sqrt(G ρ) of 5 in, 19.5 lb/ft pipe: 1.1877e-5 m⁴ · sqrt(80.77 GPa · 7850).
    assert_close("Z by hand", w.pipe_impedance(&p), 299.0, 2e-3);
    assert_eq!(
        DriveTuning::of_for(&Params { kp: kp6, ki: ki6, ..q6 }, Some(&w6)),
        Some(DriveTuning::SoftTorque)
    );
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "{what}: got {got:e}, want {want:e}");
}

/// A tuning on a well is recognised by both its gains, each within half a percent; a size is
/// a table's only when both its diameters are.
#[test]
fn tunings_and_sizes_are_recognised_by_all_their_numbers() {
    use downhole_model::{DRILL_PIPE_SIZES, DriveTuning, tube_size};
    let mut w = Well::default();
    w.set("depth_m", 5000.0).unwrap();
    let p = w.apply(&Params::default()).unwrap();
    let (kp, ki) = DriveTuning::SoftTorque.gains_for(&p, Some(&w));
    let of = |dkp: f64, dki: f64| {
        DriveTuning::of_for(&Params { kp: kp * dkp, ki: ki * dki, ..p }, Some(&w))
    };
    for (dkp, dki, want) in [
        (1.0, 1.0, Some(DriveTuning::SoftTorque)),
        (1.004, 0.996, Some(DriveTuning::SoftTorque)),
        (0.996, 1.004, Some(DriveTuning::SoftTorque)),
        (1.006, 1.0, None),
        (0.994, 1.0, None),
        (1.0, 1.006, None),
        (1.0, 0.994, None),
    ] {
        assert_eq!(of(dkp, dki), want, "kp × {dkp}, ki × {dki}");
    }
    let five = DRILL_PIPE_SIZES.iter().find(|s| s.grade == "19.50 lb/ft").unwrap();
    assert_eq!(tube_size(&DRILL_PIPE_SIZES, five.od_m, five.id_m), Some(five));
    assert_eq!(tube_size(&DRILL_PIPE_SIZES, five.od_m, 4.1 * 0.0254), None, "the bore too");
    assert_eq!(tube_size(&DRILL_PIPE_SIZES, 5.2 * 0.0254, five.id_m), None, "the OD too");
}
