//! A study plan as its RON file says it: the base scenario, the factors, the design and the responses.
//!
//! ```ron
//! Study(
//!     name: "Arm mount location",
//!     scenario: "../scenarios/rocky8_flat.ron",   // relative to the plan's folder
//!     set: ["duration_s=3.0"],                    // applied to the base first (optional)
//!     factors: [
//!         (path: "arm.mount_m[0]", levels: Range(from: -0.26, to: 0.26, count: 5)),
//!         (path: "arm.mount_m[1]", levels: Numbers([-0.14, 0.0, 0.14])),
//!         (path: "tool", levels: Values(["Some(Honeybee)", "None"])),
//!         (name: "pose", levels: Cases([
//!             (label: "low", set: ["arm.joint_targets_deg=[0, 10, 20, -30, 0]"]),
//!         ])),
//!     ],
//!     design: Grid,          // or Points([["0.1", "0.0", ...], ...]), LatinHypercube(points: 40, seed: 1)
//!     responses: [SlipForce(direction: (-1.0, 0.0, 0.0)), MinMass(), Verdict, TipMargin],
//! )
//! ```

use std::path::PathBuf;

use serde::Deserialize;

/// A whole plan file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename = "Study")]
pub struct PlanSpec {
    /// Title, shown in the output and the plots.
    pub name: String,
    /// The base scenario file, relative to the plan's folder.
    pub scenario: PathBuf,
    /// `--set PATH=VALUE` edits applied to the base scenario before any factor.
    #[serde(default)]
    pub set: Vec<String>,
    pub factors: Vec<FactorSpec>,
    #[serde(default)]
    pub design: DesignSpec,
    pub responses: Vec<ResponseSpec>,
}

/// One factor: a field of the scenario and the values it takes, or named cases that each set fields.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactorSpec {
    /// The field the factor sets, as `--set` names it (`arm.mount_m[0]`); not given for `Cases`.
    #[serde(default)]
    pub path: Option<String>,
    /// The factor's column name (default: its path).
    #[serde(default)]
    pub name: Option<String>,
    pub levels: Levels,
}

/// The values a factor takes.
#[derive(Debug, Deserialize)]
pub enum Levels {
    /// These numbers (in the field's unit).
    Numbers(Vec<f64>),
    /// `count` numbers evenly from `from` to `to` inclusive (in the field's unit).
    Range { from: f64, to: f64, count: u32 },
    /// These RON values, as text: `"Some(Honeybee)"`, `"File(\"../rovers/rocky8.ron\")"`.
    Values(Vec<String>),
    /// Named cases, each a list of `--set` edits (for a factor that changes several fields at once),
    /// and optionally a base scenario of its own (horizontal and vertical coring are two scenarios).
    Cases(Vec<CaseSpec>),
}

/// One named case of a `Cases` factor.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSpec {
    pub label: String,
    /// A base scenario of its own for this case, relative to the plan's folder (default: the plan's).
    #[serde(default)]
    pub scenario: Option<PathBuf>,
    #[serde(default)]
    pub set: Vec<String>,
}

/// Which combinations of levels are run.
#[derive(Debug, Default, Deserialize)]
pub enum DesignSpec {
    /// Every combination (the first factor varies slowest).
    #[default]
    Grid,
    /// These points: one value (or case label) per factor, as text.
    Points(Vec<Vec<String>>),
    /// A Latin hypercube of `points` points, from the seed `seed`: each factor's range (or list of
    /// levels) is cut into `points` strata and each stratum is used once.
    LatinHypercube { points: u32, seed: u64 },
}

/// What is measured at each point.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum ResponseSpec {
    /// The largest force along `direction` at the tool tip the rover holds (the sweep's bisection over
    /// ramped-and-held pushes), with the quasi-static limit over the same loads.
    SlipForce {
        /// Direction of the push, world (horizontal; normalised).
        #[serde(default = "backward")]
        direction: [f64; 3],
        /// Bisection steps.
        #[serde(default = "ten")]
        iterations: u32,
        /// Push with the scenario's tool pressing on its rock (default), or with both removed (the
        /// rover's own limit in the coring pose, as `coresim sweep` measures it).
        #[serde(default = "yes")]
        with_tool: bool,
    },
    /// The lightest total mass that cores with the scenario's tool for its duration, kg.
    MinMass {
        /// Heaviest rover considered, kg.
        #[serde(default = "max_kg")]
        max_kg: f64,
        /// Bracket width at which the bisection stops, kg.
        #[serde(default = "half")]
        resolution_kg: f64,
    },
    /// The largest tool preload with which the rover cores for the scenario's duration without
    /// slipping or tipping, N.
    MaxPreload {
        /// Largest preload considered, N.
        #[serde(default = "max_n")]
        max_n: f64,
        /// Bracket width at which the bisection stops, N.
        #[serde(default = "one")]
        resolution_n: f64,
    },
    /// The run's verdict (held, slip, tip, limit, lost_contact, short_of_preload, thrown), why, and the mean axial push
    /// of the tool on the rock while coring, N.
    Verdict,
    /// The least wheel normal load over the run, N: how far the rover is from lifting a wheel.
    TipMargin,
    /// The largest share of its traction limit any wheel uses over the run (1: at break-away).
    PeakTraction,
    /// The tip's peak and RMS drift from the hole and the axis's peak tilt while coring.
    CoreQuality,
    /// How far the chassis is from its start along the ground at the run's end and at most over the
    /// run, m, and whether the end is within the kerf clearance (`runtime::HOLE_CLEARANCE_M`): with
    /// the tool held to the chassis, the offset the rover leaves between the bit and its hole.
    SlipDistance,
}

fn backward() -> [f64; 3] {
    [-1.0, 0.0, 0.0]
}
fn yes() -> bool {
    true
}
fn ten() -> u32 {
    10
}
fn max_kg() -> f64 {
    400.0
}
fn half() -> f64 {
    0.5
}
fn max_n() -> f64 {
    400.0
}
fn one() -> f64 {
    1.0
}
