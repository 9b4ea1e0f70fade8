//! What one run of an experiment did: held, slipped, crept, tipped, or was thrown (diverged).
//!
//! An experiment's run holds ([`run_to_rest`]) only if the rover has neither slipped nor tipped *and*
//! comes to rest: a rover that creeps (soft contacts whose wheels alternate between stick and slide,
//! each slide short of the slip threshold) would slip given a longer run, so it does not hold
//! ([`REST_DRIFT_MPS`]).

use glam::DVec2;

use crate::math::{DVec3, Pose};
use crate::runtime::{ForceSource, Prepared, TickError, tick_once};
use crate::scenario::ScenarioError;
use crate::sim::{Divergence, State};

/// The window over which the rover's drift is measured at the end of a run, s.
pub const REST_WINDOW_S: f64 = 1.0;

/// The fastest drift at which a rover that has not slipped is at rest, m/s (10 µm/s): the largest
/// in-plane displacement of a wheel contact point carried with the chassis over [`REST_WINDOW_S`],
/// divided by it. Measured on the default scenario (μ = 0.5, backward push at the tool tip, 2.5 s
/// hold): at the default grip the residual is below 0.001 µm/s from 90 N to 105.6 N, 0.1 N under the
/// slip force. At a tenth of the grip, below the limit the rover creeps in a transient that decays with
/// a time constant of ≈ 1.5 s (≈ 230 µm/s at the end of the hold at 105 N, 2 µm/s 7.5 s later); above
/// it, it creeps steadily at ≈ 0.22 mm/s per newton over ≈ 105.5 N (4 µm/s at 105.5 N, 0.12 mm/s at
/// 106 N, 1.2 mm/s at 111 N). The bound lies between the decayed transient and the steady creep 0.1 N
/// over the limit.
pub const REST_DRIFT_MPS: f64 = 1e-5;

/// Longest a run that holds but is still moving is extended, window by window, to see whether its
/// drift decays below [`REST_DRIFT_MPS`], s. At a tenth of the default grip the transient below the
/// limit falls under the bound 5 to 10 s after the end of the hold.
pub const REST_MAX_EXTENSION_S: f64 = 20.0;

/// Why an experiment could not run.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error(transparent)]
    Invalid(#[from] crate::check::FieldError),
    #[error(transparent)]
    Tick(#[from] TickError),
}

pub use crate::runtime::MIN_PRELOAD_SHARE;

/// How a run ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Holds,
    /// A wheel slid past the slip threshold first.
    Slips,
    /// No wheel slid past the slip threshold, but the rover did not come to rest: its drift over
    /// [`REST_WINDOW_S`] stayed above [`REST_DRIFT_MPS`] and stopped decaying (or was still above it
    /// after [`REST_MAX_EXTENSION_S`]). Holds that drift rate, m/s. Given time, it slips.
    Creeps(f64),
    /// A wheel left the ground first (at the same tick as a slip, tipping is reported).
    Tips,
    /// Coring: no wheel slipped or lifted, but the rock got less than [`MIN_PRELOAD_SHARE`] of the
    /// preload the arm's force control commands (mean while coring, N): the arm cannot press the tool
    /// on in this pose, or the rover gives way without slipping.
    ShortOfPreload {
        axial_n: f64,
        preload_n: f64,
    },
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
                "creeps at {:.3} mm/s, not decaying (a rover at rest drifts under {:.3} mm/s)",
                1e3 * mps,
                1e3 * REST_DRIFT_MPS
            ),
            Outcome::Tips => "lifts a wheel (tips)".into(),
            Outcome::ShortOfPreload { axial_n, preload_n } => format!(
                "pushes only {axial_n:.1} N of its {preload_n:.1} N preload onto the rock (at least \
                 {:.0} % counts as coring at the preload)",
                100.0 * MIN_PRELOAD_SHARE
            ),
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
/// the run and is part of the outcome, not an error. The outcome is the events': see [`run_to_rest`]
/// for an experiment that decides whether the rover holds.
pub fn run_for(
    prepared: &Prepared,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
) -> Result<(Outcome, State), ExperimentError> {
    let mut state = prepared.start.clone();
    let mut sources = prepared.script.sources()?;
    sources.extend(extra);
    let divergence = stretch(prepared, &mut state, &mut sources, ticks, false)?;
    Ok((Outcome::of(&state, divergence.as_ref()), state))
}

