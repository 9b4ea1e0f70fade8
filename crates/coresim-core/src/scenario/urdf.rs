//! URDF → [`RoverDescription`]: links with inertials, revolute, continuous and fixed joints, `<mimic>`
//! for coupled joints; the scenario's [`UrdfSource`] names the wheels, the arm's base and the tool.
//!
//! The root link (no joint's child) is the chassis; the bodies follow the links' order in the file,
//! each parent before its children. URDF rotations (joint, inertial, visual and collision `rpy`) are
//! baked into the description's frames, all parallel to the rover's at zero joint angles (see
//! [`frames`]). Wheel joints become fixed (the brakes hold the wheels while coring); each wheel link's
//! `<collision>` cylinder gives its radius, width and axle, and the wheels stand the rover on the
//! ground: the rover frame's origin is on the ground under the root link's origin. The arm is the
//! revolute joints from `arm_base` out to `tool_link`, which hangs on a fixed joint from the last arm
//! link; the tool's `<collision>` cylinder runs from the mount to the tip (see [`arm`]).

mod arm;
mod frames;
mod locate;

use std::collections::HashMap;

use urdf_rs::{Joint, JointType, Robot};

use super::rover_description::{
    BodyDescription, JointDescription, MassPart, RoverDescription, WheelDescription,
};
use super::{ScenarioError, UrdfSource};
use crate::check::Checker;
use crate::math::{DMat3, DVec3};

/// Reads the URDF `text` (from `file`, for messages) as the rover `source` describes it.
pub fn read(
    text: &str,
    file: &str,
    source: &UrdfSource,
) -> Result<RoverDescription, ScenarioError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| {
        let (line, column, message) = locate::problem(text, &e.to_string());
        ScenarioError::Syntax {
            file: file.to_string(),
            line,
            column,
            message,
        }
    })?;
    let tree = Tree::new(&robot, file)?;
    let wheels = tree.wheels(source)?;
    let wheel_links: Vec<usize> = wheels.iter().map(|w| w.0).collect();
    let bodies = tree
        .order
        .iter()
        .map(|&l| tree.body(l, wheel_links.contains(&l)))
        .collect::<Result<Vec<_>, _>>()?;
    let (lowest, radius) = wheels
        .iter()
        .map(|(l, w)| (tree.position[*l].z, w.radius_m))
        .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a });
    Ok(RoverDescription {
        name: if robot.name.is_empty() {
            file.to_string()
        } else {
            robot.name.clone()
        },
        chassis_origin_m: [0.0, 0.0, radius - lowest],
        bodies,
        wheels: wheels.into_iter().map(|w| w.1).collect(),
        arm: tree.arm(source)?,
        total_mass_kg: source.total_mass_kg,
        heading_deg: source.heading_deg,
        sample_container: None,
    })
}

/// The URDF's links as a tree, with each link's frame at zero joint angles.
struct Tree<'a> {
    robot: &'a Robot,
    file: &'a str,
    by_name: HashMap<&'a str, usize>,
    /// The joint each link hangs on (`None` for the root).
    joint_of: Vec<Option<usize>>,
    /// The links, each parent before its children, the root first.
    order: Vec<usize>,
    /// Each link's rotation from its URDF frame to the rover axes.
    rotation: Vec<DMat3>,
    /// Each link's frame origin relative to the root link's, m, rover axes.
    position: Vec<DVec3>,
}

