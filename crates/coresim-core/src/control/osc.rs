//! Operational-space control of the tool (Khatib 1987, "A unified approach for motion and force control
//! of robot manipulators: the operational space formulation", the paper's reference [9]).
//!
//! Task: the tool-tip position (3) and the tool-axis direction (2). Per tick, at the assembled state:
//!
//! - position: `F = Ω·Λ·Ω·(kp·e − kd·ẋ) + a·f_d`, `τ = Jᵀ·F` — motion control across the tool axis
//!   (`Ω = I − a·aᵀ`), force control along it (`f_d`, the preload, pressed on over a ramp), damped along
//!   the axis by `c_a` (Khatib 1987 §5, the selection matrices Ω and Ω̄); with no rock, position control
//!   in all three directions;
//! - direction: `m = Λ₂·(kθ·(a × a*) − dθ·ω⊥)`, `τ = Nᵀ·J₂ᵀ·m` in the dynamically consistent null
//!   space of the position task (eq. 19), `J₂ = Ω·Jω` the angular velocity across the axis and
//!   `Λ₂ = (J₂·N·M⁻¹·J₂ᵀ)⁺` its inertia there. For this arm (yaw, three pitches, roll about the tool axis) the roll
//!   moves neither, so the five coordinates are served by four joints: the axis's azimuth follows the
//!   tip's lateral position, and the tip wins (the hole matters more than the tilt; the tilt is reported);
//! - gravity compensation: `τ += −g(q)` (the model's generalised gravity force);
//! - the joints outside the task (roll; yaw too in the three-DOF variant) are held by a joint servo;
//! - every stiffness and damping is implicit: `D = Jᵀ·(Ω·Λ·Ω·(kd + h·kp) + c_a·a·aᵀ)·J
//!   + Nᵀ·J₂ᵀ·Λ₂·(dθ + h·kθ)·J₂·N` (symmetric) goes to the left of the solve (`τ = τ₀ − D·q̇⁺`), so the gains are stable at 1 kHz;
//! - torque limits: a joint whose command exceeds its limit applies the limit and drops its implicit
//!   row and column; `Actuation::saturated` says so (the snapshot reports it).

use super::path::{Goal, Path};
use super::task::{ArmArray, ArmJoints, MAX_ARM_JOINTS, TaskSpace, outer};
use super::{Actuation, ControlInput, Controller};
use crate::math::{DMat3, DVec3, Pose};

/// Where the task's target is held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Anchor {
    /// Fixed in the world (the rock's frame): slip accommodation. Tip m and axis, world.
    World { tip: DVec3, axis: DVec3 },
    /// Fixed in the chassis frame: the arm moves with the rover. Tip m and axis, chassis frame.
    Chassis { tip: DVec3, axis: DVec3 },
}

/// Force control along the tool axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceTask {
    /// Preload pushed on the rock along the tool axis, N.
    pub preload_n: f64,
    /// When pressing starts, s.
    pub start_s: f64,
    /// How long the press-on ramp lasts, s.
    pub ramp_s: f64,
    /// Damping along the axis, N·s/m.
    pub damping_ns_per_m: f64,
}

impl ForceTask {
    /// The commanded preload at `t_s`, N.
    pub fn at(&self, t_s: f64) -> f64 {
        self.preload_n * crate::math::ramp(t_s, self.start_s, self.ramp_s)
    }
}

