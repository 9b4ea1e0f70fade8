//! Placement by inverse kinematics: the arm's joint angles that put the tool tip at a point with the
//! tool axis along a direction, in the rover frame, within the joint stops.
//!
//! Damped least squares (Levenberg–Marquardt; Wampler 1986, Nakamura & Hanafusa 1986) on the residual
//! `[tip − p*; w·(a − a*)]` with `w = 0.3 m/rad` and its exact Jacobian (the dynamics' `BodyJacobian`
//! of the tool body at the tip), over the free joints ([`task_joints`]: every joint
//! but the last, the yaw and the pitches; the three-DOF variant also freezes the yaw), from several
//! starts; frozen joints keep their set-points (the roll turns about the tool axis). Rocky 8's arm has
//! four such joints for five coordinates: the axis's azimuth must lie in the arm's plane through the
//! tip; an arm with fewer pitches reaches fewer tool directions at a point, and the three-DOF arm
//! reaches only its own vertical plane. A target the solver cannot meet within 1 mm and 0.01 rad is
//! refused with the nearest pose it reached.

use super::Model;
use super::layout::{ArmJoints, MAX_ARM_JOINTS};
use crate::check::Checker;
use crate::control::ArmArray;
use crate::dynamics::{BodyJacobian, Kinematics, MAX_DOFS, Tree, cholesky_solve};
use crate::math::{DQuat, DVec3, Pose};
use crate::scenario::{ScenarioError, ToolTargetSpec};

/// Weight of the axis error against the tip error, m/rad.
const AXIS_WEIGHT_M: f64 = 0.3;
/// Largest tip error accepted, m.
const TIP_TOLERANCE_M: f64 = 1e-3;
/// Largest axis error accepted, rad.
const AXIS_TOLERANCE_RAD: f64 = 0.01;

/// The joints that move the tool tip and axis under control: every joint but the roll (the last, which
/// turns about the tool axis); `three_dof` also freezes the yaw (the first), leaving the pitches (the
/// paper's three-DOF proposal: accommodation in the arm's vertical plane).
pub fn task_joints(arm: ArmJoints, three_dof: bool) -> ArmArray<bool> {
    let mut on = [false; MAX_ARM_JOINTS];
    for (j, on) in on.iter_mut().enumerate().take(arm.count - 1) {
        *on = !(three_dof && j == 0);
    }
    on
}

/// What IK needs of the rover.
pub struct IkArm<'a> {
    pub tree: &'a Tree,
    pub tool_body: usize,
    /// Tool tip in the tool body's frame, m.
    pub tip: DVec3,
    /// Tool axis in the tool body's frame, unit.
    pub axis: DVec3,
    /// Chassis centre of mass in the rover frame, m (the tree's root frame origin).
    pub chassis_com: DVec3,
    /// The arm's coordinates.
    pub arm: ArmJoints,
    /// Joint stops, (min, max) rad per arm joint.
    pub range_rad: ArmArray<(f64, f64)>,
    /// The joints the solver moves ([`task_joints`]); the others keep their start.
    pub free: ArmArray<bool>,
}

impl<'a> IkArm<'a> {
    /// The compiled `model`'s arm within its stops, moving the joints `free`.
    pub fn of(model: &'a Model, free: ArmArray<bool>) -> Self {
        let arm = model.layout.arm;
        let mut range_rad = [(0.0, 0.0); MAX_ARM_JOINTS];
        for j in arm.joints() {
            range_rad[j] = model.limits.range_rad[arm.dof(j)];
        }
        IkArm {
            tree: &model.tree,
            tool_body: model.tool_dyn_body,
            tip: model.tool.tip,
            axis: model.tool.axis,
            chassis_com: model.chassis_com,
            arm,
            range_rad,
            free,
        }
    }
}

/// The compiled `model`'s arm set-points, rad: `arm.joint_targets_deg`, or the angles its
/// `arm.tool_target` was solved to.
pub fn set_points(model: &Model) -> ArmArray<f64> {
    let arm = model.layout.arm;
    let mut q = [0.0; MAX_ARM_JOINTS];
    q[..arm.count].copy_from_slice(&model.placement_q[arm.dof(0)..arm.dof(arm.count)]);
    q
}

