//! Frame → GPU data: one instance (transform, normal matrix, colour) per primitive and per arrow part, and
//! the per-frame uniforms (camera, light, terrain). Buffers are re-used: nothing allocates once the
//! instance list has grown to the largest frame seen.

use std::ops::Range;

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Quat, Vec3};

use super::camera::ViewCamera;
use super::frame::{Frame, Shape};
use super::shadow::light_view_proj;

/// Direction towards the sun, world (front-left-above, so the three visible faces of a box differ).
pub const LIGHT_DIR: Vec3 = Vec3::new(0.3, 0.6, 1.0);
/// Ambient share of bodies' colour: the unlit side keeps 30 % of its colour.
const AMBIENT_SOLID: f32 = 0.30;
/// Ambient share of arrows: higher, so force arrows stay saturated whichever way they point.
const AMBIENT_ARROW: f32 = 0.60;
/// Arrow head length, m, for arrows longer than `HEAD_LENGTH_M / HEAD_SHARE`.
const HEAD_LENGTH_M: f32 = 0.07;
/// Largest share of an arrow's length taken by its head.
const HEAD_SHARE: f32 = 0.4;
/// Head radius / head length, and shaft radius / head radius.
const HEAD_ASPECT: f32 = 0.4;
const SHAFT_TO_HEAD: f32 = 0.4;
/// Arrows shorter than this are not drawn, m.
const MIN_ARROW_M: f32 = 1e-4;

/// Per-instance data, matching `Instance` in `shaders/mesh.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Instance {
    /// Unit mesh → world (columns).
    pub model: [[f32; 4]; 4],
    /// Normal transform (inverse transpose of the model's 3×3), columns padded to vec4.
    pub normal: [[f32; 4]; 3],
    /// Linear RGB and the ambient share in `w`.
    pub color: [f32; 4],
}

/// Per-frame uniforms, matching `Globals` in `shaders/mesh.wgsl` and `shaders/terrain.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Globals {
    pub view_proj: [[f32; 4]; 4],
    /// Unit vector towards the light; `w` unused.
    pub light_dir: [f32; 4],
    /// Terrain centre (m) and, in `w`, half the side of the square (m).
    pub terrain_origin: [f32; 4],
    /// Terrain in-plane axes and normal (unit); `terrain_u.w` = grid spacing (m).
    pub terrain_u: [f32; 4],
    pub terrain_v: [f32; 4],
    pub terrain_n: [f32; 4],
    /// World → the sun's clip space (the shadow map's projection).
    pub light_view_proj: [[f32; 4]; 4],
}

/// Instance ranges per draw, into the instance list built by [`InstanceList::build`].
#[derive(Clone, Debug, Default)]
pub struct DrawRanges {
    pub boxes: Range<u32>,
    /// Primitive cylinders followed by arrow shafts (both use the cylinder mesh).
    pub cylinders: Range<u32>,
    pub arrow_shafts: Range<u32>,
    pub arrow_heads: Range<u32>,
}

/// The re-used instance list.
#[derive(Default)]
pub struct InstanceList {
    pub instances: Vec<Instance>,
    pub ranges: DrawRanges,
}

