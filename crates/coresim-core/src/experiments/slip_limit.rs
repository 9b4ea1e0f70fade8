//! The polar slip limit: the force at the tool tip the braked rover holds in every horizontal direction,
//! simulated (the sweep's bisection over ramped-and-held pushes) and quasi-static (the limit analysis
//! over the wheel loads just below it), on the scenario's own ground — Coulomb friction or soil.

use glam::DVec2;

use super::outcome::{ExperimentError, run_for};
use super::pool::map_in_order;
use super::slip_boundary::{Failure, SearchError, held_force, quasi_static_limit};
use crate::math::DVec3;
use crate::model::TractionLaw;
use crate::runtime::Prepared;
use crate::sim::State;

/// The held force in one direction.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct DirectionLimit {
    /// Angle of the push from +x, counter-clockwise seen from above, deg (180: backward).
    pub angle_deg: f64,
    /// The push's unit direction, world x component.
    pub direction_x: f64,
    /// The push's unit direction, world y component (z is 0).
    pub direction_y: f64,
    /// The smallest force that fails (midpoint of the final bisection bracket), N.
    pub force_n: f64,
    /// Half-width of the final bracket, N.
    pub resolution_n: f64,
    /// How the rover fails at that force.
    pub failure: Failure,
    /// Quasi-static slip limit over the simulated wheel loads just below the failing force, N. Not
    /// defined for tip-over.
    pub quasi_static_n: Option<f64>,
}

/// Why a direction has no answer.
#[derive(Debug, thiserror::Error)]
#[error("{angle_deg}°: {source}")]
pub struct DirectionError {
    /// The direction's angle, deg.
    pub angle_deg: f64,
    #[source]
    pub source: SearchError,
}

/// The rover seen from above at its settled start (world x, y relative to the chassis centre of mass),
/// for plots.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Footprint {
    /// Wheel contact points (x, y), m.
    pub wheels: Vec<(f64, f64)>,
    /// Tool tip (x, y), m.
    pub tool_tip: (f64, f64),
    /// The chassis's forward axis, deg from +x, counter-clockwise seen from above.
    pub heading_deg: f64,
}

/// Angle of direction `k` of `n`, deg: `360·k/n` from +x, counter-clockwise seen from above.
pub fn angle_deg(k: usize, n: usize) -> f64 {
    360.0 * k as f64 / n as f64
}

/// The rover after its first tick from the settled start: where its wheels touch the ground.
fn first_tick(p: &Prepared) -> Result<State, ExperimentError> {
    Ok(run_for(p, Vec::new(), 1)?.1)
}

/// The top of the search, N: on Coulomb ground (no soil anywhere), 1.5·(μ_s·m·g + gravity's pull
/// along the ground), which on flat ground is the sweep's top to the last bit; on a soil, 1.5 × (the
/// soil's traction under the rover's weight shared equally by the wheels, each at its own contact's
/// ground, + the pull).
pub fn search_top_n(p: &Prepared) -> Result<f64, ExperimentError> {
    let m = &p.model;
    let normal = m.terrain.downhill.cross(m.terrain.across).normalize();
    let weight = m.gravity * m.mass_kg();
    let pull = (weight - normal * weight.dot(normal)).length();
    if matches!(m.traction, TractionLaw::Coulomb) && m.soil_map.regions.is_empty() {
        // Written as the sweep writes it, so a flat Coulomb search is the sweep's to the last bit.
        return Ok(1.5 * m.friction.static_mu * m.weight_n() + 1.5 * pull);
    }
    let pressing = weight.dot(normal).abs();
    let first = first_tick(p)?;
    let wheels = &first.snapshot.wheels;
    let share = pressing / wheels.len() as f64;
    let traction: f64 = wheels
        .iter()
        .map(|w| m.traction_at(w.point).limits(&m.friction, share).0)
        .sum();
    Ok(1.5 * (traction + pull))
}

/// The held force along the direction at `angle_deg`, searched over [0, `top_n`] N.
pub fn direction_limit(
    p: &Prepared,
    angle_deg: f64,
    top_n: f64,
    iterations: u32,
) -> Result<DirectionLimit, DirectionError> {
    let wrap = |source: SearchError| DirectionError { angle_deg, source };
    let a = angle_deg.to_radians();
    let direction = DVec3::new(a.cos(), a.sin(), 0.0);
    let (force_n, resolution_n, failure) =
        held_force(p, direction, top_n, iterations).map_err(wrap)?;
    let quasi_static_n = match failure {
        Failure::Slip => Some(
            quasi_static_limit(p, direction, (force_n - resolution_n).max(0.0))
                .map_err(|e| wrap(e.into()))?,
        ),
        Failure::Tip => None,
    };
    Ok(DirectionLimit {
        angle_deg,
        direction_x: direction.x,
        direction_y: direction.y,
        force_n,
        resolution_n,
        failure,
        quasi_static_n,
    })
}

/// The held force in `directions` equally spaced horizontal directions (see [`angle_deg`]), each
/// searched over [0, `top_n`] N ([`search_top_n`]), spread over `threads` worker threads, in direction
/// order; a direction that fails is reported as its error and does not stop the others. `done` is called
/// as directions finish.
pub fn polar_limit(
    p: &Prepared,
    top_n: f64,
    directions: usize,
    iterations: u32,
    threads: usize,
    done: impl Fn() + Sync,
) -> Vec<Result<DirectionLimit, DirectionError>> {
    let angles: Vec<f64> = (0..directions).map(|k| angle_deg(k, directions)).collect();
    map_in_order(
        &angles,
        threads,
        |&a| direction_limit(p, a, top_n, iterations),
        done,
    )
}

/// The settled rover's footprint, after its first tick.
pub fn footprint(p: &Prepared) -> Result<Footprint, ExperimentError> {
    let s = &first_tick(p)?;
    let centre = s.base.position;
    let flat = |x: DVec3| {
        let d = x - centre;
        (d.x, d.y)
    };
    let forward = s.base.rotation * DVec3::X;
    Ok(Footprint {
        wheels: s.snapshot.wheels.iter().map(|w| flat(w.point)).collect(),
        tool_tip: flat(s.snapshot.tool_tip),
        heading_deg: DVec2::new(forward.x, forward.y).to_angle().to_degrees(),
    })
}
