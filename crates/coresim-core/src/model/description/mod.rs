//! A tree description (`scenario::RoverDescription`, from RON or URDF) compiled into the dynamics'
//! tree: bodies on fixed joints merge into the body they hang from (their mass and shapes move with
//! it), each revolute joint gets a coordinate — the suspension's first in body order, then the arm's in
//! chain order — and a mimic joint turns with the coordinate it follows, times its ratio. Every
//! mistake is refused with the description's file and the field path.

mod arm;
mod names;
mod parts;
mod wheels;

use std::collections::HashMap;

use super::family::RoverLayout;
use super::layout::{ArmJoints, Layout, MAX_ARM_JOINTS, MAX_VISUAL_BODIES, MIN_ARM_JOINTS};
use super::mass_props::MassProps;
use super::{Body, BodyRole};
use crate::check::Checker;
use crate::dynamics::{DynBody, MAX_BODIES, MAX_DOFS, Tree};
use crate::math::{DMat3, DQuat, DVec3, Pose};
use crate::scenario::{JointDescription, MassPart, RoverDescription, ScenarioError};
use arm::{ArmParts, arm};
use names::{Names, body_index};
use parts::{mass_part, unit, vec3, visual};
use wheels::{Wheels, wheels};

/// Where a description body ends up: its rigid group (dynamic body) and its frame's offset in it.
#[derive(Clone, Copy)]
struct Placed {
    group: usize,
    offset: DVec3,
    /// Its origin in the rover frame at zero joint angles, m.
    rover: DVec3,
}

/// A rigid group: the description body on its moving joint (or the chassis) and what hangs fixed on
/// it.
#[derive(Clone, Copy)]
struct Group {
    body: usize,
    /// Coordinate and ratio (`None` for the chassis).
    dof: Option<(usize, f64)>,
    /// Joint point in the parent group's frame, m.
    origin: DVec3,
    /// Unit joint axis.
    axis: DVec3,
}

/// Compiles `d`; `c` names its file.
pub fn compile_description(
    c: &Checker,
    d: &RoverDescription,
) -> Result<RoverLayout, ScenarioError> {
    let names = body_index(c, d)?;
    let chassis_origin = vec3(c, "rover.chassis_origin_m", d.chassis_origin_m)?;
    let coords = coordinates(c, d)?;
    let (placed, groups) = place(c, d, &names, &coords, chassis_origin)?;
    let tree = tree(c, d, &names, &placed, &groups)?;
    let Wheels {
        wheels,
        bodies: wheel_bodies,
        names: wheel_names,
        radius,
        width,
    } = wheels(c, d, &names, &placed)?;
    let ArmParts {
        groups: arm_groups,
        last,
        tool_body,
        tool,
        points: arm_points,
    } = arm(c, d, &names, &placed, &tree, &coords)?;

    // Bodies as drawn.
    let mut bodies = Vec::with_capacity(d.bodies.len());
    for (i, b) in d.bodies.iter().enumerate() {
        let role = if i == 0 {
            BodyRole::Chassis
        } else if let Some(w) = wheel_bodies.iter().position(|&x| x == i) {
            BodyRole::Wheel(w)
        } else if i == tool_body {
            BodyRole::Tool
        } else if coords.arm_bodies.contains(&i) {
            BodyRole::ArmLink
        } else {
            BodyRole::Linkage
        };
        let shapes = b
            .visuals
            .iter()
            .enumerate()
            .map(|(k, v)| visual(c, &format!("rover.bodies[{i}].visuals[{k}]"), v))
            .collect::<Result<_, _>>()?;
        bodies.push(Body {
            name: b.name.clone(),
            role,
            dyn_body: placed[i].group,
            offset: Pose::new(placed[i].offset, DQuat::IDENTITY),
            shapes,
        });
    }
    c.finite("rover.heading_deg", d.heading_deg)?;
    Ok(RoverLayout {
        total_mass_kg: tree.mass_kg(),
        tree,
        heading_deg: d.heading_deg,
        wheel_radius_m: radius,
        wheel_width_m: width,
        wheel_radius_field: "rover.wheels[0].radius_m",
        wheel_centers: wheel_bodies.iter().map(|&b| placed[b].rover).collect(),
        bodies,
        wheels,
        tool,
        layout: Layout {
            wheel_names,
            joint_names: coords.joint_names,
            arm: ArmJoints {
                first_dof: coords.first_arm_dof,
                count: d.arm.joints.len(),
            },
            tool_body,
            wheel_bodies,
        },
        chassis_com: chassis_origin,
        tool_dyn_body: last,
        arm_bodies: arm_groups,
        arm_points,
    })
}

