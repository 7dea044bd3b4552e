//! `mvpm.VecEnv`: an `EnvBatch` stepped with the GIL released.

use std::path::PathBuf;

use env_grid::{EnvBatch, N_ACTIONS};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{actions_from, mask_array, metrics_dict};
use crate::settings::world;
use crate::value_error;

/// `n_envs` environments on one map, stepped together in Rust with the GIL
/// released, resetting themselves at the horizon.
///
/// `VecEnv(n_envs, map="map2", n_agents=6, seed=0, config=None, **settings)`
/// takes `Env`'s keywords. Episode e of environment k has seed
/// `seed + e * n_envs + k`.
#[pyclass(module = "mvpm._native", name = "VecEnv")]
pub(crate) struct PyVecEnv {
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
        PyArray1::from_slice(py, &self.buffers.obs).reshape([
            self.batch.n_envs(),
            self.batch.n_agents(),
            self.batch.obs_len(),
        ])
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
        let (world, name) = world(py, map, config, settings)?;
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
            py.detach(|| self.reset_batch())?;
            self.obs_array(py)?
        } else {
            self.obs_array(py)?
        };
        let dones = PyArray1::from_vec(py, vec![done; n_envs]).into_any();
        Ok((obs, rewards, team, dones, info))
    }

    /// Global states `(n_envs, state_len)` float32.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        PyArray1::from_slice(py, &self.buffers.state).reshape([self.batch.n_envs(), self.batch.state_len()])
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
