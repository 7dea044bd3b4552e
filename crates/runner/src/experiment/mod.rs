//! `mvpm experiment` and `mvpm report` (SPEC §11): every algorithm on one
//! map, learners trained for several seeds, all evaluated on the same fixed
//! evaluation seeds, in one resumable run directory.
//!
//! ```text
//! runs/<map>-a<N>-<preset>/
//!   experiment.toml          what was asked (checked on every rerun)
//!   env.toml                 [env] overrides every run uses
//!   train/<algo>-s<k>/       one `mvpm train` run directory per learner and seed
//!   eval/<algo>[-s<k>].json  one `mvpm eval --json` per run; its presence marks the run done
//!   summary.{md,csv,json}    the table, beside the paper's numbers
//!   *.png                    training curves, entropy maps, trajectories, model cost
//! ```
//!
//! `grid` says which runs there are, `preset` what each preset gives them,
//! `pool` runs them as child processes, `report` and `figures` turn their
//! files into the tables and pictures, `paper` finds the paper's numbers.
//!
//! Each run of the sorted (algorithm, seed) grid is a chain of child
//! processes (this same binary): `train --resume` then `eval`, so a killed
//! experiment resumes each learner from its last checkpoint and never
//! redoes a finished run. Runs go side by side, `--jobs` at a time, with the
//! cores split between them (`RAYON_NUM_THREADS`); `--shard i/n` takes every
//! n-th run of the grid, for a cluster's job array.

mod cells;
mod claims;
mod export;
mod figures;
pub(crate) mod grid;
mod headline;
mod paper;
mod pool;
mod preset;
mod report;
mod status;
mod tables;

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use mvpm_policy::Algorithm;
use serde::{Deserialize, Serialize};

use crate::args::{EnvArgs, MAX_JOBS, MAX_SEEDS, algorithm, check_count, named};
use crate::env_source::{EnvLayer, MapSource, PAPER_MAPS, paper_map_recorded};
use crate::files::{DirLock, create_or_read, sweep_temps};
use crate::layout::{ENV_FILE, EVAL_DIR, EXPERIMENT_FILE, MAP_FILE, Provenance, TRAIN_DIR};
use crate::signals::{self, Interrupted};
use grid::{Run, Shard};
pub(crate) use pool::{Children, failure_reason, logged_failure};
use preset::Budget;
pub(crate) use preset::{Preset, Profile, RecipeKey};
pub use report::{ReportArgs, report};

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// A map name in maps/ (map1, map2, map3) or a map file.
    pub map: String,
    /// Number of agents.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub agents: usize,
    /// Budget and recipe (default: standard, trained to the plateau with the
    /// recipe that won the ablation; quick is the shorter, older budget).
    #[arg(long, value_parser = named::<Preset>(), default_value_t = Preset::Standard)]
    pub preset: Preset,
    /// Environment semantics: the SPEC's (default) or the paper-fit profile of SPEC §13.
    #[arg(long, value_parser = named::<Profile>(), default_value_t = Profile::Spec)]
    pub profile: Profile,
    /// Algorithms to run, comma-separated (default: all eight).
    #[arg(long, value_name = "A,B,..", value_delimiter = ',', value_parser = algorithm())]
    pub algos: Vec<Algorithm>,
    /// Training seeds per learner (default: the preset's).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub seeds: Option<u64>,
    /// Also train KAN-Mix with the coverage reward (the paper's Table 5).
    #[arg(long)]
    pub ablation: bool,
    /// A recipe key beyond the preset's, for every learner or one
    /// (`train.gamma=0.95`, `qmix:train.gamma=0.95`); it replaces the
    /// preset's setting of the same key and is recorded in experiment.toml
    /// (repeatable; needs --out, so the preset's own directory is not reused).
    #[arg(long = "set", value_name = "[LEARNER:]KEY=VALUE", requires = "out")]
    pub set: Vec<String>,
    /// Run directory (default runs/<map>-a<N>-<preset>, with -paper-fit appended under that profile).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Take every n-th run of the sorted (algorithm, seed) grid, starting at i (0 ≤ i < n).
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Runs side by side (default: one per core).
    #[arg(long, value_name = "J", allow_negative_numbers = true)]
    pub jobs: Option<usize>,
    /// Run nothing: exit 0 if every run of this shard is done, 1 if not
    /// (listing them), for scripts that resubmit what is missing.
    #[arg(long)]
    pub check: bool,
    /// Run nothing: print the experiment as JSON (its run directory, map,
    /// evaluation seed and episodes, algorithms, runs and budget), for
    /// scripts that need what the binary decides.
    #[arg(long, conflicts_with = "check")]
    pub print_spec: bool,
}

