//! Values between Python and Rust: JSON records as dicts and lists, vectors as numpy arrays, a `set`
//! mapping as `--set` flags.

use coresim_core::math::DVec3;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;

/// A JSON value as the Python value `json.loads` would give.
pub fn json<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, json(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// A vector as a numpy array of 3.
pub fn vec3<'py>(py: Python<'py>, v: DVec3) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &v.to_array())
}

/// Rows of `width` numbers each as a numpy array of `rows.len() / width` × `width`.
pub fn rows<'py>(py: Python<'py>, flat: Vec<f64>, width: usize) -> Bound<'py, PyArray2<f64>> {
    let n = flat.len() / width;
    Array2::from_shape_vec((n, width), flat)
        .expect("whole rows")
        .into_pyarray(py)
}

/// A `set` mapping as `--set PATH=VALUE` flags: a string is RON text as given, a bool `true`/`false`,
/// a number its shortest round-trip form.
pub fn set_flags(set: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(set) = set else {
        return Ok(Vec::new());
    };
    set.iter()
        .map(|(k, v)| {
            let path: String = k.extract()?;
            let value = if let Ok(s) = v.extract::<String>() {
                s
            } else if let Ok(b) = v.extract::<bool>() {
                b.to_string()
            } else if let Ok(i) = v.extract::<i64>() {
                i.to_string()
            } else if let Ok(x) = v.extract::<f64>() {
                format!("{x:?}")
            } else {
                return Err(PyValueError::new_err(format!(
                    "set[{path:?}]: {} is not a RON value (give a string, a number or a bool)",
                    v.repr()?
                )));
            };
            Ok(format!("{path}={value}"))
        })
        .collect()
}
