//! What the runner's end-to-end tests share: the binary, one-line failure
//! checks, a tiny map and training run, and waiting on processes.

// Each test crate uses a part of this module.
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn mvpm() -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_mvpm"));
    cmd.current_dir(workspace()).env_remove("MVPM_MEMORY_LIMIT").env_remove("RAYON_NUM_THREADS");
    cmd
}

pub fn run(args: &[&str]) -> Output {
    mvpm().args(args).output().expect("mvpm runs")
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Fails with one line, never a panic; returns it.
pub fn fails(args: &[&str]) -> String {
    let out = run(args);
    let text = stderr(&out);
    assert!(!out.status.success(), "mvpm {args:?} succeeded: {text}");
    assert_ne!(out.status.code(), Some(101), "mvpm {args:?} panicked: {text}");
    assert!(!text.contains("panicked"), "{text}");
    text.lines().last().unwrap_or_default().to_string()
}

/// Fails with exactly one line on stderr and nothing on stdout, never a
/// panic or a backtrace (with `RUST_BACKTRACE` set to show one if it came);
/// returns the line.
pub fn fails_alone(args: &[&str]) -> String {
    let out = mvpm().args(args).env("RUST_BACKTRACE", "1").output().expect("mvpm runs");
    let text = stderr(&out);
    assert!(!out.status.success(), "mvpm {args:?} succeeded");
    assert_ne!(out.status.code(), Some(101), "mvpm {args:?} panicked: {text}");
    assert!(!text.contains("panicked") && !text.contains("backtrace"), "{text}");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1, "mvpm {args:?} printed {} lines: {text}", lines.len());
    assert!(out.stdout.is_empty(), "no output on error");
    lines[0].to_string()
}

/// Succeeds; returns its stdout.
pub fn stdout_of(args: &[&str]) -> String {
    let out = run(args);
    assert!(out.status.success(), "mvpm {args:?} failed: {}", stderr(&out));
    String::from_utf8(out.stdout).expect("utf-8 output")
}

pub fn succeeds(args: &[&str]) -> String {
    let out = run(args);
    assert!(out.status.success(), "mvpm {args:?} failed: {}", stderr(&out));
    stderr(&out)
}

/// A 10×10 map with T = 50 in `dir`: (map path, env config path).
pub fn tiny(dir: &Path) -> (String, String) {
    let map = dir.join("tiny.txt");
    fs::write(&map, "..........\n..........\n...####...\n..........\n..........\n......#...\n......#...\n..........\n..........\n..........\n").unwrap();
    let env = dir.join("env.toml");
    fs::write(&env, "[env]\nhorizon = 50\n").unwrap();
    (map.to_str().unwrap().into(), env.to_str().unwrap().into())
}

pub const TINY_SETS: [&str; 8] = [
    "train.n_envs=2",
    "train.buffer_transitions=400",
    "train.learning_starts=64",
    "train.batch_size=32",
    "train.checkpoint_interval=100",
    "train.eval_interval=0",
    "train.eval_episodes=1",
    "train.epsilon_anneal_steps=200",
];

/// `mvpm train` arguments of a tiny VDN run of `steps` steps into `out`;
/// a `--set` in `extra` replaces the tiny setting of its key.
pub fn train_args(map: &str, env: &str, out: &Path, steps: u64, extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = ["train", "--algo", "vdn", "--map", map, "--agents", "2", "--config", env]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let key = |set: &str| set.split('=').next().unwrap_or_default().to_string();
    let overridden: Vec<String> = extra.windows(2).filter(|w| w[0] == "--set").map(|w| key(w[1])).collect();
    for set in TINY_SETS.iter().map(|s| s.to_string()).chain([format!("train.env_steps={steps}")]) {
        if !overridden.contains(&key(&set)) {
            args.push("--set".into());
            args.push(set);
        }
    }
    args.extend(["--out".into(), out.to_str().unwrap().into()]);
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

/// A tiny VDN run of `steps` steps trained into `<dir>/run` (the `tiny`
/// map and config), with `extra` flags: (map path, env config path, run).
pub fn trained_tiny(dir: &Path, steps: u64, extra: &[&str]) -> (String, String, PathBuf) {
    let (map, env) = tiny(dir);
    let out = dir.join("run");
    succeeds(&refs(&train_args(&map, &env, &out, steps, extra)));
    (map, env, out)
}

pub fn refs(args: &[String]) -> Vec<&str> {
    args.iter().map(String::as_str).collect()
}

pub fn wait_for(what: &str, limit: Duration, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(start.elapsed() < limit, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(20));
    }
}

pub fn wait_child(child: &mut Child, limit: Duration) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("process {} did not end within {limit:?}", child.id());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Processes whose command line mentions `needle` (Linux).
pub fn processes_with(needle: &str) -> Vec<u32> {
    let mut found = Vec::new();
    for entry in fs::read_dir("/proc").unwrap().flatten() {
        let Ok(pid) = entry.file_name().to_string_lossy().parse::<u32>() else { continue };
        let Ok(cmdline) = fs::read(entry.path().join("cmdline")) else { continue };
        let text = String::from_utf8_lossy(&cmdline).replace('\0', " ");
        if text.contains(needle) && pid != std::process::id() {
            found.push(pid);
        }
    }
    found
}

#[allow(unsafe_code)]
pub fn signal(pid: u32, signal: i32) {
    // SAFETY: kill has no memory-safety preconditions.
    unsafe { libc::kill(pid as libc::pid_t, signal) };
}

/// `mvpm experiment` arguments of the smoke preset on map2 with 3 agents,
/// the algorithms `algos` (comma-separated), into `out`.
pub fn smoke(algos: &str, out: &str) -> Vec<String> {
    ["experiment", "map2", "--agents", "3", "--preset", "smoke", "--algos", algos, "--out", out]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The rows of a metrics file's text without the wall-time column (which
/// differs between any two runs by nature).
pub fn rows_but_wall(text: &str) -> Vec<String> {
    text.lines()
        .map(|l| {
            l.split(',').enumerate().filter(|(k, _)| *k != 9).map(|(_, f)| f).collect::<Vec<_>>().join(",")
        })
        .collect()
}

/// The rows of a run's metrics file without the wall-time column.
pub fn metrics_but_wall(path: &Path) -> Vec<String> {
    rows_but_wall(&fs::read_to_string(path).unwrap())
}

/// The checkpoint directories of run `run`, oldest first.
pub fn checkpoint_dirs(run: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = fs::read_dir(run.join("checkpoints"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir() && !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .collect();
    found.sort();
    found
}
