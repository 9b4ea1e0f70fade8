//! Rocky 8 geometry: the kinematic tree, the visual bodies and the wheels, from the scenario's rover and
//! arm sections. All positions are first laid out in the rover frame (x forward, y left, z up, origin on
//! the ground under the chassis centre) with the arm at zero joint angles, where every body frame is
//! parallel to the rover frame.

use super::layout::{WHEEL_COUNT, body, dof, dyn_body};
use super::{Body, ToolBody, VisualShape, Wheel};
use crate::dynamics::{DYN_BODY_COUNT, DynBody, Tree};
use crate::math::{DMat3, DVec3, Pose};
use crate::scenario::{ArmSpec, LinkSpec, RoverSpec};

/// Mass, centre of mass and inertia about that centre.
#[derive(Clone, Copy)]
struct MassProps {
    mass: f64,
    com: DVec3,
    inertia: DMat3,
}

impl MassProps {
    fn point_masses(mass: f64, points: &[DVec3]) -> Self {
        let each = mass / points.len() as f64;
        let parts: Vec<MassProps> = points
            .iter()
            .map(|&p| MassProps {
                mass: each,
                com: p,
                inertia: DMat3::ZERO,
            })
            .collect();
        Self::combine(&parts)
    }

    fn cylinder(mass: f64, com: DVec3, axis: DVec3, radius: f64, length: f64) -> Self {
        let axial = 0.5 * mass * radius * radius;
        let perp = mass * (3.0 * radius * radius + length * length) / 12.0;
        let a = axis.normalize();
        let outer = DMat3::from_cols(a * a.x, a * a.y, a * a.z);
        let inertia = DMat3::IDENTITY * perp + outer * (axial - perp);
        Self { mass, com, inertia }
    }

    fn boxed(mass: f64, com: DVec3, size: [f64; 3]) -> Self {
        let [x, y, z] = size.map(|s| s * s);
        let d = DVec3::new(y + z, x + z, x + y) * (mass / 12.0);
        Self {
            mass,
            com,
            inertia: DMat3::from_diagonal(d),
        }
    }

    /// Parallel-axis sum.
    fn combine(parts: &[MassProps]) -> Self {
        let mass: f64 = parts.iter().map(|p| p.mass).sum();
        let com = parts.iter().map(|p| p.com * p.mass).sum::<DVec3>() / mass;
        let mut inertia = DMat3::ZERO;
        for p in parts {
            let d = p.com - com;
            let outer = DMat3::from_cols(d * d.x, d * d.y, d * d.z);
            inertia += p.inertia + (DMat3::IDENTITY * d.length_squared() - outer) * p.mass;
        }
        Self { mass, com, inertia }
    }
}

/// Everything `compile` needs from the geometry.
pub struct RoverLayout {
    pub tree: Tree,
    pub bodies: [Body; super::layout::BODY_COUNT],
    pub wheels: [Wheel; WHEEL_COUNT],
    pub tool: ToolBody,
    /// Chassis centre of mass in the rover frame, m.
    pub chassis_com: DVec3,
    /// Wheel centres in the rover frame (origin on the ground under the chassis centre), m.
    pub wheel_centers: [DVec3; WHEEL_COUNT],
    /// Dynamic body that carries the tool (the roll link).
    pub tool_dyn_body: usize,
}

/// Masses of everything but the chassis, kg.
pub fn non_chassis_mass_kg(rover: &RoverSpec, arm: &ArmSpec) -> f64 {
    6.0 * rover.wheel_mass_kg
        + 2.0 * (rover.rocker_mass_kg + rover.bogie_mass_kg)
        + arm.links.iter().map(|l| l.mass_kg).sum::<f64>()
        + arm.tool.mass_kg
}

