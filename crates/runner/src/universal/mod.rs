//! `mvpm universal` (`cargo xtask universal`): issue 41's benchmark of one
//! team for any map and any team size. It trains the universal learners
//! (KAN-Mix, QMIX, IQL; `--seeds` each, under each profile) on a pool of
//! generated maps with a team size drawn per batch, and evaluates every
//! one zero-shot beside the planners on the same episodes:
//!
//! - the nine paper cells (map1–3 × 3, 6, 9 agents) under every profile,
//!   which no training ever plays (the pool is generated, odd seeds);
//! - 30 held-out generated maps (every family, 24–128 a side, non-square
//!   among them, even seeds) with 2, 4, 8, 12 and 16 agents (16 is a team
//!   size training never draws), under `spec`.
//!
//! A directory holds it all: `universal.toml` (the options, refused when a
//! rerun gives others), `maps/`, `<profile>/train/<algo>-s<seed>/` (run
//! directories), `<profile>/eval/<cell>/<algo>[-s<seed>].json`, and, once
//! every evaluation is there, `summary.csv` and `GENERALISATION.md`
//! (`report.rs`). Everything resumes: a finished training or evaluation is
//! never redone, and `--shard K/M` takes every M-th task for a cluster
//! (trainings first; a shard's learner evaluations wait for trainings
//! another shard runs, and a rerun picks them up). A signal to the benchmark
//! reaches its running children at once, as an experiment's does.

mod ablation;
mod decisions;
mod report;
mod tasks;

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::mapgen::{MapFamily, MapSpec};
use learner::LearnerAlgorithm;
use serde::{Deserialize, Serialize};
use strum::VariantArray;

use crate::args::named;
use crate::experiment::{Preset, Profile, RecipeKey};
use crate::files::write_atomic;
use crate::signals;
use tasks::{Task, execute, parse_shard, select};

pub use report::write_report;

#[derive(Debug, Args)]
pub struct UniversalArgs {
    /// The benchmark's directory (created; a rerun resumes it).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Budgets and episode counts: smoke (a minute), quick, standard (the
    /// `standard` grid's training budget per run, 100 episodes per paper cell).
    #[arg(long, value_parser = named::<Preset>(), default_value = "standard")]
    pub preset: Preset,
    /// Training seeds per learner and profile.
    #[arg(long, value_name = "S", default_value_t = 3)]
    pub seeds: u64,
    /// Profiles (comma-separated); held-out maps are played under `spec`.
    #[arg(long, value_delimiter = ',', value_parser = named::<Profile>(), default_value = "spec,paper-fit")]
    pub profiles: Vec<Profile>,
    /// Episodes per paper cell and run (default: the preset's, 100 at `standard`).
    #[arg(long, value_name = "E")]
    pub paper_episodes: Option<u32>,
    /// Episodes per held-out cell and run (default: the preset's, 30 at `standard`, the committed benchmark's).
    #[arg(long, value_name = "E")]
    pub held_out_episodes: Option<u32>,
    /// Run only every M-th task from the K-th (1-based), e.g. `2/4`.
    #[arg(long, value_name = "K/M")]
    pub shard: Option<String>,
    /// Tasks at a time (default: one training per two cores, one evaluation per core).
    #[arg(long, value_name = "J")]
    pub jobs: Option<usize>,
    /// Write the report of what is there and run nothing.
    #[arg(long)]
    pub report_only: bool,
    /// Also write the report to this Markdown file (its figures beside it
    /// under `results/universal/`).
    #[arg(long, value_name = "FILE")]
    pub doc: Option<PathBuf>,
    /// Where the specialists' cells are (the committed `standard` grid).
    #[arg(long, value_name = "DIR", default_value = "docs/results/standard")]
    pub specialists: PathBuf,
    /// The trainings' maps as `mvpm train --maps` takes them (`FAMILY:WxH*K`,
    /// files, directories, globs; comma-separated), in place of the
    /// benchmark's pool: another benchmark, in another --out. No map of it
    /// may be a held-out or a paper map.
    #[arg(long, value_name = "LIST")]
    pub pool: Option<String>,
}

