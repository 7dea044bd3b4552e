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
pub(crate) mod pool;
mod preflight;
mod progress;
mod resolve;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::World;
use learner::{LearnerAlgorithm, Trainer};

use crate::args::{EnvArgs, named};
use crate::env_source::MapSource;
use crate::files::{DirLock, sweep_temps, write_atomic};
use crate::layout::{
    CHECKPOINTS_DIR, CONFIG_FILE, DONE_FILE, MAP_FILE, METRICS_FILE, MetricsRow, Provenance, outcome,
};
use crate::signals::{self, Interrupted};
pub(crate) use checkpoint::{MetricsPrefix, save_checkpoint};
use checkpoint::{checkpoints, drop_replay, restore};
pub use checkpoint::{
    checkpoints as checkpoint_dirs, latest_checkpoint, load_tensors, read_state, resumable, verify,
};
use progress::Progress;
pub use resolve::{ResolvedRun, RunInfo, first_differing_row, resolve, set_key, trained_map};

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
    /// Continue the run in --out from its latest checkpoint (or extend a
    /// finished one: a larger `--set train.env_steps`).
    #[arg(long)]
    pub resume: bool,
    /// Train on a pool of maps, each episode drawing one (comma-separated:
    /// `FAMILY:WxH[*K]` generated maps, directories, glob patterns, files;
    /// see `train/pool.rs`). Needs `observation.layout = "universal"`;
    /// `--map` is then where the evaluations during training play.
    #[arg(long, value_name = "LIST")]
    pub maps: Option<String>,
    /// Train with a team size drawn per batch of episodes from LIST
    /// (`2..8`, inclusive, or `2,4,6`): `train.team_sizes`. Needs the
    /// universal layout and, for QMIX and KAN-Mix, `mixer.form = "agents"`;
    /// `--agents` is then the evaluations' team size.
    #[arg(long, value_name = "LIST", value_parser = parse_team_sizes)]
    pub team_sizes: Option<TeamSizes>,
    /// When the run finishes, drop the replay buffer from its checkpoints
    /// (the bulk of them; experiments do, for disk). The run can then be
    /// evaluated but no longer extended.
    #[arg(long)]
    pub drop_final_replay: bool,
}

/// Team sizes, smallest first, each once (`--team-sizes`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TeamSizes(pub Vec<usize>);

/// `A..B` (inclusive), `A,B,C` or `N`: team sizes, smallest first, each once.
fn parse_team_sizes(text: &str) -> Result<TeamSizes, String> {
    let number = |s: &str| {
        s.trim()
            .parse::<usize>()
            .map_err(|_| format!("{:?} is not a team size (write 2..8 or 2,4,6)", s.trim()))
    };
    let mut sizes = match text.split_once("..") {
        Some((low, high)) => {
            let (low, high) = (number(low)?, number(high.trim_start_matches('='))?);
            if low > high {
                return Err(format!("{low}..{high} is empty"));
            }
            (low..=high).collect::<Vec<_>>()
        }
        None => text.split(',').map(number).collect::<Result<Vec<_>, _>>()?,
    };
    sizes.sort_unstable();
    sizes.dedup();
    if let Some(&n) = sizes.iter().find(|&&n| !(1..=learner::MAX_TEAM).contains(&n)) {
        return Err(format!("{n} is not a team size in 1..={}", learner::MAX_TEAM));
    }
    Ok(TeamSizes(sizes))
}

/// The largest team a run plays: its evaluations' or training's.
fn largest_team(resolved: &ResolvedRun, agents: usize) -> usize {
    resolved.learner.train.team_sizes.iter().copied().chain([agents]).max().unwrap_or(agents)
}

