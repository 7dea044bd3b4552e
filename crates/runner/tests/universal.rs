//! `mvpm universal` (issue 41's benchmark) end to end at the smoke preset:
//! trainings on generated maps with a set of team sizes, every cell
//! evaluated, the report written; a rerun redoes nothing, other options are
//! refused, an evaluation of other episodes is refused, and the report
//! rebuilds from `summary.csv` alone to the byte.
//! And `train --team-sizes`: one team trained on several sizes acts with
//! another, and what cannot take a set is refused in one line.

mod support;

use std::fs;

use support::*;

#[test]
fn the_smoke_benchmark_trains_evaluates_reports_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("u");
    let out = out.to_str().unwrap();
    let args = ["universal", "--out", out, "--preset", "smoke", "--seeds", "1", "--profiles", "spec"];
    succeeds(&args);
    let doc = fs::read_to_string(dir.path().join("u/GENERALISATION.md")).unwrap();
    for needle in
        ["## Targets", "## Paper cells, `spec`", "## Held-out generated maps, `spec`", "| map2 × 6 |"]
    {
        assert!(doc.contains(needle), "{needle} missing from\n{doc}");
    }
    let summary = fs::read_to_string(dir.path().join("u/summary.csv")).unwrap();
    // 9 paper cells and 2 held-out maps × 1 team size, 7 algorithms each.
    assert_eq!(summary.lines().count(), 1 + 11 * 7, "{summary}");
    for algo in ["random", "greedy", "gbnn", "darp", "kan-mix", "qmix", "iql"] {
        assert!(summary.lines().any(|l| l.contains(&format!(",{algo},"))), "{algo}");
    }
    // The team decisions, timed side by side once everything was evaluated:
    // a fresh per-map learner of each algorithm and each universal learner,
    // the KAN learners both ways; the universal KAN-Mix against the per-map one.
    let decisions = fs::read_to_string(dir.path().join("u/decision.jsonl")).unwrap();
    let records: Vec<serde_json::Value> =
        decisions.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(records.len(), 8, "{decisions}");
    let universal_kan = records
        .iter()
        .find(|r| {
            r["algo"] == "kan-mix"
                && r["mode"] == "split"
                && r["policy"].as_str().unwrap().ends_with("kan-mix-s0")
        })
        .unwrap();
    assert_eq!(universal_kan["against"], "per-map kan-mix (split)", "{universal_kan}");
    assert!(universal_kan["ratio"].as_f64().unwrap() > 0.0);
    assert!(doc.contains("## Team decision") && doc.contains("| universal kan-mix-s0 | split |"), "{doc}");

    // Every training drew both team sizes of its set.
    let config = fs::read_to_string(dir.path().join("u/spec/train/kan-mix-s0/config.toml")).unwrap();
    assert!(config.contains("team_sizes = [2, 3]") && config.contains("form = \"agents\""), "{config}");

    // A rerun finds everything done and rewrites the same report.
    let json = dir.path().join("u/spec/eval/map2-a6/kan-mix-s0.json");
    let before = fs::metadata(&json).unwrap().modified().unwrap();
    let said = succeeds(&args);
    assert!(!said.contains("task(s)"), "nothing to run: {said}");
    assert_eq!(fs::metadata(&json).unwrap().modified().unwrap(), before);
    assert_eq!(fs::read_to_string(dir.path().join("u/GENERALISATION.md")).unwrap(), doc);

    // An evaluation of other episodes (copied in from another benchmark)
    // is refused, not pooled beside the others.
    let planner = dir.path().join("u/spec/eval/map2-a6/greedy.json");
    let kept = fs::read_to_string(&planner).unwrap();
    let mut record: serde_json::Value = serde_json::from_str(&kept).unwrap();
    let episode = record["per_episode"][0].clone();
    record["per_episode"].as_array_mut().unwrap().push(episode);
    record["episodes"] = 2.into();
    fs::write(&planner, record.to_string()).unwrap();
    let line = fails_alone(&args);
    assert!(line.contains("greedy.json: 2 episodes") && line.contains("play 1"), "{line}");
    fs::write(&planner, kept).unwrap();

    // Other options are another benchmark.
    let line = fails_alone(&[&args[..], &["--held-out-episodes", "3"]].concat());
    assert!(line.contains("held_out_episodes") && line.contains("another --out"), "{line}");

    // The committed form: summary.csv and training.csv without the runs.
    fs::remove_dir_all(dir.path().join("u/spec")).unwrap();
    let doc_path = dir.path().join("GENERALISATION.md");
    succeeds(&[&args[..], &["--report-only", "--doc", doc_path.to_str().unwrap()]].concat());
    assert_eq!(fs::read_to_string(dir.path().join("u/GENERALISATION.md")).unwrap(), doc);
    let linked = fs::read_to_string(&doc_path).unwrap();
    assert!(linked.contains("](u/paper_cells_spec.png)"), "figures linked from the document's folder");
}

