//! The plain-data record the physics thread publishes every tick. Renderer, recorder and haptic
//! feedback read snapshots; nothing reads the simulation state directly.
//!
//! Frames and signs: every vector is in the world frame (z up, or along the terrain normal's world
//! components on a slope). Poses are those at the *start* of the tick; velocities are those *over* the
//! tick (`v⁺`, which the positions advance with and at which the implicit contact and servo forces are
//! evaluated); forces are those acting over the tick.

use super::input::{Inputs, MAX_APPLIED, MAX_SPRINGS};
use crate::math::{DVec3, Pose, Wrench};
use crate::model::layout::{ARM_JOINTS, BODY_COUNT, DOF_COUNT, WHEEL_COUNT};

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
    pub body_poses: [Pose; BODY_COUNT],
    /// Chassis centre-of-mass velocity, m/s, world.
    pub chassis_velocity: DVec3,
    /// Chassis angular velocity, rad/s, world.
    pub chassis_angular_velocity: DVec3,
    /// Arm joint angles, rad.
    pub joint_angles: [f64; ARM_JOINTS],
    /// Arm joint rates, rad/s.
    pub joint_rates: [f64; ARM_JOINTS],
    /// Suspension angles, rad: rocker differential (left rocker +, right −), left bogie, right bogie.
    pub suspension_angles: [f64; 3],
    /// Suspension rates, rad/s, in `suspension_angles` order.
    pub suspension_rates: [f64; 3],
    /// Arm joint actuator torques, N·m.
    pub joint_torques: [f64; ARM_JOINTS],
    /// Arm joints whose actuator is at its torque limit this tick.
    pub joint_saturated: [bool; ARM_JOINTS],
    /// Joint coordinates past a stop this tick (`layout::JOINT_NAMES` order).
    pub at_stop: [bool; DOF_COUNT],
    /// Joint coordinates braked at their rate limit this tick.
    pub rate_limited: [bool; DOF_COUNT],
    /// The tool tip's contact with the rock (default when there is no rock or no contact).
    pub rock: RockContact,
    /// Deepest point of the arm in the ground this tick, m (0: clear).
    pub arm_in_ground_m: f64,
    /// Tool tip position, m, world.
    pub tool_tip: DVec3,
    /// Tool tip velocity, m/s, world.
    pub tool_tip_velocity: DVec3,
    /// Ground contact per wheel, in `layout::WHEEL_NAMES` order.
    pub wheels: [WheelContact; WHEEL_COUNT],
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
    /// The snapshot before any tick: every field zero, bodies at the identity.
    pub const EMPTY: Snapshot = Snapshot {
        tick: 0,
        time_s: 0.0,
        body_poses: [Pose::IDENTITY; BODY_COUNT],
        chassis_velocity: DVec3::ZERO,
        chassis_angular_velocity: DVec3::ZERO,
        joint_angles: [0.0; ARM_JOINTS],
        joint_rates: [0.0; ARM_JOINTS],
        suspension_angles: [0.0; 3],
        suspension_rates: [0.0; 3],
        joint_torques: [0.0; ARM_JOINTS],
        joint_saturated: [false; ARM_JOINTS],
        at_stop: [false; DOF_COUNT],
        rate_limited: [false; DOF_COUNT],
        rock: RockContact {
            in_contact: false,
            point: DVec3::ZERO,
            normal: DVec3::ZERO,
            force: DVec3::ZERO,
            normal_n: 0.0,
            slipping: false,
        },
        arm_in_ground_m: 0.0,
        tool_tip: DVec3::ZERO,
        tool_tip_velocity: DVec3::ZERO,
        wheels: [WheelContact {
            in_contact: false,
            point: DVec3::ZERO,
            normal: DVec3::ZERO,
            force: DVec3::ZERO,
            normal_n: 0.0,
            velocity: DVec3::ZERO,
            slip_velocity: DVec3::ZERO,
            slipping: false,
            traction_limit_n: 0.0,
        }; WHEEL_COUNT],
        tool_mount_wrench: Wrench {
            force: DVec3::ZERO,
            torque: DVec3::ZERO,
        },
        inputs: Inputs::EMPTY,
        spring_forces: [DVec3::ZERO; MAX_SPRINGS],
        applied: [AppliedForce {
            point: DVec3::ZERO,
            wrench: Wrench {
                force: DVec3::ZERO,
                torque: DVec3::ZERO,
            },
        }; MAX_APPLIED],
        applied_count: 0,
    };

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
