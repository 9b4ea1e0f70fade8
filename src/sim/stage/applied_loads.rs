//! Applied loads: each external force and torque at its point of its body, and the generalised forces.

use crate::dynamics::{BodyJacobian, Kinematics, NV};
use crate::math::{DVec3, Wrench};
use crate::model::body::TOOL;
use crate::model::{ForcePoint, Model};
use crate::sim::State;
use crate::sim::snapshot::AppliedForce;

/// The dynamic body carrying `point` and the point's world position, m.
pub fn locate(model: &Model, kin: &Kinematics, point: ForcePoint) -> (usize, DVec3) {
    match point {
        ForcePoint::ToolTip => (
            model.tool_dyn_body,
            kin.pose[model.tool_dyn_body].transform_point(model.tool.tip),
        ),
        ForcePoint::Chassis => (0, kin.com[0]),
        ForcePoint::Wheel(w) => {
            let wheel = &model.wheels[w];
            (
                wheel.dyn_body,
                kin.pose[wheel.dyn_body].transform_point(wheel.center),
            )
        }
        ForcePoint::Body { body, offset } => {
            let b = &model.bodies[body];
            let frame = kin.pose[b.dyn_body].mul(&b.offset);
            (b.dyn_body, frame.transform_point(offset))
        }
    }
}

/// Adds the inputs' loads to the right-hand side and records them in the snapshot; sums the loads on
/// the tool about its mount (for the force–torque sensor).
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
        let on_tool = matches!(
            load.point,
            ForcePoint::ToolTip | ForcePoint::Body { body: TOOL, .. }
        );
        if on_tool {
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
    let g = state.inputs.generalized();
    for k in 0..NV {
        sc.force[k] += g[k];
    }
}
