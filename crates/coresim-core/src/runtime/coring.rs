//! The coring verdict: watching a run that cores, whether the tool held its hole and how well.
//!
//! The hole is where the tool tip and axis are once the tool is pressed on (`tool_start_s` plus the
//! press-on ramp, `PRESS_ON_S`): the arm's deflection under the preload is not drift. From then on,
//! each tick measures the tip's lateral drift from the hole (the part of `tip − hole` across
//! the hole's axis) and the axis's tilt from it. Coring is **aborted** when the rover tips
//! (`events.tip`) or the tool loses its hole: the tip drifts more than `HOLE_CLEARANCE_M` across it or
//! tilts more than `HOLE_TILT_RAD`, or it leaves the rock (with a rock body, no contact force for
//! `LOST_TICKS` ticks once pressed on; without, the tip `LOSE_ROCK_M` from the hole, where
//! `ToolSource` drops its load). The reason is what caused it: **tip**; else **limit** if a joint met
//! a stop, its rate limit or its torque limit while coring (the arm could not follow); else **slip**
//! if the rover slipped (`events.slip`); else **lost contact**. A rover that slips while the arm keeps
//! the tool in its hole (slip accommodation) has held. Figures and loads are those while coring,
//! never after an abort.

use serde::Serialize;

use super::tool_source::LOSE_ROCK_M;
use crate::control::{ArmController, TaskSpace};
use crate::dynamics::{Kinematics, MAX_NV, assemble, forward};
use crate::math::DVec3;
use crate::model::{Model, PRESS_ON_S};
use crate::sim::State;

/// Ticks without rock contact, once pressed on, after which the tool has lost the rock.
pub const LOST_TICKS: u32 = 20;
/// Lateral drift from the hole beyond which the bit has lost it, m: the radial clearance of a coring
/// bit in its kerf is of this order (an assumption; the paper gives none).
pub const HOLE_CLEARANCE_M: f64 = 2.0e-3;
/// Tilt from the hole's axis beyond which the bit has lost it, rad (≈ 2.9°).
pub const HOLE_TILT_RAD: f64 = 0.05;

/// Held or aborted.
#[derive(Clone, Copy, Debug, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Held,
    Aborted,
}

/// Why coring was aborted.
#[derive(Clone, Copy, Debug, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Reason {
    Slip,
    Tip,
    Limit,
    LostContact,
}

/// `coring` in the summary JSON.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CoringSummary {
    pub verdict: Verdict,
    /// Why it was aborted (`null` when held).
    pub reason: Option<Reason>,
    /// What exactly (the wheel, the joint, the distance), for people.
    pub detail: String,
    /// When it was aborted, or when the run ended with the hole held, s.
    pub time_s: f64,
    /// Whether the tool was pressed on (the hole taken) before the run ended or coring was aborted;
    /// `false`: no loads while coring to report.
    pub started: bool,
    /// How long the tool cored (from the hole, `tool_start_s + PRESS_ON_S`, to `time_s`), s.
    pub cored_s: f64,
    /// Mean force of the rock on the tool while coring (from the hole to `time_s`), N, world (0
    /// without a rock body); `null` when coring never started.
    pub rock_force_n: Option<[f64; 3]>,
    /// Mean sum of the ground reaction forces over the same ticks, N, world; `null` when coring never
    /// started.
    pub grf_sum_n: Option<[f64; 3]>,
    /// Preload the arm's force control commands along the tool axis, N; `null` without force control
    /// (the joint PD, or no rock body).
    pub preload_n: Option<f64>,
    /// Mean push of the tool on the rock along the hole's axis over the same ticks, N; `null` when
    /// coring never started. Short of `preload_n` for the reason `shortfall` gives.
    pub axial_force_n: Option<f64>,
    /// Why the rock got less than [`MIN_PRELOAD_SHARE`] of the preload on average, from what was
    /// recorded while coring (a joint's limit, a wheel's slip, the abort that cut coring short, a
    /// singular arm); `null` when it got enough, or when there is no preload or coring never started.
    pub shortfall: Option<String>,
    /// Effective mass of the tool tip along the tool axis at the hole, kg: `1/(aᵀ·Λ⁻¹·a)`, the axis
    /// mass (not Λ's diagonal entry, which holds the other directions fixed); `null` where the arm is
    /// singular along its axis (fully extended: the rock then feels the rover) or coring never started.
    pub tool_effective_mass_kg: Option<f64>,
    /// Λ at the tool tip at the hole (arm sub-block, chassis as a fixed base), kg, world, row-major;
    /// `null` when coring never started (there is no hole to compute it at).
    pub lambda_kg: Option<[[f64; 3]; 3]>,
}

/// Least share of the commanded preload the rock must get, averaged while coring, for a coring run
/// to hold (`experiments::run_coring`) and below which the summary says why it got less
/// ([`CoringSummary::shortfall`]): below it the tool is not coring at the load its model assumes. At
/// the bundled minimum masses the rock gets 99–100 % (154.9 of 155 N, 49.5 of 50 N); the singular,
/// nearly straight arm of `standoff.ron`'s "far" reach gives 23 % on a 20 kg rover that does not slip.
pub const MIN_PRELOAD_SHARE: f64 = 0.95;

