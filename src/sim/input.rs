//! External loads written into the state before each tick: the seam scripted pushes, haptic stand-ins
//! and the coring tool all act through.

use super::snapshot::MAX_APPLIED;
use crate::math::DVec3;
use crate::model::ForcePoint;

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

/// Why a load was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LoadError {
    #[error(transparent)]
    TooMany(#[from] TooManyLoads),
    #[error(transparent)]
    NonFinite(#[from] NonFiniteLoad),
    /// The coring tool's own model produced a non-finite load (names the scenario's `tool` fields).
    #[error(
        "field `tool` ({tool}): the tool model's load became non-finite at t = {time_s} s (axial \
         {axial_n} N, torque {torque_nm} N·m): its sub-stepped springs went unstable; lower \
         `max_substep_s` or the stiffness and damping under `tool` (`mount`, `drill`)"
    )]
    Tool {
        tool: &'static str,
        /// s.
        time_s: f64,
        /// N.
        axial_n: f64,
        /// N·m.
        torque_nm: f64,
    },
}

impl Inputs {
    pub fn clear(&mut self) {
        self.count = 0;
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