/// The learners the benchmark trains.
pub const LEARNERS: [LearnerAlgorithm; 3] =
    [LearnerAlgorithm::KanMix, LearnerAlgorithm::Qmix, LearnerAlgorithm::Iql];

/// The planners beside them (no training).
pub const PLANNERS: [&str; 4] = ["random", "greedy", "gbnn", "darp"];

/// The team sizes training draws from (2..12 over 2..8: +2 % R / greedy on
/// the ablation's probe, `docs/GENERALISATION.md`), and the team of its
/// evaluations.
const TRAIN_TEAMS: &str = "2..12";
const TRAIN_EVAL_AGENTS: usize = 6;

/// Team sizes on the held-out maps: the targets' 2 to 12, and 16, which
/// training never draws.
pub const HELD_OUT_TEAMS: [usize; 5] = [2, 4, 8, 12, 16];

/// What the universal trainings change of the preset's recipe: a discount
/// of 0.5 for the `standard` recipe's 0.8. On the ablation's 36 probe cells
/// (400K steps, 2 seeds, `docs/GENERALISATION.md`) it lost to greedy on 2
/// cells where 0.8 lost on 12, and beat GBNN and DARP on 28 where 0.8 did
/// on 22 (0.9 did worse than 0.8; 0.7 and 0.6 fell between; 0.4, measured
/// after, gave 0.5's reward).
const UNIVERSAL_RECIPE: &[&str] = &["train.gamma=0.5"];

/// The options' file in a benchmark's directory.
const SPEC_FILE: &str = "universal.toml";

/// The seed evaluations draw their episodes from (the grid's).
const EVAL_SEED: u64 = 20_250_101;

/// The options a benchmark directory was made with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    pub preset: String,
    pub seeds: u64,
    pub profiles: Vec<String>,
    /// `--maps` of every training (generated, odd seeds).
    pub pool: String,
    pub team_sizes: String,
    pub paper_episodes: u32,
    pub held_out_episodes: u32,
    pub eval_seed: u64,
    /// The held-out maps: `family WxH seed`.
    pub held_out: Vec<String>,
    pub held_out_teams: Vec<usize>,
    /// Keys every training sets after the preset's recipe, each replacing
    /// the recipe's key of that name ([`UNIVERSAL_RECIPE`]). Absent in a
    /// directory made before it: those trained on the preset's recipe alone.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub recipe: Vec<RecipeKey>,
}

/// One held-out map.
#[derive(Debug, Clone)]
pub struct HeldOut {
    pub spec: MapSpec,
}

impl HeldOut {
    /// `rooms-40x28-s2004`: the map's file stem and cell prefix.
    pub fn name(&self) -> String {
        let s = &self.spec;
        format!("{}-{}x{}-s{}", family_name(s.family), s.width, s.height, s.seed)
    }
}

/// A held-out map's name read back ([`HeldOut::name`]): its family and its
/// `WxH`, the groups the report and the ablation count by.
fn family_and_size(name: &str) -> (&str, &str) {
    let mut parts = name.split('-');
    (parts.next().unwrap_or_default(), parts.next().unwrap_or_default())
}

fn family_name(family: MapFamily) -> &'static str {
    family.into()
}

/// The held-out set: five sizes per family (24 to 128 a side, non-square
/// among them), seeds even and apart from every training map's.
fn held_out_maps(preset: Preset) -> Vec<HeldOut> {
    let sizes: &[(usize, usize)] = match preset {
        Preset::Smoke => &[(16, 12)],
        _ => &[(24, 24), (40, 28), (64, 48), (96, 64), (128, 128)],
    };
    let families: &[MapFamily] = match preset {
        Preset::Smoke => &[MapFamily::Rooms, MapFamily::Open],
        _ => MapFamily::VARIANTS,
    };
    let mut maps = Vec::new();
    for (f, &family) in families.iter().enumerate() {
        for (k, &(width, height)) in sizes.iter().enumerate() {
            let seed = 2 * (1000 + (f * sizes.len() + k) as u64);
            maps.push(HeldOut {
                spec: MapSpec { family, width, height, seed, density: None, corridor: None },
            });
        }
    }
    maps
}