/// The operational-space controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Osc {
    /// Dynamic body carrying the tool.
    pub tool_body: usize,
    /// Tool tip in that body's frame, m.
    pub tip: DVec3,
    /// Tool axis (toward the rock) in that body's frame, unit.
    pub axis: DVec3,
    pub anchor: Anchor,
    /// At `.0` s the tip target moves by `.1` (m, in the anchor's frame).
    pub step: Option<(f64, DVec3)>,
    /// Position task natural frequency, rad/s.
    pub omega_radps: f64,
    /// Position task damping ratio.
    pub zeta: f64,
    /// Axis-direction task natural frequency, rad/s.
    pub axis_omega_radps: f64,
    /// Axis-direction task damping ratio.
    pub axis_zeta: f64,
    /// Force control along the axis (with a rock); `None`: position control along it too.
    pub force: Option<ForceTask>,
    /// A scheduled target (a sampling operation's phases): when set it replaces `anchor`, `step` and
    /// `force`.
    pub path: Option<Path>,
    /// The arm's joints.
    pub arm: ArmJoints,
    /// Joints in the task; the others are held by the joint servo.
    pub active: ArmArray<bool>,
    /// Set-points of the held joints, rad.
    pub hold_rad: ArmArray<f64>,
    /// Held-joint servo stiffness, N·m/rad.
    pub hold_kp: ArmArray<f64>,
    /// Held-joint servo damping, N·m·s/rad.
    pub hold_kd: ArmArray<f64>,
    /// Joint damping of the task joints (damps the self-motion), N·m·s/rad.
    pub joint_damping_nms_per_rad: f64,
    /// Actuator torque limits, N·m.
    pub torque_limit_nm: ArmArray<f64>,
}

impl Osc {
    /// Holds the tip and axis where they are now (the chassis at `base`), and the held joints at `q`.
    pub fn anchor_here(&mut self, base: &Pose, tool_pose: &Pose, q_arm: &[f64]) {
        let tip = tool_pose.transform_point(self.tip);
        let axis = tool_pose.rotation * self.axis;
        self.anchor = match self.anchor {
            Anchor::World { .. } => Anchor::World { tip, axis },
            Anchor::Chassis { .. } => {
                let inv = base.rotation.inverse();
                Anchor::Chassis {
                    tip: inv * (tip - base.position),
                    axis: inv * axis,
                }
            }
        };
        self.hold_rad[..q_arm.len()].copy_from_slice(q_arm);
    }

    /// The target tip (m) and axis, world, at `t_s` with the chassis at `base`.
    pub fn target(&self, base: &Pose, t_s: f64) -> (DVec3, DVec3) {
        let offset = match self.step {
            Some((at, d)) if t_s >= at => d,
            _ => DVec3::ZERO,
        };
        match self.anchor {
            Anchor::World { tip, axis } => (tip + offset, axis),
            Anchor::Chassis { tip, axis } => {
                (base.transform_point(tip + offset), base.rotation * axis)
            }
        }
    }

    /// The goal at `t_s` with the chassis at `base`: the path's, or the anchor's (with its step).
    pub fn goal(&self, base: &Pose, t_s: f64) -> Goal {
        if let Some(path) = &self.path {
            return path.goal(base, t_s);
        }
        let (tip, axis) = self.target(base, t_s);
        Goal {
            tip,
            axis,
            velocity: DVec3::ZERO,
            world: matches!(self.anchor, Anchor::World { .. }),
            force: self.force,
        }
    }

    /// The task space at the input's state.
    pub fn task_space(&self, input: &ControlInput<'_>) -> TaskSpace {
        let pose = input.kinematics.pose[self.tool_body];
        TaskSpace::at(
            input.tree,
            input.kinematics,
            input.mass,
            self.tool_body,
            pose.transform_point(self.tip),
            self.arm,
            &self.active,
        )
    }
}

