//! Parameter precedence: defaults < --preset < scenario file (its `preset` key first) <
//! --set (in order) < --alpha/--rpm/--wob; sweep axes override everything.

mod common;
use common::{downhole, read_csv, stderr, stdout};
use std::path::Path;

/// Run a 10 ms scenario with `args` and return its `params` object.
fn params(dir: &Path, args: &[&str]) -> serde_json::Map<String, serde_json::Value> {
    let mut all = vec!["run", "--duration", "0.01", "--out", "o.csv", "--summary"];
    all.extend_from_slice(args);
    let o = downhole(dir, &all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON summary");
    v["params"].as_object().expect("params object").clone()
}

#[test]
fn layers_override_in_order() {
    let dir = tempfile::tempdir().unwrap();
    let sc = dir.path().join("s.toml");
    std::fs::write(&sc, "alpha_deg = 60\nrpm = 80\nwob_kn = 50\nmu_s = 0.6\n").unwrap();
    let sc = sc.to_str().unwrap();

    let p = params(dir.path(), &[]);
    assert_eq!((p["alpha_deg"].as_f64(), p["rpm"].as_f64()), (Some(90.0), Some(60.0)));

    // Preset alone: smooth is 150 rpm, 60 kN.
    let p = params(dir.path(), &["--preset", "smooth"]);
    assert_eq!((p["rpm"].as_f64(), p["wob_kn"].as_f64()), (Some(150.0), Some(60.0)));

    // Scenario beats preset.
    let p = params(dir.path(), &["--preset", "smooth", "--scenario", sc]);
    assert_eq!(p["rpm"].as_f64(), Some(80.0));
    assert_eq!(p["alpha_deg"].as_f64(), Some(60.0));

    // --set beats scenario; the last --set wins.
    let p = params(
        dir.path(),
        &["--scenario", sc, "--set", "rpm=90", "--set", "rpm=95", "--set", "wob_kn=70"],
    );
    assert_eq!((p["rpm"].as_f64(), p["wob_kn"].as_f64()), (Some(95.0), Some(70.0)));
    assert_eq!(p["mu_s"].as_f64(), Some(0.6));

    // Shorthands beat --set, wherever they appear on the line.
    let p = params(
        dir.path(),
        &[
            "--wob",
            "75",
            "--scenario",
            sc,
            "--set",
            "wob_kn=70",
            "--set",
            "alpha_deg=30",
            "--alpha",
            "45",
        ],
    );
    assert_eq!((p["wob_kn"].as_f64(), p["alpha_deg"].as_f64()), (Some(75.0), Some(45.0)));
    assert_eq!(p["rpm"].as_f64(), Some(80.0));
}

#[test]
fn scenario_preset_key_is_applied_before_its_values() {
    let dir = tempfile::tempdir().unwrap();
    let sc = dir.path().join("s.json");
    // The preset key comes last in the file but is still applied first.
    std::fs::write(&sc, r#"{"rpm": 100, "preset": "smooth"}"#).unwrap();
    let p = params(dir.path(), &["--preset", "vertical", "--scenario", sc.to_str().unwrap()]);
    assert_eq!(p["rpm"].as_f64(), Some(100.0)); // file value beats its preset
    assert_eq!(p["wob_kn"].as_f64(), Some(60.0)); // from the file's preset (smooth)
    assert_eq!(p["alpha_deg"].as_f64(), Some(90.0)); // smooth overrides vertical's 0
}

#[test]
fn relations_are_checked_after_all_layers() {
    // Each value alone would break collar_od < hole_d against the other's default.
    let dir = tempfile::tempdir().unwrap();
    let p = params(dir.path(), &["--set", "collar_od=0.25", "--set", "hole_d=0.3"]);
    assert_eq!((p["collar_od"].as_f64(), p["hole_d"].as_f64()), (Some(0.25), Some(0.3)));
}

#[test]
fn sweep_axes_override_set() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &[
            "sweep",
            "--x",
            "rpm=100:100:1",
            "--y",
            "alpha_deg=0:0:1",
            "--set",
            "rpm=60",
            "--duration",
            "0.1",
            "--out",
            "m.csv",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, rows) = read_csv(&dir.path().join("m.csv"));
    assert_eq!(rows[0][0], "100");
}
