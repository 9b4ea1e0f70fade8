//! Model + Snapshot → [`Frame`]: what the simulation looks like. Static parts (the rock, the terrain,
//! the ground mesh, the start marker) are built once per model; everything else is read from the
//! snapshot, never from the live state. Each wheel's ground reaction is drawn as its normal (blue) and
//! friction (green) components from the contact point, beside the tread; a lifted wheel gets a yellow
//! marker; the legend gives the chassis's horizontal displacement from its start.

use std::sync::Arc;

use glam::{DQuat, DVec3, Vec3};

use super::frame::{Arrow, ArrowKind, Camera, Frame, Primitive, Shape, Terrain};
use super::ground::GroundMesh;
use super::palette::{ARM, CHASSIS, LIFTED, LINKAGE, ROCK, SLIPPING, START, TOOL, WHEEL};
use crate::math::Pose;
use crate::model::layout::CHASSIS as CHASSIS_BODY;
use crate::model::{BodyRole, Model, RockShape, VisualShape};
use crate::sim::snapshot::Snapshot;

/// Drawn arrow length per newton, m/N: the rover's 229 N weight spread over six wheels draws ≈ 0.2 m.
pub const FORCE_SCALE_M_PER_N: f32 = 0.005;

/// Builds frames of one model.
pub struct Extractor {
    rock: Option<Primitive>,
    terrain: Terrain,
    ground: Option<Arc<GroundMesh>>,
    title: String,
    /// Chassis position at the start, m, world.
    start: DVec3,
    /// Markers of the start position on the ground.
    start_marker: [Primitive; 2],
}

fn v3(v: DVec3) -> Vec3 {
    v.as_vec3()
}

/// Gap between a wheel's outer face and its ground-force arrows, m: the arrows stand beside the tread,
/// not inside the wheel.
const ARROW_OUTBOARD_M: f64 = 0.03;

impl Extractor {
    /// The extractor for runs of `model` that start at `start` (where the rock is placed).
    pub fn new(model: &Model, start: &Snapshot) -> Self {
        let chassis = start.body_poses[CHASSIS_BODY];
        let at = chassis.position;
        let ground = model.terrain.ground_z(at.truncate()).unwrap_or(at.z) + 0.004;
        let heading = chassis.rotation * DVec3::X;
        let yaw = DQuat::from_rotation_z(heading.y.atan2(heading.x));
        let bar = |half: DVec3| {
            Primitive::at_pose(
                Shape::Box {
                    half_extents: v3(half),
                },
                &Pose::new(DVec3::new(at.x, at.y, ground), yaw),
                START,
            )
        };
        Self {
            rock: rock(model, start),
            terrain: terrain(model),
            ground: GroundMesh::of(&model.terrain),
            title: model.name.clone(),
            start: at,
            start_marker: [
                bar(DVec3::new(0.12, 0.006, 0.003)),
                bar(DVec3::new(0.006, 0.12, 0.003)),
            ],
        }
    }

    /// The frame for `snap`, seen from `camera`.
    pub fn frame(&self, model: &Model, snap: &Snapshot, camera: Camera) -> Frame {
        let mut primitives = Vec::with_capacity(40);
        for (b, pose) in model.bodies.iter().zip(&snap.body_poses) {
            let color = color_of(b.role, snap);
            for shape in &b.shapes {
                primitives.push(primitive(pose.position, pose.rotation, shape, color));
            }
        }
        primitives.extend(self.rock);
        primitives.extend(self.start_marker);
        let chassis = snap.body_poses[CHASSIS_BODY];
        let left = chassis.rotation * DVec3::Y;
        let mut arrows = Vec::with_capacity(2 * snap.wheels.len() + snap.applied_count);
        let mut lifted = Vec::new();
        for (w, c) in snap.wheels.iter().enumerate() {
            let wheel = &model.wheels[w];
            let pose = snap.body_poses[model.layout.wheel_bodies[w]];
            if !c.in_contact {
                // A lifted wheel: a marker above its top.
                lifted.push(model.layout.wheel_names[w].as_str());
                let top = pose.position + DVec3::Z * (wheel.radius_m + 0.07);
                primitives.push(Primitive::at_pose(
                    Shape::Box {
                        half_extents: Vec3::splat(0.035),
                    },
                    &Pose::new(top, chassis.rotation),
                    LIFTED,
                ));
                continue;
            }
            // Normal and friction components from the contact point, moved out beside the tread.
            let side = if (c.point - chassis.position).dot(left) >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let origin = c.point + left * side * (0.5 * wheel.width_m + ARROW_OUTBOARD_M);
            let normal = c.normal * c.normal_n;
            arrows.push(Arrow::from_f64(origin, normal, ArrowKind::GroundReaction));
            arrows.push(Arrow::from_f64(
                origin,
                c.force - normal,
                ArrowKind::GroundFriction,
            ));
        }
        for a in &snap.applied[..snap.applied_count] {
            arrows.push(Arrow::from_f64(a.point, a.wrench.force, ArrowKind::Applied));
        }
        if snap.rock.in_contact {
            arrows.push(Arrow::from_f64(
                snap.rock.point,
                snap.rock.force,
                ArrowKind::RockReaction,
            ));
        }
        let slipping: Vec<&str> = model
            .layout
            .wheel_names
            .iter()
            .zip(&snap.wheels)
            .filter(|(_, w)| w.slipping)
            .map(|(n, _)| n.as_str())
            .collect();
        let mut overlay_lines = vec![self.title.clone()];
        if let Some(phase) = model.phase_at(snap.time_s) {
            overlay_lines.push(format!("phase: {phase}"));
        }
        let grf_z: f64 = snap.wheels.iter().map(|w| w.force.z).sum();
        let moved = chassis.position - self.start;
        overlay_lines.push(format!(
            "vertical GRF sum {grf_z:.1} N  (m·g {:.1} N)  moved {:.1} mm",
            model.weight_n(),
            1e3 * moved.truncate().length()
        ));
        let mut status = Vec::new();
        if !slipping.is_empty() {
            status.push(format!("slip: {}", slipping.join(", ")));
        }
        if !lifted.is_empty() {
            status.push(format!("lifted: {}", lifted.join(", ")));
        }
        if !status.is_empty() {
            overlay_lines.push(status.join("  "));
        }
        Frame {
            primitives,
            arrows,
            terrain: self.terrain,
            ground: self.ground.clone(),
            focus: v3(chassis.position) + Vec3::new(0.25, 0.0, 0.0),
            anchor: v3(self.start) + Vec3::new(0.25, 0.0, 0.0),
            camera,
            force_scale_m_per_n: FORCE_SCALE_M_PER_N,
            time_s: snap.time_s,
            overlay_lines,
        }
    }
}

