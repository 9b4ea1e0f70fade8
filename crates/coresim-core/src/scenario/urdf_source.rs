//! A URDF rover as a scenario names it: the file, and what URDF cannot say — which links are wheels,
//! where the arm starts, which link is the coring tool. Read into a [`RoverDescription`] by
//! [`crate::scenario::urdf::read`] when the scenario is loaded.
//!
//! [`RoverDescription`]: super::rover_description::RoverDescription

use std::path::PathBuf;

use serde::Deserialize;

/// `rover: Urdf(path: "../rovers/rocky8.urdf", wheels: [...], arm_base: "chassis", tool_link: "tool")`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UrdfSource {
    /// The URDF file, relative to the scenario's folder.
    pub path: PathBuf,
    /// The wheel links, in the order of the records' columns; each needs a `<collision>` cylinder
    /// (its radius and length are the wheel's radius and width, its axis the axle). A wheel's name in
    /// records and load points is the link name without a leading `wheel_`.
    pub wheels: Vec<String>,
    /// The link the arm is mounted on; the arm's joints are the revolute joints from it to `tool_link`.
    pub arm_base: String,
    /// The coring tool's link, on a fixed joint to the last arm link; its `<collision>` cylinder gives
    /// the tool axis, the mount (its near end) and the tip (its far end).
    pub tool_link: String,
    /// Total mass, kg: the root link's mass is scaled to reach it (`None`: the URDF's masses).
    #[serde(default)]
    pub total_mass_kg: Option<f64>,
    /// Yaw of the rover about the terrain normal, degrees from world +x.
    #[serde(default)]
    pub heading_deg: f64,
}
