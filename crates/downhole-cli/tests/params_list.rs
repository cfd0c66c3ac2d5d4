//! `downhole params` lists all 33 parameters with default, unit, range and meaning, then the
//! four keys of the well, as a table, as Markdown and as JSON.

mod common;
use common::{downhole, stdout};

const NAMES: [&str; 37] = [
    "alpha_deg",
    "wob_kn",
    "rpm",
    "hole_d",
    "collar_od",
    "collar_id",
    "span",
    "youngs",
    "rho_steel",
    "rho_mud",
    "drag_cd",
    "zeta_lat",
    "fluid_swirl",
    "ecc",
    "k_wall",
    "zeta_wall",
    "mu_s",
    "mu_k",
    "v_stribeck",
    "v_reg",
    "j_bha",
    "k_tors",
    "c_tors",
    "c_visc",
    "j_td",
    "kp",
    "ki",
    "bit_r",
    "mu_sb",
    "mu_cb",
    "gamma_b",
    "w_reg",
    "dt",
    "depth_m",
    "pipe_od_m",
    "pipe_id_m",
    "bha_length_m",
];

#[test]
fn table_lists_every_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let o = downhole(dir.path(), &["params"]);
    assert!(o.status.success());
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2 + 37, "{text}");
    assert!(lines[0].starts_with("name"));
    for (line, name) in lines[2..].iter().zip(NAMES) {
        assert_eq!(line.split_whitespace().next(), Some(name), "{line}");
    }
    let rpm = lines.iter().find(|l| l.starts_with("rpm ")).unwrap();
    for part in ["60", "rpm", "0 to 300", "top-drive speed set point"] {
        assert!(rpm.contains(part), "{rpm}");
    }
}

#[test]
fn markdown_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let md = stdout(&downhole(dir.path(), &["params", "--format", "markdown"]));
    assert_eq!(md.lines().filter(|l| l.starts_with("| `")).count(), 37);
    assert!(md.contains("| `youngs` | 2.1e11 | Pa |"), "{md}");
    let json: serde_json::Value =
        serde_json::from_str(&stdout(&downhole(dir.path(), &["params", "--format", "json"])))
            .unwrap();
    let arr = json.as_array().unwrap();
    assert_eq!(arr.len(), 37);
    assert_eq!(arr[33]["group"], "Well");
    assert!(arr[33]["meaning"].as_str().unwrap().contains("derives k_tors and j_bha"));
    let names: Vec<&str> = arr.iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert_eq!(names, NAMES);
    assert_eq!(arr[2]["max"], 300.0);
}
