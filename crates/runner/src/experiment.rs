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
//! Each run of the sorted (algorithm, seed) grid is a chain of child
//! processes (this same binary): `train --resume` then `eval`, so a killed
//! experiment resumes each learner from its last checkpoint and never
//! redoes a finished run. Runs go side by side, `--jobs` at a time, with the
//! cores split between them (`RAYON_NUM_THREADS`); `--shard i/n` takes every
//! n-th run of the grid, for a cluster's job array.

use std::collections::{BTreeMap, VecDeque};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex, mpsc};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use baselines_classic::ClassicAlgorithm;
use clap::{Args, ValueEnum};
use learner::Algo;
use serde::{Deserialize, Serialize};

use crate::cli::{EnvArgs, PolicyArg};
use crate::eval::{EpisodeSummary, Estimate};
use crate::plots;
use crate::policies::ModelCost;
use crate::train::write_atomic;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// The whole pipeline in about a minute (CI): tiny budgets, T = 100.
    Smoke,
    /// map2 with 6 agents in under an hour on two cores; the learners visibly learn.
    Quick,
    /// The paper's Table 1: 25K training episodes, 10K test episodes.
    Paper,
}

impl Preset {
    fn name(self) -> &'static str {
        match self {
            Preset::Smoke => "smoke",
            Preset::Quick => "quick",
            Preset::Paper => "paper",
        }
    }

    /// (training `--set`s given the horizon, default seeds, evaluation episodes per run, horizon override).
    fn budgets(self, horizon: u32) -> (Vec<String>, u64, u32, Option<u32>) {
        let sets = |pairs: &[(&str, String)]| pairs.iter().map(|(k, v)| format!("train.{k}={v}")).collect();
        match self {
            Preset::Smoke => (
                sets(&[
                    ("env_steps", "800".into()),
                    ("n_envs", "4".into()),
                    ("buffer_transitions", "800".into()),
                    ("learning_starts", "128".into()),
                    ("epsilon_anneal_steps", "400".into()),
                    ("eval_interval", "0".into()),
                    ("eval_episodes", "1".into()),
                    ("checkpoint_interval", "400".into()),
                ]),
                1,
                2,
                Some(100),
            ),
            Preset::Quick => (
                sets(&[
                    ("env_steps", "160000".into()),
                    ("n_envs", "8".into()),
                    ("buffer_transitions", "40000".into()),
                    ("epsilon_anneal_steps", "60000".into()),
                    ("eval_interval", "16000".into()),
                    ("eval_episodes", "2".into()),
                    ("checkpoint_interval", "32000".into()),
                ]),
                2,
                10,
                None,
            ),
            Preset::Paper => (
                sets(&[
                    ("env_steps", (25_000u64 * u64::from(horizon)).to_string()),
                    ("eval_interval", (250u64 * u64::from(horizon)).to_string()),
                    ("eval_episodes", "10".into()),
                    ("checkpoint_interval", (250u64 * u64::from(horizon)).to_string()),
                ]),
                3,
                // 10K test episodes over the seeds.
                3_334,
                None,
            ),
        }
    }
}

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// A map name in maps/ (map1, map2, map3) or a map file.
    pub map: String,
    /// Number of agents.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub agents: usize,
    #[arg(long, value_enum, default_value_t = Preset::Quick)]
    pub preset: Preset,
    /// Algorithms to run, comma-separated (default: all eight).
    #[arg(long, value_name = "A,B,..", value_delimiter = ',')]
    pub algos: Vec<String>,
    /// Training seeds per learner (default: the preset's).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub seeds: Option<u64>,
    /// Also train KAN-Mix with the coverage reward (the paper's Table 5).
    #[arg(long)]
    pub ablation: bool,
    /// Run directory (default runs/<map>-a<N>-<preset>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Take every n-th run of the sorted (algorithm, seed) grid, starting at i (0 ≤ i < n).
    #[arg(long, value_name = "i/n")]
    pub shard: Option<String>,
    /// Runs side by side (default: one per core).
    #[arg(long, value_name = "J", allow_negative_numbers = true)]
    pub jobs: Option<usize>,
}

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// An experiment's run directory.
    pub dir: PathBuf,
}

