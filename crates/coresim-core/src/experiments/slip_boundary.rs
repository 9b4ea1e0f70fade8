//! The slip boundary (paper section 4, Fig. 10): for each ground friction coefficient, the largest
//! horizontal coring force at the tool tip that the braked rover resists. Found as the paper did — the
//! force is raised until the wheels move — by bisection over ramped-and-held pushes, and compared with
//! the quasi-static limit over the wheel loads the simulation carries just below it. On a slope the
//! limit includes gravity's pull along the ground; where the rover lifts a wheel before it slides, the
//! point says so (tip-over, not slip).

use glam::DVec2;

use super::outcome::{ExperimentError, Outcome, outcome_to_rest, quiet_start, run_to_rest};
use super::pool::map_in_order;
use crate::dynamics::{Kinematics, center_of_mass, forward};
use crate::input::program::{LoadPoint, Program};
use crate::math::DVec3;
use crate::runtime::{ForceSource, Prepared, ProgramSource, prepare};
use crate::scenario::Scenario;
use crate::sim::State;
use crate::statics::{DeadLoad, PlanarContact, planar_slip_limit};

/// When the sweep's push starts, s. Its timing (start, ramp, hold) is slow enough to load the
/// contacts quasi-statically.
pub const PUSH_START_S: f64 = 0.5;
/// How long the sweep's push ramps in, s.
pub const PUSH_RAMP_S: f64 = 2.0;
/// How long the sweep's push is held before the rest check, s.
const PUSH_HOLD_S: f64 = 2.5;

/// How the rover fails at the boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Failure {
    /// The wheels slide: past the slip threshold, or still creeping at the end of the hold
    /// ([`Outcome::Creeps`]).
    Slip,
    /// A wheel lifts before the wheels slide: the rover tips over.
    Tip,
}

/// One point of the boundary.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct BoundaryPoint {
    /// Wheel–ground friction coefficient (static = dynamic).
    pub mu: f64,
    /// The smallest force that fails, N (midpoint of the final bisection bracket). Named for the common
    /// case; read `failure` for how it fails.
    pub slip_force_n: f64,
    /// Half-width of the final bracket, N.
    pub resolution_n: f64,
    /// How it fails at that force.
    pub failure: Failure,
    /// Quasi-static slip limit over the simulated wheel loads just below the boundary (gravity's pull
    /// along a slope included), N. Not defined for tip-over.
    pub quasi_static_n: Option<f64>,
    /// μ·m·g, N: the limit of a push through the centre of the wheels on flat ground (on a slope it
    /// bounds nothing, so `coresim sweep` neither prints nor plots it there).
    pub mu_weight_n: f64,
}

/// Why a point has no answer: which μ, at which force, and what happened.
#[derive(Debug, thiserror::Error)]
pub enum PointError {
    #[error("μ = {mu}: {source}")]
    Run {
        mu: f64,
        #[source]
        source: ExperimentError,
    },
    #[error("μ = {mu}: with a push of {force_n:.2} N the rover {outcome}")]
    Failed {
        mu: f64,
        force_n: f64,
        outcome: String,
    },
    #[error("μ = {mu}: the rover holds {force_n:.2} N, the top of the search (1.5·μ·m·g)")]
    NeverFails { mu: f64, force_n: f64 },
}

impl PointError {
    /// The friction coefficient of the failed point.
    pub fn mu(&self) -> f64 {
        match self {
            PointError::Run { mu, .. }
            | PointError::Failed { mu, .. }
            | PointError::NeverFails { mu, .. } => *mu,
        }
    }
}

/// `scenario` with Coulomb friction of coefficient `mu` (static = dynamic) in place of any soil.
pub fn with_friction(scenario: &Scenario, mu: f64) -> Scenario {
    let mut s = scenario.clone();
    s.friction.static_mu = mu;
    s.friction.dynamic_mu = mu;
    s.soil = None;
    s
}

