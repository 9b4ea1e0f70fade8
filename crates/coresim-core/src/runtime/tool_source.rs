//! The coring tool in the loop: each tick the tool model advances one tick and its load is applied at the
//! tool tip, in the tool's current frame, as the rock's reaction on the arm.

use super::force_source::ForceSource;
use crate::check::FieldError;
use crate::corer::{Corer, ToolSpec};
use crate::math::DVec3;
use crate::model::{LoadPoint, Model};
use crate::sim::snapshot::Snapshot;
use crate::sim::{ExternalLoad, Inputs, LoadError};

/// How far the tool tip may move from where it started coring before it has left the hole, m. A rover that
/// slips pulls the tool off the rock and the tool's load vanishes; a servo that yields does the same.
pub const LOSE_ROCK_M: f64 = 0.02;

/// How long the arm takes to press the tool onto the rock, s: without a rock body the tool's load is
/// scaled from 0 to 1 over this time (the tool model itself runs at its full preload), as an arm servo
/// would load it; with one, the operational-space controller ramps its preload over the same time.
pub use crate::model::PRESS_ON_S;

/// A coring tool pressed against the rock from `start_s` on. Its state (the tool model's, the hole, whether
/// it has left the rock) is part of a run's state: cloning it saves it.
#[derive(Clone, Debug)]
pub struct ToolSource {
    corer: Corer,
    /// The tool model as it starts, for a reset.
    fresh: Corer,
    start_s: f64,
    /// Tool tip (m, world) and axis when coring began.
    hole: Option<(DVec3, DVec3)>,
    /// The tool has left the hole; it stays off.
    off_rock: bool,
    /// The tool's preload, N.
    preload_n: f64,
}

impl ToolSource {
    /// The tool of `spec`, starting to press at `start_s` (s).
    pub fn new(spec: &ToolSpec, start_s: f64) -> Result<Self, FieldError> {
        let corer = Corer::new(spec)?;
        Ok(Self {
            fresh: corer.clone(),
            corer,
            start_s,
            hole: None,
            off_rock: false,
            preload_n: spec.preload_n(),
        })
    }
}

impl ForceSource for ToolSource {
    /// The preload reaction pushes the tool back along −x (x = tool axis, toward the rock); the drive's
    /// reaction turns the housing against the drive sense, so the arm holds `torque_nm` about +x.
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        if time_s < self.start_s || self.off_rock {
            return Ok(());
        }
        // With a rock body the arm's push is the preload, through the tool–rock contact; the tool adds
        // what its model puts on top (impacts, lateral forces, the drive's torque), and only while the
        // bit is on the rock, in proportion to how far it is pressed on.
        let on_rock = model.rock.is_some();
        if on_rock && !last.rock.in_contact {
            return Ok(());
        }
        let pose = last.body_poses[model.layout.tool_body];
        let r = pose.rotation;
        let (x, y, z) = (r * DVec3::X, r * DVec3::Y, r * DVec3::Z);
        let tip = pose.transform_point(model.tool.tip - model.tool.mount);
        let (hole_tip, hole_axis) = *self.hole.get_or_insert((tip, x));
        if (tip - hole_tip).length() > LOSE_ROCK_M || x.dot(hole_axis) < 0.98 {
            self.off_rock = true;
            return Ok(());
        }
        let load = self.corer.advance(model.dt_s);
        if !load.is_finite() {
            return Err(LoadError::Tool {
                tool: self.corer.kind().scenario_name(),
                time_s,
                axial_n: load.axial_force_n,
                torque_nm: load.torque_nm,
            });
        }
        let (k, axial) = if on_rock {
            let pressed = last.rock.normal_n / self.preload_n.max(f64::MIN_POSITIVE);
            (pressed.min(1.0), load.axial_force_n - self.preload_n)
        } else {
            (
                crate::math::ramp(time_s, self.start_s, PRESS_ON_S),
                load.axial_force_n,
            )
        };
        let force = (-x * axial + y * load.lateral_force_n[0] + z * load.lateral_force_n[1]) * k;
        inputs.push(ExternalLoad {
            point: LoadPoint::ToolTip,
            force,
            torque: -x * (load.torque_nm * k),
        })
    }

    fn reset(&mut self) {
        self.corer.clone_from(&self.fresh);
        self.hole = None;
        self.off_rock = false;
    }
}
