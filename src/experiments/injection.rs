//! What an injection point presents to a force, at the start of a run (`coresim inject`): the effective
//! mass `Λ = (J·A⁻¹·Jᵀ)⁻¹` (Khatib 1987; the paper's "masses as perceived at the contact points"), with
//! every joint free (`A = M`) and as one tick of the step responds (`A = M + h·D + h²·K`, the servo and
//! the contacts holding), and how a steady force there redistributes onto each wheel's ground reaction.

use serde::Serialize;

use super::outcome::{ExperimentError, run_for};
use crate::dynamics::effective_mass;
use crate::math::{DMat3, DVec3};
use crate::model::ForcePoint;
use crate::runtime::{ForceSource, Prepared, Push, ScriptedPush};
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
    /// Λ as one tick of the step responds (servo and contacts holding), kg, world axes (rows).
    pub effective_mass_tick_kg: [[f64; 3]; 3],
    /// Change of each wheel's ground reaction force (N, world) per newton of steady force at the point
    /// along world x, y and z: `grf_per_newton[axis][wheel]`, wheels in `wheels` order.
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
    point: ForcePoint,
    name: &str,
) -> Result<PointReport, ExperimentError> {
    let (model, start) = (&prepared.model, &prepared.start);
    let jac = point_jacobian(model, start, point);
    let nan = DMat3::from_cols_array(&[f64::NAN; 9]);
    let nv = model.tree.nv();
    let free = effective_mass(&mass_matrix(model, start), nv, &jac).unwrap_or(nan);
    let tick = effective_mass(&tick_matrix(model, start), nv, &jac).unwrap_or(nan);
    let ticks = (PROBE_S * f64::from(model.tick_rate_hz)).round() as u64;
    let (_, reference) = run_for(prepared, Vec::new(), ticks)?;
    let wheels = model.wheels.len();
    let mut grf_per_newton: [Vec<[f64; 3]>; 3] = std::array::from_fn(|_| vec![[0.0; 3]; wheels]);
    for (axis, out) in grf_per_newton.iter_mut().enumerate() {
        let push = Push {
            point,
            force_n: DVec3::AXES[axis] * PROBE_N,
            start_s: 0.0,
            ramp_s: 0.0,
        };
        let probe: Vec<Box<dyn ForceSource>> = vec![Box::new(ScriptedPush(push))];
        let (_, pushed) = run_for(prepared, probe, ticks)?;
        for w in 0..wheels {
            let d = pushed.snapshot.wheels[w].force - reference.snapshot.wheels[w].force;
            out[w] = (d / PROBE_N).to_array();
        }
    }
    Ok(PointReport {
        name: name.to_string(),
        position_m: point_position(model, start, point).to_array(),
        effective_mass_free_kg: rows(free),
        effective_mass_tick_kg: rows(tick),
        grf_per_newton,
        wheels: model.layout.wheel_names.clone(),
    })
}