/// The sweep's push, a one-load program at the tool tip: ramped in over 2 s from 0.5 s, then held.
pub fn push(direction: DVec3, force_n: f64) -> Program {
    Program::ramp_hold(
        LoadPoint::ToolTip,
        direction * force_n,
        PUSH_START_S,
        PUSH_RAMP_S,
    )
}

/// Runs a ramped-and-held push of `force_n` (N) along unit `direction` at the tool tip; a push that
/// neither slips nor tips is held on until the rover is at rest or creeps ([`run_to_rest`]).
pub fn pushed(
    p: &Prepared,
    direction: DVec3,
    force_n: f64,
) -> Result<(Outcome, State), ExperimentError> {
    run_to_rest(p, push_source(direction, force_n), push_ticks(p))
}

/// [`pushed`]'s outcome alone, from `from` (the start or [`quiet_push_start`]): a run that slips or
/// tips stops there ([`outcome_to_rest`]).
fn pushed_outcome(
    p: &Prepared,
    from: &State,
    direction: DVec3,
    force_n: f64,
) -> Result<Outcome, ExperimentError> {
    outcome_to_rest(p, from, push_source(direction, force_n), push_ticks(p))
}

/// Where every push run of `p` stands a tick before its push begins (the push loads nothing until
/// then), run once for a whole search ([`quiet_start`]); the start itself when that cannot be shared.
fn quiet_push_start(p: &Prepared) -> Result<State, ExperimentError> {
    let before = (PUSH_START_S * f64::from(p.model.tick_rate_hz)).floor() as u64;
    Ok(quiet_start(p, before.saturating_sub(1))?.unwrap_or_else(|| p.start.clone()))
}

/// The ramped-and-held push of `force_n` (N) along `direction` at the tool tip.
fn push_source(direction: DVec3, force_n: f64) -> Vec<Box<dyn ForceSource>> {
    vec![Box::new(ProgramSource(push(direction, force_n)))]
}

/// Ticks of a push run before its rest check.
fn push_ticks(p: &Prepared) -> u64 {
    ((PUSH_START_S + PUSH_RAMP_S + PUSH_HOLD_S) * f64::from(p.model.tick_rate_hz)).round() as u64
}

/// The quasi-static slip limit for a push along `direction` at the tool tip, over the wheel loads and
/// contact points the simulation carries under a push of `below_n` (which must hold), with gravity's
/// component along the ground as a dead load at the centre of mass. Computed in the ground plane.
pub fn quasi_static_limit(
    p: &Prepared,
    direction: DVec3,
    below_n: f64,
) -> Result<f64, ExperimentError> {
    let (_, state) = pushed(p, direction, below_n)?;
    let model = &p.model;
    let (e1, e2) = (model.terrain.downhill, model.terrain.across);
    let plane = |x: DVec3| DVec2::new(x.dot(e1), x.dot(e2));
    let s = &state.snapshot;
    let contacts: Vec<PlanarContact> = s
        .wheels
        .iter()
        .map(|w| PlanarContact {
            position: plane(w.point),
            capacity_n: model
                .traction_at(w.point)
                .limits(&model.friction, w.normal_n)
                .0,
        })
        .collect();
    let mut kin = Kinematics::default();
    forward(&model.tree, &state.base, &state.q, &state.v, &mut kin);
    let com = center_of_mass(&model.tree, &kin);
    let weight = model.gravity * model.mass_kg();
    let dead = DeadLoad {
        point: plane(com),
        force: plane(weight),
    };
    let along = plane(direction);
    let limit = planar_slip_limit(&contacts, plane(s.tool_tip), along, dead);
    // The limit is of the in-plane component; the push is `direction`, of which `along` is in the plane.
    Ok(limit.force_n / along.length())
}

