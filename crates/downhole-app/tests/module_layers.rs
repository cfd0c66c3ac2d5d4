//! Imports point one way. In every crate of the workspace the top-level modules import each
//! other without a cycle, and in this app each imports only the modules below it in the
//! order `lib.rs` and `ARCHITECTURE.md` give. Read from the source text: an import is a
//! `crate::name` path outside comments and outside the `#[cfg(test)] mod tests` block.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The app's modules from the top down; a module may import only those in later rows.
const APP_LAYERS: &[&[&str]] = &[
    &["app"],
    &["platform"],
    &["map"],
    &["state"],
    &["quiz"],
    &["lessons"],
    &["views"],
    &["lab", "teaching"],
    &["colors", "units"],
];

type Graph = BTreeMap<String, BTreeSet<String>>;

/// The source without its unit-test block and its comments.
fn code(src: &str) -> String {
    let src = src.find("#[cfg(test)]\nmod tests").map_or(src, |i| &src[..i]);
    src.lines().map(|l| l.find("//").map_or(l, |i| &l[..i])).collect::<Vec<_>>().join("\n")
}

/// The names `crate::a` and `crate::{a, b::c}` import.
fn imported(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.trim_start().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            out.extend(group.split(',').map(ident).filter(|s| !s.is_empty()));
        } else {
            out.insert(ident(rest));
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// Every top-level module of the crate whose sources are in `src` and what it imports.
fn graph(src: &Path) -> Graph {
    fn walk(dir: &Path, files: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, files);
            } else if p.extension().is_some_and(|x| x == "rs") {
                files.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(src, &mut files);
    let mut g = Graph::new();
    for f in files {
        let rel = f.strip_prefix(src).unwrap();
        let top = rel.components().next().unwrap().as_os_str().to_string_lossy();
        let top = top.trim_end_matches(".rs").to_owned();
        if top == "lib" || top == "main" || top == "bin" {
            continue;
        }
        let mut uses = imported(&code(&std::fs::read_to_string(&f).unwrap()));
        uses.remove(&top);
        g.entry(top).or_default().extend(uses);
    }
    g
}

/// A cycle of `g`, if it has one.
fn cycle(g: &Graph) -> Option<Vec<String>> {
    fn visit(n: &str, g: &Graph, path: &mut Vec<String>, done: &mut BTreeSet<String>) -> bool {
        if let Some(i) = path.iter().position(|p| p == n) {
            path.drain(..i);
            path.push(n.to_owned());
            return true;
        }
        if done.contains(n) {
            return false;
        }
        path.push(n.to_owned());
        for m in g.get(n).into_iter().flatten() {
            if visit(m, g, path, done) {
                return true;
            }
        }
        path.pop();
        done.insert(n.to_owned());
        false
    }
    let mut done = BTreeSet::new();
    for n in g.keys() {
        let mut path = Vec::new();
        if visit(n, g, &mut path, &mut done) {
            return Some(path);
        }
    }
    None
}

fn crate_src(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(name).join("src")
}

#[test]
fn no_crate_of_the_workspace_has_an_import_cycle() {
    for name in
        ["downhole-model", "downhole-map", "downhole-settings", "downhole-cli", "downhole-app"]
    {
        let g = graph(&crate_src(name));
        assert!(g.len() >= 3, "{name}: the modules were read: {g:?}");
        if let Some(c) = cycle(&g) {
            panic!("{name}: the modules import each other in a cycle: {}", c.join(" → "));
        }
    }
}

#[test]
fn each_app_module_imports_only_those_below_it() {
    let layer = |m: &str| APP_LAYERS.iter().position(|row| row.contains(&m));
    let g = graph(&crate_src("downhole-app"));
    for (m, uses) in &g {
        let own = layer(m).unwrap_or_else(|| panic!("module {m} is not in APP_LAYERS"));
        for u in uses {
            let theirs = layer(u).unwrap_or_else(|| panic!("{m} imports {u}, not in APP_LAYERS"));
            assert!(theirs > own, "{m} imports {u}, which is not below it (APP_LAYERS, lib.rs)");
        }
    }
}

/// The parser finds what it must, so a cycle cannot hide from it.
#[test]
fn the_parser_reads_paths_groups_and_skips_comments_and_tests() {
    let src = "use crate::a::X;\nuse crate::{b, c::Y};\n// crate::d\nfn f() { crate::e::g(); }\n\
               #[cfg(test)]\nmod tests {\n use crate::z;\n}\n";
    let got: Vec<String> = imported(&code(src)).into_iter().collect();
    assert_eq!(got, ["a", "b", "c", "e"]);
    let mut g = Graph::new();
    g.entry("a".into()).or_default().insert("b".into());
    g.entry("b".into()).or_default().insert("a".into());
    assert_eq!(cycle(&g), Some(vec!["a".to_owned(), "b".to_owned(), "a".to_owned()]));
}