/// The training pool: the six families, mostly 48 × 48 with non-square and
/// smaller ones among them, and 16 small maps (24-33 a side, at sizes no
/// held-out map has; the ablation's winner together with team sizes
/// 2..12), and 8 more warehouses (26-72 a side, none a held-out size: the
/// family where GBNN beat the team, the ablation's `gamma-0.5-warehouses`);
/// `FAMILY:WxH*K` items give odd seeds.
fn pool(preset: Preset) -> &'static str {
    match preset {
        Preset::Smoke => "rooms:16x16,open:12x16",
        _ => {
            "rooms:48x48*4,rooms:40x32*2,caves:48x48*4,caves:56x40*2,maze:49x49*2,maze:41x33*2,random:48x48*4,warehouse:48x48*2,warehouse:64x40*2,open:48x48*4,rooms:28x28*2,rooms:32x24,caves:28x28*2,caves:32x24,maze:29x29*2,maze:33x25,random:28x28*2,random:32x24,warehouse:32x24,warehouse:28x28,open:28x28,open:32x24,warehouse:36x36,warehouse:44x32,warehouse:56x56,warehouse:30x42,warehouse:52x36,warehouse:72x48,warehouse:26x30,warehouse:40x60"
        }
    }
}

impl Spec {
    fn of(args: &UniversalArgs) -> Spec {
        let preset = args.preset;
        let (paper_episodes, held_out_episodes) = match preset {
            Preset::Smoke => (1, 1),
            Preset::Quick => (20, 10),
            _ => (100, 30),
        };
        Spec {
            preset: preset.name().into(),
            seeds: args.seeds,
            profiles: args.profiles.iter().map(|p| p.name().to_string()).collect(),
            pool: args.pool.clone().unwrap_or_else(|| pool(preset).into()),
            team_sizes: if preset == Preset::Smoke { "2..3".into() } else { TRAIN_TEAMS.into() },
            paper_episodes: args.paper_episodes.unwrap_or(paper_episodes).max(1),
            held_out_episodes: args.held_out_episodes.unwrap_or(held_out_episodes).max(1),
            eval_seed: EVAL_SEED,
            held_out: held_out_maps(preset)
                .iter()
                .map(|m| {
                    format!(
                        "{} {}x{} {}",
                        family_name(m.spec.family),
                        m.spec.width,
                        m.spec.height,
                        m.spec.seed
                    )
                })
                .collect(),
            held_out_teams: if preset == Preset::Smoke { vec![2] } else { HELD_OUT_TEAMS.to_vec() },
            recipe: UNIVERSAL_RECIPE
                .iter()
                .map(|s| RecipeKey::try_from(s.to_string()).expect("a recipe key"))
                .collect(),
        }
    }

    /// The recipe keys the trainings set beyond the preset's, as the
    /// report's training sentence names them (nothing for a benchmark made
    /// before them).
    fn recipe_text(&self) -> String {
        if self.recipe.is_empty() {
            return String::new();
        }
        let keys: Vec<String> = self.recipe.iter().map(|k| format!("`{k}`")).collect();
        format!("the `{}` recipe with {} in place of its own, ", self.preset, keys.join(", "))
    }

    fn preset(&self) -> Result<Preset> {
        self.preset.parse().map_err(|_| anyhow::anyhow!("universal.toml: unknown preset {}", self.preset))
    }

    fn profiles(&self) -> Result<Vec<Profile>> {
        self.profiles
            .iter()
            .map(|p| p.parse().map_err(|_| anyhow::anyhow!("universal.toml: unknown profile {p}")))
            .collect()
    }
}

/// One cell of the benchmark: a map and a team size under a profile.
#[derive(Debug, Clone)]
pub struct Cell {
    pub profile: Profile,
    /// `paper` or `held-out`.
    pub set: &'static str,
    /// The map's file stem (`map2`, `rooms-40x28-s2004`).
    pub map: String,
    pub map_path: PathBuf,
    pub n_agents: usize,
}

