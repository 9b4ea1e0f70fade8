//! The command line's experiments from Python: `sweep` (the slip boundary), `min_mass` and `study`,
//! each returning the records the command writes as JSON. The GIL is released while they run.

use std::path::PathBuf;

use coresim_core::experiments::min_mass::min_mass as search_min_mass;
use coresim_core::experiments::slip_boundary;
use coresim_core::experiments::study::{Plan, execute};
use coresim_core::math::DVec3;
use coresim_core::scenario;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::json;

use crate::convert::{json as to_py, set_flags};
use crate::errors;

/// Most bisection steps, as `coresim sweep --iterations` allows.
const MAX_ITERATIONS: u32 = 40;

/// Worker threads: `given`, or one per core.
fn threads(given: Option<usize>) -> PyResult<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match given {
        None => Ok(cores),
        Some(n) if n >= 1 => Ok(n),
        Some(n) => Err(PyValueError::new_err(format!(
            "threads {n}: must be at least 1"
        ))),
    }
}

/// The slip boundary, as `coresim sweep`: for each friction coefficient in `mu`, the bisected force
/// (N) along `direction` at the tool tip at which the rover fails, with the quasi-static limit and
/// μ·m·g. Returns one dict per μ in order (`mu`, `slip_force_n`, `resolution_n`, `failure`,
/// `quasi_static_n`, `mu_weight_n`); a μ without an answer has `mu` and `error` only.
#[pyfunction]
#[pyo3(signature = (
    scenario = PathBuf::from("assets/scenarios/rocky8_flat.ron"),
    mu = vec![0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8],
    direction = [-1.0, 0.0, 0.0],
    iterations = 10,
    threads = None,
    set = None,
))]
pub fn sweep<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    mu: Vec<f64>,
    direction: [f64; 3],
    iterations: u32,
    threads: Option<usize>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let sets = set_flags(set)?;
    if let Some(bad) = mu
        .iter()
        .find(|&&m| !(m.is_finite() && m > 0.0 && m <= coresim_core::model::MAX_MU))
    {
        return Err(PyValueError::new_err(format!(
            "mu {bad}: must be in (0, {}]",
            coresim_core::model::MAX_MU
        )));
    }
    let d = DVec3::from_array(direction);
    if !(d.is_finite() && d.z == 0.0 && d.length() > 0.0) {
        return Err(PyValueError::new_err(format!(
            "direction {direction:?}: must be horizontal and non-zero"
        )));
    }
    if !(1..=MAX_ITERATIONS).contains(&iterations) {
        return Err(PyValueError::new_err(format!(
            "iterations {iterations}: must be 1 to {MAX_ITERATIONS}"
        )));
    }
    let threads = self::threads(threads)?;
    let file = scenario.display().to_string();
    let results = py.detach(|| -> PyResult<_> {
        let s = scenario::set::load_with(&scenario, &sets).map_err(errors::value)?;
        let d = d.normalize();
        Ok(slip_boundary::sweep(
            &s,
            &file,
            &mu,
            d,
            iterations,
            threads,
            || {},
        ))
    })?;
    let records = PyList::empty(py);
    for (r, m) in results.iter().zip(&mu) {
        let value = match r {
            Ok(p) => serde_json::to_value(p).expect("points serialise"),
            Err(e) => json!({ "mu": m, "error": errors::chain(e) }),
        };
        records.append(to_py(py, &value)?)?;
    }
    Ok(records)
}

/// The lightest total rover mass (kg) that cores with the scenario's tool for its duration, as
/// `coresim min-mass`: a dict `mass_kg`, `resolution_kg`, `failure_below` (how it fails just below,
/// `None` when even the lightest rover holds) and `lightest_holds`.
#[pyfunction]
#[pyo3(signature = (scenario, max = 400.0, resolution = 0.5, set = None))]
pub fn min_mass<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    max: f64,
    resolution: f64,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let sets = set_flags(set)?;
    if !(max.is_finite() && max > 0.0) {
        return Err(PyValueError::new_err(format!("max {max}: must be > 0")));
    }
    let file = scenario.display().to_string();
    let answer = py.detach(|| -> PyResult<_> {
        let s = scenario::set::load_with(&scenario, &sets).map_err(errors::value)?;
        search_min_mass(&s, &file, max, resolution, || {}).map_err(errors::runtime)
    })?;
    to_py(
        py,
        &serde_json::to_value(&answer).expect("answers serialise"),
    )
}

/// A design study, as `coresim study PLAN --out OUT`: the plan's points run on `threads` workers into
/// `out` (default `out/study/<plan name>`; a rerun resumes), returned as one dict per point in design
/// order: `index`, each factor's value, each response column and `errors` (why a response is
/// missing). Writes `points.jsonl` and `study_meta.json`, not the command's tables and plots.
#[pyfunction]
#[pyo3(signature = (plan, out = None, threads = None, set = None))]
pub fn study<'py>(
    py: Python<'py>,
    plan: PathBuf,
    out: Option<PathBuf>,
    threads: Option<usize>,
    set: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let sets = set_flags(set)?;
    let threads = self::threads(threads)?;
    let out = out.unwrap_or_else(|| {
        let stem = plan
            .file_stem()
            .map_or("study".into(), |s| s.to_string_lossy().to_string());
        PathBuf::from("out/study").join(stem)
    });
    let done = py.detach(|| -> PyResult<_> {
        let plan = Plan::load(&plan, &sets).map_err(errors::value)?;
        execute::run(&plan, &out, None, threads, &|_, _| {}, &|| false).map_err(errors::runtime)
    })?;
    if !done.complete() {
        return Err(PyRuntimeError::new_err(format!(
            "study into {}: {} of {} points done",
            out.display(),
            done.records.len(),
            done.share
        )));
    }
    let records = PyList::empty(py);
    for r in &done.records {
        let row = PyDict::new(py);
        row.set_item("index", r.index)?;
        for (k, v) in r.factors.0.iter().chain(&r.responses.0) {
            row.set_item(k, to_py(py, v)?)?;
        }
        row.set_item("errors", &r.errors)?;
        records.append(row)?;
    }
    Ok(records)
}
