//! Camera placement and projection: presets framed around the focus, free cameras, world → pixel.

use glam::camera::rh::{proj::directx, view};
use glam::{Mat4, Vec2, Vec3};

use super::frame::{Camera, CameraPreset, Frame};

/// Distance from the focus to a preset camera's eye, m (frames a 1.5 m rover with its arm extended).
pub const PRESET_DISTANCE_M: f32 = 2.6;
/// Distance from the anchor to the world-fixed camera's eye, m (leaves room for the rover to slide).
pub const WORLD_DISTANCE_M: f32 = 3.4;
/// Vertical field of view of the presets, degrees.
pub const PRESET_FOV_Y_DEG: f32 = 40.0;
/// Near and far clip distances, m.
const NEAR_M: f32 = 0.05;
const FAR_M: f32 = 200.0;

/// A resolved camera: eye, target, up and the matrices for an image of a given size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewCamera {
    /// Eye position, m, world.
    pub eye: Vec3,
    /// Point looked at, m, world.
    pub target: Vec3,
    /// World direction that points up in the image.
    pub up: Vec3,
    /// World → clip space (wgpu conventions: depth 0..1, y up).
    pub view_proj: Mat4,
    width: f32,
    height: f32,
}

impl ViewCamera {
    /// Resolves `frame.camera` (presets around `frame.focus`) for a `width` × `height` image.
    pub fn new(frame: &Frame, width: u32, height: u32) -> Self {
        let (eye, target, fov_deg) = match frame.camera {
            Camera::Preset(CameraPreset::World) => (
                frame.anchor + preset_direction(CameraPreset::World) * WORLD_DISTANCE_M,
                frame.anchor,
                PRESET_FOV_Y_DEG,
            ),
            Camera::Preset(p) => (
                frame.focus + preset_direction(p) * PRESET_DISTANCE_M,
                frame.focus,
                PRESET_FOV_Y_DEG,
            ),
            Camera::Free {
                eye,
                target,
                fov_y_deg,
            } => (eye, target, fov_y_deg),
        };
        let forward = (target - eye).normalize();
        // Looking (nearly) straight down or up: heading +x points up in the image.
        let up = if forward.cross(Vec3::Z).length() < 1e-3 {
            Vec3::X
        } else {
            Vec3::Z
        };
        let (w, h) = (width as f32, height as f32);
        let view = view::look_at_mat4(eye, target, up);
        let proj = directx::perspective(fov_deg.to_radians(), w / h, NEAR_M, FAR_M);
        Self {
            eye,
            target,
            up,
            view_proj: proj * view,
            width: w,
            height: h,
        }
    }

    /// Pixel coordinates (x right, y down, origin top-left) of a world point; `None` behind the eye.
    pub fn project(&self, world: Vec3) -> Option<Vec2> {
        let clip = self.view_proj * world.extend(1.0);
        if clip.w <= NEAR_M * 0.5 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.width,
            (1.0 - ndc.y) * 0.5 * self.height,
        ))
    }

    /// How many pixels one metre spans, perpendicular to the view, at a world point; `None` behind the eye.
    pub fn pixels_per_metre_at(&self, world: Vec3) -> Option<f32> {
        let right = (self.target - self.eye).cross(self.up).normalize();
        let a = self.project(world)?;
        let b = self.project(world + right * 0.1)?;
        Some(a.distance(b) / 0.1)
    }
}

/// Unit vector from the focus to a preset's eye.
fn preset_direction(preset: CameraPreset) -> Vec3 {
    match preset {
        CameraPreset::Iso | CameraPreset::World => Vec3::new(0.9, 1.0, 0.75).normalize(),
        CameraPreset::Side => Vec3::new(0.0, 1.0, 0.18).normalize(),
        CameraPreset::Top => Vec3::Z,
        CameraPreset::Follow => Vec3::new(-1.0, -0.15, 0.5).normalize(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::demo::RoverScene;

    #[test]
    fn focus_projects_to_the_image_centre_for_every_preset() {
        for p in [
            CameraPreset::Iso,
            CameraPreset::Side,
            CameraPreset::Top,
            CameraPreset::Follow,
        ] {
            let mut frame = RoverScene::default().frame();
            frame.camera = Camera::Preset(p);
            let cam = ViewCamera::new(&frame, 640, 480);
            let c = cam.project(frame.focus).unwrap();
            assert!(c.distance(Vec2::new(320.0, 240.0)) < 1e-3, "{p:?}: {c}");
        }
    }

    #[test]
    fn top_view_puts_heading_up_and_left_to_the_left() {
        let mut frame = RoverScene::default().frame();
        frame.camera = Camera::Preset(CameraPreset::Top);
        let cam = ViewCamera::new(&frame, 640, 480);
        let c = cam.project(frame.focus).unwrap();
        let ahead = cam.project(frame.focus + Vec3::X).unwrap();
        let left = cam.project(frame.focus + Vec3::Y).unwrap();
        assert!(
            ahead.y < c.y - 50.0 && (ahead.x - c.x).abs() < 1e-2,
            "{ahead} vs {c}"
        );
        assert!(left.x < c.x - 50.0, "{left} vs {c}");
    }

    #[test]
    fn pixels_per_metre_matches_the_pinhole_formula() {
        // At distance d with vertical fov θ, the image height H spans 2·d·tan(θ/2) metres.
        let mut frame = RoverScene::default().frame();
        frame.camera = Camera::Free {
            eye: Vec3::new(5.0, 0.0, 0.0),
            target: Vec3::ZERO,
            fov_y_deg: 60.0,
        };
        let cam = ViewCamera::new(&frame, 640, 480);
        let want = 480.0 / (2.0 * 5.0 * 30f32.to_radians().tan());
        let got = cam.pixels_per_metre_at(Vec3::ZERO).unwrap();
        assert!((got - want).abs() / want < 1e-3, "{got} vs {want}");
    }
}
