//! What a run found, for people (`Display`) and programs (JSON).

use serde::Serialize;

use super::coring::{CoreQuality, CoringSummary};
use super::run_watch::RunWatch;
use crate::math::{DVec3, Pose};
use crate::model::Model;
use crate::sim::{Event, State};

/// One event of the run (see `sim::Events` for the vocabulary).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct EventSummary {
    /// s.
    pub time_s: f64,
    pub tick: u64,
    /// The wheel it happened at.
    pub wheel: String,
    /// Sum of the applied external forces at that tick, N, world.
    pub applied_force_n: [f64; 3],
    /// Its magnitude, N.
    pub applied_force_magnitude_n: f64,
    /// Magnitude of the rock's push on the tool at that tick, N: the load the tool was pressing with
    /// (the preload, or what of it the rover could react) — not an applied force, so not in
    /// `applied_force_n`. `null` without a rock body.
    pub tool_force_n: Option<f64>,
}

impl EventSummary {
    fn new(e: &Event, model: &Model, tool_force_n: Option<f64>) -> Self {
        Self {
            time_s: e.tick as f64 * model.dt_s,
            tick: e.tick,
            wheel: model.layout.wheel_names[e.wheel].clone(),
            applied_force_n: e.applied_force_n.to_array(),
            applied_force_magnitude_n: e.applied_force_n.length(),
            tool_force_n: model.rock.as_ref().and(tool_force_n),
        }
    }
}

/// The first break-away, slip and tip of a run (null when it did not happen).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Events {
    /// First tick a wheel contact left stick (partial slip; the rover may still hold).
    pub breakaway: Option<EventSummary>,
    /// First tick a wheel's accumulated sliding passed `slip_threshold_m`: the rover moved.
    pub slip: Option<EventSummary>,
    /// First tick a wheel left the ground: the rover tips.
    pub tip: Option<EventSummary>,
}

/// The first joint limit met (`sim::Events::limit`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct LimitSummary {
    /// s.
    pub time_s: f64,
    pub tick: u64,
    /// The joint (Rocky 8: `differential`, `bogie_l`, …, `joint1` … `joint5`).
    pub joint: String,
    /// `stop`, `rate limit` or `torque limit`.
    pub limit: &'static str,
}

/// The outcome of a run.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub scenario: String,
    /// kg.
    pub mass_kg: f64,
    /// m/s².
    pub gravity_mps2: f64,
    /// m·g, N.
    pub weight_n: f64,
    /// Normal load per wheel at the end, N, in `wheels` order.
    pub wheel_normal_n: Vec<f64>,
    pub wheels: Vec<String>,
    /// Sum of ground reaction forces (of the ground on the wheels) at the last tick, N, world.
    pub grf_sum_n: [f64; 3],
    /// Mean of that sum over the run's last `end_mean_s`, N, world.
    pub grf_sum_end_mean_n: [f64; 3],
    /// The span of that mean, s: [`super::run_watch::END_MEAN_S`], or the whole run if shorter.
    pub end_mean_s: f64,
    /// Chassis centre-of-mass speed at the last tick, m/s: above [`MOVING_MPS`] the end-of-run loads
    /// are those of a moving rover, and the console says so.
    pub chassis_speed_mps: f64,
    /// Chassis yaw rate (angular velocity about the world vertical) at the last tick, rad/s.
    pub yaw_rate_radps: f64,
    /// Whether a wheel slid more than the slip threshold (`events.slip` is set).
    pub slipped: bool,
    /// Whether a wheel left the ground (`events.tip` is set).
    pub tipped: bool,
    /// The slip threshold, m.
    pub slip_threshold_m: f64,
    pub events: Events,
    /// Distance each wheel slid, m.
    pub wheel_slid_m: Vec<f64>,
    /// Chassis displacement from its start, m, world.
    pub chassis_displacement_m: [f64; 3],
    /// Sum of applied external forces at the end, N, world.
    pub applied_force_n: [f64; 3],
    /// Force the tool exerts on the arm at its mount at the end, N, world.
    pub tool_mount_force_n: [f64; 3],
    pub ticks: u64,
    /// s.
    pub sim_time_s: f64,
    /// s.
    pub wall_s: f64,
    /// Simulated seconds per wall second.
    pub realtime_factor: f64,
    /// The diagnosis if the run diverged.
    pub diverged: Option<String>,
    /// The likeliest cause of the divergence, with the quantity that names it (`runtime::likely_cause`).
    pub divergence_cause: Option<String>,
    /// Whether a signal (SIGINT, SIGTERM) stopped the run before its end; `ticks` says where.
    pub interrupted: bool,
    /// The first joint stop, rate or torque limit met (`null`: none; never silent).
    pub limit: Option<LimitSummary>,
    /// The coring verdict (`null` for a run that does not core).
    pub coring: Option<CoringSummary>,
    /// The tool tip relative to its hole while coring (`null` for a run that does not core).
    pub core_quality: Option<CoreQuality>,
    /// The sampling operation's phases (absent for a run without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operation: Option<super::operation::OperationSummary>,
    /// Start lateness of the paced ticks (`--realtime`, `--window`); null for a free-running run.
    pub pacing: Option<super::pacing::PacingReport>,
    /// Frames a paced run did not hand to a renderer that was still busy (ticks are never held back
    /// for frames).
    pub frames_dropped: u64,
    /// `--cpu`: whether the physics thread was pinned, or why not.
    pub cpu_pinning: Option<String>,
    /// `--rt`: the physics thread's scheduling, or why it stayed at normal priority.
    pub rt_priority: Option<String>,
    /// The haptic device's figures (`--device`).
    pub device: Option<super::DeviceReport>,
}