/// `core_quality` in the summary JSON: the tip relative to the hole while coring.
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
pub struct CoreQuality {
    /// Peak lateral drift of the tip from the hole (across its axis), m.
    pub lateral_drift_peak_m: f64,
    /// RMS of that drift over the coring ticks, m.
    pub lateral_drift_rms_m: f64,
    /// Peak tilt of the tool axis from the hole's axis, rad.
    pub tilt_peak_rad: f64,
    /// RMS of that tilt, rad.
    pub tilt_rms_rad: f64,
}

/// Watches a coring run tick by tick.
#[derive(Clone, Debug)]
pub struct CoringMonitor {
    start_s: f64,
    hole: Option<(DVec3, DVec3)>,
    ended: Option<(f64, Reason, String)>,
    /// The first limit met while coring.
    limit: Option<String>,
    /// The first wheel that slipped while coring.
    slipped: Option<usize>,
    lost_ticks: u32,
    n: f64,
    drift2: f64,
    drift_peak: f64,
    tilt2: f64,
    tilt_peak: f64,
    rock: DVec3,
    axial: f64,
    grf: DVec3,
    lambda: Option<(Option<f64>, [[f64; 3]; 3])>,
    last_s: f64,
}

impl CoringMonitor {
    /// A monitor for a run whose tool starts pressing at `start_s` (s).
    pub fn new(start_s: f64) -> Self {
        Self {
            start_s,
            hole: None,
            ended: None,
            limit: None,
            slipped: None,
            lost_ticks: 0,
            n: 0.0,
            drift2: 0.0,
            drift_peak: 0.0,
            tilt2: 0.0,
            tilt_peak: 0.0,
            rock: DVec3::ZERO,
            axial: 0.0,
            grf: DVec3::ZERO,
            lambda: None,
            last_s: 0.0,
        }
    }

    /// Takes in the tick `state` has just published.
    pub fn observe(&mut self, model: &Model, state: &State) {
        let snap = &state.snapshot;
        let t = snap.time_s;
        if self.ended.is_some() || t < self.start_s {
            return;
        }
        if let Some(e) = state.events.tip {
            let wheel = &model.layout.wheel_names[e.wheel];
            self.ended = Some((t, Reason::Tip, format!("wheel {wheel} left the ground")));
            return;
        }
        if t < self.start_s + PRESS_ON_S {
            return;
        }
        let axis = snap.tool_axis;
        let (hole, hole_axis) = *self.hole.get_or_insert((snap.tool_tip, axis));
        if self.lambda.is_none() {
            self.lambda = Some(effective_mass(model, state, axis));
        }
        let d = snap.tool_tip - hole;
        let drift = (d - hole_axis * d.dot(hole_axis)).length();
        let tilt = axis.angle_between(hole_axis);
        if self.slipped.is_none() {
            self.slipped = state.events.slip.map(|e| e.wheel);
        }
        if let Some((reason, detail)) = self.failure(model, state, drift, tilt) {
            self.ended = Some((t, reason, detail));
            return;
        }
        self.last_s = t;
        self.n += 1.0;
        self.drift2 += drift * drift;
        self.tilt2 += tilt * tilt;
        self.drift_peak = self.drift_peak.max(drift);
        self.tilt_peak = self.tilt_peak.max(tilt);
        self.rock += snap.rock.force;
        self.axial -= snap.rock.force.dot(hole_axis);
        self.grf += snap.grf_sum();
    }

    fn failure(
        &mut self,
        model: &Model,
        state: &State,
        drift: f64,
        tilt: f64,
    ) -> Option<(Reason, String)> {
        let snap = &state.snapshot;
        let ev = &state.events;
        if self.limit.is_none() {
            self.limit = limit_now(model, snap);
        }
        let lost = if drift > HOLE_CLEARANCE_M || tilt > HOLE_TILT_RAD {
            Some(format!(
                "the bit left its hole: {:.2} mm across it, {:.3} rad tilt",
                1e3 * drift,
                tilt
            ))
        } else if model.rock.is_none() {
            let back = (snap.tool_tip - self.hole?.0).length();
            (back > LOSE_ROCK_M).then(|| format!("the tip is {:.1} mm from the hole", 1e3 * back))
        } else {
            let touching = snap.rock.in_contact && snap.rock.normal_n > 0.0;
            self.lost_ticks = if touching { 0 } else { self.lost_ticks + 1 };
            (self.lost_ticks >= LOST_TICKS).then(|| "the bit came off the rock".to_string())
        }?;
        Some(match (&self.limit, ev.slip) {
            (Some(l), _) => (Reason::Limit, format!("{lost}; {l}")),
            (None, Some(e)) => (
                Reason::Slip,
                format!(
                    "{lost}; wheel {} slipped",
                    model.layout.wheel_names[e.wheel]
                ),
            ),
            (None, None) => (Reason::LostContact, lost),
        })
    }

