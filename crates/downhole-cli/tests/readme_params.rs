//! The parameter table in README.md is exactly what `downhole params --format markdown`
//! prints, so the documented ranges cannot drift from the ones the code enforces.

mod common;
use common::{downhole, stdout};

#[test]
fn readme_parameter_table_matches_the_code() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = downhole(dir.path(), &["params", "--format", "markdown"]);
    assert!(out.status.success());
    let table = stdout(&out);
    let readme_path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md");
    let readme = std::fs::read_to_string(readme_path).expect("README.md readable");
    let start = readme.find("<!-- params:start -->\n").expect("start marker") + 22;
    let end = readme.find("<!-- params:end -->").expect("end marker");
    assert_eq!(
        &readme[start..end],
        table,
        "README.md's parameter table is stale: regenerate it with `downhole params --format markdown`"
    );
}
