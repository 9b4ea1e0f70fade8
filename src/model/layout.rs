//! The rover's layout: how many wheels, bodies and joints it has, their names and their indices. Every
//! part of coresim that needs a size or an index takes it from here, so a rover description with another
//! wheel count or arm replaces this one module. The sizes stay compile-time constants so the tick's
//! arrays are fixed-size and the step allocates nothing.

/// Number of wheels (rocker-bogie: front, middle, rear on each side).
pub const WHEEL_COUNT: usize = 6;

/// Wheel order everywhere in coresim: left front, left middle, left rear, right front, right middle,
/// right rear.
pub const WHEEL_NAMES: [&str; WHEEL_COUNT] = ["lf", "lm", "lr", "rf", "rm", "rr"];

/// Number of actuated arm joints (yaw, pitch, pitch, pitch, roll).
pub const ARM_JOINTS: usize = 5;

/// Number of rigid bodies as the outside world sees them: chassis, 2 rockers, 2 bogies, 6 wheels,
/// 5 arm links, tool.
pub const BODY_COUNT: usize = 17;

/// Number of bodies the dynamics sees (wheels and the tool are merged into the body carrying them).
pub const DYN_BODY_COUNT: usize = 10;

/// Number of joint coordinates: the rocker differential, two bogies, the arm joints.
pub const DOF_COUNT: usize = 3 + ARM_JOINTS;

/// Names of the joint coordinates, in `State::q` order.
pub const JOINT_NAMES: [&str; DOF_COUNT] = [
    "differential",
    "bogie_l",
    "bogie_r",
    "joint1",
    "joint2",
    "joint3",
    "joint4",
    "joint5",
];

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

/// Dynamic body indices (into `Tree::bodies` and `Kinematics`).
pub mod dyn_body {
    pub const CHASSIS: usize = 0;
    pub const ROCKER_L: usize = 1;
    pub const ROCKER_R: usize = 2;
    pub const BOGIE_L: usize = 3;
    pub const BOGIE_R: usize = 4;
    /// First arm link; five follow.
    pub const ARM_0: usize = 5;
    /// The roll link, which carries the tool.
    pub const ROLL: usize = 9;
}

/// Joint coordinate indices (into `State::q`; generalised velocity index is `6 +` this).
pub mod dof {
    /// Rocker differential: left rocker turns by +q, right by −q.
    pub const DIFFERENTIAL: usize = 0;
    pub const BOGIE_L: usize = 1;
    pub const BOGIE_R: usize = 2;
    /// First arm joint; five follow (yaw, shoulder pitch, elbow pitch, wrist pitch, roll).
    pub const ARM_0: usize = 3;
}

/// Index of a wheel by name (`lf`, `lm`, `lr`, `rf`, `rm`, `rr`).
pub fn wheel_index(name: &str) -> Option<usize> {
    WHEEL_NAMES.iter().position(|w| *w == name)
}
