//! `mvpm._native`: the Python extension behind the `mvpm` package.
//!
//! Three things cross the boundary and nothing else: an [`env_grid::Env`]
//! (`Env`), an [`env_grid::EnvBatch`] (`VecEnv`) and a
//! [`mvpm_policy::Policy`] (`Actor`, which the Python `Planner` and `Policy`
//! wrap). Maps, configs and checkpoints are loaded by the runner's own
//! functions, so a map or a setting means in Python exactly what it means to
//! `mvpm` on the command line, and a bad one fails with the same message (as
//! a `ValueError`).
//!
//! Arrays handed to Python are fresh numpy arrays: one copy out of the
//! environment's buffers per call, never written again, so a trainer may keep
//! them. `VecEnv.step` steps every environment with the GIL released.

#![deny(unsafe_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use env_grid::{Action, EnvBatch, EnvConfig, Grid, N_ACTIONS, World};
use mvpm_policy::{Algorithm, Policy};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::Deserialize;
use toml::{Table, Value};

/// The paper's maps, compiled in so `Env("map2")` works from any directory.
const PAPER_MAPS: [(&str, &str); 3] = [
    ("map1", include_str!("../../maps/map1.txt")),
    ("map2", include_str!("../../maps/map2.txt")),
    ("map3", include_str!("../../maps/map3.txt")),
];

fn value_error(err: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(err.to_string())
}

fn anyhow_error(err: anyhow::Error) -> PyErr {
    PyValueError::new_err(format!("{err:#}").replace('\n', " "))
}

/// A map argument: a paper map's name, a path, map text, or a 2-D array
/// whose non-zero entries are obstacles. Returns the grid and the path whose
/// file name picks the per-map defaults of `configs/maps.toml`.
fn load_map(map: &Bound<'_, PyAny>) -> PyResult<(Grid, PathBuf, String)> {
    if let Ok(text) = map.extract::<String>() {
        if let Some((name, text)) = PAPER_MAPS.iter().find(|(name, _)| *name == text) {
            let grid = Grid::parse(text, &format!("maps/{name}.txt")).map_err(value_error)?;
            return Ok((grid, PathBuf::from(format!("{name}.txt")), name.to_string()));
        }
        if text.contains('\n') {
            let grid = Grid::parse(&text, "<map text>").map_err(value_error)?;
            return Ok((grid, PathBuf::from("<map text>"), "<map text>".into()));
        }
        let path = PathBuf::from(&text);
        let grid = runner::config::load_grid(&path).map_err(anyhow_error)?;
        return Ok((grid, path, text));
    }
    if let Ok(path) = map.extract::<PathBuf>() {
        let grid = runner::config::load_grid(&path).map_err(anyhow_error)?;
        let name = path.display().to_string();
        return Ok((grid, path, name));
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
        return Ok((grid, PathBuf::from("<grid>"), "<grid>".into()));
    }
    Err(PyValueError::new_err(
        "map: expected a paper map's name (map1, map2, map3), a path, map text or a 2-D obstacle array",
    ))
}

