//! The window's camera: an orbit around the rover's focus (plus a pan offset), turned, panned and zoomed
//! with the mouse; the bundled presets set it.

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

/// Eye on a sphere around `focus + pan`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Azimuth of the eye about +z from +x, rad.
    pub yaw: f32,
    /// Elevation of the eye, rad (−89°..89°; 90° is straight down).
    pub pitch: f32,
    /// Eye distance from the target, m.
    pub distance_m: f32,
    /// Target offset from the rover's focus, m, world.
    pub pan_m: Vec3,
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
}

impl Orbit {
    /// The orbit that sees what `camera` sees around `focus`.
    pub fn from_camera(camera: Camera, focus: Vec3) -> Self {
        let frame = Frame {
            focus,
            camera,
            ..Frame::default()
        };
        let v = ViewCamera::new(&frame, 4, 3);
        let fov_y_deg = match camera {
            Camera::Free { fov_y_deg, .. } => fov_y_deg,
            Camera::Preset(_) => crate::render::camera::PRESET_FOV_Y_DEG,
        };
        let d = v.eye - v.target;
        let distance_m = d.length();
        Self {
            yaw: d.y.atan2(d.x),
            pitch: (d.z / distance_m).clamp(-1.0, 1.0).asin(),
            distance_m,
            pan_m: v.target - focus,
            fov_y_deg,
        }
    }

    /// The orbit of a preset.
    pub fn preset(p: CameraPreset, focus: Vec3) -> Self {
        Self::from_camera(Camera::Preset(p), focus)
    }

    /// The camera for the frame around `focus`.
    pub fn camera(&self, focus: Vec3) -> Camera {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let target = focus + self.pan_m;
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

    #[test]
    fn a_preset_orbit_sees_what_the_preset_sees() {
        let focus = Vec3::new(0.3, -0.1, 0.3);
        for p in [CameraPreset::Iso, CameraPreset::Side, CameraPreset::Follow] {
            let orbit = Orbit::preset(p, focus);
            let Camera::Free { eye, target, .. } = orbit.camera(focus) else {
                panic!()
            };
            let frame = Frame {
                focus,
                camera: Camera::Preset(p),
                ..Frame::default()
            };
            let v = ViewCamera::new(&frame, 4, 3);
            assert!(
                eye.distance(v.eye) < 1e-4 && target.distance(v.target) < 1e-5,
                "{p:?}"
            );
        }
    }

    #[test]
    fn zoom_brings_the_eye_closer_and_stays_in_range() {
        let mut o = Orbit::preset(CameraPreset::Iso, Vec3::ZERO);
        let d = o.distance_m;
        o.zoom(1.0);
        assert!((o.distance_m - 0.9 * d).abs() < 1e-5);
        o.zoom(1000.0);
        assert_eq!(o.distance_m, MIN_DISTANCE_M);
    }
}
