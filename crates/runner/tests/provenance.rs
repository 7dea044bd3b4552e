//! Runs and experiments say where they came from: every sitting's build,
//! machine, threads, command line and times, in `provenance.json`, printed
//! by `mvpm report`.

mod support;

use std::fs;

use support::*;

#[test]
fn every_sitting_of_a_run_and_an_experiment_is_recorded_and_printed() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env, out) = trained_tiny(dir.path(), 200, &[]);
    succeeds(&refs(&train_args(&map, &env, &out, 300, &["--resume"])));
    let record: serde_json::Value =
        serde_json::from_slice(&fs::read(out.join("provenance.json")).unwrap()).unwrap();
    let sittings = record["sittings"].as_array().unwrap();
    assert_eq!(sittings.len(), 2, "{record}");
    for sitting in sittings {
        let commit = sitting["git_commit"].as_str().unwrap();
        assert!(
            commit == "unknown" || (commit.len() == 40 && commit.chars().all(|c| c.is_ascii_hexdigit())),
            "{commit}"
        );
        assert!(["true", "false", "unknown"].contains(&sitting["git_dirty"].as_str().unwrap()));
        assert!(!sitting["cpu"].as_str().unwrap().is_empty() && !sitting["isa"].as_str().unwrap().is_empty());
        assert!(sitting["threads"].as_u64().unwrap() >= 1);
        assert_eq!(sitting["outcome"], "done");
        assert!(sitting["started"].as_str().unwrap() <= sitting["ended"].as_str().unwrap());
        assert!(sitting["mvpm_version"].is_string());
    }
    assert!(sittings[1]["command"].as_array().unwrap().iter().any(|a| a == "--resume"), "{record}");
    // "Already done" did no work and adds no sitting.
    succeeds(&refs(&train_args(&map, &env, &out, 300, &["--resume"])));
    let again: serde_json::Value =
        serde_json::from_slice(&fs::read(out.join("provenance.json")).unwrap()).unwrap();
    assert_eq!(again["sittings"].as_array().unwrap().len(), 2);

    let exp = dir.path().join("exp");
    let e = exp.to_str().unwrap();
    succeeds(&refs(&smoke("random,vdn", e)));
    let printed = stdout_of(&["report", e]);
    let section = printed.split("## Provenance").nth(1).unwrap_or_else(|| panic!("{printed}"));
    assert!(section.contains("- experiment: ") && section.contains(", done: mvpm "), "{section}");
    assert!(section.contains("- vdn-s0: ") && section.contains("experiment map2"), "{section}");
    let json: serde_json::Value = serde_json::from_str(&stdout_of(&["report", e, "--json"])).unwrap();
    assert_eq!(json["provenance"]["experiment"].as_array().unwrap().len(), 1, "{json}");
    assert_eq!(json["provenance"]["runs"]["vdn-s0"].as_array().unwrap().len(), 1, "{json}");
    // The summary file holds results only.
    assert!(!fs::read_to_string(exp.join("summary.md")).unwrap().contains("Provenance"));
}

/// `report DIR --marl-eval FILE`: marl-eval's nesting (environment, task,
/// algorithm, seed), each learner's evaluations during training as steps,
/// and every run's final episodes as its absolute metrics.
#[test]
fn an_experiment_exports_to_marl_evals_json() {
    let dir = tempfile::tempdir().unwrap();
    let exp = dir.path().join("exp");
    let e = exp.to_str().unwrap();
    let mut args = smoke("greedy,qmix", e);
    args.extend(["--set", "train.eval_interval=400"].map(String::from));
    succeeds(&refs(&args));
    let file = dir.path().join("marl-eval.json");
    succeeds(&["report", e, "--marl-eval", file.to_str().unwrap()]);
    let json: serde_json::Value = serde_json::from_slice(&fs::read(&file).unwrap()).unwrap();
    let task = &json["mvpm-spec"]["map2-a3"];
    let summary: serde_json::Value =
        serde_json::from_slice(&fs::read(exp.join("summary.json")).unwrap()).unwrap();
    for (algorithm, learner) in [("greedy", false), ("qmix", true)] {
        let run = &task[algorithm]["0"];
        let returns = run["absolute_metrics"]["return"].as_array().unwrap_or_else(|| panic!("{json}"));
        let row = summary.as_array().unwrap().iter().find(|r| r["algorithm"] == algorithm).unwrap();
        let mean = returns.iter().map(|v| v.as_f64().unwrap()).sum::<f64>() / returns.len() as f64;
        assert!(
            (mean - row["total_reward_mean"].as_f64().unwrap()).abs() < 1e-9,
            "{algorithm}: {mean} vs {row}"
        );
        let steps: Vec<u64> = run
            .as_object()
            .unwrap()
            .iter()
            .filter(|(k, _)| k.starts_with("step_"))
            .map(|(_, v)| v["step_count"].as_u64().unwrap())
            .collect();
        assert_eq!(!steps.is_empty(), learner, "{algorithm}: {steps:?}");
    }
    assert!(fails(&["report", "--marl-eval", "x.json", "--tables", e]).contains("--marl-eval"));
}
