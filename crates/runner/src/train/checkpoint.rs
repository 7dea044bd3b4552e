//! A run directory's files: checkpoints (`checkpoints/<env_steps>/` with
//! `model.safetensors`, `state.json` and `replay.bin`, `checkpoints/latest`
//! naming the newest), written through temporary names and renames so that
//! a killed run leaves its last complete checkpoint behind.

use std::fs;
use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use candle_core::Device;
use learner::{CheckpointTensors, Trainer, TrainerState};
use serde::{Deserialize, Serialize};

/// What `state.json` of a checkpoint holds.
#[derive(Debug, Serialize, Deserialize)]
pub struct CheckpointState {
    pub trainer: TrainerState,
    /// Length of `metrics.csv` when the checkpoint was taken.
    pub metrics_bytes: u64,
    /// Training wall time up to the checkpoint.
    pub wall_s: f64,
}

/// Writes `bytes` to `path` through a temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("tmp");
    fs::write(&tmp, bytes).with_context(|| format!("cannot write {}", tmp.display()))?;
    fs::rename(&tmp, path).with_context(|| format!("cannot rename {} to {}", tmp.display(), path.display()))
}

/// The newest complete checkpoint of a run directory, if any.
pub fn latest_checkpoint(dir: &Path) -> Result<Option<PathBuf>> {
    let latest = dir.join("checkpoints").join("latest");
    if !latest.exists() {
        return Ok(None);
    }
    let name = fs::read_to_string(&latest).with_context(|| latest.display().to_string())?;
    let path = dir.join("checkpoints").join(name.trim());
    if !path.join("state.json").exists() {
        bail!("{}: names {} which holds no checkpoint", latest.display(), path.display());
    }
    Ok(Some(path))
}

pub fn save_checkpoint(trainer: &Trainer, dir: &Path, metrics_bytes: u64, wall_s: f64) -> Result<()> {
    let root = dir.join("checkpoints");
    fs::create_dir_all(&root)?;
    let name = format!("{:012}", trainer.env_steps());
    let tmp = root.join(format!(".tmp-{name}"));
    if tmp.exists() {
        fs::remove_dir_all(&tmp)?;
    }
    fs::create_dir_all(&tmp)?;
    let tensors = trainer.checkpoint_tensors()?;
    candle_core::safetensors::save(tensors.as_map(), tmp.join("model.safetensors"))
        .with_context(|| format!("cannot write {}", tmp.join("model.safetensors").display()))?;
    let state = CheckpointState { trainer: trainer.state(), metrics_bytes, wall_s };
    fs::write(tmp.join("state.json"), serde_json::to_string_pretty(&state)?)?;
    let mut replay = BufWriter::new(fs::File::create(tmp.join("replay.bin"))?);
    trainer.replay().write_to(&mut replay)?;
    replay.flush()?;
    drop(replay);
    let final_dir = root.join(&name);
    if final_dir.exists() {
        fs::remove_dir_all(&final_dir)?;
    }
    fs::rename(&tmp, &final_dir)?;
    write_atomic(&root.join("latest"), name.as_bytes())?;
    // Older checkpoints are superseded; only the newest is kept.
    for entry in fs::read_dir(&root)? {
        let entry = entry?;
        let file_name = entry.file_name();
        let file_name = file_name.to_string_lossy();
        if entry.file_type()?.is_dir() && file_name != name.as_str() {
            fs::remove_dir_all(entry.path())?;
        }
    }
    Ok(())
}

/// The agent weights of a checkpoint (for evaluation).
pub fn load_tensors(checkpoint: &Path) -> Result<CheckpointTensors> {
    let path = checkpoint.join("model.safetensors");
    let tensors = candle_core::safetensors::load(&path, &Device::Cpu)
        .with_context(|| format!("cannot read {}", path.display()))?;
    Ok(CheckpointTensors::from_map(tensors))
}

pub fn restore(trainer: &mut Trainer, checkpoint: &Path) -> Result<CheckpointState> {
    let state_path = checkpoint.join("state.json");
    let state: CheckpointState = serde_json::from_str(&fs::read_to_string(&state_path)?)
        .with_context(|| format!("{} is malformed", state_path.display()))?;
    let tensors = load_tensors(checkpoint)?;
    let replay_path = checkpoint.join("replay.bin");
    let mut replay =
        BufReader::new(fs::File::open(&replay_path).with_context(|| replay_path.display().to_string())?);
    trainer
        .restore(&state.trainer, &tensors, &mut replay)
        .with_context(|| checkpoint.display().to_string())?;
    Ok(state)
}
