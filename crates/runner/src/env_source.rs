//! One way to build an environment: a map and the settings layered on its
//! defaults, for the command line, the learners' checkpoints and Python
//! alike.
//!
//! An [`EnvSource`] is a [`MapSource`] (a map file, one of the paper's maps
//! by name, or map text) and a list of [`EnvLayer`]s applied in order on
//! top of the map's defaults (`configs/maps.toml`, compiled in): a config
//! file's `[env]` then its `[map.<name>]`, a learner config's `[env]`,
//! `--set env.*`, `--reward`/`--intruders`, Python's keywords. A table a
//! config file holds besides `[env]` and `[map.<name>]` is an error
//! wherever the file comes from. [`EnvSource::resolve`] is the one place
//! that merges, deserialises and validates, and its errors blame the layer
//! that broke the config.

use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use env_grid::{EnvConfig, Grid, World};
use serde::Deserialize;
use toml::{Table, Value};

use crate::config::{changed_keys, env_tables, load_grid, lookup, map_defaults, merge, read_toml};

/// The paper's maps, compiled in so that a name finds them from any
/// working directory.
pub const PAPER_MAPS: [(&str, &str); 3] = [
    ("map1", include_str!("../../../maps/map1.txt")),
    ("map2", include_str!("../../../maps/map2.txt")),
    ("map3", include_str!("../../../maps/map3.txt")),
];

/// A note said at most once per process (one command resolves its map
/// several times).
fn warn_once(message: String) {
    static SAID: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    if let Ok(mut said) = SAID.lock()
        && !said.contains(&message)
    {
        crate::note!("{message}");
        said.push(message);
    }
}

/// The paper's map whose bytes have CRC-32 `crc`, if one has.
pub fn paper_map_of(crc: u32) -> Option<&'static str> {
    PAPER_MAPS.iter().find(|(_, text)| crc32fast::hash(text.as_bytes()) == crc).map(|(name, _)| *name)
}

/// The paper's map a record describes: by the map's CRC-32 where it has
/// one, else (a record from before contents were recorded) by `name`.
pub fn paper_map_recorded(crc: Option<u32>, name: &str) -> Option<&'static str> {
    match crc {
        Some(crc) => paper_map_of(crc),
        None => PAPER_MAPS.iter().map(|(paper, _)| *paper).find(|paper| *paper == name),
    }
}

/// Where a map comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MapSource {
    /// A map file.
    File(PathBuf),
    /// One of the paper's maps, by name (`map1`, `map2`, `map3`).
    Paper(&'static str),
    /// Map text given inline, with the name its messages and per-map
    /// defaults go by.
    Text {
        /// What messages call it.
        name: String,
        /// The rows.
        text: String,
    },
}

impl MapSource {
    /// A `--map` argument: a file when it is one or looks like a path (a
    /// separator or an extension); a paper map's name (`map2`) is always the
    /// paper's map, compiled in, whatever the working directory holds (a
    /// name means the paper's contents: a `maps/map2.txt` that differs is
    /// said once and must be named as a path to be used); any other plain
    /// name is `maps/<name>.txt` below the working directory.
    pub fn from_arg(arg: &Path) -> Result<MapSource> {
        let name = arg.to_str().unwrap_or_default();
        // A path (a separator or an extension) is a file, read or failing as one.
        let plain = !name.is_empty() && !name.contains(['/', '\\', '.']);
        let in_maps = Path::new("maps").join(format!("{name}.txt"));
        if let Some((paper, text)) = PAPER_MAPS.iter().find(|(paper, _)| plain && *paper == name) {
            if let Ok(local) = crate::files::read_bounded(&in_maps, crate::files::MAX_MAP_BYTES, "")
                && local != text.as_bytes()
            {
                warn_once(format!(
                    "{} differs from the paper's {paper}; `{paper}` names the paper's map (pass ./{} for the file)",
                    in_maps.display(),
                    in_maps.display()
                ));
            }
            return Ok(MapSource::Paper(paper));
        }
        if std::fs::symlink_metadata(arg).is_ok() || !plain {
            return Ok(MapSource::File(arg.to_path_buf()));
        }
        if in_maps.is_file() {
            return Ok(MapSource::File(in_maps));
        }
        bail!(
            "map `{name}`: no such file, and not a paper map's name ({})",
            PAPER_MAPS.map(|(n, _)| n).join(", ")
        )
    }

    /// The name its per-map defaults and `[map.<name>]` tables go by: the
    /// file's stem, or the paper map's name.
    pub fn name(&self) -> String {
        match self {
            MapSource::File(path) => path.file_stem().and_then(|s| s.to_str()).unwrap_or("map").to_string(),
            MapSource::Paper(name) => name.to_string(),
            MapSource::Text { name, .. } => name.clone(),
        }
    }

