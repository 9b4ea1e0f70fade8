//! Publish: everything observable about the tick into the state's snapshot (plain data).

use crate::dynamics::{BodyJacobian, Coords, Kinematics, Vector, forward};
use crate::math::{DMat3, DQuat, DVec3, Pose, Wrench};
use crate::model::Model;
use crate::sim::State;
use crate::sim::snapshot::Snapshot;

/// Writes the tick's configuration (at its start), velocities `v⁺`, joint torques and the tool's
/// force–torque sensor into the snapshot. Wheel contacts and applied loads were written by their stages.
pub fn publish(model: &Model, state: &mut State) {
    let sc = &state.scratch;
    let v_new = &sc.rhs;
    let snap = &mut state.snapshot;
    let arm = model.layout.arm;
    let n = arm.count;
    let torques = sc.actuation.torques_at(&v_new[arm.col(0)..arm.col(n)]);
    snap.joint_torques.copy_from_slice(&torques[..n]);
    snap.joint_saturated
        .copy_from_slice(&sc.actuation.saturated[..n]);
    // The tool's Jacobian at its centre of mass serves its sensor and its tip's velocity.
    let tool = ToolAtCom::of(model, &sc.kin);
    snap.tool_mount_wrench = tool_mount_wrench(
        model,
        &sc.kin,
        &tool,
        &state.v,
        v_new,
        sc.mount,
        sc.tool_external,
    );
    snap.tick = state.tick;
    snap.time_s = state.tick as f64 * model.dt_s;
    write_configuration(model, &sc.kin, &state.q, snap);
    write_velocities(model, &tool, v_new, snap);
}

/// The snapshot of a state that has not stepped yet: its configuration, at rest.
pub fn publish_pose(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    forward(&model.tree, &state.base, &state.q, &state.v, &mut sc.kin);
    write_configuration(model, &sc.kin, &state.q, &mut state.snapshot);
    let tool = ToolAtCom::of(model, &sc.kin);
    write_velocities(model, &tool, &state.v, &mut state.snapshot);
}

/// The tool's centre of mass (m, world) and its Jacobian there.
struct ToolAtCom {
    com: DVec3,
    jac: BodyJacobian,
}

impl ToolAtCom {
    fn of(model: &Model, kin: &Kinematics) -> Self {
        let body = model.tool_dyn_body;
        let com = kin.pose[body].transform_point(model.tool.com);
        Self {
            com,
            jac: BodyJacobian::at(&model.tree, kin, body, com),
        }
    }
}

/// Body poses, joint and suspension angles, the tool tip.
fn write_configuration(model: &Model, kin: &Kinematics, q: &Coords, snap: &mut Snapshot) {
    for (pose, body) in snap.body_poses.iter_mut().zip(&model.bodies) {
        let on = kin.pose[body.dyn_body];
        // Most offsets only translate (a wheel on its bogie): the rotation is the body's own.
        *pose = if body.offset.rotation == DQuat::IDENTITY {
            Pose::new(on.transform_point(body.offset.position), on.rotation)
        } else {
            on.mul(&body.offset)
        };
    }
    let arm = model.layout.arm;
    snap.joint_angles
        .copy_from_slice(&q[arm.first_dof..arm.dof(arm.count)]);
    snap.suspension_angles.copy_from_slice(&q[..arm.first_dof]);
    let tool = kin.pose[model.tool_dyn_body];
    snap.tool_tip = tool.transform_point(model.tool.tip);
    snap.tool_axis = tool.rotation * model.tool.axis;
}

/// Chassis, joint and tool-tip velocities at generalised velocity `v`; the tip is on the tool's body
/// (written first, by [`write_configuration`]), so its velocity follows from the centre of mass's.
fn write_velocities(model: &Model, tool: &ToolAtCom, v: &Vector, snap: &mut Snapshot) {
    snap.chassis_velocity = DVec3::new(v[0], v[1], v[2]);
    snap.chassis_angular_velocity = DVec3::new(v[3], v[4], v[5]);
    let arm = model.layout.arm;
    snap.suspension_rates.copy_from_slice(&v[6..arm.col(0)]);
    snap.joint_rates
        .copy_from_slice(&v[arm.col(0)..arm.col(arm.count)]);
    let jac = &tool.jac;
    snap.tool_tip_velocity =
        jac.velocity(v) + jac.angular_velocity(v).cross(snap.tool_tip - tool.com);
}

/// The wrench the tool exerts on the arm at its mount (the 6-axis force–torque sensor), from the tool's
/// Newton–Euler equations: what holds it against gravity, inertia and the loads on it.
fn tool_mount_wrench(
    model: &Model,
    kin: &Kinematics,
    tool: &ToolAtCom,
    v: &Vector,
    v_new: &Vector,
    mount: DVec3,
    external: Wrench,
) -> Wrench {
    let body = model.tool_dyn_body;
    let pose = kin.pose[body];
    let (com, jac) = (tool.com, &tool.jac);
    let accel = (jac.velocity(v_new) - jac.velocity(v)) / model.dt_s;
    let omega = kin.omega[body];
    let alpha = (jac.angular_velocity(v_new) - omega) / model.dt_s;
    let rot = DMat3::from_quat(pose.rotation);
    let inertia = rot * model.tool.inertia * rot.transpose();
    let m = model.tool.mass_kg;
    let net = model.gravity * m - accel * m;
    Wrench {
        force: external.force + net,
        torque: external.torque + (com - mount).cross(net)
            - (inertia * alpha + omega.cross(inertia * omega)),
    }
}
