//! `downhole sweep --shard K/N`: the shards' rows, concatenated in shard order under one
//! header, are byte for byte the unsharded sweep; bad `--shard` values exit 2 and leave
//! nothing behind.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::{downhole, entries, stderr};

const GRID: [&str; 7] =
    ["sweep", "--x", "alpha_deg=0:90:45", "--y", "rpm=60:120:30", "--duration", "0.5"];

fn sweep(dir: &std::path::Path, extra: &[&str]) {
    let o = downhole(dir, &[&GRID[..], extra].concat());
    assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
}

#[test]
fn union_of_shards_is_the_unsharded_sweep() {
    let dir = tempfile::tempdir().unwrap();
    sweep(dir.path(), &["--out", "full.csv"]);
    let full = std::fs::read_to_string(dir.path().join("full.csv")).unwrap();
    let mut full_lines = full.lines();
    let header = full_lines.next().unwrap();
    let full_rows: Vec<&str> = full_lines.collect();
    assert_eq!(full_rows.len(), 9);

    // N = 3 divides the 9 cells; N = 4 does not; N = 12 leaves three shards empty.
    for n in [1usize, 3, 4, 12] {
        let mut merged = String::new();
        let mut rows = Vec::new();
        for k in 1..=n {
            let name = format!("map.{k}.csv");
            sweep(dir.path(), &["--shard", &format!("{k}/{n}"), "--out", &name]);
            let text = std::fs::read_to_string(dir.path().join(&name)).unwrap();
            let mut lines = text.lines();
            assert_eq!(lines.next(), Some(header), "shard {k}/{n} has the full header");
            let shard_rows: Vec<String> = lines.map(str::to_owned).collect();
            // Contiguous blocks of nearly equal size.
            assert!(shard_rows.len() <= 9 / n + 1, "shard {k}/{n}: {} rows", shard_rows.len());
            if k == 1 {
                merged.push_str(text.lines().next().unwrap());
                merged.push('\n');
            }
            for r in text.lines().skip(1) {
                merged.push_str(r);
                merged.push('\n');
            }
            rows.extend(shard_rows);
        }
        // Cell for cell: exact string equality of every row, in order.
        assert_eq!(rows, full_rows, "N = {n}");
        // And the documented merge rebuilds the file byte for byte.
        assert_eq!(merged, full, "N = {n}");
    }
}

#[test]
fn merge_one_liner_rebuilds_the_map() {
    let dir = tempfile::tempdir().unwrap();
    sweep(dir.path(), &["--out", "full.csv"]);
    for k in 1..=3 {
        sweep(dir.path(), &["--shard", &format!("{k}/3"), "--out", &format!("map.{k}.csv")]);
    }
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg(
            "{ head -n 1 map.1.csv; for k in $(seq 3); do tail -n +2 map.$k.csv; done; } > map.csv",
        )
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(dir.path().join("map.csv")).unwrap(),
        std::fs::read(dir.path().join("full.csv")).unwrap()
    );
}

fn rejects(extra: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), &[&GRID[..], extra, &["--out", "m.csv"]].concat());
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{extra:?}: not one line: {err}");
    assert!(err.starts_with("error: "), "{extra:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{extra:?}: {err} lacks {n:?}");
    }
    assert!(entries(dir.path()).is_empty(), "{extra:?}: left {:?}", entries(dir.path()));
}

#[test]
fn bad_shards_are_rejected() {
    rejects(&["--shard", "0/3"], &["--shard '0/3'", "K = 0", "1 to N = 3", "K/N"]);
    rejects(&["--shard", "4/3"], &["--shard '4/3'", "K = 4", "1 to N = 3"]);
    rejects(&["--shard", "1/0"], &["--shard '1/0'", "N = 0", "K/N"]);
    rejects(&["--shard", "0/0"], &["--shard '0/0'", "N = 0"]);
    rejects(&["--shard", "3"], &["--shard '3'", "K/N"]);
    rejects(&["--shard", "a/3"], &["--shard 'a/3'", "'a'", "K/N"]);
    rejects(&["--shard", "-1/3"], &["--shard '-1/3'", "K/N"]);
    rejects(&["--shard", "1.5/3"], &["--shard '1.5/3'", "K/N"]);
    rejects(&["--shard", ""], &["--shard ''", "K/N"]);
    rejects(&["--shard", "1/3", "--png", "m.png"], &["--png", "--shard", "whole map"]);
}
