//! A tree description (`scenario::RoverDescription`, from RON or URDF) compiled into the dynamics'
//! tree: bodies on fixed joints merge into the body they hang from (their mass and shapes move with
//! it), each revolute joint gets a coordinate — the suspension's first in body order, then the arm's in
//! chain order — and a mimic joint turns with the coordinate it follows, times its ratio. Every
//! mistake is refused with the description's file and the field path.

mod names;
mod parts;

use std::collections::HashMap;

use super::arm_ground::ArmPoint;
use super::family::RoverLayout;
use super::layout::{
    ArmJoints, Layout, MAX_ARM_JOINTS, MAX_VISUAL_BODIES, MAX_WHEELS, MIN_ARM_JOINTS,
};
use super::mass_props::MassProps;
use super::validate::Checker;
use super::{Body, BodyRole, ToolBody, Wheel};
use crate::dynamics::{DynBody, MAX_BODIES, MAX_DOFS, Tree};
use crate::math::{DMat3, DQuat, DVec3, Pose};
use crate::scenario::{JointDescription, MassPart, RoverDescription, ScenarioError};
use names::body_index;
use parts::{mass_part, unit, vec3, visual};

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
    let v3 = |field: &str, v: [f64; 3]| vec3(c, field, v);
    let unit = |field: &str, v: [f64; 3]| unit(c, field, v);
    let chassis_origin = v3("rover.chassis_origin_m", d.chassis_origin_m)?;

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
    let arm = &d.arm;
    if !(MIN_ARM_JOINTS..=MAX_ARM_JOINTS).contains(&arm.joints.len()) {
        return Err(c.custom(
            "rover.arm.joints",
            format!("{} joints", arm.joints.len()),
            &format!("an arm has {MIN_ARM_JOINTS} to {MAX_ARM_JOINTS} joints"),
        ));
    }
    let mut arm_bodies_desc = Vec::with_capacity(arm.joints.len());
    for (k, j) in arm.joints.iter().enumerate() {
        let body = *revolute.get(j.as_str()).ok_or_else(|| {
            c.custom(
                &format!("rover.arm.joints[{k}]"),
                j,
                "names no revolute joint of the bodies",
            )
        })?;
        if arm_bodies_desc.contains(&body) {
            return Err(c.custom(&format!("rover.arm.joints[{k}]"), j, "is listed twice"));
        }
        arm_bodies_desc.push(body);
    }
    let mut dof_of: HashMap<usize, usize> = HashMap::new();
    let mut joint_names = Vec::new();
    for (i, b) in d.bodies.iter().enumerate() {
        if let JointDescription::Revolute { name, .. } = &b.joint
            && !arm_bodies_desc.contains(&i)
        {
            dof_of.insert(i, joint_names.len());
            joint_names.push(name.clone());
        }
    }
    let first_arm_dof = joint_names.len();
    for (k, &b) in arm_bodies_desc.iter().enumerate() {
        dof_of.insert(b, first_arm_dof + k);
        joint_names.push(arm.joints[k].clone());
    }
    if joint_names.len() > MAX_DOFS {
        return Err(c.custom(
            "rover.bodies",
            format!("{} revolute joints", joint_names.len()),
            &format!("at most {MAX_DOFS} joint coordinates are supported"),
        ));
    }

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
                (v3(&format!("{f}.origin_m"), *origin_m)?, None)
            }
            JointDescription::Revolute { origin_m, axis, .. } => (
                v3(&format!("{f}.origin_m"), *origin_m)?,
                Some((dof_of[&i], 1.0, unit(&format!("{f}.axis"), *axis)?)),
            ),
            JointDescription::Mimic {
                name,
                of,
                ratio,
                origin_m,
                axis,
            } => {
                let Some(&leader) = revolute.get(of.as_str()) else {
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
                    v3(&format!("{f}.origin_m"), *origin_m)?,
                    Some((dof_of[&leader], *ratio, unit(&format!("{f}.axis"), *axis)?)),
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
    let tree = Tree::new(dyn_bodies).map_err(|e| c.custom("rover.bodies", "", &e.to_string()))?;

    // Wheels.
    if d.wheels.is_empty() || d.wheels.len() > MAX_WHEELS {
        return Err(c.custom(
            "rover.wheels",
            format!("{} wheels", d.wheels.len()),
            &format!("a rover has 1 to {MAX_WHEELS} wheels"),
        ));
    }
    let mut wheels = Vec::with_capacity(d.wheels.len());
    let mut wheel_bodies = Vec::with_capacity(d.wheels.len());
    let mut wheel_names: Vec<String> = Vec::with_capacity(d.wheels.len());
    for (w, spec) in d.wheels.iter().enumerate() {
        let f = format!("rover.wheels[{w}]");
        let body = *names.by_name.get(spec.body.as_str()).ok_or_else(|| {
            c.custom(
                &format!("{f}.body"),
                &spec.body,
                "names no body of the rover",
            )
        })?;
        if wheel_names.contains(&spec.name) {
            return Err(c.custom(
                &format!("{f}.name"),
                &spec.name,
                "names a wheel already named",
            ));
        }
        if spec.name.is_empty() || spec.name.contains([':', ',']) {
            return Err(c.custom(
                &format!("{f}.name"),
                &spec.name,
                "must be a short name without `:` or `,` (it heads record columns)",
            ));
        }
        let p = placed[body];
        wheels.push(Wheel {
            dyn_body: p.group,
            center: p.offset,
            axle: unit(&format!("{f}.axle"), spec.axle)?,
            radius_m: c.positive(&format!("{f}.radius_m"), spec.radius_m)?,
            width_m: c.positive(&format!("{f}.width_m"), spec.width_m)?,
        });
        wheel_bodies.push(body);
        wheel_names.push(spec.name.clone());
    }
    let (radius, width) = (wheels[0].radius_m, wheels[0].width_m);
    if let Some(w) = wheels
        .iter()
        .position(|x| x.radius_m != radius || x.width_m != width)
    {
        return Err(c.custom(
            &format!("rover.wheels[{w}].radius_m"),
            wheels[w].radius_m,
            "every wheel must have the first one's radius and width (placement and the soil model take one size)",
        ));
    }

    // The arm: a chain, each joint's body a child of the one before, the tool fixed to the last.
    let arm_groups: Vec<usize> = arm_bodies_desc.iter().map(|&b| placed[b].group).collect();
    for k in 1..arm_groups.len() {
        let parent = tree.bodies[arm_groups[k]].parent;
        if parent != Some(arm_groups[k - 1]) {
            return Err(c.custom(
                &format!("rover.arm.joints[{k}]"),
                &arm.joints[k],
                &format!(
                    "does not hang from the arm's previous joint `{}`: the arm is a chain",
                    arm.joints[k - 1]
                ),
            ));
        }
    }
    let last = *arm_groups.last().expect("3 or more joints");
    let tool_body = *names
        .by_name
        .get(arm.tool.as_str())
        .ok_or_else(|| c.custom("rover.arm.tool", &arm.tool, "names no body of the rover"))?;
    if placed[tool_body].group != last
        || !matches!(d.bodies[tool_body].joint, JointDescription::Fixed { .. })
    {
        return Err(c.custom(
            "rover.arm.tool",
            &arm.tool,
            &format!(
                "is not fixed to the arm's last joint `{}`: the arm chain must end at the tool",
                arm.joints[arm.joints.len() - 1]
            ),
        ));
    }
    let mount = v3("rover.arm.tool_mount_m", arm.tool_mount_m)?;
    let tip = v3("rover.arm.tool_tip_m", arm.tool_tip_m)?;
    let axis = (tip - mount).try_normalize().ok_or_else(|| {
        c.custom(
            "rover.arm.tool_tip_m",
            format!("{:?}", arm.tool_tip_m),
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
    let mut arm_points = Vec::with_capacity(arm.ground_points.len() + 1);
    for (k, gp) in arm.ground_points.iter().enumerate() {
        let f = format!("rover.arm.ground_points[{k}]");
        let body = *names.by_name.get(gp.body.as_str()).ok_or_else(|| {
            c.custom(&format!("{f}.body"), &gp.body, "names no body of the rover")
        })?;
        let p = placed[body];
        arm_points.push(ArmPoint {
            name: gp.name.clone(),
            dyn_body: p.group,
            local: p.offset + v3(&format!("{f}.point_m"), gp.point_m)?,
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

    // Bodies as drawn.
    let mut bodies = Vec::with_capacity(d.bodies.len());
    for (i, b) in d.bodies.iter().enumerate() {
        let role = if i == 0 {
            BodyRole::Chassis
        } else if let Some(w) = wheel_bodies.iter().position(|&x| x == i) {
            BodyRole::Wheel(w)
        } else if i == tool_body {
            BodyRole::Tool
        } else if arm_bodies_desc.contains(&i) {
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
            joint_names,
            arm: ArmJoints {
                first_dof: first_arm_dof,
                count: arm.joints.len(),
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

/// Mass of every body but the chassis's own parts, kg (what a total mass leaves for the chassis).
pub fn non_chassis_mass_kg(d: &RoverDescription) -> f64 {
    d.bodies[1..]
        .iter()
        .flat_map(|b| &b.mass)
        .map(MassPart::mass_kg)
        .sum()
}