/// What `experiment.toml` records: the whole grid and every budget, so a
/// rerun with other options is refused rather than mixed in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    pub map: String,
    pub map_path: String,
    /// CRC-32 of the map's bytes when the experiment was made: its runs and
    /// evaluations must have been made on these contents (absent from
    /// experiments made before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map_crc32: Option<u32>,
    pub n_agents: usize,
    pub preset: Preset,
    #[serde(default)]
    pub profile: Profile,
    pub algorithms: Vec<Algorithm>,
    pub seeds: u64,
    pub ablation: bool,
    pub eval_episodes: u32,
    pub eval_seed: u64,
    /// What every learner's `[train]` gets from the preset.
    pub budget: Budget,
}

/// The evaluation seed every algorithm is scored on.
const EVAL_SEED: u64 = 20_250_101;

impl Spec {
    /// Every run of the experiment, in table order.
    pub fn grid(&self) -> Vec<Run> {
        grid::grid(&self.algorithms, self.seeds, self.ablation)
    }

    /// The default run directory's name: `<map>-a<N>-<preset>`, with the
    /// profile appended unless it is the SPEC's.
    pub fn dir_name(&self) -> String {
        let base = format!("{}-a{}-{}", self.map, self.n_agents, self.preset.name());
        match self.profile {
            Profile::Spec => base,
            other => format!("{base}-{}", other.name()),
        }
    }

    /// CRC-32 of the experiment's map: the recorded one, or for an
    /// experiment made before it was recorded, that of the map it names now.
    pub fn map_crc32(&self) -> Result<u32> {
        match self.map_crc32 {
            Some(crc) => Ok(crc),
            None => Ok(crc32fast::hash(&MapSource::from_arg(Path::new(&self.map_path))?.bytes()?)),
        }
    }

    /// The paper's map this experiment ran on, by its contents: only then
    /// are the paper's numbers printed beside it and its cell filed under
    /// the paper's tables. An experiment made before contents were
    /// recorded goes by its map's name.
    pub fn paper_map(&self) -> Option<&'static str> {
        paper_map_recorded(self.map_crc32, &self.map)
    }

    /// How the summary titles the map: its name, said to be another map
    /// where a file of a paper map's name holds other contents.
    pub fn map_title(&self) -> String {
        let is_paper_name = PAPER_MAPS.iter().any(|(name, _)| *name == self.map);
        match self.paper_map() {
            Some(paper) if paper == self.map => self.map.clone(),
            Some(paper) => format!("{} (the paper's {paper})", self.map),
            None if is_paper_name => {
                format!("{} (not the paper's {}: {})", self.map, self.map, self.map_path)
            }
            None => self.map.clone(),
        }
    }

    /// Reads an experiment's `experiment.toml`.
    pub fn load(path: &Path) -> Result<Spec> {
        let text = crate::files::read_text(path, crate::files::MAX_CONFIG_BYTES, "")?;
        toml::from_str(&text).with_context(|| format!("{} is malformed", path.display()))
    }
}

