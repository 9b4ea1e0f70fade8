//! The arm's links against the ground: the points of the arm that can reach the terrain (the joints
//! from the elbow out, the flange, the tool's middle and tip), each with its link's radius, against the
//! terrain's surface (plane or heightfield, its local normal) and its rocks (`Terrain::sphere_touch`).
//! The tool tip's own contact with the rock being cored is the rock contact's, not this. At placement
//! an arm in the ground is an error; during a run each such point meets a frictionless, implicit
//! spring–damper (`sim::stage::arm_ground`).

use super::{Terrain, ToolBody};
use crate::check::Checker;
use crate::dynamics::{Configuration, Kinematics, Tree};
use crate::math::DVec3;
use crate::scenario::{ArmSpec, ScenarioError};

/// A point of the arm checked against the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmPoint {
    pub name: String,
    /// Dynamic body carrying it.
    pub dyn_body: usize,
    /// In that body's frame, m.
    pub local: DVec3,
    /// Radius of the link there, m.
    pub radius_m: f64,
    /// Whether this is the tool tip (whose contact with the cored rock is the rock contact's).
    pub tool_tip: bool,
}

/// The arm's ground-check points: every joint from the elbow (the third) out, then the tool's mount,
/// middle and tip. `arm_bodies` are the links' dynamic bodies, base to tool.
pub fn arm_points(arm: &ArmSpec, tool: &ToolBody, arm_bodies: &[usize]) -> Vec<ArmPoint> {
    let n = arm_bodies.len();
    let last = n - 1;
    let at = |name: String, k: usize, local, radius_m| ArmPoint {
        name,
        dyn_body: arm_bodies[k],
        local,
        radius_m,
        tool_tip: false,
    };
    let r = |k: usize| arm.links[k].radius_m;
    let joint_name = |k: usize| match k {
        2 => "elbow".to_string(),
        k if k == last => "roll joint".to_string(),
        k if k + 2 == n => "wrist".to_string(),
        k => format!("joint {}", k + 1),
    };
    let mut points: Vec<ArmPoint> = (2..n)
        .map(|k| at(joint_name(k), k, DVec3::ZERO, r(k - 1).max(r(k))))
        .collect();
    points.push(at("tool mount".into(), last, tool.mount, arm.tool.radius_m));
    points.push(at(
        "tool middle".into(),
        last,
        (tool.mount + tool.tip) * 0.5,
        arm.tool.radius_m,
    ));
    points.push(ArmPoint {
        tool_tip: true,
        ..at("tool tip".into(), last, tool.tip, 0.0)
    });
    points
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
    points: &[ArmPoint],
    at: &Configuration,
    cored: Option<usize>,
) -> Result<(), ScenarioError> {
    let kin = Kinematics::at_rest(tree, &at.base, &at.q);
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
