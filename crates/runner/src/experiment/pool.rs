//! The process pool of an experiment: each run a chain of child processes
//! (this same binary), `train --resume` then `eval`, `--jobs` at a time with
//! the cores split between them, and a status line every 30 s.
//!
//! Children die with the experiment: they stay in its process group (a
//! terminal's Ctrl-C reaches them all), a SIGINT, SIGTERM or SIGHUP to the
//! experiment alone is forwarded to them as SIGTERM (training checkpoints
//! and stops), and on Linux each child asks the kernel for SIGTERM should
//! the experiment die first (SIGKILL included). A run is held by a lock file
//! while its chain runs, so a second process never runs it at the same time.

use std::collections::{BTreeMap, VecDeque};
use std::fs;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Output, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, mpsc};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use env_grid::RewardKind;

use super::Spec;
use super::grid::Run;
use crate::files::{DirLock, write_atomic};
use crate::signals;

/// How one run of the pool ended.
enum Outcome {
    Done(Duration),
    /// Another process holds the run's lock.
    Busy(String),
    Failed(String),
}

enum Event {
    Started(String),
    Finished(String, Outcome),
}

/// What the pool did with its runs.
#[derive(Debug, Default)]
pub struct Report {
    pub failures: Vec<String>,
    /// Runs another process was running.
    pub busy: Vec<String>,
    /// The signal that stopped the pool, if one did.
    pub interrupted: Option<i32>,
}

/// The child processes running now, so a signal can be passed on to them.
#[derive(Debug, Default)]
pub(crate) struct Children {
    pids: Mutex<Vec<u32>>,
    /// Set once a signal arrived: no new child starts.
    stopping: AtomicBool,
}

impl Children {
    /// Spawns `cmd` as a child that dies with us; refuses once stopping.
    pub(crate) fn spawn(&self, cmd: &mut Command) -> Result<Child> {
        // The check, the start and the record under one lock, which
        // `terminate_all` takes after setting `stopping`: a child started
        // between a check and its record would miss the signal and run on
        // (a whole training) after everything else stopped.
        let mut pids = self.pids.lock().map_err(|_| anyhow::anyhow!("the list of children is poisoned"))?;
        if self.stopping.load(Ordering::SeqCst) {
            bail!("stopping");
        }
        die_with_parent(cmd);
        let child = cmd.spawn().context("cannot start mvpm")?;
        pids.push(child.id());
        Ok(child)
    }

    /// Runs `cmd` as a child ([`spawn`](Self::spawn)) to its end, then
    /// forgets it; `what` names it should waiting fail.
    pub(crate) fn status(&self, cmd: &mut Command, what: &str) -> Result<ExitStatus> {
        let mut child = self.spawn(cmd)?;
        let status = child.wait();
        self.forget(child.id());
        status.with_context(|| format!("cannot wait for {what}"))
    }

    /// [`status`](Self::status) with the child's stdout and stderr captured.
    pub(crate) fn output(&self, cmd: &mut Command, what: &str) -> Result<Output> {
        let child = self.spawn(cmd.stdout(Stdio::piped()).stderr(Stdio::piped()))?;
        let pid = child.id();
        let output = child.wait_with_output();
        self.forget(pid);
        output.with_context(|| format!("cannot wait for {what}"))
    }

    pub(crate) fn forget(&self, pid: u32) {
        if let Ok(mut pids) = self.pids.lock() {
            pids.retain(|&p| p != pid);
        }
    }

    /// Passes SIGTERM to every running child.
    pub(crate) fn terminate_all(&self) {
        self.stopping.store(true, Ordering::SeqCst);
        if let Ok(pids) = self.pids.lock() {
            for &pid in pids.iter() {
                terminate(pid);
            }
        }
    }
}

/// Asks the kernel to send the child SIGTERM when this process dies (Linux).
#[cfg(target_os = "linux")]
#[allow(unsafe_code)]
fn die_with_parent(cmd: &mut Command) {
    use std::os::unix::process::CommandExt;
    let parent = std::process::id() as libc::pid_t;
    // SAFETY: the closure runs in the child between fork and exec and calls
    // only async-signal-safe functions (prctl, getppid, raise).
    unsafe {
        cmd.pre_exec(move || {
            libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM);
            // The parent may have died before prctl took effect.
            if libc::getppid() != parent {
                libc::raise(libc::SIGTERM);
            }
            Ok(())
        });
    }
}

#[cfg(not(target_os = "linux"))]
fn die_with_parent(_cmd: &mut Command) {}

#[allow(unsafe_code)]
fn terminate(pid: u32) {
    // SAFETY: kill has no memory-safety preconditions; a pid that has exited
    // meanwhile only makes it fail.
    unsafe {
        libc::kill(pid as libc::pid_t, libc::SIGTERM);
    }
}

