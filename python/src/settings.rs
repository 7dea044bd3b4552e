//! What an `Env(...)` call's arguments mean: the map (a paper map's name, a
//! path, text or an obstacle array) and the settings (the map's defaults,
//! then a config file's `[env]`, then the keywords), through the runner's
//! own loaders so every error reads as on the command line.

use std::path::PathBuf;
use std::sync::Arc;

use env_grid::{EnvConfig, Grid, World};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use runner::{EnvLayer, EnvSource, MapSource};
use toml::{Table, Value};

use crate::{anyhow_error, value_error};

/// The paper's maps, compiled in so `Env("map2")` works from any directory.
pub(crate) use runner::PAPER_MAPS;

/// A map argument: a paper map's name, a path, map text, or a 2-D array
/// whose non-zero entries are obstacles. Returns the grid, where it came
/// from (whose name picks the per-map defaults of `configs/maps.toml`) and
/// what messages call it.
pub(crate) fn load_map(map: &Bound<'_, PyAny>) -> PyResult<(Grid, MapSource, String)> {
    if let Ok(text) = map.extract::<String>() {
        let source = if let Some((name, _)) = PAPER_MAPS.iter().find(|(name, _)| *name == text) {
            MapSource::Paper(name)
        } else if text.contains('\n') {
            MapSource::Text { name: "<map text>".into(), text: text.clone() }
        } else {
            MapSource::File(PathBuf::from(&text))
        };
        let grid = source.grid().map_err(anyhow_error)?;
        let name = source.label();
        return Ok((grid, source, name));
    }
    if let Ok(path) = map.extract::<PathBuf>() {
        let source = MapSource::File(path);
        let grid = source.grid().map_err(anyhow_error)?;
        let name = source.label();
        return Ok((grid, source, name));
    }
    let array = map.getattr("__array__").is_ok().then(|| {
        let numpy = map.py().import("numpy")?;
        numpy.call_method1("asarray", (map,))?.call_method1("astype", ("bool",))
    });
    if let Some(array) = array {
        let array = array?;
        let array: PyReadonlyArrayDyn<'_, bool> = array.extract()?;
        let shape = array.shape().to_vec();
        if shape.len() != 2 {
            return Err(PyValueError::new_err(format!(
                "map: expected a 2-D obstacle array, got {} dimensions",
                shape.len()
            )));
        }
        let obstacle: Vec<bool> = array.as_array().iter().copied().collect();
        let grid = Grid::from_obstacles(shape[0], shape[1], obstacle, &[]).map_err(value_error)?;
        return Ok((grid, MapSource::Text { name: "<grid>".into(), text: String::new() }, "<grid>".into()));
    }
    Err(PyValueError::new_err(
        "map: expected a paper map's name (map1, map2, map3), a path, map text or a 2-D obstacle array",
    ))
}

/// A Python value as TOML: bools, ints, floats, strings, lists and dicts.
pub(crate) fn to_toml(key: &str, value: &Bound<'_, PyAny>) -> PyResult<Value> {
    if let Ok(b) = value.extract::<bool>()
        && value.is_instance_of::<pyo3::types::PyBool>()
    {
        return Ok(Value::Boolean(b));
    }
    if value.is_instance_of::<pyo3::types::PyInt>() {
        return Ok(Value::Integer(value.extract::<i64>()?));
    }
    if value.is_instance_of::<pyo3::types::PyFloat>() {
        return Ok(Value::Float(value.extract::<f64>()?));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(Value::String(s));
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        let mut table = Table::new();
        for (k, v) in dict.iter() {
            let k: String = k.extract()?;
            if !v.is_none() {
                table.insert(k.clone(), to_toml(&format!("{key}.{k}"), &v)?);
            }
        }
        return Ok(Value::Table(table));
    }
    if let Ok(list) = value.cast::<PyList>() {
        return list.iter().map(|v| to_toml(key, &v)).collect::<PyResult<Vec<_>>>().map(Value::Array);
    }
    // numpy scalars and anything else that converts.
    if let Ok(i) = value.extract::<i64>() {
        return Ok(Value::Integer(i));
    }
    if let Ok(f) = value.extract::<f64>() {
        return Ok(Value::Float(f));
    }
    Err(PyValueError::new_err(format!(
        "{key}: unsupported value {} (expected a bool, number, string, list or dict)",
        value.repr()?
    )))
}

/// The environment config for `map`: the map's defaults, then the `[env]`
/// (and `[map.<name>]`) of `config` (a TOML file; any other table is an
/// error, as on the command line), then the keyword settings, each a key
/// of the `[env]` table (`intruders` may be a model's name alone).
pub(crate) fn env_config(
    map: &MapSource,
    config: Option<PathBuf>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<EnvConfig> {
    let mut layers = Vec::new();
    if let Some(file) = &config {
        layers.push(EnvLayer::file(file, map).map_err(anyhow_error)?);
    }
    if let Some(settings) = settings {
        let mut overrides = Table::new();
        for (key, value) in settings.iter() {
            let key: String = key.extract()?;
            if value.is_none() {
                continue;
            }
            let value = match (key.as_str(), value.extract::<String>()) {
                ("intruders", Ok(model)) => {
                    let mut t = Table::new();
                    t.insert("model".into(), Value::String(model));
                    Value::Table(t)
                }
                _ => to_toml(&key, &value)?,
            };
            overrides.insert(key, value);
        }
        layers.push(EnvLayer::keys("keyword settings", overrides));
    }
    let source = EnvSource { map: map.clone(), layers };
    source.resolve().map_err(anyhow_error)
}

/// The world an `Env(map, ..., config, **settings)` call describes; no map
/// means the paper's map 2.
pub(crate) fn world(
    py: Python<'_>,
    map: Option<&Bound<'_, PyAny>>,
    config: Option<PathBuf>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<(Arc<World>, String)> {
    let (grid, source, name) = match map {
        Some(map) => load_map(map)?,
        None => load_map(&"map2".into_pyobject(py)?.into_any())?,
    };
    let config = env_config(&source, config, settings)?;
    let world = World::new(grid, config).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    Ok((Arc::new(world), name))
}
