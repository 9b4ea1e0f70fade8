//! One tick with its force sources, and a synchronous loop over ticks for batch work (tests, sweeps).
//! The physics thread uses the same `tick_once`, so threaded and batch runs give identical numbers.

use super::force_source::ForceSource;
use crate::model::Model;
use crate::sim::{Divergence, LoadError, State, step};

/// Why a tick could not be taken.
#[derive(Debug, thiserror::Error)]
pub enum TickError {
    #[error("force input refused at tick {tick}: {source}")]
    Input {
        tick: u64,
        #[source]
        source: LoadError,
    },
    #[error(transparent)]
    Diverged(#[from] Divergence),
}

/// Samples every source into `state.inputs`, then steps.
pub fn tick_once(
    model: &Model,
    state: &mut State,
    sources: &mut [Box<dyn ForceSource>],
) -> Result<(), TickError> {
    let time_s = state.time_s(model);
    state.inputs.clear();
    for s in sources.iter_mut() {
        s.apply(model, time_s, &state.snapshot, &mut state.inputs)
            .map_err(|source| TickError::Input {
                tick: state.tick,
                source,
            })?;
    }
    step(model, state)?;
    Ok(())
}

/// Runs `ticks` ticks, calling `observe` after each.
pub fn simulate(
    model: &Model,
    state: &mut State,
    sources: &mut [Box<dyn ForceSource>],
    ticks: u64,
    mut observe: impl FnMut(&State),
) -> Result<(), TickError> {
    for _ in 0..ticks {
        tick_once(model, state, sources)?;
        observe(state);
    }
    Ok(())
}
