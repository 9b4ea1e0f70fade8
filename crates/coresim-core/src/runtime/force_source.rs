//! Sources of external force, sampled once per tick before the step.

use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{Inputs, LoadError};

/// Something that applies forces to the rover each tick and may read back the last snapshot (the
/// reaction), as a haptic device would. `apply` runs on the physics thread: it must not block or allocate.
pub trait ForceSource: Send {
    /// Writes this tick's loads into `inputs` (already cleared). `last` is the previous tick's snapshot.
    /// A refused load (non-finite, too many) stops the run with that error.
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError>;

    /// The run went back to its start state (a window's reset): forget what was accumulated since, so the
    /// run from here repeats the run from the start. Sources that are functions of time need nothing.
    fn reset(&mut self) {}
}
