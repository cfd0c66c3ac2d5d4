//! A diverging `downhole run` exits 3 with a clear message and keeps the rows written before
//! the failure.

mod common;
use common::{downhole, entries, read_csv, stderr};

#[test]
fn divergence_exits_3_and_keeps_rows() {
    let dir = tempfile::tempdir().unwrap();
    // A wall too soft for the collar's weight: the penetration passes the clearance.
    let o =
        downhole(dir.path(), &["run", "--set", "k_wall=1e5", "--duration", "2", "--out", "o.csv"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: integration diverged at t = "), "{err}");
    assert_eq!(entries(dir.path()), ["o.csv"], "no temp file left");
    let (header, rows) = read_csv(&dir.path().join("o.csv"));
    assert_eq!(header.len(), 16);
    assert!(!rows.is_empty() && rows.len() < 2001, "{} rows", rows.len());
    assert!(err.contains(&format!("the {} rows", rows.len())), "{err}");
}
