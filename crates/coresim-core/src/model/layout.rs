//! The rover's layout as its description compiled it: how many wheels, bodies and joint coordinates it
//! has, their names and which indices play which part. Sizes are the model's, known when a run starts;
//! the state's and the snapshot's per-wheel and per-joint lists have the fixed capacities below, so a
//! tick allocates nothing, and a description that needs more is refused when it is compiled.

pub use crate::control::ArmJoints;

/// Most wheels a rover may have.
pub const MAX_WHEELS: usize = 8;
/// Fewest and most joints an arm chain may have.
pub const MIN_ARM_JOINTS: usize = 3;
pub const MAX_ARM_JOINTS: usize = crate::control::MAX_ARM_JOINTS;
/// Most bodies as the outside world sees them (each wheel, link and the tool its own).
pub const MAX_VISUAL_BODIES: usize = 32;
/// Most joint coordinates (suspension plus arm).
pub use crate::dynamics::MAX_DOFS;

/// Names and roles of the compiled rover's parts.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Wheel names in wheel order (Rocky 8: `lf, lm, lr, rf, rm, rr`): the CSV's column prefixes, the
    /// `ContactPatch(..)` and `WheelCentre(..)` load points, the summary's keys.
    pub wheel_names: Vec<String>,
    /// Joint coordinate names in `State::q` order (Rocky 8: `differential, bogie_l, bogie_r,
    /// joint1..joint5`).
    pub joint_names: Vec<String>,
    /// Which coordinates are the arm's (the last ones, in chain order from the base).
    pub arm: ArmJoints,
    /// Index of the tool in `Model::bodies`.
    pub tool_body: usize,
    /// Index in `Model::bodies` of each wheel's visual body, in wheel order.
    pub wheel_bodies: Vec<usize>,
}

/// The chassis is always the first body, in `Model::bodies` and in the tree.
pub const CHASSIS: usize = 0;

impl Layout {
    /// Number of wheels.
    #[inline]
    pub fn wheels(&self) -> usize {
        self.wheel_names.len()
    }

    /// Number of joint coordinates.
    #[inline]
    pub fn dofs(&self) -> usize {
        self.joint_names.len()
    }

    /// Index of a wheel by name.
    pub fn wheel_index(&self, name: &str) -> Option<usize> {
        self.wheel_names.iter().position(|w| w == name)
    }

    /// The wheel names, comma-separated (for messages).
    pub fn wheel_list(&self) -> String {
        self.wheel_names.join(", ")
    }
}