/// What `experiment.toml` records.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Spec {
    map: String,
    map_path: String,
    n_agents: usize,
    preset: Preset,
    algorithms: Vec<String>,
    seeds: u64,
    ablation: bool,
    eval_episodes: u32,
    eval_seed: u64,
    train_sets: Vec<String>,
}

/// The eight algorithms in table order, and the ablation's extra learner.
const ALGORITHMS: [&str; 8] = ["random", "gbnn", "darp", "greedy", "iql", "vdn", "qmix", "kan-mix"];
const ABLATION: &str = "kan-mix-coverage";
/// The evaluation seed every algorithm is scored on.
const EVAL_SEED: u64 = 20_250_101;

#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Run {
    /// Position of the algorithm in table order, then the seed.
    order: usize,
    seed: u64,
    name: String,
    learner: Option<Algo>,
}

impl Run {
    fn id(&self) -> String {
        if self.learner.is_some() { format!("{}-s{}", self.name, self.seed) } else { self.name.clone() }
    }
}

fn resolve_map(map: &str) -> Result<(String, PathBuf)> {
    let as_path = PathBuf::from(map);
    let path = if as_path.is_file() {
        as_path
    } else {
        let named = Path::new("maps").join(format!("{map}.txt"));
        if !named.is_file() {
            bail!("map `{map}`: neither a file nor a name in maps/ ({} does not exist)", named.display());
        }
        named
    };
    let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or("map").to_string();
    Ok((name, path))
}

fn grid_of(spec: &Spec) -> Result<Vec<Run>> {
    let mut runs = Vec::new();
    let mut names: Vec<String> = spec.algorithms.clone();
    if spec.ablation {
        names.push(ABLATION.into());
    }
    for name in names {
        let order = ALGORITHMS.iter().position(|a| *a == name).unwrap_or(ALGORITHMS.len());
        if name == ABLATION {
            for seed in 0..spec.seeds {
                runs.push(Run { order, seed, name: name.clone(), learner: Some(Algo::KanMix) });
            }
        } else if let Ok(algo) = Algo::from_name(&name) {
            for seed in 0..spec.seeds {
                runs.push(Run { order, seed, name: name.clone(), learner: Some(algo) });
            }
        } else {
            ClassicAlgorithm::from_name(&name)?;
            runs.push(Run { order, seed: 0, name, learner: None });
        }
    }
    runs.sort();
    Ok(runs)
}

fn parse_shard(shard: &str) -> Result<(usize, usize)> {
    let parse = || -> Option<(usize, usize)> {
        let (i, n) = shard.split_once('/')?;
        Some((i.trim().parse().ok()?, n.trim().parse().ok()?))
    };
    match parse() {
        Some((i, n)) if n > 0 && i < n => Ok((i, n)),
        _ => bail!("--shard {shard}: expected i/n with 0 ≤ i < n"),
    }
}

