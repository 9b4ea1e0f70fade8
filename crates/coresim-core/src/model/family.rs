//! The parametric rocker-bogie family: the kinematic tree, the visual bodies and the wheels of a
//! six-wheel rocker-bogie (Rocky 8 by default) or a four-wheel rocker rover, with an arm of any number
//! of links, from the scenario's rover and arm sections. All positions are first laid out in the rover
//! frame (x forward, y left, z up, origin on the ground under the chassis centre) with the arm at zero
//! joint angles, where every body frame is parallel to the rover frame.
//!
//! Six wheels: a rocker on each side carries the front wheel and, at its rear end, a bogie with the
//! middle and rear wheels. Four wheels: each rocker carries the front and the rear wheel, no bogies.
//! Either way the rockers are coupled by the differential (`rocker_r = −rocker_l`), one coordinate.

use super::layout::{ArmJoints, Layout, MAX_ARM_JOINTS, MIN_ARM_JOINTS};
use super::mass_props::MassProps;
use super::plausibility::MAX_ROVER_LENGTH_M;
use super::{Body, BodyRole, ToolBody, VisualShape, Wheel};
use crate::check::Checker;
use crate::dynamics::{DynBody, Tree};
use crate::math::{DVec3, Pose};
use crate::scenario::{ArmSpec, LinkSpec, RoverSpec, ScenarioError};

/// Everything `compile` needs from the geometry, whichever way the rover was described.
pub struct RoverLayout {
    pub tree: Tree,
    /// Total mass, kg (as the scenario states it: the family's `rover.total_mass_kg`).
    pub total_mass_kg: f64,
    /// Yaw about the terrain normal where the scenario stands the rover, degrees.
    pub heading_deg: f64,
    /// Radius and width of the wheels (one size for all), m.
    pub wheel_radius_m: f64,
    pub wheel_width_m: f64,
    /// The field that states the wheel radius (for messages).
    pub wheel_radius_field: &'static str,
    pub bodies: Vec<Body>,
    pub wheels: Vec<Wheel>,
    pub tool: ToolBody,
    pub layout: Layout,
    /// Chassis centre of mass in the rover frame, m.
    pub chassis_com: DVec3,
    /// Wheel centres in the rover frame (origin on the ground under the chassis centre), m.
    pub wheel_centers: Vec<DVec3>,
    /// Dynamic body that carries the tool (the last arm link).
    pub tool_dyn_body: usize,
    /// Dynamic body of each arm link, base to tool.
    pub arm_bodies: Vec<usize>,
    /// The arm's points kept out of the ground, the tool tip last.
    pub arm_points: Vec<super::arm_ground::ArmPoint>,
}

