//! A run directory's checkpoints: `checkpoints/<env_steps>/` holding
//! `model.safetensors` (networks, targets, optimiser moments), `state.json`
//! (counters, generator positions, which part of `metrics.csv` belongs to
//! it), `replay.bin` (the replay buffer; dropped from a finished run's last
//! checkpoint inside experiments) and `MANIFEST.json` (size and CRC-32 of
//! each), with `checkpoints/latest` naming the newest.
//!
//! A checkpoint is written into a temporary directory, flushed and renamed
//! into place, so a killed run leaves only whole checkpoints. The newest two
//! are kept; every load verifies the manifest, and a resume falls back to
//! the older one when the newer fails.

use std::collections::BTreeMap;
use std::fs;
use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use candle_core::Device;
use learner::{CheckpointTensors, Trainer, TrainerState};
use serde::{Deserialize, Serialize};

use crate::files::{checksum, sweep_temps, write_atomic, write_atomic_with};
use crate::layout::CHECKPOINTS_DIR;

/// Which rows of `metrics.csv` a checkpoint accounts for: exactly its
/// first `bytes` bytes (`rows` rows after the header), whose CRC-32 is `crc32`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct MetricsPrefix {
    pub bytes: u64,
    pub rows: u64,
    pub crc32: u32,
}

impl MetricsPrefix {
    /// The prefix of `text` (the whole metrics file so far).
    pub fn of(text: &[u8]) -> MetricsPrefix {
        let rows = text.iter().filter(|&&b| b == b'\n').count().saturating_sub(1) as u64;
        MetricsPrefix { bytes: text.len() as u64, rows, crc32: crc32fast::hash(text) }
    }

    /// Whether `path` holds exactly this prefix and nothing after it (a
    /// finished run's metrics); the error says how it differs.
    pub fn check_whole(&self, path: &Path) -> Result<()> {
        let text = fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        if text.len() as u64 != self.bytes || crc32fast::hash(&text) != self.crc32 {
            let rows = MetricsPrefix::of(&text).rows;
            bail!(
                "{} holds {rows} rows ({} bytes) but the last checkpoint accounts for {} rows ({} bytes): the file was cut or changed",
                path.display(),
                text.len(),
                self.rows,
                self.bytes
            );
        }
        Ok(())
    }

    /// Whether `path` starts with this prefix (what [`restore`](Self::restore)
    /// needs), without changing it.
    pub fn check_start(&self, path: &Path) -> Result<()> {
        self.check_text(path, &fs::read(path).with_context(|| format!("cannot read {}", path.display()))?)
    }

    fn check_text(&self, path: &Path, text: &[u8]) -> Result<()> {
        let n = self.bytes as usize;
        if text.len() < n {
            bail!(
                "{} holds {} bytes, fewer than the {n} ({} rows) the checkpoint accounts for: it was truncated, and the rows cannot be recovered",
                path.display(),
                text.len(),
                self.rows
            );
        }
        if crc32fast::hash(&text[..n]) != self.crc32 {
            bail!(
                "the first {n} bytes of {} are not those the checkpoint recorded ({} rows): the file was changed",
                path.display(),
                self.rows
            );
        }
        Ok(())
    }

    /// Rewrites `path` to exactly this prefix (atomically), or says why it
    /// cannot: the file is shorter, or its first bytes are not those recorded.
    pub fn restore(&self, path: &Path) -> Result<()> {
        let text = fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        self.check_text(path, &text)?;
        let n = self.bytes as usize;
        if text.len() > n {
            // Rows written after the checkpoint are produced again.
            write_atomic(path, &text[..n])?;
        }
        Ok(())
    }
}

/// What `state.json` of a checkpoint holds.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckpointState {
    pub trainer: TrainerState,
    pub metrics: MetricsPrefix,
    /// Training wall time up to the checkpoint.
    pub wall_s: f64,
}

/// `MANIFEST.json`: every file of a checkpoint with its size and CRC-32.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    files: BTreeMap<String, FileSum>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileSum {
    bytes: u64,
    crc32: u32,
}

const MANIFEST: &str = "MANIFEST.json";
const REPLAY: &str = "replay.bin";