/// A Python value as TOML: bools, ints, floats, strings, lists and dicts.
fn to_toml(key: &str, value: &Bound<'_, PyAny>) -> PyResult<Value> {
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

/// The environment config for `map_path`: the map's defaults, then the
/// `[env]` of `config` (a TOML file), then the keyword settings, each a key
/// of the `[env]` table (`intruders` may be a model's name alone).
fn env_config(
    map_path: &Path,
    config: Option<PathBuf>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<EnvConfig> {
    let mut table = runner::config::map_defaults(map_path).map_err(anyhow_error)?;
    let mut origin = "keyword settings".to_string();
    if let Some(file) = &config {
        let mut file_table = runner::config::read_toml(file).map_err(anyhow_error)?;
        // A profile may hold learner tables too; only the environment's apply.
        file_table.retain(|k, _| k == "env" || k == "map");
        let overrides = runner::config::env_tables(file_table, map_path)
            .map_err(|e| anyhow_error(e.context(file.display().to_string())))?;
        runner::config::merge(&mut table, overrides);
        origin = format!("{} and the keyword settings", file.display());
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
        runner::config::merge(&mut table, overrides);
    }
    let config = EnvConfig::deserialize(Value::Table(table)).map_err(|e| {
        PyValueError::new_err(format!(
            "{origin}: {}",
            e.message().split_whitespace().collect::<Vec<_>>().join(" ")
        ))
    })?;
    config.validate().map_err(|e| PyValueError::new_err(format!("{origin}: {e}")))?;
    Ok(config)
}

fn world(
    map: &Bound<'_, PyAny>,
    config: Option<PathBuf>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<(Arc<World>, String)> {
    let (grid, path, name) = load_map(map)?;
    let config = env_config(&path, config, settings)?;
    let world = World::new(grid, config).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    Ok((Arc::new(world), name))
}

/// Actions from any integer array or sequence, `expected` of them, checked
/// to be action indices.
fn actions_from(actions: &Bound<'_, PyAny>, expected: usize, out: &mut Vec<u8>) -> PyResult<()> {
    out.clear();
    macro_rules! try_dtype {
        ($($t:ty),*) => {$(
            if let Ok(array) = actions.extract::<PyReadonlyArrayDyn<'_, $t>>() {
                let view = array.as_array();
                if view.len() != expected {
                    return Err(PyValueError::new_err(format!(
                        "actions: expected {expected} of them, got shape {:?}", view.shape()
                    )));
                }
                for &a in view.iter() {
                    #[allow(irrefutable_let_patterns, clippy::unnecessary_fallible_conversions)]
                    let index = u8::try_from(a).ok().filter(|&i| usize::from(i) < N_ACTIONS);
                    out.push(index.ok_or_else(|| PyValueError::new_err(format!(
                        "actions: {a} is not an action index (0-{})", N_ACTIONS - 1
                    )))?);
                }
                return Ok(());
            }
        )*};
    }
    try_dtype!(i64, i32, u8, i8, u16, i16, u32, u64);
    let numpy = actions.py().import("numpy")?;
    let array = numpy
        .call_method1("asarray", (actions,))
        .map_err(|_| PyValueError::new_err("actions: expected an integer array or sequence"))?;
    if array.getattr("dtype")?.getattr("kind")?.extract::<String>()? != "i" {
        return Err(PyValueError::new_err(format!("actions: expected integers, got {}", actions.repr()?)));
    }
    let array = array.call_method1("astype", ("int64",))?;
    let array: PyReadonlyArrayDyn<'_, i64> = array.extract()?;
    if array.len() != expected {
        return Err(PyValueError::new_err(format!(
            "actions: expected {expected} of them, got shape {:?}",
            array.shape()
        )));
    }
    for &a in array.as_array().iter() {
        let index = u8::try_from(a).ok().filter(|&i| usize::from(i) < N_ACTIONS);
        out.push(index.ok_or_else(|| {
            PyValueError::new_err(format!("actions: {a} is not an action index (0-{})", N_ACTIONS - 1))
        })?);
    }
    Ok(())
}

fn json_to_py<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::IntoPyObjectExt;
    Ok(match value {
        serde_json::Value::Null => py.None().into_bound(py),
        serde_json::Value::Bool(b) => b.into_bound_py_any(py)?,
        serde_json::Value::Number(n) => match n.as_i64() {
            Some(i) => i.into_bound_py_any(py)?,
            None => n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)?,
        },
        serde_json::Value::String(s) => s.into_bound_py_any(py)?,
        serde_json::Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any()
        }
        serde_json::Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, json_to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

fn metrics_dict<'py>(py: Python<'py>, env: &env_grid::Env) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(env.metrics()).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    json_to_py(py, &value)
}

/// `[id, row, col]` rows of intruders.
fn intruder_rows(env: &env_grid::Env) -> Vec<[i64; 3]> {
    let grid = env.world().grid();
    env.intruders()
        .iter()
        .map(|i| {
            let (row, col) = grid.position(i.cell);
            [i64::from(i.id), row as i64, col as i64]
        })
        .collect()
}

fn step_info<'py>(py: Python<'py>, env: &env_grid::Env) -> PyResult<Bound<'py, PyDict>> {
    let info = PyDict::new(py);
    let events = env.events();
    info.set_item("t", env.t())?;
    let spawned: Vec<[i64; 3]> =
        events.spawned.iter().map(|s| [i64::from(s.id), s.row as i64, s.col as i64]).collect();
    info.set_item("spawned", spawned)?;
    info.set_item("caught", events.caught.clone())?;
    info.set_item("left", events.left.clone())?;
    info.set_item("missed", events.missed.clone())?;
    Ok(info)
}

