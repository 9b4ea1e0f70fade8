//! One physics tick, as a list of stages (see [`super::stage`]).
//!
//! Integration is linearly-implicit Euler: every stiff force — normal contact, sticking friction, the
//! arm's servo — is linearised about the current state and moved to the left-hand side,
//! `(M + h·Σ(c + h·k)·JᵀJ)·v⁺ = M·v + h·f₀`, so the step is stable for any stiffness and the stick state
//! is a true spring rather than a velocity constraint. Positions then advance with `v⁺`
//! (semi-implicit). The tick publishes the configuration at its start together with the velocities and
//! forces that act over it.

use super::divergence::Divergence;
use super::stage::{
    actuate, applied_loads, arm_ground, assemble, contacts, integrate, limits, publish,
    rock_contact, rock_update, solve, update,
};
use super::state::State;
use crate::model::Model;

/// Advances `state` by one tick of `model`. Allocates nothing.
pub fn step(model: &Model, state: &mut State) -> Result<(), Divergence> {
    assemble(model, state); //      kinematics, M, bias, gravity           (mj_fwdPosition/Velocity)
    actuate(model, state); //       the arm controller's command           (control, fwdActuation)
    contacts(model, state)?; //     terrain query, contact springs         (fwdConstraint, implicit)
    rock_contact(model, state); //  tool tip in the rock face              (fwdConstraint, implicit)
    limits(model, state); //        joint stops, rate brakes               (fwdConstraint, implicit)
    arm_ground(model, state); //    arm links against the ground           (fwdConstraint, implicit)
    applied_loads(model, state); // external wrenches, generalised forces  (xfrc/qfrc_applied)
    solve(model, state)?; //        (M + hD + h²K)·v⁺ = M·v + h·f₀         (fwdAcceleration)
    update(model, state); //        contact forces at v⁺, friction, events
    rock_update(model, state); //   the rock's force at v⁺, its friction
    publish(model, state); //       the snapshot
    integrate(model, state); //     q, base ← v⁺
    Ok(())
}