impl Controller for Osc {
    fn actuate(&self, input: &ControlInput<'_>, out: &mut Actuation) {
        let (h, v) = (input.dt_s, input.v);
        let kin = input.kinematics;
        let pose = kin.pose[self.tool_body];
        let (tip, a) = (pose.transform_point(self.tip), pose.rotation * self.axis);
        let ts = self.task_space(input);
        let goal = self.goal(&kin.pose[0], input.time_s);
        let (target, target_axis) = (goal.tip, goal.axis);
        // The part of the tip's motion that the chassis carries: part of the error rate when the
        // target is held in the world, not when it moves with the chassis.
        let (vb, wb) = if goal.world {
            (0..6).fold((DVec3::ZERO, DVec3::ZERO), |(l, w), c| {
                (l + ts.jac.linear[c] * v[c], w + ts.jac.angular[c] * v[c])
            })
        } else {
            (DVec3::ZERO, DVec3::ZERO)
        };
        let (kp, kd) = (
            self.omega_radps * self.omega_radps,
            2.0 * self.zeta * self.omega_radps,
        );
        let omega_sel = match goal.force {
            Some(_) => DMat3::IDENTITY - outer(a, a),
            None => DMat3::IDENTITY,
        };
        let k_pos = omega_sel * ts.lambda * omega_sel;
        let e = target - tip;
        let mut f = k_pos * ((e - vb * h) * kp - vb * kd);
        let mut d_task = k_pos * (kd + h * kp);
        if goal.velocity != DVec3::ZERO {
            // A moving target: its velocity over the tick, fed forward through the implicit gains.
            f += k_pos * (goal.velocity * (kd + h * kp));
        }
        if let Some(force) = &goal.force {
            let c = force.damping_ns_per_m;
            f += a * (force.at(input.time_s) - c * a.dot(vb));
            d_task += outer(a, a) * c;
        }
        let across = DMat3::IDENTITY - outer(a, a);
        let n = ts.null_space();
        let count = self.arm.count;
        let mut rows: ArmArray<DVec3> = [DVec3::ZERO; MAX_ARM_JOINTS];
        for (row, jw) in rows.iter_mut().zip(&ts.jw).take(count) {
            *row = across * *jw;
        }
        // Columns of J₂·N, per joint.
        let mut w: ArmArray<DVec3> = [DVec3::ZERO; MAX_ARM_JOINTS];
        for (k, wk) in w.iter_mut().enumerate().take(count) {
            *wk = (0..count).map(|i| rows[i] * n[i][k]).sum();
        }
        let lambda2 = ts.secondary_lambda(&rows, &n);
        let (k2, d2) = (
            self.axis_omega_radps * self.axis_omega_radps,
            2.0 * self.axis_zeta * self.axis_omega_radps,
        );
        let m = lambda2 * (a.cross(target_axis) * k2 - across * wb * d2);
        let d_axis = lambda2 * (d2 + h * k2);
        for j in 0..count {
            let c = self.arm.col(j);
            let mut t = ts.jp[j].dot(f) + w[j].dot(m) - input.gravity_force[c];
            for k in 0..count {
                out.damping[j][k] = ts.jp[j].dot(d_task * ts.jp[k]) + w[j].dot(d_axis * w[k]);
            }
            if self.active[j] {
                out.damping[j][j] += self.joint_damping_nms_per_rad;
            } else {
                t += self.hold_kp[j] * (self.hold_rad[j] - input.q[self.arm.dof(j)]);
                out.damping[j][j] += self.hold_kd[j] + h * self.hold_kp[j];
            }
            out.torque0_nm[j] = t;
        }
        saturate(self.arm, &self.torque_limit_nm, v, out);
    }
}

/// Applies the torque limits: a joint whose torque at the tick's start rates exceeds its limit applies
/// the limit, explicitly, and leaves the implicit system (its row and column).
pub fn saturate(
    arm: ArmJoints,
    limit: &ArmArray<f64>,
    v: &crate::dynamics::Vector,
    out: &mut Actuation,
) {
    let n = arm.count;
    let rates: ArmArray<f64> = std::array::from_fn(|j| if j < n { v[arm.col(j)] } else { 0.0 });
    let now = out.torques_at(&rates[..n]);
    for j in 0..n {
        out.saturated[j] = now[j].abs() > limit[j];
        if out.saturated[j] {
            out.torque0_nm[j] = now[j].clamp(-limit[j], limit[j]);
            for k in 0..n {
                if k != j && !out.saturated[k] {
                    // What the dropped column carried becomes explicit for the other rows.
                    out.torque0_nm[k] -= out.damping[k][j] * rates[j];
                }
                out.damping[j][k] = 0.0;
                out.damping[k][j] = 0.0;
            }
        }
    }
}