fn mask_array<'py>(py: Python<'py>, avail: &[u8], shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let bools: Vec<bool> = avail.iter().map(|&a| a != 0).collect();
    Ok(PyArray1::from_vec(py, bools).reshape(shape)?.into_any())
}

/// One MVPM environment (SPEC §3-§8) on a map.
///
/// `Env(map="map2", n_agents=6, seed=0, config=None, **settings)`: `map` is
/// a paper map's name, a path to a map file, map text or a 2-D obstacle
/// array; `config` a TOML file whose `[env]` applies (e.g.
/// `configs/paper-fit.toml`); every other keyword is a key of the `[env]`
/// table (`horizon`, `lambda_horizon`, `lambda_max`, `entropy`, `reward`,
/// `sensor_radius`, `occlusion`, `intruders`, `intruder_support`,
/// `intruder_spawn`, `intruder_count`, `spawn_in_view`, `observation`,
/// `state`), with dicts for tables.
#[pyclass(module = "mvpm._native", name = "Env")]
struct PyEnv {
    env: env_grid::Env,
    name: String,
    obs: Vec<f32>,
    state: Vec<f32>,
    avail: Vec<u8>,
    action_indices: Vec<u8>,
    actions: Vec<Action>,
    base_seed: u64,
    next_episode: u64,
    episode_seed: u64,
    /// Resets so far: a planner resets itself when this moves.
    resets: u64,
    /// Each agent's cell after reset and after every step, for `render`.
    paths: Vec<Vec<(usize, usize)>>,
}

impl PyEnv {
    fn do_reset(&mut self, seed: u64) {
        self.env.reset(seed);
        self.episode_seed = seed;
        self.resets += 1;
        self.paths = self.env.positions().map(|p| vec![p]).collect();
    }

    fn observations<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        self.env.write_observations(&mut self.obs).map_err(value_error)?;
        Ok(PyArray1::from_slice(py, &self.obs).reshape([self.env.n_agents(), self.env.obs_len()])?)
    }

    fn step_actions(&mut self) -> PyResult<env_grid::StepOutcome> {
        self.actions.clear();
        for &a in &self.action_indices {
            self.actions.push(Action::try_from(a).map_err(value_error)?);
        }
        let outcome = self.env.step(&self.actions).map_err(value_error)?;
        for (path, p) in self.paths.iter_mut().zip(self.env.positions()) {
            path.push(p);
        }
        Ok(outcome)
    }
}