impl Cell {
    pub fn id(&self) -> String {
        format!("{}-a{}", self.map, self.n_agents)
    }

    fn eval_dir(&self, dir: &Path) -> PathBuf {
        dir.join(self.profile.name()).join(crate::layout::EVAL_DIR).join(self.id())
    }
}

/// The cells of a benchmark: paper cells under every profile, held-out
/// ones under `spec`.
pub fn cells(dir: &Path, spec: &Spec) -> Result<Vec<Cell>> {
    let mut cells = Vec::new();
    for profile in spec.profiles()? {
        for map in ["map1", "map2", "map3"] {
            for n_agents in [3, 6, 9] {
                let map_path = PathBuf::from(format!("maps/{map}.txt"));
                cells.push(Cell { profile, set: "paper", map: map.into(), map_path, n_agents });
            }
        }
        if profile == Profile::Spec {
            for map in held_out_maps(spec.preset()?) {
                for &n_agents in &spec.held_out_teams {
                    let map_path = dir.join("maps").join(format!("{}.txt", map.name()));
                    cells.push(Cell { profile, set: "held-out", map: map.name(), map_path, n_agents });
                }
            }
        }
    }
    Ok(cells)
}

/// The run directory of a learner's training.
pub fn train_dir(dir: &Path, profile: Profile, algo: LearnerAlgorithm, seed: u64) -> PathBuf {
    dir.join(profile.name()).join(crate::layout::TRAIN_DIR).join(format!("{}-s{seed}", algo.name()))
}

/// Where an evaluation's JSON goes: `<algo>.json` for a planner,
/// `<algo>-s<seed>.json` for a learner's run.
pub fn eval_path(dir: &Path, cell: &Cell, algo: &str, seed: Option<u64>) -> PathBuf {
    let name = match seed {
        Some(seed) => format!("{algo}-s{seed}.json"),
        None => format!("{algo}.json"),
    };
    cell.eval_dir(dir).join(name)
}

pub fn run(args: &UniversalArgs) -> Result<()> {
    signals::install()?;
    let dir = &args.out;
    if args.report_only {
        // The options the directory was made with, whatever the flags say.
        let path = dir.join(SPEC_FILE);
        let text = crate::files::read_text(&path, 1 << 20, "")
            .with_context(|| format!("{} holds no benchmark (no {SPEC_FILE})", dir.display()))?;
        let spec: Spec = toml::from_str(&text).with_context(|| format!("{} is malformed", path.display()))?;
        return write_report(dir, &spec, &args.specialists, args.doc.as_deref());
    }
    crate::files::create_dir(dir)?;
    let spec = prepare(dir, &Spec::of(args))?;
    let shard = parse_shard(args.shard.as_deref())?;
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let (train_jobs, eval_jobs) = match args.jobs {
        Some(j) => (j.max(1), j.max(1)),
        None => ((cores / 2).max(1), cores),
    };
    let trainings = select(training_tasks(dir, &spec, (cores / train_jobs).max(1))?, shard);
    execute("training", trainings, train_jobs)?;
    let (evaluations, waiting) = evaluation_tasks(dir, &spec)?;
    execute("evaluation", select(evaluations, shard), eval_jobs)?;
    if waiting > 0 {
        crate::note!(
            "universal: {waiting} learner evaluations wait for trainings not finished yet; run again once they are"
        );
        return Ok(());
    }
    // Last, alone on the machine: the evaluations' decision times share it
    // with other jobs, so the target's ratio is timed apart.
    execute("decision timing", select(decision_tasks(dir, &spec)?, shard), 1)?;
    write_report(dir, &spec, &args.specialists, args.doc.as_deref())
}