impl<'a> Tree<'a> {
    /// Indexes `robot`, refusing repeated names, joints between links that do not exist, a link on
    /// two joints, and links that are not one tree.
    fn new(robot: &'a Robot, file: &'a str) -> Result<Self, ScenarioError> {
        let mut by_name = HashMap::new();
        for (i, link) in robot.links.iter().enumerate() {
            if by_name.insert(link.name.as_str(), i).is_some() {
                return Err(Checker::new(file).custom(
                    &format!("link {}", link.name),
                    &link.name,
                    "names a link already named: link names must be unique",
                ));
            }
        }
        if robot.links.is_empty() {
            return Err(Checker::new(file).custom("robot", &robot.name, "has no <link>"));
        }
        let mut joint_names = HashMap::new();
        let mut joint_of: Vec<Option<usize>> = vec![None; robot.links.len()];
        for (j, joint) in robot.joints.iter().enumerate() {
            let field = format!("joint {}", joint.name);
            if joint_names.insert(joint.name.as_str(), j).is_some() {
                return Err(Checker::new(file).custom(
                    &field,
                    &joint.name,
                    "names a joint already named: joint names must be unique",
                ));
            }
            let link = |end: &str, name: &str| {
                by_name.get(name).copied().ok_or_else(|| {
                    Checker::new(file).custom::<ScenarioError>(
                        &format!("{field}.{end}"),
                        name,
                        "names no link of the URDF",
                    )
                })
            };
            link("parent", &joint.parent.link)?;
            let child = link("child", &joint.child.link)?;
            if let Some(other) = joint_of[child] {
                return Err(Checker::new(file).custom(
                    &format!("{field}.child"),
                    &joint.child.link,
                    &format!(
                        "already hangs on joint `{}`: a link has one parent joint",
                        robot.joints[other].name
                    ),
                ));
            }
            joint_of[child] = Some(j);
        }
        let mut roots = (0..robot.links.len()).filter(|&l| joint_of[l].is_none());
        let root = roots.next().ok_or_else(|| {
            Checker::new(file).custom::<ScenarioError>(
                "robot",
                &robot.name,
                "has no root link: its joints make a loop",
            )
        })?;
        if let Some(second) = roots.next() {
            return Err(Checker::new(file).custom(
                &format!("link {}", robot.links[second].name),
                &robot.links[second].name,
                &format!(
                    "hangs on no joint: a rover is one tree from its root link `{}` (the chassis)",
                    robot.links[root].name
                ),
            ));
        }
        let mut tree = Tree {
            robot,
            file,
            by_name,
            joint_of,
            order: Vec::with_capacity(robot.links.len()),
            rotation: vec![DMat3::IDENTITY; robot.links.len()],
            position: vec![DVec3::ZERO; robot.links.len()],
        };
        let mut placed = vec![false; robot.links.len()];
        for l in std::iter::once(root).chain(0..robot.links.len()) {
            // The links from `l` up to the first placed one (or the root), then placed top down.
            let mut up = vec![l];
            while let Some(j) = tree.joint_of[*up.last().expect("not empty")] {
                let parent = tree.by_name[robot.joints[j].parent.link.as_str()];
                if placed[parent] {
                    break;
                }
                if up.contains(&parent) {
                    return Err(Checker::new(file).custom(
                        &format!("joint {}", robot.joints[j].name),
                        &robot.joints[j].name,
                        "makes a loop: following the parents leads back to its child",
                    ));
                }
                up.push(parent);
            }
            for &k in up.iter().rev() {
                if !placed[k] {
                    placed[k] = true;
                    tree.place(k);
                }
            }
        }
        Ok(tree)
    }

    /// Appends link `l` (its parent placed) to the order, with its frame.
    fn place(&mut self, l: usize) {
        if let Some(j) = self.joint_of[l] {
            let joint = &self.robot.joints[j];
            let parent = self.parent_link(joint);
            let turn = frames::rotation(joint.origin.rpy.0);
            self.rotation[l] = self.rotation[parent] * turn;
            self.position[l] = self.position[parent]
                + self.rotation[parent] * DVec3::from_array(joint.origin.xyz.0);
        }
        self.order.push(l);
    }

    fn parent_link(&self, joint: &Joint) -> usize {
        self.by_name[joint.parent.link.as_str()]
    }

    fn child_link(&self, joint: &Joint) -> usize {
        self.by_name[joint.child.link.as_str()]
    }