/// Validates the family's fields in `r` and the arm's in `a` and lays the member out.
pub fn compile_family(
    c: &Checker,
    r: &RoverSpec,
    a: &ArmSpec,
) -> Result<RoverLayout, ScenarioError> {
    if r.wheels != 4 && r.wheels != 6 {
        return Err(c.custom(
            "rover.wheels",
            r.wheels,
            "the rocker-bogie family has 6 wheels (rocker and bogie each side) or 4 (a rocker each side)",
        ));
    }
    c.positive("rover.total_mass_kg", r.total_mass_kg)?;
    c.finite("rover.heading_deg", r.heading_deg)?;
    c.positive("rover.wheel_radius_m", r.wheel_radius_m)?;
    c.positive("rover.wheel_width_m", r.wheel_width_m)?;
    c.positive("rover.wheel_mass_kg", r.wheel_mass_kg)?;
    c.positive_at_most(
        "rover.wheel_spacing_m",
        r.wheel_spacing_m,
        MAX_ROVER_LENGTH_M,
    )?;
    c.positive_at_most("rover.track_half_m", r.track_half_m, MAX_ROVER_LENGTH_M)?;
    c.positive("rover.rocker_mass_kg", r.rocker_mass_kg)?;
    c.positive("rover.bogie_mass_kg", r.bogie_mass_kg)?;
    c.positive_at_most(
        "rover.rocker_pivot_height_m",
        r.rocker_pivot_height_m,
        MAX_ROVER_LENGTH_M,
    )?;
    c.positive_at_most(
        "rover.bogie_pivot_height_m",
        r.bogie_pivot_height_m,
        MAX_ROVER_LENGTH_M,
    )?;
    c.positive_at_most(
        "rover.chassis_height_m",
        r.chassis_height_m,
        MAX_ROVER_LENGTH_M,
    )?;
    for (i, v) in r.chassis_size_m.iter().enumerate() {
        c.positive_at_most(
            &format!("rover.chassis_size_m[{i}]"),
            *v,
            MAX_ROVER_LENGTH_M,
        )?;
    }
    if r.track_half_m <= 0.5 * r.wheel_width_m + 0.025 {
        return Err(c.custom(
            "rover.track_half_m",
            r.track_half_m,
            "leaves no room for the rocker inside the wheel",
        ));
    }
    for (i, v) in a.mount_m.iter().enumerate() {
        c.finite(&format!("arm.mount_m[{i}]"), *v)?;
    }
    let joints = a.links.len();
    if !(MIN_ARM_JOINTS..=MAX_ARM_JOINTS).contains(&joints) {
        return Err(c.custom(
            "arm.links",
            format!("{joints} links"),
            &format!(
                "an arm has {MIN_ARM_JOINTS} to {MAX_ARM_JOINTS} joints, one link after each (a yaw, \
                 pitches, a roll)"
            ),
        ));
    }
    for (i, l) in a.links.iter().chain(std::iter::once(&a.tool)).enumerate() {
        let name = if i < joints {
            format!("arm.links[{i}]")
        } else {
            "arm.tool".to_string()
        };
        c.positive_at_most(&format!("{name}.length_m"), l.length_m, MAX_ROVER_LENGTH_M)?;
        c.positive(&format!("{name}.mass_kg"), l.mass_kg)?;
        c.positive_at_most(&format!("{name}.radius_m"), l.radius_m, MAX_ROVER_LENGTH_M)?;
    }
    let chassis_mass = r.total_mass_kg - family_non_chassis_mass_kg(r, a);
    if chassis_mass <= 0.0 {
        return Err(c.custom(
            "rover.total_mass_kg",
            r.total_mass_kg,
            &format!(
                "is not more than the wheels, rockers, bogies, arm and tool ({:.2} kg)",
                family_non_chassis_mass_kg(r, a)
            ),
        ));
    }
    Ok(layout(r, a, chassis_mass))
}

/// Masses of everything but the chassis, kg.
pub fn family_non_chassis_mass_kg(rover: &RoverSpec, arm: &ArmSpec) -> f64 {
    let sides = 2.0;
    let bogies = if rover.wheels == 6 {
        sides * rover.bogie_mass_kg
    } else {
        0.0
    };
    f64::from(rover.wheels) * rover.wheel_mass_kg
        + sides * rover.rocker_mass_kg
        + bogies
        + arm.links.iter().map(|l| l.mass_kg).sum::<f64>()
        + arm.tool.mass_kg
}

/// How an arm joint turns, by its place in the chain: the first a yaw (about z, its link vertical),
/// the last a roll (about the tool axis), the others pitches (about y, their links along x).
fn arm_joint_frame(k: usize, n: usize) -> (DVec3, DVec3) {
    match k {
        0 => (DVec3::Z, DVec3::Z),
        k if k + 1 == n => (DVec3::X, DVec3::X),
        _ => (DVec3::X, DVec3::Y),
    }
}

