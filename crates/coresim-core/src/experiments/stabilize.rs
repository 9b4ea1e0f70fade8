//! `coresim stabilize`: one scenario under each stabilization strategy (`scenario::Strategy`), the
//! same pushes, ground and tool: how far the rover slipped, what preload reached the rock, how far the
//! bit drifted from its hole, and the coring verdict.

use serde::Serialize;

use super::{CoringRun, run_coring};
use crate::model::Model;
use crate::runtime::{Reason, prepare};
use crate::scenario::{Scenario, StabilizationSpec, Strategy};
use crate::sim::State;

/// How far the chassis is from where the run started, along the ground (its component along the
/// terrain's normal left out), m.
pub fn chassis_slip_m(model: &Model, state: &State) -> f64 {
    let moved = state.base.position - state.start_base.position;
    let n = model.terrain.normal;
    (moved - n * n.dot(moved)).length()
}

/// One strategy's run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StrategyRun {
    /// `brakes`, `arm`, `wheels` or `arm+wheels`.
    pub strategy: &'static str,
    /// The chassis's distance along the ground from its start at the run's end, m.
    pub slip_distance_m: f64,
    /// Its largest over the run, m.
    pub slip_peak_m: f64,
    /// The preload the arm's force control commands, N (`null` without).
    pub preload_n: Option<f64>,
    /// The mean push of the tool on the rock along the hole's axis while coring, N (`null` when
    /// coring never started).
    pub axial_force_n: Option<f64>,
    /// Peak drift of the tip from its hole across the hole's axis while coring, m.
    pub drift_peak_m: Option<f64>,
    /// `held` or `aborted`.
    pub verdict: &'static str,
    /// Why coring was aborted (`slip`, `tip`, `limit`, `lost_contact`); `null` when held.
    pub reason: Option<&'static str>,
    /// What exactly, for people.
    pub detail: String,
}

/// A strategy that could not be run, and why.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Refused {
    pub strategy: &'static str,
    pub error: String,
}

/// The comparison: the runs, in `Strategy::ALL` order, and the strategies that could not run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Comparison {
    pub runs: Vec<StrategyRun>,
    pub refused: Vec<Refused>,
}

/// Runs scenario `s` (`file` names it) once per strategy, keeping its `stabilization.wheels`.
pub fn compare(s: &Scenario, file: &str) -> Comparison {
    let mut out = Comparison {
        runs: Vec::new(),
        refused: Vec::new(),
    };
    for strategy in Strategy::ALL {
        match run_strategy(s, file, strategy) {
            Ok(run) => out.runs.push(run),
            Err(error) => out.refused.push(Refused {
                strategy: strategy.name(),
                error,
            }),
        }
    }
    out
}

/// Scenario `s` under `strategy`: its driven wheels kept, the strategy replaced.
pub fn under(s: &Scenario, strategy: Strategy) -> Scenario {
    let mut v = s.clone();
    let wheels = v
        .stabilization
        .take()
        .map(|st| st.wheels)
        .unwrap_or_default();
    v.stabilization = Some(StabilizationSpec { strategy, wheels });
    v
}

fn run_strategy(s: &Scenario, file: &str, strategy: Strategy) -> Result<StrategyRun, String> {
    let p = prepare(&under(s, strategy), file).map_err(|e| e.to_string())?;
    let mut peak = 0.0_f64;
    let CoringRun { state, coring, .. } =
        run_coring(&p, |st| peak = peak.max(chassis_slip_m(&p.model, st)))
            .map_err(|e| e.to_string())?;
    let (c, q) = coring.ok_or("the scenario has no tool: there is no coring to compare")?;
    let reason = c.reason.map(|r| match r {
        Reason::Slip => "slip",
        Reason::Tip => "tip",
        Reason::Limit => "limit",
        Reason::LostContact => "lost_contact",
    });
    Ok(StrategyRun {
        strategy: strategy.name(),
        slip_distance_m: chassis_slip_m(&p.model, &state),
        slip_peak_m: peak,
        preload_n: c.preload_n,
        axial_force_n: c.axial_force_n,
        drift_peak_m: c.started.then_some(q.lateral_drift_peak_m),
        verdict: if reason.is_none() { "held" } else { "aborted" },
        reason,
        detail: c.detail,
    })
}