/// Lays out Rocky 8. `chassis_mass_kg` is what the total leaves for the chassis (with mast), kg.
pub fn layout(rover: &RoverSpec, arm: &ArmSpec, chassis_mass_kg: f64) -> RoverLayout {
    let r = rover.wheel_radius_m;
    let s = rover.wheel_spacing_m;
    let pivot_y = rover.track_half_m - 0.5 * rover.wheel_width_m - 0.025;
    let chassis_com = DVec3::new(0.0, 0.0, rover.chassis_height_m);
    let side = |y: f64| [y, -y];
    // Rover-frame points per side (left, right).
    let rocker_pivot = side(pivot_y).map(|y| DVec3::new(0.0, y, rover.rocker_pivot_height_m));
    let bogie_pivot = side(pivot_y).map(|y| DVec3::new(-0.5 * s, y, rover.bogie_pivot_height_m));
    let wheel_at = |x: f64, y: f64| DVec3::new(x, y, r);
    let wheel_centers: [DVec3; WHEEL_COUNT] = [
        wheel_at(s, rover.track_half_m),
        wheel_at(0.0, rover.track_half_m),
        wheel_at(-s, rover.track_half_m),
        wheel_at(s, -rover.track_half_m),
        wheel_at(0.0, -rover.track_half_m),
        wheel_at(-s, -rover.track_half_m),
    ];
    // Which dynamic body carries each wheel, and that body's joint point (rover frame).
    let wheel_carrier = [
        (dyn_body::ROCKER_L, rocker_pivot[0]),
        (dyn_body::BOGIE_L, bogie_pivot[0]),
        (dyn_body::BOGIE_L, bogie_pivot[0]),
        (dyn_body::ROCKER_R, rocker_pivot[1]),
        (dyn_body::BOGIE_R, bogie_pivot[1]),
        (dyn_body::BOGIE_R, bogie_pivot[1]),
    ];
    let wheel_props =
        |c: DVec3| MassProps::cylinder(rover.wheel_mass_kg, c, DVec3::Y, r, rover.wheel_width_m);

    // Arm joint points at zero angles (rover frame).
    let mount = DVec3::from_array(arm.mount_m);
    let dirs = [DVec3::Z, DVec3::X, DVec3::X, DVec3::X, DVec3::X];
    let axes = [DVec3::Z, DVec3::Y, DVec3::Y, DVec3::Y, DVec3::X];
    let mut joint = [mount; 5];
    for k in 1..5 {
        joint[k] = joint[k - 1] + dirs[k - 1] * arm.links[k - 1].length_m;
    }
    let flange = joint[4] + DVec3::X * arm.links[4].length_m;
    let tip = flange + DVec3::X * arm.tool.length_m;
    let link_props = |k: usize, l: &LinkSpec| {
        MassProps::cylinder(
            l.mass_kg,
            dirs[k] * (0.5 * l.length_m),
            dirs[k],
            l.radius_m,
            l.length_m,
        )
    };
    let tool_props = MassProps::cylinder(
        arm.tool.mass_kg,
        flange - joint[4] + DVec3::X * (0.5 * arm.tool.length_m),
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
    let mut dyn_bodies = [DynBody {
        parent: None,
        origin: DVec3::ZERO,
        axis: DVec3::ZERO,
        dof: None,
        mass_kg: chassis.mass,
        com: chassis.com,
        inertia: chassis.inertia,
    }; DYN_BODY_COUNT];
    for (i, sign) in [(0usize, 1.0), (1, -1.0)] {
        let p = rocker_pivot[i];
        let front = wheel_centers[3 * i];
        let rod = MassProps::point_masses(
            rover.rocker_mass_kg,
            &[DVec3::ZERO, front - p, bogie_pivot[i] - p],
        );
        let rocker = MassProps::combine(&[rod, wheel_props(front - p)]);
        dyn_bodies[dyn_body::ROCKER_L + i] = revolute(
            dyn_body::CHASSIS,
            p - chassis_com,
            DVec3::Y,
            (dof::DIFFERENTIAL, sign),
            rocker,
        );
        let b = bogie_pivot[i];
        let (mid, rear) = (wheel_centers[3 * i + 1] - b, wheel_centers[3 * i + 2] - b);
        let rod = MassProps::point_masses(rover.bogie_mass_kg, &[DVec3::ZERO, mid, rear]);
        let bogie = MassProps::combine(&[rod, wheel_props(mid), wheel_props(rear)]);
        dyn_bodies[dyn_body::BOGIE_L + i] = revolute(
            dyn_body::ROCKER_L + i,
            b - p,
            DVec3::Y,
            (dof::BOGIE_L + i, 1.0),
            bogie,
        );
    }
    for k in 0..5 {
        let (parent, origin) = if k == 0 {
            (dyn_body::CHASSIS, mount - chassis_com)
        } else {
            (dyn_body::ARM_0 + k - 1, joint[k] - joint[k - 1])
        };
        let mut m = link_props(k, &arm.links[k]);
        if k == 4 {
            m = MassProps::combine(&[m, tool_props]);
        }
        dyn_bodies[dyn_body::ARM_0 + k] =
            revolute(parent, origin, axes[k], (dof::ARM_0 + k, 1.0), m);
    }

    let wheels = std::array::from_fn(|w| {
        let (carrier, origin) = wheel_carrier[w];
        Wheel {
            dyn_body: carrier,
            center: wheel_centers[w] - origin,
            axle: DVec3::Y,
            radius_m: r,
            width_m: rover.wheel_width_m,
        }
    });

    let seg = |from: DVec3, to: DVec3, radius: f64| VisualShape::Segment { from, to, radius };
    let at = |dyn_body: usize, offset: DVec3, name: &'static str, shapes: Vec<VisualShape>| Body {
        name,
        dyn_body,
        offset: Pose::new(offset, glam::DQuat::IDENTITY),
        shapes,
    };
    let half = DVec3::from_array(rover.chassis_size_m) * 0.5;
    let mast_base = DVec3::new(-0.15, 0.0, half.z);
    let wheel_names = [
        "wheel_lf", "wheel_lm", "wheel_lr", "wheel_rf", "wheel_rm", "wheel_rr",
    ];
    let arm_names = [
        "arm_yaw",
        "arm_shoulder",
        "arm_elbow",
        "arm_wrist",
        "arm_roll",
    ];
    let bodies = std::array::from_fn(|i| match i {
        body::CHASSIS => at(
            dyn_body::CHASSIS,
            DVec3::ZERO,
            "chassis",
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
        ),
        body::ROCKER_L | body::ROCKER_R => {
            let k = i - body::ROCKER_L;
            let p = rocker_pivot[k];
            at(
                dyn_body::ROCKER_L + k,
                DVec3::ZERO,
                ["rocker_l", "rocker_r"][k],
                vec![
                    seg(DVec3::ZERO, wheel_centers[3 * k] - p, 0.015),
                    seg(DVec3::ZERO, bogie_pivot[k] - p, 0.015),
                ],
            )
        }
        body::BOGIE_L | body::BOGIE_R => {
            let k = i - body::BOGIE_L;
            let b = bogie_pivot[k];
            at(
                dyn_body::BOGIE_L + k,
                DVec3::ZERO,
                ["bogie_l", "bogie_r"][k],
                vec![
                    seg(DVec3::ZERO, wheel_centers[3 * k + 1] - b, 0.013),
                    seg(DVec3::ZERO, wheel_centers[3 * k + 2] - b, 0.013),
                ],
            )
        }
        w if (body::WHEEL_0..body::WHEEL_0 + WHEEL_COUNT).contains(&w) => {
            let k = w - body::WHEEL_0;
            let wheel: &Wheel = &wheels[k];
            at(
                wheel.dyn_body,
                wheel.center,
                wheel_names[k],
                vec![VisualShape::Cylinder {
                    center: DVec3::ZERO,
                    axis: DVec3::Y,
                    radius: r,
                    half_length: 0.5 * rover.wheel_width_m,
                }],
            )
        }
        a if (body::ARM_0..body::ARM_0 + 5).contains(&a) => {
            let k = a - body::ARM_0;
            let l = &arm.links[k];
            at(
                dyn_body::ARM_0 + k,
                DVec3::ZERO,
                arm_names[k],
                vec![seg(DVec3::ZERO, dirs[k] * l.length_m, l.radius_m)],
            )
        }
        _ => at(
            dyn_body::ROLL,
            flange - joint[4],
            "tool",
            vec![VisualShape::Cylinder {
                center: DVec3::X * (0.5 * arm.tool.length_m),
                axis: DVec3::X,
                radius: arm.tool.radius_m,
                half_length: 0.5 * arm.tool.length_m,
            }],
        ),
    });

    let tool = ToolBody {
        mass_kg: tool_props.mass,
        com: tool_props.com,
        inertia: tool_props.inertia,
        mount: flange - joint[4],
        tip: tip - joint[4],
    };
    RoverLayout {
        tree: Tree::new(dyn_bodies),
        bodies,
        wheels,
        tool,
        chassis_com,
        wheel_centers,
        tool_dyn_body: dyn_body::ROLL,
    }
}