impl Summary {
    /// The summary of `state` after a run that started with the chassis at `start`, with what `loads`
    /// saw over the run (the tool's loads at its events, the ground reaction at the end).
    pub fn new(
        model: &Model,
        start: &Pose,
        state: &State,
        loads: &RunWatch,
        wall_s: f64,
        diverged: Option<String>,
    ) -> Self {
        let s = &state.snapshot;
        let sim_time_s = state.time_s(model);
        let (grf_sum_end_mean_n, end_mean_s) = loads.end_mean(model.dt_s);
        let event = |e: &Option<Event>, tool: Option<f64>| {
            e.as_ref().map(|e| EventSummary::new(e, model, tool))
        };
        Self {
            scenario: model.name.clone(),
            mass_kg: model.mass_kg(),
            gravity_mps2: model.gravity.length(),
            weight_n: model.weight_n(),
            wheel_normal_n: s.wheels.iter().map(|w| w.normal_n).collect(),
            wheels: model.layout.wheel_names.clone(),
            grf_sum_n: s.grf_sum().to_array(),
            grf_sum_end_mean_n,
            end_mean_s,
            chassis_speed_mps: s.chassis_velocity.length(),
            yaw_rate_radps: s.chassis_angular_velocity.z,
            slipped: state.events.slip.is_some(),
            tipped: state.events.tip.is_some(),
            slip_threshold_m: model.slip_threshold_m,
            events: Events {
                breakaway: event(&state.events.breakaway, loads.breakaway),
                slip: event(&state.events.slip, loads.slip),
                tip: event(&state.events.tip, loads.tip),
            },
            wheel_slid_m: state.friction.iter().map(|f| f.slid_m).collect(),
            chassis_displacement_m: (state.base.position - start.position).to_array(),
            applied_force_n: s.applied_force_sum().to_array(),
            tool_mount_force_n: s.tool_mount_wrench.force.to_array(),
            ticks: state.tick,
            sim_time_s,
            wall_s,
            realtime_factor: if wall_s > 0.0 {
                sim_time_s / wall_s
            } else {
                f64::INFINITY
            },
            diverged,
            divergence_cause: None,
            interrupted: false,
            limit: state.events.limit.map(|e| LimitSummary {
                time_s: e.tick as f64 * model.dt_s,
                tick: e.tick,
                joint: model.layout.joint_names[e.joint].clone(),
                limit: e.kind.name(),
            }),
            coring: None,
            core_quality: None,
            operation: None,
            pacing: None,
            frames_dropped: 0,
            cpu_pinning: None,
            rt_priority: None,
            device: None,
        }
    }

    /// Adds a coring run's verdict and figures.
    pub fn add_coring(&mut self, (coring, quality): (CoringSummary, CoreQuality)) {
        self.coring = Some(coring);
        self.core_quality = Some(quality);
    }
}

/// Chassis speed above which a run's end is reported as still moving, m/s (1 mm/s: a settled rover
/// on the bundled ground creeps at µm/s).
pub const MOVING_MPS: f64 = 1e-3;
/// Yaw rate above which a run's end is reported as still moving, rad/s.
pub const MOVING_RADPS: f64 = 1e-3;

fn norm(v: [f64; 3]) -> f64 {
    DVec3::from_array(v).length()
}

