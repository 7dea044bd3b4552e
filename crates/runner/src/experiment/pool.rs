//! The process pool of an experiment: each run a chain of child processes
//! (this same binary), `train --resume` then `eval`, `--jobs` at a time with
//! the cores split between them, and a status line every 30 s.

use std::collections::{BTreeMap, VecDeque};
use std::fs;
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex, mpsc};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use env_grid::RewardKind;

use super::Spec;
use super::grid::Run;
use crate::train::write_atomic;

enum Event {
    Started(String),
    Finished(String, Result<Duration, String>),
}

/// Runs the pending runs on `jobs` workers; returns the failures.
pub fn execute(
    dir: &Path,
    spec: &Spec,
    pending: Vec<Run>,
    jobs: usize,
    threads: usize,
) -> Result<Vec<String>> {
    let total = pending.len();
    let queue = Arc::new(Mutex::new(VecDeque::from(pending)));
    let (tx, rx) = mpsc::channel();
    let exe = std::env::current_exe().context("cannot find the mvpm executable")?;
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            let (queue, tx, exe) = (Arc::clone(&queue), tx.clone(), exe.clone());
            scope.spawn(move || {
                loop {
                    let next = queue.lock().ok().and_then(|mut q| q.pop_front());
                    let Some(run) = next else { break };
                    let _ = tx.send(Event::Started(run.id()));
                    let start = Instant::now();
                    let outcome = run_one(&exe, dir, spec, &run, threads).map(|()| start.elapsed());
                    let _ = tx.send(Event::Finished(run.id(), outcome.map_err(|e| format!("{e:#}"))));
                }
            });
        }
        drop(tx);
        let mut done = 0;
        let mut failures = Vec::new();
        let mut running: BTreeMap<String, Instant> = BTreeMap::new();
        let mut last_status = Instant::now();
        loop {
            match rx.recv_timeout(Duration::from_secs(1)) {
                Ok(Event::Started(id)) => {
                    eprintln!("[{done}/{total}] {id}: started");
                    running.insert(id, Instant::now());
                }
                Ok(Event::Finished(id, outcome)) => {
                    done += 1;
                    running.remove(&id);
                    match outcome {
                        Ok(took) => {
                            eprintln!("[{done}/{total}] {id}: done in {:.1} min", took.as_secs_f64() / 60.0)
                        }
                        Err(e) => {
                            eprintln!("[{done}/{total}] {id}: FAILED: {e}");
                            failures.push(format!("{id}: {e}"));
                        }
                    }
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if last_status.elapsed() >= Duration::from_secs(30) && !running.is_empty() {
                        last_status = Instant::now();
                        let status: Vec<String> =
                            running.keys().map(|id| format!("{id} {}", progress_of(dir, spec, id))).collect();
                        eprintln!("[{done}/{total}] running: {}", status.join(", "));
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        Ok(failures)
    })
}

/// "env_steps/budget" of a learner run from its metrics.csv.
fn progress_of(dir: &Path, spec: &Spec, id: &str) -> String {
    let metrics = dir.join("train").join(id).join("metrics.csv");
    let last = fs::read_to_string(metrics).ok().and_then(|t| t.lines().last().map(str::to_string));
    let steps = last.and_then(|l| l.split(',').next().and_then(|s| s.parse::<u64>().ok()));
    let budget = spec.budget.env_steps;
    match steps {
        Some(s) => format!("{s}/{budget} steps"),
        None => "evaluating".into(),
    }
}

fn run_one(exe: &Path, dir: &Path, spec: &Spec, run: &Run, threads: usize) -> Result<()> {
    let env_toml = dir.join("env.toml");
    let common = |cmd: &mut Command| {
        cmd.arg("--map")
            .arg(&spec.map_path)
            .arg("--agents")
            .arg(spec.n_agents.to_string())
            .env("RAYON_NUM_THREADS", threads.to_string());
    };
    if let Some((algo, reward)) = run.kind.learner() {
        let out = run.train_dir(dir);
        fs::create_dir_all(&out)?;
        let log = fs::OpenOptions::new().create(true).append(true).open(out.join("train.log"))?;
        let mut cmd = Command::new(exe);
        cmd.arg("train").arg("--algo").arg(algo.name());
        common(&mut cmd);
        cmd.arg("--config")
            .arg(&env_toml)
            .arg("--seed")
            .arg(run.seed.to_string())
            .arg("--out")
            .arg(&out)
            .arg("--resume");
        for set in spec.budget.train_sets() {
            cmd.arg("--set").arg(set);
        }
        if reward != RewardKind::default() {
            cmd.arg("--set").arg(format!("env.reward={reward}"));
        }
        let status = cmd.stdout(Stdio::null()).stderr(log).status().context("cannot start mvpm train")?;
        if !status.success() {
            bail!("mvpm train failed (see {})", out.join("train.log").display());
        }
    }
    let mut cmd = Command::new(exe);
    cmd.arg("eval").arg("--algo").arg(run.kind.algorithm().name());
    common(&mut cmd);
    cmd.arg("--episodes")
        .arg(spec.eval_episodes.to_string())
        .arg("--seed")
        .arg(spec.eval_seed.to_string())
        .arg("--json");
    match run.kind.learner() {
        Some(_) => cmd.arg("--checkpoint").arg(run.train_dir(dir)),
        None => cmd.arg("--config").arg(&env_toml),
    };
    let output = cmd.stderr(Stdio::piped()).output().context("cannot start mvpm eval")?;
    if !output.status.success() {
        bail!("mvpm eval failed: {}", String::from_utf8_lossy(&output.stderr).trim());
    }
    write_atomic(&run.eval_path(dir), &output.stdout)
}
