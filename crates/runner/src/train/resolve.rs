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
use crate::config::{merge, read_toml};
use crate::layout::{CONFIG_FILE, MAP_FILE};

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
    /// The map file as given to `--map` (where it was, not what it held:
    /// that is `map.txt` of the run directory).
    pub map: String,
    /// CRC-32 of the map file's bytes when training started (absent from
    /// runs made before the map was kept).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map_crc32: Option<u32>,
    /// Agents of the team.
    pub n_agents: usize,
    /// `--maps`, as given: the pool the training episodes drew from
    /// (absent for a run on `map` alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub maps: Option<String>,
    /// CRC-32 of each map of the pool, in its order: a pool whose maps
    /// changed is another run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub maps_crc32: Vec<u32>,
    /// TOML integers are i64: a seed above `i64::MAX` is stored as a string.
    #[serde(with = "seed_in_toml")]
    pub seed: u64,
}

/// Every u64 is a seed (`--seed 18446744073709551615` as well), but TOML
/// has no integers above `i64::MAX`: those are written as decimal strings,
/// and both forms are read back.
mod seed_in_toml {
    use serde::{Deserialize, Deserializer, Serializer, de::Error};

    pub fn serialize<S: Serializer>(seed: &u64, out: S) -> Result<S::Ok, S::Error> {
        match i64::try_from(*seed) {
            Ok(fits) => out.serialize_i64(fits),
            Err(_) => out.serialize_str(&seed.to_string()),
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Stored {
        Integer(u64),
        Text(String),
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(input: D) -> Result<u64, D::Error> {
        match Stored::deserialize(input)? {
            Stored::Integer(seed) => Ok(seed),
            Stored::Text(text) => {
                text.parse().map_err(|_| D::Error::custom(format!("seed `{text}` is not a u64")))
            }
        }
    }
}

/// A resolved run config: what `config.toml` holds.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedRun {
    /// The learner's tables.
    pub learner: LearnerConfig,
    /// `[env]`: the environment it trained on.
    pub env: EnvConfig,
    /// `[run]`: where the run came from.
    pub run: RunInfo,
}

impl ResolvedRun {
    /// The run as one TOML table: the learner tables, `[env]` and `[run]`.
    pub fn to_table(&self) -> Result<Table> {
        let mut table = Table::try_from(&self.learner)?;
        table.insert("env".into(), Value::try_from(&self.env)?);
        table.insert("run".into(), Value::try_from(&self.run)?);
        Ok(table)
    }

    /// The run as `config.toml` text.
    pub fn to_toml(&self) -> Result<String> {
        Ok(toml::to_string(&self.to_table()?)?)
    }

    /// Reads a run directory's `config.toml`.
    pub fn load(dir: &Path) -> Result<ResolvedRun> {
        let path = dir.join(CONFIG_FILE);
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

/// The map run `dir` was trained on: its kept copy, or (for a run made
/// before copies were kept) the file its `[run] map` names, when readable.
pub fn trained_map(dir: &Path, run: &RunInfo) -> Option<(Vec<u8>, String)> {
    let kept = dir.join(MAP_FILE);
    match std::fs::read(&kept) {
        Ok(bytes) => Some((bytes, kept.display().to_string())),
        Err(_) => std::fs::read(&run.map).ok().map(|bytes| (bytes, run.map.clone())),
    }
}

/// The first row (1-based, of the map's cells) where two maps differ, with
/// both rows; `None` when they hold the same grid. Maps that parse compare
/// as grids (comments, a byte-order mark and line endings aside); a map
/// that does not parse compares by its text rows.
pub fn first_differing_row(a: &[u8], b: &[u8]) -> Option<(usize, String, String)> {
    let rows = |bytes: &[u8]| -> Vec<String> {
        let parsed = env_grid::Grid::parse_bytes(bytes, "map").map(|grid| grid.to_text());
        let text = match &parsed {
            Ok(text) => std::borrow::Cow::Borrowed(text.as_str()),
            Err(_) => String::from_utf8_lossy(bytes),
        };
        let mut rows: Vec<String> = text.lines().map(|l| l.trim_end().to_string()).collect();
        while rows.last().is_some_and(String::is_empty) {
            rows.pop();
        }
        rows
    };
    let (a, b) = (rows(a), rows(b));
    let n = a.len().max(b.len());
    let at = |rows: &[String], i: usize| rows.get(i).cloned().unwrap_or_else(|| "(no row)".into());
    (0..n).find(|&i| a.get(i) != b.get(i)).map(|i| (i + 1, at(&a, i), at(&b, i)))
}

/// `--set table.key=value`: the value is read as TOML, or as a string when
/// it is not valid TOML (so `--set env.reward=coverage` works unquoted).
fn apply_set(table: &mut Table, assignment: &str) -> Result<()> {
    let (key, raw) =
        assignment.split_once('=').with_context(|| format!("--set {assignment}: expected key=value"))?;
    let value = match format!("v = {raw}").parse::<Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(Value::String(raw.into())),
        // A number TOML cannot hold (1e309 overflows to infinity) is no
        // string either: saying "invalid type: string" would mislead.
        Err(_) if raw.trim().parse::<f64>().is_ok() => {
            bail!("--set {assignment}: {raw} is not a finite number TOML can hold")
        }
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

/// The learner config: the algorithm's defaults, then `--config`, then each
/// `--set` in order; an `[env]` table among them (and `[map.<name>]` tables
/// of the file) goes to the environment. An error is blamed on the first
/// source that brings it: the file and key, or the offending `--set`.
pub fn resolve(args: &TrainArgs) -> Result<ResolvedRun> {
    let algo = args.algo;
    check_sets(&args.set, algo)?;
    let defaults: Table = default_config(algo).parse().context("compiled-in learner config is malformed")?;
    let mut layers = vec![(format!("configs/{}.toml", algo.name()), defaults)];
    if let Some(file) = &args.env.config {
        let overrides = read_toml(file)?;
        if let Some(found) = overrides.get("algo").and_then(Value::as_str)
            && found != algo.name()
        {
            bail!("{}: algo = \"{found}\" but --algo is {}", file.display(), algo.name());
        }
        layers.push((file.display().to_string(), overrides));
    }
    for assignment in &args.set {
        let mut layer = Table::new();
        apply_set(&mut layer, assignment)?;
        layers.push((format!("--set {assignment}"), layer));
    }
    let merged = |n: usize| {
        let mut table = Table::new();
        for (_, layer) in &layers[..n] {
            merge(&mut table, layer.clone());
        }
        table
    };
    match build(args, merged(layers.len())) {
        Ok(run) => Ok(run),
        Err(err) => {
            // The first source after which the config no longer resolves.
            let culprit =
                (1..=layers.len()).find(|&n| build(args, merged(n)).is_err()).unwrap_or(layers.len());
            Err(err.context(layers[culprit - 1].0.clone()))
        }
    }
}

/// The run a merged config table describes.
fn build(args: &TrainArgs, mut table: Table) -> Result<ResolvedRun> {
    let env_keys = ["env", "map"].map(|k| (k.to_string(), table.remove(k)));
    let env_only: Table = env_keys.into_iter().filter_map(|(k, v)| v.map(|v| (k, v))).collect();
    let env_table = crate::config::env_tables(env_only, &args.env.map)?;
    let layer = crate::env_source::EnvLayer::keys("", env_table);
    let mut learner = LearnerConfig::deserialize(Value::Table(table))
        .map_err(|e| anyhow::anyhow!("{}", e.message().split_whitespace().collect::<Vec<_>>().join(" ")))?;
    if let Some(sizes) = &args.team_sizes {
        learner.train.team_sizes = sizes.0.clone();
    }
    learner.validate()?;
    // The --config file is among the layers, [env] included.
    let env_args = crate::args::EnvArgs { config: None, ..args.env.clone() };
    let source = env_args.source_with(vec![layer])?;
    let env = source.resolve()?;
    Ok(ResolvedRun {
        learner,
        env,
        run: RunInfo {
            map: source.map.label(),
            map_crc32: source.map.bytes().ok().map(|bytes| crc32fast::hash(&bytes)),
            n_agents: args.env.agents,
            maps: args.maps.clone(),
            maps_crc32: match &args.maps {
                Some(list) => super::pool::load(list)?.iter().map(|m| crc32fast::hash(&m.text)).collect(),
                None => Vec::new(),
            },
            seed: args.seed,
        },
    })
}

/// The `table.key` of a `--set table.key=value` argument (all of it
/// when there is no `=`).
pub fn set_key(assignment: &str) -> &str {
    assignment.split_once('=').map_or(assignment, |(key, _)| key).trim()
}

/// `--set` keys once each, and none that contradicts `--algo`.
fn check_sets(sets: &[String], algo: LearnerAlgorithm) -> Result<()> {
    let mut seen: Vec<(&str, &str)> = Vec::new();
    for assignment in sets {
        let key = set_key(assignment);
        if let Some((_, earlier)) = seen.iter().find(|(k, _)| *k == key) {
            bail!("--set {earlier} and --set {assignment} set the same key `{key}`; give it once");
        }
        if key == "algo" {
            let value = assignment.split_once('=').map_or("", |(_, v)| v).trim().trim_matches('"');
            if value != algo.name() {
                bail!(
                    "--set {assignment} contradicts --algo {}; the algorithm is chosen by --algo",
                    algo.name()
                );
            }
        }
        seen.push((key, assignment));
    }
    Ok(())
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
    fn sets_are_given_once_and_never_against_algo() {
        let sets = |s: &[&str]| s.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let err = check_sets(&sets(&["train.lr=0.1", "train.lr=0.2"]), LearnerAlgorithm::Qmix).unwrap_err();
        assert!(err.to_string().contains("train.lr=0.1") && err.to_string().contains("train.lr=0.2"));
        let err = check_sets(&sets(&["algo=vdn"]), LearnerAlgorithm::Qmix).unwrap_err();
        assert!(err.to_string().contains("--algo qmix"));
        check_sets(&sets(&["algo=qmix", "train.lr=0.1"]), LearnerAlgorithm::Qmix).unwrap();
    }

    #[test]
    fn every_u64_seed_round_trips_through_toml() {
        for seed in [0, 7, i64::MAX as u64, i64::MAX as u64 + 1, u64::MAX] {
            let info = RunInfo {
                map: "maps/map2.txt".into(),
                map_crc32: Some(7),
                n_agents: 3,
                maps: None,
                maps_crc32: Vec::new(),
                seed,
            };
            let text = toml::to_string(&info).unwrap();
            assert_eq!(toml::from_str::<RunInfo>(&text).unwrap(), info, "{text}");
        }
        let small = RunInfo {
            map: "m".into(),
            map_crc32: None,
            n_agents: 1,
            maps: None,
            maps_crc32: Vec::new(),
            seed: 5,
        };
        assert!(toml::to_string(&small).unwrap().contains("seed = 5"));
    }

    #[test]
    fn maps_compare_by_rows() {
        assert_eq!(first_differing_row(b"..#\n...\n", b"..#\r\n...   \n\n"), None);
        // A byte-order mark and comments are no rows.
        assert_eq!(
            first_differing_row(b"..#\n...\n", b"\xEF\xBB\xBF; a comment\n..#\n...\n; the end\n"),
            None
        );
        assert_eq!(first_differing_row(b"..#\n...\n", b"..#\n.#.\n"), Some((2, "...".into(), ".#.".into())));
        assert_eq!(first_differing_row(b"..\n", b"..\n..\n"), Some((2, "(no row)".into(), "..".into())));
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
