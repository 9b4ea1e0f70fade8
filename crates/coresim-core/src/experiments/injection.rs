//! What an injection point presents to a force, at the start of a run (`coresim inject`): the effective
//! mass `Λ = (J·M⁻¹·Jᵀ)⁻¹` with every joint free (Khatib 1987; the paper's "masses as perceived at the
//! contact points"); the per-tick impedance `(J·A⁻¹·Jᵀ)⁻¹` with `A = M + h·D + h²·K`, what one tick of
//! the step responds with while the servo and the contacts hold — kg, but not a mass: it includes the
//! damping's `h·D` and the stiffness's `h²·K`, so at the chassis it exceeds the rover's mass; and how a
//! steady force there redistributes onto each wheel's ground reaction, measured from the start state
//! with the program's loads off (a probe of [`PROBE_N`] held [`PROBE_S`]), so it is the rover's own,
//! whatever the program does.

use serde::Serialize;

use super::outcome::{ExperimentError, run_for};
use crate::dynamics::effective_mass;
use crate::input::program::Program;
use crate::math::{DMat3, DVec3};
use crate::model::LoadPoint;
use crate::runtime::{ForceSource, Prepared, ProgramSource};
use crate::sim::probe::{mass_matrix, point_jacobian, point_position, tick_matrix};

/// Size of the steady probe force, N: small against the rover's weight, large against rounding.
pub const PROBE_N: f64 = 10.0;
/// How long the probe force is held before the ground reactions are read, s.
pub const PROBE_S: f64 = 1.0;

/// One injection point's report.
#[derive(Clone, Debug, Serialize)]
pub struct PointReport {
    /// The load's name (or names) that act there.
    pub name: String,
    /// World position at the start, m.
    pub position_m: [f64; 3],
    /// Λ with every joint free (no servo, no contacts), kg, world axes (rows).
    pub effective_mass_free_kg: [[f64; 3]; 3],
    /// The per-tick impedance `(J·A⁻¹·Jᵀ)⁻¹`, `A = M + h·D + h²·K` (servo and contacts holding), kg,
    /// world axes (rows): force over the velocity change one tick gives, times the tick; not a mass.
    pub tick_impedance_kg: [[f64; 3]; 3],
    /// Change of each wheel's ground reaction force (N, world) per newton of steady force at the point
    /// along world x, y and z, from the start with the program's loads off:
    /// `grf_per_newton[axis][wheel]`, wheels in `wheels` order.
    pub grf_per_newton: [Vec<[f64; 3]>; 3],
    /// The rover's wheel names.
    pub wheels: Vec<String>,
}

fn rows(m: DMat3) -> [[f64; 3]; 3] {
    m.transpose().to_cols_array_2d()
}

/// The report for `point` at `prepared`'s start; `name` labels it.
pub fn point_report(
    prepared: &Prepared,
    point: LoadPoint,
    name: &str,
) -> Result<PointReport, ExperimentError> {
    let (model, start) = (&prepared.model, &prepared.start);
    let jac = point_jacobian(model, start, point);
    let nan = DMat3::from_cols_array(&[f64::NAN; 9]);
    let nv = model.tree.nv();
    let free = effective_mass(&mass_matrix(model, start), nv, &jac).unwrap_or(nan);
    let tick = effective_mass(&tick_matrix(model, start), nv, &jac).unwrap_or(nan);
    let ticks = (PROBE_S * f64::from(model.tick_rate_hz)).round() as u64;
    // The rover's own redistribution: the program's loads off (the tool, part of the set-up, stays).
    let mut quiet = prepared.clone();
    quiet.script.program = Default::default();
    let (_, reference) = run_for(&quiet, Vec::new(), ticks)?;
    let wheels = model.wheels.len();
    let mut grf_per_newton: [Vec<[f64; 3]>; 3] = std::array::from_fn(|_| vec![[0.0; 3]; wheels]);
    for (axis, out) in grf_per_newton.iter_mut().enumerate() {
        let push = Program::ramp_hold(point, DVec3::AXES[axis] * PROBE_N, 0.0, 0.0);
        let probe: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
        let (_, pushed) = run_for(&quiet, probe, ticks)?;
        for w in 0..wheels {
            let d = pushed.snapshot.wheels[w].force - reference.snapshot.wheels[w].force;
            out[w] = (d / PROBE_N).to_array();
        }
    }
    Ok(PointReport {
        name: name.to_string(),
        position_m: point_position(model, start, point).to_array(),
        effective_mass_free_kg: rows(free),
        tick_impedance_kg: rows(tick),
        grf_per_newton,
        wheels: model.layout.wheel_names.clone(),
    })
}
