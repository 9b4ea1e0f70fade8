//! One run of a scenario for its duration, watched by the coring monitor: the outcome counts a coring
//! run whose rock gets less than [`MIN_PRELOAD_SHARE`] of the preload as not holding
//! ([`Outcome::ShortOfPreload`]), so "the rover holds" means it cores at the preload, not only that no
//! wheel slid.

use super::outcome::{ExperimentError, MIN_PRELOAD_SHARE, Outcome};
use crate::runtime::{CoreQuality, CoringSummary, Prepared, TickError, simulate};
use crate::sim::State;

/// What the run did.
pub struct CoringRun {
    pub outcome: Outcome,
    pub state: State,
    /// The coring verdict and figures (`None` for a scenario without a tool).
    pub coring: Option<(CoringSummary, CoreQuality)>,
}

/// Runs `prepared` for its script's duration; `observe` sees every tick.
pub fn run_coring(
    prepared: &Prepared,
    mut observe: impl FnMut(&State),
) -> Result<CoringRun, ExperimentError> {
    let model = &prepared.model;
    let mut state = prepared.start.clone();
    let mut sources = prepared.script.sources()?;
    let mut monitor = prepared.script.coring_monitor(model);
    let ticks = prepared.script.ticks(model);
    let ran = simulate(model, &mut state, &mut sources, ticks, |st| {
        if let Some(m) = monitor.as_mut() {
            m.observe(model, st);
        }
        observe(st);
    });
    let divergence = match ran {
        Ok(()) => None,
        Err(TickError::Diverged(d)) => Some(d),
        Err(e) => return Err(e.into()),
    };
    let coring = monitor.map(|m| m.report(model, state.snapshot.time_s));
    let outcome = match (Outcome::of(&state, divergence.as_ref()), &coring) {
        (Outcome::Holds, Some((c, _))) => match c.preload_n {
            Some(p) if c.started && p > 0.0 && c.axial_force_n < Some(MIN_PRELOAD_SHARE * p) => {
                Outcome::ShortOfPreload {
                    axial_n: c.axial_force_n.unwrap_or(0.0),
                    preload_n: p,
                }
            }
            _ => Outcome::Holds,
        },
        (o, _) => o,
    };
    Ok(CoringRun {
        outcome,
        state,
        coring,
    })
}
