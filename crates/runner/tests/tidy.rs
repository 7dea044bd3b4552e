//! What ARCHITECTURE promises of the runner's sources, checked on the
//! sources themselves: `layout` alone spells the names of a run's and an
//! experiment's files, no source file grows past 700 lines of code, scripts
//! ask the binary, and the end-to-end tests share their helpers.

use std::fs;
use std::path::{Path, PathBuf};

/// The names `layout` owns, as a string literal would spell them (its
/// `train` and `eval` directories are left out: those words name
/// subcommands and tables too).
const OWNED: [&str; 10] = [
    "\"DONE\"",
    "\"checkpoints\"",
    "\"config.toml\"",
    "\"experiment.toml\"",
    "\"env.toml\"",
    "\"summary.md\"",
    "\"summary.csv\"",
    "\"summary.json\"",
    "\"metrics.csv\"",
    "\"map.txt\"",
];

fn sources(dir: &Path, into: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            sources(&path, into);
        } else if path.extension().is_some_and(|e| e == "rs") {
            into.push(path);
        }
    }
}

#[test]
fn only_layout_spells_the_file_names() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut found = Vec::new();
    for path in files.iter().filter(|p| !p.starts_with(src.join("layout"))) {
        let text = fs::read_to_string(path).unwrap();
        // A file's tests may name files of their own.
        let code = text.split("#[cfg(test)]").next().unwrap_or_default();
        for (n, line) in code.lines().enumerate() {
            for name in OWNED.iter().filter(|name| line.contains(*name)) {
                found.push(format!("{}:{}: {name}", path.strip_prefix(&src).unwrap().display(), n + 1));
            }
        }
    }
    assert!(found.is_empty(), "spelled outside layout/ (use its constants):\n{}", found.join("\n"));
}

fn script(name: &str) -> String {
    fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts").join(name)).unwrap()
}

#[test]
fn scripts_ask_the_binary_what_it_decides() {
    let scripts = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts");
    for entry in fs::read_dir(&scripts).unwrap().flatten() {
        let text = fs::read_to_string(entry.path()).unwrap_or_default();
        // The evaluation seed is the experiment's (`--print-spec`).
        assert!(!text.contains("20250101"), "{}: types the evaluation seed", entry.path().display());
    }
    // The pictures a cell keeps are the binary's list (`report --json`).
    let collect = script("collect-results.sh");
    assert!(
        !collect.contains("trajectories_") && collect.contains("summary_pictures"),
        "collect-results.sh lists PNG names"
    );
    // Means come from the evaluation file, not recomputed.
    assert!(
        !script("classic-coverage.sh").contains("sum(e['total_reward']"),
        "classic-coverage.sh recomputes a mean"
    );
}

#[test]
fn the_grid_times_header_has_a_column_for_every_field() {
    let text = script("full-grid-local.sh");
    let columns = |line: &str| {
        line.split("echo \"").nth(1).and_then(|rest| rest.split('"').next()).map(|q| q.split(',').count())
    };
    let header = text.lines().find(|l| l.contains("echo \"cell,profile")).and_then(columns);
    let row = text.lines().find(|l| l.contains("echo \"$map-a$n,")).and_then(columns);
    assert!(header.is_some() && header == row, "header {header:?} columns, rows {row:?}");
}

#[test]
fn the_end_to_end_tests_share_their_helpers() {
    let tests = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut files = Vec::new();
    sources(&tests, &mut files);
    // This file names the helpers to look for them.
    for path in files.iter().filter(|p| !p.starts_with(tests.join("support")) && !p.ends_with("tidy.rs")) {
        let text = fs::read_to_string(path).unwrap();
        for helper in ["fn workspace(", "fn mvpm(", "fn rows_but_wall(", "fn metrics_but_wall("] {
            assert!(
                !text.contains(helper),
                "{}: defines `{helper}..`, which tests/support has",
                path.display()
            );
        }
    }
}

#[test]
fn no_source_file_holds_more_than_700_lines_of_code_before_its_tests() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    for entry in fs::read_dir(&crates).unwrap().flatten() {
        let src = entry.path().join("src");
        if src.is_dir() {
            sources(&src, &mut files);
        }
    }
    let long: Vec<String> = files
        .iter()
        .filter_map(|path| {
            let text = fs::read_to_string(path).unwrap();
            let code = text.lines().take_while(|l| !l.starts_with("#[cfg(test)]")).count();
            (code > 700).then(|| format!("{}: {code} lines", path.display()))
        })
        .collect();
    assert!(long.is_empty(), "split these files:\n{}", long.join("\n"));
}
