//! The arm of a URDF rover: the revolute joints from the scenario's `arm_base` link out to its
//! `tool_link`, which hangs on a fixed joint from the last of them; the tool's `<collision>` cylinder
//! gives the mount and the tip, and the links' round shapes the radii of the points kept out of the
//! ground.

use urdf_rs::{Joint, JointType};

use super::{Tree, frames, kind};
use crate::check::Checker;
use crate::math::DVec3;
use crate::scenario::{ArmDescription, ArmGroundPoint, ScenarioError, UrdfSource};

impl Tree<'_> {
    /// The arm: the revolute joints from `source.arm_base` out to `source.tool_link`.
    pub(super) fn arm(&self, source: &UrdfSource) -> Result<ArmDescription, ScenarioError> {
        let link = |field: &str, name: &str| {
            self.by_name.get(name).copied().ok_or_else(|| {
                Checker::new(self.file).custom::<ScenarioError>(
                    field,
                    name,
                    "names no link of the URDF",
                )
            })
        };
        let tool = link("rover.tool_link", &source.tool_link)?;
        let base = link("rover.arm_base", &source.arm_base)?;
        let not_at_tool = |why: String| {
            Checker::new(self.file).custom::<ScenarioError>(
                "rover.tool_link",
                &source.tool_link,
                &why,
            )
        };
        let Some(tool_joint) = self.joint_of[tool].map(|j| &self.robot.joints[j]) else {
            return Err(not_at_tool(
                "is the root link: the tool hangs on a fixed joint".into(),
            ));
        };
        // The joints from the base out to the tool's parent.
        let mut path = Vec::new();
        let mut at = self.parent_link(tool_joint);
        while at != base {
            let Some(j) = self.joint_of[at] else {
                return Err(Checker::new(self.file).custom(
                    "rover.arm_base",
                    &source.arm_base,
                    &format!(
                        "is not on the way from the root to the tool link `{}`",
                        source.tool_link
                    ),
                ));
            };
            path.push(&self.robot.joints[j]);
            at = self.parent_link(&self.robot.joints[j]);
        }
        path.reverse();
        let mut joints: Vec<&Joint> = Vec::with_capacity(path.len());
        for joint in path {
            match (&joint.joint_type, &joint.mimic) {
                (JointType::Fixed, _) => {}
                (_, Some(m)) => {
                    return Err(Checker::new(self.file).custom(
                        &format!("joint {}", joint.name),
                        &m.joint,
                        "is on the arm and mimics another joint: each arm joint has its own angle",
                    ));
                }
                _ => joints.push(joint),
            }
        }
        let Some(&last_joint) = joints.last() else {
            return Err(Checker::new(self.file).custom(
                "rover.arm_base",
                &source.arm_base,
                &format!(
                    "has no revolute joint between it and the tool link `{}`",
                    source.tool_link
                ),
            ));
        };
        let last = self.child_link(last_joint);
        if tool_joint.joint_type != JointType::Fixed || self.parent_link(tool_joint) != last {
            return Err(not_at_tool(format!(
                "hangs on the {} joint `{}` from link `{}`: the arm chain does not end at the tool \
                 (it must hang on a fixed joint from `{}`, the link of the arm's last joint `{}`)",
                kind(&tool_joint.joint_type),
                tool_joint.name,
                tool_joint.parent.link,
                self.name(last),
                last_joint.name
            )));
        }
        let cylinder = frames::collision_cylinder(&self.robot.links[tool], self.rotation[tool])
            .ok_or_else(|| {
                not_at_tool(
                    "the tool's link needs a <collision> cylinder: it runs from the mount to the tip"
                        .into(),
                )
            })?;
        let flange = self.rotation[last] * DVec3::from_array(tool_joint.origin.xyz.0);
        let (near, far) = cylinder.ends();
        let (mount, tip) = (flange + near, flange + far);
        let n = joints.len();
        let mut ground_points: Vec<ArmGroundPoint> = (2..n)
            .map(|k| {
                let child = self.child_link(joints[k]);
                let before = self.parent_link(joints[k]);
                ArmGroundPoint {
                    name: joint_point_name(k, n),
                    body: self.name(child).to_string(),
                    point_m: [0.0; 3],
                    radius_m: frames::link_radius_m(&self.robot.links[before])
                        .max(frames::link_radius_m(&self.robot.links[child])),
                }
            })
            .collect();
        for (name, point) in [("tool mount", mount), ("tool middle", (mount + tip) * 0.5)] {
            ground_points.push(ArmGroundPoint {
                name: name.into(),
                body: self.name(last).to_string(),
                point_m: point.to_array(),
                radius_m: cylinder.radius_m,
            });
        }
        Ok(ArmDescription {
            joints: joints.iter().map(|j| j.name.clone()).collect(),
            tool: source.tool_link.clone(),
            tool_mount_m: mount.to_array(),
            tool_tip_m: tip.to_array(),
            ground_points,
        })
    }
}

/// The ground point at arm joint `k` of `n` (from the third, `k` = 2, out), named as the family's:
/// the elbow, then numbered joints, the wrist and the roll joint last.
fn joint_point_name(k: usize, n: usize) -> String {
    match k {
        2 => "elbow".into(),
        k if k + 1 == n => "roll joint".into(),
        k if k + 2 == n => "wrist".into(),
        k => format!("joint {}", k + 1),
    }
}
