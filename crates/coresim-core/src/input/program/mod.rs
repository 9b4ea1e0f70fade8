//! Force programs: any number of loads, each a force and a torque at one point, each a timeline of
//! segments (hold, step, ramp, sine, impulse, chirp). A file (`assets/programs/*.ron`) is parsed
//! into a [`ProgramSpec`], then compiled against the rover's wheel and body names and the physics
//! tick into a [`Program`], whose [`Load::value_at`] the physics thread samples once per tick
//! without allocating.
//!
//! Segment spans are half-open, `[start_s, end_s)`: at a boundary the later segment applies, and at
//! a segment's start its value is exactly its start value (a ramp's `from`, a step's `value`).
//! Outside every segment a channel is zero. Bounds and their reasons: [`MAX_FORCE_N`],
//! [`MAX_TORQUE_NM`], [`MAX_OFFSET_M`].

mod compile;
mod segment;
mod spec;
#[cfg(test)]
mod tests;

pub use compile::{MAX_FORCE_N, MAX_OFFSET_M, MAX_TORQUE_NM};
pub use spec::{Frame, LoadPointSpec, LoadSpec, ProgramSpec, SegmentSpec};

use crate::math::{DVec3, Wrench};
pub use crate::model::LoadPoint;
use crate::model::Model;
use crate::scenario::ScenarioError;
use segment::Timeline;
use std::path::Path;

/// Names a program's points are resolved against, in index order.
#[derive(Clone, Copy, Debug)]
pub struct PointNames<'a> {
    /// Wheel names, e.g. `["lf", "lm", "lr", "rf", "rm", "rr"]`.
    pub wheels: &'a [String],
    /// Body names, e.g. `["chassis", ..., "arm_elbow", ...]`.
    pub bodies: &'a [String],
    /// Index in `bodies` of each wheel's body, in wheel order.
    pub wheel_bodies: &'a [usize],
}

impl<'a> PointNames<'a> {
    /// The names of `model`'s wheels and bodies; `bodies` is [`body_names`] of the same model.
    pub fn of(model: &'a Model, bodies: &'a [String]) -> Self {
        Self {
            wheels: &model.layout.wheel_names,
            bodies,
            wheel_bodies: &model.layout.wheel_bodies,
        }
    }
}

/// The body names of `model`, in `Model::bodies` order (for [`PointNames::bodies`]).
pub fn body_names(model: &Model) -> Vec<String> {
    model.bodies.iter().map(|b| b.name.clone()).collect()
}

/// One compiled load.
#[derive(Clone, Debug, PartialEq)]
pub struct Load {
    /// For reports: the file's `name`, or `load N`.
    pub name: String,
    pub point: LoadPoint,
    /// The frame [`Load::value_at`]'s vectors are in.
    pub frame: Frame,
    force: Timeline,
    torque: Timeline,
}

impl Load {
    /// Force (N) and torque (N·m) at `t_s` (s), in [`Load::frame`]. Allocation-free.
    pub fn value_at(&self, t_s: f64) -> Wrench {
        Wrench {
            force: self.force.value_at(t_s),
            torque: self.torque.value_at(t_s),
        }
    }

    /// When the load first acts and when it stops, s (the end is infinite for an open last
    /// segment); `None` for a load with no segments.
    pub fn span_s(&self) -> Option<(f64, f64)> {
        match (self.force.span_s(), self.torque.span_s()) {
            (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
            (a, b) => a.or(b),
        }
    }
}

/// A compiled force program: its loads act together.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Program {
    pub loads: Vec<Load>,
}

impl Program {
    /// Validates `spec` (from `file`) against the rover's `names` for a physics tick of `tick_s`
    /// (s).
    pub fn compile(
        spec: &ProgramSpec,
        file: &str,
        names: &PointNames,
        tick_s: f64,
    ) -> Result<Self, ScenarioError> {
        compile_loads(&spec.loads, file, "loads", names, tick_s).map(|loads| Self { loads })
    }

    /// One load at `point`: zero before `start_s`, a linear ramp from zero to `force_n` (N, world)
    /// over `ramp_s` (s), then held (`ramp_s ≤ 0`: a step); a `RampHold` segment, as the scenario's
    /// `push` and `--push` compile to. For code that applies a push (the experiments, tests).
    pub fn ramp_hold(point: LoadPoint, force_n: DVec3, start_s: f64, ramp_s: f64) -> Self {
        Self {
            loads: vec![Load {
                name: "push".to_string(),
                point,
                frame: Frame::World,
                force: Timeline {
                    segments: segment::ramp_hold(start_s, ramp_s, force_n),
                },
                torque: Timeline::default(),
            }],
        }
    }
}

/// Compiles a list of loads found at `field` of `file` (`loads` in a program file, `pushes` in a
/// scenario), so errors name the path as the user wrote it.
pub fn compile_loads(
    loads: &[LoadSpec],
    file: &str,
    field: &str,
    names: &PointNames,
    tick_s: f64,
) -> Result<Vec<Load>, ScenarioError> {
    compile::loads(loads, file, field, names, tick_s)
}

/// Compiles one load found at `field` of `file` (the scenario's `push`), errors naming `field`.
pub fn compile_load(
    load: &LoadSpec,
    file: &str,
    field: &str,
    names: &PointNames,
    tick_s: f64,
) -> Result<Load, ScenarioError> {
    compile::one(load, file, field, names, tick_s)
}

/// Resolves one point (as a device coupling names it) against `names`; errors name `file` and
/// `field`.
pub fn resolve_point(
    spec: &LoadPointSpec,
    file: &str,
    field: &str,
    names: &PointNames,
) -> Result<LoadPoint, ScenarioError> {
    compile::resolve_point(spec, file, field, names)
}

/// Reads and parses a program file; syntax errors and unknown fields carry the file, line and
/// column.
pub fn load(path: &Path) -> Result<ProgramSpec, ScenarioError> {
    parse(
        &crate::scenario::read_text(path)?,
        &path.display().to_string(),
    )
}

/// Parses program text; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<ProgramSpec, ScenarioError> {
    crate::scenario::from_ron(text, file)
}
