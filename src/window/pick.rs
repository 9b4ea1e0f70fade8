//! Picking: the ray through a pixel, and the first rover body it hits. The bodies are tested with the
//! shapes the renderer draws (`Model::bodies[i].shapes` at `Snapshot::body_poses[i]`), so what the user
//! sees is what they grab.

use glam::{DMat4, DQuat, DVec3, DVec4};

use crate::math::Pose;
use crate::model::{Model, VisualShape};
use crate::render::camera::ViewCamera;
use crate::sim::snapshot::Snapshot;

/// A half-line: origin (m, world) and unit direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: DVec3,
    pub dir: DVec3,
}

impl Ray {
    /// The point at distance `t` (m) along the ray.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// The ray through pixel (`x`, `y`) (origin top-left, y down) of a `width` × `height` image seen by `camera`.
pub fn ray_through_pixel(camera: &ViewCamera, x: f64, y: f64, width: u32, height: u32) -> Ray {
    let inverse = camera.view_proj.as_dmat4().inverse();
    let ndc_x = 2.0 * x / f64::from(width) - 1.0;
    let ndc_y = 1.0 - 2.0 * y / f64::from(height);
    let unproject = |depth: f64, m: &DMat4| {
        let p = *m * DVec4::new(ndc_x, ndc_y, depth, 1.0);
        p.truncate() / p.w
    };
    let near = unproject(0.0, &inverse);
    let far = unproject(1.0, &inverse);
    Ray {
        origin: near,
        dir: (far - near).normalize(),
    }
}

/// Distance along `ray` to where it enters a box (half extents `half`, m) at `pose`; `None` if it misses.
/// A ray starting inside hits at 0.
pub fn ray_box(ray: &Ray, pose: &Pose, half: DVec3) -> Option<f64> {
    let inv = pose.rotation.inverse();
    let o = inv * (ray.origin - pose.position);
    let d = inv * ray.dir;
    let (mut t0, mut t1) = (0.0_f64, f64::INFINITY);
    for k in 0..3 {
        if d[k].abs() < 1e-12 {
            if o[k].abs() > half[k] {
                return None;
            }
            continue;
        }
        let (a, b) = ((-half[k] - o[k]) / d[k], (half[k] - o[k]) / d[k]);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
        if t0 > t1 {
            return None;
        }
    }
    Some(t0)
}

/// Distance along `ray` to where it enters a cylinder with its axis along the local y of `pose`
/// (`radius`, `half_length`, m); `None` if it misses.
pub fn ray_cylinder(ray: &Ray, pose: &Pose, radius: f64, half_length: f64) -> Option<f64> {
    let inv = pose.rotation.inverse();
    let o = inv * (ray.origin - pose.position);
    let d = inv * ray.dir;
    // Slab along y, then the infinite cylinder x² + z² = r², intersected.
    let (mut t0, mut t1) = (0.0_f64, f64::INFINITY);
    if d.y.abs() < 1e-12 {
        if o.y.abs() > half_length {
            return None;
        }
    } else {
        let (a, b) = ((-half_length - o.y) / d.y, (half_length - o.y) / d.y);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    let a = d.x * d.x + d.z * d.z;
    let c = o.x * o.x + o.z * o.z - radius * radius;
    if a < 1e-12 {
        if c > 0.0 {
            return None;
        }
    } else {
        let b = o.x * d.x + o.z * d.z;
        let disc = b * b - a * c;
        if disc < 0.0 {
            return None;
        }
        let s = disc.sqrt();
        t0 = t0.max((-b - s) / a);
        t1 = t1.min((-b + s) / a);
    }
    (t0 <= t1).then_some(t0)
}

/// A grabbed point of the rover.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pick {
    /// Index into `Model::bodies`.
    pub body: usize,
    /// The point in that body's frame, m.
    pub offset: DVec3,
    /// The point, m, world.
    pub point: DVec3,
    /// Distance from the ray's origin, m.
    pub distance_m: f64,
}

/// Distance along `ray` to `shape` of a body at `pose`.
fn hit_shape(ray: &Ray, pose: &Pose, shape: &VisualShape) -> Option<f64> {
    match *shape {
        VisualShape::Box {
            center,
            half_extents,
        } => ray_box(
            ray,
            &Pose::new(pose.transform_point(center), pose.rotation),
            half_extents,
        ),
        VisualShape::Cylinder {
            center,
            axis,
            radius,
            half_length,
        } => ray_cylinder(
            ray,
            &Pose::new(
                pose.transform_point(center),
                pose.rotation * DQuat::from_rotation_arc(DVec3::Y, axis),
            ),
            radius,
            half_length,
        ),
        VisualShape::Segment { from, to, radius } => {
            let d = to - from;
            ray_box(
                ray,
                &Pose::new(
                    pose.transform_point(0.5 * (from + to)),
                    pose.rotation * DQuat::from_rotation_arc(DVec3::X, d.normalize()),
                ),
                DVec3::new(0.5 * d.length(), radius, radius),
            )
        }
    }
}

/// The nearest rover body `ray` hits in `snap` (chassis, linkage, wheels, arm links, tool).
pub fn pick(model: &Model, snap: &Snapshot, ray: &Ray) -> Option<Pick> {
    let mut best: Option<Pick> = None;
    for (i, (body, pose)) in model.bodies.iter().zip(&snap.body_poses).enumerate() {
        for shape in &body.shapes {
            let Some(t) = hit_shape(ray, pose, shape) else {
                continue;
            };
            if best.is_none_or(|b| t < b.distance_m) {
                let point = ray.at(t);
                best = Some(Pick {
                    body: i,
                    offset: pose.rotation.inverse() * (point - pose.position),
                    point,
                    distance_m: t,
                });
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{Camera, Frame};
    use glam::Vec3;

    fn down_x(origin: DVec3) -> Ray {
        Ray {
            origin,
            dir: DVec3::X,
        }
    }

    #[test]
    fn a_ray_enters_a_turned_box_at_its_face() {
        let pose = Pose::new(
            DVec3::new(2.0, 0.0, 0.0),
            DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
        );
        // Half extents (0.1, 0.5, 0.2) turned 90° about z: along world x the box is 0.5 deep.
        let t = ray_box(&down_x(DVec3::ZERO), &pose, DVec3::new(0.1, 0.5, 0.2)).unwrap();
        assert!((t - 1.5).abs() < 1e-12, "{t}");
        assert!(
            ray_box(
                &down_x(DVec3::new(0.0, 0.0, 0.3)),
                &pose,
                DVec3::new(0.1, 0.5, 0.2)
            )
            .is_none()
        );
    }

    #[test]
    fn a_ray_hits_a_cylinder_on_its_side_and_on_its_cap() {
        let pose = Pose::IDENTITY; // axis along y, radius 0.1, half length 0.05
        let side = ray_cylinder(&down_x(DVec3::new(-1.0, 0.0, 0.0)), &pose, 0.1, 0.05).unwrap();
        assert!((side - 0.9).abs() < 1e-12, "{side}");
        let cap = Ray {
            origin: DVec3::new(0.02, -1.0, 0.0),
            dir: DVec3::Y,
        };
        let t = ray_cylinder(&cap, &pose, 0.1, 0.05).unwrap();
        assert!((t - 0.95).abs() < 1e-12, "{t}");
        assert!(ray_cylinder(&down_x(DVec3::new(-1.0, 0.0, 0.11)), &pose, 0.1, 0.05).is_none());
    }

    #[test]
    fn the_ray_through_a_pixel_passes_through_the_world_point_drawn_there() {
        let frame = Frame {
            camera: Camera::Free {
                eye: Vec3::new(2.0, 1.5, 1.0),
                target: Vec3::new(0.0, 0.0, 0.3),
                fov_y_deg: 40.0,
            },
            ..Frame::default()
        };
        let cam = ViewCamera::new(&frame, 640, 480);
        let world = Vec3::new(0.3, -0.2, 0.4);
        let px = cam.project(world).unwrap();
        let ray = ray_through_pixel(&cam, f64::from(px.x), f64::from(px.y), 640, 480);
        let to = world.as_dvec3() - ray.origin;
        let miss = (to - ray.dir * to.dot(ray.dir)).length();
        assert!(miss < 1e-4, "passes {miss} m from the point");
    }
}