/// The experiment the flags ask for, every flag checked before anything is
/// written; and the `[env]` table every run gets (the profile's overrides
/// for this map, then the preset's horizon).
fn plan(args: &ExperimentArgs) -> Result<(Spec, Shard, toml::Table)> {
    if args.agents == 0 {
        bail!("--agents must be at least 1");
    }
    let map = MapSource::from_arg(Path::new(&args.map))?;
    let (map_name, map_path) = (map.name(), PathBuf::from(map.label()));
    let grid = map.grid()?;
    let map_crc32 = crc32fast::hash(&map.bytes()?);
    if args.agents > grid.n_free() {
        bail!("--agents {} exceeds the {} free cells of {}", args.agents, grid.n_free(), map_path.display());
    }
    let mut env = args.profile.env_overrides(&map_path)?;
    let profile = EnvLayer::keys(format!("profile {}", args.profile.name()), env.clone());
    let profiled = EnvArgs::for_map(map_path.clone(), args.agents).source_with(vec![profile])?.resolve()?;
    let plan = args.preset.plan(profiled.horizon);
    if let Some(horizon) = plan.horizon {
        env.insert("horizon".into(), toml::Value::Integer(i64::from(horizon)));
    }
    // In table order, each once: `--algos greedy,random` is `--algos random,greedy`.
    let algorithms: Vec<Algorithm> =
        Algorithm::table().filter(|a| args.algos.is_empty() || args.algos.contains(a)).collect();
    let shard = args.shard.as_deref().map_or(Ok(Shard::ALL), Shard::parse)?;
    if let Some(jobs) = args.jobs {
        check_count("--jobs", jobs as u64, 1, MAX_JOBS)?;
    }
    let seeds = args.seeds.unwrap_or(plan.default_seeds);
    check_count("--seeds", seeds, 1, MAX_SEEDS)?;
    let mut budget = plan.budget;
    budget.recipe.extend(recipe_sets(&args.set, &algorithms, &map_path, args.agents)?);
    let spec = Spec {
        map: map_name,
        map_path: map_path.display().to_string(),
        map_crc32: Some(map_crc32),
        n_agents: args.agents,
        preset: args.preset,
        profile: args.profile,
        algorithms,
        seeds,
        ablation: args.ablation,
        eval_episodes: plan.eval_episodes,
        eval_seed: EVAL_SEED,
        budget,
    };
    Ok((spec, shard, env))
}

/// `--set` as recipe keys, each checked against every learner it applies to
/// the way `mvpm train` will (an unknown key or a bad value is refused here,
/// before anything is written, not in every run's log).
fn recipe_sets(
    sets: &[String],
    algorithms: &[Algorithm],
    map_path: &Path,
    n_agents: usize,
) -> Result<Vec<preset::RecipeKey>> {
    let mut keys: Vec<preset::RecipeKey> = Vec::new();
    for text in sets {
        let key = preset::RecipeKey::try_from(text.clone()).map_err(|e| anyhow::anyhow!("--set: {e}"))?;
        let table = key.key().split('.').next().unwrap_or_default();
        if !["train", "agent", "mixer"].contains(&table) {
            bail!(
                "--set {text}: an experiment's --set changes the learners' recipe ([train], [agent], [mixer]); the environment is the profile's"
            );
        }
        if key.key() == "train.env_steps" {
            bail!(
                "--set {text}: the training budget is the preset's (--preset); a run's progress is counted against it"
            );
        }
        if keys.iter().any(|earlier| earlier.key() == key.key() && earlier.learner == key.learner) {
            bail!("--set {text}: `{}` is given twice", key.key());
        }
        keys.push(key);
    }
    for algo in algorithms.iter().filter_map(|algo| algo.learner()) {
        let mine: Vec<String> = preset::recipe_for(&keys, algo).iter().map(|key| key.set.clone()).collect();
        if mine.is_empty() {
            continue;
        }
        let args = crate::train::TrainArgs {
            env: EnvArgs::for_map(map_path.to_path_buf(), n_agents),
            algo,
            set: mine,
            seed: 0,
            out: PathBuf::new(),
            resume: false,
            drop_final_replay: false,
            maps: None,
            team_sizes: None,
        };
        crate::train::resolve(&args).map_err(|e| anyhow::anyhow!("--set for {}: {e:#}", algo.name()))?;
    }
    Ok(keys)
}

