//! `mvpm train`: one learner, one seed, into one run directory.
//!
//! A run directory holds `config.toml` (the resolved config: learner tables,
//! `[env]` and `[run]`), `metrics.csv` (one row per training episode),
//! `checkpoints/<env_steps>/` (networks, targets and optimiser moments in
//! `model.safetensors`, counters and generator positions in `state.json`,
//! the replay buffer in `replay.bin`), `checkpoints/latest` naming the
//! newest, and `DONE` once the budget is spent. Every file is written to a
//! temporary name and renamed, so a killed run leaves the last complete
//! checkpoint behind; `--resume` continues from it and ends with exactly
//! the rows and weights of a run that was never interrupted.

use std::collections::HashMap;
use std::fs;
use std::io::{BufReader, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use candle_core::{Device, Tensor};
use env_grid::{EnvConfig, World};
use learner::{
    AgentKind, Algo, EpisodeRow, LearnerConfig, Trainer, TrainerState, agent_widths, kan_config, kan_params,
    mlp_params,
};
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use crate::cli::TrainArgs;
use crate::config::{env_config_with, load_grid, merge, read_toml};

/// The compiled-in default config of each learner (`configs/<algo>.toml`).
pub fn default_config(algo: Algo) -> &'static str {
    match algo {
        Algo::Iql => include_str!("../../../configs/iql.toml"),
        Algo::Vdn => include_str!("../../../configs/vdn.toml"),
        Algo::Qmix => include_str!("../../../configs/qmix.toml"),
        Algo::KanMix => include_str!("../../../configs/kan-mix.toml"),
    }
}

/// Where a run came from, kept in `[run]` of the resolved config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunInfo {
    pub map: String,
    pub n_agents: usize,
    pub seed: u64,
}

/// A resolved run config: what `config.toml` holds.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedRun {
    pub learner: LearnerConfig,
    pub env: EnvConfig,
    pub run: RunInfo,
}

impl ResolvedRun {
    pub fn to_toml(&self) -> Result<String> {
        let mut table = Table::try_from(&self.learner)?;
        table.insert("env".into(), Value::try_from(&self.env)?);
        table.insert("run".into(), Value::try_from(&self.run)?);
        Ok(toml::to_string(&table)?)
    }

    /// Reads a run directory's `config.toml`.
    pub fn load(dir: &Path) -> Result<ResolvedRun> {
        let path = dir.join("config.toml");
        let mut table = read_toml(&path)?;
        let env = table.remove("env").with_context(|| format!("{}: no [env] table", path.display()))?;
        let run = table.remove("run").with_context(|| format!("{}: no [run] table", path.display()))?;
        let learner = LearnerConfig::deserialize(Value::Table(table))
            .map_err(|e| anyhow::anyhow!("{}: {}", path.display(), e.message().trim()))?;
        let env = EnvConfig::deserialize(env)
            .map_err(|e| anyhow::anyhow!("{}: [env]: {}", path.display(), e.message().trim()))?;
        let run = RunInfo::deserialize(run)
            .map_err(|e| anyhow::anyhow!("{}: [run]: {}", path.display(), e.message().trim()))?;
        Ok(ResolvedRun { learner, env, run })
    }
}

/// `--set table.key=value`: the value is read as TOML, or as a string when
/// it is not valid TOML (so `--set env.reward=coverage` works unquoted).
fn apply_set(table: &mut Table, assignment: &str) -> Result<()> {
    let (key, raw) =
        assignment.split_once('=').with_context(|| format!("--set {assignment}: expected key=value"))?;
    let value = match format!("v = {raw}").parse::<Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(Value::String(raw.into())),
        Err(_) => Value::String(raw.into()),
    };
    let parts: Vec<&str> = key.trim().split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        bail!("--set {assignment}: malformed key `{key}`");
    }
    let mut node = table;
    for part in &parts[..parts.len() - 1] {
        let entry = node.entry(part.to_string()).or_insert_with(|| Value::Table(Table::new()));
        node = match entry {
            Value::Table(t) => t,
            _ => bail!("--set {assignment}: `{part}` is not a table"),
        };
    }
    node.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}

