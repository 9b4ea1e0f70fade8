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
