//! What a `mvpm train` run is: the learner config resolved from the
//! algorithm's defaults, `--config` and `--set`, the environment config, and
//! where the run came from, as `config.toml` stores them.

use std::path::Path;

use anyhow::{Context, Result, bail};
use env_grid::EnvConfig;
use learner::{LearnerAlgorithm, LearnerConfig};
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

use super::TrainArgs;
use crate::config::{env_config_with, merge, read_toml};

/// The compiled-in default config of each learner (`configs/<algo>.toml`).
pub fn default_config(algo: LearnerAlgorithm) -> &'static str {
    match algo {
        LearnerAlgorithm::Iql => include_str!("../../../../configs/iql.toml"),
        LearnerAlgorithm::Vdn => include_str!("../../../../configs/vdn.toml"),
        LearnerAlgorithm::Qmix => include_str!("../../../../configs/qmix.toml"),
        LearnerAlgorithm::KanMix => include_str!("../../../../configs/kan-mix.toml"),
    }
}

/// Where a run came from, kept in `[run]` of the resolved config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunInfo {
    pub map: String,
    pub n_agents: usize,
    pub seed: u64,
}

/// A resolved run config: what `config.toml` holds.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedRun {
    pub learner: LearnerConfig,
    pub env: EnvConfig,
    pub run: RunInfo,
}

impl ResolvedRun {
    pub fn to_toml(&self) -> Result<String> {
        let mut table = Table::try_from(&self.learner)?;
        table.insert("env".into(), Value::try_from(&self.env)?);
        table.insert("run".into(), Value::try_from(&self.run)?);
        Ok(toml::to_string(&table)?)
    }

    /// Reads a run directory's `config.toml`.
    pub fn load(dir: &Path) -> Result<ResolvedRun> {
        let path = dir.join("config.toml");
        let mut table = read_toml(&path)?;
        let env = table.remove("env").with_context(|| format!("{}: no [env] table", path.display()))?;
        let run = table.remove("run").with_context(|| format!("{}: no [run] table", path.display()))?;
        let learner = LearnerConfig::deserialize(Value::Table(table))
            .map_err(|e| anyhow::anyhow!("{}: {}", path.display(), e.message().trim()))?;
        let env = EnvConfig::deserialize(env)
            .map_err(|e| anyhow::anyhow!("{}: [env]: {}", path.display(), e.message().trim()))?;
        let run = RunInfo::deserialize(run)
            .map_err(|e| anyhow::anyhow!("{}: [run]: {}", path.display(), e.message().trim()))?;
        Ok(ResolvedRun { learner, env, run })
    }
}

/// `--set table.key=value`: the value is read as TOML, or as a string when
/// it is not valid TOML (so `--set env.reward=coverage` works unquoted).
fn apply_set(table: &mut Table, assignment: &str) -> Result<()> {
    let (key, raw) =
        assignment.split_once('=').with_context(|| format!("--set {assignment}: expected key=value"))?;
    let value = match format!("v = {raw}").parse::<Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(Value::String(raw.into())),
        Err(_) => Value::String(raw.into()),
    };
    let parts: Vec<&str> = key.trim().split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        bail!("--set {assignment}: malformed key `{key}`");
    }
    let mut node = table;
    for part in &parts[..parts.len() - 1] {
        let entry = node.entry(part.to_string()).or_insert_with(|| Value::Table(Table::new()));
        node = match entry {
            Value::Table(t) => t,
            _ => bail!("--set {assignment}: `{part}` is not a table"),
        };
    }
    node.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}

/// The learner config: the algorithm's defaults, then `--config`, then `--set`;
/// an `[env]` table among them goes to the environment.
pub fn resolve(args: &TrainArgs) -> Result<ResolvedRun> {
    let algo = args.algo;
    let mut table: Table = default_config(algo).parse().context("compiled-in learner config is malformed")?;
    let mut origin = format!("configs/{}.toml", algo.name());
    if let Some(file) = &args.env.config {
        let overrides = read_toml(file)?;
        if let Some(found) = overrides.get("algo").and_then(Value::as_str) {
            if found != algo.name() {
                bail!("{}: algo = \"{found}\" but --algo is {}", file.display(), algo.name());
            }
        }
        merge(&mut table, overrides);
        origin = file.display().to_string();
    }
    for assignment in &args.set {
        apply_set(&mut table, assignment)?;
        origin = format!("--set {assignment}");
    }
    let env_table = match table.remove("env") {
        Some(Value::Table(t)) => Some(t),
        Some(_) => bail!("{origin}: `env` must be a table"),
        None => None,
    };
    let learner = LearnerConfig::deserialize(Value::Table(table)).map_err(|e| {
        anyhow::anyhow!("{origin}: {}", e.message().split_whitespace().collect::<Vec<_>>().join(" "))
    })?;
    learner.validate().with_context(|| origin.clone())?;
    // The --config file was merged above, [env] included.
    let env_args = crate::args::EnvArgs { config: None, ..args.env.clone() };
    let env = env_config_with(&env_args, env_table.map(|t| (t, origin.clone())))?;
    Ok(ResolvedRun {
        learner,
        env,
        run: RunInfo { map: args.env.map.display().to_string(), n_agents: args.env.agents, seed: args.seed },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_parses_toml_values_and_bare_strings() {
        let mut table = Table::new();
        apply_set(&mut table, "train.env_steps=500").unwrap();
        apply_set(&mut table, "env.reward=coverage").unwrap();
        apply_set(&mut table, "agent.hidden=[32, 32]").unwrap();
        assert_eq!(table["train"]["env_steps"].as_integer(), Some(500));
        assert_eq!(table["env"]["reward"].as_str(), Some("coverage"));
        assert_eq!(table["agent"]["hidden"].as_array().map(Vec::len), Some(2));
        assert!(apply_set(&mut table, "novalue").is_err());
        assert!(apply_set(&mut table, "train..x=1").is_err());
    }

    #[test]
    fn shipped_configs_parse_with_their_algorithm() {
        for &algo in <LearnerAlgorithm as strum::VariantArray>::VARIANTS {
            let config: LearnerConfig = toml::from_str(default_config(algo)).unwrap();
            assert_eq!(config.algo, algo);
            assert_eq!(
                config,
                LearnerConfig::new(algo),
                "configs/{}.toml drifted from the defaults",
                algo.name()
            );
        }
    }
}