pub fn run(args: &TrainArgs) -> Result<()> {
    signals::install()?;
    let resolved = resolve::resolve(args)?;
    let out = &args.out;
    let map = MapSource::from_arg(&args.env.map)?;
    let grid = map.grid()?;
    let world = Arc::new(World::new(grid, resolved.env.clone()).with_context(|| resolved.run.map.clone())?);
    let largest = largest_team(&resolved, args.env.agents);
    preflight::check(&resolved.learner, &world, largest)?;
    note_settings(&resolved, &world, args.env.agents);
    crate::files::create_dir(out)?;
    let _lock = DirLock::acquire_dir(out)?;
    sweep_temps(out)?;
    sweep_temps(&out.join(CHECKPOINTS_DIR))?;
    // Everything that can refuse is decided before anything is written: a
    // refused extension or a damaged checkpoint leaves the run as it was.
    let map_text = map.bytes()?;
    let plan = plan(args, &resolved, &map_text)?;
    if plan.already_done {
        plan.apply(out, &map_text)?;
        note!("{}: already done", out.display());
        return Ok(());
    }
    let pool = match &args.maps {
        None => vec![Arc::clone(&world)],
        Some(list) => pool::load(list)?
            .into_iter()
            .map(|map| {
                let world = World::new(map.grid, resolved.env.clone()).with_context(|| map.label.clone())?;
                let world = Arc::new(world);
                preflight::check(&resolved.learner, &world, largest).with_context(|| map.label.clone())?;
                Ok(world)
            })
            .collect::<Result<Vec<_>>>()?,
    };
    let mut trainer = Trainer::on_maps(resolved.learner.clone(), pool, world, args.env.agents, args.seed)
        .with_context(|| format!("--agents {} on {}", args.env.agents, resolved.run.map))?;
    plan.apply(out, &map_text)?;
    let sitting = Provenance::begin(out)?;
    let result = train(args, &resolved, &mut trainer);
    Provenance::end(out, sitting, &outcome(&result))?;
    result
}

/// Resumes where the run stands and trains it to its budget.
fn train(args: &TrainArgs, resolved: &ResolvedRun, trainer: &mut Trainer) -> Result<()> {
    let out = &args.out;
    // Building the networks and reading a checkpoint can take a while on a
    // large map: a stop asked for meanwhile is honoured before training.
    if signals::received().is_some() {
        return Err(stopped(format!("{} stopped before training began", out.display())));
    }
    report_sizes(trainer, resolved)?;
    let wall_offset = resume_point(trainer, out)?;
    if signals::received().is_some() {
        return Err(stopped(format!("{} stopped before training went on", out.display())));
    }
    train_to_budget(args, resolved, trainer, wall_offset)?;
    finish(args, trainer)
}

/// What `mvpm train` will write before it trains, decided with nothing
/// written yet.
struct Plan {
    /// `config.toml` to write: a new run's, or an extended one's.
    config: Option<String>,
    /// The run keeps no copy of its map yet.
    copy_map: bool,
    /// `DONE` stays: the run already holds its whole budget.
    already_done: bool,
    /// `DONE` goes: the run is finished no longer (extended, or its files
    /// were cut), and a checkpoint to go on from was found.
    reopen: bool,
}

impl Plan {
    fn apply(&self, out: &Path, map_text: &[u8]) -> Result<()> {
        if self.copy_map {
            write_atomic(&out.join(MAP_FILE), map_text)?;
        }
        if let Some(config) = &self.config {
            write_atomic(&out.join(CONFIG_FILE), config.as_bytes())?;
        }
        if self.reopen {
            let done = out.join(DONE_FILE);
            fs::remove_file(&done).with_context(|| format!("cannot remove {}", done.display()))?;
        }
        Ok(())
    }
}

/// Settles the config, then whether a finished run is done or goes on,
/// then that a run going on has a checkpoint training can continue from.
fn plan(args: &TrainArgs, resolved: &ResolvedRun, map_text: &[u8]) -> Result<Plan> {
    let out = &args.out;
    let mut plan = settle_config(args, resolved, map_text)?;
    let budget = resolved.learner.train.env_steps;
    if args.resume && out.join(DONE_FILE).exists() {
        match finished(out, budget) {
            Ok(()) => {
                plan.already_done = true;
                return Ok(plan);
            }
            Err(why) => {
                note!("{}: {why:#}; continuing", out.display());
                plan.reopen = true;
            }
        }
    }
    let found = checkpoints(out)?;
    if found.is_empty() {
        return Ok(plan);
    }
    let mut failures = Vec::new();
    for checkpoint in &found {
        match resumable(out, checkpoint) {
            Ok(()) => return Ok(plan),
            Err(err) => failures.push(format!("{err:#}")),
        }
    }
    let kept = if plan.reopen { "it is left finished as it was" } else { "it is left as it was" };
    bail!(
        "no checkpoint of {} can be resumed from ({}); {kept}: evaluate it as it is, or choose another --out to train again",
        out.display(),
        failures.join("; ")
    )
}