/// Runs the pending runs on `jobs` workers.
pub fn execute(dir: &Path, spec: &Spec, pending: Vec<Run>, jobs: usize, threads: usize) -> Result<Report> {
    let total = pending.len();
    let queue = Arc::new(Mutex::new(VecDeque::from(pending)));
    let children = Children::default();
    let (tx, rx) = mpsc::channel();
    let exe = std::env::current_exe().context("cannot find the mvpm executable")?;
    fs::create_dir_all(dir.join("locks"))
        .with_context(|| format!("cannot create {}", dir.join("locks").display()))?;
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            let (queue, tx, exe, children) = (Arc::clone(&queue), tx.clone(), exe.clone(), &children);
            scope.spawn(move || {
                loop {
                    if children.stopping.load(Ordering::SeqCst) {
                        break;
                    }
                    let next = queue.lock().ok().and_then(|mut q| q.pop_front());
                    let Some(run) = next else { break };
                    let _ = tx.send(Event::Started(run.id()));
                    let start = Instant::now();
                    let outcome =
                        match DirLock::try_acquire(&dir.join("locks").join(format!("{}.lock", run.id()))) {
                            Ok(Ok(_lock)) => match run_one(&exe, dir, spec, &run, threads, children) {
                                Ok(()) => Outcome::Done(start.elapsed()),
                                Err(e) => Outcome::Failed(format!("{e:#}")),
                            },
                            Ok(Err(held)) => Outcome::Busy(format!("in progress in {held}")),
                            Err(e) => Outcome::Failed(format!("{e:#}")),
                        };
                    let _ = tx.send(Event::Finished(run.id(), outcome));
                }
            });
        }
        drop(tx);
        monitor(dir, spec, total, &rx, &children)
    })
}

