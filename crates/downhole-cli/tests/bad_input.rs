//! Bad input exits 2 with one `error: ...` line naming the key, value and range, and leaves
//! no output file (nor temporary file) behind.

mod common;
use common::{downhole, entries, stderr};
use std::path::Path;

/// Run `args` in an empty directory; assert exit 2, a one-line error containing every
/// `needles` string, and an empty directory afterwards.
fn rejects(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    let o = downhole(dir.path(), args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?}: stdout not empty");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err} lacks {n:?}");
    }
    assert!(entries(dir.path()).is_empty(), "{args:?}: left {:?}", entries(dir.path()));
}

fn run(extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> =
        ["run", "--duration", "0.1", "--out", "o.csv"].map(String::from).to_vec();
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn rejects_run(extra: &[&str], needles: &[&str]) {
    let args = run(extra);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    rejects(&args, needles);
}

#[test]
fn bad_parameter_values() {
    rejects_run(&["--set", "rpm=nan"], &["'rpm'", "NaN", "0 to 300 rpm"]);
    rejects_run(&["--set", "rpm=inf"], &["'rpm'", "inf", "0 to 300 rpm"]);
    rejects_run(&["--set", "rpm=-inf"], &["'rpm'", "0 to 300 rpm"]);
    rejects_run(&["--set", "rpm=fast"], &["'rpm'", "fast", "0 to 300 rpm"]);
    rejects_run(&["--rpm", "999"], &["'rpm'", "999", "0 to 300 rpm"]);
    rejects_run(&["--alpha", "-5"], &["'alpha_deg'", "-5", "0 to 90 deg"]);
    rejects_run(&["--wob", "500"], &["'wob_kn'", "500", "0 to 400 kN"]);
    rejects_run(&["--set", "dt=1"], &["'dt'", "1e-6 to 0.001 s"]);
    rejects_run(&["--set", "bogus=1"], &["'bogus'", "known parameters", "alpha_deg"]);
    rejects_run(&["--set", "rpm"], &["'rpm'", "NAME=VALUE"]);
    rejects_run(&["--set", "hole_d=0.15"], &["collar_od", "hole_d", "0.15"]);
    rejects_run(&["--preset", "nope"], &["'nope'", "horizontal"]);
}

#[test]
fn bad_options() {
    rejects(&["run", "--duration", "0", "--out", "o.csv"], &["--duration", "0"]);
    rejects(&["run", "--duration", "nan", "--out", "o.csv"], &["--duration", "NaN"]);
    rejects(&["run", "--every", "0", "--out", "o.csv"], &["--every"]);
    rejects(&["run", "--every", "-3", "--out", "o.csv"], &["--every"]);
    rejects(&["run", "--bogus", "--out", "o.csv"], &["--bogus"]);
    rejects(&["run", "--settle", "maybe", "--out", "o.csv"], &["--settle", "'maybe'", "on, off"]);
    rejects(
        &["sweep", "--map", "alpha_rpm", "--settle", "yes", "--out", "m.csv"],
        &["--settle", "'yes'", "on, off"],
    );
    rejects(&["frobnicate"], &["frobnicate"]);
    rejects(&["run", "--duration", "1"], &["--out"]);
    rejects(&["run", "--out", "no/such/dir/o.csv"], &["no/such/dir"]);
}

fn sweep(x: &str) -> [String; 9] {
    ["sweep", "--x", x, "--y", "rpm=60:60:10", "--duration", "1", "--out", "m.csv"]
        .map(String::from)
}

fn rejects_sweep_x(x: &str, needles: &[&str]) {
    let args = sweep(x);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    rejects(&args, needles);
}

#[test]
fn malformed_grids() {
    rejects_sweep_x("alpha_deg=0:90", &["'alpha_deg'", "0:90", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=0:90:0", &["'alpha_deg'", "= 0", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=0:90:-10", &["'alpha_deg'", "-10", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=90:0:10", &["'alpha_deg'", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=0:120:30", &["'alpha_deg'", "120", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=0:nan:30", &["'alpha_deg'", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg=a:90:30", &["'alpha_deg'", "'a'", "0 to 90 deg"]);
    rejects_sweep_x("alpha_deg", &["alpha_deg", "NAME=START:END:STEP"]);
    rejects_sweep_x("bogus=0:1:1", &["'bogus'", "known parameters"]);
    rejects_sweep_x("rpm=0:100:50", &["rpm", "both"]);
    // A grid value that breaks a relation is caught before anything is integrated.
    rejects(
        &[
            "sweep",
            "--x",
            "hole_d=0.17:0.2:0.01",
            "--y",
            "collar_od=0.16:0.17:0.01",
            "--out",
            "m.csv",
        ],
        &["collar_od", "hole_d"],
    );
}

/// Write `text` to `name` in a fresh directory (not the output one) and run with it.
fn rejects_scenario(name: &str, text: &str, needles: &[&str]) {
    let src = tempfile::tempdir().expect("temp dir");
    let path = src.path().join(name);
    std::fs::write(&path, text).expect("scenario written");
    let path = path.to_str().expect("utf-8 path").to_owned();
    let mut all = vec![name];
    all.extend_from_slice(needles);
    rejects_run(&["--scenario", &path], &all);
}

#[test]
fn bad_scenario_files() {
    rejects_scenario("unknown.toml", "rpm = 60\nbogus = 1\n", &["'bogus'", "known parameters"]);
    rejects_scenario("type.toml", "rpm = \"fast\"\n", &["'rpm'", "fast", "0 to 300 rpm"]);
    rejects_scenario("range.toml", "alpha_deg = 95\n", &["'alpha_deg'", "95", "0 to 90 deg"]);
    rejects_scenario("nan.toml", "rpm = nan\n", &["'rpm'", "NaN", "0 to 300 rpm"]);
    rejects_scenario("table.toml", "[rpm]\nvalue = 3\n", &["'rpm'", "0 to 300 rpm"]);
    rejects_scenario("syntax.toml", "rpm = \n", &["TOML syntax error", "line 1"]);
    rejects_scenario("preset.toml", "preset = \"nope\"\n", &["'nope'", "horizontal"]);
    rejects_scenario("unknown.json", r#"{"bogus": 1}"#, &["'bogus'", "known parameters"]);
    rejects_scenario("type.json", r#"{"rpm": [60]}"#, &["'rpm'", "[60]", "0 to 300 rpm"]);
    rejects_scenario("range.json", r#"{"wob_kn": 1000}"#, &["'wob_kn'", "1000", "0 to 400 kN"]);
    rejects_scenario("syntax.json", r#"{"rpm": 60,"#, &["JSON syntax error"]);
    rejects_scenario("array.json", "[1, 2]", &["one object"]);
    rejects_scenario("scenario.yaml", "rpm: 60\n", &[".toml or .json"]);
    rejects_run(&["--scenario", "missing.toml"], &["missing.toml", "cannot read"]);
}

#[test]
fn error_on_existing_output_keeps_it() {
    // A rejected run must not clobber an existing output file either.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.csv");
    std::fs::write(&out, "old").unwrap();
    let o = downhole(dir.path(), &["run", "--set", "rpm=nan", "--out", "o.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(Path::new(&out)).unwrap(), "old");
    assert_eq!(entries(dir.path()), ["o.csv"]);
}