/// The largest replay buffer written in a checkpoint on the way out of a
/// stop (about a second of writing and flushing).
const QUICK_CHECKPOINT_BYTES: usize = 64 << 20;

/// The error of a run stopped by the signal received, saying where it stands.
fn stopped(what: String) -> anyhow::Error {
    Interrupted { signal: signals::received().unwrap_or(libc::SIGTERM), what }.into()
}

/// Decides `config.toml` (and the map's copy, `map.txt`) for a new run,
/// or checks the stored one: the same map contents under whatever path, the
/// same config, or (with `--resume`) only a larger `train.env_steps`, which
/// extends the run. Any other difference is refused, naming the key or the
/// first differing row of the map. Writes nothing.
fn settle_config(args: &TrainArgs, resolved: &ResolvedRun, map_text: &[u8]) -> Result<Plan> {
    let out = &args.out;
    let config_path = out.join(CONFIG_FILE);
    let mut plan = Plan { config: None, copy_map: false, already_done: false, reopen: false };
    if !config_path.exists() {
        plan.copy_map = true;
        plan.config = Some(resolved.to_toml()?);
        return Ok(plan);
    }
    if !args.resume {
        bail!(
            "{} already holds a run (pass --resume to continue it, or choose another --out)",
            out.display()
        );
    }
    let stored = ResolvedRun::load(out)?;
    match trained_map(out, &stored.run) {
        Some((trained, source)) => {
            if let Some((row, was, now)) = first_differing_row(&trained, map_text) {
                bail!(
                    "--map {}: row {row} is `{now}` but the run in {} was trained with `{was}` there ({source}); refusing to resume on another map (choose another --out)",
                    args.env.map.display(),
                    out.display()
                );
            }
        }
        None => note!(
            "{}: the run keeps no copy of its map and {} is not readable: the map's contents cannot be checked",
            out.display(),
            stored.run.map
        ),
    }
    // The map is the same file whatever its path is spelled: the stored
    // spelling stays, and a run from before copies were kept gets one.
    let mut given = resolved.clone();
    given.run.map.clone_from(&stored.run.map);
    given.run.map_crc32 = stored.run.map_crc32;
    plan.copy_map = !out.join(MAP_FILE).exists();
    if stored == given {
        return Ok(plan);
    }
    let (old, new) = (stored.learner.train.env_steps, given.learner.train.env_steps);
    let mut extended = stored.clone();
    extended.learner.train.env_steps = new;
    if extended == given && new > old {
        note!("{}: extending the run from {old} to {new} environment steps", out.display());
        plan.config = Some(extended.to_toml()?);
        return Ok(plan);
    }
    let (key, was, now) = crate::config::first_difference(&stored.to_table()?, &given.to_table()?)
        .unwrap_or_else(|| ("config".into(), "?".into(), "?".into()));
    let hint = if key == "train.env_steps" { " (a finished run can be extended, not shortened)" } else { "" };
    bail!(
        "{}: {key} is {was} in the stored run but {now} in this command{hint}; refusing to resume (choose another --out)",
        config_path.display()
    )
}

/// Whether a run with `DONE` really is finished: its newest checkpoint
/// verifies and holds the whole budget, and `metrics.csv` is exactly the
/// rows that checkpoint accounts for. The error says why not.
pub fn finished(dir: &Path, budget: u64) -> Result<()> {
    let Some(newest) = checkpoints(dir)?.into_iter().next() else {
        bail!("DONE is there but no checkpoint is");
    };
    verify(&newest)?;
    let state = read_state(&newest)?;
    let steps = state.trainer.counters.env_steps;
    if steps < budget {
        bail!("its last checkpoint holds {steps} of the {budget} environment steps");
    }
    state.metrics.check_whole(&dir.join(METRICS_FILE))
}