pub fn run(args: &ExperimentArgs) -> Result<()> {
    if args.agents == 0 {
        bail!("--agents must be at least 1");
    }
    let (map_name, map_path) = resolve_map(&args.map)?;
    let grid = crate::config::load_grid(&map_path)?;
    if args.agents > grid.n_free() {
        bail!("--agents {} exceeds the {} free cells of {}", args.agents, grid.n_free(), map_path.display());
    }
    let env_args =
        EnvArgs { map: map_path.clone(), agents: args.agents, config: None, reward: None, intruders: None };
    let horizon = crate::config::env_config(&env_args)?.horizon;
    let (train_sets, default_seeds, eval_episodes, horizon_override) = args.preset.budgets(horizon);
    let algorithms: Vec<String> = if args.algos.is_empty() {
        ALGORITHMS.iter().map(|s| s.to_string()).collect()
    } else {
        for a in &args.algos {
            if !ALGORITHMS.contains(&a.as_str()) {
                bail!("--algos: unknown algorithm `{a}` (expected some of: {})", ALGORITHMS.join(", "));
            }
        }
        args.algos.clone()
    };
    // Every flag is checked before anything is written.
    let (shard_i, shard_n) = match &args.shard {
        Some(s) => parse_shard(s)?,
        None => (0, 1),
    };
    let seeds = args.seeds.unwrap_or(default_seeds);
    if seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    let spec = Spec {
        map: map_name.clone(),
        map_path: map_path.display().to_string(),
        n_agents: args.agents,
        preset: args.preset,
        algorithms,
        seeds,
        ablation: args.ablation,
        eval_episodes,
        eval_seed: EVAL_SEED,
        train_sets,
    };
    let dir = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("runs").join(format!("{map_name}-a{}-{}", args.agents, args.preset.name()))
    });
    fs::create_dir_all(dir.join("train"))?;
    fs::create_dir_all(dir.join("eval"))?;
    let spec_path = dir.join("experiment.toml");
    if spec_path.exists() {
        let stored: Spec = toml::from_str(&fs::read_to_string(&spec_path)?)
            .with_context(|| format!("{} is malformed", spec_path.display()))?;
        if stored != spec {
            bail!(
                "{} was made with other options (preset, algorithms, seeds or ablation); use another --out",
                spec_path.display()
            );
        }
    } else {
        write_atomic(&spec_path, toml::to_string(&spec)?.as_bytes())?;
    }
    let env_toml = match horizon_override {
        Some(h) => format!("[env]\nhorizon = {h}\n"),
        None => "[env]\n".to_string(),
    };
    write_atomic(&dir.join("env.toml"), env_toml.as_bytes())?;

    let all = grid_of(&spec)?;
    let mine: Vec<Run> =
        all.iter().enumerate().filter(|(k, _)| k % shard_n == shard_i).map(|(_, r)| r.clone()).collect();
    let pending: Vec<Run> = mine.iter().filter(|r| !eval_path(&dir, r).exists()).cloned().collect();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let cores = std::env::var("SLURM_CPUS_PER_TASK").ok().and_then(|v| v.parse().ok()).unwrap_or(cores);
    let jobs = args.jobs.unwrap_or(cores).clamp(1, pending.len().max(1));
    let threads = (cores / jobs).max(1);
    eprintln!(
        "experiment {}: {} runs in this shard, {} already done, {} to go, {jobs} at a time with {threads} thread(s) each",
        dir.display(),
        mine.len(),
        mine.len() - pending.len(),
        pending.len()
    );
    let started = Instant::now();
    let failures = execute(&dir, &spec, pending, jobs, threads)?;
    eprintln!(
        "experiment {}: this shard took {:.1} min",
        dir.display(),
        started.elapsed().as_secs_f64() / 60.0
    );
    if !failures.is_empty() {
        bail!("{} run(s) failed: {}", failures.len(), failures.join("; "));
    }
    if all.iter().all(|r| eval_path(&dir, r).exists()) {
        report(&ReportArgs { dir })
    } else {
        eprintln!("other shards still have runs to do; `mvpm report {}` once they finish", dir.display());
        Ok(())
    }
}

fn eval_path(dir: &Path, run: &Run) -> PathBuf {
    dir.join("eval").join(format!("{}.json", run.id()))
}

fn train_dir(dir: &Path, run: &Run) -> PathBuf {
    dir.join("train").join(run.id())
}

enum Event {
    Started(String),
    Finished(String, Result<Duration, String>),
}

