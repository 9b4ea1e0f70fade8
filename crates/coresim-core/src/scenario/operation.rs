//! What a scenario says about a whole sampling operation (`operation: [..]`): the paper's sequence
//! (section 2: "Coring holes are started by percussion-only mode … then rotary percussion is used to
//! acquire the core. The core is broken by rotating off-axis concentric tubes … the sleeve is extracted
//! from the bit. A tube cap is removed from the sample container using another tool on the arm turret
//! and then the sleeve is inserted in the tube and seated in the shield groove") as timed phases, in
//! that order, each at most once. Every phase has its window `start_s`..`end_s`; the rest has defaults.
//!
//! The paper gives no figure for any load or rate here: every default is an assumption, stated with its
//! reasoning at the field. Depth advances at a **rate of penetration given per phase** (`rate_mps`),
//! time-compressed (real rotary-percussive coring of basalt runs at millimetres per minute) so the
//! whole operation is a short run; the loads are quasi-static, so the compression changes the phases'
//! lengths, not their loads.

use serde::Deserialize;

/// One phase. RON: `Approach((start_s: 0.0, end_s: 3.0, site_m: (0.58, 0.14, 0.083)))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum PhaseSpec {
    /// The tool from its stowed pose (the arm's set-points) to a standoff before the core site, on a
    /// minimum-jerk operational-space trajectory.
    Approach(ApproachSpec),
    /// The percussive model without rotation pressed on at the tool's preload, to a start depth.
    PercussionStart(PercussionStartSpec),
    /// Rotary-percussive coring (the scenario's `RotaryPercussive` tool) to the core depth.
    Core(CoreSpec),
    /// The core broken off by rotating the off-axis concentric tubes: a torque and a bending load.
    BreakOff(BreakOffSpec),
    /// The bit pulled out of the hole against the core's pull-out friction.
    Retract(RetractSpec),
    /// The tool from the hole to a standoff above the sample container on the deck.
    Transfer(TransferSpec),
    /// The container's cap twisted and pulled off by the turret's second tool.
    CapRemoval(CapRemovalSpec),
    /// The sleeve pushed into the tube and seated in the shield groove.
    Insert(InsertSpec),
    /// The arm back to its stowed pose.
    Stow(StowSpec),
}

/// `Approach((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ApproachSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// The core site: the hole's mouth on the rock, rover frame (x forward, y left, z up, origin on the
    /// ground under the chassis centre), m.
    pub site_m: [f64; 3],
    /// The tool axis into the rock, rover frame (normalised on compile). Default straight down.
    #[serde(default = "down")]
    pub direction: [f64; 3],
    /// Distance of the tip before the site at the end of the approach, m. Default 0.01.
    #[serde(default = "standoff")]
    pub standoff_m: f64,
}

/// `PercussionStart((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PercussionStartSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Depth of the started hole, m. Default 0.005 (an assumption: a few millimetres locate the bit).
    #[serde(default = "start_depth")]
    pub depth_m: f64,
    /// Rate of penetration, m/s, time-compressed. Default 0.005 (an assumption).
    #[serde(default = "start_rate")]
    pub rate_mps: f64,
}

/// `Core((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CoreSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Core depth (the hole's depth at the end), m. Default 0.03 (an assumption).
    #[serde(default = "core_depth")]
    pub depth_m: f64,
    /// Rate of penetration, m/s, time-compressed. Default 0.01 (an assumption).
    #[serde(default = "core_rate")]
    pub rate_mps: f64,
    /// Length of the bit (the deepest hole it cuts), m. Default 0.05 (an assumption, the order of a
    /// small corer's bit).
    #[serde(default = "bit_length")]
    pub bit_length_m: f64,
}

/// `BreakOff((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BreakOffSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Torque the core resists the tubes' rotation with, about the tool axis, N·m. Default 2.0: a 10 mm
    /// core of rock with 10 MPa shear strength breaks in torsion at τ·π·d³/16 ≈ 2.0 N·m (an assumption:
    /// weak basalt or sandstone).
    #[serde(default = "break_torque")]
    pub torque_nm: f64,
    /// Bending load across the axis the off-axis tubes press the core with, N. Default 20: the same core
    /// breaks in bending at 10 MPa tensile strength at σ·π·d³/32 ≈ 1 N·m, over the bit's default 50 mm
    /// (an assumption).
    #[serde(default = "break_bending")]
    pub bending_n: f64,
}