/// Restores `trainer` from the newest checkpoint that verifies (falling back
/// to the older one) and cuts `metrics.csv` to exactly the rows it accounts
/// for; with no checkpoint, starts `metrics.csv` afresh. Returns the
/// training wall time already spent.
fn resume_point(trainer: &mut Trainer, out: &Path) -> Result<f64> {
    let metrics_path = out.join(METRICS_FILE);
    let found = checkpoints(out)?;
    if found.is_empty() {
        write_atomic(&metrics_path, MetricsRow::header().as_bytes())?;
        return Ok(0.0);
    }
    let mut failures = Vec::new();
    for checkpoint in &found {
        // The metrics are checked before the trainer is touched, so a
        // checkpoint whose rows were cut away falls back to an older one.
        let attempt = verify(checkpoint)
            .and_then(|()| read_state(checkpoint))
            .and_then(|state| state.metrics.check_start(&metrics_path))
            .and_then(|()| restore(trainer, checkpoint));
        match attempt {
            Ok(state) => {
                state.metrics.restore(&metrics_path)?;
                note!("resumed {} at {} env steps", out.display(), trainer.env_steps());
                return Ok(state.wall_s);
            }
            Err(err) => {
                note!("{err:#}; trying an older checkpoint");
                failures.push(format!("{err:#}"));
            }
        }
    }
    bail!(
        "no checkpoint of {} can be resumed from ({}); remove the directory to train again from scratch",
        out.display(),
        failures.join("; ")
    )
}

/// Trains until the budget is spent, appending rows to `metrics.csv` and
/// checkpointing every `train.checkpoint_interval` steps and at the end; a
/// signal stops it at the next batch boundary with a checkpoint.
fn train_to_budget(
    args: &TrainArgs,
    resolved: &ResolvedRun,
    trainer: &mut Trainer,
    wall_offset: f64,
) -> Result<()> {
    let out = &args.out;
    let metrics_path = out.join(METRICS_FILE);
    let write_error = || format!("cannot write {}", metrics_path.display());
    let mut metrics = fs::OpenOptions::new().append(true).open(&metrics_path).with_context(write_error)?;
    let label = format!("{} seed {}", resolved.learner.algo.name(), args.seed);
    let progress = Progress::new(resolved.learner.train.env_steps, trainer.env_steps(), label);
    let start = Instant::now();
    let mut last_checkpoint = trainer.env_steps();
    let interval = resolved.learner.train.checkpoint_interval.max(1);
    trainer.set_stop(|| signals::received().is_some());
    while !trainer.is_done() {
        let rows = match trainer.train_batch() {
            Ok(rows) => rows,
            Err(learner::LearnerError::Stopped { .. }) => {
                // Mid-batch: the partial batch is abandoned, and the last
                // checkpoint (with the rows it accounts for) is where
                // `--resume` continues, exactly.
                let from = if checkpoints(out)?.is_empty() {
                    "starts it afresh (no checkpoint yet)".to_string()
                } else {
                    format!("continues from its last checkpoint, at {last_checkpoint} environment steps")
                };
                return Err(stopped(format!(
                    "{} stopped inside a batch; `mvpm train ... --resume` {from}",
                    out.display()
                )));
            }
            Err(err) => return Err(err.into()),
        };
        let wall_s = wall_offset + start.elapsed().as_secs_f64();
        let text: String = rows.iter().map(|row| MetricsRow::of(row, wall_s).to_line()).collect();
        metrics.write_all(text.as_bytes()).and_then(|()| metrics.flush()).with_context(write_error)?;
        progress.update(trainer.env_steps(), rows.last());
        let interrupted = signals::received();
        let due = trainer.is_done() || trainer.env_steps() - last_checkpoint >= interval;
        // On the way out a checkpoint is written only when it is quick to
        // write: a stop must take seconds, and a replay buffer of gigabytes
        // takes longer to flush (the last checkpoint stays the resume point).
        let quick =
            trainer.replays().iter().map(|share| share.heap_bytes()).sum::<usize>() <= QUICK_CHECKPOINT_BYTES;
        if due || (interrupted.is_some() && quick && trainer.env_steps() > last_checkpoint) {
            let prefix = MetricsPrefix::of(&fs::read(&metrics_path).with_context(write_error)?);
            save_checkpoint(trainer, out, prefix, wall_s)?;
            last_checkpoint = trainer.env_steps();
        }
        if let Some(signal) = interrupted {
            let what = if last_checkpoint == trainer.env_steps() {
                format!("{} checkpointed at {last_checkpoint} environment steps", out.display())
            } else {
                format!(
                    "{} stopped; its last checkpoint is at {last_checkpoint} environment steps",
                    out.display()
                )
            };
            return Err(Interrupted {
                signal,
                what: format!("{what}; `mvpm train ... --resume` continues it"),
            }
            .into());
        }
    }
    progress.finish();
    Ok(())
}