    fn name(&self, l: usize) -> &'a str {
        &self.robot.links[l].name
    }

    /// Link `l` as a body; `wheel`: its joint is held fixed.
    fn body(&self, l: usize, wheel: bool) -> Result<BodyDescription, ScenarioError> {
        let link = &self.robot.links[l];
        let r = self.rotation[l];
        let visuals = link
            .visual
            .iter()
            .filter_map(|v| {
                let center = r * DVec3::from_array(v.origin.xyz.0);
                frames::visual(&v.geometry, center, r * frames::rotation(v.origin.rpy.0))
            })
            .collect();
        Ok(BodyDescription {
            name: link.name.clone(),
            parent: self.joint_of[l].map(|j| self.robot.joints[j].parent.link.clone()),
            joint: self.joint(l, wheel)?,
            mass: self.mass(l)?,
            visuals,
        })
    }

    /// How link `l` hangs on its parent.
    fn joint(&self, l: usize, wheel: bool) -> Result<JointDescription, ScenarioError> {
        let Some(j) = self.joint_of[l] else {
            return Ok(JointDescription::Root);
        };
        let joint = &self.robot.joints[j];
        let field = format!("joint {}", joint.name);
        let origin_m = (self.rotation[self.parent_link(joint)]
            * DVec3::from_array(joint.origin.xyz.0))
        .to_array();
        let moving = match joint.joint_type {
            JointType::Fixed => false,
            JointType::Revolute | JointType::Continuous => true,
            ref other => {
                return Err(Checker::new(self.file).custom(
                    &format!("{field}.type"),
                    kind(other),
                    "a rover's joints are revolute, continuous or fixed",
                ));
            }
        };
        if let (false, Some(m)) = (moving, &joint.mimic) {
            return Err(Checker::new(self.file).custom(
                &format!("{field}.mimic"),
                &m.joint,
                "a fixed joint cannot mimic another: make it revolute",
            ));
        }
        if !moving || wheel {
            return Ok(JointDescription::Fixed { origin_m });
        }
        let axis = self.rotation[l] * DVec3::from_array(joint.axis.xyz.0);
        if axis.length() == 0.0 {
            return Err(Checker::new(self.file).custom(
                &format!("{field}.axis"),
                format!("{:?}", joint.axis.xyz.0),
                "must not be zero",
            ));
        }
        let axis = axis.to_array();
        let Some(mimic) = &joint.mimic else {
            return Ok(JointDescription::Revolute {
                name: joint.name.clone(),
                origin_m,
                axis,
            });
        };
        if let Some(offset) = mimic.offset.filter(|o| *o != 0.0) {
            return Err(Checker::new(self.file).custom(
                &format!("{field}.mimic.offset"),
                offset,
                "must be 0: a coupled joint turns by a ratio of the other's angle, both 0 together",
            ));
        }
        Ok(JointDescription::Mimic {
            name: joint.name.clone(),
            of: mimic.joint.clone(),
            ratio: mimic.multiplier.unwrap_or(1.0),
            origin_m,
            axis,
        })
    }

    /// Link `l`'s inertial as a mass part in its frame with rover axes; none for a link without one.
    fn mass(&self, l: usize) -> Result<Vec<MassPart>, ScenarioError> {
        let link = &self.robot.links[l];
        let inertial = &link.inertial;
        let i = &inertial.inertia;
        let mass_kg = inertial.mass.value;
        let inertia = [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz];
        if mass_kg == 0.0 && inertia.iter().all(|x| *x == 0.0) {
            return Ok(Vec::new());
        }
        if !(mass_kg > 0.0 && mass_kg.is_finite()) {
            return Err(Checker::new(self.file).custom(
                &format!("link {}.inertial.mass", link.name),
                mass_kg,
                "must be a finite number > 0 kg (leave <inertial> out of a massless link)",
            ));
        }
        let r = self.rotation[l];
        Ok(vec![MassPart::Inertial {
            mass_kg,
            com_m: (r * DVec3::from_array(inertial.origin.xyz.0)).to_array(),
            inertia_kgm2: frames::inertia(i, r * frames::rotation(inertial.origin.rpy.0)),
        }])
    }

    /// The wheels `source` names, with their links.
    fn wheels(&self, source: &UrdfSource) -> Result<Vec<(usize, WheelDescription)>, ScenarioError> {
        if source.wheels.is_empty() {
            return Err(Checker::new(self.file).custom(
                "rover.wheels",
                "[]",
                "names no wheel: list the wheel links",
            ));
        }
        let mut wheels = Vec::with_capacity(source.wheels.len());
        for (k, name) in source.wheels.iter().enumerate() {
            let field = format!("rover.wheels[{k}]");
            let l = *self.by_name.get(name.as_str()).ok_or_else(|| {
                Checker::new(self.file).custom::<ScenarioError>(
                    &field,
                    name,
                    "names no link of the URDF",
                )
            })?;
            if self.joint_of[l].is_none() {
                return Err(Checker::new(self.file).custom(
                    &field,
                    name,
                    "is the root link (the chassis): a wheel hangs on a joint",
                ));
            }
            let c = frames::collision_cylinder(&self.robot.links[l], self.rotation[l]).ok_or_else(
                || {
                    Checker::new(self.file).custom::<ScenarioError>(
                        &field,
                        name,
                        "the wheel's link needs a <collision> cylinder: its radius and length \
                         are the wheel's radius and width, its axis the axle",
                    )
                },
            )?;
            if c.center.length() > 1e-9 {
                return Err(Checker::new(self.file).custom(
                    &field,
                    name,
                    &format!(
                        "its collision cylinder is centred at {:?} m: it must be on the link's \
                         origin (the wheel centre)",
                        c.center.to_array()
                    ),
                ));
            }
            wheels.push((
                l,
                WheelDescription {
                    name: name.strip_prefix("wheel_").unwrap_or(name).to_string(),
                    body: name.clone(),
                    radius_m: c.radius_m,
                    width_m: c.length_m,
                    axle: c.axis.to_array(),
                },
            ));
        }
        Ok(wheels)
    }
}

/// A joint type as URDF writes it.
fn kind(t: &JointType) -> &'static str {
    match t {
        JointType::Revolute => "revolute",
        JointType::Continuous => "continuous",
        JointType::Prismatic => "prismatic",
        JointType::Fixed => "fixed",
        JointType::Floating => "floating",
        JointType::Planar => "planar",
        JointType::Spherical => "spherical",
    }
}

#[cfg(test)]
mod tests;