impl IkArm<'_> {
    /// The tree's poses in the rover frame at arm angles `q` (the suspension level).
    pub fn kinematics(&self, q: &ArmArray<f64>) -> Kinematics {
        let n = self.arm.count;
        let mut full = [0.0; MAX_DOFS];
        full[self.arm.dof(0)..self.arm.dof(n)].copy_from_slice(&q[..n]);
        let base = Pose::new(self.chassis_com, DQuat::IDENTITY);
        Kinematics::at_rest(self.tree, &base, &full)
    }

    /// Tool tip (m) and axis in the rover frame at arm angles `q`.
    pub fn tool(&self, q: &ArmArray<f64>) -> (DVec3, DVec3) {
        let pose = self.kinematics(q).pose[self.tool_body];
        (pose.transform_point(self.tip), pose.rotation * self.axis)
    }

    fn residual(&self, q: &ArmArray<f64>, p: DVec3, a: DVec3) -> [f64; 6] {
        let (tip, axis) = self.tool(q);
        let (e, f) = (tip - p, (axis - a) * AXIS_WEIGHT_M);
        [e.x, e.y, e.z, f.x, f.y, f.z]
    }

    /// The residual's Jacobian over the free joints `joint[..task]` at `q`, from the tool body's
    /// [`BodyJacobian`] at the tip: a joint moves the tip by its linear column and turns the axis
    /// by its angular column × the axis.
    fn jacobian(&self, q: &ArmArray<f64>, joint: &[usize]) -> [[f64; MAX_ARM_JOINTS]; 6] {
        let kin = self.kinematics(q);
        let pose = kin.pose[self.tool_body];
        let (tip, axis) = (pose.transform_point(self.tip), pose.rotation * self.axis);
        let body = BodyJacobian::at(self.tree, &kin, self.tool_body, tip);
        let mut jac = [[0.0; MAX_ARM_JOINTS]; 6];
        for (k, &j) in joint.iter().enumerate() {
            let c = self.arm.col(j);
            let (dp, da) = (
                body.linear_col(c),
                body.angular_col(c).cross(axis) * AXIS_WEIGHT_M,
            );
            for (i, x) in [dp.x, dp.y, dp.z, da.x, da.y, da.z].into_iter().enumerate() {
                jac[i][k] = x;
            }
        }
        jac
    }

    fn clamp(&self, q: &mut ArmArray<f64>) {
        for (x, (lo, hi)) in q.iter_mut().zip(self.range_rad).take(self.arm.count) {
            *x = x.clamp(lo, hi);
        }
    }

    /// Levenberg–Marquardt from `q`; returns the angles and the squared residual.
    fn descend(&self, mut q: ArmArray<f64>, p: DVec3, a: DVec3) -> (ArmArray<f64>, f64) {
        let norm2 = |r: &[f64; 6]| r.iter().map(|x| x * x).sum::<f64>();
        // The free joints, in chain order.
        let mut joint = [0; MAX_ARM_JOINTS];
        let mut task = 0;
        for j in (0..self.arm.count).filter(|&j| self.free[j]) {
            joint[task] = j;
            task += 1;
        }
        let mut r = self.residual(&q, p, a);
        let mut lambda = 1e-3;
        for _ in 0..300 {
            let jac = self.jacobian(&q, &joint[..task]);
            let mut normal = [[0.0; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
            let mut g = [0.0; MAX_ARM_JOINTS];
            for i in 0..task {
                for j in 0..task {
                    normal[i][j] = (0..6).map(|m| jac[m][i] * jac[m][j]).sum();
                }
                normal[i][i] += lambda;
                g[i] = -(0..6).map(|m| jac[m][i] * r[m]).sum::<f64>();
            }
            let mut dq = g;
            if !cholesky_solve(&mut normal, &mut dq, task) {
                break;
            }
            let mut trial = q;
            for k in 0..task {
                trial[joint[k]] += dq[k];
            }
            self.clamp(&mut trial);
            let rt = self.residual(&trial, p, a);
            if norm2(&rt) < norm2(&r) {
                (q, r, lambda) = (trial, rt, (lambda * 0.3).max(1e-9));
            } else {
                lambda *= 10.0;
                if lambda > 1e6 {
                    break;
                }
            }
        }
        (q, norm2(&r))
    }
}

/// The arm angles (rad) that place the tool at `target`; `start_rad` gives the roll and the first
/// start. An unreachable or limit-violating target is an error naming it and the nearest pose.
pub fn solve(
    c: &Checker,
    target: &ToolTargetSpec,
    arm: &IkArm,
    start_rad: ArmArray<f64>,
) -> Result<ArmArray<f64>, ScenarioError> {
    for (i, v) in target.point_m.iter().chain(&target.direction).enumerate() {
        let field = if i < 3 {
            format!("arm.tool_target.point_m[{i}]")
        } else {
            format!("arm.tool_target.direction[{}]", i - 3)
        };
        c.finite(&field, *v)?;
    }
    let p = DVec3::from_array(target.point_m);
    let a = DVec3::from_array(target.direction);
    if a.length() < 1e-9 {
        return Err(c.custom(
            "arm.tool_target.direction",
            format!("{:?}", target.direction),
            "must not be zero",
        ));
    }
    let near = nearest(arm, p, a.normalize(), start_rad);
    if near.meets() {
        return Ok(near.q_rad);
    }
    let (q, tip, axis, n) = (near.q_rad, near.tip, near.axis, arm.arm.count);
    let (miss, tilt) = (near.tip_error_m, near.axis_error_rad);
    Err(c.custom(
        "arm.tool_target",
        format!("(point_m: {:?}, direction: {:?})", target.point_m, target.direction),
        &format!(
            "unreachable within the joint stops; nearest reachable pose: tip at ({:.3}, {:.3}, {:.3}) m \
             ({:.3} m away), axis ({:.3}, {:.3}, {:.3}) ({:.3} rad off), joints ({})°",
            tip.x,
            tip.y,
            tip.z,
            miss,
            axis.x,
            axis.y,
            axis.z,
            tilt,
            q[..n]
                .iter()
                .map(|x| format!("{:.1}", x.to_degrees()))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    ))
}

/// The pose nearest a target that the solver reaches.
#[derive(Clone, Copy, Debug)]
pub struct Nearest {
    /// Arm angles, rad.
    pub q_rad: ArmArray<f64>,
    /// Tool tip there, rover frame, m.
    pub tip: DVec3,
    /// Tool axis there, rover frame, unit.
    pub axis: DVec3,
    /// Distance of the tip from the target point, m.
    pub tip_error_m: f64,
    /// Angle of the axis from the target direction, rad.
    pub axis_error_rad: f64,
}

impl Nearest {
    /// Whether it meets the target within 1 mm and 0.01 rad.
    pub fn meets(&self) -> bool {
        within_tolerance(self.tip_error_m, self.axis_error_rad)
    }
}

fn within_tolerance(tip_error_m: f64, axis_error_rad: f64) -> bool {
    tip_error_m <= TIP_TOLERANCE_M && axis_error_rad <= AXIS_TOLERANCE_RAD
}

/// The pose nearest the tool tip at `p` (rover frame, m) with the axis along `a` (unit), moving only
/// `arm.free` from the starts below within the stops; `start_rad` gives the frozen joints and the first
/// start.
pub fn nearest(arm: &IkArm, p: DVec3, a: DVec3, start_rad: ArmArray<f64>) -> Nearest {
    // The set-points, then three bends of the free pitches (Rocky 8's: shoulder, elbow, wrist) with
    // a free yaw at zero; frozen joints keep their set-points. Only if none of those meets the target:
    // the arm bent over its shoulder (elbow up, wrist folded back: a target behind and below the
    // wrist, as on the deck), then every bend with the yaw turned a quarter, a half and three quarters
    // round (a target beside or behind the yaw axis).
    let n = arm.arm.count;
    let start = |yaw: f64, pitches: [f64; 3]| {
        let mut s = start_rad;
        for k in (1..n - 1).filter(|&k| arm.free[k]) {
            s[k] = pitches[(k - 1).min(2)];
        }
        if arm.free[0] {
            s[0] = yaw;
        }
        s
    };
    const BENDS: [[f64; 3]; 4] = [
        [-0.5, 1.0, -0.5],
        [-1.0, 2.0, 0.5],
        [0.3, 0.5, 0.3],
        [-1.2, -1.5, -2.0],
    ];
    let first = std::iter::once(start_rad).chain(BENDS[..3].iter().map(|&b| start(0.0, b)));
    let yaws: &[f64] = if arm.free[0] {
        &[0.0, 0.5, -0.5, 1.0]
    } else {
        &[0.0]
    };
    let more = yaws.iter().flat_map(|&turn| {
        BENDS
            .iter()
            .skip(if turn == 0.0 { 3 } else { 0 })
            .map(move |&b| start(turn * std::f64::consts::PI, b))
    });
    let meets = |q: &ArmArray<f64>| {
        let (tip, axis) = arm.tool(q);
        within_tolerance((tip - p).length(), axis.angle_between(a))
    };
    let mut best = (start_rad, f64::INFINITY);
    for (i, mut s) in first.chain(more).enumerate() {
        if i == 4 && meets(&best.0) {
            break;
        }
        arm.clamp(&mut s);
        let r = arm.descend(s, p, a);
        if r.1 < best.1 {
            best = r;
        }
    }
    let q_rad = best.0;
    let (tip, axis) = arm.tool(&q_rad);
    Nearest {
        q_rad,
        tip,
        axis,
        tip_error_m: (tip - p).length(),
        axis_error_rad: axis.angle_between(a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The exact Jacobian equals central differences of the residual (Rocky 8's arm at its default
    /// set-points and at a bent pose), to the differences' own error.
    #[test]
    fn the_jacobian_is_the_residuals_derivative() {
        let model = crate::model::compile(&crate::scenario::Scenario::default(), "test").unwrap();
        let arm = IkArm::of(&model, task_joints(model.layout.arm, false));
        let free: Vec<usize> = (0..arm.arm.count).filter(|&j| arm.free[j]).collect();
        let (p, a) = (DVec3::new(0.6, 0.1, -0.2), DVec3::NEG_Z);
        for bend in [0.0, 0.4] {
            let mut q = set_points(&model);
            for x in q.iter_mut().take(arm.arm.count) {
                *x += bend;
            }
            let jac = arm.jacobian(&q, &free);
            let h = 1e-6;
            for (k, &j) in free.iter().enumerate() {
                let (mut up, mut down) = (q, q);
                up[j] += h;
                down[j] -= h;
                let (ru, rd) = (arm.residual(&up, p, a), arm.residual(&down, p, a));
                for i in 0..6 {
                    let fd = (ru[i] - rd[i]) / (2.0 * h);
                    assert!(
                        (jac[i][k] - fd).abs() < 1e-8,
                        "bend {bend}, joint {j}, row {i}: {} vs {fd}",
                        jac[i][k]
                    );
                }
            }
        }
    }
}
