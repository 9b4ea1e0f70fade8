//! Questions asked of the dynamics at a state without stepping it: the mass matrix, the matrix one tick
//! responds with, and a point's Jacobian. Used by reports (`coresim inject`'s effective masses), never
//! by the tick.

use super::State;
use super::stage;
use crate::dynamics::{BodyJacobian, Mat};
use crate::model::{LoadPoint, Model};

/// The mass matrix `M` at `state`.
pub fn mass_matrix(model: &Model, state: &State) -> Mat {
    let mut s = state.clone();
    stage::assemble(model, &mut s);
    s.scratch.mass
}

/// The matrix one tick responds to a force with, `M + h·D + h²·K` at `state`: the arm's servo and the
/// wheel contacts (normal springs, stick springs) as the step linearises them. A force `F` at a point
/// for one tick changes its velocity by `h·J·(M + h·D + h²·K)⁻¹·Jᵀ·F`.
pub fn tick_matrix(model: &Model, state: &State) -> Mat {
    let mut s = state.clone();
    s.inputs.clear();
    stage::assemble(model, &mut s);
    stage::actuate(model, &mut s);
    // Past a heightfield's edge (where a run stops) the contacts stop at that wheel; the states asked
    // about (a prepared start, a run's tick) are inside it.
    let _ = stage::contacts(model, &mut s);
    // The contacts add to the lower triangle only (what the solve reads): mirror it.
    let mut a = s.scratch.system;
    for i in 0..model.tree.nv() {
        for j in 0..i {
            a[j][i] = a[i][j];
        }
    }
    a
}

/// Where `point` (a site: resolve a contact patch first, `runtime::resolve_load_point`) is at
/// `state`, m, world.
pub fn point_position(model: &Model, state: &State, point: LoadPoint) -> crate::math::DVec3 {
    let mut s = state.clone();
    stage::assemble(model, &mut s);
    stage::locate(model, &s.scratch.kin, point).1
}

/// The linear-velocity Jacobian of `point` (a site, as for [`point_position`]) at `state`.
pub fn point_jacobian(model: &Model, state: &State, point: LoadPoint) -> BodyJacobian {
    let mut s = state.clone();
    stage::assemble(model, &mut s);
    let (body, x) = stage::locate(model, &s.scratch.kin, point);
    BodyJacobian::at(&model.tree, &s.scratch.kin, body, x)
}
