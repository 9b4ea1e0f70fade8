//! The plain-data record the physics thread publishes every tick. Renderer, recorder and haptic
//! feedback read snapshots; nothing reads the simulation state directly.
//!
//! Frames and signs: every vector is in the world frame (z up, or along the terrain normal's world
//! components on a slope). Poses are those at the *start* of the tick; velocities are those *over* the
//! tick (`v⁺`, which the positions advance with and at which the implicit contact and servo forces are
//! evaluated); forces are those acting over the tick.

use super::input::{Inputs, MAX_APPLIED, MAX_SPRINGS};
use crate::bounded::Bounded;
use crate::math::{DVec3, Pose, Wrench};
use crate::model::Model;
use crate::model::layout::{MAX_ARM_JOINTS, MAX_DOFS, MAX_VISUAL_BODIES, MAX_WHEELS};

/// A value per arm joint (the model's arm joint count of them).
pub type PerArmJoint<T> = Bounded<T, MAX_ARM_JOINTS>;
/// A value per joint coordinate.
pub type PerDof<T> = Bounded<T, MAX_DOFS>;

/// Ground contact of one wheel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelContact {
    /// Whether the wheel touches the terrain this tick.
    pub in_contact: bool,
    /// Contact point, m, world frame.
    pub point: DVec3,
    /// Terrain normal at the contact (unit, out of the ground).
    pub normal: DVec3,
    /// Ground reaction force: force of the terrain on the wheel, N, world frame.
    pub force: DVec3,
    /// Component of `force` along the terrain normal, N (≥ 0: the ground only pushes).
    pub normal_n: f64,
    /// Velocity of the wheel's material point at the contact, m/s, world frame.
    pub velocity: DVec3,
    /// The part of `velocity` tangential to the terrain (the slip velocity), m/s, world frame.
    pub slip_velocity: DVec3,
    /// True while the contact is sliding rather than sticking.
    pub slipping: bool,
    /// The break-away traction at this tick's normal load (μ_s·N, or the soil's H(N)), N: the contact
    /// sticks while its tangential force stays below it.
    pub traction_limit_n: f64,
    /// A driven wheel's angle about its axle since the run started, rad (0 for a braked wheel).
    pub drive_angle_rad: f64,
    /// Torque a driven wheel's drive holds it with about its axle, N·m, at most the drive's limit
    /// (0 for a braked wheel: its brake holds whatever the ground puts on it).
    pub drive_torque_nm: f64,
}

/// The tool tip's contact with the rock face.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RockContact {
    /// Whether the tip is in the rock this tick.
    pub in_contact: bool,
    /// The tool tip, m, world.
    pub point: DVec3,
    /// Outward face normal (unit), world.
    pub normal: DVec3,
    /// Force of the rock on the tool, N, world.
    pub force: DVec3,
    /// Its component along the normal, N (≥ 0).
    pub normal_n: f64,
    /// True while the bit slides across its hole.
    pub slipping: bool,
}

/// An external force applied this tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AppliedForce {
    /// Point of application, m, world frame.
    pub point: DVec3,
    /// Force and torque applied, N and N·m, world frame.
    pub wrench: Wrench,
}

