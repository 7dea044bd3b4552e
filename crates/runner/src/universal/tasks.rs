//! The benchmark's tasks as child processes of this binary: `--shard`'s
//! share of them, and `--jobs` workers that run them, a signal passed on to
//! the running children at once.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result, bail};

use crate::experiment::{Children, failure_reason, logged_failure};
use crate::files::write_atomic;
use crate::signals;

/// A task: one child process of this binary.
pub(super) struct Task {
    pub(super) id: String,
    pub(super) args: Vec<String>,
    /// The evaluation's JSON, written from the child's stdout; a training
    /// writes its own run directory (and `train.log` beside it).
    pub(super) json: Option<PathBuf>,
    pub(super) log: Option<PathBuf>,
    pub(super) threads: usize,
}

/// `K/M` → (K − 1, M).
pub(super) fn parse_shard(text: Option<&str>) -> Result<Option<(usize, usize)>> {
    let Some(text) = text else { return Ok(None) };
    let parsed = text
        .split_once('/')
        .and_then(|(k, m)| Some((k.trim().parse::<usize>().ok()?, m.trim().parse::<usize>().ok()?)));
    match parsed {
        Some((k, m)) if m >= 1 && (1..=m).contains(&k) => Ok(Some((k - 1, m))),
        _ => bail!("--shard {text}: expected K/M with 1 ≤ K ≤ M, e.g. 2/4"),
    }
}

pub(super) fn select(tasks: Vec<Task>, shard: Option<(usize, usize)>) -> Vec<Task> {
    match shard {
        None => tasks,
        // By the task's name, so a shard's share does not move as other shards finish theirs.
        Some((k, m)) => {
            tasks.into_iter().filter(|t| crc32fast::hash(t.id.as_bytes()) as usize % m == k).collect()
        }
    }
}

/// Runs `tasks` on `jobs` workers; fails naming every task that failed.
pub(super) fn execute(what: &str, tasks: Vec<Task>, jobs: usize) -> Result<()> {
    if tasks.is_empty() {
        return Ok(());
    }
    let total = tasks.len();
    crate::note!("universal: {total} {what} task(s), {jobs} at a time");
    let exe = std::env::current_exe().context("cannot find the mvpm executable")?;
    let queue = Arc::new(Mutex::new(std::collections::VecDeque::from(tasks)));
    let children = Children::default();
    let failures = Mutex::new(Vec::new());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let finished = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| {
        // A signal to this process alone reaches the running children at
        // once (a training checkpoints and stops), not when each finishes.
        scope.spawn(|| {
            while !finished.load(std::sync::atomic::Ordering::SeqCst) {
                if signals::received().is_some() {
                    children.terminate_all();
                    return;
                }
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
        });
        let mut workers = Vec::new();
        for _ in 0..jobs.min(total) {
            let (queue, exe, children, failures, done) =
                (Arc::clone(&queue), &exe, &children, &failures, &done);
            workers.push(scope.spawn(move || {
                loop {
                    if signals::received().is_some() {
                        children.terminate_all();
                        break;
                    }
                    let next = queue.lock().ok().and_then(|mut q| q.pop_front());
                    let Some(task) = next else { break };
                    let started = std::time::Instant::now();
                    let outcome = run_task(exe, &task, children);
                    let n = done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
                    match outcome {
                        Ok(()) => crate::note!(
                            "[{n}/{total}] {}: done in {:.1} s",
                            task.id,
                            started.elapsed().as_secs_f64()
                        ),
                        Err(e) => {
                            crate::note!("[{n}/{total}] {}: FAILED: {e:#}", task.id);
                            if let Ok(mut f) = failures.lock() {
                                f.push(format!("{}: {e:#}", task.id));
                            }
                        }
                    }
                }
            }));
        }
        let joined: Vec<_> = workers.into_iter().map(|worker| worker.join()).collect();
        finished.store(true, std::sync::atomic::Ordering::SeqCst);
        // A worker's panic resurfaces once the watcher can end.
        if let Some(Err(panic)) = joined.into_iter().find(Result::is_err) {
            std::panic::resume_unwind(panic);
        }
    });
    if let Some(signal) = signals::received() {
        let what = format!("universal {what}s; rerun to resume");
        return Err(signals::Interrupted { signal, what }.into());
    }
    let failures = failures.into_inner().unwrap_or_default();
    if !failures.is_empty() {
        bail!("{} {what} task(s) failed: {}", failures.len(), failures.join("; "));
    }
    Ok(())
}

fn run_task(exe: &Path, task: &Task, children: &Children) -> Result<()> {
    let mut cmd = Command::new(exe);
    cmd.args(&task.args).env("RAYON_NUM_THREADS", task.threads.to_string());
    match &task.log {
        Some(log) => {
            if let Some(parent) = log.parent() {
                crate::files::create_dir(parent)?;
            }
            let file = fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(log)
                .with_context(|| format!("cannot open {}", log.display()))?;
            let status = children.status(cmd.stdout(Stdio::null()).stderr(file), "mvpm")?;
            if !status.success() {
                bail!("see {}: {}", log.display(), logged_failure(log, status));
            }
            Ok(())
        }
        None => {
            let output = children.output(&mut cmd, "mvpm")?;
            if !output.status.success() {
                bail!("{}", failure_reason(&output.stderr, output.status));
            }
            match &task.json {
                Some(json) => {
                    if let Some(parent) = json.parent() {
                        crate::files::create_dir(parent)?;
                    }
                    write_atomic(json, &output.stdout)
                }
                None => Ok(()),
            }
        }
    }
}
