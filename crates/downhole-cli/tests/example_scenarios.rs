//! Every example scenario under `assets/scenarios/` loads and runs.

mod common;
use common::{downhole, repo_root, stderr};

#[test]
fn examples_run() {
    let dir = tempfile::tempdir().unwrap();
    let mut n = 0;
    for entry in std::fs::read_dir(repo_root().join("assets/scenarios")).unwrap() {
        let path = entry.unwrap().path();
        let o = downhole(
            dir.path(),
            &["run", "--scenario", path.to_str().unwrap(), "--duration", "0.05", "--out", "o.csv"],
        );
        assert!(o.status.success(), "{}: {}", path.display(), stderr(&o));
        n += 1;
    }
    assert!(n >= 2);
}
