//! The renderer's input: a [`Frame`], plain data extracted from the simulation once per drawn frame.
//!
//! World frame: z up, x forward (rover heading), y left; metres and newtons. Colours are sRGB in 0..=1.

use std::str::FromStr;
use std::sync::Arc;

use glam::{Quat, Vec3};

use super::RenderError;
use super::ground::GroundMesh;
use crate::math::{DVec3, Pose};

/// The shape of a [`Primitive`], in its local frame (centred on the local origin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A box; `half_extents` in m along local x, y, z.
    Box { half_extents: Vec3 },
    /// A cylinder with its axis along local y; `radius` and `half_length` in m.
    Cylinder { radius: f32, half_length: f32 },
}

/// One rigid body to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive {
    /// Box or cylinder, sizes in m.
    pub shape: Shape,
    /// Centre of the shape, m, world.
    pub position: Vec3,
    /// Orientation of the shape relative to world (normalised before use).
    pub rotation: Quat,
    /// Base colour, sRGB in 0..=1 (the lead paints slipping wheels red).
    pub color: [f32; 3],
}

/// What a force arrow shows; sets its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrowKind {
    /// Ground reaction force at a wheel contact, or its component along the contact normal: blue, as in
    /// the paper's Fig. 9.
    GroundReaction,
    /// The friction (tangential) component of a ground reaction force: green.
    GroundFriction,
    /// A force applied by the user, a script or the tool: orange.
    Applied,
    /// The rock's force on the tool at the tool–rock contact, drawn from the contact outward: magenta.
    RockReaction,
}

impl Primitive {
    /// A primitive at a physics pose (f64, m, world), converted to the renderer's f32.
    pub fn at_pose(shape: Shape, pose: &Pose, color: [f32; 3]) -> Self {
        Self {
            shape,
            position: pose.position.as_vec3(),
            rotation: pose.rotation.as_quat(),
            color,
        }
    }
}

impl Arrow {
    /// An arrow from physics vectors: tail `origin` (m, world) and `force_n` (N, world), f64 → f32.
    pub fn from_f64(origin: DVec3, force_n: DVec3, kind: ArrowKind) -> Self {
        Self {
            origin: origin.as_vec3(),
            force_n: force_n.as_vec3(),
            kind,
        }
    }
}

impl ArrowKind {
    /// The arrow's colour, sRGB in 0..=1.
    pub fn color(self) -> [f32; 3] {
        match self {
            ArrowKind::GroundReaction => [0.10, 0.32, 1.00],
            ArrowKind::GroundFriction => [0.15, 0.78, 0.22],
            ArrowKind::Applied => [1.00, 0.50, 0.00],
            ArrowKind::RockReaction => [0.85, 0.20, 0.80],
        }
    }
}

/// A force arrow: tail at `origin`, pointing along `force_n`; drawn length = |force_n| * [`Frame::force_scale_m_per_n`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrow {
    /// Tail of the arrow (point of application), m, world.
    pub origin: Vec3,
    /// The force, N, world.
    pub force_n: Vec3,
    /// Sets the colour (blue GRF, orange applied).
    pub kind: ArrowKind,
}

/// Terrain: a plane through `point` with unit `normal`, drawn as a square of side `extent_m` in the
/// procedural regolith (its texture makes motion and slip visible). The square's first axis is world x
/// projected onto the plane (world y where the plane is perpendicular to x).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terrain {
    /// A point on the plane and the centre of the drawn square, m, world.
    pub point: Vec3,
    /// Plane normal, world (normalised before use; must not be zero).
    pub normal: Vec3,
    /// Side of the drawn square, m.
    pub extent_m: f32,
}

/// Camera positions framed around [`Frame::focus`] (`world`: [`Frame::anchor`]). Parsed from "iso",
/// "side", "top", "follow", "world".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraPreset {
    /// From front-left and above, where the arm is mounted.
    Iso,
    /// From the left (+y), level with the chassis.
    Side,
    /// From straight above, rover heading (+x) pointing up in the image.
    Top,
    /// From behind (−x) and above, as a chase camera.
    Follow,
    /// As `iso`, but around [`Frame::anchor`] (the rover's start), fixed in the world: a slide is seen
    /// as the rover moving through the picture.
    World,
}

/// Where the picture is taken from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camera {
    /// A preset framed around [`Frame::focus`].
    Preset(CameraPreset),
    /// A free camera: `eye` and `target` in m, world; vertical field of view `fov_y_deg` in degrees.
    Free {
        eye: Vec3,
        target: Vec3,
        fov_y_deg: f32,
    },
}

/// Everything the renderer draws for one image.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Rigid bodies: chassis, wheels (red when slipping), rockers, arm links, tool, rocks.
    pub primitives: Vec<Primitive>,
    /// Force arrows (ground reaction per wheel contact, applied forces).
    pub arrows: Vec<Arrow>,
    /// The ground plane (not drawn where `ground` replaces it).
    pub terrain: Terrain,
    /// The heightfield and rocks, built once per model (shared between frames).
    pub ground: Option<Arc<GroundMesh>>,
    /// Rover centre, m, world; presets look at it.
    pub focus: Vec3,
    /// A point fixed in the world (the rover's start), m; the `world` preset looks at it.
    pub anchor: Vec3,
    /// Where the picture is taken from.
    pub camera: Camera,
    /// Drawn arrow length per newton, m/N (> 0).
    pub force_scale_m_per_n: f32,
    /// Simulation time shown in the overlay, s.
    pub time_s: f64,
    /// Extra legend lines (e.g. "slip: rf, rr").
    pub overlay_lines: Vec<String>,
}

