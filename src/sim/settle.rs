//! Finding the rover's resting configuration before a run.
//!
//! Braked wheels that touch down before the rocker-bogie has found its equilibrium lock internal
//! friction forces into the contacts (the wheels push against each other while the bogies turn). A real
//! rover is driven into place, which leaves none. So the initial state is found by letting the rover
//! settle on contacts with viscous friction only (`runtime::prepare` compiles that variant of the
//! scenario: no static or sliding friction, no soil), then putting it back where it was placed in the
//! terrain plane: sinkage, rocker and bogie angles and arm droop are at equilibrium, and the stick
//! springs start unloaded.

use super::{Configuration, Divergence, State, step};
use crate::model::Model;

/// Simulated settling time, s.
pub const SETTLE_S: f64 = 0.6;
/// Tangential damping while settling, N·s/m per wheel.
pub const SETTLE_DAMPING_NS_PER_M: f64 = 5.0e3;

/// The configuration `settling` (a frictionless, viscous variant of the plant) comes to rest in from its
/// placement, with any drift in the terrain plane undone. The divergence if the model cannot even stand
/// (bad masses or stiffnesses).
pub fn settle(settling: &Model) -> Result<Configuration, Divergence> {
    let mut state = State::new(settling);
    let ticks = (SETTLE_S * f64::from(settling.tick_rate_hz)).round() as u64;
    for _ in 0..ticks {
        step(settling, &mut state)?;
    }
    let n = settling.terrain.normal;
    let start = settling.placement.position;
    let moved = state.base.position - start;
    // Keep the motion along the normal (sinkage); undo any drift in the plane.
    Ok(Configuration {
        base: crate::math::Pose::new(start + n * n.dot(moved), state.base.rotation),
        q: state.q,
    })
}
