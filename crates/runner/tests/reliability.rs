//! Runs that cannot be broken: each case a user (or a cluster) could hit,
//! from two processes in one directory to a flipped byte in a checkpoint,
//! checked end to end on the `mvpm` binary, each bounded in time.

mod support;

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use support::*;

/// An experiment that runs for a while: map2, 3 agents, smoke budgets raised.
fn slow_experiment(out: &Path, extra: &[&str]) -> Command {
    let mut cmd = mvpm();
    cmd.args([
        "experiment",
        "map2",
        "--agents",
        "3",
        "--preset",
        "smoke",
        "--algos",
        "vdn,qmix",
        "--jobs",
        "2",
    ])
    .args(["--out", out.to_str().unwrap()])
    .args(extra)
    .stdout(Stdio::null())
    .stderr(Stdio::piped());
    cmd
}

#[test]
fn a_second_experiment_in_one_directory_is_refused_and_nothing_breaks() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let mut first = slow_experiment(&out, &[]).spawn().unwrap();
    wait_for("the first experiment's lock", Duration::from_secs(20), || {
        fs::read_to_string(out.join(".lock-shard-0-of-1")).is_ok_and(|t| t.trim() == first.id().to_string())
    });
    let line = fails(&refs(&smoke("vdn,qmix", out.to_str().unwrap())));
    assert!(line.contains(&format!("is in use by process {}", first.id())), "{line}");
    assert!(wait_child(&mut first, Duration::from_secs(120)).success());
    // Rerunning finds everything done and intact.
    let again = succeeds(&refs(&smoke("vdn,qmix", out.to_str().unwrap())));
    assert!(again.contains("2 already done, 0 to go"), "{again}");
    // Shards of one experiment run side by side on disjoint runs.
    let shards = dir.path().join("shards");
    let spawn_shard = |i: usize| {
        let mut cmd = slow_experiment(&shards, &["--shard", &format!("{i}/2")]);
        cmd.spawn().unwrap()
    };
    let (mut a, mut b) = (spawn_shard(0), spawn_shard(1));
    assert!(wait_child(&mut a, Duration::from_secs(120)).success());
    assert!(wait_child(&mut b, Duration::from_secs(120)).success());
    succeeds(&["report", shards.to_str().unwrap()]);
}

#[test]
fn killing_the_experiment_alone_stops_its_children() {
    let dir = tempfile::tempdir().unwrap();
    for (kind, sig) in [("SIGTERM", libc::SIGTERM), ("SIGKILL", libc::SIGKILL)] {
        let out = dir.path().join(format!("exp-{kind}"));
        let marker = out.to_str().unwrap().to_string();
        let mut parent = slow_experiment(&out, &[]).spawn().unwrap();
        wait_for("a training child", Duration::from_secs(30), || {
            processes_with(&marker).len() > 1 && out.join("train/qmix-s0/config.toml").exists()
        });
        signal(parent.id(), sig);
        let status = wait_child(&mut parent, Duration::from_secs(60));
        assert!(!status.success(), "{kind}: the experiment reports that it was stopped");
        wait_for("the children to end", Duration::from_secs(30), || processes_with(&marker).is_empty());
        // And the next run resumes what was left.
        let rerun = succeeds(&refs(&smoke("vdn,qmix", &marker)));
        assert!(rerun.contains("report: wrote"), "{kind}: {rerun}");
    }
}

/// `mvpm universal` waits on its children in worker threads; a signal to it
/// alone (a scheduler's `kill`) must reach the training running now, not
/// wait for it to finish.
#[test]
fn killing_the_universal_benchmark_alone_stops_its_training_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("universal");
    let marker = out.to_str().unwrap().to_string();
    let mut parent = mvpm()
        .args(["universal", "--preset", "quick", "--seeds", "1", "--profiles", "spec", "--jobs", "1"])
        .args(["--out", &marker])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let log = out.join("spec/train/kan-mix-s0.log");
    wait_for("a training child in its loop", Duration::from_secs(60), || {
        processes_with(&marker).len() > 1 && fs::read_to_string(&log).is_ok_and(|t| t.contains(" steps "))
    });
    signal(parent.id(), libc::SIGTERM);
    let status = wait_child(&mut parent, Duration::from_secs(30));
    assert!(!status.success(), "the benchmark reports that it was stopped");
    wait_for("the children to end", Duration::from_secs(30), || processes_with(&marker).is_empty());
    let text = fs::read_to_string(&log).unwrap();
    assert!(text.contains("stopped by SIGTERM"), "the training was stopped, not left to finish:\n{text}");
}

