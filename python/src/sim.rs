//! `coresim.Sim`: a scenario prepared as the command line prepares it (its `--set` edits, the settled
//! start, its pushes and tool), stepped from Python, with loads Python holds on it (`apply`).

use std::path::PathBuf;
use std::sync::{Arc, Mutex, MutexGuard};

use coresim_core::math::DVec3;
use coresim_core::model::{LoadPoint, Model, plausibility};
use coresim_core::runtime::{CsvRecorder, ForceSource, prepare, tick_once};
use coresim_core::scenario;
use coresim_core::sim::{ExternalLoad, State};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::set_flags;
use crate::errors;
use crate::held::Held;
use crate::record::{columns, scratch_csv};

/// A scenario being simulated, tick by tick.
///
/// Load one with `Sim.load(path, set={...})`; `step(n)` advances it (the GIL released meanwhile),
/// `snapshot()` reads the last tick, `apply(point, force, torque)` holds a load on it, `run(duration)`
/// steps and returns every tick's record as columns.
#[pyclass(module = "coresim", frozen)]
pub struct Sim {
    inner: Mutex<Inner>,
}

struct Inner {
    model: Arc<Model>,
    state: State,
    /// The scenario's sources (its pushes, its tool), then the held loads (last).
    sources: Vec<Box<dyn ForceSource>>,
    held: Held,
}

impl Inner {
    /// `n` ticks, calling `each` after every one.
    fn advance(
        &mut self,
        n: u64,
        mut each: impl FnMut(&State) -> std::io::Result<()>,
    ) -> PyResult<()> {
        for _ in 0..n {
            tick_once(&self.model, &mut self.state, &mut self.sources).map_err(errors::runtime)?;
            each(&self.state).map_err(|e| PyRuntimeError::new_err(format!("recording: {e}")))?;
        }
        Ok(())
    }

    /// `--push-at`'s names: tool (its tip), chassis (its centre of mass) or a wheel (its centre).
    fn point(&self, name: &str) -> PyResult<LoadPoint> {
        let wheels = &self.model.layout.wheel_names;
        Ok(match name {
            "tool" => LoadPoint::ToolTip,
            "chassis" => LoadPoint::Chassis,
            w => match wheels.iter().position(|n| n == w) {
                // The wheel's centre: its body's origin, as `--push-at` names it.
                Some(i) => LoadPoint::Body {
                    body: self.model.layout.wheel_bodies[i],
                    offset_m: DVec3::ZERO,
                },
                None => {
                    return Err(PyValueError::new_err(format!(
                        "point {w:?}: expected tool, chassis or one of the rover's wheels, {}",
                        wheels.join(", ")
                    )));
                }
            },
        })
    }
}

fn vector(name: &str, v: [f64; 3]) -> PyResult<DVec3> {
    let x = DVec3::from_array(v);
    if !x.is_finite() {
        return Err(PyValueError::new_err(format!("{name} {v:?}: not finite")));
    }
    Ok(x)
}

impl Sim {
    fn lock(&self) -> MutexGuard<'_, Inner> {
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[pymethods]
impl Sim {
    /// Reads the scenario file at `path` with the `set` edits (field paths as the command line's
    /// `--set PATH=VALUE`: `{"friction.static_mu": 0.6}`), compiles and settles it, as `coresim run`
    /// does. A scenario error raises `ValueError` naming the file and the field.
    #[staticmethod]
    #[pyo3(signature = (path, set = None))]
    fn load(py: Python<'_>, path: PathBuf, set: Option<&Bound<'_, PyDict>>) -> PyResult<Sim> {
        let sets = set_flags(set)?;
        let inner = py.detach(|| -> Result<Inner, PyErr> {
            let s = scenario::set::load_with(&path, &sets).map_err(errors::value)?;
            let p = prepare(&s, &path.display().to_string()).map_err(errors::value)?;
            let mut sources = p.script.sources().map_err(errors::value)?;
            sources.push(Box::new(Held::default()));
            Ok(Inner {
                model: Arc::new(p.model),
                state: p.start,
                sources,
                held: Held::default(),
            })
        })?;
        Ok(Sim {
            inner: Mutex::new(inner),
        })
    }

