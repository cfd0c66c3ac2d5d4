//! `downhole sweep` writes one row per cell (y outer, x inner) with the swept parameters, the
//! MODEL.md metrics and the state labels; results do not depend on the thread count; a
//! diverged cell gets empty metrics and the state `diverged`.

mod common;
use common::{downhole, entries, read_csv, stderr};

const HEADER: [&str; 9] = [
    "contact_fraction",
    "roll_fraction",
    "fan_span_deg",
    "fan_center_deg",
    "whirl_revs",
    "bit_stick_fraction",
    "ssi",
    "lateral_state",
    "torsional_state",
];

#[test]
fn tiny_grid_columns_rows_and_states() {
    let dir = tempfile::tempdir().unwrap();
    // 10 s: the bit breaks free of its start-up stick after about 3.4 s, so the second half
    // turns (in 4 s it would still be at rest).
    let args = ["sweep", "--x", "alpha_deg=0:90:90", "--y", "rpm=60:60:10", "--duration", "10"];
    let o = downhole(dir.path(), &[&args[..], &["--out", "map.csv"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(entries(dir.path()), ["map.csv"]);
    let (header, rows) = read_csv(&dir.path().join("map.csv"));
    let mut expected = vec!["alpha_deg", "rpm"];
    expected.extend(HEADER);
    assert_eq!(header, expected);
    assert_eq!(rows.len(), 2);
    assert_eq!((rows[0][0].as_str(), rows[0][1].as_str()), ("0", "60"));
    assert_eq!((rows[1][0].as_str(), rows[1][1].as_str()), ("90", "60"));
    // Vertical well: off the wall. Horizontal: on the wall.
    assert_eq!(rows[0][9], "pure rotation");
    assert_eq!(rows[0][2].parse::<f64>().unwrap(), 0.0);
    assert!(rows[1][2].parse::<f64>().unwrap() > 0.9);
    assert_ne!(rows[1][9], "pure rotation");
    for row in &rows {
        assert_eq!(row[10], "bit stick-slip");
    }

    // Same bits with one thread: the order and the values do not depend on scheduling.
    let o = downhole(dir.path(), &[&args[..], &["--jobs", "1", "--out", "map1.csv"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(dir.path().join("map.csv")).unwrap(),
        std::fs::read(dir.path().join("map1.csv")).unwrap()
    );
}

#[test]
fn row_order_is_y_outer_x_inner() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &[
            "sweep",
            "--x",
            "wob_kn=0:100:50",
            "--y",
            "rpm=60:120:60",
            "--duration",
            "0.2",
            "--out",
            "m.csv",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, rows) = read_csv(&dir.path().join("m.csv"));
    let cells: Vec<(&str, &str)> = rows.iter().map(|r| (r[0].as_str(), r[1].as_str())).collect();
    assert_eq!(
        cells,
        [("0", "60"), ("50", "60"), ("100", "60"), ("0", "120"), ("50", "120"), ("100", "120")]
    );
}

#[test]
fn diverged_cells_are_marked() {
    // A soft wall (k_wall = 1e5 N/m) cannot hold the collar's weight in a horizontal hole:
    // the penetration exceeds the clearance and the model reports divergence. In a vertical
    // hole there is no contact, so that cell is fine.
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(
        dir.path(),
        &["sweep", "--x", "alpha_deg=0:90:90", "--y", "rpm=60:60:1", "--set", "k_wall=1e5"]
            .iter()
            .chain(&["--duration", "1", "--out", "m.csv"])
            .copied()
            .collect::<Vec<_>>(),
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("1 of 2 cells diverged"), "{}", stderr(&o));
    let (_, rows) = read_csv(&dir.path().join("m.csv"));
    // 1 s from rest: the bit has not broken free yet, nothing turns.
    assert_eq!(rows[0][9], "at rest");
    assert!(rows[1][2..9].iter().all(String::is_empty), "{:?}", rows[1]);
    assert_eq!(rows[1][9], "diverged");
    assert_eq!(rows[1][10], "diverged");
}

#[test]
fn the_apps_map_grids_by_name() {
    // `--map` gives the app's regime-map grid: the same cells as its map window.
    let dir = tempfile::tempdir().unwrap();
    let args = ["sweep", "--map", "wob_rpm", "--resolution", "coarse", "--duration", "0.2"];
    let o =
        downhole(dir.path(), &[&args[..], &["--set", "alpha_deg=0", "--out", "m.csv"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&dir.path().join("m.csv"));
    assert_eq!((header[0].as_str(), header[1].as_str()), ("wob_kn", "rpm"));
    assert_eq!(rows.len(), 6 * 9, "coarse WOB x rpm: 0..200 kN by 40, 0..160 rpm by 20");
    assert_eq!((rows[5][0].as_str(), rows[5][1].as_str()), ("200", "0"));
    assert_eq!((rows[53][0].as_str(), rows[53][1].as_str()), ("200", "160"));
    for (bad, want) in [
        (&["--map", "depth_rpm"][..], "'depth_rpm' is not one of alpha_rpm, wob_rpm, stick"),
        (&["--map", "alpha_rpm", "--resolution", "huge"][..], "'huge' is not one of coarse"),
        (&["--map", "alpha_rpm", "--x", "rpm=0:1:1"][..], "cannot be used with"),
        (&["--resolution", "fine", "--x", "rpm=0:1:1", "--y", "wob_kn=0:1:1"][..], "--map"),
    ] {
        let o = downhole(dir.path(), &[&["sweep"][..], bad, &["--out", "bad.csv"]].concat());
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        assert!(stderr(&o).contains(want), "{bad:?}: {}", stderr(&o));
    }
    assert!(!dir.path().join("bad.csv").exists());
}