/// The team decision on map2 × 6 of every universal learner (seed 0, the
/// `spec` profile's, or the first profile's) beside a fresh per-map learner
/// of each algorithm, both modes, in one process: unless timed already.
fn decision_tasks(dir: &Path, spec: &Spec) -> Result<Vec<Task>> {
    let json = dir.join(decisions::DECISION);
    let profiles = spec.profiles()?;
    let Some(&profile) = profiles.iter().find(|&&p| p == Profile::Spec).or(profiles.first()) else {
        return Ok(Vec::new());
    };
    if json.exists() {
        return Ok(Vec::new());
    }
    let checkpoints: Vec<String> =
        LEARNERS.iter().map(|&algo| path_arg(&train_dir(dir, profile, algo, 0))).collect();
    let per_map: Vec<&str> = LEARNERS.iter().map(|algo| algo.name()).collect();
    let args = vec![
        "bench".into(),
        "decision".into(),
        "--map".into(),
        "maps/map2.txt".into(),
        "--agents".into(),
        "6".into(),
        // No --config: the per-map learners observe the paper's layout,
        // each checkpoint its run's.
        "--per-map".into(),
        per_map.join(","),
        "--checkpoints".into(),
        checkpoints.join(","),
        "--json".into(),
    ];
    Ok(vec![Task { id: "decision".into(), args, json: Some(json), log: None, threads: 1 }])
}

/// Refuses a pool holding a map the benchmark evaluates on: a held-out map
/// (a warehouse or open map of a held-out size is one whatever its seed:
/// those families draw nothing) or, through the pool's loader, a paper map.
fn check_pool(spec: &Spec, held_out: &[(HeldOut, String)]) -> Result<()> {
    let pool = crate::train::pool::load(&spec.pool).context("the benchmark's pool")?;
    for (map, text) in held_out {
        if let Some(p) = pool.iter().find(|p| p.text == text.as_bytes()) {
            bail!(
                "--pool: {} is the held-out map {}; the benchmark's trainings never play a map it evaluates on",
                p.label,
                map.name()
            );
        }
    }
    Ok(())
}

/// The held-out maps of `preset` with their texts, generated once for both
/// the pool's check and the files.
fn held_out_texts(preset: Preset) -> Result<Vec<(HeldOut, String)>> {
    held_out_maps(preset)
        .into_iter()
        .map(|map| {
            let text = map.spec.generate().with_context(|| format!("generating {}", map.name()))?.to_text();
            Ok((map, text))
        })
        .collect()
}

/// Creates the directory's maps and environment files, or checks that the
/// directory was made with the same options; returns them.
fn prepare(dir: &Path, spec: &Spec) -> Result<Spec> {
    let path = dir.join(SPEC_FILE);
    let text = toml::to_string(spec)?;
    if let Ok(existing) = fs::read_to_string(&path) {
        let stored: Spec =
            toml::from_str(&existing).with_context(|| format!("{} is malformed", path.display()))?;
        // More seeds extend a benchmark (fewer report its first ones); any other option makes another.
        let stored = Spec { seeds: spec.seeds, ..stored };
        if stored != *spec {
            let (a, b) = (toml::Table::try_from(&stored)?, toml::Table::try_from(spec)?);
            let (key, was, now) = crate::config::first_difference(&a, &b).unwrap_or_default();
            bail!(
                "{} was made with {key} = {was}, these options give {now}; use another --out",
                dir.display()
            );
        }
    }
    let preset = spec.preset()?;
    let held_out = held_out_texts(preset)?;
    check_pool(spec, &held_out)?;
    write_if_changed(&path, &text)?;
    let maps = dir.join("maps");
    crate::files::create_dir(&maps)?;
    // Evaluations during training play a generated map of their own (an even seed).
    let training_eval =
        MapSpec { family: MapFamily::Rooms, width: 48, height: 48, seed: 2, density: None, corridor: None };
    let training_eval = if preset == Preset::Smoke {
        MapSpec { width: 16, height: 16, ..training_eval }
    } else {
        training_eval
    };
    write_map(&maps.join("training-eval.txt"), &training_eval)?;
    for (map, text) in &held_out {
        write_if_changed(&maps.join(format!("{}.txt", map.name())), text)?;
    }
    let horizon = preset.plan(1000).horizon;
    for profile in spec.profiles()? {
        let env_dir = dir.join(profile.name()).join("env");
        crate::files::create_dir(&env_dir)?;
        let training_map = maps.join("training-eval.txt");
        write_env(&env_dir.join("training.toml"), profile, &training_map, horizon)?;
        for cell in cells(dir, spec)?.iter().filter(|c| c.profile == profile) {
            write_env(&env_dir.join(format!("{}.toml", cell.map)), profile, &cell.map_path, horizon)?;
        }
    }
    Ok(spec.clone())
}

