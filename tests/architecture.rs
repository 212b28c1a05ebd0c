//! Invariant: the dependency diagram at the top of `ARCHITECTURE.md` is the
//! workspace's: every arrow `A <- B` it draws is a `[dependencies]` entry
//! of `B` on `A`, every `[dependencies]` entry of a crate on a flexhub
//! crate is drawn or follows along drawn arrows (the diagram leaves out
//! what a path already implies), every crate of the workspace is in it,
//! and `flexhub-test-support` is a dev-dependency only.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The package name of a manifest and its `[dependencies]` on flexhub crates.
fn manifest(path: &Path) -> (String, BTreeSet<String>) {
    let text = std::fs::read_to_string(path).expect("reads the manifest");
    let (mut section, mut name, mut deps) = (String::new(), String::new(), BTreeSet::new());
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            section = line.to_string();
        } else if section == "[package]" && line.starts_with("name") {
            name = line.split('"').nth(1).expect("a quoted name").to_string();
        } else if section == "[dependencies]" && line.starts_with("flexhub") {
            let key = line.split(['.', ' ', '=']).next().expect("a key");
            deps.insert(key.to_string());
        }
    }
    (name, deps)
}

/// Every workspace package and its direct flexhub dependencies.
fn workspace() -> BTreeMap<String, BTreeSet<String>> {
    let mut paths = vec![Path::new(ROOT).join("Cargo.toml"), Path::new(ROOT).join("comparisons/Cargo.toml")];
    for entry in std::fs::read_dir(Path::new(ROOT).join("crates")).expect("crates/") {
        let path = entry.expect("an entry").path().join("Cargo.toml");
        if path.exists() {
            paths.push(path);
        }
    }
    paths.iter().map(|p| manifest(p)).collect()
}

/// The arrows of the diagram, as `(used, user)` pairs, and the names in it.
fn diagram() -> (BTreeSet<(String, String)>, BTreeSet<String>) {
    let text = std::fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let block = text.split("```").nth(1).expect("a diagram block");
    let (mut arrows, mut names) = (BTreeSet::new(), BTreeSet::new());
    for line in block.lines().skip(1).filter(|l| l.contains("<-")) {
        // Drop the parenthesised notes, then read `set <- set <- ...`.
        let mut plain = String::new();
        let mut depth = 0;
        for c in line.chars() {
            match c {
                '(' => depth += 1,
                ')' => depth -= 1,
                _ if depth == 0 => plain.push(c),
                _ => {}
            }
        }
        let sets: Vec<Vec<String>> = plain
            .split("<-")
            .map(|s| {
                s.replace(['{', '}'], "")
                    .split(',')
                    .map(|n| n.trim().to_string())
                    .filter(|n| !n.is_empty())
                    .collect()
            })
            .collect();
        for pair in sets.windows(2) {
            for used in &pair[0] {
                for user in &pair[1] {
                    arrows.insert((used.clone(), user.clone()));
                }
            }
        }
        names.extend(sets.into_iter().flatten());
    }
    (arrows, names)
}

#[test]
fn the_diagram_is_the_dependency_graph() {
    let crates = workspace();
    let (arrows, names) = diagram();
    assert!(crates.len() >= 12, "read {} manifests", crates.len());
    for (used, user) in &arrows {
        let deps =
            crates.get(user).unwrap_or_else(|| panic!("`{user}` in the diagram is no workspace crate"));
        assert!(
            deps.contains(used),
            "the diagram draws {used} <- {user}; {user}'s [dependencies] do not have it"
        );
    }
    for (user, deps) in &crates {
        if user == "flexhub-test-support" {
            continue;
        }
        assert!(names.contains(user), "{user} is missing from the diagram");
        // Everything reachable from `user` along drawn arrows.
        let mut reach = BTreeSet::new();
        let mut todo = vec![user.clone()];
        while let Some(c) = todo.pop() {
            for (used, _) in arrows.iter().filter(|(_, u)| *u == c) {
                if reach.insert(used.clone()) {
                    todo.push(used.clone());
                }
            }
        }
        for dep in deps {
            assert!(reach.contains(dep), "{user} uses {dep}, which the diagram does not reach from it");
        }
    }
    for (user, deps) in &crates {
        assert!(!deps.contains("flexhub-test-support"), "{user} uses flexhub-test-support outside its tests");
    }
}
