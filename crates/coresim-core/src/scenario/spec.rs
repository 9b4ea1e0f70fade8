//! The scenario schema. Defaults describe Rocky 8 (paper section 5: 62 kg with arm and mast, wheels of
//! diameter 0.200 m and width 0.123 m) with the arm fully extended forward, on flat ground under Mars
//! gravity. Dimensions the paper does not give (wheelbase, track, link lengths and masses) are
//! Rocky-8-like estimates, stated here once.

use serde::Deserialize;

pub use super::terrain_spec::TerrainSpec;

/// A whole scenario file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Human-readable title, shown in summaries and renders.
    pub name: String,
    /// Physics rate, Hz. Must divide one second into a whole number of nanoseconds (1000 → 1 ms ticks).
    pub tick_rate_hz: u32,
    /// Gravitational acceleration, m/s², >= 0. Mars: 3.693 (the paper's figure); 0 is free flight.
    pub gravity_mps2: f64,
    /// Default run length, s (`coresim run --duration` overrides it).
    pub duration_s: f64,
    /// A wheel counts as slipped once its accumulated sliding (beyond elastic stick) exceeds this, m.
    pub slip_threshold_m: f64,
    pub terrain: TerrainSpec,
    /// The rover: the rocker-bogie family's parameters (Rocky 8 by default; every field of
    /// [`RoverSpec`]), a tree description inline or `File("..")`, or `Urdf(..)` (see
    /// `scenario::Rover`).
    pub rover: super::Rover,
    pub arm: ArmSpec,
    pub friction: FrictionSpec,
    pub contact: ContactSpec,
    /// Wheel–soil traction (paper section 5). When set, each wheel's traction limit is the soil's `H` at
    /// its current normal load, replacing `friction.static_mu` and `friction.dynamic_mu`; the grip and
    /// viscous terms still apply. RON: `soil: Some(Preset("VK2"))`.
    pub soil: Option<crate::soil::SoilSpec>,
    /// How the wheel–soil contact angle is found (default: fixed 30°, see `soil::DEFAULT_THETA_RAD`).
    pub soil_contact_angle: crate::soil::ContactAngle,
    /// The coring tool pressed against the rock at the tool tip (paper section 3), e.g.
    /// `tool: Some(RotaryFriction((preload_n: 155.0)))`; `None`: no tool load.
    pub tool: Option<crate::corer::ToolSpec>,
    /// When the tool starts pressing, s.
    pub tool_start_s: f64,
    /// An optional scripted force, read as the first load of `pushes` (see `scenario::push`): zero
    /// until `start_s` (s), a linear ramp over `ramp_s` (s; 0: a step) to `force_n` (N, world frame;
    /// magnitude at most 1e5 N, `input::program::MAX_FORCE_N`), then held. RON: `push: Some((point:
    /// ToolTip, force_n: (-40, 0, 0), start_s: 0.5, ramp_s: 1.0))`. The command line's `--push`
    /// replaces it and `pushes`.
    #[serde(deserialize_with = "super::push::read")]
    pub push: Option<crate::input::program::LoadSpec>,
    /// The rock face the tool presses on (`None`: the tool's load is an ideal force at the tip).
    pub rock: Option<super::RockSpec>,
    /// Rocker, bogie and arm joint stops and arm rate limits.
    pub limits: super::LimitsSpec,
    /// A force program: any number of loads at once, each a timeline of segments (hold, step, ramp,
    /// ramp-and-hold, sine, impulse, chirp) at a point (tool tip, chassis, a wheel's centre or contact
    /// patch, any body plus an offset), in the world or the body's frame. Same form as a `coresim
    /// inject --script` file's `loads` (see `input::program`); e.g. `pushes: [Load(point: Chassis,
    /// force: [Step(start_s: 1.0, value: (-20.0, 0.0, 0.0))])]`.
    pub pushes: Vec<crate::input::program::LoadSpec>,
    /// A whole sampling operation as timed phases, in the paper's order (see
    /// [`super::operation`]): `operation: [Approach((..)), PercussionStart((..)), ..]`. Empty: none
    /// (the run presses on at `tool_start_s` and cores, as without it). With one, the tool's loads come
    /// from the phases, not from `tool_start_s`.
    pub operation: Vec<super::PhaseSpec>,
    /// How the rover holds the hole against slip (`scenario::Strategy`: brakes, arm accommodation,
    /// wheel push-back, both); `None`: braked wheels and the arm's own `accommodation`, as before.
    /// `coresim run --stabilization` overrides it.
    pub stabilization: Option<super::StabilizationSpec>,
    /// The wheels' drive joints (motor torque limit, gear ratio, position resolution), used by a
    /// stabilization that drives the wheels.
    pub wheel_drive: super::WheelDriveSpec,
    /// Folder of the file the scenario was read from: files it names (DEMs) are read relative to it.
    /// Not in the file; `scenario::load` sets it.
    #[serde(skip)]
    pub base_dir: Option<std::path::PathBuf>,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            name: "Rocky 8, flat ground, arm extended forward".into(),
            tick_rate_hz: 1000,
            gravity_mps2: 3.693,
            duration_s: 3.0,
            slip_threshold_m: 5.0e-3,
            terrain: TerrainSpec::default(),
            rover: super::Rover::default(),
            arm: ArmSpec::default(),
            friction: FrictionSpec::default(),
            contact: ContactSpec::default(),
            soil: None,
            tool: None,
            tool_start_s: 0.5,
            soil_contact_angle: crate::soil::ContactAngle::default(),
            push: None,
            rock: None,
            limits: super::LimitsSpec::default(),
            pushes: Vec::new(),
            operation: Vec::new(),
            stabilization: None,
            wheel_drive: super::WheelDriveSpec::default(),
            base_dir: None,
        }
    }
}

