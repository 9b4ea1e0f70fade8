//! Watching the operation tick by tick, phase by phase. Per phase: the least wheel load, the peak
//! traction use, the first slip, the means of its quasi-static part (the ground's, the rock's, the
//! applied loads, the 6-axis sensor, the ground's yaw moment, the external forces' balance), its
//! verdict. While the bit is in the hole (percussion start, coring, break-off) the hole is watched as
//! the coring verdict watches it ([`crate::runtime::CoringMonitor`]: the same clearance, tilt and
//! lost-contact limits) and the depth advances at the phase's rate of penetration while the bit is
//! pressed on with at least half the preload. A phase fails on a tip, on losing its hole, on ending
//! short of its depth, or on ending with the tip more than `TARGET_TOLERANCE_M` from its target (across
//! the axis where it presses); the first failure stops the operation. Nothing allocates per tick: the
//! per-phase records are made once, events are kept as times and indices and worded in the report.

use super::plan::{Kind, Phase, Plan};
use super::report::{OperationSummary, PhaseLoads, PhaseSummary, PhaseVerdict, Reason};
use super::{QUASI_STATIC_FROM, TARGET_TOLERANCE_M};
use crate::control::ArmController;
use crate::math::DVec3;
use crate::model::{Model, PRESS_ON_S};
use crate::runtime::CoreQuality;
use crate::runtime::coring::{HOLE_CLEARANCE_M, HOLE_TILT_RAD, LOST_TICKS};
use crate::sim::State;

/// Why and where a phase failed (worded in the report).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Failure {
    Tip {
        wheel: usize,
    },
    Hole {
        drift_m: f64,
        tilt_rad: f64,
        off_rock: bool,
        slip_wheel: Option<usize>,
        limit: Option<usize>,
    },
    Depth {
        depth_m: f64,
        target_m: f64,
    },
    Target {
        miss_m: f64,
    },
}

/// One phase's record. Sums are over its quasi-static part (`qs` ticks) or its ticks in the hole
/// (`hole_n`).
#[derive(Clone, Copy, Debug)]
struct Watch {
    /// It has had a tick.
    started: bool,
    /// Its last tick, s.
    end_s: f64,
    /// When (s), why and how it failed.
    failure: Option<(f64, Reason, Failure)>,
    /// Least wheel normal load, N, and its wheel.
    least_n: f64,
    least_wheel: usize,
    /// Peak |tangential| / traction limit over its wheels, dimensionless.
    peak_use: f64,
    /// The run's slip event, if it fell in this phase: s, wheel.
    slip: Option<(f64, usize)>,
    /// When the hole was taken, s.
    contact_s: Option<f64>,
    /// When the phase's depth was reached, s.
    depth_s: Option<f64>,
    /// The hole's depth at its end, m.
    depth_end: Option<f64>,
    qs: u64,
    /// Sums of ΣGRF, the rock's force, the applied loads, the sensor's force (N) and torque (N·m).
    grf: DVec3,
    rock: DVec3,
    applied: DVec3,
    sensor_f: DVec3,
    sensor_t: DVec3,
    /// Sum of the ground's yaw moment about the site, N·m.
    yaw: f64,
    /// Sum of ΣGRF + rock + applied + m·g, N.
    residual: DVec3,
    hole_n: f64,
    /// Sums of the squared drift (m²) and tilt (rad²); their peaks, m and rad.
    drift2: f64,
    drift_peak: f64,
    tilt2: f64,
    tilt_peak: f64,
}

impl Watch {
    const NEW: Watch = Watch {
        started: false,
        end_s: 0.0,
        failure: None,
        least_n: f64::INFINITY,
        least_wheel: 0,
        peak_use: 0.0,
        slip: None,
        contact_s: None,
        depth_s: None,
        depth_end: None,
        qs: 0,
        grf: DVec3::ZERO,
        rock: DVec3::ZERO,
        applied: DVec3::ZERO,
        sensor_f: DVec3::ZERO,
        sensor_t: DVec3::ZERO,
        yaw: 0.0,
        residual: DVec3::ZERO,
        hole_n: 0.0,
        drift2: 0.0,
        drift_peak: 0.0,
        tilt2: 0.0,
        tilt_peak: 0.0,
    };
}