/// The learner config: the algorithm's defaults, then `--config`, then `--set`;
/// an `[env]` table among them goes to the environment.
pub fn resolve(args: &TrainArgs) -> Result<ResolvedRun> {
    let algo = Algo::from(args.algo);
    let mut table: Table = default_config(algo).parse().context("compiled-in learner config is malformed")?;
    let mut origin = format!("configs/{}.toml", algo.name());
    if let Some(file) = &args.env.config {
        let overrides = read_toml(file)?;
        if let Some(found) = overrides.get("algo").and_then(Value::as_str) {
            if found != algo.name() {
                bail!("{}: algo = \"{found}\" but --algo is {}", file.display(), algo.name());
            }
        }
        merge(&mut table, overrides);
        origin = file.display().to_string();
    }
    for assignment in &args.set {
        apply_set(&mut table, assignment)?;
        origin = format!("--set {assignment}");
    }
    let env_table = match table.remove("env") {
        Some(Value::Table(t)) => Some(t),
        Some(_) => bail!("{origin}: `env` must be a table"),
        None => None,
    };
    let learner = LearnerConfig::deserialize(Value::Table(table)).map_err(|e| {
        anyhow::anyhow!("{origin}: {}", e.message().split_whitespace().collect::<Vec<_>>().join(" "))
    })?;
    learner.validate().with_context(|| origin.clone())?;
    // The --config file was merged above, [env] included.
    let env_args = crate::cli::EnvArgs { config: None, ..args.env.clone() };
    let env = env_config_with(&env_args, env_table.map(|t| (t, origin.clone())))?;
    Ok(ResolvedRun {
        learner,
        env,
        run: RunInfo { map: args.env.map.display().to_string(), n_agents: args.env.agents, seed: args.seed },
    })
}

/// What `state.json` of a checkpoint holds.
#[derive(Debug, Serialize, Deserialize)]
struct CheckpointState {
    trainer: TrainerState,
    /// Length of `metrics.csv` when the checkpoint was taken.
    metrics_bytes: u64,
    /// Training wall time up to the checkpoint.
    wall_s: f64,
}

const METRICS_HEADER: &str = "env_steps,episode,return,coverage,loss,grad_norm,td_error_abs,q_taken_mean,epsilon,wall_s,eval_return,eval_coverage,eval_catch_rate\n";

pub fn run(args: &TrainArgs) -> Result<()> {
    let resolved = resolve(args)?;
    let out = &args.out;
    if out.join("DONE").exists() && args.resume {
        eprintln!("{}: already done", out.display());
        return Ok(());
    }
    let config_path = out.join("config.toml");
    let text = resolved.to_toml()?;
    if config_path.exists() {
        if !args.resume {
            bail!(
                "{} already holds a run (pass --resume to continue it, or choose another --out)",
                out.display()
            );
        }
        let stored = ResolvedRun::load(out)?;
        if stored != resolved {
            bail!(
                "{}: the stored config differs from this command's; refusing to resume",
                config_path.display()
            );
        }
    } else {
        fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
        write_atomic(&config_path, text.as_bytes())?;
    }

    let grid = load_grid(&args.env.map)?;
    let world = Arc::new(World::new(grid, resolved.env.clone()).with_context(|| resolved.run.map.clone())?);
    let mut trainer = Trainer::new(resolved.learner.clone(), world, args.env.agents, args.seed)
        .with_context(|| format!("--agents {} on {}", args.env.agents, resolved.run.map))?;
    report_sizes(&trainer, &resolved);

    let metrics_path = out.join("metrics.csv");
    let mut wall_offset = 0.0;
    if let Some(latest) = latest_checkpoint(out)? {
        let state = restore(&mut trainer, &latest)?;
        wall_offset = state.wall_s;
        // Rows written after the checkpoint are produced again.
        let file = fs::OpenOptions::new()
            .write(true)
            .open(&metrics_path)
            .with_context(|| metrics_path.display().to_string())?;
        file.set_len(state.metrics_bytes)?;
        eprintln!("resumed {} at {} env steps", out.display(), trainer.env_steps());
    } else {
        write_atomic(&metrics_path, METRICS_HEADER.as_bytes())?;
    }
    let mut metrics = fs::OpenOptions::new().append(true).open(&metrics_path)?;

    let budget = resolved.learner.train.env_steps;
    let progress = Progress::new(
        budget,
        trainer.env_steps(),
        format!("{} seed {}", resolved.learner.algo.name(), args.seed),
    );
    let start = Instant::now();
    let mut last_checkpoint = trainer.env_steps();
    while !trainer.is_done() {
        let rows = trainer.train_batch()?;
        let wall_s = wall_offset + start.elapsed().as_secs_f64();
        let mut text = String::new();
        for row in &rows {
            text.push_str(&csv_row(row, wall_s));
        }
        metrics.write_all(text.as_bytes())?;
        metrics.flush()?;
        progress.update(trainer.env_steps(), rows.last());
        let interval = resolved.learner.train.checkpoint_interval.max(1);
        if trainer.is_done() || trainer.env_steps() - last_checkpoint >= interval {
            let metrics_bytes = fs::metadata(&metrics_path)?.len();
            save_checkpoint(&trainer, out, metrics_bytes, wall_s)?;
            last_checkpoint = trainer.env_steps();
        }
    }
    progress.finish();
    write_atomic(&out.join("DONE"), format!("env_steps = {}\n", trainer.env_steps()).as_bytes())?;
    // A finished run is never resumed, so its replay buffer (the bulk of a
    // checkpoint) is dropped; networks, targets and optimiser state stay.
    if let Some(latest) = latest_checkpoint(out)? {
        let replay = latest.join("replay.bin");
        if replay.exists() {
            fs::remove_file(&replay).with_context(|| format!("cannot remove {}", replay.display()))?;
        }
    }
    Ok(())
}

