//! The compiled model: immutable during a run, SI units, validated. Built once from a `Scenario`.

mod arm;
pub mod arm_ground;
mod compile;
mod description;
mod family;
pub mod ik;
pub mod layout;
mod limits;
mod mass_props;
pub mod plausibility;
pub mod reach;
mod rock;
mod soil_map;
pub mod terrain;
pub mod wheel_drive;

pub use arm::{PRESS_ON_S, anchor_to_start};
pub use compile::compile;
pub use layout::Layout;

pub use family::wheel_names as family_wheel_names;
pub use limits::Limits;
pub use plausibility::MAX_MU;
pub use rock::{Rock, RockShape, RockTouch};
pub use soil_map::{SoilMap, SoilRegion};
pub use terrain::{Surface, Terrain};
pub use wheel_drive::WheelDrive;

use std::time::Duration;

use crate::control::ArmController;
use crate::dynamics::{Coords, Tree};
use crate::math::{DVec3, Pose};
use crate::soil::{Soil, WheelSoil, traction_n};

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

/// What part a body plays (for drawing and picking).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyRole {
    Chassis,
    /// A rocker, a bogie or another suspension link.
    Linkage,
    /// Wheel by index in `Model::layout.wheel_names` order.
    Wheel(usize),
    ArmLink,
    Tool,
}

/// A body as the outside world sees it: which dynamic body carries it, where, and how it looks.
#[derive(Clone, Debug)]
pub struct Body {
    pub name: String,
    pub role: BodyRole,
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

/// Where a load acts, compiled from an `input::program::LoadPointSpec`: a site fixed to a body
/// (the tool tip, the chassis centre of mass, a point of a body, a wheel's centre as its body's
/// origin) or a wheel's contact patch. The step takes sites only: a force source turns a contact
/// patch into the site on its wheel where it was at the start of the tick
/// (`runtime::resolve_load_point`), and `sim::Inputs` refuses one it did not.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LoadPoint {
    /// The tip of the coring tool.
    ToolTip,
    /// The chassis centre of mass.
    Chassis,
    /// A point fixed to body `body` (index into `Model::bodies`), `offset_m` (m) from its origin in
    /// its frame.
    Body { body: usize, offset_m: DVec3 },
    /// A wheel's contact patch, by index in `Model::layout.wheel_names` order.
    ContactPatch(usize),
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
    /// Tool axis (unit, from the mount toward the tip), roll-link frame.
    pub axis: DVec3,
}

/// The plant: everything `step` reads, fixed for a run. What a run *does* (pushes, the tool, duration)
/// is a `runtime::RunScript`.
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
    /// The chassis frame's origin (the tree's root) in the rover frame (x forward, y left, z up, origin
    /// on the ground under the chassis centre), m.
    pub chassis_com: DVec3,
    /// Names and roles of the rover's parts: wheel and joint names, the arm's coordinates.
    pub layout: Layout,
    /// The bodies as drawn and as load points (`Body` loads index them), chassis first.
    pub bodies: Vec<Body>,
    /// The wheels, in `layout.wheel_names` order.
    pub wheels: Vec<Wheel>,
    /// What commands the arm's joints.
    pub controller: ArmController,
    /// The rock face the tool presses on, if any.
    pub rock: Option<Rock>,
    /// Joint stops and rate limits.
    pub limits: Limits,
    /// The arm's points checked against the ground.
    pub arm_points: Vec<arm_ground::ArmPoint>,
    /// Dynamic body of the roll link, which carries the tool.
    pub tool_dyn_body: usize,
    pub tool: ToolBody,
    pub friction: Friction,
    /// Traction where no soil region holds a wheel's contact point.
    pub traction: TractionLaw,
    /// Soil by region over the terrain.
    pub soil_map: SoilMap,
    pub contact: Contact,
    /// Where the rover is placed before it settles: chassis pose with every wheel sunk by its static
    /// share of the weight (`runtime::prepare` settles it from here).
    pub placement: Pose,
    /// Joint coordinates at placement, rad: suspension level, arm at its set-points.
    pub placement_q: Coords,
    /// A wheel whose accumulated sliding exceeds this has slipped, m.
    pub slip_threshold_m: f64,
    /// The wheels that drive against slip (`stabilization` Wheels or ArmWheels); `None`: every wheel
    /// braked.
    pub drive: Option<WheelDrive>,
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

    /// The traction law at world point `p`: its soil region's, or the scenario's own.
    #[inline]
    pub fn traction_at(&self, p: DVec3) -> &TractionLaw {
        self.soil_map.at(p).unwrap_or(&self.traction)
    }

    /// Whether the model runs a sampling operation (its controller follows the operation's schedule).
    pub fn has_operation(&self) -> bool {
        matches!(&self.controller, ArmController::Osc(o) if o.path.is_some())
    }

    /// The sampling operation's phase going on at `t_s` (s), by name; `None` without an operation or
    /// between its phases.
    pub fn phase_at(&self, t_s: f64) -> Option<&'static str> {
        match &self.controller {
            ArmController::Osc(o) => o.path.as_ref()?.label_at(t_s),
            ArmController::JointPd(_) => None,
        }
    }
}

/// Mass of everything but the chassis of the scenario's rover, kg: the lightest rover that can be built
/// from it has this plus a chassis. `None` for a rover file not read yet.
pub fn non_chassis_mass_kg(s: &crate::scenario::Scenario) -> Option<f64> {
    match &s.rover {
        crate::scenario::Rover::Family(r) => Some(family::family_non_chassis_mass_kg(r, &s.arm)),
        crate::scenario::Rover::Tree { description, .. } => {
            Some(description::non_chassis_mass_kg(description))
        }
        _ => None,
    }
}

/// The wheel names of the scenario's rover; `None` for a rover file not read yet.
pub fn wheel_names(rover: &crate::scenario::Rover) -> Option<Vec<String>> {
    match rover {
        crate::scenario::Rover::Family(r) => Some(family::wheel_names(r)),
        crate::scenario::Rover::Tree { description, .. } => {
            Some(description.wheels.iter().map(|w| w.name.clone()).collect())
        }
        _ => None,
    }
}