    /// Advances `n` ticks (the GIL released meanwhile). A refused load or a divergence raises
    /// `RuntimeError`; the ticks before it stay taken.
    #[pyo3(signature = (n = 1))]
    fn step(&self, py: Python<'_>, n: u64) -> PyResult<()> {
        py.detach(|| self.lock().advance(n, |_| Ok(())))
    }

    /// The last tick's snapshot as a dict of numpy arrays (see docs/python.md for the keys).
    fn snapshot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::snapshot::to_dict(py, &self.lock().state.snapshot)
    }

    /// The run's first break-away, slip and tip so far: each `None` or a dict with `tick`, `time_s`,
    /// `wheel` and `applied_force_n`.
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = self.lock();
        crate::snapshot::events(py, &g.model, &g.state.events)
    }

    /// Holds a force (N, world) and torque (N·m, world) at `point` — `tool` (the tool tip),
    /// `chassis` (its centre of mass) or a wheel name (its centre) — on every tick from the next
    /// until it is set again; zeros remove it. Acts beside the scenario's own pushes and tool.
    #[pyo3(signature = (point, force, torque = [0.0; 3]))]
    fn apply(&self, point: &str, force: [f64; 3], torque: [f64; 3]) -> PyResult<()> {
        let mut g = self.lock();
        let load = ExternalLoad {
            point: g.point(point)?,
            force: vector("force", force)?,
            torque: vector("torque", torque)?,
        };
        g.held.set(load);
        let held = Box::new(g.held.clone());
        *g.sources.last_mut().expect("the held loads are last") = held;
        Ok(())
    }

    /// Steps `duration` s and returns every tick's record as a dict of columns, exactly the CSV of
    /// `coresim run --record` (pandas: `pandas.DataFrame(sim.run(1.0))`).
    fn run<'py>(&self, py: Python<'py>, duration: f64) -> PyResult<Bound<'py, PyDict>> {
        let path = scratch_csv();
        let text = py.detach(|| -> PyResult<String> {
            let mut g = self.lock();
            let ticks =
                plausibility::run_ticks(duration, g.model.tick_rate_hz).map_err(|reason| {
                    PyValueError::new_err(format!("duration {duration}: {reason}"))
                })?;
            let io =
                |e: std::io::Error| PyRuntimeError::new_err(format!("{}: {e}", path.display()));
            let mut rec = CsvRecorder::create(&path, g.model.clone()).map_err(io)?;
            g.advance(ticks, |s| rec.write(&s.snapshot))?;
            rec.finish().map_err(io)?;
            let text = std::fs::read_to_string(&path).map_err(io)?;
            std::fs::remove_file(&path).map_err(io)?;
            Ok(text)
        })?;
        columns(py, &text)
    }

    /// Ticks taken since the settled start.
    #[getter]
    fn tick(&self) -> u64 {
        self.lock().state.tick
    }

    /// The tick's length, s.
    #[getter]
    fn dt_s(&self) -> f64 {
        self.lock().model.dt_s
    }

    /// The rover's total mass, kg.
    #[getter]
    fn mass_kg(&self) -> f64 {
        self.lock().model.mass_kg()
    }

    /// The rover's weight, N (mass times gravity's magnitude).
    #[getter]
    fn weight_n(&self) -> f64 {
        self.lock().model.weight_n()
    }

    /// The wheels, in the order of the snapshot's per-wheel rows.
    #[getter]
    fn wheel_names(&self) -> Vec<String> {
        self.lock().model.layout.wheel_names.clone()
    }

    /// The arm joints, base to tool (the snapshot's `joint_*` order).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        let g = self.lock();
        let l = &g.model.layout;
        l.joint_names[l.arm.first_dof..].to_vec()
    }

    /// The suspension joints (the snapshot's `suspension_*` order).
    #[getter]
    fn suspension_names(&self) -> Vec<String> {
        let g = self.lock();
        let l = &g.model.layout;
        l.joint_names[..l.arm.first_dof].to_vec()
    }

    /// The bodies, chassis first (the snapshot's `body_*` rows).
    #[getter]
    fn body_names(&self) -> Vec<String> {
        self.lock()
            .model
            .bodies
            .iter()
            .map(|b| b.name.clone())
            .collect()
    }
}