fn report_sizes(trainer: &Trainer, resolved: &ResolvedRun) {
    let obs_len = trainer.agent().widths()[0];
    let agent = &resolved.learner.agent;
    let mlp = mlp_params(&agent_widths(AgentKind::Mlp, agent, obs_len));
    let kan_widths = agent_widths(AgentKind::Kan, agent, obs_len);
    let kan = kan_params(&kan_config(agent), &kan_widths);
    eprintln!(
        "{}: agent {:?} ({} parameters; MLP agent {mlp}, KAN agent {kan_widths:?} {kan}), mixer {} parameters, replay {:.1} MB ({} bytes per transition)",
        resolved.learner.algo.name(),
        trainer.agent().widths(),
        trainer.agent().n_params(),
        trainer.mixer().n_params(),
        trainer.replay().heap_bytes() as f64 / 1e6,
        trainer.replay().shape().bytes_per_transition(),
    );
}

fn opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x}"))
}

fn csv_row(row: &EpisodeRow, wall_s: f64) -> String {
    let (er, ec, ecr) = match &row.eval {
        Some(e) => (Some(e.episode_return), Some(e.coverage), e.catch_rate),
        None => (None, None, None),
    };
    format!(
        "{},{},{},{},{},{},{},{},{},{:.3},{},{},{}\n",
        row.env_steps,
        row.episode,
        row.episode_return,
        row.coverage,
        opt(row.loss),
        opt(row.grad_norm),
        opt(row.td_error_abs),
        opt(row.q_taken_mean),
        row.epsilon,
        wall_s,
        opt(er),
        opt(ec),
        opt(ecr),
    )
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

fn save_checkpoint(trainer: &Trainer, dir: &Path, metrics_bytes: u64, wall_s: f64) -> Result<()> {
    let root = dir.join("checkpoints");
    fs::create_dir_all(&root)?;
    let name = format!("{:012}", trainer.env_steps());
    let tmp = root.join(format!(".tmp-{name}"));
    if tmp.exists() {
        fs::remove_dir_all(&tmp)?;
    }
    fs::create_dir_all(&tmp)?;
    let tensors = trainer.checkpoint_tensors()?;
    candle_core::safetensors::save(&tensors, tmp.join("model.safetensors"))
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
pub fn load_tensors(checkpoint: &Path) -> Result<HashMap<String, Tensor>> {
    let path = checkpoint.join("model.safetensors");
    candle_core::safetensors::load(&path, &Device::Cpu)
        .with_context(|| format!("cannot read {}", path.display()))
}

fn restore(trainer: &mut Trainer, checkpoint: &Path) -> Result<CheckpointState> {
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

/// A progress bar on a terminal, a log line per batch of episodes otherwise.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    label: String,
    budget: u64,
}

impl Progress {
    fn new(budget: u64, done: u64, label: String) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(budget);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{prefix} [{bar:30}] {pos}/{len} steps {msg} ({eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            bar.set_prefix(label.clone());
            bar.set_position(done);
            bar
        });
        Progress { bar, label, budget }
    }

    fn update(&self, env_steps: u64, last: Option<&EpisodeRow>) {
        let message = last.map_or_else(String::new, |row| {
            let eval = row.eval.map_or_else(String::new, |e| {
                format!(" eval return {:.0} coverage {:.3}", e.episode_return, e.coverage)
            });
            format!(
                "return {:.0} coverage {:.3} eps {:.2}{eval}",
                row.episode_return, row.coverage, row.epsilon
            )
        });
        match &self.bar {
            Some(bar) => {
                bar.set_position(env_steps);
                bar.set_message(message);
            }
            None => eprintln!("{} {env_steps}/{} steps {message}", self.label, self.budget),
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_parses_toml_values_and_bare_strings() {
        let mut table = Table::new();
        apply_set(&mut table, "train.env_steps=500").unwrap();
        apply_set(&mut table, "env.reward=coverage").unwrap();
        apply_set(&mut table, "agent.hidden=[32, 32]").unwrap();
        assert_eq!(table["train"]["env_steps"].as_integer(), Some(500));
        assert_eq!(table["env"]["reward"].as_str(), Some("coverage"));
        assert_eq!(table["agent"]["hidden"].as_array().map(Vec::len), Some(2));
        assert!(apply_set(&mut table, "novalue").is_err());
        assert!(apply_set(&mut table, "train..x=1").is_err());
    }

    #[test]
    fn shipped_configs_parse_with_their_algorithm() {
        for algo in Algo::ALL {
            let config: LearnerConfig = toml::from_str(default_config(algo)).unwrap();
            assert_eq!(config.algo, algo);
            assert_eq!(
                config,
                LearnerConfig::new(algo),
                "configs/{}.toml drifted from the defaults",
                algo.name()
            );
        }
    }
}