/// Writes `text` unless the file holds it already: a rerun (or a second
/// shard) leaves the benchmark's files and their times alone.
fn write_if_changed(path: &Path, text: &str) -> Result<()> {
    if fs::read_to_string(path).ok().as_deref() != Some(text) {
        write_atomic(path, text.as_bytes())?;
    }
    Ok(())
}

fn write_map(path: &Path, spec: &MapSpec) -> Result<()> {
    let text = spec.generate().with_context(|| format!("generating {}", path.display()))?.to_text();
    write_if_changed(path, &text)
}

/// The `[env]` every evaluation on `map` (and the planners beside it)
/// plays: the map's own horizon, the profile's keys, the universal layout.
fn write_env(path: &Path, profile: Profile, map: &Path, horizon: Option<u32>) -> Result<()> {
    let mut env = crate::config::map_defaults(map)?;
    crate::config::merge(&mut env, profile.env_overrides(map)?);
    if let Some(h) = horizon {
        env.insert("horizon".into(), toml::Value::Integer(i64::from(h)));
    }
    let observation =
        toml::Table::from_iter([("layout".to_string(), toml::Value::String("universal".into()))]);
    env.insert("observation".into(), toml::Value::Table(observation));
    let text = toml::to_string(&toml::Table::from_iter([("env".to_string(), toml::Value::Table(env))]))?;
    write_if_changed(path, &text)
}

fn training_tasks(dir: &Path, spec: &Spec, threads: usize) -> Result<Vec<Task>> {
    let preset = spec.preset()?;
    let mut budget = preset.plan(1000).budget;
    budget.recipe.extend(spec.recipe.iter().cloned());
    let mut tasks = Vec::new();
    for profile in spec.profiles()? {
        for algo in LEARNERS {
            for seed in 0..spec.seeds {
                let out = train_dir(dir, profile, algo, seed);
                if out.join(crate::layout::DONE_FILE).exists() {
                    continue;
                }
                let mut args: Vec<String> = vec![
                    "train".into(),
                    "--algo".into(),
                    algo.name().into(),
                    "--map".into(),
                    path_arg(&dir.join("maps").join("training-eval.txt")),
                    "--agents".into(),
                    TRAIN_EVAL_AGENTS.to_string(),
                    "--config".into(),
                    path_arg(&dir.join(profile.name()).join("env").join("training.toml")),
                    "--maps".into(),
                    spec.pool.clone(),
                    "--team-sizes".into(),
                    spec.team_sizes.clone(),
                    "--seed".into(),
                    seed.to_string(),
                    "--out".into(),
                    path_arg(&out),
                    "--resume".into(),
                    "--drop-final-replay".into(),
                ];
                let mut sets = budget.train_sets(algo);
                if algo != LearnerAlgorithm::Iql {
                    sets.push("mixer.form=agents".into());
                }
                for set in sets {
                    args.extend(["--set".into(), set]);
                }
                let id = format!("{}/{}-s{seed}", profile.name(), algo.name());
                let log = Some(
                    dir.join(profile.name())
                        .join(crate::layout::TRAIN_DIR)
                        .join(format!("{}-s{seed}.log", algo.name())),
                );
                tasks.push(Task { id, args, json: None, log, threads });
            }
        }
    }
    Ok(tasks)
}

