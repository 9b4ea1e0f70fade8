//! What a run found, for people (`Display`) and programs (JSON).

use serde::Serialize;

use crate::model::Model;
use crate::sim::State;
use crate::sim::snapshot::{WHEEL_COUNT, WHEEL_NAMES};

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
    pub wheel_normal_n: [f64; WHEEL_COUNT],
    pub wheels: [&'static str; WHEEL_COUNT],
    /// Sum of ground reaction forces at the end, N, world.
    pub grf_sum_n: [f64; 3],
    /// Whether any wheel slid more than the slip threshold.
    pub slipped: bool,
    /// When it did, s.
    pub slip_time_s: Option<f64>,
    /// Sum of applied forces at that moment, N.
    pub slip_applied_force_n: Option<[f64; 3]>,
    /// When a wheel first left the ground (the rover tipping), s, and which.
    pub lift_time_s: Option<f64>,
    pub lifted_wheel: Option<&'static str>,
    /// Distance each wheel slid, m.
    pub wheel_slid_m: [f64; WHEEL_COUNT],
    /// Chassis displacement from its initial position, m, world.
    pub chassis_displacement_m: [f64; 3],
    /// Sum of applied external forces at the end, N.
    pub applied_force_n: [f64; 3],
    /// Force the tool exerts on the arm at its mount at the end, N.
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
}

impl Summary {
    pub fn new(model: &Model, state: &State, wall_s: f64, diverged: Option<String>) -> Self {
        let s = &state.snapshot;
        let grf = s.wheels.iter().map(|w| w.force).sum::<glam::DVec3>();
        let applied = s.applied[..s.applied_count]
            .iter()
            .map(|a| a.wrench.force)
            .sum::<glam::DVec3>();
        let sim_time_s = state.time_s(model);
        Self {
            scenario: model.name.clone(),
            mass_kg: model.mass_kg(),
            gravity_mps2: model.gravity.length(),
            weight_n: model.weight_n(),
            wheel_normal_n: s.wheels.map(|w| w.normal_n),
            wheels: WHEEL_NAMES,
            grf_sum_n: grf.to_array(),
            slipped: state.slip_tick.is_some(),
            slip_time_s: state.slip_tick.map(|t| t as f64 * model.dt_s),
            slip_applied_force_n: state
                .slip_tick
                .map(|_| state.slip_applied_force_n.to_array()),
            lift_time_s: state.lift.map(|(t, _)| t as f64 * model.dt_s),
            lifted_wheel: state.lift.map(|(_, w)| WHEEL_NAMES[w]),
            wheel_slid_m: state.friction.map(|f| f.slid_m),
            chassis_displacement_m: (state.base.position - model.initial_base.position).to_array(),
            applied_force_n: applied.to_array(),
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
        }
    }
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
        for i in 0..WHEEL_COUNT {
            writeln!(
                f,
                "    {:<5} {:>10.2}   {:>5.1} %  {:>9.3}",
                self.wheels[i],
                self.wheel_normal_n[i],
                100.0 * self.wheel_normal_n[i] / total.max(1e-12),
                1e3 * self.wheel_slid_m[i]
            )?;
        }
        let [x, y, z] = self.grf_sum_n;
        write!(f, "  GRF sum ({x:.2}, {y:.2}, {z:.2}) N")?;
        if self.weight_n > 0.0 {
            write!(f, "; vertical {:.3} % of m·g", 100.0 * z / self.weight_n)?;
        }
        writeln!(f)?;
        let [ax, ay, az] = self.applied_force_n;
        if ax != 0.0 || ay != 0.0 || az != 0.0 {
            writeln!(f, "  applied force ({ax:.2}, {ay:.2}, {az:.2}) N")?;
        }
        let d = self.chassis_displacement_m;
        writeln!(
            f,
            "  chassis moved ({:.3}, {:.3}, {:.3}) mm",
            1e3 * d[0],
            1e3 * d[1],
            1e3 * d[2]
        )?;
        match self.slip_time_s {
            Some(t) => {
                let applied = self
                    .slip_applied_force_n
                    .map_or(0.0, |[x, y, z]| (x * x + y * y + z * z).sqrt());
                writeln!(
                    f,
                    "  SLIPPED at t = {t:.3} s: a wheel had slid past the slip threshold, with {applied:.1} N applied"
                )?
            }
            None => writeln!(f, "  no slip")?,
        }
        if let (Some(t), Some(w)) = (self.lift_time_s, self.lifted_wheel) {
            let why = if self.weight_n > 0.0 {
                "the rover tips"
            } else {
                "no gravity holds it down"
            };
            writeln!(f, "  WHEEL OFF THE GROUND: {w} at t = {t:.3} s ({why})")?;
        }
        if let Some(d) = &self.diverged {
            writeln!(f, "  DIVERGED: {d}")?;
        }
        write!(
            f,
            "  {} ticks in {:.3} s wall ({:.1}× real time)",
            self.ticks, self.wall_s, self.realtime_factor
        )
    }
}
