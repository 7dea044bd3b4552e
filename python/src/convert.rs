//! Values across the boundary: actions in from any integer array or
//! sequence, metrics, events and masks out as Python objects.

use env_grid::N_ACTIONS;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Actions from any integer array or sequence, `expected` of them, checked
/// to be action indices.
pub(crate) fn actions_from(actions: &Bound<'_, PyAny>, expected: usize, out: &mut Vec<u8>) -> PyResult<()> {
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

pub(crate) fn json_to_py<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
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

pub(crate) fn metrics_dict<'py>(py: Python<'py>, env: &env_grid::Env) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(env.metrics()).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    json_to_py(py, &value)
}

pub(crate) fn step_info<'py>(py: Python<'py>, env: &env_grid::Env) -> PyResult<Bound<'py, PyDict>> {
    let info = PyDict::new(py);
    let events = env.events();
    info.set_item("t", env.t())?;
    info.set_item("spawned", runner::spawned(env))?;
    info.set_item("caught", events.caught.clone())?;
    info.set_item("left", events.left.clone())?;
    info.set_item("missed", events.missed.clone())?;
    Ok(info)
}

pub(crate) fn mask_array<'py>(py: Python<'py>, avail: &[u8], shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let bools: Vec<bool> = avail.iter().map(|&a| a != 0).collect();
    Ok(PyArray1::from_vec(py, bools).reshape(shape)?.into_any())
}
