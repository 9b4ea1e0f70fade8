//! The description's arm: a chain of its joints' bodies, the tool fixed to the last, and the points kept
//! out of the ground.

use super::parts::{mass_part, vec3};
use super::{Coordinates, Names, Placed};
use crate::check::Checker;
use crate::dynamics::Tree;
use crate::model::ToolBody;
use crate::model::arm_ground::ArmPoint;
use crate::model::mass_props::MassProps;
use crate::scenario::{JointDescription, RoverDescription, ScenarioError};

/// The arm's groups (base to tool), the last one, the tool's body and mass properties, and the points
/// kept out of the ground.
pub(super) struct ArmParts {
    pub groups: Vec<usize>,
    pub last: usize,
    pub tool_body: usize,
    pub tool: ToolBody,
    pub points: Vec<ArmPoint>,
}

pub(super) fn arm(
    c: &Checker,
    d: &RoverDescription,
    names: &Names,
    placed: &[Placed],
    tree: &Tree,
    coords: &Coordinates,
) -> Result<ArmParts, ScenarioError> {
    // The arm: a chain, each joint's body a child of the one before, the tool fixed to the last.
    let arm_groups: Vec<usize> = coords.arm_bodies.iter().map(|&b| placed[b].group).collect();
    for k in 1..arm_groups.len() {
        let parent = tree.bodies[arm_groups[k]].parent;
        if parent != Some(arm_groups[k - 1]) {
            return Err(c.custom(
                &format!("rover.arm.joints[{k}]"),
                &d.arm.joints[k],
                &format!(
                    "does not hang from the arm's previous joint `{}`: the arm is a chain",
                    d.arm.joints[k - 1]
                ),
            ));
        }
    }
    let last = *arm_groups.last().expect("3 or more joints");
    let tool_body = *names.by_name.get(d.arm.tool.as_str()).ok_or_else(|| {
        c.custom::<ScenarioError>("rover.arm.tool", &d.arm.tool, "names no body of the rover")
    })?;
    if placed[tool_body].group != last
        || !matches!(d.bodies[tool_body].joint, JointDescription::Fixed { .. })
    {
        return Err(c.custom(
            "rover.arm.tool",
            &d.arm.tool,
            &format!(
                "is not fixed to the arm's last joint `{}`: the arm chain must end at the tool",
                d.arm.joints[d.arm.joints.len() - 1]
            ),
        ));
    }
    let mount = vec3(c, "rover.arm.tool_mount_m", d.arm.tool_mount_m)?;
    let tip = vec3(c, "rover.arm.tool_tip_m", d.arm.tool_tip_m)?;
    let axis = (tip - mount).try_normalize().ok_or_else(|| {
        c.custom::<ScenarioError>(
            "rover.arm.tool_tip_m",
            format!("{:?}", d.arm.tool_tip_m),
            "is at the mount: the tool axis runs from the mount to the tip",
        )
    })?;
    let tool_parts: Vec<MassProps> = d.bodies[tool_body]
        .mass
        .iter()
        .map(|part| mass_part(c, "rover.arm.tool", part))
        .collect::<Result<_, _>>()?;
    let tool_mass = match tool_parts.as_slice() {
        [] => {
            return Err(c.custom(
                &format!("rover.bodies[{tool_body}].mass"),
                "[]",
                "the tool needs a mass (its force–torque sensor carries it)",
            ));
        }
        [one] => *one,
        many => MassProps::combine(many),
    };
    let tool_offset = placed[tool_body].offset;
    let tool = ToolBody {
        mass_kg: tool_mass.mass,
        com: tool_offset + tool_mass.com,
        inertia: tool_mass.inertia,
        mount,
        tip,
        axis,
    };
    let mut arm_points = Vec::with_capacity(d.arm.ground_points.len() + 1);
    for (k, gp) in d.arm.ground_points.iter().enumerate() {
        let f = format!("rover.arm.ground_points[{k}]");
        let body = *names.by_name.get(gp.body.as_str()).ok_or_else(|| {
            c.custom::<ScenarioError>(&format!("{f}.body"), &gp.body, "names no body of the rover")
        })?;
        let p = placed[body];
        arm_points.push(ArmPoint {
            name: gp.name.clone(),
            dyn_body: p.group,
            local: p.offset + vec3(c, &format!("{f}.point_m"), gp.point_m)?,
            radius_m: c.non_negative(&format!("{f}.radius_m"), gp.radius_m)?,
            tool_tip: false,
        });
    }
    arm_points.push(ArmPoint {
        name: "tool tip".into(),
        dyn_body: last,
        local: tip,
        radius_m: 0.0,
        tool_tip: true,
    });
    Ok(ArmParts {
        groups: arm_groups,
        last,
        tool_body,
        tool,
        points: arm_points,
    })
}
