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
    // On the right, MuJoCo's part each stage corresponds to. MuJoCo finds contacts and builds its
    // constraints inside mj_fwdPosition and solves them in mj_fwdConstraint; here contacts and limits
    // are compliant forces linearised into the implicit system, all built before its one solve.
    assemble(model, state); //      kinematics, M, bias, gravity     mj_fwdPosition, mj_fwdVelocity
    actuate(model, state); //       the arm controller's command     mjcb_control, mj_fwdActuation
    contacts(model, state)?; //     terrain query, contact springs   mj_collision, mj_makeConstraint
    rock_contact(model, state); //  tool tip in the rock face        mj_collision, mj_makeConstraint
    limits(model, state); //        joint stops, rate brakes         mj_makeConstraint (limits)
    arm_ground(model, state); //    arm links against the ground     mj_collision, mj_makeConstraint
    applied_loads(model, state); // external wrenches, gen. forces   xfrc_applied, qfrc_applied
    solve(model, state)?; //        (M + hD + h²K)·v⁺ = M·v + h·f₀   mj_fwdConstraint (implicit)
    update(model, state); //        contact forces at v⁺, events     efc_force
    rock_update(model, state); //   the rock's force at v⁺           efc_force
    publish(model, state); //       the snapshot                     mj_sensorPos/Vel/Acc
    integrate(model, state); //     q, base ← v⁺                     mj_Euler (semi-implicit)
    Ok(())
}
