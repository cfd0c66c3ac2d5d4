//! `--integrator rk4|adaptive|bdf` and `--rtol`: defaults (rk4 for `run`, adaptive for `sweep`),
//! the summary's integrator fields, rows at t = k·every·dt with either integrator, and bad
//! values rejected with exit 2 and nothing written.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::{downhole, entries, read_csv, stderr, stdout};
use std::path::Path;

fn run_json(dir: &Path, extra: &[&str]) -> serde_json::Value {
    let args = [&["run", "--preset", "horizontal", "--duration", "2", "--summary"][..], extra];
    let o = downhole(dir, &args.concat());
    assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn run_defaults_to_rk4_and_reports_the_integrator() {
    let dir = tempfile::tempdir().unwrap();
    let j = run_json(dir.path(), &["--out", "rk4.csv"]);
    assert_eq!(j["integrator"], "rk4");
    assert!(j["rtol"].is_null());
    assert_eq!(j["steps"], 20_000);
    assert_eq!(j["rhs_evaluations"], 80_000);
    assert_eq!(j["rejected_steps"], 0);

    let j = run_json(dir.path(), &["--integrator", "adaptive", "--out", "a.csv"]);
    assert_eq!(j["integrator"], "adaptive");
    assert_eq!(j["rtol"], 1e-6);
    let evals = j["rhs_evaluations"].as_u64().unwrap();
    assert!(evals > 0 && evals < 80_000, "{evals}");
    assert!(j["accepted_steps"].as_u64().unwrap() > 0);

    let j = run_json(dir.path(), &["--integrator", "adaptive", "--rtol", "1e-8", "--out", "b.csv"]);
    assert_eq!(j["rtol"], 1e-8);
    assert!(j["rhs_evaluations"].as_u64().unwrap() > evals, "tighter tolerance, more work");
    let j = run_json(dir.path(), &["--integrator", "rk4", "--out", "c.csv"]);
    assert_eq!(j["integrator"], "rk4");

    // BDF steps over the stiff bit-friction mode: fewer evaluations than Dormand-Prince.
    let j = run_json(dir.path(), &["--integrator", "bdf", "--out", "d.csv"]);
    assert_eq!(j["integrator"], "bdf");
    assert_eq!(j["rtol"], 1e-6);
    let bdf_evals = j["rhs_evaluations"].as_u64().unwrap();
    assert!(bdf_evals > 0 && bdf_evals < evals, "bdf {bdf_evals}, adaptive {evals}");
}

#[test]
fn adaptive_rows_sit_on_the_rk4_grid() {
    let dir = tempfile::tempdir().unwrap();
    let common = ["run", "--preset", "horizontal", "--duration", "2", "--every", "7"];
    for (name, extra) in [
        ("rk4.csv", &[][..]),
        ("a.csv", &["--integrator", "adaptive"][..]),
        ("b.csv", &["--integrator", "bdf"][..]),
    ] {
        let o = downhole(dir.path(), &[&common[..], extra, &["--out", name]].concat());
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let (h1, rk4) = read_csv(&dir.path().join("rk4.csv"));
    for other in ["a.csv", "b.csv"] {
        let (h2, ad) = read_csv(&dir.path().join(other));
        assert_eq!(h1, h2);
        rows_on_the_grid(&rk4, &ad);
    }
}

fn rows_on_the_grid(rk4: &[Vec<String>], ad: &[Vec<String>]) {
    assert_eq!(rk4.len(), ad.len());
    assert_eq!(rk4.len(), 20_000 / 7 + 1);
    let dt = 1e-4;
    for (k, (a, b)) in rk4.iter().zip(ad).enumerate() {
        // Same time stamps, bit for bit, at t = k * every * dt.
        assert_eq!(a[0], b[0], "row {k}");
        let t: f64 = b[0].parse().unwrap();
        assert!((t - (k * 7) as f64 * dt).abs() < 1e-12, "row {k}: t = {t}");
        // Top-drive-driven spin agrees closely (phi_dot, rad/s).
        let (pa, pb): (f64, f64) = (a[7].parse().unwrap(), b[7].parse().unwrap());
        assert!((pa - pb).abs() < 1e-2 * pa.abs().max(1.0), "row {k}: {pa} vs {pb}");
    }
}

#[test]
fn sweep_defaults_to_adaptive() {
    let dir = tempfile::tempdir().unwrap();
    let grid = ["sweep", "--x", "alpha_deg=0:90:90", "--y", "rpm=60:60:10", "--duration", "1"];
    for (name, extra) in [
        ("default.csv", &[][..]),
        ("adaptive.csv", &["--integrator", "adaptive", "--rtol", "1e-6"][..]),
        ("loose.csv", &["--rtol", "1e-3"][..]),
        ("rk4.csv", &["--integrator", "rk4"][..]),
    ] {
        let o = downhole(dir.path(), &[&grid[..], extra, &["--out", name]].concat());
        assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
    }
    let read = |n: &str| std::fs::read_to_string(dir.path().join(n)).unwrap();
    assert_eq!(read("default.csv"), read("adaptive.csv"));
    assert_ne!(read("default.csv"), read("rk4.csv"));
    assert_ne!(read("default.csv"), read("loose.csv"));
    // Same states either way on this easy grid.
    let states = |n: &str| {
        read_csv(&dir.path().join(n)).1.iter().map(|r| r[9..].to_vec()).collect::<Vec<_>>()
    };
    assert_eq!(states("default.csv"), states("rk4.csv"));
}

fn rejects(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err} lacks {n:?}");
    }
    assert!(entries(dir.path()).is_empty(), "{args:?}: left {:?}", entries(dir.path()));
}

#[test]
fn bad_integrator_options() {
    let run = ["run", "--duration", "0.1", "--out", "o.csv", "--integrator", "adaptive"];
    for bad in ["0", "1e-11", "0.1", "-1e-6", "nan", "inf", "tight"] {
        rejects(&[&run[..], &["--rtol", bad]].concat(), &["--rtol", bad, "1e-10 to 1e-2"]);
    }
    let sweep = ["sweep", "--x", "alpha_deg=0:90:90", "--y", "rpm=60:60:10", "--out", "m.csv"];
    rejects(&[&sweep[..], &["--rtol", "1"]].concat(), &["--rtol", "= 1 ", "1e-10 to 1e-2"]);
    rejects(&[&sweep[..], &["--integrator", "rk4", "--rtol", "1e-6"]].concat(), &["--rtol", "rk4"]);
    // `run` defaults to rk4, so a tolerance alone is a mistake.
    rejects(
        &["run", "--duration", "0.1", "--out", "o.csv", "--rtol", "1e-6"],
        &["--rtol", "adaptive"],
    );
    rejects(
        &["run", "--duration", "0.1", "--out", "o.csv", "--integrator", "euler"],
        &["euler", "rk4, adaptive, bdf"],
    );
    rejects(&[&sweep[..], &["--integrator", "dopri"]].concat(), &["dopri", "rk4, adaptive, bdf"]);
    let bdf = ["run", "--duration", "0.1", "--out", "o.csv", "--integrator", "bdf"];
    rejects(&[&bdf[..], &["--rtol", "1e-12"]].concat(), &["--rtol", "1e-12", "1e-10 to 1e-2"]);
}
