//! The run script: what a run *does* to the plant — its scripted pushes, its coring tool and when that
//! starts pressing, and how long it lasts. Compiled from the scenario beside the `Model`; `runtime`
//! turns it into force sources.

use super::force_source::ForceSource;
use super::program_source::ProgramSource;
use super::tool_source::ToolSource;
use crate::check::Checker;
use crate::corer::ToolSpec;
use crate::input::program::LoadPoint;
use crate::input::program::{MAX_FORCE_N, PointNames, Program, body_names, compile_loads};
use crate::math::DVec3;
use crate::model::{ForcePoint, Model, force_point};
use crate::scenario::{PushSpec, Scenario, ScenarioError};
use crate::sim::MAX_APPLIED;

/// A scripted force: zero before `start_s`, then a linear ramp to `force_n` over `ramp_s`, then held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    pub point: ForcePoint,
    /// Final force, N, world.
    pub force_n: DVec3,
    /// s.
    pub start_s: f64,
    /// s (0: a step).
    pub ramp_s: f64,
}

impl Push {
    /// The force at time `t_s` (s), N.
    pub fn force_at(&self, t_s: f64) -> DVec3 {
        let x = t_s - self.start_s;
        if x < 0.0 {
            DVec3::ZERO
        } else if self.ramp_s <= 0.0 || x >= self.ramp_s {
            self.force_n
        } else {
            self.force_n * (x / self.ramp_s)
        }
    }
}

/// What a run does.
#[derive(Clone, Debug, PartialEq)]
pub struct RunScript {
    /// The scripted loads, all applied together: the scenario's `push` (first, as a one-load program)
    /// and its `pushes`.
    pub program: Program,
    /// The coring tool, validated.
    pub tool: Option<ToolSpec>,
    /// When the tool starts pressing, s.
    pub tool_start_s: f64,
    /// Run length, s.
    pub duration_s: f64,
    /// The sampling operation (`operation: [..]`); with one, its source carries the tool's loads.
    pub operation: Option<super::operation::Plan>,
}

impl RunScript {
    /// The script of a parsed scenario for `model` (its body names and tick); every field checked,
    /// errors naming `file` and the field.
    pub fn compile(s: &Scenario, model: &Model, file: &str) -> Result<Self, ScenarioError> {
        let c = Checker::new(file);
        crate::model::plausibility::run_ticks(s.duration_s, s.tick_rate_hz).map_err(|reason| {
            c.custom::<ScenarioError>("duration_s", crate::number::shown(s.duration_s), &reason)
        })?;
        c.non_negative("tool_start_s", s.tool_start_s)?;
        if let Some(tool) = &s.tool {
            tool.check(&c.at("tool"))?;
        }
        let mut program = Program::default();
        if let Some(p) = &s.push {
            let p = compile_push(&c, model, p)?;
            program = Program::from_push(
                LoadPoint::at(p.point, &model.layout.wheel_bodies),
                p.force_n,
                p.start_s,
                p.ramp_s,
            );
        }
        let bodies = body_names(model);
        let names = PointNames::of(model, &bodies);
        program.loads.extend(compile_loads(
            &s.pushes, file, "pushes", &names, model.dt_s,
        )?);
        let operation = super::operation::Plan::compile(s, model, file)?;
        // The operation puts up to two loads on a tick (the tool's and the container's).
        let own = if operation.is_some() {
            2
        } else {
            usize::from(s.tool.is_some())
        };
        let capacity = MAX_APPLIED - own;
        if program.loads.len() > capacity {
            return Err(c.custom(
                "pushes",
                format!("{} loads", program.loads.len()),
                &format!(
                    "a tick carries at most {MAX_APPLIED} loads ({capacity} besides the tool)"
                ),
            ));
        }
        Ok(Self {
            program,
            tool: s.tool.clone(),
            tool_start_s: s.tool_start_s,
            duration_s: s.duration_s,
            operation,
        })
    }

    /// The coring watch of a run with a tool, or with a rock the arm presses on; `None` otherwise, and
    /// for an operation (its own watch judges its coring).
    pub fn coring_monitor(&self, model: &Model) -> Option<super::CoringMonitor> {
        (self.operation.is_none() && (self.tool.is_some() || model.rock.is_some()))
            .then(|| super::CoringMonitor::new(self.tool_start_s))
    }

    /// The operation's watch, if the run has one.
    pub fn operation_monitor(&self) -> Option<super::operation::OperationMonitor> {
        self.operation
            .as_ref()
            .map(super::operation::OperationMonitor::new)
    }

    /// Ticks in `duration_s` at the model's rate.
    pub fn ticks(&self, model: &Model) -> u64 {
        (self.duration_s * f64::from(model.tick_rate_hz)).round() as u64
    }

    /// The force sources that carry the script out: the program, then the tool.
    pub fn sources(&self) -> Result<Vec<Box<dyn ForceSource>>, crate::check::FieldError> {
        let mut out: Vec<Box<dyn ForceSource>> = Vec::new();
        if !self.program.loads.is_empty() {
            out.push(Box::new(ProgramSource(self.program.clone())));
        }
        if let Some(plan) = &self.operation {
            out.push(Box::new(super::operation::OperationSource::new(plan)?));
        } else if let Some(spec) = &self.tool {
            out.push(Box::new(ToolSource::new(spec, self.tool_start_s)?));
        }
        Ok(out)
    }
}

fn compile_push(c: &Checker, model: &Model, p: &PushSpec) -> Result<Push, ScenarioError> {
    for (i, v) in p.force_n.iter().enumerate() {
        c.finite(&format!("push.force_n[{i}]"), *v)?;
    }
    let force = DVec3::from_array(p.force_n);
    if force.length() > MAX_FORCE_N {
        return Err(c.custom(
            "push.force_n",
            format!("{:?}", p.force_n.map(crate::number::shown)),
            &format!(
                "magnitude {} N exceeds the bound {MAX_FORCE_N:e} N (the bound on every applied force)",
                crate::number::shown(force.length())
            ),
        ));
    }
    Ok(Push {
        point: force_point(c, &model.layout, "push.point", &p.point)?,
        force_n: DVec3::from_array(p.force_n),
        start_s: c.non_negative("push.start_s", p.start_s)?,
        ramp_s: c.non_negative("push.ramp_s", p.ramp_s)?,
    })
}