/// Runs the pending runs on `jobs` workers; returns the failures.
fn execute(dir: &Path, spec: &Spec, pending: Vec<Run>, jobs: usize, threads: usize) -> Result<Vec<String>> {
    let total = pending.len();
    let queue = Arc::new(Mutex::new(VecDeque::from(pending)));
    let (tx, rx) = mpsc::channel();
    let exe = std::env::current_exe().context("cannot find the mvpm executable")?;
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            let (queue, tx, exe) = (Arc::clone(&queue), tx.clone(), exe.clone());
            scope.spawn(move || {
                loop {
                    let next = queue.lock().ok().and_then(|mut q| q.pop_front());
                    let Some(run) = next else { break };
                    let _ = tx.send(Event::Started(run.id()));
                    let start = Instant::now();
                    let outcome = run_one(&exe, dir, spec, &run, threads).map(|()| start.elapsed());
                    let _ = tx.send(Event::Finished(run.id(), outcome.map_err(|e| format!("{e:#}"))));
                }
            });
        }
        drop(tx);
        let mut done = 0;
        let mut failures = Vec::new();
        let mut running: BTreeMap<String, Instant> = BTreeMap::new();
        let mut last_status = Instant::now();
        loop {
            match rx.recv_timeout(Duration::from_secs(1)) {
                Ok(Event::Started(id)) => {
                    eprintln!("[{done}/{total}] {id}: started");
                    running.insert(id, Instant::now());
                }
                Ok(Event::Finished(id, outcome)) => {
                    done += 1;
                    running.remove(&id);
                    match outcome {
                        Ok(took) => {
                            eprintln!("[{done}/{total}] {id}: done in {:.1} min", took.as_secs_f64() / 60.0)
                        }
                        Err(e) => {
                            eprintln!("[{done}/{total}] {id}: FAILED: {e}");
                            failures.push(format!("{id}: {e}"));
                        }
                    }
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if last_status.elapsed() >= Duration::from_secs(30) && !running.is_empty() {
                        last_status = Instant::now();
                        let status: Vec<String> =
                            running.keys().map(|id| format!("{id} {}", progress_of(dir, spec, id))).collect();
                        eprintln!("[{done}/{total}] running: {}", status.join(", "));
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        Ok(failures)
    })
}

/// "env_steps/budget" of a learner run from its metrics.csv.
fn progress_of(dir: &Path, spec: &Spec, id: &str) -> String {
    let metrics = dir.join("train").join(id).join("metrics.csv");
    let last = fs::read_to_string(metrics).ok().and_then(|t| t.lines().last().map(str::to_string));
    let steps = last.and_then(|l| l.split(',').next().and_then(|s| s.parse::<u64>().ok()));
    let budget = spec.train_sets.iter().find_map(|s| s.strip_prefix("train.env_steps=")).unwrap_or("?");
    match steps {
        Some(s) => format!("{s}/{budget} steps"),
        None => "evaluating".into(),
    }
}

fn run_one(exe: &Path, dir: &Path, spec: &Spec, run: &Run, threads: usize) -> Result<()> {
    let env_toml = dir.join("env.toml");
    let common = |cmd: &mut Command| {
        cmd.arg("--map")
            .arg(&spec.map_path)
            .arg("--agents")
            .arg(spec.n_agents.to_string())
            .env("RAYON_NUM_THREADS", threads.to_string());
    };
    if let Some(algo) = run.learner {
        let out = train_dir(dir, run);
        fs::create_dir_all(&out)?;
        let log = fs::OpenOptions::new().create(true).append(true).open(out.join("train.log"))?;
        let mut cmd = Command::new(exe);
        cmd.arg("train").arg("--algo").arg(algo.name());
        common(&mut cmd);
        cmd.arg("--config")
            .arg(&env_toml)
            .arg("--seed")
            .arg(run.seed.to_string())
            .arg("--out")
            .arg(&out)
            .arg("--resume");
        for set in &spec.train_sets {
            cmd.arg("--set").arg(set);
        }
        if run.name == ABLATION {
            cmd.arg("--set").arg("env.reward=coverage");
        }
        let status = cmd.stdout(Stdio::null()).stderr(log).status().context("cannot start mvpm train")?;
        if !status.success() {
            bail!("mvpm train failed (see {})", out.join("train.log").display());
        }
    }
    let mut cmd = Command::new(exe);
    let algo_name: String = run.learner.map_or_else(|| run.name.clone(), |a| a.name().to_string());
    cmd.arg("eval").arg("--algo").arg(algo_name);
    common(&mut cmd);
    cmd.arg("--episodes")
        .arg(spec.eval_episodes.to_string())
        .arg("--seed")
        .arg(spec.eval_seed.to_string())
        .arg("--json");
    match run.learner {
        Some(_) => cmd.arg("--checkpoint").arg(train_dir(dir, run)),
        None => cmd.arg("--config").arg(&env_toml),
    };
    let output = cmd.stderr(Stdio::piped()).output().context("cannot start mvpm eval")?;
    if !output.status.success() {
        bail!("mvpm eval failed: {}", String::from_utf8_lossy(&output.stderr).trim());
    }
    write_atomic(&eval_path(dir, run), &output.stdout)
}

#[derive(Deserialize)]
struct EvalFile {
    decision_us: f64,
    model: Option<ModelCost>,
    per_episode: Vec<EpisodeSummary>,
}

/// One row of the summary.
#[derive(Debug, Serialize)]
struct Row {
    algorithm: String,
    runs: usize,
    episodes: usize,
    total_reward_mean: Option<f64>,
    total_reward_ci95: Option<f64>,
    coverage_rate_mean: Option<f64>,
    coverage_rate_ci95: Option<f64>,
    catch_rate_mean: Option<f64>,
    catch_rate_ci95: Option<f64>,
    catch_step_mean: Option<f64>,
    catch_step_ci95: Option<f64>,
    mean_idleness_mean: Option<f64>,
    mean_idleness_ci95: Option<f64>,
    decision_us: f64,
    agent_params: Option<usize>,
    paper_total_reward: Option<f64>,
    paper_coverage_rate: Option<f64>,
    paper_catch_rate: Option<f64>,
    paper_catch_step: Option<f64>,
}

const PAPER_TABLES: &str = include_str!("../../../data/paper/paper_tables.csv");
const PAPER_ABLATION: &str = include_str!("../../../data/paper/reward_ablation.csv");

/// The paper's (total reward, coverage, catch rate, catch step) for an algorithm.
fn paper_row(map: &str, n_agents: usize, algorithm: &str) -> [Option<f64>; 4] {
    let Some(map_no) = map.strip_prefix("map") else { return [None; 4] };
    let cell = |s: &str| s.trim().parse::<f64>().ok();
    if algorithm == ABLATION {
        for line in PAPER_ABLATION.lines().skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            if f.len() == 6 && f[0] == map_no && f[1] == n_agents.to_string() && f[2] == "coverage" {
                return [None, cell(f[3]), cell(f[4]), cell(f[5])];
            }
        }
        return [None; 4];
    }
    let paper_name = match algorithm {
        "random" => "Random",
        "gbnn" => "GBNN",
        "darp" => "DARP",
        "iql" => "IQL",
        "vdn" => "VDN",
        "qmix" => "QMIX",
        "kan-mix" => "KAN-Mix",
        _ => return [None; 4],
    };
    for line in PAPER_TABLES.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() == 7 && f[0] == map_no && f[1] == n_agents.to_string() && f[2] == paper_name {
            return [cell(f[3]), cell(f[4]), cell(f[5]), cell(f[6])];
        }
    }
    [None; 4]
}