    /// How messages and run records name it: the path as given, or the
    /// paper map's name.
    pub fn label(&self) -> String {
        match self {
            MapSource::File(path) => path.display().to_string(),
            MapSource::Paper(name) => name.to_string(),
            MapSource::Text { name, .. } => name.clone(),
        }
    }

    /// The map's bytes.
    pub fn bytes(&self) -> Result<Cow<'_, [u8]>> {
        match self {
            MapSource::File(path) => {
                crate::files::read_bounded(path, crate::files::MAX_MAP_BYTES, "map file ").map(Cow::Owned)
            }
            MapSource::Paper(name) => {
                let text = PAPER_MAPS.iter().find(|(n, _)| n == name).map_or("", |(_, t)| *t);
                Ok(Cow::Borrowed(text.as_bytes()))
            }
            MapSource::Text { text, .. } => Ok(Cow::Borrowed(text.as_bytes())),
        }
    }

    /// The parsed map; errors name the file (or map), line and column.
    pub fn grid(&self) -> Result<Grid> {
        match self {
            MapSource::File(path) => load_grid(path),
            MapSource::Paper(name) => Ok(Grid::parse_bytes(&self.bytes()?, &format!("maps/{name}.txt"))?),
            MapSource::Text { name, .. } => Ok(Grid::parse_bytes(&self.bytes()?, name)?),
        }
    }

    /// The path that stands for it in `[map.<name>]` lookups and defaults.
    fn stem_path(&self) -> PathBuf {
        PathBuf::from(format!("{}.txt", self.name()))
    }
}

/// One layer of environment settings: `[env]`-level keys, and where they
/// came from (for messages; empty when the caller names the source itself).
#[derive(Debug, Clone, PartialEq)]
pub struct EnvLayer {
    /// "configs/paper-fit.toml", "--reward", "keyword settings".
    pub origin: String,
    /// The keys, as an `[env]` table holds them.
    pub table: Table,
}

impl EnvLayer {
    /// A config file's `[env]` with its `[map.<name>]` for `map` merged on
    /// top; any other table of the file is refused.
    pub fn file(path: &Path, map: &MapSource) -> Result<EnvLayer> {
        let table = read_toml(path)?;
        if let Some(key) = table.keys().find(|k| *k != "env" && *k != "map") {
            bail!("{}: unknown table or key `{key}` (expected [env] or [map.<name>])", path.display());
        }
        // Every map's table is checked, not only this map's: a misspelt key
        // for another map would otherwise wait, unread, for that map's run.
        if let Some(Value::Table(maps)) = table.get("map") {
            for name in maps.keys().filter(|name| **name != map.name()) {
                let other = MapSource::Text { name: name.clone(), text: String::new() };
                let tables = env_tables(table.clone(), &other.stem_path())?;
                let mut merged = map_defaults(&other.stem_path())?;
                merge(&mut merged, tables);
                EnvConfig::deserialize(Value::Table(merged))
                    .map_err(|e| {
                        anyhow::anyhow!("{}: [map.{name}]: {}", path.display(), one_line(e.message()))
                    })?
                    .validate()
                    .with_context(|| format!("{}: [map.{name}]", path.display()))?;
            }
        }
        let table = env_tables(table, &map.stem_path()).with_context(|| path.display().to_string())?;
        Ok(EnvLayer { origin: path.display().to_string(), table })
    }

    /// Keys set by a flag or a caller.
    pub fn keys(origin: impl Into<String>, table: Table) -> EnvLayer {
        EnvLayer { origin: origin.into(), table }
    }

    /// One key (dotted for a nested table: `intruders.model`).
    pub fn key(origin: impl Into<String>, key: &str, value: Value) -> EnvLayer {
        let mut table = Table::new();
        let parts: Vec<&str> = key.split('.').collect();
        let mut node = &mut table;
        for part in &parts[..parts.len() - 1] {
            node = match node.entry(part.to_string()).or_insert_with(|| Value::Table(Table::new())) {
                Value::Table(t) => t,
                _ => unreachable!("just inserted a table"),
            };
        }
        node.insert(parts[parts.len() - 1].to_string(), value);
        EnvLayer::keys(origin, table)
    }
}

/// A map and the settings on top of its defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvSource {
    /// The map.
    pub map: MapSource,
    /// The layers, applied in order.
    pub layers: Vec<EnvLayer>,
}

impl EnvSource {
    /// The environment config: the map's defaults, then every layer;
    /// validated. An error names the first layer after which the config no
    /// longer resolves.
    pub fn resolve(&self) -> Result<EnvConfig> {
        let base = map_defaults(&self.map.stem_path())?;
        self.resolve_on(base, "configs/maps.toml").map(|(config, _)| config)
    }

