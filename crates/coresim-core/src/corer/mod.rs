//! The three coring-tool models of the paper's section 3, as pure models: parameters, preload and drive
//! in, the load the tool puts on the arm out. No physics-engine types; each sub-steps at its own rate
//! inside a physics tick, is deterministic, and does not allocate after [`Corer::new`].
//!
//! - [`rotary_friction`]: Batako's two-mass stick-slip drill (eqs. 1–2), Honeybee Mini-Corer.
//! - [`rotary_percussive`]: the same with forced impacts (eqs. 7–10).
//! - [`ultrasonic`]: the USDC's horn, free mass and stem (Table 1).
//! - [`mount`]: the testbed's compliant mount between tool and arm (section 6).
//! - [`trace`]: a tool run on its own, with statistics, CSV and plot (`coresim tool`).
//!
//! Parameters and their chosen values are in [`params`].
//!
//! ```
//! use coresim_core::corer::{Corer, ToolSpec, RotaryFrictionParams};
//! let mut tool = Corer::new(&ToolSpec::RotaryFriction(RotaryFrictionParams::default())).unwrap();
//! let load = tool.advance(0.001);
//! assert!((load.axial_force_n - 155.0).abs() < 1e-9); // the preload, felt by the arm
//! ```

pub mod friction_law;
pub mod mount;
pub mod params;
pub mod rotary_friction;
pub mod rotary_percussive;
pub mod trace;
pub mod ultrasonic;
mod validate;

use serde::{Deserialize, Serialize};

use crate::check::{Checker, FieldError};

pub use mount::Mount;
pub use params::{
    DrillParams, Drive, FrictionLawParams, ImpactParams, MotorParams, MountParams,
    RotaryFrictionParams, RotaryPercussiveParams, UltrasonicParams,
};
pub use trace::{
    Quantity, Trace, TraceOptions, TraceSample, TraceStats, trace, trace_with_progress,
};
pub use validate::{
    MAX_HORN_FREQUENCY_HZ, MAX_IMPACTS_PER_REVOLUTION, MAX_PRELOAD_N, MAX_RPM,
    MAX_SUBSTEPS_PER_IMPACT, MIN_SUBSTEP_S,
};

use rotary_friction::{DrillConfig, DrillModel};
use ultrasonic::UltrasonicModel;

/// What a scenario file says about the tool, e.g. `tool: RotaryPercussive((preload_n: 155.0, rpm: 800.0))`.
/// Every field left out takes the paper's value (see [`params`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ToolSpec {
    RotaryFriction(RotaryFrictionParams),
    RotaryPercussive(RotaryPercussiveParams),
    Ultrasonic(UltrasonicParams),
}

/// What errors of [`ToolSpec::validate`] name as the spec's origin.
pub const ORIGIN: &str = "tool spec";

/// Which of the three tools.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ToolKind {
    RotaryFriction,
    RotaryPercussive,
    Ultrasonic,
}

impl ToolKind {
    /// Kebab-case name, as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ToolKind::RotaryFriction => "rotary-friction",
            ToolKind::RotaryPercussive => "rotary-percussive",
            ToolKind::Ultrasonic => "ultrasonic",
        }
    }

    /// The load component the paper plots for this tool (Figs. 4, 6, 7: torque; Fig. 8: force).
    pub fn primary(self) -> Quantity {
        match self {
            ToolKind::Ultrasonic => Quantity::AxialForce,
            _ => Quantity::Torque,
        }
    }

    /// The variant's name in a scenario file (`tool: Some(RotaryPercussive(...))`).
    pub fn scenario_name(self) -> &'static str {
        match self {
            ToolKind::RotaryFriction => "RotaryFriction",
            ToolKind::RotaryPercussive => "RotaryPercussive",
            ToolKind::Ultrasonic => "Ultrasonic",
        }
    }

    /// What [`Corer::events`] counts.
    pub fn event_name(self) -> &'static str {
        match self {
            ToolKind::RotaryFriction => "stick-slip cycles",
            ToolKind::RotaryPercussive => "impacts",
            ToolKind::Ultrasonic => "free-mass hops",
        }
    }
}

impl ToolSpec {
    /// Checks every parameter of a spec given on its own (not from a file: [`ORIGIN`] stands for
    /// one); the error names the field's path from the variant, e.g. `RotaryFriction.rpm`, and the
    /// value.
    pub fn validate(&self) -> Result<(), FieldError> {
        self.check(&Checker::new(ORIGIN))
    }

