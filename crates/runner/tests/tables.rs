//! `mvpm report --tables` on the committed fixture (two smoke-preset cells,
//! one per profile): the paper's tables with ours beside them, the claims,
//! the plots, and one-line errors for bad directories.

mod support;

use std::path::{Path, PathBuf};

fn fixture(cell: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/tables").join(cell).display().to_string()
}

/// The generated block `name` of a document: what lies between its markers
/// (what scripts/build-docs.sh copies into docs/REPRODUCTION.md).
fn block<'a>(md: &'a str, name: &str) -> &'a str {
    md.split(&format!("<!-- {name} -->"))
        .nth(1)
        .and_then(|rest| rest.split(&format!("<!-- /{name} -->")).next())
        .unwrap_or_else(|| panic!("no block {name}"))
}

#[test]
fn tables_hold_every_cell_ours_beside_the_papers() {
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().display().to_string();
    let (spec, fit) = (fixture("spec/map2-a6"), fixture("paper-fit/map3-a3"));
    let o = support::run(&["report", "--tables", &spec, &fit, "--out", &out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(out_dir.path().join("tables.md")).unwrap();
    assert_eq!(String::from_utf8(o.stdout).unwrap(), md, "stdout is the document");
    assert!(md.contains(&format!("`mvpm report --tables {spec} {fit} --out {out}`")), "the command is in it");
    for profile in ["## Profile `spec`", "## Profile `paper-fit`"] {
        assert_eq!(md.matches(profile).count(), 1, "{profile}");
    }
    // Tables 2-4 per profile: 8 algorithms x 3 agent counts; Table 5: 9 cells x 2 rewards.
    for table in ["### Table 2 — map1", "### Table 3 — map2", "### Table 4 — map3", "### Table 5"] {
        assert_eq!(md.matches(table).count(), 2, "{table}");
    }
    assert_eq!(md.lines().filter(|l| l.starts_with("| kan-mix | 6 |")).count(), 6);
    // The run cell has our numbers and the paper's (Table 3, KAN-Mix, 6 agents: 1245.4).
    let kan_map2 =
        md.lines().filter(|l| l.starts_with("| kan-mix | 6 |")).nth(1).expect("the spec profile's map2 row");
    assert!(
        kan_map2.contains('±') && kan_map2.contains("/ 1245.4 |") && kan_map2.contains("/ 0.876 |"),
        "{kan_map2}"
    );
    // Cells without a directory are marked, not invented.
    assert!(md.lines().any(|l| l.starts_with("| random | 3 | not run / 623.1 |")));
    // Claims: the run cells have a verdict, the others say not run.
    let claims: Vec<&str> =
        md.lines().filter(|l| l.starts_with("| map2 | 6 |") || l.starts_with("| map3 | 3 |")).collect();
    assert!(claims.iter().any(|l| ["✓", "≈", "✗", "↯"].iter().any(|m| l.contains(m))), "{claims:?}");
    assert!(md.contains("| map1 | 9 | not run | not run | not run | not run | not run | not run |"));
    // Under each profile's claims, a tally per column over the cells run (one here).
    let tallies: Vec<&str> = md.lines().filter(|l| l.starts_with("| all cells run |")).collect();
    assert_eq!(tallies.len(), 2, "{tallies:?}");
    for line in tallies {
        let reward_column = line.split('|').nth(3).unwrap();
        let counted: usize = reward_column
            .split('·')
            .map(|part| part.split_whitespace().nth(1).unwrap().parse::<usize>().unwrap())
            .sum();
        assert_eq!(counted, 1, "{line}");
    }
    // The claims by outcome: each claim's cells grouped by mark, with the
    // paper's numbers for the same comparison, between the markers that
    // scripts/build-docs.sh copies into docs/REPRODUCTION.md.
    let by_outcome = block(&md, "claims-by-outcome");
    assert!(by_outcome.contains("**Profile `spec`**, 1 cell with learners (not run: map1 × 3,"));
    let spec_block = by_outcome.split("**Profile `paper-fit`**").next().unwrap();
    let reward_line = spec_block
        .lines()
        .find(|l| l.starts_with("- **KAN-Mix > QMIX, total reward**: "))
        .expect("the reward claim's line");
    assert!(
        reward_line.contains(" 1: map2 × 6 (") && reward_line.contains("; paper 1245.4 vs 1176.2)"),
        "{reward_line}"
    );
    for claim in [
        "gbnn: full coverage",
        "darp: full coverage",
        "Most total reward of ours",
        "more total reward than every learner",
    ] {
        assert_eq!(by_outcome.matches(claim).count(), 2, "{claim}");
    }
    for png in [
        "tables-spec-total-reward.png",
        "tables-spec-catch-rate.png",
        "tables-paper-fit-total-reward.png",
        "tables-paper-fit-catch-rate.png",
    ] {
        let bytes = std::fs::read(out_dir.path().join(png)).unwrap();
        assert!(bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000, "{png}");
        assert!(md.contains(&format!("![{png}]({png})")));
    }
}

use support::fails_alone as fails;

#[test]
fn bad_table_directories_fail_in_one_line() {
    let spec = fixture("spec/map2-a6");
    assert!(fails(&["report", "--tables", &spec, &spec]).contains("both have random on map2 with 6 agents"));
    let empty = tempfile::tempdir().unwrap();
    let empty_path: PathBuf = empty.path().to_path_buf();
    assert!(fails(&["report", "--tables", empty_path.to_str().unwrap()]).contains("experiment.toml"));
    std::fs::copy(Path::new(&spec).join("experiment.toml"), empty_path.join("experiment.toml")).unwrap();
    std::fs::write(empty_path.join("summary.json"), "[{").unwrap();
    assert!(
        fails(&["report", "--tables", empty_path.to_str().unwrap()]).contains("summary.json is malformed")
    );
    assert!(fails(&["report", "--out", "x"]).contains("--tables"));
}

#[test]
fn before_lists_each_claim_that_changed_with_training_and_each_that_stayed() {
    // An earlier training of the same cell in which KAN-Mix earned far more
    // than QMIX (here it earns less), everything else alike.
    let spec = fixture("spec/map2-a6");
    let before = tempfile::tempdir().unwrap();
    std::fs::copy(Path::new(&spec).join("experiment.toml"), before.path().join("experiment.toml")).unwrap();
    let summary = std::fs::read_to_string(Path::new(&spec).join("summary.json")).unwrap();
    let mut rows: Vec<serde_json::Value> = serde_json::from_str(&summary).unwrap();
    for row in &mut rows {
        if row["algorithm"] == "kan-mix" {
            row["total_reward_mean"] = serde_json::json!(2000.0);
        }
    }
    std::fs::write(before.path().join("summary.json"), serde_json::to_string(&rows).unwrap()).unwrap();
    let before_dir = before.path().display().to_string();

    let o = support::run(&["report", "--tables", &spec, "--before", &before_dir]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = String::from_utf8(o.stdout).unwrap();
    assert!(
        md.contains(&format!("`mvpm report --tables {spec} --before {before_dir}`")),
        "the command is in it"
    );
    let changed = block(&md, "claims-changed");
    assert!(changed.contains("**Profile `spec`**, 1 in both: map2 × 6."), "{changed}");
    let line = |name: &str| {
        changed
            .lines()
            .find(|l| l.starts_with(&format!("- **{name}**: ")))
            .unwrap_or_else(|| panic!("{name}"))
    };
    // 2000.0 vs 777.4 before (✓), 706.8 vs 777.4 now (✗ within the CIs).
    assert_eq!(
        line("KAN-Mix > QMIX, total reward"),
        "- **KAN-Mix > QMIX, total reward**: changed on 1: map2 × 6 ✓ → ✗ (2000.0 vs 777.4 → 706.8 vs 777.4); \
         the same on 0: none."
    );
    assert!(line("KAN-Mix > QMIX, coverage").contains("changed on 0: none; the same on 1: map2 × 6 "));
    assert!(
        line("kan-mix > gbnn, total reward (our target)")
            .starts_with("- **kan-mix > gbnn, total reward (our target)**: changed on 1: map2 × 6 ✓ → ")
    );
    assert!(line("qmix > darp, total reward (our target)").contains("the same on 1"));
    assert!(changed.contains("- **Most total reward of ours**: map2 × 6 kan-mix 2000.0 → "), "{changed}");
    // Every algorithm's total reward, before → now, between markers of their own.
    let totals = block(&md, "totals-before-after");
    assert!(totals.contains("| algorithm | map2 × 6 |"), "{totals}");
    let kan = totals.lines().find(|l| l.starts_with("| kan-mix |")).expect("KAN-Mix's row");
    assert!(kan.starts_with("| kan-mix | 2000.0 ± ") && kan.contains(" → 706.8 ± "), "{kan}");
    assert!(totals.lines().any(|l| l.starts_with("| kan-mix-coverage (its coverage rate) |")));
    // The learners against the planners are in the by-outcome block too, without a paper number.
    let by_outcome = block(&md, "claims-by-outcome");
    assert!(
        by_outcome.contains("- **kan-mix > gbnn, total reward** (our target, not a claim of the paper): ")
    );
    // Without --before there is no such section.
    let plain = String::from_utf8(support::run(&["report", "--tables", &spec]).stdout).unwrap();
    assert!(!plain.contains("claims-changed"));
    assert!(fails(&["report", "--before", &spec]).contains("--tables"));
}
