//! The operation in the summary JSON (`operation.phases[i].{name, start_s, end_s, verdict, reason, …}`)
//! and as the timeline `coresim run` prints.

use serde::Serialize;

use crate::runtime::CoreQuality;

/// How a phase, or the whole operation, went.
#[derive(Clone, Copy, Debug, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum PhaseVerdict {
    /// Done, nothing lost.
    Held,
    /// Failed: the operation stopped here.
    Failed,
    /// The run ended before the phase did.
    Unfinished,
}

/// Why a phase failed.
#[derive(Clone, Copy, Debug, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Reason {
    /// A wheel left the ground.
    Tip,
    /// The bit left its hole with the rover slipping.
    Slip,
    /// The bit left its hole with a joint at a stop, its rate limit or its torque limit.
    Limit,
    /// The bit left its hole or came off the rock, neither slip nor limit to blame.
    LostContact,
    /// The hole was short of the phase's depth at its end.
    ShortOfDepth,
    /// The tip ended the phase farther than `TARGET_TOLERANCE_M` from its target.
    OffTarget,
}

impl Reason {
    pub fn key(self) -> &'static str {
        match self {
            Reason::Tip => "tip",
            Reason::Slip => "slip",
            Reason::Limit => "limit",
            Reason::LostContact => "lost_contact",
            Reason::ShortOfDepth => "short_of_depth",
            Reason::OffTarget => "off_target",
        }
    }
}

/// Means over a phase's quasi-static part (its last quarter), world frame.
#[derive(Clone, Copy, Debug, Default, Serialize, PartialEq)]
pub struct PhaseLoads {
    /// Sum of the ground reaction forces, N.
    pub grf_sum_n: [f64; 3],
    /// Force of the rock on the tool (the contact), N.
    pub rock_force_n: [f64; 3],
    /// Sum of the loads the phase applies (the tool's on the arm, the container's), N.
    pub applied_force_n: [f64; 3],
    /// The 6-axis sensor at the tool mount: force the tool exerts on the arm, N.
    pub sensor_force_n: [f64; 3],
    /// The same sensor's torque about the mount, N·m.
    pub sensor_torque_nm: [f64; 3],
    /// The ground's moment on the rover about the vertical through the core site (the rover's
    /// origin without one), N·m.
    pub ground_yaw_moment_nm: f64,
    /// |ΣGRF + rock + applied + m·g| / (m·g): the external forces' balance, dimensionless (`null`
    /// without gravity).
    pub balance_error: Option<f64>,
    /// Ticks averaged.
    pub ticks: u64,
}

/// One phase that ran.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PhaseSummary {
    pub name: &'static str,
    /// s.
    pub start_s: f64,
    /// When it ended: its planned end, or when it failed or the run ended, s.
    pub end_s: f64,
    /// Its planned end, s.
    pub planned_end_s: f64,
    pub verdict: PhaseVerdict,
    /// Why it failed (`null` otherwise).
    pub reason: Option<Reason>,
    /// What exactly, for people.
    pub detail: String,
    /// The least normal load on any wheel during the phase, N, and which wheel.
    pub least_wheel_load_n: f64,
    pub least_wheel: String,
    /// Peak over the phase and the wheels of |tangential force| / traction limit (1: at break-away).
    pub peak_traction_use: f64,
    /// What happened, with times.
    pub events: Vec<String>,
    pub loads: PhaseLoads,
    /// The hole's depth at the phase's end, m (`null` before the hole).
    pub depth_m: Option<f64>,
    /// The tip relative to the hole while in it (the hole phases; `null` otherwise).
    pub core_quality: Option<CoreQuality>,
}

/// `operation` in the summary JSON.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct OperationSummary {
    /// Held (every phase done), failed (one failed: `failed_phase`, `reason`) or unfinished.
    pub verdict: PhaseVerdict,
    pub failed_phase: Option<&'static str>,
    pub reason: Option<Reason>,
    /// The phases that ran, in order (the failed one last).
    pub phases: Vec<PhaseSummary>,
    /// The phases that did not run.
    pub not_run: Vec<&'static str>,
    /// The hole's depth, m.
    pub depth_m: f64,
}

impl OperationSummary {
    /// The timeline, one line per phase and its figures, for the run's console summary.
    pub fn write(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let head = match self.verdict {
            PhaseVerdict::Held => "DONE, every phase held".to_string(),
            PhaseVerdict::Failed => format!(
                "STOPPED in {} ({})",
                self.failed_phase.unwrap_or(""),
                self.reason.map_or("", Reason::key)
            ),
            PhaseVerdict::Unfinished => "UNFINISHED: the run ended first".to_string(),
        };
        writeln!(
            f,
            "  operation: {head}; hole {:.1} mm deep",
            1e3 * self.depth_m
        )?;
        writeln!(
            f,
            "    phase              start     end  verdict  least wheel   traction   balance  depth"
        )?;
        for p in &self.phases {
            let verdict = match p.verdict {
                PhaseVerdict::Held => "held",
                PhaseVerdict::Failed => "FAILED",
                PhaseVerdict::Unfinished => "unfin.",
            };
            writeln!(
                f,
                "    {:<17} {:>6.2} {:>7.2}  {:<7} {:>6.1} N {:<3} {:>7.0} % {:>9} {}",
                p.name,
                p.start_s,
                p.end_s,
                verdict,
                p.least_wheel_load_n,
                p.least_wheel,
                100.0 * p.peak_traction_use,
                p.loads
                    .balance_error
                    .map_or("-".to_string(), |b| format!("{:.2} %", 100.0 * b)),
                p.depth_m
                    .map_or("-".to_string(), |d| format!("{:.1} mm", 1e3 * d)),
            )?;
            let l = &p.loads;
            let [sx, sy, sz] = l.sensor_force_n;
            writeln!(
                f,
                "      sensor ({sx:.1}, {sy:.1}, {sz:.1}) N, rock |F| {:.1} N, applied |F| {:.1} N, \
                 ground yaw moment {:.2} N·m",
                norm(l.rock_force_n),
                norm(l.applied_force_n),
                l.ground_yaw_moment_nm
            )?;
            if let Some(q) = &p.core_quality {
                writeln!(
                    f,
                    "      in the hole: drift peak {:.3} mm, tilt peak {:.4} rad",
                    1e3 * q.lateral_drift_peak_m,
                    q.tilt_peak_rad
                )?;
            }
            for e in &p.events {
                writeln!(f, "      {e}")?;
            }
            if p.verdict != PhaseVerdict::Held {
                writeln!(f, "      {}", p.detail)?;
            }
        }
        if !self.not_run.is_empty() {
            writeln!(f, "    not run: {}", self.not_run.join(", "))?;
        }
        Ok(())
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
