//! `mvpm bench decision`: team decision time of several policies side by
//! side in one process. A decision time measured in one evaluation and
//! set against one measured another day (another host's load, another
//! clock) says little; the rounds here alternate the policies, so a busy
//! or throttled machine slows them alike and their ratio is what stands.

use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::{Action, Env};
use learner::{LearnerAlgorithm, LearnerConfig, Trainer};
use mvpm_policy::{Algorithm, Policy};
use serde::{Deserialize, Serialize};

use crate::args::{EnvArgs, named};

#[derive(Debug, Args)]
pub struct BenchDecisionArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Trained run directories (`mvpm train --out`; universal or per-map),
    /// each acting with its latest checkpoint on --map with --agents.
    #[arg(long, value_name = "DIR,..", value_delimiter = ',')]
    pub checkpoints: Vec<std::path::PathBuf>,
    /// Per-map learners built fresh on --map with --agents (the learners'
    /// default networks on the observation --config gives, the paper's by
    /// default, with weights from --seed): a decision's cost is its
    /// network's and its observation's, whatever the weights learned.
    #[arg(long, value_name = "A,B,..", value_delimiter = ',', value_parser = named::<LearnerAlgorithm>())]
    pub per_map: Vec<LearnerAlgorithm>,
    /// How the KAN learners decide, each timed: `exact` (what `mvpm eval`
    /// does by default, the committed evaluations' bits) and `split` (as
    /// training's own acting: `mvpm eval --split-decisions`). An MLP
    /// decides alike either way, so it is timed once, as `exact`.
    #[arg(long, value_name = "M,..", value_delimiter = ',', default_values_t = vec![Mode::Exact, Mode::Split])]
    pub modes: Vec<Mode>,
    /// Team decisions per policy and round.
    #[arg(long, value_name = "K", allow_negative_numbers = true, default_value_t = 1000)]
    pub decisions: u64,
    /// Rounds; the policies take turns in each, their order reversed every other round.
    #[arg(long, value_name = "R", allow_negative_numbers = true, default_value_t = 21)]
    pub rounds: u64,
    /// Seed of the episodes and of the fresh learners' weights.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Exit non-zero when a checkpoint's decision takes more than this many
    /// times the per-map learner's of its algorithm (--per-map must name it).
    #[arg(long, value_name = "RATIO", allow_negative_numbers = true)]
    pub require_ratio: Option<f64>,
    /// One JSON object per policy instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// How a KAN learner decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize, strum::Display)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Mode {
    Exact,
    Split,
}

/// One policy's line (`--json` writes one per line; `mvpm universal`
/// keeps them for its report).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DecisionRecord {
    /// `per-map kan-mix`, or the checkpoint's directory.
    pub policy: String,
    pub algo: String,
    pub mode: Mode,
    /// The observation's length on this map and team.
    pub obs_len: usize,
    /// Median over the rounds of the mean team decision, µs.
    pub decision_us: f64,
    /// Over the per-map learner of the same algorithm and mode
    /// (checkpoints); over the first per-map learner (the others, deciding
    /// exactly), or over its own exact decisions (a per-map learner's split ones).
    pub ratio: Option<f64>,
    /// What `ratio` divides by.
    pub against: Option<String>,
    pub map: String,
    pub n_agents: usize,
    pub cpu: String,
    pub isa: String,
    pub threads: usize,
    pub decisions: u64,
}

impl DecisionRecord {
    /// Whether it times a fresh per-map learner (not a checkpoint).
    pub fn per_map(&self) -> bool {
        self.policy.starts_with(PER_MAP)
    }
}

/// How a fresh per-map learner's line names it, before its algorithm.
const PER_MAP: &str = "per-map ";

/// A policy and the environment it acts in, with the next episode's seed.
struct Contender {
    name: String,
    algo: LearnerAlgorithm,
    mode: Mode,
    per_map: bool,
    env: Env,
    policy: Box<dyn Policy>,
    actions: Vec<Action>,
    episode: u64,
    rounds: Vec<f64>,
}

impl Contender {
    /// `policy` in `env`, its first episode's seed `seed`, nothing timed yet.
    fn new(
        name: String,
        algo: LearnerAlgorithm,
        mode: Mode,
        per_map: bool,
        env: Env,
        policy: Box<dyn Policy>,
        seed: u64,
    ) -> Contender {
        let actions = vec![Action::Stay; env.n_agents()];
        Contender { name, algo, mode, per_map, env, policy, actions, episode: seed, rounds: Vec::new() }
    }

    fn start(&mut self) {
        self.env.reset(self.episode);
        self.policy.reset(&self.env, self.episode);
        self.episode += 1;
    }

    /// Mean wall time of `decisions` team decisions, episodes running on.
    fn time(&mut self, decisions: u64) -> Result<f64> {
        let mut deciding = Duration::ZERO;
        for _ in 0..decisions {
            if self.env.is_done() {
                self.start();
            }
            let start = Instant::now();
            self.policy.act(&self.env, &mut self.actions)?;
            deciding += start.elapsed();
            self.env.step(&self.actions)?;
        }
        Ok(deciding.as_secs_f64() * 1e6 / decisions as f64)
    }
}

/// The most decisions per policy and round (a 128 × 128 map's team of 32
/// decides in about a millisecond: minutes, never hours).
const MAX_DECISIONS: u64 = 1_000_000;