#[pymethods]
impl PyEnv {
    #[new]
    #[pyo3(signature = (map = None, n_agents = 6, seed = 0, config = None, **settings))]
    fn new(
        py: Python<'_>,
        map: Option<&Bound<'_, PyAny>>,
        n_agents: usize,
        seed: u64,
        config: Option<PathBuf>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyEnv> {
        let default_map = "map2".into_pyobject(py)?.into_any();
        let (world, name) = world(map.unwrap_or(&default_map), config, settings)?;
        let env = env_grid::Env::new(world, n_agents)
            .map_err(|e| value_error(format!("n_agents {n_agents} on {name}: {e}")))?;
        let (obs_len, state_len) = (env.obs_len(), env.state_len());
        let mut py_env = PyEnv {
            obs: vec![0.0; n_agents * obs_len],
            state: vec![0.0; state_len],
            avail: vec![0; n_agents * N_ACTIONS],
            action_indices: Vec::with_capacity(n_agents),
            actions: Vec::with_capacity(n_agents),
            env,
            name,
            base_seed: seed,
            next_episode: 0,
            episode_seed: seed,
            resets: 0,
            paths: Vec::new(),
        };
        py_env.do_reset(seed);
        Ok(py_env)
    }

    /// Starts an episode and returns the first observations, `(n_agents,
    /// obs_len)` float32. With `seed`, episodes go on from it (`seed`,
    /// `seed + 1`, ...); without, from the previous seed's sequence, the first
    /// `reset()` after construction replaying the constructor's seed.
    #[pyo3(signature = (seed = None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        if let Some(seed) = seed {
            self.base_seed = seed;
            self.next_episode = 0;
        }
        let episode_seed = self.base_seed.wrapping_add(self.next_episode);
        self.next_episode += 1;
        self.do_reset(episode_seed);
        self.observations(py)
    }

    /// One step with one action index per agent (0 Stay, 1 Up, then
    /// clockwise to 8 UpLeft). Returns `(obs, rewards, team_reward, done,
    /// info)`: the agents' shares of the team reward, float32 `(n_agents,)`;
    /// `done` at the horizon T; `info` the step's intruder events.
    /// An unavailable action raises `ValueError` (SPEC §3).
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyArray2<f32>>, Bound<'py, PyArray1<f32>>, f64, bool, Bound<'py, PyDict>)> {
        let n_agents = self.env.n_agents();
        let mut indices = std::mem::take(&mut self.action_indices);
        let parsed = actions_from(actions, n_agents, &mut indices);
        self.action_indices = indices;
        parsed?;
        let outcome = self.step_actions()?;
        let rewards: Vec<f32> = self.env.agent_rewards().iter().map(|&r| r as f32).collect();
        Ok((
            self.observations(py)?,
            PyArray1::from_vec(py, rewards),
            outcome.team_reward,
            outcome.done,
            step_info(py, &self.env)?,
        ))
    }

    /// The current observations, `(n_agents, obs_len)` float32.
    fn observations_now<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        self.observations(py)
    }

    /// The global state for a centralised critic or mixer, `(state_len,)` float32.
    fn state<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        self.env.write_state(&mut self.state).map_err(value_error)?;
        Ok(PyArray1::from_slice(py, &self.state))
    }

    /// Which actions each agent may take now, `(n_agents, 9)` bool.
    fn action_masks<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.env.write_available(&mut self.avail).map_err(value_error)?;
        mask_array(py, &self.avail, &[self.env.n_agents(), N_ACTIONS])
    }

    /// λ of every cell, `(H, W)` float64 (0 on obstacles), a copy.
    fn lambda_map<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        numpy::IntoPyArray::into_pyarray(self.env.lambda_map(), py)
    }

    /// The entropy e(λ) of every cell, `(H, W)` float64, a copy.
    fn entropy_map<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        numpy::IntoPyArray::into_pyarray(self.env.entropy_map(), py)
    }

    /// The coverage state S_c, `(H, W)` float32 (1 seen or obstacle), a copy.
    fn coverage_map<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f32>> {
        numpy::IntoPyArray::into_pyarray(self.env.coverage_map().to_owned(), py)
    }

    /// The obstacle mask of the map, `(H, W)` bool.
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let grid = self.env.world().grid();
        let bools: Vec<bool> = grid.obstacles().to_vec();
        Ok(PyArray1::from_vec(py, bools).reshape([grid.height(), grid.width()])?.into_any())
    }

    /// Each agent's `(row, col)`, `(n_agents, 2)` int64.
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let flat: Vec<i64> = self.env.positions().flat_map(|(r, c)| [r as i64, c as i64]).collect();
        Ok(PyArray1::from_vec(py, flat).reshape([self.env.n_agents(), 2])?)
    }

    /// Live intruders as `[id, row, col]` rows.
    fn intruders(&self) -> Vec<[i64; 3]> {
        intruder_rows(&self.env)
    }

    /// The episode's metrics so far (SPEC §8), as `mvpm eval` reports them.
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        metrics_dict(py, &self.env)
    }

    /// Mean λ over free cells now.
    fn lambda_mean(&self) -> f64 {
        self.env.lambda_mean()
    }

    /// Σ e(λ) over free cells now.
    fn entropy_total(&self) -> f64 {
        self.env.entropy_total()
    }

    /// The trajectories picture of `mvpm render` for the episode so far, as
    /// `(height, width, 3)` uint8 RGB.
    fn render<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let grid = self.env.world().grid();
        let metrics = self.env.metrics();
        let caption = format!(
            "{}: {} agents, t = {} of {}, coverage {:.3}, reward {:.0}",
            self.name,
            self.env.n_agents(),
            self.env.t(),
            self.env.horizon(),
            metrics.coverage_rate,
            metrics.total_reward
        );
        let pixels = runner::plots::trajectories_rgb(grid, &self.paths, &caption).map_err(anyhow_error)?;
        let (width, height) = runner::plots::map_picture_size(grid);
        Ok(PyArray1::from_vec(py, pixels).reshape([height as usize, width as usize, 3])?)
    }

    /// The environment settings in effect, as the `[env]` table of a config.
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let value = serde_json::to_value(self.env.world().config())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        json_to_py(py, &value)
    }

    #[getter]
    fn n_agents(&self) -> usize {
        self.env.n_agents()
    }
    #[getter]
    fn obs_len(&self) -> usize {
        self.env.obs_len()
    }
    #[getter]
    fn state_len(&self) -> usize {
        self.env.state_len()
    }
    #[getter]
    fn horizon(&self) -> u32 {
        self.env.horizon()
    }
    #[getter]
    fn t(&self) -> u32 {
        self.env.t()
    }
    #[getter]
    fn done(&self) -> bool {
        self.env.is_done()
    }
    #[getter]
    fn height(&self) -> usize {
        self.env.world().grid().height()
    }
    #[getter]
    fn width(&self) -> usize {
        self.env.world().grid().width()
    }
    #[getter]
    fn n_free(&self) -> usize {
        self.env.world().grid().n_free()
    }
    /// The seed of the current episode.
    #[getter]
    fn seed(&self) -> u64 {
        self.episode_seed
    }
    #[getter]
    fn map_name(&self) -> &str {
        &self.name
    }

    fn __repr__(&self) -> String {
        format!(
            "Env(map={:?}, n_agents={}, horizon={}, t={}, seed={})",
            self.name,
            self.env.n_agents(),
            self.env.horizon(),
            self.env.t(),
            self.episode_seed
        )
    }
}

