//! `mvpm train` end to end: the run directory, evaluation from a checkpoint,
//! config errors, and a killed run resumed to the uninterrupted result.

mod support;

use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

const TINY: &str =
    "..........\n..........\n...####...\n..........\n..........\n......#...\n......#...\n..........\n";

/// `mvpm` on one thread.
fn one_thread(args: &[&str]) -> Output {
    support::mvpm().args(args).env("RAYON_NUM_THREADS", "1").output().expect("mvpm runs")
}

fn map(dir: &Path) -> String {
    let path = dir.join("tiny.txt");
    std::fs::write(&path, TINY).unwrap();
    path.display().to_string()
}

/// `train` on the tiny map with T = 20 and a checkpoint after every batch.
fn train_args(map: &str, out: &Path, algo: &'static str, env_steps: u32) -> Vec<String> {
    let mut args: Vec<String> =
        ["train", "--algo", algo, "--map", map, "--agents", "2", "--seed", "5", "--out"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    args.push(out.display().to_string());
    for set in [
        "env.horizon=20".to_string(),
        format!("train.env_steps={env_steps}"),
        "train.n_envs=2".into(),
        "train.buffer_transitions=400".into(),
        "train.learning_starts=64".into(),
        "train.batch_size=32".into(),
        "train.update_interval=2".into(),
        "train.epsilon_anneal_steps=400".into(),
        "train.eval_interval=200".into(),
        "train.eval_episodes=1".into(),
        "train.checkpoint_interval=40".into(),
    ] {
        args.push("--set".into());
        args.push(set);
    }
    args
}

fn run_ok(args: &[String]) {
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = one_thread(&refs);
    assert!(out.status.success(), "mvpm {args:?}: {}", String::from_utf8_lossy(&out.stderr));
}

/// metrics.csv without its wall-clock column.
fn rows_without_wall_time(dir: &Path) -> Vec<String> {
    support::metrics_but_wall(&dir.join("metrics.csv"))
}

fn latest_model(dir: &Path) -> std::collections::HashMap<String, candle_core::Tensor> {
    let name = std::fs::read_to_string(dir.join("checkpoints/latest")).unwrap();
    candle_core::safetensors::load(
        dir.join("checkpoints").join(name.trim()).join("model.safetensors"),
        &candle_core::Device::Cpu,
    )
    .unwrap()
}

#[test]
fn a_run_directory_holds_config_metrics_checkpoints_and_evaluates() {
    let tmp = tempfile::tempdir().unwrap();
    let map = map(tmp.path());
    let out = tmp.path().join("run");
    run_ok(&train_args(&map, &out, "qmix", 200));
    for file in ["config.toml", "metrics.csv", "DONE", "checkpoints/latest"] {
        assert!(out.join(file).exists(), "{file} missing");
    }
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    assert!(
        config.contains("algo = \"qmix\"")
            && config.contains("horizon = 20")
            && config.contains("env_steps = 200")
    );
    let metrics = std::fs::read_to_string(out.join("metrics.csv")).unwrap();
    let header = metrics.lines().next().unwrap();
    assert_eq!(
        header,
        "env_steps,episode,return,coverage,loss,grad_norm,td_error_abs,q_taken_mean,epsilon,wall_s,eval_return,eval_coverage,eval_catch_rate"
    );
    assert_eq!(metrics.lines().count(), 1 + 10, "one row per episode: 200 steps / 20");
    let state = std::fs::read_to_string(
        out.join("checkpoints")
            .join(std::fs::read_to_string(out.join("checkpoints/latest")).unwrap().trim())
            .join("state.json"),
    )
    .unwrap();
    assert!(state.contains("\"env_steps\": 200"), "{state}");

    let eval = one_thread(&[
        "eval",
        "--algo",
        "qmix",
        "--map",
        &map,
        "--agents",
        "2",
        "--episodes",
        "3",
        "--checkpoint",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(eval.status.success(), "{}", String::from_utf8_lossy(&eval.stderr));
    let record: serde_json::Value = serde_json::from_slice(&eval.stdout).unwrap();
    assert_eq!(record["algorithm"], "qmix");
    assert_eq!(record["per_episode"].as_array().unwrap().len(), 3);
    assert!(record["coverage_rate"]["mean"].as_f64().unwrap() > 0.0);
    assert!(record["model"]["agent_params"].as_u64().unwrap() > 0);

    // The wrong learner for the run, and a rerun without --resume, are refused.
    let wrong = one_thread(&[
        "eval",
        "--algo",
        "vdn",
        "--map",
        &map,
        "--agents",
        "2",
        "--checkpoint",
        out.to_str().unwrap(),
    ]);
    assert!(!wrong.status.success() && String::from_utf8_lossy(&wrong.stderr).contains("trained qmix"));
    let mut again = train_args(&map, &out, "qmix", 200);
    again.retain(|a| a != "--resume");
    let refs: Vec<&str> = again.iter().map(String::as_str).collect();
    let rerun = one_thread(&refs);
    assert!(!rerun.status.success() && String::from_utf8_lossy(&rerun.stderr).contains("--resume"));
}

#[test]
fn config_errors_name_the_key() {
    let tmp = tempfile::tempdir().unwrap();
    let map = map(tmp.path());
    let out = tmp.path().join("run");
    for (set, needle) in [
        ("train.bogus=1", "bogus"),
        ("train.lr=-1", "train.lr"),
        ("agent.hidden=\"wide\"", "hidden"),
        ("env.horizon=0", "horizon"),
        ("train.env_steps=0", "env_steps"),
    ] {
        let o = one_thread(&[
            "train",
            "--algo",
            "kan-mix",
            "--map",
            &map,
            "--agents",
            "2",
            "--out",
            out.to_str().unwrap(),
            "--set",
            set,
        ]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "--set {set} accepted");
        assert_eq!(stderr.lines().count(), 1, "--set {set}: {stderr}");
        assert!(stderr.contains(needle) && !stderr.contains("panicked"), "--set {set}: {stderr}");
    }
}

#[test]
fn a_killed_run_resumes_to_the_uninterrupted_result() {
    let tmp = tempfile::tempdir().unwrap();
    let map = map(tmp.path());
    for algo in ["qmix", "kan-mix"] {
        let whole = tmp.path().join(format!("{algo}-whole"));
        run_ok(&train_args(&map, &whole, algo, 1600));

        let killed: PathBuf = tmp.path().join(format!("{algo}-killed"));
        let args = train_args(&map, &killed, algo, 1600);
        let mut child = support::mvpm()
            .args(&args)
            .env("RAYON_NUM_THREADS", "1")
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Kill it once a few checkpoints exist, wherever it is.
        let start = Instant::now();
        while !killed.join("checkpoints/latest").exists()
            || std::fs::read_to_string(killed.join("checkpoints/latest")).unwrap_or_default().trim()
                < "000000000200"
        {
            assert!(start.elapsed() < Duration::from_secs(60), "no checkpoint appeared");
            std::thread::sleep(Duration::from_millis(5));
        }
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(!killed.join("DONE").exists(), "{algo}: the run finished before it was killed");

        let mut resume = args.clone();
        resume.push("--resume".into());
        run_ok(&resume);
        assert_eq!(rows_without_wall_time(&whole), rows_without_wall_time(&killed), "{algo}: metrics differ");
        let (a, b) = (latest_model(&whole), latest_model(&killed));
        assert_eq!(a.len(), b.len());
        for (name, t) in &a {
            let diff = (t - &b[name])
                .unwrap()
                .abs()
                .unwrap()
                .flatten_all()
                .unwrap()
                .max(0)
                .unwrap()
                .to_scalar::<f32>()
                .unwrap();
            assert_eq!(diff, 0.0, "{algo}: tensor {name} differs");
        }
    }
}
