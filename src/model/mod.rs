//! The compiled model: immutable during a run, SI units, validated. Built once from a `Scenario`.

mod compile;
pub mod plausibility;
mod rover;
mod terrain;
mod validate;

pub use compile::compile;
pub use rover::non_chassis_mass_kg;
pub use terrain::Terrain;

use std::time::Duration;

use crate::dynamics::{DOF_COUNT, Tree};
use crate::math::{DVec3, Pose};
use crate::sim::snapshot::{ARM_JOINTS, BODY_COUNT, WHEEL_COUNT};
use crate::soil::{Soil, WheelSoil, traction_n};

/// Body indices into `Snapshot::body_poses` and `Model::bodies`.
pub mod body {
    pub const CHASSIS: usize = 0;
    pub const ROCKER_L: usize = 1;
    pub const ROCKER_R: usize = 2;
    pub const BOGIE_L: usize = 3;
    pub const BOGIE_R: usize = 4;
    /// First wheel; wheels follow in `WHEEL_NAMES` order.
    pub const WHEEL_0: usize = 5;
    /// First arm link (the yaw turret); five links follow.
    pub const ARM_0: usize = 11;
    pub const TOOL: usize = 16;
}

/// Joint coordinate indices (into `State::q`).
pub mod dof {
    /// Rocker differential: left rocker turns by +q, right by −q.
    pub const DIFFERENTIAL: usize = 0;
    pub const BOGIE_L: usize = 1;
    pub const BOGIE_R: usize = 2;
    /// First arm joint; five follow (yaw, shoulder pitch, elbow pitch, wrist pitch, roll).
    pub const ARM_0: usize = 3;
}

/// Shape of a body for drawing, in the body's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VisualShape {
    /// Box centred at `center`, half extents in m.
    Box { center: DVec3, half_extents: DVec3 },
    /// Cylinder centred at `center` with its axis along `axis` (unit), m.
    Cylinder {
        center: DVec3,
        axis: DVec3,
        radius: f64,
        half_length: f64,
    },
    /// Slender link from `from` to `to` of radius `radius`, m.
    Segment { from: DVec3, to: DVec3, radius: f64 },
}

/// A body as the outside world sees it: which dynamic body carries it, where, and how it looks.
#[derive(Clone, Debug)]
pub struct Body {
    pub name: &'static str,
    /// Index of the dynamic body it is rigidly part of.
    pub dyn_body: usize,
    /// Its frame in the dynamic body's frame.
    pub offset: Pose,
    pub shapes: Vec<VisualShape>,
}

/// A wheel: where it sits on its dynamic body.
#[derive(Clone, Copy, Debug)]
pub struct Wheel {
    pub dyn_body: usize,
    /// Wheel centre in the dynamic body's frame, m.
    pub center: DVec3,
    /// Axle direction (unit) in the dynamic body's frame.
    pub axle: DVec3,
    /// Radius, m.
    pub radius_m: f64,
    /// Width, m.
    pub width_m: f64,
}

/// The arm's joint controller: PD about set-points with gravity compensation, torque-limited.
#[derive(Clone, Copy, Debug)]
pub struct ArmController {
    /// Set-points, rad.
    pub targets_rad: [f64; ARM_JOINTS],
    /// N·m/rad.
    pub kp: [f64; ARM_JOINTS],
    /// N·m·s/rad.
    pub kd: [f64; ARM_JOINTS],
    /// N·m.
    pub torque_limit_nm: [f64; ARM_JOINTS],
    pub gravity_compensation: bool,
}

/// Wheel–ground friction (the four SAI terms).
#[derive(Clone, Copy, Debug)]
pub struct Friction {
    pub static_mu: f64,
    pub dynamic_mu: f64,
    /// N·s/m.
    pub viscous_ns_per_m: f64,
    /// Stick stiffness, N/m.
    pub grip_n_per_m: f64,
    /// Stick damping, N·s/m.
    pub grip_damping_ns_per_m: f64,
}