/// The evaluations still to run, and how many learner evaluations wait for
/// a training that is not done.
fn evaluation_tasks(dir: &Path, spec: &Spec) -> Result<(Vec<Task>, usize)> {
    let (mut tasks, mut waiting) = (Vec::new(), 0);
    for cell in cells(dir, spec)? {
        let episodes = if cell.set == "paper" { spec.paper_episodes } else { spec.held_out_episodes };
        let env = dir.join(cell.profile.name()).join("env").join(format!("{}.toml", cell.map));
        let mut runs: Vec<(String, Option<u64>, Option<PathBuf>)> =
            PLANNERS.iter().map(|p| (p.to_string(), None, None)).collect();
        for algo in LEARNERS {
            for seed in 0..spec.seeds {
                let run = train_dir(dir, cell.profile, algo, seed);
                runs.push((algo.name().into(), Some(seed), Some(run)));
            }
        }
        for (algo, seed, run) in runs {
            let json = eval_path(dir, &cell, &algo, seed);
            if json.exists() {
                continue;
            }
            if let Some(run) = &run
                && !run.join(crate::layout::DONE_FILE).exists()
            {
                waiting += 1;
                continue;
            }
            let mut args: Vec<String> = vec![
                "eval".into(),
                "--algo".into(),
                algo.clone(),
                "--map".into(),
                path_arg(&cell.map_path),
                "--agents".into(),
                cell.n_agents.to_string(),
                "--config".into(),
                path_arg(&env),
                "--episodes".into(),
                episodes.to_string(),
                "--seed".into(),
                spec.eval_seed.to_string(),
                "--json".into(),
            ];
            if let Some(run) = run {
                args.extend(["--checkpoint".into(), path_arg(&run)]);
            }
            let id = format!(
                "{}/{}/{}",
                cell.profile.name(),
                cell.id(),
                json.file_stem().and_then(|s| s.to_str()).unwrap_or("")
            );
            tasks.push(Task { id, args, json: Some(json), log: None, threads: 1 });
        }
    }
    Ok((tasks, waiting))
}

/// Refuses an evaluation that did not play the cell's episodes (another
/// count or seed: a JSON left from another benchmark, or copied in), since
/// every algorithm of a cell is compared on the same episodes.
fn check_episodes(spec: &Spec, cell: &Cell, record: &crate::layout::EvalRecord, path: &Path) -> Result<()> {
    let want = if cell.set == "paper" { spec.paper_episodes } else { spec.held_out_episodes };
    if record.episodes != want || record.per_episode.len() != want as usize || record.seed != spec.eval_seed {
        bail!(
            "{}: {} episodes from seed {}, where this benchmark's {} cells play {want} from seed {}; remove it and rerun to evaluate it again",
            path.display(),
            record.per_episode.len(),
            record.seed,
            cell.set,
            spec.eval_seed
        );
    }
    Ok(())
}

fn path_arg(path: &Path) -> String {
    path.display().to_string()
}

