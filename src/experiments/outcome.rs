//! What one run of an experiment did: held, slipped, tipped, or was thrown (diverged).

use crate::runtime::{ForceSource, Prepared, TickError, simulate};
use crate::scenario::ScenarioError;
use crate::sim::{Divergence, State};

/// Why an experiment could not run.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error(transparent)]
    Tool(#[from] crate::corer::ToolParamError),
    #[error(transparent)]
    Tick(#[from] TickError),
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Holds,
    /// A wheel slid past the slip threshold first.
    Slips,
    /// A wheel left the ground first (at the same tick as a slip, tipping is reported).
    Tips,
    /// The run diverged: the rover was thrown. Holds the diagnosis.
    Thrown(String),
}

impl Outcome {
    /// The outcome of a state's events (and a divergence, if the run stopped on one).
    pub fn of(state: &State, divergence: Option<&Divergence>) -> Self {
        let e = &state.events;
        match (e.slip, e.tip, divergence) {
            (_, Some(tip), _) if e.slip.is_none_or(|s| tip.tick <= s.tick) => Outcome::Tips,
            (Some(_), _, _) => Outcome::Slips,
            (None, None, Some(d)) => Outcome::Thrown(d.to_string()),
            _ => Outcome::Holds,
        }
    }

    pub fn holds(&self) -> bool {
        *self == Outcome::Holds
    }

    /// In words, for messages.
    pub fn describe(&self) -> String {
        match self {
            Outcome::Holds => "holds".into(),
            Outcome::Slips => "slips".into(),
            Outcome::Tips => "lifts a wheel (tips)".into(),
            Outcome::Thrown(d) => format!("is thrown ({d})"),
        }
    }
}

/// Runs `prepared` from its start for `ticks` with its script's sources plus `extra`; a divergence ends
/// the run and is part of the outcome, not an error.
pub fn run_for(
    prepared: &Prepared,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
) -> Result<(Outcome, State), ExperimentError> {
    let mut state = prepared.start.clone();
    let mut sources = prepared.script.sources()?;
    sources.extend(extra);
    let divergence = match simulate(&prepared.model, &mut state, &mut sources, ticks, |_| {}) {
        Ok(()) => None,
        Err(TickError::Diverged(d)) => Some(d),
        Err(e) => return Err(e.into()),
    };
    Ok((Outcome::of(&state, divergence.as_ref()), state))
}