/// Rebuilds summary tables and plots from the finished runs of `dir`.
pub fn report(args: &ReportArgs) -> Result<()> {
    let dir = &args.dir;
    let spec_path = dir.join("experiment.toml");
    let spec: Spec = toml::from_str(
        &fs::read_to_string(&spec_path).with_context(|| format!("cannot read {}", spec_path.display()))?,
    )
    .with_context(|| format!("{} is malformed", spec_path.display()))?;
    let runs = grid_of(&spec)?;
    let mut by_algorithm: BTreeMap<(usize, String), Vec<(Run, EvalFile)>> = BTreeMap::new();
    let mut missing = Vec::new();
    for run in &runs {
        let path = eval_path(dir, run);
        match fs::read_to_string(&path) {
            Ok(text) => {
                let file: EvalFile = serde_json::from_str(&text)
                    .with_context(|| format!("{} is malformed", path.display()))?;
                by_algorithm.entry((run.order, run.name.clone())).or_default().push((run.clone(), file));
            }
            Err(_) => missing.push(run.id()),
        }
    }
    if !missing.is_empty() {
        eprintln!("report: {} run(s) not finished yet, left out: {}", missing.len(), missing.join(", "));
    }
    let mut rows = Vec::new();
    for ((_, name), files) in &by_algorithm {
        let episodes: Vec<&EpisodeSummary> = files.iter().flat_map(|(_, f)| f.per_episode.iter()).collect();
        let est = |f: &dyn Fn(&EpisodeSummary) -> Option<f64>| {
            Estimate::of(&episodes.iter().filter_map(|e| f(e)).collect::<Vec<_>>())
        };
        let (tr, cov, cr, cs, idle) = (
            est(&|e| Some(e.total_reward)),
            est(&|e| Some(e.coverage_rate)),
            est(&|e| e.catch_rate),
            est(&|e| e.catch_step),
            est(&|e| Some(e.mean_idleness)),
        );
        let paper = paper_row(&spec.map, spec.n_agents, name);
        rows.push(Row {
            algorithm: name.clone(),
            runs: files.len(),
            episodes: episodes.len(),
            total_reward_mean: tr.map(|e| e.mean),
            total_reward_ci95: tr.map(|e| e.ci95),
            coverage_rate_mean: cov.map(|e| e.mean),
            coverage_rate_ci95: cov.map(|e| e.ci95),
            catch_rate_mean: cr.map(|e| e.mean),
            catch_rate_ci95: cr.map(|e| e.ci95),
            catch_step_mean: cs.map(|e| e.mean),
            catch_step_ci95: cs.map(|e| e.ci95),
            mean_idleness_mean: idle.map(|e| e.mean),
            mean_idleness_ci95: idle.map(|e| e.ci95),
            decision_us: files.iter().map(|(_, f)| f.decision_us).sum::<f64>() / files.len() as f64,
            agent_params: files.first().and_then(|(_, f)| f.model.as_ref().map(|m| m.agent_params)),
            paper_total_reward: paper[0],
            paper_coverage_rate: paper[1],
            paper_catch_rate: paper[2],
            paper_catch_step: paper[3],
        });
    }
    write_summaries(dir, &spec, &rows)?;
    plot_training(dir, &by_algorithm)?;
    plot_model_cost(dir, &by_algorithm)?;
    plot_episodes(dir, &spec, &by_algorithm)?;
    eprintln!("report: wrote {}/summary.md, summary.csv, summary.json and the plots", dir.display());
    print!("{}", fs::read_to_string(dir.join("summary.md"))?);
    Ok(())
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(String::new, |x| format!("{x:.digits$}"))
}