/// The joints' coordinates: revolute joints by name (their body), the suspension's coordinates first
/// in body order, then the arm's in chain order.
struct Coordinates<'a> {
    revolute: HashMap<&'a str, usize>,
    /// The body of each arm joint, base to tool.
    arm_bodies: Vec<usize>,
    /// The coordinate of each revolute joint's body.
    dof_of: HashMap<usize, usize>,
    joint_names: Vec<String>,
    first_arm_dof: usize,
}

fn coordinates<'a>(c: &Checker, d: &'a RoverDescription) -> Result<Coordinates<'a>, ScenarioError> {
    // Revolute joints: names and which coordinate each gets (suspension first, then the arm's).
    let mut revolute: HashMap<&str, usize> = HashMap::new();
    for (i, b) in d.bodies.iter().enumerate() {
        if let JointDescription::Revolute { name, .. } = &b.joint
            && revolute.insert(name.as_str(), i).is_some()
        {
            return Err(c.custom(
                &format!("rover.bodies[{i}].joint.name"),
                name,
                "names a joint already named: joint names must be unique",
            ));
        }
    }
    if !(MIN_ARM_JOINTS..=MAX_ARM_JOINTS).contains(&d.arm.joints.len()) {
        return Err(c.custom(
            "rover.d.arm.joints",
            format!("{} joints", d.arm.joints.len()),
            &format!("an arm has {MIN_ARM_JOINTS} to {MAX_ARM_JOINTS} joints"),
        ));
    }
    let mut arm_bodies = Vec::with_capacity(d.arm.joints.len());
    for (k, j) in d.arm.joints.iter().enumerate() {
        let body = *revolute.get(j.as_str()).ok_or_else(|| {
            c.custom::<ScenarioError>(
                &format!("rover.d.arm.joints[{k}]"),
                j,
                "names no revolute joint of the bodies",
            )
        })?;
        if arm_bodies.contains(&body) {
            return Err(c.custom(&format!("rover.d.arm.joints[{k}]"), j, "is listed twice"));
        }
        arm_bodies.push(body);
    }
    let mut dof_of: HashMap<usize, usize> = HashMap::new();
    let mut joint_names = Vec::new();
    for (i, b) in d.bodies.iter().enumerate() {
        if let JointDescription::Revolute { name, .. } = &b.joint
            && !arm_bodies.contains(&i)
        {
            dof_of.insert(i, joint_names.len());
            joint_names.push(name.clone());
        }
    }
    let first_arm_dof = joint_names.len();
    for (k, &b) in arm_bodies.iter().enumerate() {
        dof_of.insert(b, first_arm_dof + k);
        joint_names.push(d.arm.joints[k].clone());
    }
    if joint_names.len() > MAX_DOFS {
        return Err(c.custom(
            "rover.bodies",
            format!("{} revolute joints", joint_names.len()),
            &format!("at most {MAX_DOFS} joint coordinates are supported"),
        ));
    }

    Ok(Coordinates {
        revolute,
        arm_bodies,
        dof_of,
        joint_names,
        first_arm_dof,
    })
}

/// Each body's rigid group and offset in it, and the groups (the chassis, then each body on a moving
/// joint, in body order).
fn place(
    c: &Checker,
    d: &RoverDescription,
    names: &Names,
    coords: &Coordinates,
    chassis_origin: DVec3,
) -> Result<(Vec<Placed>, Vec<Group>), ScenarioError> {
    // Rigid groups, in body order: the chassis, then every body on a moving joint.
    let mut placed: Vec<Placed> = Vec::with_capacity(d.bodies.len());
    let mut groups: Vec<Group> = Vec::new();
    for (i, b) in d.bodies.iter().enumerate() {
        let f = format!("rover.bodies[{i}].joint");
        if i == 0 {
            placed.push(Placed {
                group: 0,
                offset: DVec3::ZERO,
                rover: chassis_origin,
            });
            groups.push(Group {
                body: 0,
                dof: None,
                origin: DVec3::ZERO,
                axis: DVec3::ZERO,
            });
            continue;
        }
        let parent = placed[names.parent[i]];
        let (origin, moving) = match &b.joint {
            JointDescription::Root => {
                return Err(c.custom(&f, "Root", "only the first body (the chassis) is the root"));
            }
            JointDescription::Fixed { origin_m } => {
                (vec3(c, &format!("{f}.origin_m"), *origin_m)?, None)
            }
            JointDescription::Revolute { origin_m, axis, .. } => (
                vec3(c, &format!("{f}.origin_m"), *origin_m)?,
                Some((
                    coords.dof_of[&i],
                    1.0,
                    unit(c, &format!("{f}.axis"), *axis)?,
                )),
            ),
            JointDescription::Mimic {
                name,
                of,
                ratio,
                origin_m,
                axis,
            } => {
                let Some(&leader) = coords.revolute.get(of.as_str()) else {
                    let mimic = d.bodies.iter().any(
                        |o| matches!(&o.joint, JointDescription::Mimic { name: n, .. } if n == of),
                    );
                    let why = if of == name {
                        "follows itself: a mimic follows a revolute joint"
                    } else if mimic {
                        "follows another mimic joint: a mimic follows a revolute joint"
                    } else {
                        "names no revolute joint"
                    };
                    return Err(c.custom(&format!("{f}.of"), of, why));
                };
                c.finite(&format!("{f}.ratio"), *ratio)?;
                if *ratio == 0.0 {
                    return Err(c.custom(
                        &format!("{f}.ratio"),
                        ratio,
                        "must not be 0 (use Fixed)",
                    ));
                }
                (
                    vec3(c, &format!("{f}.origin_m"), *origin_m)?,
                    Some((
                        coords.dof_of[&leader],
                        *ratio,
                        unit(c, &format!("{f}.axis"), *axis)?,
                    )),
                )
            }
        };
        let rover = parent.rover + origin;
        match moving {
            None => placed.push(Placed {
                group: parent.group,
                offset: parent.offset + origin,
                rover,
            }),
            Some((dof, ratio, axis)) => {
                placed.push(Placed {
                    group: groups.len(),
                    offset: DVec3::ZERO,
                    rover,
                });
                groups.push(Group {
                    body: i,
                    dof: Some((dof, ratio)),
                    origin: parent.offset + origin,
                    axis,
                });
            }
        }
    }
    if groups.len() > MAX_BODIES {
        return Err(c.custom(
            "rover.bodies",
            format!("{} moving bodies", groups.len()),
            &format!("at most {MAX_BODIES} rigid bodies (the chassis and one per moving joint)"),
        ));
    }
    if d.bodies.len() > MAX_VISUAL_BODIES {
        return Err(c.custom(
            "rover.bodies",
            format!("{} bodies", d.bodies.len()),
            &format!("at most {MAX_VISUAL_BODIES} bodies"),
        ));
    }
    Ok((placed, groups))
}

