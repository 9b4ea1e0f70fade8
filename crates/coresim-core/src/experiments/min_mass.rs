//! The minimum rover mass that can core: the lightest total mass at which the rover, with the scenario's
//! tool pressing on the rock for the scenario's duration, neither slips nor lifts a wheel, and the rock
//! gets the preload (at least [`super::MIN_PRELOAD_SHARE`] of it, under force control). Found by
//! bisection on `rover.total_mass_kg` (the chassis takes the difference; arm, tool and wheels stay)
//! between the lightest rover that can be built and `max_kg`, after running both ends.
//!
//! The question is bounded by the scenario's duration ("cores for 4.0 s"), so a run's verdict is its
//! events (`run_coring`), without the pushes' rest check (`run_to_rest`): that check would go on coring
//! past the duration while the rover moves, and asks whether it holds for ever. Near the answer the two
//! differ: under the Honeybee's 155 N (`rocky8_core_horizontal_rotary.ron`) 91.5 kg slides 2.0 mm in
//! the 4 s and then creeps steadily at 21 µm/s (the 5 mm slip threshold after about 2.5 min more of
//! coring), while 91.9 kg is at rest (≈ 1 µm/s of tool vibration).

use super::coring_run::coring_outcome;
use super::outcome::{ExperimentError, Outcome};
use crate::runtime::{Prepared, prepare};
use crate::scenario::{Scenario, ScenarioError};

/// Finest search resolution, kg: below it the bisection would only split rounding.
pub const MIN_RESOLUTION_KG: f64 = 1e-3;

/// Why a minimum-mass search stopped.
#[derive(Debug, thiserror::Error)]
pub enum MinMassError {
    #[error(transparent)]
    Run(#[from] ExperimentError),
    #[error("the scenario names no tool: there is nothing to core with (add `tool: Some(...)`)")]
    NoTool,
    #[error("even {mass_kg} kg {outcome}: no mass up to the search bound cores")]
    NeverHolds { mass_kg: f64, outcome: String },
    #[error(
        "--resolution {0:?} kg: must be at least {MIN_RESOLUTION_KG} kg (finer only splits rounding)"
    )]
    Resolution(f64),
    #[error(
        "--max {max_kg} kg: must be heavier than the lightest rover that can be built ({lightest_kg:.3} kg)"
    )]
    MaxTooLight { max_kg: f64, lightest_kg: f64 },
}

impl From<ScenarioError> for MinMassError {
    fn from(e: ScenarioError) -> Self {
        MinMassError::Run(e.into())
    }
}

/// The answer.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MinMass {
    /// Lightest mass found to hold, kg.
    pub mass_kg: f64,
    /// The search resolution, kg: `mass_kg − resolution_kg` failed (unless `lightest_holds`).
    pub resolution_kg: f64,
    /// How the rover failed just below it; `None` when the lightest rover that can be built holds.
    pub failure_below: Option<Outcome>,
    /// The lightest rover that can be built (its chassis 1 kg) holds: the tool never limits the mass.
    pub lightest_holds: bool,
}

/// The scenario prepared at total mass `mass_kg`, kg.
pub fn prepared_at(
    scenario: &Scenario,
    file: &str,
    mass_kg: f64,
) -> Result<Prepared, ScenarioError> {
    let mut s = scenario.clone();
    s.rover.set_total_mass_kg(mass_kg);
    prepare(&s, file)
}

/// Runs the scenario's tool for its duration at `mass_kg` and says what happened.
pub fn outcome_at(scenario: &Scenario, file: &str, mass_kg: f64) -> Result<Outcome, MinMassError> {
    let p = prepared_at(scenario, file, mass_kg)?;
    Ok(coring_outcome(&p)?)
}

/// The lightest total mass that can be built from the scenario: the parts other than the chassis plus a
/// kilogram of chassis, kg.
pub fn lightest_kg(scenario: &Scenario) -> f64 {
    crate::model::non_chassis_mass_kg(scenario).unwrap_or(0.0) + 1.0
}

/// Bisects the total mass between [`lightest_kg`] and `max_kg` (kg) to `resolution_kg`. Both ends are
/// run first. `progress` is called after each run.
pub fn min_mass(
    scenario: &Scenario,
    file: &str,
    max_kg: f64,
    resolution_kg: f64,
    progress: impl Fn(),
) -> Result<MinMass, MinMassError> {
    if scenario.tool.is_none() {
        return Err(MinMassError::NoTool);
    }
    if resolution_kg.is_nan() || resolution_kg < MIN_RESOLUTION_KG {
        return Err(MinMassError::Resolution(resolution_kg));
    }
    let lightest = lightest_kg(scenario);
    if max_kg.is_nan() || max_kg <= lightest {
        return Err(MinMassError::MaxTooLight {
            max_kg,
            lightest_kg: lightest,
        });
    }
    let top = outcome_at(scenario, file, max_kg)?;
    progress();
    if !top.holds() {
        return Err(MinMassError::NeverHolds {
            mass_kg: max_kg,
            outcome: top.describe(),
        });
    }
    let bottom = outcome_at(scenario, file, lightest)?;
    progress();
    if bottom.holds() {
        return Ok(MinMass {
            mass_kg: lightest,
            resolution_kg: 0.0,
            failure_below: None,
            lightest_holds: true,
        });
    }
    let (mut lo, mut hi, mut failure) = (lightest, max_kg, bottom);
    while hi - lo > resolution_kg {
        let mid = 0.5 * (lo + hi);
        match outcome_at(scenario, file, mid)? {
            Outcome::Holds => hi = mid,
            other => (lo, failure) = (mid, other),
        }
        progress();
    }
    Ok(MinMass {
        mass_kg: hi,
        resolution_kg: hi - lo,
        failure_below: Some(failure),
        lightest_holds: false,
    })
}
