//! Placement by inverse kinematics: the arm's joint angles that put the tool tip at a point with the
//! tool axis along a direction, in the rover frame, within the joint stops.
//!
//! Damped least squares (Levenberg–Marquardt; Wampler 1986, Nakamura & Hanafusa 1986) on the residual
//! `[tip − p*; w·(a − a*)]` with `w = 0.3 m/rad`, over the yaw and the three pitches, from several
//! starts; the roll keeps its set-point (it turns about the tool axis). The arm has four joints for
//! five coordinates: the axis's azimuth must lie in the arm's plane through the tip. A target the
//! solver cannot meet within 1 mm and 0.01 rad is refused with the nearest pose it reached.

use super::layout::{ARM_JOINTS, DOF_COUNT, dof};
use super::validate::Checker;
use crate::dynamics::{Kinematics, NV, Tree, cholesky_solve, forward};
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
    /// Chassis centre of mass in the rover frame, m (the tree's root frame origin).
    pub chassis_com: DVec3,
    /// Joint stops, (min, max) rad per arm joint.
    pub range_rad: [(f64, f64); ARM_JOINTS],
}

impl IkArm<'_> {
    /// Tool tip (m) and axis in the rover frame at arm angles `q`.
    fn tool(&self, q: &[f64; ARM_JOINTS]) -> (DVec3, DVec3) {
        let mut full = [0.0; DOF_COUNT];
        full[dof::ARM_0..].copy_from_slice(q);
        let mut kin = Kinematics::default();
        let base = Pose::new(self.chassis_com, DQuat::IDENTITY);
        forward(self.tree, &base, &full, &[0.0; NV], &mut kin);
        let pose = kin.pose[self.tool_body];
        (pose.transform_point(self.tip), pose.rotation * DVec3::X)
    }

    fn residual(&self, q: &[f64; ARM_JOINTS], p: DVec3, a: DVec3) -> [f64; 6] {
        let (tip, axis) = self.tool(q);
        let (e, f) = (tip - p, (axis - a) * AXIS_WEIGHT_M);
        [e.x, e.y, e.z, f.x, f.y, f.z]
    }

    fn clamp(&self, q: &mut [f64; ARM_JOINTS]) {
        for (x, (lo, hi)) in q.iter_mut().zip(self.range_rad) {
            *x = x.clamp(lo, hi);
        }
    }

    /// Levenberg–Marquardt from `q`; returns the angles and the squared residual.
    fn descend(&self, mut q: [f64; ARM_JOINTS], p: DVec3, a: DVec3) -> ([f64; ARM_JOINTS], f64) {
        let norm2 = |r: &[f64; 6]| r.iter().map(|x| x * x).sum::<f64>();
        let mut r = self.residual(&q, p, a);
        let mut lambda = 1e-3;
        for _ in 0..300 {
            // Numerical Jacobian over the yaw and the pitches (columns 0..4).
            let mut jac = [[0.0; 4]; 6];
            for k in 0..4 {
                let mut qk = q;
                qk[k] += 1e-7;
                let rk = self.residual(&qk, p, a);
                for i in 0..6 {
                    jac[i][k] = (rk[i] - r[i]) / 1e-7;
                }
            }
            let mut a4 = [[0.0; 4]; 4];
            let mut g = [0.0; 4];
            for i in 0..4 {
                for j in 0..4 {
                    a4[i][j] = (0..6).map(|m| jac[m][i] * jac[m][j]).sum();
                }
                a4[i][i] += lambda;
                g[i] = -(0..6).map(|m| jac[m][i] * r[m]).sum::<f64>();
            }
            let mut dq = g;
            if !cholesky_solve(&mut a4, &mut dq) {
                break;
            }
            let mut trial = q;
            for k in 0..4 {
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
    start_rad: [f64; ARM_JOINTS],
) -> Result<[f64; ARM_JOINTS], ScenarioError> {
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
    let starts = [
        start_rad,
        [0.0, -0.5, 1.0, -0.5, start_rad[4]],
        [0.0, -1.0, 2.0, 0.5, start_rad[4]],
        [0.0, 0.3, 0.5, 0.3, start_rad[4]],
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
             ({:.3} m away), axis ({:.3}, {:.3}, {:.3}) ({:.3} rad off), joints ({:.1}, {:.1}, {:.1}, {:.1}, {:.1})°",
            tip.x,
            tip.y,
            tip.z,
            miss,
            axis.x,
            axis.y,
            axis.z,
            tilt,
            q[0].to_degrees(),
            q[1].to_degrees(),
            q[2].to_degrees(),
            q[3].to_degrees(),
            q[4].to_degrees()
        ),
    ))
}
