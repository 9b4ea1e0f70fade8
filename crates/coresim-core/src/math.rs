//! The vector types everything imports. Physics runs in `f64` (glam's `D*` types) for accuracy and
//! determinism; the renderer converts to `f32` at its edge.

pub use glam::{DMat3, DQuat, DVec2, DVec3};

/// A rigid transform: position (m, world frame) and orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Origin of the frame, m, world.
    pub position: DVec3,
    /// Orientation of the frame relative to world.
    pub rotation: DQuat,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    pub const IDENTITY: Self = Self {
        position: DVec3::ZERO,
        rotation: DQuat::IDENTITY,
    };

    pub fn new(position: DVec3, rotation: DQuat) -> Self {
        Self { position, rotation }
    }

    /// Maps a point given in this frame to world.
    pub fn transform_point(&self, p: DVec3) -> DVec3 {
        self.position + self.rotation * p
    }

    /// Composition `self ∘ other` (other expressed in self's frame).
    pub fn mul(&self, other: &Pose) -> Pose {
        Pose {
            position: self.transform_point(other.position),
            rotation: self.rotation * other.rotation,
        }
    }
}

/// A force and a torque, N and N·m, world frame unless stated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    /// Force, N.
    pub force: DVec3,
    /// Torque, N·m.
    pub torque: DVec3,
}

/// The one "ramp, then hold": how far along a linear ramp from 0 to 1 the time `t_s` is, for a ramp
/// that starts at `start_s` and lasts `ramp_s` (all s). Zero before the start, `(t − start)/ramp` on
/// the ramp, one from its end on (and from the start on for `ramp_s ≤ 0`, a step). Every scripted
/// ramp (a program's `Ramp` and `RampHold`, the scenario's `push`, `--push --ramp`, the tool's
/// press-on, the arm's preload) is its final value times this.
pub fn ramp(t_s: f64, start_s: f64, ramp_s: f64) -> f64 {
    let x = t_s - start_s;
    if x < 0.0 {
        0.0
    } else if ramp_s <= 0.0 || x >= ramp_s {
        1.0
    } else {
        x / ramp_s
    }
}
