//! A rover described as a kinematic tree (`assets/rovers/*.ron`): bodies with their mass and shapes,
//! the joints between them (revolute, fixed, or coupled to another by a ratio), which bodies are wheels,
//! which joints are the arm and where the tool is. `model::compile` turns it into the dynamics' tree,
//! merging bodies on fixed joints into their parent (a wheel into its rocker or bogie: the brakes hold
//! the wheels during coring).
//!
//! Frames: the rover frame is x forward, y left, z up, with its origin on the ground under the chassis
//! centre. Every body's frame is parallel to it with the joints at zero, its origin on the body's joint;
//! each joint's `origin_m` is that point in the parent body's frame, and a body's mass parts and
//! shapes are in its own frame. The chassis (the first body, the root) has its frame origin at
//! `chassis_origin_m` in the rover frame, normally its centre of mass.

use serde::Deserialize;

/// A rover as a tree of bodies.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RoverDescription {
    /// Shown in messages and summaries.
    pub name: String,
    /// The chassis frame's origin in the rover frame, m (its centre of mass; where the floating base is).
    pub chassis_origin_m: [f64; 3],
    /// The bodies, the chassis first; every other body's parent comes before it.
    pub bodies: Vec<BodyDescription>,
    /// The wheels, in the order of the records' columns.
    pub wheels: Vec<WheelDescription>,
    /// The arm.
    pub arm: ArmDescription,
    /// Total mass with arm and tool, kg: the chassis's mass parts are scaled so the rover has it
    /// (what `min-mass` varies); `None` keeps the masses as given.
    #[serde(default)]
    pub total_mass_kg: Option<f64>,
    /// Yaw of the rover about the terrain normal where the scenario stands it, degrees from world +x.
    #[serde(default)]
    pub heading_deg: f64,
    /// The sample container on the deck (a sampling operation's `Transfer`, `CapRemoval` and `Insert`);
    /// `None`: Rocky 8's, [`super::ContainerSpec::default`].
    #[serde(default)]
    pub sample_container: Option<super::ContainerSpec>,
}

/// One rigid body.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BodyDescription {
    pub name: String,
    /// The parent body's name (`None` for the chassis only).
    #[serde(default)]
    pub parent: Option<String>,
    /// The joint to the parent (ignored for the chassis).
    #[serde(default)]
    pub joint: JointDescription,
    /// Its mass, as parts combined about their common centre of mass.
    pub mass: Vec<MassPart>,
    /// How it is drawn, in its frame.
    #[serde(default)]
    pub visuals: Vec<VisualDescription>,
}

/// How a body hangs on its parent.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
pub enum JointDescription {
    /// Rigidly attached, its frame at `origin_m` in the parent's frame.
    #[default]
    Root,
    Fixed {
        /// m, parent frame.
        origin_m: [f64; 3],
    },
    /// A revolute joint with its own coordinate.
    Revolute {
        /// The coordinate's name (the records' `NAME_rad` columns).
        name: String,
        /// m, parent frame.
        origin_m: [f64; 3],
        /// Unit axis (normalised on compile), body frame.
        axis: [f64; 3],
    },
    /// A revolute joint turning by `ratio` times another joint's coordinate (URDF's `<mimic>`; the
    /// rocker differential is `Mimic(of: "differential", ratio: -1)`).
    Mimic {
        /// Its own name (for messages; it has no coordinate of its own).
        name: String,
        /// The joint (a `Revolute` one) it follows.
        of: String,
        ratio: f64,
        /// m, parent frame.
        origin_m: [f64; 3],
        /// Unit axis, body frame.
        axis: [f64; 3],
    },
}

/// A piece of a body's mass.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum MassPart {
    /// A point mass at its centre of mass with its own inertia about it (kg·m², body axes; symmetric,
    /// positive definite, or all zero for a point).
    Inertial {
        mass_kg: f64,
        com_m: [f64; 3],
        inertia_kgm2: [[f64; 3]; 3],
    },
    /// A solid box centred at `center_m` (m), edges along the body axes (length, width, height, m).
    Box {
        mass_kg: f64,
        center_m: [f64; 3],
        size_m: [f64; 3],
    },
    /// A solid cylinder centred at `center_m` along `axis`.
    Cylinder {
        mass_kg: f64,
        center_m: [f64; 3],
        axis: [f64; 3],
        radius_m: f64,
        length_m: f64,
    },
    /// `mass_kg` shared equally by points (a light rod's ends and pivot).
    PointMasses {
        mass_kg: f64,
        points_m: Vec<[f64; 3]>,
    },
}

impl MassPart {
    /// The part's mass, kg.
    pub fn mass_kg(&self) -> f64 {
        match self {
            MassPart::Inertial { mass_kg, .. }
            | MassPart::Box { mass_kg, .. }
            | MassPart::Cylinder { mass_kg, .. }
            | MassPart::PointMasses { mass_kg, .. } => *mass_kg,
        }
    }
}

/// A shape drawn for a body, in its frame, m.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum VisualDescription {
    Box {
        center_m: [f64; 3],
        half_extents_m: [f64; 3],
    },
    Cylinder {
        center_m: [f64; 3],
        axis: [f64; 3],
        radius_m: f64,
        half_length_m: f64,
    },
    /// A slender link from `from_m` to `to_m`.
    Segment {
        from_m: [f64; 3],
        to_m: [f64; 3],
        radius_m: f64,
    },
}

/// A wheel: a body whose centre (its frame origin) rolls on the ground.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WheelDescription {
    /// Short name (`lf`): the records' column prefix and the `ContactPatch(..)` and
    /// `WheelCentre(..)` load points.
    pub name: String,
    /// The wheel's body (its frame origin is the wheel centre).
    pub body: String,
    /// m.
    pub radius_m: f64,
    /// m.
    pub width_m: f64,
    /// Axle direction, body frame (default: y, across the rover).
    #[serde(default = "y_axis")]
    pub axle: [f64; 3],
}

fn y_axis() -> [f64; 3] {
    [0.0, 1.0, 0.0]
}

/// The arm: its joints from the base out, and the coring tool on the last one's body.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ArmDescription {
    /// The arm's revolute joints by name, base to tool (3 to 7; the last turns about the tool axis).
    pub joints: Vec<String>,
    /// The tool's body, on a fixed joint to the last arm joint's body: its mass is what the
    /// force–torque sensor at the mount carries.
    pub tool: String,
    /// The tool's mount (force–torque sensor) point, m, in the last arm joint's body frame.
    pub tool_mount_m: [f64; 3],
    /// The tool tip, m, in the last arm joint's body frame; the tool axis runs from the mount to it.
    pub tool_tip_m: [f64; 3],
    /// The points kept out of the ground.
    pub ground_points: Vec<ArmGroundPoint>,
}

/// A point of the arm kept out of the ground.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ArmGroundPoint {
    pub name: String,
    pub body: String,
    /// m, body frame.
    pub point_m: [f64; 3],
    /// m.
    pub radius_m: f64,
}
