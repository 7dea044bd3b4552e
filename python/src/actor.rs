//! `Actor`: any `Policy` acting on an `Env` (the Python `Planner` and `Policy`).

use std::path::PathBuf;

use env_grid::Action;
use mvpm_policy::{Algorithm, Policy};
use numpy::PyArray1;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

use crate::convert::json_to_py;
use crate::env::PyEnv;
use crate::{anyhow_error, value_error};

/// A policy acting on an `Env`: a classic planner or a trained network.
/// It starts an episode whenever its environment has been reset since it
/// last acted.
#[pyclass(module = "mvpm._native", name = "Actor", unsendable)]
pub(crate) struct PyActor {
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
    /// trained on (or `map` and `n_agents`, where given: a team of the
    /// universal layout acts on any map with any team size). With
    /// `split_decisions`, a KAN agent decides as training acts
    /// (`mvpm eval --split-decisions`).
    #[staticmethod]
    #[pyo3(signature = (run_dir, map = None, n_agents = None, split_decisions = false))]
    fn learned<'py>(
        py: Python<'py>,
        run_dir: PathBuf,
        map: Option<PathBuf>,
        n_agents: Option<usize>,
        split_decisions: bool,
    ) -> PyResult<(PyActor, String, usize, Bound<'py, PyAny>)> {
        let run = runner::ResolvedRun::load(&run_dir).map_err(anyhow_error)?;
        // The map the run kept (the one it trained on, from any working
        // directory), else the path it was given.
        let kept = run_dir.join(runner::MAP_FILE);
        let map = map.unwrap_or_else(|| if kept.exists() { kept } else { PathBuf::from(&run.run.map) });
        let n_agents = n_agents.unwrap_or(run.run.n_agents);
        let args = runner::EnvArgs::for_map(map.clone(), n_agents);
        let built = runner::build_policy_with(
            &args,
            Algorithm::Learner(run.learner.algo),
            Some(&run_dir),
            split_decisions,
        )
        .map_err(anyhow_error)?;
        let settings = serde_json::to_value(built.env.world().config())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok((
            PyActor { policy: built.policy, last: None, actions: Vec::new(), run_dir: Some(run_dir) },
            map.display().to_string(),
            n_agents,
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
