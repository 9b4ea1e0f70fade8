//! Kinematics and assembly: body poses and velocities, the mass matrix, the bias and gravity forces.

use crate::dynamics::{assemble as assemble_dynamics, forward};
use crate::model::Model;
use crate::sim::State;

/// Fills the kinematics, `M`, the bias and gravity forces at the current configuration, and starts the
/// system: `system = M`, `f₀ = −bias`.
pub fn assemble(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    forward(&model.tree, &state.base, &state.q, &state.v, &mut sc.kin);
    assemble_dynamics(
        &model.tree,
        &sc.kin,
        model.gravity,
        &mut sc.mass,
        &mut sc.bias,
        &mut sc.gravity_force,
    );
    let nv = model.tree.nv();
    for (system, mass) in sc.system.iter_mut().zip(&sc.mass).take(nv) {
        system[..nv].copy_from_slice(&mass[..nv]);
    }
    for (f, b) in sc.force.iter_mut().zip(&sc.bias).take(nv) {
        *f = -b;
    }
}