/// Lays out a member of the family. `chassis_mass_kg` is what the total leaves for the chassis (with
/// mast), kg. The rover and arm sections are validated by `compile` first (wheel count 4 or 6, arm
/// links within the supported count).
fn layout(rover: &RoverSpec, arm: &ArmSpec, chassis_mass_kg: f64) -> RoverLayout {
    let six = rover.wheels == 6;
    let r = rover.wheel_radius_m;
    let s = rover.wheel_spacing_m;
    let pivot_y = rover.track_half_m - 0.5 * rover.wheel_width_m - 0.025;
    let chassis_com = DVec3::new(0.0, 0.0, rover.chassis_height_m);
    let side = |y: f64| [y, -y];
    // Rover-frame points per side (left, right).
    let rocker_pivot = side(pivot_y).map(|y| DVec3::new(0.0, y, rover.rocker_pivot_height_m));
    let bogie_pivot = side(pivot_y).map(|y| DVec3::new(-0.5 * s, y, rover.bogie_pivot_height_m));
    let wheel_at = |x: f64, y: f64| DVec3::new(x, y, r);
    // Per side, front to rear: six wheels at +s, 0, −s; four at +s, −s (the same footprint).
    let xs: &[f64] = if six { &[s, 0.0, -s] } else { &[s, -s] };
    let per_side = xs.len();
    let wheel_centers: Vec<DVec3> = [rover.track_half_m, -rover.track_half_m]
        .iter()
        .flat_map(|&y| xs.iter().map(move |&x| wheel_at(x, y)))
        .collect();
    let wheel_props =
        |c: DVec3| MassProps::cylinder(rover.wheel_mass_kg, c, DVec3::Y, r, rover.wheel_width_m);

    // Dynamic bodies: chassis, rockers (left, right), bogies (six wheels), then the arm links.
    let rocker_body = |i: usize| 1 + i;
    let bogie_body = |i: usize| 3 + i;
    let arm0 = if six { 5 } else { 3 };
    let (differential, bogie_dof, arm_dof0) = (0, |i: usize| 1 + i, if six { 3 } else { 1 });

    // Arm joint points at zero angles (rover frame).
    let n = arm.links.len();
    let mount = DVec3::from_array(arm.mount_m);
    let frames: Vec<(DVec3, DVec3)> = (0..n).map(|k| arm_joint_frame(k, n)).collect();
    let mut joint = vec![mount; n];
    for k in 1..n {
        joint[k] = joint[k - 1] + frames[k - 1].0 * arm.links[k - 1].length_m;
    }
    let last = n - 1;
    let flange = joint[last] + DVec3::X * arm.links[last].length_m;
    let tip = flange + DVec3::X * arm.tool.length_m;
    let link_props = |k: usize, l: &LinkSpec| {
        let dir = frames[k].0;
        MassProps::cylinder(
            l.mass_kg,
            dir * (0.5 * l.length_m),
            dir,
            l.radius_m,
            l.length_m,
        )
    };
    let tool_props = MassProps::cylinder(
        arm.tool.mass_kg,
        flange - joint[last] + DVec3::X * (0.5 * arm.tool.length_m),
        DVec3::X,
        arm.tool.radius_m,
        arm.tool.length_m,
    );

    let revolute =
        |parent: usize, origin: DVec3, axis: DVec3, dof: (usize, f64), m: MassProps| DynBody {
            parent: Some(parent),
            origin,
            axis,
            dof: Some(dof),
            mass_kg: m.mass,
            com: m.com,
            inertia: m.inertia,
        };
    let chassis = MassProps::boxed(chassis_mass_kg, DVec3::ZERO, rover.chassis_size_m);
    let mut dyn_bodies = vec![DynBody {
        parent: None,
        origin: DVec3::ZERO,
        axis: DVec3::ZERO,
        dof: None,
        mass_kg: chassis.mass,
        com: chassis.com,
        inertia: chassis.inertia,
    }];
    // Which dynamic body carries each wheel, and that body's joint point (rover frame).
    let mut wheel_carrier = vec![(0, DVec3::ZERO); wheel_centers.len()];
    for (i, sign) in [(0usize, 1.0), (1, -1.0)] {
        let p = rocker_pivot[i];
        let front = wheel_centers[per_side * i];
        let rear_end = if six {
            bogie_pivot[i]
        } else {
            wheel_centers[per_side * i + 1]
        };
        let rod = MassProps::point_masses(
            rover.rocker_mass_kg,
            &[DVec3::ZERO, front - p, rear_end - p],
        );
        let rocker = if six {
            MassProps::combine(&[rod, wheel_props(front - p)])
        } else {
            MassProps::combine(&[rod, wheel_props(front - p), wheel_props(rear_end - p)])
        };
        dyn_bodies.push(revolute(
            0,
            p - chassis_com,
            DVec3::Y,
            (differential, sign),
            rocker,
        ));
        wheel_carrier[per_side * i] = (rocker_body(i), p);
        if !six {
            wheel_carrier[per_side * i + 1] = (rocker_body(i), p);
        }
    }
    if six {
        for i in 0..2 {
            let (p, b) = (rocker_pivot[i], bogie_pivot[i]);
            let (mid, rear) = (wheel_centers[3 * i + 1] - b, wheel_centers[3 * i + 2] - b);
            let rod = MassProps::point_masses(rover.bogie_mass_kg, &[DVec3::ZERO, mid, rear]);
            let bogie = MassProps::combine(&[rod, wheel_props(mid), wheel_props(rear)]);
            dyn_bodies.push(revolute(
                rocker_body(i),
                b - p,
                DVec3::Y,
                (bogie_dof(i), 1.0),
                bogie,
            ));
            wheel_carrier[3 * i + 1] = (bogie_body(i), b);
            wheel_carrier[3 * i + 2] = (bogie_body(i), b);
        }
    }
    for k in 0..n {
        let (parent, origin) = if k == 0 {
            (0, mount - chassis_com)
        } else {
            (arm0 + k - 1, joint[k] - joint[k - 1])
        };
        let mut m = link_props(k, &arm.links[k]);
        if k == last {
            m = MassProps::combine(&[m, tool_props]);
        }
        dyn_bodies.push(revolute(
            parent,
            origin,
            frames[k].1,
            (arm_dof0 + k, 1.0),
            m,
        ));
    }
    let tool_dyn_body = arm0 + last;

    let wheels: Vec<Wheel> = wheel_carrier
        .iter()
        .zip(&wheel_centers)
        .map(|(&(carrier, origin), &c)| Wheel {
            dyn_body: carrier,
            center: c - origin,
            axle: DVec3::Y,
            radius_m: r,
            width_m: rover.wheel_width_m,
        })
        .collect();

    let seg = |from: DVec3, to: DVec3, radius: f64| VisualShape::Segment { from, to, radius };
    let at = |dyn_body: usize, offset: DVec3, name: String, role, shapes: Vec<VisualShape>| Body {
        name,
        role,
        dyn_body,
        offset: Pose::new(offset, glam::DQuat::IDENTITY),
        shapes,
    };
    let half = DVec3::from_array(rover.chassis_size_m) * 0.5;
    let mast_base = DVec3::new(-0.15, 0.0, half.z);
    let wheel_names = wheel_names(rover);

    let mut bodies = vec![at(
        0,
        DVec3::ZERO,
        "chassis".into(),
        BodyRole::Chassis,
        vec![
            VisualShape::Box {
                center: DVec3::ZERO,
                half_extents: half,
            },
            seg(mast_base, mast_base + DVec3::Z * 0.45, 0.018),
            VisualShape::Box {
                center: mast_base + DVec3::Z * 0.48,
                half_extents: DVec3::new(0.04, 0.10, 0.035),
            },
        ],
    )];
    for (k, side) in ["l", "r"].iter().enumerate() {
        let p = rocker_pivot[k];
        let front = wheel_centers[per_side * k] - p;
        let rear_end = if six {
            bogie_pivot[k]
        } else {
            wheel_centers[per_side * k + 1]
        } - p;
        bodies.push(at(
            rocker_body(k),
            DVec3::ZERO,
            format!("rocker_{side}"),
            BodyRole::Linkage,
            vec![
                seg(DVec3::ZERO, front, 0.015),
                seg(DVec3::ZERO, rear_end, 0.015),
            ],
        ));
    }
    if six {
        for (k, side) in ["l", "r"].iter().enumerate() {
            let b = bogie_pivot[k];
            bodies.push(at(
                bogie_body(k),
                DVec3::ZERO,
                format!("bogie_{side}"),
                BodyRole::Linkage,
                vec![
                    seg(DVec3::ZERO, wheel_centers[3 * k + 1] - b, 0.013),
                    seg(DVec3::ZERO, wheel_centers[3 * k + 2] - b, 0.013),
                ],
            ));
        }
    }
    let wheel_bodies: Vec<usize> = (bodies.len()..bodies.len() + wheels.len()).collect();
    for (w, (wheel, name)) in wheels.iter().zip(&wheel_names).enumerate() {
        bodies.push(at(
            wheel.dyn_body,
            wheel.center,
            format!("wheel_{name}"),
            BodyRole::Wheel(w),
            vec![VisualShape::Cylinder {
                center: DVec3::ZERO,
                axis: DVec3::Y,
                radius: r,
                half_length: 0.5 * rover.wheel_width_m,
            }],
        ));
    }
    for (k, l) in arm.links.iter().enumerate() {
        bodies.push(at(
            arm0 + k,
            DVec3::ZERO,
            arm_link_name(k, n),
            BodyRole::ArmLink,
            vec![seg(DVec3::ZERO, frames[k].0 * l.length_m, l.radius_m)],
        ));
    }
    let tool_body = bodies.len();
    bodies.push(at(
        tool_dyn_body,
        flange - joint[last],
        "tool".into(),
        BodyRole::Tool,
        vec![VisualShape::Cylinder {
            center: DVec3::X * (0.5 * arm.tool.length_m),
            axis: DVec3::X,
            radius: arm.tool.radius_m,
            half_length: 0.5 * arm.tool.length_m,
        }],
    ));

    let mut joint_names = vec!["differential".to_string()];
    if six {
        joint_names.extend(["bogie_l".to_string(), "bogie_r".to_string()]);
    }
    joint_names.extend((0..n).map(|k| format!("joint{}", k + 1)));
    let arm_bodies: Vec<usize> = (arm0..arm0 + n).collect();
    let tool = ToolBody {
        mass_kg: tool_props.mass,
        com: tool_props.com,
        inertia: tool_props.inertia,
        mount: flange - joint[last],
        tip: tip - joint[last],
        axis: DVec3::X,
    };
    let arm_points = super::arm_ground::arm_points(arm, &tool, &arm_bodies);
    RoverLayout {
        tree: Tree::new(dyn_bodies).expect("the family builds a valid tree"),
        total_mass_kg: rover.total_mass_kg,
        heading_deg: rover.heading_deg,
        wheel_radius_m: r,
        wheel_width_m: rover.wheel_width_m,
        wheel_radius_field: "rover.wheel_radius_m",
        bodies,
        wheels,
        tool,
        layout: Layout {
            wheel_names,
            joint_names,
            arm: ArmJoints {
                first_dof: arm_dof0,
                count: n,
            },
            tool_body,
            wheel_bodies,
        },
        chassis_com,
        wheel_centers,
        tool_dyn_body,
        arm_points,
        arm_bodies,
    }
}

/// The family's wheel names, left then right, front to rear: `lf, lm, lr, rf, rm, rr` for six wheels,
/// `lf, lr, rf, rr` for four.
pub fn wheel_names(rover: &RoverSpec) -> Vec<String> {
    let rows: &[&str] = if rover.wheels == 6 {
        &["f", "m", "r"]
    } else {
        &["f", "r"]
    };
    ["l", "r"]
        .iter()
        .flat_map(|side| rows.iter().map(move |row| format!("{side}{row}")))
        .collect()
}

/// The visual name of arm link `k` of `n`: Rocky 8's five are the yaw turret, shoulder, elbow, wrist
/// and roll; other arms name their pitches by number.
fn arm_link_name(k: usize, n: usize) -> String {
    match (k, n) {
        (0, _) => "arm_yaw".into(),
        (k, n) if k + 1 == n => "arm_roll".into(),
        (1, 5) => "arm_shoulder".into(),
        (2, 5) => "arm_elbow".into(),
        (3, 5) => "arm_wrist".into(),
        (k, _) => format!("arm_pitch{k}"),
    }
}
