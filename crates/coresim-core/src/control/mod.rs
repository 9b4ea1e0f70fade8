//! Arm controllers: what the arm's actuators command each tick, from the state the step has assembled.
//!
//! A controller returns an [`Actuation`]: an explicit torque per arm joint plus an implicit damping
//! matrix, so the step can treat the stiff part of a servo implicitly (`τ = τ₀ − D·q̇⁺`, with `D` moved
//! to the left-hand side of the solve, as the contact springs are). The joint PD servo is one
//! implementation ([`JointPd`]); the operational-space controller ([`Osc`]) is the other.

mod joint_pd;
mod osc;
pub mod path;
mod task;

pub use joint_pd::JointPd;
pub use osc::{Anchor, ForceTask, Osc, saturate};
pub use task::{ArmArray, ArmJoints, ArmMat, MAX_ARM_JOINTS, TaskSpace, pseudo_inverse_sym};

use crate::dynamics::{Coords, Kinematics, Mat, Tree, Vector};
use crate::math::Pose;

/// What a controller may read: the configuration, velocity and the dynamics assembled at it.
pub struct ControlInput<'a> {
    /// Tick length, s.
    pub dt_s: f64,
    /// Simulated time at the tick's start, s.
    pub time_s: f64,
    /// Joint coordinates, rad (`State::q` order).
    pub q: &'a Coords,
    /// Generalised velocity at the start of the tick (chassis m/s and rad/s, then joint rates rad/s).
    pub v: &'a Vector,
    /// Generalised gravity force at `q` (N, N·m per coordinate).
    pub gravity_force: &'a Vector,
    /// Mass matrix at `q`.
    pub mass: &'a Mat,
    pub kinematics: &'a Kinematics,
    pub tree: &'a Tree,
}

/// A controller's command for one tick: `τ = torque0_nm − damping·q̇⁺` over the arm joints, where q̇⁺ are
/// the arm joint rates at the end of the tick (solved implicitly).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuation {
    /// Explicit torque per arm joint, N·m.
    pub torque0_nm: ArmArray<f64>,
    /// Implicit damping over the arm joint rates, N·m·s/rad (row: joint torqued, column: joint rate).
    pub damping: ArmMat,
    /// Joints whose command hit their torque limit this tick (they apply the limit).
    pub saturated: ArmArray<bool>,
}

impl Actuation {
    /// The torques at arm joint rates `rates` (rad/s, one per arm joint), N·m.
    pub fn torques_at(&self, rates: &[f64]) -> ArmArray<f64> {
        let mut out = self.torque0_nm;
        for (j, t) in out.iter_mut().enumerate().take(rates.len()) {
            let mut d = 0.0;
            for (k, r) in rates.iter().enumerate() {
                d += self.damping[j][k] * r;
            }
            *t -= d;
        }
        out
    }
}

/// Something that commands the arm's joint torques each tick. Runs inside the step: must not allocate.
pub trait Controller {
    fn actuate(&self, input: &ControlInput<'_>, out: &mut Actuation);
}

/// The arm controller a model carries.
#[derive(Clone, Debug)]
pub enum ArmController {
    /// Joint-space PD about fixed set-points with gravity compensation.
    JointPd(Box<JointPd>),
    /// Operational-space control of the tool tip and axis, force control of the preload. (Both boxed:
    /// their per-joint arrays are sized for the largest arm; the tick only reads them.)
    Osc(Box<Osc>),
}

impl ArmController {
    /// Holds the task where the arm is now (the settled start): the operational-space target becomes
    /// the current tip and axis. The joint PD keeps its set-points.
    pub fn anchor_here(&mut self, base: &Pose, tool_pose: &Pose, q: &Coords) {
        if let ArmController::Osc(osc) = self {
            let arm = osc.arm;
            osc.anchor_here(base, tool_pose, &q[arm.dof(0)..arm.dof(arm.count)]);
        }
    }

    /// The arm's joints this controller commands.
    pub fn arm(&self) -> ArmJoints {
        match self {
            ArmController::JointPd(c) => c.arm,
            ArmController::Osc(c) => c.arm,
        }
    }
}

impl Controller for ArmController {
    fn actuate(&self, input: &ControlInput<'_>, out: &mut Actuation) {
        match self {
            ArmController::JointPd(c) => c.actuate(input, out),
            ArmController::Osc(c) => c.actuate(input, out),
        }
    }
}