/// Watches a run's operation.
#[derive(Clone, Debug)]
pub struct OperationMonitor {
    phases: Vec<Phase>,
    /// One record per phase, made once.
    watch: Vec<Watch>,
    /// The tool's preload, N.
    preload_n: f64,
    /// The core site (m) and axis, world.
    site: Option<(DVec3, DVec3)>,
    /// The hole: the tip and axis once pressed on, world.
    hole: Option<(DVec3, DVec3)>,
    /// When the first hole phase starts pressing, s.
    press_s: f64,
    /// The hole's depth, m.
    depth_m: f64,
    /// Ticks in a row off the rock while in the hole.
    lost_ticks: u32,
    /// The first arm joint at a limit while in the hole.
    limit: Option<usize>,
    /// The run's slip event has been given to a phase.
    slip_seen: bool,
    /// The phase going on, and the one that failed.
    current: Option<usize>,
    failed: Option<usize>,
}

impl OperationMonitor {
    pub fn new(plan: &Plan) -> Self {
        Self {
            phases: plan.phases.clone(),
            watch: vec![Watch::NEW; plan.phases.len()],
            preload_n: plan.preload_n,
            site: plan.site_world,
            hole: None,
            press_s: plan
                .phases
                .iter()
                .find(|p| p.in_hole())
                .map_or(0.0, |p| p.start_s),
            depth_m: 0.0,
            lost_ticks: 0,
            limit: None,
            slip_seen: false,
            current: None,
            failed: None,
        }
    }

    /// Whether a phase has failed: the operation (and the run) stops.
    pub fn stopped(&self) -> bool {
        self.failed.is_some()
    }

    /// Takes in the tick `state` has just published.
    pub fn observe(&mut self, model: &Model, state: &State) {
        if self.failed.is_some() {
            return;
        }
        let t = state.snapshot.time_s;
        let now = self
            .phases
            .iter()
            .position(|p| p.start_s <= t && t < p.end_s);
        if now != self.current {
            if let Some(i) = self.current {
                self.close(model, state, i);
                if self.failed.is_some() {
                    return;
                }
            }
            self.current = now;
        }
        let Some(i) = now else {
            return;
        };
        self.watch[i].started = true;
        self.watch[i].end_s = t;
        if let Some(failure) = self.tick(model, state, i) {
            self.fail(i, t, failure);
        }
    }

    fn fail(&mut self, i: usize, t: f64, (reason, what): (Reason, Failure)) {
        self.watch[i].failure = Some((t, reason, what));
        self.watch[i].end_s = t;
        self.failed = Some(i);
    }

    /// One tick of phase `i`: its figures, and a failure if it failed.
    fn tick(&mut self, model: &Model, state: &State, i: usize) -> Option<(Reason, Failure)> {
        let snap = &state.snapshot;
        let t = snap.time_s;
        let phase = self.phases[i];
        let w = &mut self.watch[i];
        for (k, wheel) in snap.wheels.iter().enumerate() {
            if wheel.normal_n < w.least_n {
                (w.least_n, w.least_wheel) = (wheel.normal_n, k);
            }
            let tangential = (wheel.force - wheel.normal * wheel.normal_n).length();
            if wheel.traction_limit_n > 0.0 {
                w.peak_use = w.peak_use.max(tangential / wheel.traction_limit_n);
            }
        }
        if let Some(e) = state.events.slip
            && !self.slip_seen
        {
            self.slip_seen = true;
            w.slip = Some((e.tick as f64 * model.dt_s, e.wheel));
        }
        if let Some(e) = state.events.tip {
            return Some((Reason::Tip, Failure::Tip { wheel: e.wheel }));
        }
        if t >= phase.start_s + QUASI_STATIC_FROM * (phase.end_s - phase.start_s) {
            let grf = snap.grf_sum();
            let applied = snap.applied_force_sum();
            let origin = self.site.map_or(state.base.position, |s| s.0);
            w.qs += 1;
            w.grf += grf;
            w.rock += snap.rock.force;
            w.applied += applied;
            w.sensor_f += snap.tool_mount_wrench.force;
            w.sensor_t += snap.tool_mount_wrench.torque;
            w.yaw += snap
                .wheels
                .iter()
                .map(|c| (c.point - origin).cross(c.force).z)
                .sum::<f64>();
            w.residual += grf + snap.rock.force + applied + model.gravity * model.mass_kg();
        }
        if !phase.in_hole() {
            return None;
        }
        if self.limit.is_none() {
            self.limit = limit_now(model, state);
        }
        let touching = snap.rock.in_contact && snap.rock.normal_n > 0.0;
        if self.hole.is_none() {
            if t < self.press_s + PRESS_ON_S || !touching {
                return None;
            }
            self.hole = Some((snap.tool_tip, snap.tool_axis));
            w.contact_s = Some(t);
        }
        let (hole, axis) = self.hole?;
        let d = snap.tool_tip - hole;
        let drift = (d - axis * d.dot(axis)).length();
        let tilt = snap.tool_axis.angle_between(axis);
        self.lost_ticks = if touching { 0 } else { self.lost_ticks + 1 };
        let off_rock = self.lost_ticks >= LOST_TICKS;
        if drift > HOLE_CLEARANCE_M || tilt > HOLE_TILT_RAD || off_rock {
            let slip_wheel = state.events.slip.map(|e| e.wheel);
            let reason = match (self.limit, slip_wheel) {
                (Some(_), _) => Reason::Limit,
                (None, Some(_)) => Reason::Slip,
                (None, None) => Reason::LostContact,
            };
            return Some((
                reason,
                Failure::Hole {
                    drift_m: drift,
                    tilt_rad: tilt,
                    off_rock,
                    slip_wheel,
                    limit: self.limit,
                },
            ));
        }
        w.hole_n += 1.0;
        w.drift2 += drift * drift;
        w.tilt2 += tilt * tilt;
        w.drift_peak = w.drift_peak.max(drift);
        w.tilt_peak = w.tilt_peak.max(tilt);
        if let Some((target, rate)) = phase.drills()
            && touching
            && snap.rock.normal_n >= 0.5 * self.preload_n
            && self.depth_m < target
        {
            self.depth_m = (self.depth_m + rate * model.dt_s).min(target);
            if self.depth_m >= target {
                w.depth_s = Some(t);
            }
        }
        w.depth_end = Some(self.depth_m);
        None
    }

