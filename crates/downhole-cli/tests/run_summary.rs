//! `downhole run --summary` prints one JSON object with the MODEL.md metrics, the state labels
//! (default 30 s run: `stick-slip` and `bit stick-slip`), all parameters, the speed and the
//! integrator's counters (for RK4: steps = duration / dt, 4 evaluations a step).

mod common;
use common::{downhole, stderr, stdout};

#[test]
fn default_30s_summary() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &["run", "--duration", "30", "--every", "1000", "--out", "r.csv", "--summary"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&stdout(&o)).expect("stdout is one JSON object");
    let obj = v.as_object().unwrap();
    for key in [
        "contact_fraction",
        "roll_fraction",
        "fan_span_deg",
        "fan_center_deg",
        "whirl_revs",
        "bit_stick_fraction",
        "ssi",
        "steps_per_second",
        "duration_s",
    ] {
        assert!(obj[key].as_f64().is_some_and(f64::is_finite), "{key}: {:?}", obj.get(key));
    }
    assert_eq!(obj["lateral_state"], "stick-slip");
    assert_eq!(obj["torsional_state"], "bit stick-slip");
    // RK4 at the default dt = 1e-4 s: 30 s is 300 000 steps of 4 right-hand-side evaluations,
    // all accepted, none rejected (a wall-clock speed cannot be checked; these counts can).
    assert_eq!(obj["steps"], 300_000);
    assert!(obj["settled_at_s"].is_null(), "run does not settle by default");
    assert_eq!(obj["duration_s"].as_f64().unwrap(), 30.0);
    assert_eq!(obj["integrator"], "rk4");
    assert_eq!(obj["rtol"], serde_json::Value::Null);
    assert_eq!(obj["rhs_evaluations"], 4 * 300_000);
    assert_eq!(obj["accepted_steps"], 300_000);
    assert_eq!(obj["rejected_steps"], 0);
    let params = obj["params"].as_object().unwrap();
    assert_eq!(params.len(), 33);
    assert_eq!(params["alpha_deg"], 90.0);
    assert_eq!(params["rpm"], 60.0);
    let phases = obj["phase_fractions"].as_object().unwrap();
    let mut keys: Vec<&str> = phases.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        ["creeping", "impact", "off the wall", "resting", "rolling", "sliding", "slipping back"]
    );
    let total: f64 = phases.values().map(|x| x.as_f64().unwrap()).sum();
    assert!((total - 1.0).abs() < 1e-9, "{total}");
    // docs/CLI.md names every key of the summary.
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/CLI.md"))
        .expect("docs/CLI.md readable");
    for key in obj.keys() {
        assert!(
            doc.contains(&format!("`{key}`")),
            "docs/CLI.md does not name the summary key `{key}`"
        );
    }
}

/// `run --settle on` stops once settled: fewer rows and steps, `settled_at_s` set, the states
/// of the full run (a still collar at 0 rpm).
#[test]
fn settled_run_stops_early_and_says_when() {
    let dir = tempfile::tempdir().unwrap();
    let summary = |settle: &str| {
        let args = ["run", "--rpm", "0", "--integrator", "adaptive", "--duration", "30"];
        let extra = ["--every", "1000", "--settle", settle, "--out", "r.csv", "--summary"];
        let o = downhole(dir.path(), &[&args[..], &extra[..]].concat());
        assert!(o.status.success(), "{}", stderr(&o));
        let rows = std::fs::read_to_string(dir.path().join("r.csv")).unwrap().lines().count();
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        (v, rows)
    };
    let (off, off_rows) = summary("off");
    let (on, on_rows) = summary("on");
    let t = on["settled_at_s"].as_f64().expect("settled");
    assert!(t < 10.0 && on["duration_s"].as_f64().unwrap() < 10.0, "{on}");
    assert!(off["settled_at_s"].is_null() && off["duration_s"] == 30.0, "{off}");
    assert!(on_rows < off_rows / 3, "{on_rows} rows, {off_rows} at full length");
    assert_eq!(on["lateral_state"], off["lateral_state"]);
    assert_eq!(on["torsional_state"], off["torsional_state"]);
}