impl Scenario {
    /// The files the scenario reads besides itself, with what they are for messages: its rover's
    /// description or URDF and its heightfield's DEM, relative to its folder.
    pub fn input_files(&self) -> Vec<(&'static str, std::path::PathBuf)> {
        let at = |p: &std::path::Path| match &self.base_dir {
            Some(dir) if p.is_relative() => dir.join(p),
            _ => p.to_path_buf(),
        };
        let mut files = Vec::new();
        match &self.rover {
            super::Rover::File(p) => files.push(("the rover description", at(p))),
            super::Rover::Urdf(u) => files.push(("the rover's URDF", at(&u.path))),
            super::Rover::Tree { file: Some(f), .. } => {
                files.push(("the rover description", std::path::PathBuf::from(f)))
            }
            _ => {}
        }
        if let super::SurfaceSpec::HeightField(h) = &self.terrain.surface {
            match &h.source {
                super::DemSource::Png { path, .. } | super::DemSource::Csv { path, .. } => {
                    files.push(("the DEM", at(std::path::Path::new(path))))
                }
                super::DemSource::Generated(_) => {}
            }
        }
        files
    }
}

/// The parametric rocker-bogie family. Rover frame: x forward, y left, z up, origin on the ground under
/// the chassis centre. Six wheels (Rocky 8): a rocker each side with the front wheel and a bogie with
/// the middle and rear ones; four wheels: a rocker each side with the front and rear wheels (the same
/// footprint, no bogies). Either way the two rockers are coupled by the differential.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RoverSpec {
    /// Number of wheels: 6 (rocker-bogie) or 4 (rockers only).
    pub wheels: u32,
    /// Total mass with arm, tool and mast, kg. The chassis takes what the other bodies leave.
    pub total_mass_kg: f64,
    /// Yaw of the rover about the terrain normal, degrees from world +x.
    pub heading_deg: f64,
    /// Wheel radius, m.
    pub wheel_radius_m: f64,
    /// Wheel width, m.
    pub wheel_width_m: f64,
    /// Mass of one wheel with its drive and steering motors, kg.
    pub wheel_mass_kg: f64,
    /// Distance from the rover's middle (the middle wheels, on six) to the front and to the rear
    /// wheels, m; in (0, 5] (`model::plausibility::MAX_ROVER_LENGTH_M`, as every family length).
    pub wheel_spacing_m: f64,
    /// Lateral distance from the rover centre line to each wheel's mid-plane, m; in (0, 5].
    pub track_half_m: f64,
    /// Mass of one rocker, kg.
    pub rocker_mass_kg: f64,
    /// Mass of one bogie, kg (six wheels only).
    pub bogie_mass_kg: f64,
    /// Height of the rocker pivots (on the chassis sides) above ground, m; in (0, 5].
    pub rocker_pivot_height_m: f64,
    /// Height of the bogie pivots above ground, m (six wheels only); in (0, 5].
    pub bogie_pivot_height_m: f64,
    /// Chassis box size (length, width, height), m; each in (0, 5].
    pub chassis_size_m: [f64; 3],
    /// Height of the chassis centre above ground, m; in (0, 5].
    pub chassis_height_m: f64,
    /// The sample container on the deck (a sampling operation's `Transfer`, `CapRemoval`, `Insert`).
    pub sample_container: super::ContainerSpec,
}

impl Default for RoverSpec {
    fn default() -> Self {
        Self {
            wheels: 6,
            total_mass_kg: 62.0,
            heading_deg: 0.0,
            wheel_radius_m: 0.100,
            wheel_width_m: 0.123,
            wheel_mass_kg: 1.5,
            wheel_spacing_m: 0.38,
            track_half_m: 0.33,
            rocker_mass_kg: 1.5,
            bogie_mass_kg: 1.0,
            rocker_pivot_height_m: 0.25,
            bogie_pivot_height_m: 0.18,
            chassis_size_m: [0.60, 0.40, 0.15],
            chassis_height_m: 0.32,
            sample_container: super::ContainerSpec::default(),
        }
    }
}

/// One arm link: a slender body along its joint's outgoing axis.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkSpec {
    /// Length from this joint to the next, m; in (0, 5].
    pub length_m: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Radius used for inertia and drawing, m; in (0, 5].
    pub radius_m: f64,
}

