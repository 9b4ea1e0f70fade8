//! The slip boundary (paper section 4, Fig. 10): for each ground friction coefficient, the largest
//! horizontal coring force at the tool tip that the braked rover resists. Found as the paper did — the
//! force is raised until the wheels move — by bisection over ramped-and-held pushes, and compared with
//! the quasi-static limit over the wheel loads the simulation carries just below it. On a slope the
//! limit includes gravity's pull along the ground; where the rover lifts a wheel before it slides, the
//! point says so (tip-over, not slip).

use glam::DVec2;

use super::outcome::{ExperimentError, Outcome, run_for};
use crate::dynamics::{Kinematics, center_of_mass, forward};
use crate::math::DVec3;
use crate::model::ForcePoint;
use crate::runtime::{ForceSource, Prepared, Push, ScriptedPush, prepare};
use crate::scenario::Scenario;
use crate::statics::{DeadLoad, PlanarContact, planar_slip_limit};

/// Push timing: start, ramp and hold, s. Slow enough to load the contacts quasi-statically.
const PUSH_START_S: f64 = 0.5;
const PUSH_RAMP_S: f64 = 2.0;
const PUSH_HOLD_S: f64 = 2.5;

/// How the rover fails at the boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Failure {
    /// The wheels slide.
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
    /// μ·m·g, N: the limit of a push through the centre of the wheels on flat ground.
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

/// The sweep's push: ramped in over 2 s from 0.5 s, then held.
pub fn push(direction: DVec3, force_n: f64) -> Push {
    Push {
        point: ForcePoint::ToolTip,
        force_n: direction * force_n,
        start_s: PUSH_START_S,
        ramp_s: PUSH_RAMP_S,
    }
}

/// Runs a ramped-and-held push of `force_n` along unit `direction` at the tool tip.
pub fn pushed(
    p: &Prepared,
    direction: DVec3,
    force_n: f64,
) -> Result<(Outcome, crate::sim::State), ExperimentError> {
    let extra: Vec<Box<dyn ForceSource>> = vec![Box::new(ScriptedPush(push(direction, force_n)))];
    let ticks = ((PUSH_START_S + PUSH_RAMP_S + PUSH_HOLD_S) * f64::from(p.model.tick_rate_hz))
        .round() as u64;
    run_for(p, extra, ticks)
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

/// The failing force by bisection: `iterations` halvings of [0, 1.5·μ·m·g], after checking that the
/// ends hold and fail. Returns (midpoint, half-width, how it fails there).
pub fn slip_force(
    p: &Prepared,
    mu: f64,
    direction: DVec3,
    iterations: u32,
) -> Result<(f64, f64, Failure), PointError> {
    let run = |f: f64| {
        pushed(p, direction, f)
            .map(|(o, _)| o)
            .map_err(|source| PointError::Run { mu, source })
    };
    let failed = |force_n: f64, o: &Outcome| PointError::Failed {
        mu,
        force_n,
        outcome: o.describe(),
    };
    let (mut lo, mut hi) = (0.0, 1.5 * mu * p.model.weight_n());
    let at_zero = run(lo)?;
    if !at_zero.holds() {
        return Err(failed(lo, &at_zero));
    }
    let mut at_hi = run(hi)?;
    if at_hi.holds() {
        return Err(PointError::NeverFails { mu, force_n: hi });
    }
    for _ in 0..iterations {
        let mid = 0.5 * (lo + hi);
        match run(mid)? {
            Outcome::Holds => lo = mid,
            o => (hi, at_hi) = (mid, o),
        }
    }
    let failure = match at_hi {
        Outcome::Slips => Failure::Slip,
        Outcome::Tips => Failure::Tip,
        o => return Err(failed(hi, &o)),
    };
    Ok((0.5 * (lo + hi), 0.5 * (hi - lo), failure))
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
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut results: Vec<Option<Result<BoundaryPoint, PointError>>> =
        (0..mus.len()).map(|_| None).collect();
    let slots = std::sync::Mutex::new(&mut results);
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(&mu) = mus.get(i) else { break };
                    let r = point(scenario, file, mu, direction, iterations);
                    slots.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(r);
                    done();
                }
            });
        }
    });
    results
        .into_iter()
        .map(|r| r.expect("every index was taken by a worker"))
        .collect()
}