    /// The run has ended with `state`: a phase that reached its end (within a tick) is closed.
    pub fn finish(&mut self, model: &Model, state: &State) {
        if let Some(i) = self.current
            && self.failed.is_none()
            && state.snapshot.time_s + 1.5 * model.dt_s >= self.phases[i].end_s
        {
            self.close(model, state, i);
            self.current = None;
        }
    }

    /// Phase `i` has ended (the run is at its first tick after it): its depth and its target.
    fn close(&mut self, model: &Model, state: &State, i: usize) {
        let phase = self.phases[i];
        let t = phase.end_s;
        if self.hole.is_some() {
            self.watch[i].depth_end = Some(self.depth_m);
        }
        if let Some((target, _)) = phase.drills()
            && self.depth_m < target - 1e-12
        {
            let f = Failure::Depth {
                depth_m: self.depth_m,
                target_m: target,
            };
            return self.fail(i, t, (Reason::ShortOfDepth, f));
        }
        let presses = matches!(phase.kind, Kind::CapRemoval { .. } | Kind::Insert { .. });
        if phase.in_hole() {
            return;
        }
        let ArmController::Osc(osc) = &model.controller else {
            return;
        };
        // The phase's own goal at its end (the next phase's may already differ).
        let goal = osc.goal(&state.base, phase.end_s - model.dt_s);
        let mut miss = state.snapshot.tool_tip - goal.tip;
        if presses {
            miss -= goal.axis * miss.dot(goal.axis);
        }
        if miss.length() > TARGET_TOLERANCE_M {
            let f = Failure::Target {
                miss_m: miss.length(),
            };
            self.fail(i, t, (Reason::OffTarget, f));
        }
    }

