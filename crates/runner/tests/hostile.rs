//! Runs that cannot be fooled: the second hostile round. Each case is one a
//! user or a cluster hits, checked end to end on the `mvpm` binary: a map
//! edited under a run, a finished run whose metrics were cut, a checkpoint
//! evaluated elsewhere or holding a NaN, a run extended past its budget, a
//! report over unfinished runs, a stop asked for mid-batch, runs that would
//! fill the memory, sizes without bound, and odd seeds and paths.

mod support;

use std::fs;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use support::*;

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

fn newest_checkpoint(run: &Path) -> PathBuf {
    checkpoint_dirs(run).pop().unwrap()
}

#[test]
fn resume_compares_the_maps_contents_not_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 200, &[])));
    assert_eq!(fs::read(out.join("map.txt")).unwrap(), fs::read(&map).unwrap(), "the run keeps its map");
    // The same file spelled another way (relative to another directory) resumes.
    let relative = format!("./{}", Path::new(&map).file_name().unwrap().to_str().unwrap());
    let mut args = train_args(&relative, &env, &out, 300, &["--resume"]);
    let outcome = mvpm().args(refs(&args)).current_dir(dir.path()).output().unwrap();
    assert!(outcome.status.success(), "{}", stderr(&outcome));
    assert!(stderr(&outcome).contains("extending the run from 200 to 300"), "{}", stderr(&outcome));
    // Another map under the very same path is refused, naming the row.
    let edited = fs::read_to_string(&map).unwrap().replacen("...####...", "...#####..", 1);
    fs::write(&map, edited).unwrap();
    args = train_args(&map, &env, &out, 400, &["--resume"]);
    let line = fails(&refs(&args));
    assert!(line.contains("row 3 is `...#####..`") && line.contains("trained with `...####...`"), "{line}");
    assert!(line.contains("refusing to resume"), "{line}");
}

#[test]
fn a_finished_run_is_done_only_while_its_files_verify() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 400, &[])));
    let metrics = out.join("metrics.csv");
    let whole = fs::read(&metrics).unwrap();
    let intact = metrics_but_wall(&metrics);
    // Cut to the rows the older checkpoint accounts for and a bit: resume
    // rebuilds the rest from that checkpoint, exactly.
    let lines: Vec<&[u8]> = whole.split_inclusive(|&b| b == b'\n').collect();
    let cut: Vec<u8> = lines[..lines.len() - 1].concat();
    fs::write(&metrics, &cut[..cut.len() - 5]).unwrap();
    let text = succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(text.contains("metrics.csv holds") && text.contains("continuing"), "{text}");
    assert!(!text.contains("already done"), "{text}");
    assert_eq!(metrics_but_wall(&metrics), intact);
    // Cut below every checkpoint: refused, saying why.
    fs::write(&metrics, &whole[..whole.len() / 3]).unwrap();
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(line.contains("metrics.csv") && line.contains("no checkpoint"), "{line}");
}

#[test]
fn an_experiment_retrains_a_finished_run_whose_metrics_were_cut() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let args = [
        "experiment",
        "map2",
        "--agents",
        "3",
        "--preset",
        "smoke",
        "--algos",
        "random,iql",
        "--out",
        s(&out),
    ];
    succeeds(&args);
    let metrics = out.join("train/iql-s0/metrics.csv");
    let intact = metrics_but_wall(&metrics);
    let text = fs::read_to_string(&metrics).unwrap();
    let three: String = text.lines().take(4).map(|l| format!("{l}\n")).collect();
    fs::write(&metrics, three).unwrap();
    let rerun = succeeds(&args);
    assert!(rerun.contains("train/iql-s0") && rerun.contains("training again"), "{rerun}");
    assert!(!rerun.contains("2 already done"), "{rerun}");
    assert_eq!(metrics_but_wall(&metrics), intact, "retrained to the same rows");
}