    /// The verdict and the figures of a run of `model` ending at `end_s` (s).
    pub fn report(&self, model: &Model, end_s: f64) -> (CoringSummary, CoreQuality) {
        let n = self.n.max(1.0);
        let (verdict, reason, detail, time_s) = match &self.ended {
            Some((t, r, d)) => (Verdict::Aborted, Some(*r), d.clone(), *t),
            None if self.hole.is_none() => (
                Verdict::Held,
                None,
                "not started: the run ended before the tool was pressed on".to_string(),
                end_s,
            ),
            None => (Verdict::Held, None, "the hole held".to_string(), end_s),
        };
        let started = self.hole.is_some();
        let (mass, lambda) = match self.lambda {
            Some((m, l)) => (m, Some(l)),
            None => (None, None),
        };
        let preload_n = match &model.controller {
            ArmController::Osc(o) => o.force.map(|f| f.preload_n),
            ArmController::JointPd(_) => None,
        };
        let axial_force_n = started.then_some(self.axial / n);
        let shortfall = match (preload_n, axial_force_n) {
            (Some(p), Some(a)) if p > 0.0 && a < MIN_PRELOAD_SHARE * p => {
                Some(self.shortfall(model, a, p, mass))
            }
            _ => None,
        };
        (
            CoringSummary {
                verdict,
                reason,
                detail,
                time_s,
                started,
                cored_s: (time_s - self.start_s - PRESS_ON_S).max(0.0),
                rock_force_n: started.then_some((self.rock / n).to_array()),
                grf_sum_n: started.then_some((self.grf / n).to_array()),
                preload_n,
                axial_force_n,
                shortfall,
                tool_effective_mass_kg: mass,
                lambda_kg: lambda,
            },
            CoreQuality {
                lateral_drift_peak_m: self.drift_peak,
                lateral_drift_rms_m: (self.drift2 / n).sqrt(),
                tilt_peak_rad: self.tilt_peak,
                tilt_rms_rad: (self.tilt2 / n).sqrt(),
            },
        )
    }
}

impl CoringMonitor {
    /// Why the rock got `axial_n` of the `preload_n` (N) on average: the recorded cause, in the order
    /// it explains most — an abort cut coring short; a joint at a limit could not press harder; a wheel
    /// slipped, so the ground could not react more; the arm is singular along its axis.
    fn shortfall(
        &self,
        model: &Model,
        axial_n: f64,
        preload_n: f64,
        axis_mass: Option<f64>,
    ) -> String {
        let got = format!("the rock got {axial_n:.1} N of the {preload_n:.1} N preload");
        if let Some((t, _, detail)) = &self.ended {
            return format!("{got} on average until coring was aborted at t = {t:.3} s ({detail})");
        }
        if let Some(l) = &self.limit {
            return format!("{got}: the arm could not press harder ({l})");
        }
        if let Some(w) = self.slipped {
            return format!(
                "{got}: the ground could not react more (wheel {} slipped while coring)",
                model.layout.wheel_names[w]
            );
        }
        if axis_mass.is_none() {
            return format!("{got}: the arm is singular along its axis");
        }
        format!("{got}: no limit, slip or abort was recorded while coring")
    }
}

/// The first joint at a stop, a rate limit or a torque limit this tick, named.
fn limit_now(model: &Model, snap: &crate::sim::snapshot::Snapshot) -> Option<String> {
    let names = &model.layout.joint_names;
    for j in 0..names.len() {
        if snap.at_stop[j] || snap.rate_limited[j] {
            let what = if snap.at_stop[j] {
                "stop"
            } else {
                "rate limit"
            };
            return Some(format!("{} at its {what}", names[j]));
        }
    }
    let arm = model.layout.arm;
    arm.joints()
        .find(|&j| snap.joint_saturated[j])
        .map(|j| format!("{} at its torque limit", names[arm.dof(j)]))
}

/// Λ at the tool tip and the effective mass along `axis` (kg), over the controller's task joints (the
/// operational-space ones; for the joint PD, the yaw and the pitches).
fn effective_mass(model: &Model, state: &State, axis: DVec3) -> (Option<f64>, [[f64; 3]; 3]) {
    let mut kin = Kinematics::default();
    forward(&model.tree, &state.base, &state.q, &state.v, &mut kin);
    let (mut m, mut bias, mut g) = ([[0.0; MAX_NV]; MAX_NV], [0.0; MAX_NV], [0.0; MAX_NV]);
    assemble(&model.tree, &kin, model.gravity, &mut m, &mut bias, &mut g);
    let arm = model.layout.arm;
    let active = match &model.controller {
        ArmController::Osc(o) => o.active,
        ArmController::JointPd(_) => std::array::from_fn(|j| j + 1 < arm.count),
    };
    let body = model.tool_dyn_body;
    let tip = kin.pose[body].transform_point(model.tool.tip);
    let ts = TaskSpace::at(&model.tree, &kin, &m, body, tip, arm, &active);
    let inv = axis.dot(ts.lambda_inv * axis);
    let scale = ts.lambda_inv.x_axis.x + ts.lambda_inv.y_axis.y + ts.lambda_inv.z_axis.z;
    (
        (inv > 1e-6 * scale).then(|| ts.mass_along(axis)),
        ts.lambda.transpose().to_cols_array_2d(),
    )
}