fn color_of(role: BodyRole, snap: &Snapshot) -> [f32; 3] {
    match role {
        BodyRole::Chassis => CHASSIS,
        BodyRole::Wheel(w) if snap.wheels[w].slipping => SLIPPING,
        BodyRole::Wheel(_) => WHEEL,
        BodyRole::Tool => TOOL,
        BodyRole::ArmLink => ARM,
        BodyRole::Linkage => LINKAGE,
    }
}

fn primitive(position: DVec3, rotation: DQuat, shape: &VisualShape, color: [f32; 3]) -> Primitive {
    let (center, rot, shape) = match *shape {
        VisualShape::Box {
            center,
            half_extents,
        } => (
            center,
            rotation,
            Shape::Box {
                half_extents: v3(half_extents),
            },
        ),
        VisualShape::Cylinder {
            center,
            axis,
            radius,
            half_length,
        } => (
            center,
            rotation * DQuat::from_rotation_arc(DVec3::Y, axis),
            Shape::Cylinder {
                radius: radius as f32,
                half_length: half_length as f32,
            },
        ),
        VisualShape::Segment { from, to, radius } => {
            let d = to - from;
            let half = DVec3::new(0.5 * d.length(), radius, radius);
            (
                0.5 * (from + to),
                rotation * DQuat::from_rotation_arc(DVec3::X, d.normalize()),
                Shape::Box {
                    half_extents: v3(half),
                },
            )
        }
    };
    Primitive::at_pose(shape, &Pose::new(position + rotation * center, rot), color)
}

/// The plane drawn: 40 m across, so a sliding rover stays on it.
fn terrain(model: &Model) -> Terrain {
    Terrain {
        point: v3(model.terrain.origin),
        normal: v3(model.terrain.normal),
        extent_m: 40.0,
    }
}

/// The rock being cored: a box rock as it is; a terrain rock is drawn with the ground; an unbounded
/// face as a block rising from the ground in front of a horizontal tool where the tip starts, or a slab
/// under a vertical one. A scenario without a rock draws none (an ideal tool force presses on nothing
/// the rover could run into, so no obstacle is drawn for it).
fn rock(model: &Model, start: &Snapshot) -> Option<Primitive> {
    match model.rock.as_ref().map(|r| (&r.shape, r.pose)) {
        None | Some((RockShape::Terrain(_), _)) => return None,
        Some((RockShape::Box(b), pose)) => {
            let h = b.half_extents;
            let center = pose.transform_point(DVec3::X * h.x);
            let shape = Shape::Box {
                half_extents: v3(h),
            };
            return Some(Primitive::at_pose(
                shape,
                &Pose::new(center, pose.rotation),
                ROCK,
            ));
        }
        Some((RockShape::Plane(_), _)) => {}
    }
    let tip = start.tool_tip;
    let axis = start.tool_axis;
    let n = model.terrain.normal;
    let height = model.terrain.height(tip);
    let across = axis - n * n.dot(axis);
    let heading = if across.length() > 0.3 {
        across.normalize()
    } else {
        start.body_poses[CHASSIS_BODY].rotation * DVec3::X
    };
    let frame = DQuat::from_rotation_arc(DVec3::Z, n);
    let yaw = DQuat::from_rotation_arc(frame * DVec3::X, heading);
    let rotation = yaw * frame;
    let vertical_tool = n.dot(axis).abs() > 0.7;
    let top = if vertical_tool { height } else { height + 0.15 };
    if top <= 0.01 {
        return None;
    }
    let depth = 0.12;
    let ground_below_tip = tip - n * height;
    let center = ground_below_tip
        + n * (0.5 * top)
        + if vertical_tool {
            DVec3::ZERO
        } else {
            heading * depth
        };
    Some(Primitive::at_pose(
        Shape::Box {
            half_extents: Vec3::new(depth as f32, 0.18, 0.5 * top as f32),
        },
        &Pose::new(center, rotation),
        ROCK,
    ))
}