    /// Checks every parameter of the spec at `c` (`tool` of a scenario, the top of a tool file); the
    /// path goes on through the variant: `tool.RotaryFriction.drill.bit_mass_kg`.
    pub fn check(&self, c: &Checker) -> Result<(), FieldError> {
        let at = c.at(self.kind().scenario_name());
        match self {
            ToolSpec::RotaryFriction(p) => p.check(&at),
            ToolSpec::RotaryPercussive(p) => p.check(&at),
            ToolSpec::Ultrasonic(p) => p.check(&at),
        }
    }

    pub fn kind(&self) -> ToolKind {
        match self {
            ToolSpec::RotaryFriction(_) => ToolKind::RotaryFriction,
            ToolSpec::RotaryPercussive(_) => ToolKind::RotaryPercussive,
            ToolSpec::Ultrasonic(_) => ToolKind::Ultrasonic,
        }
    }

    /// Axial preload, N.
    pub fn preload_n(&self) -> f64 {
        match self {
            ToolSpec::RotaryFriction(p) => p.preload_n,
            ToolSpec::RotaryPercussive(p) => p.preload_n,
            ToolSpec::Ultrasonic(p) => p.preload_n,
        }
    }

    /// The preload, to change it.
    pub fn preload_mut(&mut self) -> &mut f64 {
        match self {
            ToolSpec::RotaryFriction(p) => &mut p.preload_n,
            ToolSpec::RotaryPercussive(p) => &mut p.preload_n,
            ToolSpec::Ultrasonic(p) => &mut p.preload_n,
        }
    }

    /// Stem speed (rev/min) and drill of a rotary tool; `None` for the ultrasonic one.
    pub fn rotary(&self) -> Option<(f64, &DrillParams)> {
        match self {
            ToolSpec::RotaryFriction(p) => Some((p.rpm, &p.drill)),
            ToolSpec::RotaryPercussive(p) => Some((p.rpm, &p.drill)),
            ToolSpec::Ultrasonic(_) => None,
        }
    }

    /// As [`ToolSpec::rotary`], to change them.
    pub fn rotary_mut(&mut self) -> Option<(&mut f64, &mut DrillParams)> {
        match self {
            ToolSpec::RotaryFriction(p) => Some((&mut p.rpm, &mut p.drill)),
            ToolSpec::RotaryPercussive(p) => Some((&mut p.rpm, &mut p.drill)),
            ToolSpec::Ultrasonic(_) => None,
        }
    }

    /// The compliant mount, if any.
    pub fn mount(&self) -> Option<&MountParams> {
        match self {
            ToolSpec::RotaryFriction(p) => p.mount.as_ref(),
            ToolSpec::RotaryPercussive(p) => p.mount.as_ref(),
            ToolSpec::Ultrasonic(p) => p.mount.as_ref(),
        }
    }

    /// The same tool with the mount replaced.
    pub fn with_mount(&self, mount: Option<MountParams>) -> ToolSpec {
        let mut spec = self.clone();
        match &mut spec {
            ToolSpec::RotaryFriction(p) => p.mount = mount,
            ToolSpec::RotaryPercussive(p) => p.mount = mount,
            ToolSpec::Ultrasonic(p) => p.mount = mount,
        }
        spec
    }
}

/// Load the tool puts on the arm, in the tool frame (x = tool axis pointing from arm to rock).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToolLoad {
    /// Axial force on the arm along −x (the preload reaction plus dynamic part), N.
    pub axial_force_n: f64,
    /// Lateral force on the arm (y, z in tool frame), N.
    pub lateral_force_n: [f64; 2],
    /// Torque the arm must supply about the tool axis, N·m (positive in the drive's turning sense).
    pub torque_nm: f64,
}

impl ToolLoad {
    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.axial_force_n.is_finite()
            && self.torque_nm.is_finite()
            && self.lateral_force_n.iter().all(|f| f.is_finite())
    }

    /// `self + w·other`, component by component.
    #[inline]
    fn add_scaled(&mut self, w: f64, other: &ToolLoad) {
        self.axial_force_n += w * other.axial_force_n;
        self.lateral_force_n[0] += w * other.lateral_force_n[0];
        self.lateral_force_n[1] += w * other.lateral_force_n[1];
        self.torque_nm += w * other.torque_nm;
    }
}

#[derive(Clone, Debug)]
enum Model {
    Drill(DrillModel),
    Ultrasonic(UltrasonicModel),
}

/// One coring tool's state. Built once from a [`ToolSpec`]; [`Corer::advance`] moves it one physics tick.
#[derive(Clone, Debug)]
pub struct Corer {
    kind: ToolKind,
    model: Model,
    mount: Option<Mount>,
    /// Time since the start, whole nanoseconds (ticks are rounded to the nanosecond).
    elapsed_ns: u64,
    /// Load on the arm at the current instant (after the mount), for the trapezoidal tick mean.
    now: ToolLoad,
}

