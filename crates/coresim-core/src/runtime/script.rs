//! The run script: what a run *does* to the plant — its scripted pushes, its coring tool and when that
//! starts pressing, and how long it lasts. Compiled from the scenario beside the `Model`; `runtime`
//! turns it into force sources.

use super::force_source::ForceSource;
use super::program_source::ProgramSource;
use super::tool_source::ToolSource;
use crate::check::Checker;
use crate::corer::ToolSpec;
use crate::input::program::{PointNames, Program, body_names, compile_load, compile_loads};
use crate::model::Model;
use crate::scenario::{Scenario, ScenarioError};
use crate::sim::MAX_APPLIED;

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
        let bodies = body_names(model);
        let names = PointNames::of(model, &bodies);
        let mut program = Program::default();
        if let Some(push) = &s.push {
            let load = compile_load(push, file, "push", &names, model.dt_s);
            program
                .loads
                .push(load.map_err(crate::scenario::push::as_written)?);
        }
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