/// Everything observable about one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapshot {
    /// Tick index; time is `tick / rate`.
    pub tick: u64,
    /// Simulated time, s.
    pub time_s: f64,
    /// World pose of every body, indexed like `Model::bodies` (chassis first).
    pub body_poses: Bounded<Pose, MAX_VISUAL_BODIES>,
    /// Chassis centre-of-mass velocity, m/s, world.
    pub chassis_velocity: DVec3,
    /// Chassis angular velocity, rad/s, world.
    pub chassis_angular_velocity: DVec3,
    /// Arm joint angles, rad, base to tool.
    pub joint_angles: PerArmJoint<f64>,
    /// Arm joint rates, rad/s.
    pub joint_rates: PerArmJoint<f64>,
    /// Suspension angles, rad: the coordinates before the arm's (Rocky 8: rocker differential, left
    /// rocker +, right −; left bogie; right bogie).
    pub suspension_angles: PerDof<f64>,
    /// Suspension rates, rad/s, in `suspension_angles` order.
    pub suspension_rates: PerDof<f64>,
    /// Arm joint actuator torques, N·m.
    pub joint_torques: PerArmJoint<f64>,
    /// Arm joints whose actuator is at its torque limit this tick.
    pub joint_saturated: PerArmJoint<bool>,
    /// Joint coordinates past a stop this tick (`Model::layout.joint_names` order).
    pub at_stop: PerDof<bool>,
    /// Joint coordinates braked at their rate limit this tick.
    pub rate_limited: PerDof<bool>,
    /// The tool tip's contact with the rock (default when there is no rock or no contact).
    pub rock: RockContact,
    /// Deepest point of the arm in the ground this tick, m (0: clear).
    pub arm_in_ground_m: f64,
    /// Tool tip position, m, world.
    pub tool_tip: DVec3,
    /// Tool axis (unit, from the mount toward the tip and the rock), world.
    pub tool_axis: DVec3,
    /// Tool tip velocity, m/s, world.
    pub tool_tip_velocity: DVec3,
    /// Ground contact per wheel, in `Model::layout.wheel_names` order.
    pub wheels: Bounded<WheelContact, MAX_WHEELS>,
    /// Wrench the tool exerts on the arm at the tool mount (the 6-axis force–torque sensor), world frame,
    /// torque about the mount point. N, N·m.
    pub tool_mount_wrench: Wrench,
    /// The inputs applied this tick, exactly (loads with their points, coupling springs, generalised
    /// forces): what `--replay` re-applies.
    pub inputs: Inputs,
    /// Force of each coupling spring on the rover this tick (the order `Inputs::add_spring` was called),
    /// N, world; zero where there is none. Also among `applied`.
    pub spring_forces: [DVec3; MAX_SPRINGS],
    /// External forces applied this tick (loads, then coupling springs); the first `applied_count`
    /// entries are valid.
    pub applied: [AppliedForce; MAX_APPLIED],
    pub applied_count: usize,
}

impl Snapshot {
    /// The snapshot of `model` before any tick: every field zero, bodies at the identity, each list as
    /// long as the model has wheels, bodies and joints.
    pub fn sized(model: &Model) -> Snapshot {
        let arm = model.layout.arm.count;
        let dofs = model.tree.dofs;
        let zero_wrench = Wrench {
            force: DVec3::ZERO,
            torque: DVec3::ZERO,
        };
        Snapshot {
            tick: 0,
            time_s: 0.0,
            body_poses: Bounded::filled(Pose::IDENTITY, model.bodies.len()),
            chassis_velocity: DVec3::ZERO,
            chassis_angular_velocity: DVec3::ZERO,
            joint_angles: Bounded::filled(0.0, arm),
            joint_rates: Bounded::filled(0.0, arm),
            suspension_angles: Bounded::filled(0.0, dofs - arm),
            suspension_rates: Bounded::filled(0.0, dofs - arm),
            joint_torques: Bounded::filled(0.0, arm),
            joint_saturated: Bounded::filled(false, arm),
            at_stop: Bounded::filled(false, dofs),
            rate_limited: Bounded::filled(false, dofs),
            rock: RockContact::default(),
            arm_in_ground_m: 0.0,
            tool_tip: DVec3::ZERO,
            tool_axis: DVec3::ZERO,
            tool_tip_velocity: DVec3::ZERO,
            wheels: Bounded::filled(WheelContact::default(), model.wheels.len()),
            tool_mount_wrench: zero_wrench,
            inputs: Inputs::EMPTY,
            spring_forces: [DVec3::ZERO; MAX_SPRINGS],
            applied: [AppliedForce {
                point: DVec3::ZERO,
                wrench: zero_wrench,
            }; MAX_APPLIED],
            applied_count: 0,
        }
    }

    /// Sum of the ground reaction forces, N, world.
    pub fn grf_sum(&self) -> DVec3 {
        self.wheels.iter().map(|w| w.force).sum()
    }

    /// Sum of the applied external forces, N, world.
    pub fn applied_force_sum(&self) -> DVec3 {
        self.applied[..self.applied_count]
            .iter()
            .map(|a| a.wrench.force)
            .sum()
    }
}
