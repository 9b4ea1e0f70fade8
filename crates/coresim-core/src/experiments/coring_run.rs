//! One run of a scenario for its duration, watched by the coring monitor: the outcome counts a coring
//! run whose rock gets less than [`MIN_PRELOAD_SHARE`] of the preload as not holding
//! ([`Outcome::ShortOfPreload`]), so "the rover holds" means it cores at the preload, not only that no
//! wheel slid.

use super::outcome::{ExperimentError, MIN_PRELOAD_SHARE, Outcome};
use crate::runtime::{CoreQuality, CoringSummary, Prepared, TickError, tick_once};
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
    observe: impl FnMut(&State),
) -> Result<CoringRun, ExperimentError> {
    coring(prepared, observe, false)
}

/// [`run_coring`]'s outcome alone, the run stopped at the first slip or tip: that event decides the
/// outcome (the preload check applies only to a run that holds), so it is the same, and a failing run
/// costs only its ticks up to the event (a bisection's half of its runs).
pub fn coring_outcome(prepared: &Prepared) -> Result<Outcome, ExperimentError> {
    coring(prepared, |_| {}, true).map(|r| r.outcome)
}

/// [`run_coring`], stopping at the first slip or tip if `stop_at_event`.
fn coring(
    prepared: &Prepared,
    mut observe: impl FnMut(&State),
    stop_at_event: bool,
) -> Result<CoringRun, ExperimentError> {
    let model = &prepared.model;
    let mut state = prepared.start.clone();
    let mut sources = prepared.script.sources()?;
    let mut monitor = prepared.script.coring_monitor(model);
    let mut divergence = None;
    for _ in 0..prepared.script.ticks(model) {
        match tick_once(model, &mut state, &mut sources) {
            Ok(()) => {}
            Err(TickError::Diverged(d)) => {
                divergence = Some(d);
                break;
            }
            Err(e) => return Err(e.into()),
        }
        if let Some(m) = monitor.as_mut() {
            m.observe(model, &state);
        }
        observe(&state);
        if stop_at_event && (state.events.slip.is_some() || state.events.tip.is_some()) {
            break;
        }
    }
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