/// Creates the run directory, or checks that the one there was made by the
/// same options (processes racing to create it agree on one
/// `experiment.toml`); writes `env.toml` the same way.
fn prepare(dir: &Path, spec: &Spec, env: toml::Table) -> Result<()> {
    for sub in [TRAIN_DIR, EVAL_DIR] {
        let path = dir.join(sub);
        crate::files::create_dir(&path)?;
    }
    // The map's contents, kept: a rerun on edited contents is refused
    // naming the row, and every evaluation is checked against its CRC.
    let map_path = dir.join(MAP_FILE);
    let map_text = MapSource::from_arg(Path::new(&spec.map_path))?.bytes()?.into_owned();
    let refuse_edited = |kept: &[u8]| match crate::train::first_differing_row(kept, &map_text) {
        Some((row, was, now)) => bail!(
            "{}: row {row} is `{now}` but the experiment in {} was made with `{was}` there; use another --out",
            spec.map_path,
            dir.display()
        ),
        None => Ok(()),
    };
    if let Ok(kept) = fs::read(&map_path) {
        refuse_edited(&kept)?;
    }
    let spec_path = dir.join(EXPERIMENT_FILE);
    if let Some(existing) = create_or_read(&spec_path, toml::to_string(spec)?.as_bytes())? {
        let stored: Spec =
            toml::from_str(&existing).with_context(|| format!("{} is malformed", spec_path.display()))?;
        refuse_other_options(dir, &stored, spec)?;
    }
    if let Some(kept) = create_or_read(&map_path, &map_text)? {
        refuse_edited(kept.as_bytes())?;
    }
    let env_path = dir.join(ENV_FILE);
    let env_toml = toml::to_string(&toml::Table::from_iter([("env".to_string(), toml::Value::Table(env))]))?;
    if let Some(existing) = create_or_read(&env_path, env_toml.as_bytes())?
        && existing != env_toml
    {
        bail!("{} differs from what this experiment's options give; use another --out", env_path.display());
    }
    Ok(())
}

/// Refuses an experiment directory made with other options than `given`,
/// naming the first option that differs with both values. Options compare
/// as parsed values (a recipe key's `0.90` is `0.9`, `--set`s in any
/// order); an experiment made before map contents were recorded takes the
/// map's CRC from the command.
fn refuse_other_options(dir: &Path, stored: &Spec, given: &Spec) -> Result<()> {
    let normalise = |spec: &Spec| {
        let mut spec = spec.clone();
        spec.map_crc32 = spec.map_crc32.or(given.map_crc32);
        spec.algorithms = Algorithm::table().filter(|a| spec.algorithms.contains(a)).collect();
        spec.budget.recipe = spec.budget.recipe.iter().map(preset::RecipeKey::canonical).collect();
        spec.budget.recipe.sort_by(|a, b| (a.key(), a.learner).cmp(&(b.key(), b.learner)));
        spec
    };
    let (stored, given) = (normalise(stored), normalise(given));
    if stored == given {
        return Ok(());
    }
    let table = |spec: &Spec| toml::Table::try_from(spec).unwrap_or_default();
    let (key, was, now) = crate::config::first_difference(&table(&stored), &table(&given))
        .unwrap_or_else(|| ("options".into(), "?".into(), "?".into()));
    bail!(
        "{} was made with {key} = {was}, this command gives {now}; use another --out",
        dir.join(EXPERIMENT_FILE).display()
    )
}

/// Runs side by side and threads for each: `--jobs` (default one per core
/// of the budget) at most as many as there are runs.
fn workers(jobs: Option<usize>, n_runs: usize) -> (usize, usize) {
    // The user's RAYON_NUM_THREADS is the whole budget; else what Slurm gave
    // the task; else every core.
    let slurm = std::env::var("SLURM_CPUS_PER_TASK").ok().and_then(|v| v.parse().ok()).filter(|&n| n > 0);
    let cores = crate::user_threads()
        .or(slurm)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let jobs = jobs.unwrap_or(cores).clamp(1, n_runs.max(1));
    (jobs, (cores / jobs).max(1))
}

/// `--check`: whether every run of the shard is done, touching nothing.
fn check(dir: &Path, spec: &Spec, shard: Shard) -> Result<()> {
    let spec_path = dir.join(EXPERIMENT_FILE);
    if !spec_path.exists() {
        bail!("{} holds no experiment yet: every run is to do", dir.display());
    }
    refuse_other_options(dir, &Spec::load(&spec_path)?, spec)?;
    let todo: Vec<String> = shard
        .take(&spec.grid())
        .iter()
        .filter(|r| status::todo(dir, spec, r).is_some())
        .map(Run::id)
        .collect();
    if todo.is_empty() {
        return Ok(());
    }
    bail!(
        "shard {}/{} of {} has {} run(s) to do: {}",
        shard.index,
        shard.count,
        dir.display(),
        todo.len(),
        todo.join(", ")
    )
}

