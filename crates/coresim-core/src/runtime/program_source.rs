//! A force program as a force source: each tick, every load's value at the tick's time, turned into
//! the world frame where it is written in a body's, at its point. The seam `pushes: [...]` and
//! `coresim inject --script` are meant to use.

use super::force_source::ForceSource;
use crate::input::program::{Frame, Program};
use crate::math::{DQuat, DVec3};
use crate::model::layout::CHASSIS;
use crate::model::{LoadPoint, Model};
use crate::sim::snapshot::Snapshot;
use crate::sim::{ExternalLoad, Inputs, LoadError};

/// Applies a compiled [`Program`]. Allocation-free per tick.
#[derive(Clone, Debug)]
pub struct ProgramSource(pub Program);

/// The step's site for `point` and the orientation of the body it is fixed to, from the last
/// snapshot. A wheel's contact patch is the last contact point (or, in the air, the point of the
/// wheel straight below its centre), fixed to the wheel for this tick; a site is itself.
pub fn resolve(model: &Model, last: &Snapshot, point: LoadPoint) -> (LoadPoint, DQuat) {
    let rotation = |b: usize| last.body_poses[b].rotation;
    match point {
        LoadPoint::ToolTip => (point, rotation(model.layout.tool_body)),
        LoadPoint::Chassis => (point, rotation(CHASSIS)),
        LoadPoint::Body { body, .. } => (point, rotation(body)),
        LoadPoint::ContactPatch(w) => {
            let b = model.layout.wheel_bodies[w];
            let pose = last.body_poses[b];
            let contact = &last.wheels[w];
            let world = if contact.in_contact {
                contact.point
            } else {
                pose.position - DVec3::Z * model.wheels[w].radius_m
            };
            let offset_m = pose.rotation.inverse() * (world - pose.position);
            (LoadPoint::Body { body: b, offset_m }, pose.rotation)
        }
    }
}

/// Where `point` was at the start of the tick `last` describes, m, world (a contact patch: the site
/// [`resolve`] gives it).
pub fn point_at(model: &Model, last: &Snapshot, point: LoadPoint) -> DVec3 {
    match point {
        LoadPoint::ToolTip => last.tool_tip,
        // The chassis body's frame is its dynamic body's (no offset).
        LoadPoint::Chassis => last.body_poses[CHASSIS].transform_point(model.tree.bodies[0].com),
        LoadPoint::Body { body, offset_m } => last.body_poses[body].transform_point(offset_m),
        LoadPoint::ContactPatch(_) => point_at(model, last, resolve(model, last, point).0),
    }
}

impl ForceSource for ProgramSource {
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        for load in &self.0.loads {
            let w = load.value_at(time_s);
            if w.force == DVec3::ZERO && w.torque == DVec3::ZERO {
                continue;
            }
            let (point, rotation) = resolve(model, last, load.point);
            let (force, torque) = match load.frame {
                Frame::World => (w.force, w.torque),
                Frame::Body => (rotation * w.force, rotation * w.torque),
            };
            inputs.push(ExternalLoad {
                point,
                force,
                torque,
            })?;
        }
        Ok(())
    }
}
