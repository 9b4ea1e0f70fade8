//! One physics tick, as a list of stages (see [`super::stage`]).
//!
//! Integration is linearly-implicit Euler: every stiff force — normal contact, sticking friction, the
//! arm's servo — is linearised about the current state and moved to the left-hand side,
//! `(M + h·Σ(c + h·k)·JᵀJ)·v⁺ = M·v + h·f₀`, so the step is stable for any stiffness and the stick state
//! is a true spring rather than a velocity constraint. Positions then advance with `v⁺`
//! (semi-implicit). The tick publishes the configuration at its start together with the velocities and
//! forces that act over it.

use super::divergence::Divergence;
use super::stage::{actuate, applied_loads, assemble, contacts, integrate, publish, solve, update};
use super::state::State;
use crate::model::Model;

/// Advances `state` by one tick of `model`. Allocates nothing.
pub fn step(model: &Model, state: &mut State) -> Result<(), Divergence> {
    assemble(model, state); //      kinematics, M, bias, gravity           (mj_fwdPosition/Velocity)
    actuate(model, state); //       the arm controller's command           (control, fwdActuation)
    contacts(model, state)?; //     terrain query, contact springs         (fwdConstraint, implicit)
    applied_loads(model, state); // external wrenches, generalised forces  (xfrc/qfrc_applied)
    solve(model, state)?; //        (M + hD + h²K)·v⁺ = M·v + h·f₀         (fwdAcceleration)
    update(model, state); //        contact forces at v⁺, friction, events
    publish(model, state); //       the snapshot
    integrate(model, state); //     q, base ← v⁺
    Ok(())
}