impl std::fmt::Display for Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "{}", self.scenario)?;
        writeln!(
            f,
            "  mass {:.2} kg, g = {:.3} m/s², weight m·g = {:.2} N",
            self.mass_kg, self.gravity_mps2, self.weight_n
        )?;
        writeln!(
            f,
            "  ground reaction forces at t = {:.3} s:",
            self.sim_time_s
        )?;
        writeln!(f, "    wheel   normal (N)   share    slid (mm)")?;
        let total: f64 = self.wheel_normal_n.iter().sum();
        for i in 0..self.wheels.len() {
            writeln!(
                f,
                "    {:<5} {:>10.2}   {:>5.1} %  {:>9.3}",
                self.wheels[i],
                self.wheel_normal_n[i],
                100.0 * self.wheel_normal_n[i] / total.max(1e-12),
                1e3 * self.wheel_slid_m[i]
            )?;
        }
        for (label, [x, y, z]) in [
            (
                format!("mean over the last {:.3} s", self.end_mean_s),
                self.grf_sum_end_mean_n,
            ),
            ("at the last tick".to_string(), self.grf_sum_n),
        ] {
            write!(f, "  GRF sum {label} ({x:.2}, {y:.2}, {z:.2}) N")?;
            if self.weight_n > 0.0 {
                write!(f, "; vertical {:.3} % of m·g", 100.0 * z / self.weight_n)?;
            }
            writeln!(f)?;
        }
        if self.chassis_speed_mps > MOVING_MPS || self.yaw_rate_radps.abs() > MOVING_RADPS {
            writeln!(
                f,
                "  still moving at the end: chassis {:.3} m/s, yaw rate {:+.3} rad/s (the loads above \
                 are a moving rover's)",
                self.chassis_speed_mps, self.yaw_rate_radps
            )?;
        }
        let [ax, ay, az] = self.applied_force_n;
        if ax != 0.0 || ay != 0.0 || az != 0.0 {
            writeln!(
                f,
                "  applied force ({ax:.2}, {ay:.2}, {az:.2}) N, |F| = {:.2} N",
                norm(self.applied_force_n)
            )?;
        }
        let d = self.chassis_displacement_m;
        writeln!(
            f,
            "  chassis moved ({:.3}, {:.3}, {:.3}) mm",
            1e3 * d[0],
            1e3 * d[1],
            1e3 * d[2]
        )?;
        let verdict = match (&self.events.slip, &self.events.tip) {
            (None, None) => "holds (no slip, no tip)",
            (Some(s), Some(t)) if t.tick < s.tick => "TIPPED, then slipped",
            (Some(_), Some(_)) => "SLIPPED, then tipped",
            (Some(_), None) => "SLIPPED",
            (None, Some(_)) => "TIPPED",
        };
        writeln!(f, "  verdict: {verdict}")?;
        writeln!(
            f,
            "  events (|F| = the applied force at that tick; tool = the rock's push on the tool):"
        )?;
        let rows = [
            (
                "first break-away",
                &self.events.breakaway,
                "a wheel left stick (partial slip; the rover can still hold)".to_string(),
            ),
            (
                "slip",
                &self.events.slip,
                format!(
                    "a wheel slid past {:.1} mm: the rover moved",
                    1e3 * self.slip_threshold_m
                ),
            ),
            (
                "tip",
                &self.events.tip,
                if self.weight_n > 0.0 {
                    "a wheel left the ground: the rover tips"
                } else {
                    "a wheel left the ground (no gravity holds it down)"
                }
                .to_string(),
            ),
        ];
        for (name, event, meaning) in rows {
            match event {
                Some(e) => writeln!(
                    f,
                    "    {name:<16}  t = {:.3} s  wheel {:<2}  |F| = {:>7.2} N{}   {meaning}",
                    e.time_s,
                    e.wheel,
                    e.applied_force_magnitude_n,
                    e.tool_force_n
                        .map_or(String::new(), |t| format!("  tool {t:>7.2} N"))
                )?,
                None => writeln!(f, "    {name:<16}  none")?,
            }
        }
        match &self.limit {
            Some(l) => writeln!(
                f,
                "    {:<16}  t = {:.3} s  {} at its {}",
                "limit", l.time_s, l.joint, l.limit
            )?,
            None => writeln!(f, "    {:<16}  none", "limit")?,
        }
        if let (Some(c), Some(q)) = (&self.coring, &self.core_quality) {
            super::coring_text::write(f, c, q)?;
        }
        if let Some(o) = &self.operation {
            o.write(f)?;
        }
        if let Some(d) = &self.diverged {
            writeln!(f, "  DIVERGED: {d}")?;
            if let Some(c) = &self.divergence_cause {
                writeln!(f, "  likely cause: {c}")?;
            }
        }
        if self.interrupted {
            writeln!(f, "  INTERRUPTED at t = {:.3} s", self.sim_time_s)?;
        }
        if let Some(p) = &self.pacing {
            writeln!(f, "  {}", p.line())?;
        }
        for p in self.cpu_pinning.iter().chain(&self.rt_priority) {
            writeln!(f, "  physics thread {p}")?;
        }
        if let Some(d) = &self.device {
            writeln!(
                f,
                "  device: coupled {} ticks; peak force on the rover {:.2} N ({} ticks clipped to its bound), on the device {:.2} N ({} ticks at its limit)",
                d.coupled_ticks,
                d.peak_rover_force_n,
                d.rover_clipped_ticks,
                d.peak_device_force_n,
                d.saturated_ticks
            )?;
            if let Some(l) = &d.link {
                writeln!(
                    f,
                    "  device link: {} datagrams, {} accepted, dropped {} short / {} wrong magic / {} malformed / {} stale; {} timeouts; {} replies",
                    l.received,
                    l.accepted,
                    l.short,
                    l.wrong_magic,
                    l.malformed,
                    l.stale,
                    l.timeouts,
                    l.replies
                )?;
            }
        }
        if self.frames_dropped > 0 {
            writeln!(
                f,
                "  {} frames dropped: the renderer fell behind the paced physics",
                self.frames_dropped
            )?;
        }
        write!(
            f,
            "  {} ticks in {:.3} s wall ({:.1}× real time)",
            self.ticks, self.wall_s, self.realtime_factor
        )
    }
}
