//! Loading maps and environment configs from files.
//!
//! Per-map defaults live in `configs/maps.toml` (compiled in, so the binary
//! works from any directory); a `--config FILE` [env] table and the flags
//! override them, in that order.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use env_grid::{Env, EnvConfig, Grid, World};
use serde::Deserialize;
use toml::{Table, Value};

use crate::args::EnvArgs;

/// The per-map defaults shipped in `configs/maps.toml`.
const MAP_DEFAULTS: &str = include_str!("../../../configs/maps.toml");

/// Reads and validates a map file; errors name the file, line and column.
pub fn load_grid(path: &Path) -> Result<Grid> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read map file {}", path.display()))?;
    Ok(Grid::parse_bytes(&bytes, &path.display().to_string())?)
}

/// The environment the flags describe: map, config and agents, validated,
/// with errors naming the map file or the flag.
pub fn build_env(args: &EnvArgs) -> Result<Env> {
    let map = args.map.display().to_string();
    let grid = load_grid(&args.map)?;
    let config = env_config(args)?;
    let world = Arc::new(World::new(grid, config).with_context(|| map.clone())?);
    Env::new(world, args.agents).with_context(|| format!("--agents {} on {map}", args.agents))
}

/// The environment config for a map: the map's defaults, then the [env]
/// table of `config_file`, then the flags.
pub fn env_config(args: &EnvArgs) -> Result<EnvConfig> {
    env_config_with(args, None)
}

/// [`env_config`] with one more [env] table on top of `--config`'s, and the
/// name to blame in its errors (a learner config's [env] or `--set env.*`).
pub fn env_config_with(args: &EnvArgs, extra: Option<(Table, String)>) -> Result<EnvConfig> {
    let mut env = map_defaults(&args.map)?;
    if let Some(file) = &args.config {
        let table = read_toml(file)?;
        let keys: Vec<String> = table.keys().filter(|k| *k != "env" && *k != "map").cloned().collect();
        if let Some(key) = keys.first() {
            bail!("{}: unknown table or key `{key}` (expected [env] or [map.<name>])", file.display());
        }
        merge(&mut env, env_tables(table, &args.map).with_context(|| file.display().to_string())?);
    }
    let mut origin =
        args.config.as_ref().map_or_else(|| "configs/maps.toml".to_string(), |f| f.display().to_string());
    if let Some((table, name)) = extra {
        merge(&mut env, table);
        origin = name;
    }
    let mut config = EnvConfig::deserialize(Value::Table(env))
        .map_err(|e| anyhow::anyhow!("{}[env]: {}", blame(&origin), one_line(e.message())))?;
    if let Some(reward) = args.reward {
        config.reward = reward;
    }
    if let Some(model) = args.intruders {
        config.intruders.model = model;
    }
    config.validate().with_context(|| format!("{}[env]", blame(&origin)))?;
    Ok(config)
}

/// The `[env]` table of a config file with its `[map.<stem>]` table for
/// this map (the map file's name without extension) merged on top: the
/// environment overrides the file makes on `map`.
pub fn env_tables(mut table: Table, map: &Path) -> Result<Table> {
    let mut env = match table.remove("env") {
        Some(Value::Table(t)) => t,
        Some(_) => bail!("`env` must be a table"),
        None => Table::new(),
    };
    let stem = map.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
    match table.remove("map") {
        Some(Value::Table(mut maps)) => match maps.remove(stem) {
            Some(Value::Table(specific)) => merge(&mut env, specific),
            Some(_) => bail!("`map.{stem}` must be a table"),
            None => {}
        },
        Some(_) => bail!("`map` must hold one table per map name, [map.<name>]"),
        None => {}
    }
    Ok(env)
}

/// `base` with the `[env]` (and `[map.<name>]`) overrides of config file
/// `file` on top, validated, and the keys they changed (`intruders.model`).
pub fn with_config_file(base: &EnvConfig, file: &Path, map: &Path) -> Result<(EnvConfig, Vec<String>)> {
    let table = read_toml(file)?;
    if let Some(key) = table.keys().find(|k| *k != "env" && *k != "map") {
        bail!("{}: unknown table or key `{key}` (expected [env] or [map.<name>])", file.display());
    }
    let overrides = env_tables(table, map).with_context(|| file.display().to_string())?;
    let before = Table::try_from(base)?;
    let mut after = before.clone();
    merge(&mut after, overrides);
    let config = EnvConfig::deserialize(Value::Table(after.clone()))
        .map_err(|e| anyhow::anyhow!("{}: [env]: {}", file.display(), one_line(e.message())))?;
    config.validate().with_context(|| format!("{}: [env]", file.display()))?;
    // Compared as serialised, so a key the file sets to the value the base
    // already had (one serialisation leaves out at its default) is no change.
    let changed = changed_keys(&before, &Table::try_from(&config)?);
    Ok((config, changed))
}

