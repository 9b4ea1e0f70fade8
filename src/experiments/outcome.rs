//! What one run of an experiment did: held, slipped, crept, tipped, or was thrown (diverged).
//!
//! A run holds only if the rover has neither slipped nor tipped *and* is at rest at its end: a rover
//! that creeps (soft contacts whose wheels alternate between stick and slide, each slide short of the
//! slip threshold) would slip given a longer run, so it does not hold ([`REST_DRIFT_MPS`]).

use glam::DVec2;

use crate::math::{DVec3, Pose};
use crate::runtime::{ForceSource, Prepared, TickError, simulate};
use crate::scenario::ScenarioError;
use crate::sim::{Divergence, State};

/// The part of a run watched for the rover coming to rest: its last second (the whole run if shorter), s.
/// The sweep's push is held for 2.5 s, so the window starts 1.5 s after the ramp ends, when the contacts'
/// stick transients (time constant grip damping / grip, 0.01 s at the default grip, 0.1 s at a tenth of
/// it) have long decayed.
pub const REST_WINDOW_S: f64 = 1.0;

/// The fastest drift at which a rover that has not slipped still holds, m/s (10 µm/s): the largest
/// in-plane displacement of a wheel contact point carried with the chassis over [`REST_WINDOW_S`],
/// divided by it. A braked rover below its limit sits at a fixed elastic deflection (measured residual
/// below 0.01 µm/s over the window, default grip, 0.1 N under the slip force); above the limit of a
/// soft contact (grip a tenth of the default) it creeps at the excess force over the stick dampers,
/// ≈ 0.5 mm/s at 5 % over and ≈ 0.1 mm/s at 1 %: the bound sits between them, so a sweep on soft
/// contacts finds the limit within 1 %.
pub const REST_DRIFT_MPS: f64 = 1e-5;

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
    /// No wheel slid past the slip threshold, but the rover was still moving at the end of the run:
    /// its drift rate over [`REST_WINDOW_S`], m/s, above [`REST_DRIFT_MPS`]. Given time, it slips.
    Creeps(f64),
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
            Outcome::Creeps(mps) => format!(
                "creeps at {:.3} mm/s at the end (faster than the {:.3} mm/s of a rover at rest)",
                1e3 * mps,
                1e3 * REST_DRIFT_MPS
            ),
            Outcome::Tips => "lifts a wheel (tips)".into(),
            Outcome::Thrown(d) => format!("is thrown ({d})"),
        }
    }
}

/// Where the rover stood at the start of the rest window: the chassis pose and the wheel contact points.
struct RestMark {
    chassis: Pose,
    contacts: Vec<DVec3>,
}

impl RestMark {
    fn of(state: &State) -> Self {
        Self {
            chassis: state.base,
            contacts: state.snapshot.wheels.iter().map(|w| w.point).collect(),
        }
    }

    /// The largest displacement in the ground plane (axes `e1`, `e2`) of a contact point carried with
    /// the chassis from this mark to `now`, m.
    fn drift_m(&self, now: &Pose, e1: DVec3, e2: DVec3) -> f64 {
        let back = self.chassis.rotation.inverse();
        self.contacts
            .iter()
            .map(|&x| {
                let d = now.position + now.rotation * (back * (x - self.chassis.position)) - x;
                DVec2::new(d.dot(e1), d.dot(e2)).length()
            })
            .fold(0.0, f64::max)
    }
}

/// Runs `prepared` from its start for `ticks` with its script's sources plus `extra`; a divergence ends
/// the run and is part of the outcome, not an error. A run that neither slips nor tips but drifts faster
/// than [`REST_DRIFT_MPS`] over its last [`REST_WINDOW_S`] creeps.
pub fn run_for(
    prepared: &Prepared,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
) -> Result<(Outcome, State), ExperimentError> {
    let model = &prepared.model;
    let mut state = prepared.start.clone();
    let mut sources = prepared.script.sources()?;
    sources.extend(extra);
    let window = ((REST_WINDOW_S * f64::from(model.tick_rate_hz)).round() as u64).min(ticks);
    let mut mark = RestMark::of(&state);
    let watch_from = state.tick + ticks - window;
    let divergence = match simulate(model, &mut state, &mut sources, ticks, |s| {
        if s.tick == watch_from {
            mark = RestMark::of(s);
        }
    }) {
        Ok(()) => None,
        Err(TickError::Diverged(d)) => Some(d),
        Err(e) => return Err(e.into()),
    };
    let outcome = match Outcome::of(&state, divergence.as_ref()) {
        Outcome::Holds if window > 0 => {
            let (e1, e2) = (model.terrain.downhill, model.terrain.across);
            let rate =
                mark.drift_m(&state.base, e1, e2) * f64::from(model.tick_rate_hz) / window as f64;
            if rate > REST_DRIFT_MPS {
                Outcome::Creeps(rate)
            } else {
                Outcome::Holds
            }
        }
        o => o,
    };
    Ok((outcome, state))
}