#[test]
fn decisions_are_timed_side_by_side_and_a_ratio_can_be_required() {
    let base = [
        "bench",
        "decision",
        "--map",
        "maps/map2.txt",
        "--agents",
        "4",
        "--per-map",
        "kan-mix,qmix",
        "--checkpoints",
        "models/universal/kan-mix",
        "--decisions",
        "20",
        "--rounds",
        "1",
    ];
    let out = stdout_of(&[&base[..], &["--json", "--require-ratio", "1000"]].concat());
    let records: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let line = |policy: &str, mode: &str| {
        records.iter().find(|r| r["policy"].as_str().unwrap().ends_with(policy) && r["mode"] == mode).unwrap()
    };
    // The MLP decides alike either way: one line.
    assert_eq!(records.len(), 5, "{out}");
    assert_eq!(line("per-map qmix", "exact")["against"], "per-map kan-mix (exact)");
    assert_eq!(line("per-map kan-mix", "split")["against"], "per-map kan-mix (exact)");
    assert_eq!(line("models/universal/kan-mix", "exact")["against"], "per-map kan-mix (exact)");
    assert_eq!(line("models/universal/kan-mix", "split")["obs_len"], 566);
    assert_eq!(line("per-map kan-mix", "exact")["obs_len"], 121 + 121 + 100 + 2 + 6 + 9 + 4);

    // The table is printed before the verdict.
    let slow = fails(&[&base[..], &["--require-ratio", "0.001"]].concat());
    assert!(slow.contains("team decision above 0.001x the per-map learner's"), "{slow}");
    let unmatched = fails_alone(
        &[
            &base[..6],
            &["--per-map", "qmix", "--checkpoints", "models/universal/kan-mix", "--require-ratio", "2"],
        ]
        .concat(),
    );
    assert!(unmatched.contains("no per-map learner of its algorithm"), "{unmatched}");
    let none = fails_alone(&base[..6]);
    assert!(none.contains("name at least one policy"), "{none}");
}

#[test]
fn a_team_trained_on_a_set_of_sizes_acts_with_another_and_refusals_say_why() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("rooms.txt");
    let map = map.to_str().unwrap();
    succeeds(&["maps", "generate", "--family", "rooms", "--size", "16x14", "--seed", "3", "--out", map]);
    let env = dir.path().join("env.toml");
    fs::write(&env, "[env]\nhorizon = 40\n[env.observation]\nlayout = \"universal\"\n").unwrap();
    let env = env.to_str().unwrap();
    let run = dir.path().join("run");
    let run = run.to_str().unwrap();
    let train = |extra: &[&str], out: &str| {
        let base = [
            "train",
            "--algo",
            "qmix",
            "--map",
            map,
            "--agents",
            "3",
            "--config",
            env,
            "--seed",
            "1",
            "--out",
            out,
            "--set",
            "train.env_steps=640",
            "--set",
            "train.n_envs=4",
            "--set",
            "train.learning_starts=64",
            "--set",
            "train.buffer_transitions=800",
            "--set",
            "train.eval_episodes=0",
        ];
        [&base[..], extra].concat().iter().map(|s| s.to_string()).collect::<Vec<String>>()
    };
    succeeds(&refs(&train(&["--team-sizes", "1..2", "--set", "mixer.form=agents"], run)));
    let eval = stdout_of(&[
        "eval",
        "--algo",
        "qmix",
        "--checkpoint",
        run,
        "--map",
        map,
        "--agents",
        "5",
        "--episodes",
        "1",
        "--json",
    ]);
    assert!(eval.contains("\"n_agents\":5"), "{eval}");

    let other = dir.path().join("other");
    let other = other.to_str().unwrap();
    let line = fails_alone(&refs(&train(&["--team-sizes", "2,3"], other)));
    assert!(line.contains("mixer.form"), "QMIX's slots are built for one size: {line}");
    let line = fails_alone(&refs(&train(&["--team-sizes", "2..40"], other)));
    assert!(line.contains("--team-sizes") && line.contains("40"), "{line}");
}