    /// The operation's summary for a run of `model` that ended at `end_s` (s).
    pub fn report(&self, model: &Model, end_s: f64) -> OperationSummary {
        let wheels = &model.layout.wheel_names;
        let mut phases = Vec::new();
        let mut not_run = Vec::new();
        for (p, w) in self.phases.iter().zip(&self.watch) {
            if !w.started {
                not_run.push(p.name);
                continue;
            }
            let (verdict, reason, detail) = match w.failure {
                Some((_, r, f)) => (PhaseVerdict::Failed, Some(r), word(model, f)),
                None if end_s < p.end_s => (
                    PhaseVerdict::Unfinished,
                    None,
                    format!("the run ended at {end_s:.3} s, before the phase's end"),
                ),
                None => (PhaseVerdict::Held, None, "held".to_string()),
            };
            let n = (w.qs as f64).max(1.0);
            let mut events = Vec::new();
            if let Some(t) = w.contact_s {
                events.push(format!("{t:.3} s  pressed on: the hole taken"));
            }
            if let Some(t) = w.depth_s {
                events.push(format!("{t:.3} s  depth reached"));
            }
            if let Some((t, k)) = w.slip {
                events.push(format!("{t:.3} s  wheel {} slipped", wheels[k]));
            }
            let hole = p.in_hole() && w.hole_n > 0.0;
            phases.push(PhaseSummary {
                name: p.name,
                start_s: p.start_s,
                end_s: if verdict == PhaseVerdict::Held {
                    p.end_s
                } else {
                    w.end_s.min(p.end_s)
                },
                planned_end_s: p.end_s,
                verdict,
                reason,
                detail,
                least_wheel_load_n: w.least_n,
                least_wheel: wheels[w.least_wheel].clone(),
                peak_traction_use: w.peak_use,
                events,
                loads: PhaseLoads {
                    grf_sum_n: (w.grf / n).to_array(),
                    rock_force_n: (w.rock / n).to_array(),
                    applied_force_n: (w.applied / n).to_array(),
                    sensor_force_n: (w.sensor_f / n).to_array(),
                    sensor_torque_nm: (w.sensor_t / n).to_array(),
                    ground_yaw_moment_nm: w.yaw / n,
                    balance_error: (model.weight_n() > 0.0)
                        .then(|| (w.residual / n).length() / model.weight_n()),
                    ticks: w.qs,
                },
                depth_m: w.depth_end,
                core_quality: hole.then(|| {
                    let m = w.hole_n;
                    CoreQuality {
                        lateral_drift_peak_m: w.drift_peak,
                        lateral_drift_rms_m: (w.drift2 / m).sqrt(),
                        tilt_peak_rad: w.tilt_peak,
                        tilt_rms_rad: (w.tilt2 / m).sqrt(),
                    }
                }),
            });
        }
        let failed = self
            .failed
            .map(|i| (self.phases[i].name, self.watch[i].failure));
        let verdict = match (failed, self.phases.last()) {
            (Some(_), _) => PhaseVerdict::Failed,
            (None, Some(last)) if end_s < last.end_s => PhaseVerdict::Unfinished,
            _ => PhaseVerdict::Held,
        };
        OperationSummary {
            verdict,
            failed_phase: failed.map(|f| f.0),
            reason: failed.and_then(|f| f.1).map(|f| f.1),
            phases,
            not_run,
            depth_m: self.depth_m,
        }
    }
}

/// A failure in words.
fn word(model: &Model, f: Failure) -> String {
    let names = &model.layout;
    match f {
        Failure::Tip { wheel } => format!("wheel {} left the ground", names.wheel_names[wheel]),
        Failure::Hole {
            drift_m,
            tilt_rad,
            off_rock,
            slip_wheel,
            limit,
        } => {
            let lost = if off_rock {
                "the bit came off the rock".to_string()
            } else {
                format!(
                    "the bit left its hole: {:.2} mm across it, {tilt_rad:.3} rad tilt",
                    1e3 * drift_m
                )
            };
            match (limit, slip_wheel) {
                (Some(j), _) => format!("{lost}; {} at a limit", names.joint_names[j]),
                (None, Some(k)) => format!("{lost}; wheel {} slipped", names.wheel_names[k]),
                (None, None) => lost,
            }
        }
        Failure::Depth { depth_m, target_m } => format!(
            "the hole is {:.1} mm deep at the phase's end, short of {:.1} mm",
            1e3 * depth_m,
            1e3 * target_m
        ),
        Failure::Target { miss_m } => format!(
            "the tip ended {:.1} mm from its target (at most {:.1} mm)",
            1e3 * miss_m,
            1e3 * TARGET_TOLERANCE_M
        ),
    }
}

/// The first joint coordinate at a stop or its rate limit, or arm joint at its torque limit, this tick.
fn limit_now(model: &Model, state: &State) -> Option<usize> {
    let snap = &state.snapshot;
    let n = model.layout.joint_names.len();
    (0..n)
        .find(|&j| snap.at_stop[j] || snap.rate_limited[j])
        .or_else(|| {
            let arm = model.layout.arm;
            arm.joints()
                .find(|&j| snap.joint_saturated[j])
                .map(|j| arm.dof(j))
        })
}