/// The dotted keys whose values differ between two tables, sorted.
pub fn changed_keys(a: &Table, b: &Table) -> Vec<String> {
    let mut out = Vec::new();
    walk_changes(a, b, "", &mut out);
    out
}

fn walk_changes(a: &Table, b: &Table, prefix: &str, out: &mut Vec<String>) {
    let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
    keys.sort();
    keys.dedup();
    for key in keys {
        let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match (a.get(key), b.get(key)) {
            (Some(Value::Table(x)), Some(Value::Table(y))) => walk_changes(x, y, &path, out),
            (x, y) if x != y => out.push(path),
            _ => {}
        }
    }
}

/// `[default]` overlaid with `[map.<stem>]` of `configs/maps.toml`.
pub fn map_defaults(map: &Path) -> Result<Table> {
    let all: Table = toml::from_str(MAP_DEFAULTS).context("configs/maps.toml (compiled in) is malformed")?;
    let mut env = match all.get("default") {
        Some(Value::Table(t)) => t.clone(),
        _ => Table::new(),
    };
    let stem = map.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
    if let Some(Value::Table(maps)) = all.get("map")
        && let Some(Value::Table(specific)) = maps.get(stem)
    {
        merge(&mut env, specific.clone());
    }
    Ok(env)
}

/// Parses a TOML file; a syntax error becomes one line with its position.
pub fn read_toml(path: &Path) -> Result<Table> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read config file {}", path.display()))?;
    text.parse::<Table>().map_err(|e| {
        let (line, column) = e.span().map_or((1, 1), |span| line_column(&text, span.start));
        anyhow::anyhow!("{}:{line}:{column}: {}", path.display(), one_line(e.message()))
    })
}

/// Deep merge: tables merge key by key, anything else is replaced.
pub fn merge(base: &mut Table, overrides: Table) {
    for (key, value) in overrides {
        match (base.get_mut(&key), value) {
            (Some(Value::Table(b)), Value::Table(o)) => merge(b, o),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// "`origin`: " for an error message, nothing when the caller blames the source itself.
fn blame(origin: &str) -> String {
    if origin.is_empty() { String::new() } else { format!("{origin}: ") }
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_defaults_follow_the_file_stem() {
        let horizon = |name: &str| map_defaults(Path::new(name)).unwrap()["horizon"].as_integer();
        assert_eq!(horizon("maps/map3.txt"), Some(400));
        assert_eq!(horizon("elsewhere/map1.txt"), Some(1000));
        assert_eq!(horizon("custom.txt"), Some(1000));
    }

    #[test]
    fn merge_is_deep() {
        let mut base: Table = toml::from_str("a = 1\n[t]\nx = 1\ny = 2\n").unwrap();
        merge(&mut base, toml::from_str("[t]\ny = 3\n").unwrap());
        assert_eq!(base["t"]["x"].as_integer(), Some(1));
        assert_eq!(base["t"]["y"].as_integer(), Some(3));
        assert_eq!(base["a"].as_integer(), Some(1));
    }

    #[test]
    fn a_file_restating_a_value_changes_nothing() {
        let base: Table = map_defaults(Path::new("maps/map1.txt")).unwrap();
        let base = EnvConfig::deserialize(Value::Table(base)).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("fit.toml");
        std::fs::write(&file, "[env]\nintruder_count = 1\nlambda_horizon = 10000\n").unwrap();
        let (config, changed) = with_config_file(&base, &file, Path::new("maps/map1.txt")).unwrap();
        assert_eq!(changed, vec!["lambda_horizon".to_string()]);
        let (_, again) = with_config_file(&config, &file, Path::new("maps/map1.txt")).unwrap();
        assert!(again.is_empty(), "{again:?}");
    }

    #[test]
    fn positions_are_one_based() {
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 0), (1, 1));
    }
}
