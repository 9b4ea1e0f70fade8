//! Placement by inverse kinematics: the arm's joint angles that put the tool tip at a point with the
//! tool axis along a direction, in the rover frame, within the joint stops.
//!
//! Damped least squares (Levenberg–Marquardt; Wampler 1986, Nakamura & Hanafusa 1986) on the residual
//! `[tip − p*; w·(a − a*)]` with `w = 0.3 m/rad`, over every joint but the last (the yaw and the
//! pitches), from several starts; the roll keeps its set-point (it turns about the tool axis). Rocky 8's
//! arm has four such joints for five coordinates: the axis's azimuth must lie in the arm's plane
//! through the tip; an arm with fewer pitches reaches fewer tool directions at a point. A target the
//! solver cannot meet within 1 mm and 0.01 rad is refused with the nearest pose it reached.

use super::layout::{ArmJoints, MAX_ARM_JOINTS};
use super::validate::Checker;
use crate::control::ArmArray;
use crate::dynamics::{Kinematics, MAX_DOFS, MAX_NV, Tree, cholesky_solve, forward};
use crate::math::{DQuat, DVec3, Pose};
use crate::scenario::{ScenarioError, ToolTargetSpec};

/// Weight of the axis error against the tip error, m/rad.
const AXIS_WEIGHT_M: f64 = 0.3;
/// Largest tip error accepted, m.
const TIP_TOLERANCE_M: f64 = 1e-3;
/// Largest axis error accepted, rad.
const AXIS_TOLERANCE_RAD: f64 = 0.01;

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
}

impl IkArm<'_> {
    /// Tool tip (m) and axis in the rover frame at arm angles `q`.
    fn tool(&self, q: &ArmArray<f64>) -> (DVec3, DVec3) {
        let n = self.arm.count;
        let mut full = [0.0; MAX_DOFS];
        full[self.arm.dof(0)..self.arm.dof(n)].copy_from_slice(&q[..n]);
        let mut kin = Kinematics::default();
        let base = Pose::new(self.chassis_com, DQuat::IDENTITY);
        forward(self.tree, &base, &full, &[0.0; MAX_NV], &mut kin);
        let pose = kin.pose[self.tool_body];
        (pose.transform_point(self.tip), pose.rotation * self.axis)
    }

    fn residual(&self, q: &ArmArray<f64>, p: DVec3, a: DVec3) -> [f64; 6] {
        let (tip, axis) = self.tool(q);
        let (e, f) = (tip - p, (axis - a) * AXIS_WEIGHT_M);
        [e.x, e.y, e.z, f.x, f.y, f.z]
    }

    fn clamp(&self, q: &mut ArmArray<f64>) {
        for (x, (lo, hi)) in q.iter_mut().zip(self.range_rad).take(self.arm.count) {
            *x = x.clamp(lo, hi);
        }
    }

    /// Levenberg–Marquardt from `q`; returns the angles and the squared residual.
    fn descend(&self, mut q: ArmArray<f64>, p: DVec3, a: DVec3) -> (ArmArray<f64>, f64) {
        let norm2 = |r: &[f64; 6]| r.iter().map(|x| x * x).sum::<f64>();
        // Every joint but the roll.
        let task = self.arm.count - 1;
        let mut r = self.residual(&q, p, a);
        let mut lambda = 1e-3;
        for _ in 0..300 {
            // Numerical Jacobian over the yaw and the pitches.
            let mut jac = [[0.0; MAX_ARM_JOINTS]; 6];
            for k in 0..task {
                let mut qk = q;
                qk[k] += 1e-7;
                let rk = self.residual(&qk, p, a);
                for i in 0..6 {
                    jac[i][k] = (rk[i] - r[i]) / 1e-7;
                }
            }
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
                trial[k] += dq[k];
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
    let a = a.normalize();
    // The set-points, then three bends of the pitches (Rocky 8's: shoulder, elbow, wrist); the roll
    // keeps its set-point.
    let n = arm.arm.count;
    let start = |pitches: [f64; 3]| {
        let mut s = start_rad;
        for k in 1..n - 1 {
            s[k] = pitches[(k - 1).min(2)];
        }
        s[0] = 0.0;
        s
    };
    let starts = [
        start_rad,
        start([-0.5, 1.0, -0.5]),
        start([-1.0, 2.0, 0.5]),
        start([0.3, 0.5, 0.3]),
    ];
    let mut best = (start_rad, f64::INFINITY);
    for mut s in starts {
        arm.clamp(&mut s);
        let r = arm.descend(s, p, a);
        if r.1 < best.1 {
            best = r;
        }
    }
    let q = best.0;
    let (tip, axis) = arm.tool(&q);
    let (miss, tilt) = ((tip - p).length(), axis.angle_between(a));
    if miss <= TIP_TOLERANCE_M && tilt <= AXIS_TOLERANCE_RAD {
        return Ok(q);
    }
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
