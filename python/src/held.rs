//! Loads set from Python (`Sim.apply`): one per point, applied every tick until changed.

use coresim_core::math::DVec3;
use coresim_core::model::Model;
use coresim_core::runtime::ForceSource;
use coresim_core::sim::snapshot::Snapshot;
use coresim_core::sim::{ExternalLoad, Inputs, LoadError};

/// The held loads, as a force source sampled after the scenario's own.
#[derive(Clone, Debug, Default)]
pub struct Held(Vec<ExternalLoad>);

impl Held {
    /// Sets the load at `load.point`, replacing the one there; a zero force and torque removes it.
    pub fn set(&mut self, load: ExternalLoad) {
        self.0.retain(|l| l.point != load.point);
        if load.force != DVec3::ZERO || load.torque != DVec3::ZERO {
            self.0.push(load);
        }
    }
}

impl ForceSource for Held {
    fn apply(
        &mut self,
        _model: &Model,
        _time_s: f64,
        _last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        self.0.iter().try_for_each(|l| inputs.push(*l))
    }
}