/// `n_envs` environments on one map, stepped together in Rust with the GIL
/// released, resetting themselves at the horizon.
///
/// `VecEnv(n_envs, map="map2", n_agents=6, seed=0, config=None, **settings)`
/// takes `Env`'s keywords. Episode e of environment k has seed
/// `seed + e * n_envs + k`.
#[pyclass(module = "mvpm._native", name = "VecEnv")]
struct PyVecEnv {
    batch: EnvBatch,
    buffers: env_grid::BatchBuffers,
    actions: Vec<u8>,
    seeds: Vec<u64>,
    base_seed: u64,
    next_episode: u64,
}

impl PyVecEnv {
    fn reset_batch(&mut self) -> PyResult<()> {
        let n_envs = self.batch.n_envs() as u64;
        let first = self.base_seed.wrapping_add(self.next_episode.wrapping_mul(n_envs));
        for (k, seed) in self.seeds.iter_mut().enumerate() {
            *seed = first.wrapping_add(k as u64);
        }
        self.next_episode += 1;
        self.batch.reset(&self.seeds, &mut self.buffers).map_err(value_error)
    }

    fn obs_array<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f32>>> {
        Ok(PyArray1::from_slice(py, &self.buffers.obs).reshape([
            self.batch.n_envs(),
            self.batch.n_agents(),
            self.batch.obs_len(),
        ])?)
    }
}

#[pymethods]
impl PyVecEnv {
    #[new]
    #[pyo3(signature = (n_envs, map = None, n_agents = 6, seed = 0, config = None, **settings))]
    fn new(
        py: Python<'_>,
        n_envs: usize,
        map: Option<&Bound<'_, PyAny>>,
        n_agents: usize,
        seed: u64,
        config: Option<PathBuf>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyVecEnv> {
        let default_map = "map2".into_pyobject(py)?.into_any();
        let (world, name) = world(map.unwrap_or(&default_map), config, settings)?;
        let batch = EnvBatch::new(world, n_agents, n_envs)
            .map_err(|e| value_error(format!("n_agents {n_agents} on {name}: {e}")))?;
        let buffers = batch.buffers();
        let mut vec_env = PyVecEnv {
            actions: Vec::with_capacity(n_envs * n_agents),
            seeds: vec![0; n_envs],
            batch,
            buffers,
            base_seed: seed,
            next_episode: 0,
        };
        vec_env.reset_batch()?;
        vec_env.next_episode = 0;
        Ok(vec_env)
    }

    /// Resets every environment; returns observations `(n_envs, n_agents, obs_len)`.
    #[pyo3(signature = (seed = None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> PyResult<Bound<'py, PyArray3<f32>>> {
        if let Some(seed) = seed {
            self.base_seed = seed;
            self.next_episode = 0;
        }
        self.reset_batch()?;
        self.obs_array(py)
    }

