//! External loads written into the state before each tick: the seam scripted pushes, haptic stand-ins
//! and the coring tool all act through. A load is a force and torque at a point of a body; a
//! generalised force acts on one coordinate directly (a joint torque, a force on the floating base).

use crate::dynamics::{NV, Vector};
use crate::math::DVec3;
use crate::model::ForcePoint;

/// Most external loads applied in one tick.
pub const MAX_APPLIED: usize = 8;

/// A force and torque applied at a named point for one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalLoad {
    pub point: ForcePoint,
    /// N, world.
    pub force: DVec3,
    /// N·m, world.
    pub torque: DVec3,
}

/// This tick's external loads (fixed capacity: no allocation).
#[derive(Clone, Copy, Debug)]
pub struct Inputs {
    loads: [ExternalLoad; MAX_APPLIED],
    count: usize,
    /// Generalised forces, per coordinate of the generalised velocity (N for the chassis' linear
    /// coordinates, N·m for its angular ones and the joints).
    generalized: Vector,
}

impl Default for Inputs {
    fn default() -> Self {
        let zero = ExternalLoad {
            point: ForcePoint::Chassis,
            force: DVec3::ZERO,
            torque: DVec3::ZERO,
        };
        Self {
            loads: [zero; MAX_APPLIED],
            count: 0,
            generalized: [0.0; NV],
        }
    }
}

/// Returned when more than `MAX_APPLIED` loads are pushed in one tick.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("more than {MAX_APPLIED} external loads in one tick")]
pub struct TooManyLoads;

/// Returned for a load with a non-finite component.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("external load at {point:?} is not finite: force {force:?} N, torque {torque:?} N·m")]
pub struct NonFiniteLoad {
    pub point: ForcePoint,
    pub force: DVec3,
    pub torque: DVec3,
}

/// Returned for a generalised force on a coordinate that does not exist or that is not finite.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error(
    "generalised force {value} on coordinate {index} refused: coordinates are 0..{NV}, values finite"
)]
pub struct BadGeneralized {
    pub index: usize,
    pub value: f64,
}

/// Why a load was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LoadError {
    #[error(transparent)]
    TooMany(#[from] TooManyLoads),
    #[error(transparent)]
    NonFinite(#[from] NonFiniteLoad),
    #[error(transparent)]
    Generalized(#[from] BadGeneralized),
}

impl Inputs {
    pub fn clear(&mut self) {
        self.count = 0;
        self.generalized = [0.0; NV];
    }

    /// Adds `value` to the generalised force on coordinate `index` for this tick.
    pub fn add_generalized(&mut self, index: usize, value: f64) -> Result<(), LoadError> {
        if index >= NV || !value.is_finite() {
            return Err(BadGeneralized { index, value }.into());
        }
        self.generalized[index] += value;
        Ok(())
    }

    /// This tick's generalised forces.
    pub fn generalized(&self) -> &Vector {
        &self.generalized
    }

    /// Adds a load for this tick. Non-finite loads are refused, so a NaN never reaches the dynamics.
    pub fn push(&mut self, load: ExternalLoad) -> Result<(), LoadError> {
        if !(load.force.is_finite() && load.torque.is_finite()) {
            return Err(NonFiniteLoad {
                point: load.point,
                force: load.force,
                torque: load.torque,
            }
            .into());
        }
        if self.count == MAX_APPLIED {
            return Err(TooManyLoads.into());
        }
        self.loads[self.count] = load;
        self.count += 1;
        Ok(())
    }

    pub fn as_slice(&self) -> &[ExternalLoad] {
        &self.loads[..self.count]
    }
}
