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
    /// Evaluation episodes; their seeds derive from --seed, the same for every algorithm.
    #[arg(long, value_name = "E", allow_negative_numbers = true, default_value_t = 20)]
    pub episodes: u32,
    /// Seed from which the episode seeds derive.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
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
    /// Coordinated greedy information gain.
    Greedy,
}

impl From<PolicyArg> for baselines_classic::ClassicAlgorithm {
    fn from(arg: PolicyArg) -> Self {
        match arg {
            PolicyArg::Random => baselines_classic::ClassicAlgorithm::Random,
            PolicyArg::Gbnn => baselines_classic::ClassicAlgorithm::Gbnn,
            PolicyArg::Greedy => baselines_classic::ClassicAlgorithm::Greedy,
        }
    }
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Rollout(args) => crate::rollout::run(&args),
        Command::Eval(args) => crate::eval::run(&args),
        Command::Bench(BenchCommand::Env(args)) => crate::bench::run_env(&args),
    }
}