    /// The config of `base` (a checkpoint's environment, say) with every
    /// layer on top, and the keys that differ from `base` with the layer
    /// that set each (`(key, origin)`, sorted by key).
    pub fn resolve_over(&self, base: &EnvConfig) -> Result<(EnvConfig, Vec<(String, String)>)> {
        let table = Table::try_from(base)?;
        let (config, _) = self.resolve_on(table.clone(), "the checkpoint's environment")?;
        let after = Table::try_from(&config)?;
        let changed = changed_keys(&table, &after)
            .into_iter()
            .map(|key| {
                let origin = self
                    .layers
                    .iter()
                    .rev()
                    .find(|layer| lookup(&layer.table, &key).is_some())
                    .map_or_else(|| "the command line".to_string(), |layer| layer.origin.clone());
                (key, origin)
            })
            .collect();
        Ok((config, changed))
    }

    /// The world: the map with the resolved config.
    pub fn world(&self) -> Result<Arc<World>> {
        let config = self.resolve()?;
        let grid = self.map.grid()?;
        Ok(Arc::new(World::new(grid, config).with_context(|| self.map.label())?))
    }

    fn resolve_on(&self, base: Table, base_origin: &str) -> Result<(EnvConfig, usize)> {
        let build = |n: usize| -> Result<EnvConfig> {
            let mut table = base.clone();
            for layer in &self.layers[..n] {
                merge(&mut table, layer.table.clone());
            }
            let config = EnvConfig::deserialize(Value::Table(table))
                .map_err(|e| anyhow::anyhow!("[env]: {}", one_line(e.message())))?;
            config.validate().context("[env]")?;
            Ok(config)
        };
        match build(self.layers.len()) {
            Ok(config) => Ok((config, self.layers.len())),
            Err(err) => {
                let culprit =
                    (0..=self.layers.len()).find(|&n| build(n).is_err()).unwrap_or(self.layers.len());
                let origin = if culprit == 0 { base_origin } else { &self.layers[culprit - 1].origin };
                if origin.is_empty() { Err(err) } else { Err(err.context(origin.to_string())) }
            }
        }
    }
}

fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_maps_resolve_by_name_from_any_directory() {
        let source = MapSource::from_arg(Path::new("map3")).unwrap();
        // Tests run in the crate's directory, which has no maps/.
        assert_eq!(source, MapSource::Paper("map3"));
        assert_eq!(EnvSource { map: source, layers: vec![] }.resolve().unwrap().horizon, 400);
        let err = MapSource::from_arg(Path::new("map9")).unwrap_err().to_string();
        assert!(err.contains("not a paper map's name (map1, map2, map3)"), "{err}");
    }

    #[test]
    fn map_text_errors_name_the_text() {
        let text = MapSource::Text { name: "<map text>".into(), text: "....\n.x..\n".into() };
        let err = text.grid().unwrap_err().to_string();
        assert!(err.starts_with("<map text>:2:2:"), "{err}");
    }

    #[test]
    fn layers_apply_in_order_and_errors_blame_the_layer() {
        let map = MapSource::Paper("map2");
        let horizon = |v: i64| EnvLayer::key(format!("horizon {v}"), "horizon", Value::Integer(v));
        let source = EnvSource { map: map.clone(), layers: vec![horizon(30), horizon(20)] };
        assert_eq!(source.resolve().unwrap().horizon, 20);
        let broken = EnvSource { map: map.clone(), layers: vec![horizon(30), horizon(0)] };
        let err = format!("{:#}", broken.resolve().unwrap_err());
        assert!(err.starts_with("horizon 0: [env]:"), "{err}");
        // A later layer may mend what an earlier one broke.
        assert!(EnvSource { map, layers: vec![horizon(0), horizon(10)] }.resolve().is_ok());
    }

    #[test]
    fn a_file_restating_a_value_changes_nothing() {
        let base: Table = map_defaults(Path::new("maps/map1.txt")).unwrap();
        let base = EnvConfig::deserialize(Value::Table(base)).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("fit.toml");
        std::fs::write(&file, "[env]\nintruder_count = 1\nlambda_horizon = 10000\n").unwrap();
        let map = MapSource::Paper("map1");
        let source = EnvSource { layers: vec![EnvLayer::file(&file, &map).unwrap()], map };
        let (config, changed) = source.resolve_over(&base).unwrap();
        assert_eq!(changed, vec![("lambda_horizon".to_string(), file.display().to_string())]);
        let (_, again) = source.resolve_over(&config).unwrap();
        assert!(again.is_empty(), "{again:?}");
    }

    #[test]
    fn a_config_file_with_other_tables_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("learner.toml");
        std::fs::write(&file, "[env]\nhorizon = 5\n[train]\nlr = 0.1\n").unwrap();
        let err = EnvLayer::file(&file, &MapSource::Paper("map2")).unwrap_err().to_string();
        assert!(err.contains("unknown table or key `train`"), "{err}");
        std::fs::write(&file, "[env]\nhorizon = 5\n[map.map2]\nhorizon = 7\n").unwrap();
        assert_eq!(
            EnvLayer::file(&file, &MapSource::Paper("map2")).unwrap().table["horizon"].as_integer(),
            Some(7)
        );
    }
}