/// [`run_for`], then, if the rover neither slipped nor tipped, whether it is at rest: its drift over the
/// last [`REST_WINDOW_S`] at most [`REST_DRIFT_MPS`]. While it is faster and still decaying, the run goes
/// on (the sources as they are) window by window, up to [`REST_MAX_EXTENSION_S`]; a drift that stops
/// decaying, or outlasts the extension, creeps. A rover at rest after `ticks` runs exactly `ticks`.
pub fn run_to_rest(
    prepared: &Prepared,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
) -> Result<(Outcome, State), ExperimentError> {
    rest_run(prepared, &prepared.start, extra, ticks, false)
}

/// [`run_to_rest`]'s outcome alone, the run stopped at the first slip or tip: that event decides the
/// outcome (a tip before the slip tips, a slip first slips, whatever follows), so the outcome is the
/// same and a failing run costs only its ticks up to the event (a bisection's half of its runs). The
/// run has already reached `from` (`prepared.start`, or a [`quiet_start`] on the way): its ticks
/// before `from` are taken as run, so the outcome is the same to the bit as one from the start.
pub fn outcome_to_rest(
    prepared: &Prepared,
    from: &State,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
) -> Result<Outcome, ExperimentError> {
    rest_run(prepared, from, extra, ticks, true).map(|(o, _)| o)
}

/// The start run on for `ticks` (fewer than a rest window before the run's end) with no loads, when
/// the scenario's script has no force sources: what every run of `prepared` whose extra sources load
/// nothing before then has reached by then, so a search's runs can share it (the bisections' pushes
/// begin at 0.5 s). `None` when the script has sources (their state cannot be shared) or the rover
/// diverges on its own.
pub fn quiet_start(prepared: &Prepared, ticks: u64) -> Result<Option<State>, ExperimentError> {
    let mut sources = prepared.script.sources()?;
    if !sources.is_empty() {
        return Ok(None);
    }
    let mut state = prepared.start.clone();
    Ok(stretch(prepared, &mut state, &mut sources, ticks, false)?
        .is_none()
        .then_some(state))
}

/// [`run_to_rest`] from `from` (the start, or a [`quiet_start`] on the way), stopping at the first slip
/// or tip if `stop_at_event`.
fn rest_run(
    prepared: &Prepared,
    from: &State,
    extra: Vec<Box<dyn ForceSource>>,
    ticks: u64,
    stop_at_event: bool,
) -> Result<(Outcome, State), ExperimentError> {
    let model = &prepared.model;
    let rate_hz = f64::from(model.tick_rate_hz);
    let window = ((REST_WINDOW_S * rate_hz).round() as u64).min(ticks);
    let done = from.tick - prepared.start.tick;
    assert!(
        done <= ticks - window,
        "a shared start ({done} ticks) must end before the rest window"
    );
    let mut state = from.clone();
    let mut sources = prepared.script.sources()?;
    sources.extend(extra);
    let mut divergence = stretch(
        prepared,
        &mut state,
        &mut sources,
        ticks - window - done,
        stop_at_event,
    )?;
    let (e1, e2) = (model.terrain.downhill, model.terrain.across);
    let (mut previous, mut extended) = (f64::INFINITY, 0);
    let most = (REST_MAX_EXTENSION_S * rate_hz).round() as u64;
    loop {
        let mark = RestMark::of(&state);
        if divergence.is_none() && !(stop_at_event && decided(&state)) {
            divergence = stretch(prepared, &mut state, &mut sources, window, stop_at_event)?;
        }
        let outcome = Outcome::of(&state, divergence.as_ref());
        if !outcome.holds() || window == 0 {
            return Ok((outcome, state));
        }
        let drift_mps = mark.drift_m(&state.base, e1, e2) * rate_hz / window as f64;
        if drift_mps <= REST_DRIFT_MPS {
            return Ok((Outcome::Holds, state));
        }
        if drift_mps >= previous || extended >= most {
            return Ok((Outcome::Creeps(drift_mps), state));
        }
        (previous, extended) = (drift_mps, extended + window);
    }
}

/// Whether a slip or a tip has happened: the outcome no longer depends on what follows.
fn decided(state: &State) -> bool {
    state.events.slip.is_some() || state.events.tip.is_some()
}

/// `ticks` more ticks of `state` under `sources` (fewer if `stop_at_event` and a slip or tip comes
/// first); a divergence stops them and is returned.
fn stretch(
    prepared: &Prepared,
    state: &mut State,
    sources: &mut [Box<dyn ForceSource>],
    ticks: u64,
    stop_at_event: bool,
) -> Result<Option<Divergence>, ExperimentError> {
    for _ in 0..ticks {
        match tick_once(&prepared.model, state, sources) {
            Ok(()) => {}
            Err(TickError::Diverged(d)) => return Ok(Some(d)),
            Err(e) => return Err(e.into()),
        }
        if stop_at_event && decided(state) {
            break;
        }
    }
    Ok(None)
}