fn write_manifest(dir: &Path) -> Result<()> {
    let mut files = BTreeMap::new();
    for entry in fs::read_dir(dir).with_context(|| format!("cannot list {}", dir.display()))? {
        let name = entry?.file_name().to_string_lossy().into_owned();
        if name != MANIFEST && !name.starts_with('.') {
            let (bytes, crc32) = checksum(&dir.join(&name))?;
            files.insert(name, FileSum { bytes, crc32 });
        }
    }
    write_atomic(&dir.join(MANIFEST), serde_json::to_string_pretty(&Manifest { files })?.as_bytes())
}

/// Checks every file of checkpoint `dir` against its manifest; the error
/// says which file of which checkpoint failed and how.
pub fn verify(dir: &Path) -> Result<()> {
    let path = dir.join(MANIFEST);
    let text = crate::files::read_text(&path, crate::files::MAX_EVAL_BYTES, "")
        .with_context(|| format!("checkpoint {} has no readable {MANIFEST}", dir.display()))?;
    let manifest: Manifest =
        serde_json::from_str(&text).with_context(|| format!("{} is malformed", path.display()))?;
    for required in ["model.safetensors", "state.json"] {
        if !manifest.files.contains_key(required) {
            bail!("checkpoint {} lists no {required}", dir.display());
        }
    }
    for (name, expected) in &manifest.files {
        let file = dir.join(name);
        let (bytes, crc32) =
            checksum(&file).with_context(|| format!("checkpoint {}: {name} is missing", dir.display()))?;
        if bytes != expected.bytes || crc32 != expected.crc32 {
            bail!(
                "checkpoint {}: {name} fails its checksum ({bytes} bytes, CRC {crc32:08x}; the manifest says {} bytes, CRC {:08x}): the file is damaged",
                dir.display(),
                expected.bytes,
                expected.crc32
            );
        }
    }
    Ok(())
}

/// The checkpoint directories of run `dir`, newest first.
pub fn checkpoints(dir: &Path) -> Result<Vec<PathBuf>> {
    let root = dir.join(CHECKPOINTS_DIR);
    let Ok(entries) = fs::read_dir(&root) else { return Ok(Vec::new()) };
    let mut found = Vec::new();
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot list {}", root.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        // `is_dir` follows a symbolic link: a checkpoint linked into place counts.
        if entry.path().is_dir() && !name.starts_with('.') && name.chars().all(|c| c.is_ascii_digit()) {
            found.push(entry.path());
        }
    }
    found.sort();
    found.reverse();
    Ok(found)
}

/// The newest checkpoint of run `dir`, verified (for evaluation: an older
/// one would silently be another model).
pub fn latest_checkpoint(dir: &Path) -> Result<Option<PathBuf>> {
    match checkpoints(dir)?.into_iter().next() {
        Some(latest) => {
            verify(&latest).with_context(|| {
                "its newest checkpoint fails verification (`mvpm train --resume` falls back to the previous one)"
            })?;
            Ok(Some(latest))
        }
        None => Ok(None),
    }
}

/// Reads a verified checkpoint's `state.json`.
pub fn read_state(checkpoint: &Path) -> Result<CheckpointState> {
    let path = checkpoint.join("state.json");
    let text = crate::files::read_text(&path, crate::files::MAX_EVAL_BYTES, "")?;
    serde_json::from_str(&text).with_context(|| format!("{} is malformed", path.display()))
}

/// Writes a checkpoint of `trainer` into run `dir`, then keeps the newest two.
pub fn save_checkpoint(
    trainer: &Trainer,
    dir: &Path,
    metrics: MetricsPrefix,
    wall_s: f64,
) -> Result<PathBuf> {
    let root = dir.join(CHECKPOINTS_DIR);
    crate::files::create_dir(&root)?;
    let name = format!("{:012}", trainer.env_steps());
    let final_dir = root.join(&name);
    write_atomic_with(&final_dir, |tmp| {
        fs::create_dir(tmp)?;
        let state = CheckpointState { trainer: trainer.state(), metrics, wall_s };
        fs::write(tmp.join("state.json"), serde_json::to_string_pretty(&state)?)?;
        let tensors = trainer.checkpoint_tensors()?;
        let model = tmp.join("model.safetensors");
        candle_core::safetensors::save(tensors.as_map(), &model)?;
        // safetensors writes through a private temporary file (mode 0600);
        // the model gets the mode every other file gets under the user's umask.
        fs::set_permissions(&model, fs::metadata(tmp.join("state.json"))?.permissions())?;
        let mut replay = BufWriter::new(fs::File::create(tmp.join(REPLAY))?);
        trainer.write_replay(&mut replay)?;
        replay.flush()?;
        drop(replay);
        write_manifest(tmp)
    })?;
    write_atomic(&root.join("latest"), name.as_bytes())?;
    for old in checkpoints(dir)?.into_iter().skip(2) {
        fs::remove_dir_all(&old).with_context(|| format!("cannot remove {}", old.display()))?;
    }
    sweep_temps(&root)?;
    Ok(final_dir)
}