#[test]
fn evaluating_a_checkpoint_elsewhere_says_where_each_setting_comes_from() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 200, &[])));
    let wide = dir.path().join("wide.toml");
    fs::write(&wide, "[env]\nsensor_radius = 2\n").unwrap();
    let eval = |map: &str, extra: &[&str]| {
        let mut args = vec!["eval", "--algo", "vdn", "--map", map, "--agents", "2", "--episodes", "1"];
        args.extend(["--checkpoint", s(&out)]);
        args.extend(extra);
        run(&args)
    };
    // Another map: its own horizon would be 1000; the checkpoint's 50 is
    // used, and said.
    let other = dir.path().join("open.txt");
    fs::write(&other, "..........\n".repeat(10)).unwrap();
    let outcome = eval(s(&other), &[]);
    let text = stderr(&outcome);
    assert!(outcome.status.success(), "{text}");
    assert!(
        text.contains("from the checkpoint")
            && text.contains("horizon = 50 (the map and flags alone give 1000)"),
        "{text}"
    );
    assert!(text.contains("generalises"), "{text}");
    // A --config setting that differs from training is named with both values.
    let text = stderr(&eval(&map, &["--config", s(&wide)]));
    assert!(text.contains("changes sensor_radius to 2") && text.contains("trained with 1"), "{text}");
    // The map it was trained on, under another spelling, is no generalisation.
    let outcome = mvpm()
        .args(["eval", "--algo", "vdn", "--map", "./tiny.txt", "--agents", "2", "--episodes", "1"])
        .args(["--checkpoint", s(&out), "--config", &env])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(outcome.status.success() && !stderr(&outcome).contains("generalises"), "{}", stderr(&outcome));
}

/// Writes a NaN into the first value of tensor `name` of a checkpoint's
/// model and fixes the manifest up to match, as a careful hand would.
fn poison(checkpoint: &Path, name: &str) {
    let model = checkpoint.join("model.safetensors");
    let mut bytes = fs::read(&model).unwrap();
    let header_len = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let header: serde_json::Value = serde_json::from_slice(&bytes[8..8 + header_len]).unwrap();
    let start = header[name]["data_offsets"][0].as_u64().unwrap() as usize + 8 + header_len;
    bytes[start..start + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    fs::write(&model, &bytes).unwrap();
    let manifest_path = checkpoint.join("MANIFEST.json");
    let mut manifest: serde_json::Value = serde_json::from_slice(&fs::read(&manifest_path).unwrap()).unwrap();
    manifest["files"]["model.safetensors"] =
        serde_json::json!({ "bytes": bytes.len(), "crc32": crc32fast::hash(&bytes) });
    fs::write(&manifest_path, serde_json::to_vec_pretty(&manifest).unwrap()).unwrap();
}

#[test]
fn non_finite_weights_are_refused_naming_the_tensor() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 400, &[])));
    for checkpoint in fs::read_dir(out.join("checkpoints")).unwrap().flatten().map(|e| e.path()) {
        if checkpoint.is_dir() {
            poison(&checkpoint, "online.agent.layer0.weight");
        }
    }
    let line = fails(&["eval", "--algo", "vdn", "--map", &map, "--agents", "2", "--checkpoint", s(&out)]);
    assert!(line.contains("online.agent.layer0.weight") && line.contains("non-finite"), "{line}");
    let line = fails(&[
        "render",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--checkpoint",
        s(&out),
        "--out",
        s(&dir.path().join("pictures")),
    ]);
    assert!(line.contains("online.agent.layer0.weight"), "{line}");
    fs::remove_file(out.join("DONE")).unwrap();
    let line = fails(&refs(&train_args(&map, &env, &out, 600, &["--resume"])));
    assert!(line.contains("online.agent.layer0.weight") && line.contains("non-finite"), "{line}");
}

#[test]
fn an_extended_run_evaluates_as_a_fresh_run_of_its_length() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let (extended, fresh) = (dir.path().join("extended"), dir.path().join("fresh"));
    succeeds(&refs(&train_args(&map, &env, &extended, 200, &[])));
    succeeds(&refs(&train_args(&map, &env, &extended, 400, &["--resume"])));
    succeeds(&refs(&train_args(&map, &env, &fresh, 400, &[])));
    let (a, b) =
        (metrics_but_wall(&extended.join("metrics.csv")), metrics_but_wall(&fresh.join("metrics.csv")));
    assert_eq!(a.len(), b.len());
    // Every row is the same but the old end's, which the extended run also
    // evaluated (its eval columns are the documented difference).
    let eval_free = |row: &str| row.split(',').take(9).collect::<Vec<_>>().join(",");
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(eval_free(x), eval_free(y), "row {k}");
    }
    assert_eq!(a.last(), b.last(), "the final evaluation is the fresh run's");
    let model = |run: &Path| fs::read(newest_checkpoint(run).join("model.safetensors")).unwrap();
    assert_eq!(model(&extended), model(&fresh));
}

