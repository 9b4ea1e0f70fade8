//! Finding the rover's resting configuration before a run.
//!
//! Braked wheels that touch down before the rocker-bogie has found its equilibrium lock internal
//! friction forces into the contacts (the wheels push against each other while the bogies turn). A real
//! rover is driven into place, which leaves none. So the initial state is found by letting the rover
//! settle on contacts with viscous friction only (`runtime::prepare` compiles that variant of the
//! scenario: no static or sliding friction, no soil), then putting it back where it was placed in the
//! terrain plane (on a plane; elsewhere it starts where it settled): sinkage, rocker and bogie angles
//! and arm droop are at equilibrium, and the stick springs start unloaded.

use super::{Configuration, Divergence, State, step};
use crate::model::Model;

/// Simulated settling time, s.
pub const SETTLE_S: f64 = 0.6;
/// Longest settling on ground other than a plane, s: there the suspension articulates to fit the
/// ground, slowed by the settling damping, and settling goes on until the rover is at rest.
pub const SETTLE_MAX_S: f64 = 8.0;
/// Tangential damping while settling, N·s/m per wheel.
pub const SETTLE_DAMPING_NS_PER_M: f64 = 5.0e3;
/// At rest: every joint rate and the chassis's angular rate below this, rad/s ...
const REST_RATE_RADPS: f64 = 1e-4;
/// ... and its speed along the ground normal below this, m/s.
const REST_SPEED_MPS: f64 = 1e-5;

/// Whether the suspension, arm and chassis attitude have stopped moving (the chassis may still creep
/// along the ground on the settling's viscous contacts).
fn at_rest(model: &Model, state: &State) -> bool {
    let v = &state.v;
    let normal_speed = model
        .terrain
        .normal
        .dot(crate::math::DVec3::new(v[0], v[1], v[2]));
    normal_speed.abs() < REST_SPEED_MPS && v[3..].iter().all(|w| w.abs() < REST_RATE_RADPS)
}

/// The configuration `settling` (a frictionless, viscous variant of the plant) comes to rest in from its
/// placement, with any drift in the terrain plane undone on a plane. The divergence if the model cannot
/// even stand (bad masses or stiffnesses).
pub fn settle(settling: &Model) -> Result<Configuration, Divergence> {
    let mut state = State::new(settling);
    let plane = settling.terrain.is_bare_plane();
    let rate = f64::from(settling.tick_rate_hz);
    let (ticks, most) = (
        (SETTLE_S * rate).round() as u64,
        (SETTLE_MAX_S * rate).round() as u64,
    );
    for _ in 0..ticks {
        step(settling, &mut state)?;
    }
    while !plane && state.tick < most && !at_rest(settling, &state) {
        step(settling, &mut state)?;
    }
    let n = settling.terrain.normal;
    let start = settling.placement.position;
    let moved = state.base.position - start;
    // On a plane, keep the motion along the normal (sinkage) and undo any drift in the plane. On any
    // other ground the settled configuration fits only where it settled: keep it there.
    let position = if plane {
        start + n * n.dot(moved)
    } else {
        state.base.position
    };
    Ok(Configuration {
        base: crate::math::Pose::new(position, state.base.rotation),
        q: state.q,
    })
}