/// Why a bisection over pushes has no answer, wherever its top came from.
#[derive(Debug, thiserror::Error)]
pub enum SearchError {
    #[error(transparent)]
    Run(#[from] ExperimentError),
    #[error("with a push of {force_n:.2} N the rover {outcome}")]
    Failed { force_n: f64, outcome: String },
    #[error("the rover holds {force_n:.2} N, the top of the search")]
    NeverFails { force_n: f64 },
}

/// The failing force along unit `direction` by bisection: `iterations` halvings of [0, `top_n`] (N),
/// after checking that the ends hold and fail. Returns (midpoint, half-width, how it fails there), N.
pub fn held_force(
    p: &Prepared,
    direction: DVec3,
    top_n: f64,
    iterations: u32,
) -> Result<(f64, f64, Failure), SearchError> {
    let from = quiet_push_start(p)?;
    let run = |f: f64| pushed_outcome(p, &from, direction, f);
    let failed = |force_n: f64, o: &Outcome| SearchError::Failed {
        force_n,
        outcome: o.describe(),
    };
    let (mut lo, mut hi) = (0.0, top_n);
    let at_zero = run(lo)?;
    if !at_zero.holds() {
        return Err(failed(lo, &at_zero));
    }
    let mut at_hi = run(hi)?;
    if at_hi.holds() {
        return Err(SearchError::NeverFails { force_n: hi });
    }
    for _ in 0..iterations {
        let mid = 0.5 * (lo + hi);
        match run(mid)? {
            Outcome::Holds => lo = mid,
            o => (hi, at_hi) = (mid, o),
        }
    }
    let failure = match at_hi {
        Outcome::Slips | Outcome::Creeps(_) => Failure::Slip,
        Outcome::Tips => Failure::Tip,
        o => return Err(failed(hi, &o)),
    };
    Ok((0.5 * (lo + hi), 0.5 * (hi - lo), failure))
}

/// The sweep's bisection at friction `mu`: [`held_force`] over [0, 1.5·μ·m·g].
pub fn slip_force(
    p: &Prepared,
    mu: f64,
    direction: DVec3,
    iterations: u32,
) -> Result<(f64, f64, Failure), PointError> {
    held_force(p, direction, 1.5 * mu * p.model.weight_n(), iterations).map_err(|e| match e {
        SearchError::Run(source) => PointError::Run { mu, source },
        SearchError::Failed { force_n, outcome } => PointError::Failed {
            mu,
            force_n,
            outcome,
        },
        SearchError::NeverFails { force_n } => PointError::NeverFails { mu, force_n },
    })
}

/// One boundary point at friction `mu`.
pub fn point(
    scenario: &Scenario,
    file: &str,
    mu: f64,
    direction: DVec3,
    iterations: u32,
) -> Result<BoundaryPoint, PointError> {
    let wrap = |source: ExperimentError| PointError::Run { mu, source };
    let p = prepare(&with_friction(scenario, mu), file).map_err(|e| wrap(e.into()))?;
    let (slip_force_n, resolution_n, failure) = slip_force(&p, mu, direction, iterations)?;
    let quasi_static_n = match failure {
        Failure::Slip => Some(
            quasi_static_limit(&p, direction, (slip_force_n - resolution_n).max(0.0))
                .map_err(wrap)?,
        ),
        Failure::Tip => None,
    };
    Ok(BoundaryPoint {
        mu,
        slip_force_n,
        resolution_n,
        failure,
        quasi_static_n,
        mu_weight_n: mu * p.model.weight_n(),
    })
}

/// The boundary over `mus`, spread over `threads` worker threads, in the order asked; a point that
/// fails is reported as its error and does not stop the others. `done` is called as points finish.
pub fn sweep(
    scenario: &Scenario,
    file: &str,
    mus: &[f64],
    direction: DVec3,
    iterations: u32,
    threads: usize,
    done: impl Fn() + Sync,
) -> Vec<Result<BoundaryPoint, PointError>> {
    map_in_order(
        mus,
        threads,
        |&mu| point(scenario, file, mu, direction, iterations),
        done,
    )
}