#[test]
fn a_truncated_metrics_file_is_refused_and_a_longer_one_cut_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 400, &[])));
    let metrics = out.join("metrics.csv");
    let whole = fs::read(&metrics).unwrap();
    fs::remove_file(out.join("DONE")).unwrap();
    // Rows after the checkpoint (a kill mid-write) are cut away exactly.
    let mut longer = whole.clone();
    longer.extend_from_slice(b"999999,99,1.0,0.5,");
    fs::write(&metrics, &longer).unwrap();
    succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert_eq!(fs::read(&metrics).unwrap(), whole);
    assert!(!whole.contains(&0), "no NUL bytes");
    // A file cut short of what the checkpoint accounts for is refused.
    fs::remove_file(out.join("DONE")).unwrap();
    fs::write(&metrics, &whole[..whole.len() / 2]).unwrap();
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(line.contains("metrics.csv") && line.contains("truncated"), "{line}");
}

#[test]
fn damaged_checkpoints_are_caught_and_resume_falls_back() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 400, &[])));
    let done = fs::read_to_string(out.join("metrics.csv")).unwrap();
    let kept = checkpoint_dirs(&out);
    assert_eq!(kept.len(), 2, "the newest two are kept");
    let flip = |path: &Path| {
        let mut bytes = fs::read(path).unwrap();
        let at = bytes.len() / 2;
        bytes[at] ^= 0x40;
        fs::write(path, bytes).unwrap();
    };
    // A flipped byte in the model: evaluation refuses, naming the file.
    flip(&kept[1].join("model.safetensors"));
    let line = fails(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--episodes",
        "1",
        "--checkpoint",
        out.to_str().unwrap(),
    ]);
    assert!(line.contains("model.safetensors") && line.contains("checksum"), "{line}");
    // Resume falls back to the previous checkpoint and ends where an intact run ends.
    fs::remove_file(out.join("DONE")).unwrap();
    let text = succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(text.contains("fails its checksum") && text.contains("trying an older checkpoint"), "{text}");
    assert_eq!(fs::read_to_string(out.join("metrics.csv")).unwrap(), strip_wall(&done, &out));
    // A flipped byte in the replay buffer: caught the same way.
    fs::remove_file(out.join("DONE")).unwrap();
    flip(&checkpoint_dirs(&out)[1].join("replay.bin"));
    let text = succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(text.contains("replay.bin fails its checksum"), "{text}");
}

/// `done` (a finished run's metrics) with the wall-time column taken from
/// the rerun in `out`, which differs by nature.
fn strip_wall(done: &str, out: &Path) -> String {
    let now = fs::read_to_string(out.join("metrics.csv")).unwrap();
    assert_eq!(rows_but_wall(done), rows_but_wall(&now), "the same rows but for wall time");
    now
}

#[test]
fn diverging_or_update_less_training_fails_before_done() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("nan");
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--set", "train.lr=1e300"])));
    assert!(line.contains("training diverged at update") && line.contains("environment steps"), "{line}");
    assert!(!out.join("DONE").exists());
    let never = dir.path().join("never");
    let line = fails(&refs(&train_args(&map, &env, &never, 400, &["--set", "train.batch_size=100000"])));
    assert!(
        line.contains("train.batch_size = 100000") && line.contains("no update could ever happen"),
        "{line}"
    );
    assert!(!never.join("config.toml").exists(), "refused before anything is written");
}

#[test]
fn resume_checks_the_config_and_extends_a_finished_run() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 200, &[])));
    let line = fails(&refs(&train_args(&map, &env, &out, 200, &["--resume", "--set", "train.lr=0.01"])));
    assert!(line.contains("train.lr is 0.001 in the stored run but 0.01"), "{line}");
    let mut qmix = train_args(&map, &env, &out, 200, &["--resume"]);
    qmix[2] = "qmix".into();
    let line = fails(&refs(&qmix));
    assert!(line.contains("algo is \"vdn\" in the stored run but \"qmix\""), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &out, 200, &["--resume", "--set", "algo=qmix"])));
    assert!(line.contains("contradicts --algo vdn"), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &out, 100, &["--resume"])));
    assert!(line.contains("train.env_steps") && line.contains("not shortened"), "{line}");
    // A larger budget continues the finished run.
    let text = succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(text.contains("extending the run from 200 to 400"), "{text}");
    assert!(fs::read_to_string(out.join("DONE")).unwrap().contains("env_steps = 400"));
}

#[test]
fn a_closed_stderr_does_not_stop_training() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let mut child =
        mvpm().args(refs(&train_args(&map, &env, &out, 400, &[]))).stderr(Stdio::piped()).spawn().unwrap();
    // Read one line, then close the pipe (`2>&1 | head -1`).
    let mut first = String::new();
    BufReader::new(child.stderr.take().unwrap()).read_line(&mut first).unwrap();
    assert!(wait_child(&mut child, Duration::from_secs(60)).success());
    assert!(out.join("DONE").exists());
}

