//! The parameter table in docs/PARAMETERS.md is exactly what `downhole params --format markdown`
//! prints, so the documented ranges cannot drift from the ones the code enforces.

mod common;
use common::{downhole, stdout};

#[test]
fn the_documented_parameter_table_matches_the_code() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = downhole(dir.path(), &["params", "--format", "markdown"]);
    assert!(out.status.success());
    let table = stdout(&out);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/PARAMETERS.md");
    let doc = std::fs::read_to_string(path).expect("docs/PARAMETERS.md readable");
    let start = doc.find("<!-- params:start -->\n").expect("start marker") + 22;
    let end = doc.find("<!-- params:end -->").expect("end marker");
    assert_eq!(
        &doc[start..end],
        table,
        "docs/PARAMETERS.md's parameter table is stale: regenerate it with `downhole params --format markdown`"
    );
}