fn write_summaries(dir: &Path, spec: &Spec, rows: &[Row]) -> Result<()> {
    let mut csv = String::from(
        "algorithm,runs,episodes,total_reward_mean,total_reward_ci95,coverage_rate_mean,coverage_rate_ci95,catch_rate_mean,catch_rate_ci95,catch_step_mean,catch_step_ci95,mean_idleness_mean,mean_idleness_ci95,decision_us,agent_params,paper_total_reward,paper_coverage_rate,paper_catch_rate,paper_catch_step\n",
    );
    for r in rows {
        let o = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            r.algorithm,
            r.runs,
            r.episodes,
            o(r.total_reward_mean),
            o(r.total_reward_ci95),
            o(r.coverage_rate_mean),
            o(r.coverage_rate_ci95),
            o(r.catch_rate_mean),
            o(r.catch_rate_ci95),
            o(r.catch_step_mean),
            o(r.catch_step_ci95),
            o(r.mean_idleness_mean),
            o(r.mean_idleness_ci95),
            r.decision_us,
            r.agent_params.map_or_else(String::new, |p| p.to_string()),
            o(r.paper_total_reward),
            o(r.paper_coverage_rate),
            o(r.paper_catch_rate),
            o(r.paper_catch_step),
        ));
    }
    write_atomic(&dir.join("summary.csv"), csv.as_bytes())?;
    write_atomic(&dir.join("summary.json"), serde_json::to_string_pretty(rows)?.as_bytes())?;
    let pm = |m: Option<f64>, h: Option<f64>, d: usize| match (m, h) {
        (Some(m), Some(h)) => format!("{m:.d$} ± {h:.d$}"),
        _ => "n/a".into(),
    };
    let mut md = format!(
        "# {} with {} agents, preset {}\n\n{} training seed(s) per learner; every algorithm evaluated on the same {} episode(s) per run (evaluation seed {}). Mean ± 95% CI over runs × episodes; paper numbers (Tables 2–5) beside ours.\n\n",
        spec.map,
        spec.n_agents,
        spec.preset.name(),
        spec.seeds,
        spec.eval_episodes,
        spec.eval_seed
    );
    md.push_str("| algorithm | episodes | total reward | coverage rate | catch rate | catch step | mean idleness | paper reward | paper coverage | paper catch rate | paper catch step |\n");
    md.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for r in rows {
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.algorithm,
            r.episodes,
            pm(r.total_reward_mean, r.total_reward_ci95, 1),
            pm(r.coverage_rate_mean, r.coverage_rate_ci95, 3),
            pm(r.catch_rate_mean, r.catch_rate_ci95, 3),
            pm(r.catch_step_mean, r.catch_step_ci95, 1),
            pm(r.mean_idleness_mean, r.mean_idleness_ci95, 1),
            fmt_opt(r.paper_total_reward, 1),
            fmt_opt(r.paper_coverage_rate, 3),
            fmt_opt(r.paper_catch_rate, 3),
            fmt_opt(r.paper_catch_step, 0),
        ));
    }
    md.push_str("\nThe paper reports no total reward for GBNN and DARP; `greedy` is beyond the paper. `kan-mix-coverage` (with `--ablation`) is KAN-Mix trained and scored with the coverage reward, beside Table 5's coverage row.\n");
    write_atomic(&dir.join("summary.md"), md.as_bytes())
}