impl Corer {
    /// Validates `spec` and builds the tool at rest: preload applied, drive not yet turning (a
    /// constant-speed drive is at speed from the first instant), compliant mount deflected by the preload.
    pub fn new(spec: &ToolSpec) -> Result<Corer, FieldError> {
        spec.validate()?;
        let model =
            match spec {
                ToolSpec::RotaryFriction(p) => Model::Drill(DrillModel::new(
                    DrillConfig::from_params(&p.drill, p.preload_n, p.rpm, None),
                )),
                ToolSpec::RotaryPercussive(p) => Model::Drill(rotary_percussive::model(p)),
                ToolSpec::Ultrasonic(p) => Model::Ultrasonic(UltrasonicModel::new(p)),
            };
        // Before the start the tool presses with its preload and turns nothing.
        let at_rest = ToolLoad {
            axial_force_n: spec.preload_n(),
            ..ToolLoad::default()
        };
        Ok(Corer {
            kind: spec.kind(),
            model,
            mount: spec.mount().map(|m| Mount::new(m, &at_rest)),
            elapsed_ns: 0,
            now: at_rest,
        })
    }

    /// Advance by one physics tick of `dt_s` seconds (e.g. 0.001), sub-stepping internally.
    /// Returns the tick-mean load on the arm (trapezoidal over the sub-steps). Never allocates.
    /// `dt_s` is rounded to whole nanoseconds, the clock's unit; a non-positive `dt_s` does nothing.
    pub fn advance(&mut self, dt_s: f64) -> ToolLoad {
        let dt_ns = (dt_s * 1e9).round();
        if dt_ns.is_nan() || dt_ns < 1.0 {
            return self.now;
        }
        let dt = dt_ns * 1e-9;
        let t0 = self.elapsed_ns as f64 * 1e-9;
        let mut sum = ToolLoad::default();
        let (mount, now) = (&mut self.mount, &mut self.now);
        let mut sink = |h: f64, tool: &ToolLoad| {
            let arm = match mount {
                Some(m) => m.step(h, tool),
                None => *tool,
            };
            sum.add_scaled(0.5 * h, now);
            sum.add_scaled(0.5 * h, &arm);
            *now = arm;
        };
        match &mut self.model {
            Model::Drill(m) => m.advance(t0, dt, &mut sink),
            Model::Ultrasonic(m) => m.advance(t0, dt, &mut sink),
        }
        self.elapsed_ns += dt_ns as u64;
        let mut mean = ToolLoad::default();
        mean.add_scaled(1.0 / dt, &sum);
        mean
    }

    pub fn kind(&self) -> ToolKind {
        self.kind
    }

    /// Time since the start, s.
    pub fn time_s(&self) -> f64 {
        self.elapsed_ns as f64 * 1e-9
    }

    /// Load on the arm at this instant (end of the last sub-step), not a tick mean.
    pub fn instant_load(&self) -> ToolLoad {
        self.now
    }

    /// Events so far: stick onsets (rotary-friction), impacts begun (percussive), free-mass hits on the
    /// stem (ultrasonic). See [`ToolKind::event_name`].
    pub fn events(&self) -> u64 {
        match (&self.model, self.kind) {
            (Model::Drill(m), ToolKind::RotaryPercussive) => m.impacts(),
            (Model::Drill(m), _) => m.sticks(),
            (Model::Ultrasonic(m), _) => m.stem_hits(),
        }
    }

    /// Stem speed, rev/min (rotary tools).
    pub fn drive_rpm(&self) -> Option<f64> {
        match &self.model {
            Model::Drill(m) => Some(m.drive_rpm()),
            Model::Ultrasonic(_) => None,
        }
    }

    /// Bit sliding speed on the rock, m/s (rotary tools).
    pub fn bit_speed_m_per_s(&self) -> Option<f64> {
        match &self.model {
            Model::Drill(m) => Some(m.bit_speed()),
            Model::Ultrasonic(_) => None,
        }
    }

    /// Work the horn tip has done on the free mass so far, J (ultrasonic).
    pub fn horn_work_j(&self) -> Option<f64> {
        match &self.model {
            Model::Ultrasonic(m) => Some(m.horn_work_j()),
            Model::Drill(_) => None,
        }
    }

    /// Momentum the free mass has delivered to the stem and rock so far, N·s (ultrasonic).
    pub fn rock_impulse_n_s(&self) -> Option<f64> {
        match &self.model {
            Model::Ultrasonic(m) => Some(m.rock_impulse_n_s()),
            Model::Drill(_) => None,
        }
    }
}
