//! Model + Snapshot → [`Frame`]: what the simulation looks like. Static parts (the rock, the terrain)
//! are built once per model; everything else is read from the snapshot, never from the live state.

use glam::{DQuat, DVec3, Vec3};

use super::frame::{Arrow, ArrowKind, Camera, Frame, Primitive, Shape, Terrain};
use super::palette::{ARM, CHASSIS, LINKAGE, ROCK, SLIPPING, TOOL, WHEEL};
use crate::math::Pose;
use crate::model::layout::{WHEEL_COUNT, WHEEL_NAMES};
use crate::model::{Model, VisualShape, body};
use crate::sim::snapshot::Snapshot;

/// Drawn arrow length per newton, m/N: the rover's 229 N weight spread over six wheels draws ≈ 0.2 m.
pub const FORCE_SCALE_M_PER_N: f32 = 0.005;

/// Builds frames of one model.
pub struct Extractor {
    rock: Option<Primitive>,
    terrain: Terrain,
    title: String,
}

fn v3(v: DVec3) -> Vec3 {
    v.as_vec3()
}

impl Extractor {
    /// The extractor for runs of `model` that start at `start` (where the rock is placed).
    pub fn new(model: &Model, start: &Snapshot) -> Self {
        Self {
            rock: rock(model, start),
            terrain: terrain(model),
            title: model.name.clone(),
        }
    }

    /// The frame for `snap`, seen from `camera`.
    pub fn frame(&self, model: &Model, snap: &Snapshot, camera: Camera) -> Frame {
        let mut primitives = Vec::with_capacity(32);
        for (i, (b, pose)) in model.bodies.iter().zip(&snap.body_poses).enumerate() {
            let color = color_of(i, snap);
            for shape in &b.shapes {
                primitives.push(primitive(pose.position, pose.rotation, shape, color));
            }
        }
        primitives.extend(self.rock);
        let mut arrows = Vec::with_capacity(WHEEL_COUNT + snap.applied_count);
        for w in snap.wheels.iter().filter(|w| w.in_contact) {
            arrows.push(Arrow::from_f64(w.point, w.force, ArrowKind::GroundReaction));
        }
        for a in &snap.applied[..snap.applied_count] {
            arrows.push(Arrow::from_f64(a.point, a.wrench.force, ArrowKind::Applied));
        }
        let slipping: Vec<&str> = WHEEL_NAMES
            .iter()
            .zip(&snap.wheels)
            .filter(|(_, w)| w.slipping)
            .map(|(n, _)| *n)
            .collect();
        let mut overlay_lines = vec![self.title.clone()];
        let grf_z: f64 = snap.wheels.iter().map(|w| w.force.z).sum();
        overlay_lines.push(format!(
            "GRF sum {grf_z:.1} N  (m·g {:.1} N)",
            model.weight_n()
        ));
        if !slipping.is_empty() {
            overlay_lines.push(format!("slip: {}", slipping.join(", ")));
        }
        Frame {
            primitives,
            arrows,
            terrain: self.terrain,
            focus: v3(snap.body_poses[body::CHASSIS].position) + Vec3::new(0.25, 0.0, 0.0),
            camera,
            force_scale_m_per_n: FORCE_SCALE_M_PER_N,
            time_s: snap.time_s,
            overlay_lines,
        }
    }
}

fn color_of(body_index: usize, snap: &Snapshot) -> [f32; 3] {
    match body_index {
        body::CHASSIS => CHASSIS,
        w if (body::WHEEL_0..body::WHEEL_0 + WHEEL_COUNT).contains(&w) => {
            if snap.wheels[w - body::WHEEL_0].slipping {
                SLIPPING
            } else {
                WHEEL
            }
        }
        body::TOOL => TOOL,
        a if a >= body::ARM_0 => ARM,
        _ => LINKAGE,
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

fn terrain(model: &Model) -> Terrain {
    Terrain {
        point: Vec3::ZERO,
        normal: v3(model.terrain.normal),
        extent_m: 6.0,
        grid_spacing_m: 0.25,
    }
}

/// The rock being cored, where the tool tip starts: a block rising from the ground in front of a
/// horizontal tool, or a slab under a vertical one.
fn rock(model: &Model, start: &Snapshot) -> Option<Primitive> {
    let tip = start.tool_tip;
    let axis = start.body_poses[body::TOOL].rotation * DVec3::X;
    let n = model.terrain.normal;
    let height = model.terrain.height(tip);
    let across = axis - n * n.dot(axis);
    let heading = if across.length() > 0.3 {
        across.normalize()
    } else {
        start.body_poses[body::CHASSIS].rotation * DVec3::X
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