impl Default for Terrain {
    /// Flat ground through the origin: a 6 m square with grid lines every 0.25 m.
    fn default() -> Self {
        Self {
            point: Vec3::ZERO,
            normal: Vec3::Z,
            extent_m: 6.0,
        }
    }
}

impl Default for Frame {
    /// Nothing but flat terrain, seen from the iso preset around (0, 0, 0.3) m, arrows at 0.01 m/N.
    fn default() -> Self {
        Self {
            primitives: Vec::new(),
            arrows: Vec::new(),
            terrain: Terrain::default(),
            ground: None,
            focus: Vec3::new(0.0, 0.0, 0.3),
            anchor: Vec3::new(0.0, 0.0, 0.3),
            camera: Camera::Preset(CameraPreset::Iso),
            force_scale_m_per_n: 0.01,
            time_s: 0.0,
            overlay_lines: Vec::new(),
        }
    }
}

impl FromStr for CameraPreset {
    type Err = RenderError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "iso" => Ok(CameraPreset::Iso),
            "side" => Ok(CameraPreset::Side),
            "top" => Ok(CameraPreset::Top),
            "follow" => Ok(CameraPreset::Follow),
            "world" => Ok(CameraPreset::World),
            _ => Err(RenderError::ParseCamera {
                input: s.into(),
                reason: "expected iso|side|top|follow|world",
            }),
        }
    }
}

/// Default vertical field of view of a free camera, degrees.
pub const DEFAULT_FOV_Y_DEG: f32 = 40.0;

impl FromStr for Camera {
    type Err = RenderError;
    /// "iso|side|top|follow", or a free camera "eye=x,y,z;target=x,y,z[;fov=deg]" (m, degrees).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if !s.contains('=') {
            return s.parse().map(Camera::Preset);
        }
        let err = |reason| RenderError::ParseCamera {
            input: s.into(),
            reason,
        };
        let (mut eye, mut target, mut fov) = (None, None, DEFAULT_FOV_Y_DEG);
        for part in s.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, value) = part
                .split_once('=')
                .ok_or(err("each part must be key=value"))?;
            match key.trim() {
                "eye" => {
                    eye = Some(parse_vec3(value).ok_or(err("eye must be x,y,z (finite numbers)"))?)
                }
                "target" => {
                    target = Some(
                        parse_vec3(value).ok_or(err("target must be x,y,z (finite numbers)"))?,
                    )
                }
                "fov" => {
                    fov = value
                        .trim()
                        .parse()
                        .map_err(|_| err("fov must be a number of degrees"))?
                }
                _ => return Err(err("keys are eye, target, fov")),
            }
        }
        let camera = Camera::Free {
            eye: eye.ok_or(err("missing eye=x,y,z"))?,
            target: target.ok_or(err("missing target=x,y,z"))?,
            fov_y_deg: fov,
        };
        camera.validate()?;
        Ok(camera)
    }
}

fn parse_vec3(s: &str) -> Option<Vec3> {
    let mut it = s
        .split(',')
        .map(|c| c.trim().parse::<f32>().ok().filter(|v| v.is_finite()));
    let v = Vec3::new(it.next()??, it.next()??, it.next()??);
    it.next().is_none().then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn physics_poses_and_vectors_convert_to_f32() {
        let pose = Pose::new(
            DVec3::new(1.0, -2.0, 0.25),
            glam::DQuat::from_rotation_z(0.5),
        );
        let p = Primitive::at_pose(
            Shape::Box {
                half_extents: Vec3::ONE,
            },
            &pose,
            [1.0; 3],
        );
        assert_eq!(p.position, Vec3::new(1.0, -2.0, 0.25));
        assert!(p.rotation.abs_diff_eq(Quat::from_rotation_z(0.5), 1e-7));
        let a = Arrow::from_f64(
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, 38.2),
            ArrowKind::GroundReaction,
        );
        assert_eq!(a.force_n, Vec3::new(0.0, 0.0, 38.2));
    }

    #[test]
    fn presets_parse_case_insensitively_and_reject_unknown_names() {
        assert_eq!(
            "ISO".parse::<Camera>().unwrap(),
            Camera::Preset(CameraPreset::Iso)
        );
        assert_eq!(
            "follow".parse::<CameraPreset>().unwrap(),
            CameraPreset::Follow
        );
        let e = "front".parse::<Camera>().unwrap_err().to_string();
        assert!(
            e.contains("front") && e.contains("iso|side|top|follow"),
            "{e}"
        );
    }

    #[test]
    fn free_camera_parses_eye_target_and_optional_fov() {
        let c: Camera = "eye=3,2,1.5; target=0,0,0.3".parse().unwrap();
        let want = Camera::Free {
            eye: Vec3::new(3.0, 2.0, 1.5),
            target: Vec3::new(0.0, 0.0, 0.3),
            fov_y_deg: 40.0,
        };
        assert_eq!(c, want);
        let c: Camera = "eye=1,0,0;target=0,0,0;fov=60".parse().unwrap();
        assert!(matches!(
            c,
            Camera::Free {
                fov_y_deg: 60.0,
                ..
            }
        ));
    }

    #[test]
    fn free_camera_errors_name_the_problem() {
        let e = "eye=1,0;target=0,0,0"
            .parse::<Camera>()
            .unwrap_err()
            .to_string();
        assert!(e.contains("eye must be x,y,z"), "{e}");
        let e = "eye=1,1,1;target=1,1,1"
            .parse::<Camera>()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("camera.target") && e.contains("must differ"),
            "{e}"
        );
        let e = "eye=1,0,0;target=0,0,0;fov=180"
            .parse::<Camera>()
            .unwrap_err()
            .to_string();
        assert!(e.contains("`camera.fov_y_deg` = 180.0"), "{e}");
    }
}