/// How each wheel's traction limit follows its normal load, evaluated every tick.
#[derive(Clone, Copy, Debug)]
pub enum TractionLaw {
    /// Coulomb: static limit μ_s·N, sliding force μ_d·N.
    Coulomb,
    /// Soil shear strength (paper section 5): break-away and sliding both at `H(N)`, the soil's
    /// traction for the wheel's current load (a sheared soil has no separate dynamic value).
    Soil { soil: Soil, wheel: WheelSoil },
}

impl TractionLaw {
    /// (static break-away limit, sliding force), N, for a normal load `normal_n` (N).
    #[inline]
    pub fn limits(&self, friction: &Friction, normal_n: f64) -> (f64, f64) {
        match self {
            TractionLaw::Coulomb => (
                friction.static_mu * normal_n,
                friction.dynamic_mu * normal_n,
            ),
            TractionLaw::Soil { soil, wheel } => {
                let h = traction_n(soil, wheel, normal_n);
                (h, h)
            }
        }
    }
}

/// Normal contact parameters.
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    /// N/m.
    pub stiffness_n_per_m: f64,
    /// N·s/m.
    pub damping_ns_per_m: f64,
}

/// Where an external force acts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForcePoint {
    ToolTip,
    Chassis,
    Wheel(usize),
}

/// A scripted force: zero before `start`, then a linear ramp to `force_n` over `ramp`.
#[derive(Clone, Copy, Debug)]
pub struct Push {
    pub point: ForcePoint,
    /// N, world.
    pub force_n: DVec3,
    /// s.
    pub start_s: f64,
    /// s.
    pub ramp_s: f64,
}

impl Push {
    /// The force at time `t_s` (s), N.
    pub fn force_at(&self, t_s: f64) -> DVec3 {
        let x = t_s - self.start_s;
        if x < 0.0 {
            DVec3::ZERO
        } else if self.ramp_s <= 0.0 || x >= self.ramp_s {
            self.force_n
        } else {
            self.force_n * (x / self.ramp_s)
        }
    }
}

/// Mass properties of the tool, for the force–torque sensor at its mount.
#[derive(Clone, Copy, Debug)]
pub struct ToolBody {
    /// kg.
    pub mass_kg: f64,
    /// Centre of mass on the roll link's dynamic body, m.
    pub com: DVec3,
    /// Inertia about the centre of mass, roll-link frame, kg·m².
    pub inertia: glam::DMat3,
    /// Mount (force–torque sensor) point, m, roll-link frame.
    pub mount: DVec3,
    /// Tool tip, m, roll-link frame.
    pub tip: DVec3,
}

/// Everything fixed about a run.
#[derive(Clone, Debug)]
pub struct Model {
    pub name: String,
    /// The file it came from (for messages).
    pub source: String,
    /// Physics rate, Hz.
    pub tick_rate_hz: u32,
    /// Tick length.
    pub tick: Duration,
    /// Tick length, s.
    pub dt_s: f64,
    /// Gravity vector, m/s², world.
    pub gravity: DVec3,
    pub terrain: Terrain,
    pub tree: Tree,
    pub bodies: [Body; BODY_COUNT],
    pub wheels: [Wheel; WHEEL_COUNT],
    pub arm: ArmController,
    /// Dynamic body of the roll link, which carries the tool.
    pub tool_dyn_body: usize,
    pub tool: ToolBody,
    pub friction: Friction,
    pub traction: TractionLaw,
    pub contact: Contact,
    /// Initial chassis pose (resting on the terrain with the static sinkage).
    pub initial_base: Pose,
    /// Initial joint coordinates, rad.
    pub initial_q: [f64; DOF_COUNT],
    pub push: Option<Push>,
    /// The coring tool, validated.
    pub corer: Option<crate::corer::ToolSpec>,
    /// When the tool starts pressing, s.
    pub tool_start_s: f64,
    /// m.
    pub slip_threshold_m: f64,
    /// Default run length, s.
    pub duration_s: f64,
}

impl Model {
    /// Total mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.tree.mass_kg()
    }

    /// Weight, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg() * self.gravity.length()
    }
}