pub fn run(args: &BenchDecisionArgs) -> Result<()> {
    crate::args::check_count("--decisions", args.decisions, 1, MAX_DECISIONS)?;
    crate::args::check_count("--rounds", args.rounds, 1, 1000)?;
    if args.checkpoints.is_empty() && args.per_map.is_empty() {
        bail!("name at least one policy: --checkpoints DIR,.. or --per-map ALGO,..");
    }
    if let Some(ratio) = args.require_ratio {
        if !(ratio.is_finite() && ratio > 0.0) {
            bail!("--require-ratio must be a positive number, got {ratio}");
        }
        if let Some(dir) = args.checkpoints.iter().find(|dir| {
            crate::policies::trained_algorithm(dir)
                .is_ok_and(|a| !matches!(a, Algorithm::Learner(l) if args.per_map.contains(&l)))
        }) {
            bail!("--require-ratio: {} has no per-map learner of its algorithm in --per-map", dir.display());
        }
    }
    if args.modes.is_empty() {
        bail!("--modes names no mode");
    }
    let mut contenders = Vec::new();
    let kan = |algo: LearnerAlgorithm| LearnerConfig::new(algo).agent_kind() == learner::AgentKind::Kan;
    let modes_of = |algo: LearnerAlgorithm| -> Vec<Mode> {
        if kan(algo) { args.modes.clone() } else { vec![Mode::Exact] }
    };
    for &algo in &args.per_map {
        let world = args.env.source()?.world()?;
        let mut config = LearnerConfig::new(algo);
        // One environment and no learning: only the networks are wanted.
        config.train.n_envs = 1;
        config.train.learning_starts = usize::MAX;
        let trainer = Trainer::new(config, world.clone(), args.env.agents, args.seed).with_context(|| {
            format!("--per-map {algo}: --agents {} on {}", args.env.agents, args.env.map.display())
        })?;
        for mode in modes_of(algo) {
            let env = Env::new(world.clone(), args.env.agents)?;
            let mut policy = trainer.policy()?;
            policy.set_split_decisions(mode == Mode::Split);
            let name = format!("{PER_MAP}{algo}");
            contenders.push(Contender::new(name, algo, mode, true, env, Box::new(policy), args.seed));
        }
    }
    for dir in &args.checkpoints {
        let algorithm = crate::policies::trained_algorithm(dir)?;
        let Algorithm::Learner(algo) = algorithm else {
            bail!("--checkpoints {}: not a learner's run", dir.display());
        };
        for mode in modes_of(algo) {
            let built = crate::policies::build_with(&args.env, algorithm, Some(dir), mode == Mode::Split)?;
            let name = dir.display().to_string();
            contenders.push(Contender::new(name, algo, mode, false, built.env, built.policy, args.seed));
        }
    }
    for c in &mut contenders {
        c.start();
        // Untimed: buffers grow, caches and branch predictors warm.
        c.time(args.decisions.div_ceil(4))?;
    }
    for round in 0..args.rounds {
        let order: Vec<usize> = if round % 2 == 0 {
            (0..contenders.len()).collect()
        } else {
            (0..contenders.len()).rev().collect()
        };
        for i in order {
            let us = contenders[i].time(args.decisions)?;
            contenders[i].rounds.push(us);
        }
    }
    let medians: Vec<f64> = contenders.iter_mut().map(|c| super::median(&mut c.rounds)).collect();
    let first_exact = contenders.iter().position(|c| c.per_map && c.mode == Mode::Exact);
    let (cpu, isa, threads) = (crate::layout::cpu_name(), fast_kernels::isa().to_string(), crate::threads());
    let mut records = Vec::new();
    for (i, c) in contenders.iter().enumerate() {
        // An MLP's one line stands for both modes.
        let like = |o: &Contender| o.mode == c.mode || !kan(o.algo);
        let against = if c.per_map && c.mode == Mode::Split {
            contenders.iter().position(|o| o.per_map && o.algo == c.algo && o.mode == Mode::Exact)
        } else if c.per_map {
            first_exact.filter(|&j| j != i)
        } else {
            contenders.iter().position(|o| o.per_map && o.algo == c.algo && like(o))
        };
        records.push(DecisionRecord {
            policy: c.name.clone(),
            algo: c.algo.to_string(),
            mode: c.mode,
            obs_len: c.env.obs_len(),
            decision_us: medians[i],
            ratio: against.map(|j| medians[i] / medians[j]),
            against: against.map(|j| format!("{} ({})", contenders[j].name, contenders[j].mode)),
            map: args.env.map.display().to_string(),
            n_agents: args.env.agents,
            cpu: cpu.clone(),
            isa: isa.clone(),
            threads,
            decisions: args.decisions * args.rounds,
        });
    }
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    for r in &records {
        if args.json {
            writeln!(out, "{}", serde_json::to_string(r)?)
        } else {
            let ratio = match (r.ratio, &r.against) {
                (Some(x), Some(a)) => format!("{x:>5.2}x {a}"),
                _ => String::new(),
            };
            writeln!(
                out,
                "{:<44} {:<5} {:>4} obs {:>8.1} µs  {ratio}",
                r.policy,
                r.mode.to_string(),
                r.obs_len,
                r.decision_us
            )
        }
        .context("writing to stdout")?;
    }
    if !args.json {
        writeln!(
            out,
            "{} decisions each on {} with {} agents, {isa} on {cpu}, {threads} thread{}",
            args.decisions * args.rounds,
            args.env.map.display(),
            args.env.agents,
            if threads == 1 { "" } else { "s" }
        )
        .context("writing to stdout")?;
    }
    if let Some(required) = args.require_ratio {
        let slow: Vec<String> = records
            .iter()
            .zip(&contenders)
            .filter(|(r, c)| !c.per_map && r.ratio.is_some_and(|x| x > required))
            .map(|(r, _)| format!("{} {:.2}x", r.policy, r.ratio.unwrap_or_default()))
            .collect();
        if !slow.is_empty() {
            bail!("team decision above {required}x the per-map learner's on {cpu}: {}", slow.join(", "));
        }
    }
    Ok(())
}
