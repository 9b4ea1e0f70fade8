//! What a scenario says about the arm's controller, the rock face the tool presses on and the
//! mechanism's limits. Every struct refuses unknown fields; every field has a Rocky 8 default.

use serde::Deserialize;

/// Which controller commands the arm. RON: `controller: JointPd` or `controller: Osc((...))`.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
pub enum ControllerSpec {
    /// Joint PD about `arm.joint_targets_deg` with gravity compensation (gains `arm.kp/kd`).
    #[default]
    JointPd,
    /// Operational-space control of the tool tip and tool axis (Khatib 1987).
    Osc(OscSpec),
}

/// Operational-space control of the tool (Khatib 1987, the paper's reference [9]): the tip position
/// and the tool-axis direction; along the axis, force control of the preload when a rock is present.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct OscSpec {
    /// Natural frequency of the tip-position task, Hz (stiffness `Λ·(2πf)²`).
    pub position_hz: f64,
    /// Damping ratio of the tip-position task, dimensionless.
    pub damping_ratio: f64,
    /// Natural frequency of the tool-axis direction task, Hz.
    pub axis_hz: f64,
    /// Damping ratio of the tool-axis direction task, dimensionless.
    pub axis_damping_ratio: f64,
    /// Preload the arm pushes the rock with along the tool axis, N, in [0, 1e4] (`corer::MAX_PRELOAD_N`);
    /// `None`: the tool's preload (0 with no tool). Only used when the scenario has a rock.
    pub preload_n: Option<f64>,
    /// Damping along the tool axis while force-controlled, N·s/m: sets the approach speed
    /// (preload / damping) and damps the force loop.
    pub axial_damping_ns_per_m: f64,
    /// Slip accommodation: hold the tool tip and axis fixed in the world (the rock's frame) while the
    /// rover moves; off: hold them fixed relative to the chassis.
    pub accommodation: bool,
    /// Freeze the yaw and roll joints (the paper's three-DOF variant): accommodation in the arm's
    /// vertical plane only.
    pub three_dof: bool,
    /// An optional step of the tip target: at `at_s` the target moves by `offset_m` (world when
    /// accommodating, chassis frame otherwise).
    pub step: Option<TargetStepSpec>,
}

impl Default for OscSpec {
    fn default() -> Self {
        Self {
            position_hz: 5.0,
            damping_ratio: 1.0,
            axis_hz: 5.0,
            axis_damping_ratio: 1.0,
            preload_n: None,
            axial_damping_ns_per_m: 2500.0,
            accommodation: true,
            three_dof: false,
            step: None,
        }
    }
}

/// A step of the tool-tip target.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TargetStepSpec {
    /// When the target moves, s.
    pub at_s: f64,
    /// By how much, m.
    pub offset_m: [f64; 3],
}

/// The rock face the tool presses on.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RockSpec {
    pub shape: RockShapeSpec,
    pub placement: RockPlacementSpec,
    /// Normal stiffness of the tool–rock contact, N/m.
    pub stiffness_n_per_m: f64,
    /// Normal damping of the tool–rock contact, N·s/m.
    pub damping_ns_per_m: f64,
    /// Coulomb coefficient across the tool axis (the bit in its hole), dimensionless.
    pub friction_mu: f64,
    /// Tangential stiffness while the bit sticks in its hole, N/m.
    pub grip_n_per_m: f64,
    /// Tangential damping while it sticks, N·s/m.
    pub grip_damping_ns_per_m: f64,
}

impl Default for RockSpec {
    fn default() -> Self {
        Self {
            shape: RockShapeSpec::Plane,
            placement: RockPlacementSpec::AtToolTip,
            stiffness_n_per_m: 2.0e5,
            damping_ns_per_m: 1.0e3,
            friction_mu: 0.6,
            grip_n_per_m: 1.0e5,
            grip_damping_ns_per_m: 500.0,
        }
    }
}

/// The rock's shape.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum RockShapeSpec {
    /// An unbounded face (a half-space).
    Plane,
    /// A box whose face is at the placement; half extents along the face normal, then across it, m.
    Box { half_extents_m: [f64; 3] },
    /// `terrain.rocks[i]` (counted from 0): the wheels rest on it too and it is drawn with the ground.
    /// The tip meets its nearest face; its placement is the terrain's (leave `placement` out).
    TerrainRock(usize),
}

impl RockShapeSpec {
    /// The terrain rock it names, if it names one.
    pub fn terrain_index(&self) -> Option<usize> {
        match self {
            Self::TerrainRock(i) => Some(*i),
            _ => None,
        }
    }
}

/// Where the rock's face is.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum RockPlacementSpec {
    /// Through the tool tip of the settled rover, facing the tool (its normal against the tool axis).
    AtToolTip,
    /// Through `point_m` (world, m) with outward normal `normal` (world, normalised on compile).
    At { point_m: [f64; 3], normal: [f64; 3] },
}

/// Mechanism limits: unilateral springs at the rocker, bogie and arm joint stops, and arm joint rate
/// limits.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct LimitsSpec {
    /// Rocker differential stops, ± degrees (> 0; 180 or more: no stop).
    pub rocker_deg: f64,
    /// Bogie stops relative to their rocker, ± degrees (> 0; 180 or more: no stop).
    pub bogie_deg: f64,
    /// Arm joint stops, (min, max) degrees per joint. Defaults: the yaw turret turns a little past half
    /// a turn each way (the arm stows back over the chassis at 180°); roll is free (±1000°).
    #[serde(deserialize_with = "super::list::list")]
    pub arm_deg: Vec<(f64, f64)>,
    /// Arm joint rate limits, rad/s per joint.
    #[serde(deserialize_with = "super::list::list")]
    pub arm_rate_radps: Vec<f64>,
    /// Stiffness of every stop, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// Damping of every stop while engaged, N·m·s/rad; also the brake above a rate limit.
    pub damping_nms_per_rad: f64,
}

impl Default for LimitsSpec {
    fn default() -> Self {
        Self {
            rocker_deg: 25.0,
            bogie_deg: 35.0,
            arm_deg: vec![
                (-190.0, 190.0),
                (-100.0, 100.0),
                (-160.0, 160.0),
                (-120.0, 120.0),
                (-1000.0, 1000.0),
            ],
            arm_rate_radps: vec![1.5, 1.5, 1.5, 2.0, 10.0],
            stiffness_nm_per_rad: 2.0e4,
            damping_nms_per_rad: 200.0,
        }
    }
}

/// A tool target by inverse kinematics: the tool tip at `point_m` (rover frame: x forward, y left,
/// z up, origin on the ground under the chassis centre, m) with the tool axis along `direction`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ToolTargetSpec {
    pub point_m: [f64; 3],
    /// Tool axis, rover frame (normalised on compile), e.g. (0, 0, -1) straight down, (1, 0, 0)
    /// horizontal ahead.
    pub direction: [f64; 3],
}
