//! The arm's links against the ground: the points of the arm that can reach the terrain (the joints
//! from the elbow out, the flange, the tool's middle and tip), each with its link's radius, against the
//! terrain's surface (plane or heightfield, its local normal) and its rocks (`Terrain::sphere_touch`).
//! The tool tip's own contact with the rock being cored is the rock contact's, not this. At placement
//! an arm in the ground is an error; during a run each such point meets a frictionless, implicit
//! spring–damper (`sim::stage::arm_ground`).

use super::layout::{ARM_JOINTS, dyn_body};
use super::validate::Checker;
use super::{Terrain, ToolBody};
use crate::dynamics::{Kinematics, NV, Tree, forward};
use crate::math::DVec3;
use crate::scenario::{ArmSpec, ScenarioError};
use crate::sim::Configuration;

/// Number of arm points checked against the ground.
pub const ARM_GROUND_POINTS: usize = 6;

/// A point of the arm checked against the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPoint {
    pub name: &'static str,
    /// Dynamic body carrying it.
    pub dyn_body: usize,
    /// In that body's frame, m.
    pub local: DVec3,
    /// Radius of the link there, m.
    pub radius_m: f64,
    /// Whether this is the tool tip (whose contact with the cored rock is the rock contact's).
    pub tool_tip: bool,
}

/// The arm's ground-check points.
pub fn arm_points(arm: &ArmSpec, tool: &ToolBody) -> [ArmPoint; ARM_GROUND_POINTS] {
    let at = |name, k: usize, local, radius_m| ArmPoint {
        name,
        dyn_body: dyn_body::ARM_0 + k,
        local,
        radius_m,
        tool_tip: false,
    };
    let r = |k: usize| arm.links[k].radius_m;
    [
        at("elbow", 2, DVec3::ZERO, r(1).max(r(2))),
        at("wrist", 3, DVec3::ZERO, r(2).max(r(3))),
        at("roll joint", 4, DVec3::ZERO, r(3).max(r(4))),
        at("tool mount", ARM_JOINTS - 1, tool.mount, arm.tool.radius_m),
        at(
            "tool middle",
            ARM_JOINTS - 1,
            (tool.mount + tool.tip) * 0.5,
            arm.tool.radius_m,
        ),
        ArmPoint {
            tool_tip: true,
            ..at("tool tip", ARM_JOINTS - 1, tool.tip, 0.0)
        },
    ]
}

/// How far arm point `p`, at world `x`, is into the ground or a rock, m, and the outward normal there;
/// `None` when clear. `cored` is the terrain rock being cored, if it is one.
#[inline]
pub fn touch(
    terrain: &Terrain,
    p: &ArmPoint,
    x: DVec3,
    cored: Option<usize>,
) -> Option<(f64, DVec3)> {
    terrain.sphere_touch(x, p.radius_m, if p.tool_tip { cored } else { None })
}

/// Refuses a placement that puts an arm point in the ground.
pub fn check_placement(
    c: &Checker,
    arm: &ArmSpec,
    terrain: &Terrain,
    tree: &Tree,
    points: &[ArmPoint; ARM_GROUND_POINTS],
    at: &Configuration,
    cored: Option<usize>,
) -> Result<(), ScenarioError> {
    let mut kin = Kinematics::default();
    forward(tree, &at.base, &at.q, &[0.0; NV], &mut kin);
    for p in points {
        let x = kin.pose[p.dyn_body].transform_point(p.local);
        if let Some((d, _)) = touch(terrain, p, x, cored) {
            return Err(c.custom(
                "arm.joint_targets_deg",
                format!("{:?}", arm.joint_targets_deg),
                &format!(
                    "puts the arm's {} {:.3} m into the ground (at {:.3?} m); raise the arm",
                    p.name,
                    d,
                    x.to_array()
                ),
            ));
        }
    }
    Ok(())
}