/// The dynamics' tree: each group's mass (its own parts, then its fixed bodies'), joint and parent.
fn tree(
    c: &Checker,
    d: &RoverDescription,
    names: &Names,
    placed: &[Placed],
    groups: &[Group],
) -> Result<Tree, ScenarioError> {
    // Mass: each group's own parts, then its fixed bodies' parts, about the group's frame. With a
    // total mass the chassis body's own parts are scaled to make it up.
    let scale = match d.total_mass_kg {
        None => 1.0,
        Some(total) => {
            c.positive("rover.total_mass_kg", total)?;
            let rest = non_chassis_mass_kg(d);
            let own: f64 = d.bodies[0].mass.iter().map(MassPart::mass_kg).sum();
            if total <= rest || own <= 0.0 {
                return Err(c.custom(
                    "rover.total_mass_kg",
                    total,
                    &format!("is not more than the bodies other than the chassis ({rest:.3} kg)"),
                ));
            }
            (total - rest) / own
        }
    };
    let mut parts: Vec<Vec<MassProps>> = vec![Vec::new(); groups.len()];
    for (i, b) in d.bodies.iter().enumerate() {
        let p = placed[i];
        for (k, part) in b.mass.iter().enumerate() {
            let props = mass_part(c, &format!("rover.bodies[{i}].mass[{k}]"), part)?;
            let s = if i == 0 { scale } else { 1.0 };
            parts[p.group].push(MassProps {
                mass: props.mass * s,
                com: p.offset + props.com,
                inertia: props.inertia * s,
            });
        }
    }
    let mut dyn_bodies = Vec::with_capacity(groups.len());
    for (
        g,
        &Group {
            body,
            dof,
            origin,
            axis,
        },
    ) in groups.iter().enumerate()
    {
        let m = match parts[g].as_slice() {
            [] => MassProps {
                mass: 0.0,
                com: DVec3::ZERO,
                inertia: DMat3::ZERO,
            },
            [one] => *one,
            many => MassProps::combine(many),
        };
        if m.mass <= 0.0 {
            return Err(c.custom(
                &format!("rover.bodies[{body}].mass"),
                m.mass,
                "a moving body (with what is fixed to it) needs a mass > 0 kg",
            ));
        }
        let parent = (g > 0).then(|| placed[names.parent[body]].group);
        dyn_bodies.push(DynBody {
            parent,
            origin,
            axis,
            dof,
            mass_kg: m.mass,
            com: m.com,
            inertia: m.inertia,
        });
    }
    Tree::new(dyn_bodies).map_err(|e| c.custom("rover.bodies", "", &e.to_string()))
}

/// Mass of every body but the chassis's own parts, kg (what a total mass leaves for the chassis).
pub fn non_chassis_mass_kg(d: &RoverDescription) -> f64 {
    d.bodies[1..]
        .iter()
        .flat_map(|b| &b.mass)
        .map(MassPart::mass_kg)
        .sum()
}