#[test]
fn runs_that_would_not_fit_in_memory_are_refused_with_the_figure() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let big = dir.path().join("big.txt");
    fs::write(&big, format!("{}\n", ".".repeat(1000)).repeat(1000)).unwrap();
    // A limit fixed by hand, so the test does not depend on the machine.
    let args =
        train_args(big.to_str().unwrap(), &env, &out, 400, &["--set", "train.buffer_transitions=50000"]);
    let outcome = mvpm().args(refs(&args)).env("MVPM_MEMORY_LIMIT", "8G").output().unwrap();
    assert!(!outcome.status.success());
    let line = stderr(&outcome);
    assert!(line.contains("the replay buffer (1000×1000 map, 50000 transitions) needs 16.4 GB"), "{line}");
    assert!(line.contains("8.0 GB MVPM_MEMORY_LIMIT: lower train.buffer_transitions"), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--set", "agent.hidden=[100000, 100000]"])));
    assert!(line.contains("the networks") && line.contains("agent.hidden"), "{line}");
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--set", "train.n_envs=1000000"])));
    assert!(line.contains("1000000 environments") && line.contains("lower train.n_envs"), "{line}");
    // The limit can be set by hand.
    let line = mvpm()
        .args(refs(&train_args(&map, &env, &out, 400, &[])))
        .env("MVPM_MEMORY_LIMIT", "1M")
        .output()
        .map(|o| stderr(&o))
        .unwrap();
    assert!(line.contains("MVPM_MEMORY_LIMIT"), "{line}");
}

#[test]
fn experiments_redo_what_does_not_verify() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let o = out.to_str().unwrap();
    let args = [
        "experiment",
        "map2",
        "--agents",
        "3",
        "--preset",
        "smoke",
        "--algos",
        "random,vdn,qmix",
        "--out",
        o,
    ];
    succeeds(&args);
    fs::write(out.join("eval/qmix-s0.json"), "{ truncated").unwrap();
    fs::remove_dir_all(out.join("train/vdn-s0/checkpoints")).unwrap();
    let text = succeeds(&args);
    assert!(text.contains("eval/qmix-s0.json is unreadable") && text.contains("evaluating again"), "{text}");
    assert!(text.contains("train/vdn-s0") && text.contains("training again"), "{text}");
    fs::remove_dir_all(out.join("train/vdn-s0")).unwrap();
    let text = succeeds(&args);
    assert!(text.contains("train/vdn-s0 is missing: training again"), "{text}");
    assert!(succeeds(&args).contains("3 already done, 0 to go"));
}

#[test]
fn a_full_disk_names_the_file_and_leaves_no_partial_files() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    // `ulimit -f` makes writes past 200 KB fail, as a full disk does.
    let args =
        train_args(&map, &env, &out, 400, &[]).iter().map(|a| format!("'{a}'")).collect::<Vec<_>>().join(" ");
    let script = format!("ulimit -f 200; exec '{}' {args}", env!("CARGO_BIN_EXE_mvpm"));
    let outcome = Command::new("sh").arg("-c").arg(&script).current_dir(workspace()).output().unwrap();
    let text = stderr(&outcome);
    assert!(!outcome.status.success(), "{text}");
    assert!(text.contains("cannot write") && text.contains("File too large"), "{text}");
    let leftovers: Vec<String> = fs::read_dir(out.join("checkpoints"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // With room again the run resumes and finishes.
    succeeds(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(out.join("DONE").exists());
}

#[test]
fn a_report_on_a_full_disk_leaves_no_truncated_picture() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let o = out.to_str().unwrap();
    succeeds(&refs(&smoke("random,gbnn", o)));
    let picture = out.join("trajectories_gbnn.png");
    let whole = fs::read(&picture).unwrap();
    // 8 KB: the summaries fit, a picture does not.
    let script = format!("ulimit -f 16; exec '{}' report '{o}'", env!("CARGO_BIN_EXE_mvpm"));
    let outcome = Command::new("sh").arg("-c").arg(&script).current_dir(workspace()).output().unwrap();
    let text = stderr(&outcome);
    assert!(!outcome.status.success() && text.contains(".png") && text.contains("cannot write"), "{text}");
    assert_eq!(fs::read(&picture).unwrap(), whole, "the old picture is whole");
    let leftovers = fs::read_dir(&out)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .count();
    assert_eq!(leftovers, 0);
}

#[test]
fn checkpoints_evaluate_under_the_config_given() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    succeeds(&refs(&train_args(&map, &env, &out, 200, &[])));
    let shorter = dir.path().join("short.toml");
    fs::write(&shorter, "[env]\nhorizon = 20\n").unwrap();
    let eval = run(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--episodes",
        "1",
        "--json",
        "--checkpoint",
        out.to_str().unwrap(),
        "--config",
        shorter.to_str().unwrap(),
    ]);
    assert!(eval.status.success(), "{}", stderr(&eval));
    assert!(stderr(&eval).contains("changes horizon"), "{}", stderr(&eval));
    let record: serde_json::Value = serde_json::from_slice(&eval.stdout).unwrap();
    assert!(record["max_idleness"]["mean"].as_f64().unwrap() <= 20.0);
    let zero = dir.path().join("zero.toml");
    fs::write(&zero, "[env]\nhorizon = 0\n").unwrap();
    let line = fails(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--checkpoint",
        out.to_str().unwrap(),
        "--config",
        zero.to_str().unwrap(),
    ]);
    assert!(line.contains("zero.toml") && line.contains("horizon"), "{line}");
    // Another map is allowed, and said.
    let other = dir.path().join("other.txt");
    fs::write(&other, "..........\n".repeat(10)).unwrap();
    let eval = run(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        other.to_str().unwrap(),
        "--agents",
        "2",
        "--episodes",
        "1",
        "--checkpoint",
        out.to_str().unwrap(),
    ]);
    assert!(eval.status.success() && stderr(&eval).contains("generalises"), "{}", stderr(&eval));
}

