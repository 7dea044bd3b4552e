//! Flag groups that several subcommands share, and the value parsers that
//! take their names from the library enums (one list of names per enum, in
//! the crate that owns it).

use std::path::PathBuf;
use std::str::FromStr;

use clap::Args;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use env_grid::{IntruderModel, RewardKind};
use mvpm_policy::Algorithm;

use crate::env_source::{EnvLayer, EnvSource, MapSource};

/// A parser for an enum whose names strum lists: `--help` and errors offer
/// the names, and the value parses with the enum's own `FromStr`.
pub fn named<T>() -> impl TypedValueParser<Value = T>
where
    T: strum::VariantNames + FromStr + Clone + Send + Sync + 'static,
    T::Err: std::error::Error + Send + Sync + 'static,
{
    PossibleValuesParser::new(T::VARIANTS.iter().copied()).try_map(|name| name.parse::<T>())
}

/// A parser for any of the eight algorithms, each with its one-line help.
pub fn algorithm() -> impl TypedValueParser<Value = Algorithm> {
    let values = Algorithm::all().map(|a| PossibleValue::new(a.name()).help(a.description()));
    PossibleValuesParser::new(values).try_map(|name| name.parse::<Algorithm>())
}

/// Refuses a count flag outside `min..=max`, naming it: the bounds keep
/// what a count allocates or schedules (a seed per episode, a process per
/// job) far inside the machine, and say so before anything starts.
pub fn check_count(flag: &str, value: u64, min: u64, max: u64) -> anyhow::Result<()> {
    if value < min {
        anyhow::bail!("{flag} must be at least {min}");
    }
    if value > max {
        anyhow::bail!("{flag} must be at most {max}, got {value}");
    }
    Ok(())
}

/// The most evaluation episodes of one `mvpm eval` (a day of the largest paper map).
pub const MAX_EPISODES: u64 = 1_000_000;
/// The most training seeds of one experiment.
pub const MAX_SEEDS: u64 = 1000;
/// The most runs an experiment starts side by side.
pub const MAX_JOBS: u64 = 1024;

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
    #[arg(long, value_parser = named::<RewardKind>())]
    pub reward: Option<RewardKind>,
    /// Intruder model (default: the config's, random_walk unless changed).
    #[arg(long, value_parser = named::<IntruderModel>())]
    pub intruders: Option<IntruderModel>,
}

impl EnvArgs {
    /// The environment these flags describe: the map, `--config`'s `[env]`
    /// (and `[map.<name>]`), then `--reward` and `--intruders`.
    pub fn source(&self) -> anyhow::Result<EnvSource> {
        self.source_with(Vec::new())
    }

    /// [`source`](Self::source) with `extra` layers between `--config` and
    /// the flags (a learner config's `[env]`, an experiment's profile).
    pub fn source_with(&self, extra: Vec<EnvLayer>) -> anyhow::Result<EnvSource> {
        let map = MapSource::from_arg(&self.map)?;
        let mut layers = Vec::new();
        if let Some(file) = &self.config {
            layers.push(EnvLayer::file(file, &map)?);
        }
        layers.extend(extra);
        if let Some(reward) = self.reward {
            layers.push(EnvLayer::key("--reward", "reward", toml::Value::try_from(reward)?));
        }
        if let Some(model) = self.intruders {
            layers.push(EnvLayer::key("--intruders", "intruders.model", toml::Value::try_from(model)?));
        }
        Ok(EnvSource { map, layers })
    }

    /// The environment the flags describe: map, config and agents, validated,
    /// with errors naming the map file or the flag.
    pub fn build_env(&self) -> anyhow::Result<env_grid::Env> {
        use anyhow::Context;
        let world = self.source()?.world()?;
        env_grid::Env::new(world, self.agents)
            .with_context(|| format!("--agents {} on {}", self.agents, self.map.display()))
    }

    /// The flags of a map file with every other setting at its default.
    pub fn for_map(map: PathBuf, agents: usize) -> EnvArgs {
        EnvArgs { map, agents, config: None, reward: None, intruders: None }
    }
}

/// Which algorithm acts, and the training run a learned one comes from.
#[derive(Debug, Clone, Args)]
pub struct PolicyArgs {
    /// The algorithm.
    #[arg(long, value_parser = algorithm())]
    pub algo: Algorithm,
    /// A learner's run directory (from `mvpm train --out`); its latest checkpoint is used.
    #[arg(long, value_name = "DIR")]
    pub checkpoint: Option<PathBuf>,
}
