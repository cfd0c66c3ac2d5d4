//! A well in a driller's words, on the command line and in scenario files: `--set depth_m=…`,
//! a TOML `[well]` table and a JSON `"well"` object give the same `k_tors` and `j_bha`
//! (MODEL.md section 9) and the summary reports the well and the period; one source that sets
//! the string both by hand and by a well is refused naming both keys; a later hand value
//! makes a custom string; every bad well value is one line naming the key, and no output file
//! is left behind.

mod common;
use common::{downhole, entries, stderr, stdout};
use serde_json::Value;

/// `downhole run --summary` of 1 s with `args` in `dir`: the summary, or the error.
fn summary(dir: &std::path::Path, args: &[&str]) -> Result<Value, (i32, String)> {
    let mut all = vec!["run", "--duration", "1", "--every", "1000", "--out", "r.csv", "--summary"];
    all.extend_from_slice(args);
    let o = downhole(dir, &all);
    if o.status.success() {
        Ok(serde_json::from_str(&stdout(&o)).expect("one JSON object"))
    } else {
        Err((o.status.code().unwrap_or(-1), stderr(&o)))
    }
}

#[test]
fn the_command_line_and_both_file_formats_give_the_same_string() {
    let dir = tempfile::tempdir().unwrap();
    let by_set =
        summary(dir.path(), &["--set", "depth_m=4500", "--set", "bha_length_m=150"]).expect("runs");
    std::fs::write(
        dir.path().join("w.toml"),
        "rpm = 60\n[well]\ndepth_m = 4500\nbha_length_m = 150\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("w.json"),
        r#"{"well": {"depth_m": 4500, "bha_length_m": 150}}"#,
    )
    .unwrap();
    let by_toml = summary(dir.path(), &["--scenario", "w.toml"]).expect("runs");
    let by_json = summary(dir.path(), &["--scenario", "w.json"]).expect("runs");
    for v in [&by_toml, &by_json] {
        assert_eq!(v["params"], by_set["params"]);
        assert_eq!(v["well"], by_set["well"]);
    }
    let well = &by_set["well"];
    assert_eq!(
        (well["depth_m"].as_f64(), well["bha_length_m"].as_f64()),
        (Some(4500.0), Some(150.0))
    );
    assert_eq!(well["pipe_od_m"].as_f64(), Some(0.127), "the default pipe");
    // Section 9's formula by hand: k = G J_p / L_p with the default 5 in pipe.
    let g = 210e9 / 2.6;
    let jp = std::f64::consts::PI * (0.127f64.powi(4) - (4.276f64 * 0.0254).powi(4)) / 32.0;
    let k = by_set["params"]["k_tors"].as_f64().unwrap();
    assert!((k - g * jp / 4350.0).abs() < 1e-9 * k, "k_tors {k}");
    let period = by_set["torsional_period_s"].as_f64().unwrap();
    let default = summary(dir.path(), &[]).expect("runs");
    assert!(default["well"].is_null(), "no well given: the string's own parameters");
    assert!(period > default["torsional_period_s"].as_f64().unwrap(), "deeper, slower");
}

#[test]
fn one_source_sets_the_string_by_hand_or_by_a_well_not_both() {
    let dir = tempfile::tempdir().unwrap();
    let (code, e) = summary(dir.path(), &["--set", "k_tors=300", "--set", "depth_m=4000"])
        .expect_err("both on one command line");
    assert_eq!(code, 2);
    assert!(e.contains("'k_tors'") && e.contains("'depth_m'"), "{e}");
    std::fs::write(dir.path().join("both.toml"), "j_bha = 250\n[well]\npipe_od_m = 0.14\n")
        .unwrap();
    let (_, e) = summary(dir.path(), &["--scenario", "both.toml"]).expect_err("both in one file");
    assert!(e.contains("'j_bha'") && e.contains("'pipe_od_m'"), "{e}");
    // A preset, or a file's well, followed by a hand value: allowed, a custom string.
    let v = summary(dir.path(), &["--preset", "horizontal", "--set", "k_tors=250"]).expect("runs");
    assert_eq!(v["params"]["k_tors"].as_f64(), Some(250.0));
    std::fs::write(dir.path().join("w.toml"), "[well]\ndepth_m = 5000\n").unwrap();
    let by_well = summary(dir.path(), &["--scenario", "w.toml"]).expect("runs");
    let v = summary(dir.path(), &["--scenario", "w.toml", "--set", "k_tors=250"]).expect("runs");
    assert_eq!(v["params"]["k_tors"].as_f64(), Some(250.0));
    assert_eq!(v["params"]["j_bha"], by_well["params"]["j_bha"], "the other stays the well's");
    assert!(v["well"].is_null(), "a custom string has no well");
    // The well is checked even when a later hand value overrides it.
    std::fs::write(dir.path().join("bad.toml"), "[well]\ndepth_m = 800\nbha_length_m = 900\n")
        .unwrap();
    let (_, e) = summary(dir.path(), &["--scenario", "bad.toml", "--set", "k_tors=250"])
        .expect_err("a bad well");
    assert!(e.contains("bha_length_m < depth_m") && e.contains("bad.toml"), "{e}");
    assert_eq!(
        entries(dir.path()),
        ["bad.toml", "both.toml", "r.csv", "w.toml"],
        "no file from a refusal"
    );
}

#[test]
fn a_bad_well_is_one_line_naming_the_key_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("not_a_table.toml"), "well = 3\n").unwrap();
    std::fs::write(dir.path().join("unknown.json"), r#"{"well": {"depth": 4000}}"#).unwrap();
    std::fs::write(dir.path().join("text.toml"), "[well]\ndepth_m = \"deep\"\n").unwrap();
    // 1 m of 8 in pipe is far too stiff for the model: named by the well's keys and values.
    let stiff: &[&str] = &[
        "--set",
        "pipe_od_m=0.2",
        "--set",
        "pipe_id_m=0.1",
        "--set",
        "depth_m=600",
        "--set",
        "bha_length_m=599",
    ];
    let cases: [(&[&str], &[&str]); 8] = [
        (stiff, &["depth_m = 600", "bha_length_m = 599", "'k_tors'", "1 to 1e6"]),
        (&["--set", "depth_m=9000"], &["'depth_m' = 9000", "500 to 8000 m"]),
        (&["--set", "depth_m=deep"], &["'depth_m' = 'deep'", "not a number", "500 to 8000 m"]),
        (&["--set", "depth_m=600", "--set", "bha_length_m=700"], &["bha_length_m < depth_m"]),
        (&["--set", "pipe_id_m=0.15"], &["pipe_id_m < pipe_od_m"]),
        (&["--scenario", "not_a_table.toml"], &["'well' = 3 must be a table", "depth_m"]),
        (&["--scenario", "unknown.json"], &["unknown well key 'depth'", "bha_length_m"]),
        (&["--scenario", "text.toml"], &["'depth_m' = \"deep\" is not a number", "500 to 8000 m"]),
    ];
    for (args, says) in cases {
        let (code, e) = summary(dir.path(), args).expect_err("refused");
        assert_eq!(code, 2, "{args:?}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
        for s in says {
            assert!(e.contains(s), "{args:?}: '{e}' lacks '{s}'");
        }
    }
    assert!(!entries(dir.path()).iter().any(|f| f.ends_with(".csv")), "no partial CSV");
}