/// Training curves (Fig. 11): per learner, episode return and greedy
/// evaluation return against environment steps, averaged over seeds.
fn plot_training(dir: &Path, by_algorithm: &BTreeMap<(usize, String), Vec<(Run, EvalFile)>>) -> Result<()> {
    let mut train_series = Vec::new();
    let mut eval_series = Vec::new();
    let mut coverage_series = Vec::new();
    for ((_, name), files) in by_algorithm {
        let mut returns: BTreeMap<u64, (f64, f64, usize)> = BTreeMap::new();
        let mut evals: BTreeMap<u64, (f64, usize)> = BTreeMap::new();
        for (run, _) in files.iter().filter(|(r, _)| r.learner.is_some()) {
            let path = train_dir(dir, run).join("metrics.csv");
            let Ok(text) = fs::read_to_string(&path) else { continue };
            for line in text.lines().skip(1) {
                let f: Vec<&str> = line.split(',').collect();
                if f.len() < 13 {
                    continue;
                }
                let (Ok(steps), Ok(ret), Ok(cov)) =
                    (f[0].parse::<u64>(), f[2].parse::<f64>(), f[3].parse::<f64>())
                else {
                    continue;
                };
                let e = returns.entry(steps).or_default();
                e.0 += ret;
                e.1 += cov;
                e.2 += 1;
                if let Ok(er) = f[10].parse::<f64>() {
                    let e = evals.entry(steps).or_default();
                    e.0 += er;
                    e.1 += 1;
                }
            }
        }
        if returns.is_empty() {
            continue;
        }
        train_series
            .push((name.clone(), returns.iter().map(|(&s, &(r, _, n))| (s as f64, r / n as f64)).collect()));
        coverage_series
            .push((name.clone(), returns.iter().map(|(&s, &(_, c, n))| (s as f64, c / n as f64)).collect()));
        eval_series
            .push((name.clone(), evals.iter().map(|(&s, &(r, n))| (s as f64, r / n as f64)).collect()));
    }
    if train_series.is_empty() {
        return Ok(());
    }
    plots::curves(
        &dir.join("training_return.png"),
        &train_series,
        "Training episode return (ε-greedy)",
        "environment steps",
        "return",
    )?;
    plots::curves(
        &dir.join("training_coverage.png"),
        &coverage_series,
        "Training episode coverage",
        "environment steps",
        "coverage rate",
    )?;
    plots::curves(
        &dir.join("eval_return.png"),
        &eval_series,
        "Greedy evaluation return during training",
        "environment steps",
        "return",
    )?;
    Ok(())
}