/// sRGB (0..=1) to linear, IEC 61966-2-1.
pub fn srgb_to_linear(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn instance(position: Vec3, rotation: Quat, scale: Vec3, srgb: [f32; 3], ambient: f32) -> Instance {
    let model = Mat4::from_scale_rotation_translation(scale, rotation, position);
    // (R·S)⁻ᵀ = R·S⁻¹ for a rotation R and a diagonal S.
    let normal = Mat3::from_quat(rotation) * Mat3::from_diagonal(scale.recip());
    let pad = |c: Vec3| [c.x, c.y, c.z, 0.0];
    Instance {
        model: model.to_cols_array_2d(),
        normal: [pad(normal.x_axis), pad(normal.y_axis), pad(normal.z_axis)],
        color: [
            srgb_to_linear(srgb[0]),
            srgb_to_linear(srgb[1]),
            srgb_to_linear(srgb[2]),
            ambient,
        ],
    }
}

/// An arrow's drawn parts: (direction, shaft half length, head length, head radius), m; `None` if too short.
fn arrow_geometry(force_n: Vec3, scale_m_per_n: f32) -> Option<(Vec3, f32, f32, f32)> {
    let length = force_n.length() * scale_m_per_n;
    if length < MIN_ARROW_M {
        return None;
    }
    let head = HEAD_LENGTH_M.min(HEAD_SHARE * length);
    Some((
        force_n / force_n.length(),
        0.5 * (length - head),
        head,
        HEAD_ASPECT * head,
    ))
}

impl InstanceList {
    /// Rebuilds the list for `frame`, grouped by mesh (boxes, cylinders, shafts, heads).
    pub fn build(&mut self, frame: &Frame) {
        self.instances.clear();
        let start = |list: &Self| list.instances.len() as u32;
        let s = start(self);
        for p in &frame.primitives {
            if let Shape::Box { half_extents } = p.shape {
                self.instances.push(instance(
                    p.position,
                    p.rotation.normalize(),
                    half_extents,
                    p.color,
                    AMBIENT_SOLID,
                ));
            }
        }
        self.ranges.boxes = s..start(self);
        let s = start(self);
        for p in &frame.primitives {
            if let Shape::Cylinder {
                radius,
                half_length,
            } = p.shape
            {
                let scale = Vec3::new(radius, half_length, radius);
                self.instances.push(instance(
                    p.position,
                    p.rotation.normalize(),
                    scale,
                    p.color,
                    AMBIENT_SOLID,
                ));
            }
        }
        let shafts = start(self);
        let scale = frame.force_scale_m_per_n;
        for a in &frame.arrows {
            if let Some((dir, half, _, head_r)) = arrow_geometry(a.force_n, scale) {
                let r = SHAFT_TO_HEAD * head_r;
                let rot = Quat::from_rotation_arc(Vec3::Y, dir);
                let centre = a.origin + dir * half;
                self.instances.push(instance(
                    centre,
                    rot,
                    Vec3::new(r, half.max(1e-5), r),
                    a.kind.color(),
                    AMBIENT_ARROW,
                ));
            }
        }
        self.ranges.cylinders = s..start(self);
        self.ranges.arrow_shafts = shafts..start(self);
        let s = start(self);
        for a in &frame.arrows {
            if let Some((dir, half, head, head_r)) = arrow_geometry(a.force_n, scale) {
                let rot = Quat::from_rotation_arc(Vec3::Y, dir);
                let base = a.origin + dir * (2.0 * half);
                self.instances.push(instance(
                    base,
                    rot,
                    Vec3::new(head_r, head, head_r),
                    a.kind.color(),
                    AMBIENT_ARROW,
                ));
            }
        }
        self.ranges.arrow_heads = s..start(self);
    }
}

impl Globals {
    /// Uniforms for `frame` seen by `camera`.
    pub fn new(frame: &Frame, camera: &ViewCamera) -> Self {
        let t = &frame.terrain;
        let n = t.normal.normalize();
        // Grid axis u: world x projected onto the plane (world y if the plane is perpendicular to x).
        let seed = if n.cross(Vec3::X).length() > 1e-3 {
            Vec3::X
        } else {
            Vec3::Y
        };
        let u = (seed - n * n.dot(seed)).normalize();
        let v = n.cross(u);
        let l = LIGHT_DIR.normalize();
        Self {
            view_proj: camera.view_proj.to_cols_array_2d(),
            light_dir: [l.x, l.y, l.z, 0.0],
            terrain_origin: [t.point.x, t.point.y, t.point.z, 0.5 * t.extent_m],
            terrain_u: [u.x, u.y, u.z, 0.0],
            terrain_v: [v.x, v.y, v.z, 0.0],
            terrain_n: [n.x, n.y, n.z, 0.0],
            light_view_proj: light_view_proj(frame).to_cols_array_2d(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::demo::RoverScene;

    #[test]
    fn arrow_length_is_force_times_scale() {
        let (dir, half, head, _) = arrow_geometry(Vec3::new(0.0, 0.0, 40.0), 0.01).unwrap();
        assert_eq!(dir, Vec3::Z);
        assert!(
            (2.0 * half + head - 0.40).abs() < 1e-6,
            "drawn {} m",
            2.0 * half + head
        );
        assert!(arrow_geometry(Vec3::ZERO, 0.01).is_none());
    }

    #[test]
    fn instances_are_grouped_by_mesh_and_counted_once() {
        let frame = RoverScene::default().frame();
        let mut list = InstanceList::default();
        list.build(&frame);
        let r = &list.ranges;
        let drawn_arrows = frame
            .arrows
            .iter()
            .filter(|a| a.force_n.length() > 0.0)
            .count() as u32;
        assert_eq!(r.arrow_heads.len() as u32, drawn_arrows);
        assert_eq!(r.arrow_shafts.len() as u32, drawn_arrows);
        assert_eq!(r.boxes.end, r.cylinders.start);
        assert_eq!(r.cylinders.end, r.arrow_heads.start);
        assert_eq!(
            list.instances.len() as u32,
            frame.primitives.len() as u32 + 2 * drawn_arrows
        );
    }
}
