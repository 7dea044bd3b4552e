//! Flags and subcommands (SPEC §12).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use env_grid::{IntruderModel, RewardKind};

#[derive(Debug, Parser)]
#[command(name = "mvpm", version, about = "Multi-agent visibility-based persistent monitoring")]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one episode and print it as JSON Lines.
    Rollout(RolloutArgs),
    /// Evaluate an algorithm over several episodes (SPEC §8 metrics, mean and 95% CI).
    Eval(EvalArgs),
    /// Train a learner (iql, vdn, qmix, kan-mix) into a run directory.
    Train(TrainArgs),
    /// Draw one episode: trajectories and the final entropy map as PNGs.
    Render(RenderArgs),
    /// Train and evaluate every algorithm on one map (SPEC §11), resumably.
    Experiment(crate::experiment::ExperimentArgs),
    /// Rebuild an experiment's summary tables and plots from its finished runs.
    Report(crate::experiment::ReportArgs),
    /// Measure throughput.
    #[command(subcommand)]
    Bench(BenchCommand),
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// The algorithm to evaluate.
    #[arg(long, value_enum)]
    pub algo: PolicyArg,
    /// A learner's run directory (from `mvpm train --out`); its latest checkpoint is evaluated.
    #[arg(long, value_name = "DIR")]
    pub checkpoint: Option<PathBuf>,
    /// Evaluation episodes; their seeds derive from --seed, the same for every algorithm.
    #[arg(long, value_name = "E", allow_negative_numbers = true, default_value_t = 20)]
    pub episodes: u32,
    /// Seed from which the episode seeds derive.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// With --json: add the first episode's final entropy map (for plots).
    #[arg(long)]
    pub entropy_map: bool,
}

#[derive(Debug, Subcommand)]
enum BenchCommand {
    /// Environment steps per second: one environment, one thread, random
    /// actions, every agent's observation and the pooled state built every step.
    Env(BenchEnvArgs),
}

/// Which map and environment: shared by every subcommand that builds one.
#[derive(Debug, Clone, Args)]
// Numeric flags accept a leading '-' so that `--agents -3` is reported as a
// bad value of --agents rather than as an unknown flag.
pub struct EnvArgs {
    /// Map file (`.` free, `#` obstacle, `S` start cell).
    #[arg(long, value_name = "PATH")]
    pub map: PathBuf,
    /// Number of agents.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub agents: usize,
    /// TOML file whose [env] table overrides the map's defaults.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Reward model (default: the config's, entropy unless changed).
    #[arg(long, value_enum)]
    pub reward: Option<RewardArg>,
    /// Intruder model (default: the config's, random_walk unless changed).
    #[arg(long, value_enum)]
    pub intruders: Option<IntruderArg>,
}

#[derive(Debug, Args)]
pub struct RolloutArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Episode seed.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub seed: u64,
    /// Steps to run (default: the horizon T).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub steps: Option<u32>,
    /// The policy that picks the actions.
    #[arg(long, value_enum, default_value_t = PolicyArg::Random)]
    pub policy: PolicyArg,
    /// A learner's run directory, for a learned --policy.
    #[arg(long, value_name = "DIR")]
    pub checkpoint: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// The algorithm to draw.
    #[arg(long, value_enum)]
    pub algo: PolicyArg,
    /// A learner's run directory (for learned algorithms).
    #[arg(long, value_name = "DIR")]
    pub checkpoint: Option<PathBuf>,
    /// Episode seed.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Directory the PNGs go to.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct TrainArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// The learner to train; its defaults are configs/<algo>.toml.
    #[arg(long, value_enum)]
    pub algo: LearnerArg,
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

/// The learners `train` can run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LearnerArg {
    Iql,
    Vdn,
    Qmix,
    #[value(name = "kan-mix")]
    KanMix,
}

impl From<LearnerArg> for learner::Algo {
    fn from(arg: LearnerArg) -> Self {
        match arg {
            LearnerArg::Iql => learner::Algo::Iql,
            LearnerArg::Vdn => learner::Algo::Vdn,
            LearnerArg::Qmix => learner::Algo::Qmix,
            LearnerArg::KanMix => learner::Algo::KanMix,
        }
    }
}

#[derive(Debug, Args)]
pub struct BenchEnvArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// Steps to time (episodes restart at the horizon).
    #[arg(long, value_name = "K", allow_negative_numbers = true, default_value_t = 200_000)]
    pub steps: u64,
    /// Seed of the first episode and of the random actions.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RewardArg {
    Entropy,
    Coverage,
}

impl From<RewardArg> for RewardKind {
    fn from(arg: RewardArg) -> Self {
        match arg {
            RewardArg::Entropy => RewardKind::Entropy,
            RewardArg::Coverage => RewardKind::Coverage,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntruderArg {
    #[value(name = "random_walk")]
    RandomWalk,
    Static,
    Evasive,
}

impl From<IntruderArg> for IntruderModel {
    fn from(arg: IntruderArg) -> Self {
        match arg {
            IntruderArg::RandomWalk => IntruderModel::RandomWalk,
            IntruderArg::Static => IntruderModel::Static,
            IntruderArg::Evasive => IntruderModel::Evasive,
        }
    }
}

/// The policies `rollout` and `eval` can run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PolicyArg {
    /// Uniform over each agent's available actions.
    Random,
    /// Glasius bio-inspired neural network coverage, persistent.
    Gbnn,
    /// DARP area division with one spanning-tree coverage cycle per region.
    Darp,
    /// Coordinated greedy information gain.
    Greedy,
    /// A trained IQL agent (needs --checkpoint).
    Iql,
    /// A trained VDN agent (needs --checkpoint).
    Vdn,
    /// A trained QMIX agent (needs --checkpoint).
    Qmix,
    /// A trained KAN-Mix agent (needs --checkpoint).
    #[value(name = "kan-mix")]
    KanMix,
}

/// Which kind of algorithm a policy flag names.
pub enum PolicyChoice {
    Classic(baselines_classic::ClassicAlgorithm),
    Learned(learner::Algo),
}

impl From<PolicyArg> for PolicyChoice {
    fn from(arg: PolicyArg) -> Self {
        use baselines_classic::ClassicAlgorithm as C;
        match arg {
            PolicyArg::Random => PolicyChoice::Classic(C::Random),
            PolicyArg::Gbnn => PolicyChoice::Classic(C::Gbnn),
            PolicyArg::Darp => PolicyChoice::Classic(C::Darp),
            PolicyArg::Greedy => PolicyChoice::Classic(C::Greedy),
            PolicyArg::Iql => PolicyChoice::Learned(learner::Algo::Iql),
            PolicyArg::Vdn => PolicyChoice::Learned(learner::Algo::Vdn),
            PolicyArg::Qmix => PolicyChoice::Learned(learner::Algo::Qmix),
            PolicyArg::KanMix => PolicyChoice::Learned(learner::Algo::KanMix),
        }
    }
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Rollout(args) => crate::rollout::run(&args),
        Command::Eval(args) => crate::eval::run(&args),
        Command::Train(args) => crate::train::run(&args),
        Command::Render(args) => crate::render::run(&args),
        Command::Experiment(args) => crate::experiment::run(&args),
        Command::Report(args) => crate::experiment::report(&args),
        Command::Bench(BenchCommand::Env(args)) => crate::bench::run_env(&args),
    }
}