/// The arm: a chain of 3 to 7 joints, the first a yaw (its link vertical), the last a roll about the
/// tool axis, the others pitches (Rocky 8: yaw, pitch, pitch, pitch, roll), with the coring tool on the
/// roll link. Zero joint angles point the arm straight forward and horizontal; positive pitch tips it
/// down. Every per-joint list has one value per link.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ArmSpec {
    /// Base of the yaw joint in the rover frame, m (front left of the chassis top).
    pub mount_m: [f64; 3],
    /// Links after each joint (Rocky 8: turret (vertical), upper arm, forearm, wrist, roll flange).
    #[serde(deserialize_with = "super::list::list")]
    pub links: Vec<LinkSpec>,
    /// The coring tool body, rigidly on the roll flange, along the tool axis.
    pub tool: LinkSpec,
    /// Joint set-points, degrees.
    #[serde(deserialize_with = "super::list::list")]
    pub joint_targets_deg: Vec<f64>,
    /// Proportional gains, N·m/rad, each in [0, 1e6] (`model::plausibility::MAX_KP_NM_PER_RAD`). Defaults keep a 155 N preload at full reach within ≈ 1 cm.
    #[serde(deserialize_with = "super::list::list")]
    pub kp_nm_per_rad: Vec<f64>,
    /// Derivative gains, N·m·s/rad, each in [0, 1e5] (`MAX_KD_NMS_PER_RAD`). Defaults damp each joint at a ratio of ≈ 0.6 for the arm's inertia.
    #[serde(deserialize_with = "super::list::list")]
    pub kd_nms_per_rad: Vec<f64>,
    /// Actuator torque limits, N·m (symmetric). Defaults hold a 155 N preload at full reach.
    #[serde(deserialize_with = "super::list::list")]
    pub torque_limit_nm: Vec<f64>,
    /// Add the gravity torque of the arm to each joint command.
    pub gravity_compensation: bool,
    /// The controller: `JointPd` (default) or `Osc((...))`.
    pub controller: super::ControllerSpec,
    /// Place the tool by inverse kinematics instead of `joint_targets_deg`.
    pub tool_target: Option<super::ToolTargetSpec>,
}

impl Default for ArmSpec {
    fn default() -> Self {
        let link = |length_m, mass_kg, radius_m| LinkSpec {
            length_m,
            mass_kg,
            radius_m,
        };
        Self {
            mount_m: [0.26, 0.14, 0.395],
            links: vec![
                link(0.08, 0.8, 0.045),
                link(0.30, 1.2, 0.030),
                link(0.30, 1.0, 0.028),
                link(0.08, 0.5, 0.030),
                link(0.06, 0.4, 0.035),
            ],
            tool: link(0.25, 1.5, 0.040),
            joint_targets_deg: vec![0.0; 5],
            kp_nm_per_rad: vec![8000.0, 8000.0, 5000.0, 2000.0, 300.0],
            kd_nms_per_rad: vec![160.0, 160.0, 80.0, 20.0, 1.0],
            torque_limit_nm: vec![80.0, 160.0, 110.0, 60.0, 30.0],
            gravity_compensation: true,
            controller: super::ControllerSpec::JointPd,
            tool_target: None,
        }
    }
}

/// Wheel–ground friction: the four terms the paper's SAI names (static, dynamic, viscous, grip).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FrictionSpec {
    /// Static (break-away) coefficient: sticking holds while |F_t| ≤ μ_s·N. Dimensionless, in
    /// [0, 10] (`model::plausibility::MAX_MU`).
    pub static_mu: f64,
    /// Dynamic (sliding) coefficient: a sliding contact carries μ_d·N. Dimensionless, ≤ static_mu.
    pub dynamic_mu: f64,
    /// Viscous term added while sliding, N·s/m per wheel.
    pub viscous_ns_per_m: f64,
    /// Grip: tangential stiffness of a sticking contact, N/m per wheel.
    pub grip_n_per_m: f64,
    /// Damping of a sticking contact, N·s/m per wheel.
    pub grip_damping_ns_per_m: f64,
}

impl Default for FrictionSpec {
    fn default() -> Self {
        Self {
            static_mu: 0.5,
            dynamic_mu: 0.5,
            viscous_ns_per_m: 0.0,
            grip_n_per_m: 2.0e5,
            grip_damping_ns_per_m: 2.0e3,
        }
    }
}

/// Normal contact between a wheel and the terrain (compliant, so loads are resolved on a rocker-bogie).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSpec {
    /// Normal stiffness per wheel, N/m.
    pub stiffness_n_per_m: f64,
    /// Normal damping per wheel, N·s/m.
    pub damping_ns_per_m: f64,
}

impl Default for ContactSpec {
    fn default() -> Self {
        Self {
            stiffness_n_per_m: 5.0e4,
            damping_ns_per_m: 1.2e3,
        }
    }
}