    /// Steps every environment with actions `(n_envs, n_agents)`; returns
    /// `(obs, rewards (n_envs, n_agents), team_rewards (n_envs,), dones
    /// (n_envs,), info)`. At the horizon the environments reset: `obs` is
    /// then the next episodes' first observations, `info["final_obs"]` and
    /// `info["final_action_masks"]` the last ones and `info["final_metrics"]`
    /// the finished episodes' metrics.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray3<f32>>,
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f32>>,
        Bound<'py, PyAny>,
        Bound<'py, PyDict>,
    )> {
        let (n_envs, n_agents) = (self.batch.n_envs(), self.batch.n_agents());
        let mut actions_buf = std::mem::take(&mut self.actions);
        let parsed = actions_from(actions, n_envs * n_agents, &mut actions_buf);
        self.actions = actions_buf;
        parsed?;
        let (batch, buffers, step_actions) = (&mut self.batch, &mut self.buffers, &self.actions);
        let done = py.detach(|| batch.step(step_actions, buffers)).map_err(value_error)?;
        let rewards = PyArray1::from_slice(py, &self.buffers.agent_rewards).reshape([n_envs, n_agents])?;
        let team = PyArray1::from_slice(py, &self.buffers.team_rewards);
        let info = PyDict::new(py);
        let obs = if done {
            info.set_item("final_obs", self.obs_array(py)?)?;
            info.set_item("final_action_masks", self.action_masks(py)?)?;
            let metrics = PyList::empty(py);
            for env in self.batch.envs() {
                metrics.append(metrics_dict(py, env)?)?;
            }
            info.set_item("final_metrics", metrics)?;
            let (batch, buffers, seeds) = (&mut self.batch, &mut self.buffers, &mut self.seeds);
            let n = n_envs as u64;
            let first = self.base_seed.wrapping_add(self.next_episode.wrapping_mul(n));
            for (k, seed) in seeds.iter_mut().enumerate() {
                *seed = first.wrapping_add(k as u64);
            }
            self.next_episode += 1;
            py.detach(|| batch.reset(seeds, buffers)).map_err(value_error)?;
            self.obs_array(py)?
        } else {
            self.obs_array(py)?
        };
        let dones = PyArray1::from_vec(py, vec![done; n_envs]).into_any();
        Ok((obs, rewards, team, dones, info))
    }

    /// Global states `(n_envs, state_len)` float32.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        Ok(PyArray1::from_slice(py, &self.buffers.state)
            .reshape([self.batch.n_envs(), self.batch.state_len()])?)
    }

    /// Available actions `(n_envs, n_agents, 9)` bool.
    fn action_masks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        mask_array(py, &self.buffers.avail, &[self.batch.n_envs(), self.batch.n_agents(), N_ACTIONS])
    }

    /// λ maps `(n_envs, H, W)` float64.
    fn lambda_map<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let maps: Vec<_> = self.batch.envs().iter().map(|e| e.lambda_map()).collect();
        let views: Vec<_> = maps.iter().map(|m| m.view()).collect();
        let stacked = ndarray::stack(ndarray::Axis(0), &views).map_err(value_error)?;
        Ok(numpy::IntoPyArray::into_pyarray(stacked, py))
    }

    /// Coverage states `(n_envs, H, W)` float32.
    fn coverage_map<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f32>>> {
        let views: Vec<_> = self.batch.envs().iter().map(|e| e.coverage_map()).collect();
        let stacked = ndarray::stack(ndarray::Axis(0), &views).map_err(value_error)?;
        Ok(numpy::IntoPyArray::into_pyarray(stacked, py))
    }

    /// Each environment's metrics so far.
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.batch.envs().iter().map(|e| metrics_dict(py, e)).collect()
    }

    /// The seeds of the current episodes.
    fn seeds(&self) -> Vec<u64> {
        self.seeds.clone()
    }

    #[getter]
    fn n_envs(&self) -> usize {
        self.batch.n_envs()
    }
    #[getter]
    fn n_agents(&self) -> usize {
        self.batch.n_agents()
    }
    #[getter]
    fn obs_len(&self) -> usize {
        self.batch.obs_len()
    }
    #[getter]
    fn state_len(&self) -> usize {
        self.batch.state_len()
    }
    #[getter]
    fn horizon(&self) -> u32 {
        self.batch.envs()[0].horizon()
    }
    #[getter]
    fn t(&self) -> u32 {
        self.batch.envs()[0].t()
    }

    fn __repr__(&self) -> String {
        format!("VecEnv(n_envs={}, n_agents={}, horizon={})", self.n_envs(), self.n_agents(), self.horizon())
    }
}

