//! Applied loads: each external force and torque at its point of its body, and the generalised forces.

use crate::dynamics::{BodyJacobian, Kinematics};
use crate::math::{DVec3, Wrench};
use crate::model::{LoadPoint, Model};
use crate::sim::State;
use crate::sim::snapshot::AppliedForce;
use crate::sim::state::SpringWork;

/// The dynamic body carrying `point` (a site: `Inputs` refuses a contact patch) and the point's
/// world position, m.
pub fn locate(model: &Model, kin: &Kinematics, point: LoadPoint) -> (usize, DVec3) {
    match point {
        LoadPoint::ToolTip => (
            model.tool_dyn_body,
            kin.pose[model.tool_dyn_body].transform_point(model.tool.tip),
        ),
        LoadPoint::Chassis => (0, kin.com[0]),
        LoadPoint::Body { body, offset_m } => {
            let b = &model.bodies[body];
            let frame = kin.pose[b.dyn_body].mul(&b.offset);
            (b.dyn_body, frame.transform_point(offset_m))
        }
        LoadPoint::ContactPatch(_) => unreachable!("`Inputs` refuses an unresolved contact patch"),
    }
}

fn on_tool(model: &Model, point: LoadPoint) -> bool {
    match point {
        LoadPoint::ToolTip => true,
        LoadPoint::Body { body, .. } => body == model.layout.tool_body,
        _ => false,
    }
}

/// Adds the inputs' loads to the right-hand side and records them in the snapshot; sums the loads on
/// the tool about its mount (for the force–torque sensor); adds each coupling spring, its stiffness and
/// damping on the left (its force is resolved at `v⁺` by [`resolve_springs`]).
pub fn applied_loads(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    sc.mount = sc.kin.pose[model.tool_dyn_body].transform_point(model.tool.mount);
    sc.tool_external = Wrench::default();
    let loads = state.inputs.as_slice();
    for (i, load) in loads.iter().enumerate() {
        let (body, point) = locate(model, &sc.kin, load.point);
        BodyJacobian::at(&model.tree, &sc.kin, body, point).add_wrench(
            load.force,
            load.torque,
            &mut sc.force,
        );
        if on_tool(model, load.point) {
            sc.tool_external.force += load.force;
            sc.tool_external.torque += (point - sc.mount).cross(load.force) + load.torque;
        }
        state.snapshot.applied[i] = AppliedForce {
            point,
            wrench: Wrench {
                force: load.force,
                torque: load.torque,
            },
        };
    }
    state.snapshot.applied_count = loads.len();
    state.snapshot.inputs = state.inputs;
    let g = state.inputs.generalized();
    for k in 0..model.tree.nv() {
        sc.force[k] += g[k];
    }
    let dt = model.dt_s;
    sc.springs = [None; crate::sim::input::MAX_SPRINGS];
    for (slot, s) in sc.springs.iter_mut().zip(state.inputs.springs()) {
        let (body, point) = locate(model, &sc.kin, s.point);
        let jac = BodyJacobian::at(&model.tree, &sc.kin, body, point);
        let (gain, force0) = (s.gain(dt), s.force0(point, dt));
        jac.add_wrench(force0, DVec3::ZERO, &mut sc.force);
        for axis in DVec3::AXES {
            jac.add_directional(axis, dt * gain, &mut sc.system);
        }
        *slot = Some(SpringWork {
            jac,
            point,
            force0,
            gain,
            on_tool: on_tool(model, s.point),
        });
    }
}

/// The coupling springs' forces at `v⁺`, appended to the snapshot's applied loads (and to the tool's
/// loads when they act on it).
pub fn resolve_springs(state: &mut State) {
    let sc = &mut state.scratch;
    let snap = &mut state.snapshot;
    snap.spring_forces = [DVec3::ZERO; crate::sim::input::MAX_SPRINGS];
    for (i, w) in sc.springs.iter().flatten().enumerate() {
        let force = w.force0 - w.jac.velocity(&sc.rhs) * w.gain;
        snap.spring_forces[i] = force;
        snap.applied[snap.applied_count] = AppliedForce {
            point: w.point,
            wrench: Wrench {
                force,
                torque: DVec3::ZERO,
            },
        };
        snap.applied_count += 1;
        if w.on_tool {
            sc.tool_external.force += force;
            sc.tool_external.torque += (w.point - sc.mount).cross(force);
        }
    }
}