/// "W", "L" or "=" of `a` against `b`: higher or lower with the intervals apart.
fn outcome(a: &crate::layout::Estimate, b: &crate::layout::Estimate) -> &'static str {
    match (a.apart(b), a.mean > b.mean) {
        (true, true) => "W",
        (true, false) => "L",
        _ => "=",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_tasks_and_refuse_nonsense() {
        assert_eq!(parse_shard(Some("2/4")).unwrap(), Some((1, 4)));
        for bad in ["0/4", "5/4", "a/b", "3"] {
            assert!(parse_shard(Some(bad)).is_err(), "{bad}");
        }
        let tasks = || {
            (0..40)
                .map(|i| Task { id: format!("t{i}"), args: Vec::new(), json: None, log: None, threads: 1 })
                .collect::<Vec<_>>()
        };
        let mut seen: Vec<String> =
            (0..3).flat_map(|k| select(tasks(), Some((k, 3)))).map(|t| t.id).collect();
        seen.sort();
        let mut all: Vec<String> = tasks().into_iter().map(|t| t.id).collect();
        all.sort();
        assert_eq!(seen, all, "every task in exactly one shard");
    }

    #[test]
    fn a_pool_is_handed_to_the_trainings_and_refused_when_it_holds_an_evaluation_map() {
        let spec = |pool: &str| Spec::of(&UniversalArgs { pool: Some(pool.into()), ..args() });
        let held_out = held_out_texts(Preset::Standard).unwrap();
        let custom = spec("rooms:30x30*2,warehouse:36x36");
        check_pool(&custom, &held_out).unwrap();
        for task in training_tasks(Path::new("/nonexistent"), &custom, 1).unwrap() {
            let at = task.args.iter().position(|a| a == "--maps").expect("--maps");
            assert_eq!(task.args[at + 1], "rooms:30x30*2,warehouse:36x36", "{}", task.id);
        }
        // A warehouse draws nothing from its seed: its size is the held-out map.
        let error = |pool: &str| format!("{:#}", check_pool(&spec(pool), &held_out).unwrap_err());
        let held_out = error("rooms:30x30,warehouse:40x28");
        assert!(held_out.contains("warehouse-40x28-s2042"), "{held_out}");
        let paper = error(concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/map3.txt"));
        assert!(paper.contains("paper's map3"), "{paper}");
        // Refused before the directory is made a benchmark of that pool.
        let dir = tempfile::tempdir().unwrap();
        assert!(prepare(dir.path(), &spec("warehouse:40x28")).is_err());
        assert!(!dir.path().join(SPEC_FILE).exists(), "nothing written for a refused pool");
    }

    fn args() -> UniversalArgs {
        UniversalArgs {
            out: PathBuf::from("unused"),
            preset: Preset::Standard,
            seeds: 1,
            profiles: vec![Profile::Spec],
            paper_episodes: None,
            held_out_episodes: None,
            shard: None,
            jobs: None,
            report_only: false,
            doc: None,
            specialists: PathBuf::from("unused"),
            pool: None,
        }
    }

    #[test]
    fn trainings_set_the_universal_recipe_in_place_of_the_presets_key() {
        let args = args();
        let gammas = |spec: &Spec| -> Vec<Vec<String>> {
            let tasks = training_tasks(Path::new("/nonexistent"), spec, 1).unwrap();
            assert_eq!(tasks.len(), LEARNERS.len());
            tasks
                .iter()
                .map(|t| t.args.iter().filter(|a| a.starts_with("train.gamma=")).cloned().collect())
                .collect()
        };
        let spec = Spec::of(&args);
        for sets in gammas(&spec) {
            assert_eq!(sets, ["train.gamma=0.5"], "once, and not the preset's 0.8 beside it");
        }
        // A directory made before the recipe reads back with none: its
        // trainings are the preset's, as they were.
        let mut text = toml::to_string(&spec).unwrap();
        text = text.lines().filter(|l| !l.starts_with("recipe")).collect::<Vec<_>>().join("\n");
        let old: Spec = toml::from_str(&text).unwrap();
        assert!(old.recipe.is_empty());
        for sets in gammas(&old) {
            assert_eq!(sets, ["train.gamma=0.8"]);
        }
        assert_ne!(old, spec, "a rerun with the recipe is another benchmark, refused in that directory");
    }

    #[test]
    fn held_out_maps_are_generated_apart_from_training_and_valid() {
        let maps = held_out_maps(Preset::Standard);
        assert_eq!(maps.len(), 30);
        assert!(maps.iter().all(|m| m.spec.seed % 2 == 0), "training maps take odd seeds");
        assert!(maps.iter().any(|m| m.spec.width != m.spec.height), "non-square among them");
        let sides: Vec<usize> = maps.iter().flat_map(|m| [m.spec.width, m.spec.height]).collect();
        assert!(sides.iter().all(|s| (24..=128).contains(s)));
        for family in MapFamily::VARIANTS {
            assert!(maps.iter().any(|m| m.spec.family == *family), "{family:?}");
        }
        let held_out = held_out_texts(Preset::Standard).unwrap();
        // Never drawn in training: no held-out or paper map is a map of the
        // pool (the check `prepare` makes of any pool).
        check_pool(&Spec::of(&args()), &held_out).unwrap();
    }
}