/// Model cost (Fig. 13): parameters, memory and decision time of QMIX and KAN-Mix.
fn plot_model_cost(dir: &Path, by_algorithm: &BTreeMap<(usize, String), Vec<(Run, EvalFile)>>) -> Result<()> {
    let mut models = Vec::new();
    let (mut params, mut memory, mut decision, mut mixer) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for ((_, name), files) in by_algorithm {
        if name != "qmix" && name != "kan-mix" {
            continue;
        }
        let Some(model) = files.first().and_then(|(_, f)| f.model.as_ref()) else { continue };
        models.push(name.clone());
        params.push(model.agent_params as f64);
        memory.push(model.agent_bytes as f64 / 1024.0);
        mixer.push(model.mixer_params as f64);
        decision.push(files.iter().map(|(_, f)| f.decision_us).sum::<f64>() / files.len() as f64);
    }
    if models.is_empty() {
        return Ok(());
    }
    plots::bars(
        &dir.join("model_cost.png"),
        &models,
        &[
            ("agent parameters".into(), params),
            ("agent memory (KiB)".into(), memory),
            ("decision time per step (µs)".into(), decision),
            ("mixer parameters".into(), mixer),
        ],
        "Model cost: QMIX vs KAN-Mix",
    )
}

/// Trajectories (Fig. 10) and final entropy maps (Fig. 12) of the first
/// evaluation episode, per algorithm (learners: their seed-0 run).
fn plot_episodes(
    dir: &Path,
    spec: &Spec,
    by_algorithm: &BTreeMap<(usize, String), Vec<(Run, EvalFile)>>,
) -> Result<()> {
    let seed = crate::eval::episode_seeds(spec.eval_seed, 1)[0];
    for ((_, name), files) in by_algorithm {
        let Some((run, _)) = files.first() else { continue };
        let env_args = EnvArgs {
            map: PathBuf::from(&spec.map_path),
            agents: spec.n_agents,
            config: Some(dir.join("env.toml")),
            reward: None,
            intruders: None,
        };
        let (arg, checkpoint) = match run.learner {
            Some(algo) => (policy_arg(algo.name())?, Some(train_dir(dir, run))),
            None => (policy_arg(&run.name)?, None),
        };
        let built = crate::policies::build(&env_args, arg, checkpoint.as_deref())?;
        let (mut env, mut policy) = (built.env, built.policy);
        let record = crate::render::record_episode(&mut env, policy.as_mut(), seed)?;
        crate::render::write_pictures(dir, name, &env, &record)?;
    }
    Ok(())
}

fn policy_arg(name: &str) -> Result<PolicyArg> {
    PolicyArg::from_str(name, false).map_err(|e| anyhow::anyhow!("algorithm `{name}`: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_grid() {
        assert_eq!(parse_shard("1/3").unwrap(), (1, 3));
        assert!(parse_shard("3/3").is_err());
        assert!(parse_shard("x").is_err());
    }

    #[test]
    fn paper_numbers_are_found() {
        assert_eq!(paper_row("map2", 6, "kan-mix"), [Some(1245.4), Some(0.876), Some(1.0), Some(48.0)]);
        assert_eq!(paper_row("map2", 6, "darp")[0], None);
        assert_eq!(paper_row("map1", 3, ABLATION), [None, Some(0.616), Some(0.991), Some(131.0)]);
        assert_eq!(paper_row("custom", 6, "qmix"), [None; 4]);
        assert_eq!(paper_row("map2", 6, "greedy"), [None; 4]);
    }
}