/// `Retract((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RetractSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Pull-out friction of the bit and core in the hole, N, acting while the bit is in it. Default 10
    /// (an assumption).
    #[serde(default = "pull_out")]
    pub friction_n: f64,
    /// How far past the hole's depth the tip withdraws, m. Default 0.02.
    #[serde(default = "clearance")]
    pub clearance_m: f64,
}

/// `Transfer((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TransferSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Distance of the tip above the container's mouth at the end, m. Default 0.02.
    #[serde(default = "container_standoff")]
    pub standoff_m: f64,
    /// Height the tip rises first, and above the container before it descends, m. Default 0.02.
    #[serde(default = "lift")]
    pub lift_m: f64,
}

/// `CapRemoval((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CapRemovalSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Twist that breaks the cap loose, about the container axis, N·m. Default 0.5 (an assumption).
    #[serde(default = "cap_torque")]
    pub torque_nm: f64,
    /// Pull that frees the cap, along the container axis, N. Default 10 (an assumption).
    #[serde(default = "cap_pull")]
    pub pull_n: f64,
}

/// `Insert((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InsertSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    /// Force that seats the sleeve in the shield groove, N, along the container axis. Default 20 (an
    /// assumption).
    #[serde(default = "seating")]
    pub seating_n: f64,
}

/// `Stow((..))`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StowSpec {
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
}

/// The sample container on the deck: where the sleeve goes. Part of the rover (`rover.sample_container`
/// in the family, `sample_container` in a description); Rocky 8's by default.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ContainerSpec {
    /// The tube's mouth, rover frame, m. Default (0.26, −0.14, 0.455): 6 cm above Rocky 8's deck, on
    /// its right half level with the arm's turret, where the full arm reaches it pointing down by
    /// turning its yaw −90° and the three-DOF variant (yaw held) does not (`coresim reach`); an
    /// assumption (the paper's Fig. 2 shows the container, not its place).
    pub mouth_m: [f64; 3],
    /// The tube's axis into it, rover frame (normalised on compile). Default straight down.
    pub axis: [f64; 3],
}

impl Default for ContainerSpec {
    fn default() -> Self {
        Self {
            mouth_m: [0.26, -0.14, 0.455],
            axis: down(),
        }
    }
}

fn down() -> [f64; 3] {
    [0.0, 0.0, -1.0]
}
fn standoff() -> f64 {
    0.01
}
fn start_depth() -> f64 {
    0.005
}
fn start_rate() -> f64 {
    0.005
}
fn core_depth() -> f64 {
    0.03
}
fn core_rate() -> f64 {
    0.01
}
fn bit_length() -> f64 {
    0.05
}
fn break_torque() -> f64 {
    2.0
}
fn break_bending() -> f64 {
    20.0
}
fn pull_out() -> f64 {
    10.0
}
fn clearance() -> f64 {
    0.02
}
fn container_standoff() -> f64 {
    0.02
}
fn lift() -> f64 {
    0.02
}
fn cap_torque() -> f64 {
    0.5
}
fn cap_pull() -> f64 {
    10.0
}
fn seating() -> f64 {
    20.0
}

impl PhaseSpec {
    /// The phases' order, by name (as in files and in the summary).
    pub const ORDER: [&'static str; 9] = [
        "approach",
        "percussion_start",
        "core",
        "break_off",
        "retract",
        "transfer",
        "cap_removal",
        "insert",
        "stow",
    ];

    /// Its name in the summary and the record: `approach`, `percussion_start`, …
    pub fn name(&self) -> &'static str {
        Self::ORDER[self.rank()]
    }

    /// Its place in [`PhaseSpec::ORDER`].
    pub fn rank(&self) -> usize {
        match self {
            Self::Approach(_) => 0,
            Self::PercussionStart(_) => 1,
            Self::Core(_) => 2,
            Self::BreakOff(_) => 3,
            Self::Retract(_) => 4,
            Self::Transfer(_) => 5,
            Self::CapRemoval(_) => 6,
            Self::Insert(_) => 7,
            Self::Stow(_) => 8,
        }
    }

    /// Its window, s.
    pub fn window(&self) -> (f64, f64) {
        match self {
            Self::Approach(p) => (p.start_s, p.end_s),
            Self::PercussionStart(p) => (p.start_s, p.end_s),
            Self::Core(p) => (p.start_s, p.end_s),
            Self::BreakOff(p) => (p.start_s, p.end_s),
            Self::Retract(p) => (p.start_s, p.end_s),
            Self::Transfer(p) => (p.start_s, p.end_s),
            Self::CapRemoval(p) => (p.start_s, p.end_s),
            Self::Insert(p) => (p.start_s, p.end_s),
            Self::Stow(p) => (p.start_s, p.end_s),
        }
    }
}