/// A policy acting on an `Env`: a classic planner or a trained network.
/// It starts an episode whenever its environment has been reset since it
/// last acted.
#[pyclass(module = "mvpm._native", name = "Actor", unsendable)]
struct PyActor {
    policy: Box<dyn Policy>,
    /// The environment and reset count it last acted on.
    last: Option<(usize, u64)>,
    actions: Vec<Action>,
    /// A learned policy's run directory.
    run_dir: Option<PathBuf>,
}

#[pymethods]
impl PyActor {
    /// A classic planner: `random`, `gbnn`, `darp`, `darp-cell` or `greedy`.
    #[staticmethod]
    fn classic(name: &str) -> PyResult<PyActor> {
        match name.parse::<Algorithm>().map_err(value_error)? {
            Algorithm::Classic(algorithm) => Ok(PyActor {
                policy: baselines_classic::policy(algorithm),
                last: None,
                actions: Vec::new(),
                run_dir: None,
            }),
            Algorithm::Learner(_) => Err(PyValueError::new_err(format!(
                "{name} is a learner: load a trained run with mvpm.Policy.load(run_dir)"
            ))),
        }
    }

    /// The latest checkpoint of a `mvpm train` run directory. Returns the
    /// actor, and the map, agent count and environment settings the run
    /// trained on.
    #[staticmethod]
    #[pyo3(signature = (run_dir, map = None))]
    fn learned<'py>(
        py: Python<'py>,
        run_dir: PathBuf,
        map: Option<PathBuf>,
    ) -> PyResult<(PyActor, String, usize, Bound<'py, PyAny>)> {
        let run = runner::train::ResolvedRun::load(&run_dir).map_err(anyhow_error)?;
        let map = map.unwrap_or_else(|| PathBuf::from(&run.run.map));
        let args = runner::args::EnvArgs::for_map(map.clone(), run.run.n_agents);
        let built = runner::policies::build(&args, Algorithm::Learner(run.learner.algo), Some(&run_dir))
            .map_err(anyhow_error)?;
        let settings = serde_json::to_value(built.env.world().config())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok((
            PyActor { policy: built.policy, last: None, actions: Vec::new(), run_dir: Some(run_dir) },
            map.display().to_string(),
            run.run.n_agents,
            json_to_py(py, &settings)?,
        ))
    }

    /// One action per agent for `env`'s current state, `(n_agents,)` int64.
    fn act<'py>(&mut self, py: Python<'py>, env: &Bound<'py, PyEnv>) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let env_ref = env.borrow();
        let key = (env.as_ptr() as usize, env_ref.resets);
        if self.last != Some(key) {
            self.policy.reset(&env_ref.env, env_ref.episode_seed);
            self.last = Some(key);
        }
        self.actions.clear();
        self.actions.resize(env_ref.env.n_agents(), Action::Stay);
        self.policy.act(&env_ref.env, &mut self.actions).map_err(value_error)?;
        let indices: Vec<i64> = self.actions.iter().map(|a| i64::from(a.index())).collect();
        Ok(PyArray1::from_vec(py, indices))
    }

    #[getter]
    fn name(&self) -> &'static str {
        self.policy.name()
    }

    fn __repr__(&self) -> String {
        match &self.run_dir {
            Some(dir) => format!("Policy({}, run_dir={:?})", self.policy.name(), dir.display().to_string()),
            None => format!("Planner({:?})", self.policy.name()),
        }
    }
}

/// The paper maps' names.
#[pyfunction]
fn paper_maps() -> Vec<&'static str> {
    PAPER_MAPS.iter().map(|(name, _)| *name).collect()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyEnv>()?;
    m.add_class::<PyVecEnv>()?;
    m.add_class::<PyActor>()?;
    m.add_function(wrap_pyfunction!(paper_maps, m)?)?;
    m.add("N_ACTIONS", N_ACTIONS)?;
    Ok(())
}
