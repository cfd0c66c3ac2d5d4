//! `downhole stability` prints the critical speed of steady drilling as JSON, and
//! `downhole run --start steady` starts from that equilibrium: at the default 60 rpm, above
//! the critical speed, a run from rest falls into stick-slip and one from steady drilling
//! stays smooth (hysteresis, MODEL.md section 7).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use common::{downhole, stderr, stdout};

fn json(args: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn the_critical_speed_and_the_set_point_verdict() {
    let d = json(&["stability"]);
    let c = d["critical_rpm"].as_f64().unwrap();
    assert!((30.0..50.0).contains(&c), "{c}");
    assert_eq!(d["stable_at_set_point"], true, "60 rpm is above Ω_c");
    assert!(d["growth_rate_per_s"].as_f64().unwrap() < 0.0);
    assert_eq!(d["eigenvalues"].as_array().unwrap().len(), 4);
    assert_eq!(d["drive"], "stiff");
    let soft = d["other_drive_critical_rpm"].as_f64().unwrap();
    assert!((soft - c).abs() < 0.15 * c, "soft {soft} vs stiff {c}");
    // Below the critical speed steady drilling is unstable.
    let d = json(&["stability", "--rpm", "30"]);
    assert_eq!(d["stable_at_set_point"], false);
    assert!(d["growth_rate_per_s"].as_f64().unwrap() > 0.0);
    // More WOB, a higher critical speed; no WOB, no critical speed.
    let high = json(&["stability", "--wob", "200"])["critical_rpm"].as_f64().unwrap();
    assert!(high > c, "{high} vs {c}");
    let none = json(&["stability", "--wob", "0"]);
    assert!(none["critical_rpm"].is_null());
    assert_eq!(none["critical_note"], "stable at every speed from 0.5 rpm");
    assert_eq!(json(&["stability", "--preset", "soft_torque"])["drive"], "soft torque");
}

#[test]
fn bad_input_names_the_key_and_nothing_is_printed() {
    let dir = tempfile::tempdir().unwrap();
    for (args, want) in [
        (&["stability", "--wob", "abc"][..], "'wob_kn'"),
        (&["stability", "--set", "kp=0", "--set", "ki=0"][..], "no steady drilling"),
        (
            &["run", "--start", "steady", "--set", "kp=0", "--set", "ki=0", "--out", "x.csv"][..],
            "--start steady",
        ),
    ] {
        let o = downhole(dir.path(), args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
    assert!(!dir.path().join("x.csv").exists());
}

#[test]
fn from_rest_stick_slip_from_steady_drilling_smooth_at_the_same_setting() {
    let summary = |start: &str| {
        json(&[
            "run",
            "--start",
            start,
            "--duration",
            "60",
            "--every",
            "100000",
            "--out",
            "r.csv",
            "--summary",
        ])
    };
    let (rest, steady) = (summary("rest"), summary("steady"));
    assert_eq!((rest["start"].as_str(), steady["start"].as_str()), (Some("rest"), Some("steady")));
    assert_eq!(rest["torsional_state"], "bit stick-slip");
    assert!(rest["bit_stick_fraction"].as_f64().unwrap() > 0.2);
    assert_eq!(steady["torsional_state"], "smooth");
    assert_eq!(steady["bit_stick_fraction"].as_f64(), Some(0.0));
}
