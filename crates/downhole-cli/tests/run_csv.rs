//! `downhole run` writes the exact CSV header and one row every `--every` steps from t = 0.

mod common;
use common::{downhole, entries, read_csv, stderr};

#[test]
fn header_row_count_and_times() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), &["run", "--duration", "1", "--every", "100", "--out", "run.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(entries(dir.path()), ["run.csv"], "only the output file, no temp file left");
    let text = std::fs::read_to_string(dir.path().join("run.csv")).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "t,x,y,phi,theta,vx,vy,phi_dot,theta_dot,xi,normal_force,slip_velocity,string_torque,\
         bit_torque,wall_torque,motor_torque"
    );
    let (header, rows) = read_csv(&dir.path().join("run.csv"));
    assert_eq!(header.len(), 16);
    // dt = 1e-4 s, every 100 steps: rows at 0, 0.01, ..., 1.0.
    assert_eq!(rows.len(), 101);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 16);
        let t: f64 = row[0].parse().unwrap();
        assert!((t - k as f64 * 0.01).abs() < 1e-9, "row {k}: t = {t}");
        for field in row {
            assert!(field.parse::<f64>().unwrap().is_finite(), "row {k}: {field}");
        }
    }
    // The initial state is all zeros.
    assert!(rows[0][1..10].iter().all(|f| f.parse::<f64>().unwrap() == 0.0));
}

#[test]
fn default_every_is_ten_steps() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), &["run", "--duration", "0.1", "--out", "run.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, rows) = read_csv(&dir.path().join("run.csv"));
    assert_eq!(rows.len(), 101); // 1000 steps / 10 + the row at t = 0
}