#[test]
fn a_partial_report_says_which_runs_are_missing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    succeeds(&refs(&smoke("random,gbnn", s(&out))));
    fs::remove_file(out.join("eval/gbnn.json")).unwrap();
    succeeds(&["report", s(&out)]);
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("**Partial report:** 1 of 2 runs are not finished and are left out: gbnn."), "{md}");
    let csv = fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",missing_runs"), "{csv}");
    assert!(csv.lines().any(|l| l.starts_with("gbnn,0,0,") && l.ends_with(",gbnn")), "{csv}");
    let json: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let gbnn = json.as_array().unwrap().iter().find(|r| r["algorithm"] == "gbnn").unwrap();
    assert_eq!(gbnn["missing"], serde_json::json!(["gbnn"]));
    // Complete again: no trace of the note.
    succeeds(&refs(&smoke("random,gbnn", s(&out))));
    assert!(!fs::read_to_string(out.join("summary.md")).unwrap().contains("Partial"));
    assert!(!fs::read_to_string(out.join("summary.csv")).unwrap().contains("missing_runs"));
}

#[test]
fn a_stop_mid_batch_ends_within_two_seconds_and_resumes_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let (map, _) = tiny(dir.path());
    let env = dir.path().join("long.toml");
    // Batches of 2 × 1500 steps with two updates per step take seconds.
    fs::write(&env, "[env]\nhorizon = 1500\n").unwrap();
    let sets = [
        "--set",
        "train.buffer_transitions=6000",
        "--set",
        "train.batch_size=128",
        "--set",
        "train.update_interval=1",
    ];
    let (stopped, whole) = (dir.path().join("stopped"), dir.path().join("whole"));
    succeeds(&refs(&train_args(&map, s(&env), &whole, 6000, &sets)));
    let mut child = mvpm().args(refs(&train_args(&map, s(&env), &stopped, 6000, &sets))).spawn().unwrap();
    // Right after the first batch's checkpoint: the signal lands inside the second batch.
    wait_for("the first checkpoint", Duration::from_secs(120), || {
        fs::read_to_string(stopped.join("checkpoints/latest")).is_ok()
    });
    let asked = Instant::now();
    signal(child.id(), libc::SIGTERM);
    let status = wait_child(&mut child, Duration::from_secs(60));
    let latency = asked.elapsed();
    assert_eq!(status.code(), Some(128 + libc::SIGTERM), "{status:?}");
    assert!(latency < Duration::from_secs(2), "the stop took {latency:?}");
    assert!(!stopped.join("DONE").exists());
    succeeds(&refs(&train_args(&map, s(&env), &stopped, 6000, &[&sets[..], &["--resume"]].concat())));
    assert_eq!(metrics_but_wall(&stopped.join("metrics.csv")), metrics_but_wall(&whole.join("metrics.csv")));
    let model = |run: &Path| fs::read(newest_checkpoint(run).join("model.safetensors")).unwrap();
    assert_eq!(model(&stopped), model(&whole));
}

#[test]
fn runs_are_refused_past_eighty_percent_of_the_available_memory() {
    let dir = tempfile::tempdir().unwrap();
    let (_, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let big = dir.path().join("big.txt");
    fs::write(&big, format!("{}\n", ".".repeat(1000)).repeat(1000)).unwrap();
    // 16.4 GB for 50000 transitions: 30000 need 9.8 GB, under 10 GB
    // available but past the 8 GB that leaves the machine room.
    let args = train_args(s(&big), &env, &out, 400, &["--set", "train.buffer_transitions=30000"]);
    let outcome = mvpm().args(refs(&args)).env("MVPM_MEMORY_AVAILABLE", "10G").output().unwrap();
    let line = stderr(&outcome);
    assert!(!outcome.status.success(), "{line}");
    assert!(line.contains("8.0 GB allowed (80 % of 10.0 GB available)"), "{line}");
    assert!(line.contains("lower train.buffer_transitions (or set MVPM_MEMORY_LIMIT)"), "{line}");
    assert!(!out.join("config.toml").exists(), "refused before anything is written");
}

#[test]
fn every_count_is_bounded_before_anything_starts() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let started = Instant::now();
    let line = fails(&refs(&train_args(
        &map,
        &env,
        &out,
        200,
        &["--set", "agent.kan_grid_size=10000", "--set", "algo=vdn"],
    )));
    assert!(line.contains("agent.kan_grid_size must be in 1..=1000, got 10000"), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &out, 200, &["--set", "train.eval_episodes=4000000000"])));
    assert!(line.contains("train.eval_episodes must be at most 100000"), "{line}");
    let line =
        fails(&["eval", "--algo", "random", "--map", &map, "--agents", "2", "--episodes", "1000000000"]);
    assert_eq!(line, "mvpm: --episodes must be at most 1000000, got 1000000000");
    let line =
        fails(&["experiment", "map2", "--agents", "3", "--seeds", "18446744073709551615", "--out", s(&out)]);
    assert!(line.contains("--seeds must be at most 1000"), "{line}");
    let line = fails(&["experiment", "map2", "--agents", "3", "--jobs", "100000", "--out", s(&out)]);
    assert!(line.contains("--jobs must be at most 1024"), "{line}");
    assert!(started.elapsed() < Duration::from_secs(30), "refusals are immediate");
}

