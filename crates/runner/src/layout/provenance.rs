//! `provenance.json` of a training run and of an experiment: where each
//! sitting (one `mvpm train` or `mvpm experiment` that did work there) came
//! from — the binary's version and commit, whether its tree was dirty, the
//! CPU and instruction set, the threads, the command line — and when it
//! started and ended. A resumed run gains a sitting; `mvpm report` prints
//! them.

use std::path::Path;
use std::time::SystemTime;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use crate::files::{MAX_EVAL_BYTES, read_text, write_atomic};

/// A run's or an experiment's provenance file.
pub const PROVENANCE_FILE: &str = "provenance.json";

/// One invocation that worked in a directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sitting {
    /// `mvpm --version`.
    pub mvpm_version: String,
    /// The commit the binary was built from (`unknown` outside a checkout).
    pub git_commit: String,
    /// Whether the tree it was built from differed from that commit
    /// (`true`, `false`, `unknown`).
    pub git_dirty: String,
    /// The CPU's model name.
    pub cpu: String,
    /// The instruction set the kernels run on.
    pub isa: String,
    /// The threads this process was given.
    pub threads: usize,
    /// The command line.
    pub command: Vec<String>,
    /// When it started (RFC 3339, UTC).
    pub started: String,
    /// When it ended, and how (`done`, `stopped`, `failed: ...`); absent
    /// while it runs, or where it was killed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ended: Option<String>,
    /// See [`ended`](Self::ended).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outcome: Option<String>,
}

/// Every sitting of a directory, oldest first.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The sittings.
    pub sittings: Vec<Sitting>,
}

/// The CPU's model name (`/proc/cpuinfo`), or the architecture where none is given.
pub fn cpu_name() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|line| line.starts_with("model name"))
                .and_then(|line| line.split_once(':'))
                .map(|(_, name)| name.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string())
}

fn now() -> String {
    humantime::format_rfc3339_seconds(SystemTime::now()).to_string()
}

impl Sitting {
    /// This process, starting now.
    pub fn now() -> Sitting {
        Sitting {
            mvpm_version: env!("CARGO_PKG_VERSION").to_string(),
            git_commit: env!("MVPM_GIT_COMMIT").to_string(),
            git_dirty: env!("MVPM_GIT_DIRTY").to_string(),
            cpu: cpu_name(),
            isa: fast_kernels::isa().to_string(),
            threads: crate::threads(),
            command: std::env::args().collect(),
            started: now(),
            ended: None,
            outcome: None,
        }
    }

    /// One line: when, which build, where.
    pub fn line(&self) -> String {
        let dirty = match self.git_dirty.as_str() {
            "true" => " (dirty)",
            "false" => "",
            _ => " (dirty?)",
        };
        let short = &self.git_commit[..self.git_commit.len().min(12)];
        let ended = match (&self.ended, &self.outcome) {
            (Some(at), Some(how)) => format!(" to {at}, {how}"),
            _ => ", not ended".to_string(),
        };
        format!(
            "{}{ended}: mvpm {} {short}{dirty} on {} ({}, {} thread{}): {}",
            self.started,
            self.mvpm_version,
            self.cpu,
            self.isa,
            self.threads,
            if self.threads == 1 { "" } else { "s" },
            self.command.join(" ")
        )
    }
}

impl Provenance {
    /// The provenance of `dir` (empty where it has none yet).
    pub fn read(dir: &Path) -> Result<Provenance> {
        let path = dir.join(PROVENANCE_FILE);
        if !path.exists() {
            return Ok(Provenance::default());
        }
        let text = read_text(&path, MAX_EVAL_BYTES, "")?;
        serde_json::from_str(&text).with_context(|| format!("{} is malformed", path.display()))
    }

    /// Adds this process's sitting to `dir`'s provenance; returns its index.
    pub fn begin(dir: &Path) -> Result<usize> {
        Provenance::update(dir, |provenance| {
            provenance.sittings.push(Sitting::now());
            provenance.sittings.len() - 1
        })
    }

    /// Ends sitting `index` of `dir` now, saying how.
    pub fn end(dir: &Path, index: usize, outcome: &str) -> Result<()> {
        Provenance::update(dir, |provenance| {
            if let Some(sitting) = provenance.sittings.get_mut(index) {
                sitting.ended = Some(now());
                sitting.outcome = Some(outcome.to_string());
            }
        })
    }

    /// Reads, changes and writes `dir`'s provenance under a lock of its own:
    /// the shards of one experiment record their sittings side by side, and
    /// none may write over another's.
    fn update<T>(dir: &Path, change: impl FnOnce(&mut Provenance) -> T) -> Result<T> {
        let lock_path = dir.join(".lock-provenance");
        let lock = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .with_context(|| format!("cannot open the lock file {}", lock_path.display()))?;
        lock.lock().with_context(|| format!("cannot lock {}", lock_path.display()))?;
        let mut provenance = Provenance::read(dir)?;
        let result = change(&mut provenance);
        provenance.write(dir)?;
        Ok(result)
    }

    fn write(&self, dir: &Path) -> Result<()> {
        write_atomic(&dir.join(PROVENANCE_FILE), serde_json::to_string_pretty(self)?.as_bytes())
    }
}

/// How a result ended, for [`Provenance::end`].
pub fn outcome<T>(result: &Result<T>) -> String {
    match result {
        Ok(_) => "done".into(),
        Err(err) if err.downcast_ref::<crate::signals::Interrupted>().is_some() => "stopped".into(),
        Err(err) => format!("failed: {}", format!("{err:#}").lines().next().unwrap_or_default()),
    }
}