/// The budget is spent and the last checkpoint on disk: `DONE` marks the
/// run finished; then, if asked, the replay buffers go (a finished run is
/// evaluated, not resumed).
fn finish(args: &TrainArgs, trainer: &Trainer) -> Result<()> {
    let out = &args.out;
    write_atomic(&out.join(DONE_FILE), format!("env_steps = {}\n", trainer.env_steps()).as_bytes())?;
    if let Some(best) = trainer.best_eval() {
        note!(
            "{}: acts with the networks of its best greedy evaluation, at {} steps (return {:.1})",
            out.display(),
            best.env_steps,
            best.eval_return
        );
    }
    if args.drop_final_replay {
        let mut found = checkpoints(out)?.into_iter();
        if let Some(newest) = found.next() {
            drop_replay(&newest)?;
        }
        // Without its replay buffer an older checkpoint could not be resumed from either.
        for older in found {
            fs::remove_dir_all(&older).with_context(|| format!("cannot remove {}", older.display()))?;
        }
    }
    Ok(())
}

/// Settings that train otherwise than they read, said once: a budget
/// between two whole batches, and a KAN narrowed to width 1 by matching
/// the MLP's parameters.
fn note_settings(resolved: &ResolvedRun, world: &World, n_agents: usize) {
    let learner = &resolved.learner;
    let horizon = world.config().horizon as usize;
    let (budget, trained) = (learner.train.env_steps, learner.steps_trained(horizon));
    if trained != budget {
        note!(
            "train.env_steps = {budget} is not a whole number of batches ({} environments × {horizon} steps): training runs {trained} steps",
            learner.train.n_envs
        );
    }
    if learner.agent_kind() == learner::AgentKind::Kan && learner.agent.kan_width.is_none() {
        let estimate =
            learner.network_estimate(&world.obs_layout(n_agents), world.state_len(n_agents), n_agents);
        let hidden = &estimate.kan_agent_widths[1..estimate.kan_agent_widths.len() - 1];
        if hidden.contains(&1) {
            note!(
                "agent.kan_grid_size = {} leaves the KAN agent width 1 ({:?}) to match the MLP's {} parameters; a smaller grid or agent.kan_width gives it room",
                learner.agent.kan_grid_size,
                estimate.kan_agent_widths,
                estimate.mlp_agent_params
            );
        }
    }
}

fn report_sizes(trainer: &Trainer, resolved: &ResolvedRun) -> anyhow::Result<()> {
    let sizes = trainer.network_sizes();
    let shapes: Vec<_> = trainer.replays().iter().map(|share| share.shape()).collect();
    let shape = shapes[0];
    let estimate = resolved.learner.network_estimate(trainer.obs_layout(), shape.state_len, shape.n_agents);
    let replay_bytes: usize = trainer.replays().iter().map(|share| share.heap_bytes()).sum();
    let per_transition: Vec<String> = shapes.iter().map(|s| s.bytes_per_transition().to_string()).collect();
    let (mlp, kan_widths, kan) =
        (estimate.mlp_agent_params, estimate.kan_agent_widths, estimate.kan_agent_params);
    note!(
        "{}: agent {:?} ({} parameters; MLP agent {mlp}, KAN agent {kan_widths:?} {kan}), mixer {} parameters, replay {:.1} MB ({} bytes per transition)",
        resolved.learner.algo.name(),
        sizes.agent_widths,
        sizes.agent_params,
        sizes.mixer_params,
        replay_bytes as f64 / 1e6,
        per_transition.join(" / "),
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn team_sizes_read_as_ranges_or_lists() {
        assert_eq!(parse_team_sizes("2..5").unwrap(), TeamSizes(vec![2, 3, 4, 5]));
        assert_eq!(parse_team_sizes("6,2,4,2").unwrap(), TeamSizes(vec![2, 4, 6]));
        assert_eq!(parse_team_sizes("3").unwrap(), TeamSizes(vec![3]));
        for bad in ["5..2", "0..3", "2,x", "1..40", ""] {
            assert!(parse_team_sizes(bad).is_err(), "{bad}");
        }
    }
}