#[test]
fn the_largest_seed_is_a_seed_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let max = u64::MAX.to_string();
    succeeds(&refs(&train_args(&map, &env, &out, 200, &["--seed", &max])));
    assert!(fs::read_to_string(out.join("config.toml")).unwrap().contains(&format!("seed = \"{max}\"")));
    succeeds(&refs(&train_args(&map, &env, &out, 300, &["--seed", &max, "--resume"])));
    succeeds(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--episodes",
        "1",
        "--seed",
        &max,
        "--checkpoint",
        s(&out),
    ]);
    let rollout = run(&["rollout", "--map", &map, "--agents", "2", "--seed", &max, "--steps", "3"]);
    assert!(rollout.status.success(), "{}", stderr(&rollout));
}

#[test]
fn an_out_that_is_not_a_directory_is_named_as_such() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let file = dir.path().join("a-file");
    fs::write(&file, "x").unwrap();
    let dangling = dir.path().join("dangling");
    std::os::unix::fs::symlink(dir.path().join("nowhere"), &dangling).unwrap();
    let line = fails(&refs(&train_args(&map, &env, &file, 200, &[])));
    assert!(line.ends_with("a-file exists and is not a directory; choose another path"), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &dangling, 200, &[])));
    assert!(line.contains("dangling exists and is a symbolic link to no directory"), "{line}");
    let line =
        fails(&["experiment", "map2", "--agents", "3", "--preset", "smoke", "--out", s(&file.join("exp"))]);
    assert!(line.contains("a-file exists and is not a directory"), "{line}");
}

#[test]
fn checkpoint_files_share_one_mode() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 200, &[])));
    let checkpoint = newest_checkpoint(&out);
    let mode = |name: &str| fs::metadata(checkpoint.join(name)).unwrap().permissions().mode() & 0o777;
    let expected = mode("state.json");
    for name in ["model.safetensors", "replay.bin", "MANIFEST.json"] {
        assert_eq!(mode(name), expected, "{name}: {:o} against state.json's {expected:o}", mode(name));
    }
}

#[test]
fn the_papers_top_models_protocol_is_beside_the_all_seeds_mean() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let mut args = smoke("random,iql", s(&out));
    args.extend(["--seeds".into(), "3".into()]);
    succeeds(&refs(&args));
    let text = run(&["report", s(&out), "--top", "34", "--json"]);
    assert!(text.status.success(), "{}", stderr(&text));
    let json: serde_json::Value = serde_json::from_slice(&text.stdout).unwrap();
    let episodes = |rows: &serde_json::Value, algo: &str| {
        rows.as_array().unwrap().iter().find(|r| r["algorithm"] == algo).unwrap()["episodes"]
            .as_u64()
            .unwrap()
    };
    // Smoke runs evaluate 2 episodes each: all 3 seeds, or the best 2 (34 % of 3, rounded up).
    assert_eq!((episodes(&json["rows"], "iql"), episodes(&json["top_rows"], "iql")), (6, 4));
    assert_eq!(episodes(&json["top_rows"], "random"), episodes(&json["rows"], "random"));
    let md = fs::read_to_string(out.join("summary.md")).unwrap();
    let (all, top) =
        md.split_once("## The paper's protocol: the top 34 % of the models by total reward").unwrap();
    assert!(all.contains("| iql | 6 |") && top.contains("| iql | 4 |"), "{md}");
    let line = fails(&["report", s(&out), "--top", "0"]);
    assert!(line.contains("--top must be a percentage in (0, 100]"), "{line}");
}