pub fn run(args: &ExperimentArgs) -> Result<()> {
    signals::install()?;
    let (spec, shard, env) = plan(args)?;
    let dir = args.out.clone().unwrap_or_else(|| PathBuf::from("runs").join(spec.dir_name()));
    if args.check {
        return check(&dir, &spec, shard);
    }
    if args.print_spec {
        let runs: Vec<String> = shard.take(&spec.grid()).iter().map(Run::id).collect();
        let printed = serde_json::json!({ "dir": dir, "name": spec.dir_name(), "spec": spec, "runs": runs });
        println!("{}", serde_json::to_string_pretty(&printed)?);
        return Ok(());
    }
    crate::files::create_dir(&dir)?;
    // One process per shard of a directory; shards of one experiment run side by side.
    let lock_path = dir.join(format!(".lock-shard-{}-of-{}", shard.index, shard.count));
    let _lock = match DirLock::try_acquire(&lock_path)? {
        Ok(lock) => lock,
        Err(held) => bail!(
            "experiment directory {} (shard {}/{}) is in use by {held}",
            dir.display(),
            shard.index,
            shard.count
        ),
    };
    for sub in [dir.clone(), dir.join(EVAL_DIR)] {
        sweep_temps(&sub)?;
    }
    prepare(&dir, &spec, env)?;
    let all = spec.grid();
    let mine = shard.take(&all);
    let mut pending = Vec::new();
    for run in &mine {
        if let Some(why) = status::todo(&dir, &spec, run) {
            if !why.is_empty() {
                crate::note!("{}: {why}", run.id());
            }
            pending.push(*run);
        }
    }
    let (jobs, threads) = workers(args.jobs, pending.len());
    crate::note!(
        "experiment {}: {} runs in this shard, {} already done, {} to go, {jobs} at a time with {threads} thread(s) each",
        dir.display(),
        mine.len(),
        mine.len() - pending.len(),
        pending.len()
    );
    let started = Instant::now();
    // A sitting is recorded where there is work: a rerun of a finished
    // experiment only reports.
    let sitting = if pending.is_empty() { None } else { Some(Provenance::begin(&dir)?) };
    let executed = pool::execute(&dir, &spec, pending, jobs, threads);
    if let Some(sitting) = sitting {
        let ended = match &executed {
            Ok(done) if done.interrupted.is_some() => "stopped".to_string(),
            Ok(done) if !done.failures.is_empty() => format!("{} run(s) failed", done.failures.len()),
            other => crate::layout::outcome(other),
        };
        Provenance::end(&dir, sitting, &ended)?;
    }
    let outcome = executed?;
    crate::note!(
        "experiment {}: this shard took {:.1} min",
        dir.display(),
        started.elapsed().as_secs_f64() / 60.0
    );
    if let Some(signal) = outcome.interrupted {
        return Err(Interrupted {
            signal,
            what: format!("rerun the same command to resume {}", dir.display()),
        }
        .into());
    }
    if !outcome.failures.is_empty() {
        bail!("{} run(s) failed: {}", outcome.failures.len(), outcome.failures.join("; "));
    }
    if all.iter().all(|r| status::todo(&dir, &spec, r).is_none()) {
        report(&ReportArgs {
            dir: Some(dir),
            tables: Vec::new(),
            before: Vec::new(),
            pool: Vec::new(),
            out: None,
            json: false,
            episodes: None,
            top: None,
            reward_window: None,
            marl_eval: None,
        })
    } else {
        let busy = if outcome.busy.is_empty() {
            String::new()
        } else {
            format!(" ({} in progress elsewhere)", outcome.busy.len())
        };
        crate::note!(
            "other processes still have runs to do{busy}; `mvpm report {}` once they finish",
            dir.display()
        );
        Ok(())
    }
}

/// The `--set` assignments a `standard` run of `algo` trains with on a map
/// of `horizon` (for profiling training as the grid trains).
pub(crate) fn standard_sets(algo: mvpm_policy::LearnerAlgorithm, horizon: u32) -> Vec<String> {
    Preset::Standard.plan(horizon).budget.train_sets(algo)
}
