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

mod checkpoint;
mod progress;
mod resolve;

use std::fs;
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::World;
use learner::{
    AgentKind, EpisodeRow, LearnerAlgorithm, Trainer, agent_widths, kan_config, kan_params, mlp_params,
};

use crate::args::{EnvArgs, named};
use crate::config::load_grid;
pub use checkpoint::{latest_checkpoint, load_tensors, write_atomic};
use checkpoint::{restore, save_checkpoint};
use progress::Progress;
pub use resolve::ResolvedRun;

#[derive(Debug, Args)]
pub struct TrainArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// The learner to train; its defaults are configs/<algo>.toml.
    #[arg(long, value_parser = named::<LearnerAlgorithm>())]
    pub algo: LearnerAlgorithm,
    /// Override one config key, e.g. `--set train.env_steps=50000` (repeatable).
    #[arg(long, value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Seed of weights, exploration, replay sampling and training episodes.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Run directory: config.toml, metrics.csv, checkpoints/, DONE.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Continue the run in --out from its latest checkpoint.
    #[arg(long)]
    pub resume: bool,
}

const METRICS_HEADER: &str = "env_steps,episode,return,coverage,loss,grad_norm,td_error_abs,q_taken_mean,epsilon,wall_s,eval_return,eval_coverage,eval_catch_rate\n";

pub fn run(args: &TrainArgs) -> Result<()> {
    let resolved = resolve::resolve(args)?;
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
        Some(e) => (Some(e.total_reward), Some(e.coverage_rate), e.catch_rate),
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
