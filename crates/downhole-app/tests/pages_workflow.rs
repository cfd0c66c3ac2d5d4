//! The GitHub Pages workflow builds the site with docs/EMBEDDING.md's build steps, which are command
//! 1's: the `run:` steps of `.github/workflows/pages.yml`'s build job are, in order, the lines
//! of that page's `pages` block, and the workflow publishes `dist/`, Trunk's output folder.
//! (The workflow cannot run here; this keeps it from drifting.)
#![allow(clippy::unwrap_used, clippy::expect_used)]

/// A file of the repository, read.
fn read(path: &str) -> String {
    let full = format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"))
}

/// The commands of the `run:` steps of the job `job` (single-line `run: ...` values).
fn run_steps(workflow: &str, job: &str) -> Vec<String> {
    let mut in_jobs = false;
    let mut in_job = false;
    let mut runs = Vec::new();
    for line in workflow.lines() {
        let indent = line.len() - line.trim_start().len();
        let text = line.trim();
        if text.starts_with('#') || text.is_empty() {
            continue;
        }
        if indent == 0 {
            in_jobs = text == "jobs:";
            in_job = false;
            continue;
        }
        if in_jobs && indent == 2 {
            in_job = text == format!("{job}:");
            continue;
        }
        if in_job && let Some(cmd) = text.trim_start_matches("- ").strip_prefix("run:") {
            let cmd = cmd.trim();
            assert!(!cmd.starts_with('|') && !cmd.starts_with('>'), "one command per run step");
            runs.push(cmd.to_owned());
        }
    }
    runs
}

#[test]
fn the_pages_workflow_builds_with_the_documented_steps_and_publishes_dist() {
    let workflow = read(".github/workflows/pages.yml");
    let doc = read("docs/EMBEDDING.md");
    let start = doc.find("<!-- pages:start -->").expect("docs/EMBEDDING.md pages:start marker");
    let end = doc.find("<!-- pages:end -->").expect("docs/EMBEDDING.md pages:end marker");
    let block: Vec<String> = doc[start..end]
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("<!--") && !l.starts_with("```"))
        .map(str::to_owned)
        .collect();
    assert_eq!(block, ["bash scripts/install-deps.sh --serve", "trunk build --release"]);
    assert_eq!(
        run_steps(&workflow, "build"),
        block,
        "pages.yml's build steps are docs/EMBEDDING.md's"
    );
    // Command 1 installs with the same script and flag.
    assert!(read("scripts/serve.sh").contains(r#"bash "$ROOT/scripts/install-deps.sh" --serve"#));
    // It publishes Trunk's output folder, built for any sub-path.
    let trunk = read("Trunk.toml");
    assert!(trunk.contains("dist = \"dist\"") && trunk.contains("public_url = \"./\""));
    let upload = workflow.find("actions/upload-pages-artifact").expect("an upload step");
    assert!(workflow[upload..].contains("path: dist"), "the artifact is dist/");
    assert!(workflow.contains("actions/deploy-pages"), "a deploy job");
    assert!(workflow.contains("branches: [main]"), "published from main");
}