/// Prints the pool's progress until every worker is done; passes a signal on.
fn monitor(
    dir: &Path,
    spec: &Spec,
    total: usize,
    rx: &mpsc::Receiver<Event>,
    children: &Children,
) -> Result<Report> {
    let mut done = 0;
    let mut report = Report::default();
    let mut running: BTreeMap<String, Instant> = BTreeMap::new();
    let mut last_status = Instant::now();
    loop {
        if report.interrupted.is_none()
            && let Some(signal) = signals::received()
        {
            crate::note!(
                "experiment: {} received; stopping the {} running run(s) at their next checkpoint",
                signals::name(signal),
                running.len()
            );
            report.interrupted = Some(signal);
            children.terminate_all();
        }
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(Event::Started(id)) => {
                crate::note!("[{done}/{total}] {id}: started");
                running.insert(id, Instant::now());
            }
            Ok(Event::Finished(id, outcome)) => {
                done += 1;
                running.remove(&id);
                match outcome {
                    Outcome::Done(took) => {
                        crate::note!("[{done}/{total}] {id}: done in {:.1} min", took.as_secs_f64() / 60.0)
                    }
                    Outcome::Busy(why) => {
                        crate::note!("[{done}/{total}] {id}: skipped, {why}");
                        report.busy.push(id);
                    }
                    Outcome::Failed(e) if report.interrupted.is_some() => {
                        crate::note!("[{done}/{total}] {id}: stopped ({e})");
                    }
                    Outcome::Failed(e) => {
                        crate::note!("[{done}/{total}] {id}: FAILED: {e}");
                        report.failures.push(format!("{id}: {e}"));
                    }
                }
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                if last_status.elapsed() >= Duration::from_secs(30) && !running.is_empty() {
                    last_status = Instant::now();
                    let status: Vec<String> =
                        running.keys().map(|id| format!("{id} {}", progress_of(dir, spec, id))).collect();
                    crate::note!("[{done}/{total}] running: {}", status.join(", "));
                }
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    Ok(report)
}

/// "env_steps/budget" of a learner run from its metrics.csv.
fn progress_of(dir: &Path, spec: &Spec, id: &str) -> String {
    let Some(run) = spec.grid().into_iter().find(|run| run.id() == id) else { return String::new() };
    let metrics = run.train_dir(dir).join(crate::layout::METRICS_FILE);
    let steps =
        crate::layout::MetricsRow::read(&metrics).ok().and_then(|rows| rows.last().map(|r| r.env_steps));
    let budget = spec.budget.env_steps;
    match steps {
        Some(s) => format!("{s}/{budget} steps"),
        None => "evaluating".into(),
    }
}

/// Trains (resuming) and evaluates one run.
fn run_one(
    exe: &Path,
    dir: &Path,
    spec: &Spec,
    run: &Run,
    threads: usize,
    children: &Children,
) -> Result<()> {
    let env_toml = dir.join(crate::layout::ENV_FILE);
    let common = |cmd: &mut Command| {
        cmd.arg("--map")
            .arg(&spec.map_path)
            .arg("--agents")
            .arg(spec.n_agents.to_string())
            .env("RAYON_NUM_THREADS", threads.to_string());
    };
    if let Some((algo, reward)) = run.kind.learner() {
        let out = run.train_dir(dir);
        if !super::status::trained(dir, spec, run) {
            // A new evaluation follows the training; the old one (if any) is stale.
            let stale = run.eval_path(dir);
            if stale.exists() {
                fs::remove_file(&stale).with_context(|| format!("cannot remove {}", stale.display()))?;
            }
            super::status::clear_unrecoverable(dir, run)?;
        }
        crate::files::create_dir(&out)?;
        let log_path = out.join("train.log");
        let log = fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&log_path)
            .with_context(|| format!("cannot open {}", log_path.display()))?;
        let mut cmd = Command::new(exe);
        cmd.arg("train").arg("--algo").arg(algo.name());
        common(&mut cmd);
        cmd.arg("--config")
            .arg(&env_toml)
            .arg("--seed")
            .arg(run.seed.to_string())
            .arg("--out")
            .arg(&out)
            .arg("--resume")
            .arg("--drop-final-replay");
        for set in spec.budget.train_sets(algo) {
            cmd.arg("--set").arg(set);
        }
        if reward != RewardKind::default() {
            cmd.arg("--set").arg(format!("env.reward={reward}"));
        }
        let status = children.status(cmd.stdout(Stdio::null()).stderr(log), "mvpm train")?;
        if !status.success() {
            bail!("mvpm train failed (see {}): {}", log_path.display(), logged_failure(&log_path, status));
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
    let output = children.output(&mut cmd, "mvpm eval")?;
    if !output.status.success() {
        bail!("mvpm eval failed: {}", failure_reason(&output.stderr, output.status));
    }
    write_atomic(&run.eval_path(dir), &output.stdout)
}

/// Why a child failed: its last words on stderr, or, where it said nothing
/// (ended by a signal), its exit status.
pub(crate) fn failure_reason(stderr: &[u8], status: std::process::ExitStatus) -> String {
    let said = String::from_utf8_lossy(stderr).trim().to_string();
    if said.is_empty() { status.to_string() } else { said }
}

/// [`failure_reason`] of a child whose stderr went to the file `log`: its
/// last line, or the exit status where the log is empty or unreadable.
pub(crate) fn logged_failure(log: &Path, status: ExitStatus) -> String {
    let last = fs::read_to_string(log).ok().and_then(|t| t.lines().last().map(str::to_string));
    last.unwrap_or_else(|| status.to_string())
}

#[cfg(test)]
mod tests {
    use std::os::unix::process::ExitStatusExt;

    use super::*;

    #[test]
    fn no_child_outlives_terminate_all_however_close_it_started() {
        // In a process of its own: a storm of forks holds every descriptor
        // of this one, the other tests' file locks among them, for as long
        // as each child takes to reach its exec, and a lock test here then
        // finds its own released lock still held.
        const INNER: &str = "MVPM_TEST_SPAWN_STORM";
        if std::env::var_os(INNER).is_none() {
            let name = "experiment::pool::tests::no_child_outlives_terminate_all_however_close_it_started";
            let out = Command::new(std::env::current_exe().unwrap())
                .args([name, "--exact", "--nocapture", "--test-threads=1"])
                .env(INNER, "1")
                .output()
                .unwrap();
            let stdout = String::from_utf8_lossy(&out.stdout);
            assert!(
                out.status.success() && stdout.contains("1 passed"),
                "{stdout}{}",
                String::from_utf8_lossy(&out.stderr)
            );
            return;
        }
        // Workers starting children back to back, as a pool's do: one is
        // nearly always between `spawn`'s check and its record when the
        // signal is passed on, so a child started there would run out its
        // 30 s unterminated. Each worker waits for its own children, as a
        // pool's does (a child also gets SIGTERM when the thread that
        // started it ends).
        let children = Children::default();
        let outcomes: Vec<(usize, Vec<String>)> = std::thread::scope(|scope| {
            let workers: Vec<_> = (0..3)
                .map(|_| {
                    scope.spawn(|| {
                        let mut started = Vec::new();
                        while let Ok(child) = children.spawn(Command::new("sleep").arg("30")) {
                            started.push(child);
                        }
                        let deadline = Instant::now() + Duration::from_secs(5);
                        let mut missed = Vec::new();
                        for child in &mut started {
                            let status = loop {
                                match child.try_wait() {
                                    Ok(Some(status)) => break Some(status),
                                    _ if Instant::now() > deadline => break None,
                                    _ => std::thread::sleep(Duration::from_millis(5)),
                                }
                            };
                            if status.and_then(|s| s.signal()) != Some(libc::SIGTERM) {
                                let _ = child.kill();
                                missed.push(format!("child {} ({status:?})", child.id()));
                            }
                        }
                        (started.len(), missed)
                    })
                })
                .collect();
            std::thread::sleep(Duration::from_millis(60));
            children.terminate_all();
            workers.into_iter().map(|w| w.join().unwrap()).collect()
        });
        assert!(outcomes.iter().map(|(n, _)| n).sum::<usize>() > 0, "no child started before the signal");
        let missed: Vec<_> = outcomes.into_iter().flat_map(|(_, missed)| missed).collect();
        assert!(missed.is_empty(), "running on after terminate_all: {missed:?}");
    }

    #[test]
    fn a_silent_child_is_named_by_its_status() {
        let killed = std::process::ExitStatus::from_raw(libc::SIGTERM);
        assert_eq!(failure_reason(b"", killed), "signal: 15 (SIGTERM)");
        assert_eq!(failure_reason(b" \n", killed), "signal: 15 (SIGTERM)");
        assert_eq!(failure_reason(b"mvpm: no such map\n", killed), "mvpm: no such map");
    }
}
