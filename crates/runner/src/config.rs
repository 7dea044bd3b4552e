//! Reading maps and TOML config files, and the table operations
//! [`EnvSource`](crate::env_source::EnvSource) layers settings with: the
//! per-map defaults of `configs/maps.toml` (compiled in, so the binary
//! works from any directory), `[env]`/`[map.<name>]` extraction, deep
//! merges, the value at a dotted key and the keys two tables differ in.

use std::path::Path;

use anyhow::{Context, Result, bail};
use env_grid::Grid;
use toml::{Table, Value};

/// The per-map defaults shipped in `configs/maps.toml`.
const MAP_DEFAULTS: &str = include_str!("../../../configs/maps.toml");

/// Reads and validates a map file; errors name the file, line and column.
pub fn load_grid(path: &Path) -> Result<Grid> {
    let bytes = crate::files::read_bounded(path, crate::files::MAX_MAP_BYTES, "map file ")?;
    Ok(Grid::parse_bytes(&bytes, &path.display().to_string())?)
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

/// The first key whose value differs between two tables, as
/// (`table.key`, its value in `stored`, in `given`; `(absent)` where a
/// table lacks it); `None` when they are equal.
pub fn first_difference(stored: &Table, given: &Table) -> Option<(String, String, String)> {
    let key = changed_keys(stored, given).into_iter().next()?;
    let show = |table: &Table| lookup(table, &key).map_or_else(|| "(absent)".to_string(), Value::to_string);
    Some((key.clone(), show(stored), show(given)))
}

/// The value at dotted `key` of a table.
pub fn lookup<'a>(table: &'a Table, key: &str) -> Option<&'a Value> {
    let mut node = Some(table);
    let mut value = None;
    for part in key.split('.') {
        value = node.and_then(|t| t.get(part));
        node = value.and_then(Value::as_table);
    }
    value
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
    let text = crate::files::read_text(path, crate::files::MAX_CONFIG_BYTES, "config file ")?;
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
    fn the_first_difference_names_its_key() {
        let a: Table = "[train]\nlr = 0.001\nenv_steps = 10\n".parse().unwrap();
        let b: Table = "[train]\nlr = 0.01\nenv_steps = 10\n".parse().unwrap();
        assert_eq!(first_difference(&a, &b).unwrap(), ("train.lr".into(), "0.001".into(), "0.01".into()));
        assert_eq!(first_difference(&a, &a), None);
    }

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
    fn positions_are_one_based() {
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 0), (1, 1));
    }
}
