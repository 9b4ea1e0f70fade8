//! Actuation: the arm controller's command, its explicit torque on the right-hand side and its implicit
//! damping on the left.

use crate::control::{ControlInput, Controller};
use crate::model::Model;
use crate::sim::State;

/// Asks the model's controller for this tick's actuation and adds it to the system.
pub fn actuate(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    model.controller.actuate(
        &ControlInput {
            dt_s: model.dt_s,
            time_s: state.tick as f64 * model.dt_s,
            q: &state.q,
            v: &state.v,
            gravity_force: &sc.gravity_force,
            mass: &sc.mass,
            kinematics: &sc.kin,
            tree: &model.tree,
        },
        &mut sc.actuation,
    );
    let arm = model.layout.arm;
    let a0 = arm.col(0);
    for j in arm.joints() {
        sc.force[a0 + j] += sc.actuation.torque0_nm[j];
        for k in arm.joints() {
            sc.system[a0 + j][a0 + k] += model.dt_s * sc.actuation.damping[j][k];
        }
    }
}
