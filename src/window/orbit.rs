//! The window's camera: an orbit around the rover's focus (plus a pan offset), turned, panned and zoomed
//! with the mouse; the bundled presets set it. As in the offscreen frames (`render::camera`), the `world`
//! preset and a free camera stay fixed in the world: they orbit the start (`Frame::anchor`) instead.

use glam::Vec3;

use crate::render::camera::ViewCamera;
use crate::render::{Camera, CameraPreset, Frame};

/// Radians of orbit per pixel of mouse motion.
const ORBIT_RAD_PER_PX: f32 = 0.008;
/// Zoom factor per wheel line.
const ZOOM_PER_LINE: f32 = 0.9;
/// Closest and farthest eye distance, m.
const MIN_DISTANCE_M: f32 = 0.3;
const MAX_DISTANCE_M: f32 = 30.0;

/// Eye on a sphere around `focus + pan` (or `anchor + pan` when `fixed`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Azimuth of the eye about +z from +x, rad.
    pub yaw: f32,
    /// Elevation of the eye, rad (−89°..89°; 90° is straight down).
    pub pitch: f32,
    /// Eye distance from the target, m.
    pub distance_m: f32,
    /// Target offset from the rover's focus (from the anchor when `fixed`), m, world.
    pub pan_m: Vec3,
    /// The target stays put in the world (around [`Frame::anchor`]) instead of following the rover.
    pub fixed: bool,
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
}

impl Orbit {
    /// The orbit that sees what `camera` sees in `frame` (its focus and anchor; its own camera is
    /// ignored). The `world` preset and a free camera are fixed in the world; the others follow.
    pub fn from_camera(camera: Camera, frame: &Frame) -> Self {
        let v = ViewCamera::new(
            &Frame {
                focus: frame.focus,
                anchor: frame.anchor,
                camera,
                ..Frame::default()
            },
            4,
            3,
        );
        let (fov_y_deg, fixed) = match camera {
            Camera::Free { fov_y_deg, .. } => (fov_y_deg, true),
            Camera::Preset(p) => (
                crate::render::camera::PRESET_FOV_Y_DEG,
                p == CameraPreset::World,
            ),
        };
        let d = v.eye - v.target;
        let distance_m = d.length();
        let mut orbit = Self {
            yaw: d.y.atan2(d.x),
            pitch: (d.z / distance_m).clamp(-1.0, 1.0).asin(),
            distance_m,
            pan_m: Vec3::ZERO,
            fixed,
            fov_y_deg,
        };
        orbit.pan_m = v.target - orbit.centre(frame);
        orbit
    }

    /// The orbit of a preset.
    pub fn preset(p: CameraPreset, frame: &Frame) -> Self {
        Self::from_camera(Camera::Preset(p), frame)
    }

    /// What the target is offset from: the rover's focus, or the fixed anchor.
    fn centre(&self, frame: &Frame) -> Vec3 {
        if self.fixed {
            frame.anchor
        } else {
            frame.focus
        }
    }

    /// The camera for `frame` (around its focus, or its anchor when fixed).
    pub fn camera(&self, frame: &Frame) -> Camera {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let target = self.centre(frame) + self.pan_m;
        Camera::Free {
            eye: target + Vec3::new(cp * cy, cp * sy, sp) * self.distance_m,
            target,
            fov_y_deg: self.fov_y_deg,
        }
    }

    /// Turns by a mouse motion of (`dx`, `dy`) px.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * ORBIT_RAD_PER_PX;
        self.pitch = (self.pitch + dy * ORBIT_RAD_PER_PX).clamp(-1.5, 1.5);
    }

    /// Moves the target with a mouse motion of (`dx`, `dy`) px on an image `height` px high.
    pub fn pan(&mut self, dx: f32, dy: f32, height: u32) {
        let (sy, cy) = self.yaw.sin_cos();
        let right = Vec3::new(-sy, cy, 0.0);
        let up = Vec3::Z;
        let m_per_px =
            2.0 * self.distance_m * (0.5 * self.fov_y_deg.to_radians()).tan() / height as f32;
        self.pan_m += (right * dx + up * dy) * m_per_px;
    }

    /// Zooms by `lines` wheel lines (positive: closer).
    pub fn zoom(&mut self, lines: f32) {
        self.distance_m =
            (self.distance_m * ZOOM_PER_LINE.powf(lines)).clamp(MIN_DISTANCE_M, MAX_DISTANCE_M);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(focus: Vec3, anchor: Vec3) -> Frame {
        Frame {
            focus,
            anchor,
            ..Frame::default()
        }
    }

    fn eye_target(c: Camera) -> (Vec3, Vec3) {
        let Camera::Free { eye, target, .. } = c else {
            panic!("{c:?}")
        };
        (eye, target)
    }

    #[test]
    fn a_preset_orbit_sees_what_the_preset_sees() {
        let frame = at(Vec3::new(0.3, -0.1, 0.3), Vec3::new(0.1, 0.0, 0.25));
        for p in [
            CameraPreset::Iso,
            CameraPreset::Side,
            CameraPreset::Follow,
            CameraPreset::World,
        ] {
            let (eye, target) = eye_target(Orbit::preset(p, &frame).camera(&frame));
            let v = ViewCamera::new(
                &Frame {
                    camera: Camera::Preset(p),
                    ..frame.clone()
                },
                4,
                3,
            );
            assert!(
                eye.distance(v.eye) < 1e-4 && target.distance(v.target) < 1e-5,
                "{p:?}"
            );
        }
    }

    #[test]
    fn the_world_preset_and_a_free_camera_stay_put_while_the_others_follow() {
        let anchor = Vec3::new(0.25, 0.0, 0.3);
        let start = at(anchor, anchor);
        let moved = at(anchor + Vec3::new(-0.4, 0.2, 0.0), anchor);
        let free = Camera::Free {
            eye: Vec3::new(2.0, 2.0, 1.5),
            target: Vec3::new(0.5, 0.0, 0.2),
            fov_y_deg: 50.0,
        };
        for camera in [Camera::Preset(CameraPreset::World), free] {
            let o = Orbit::from_camera(camera, &start);
            let (e0, t0) = eye_target(o.camera(&start));
            let (e1, t1) = eye_target(o.camera(&moved));
            // As the offscreen frames draw it, whatever the rover does.
            let offscreen = ViewCamera::new(
                &Frame {
                    camera,
                    ..moved.clone()
                },
                4,
                3,
            );
            assert!(
                e1.distance(e0) < 1e-6 && t1.distance(t0) < 1e-6,
                "{camera:?}"
            );
            assert!(
                e1.distance(offscreen.eye) < 1e-4 && t1.distance(offscreen.target) < 1e-5,
                "{camera:?}"
            );
        }
        let o = Orbit::preset(CameraPreset::Iso, &start);
        let (_, t0) = eye_target(o.camera(&start));
        let (_, t1) = eye_target(o.camera(&moved));
        assert!((t1 - t0 - (moved.focus - start.focus)).length() < 1e-6);
    }

    #[test]
    fn zoom_brings_the_eye_closer_and_stays_in_range() {
        let mut o = Orbit::preset(CameraPreset::Iso, &Frame::default());
        let d = o.distance_m;
        o.zoom(1.0);
        assert!((o.distance_m - 0.9 * d).abs() < 1e-5);
        o.zoom(1000.0);
        assert_eq!(o.distance_m, MIN_DISTANCE_M);
    }
}
