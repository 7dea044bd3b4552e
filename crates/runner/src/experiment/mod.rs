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

mod figures;
mod grid;
mod paper;
mod pool;
mod preset;
mod report;

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use mvpm_policy::Algorithm;
use serde::{Deserialize, Serialize};

use crate::args::{EnvArgs, algorithm, named};
use crate::train::write_atomic;
use grid::{Run, Shard, resolve_map};
use preset::{Budget, Preset, Profile};
pub use report::{ReportArgs, report};

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// A map name in maps/ (map1, map2, map3) or a map file.
    pub map: String,
    /// Number of agents.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub agents: usize,
    #[arg(long, value_parser = named::<Preset>(), default_value_t = Preset::Quick)]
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
    /// Run directory (default runs/<map>-a<N>-<preset>, with -paper-fit appended under that profile).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Take every n-th run of the sorted (algorithm, seed) grid, starting at i (0 ≤ i < n).
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Runs side by side (default: one per core).
    #[arg(long, value_name = "J", allow_negative_numbers = true)]
    pub jobs: Option<usize>,
}

/// What `experiment.toml` records: the whole grid and every budget, so a
/// rerun with other options is refused rather than mixed in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    pub map: String,
    pub map_path: String,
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

    /// Reads an experiment's `experiment.toml`.
    pub fn load(path: &Path) -> Result<Spec> {
        let text = fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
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
    let (map_name, map_path) = resolve_map(&args.map)?;
    let grid = crate::config::load_grid(&map_path)?;
    if args.agents > grid.n_free() {
        bail!("--agents {} exceeds the {} free cells of {}", args.agents, grid.n_free(), map_path.display());
    }
    let mut env = args.profile.env_overrides(&map_path)?;
    let profiled = crate::config::env_config_with(
        &EnvArgs::for_map(map_path.clone(), args.agents),
        Some((env.clone(), format!("profile {}", args.profile.name()))),
    )?;
    let plan = args.preset.plan(profiled.horizon);
    if let Some(horizon) = plan.horizon {
        env.insert("horizon".into(), toml::Value::Integer(i64::from(horizon)));
    }
    let algorithms = if args.algos.is_empty() { Algorithm::all().collect() } else { args.algos.clone() };
    let shard = args.shard.as_deref().map_or(Ok(Shard::ALL), Shard::parse)?;
    let seeds = args.seeds.unwrap_or(plan.default_seeds);
    if seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    let spec = Spec {
        map: map_name,
        map_path: map_path.display().to_string(),
        n_agents: args.agents,
        preset: args.preset,
        profile: args.profile,
        algorithms,
        seeds,
        ablation: args.ablation,
        eval_episodes: plan.eval_episodes,
        eval_seed: EVAL_SEED,
        budget: plan.budget,
    };
    Ok((spec, shard, env))
}

/// Creates the run directory, or checks that the one there was made by the
/// same options; writes `env.toml`.
fn prepare(dir: &Path, spec: &Spec, env: toml::Table) -> Result<()> {
    fs::create_dir_all(dir.join("train"))?;
    fs::create_dir_all(dir.join("eval"))?;
    let spec_path = dir.join("experiment.toml");
    if spec_path.exists() {
        if Spec::load(&spec_path)? != *spec {
            bail!(
                "{} was made with other options (preset, algorithms, seeds or ablation); use another --out",
                spec_path.display()
            );
        }
    } else {
        write_atomic(&spec_path, toml::to_string(spec)?.as_bytes())?;
    }
    let env_toml = toml::to_string(&toml::Table::from_iter([("env".to_string(), toml::Value::Table(env))]))?;
    write_atomic(&dir.join("env.toml"), env_toml.as_bytes())
}

/// Runs side by side and threads for each: `--jobs` (default one per core,
/// or per CPU Slurm gave the task) at most as many as there are runs.
fn workers(jobs: Option<usize>, n_runs: usize) -> (usize, usize) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let cores = std::env::var("SLURM_CPUS_PER_TASK").ok().and_then(|v| v.parse().ok()).unwrap_or(cores);
    let jobs = jobs.unwrap_or(cores).clamp(1, n_runs.max(1));
    (jobs, (cores / jobs).max(1))
}

pub fn run(args: &ExperimentArgs) -> Result<()> {
    let (spec, shard, env) = plan(args)?;
    let dir = args.out.clone().unwrap_or_else(|| PathBuf::from("runs").join(spec.dir_name()));
    prepare(&dir, &spec, env)?;
    let all = spec.grid();
    let mine = shard.take(&all);
    let pending: Vec<Run> = mine.iter().filter(|r| !r.eval_path(&dir).exists()).copied().collect();
    let (jobs, threads) = workers(args.jobs, pending.len());
    eprintln!(
        "experiment {}: {} runs in this shard, {} already done, {} to go, {jobs} at a time with {threads} thread(s) each",
        dir.display(),
        mine.len(),
        mine.len() - pending.len(),
        pending.len()
    );
    let started = Instant::now();
    let failures = pool::execute(&dir, &spec, pending, jobs, threads)?;
    eprintln!(
        "experiment {}: this shard took {:.1} min",
        dir.display(),
        started.elapsed().as_secs_f64() / 60.0
    );
    if !failures.is_empty() {
        bail!("{} run(s) failed: {}", failures.len(), failures.join("; "));
    }
    if all.iter().all(|r| r.eval_path(&dir).exists()) {
        report(&ReportArgs { dir })
    } else {
        eprintln!("other shards still have runs to do; `mvpm report {}` once they finish", dir.display());
        Ok(())
    }
}