#[test]
fn messages_blame_the_source_and_odd_flags_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let bad_file = dir.path().join("bad.toml");
    fs::write(&bad_file, "[env]\nhorizon = 50\n[train]\nlr = -1.0\n").unwrap();
    let mut args = train_args(&map, bad_file.to_str().unwrap(), &out, 200, &["--set", "train.gamma=0.9"]);
    let line = fails(&refs(&args));
    assert!(line.contains("bad.toml") && line.contains("train.lr") && !line.contains("--set"), "{line}");
    args = train_args(&map, &env, &out, 200, &["--set", "train.gamma=7", "--set", "train.lr=0.01"]);
    let line = fails(&refs(&args));
    assert!(line.contains("--set train.gamma=7") && line.contains("gamma"), "{line}");
    let line =
        fails(&refs(&train_args(&map, &env, &out, 200, &["--set", "train.lr=0.1", "--set", "train.lr=0.2"])));
    assert!(line.contains("--set train.lr=0.1") && line.contains("--set train.lr=0.2"), "{line}");
    let line = fails(&["experiment", "map2", "--agents", "3", "--jobs", "0", "--out", out.to_str().unwrap()]);
    assert!(line.contains("--jobs must be at least 1"), "{line}");
    let line = fails(&["eval", "--algo", "random", "--map", &map, "--agents", "2", "--entropy-map"]);
    assert!(line.contains("--json"), "{line}");
}

#[test]
fn the_users_thread_budget_is_the_experiments() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let outcome = mvpm()
        .args([
            "experiment",
            "map2",
            "--agents",
            "3",
            "--preset",
            "smoke",
            "--algos",
            "random,vdn",
            "--jobs",
            "1",
            "--out",
            out.to_str().unwrap(),
        ])
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .unwrap();
    assert!(outcome.status.success(), "{}", stderr(&outcome));
    assert!(stderr(&outcome).contains("1 at a time with 1 thread(s) each"), "{}", stderr(&outcome));
}

#[test]
fn an_experiments_recipe_key_reaches_its_runs_and_is_not_mixed_with_another() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let out_str = out.to_str().unwrap();
    let mut args = smoke("vdn,qmix", out_str);
    args.extend(["--set", "qmix:train.gamma=0.9", "--set", "train.lr_finish=0.0005"].map(String::from));
    succeeds(&refs(&args));
    let spec = fs::read_to_string(out.join("experiment.toml")).unwrap();
    assert!(
        spec.contains("\"qmix:train.gamma=0.9\"") && spec.contains("\"train.lr_finish=0.0005\""),
        "{spec}"
    );
    let config = |run: &str| -> toml::Table {
        fs::read_to_string(out.join("train").join(run).join("config.toml")).unwrap().parse().unwrap()
    };
    let (qmix, vdn) = (config("qmix-s0"), config("vdn-s0"));
    assert_eq!(qmix["train"]["gamma"].as_float(), Some(0.9));
    assert_eq!(vdn["train"]["gamma"].as_float(), Some(0.99), "the key was for QMIX only");
    for run in [&qmix, &vdn] {
        assert_eq!(run["train"]["lr_finish"].as_float(), Some(0.0005));
    }
    // The same directory with another recipe, or none, is refused; the same one is done.
    let mut other = smoke("vdn,qmix", out_str);
    other.extend(["--set", "qmix:train.gamma=0.8", "--set", "train.lr_finish=0.0005"].map(String::from));
    for refused in [other, smoke("vdn,qmix", out_str)] {
        let line = fails(&refs(&refused));
        assert!(line.contains("was made with budget.recipe = ["), "names the option that changed: {line}");
    }
    assert!(succeeds(&refs(&args)).contains("2 already done, 0 to go"));
}
