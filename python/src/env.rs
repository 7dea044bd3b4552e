//! `mvpm.Env`: one environment behind numpy arrays.

use std::path::PathBuf;

use env_grid::{Action, N_ACTIONS};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{actions_from, json_to_py, mask_array, metrics_dict, step_info};
use crate::settings::world;
use crate::{anyhow_error, value_error};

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
pub(crate) struct PyEnv {
    pub(crate) env: env_grid::Env,
    name: String,
    obs: Vec<f32>,
    state: Vec<f32>,
    avail: Vec<u8>,
    action_indices: Vec<u8>,
    actions: Vec<Action>,
    base_seed: u64,
    next_episode: u64,
    pub(crate) episode_seed: u64,
    /// Resets so far: a planner resets itself when this moves.
    pub(crate) resets: u64,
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
        PyArray1::from_slice(py, &self.obs).reshape([self.env.n_agents(), self.env.obs_len()])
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
        let (world, name) = world(py, map, config, settings)?;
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

    /// The coverage state S_c, `(H, W)` float32 (0 never seen, 0.5 a seen free
    /// cell, 1 a seen obstacle), a copy.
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
        PyArray1::from_vec(py, flat).reshape([self.env.n_agents(), 2])
    }

    /// Live intruders as `[id, row, col]` rows.
    fn intruders(&self) -> Vec<[u64; 3]> {
        runner::live_intruders(&self.env)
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
        let pixels = runner::trajectories_rgb(grid, &self.paths, &caption).map_err(anyhow_error)?;
        let (width, height) = runner::map_picture_size(grid);
        PyArray1::from_vec(py, pixels).reshape([height as usize, width as usize, 3])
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
