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

mod actor;
mod convert;
mod env;
mod settings;
mod vec_env;

use env_grid::N_ACTIONS;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use actor::PyActor;
use env::PyEnv;
use settings::PAPER_MAPS;
use vec_env::PyVecEnv;

pub(crate) fn value_error(err: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(err.to_string())
}

pub(crate) fn anyhow_error(err: anyhow::Error) -> PyErr {
    PyValueError::new_err(format!("{err:#}").replace('\n', " "))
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