/// Whether training can continue from `checkpoint` of run `dir`: it
/// verifies, still has its replay buffer, and `metrics.csv` starts with
/// the rows it accounts for. The error says what is missing.
pub fn resumable(dir: &Path, checkpoint: &Path) -> Result<()> {
    verify(checkpoint)?;
    if !checkpoint.join(REPLAY).exists() {
        bail!("{} has no replay buffer (dropped when the run finished)", checkpoint.display());
    }
    read_state(checkpoint)?.metrics.check_start(&dir.join(crate::layout::METRICS_FILE))
}

/// Drops the replay buffer from a finished run's checkpoint (its bulk, not
/// needed to evaluate) and rewrites the manifest without it.
pub fn drop_replay(checkpoint: &Path) -> Result<()> {
    let replay = checkpoint.join(REPLAY);
    if replay.exists() {
        fs::remove_file(&replay).with_context(|| format!("cannot remove {}", replay.display()))?;
        write_manifest(checkpoint)?;
    }
    Ok(())
}

/// The tensors of a checkpoint (verify it first). A NaN or infinite value
/// is refused, naming the tensor: the manifest only proves the file is the
/// one written, and a diverged or hand-edited model must not be evaluated
/// or trained on as if it were sound.
pub fn load_tensors(checkpoint: &Path) -> Result<CheckpointTensors> {
    let path = checkpoint.join("model.safetensors");
    let tensors = candle_core::safetensors::load(&path, &Device::Cpu)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let mut names: Vec<&String> = tensors.keys().collect();
    names.sort();
    for name in names {
        let tensor = &tensors[name];
        if !tensor.dtype().is_float() {
            continue;
        }
        let values = tensor
            .flatten_all()
            .and_then(|t| t.to_dtype(candle_core::DType::F64))
            .and_then(|t| t.to_vec1::<f64>())
            .with_context(|| format!("cannot read tensor {name} of {}", path.display()))?;
        if let Some(at) = values.iter().position(|v| !v.is_finite()) {
            bail!(
                "{}: tensor {name} holds a non-finite value ({} at index {at}); refusing to use it",
                path.display(),
                values[at]
            );
        }
    }
    Ok(CheckpointTensors::from_map(tensors))
}

/// Restores `trainer` from a verified checkpoint with its replay buffer.
pub fn restore(trainer: &mut Trainer, checkpoint: &Path) -> Result<CheckpointState> {
    let state = read_state(checkpoint)?;
    let tensors = load_tensors(checkpoint)?;
    let replay_path = checkpoint.join(REPLAY);
    let file = fs::File::open(&replay_path).with_context(|| {
        format!(
            "{} has no replay buffer (dropped when the run finished), so training cannot continue from it",
            checkpoint.display()
        )
    })?;
    trainer
        .restore(&state.trainer, &tensors, &mut BufReader::new(file))
        .with_context(|| checkpoint.display().to_string())?;
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_metrics_prefix_restores_exactly_or_refuses() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("metrics.csv");
        let head = b"h\n1\n2\n";
        let prefix = MetricsPrefix::of(head);
        assert_eq!((prefix.bytes, prefix.rows), (6, 2));
        fs::write(&path, b"h\n1\n2\n3\n4").unwrap();
        prefix.restore(&path).unwrap();
        assert_eq!(fs::read(&path).unwrap(), head);
        fs::write(&path, b"h\n1\n").unwrap();
        assert!(prefix.restore(&path).unwrap_err().to_string().contains("truncated"));
        fs::write(&path, b"h\n1\nX\n").unwrap();
        assert!(prefix.restore(&path).unwrap_err().to_string().contains("changed"));
    }
}
