//! A hand-built rover-like [`Frame`] (Rocky 8 proportions: 0.200 m wheels, 0.123 m wide, 5-DOF arm at the
//! front left holding a coring tool), for tests, benchmarks and checking the renderer without physics.
//! The loads are illustrative statics, not simulation output: the weight m·g (62 kg × 3.693 m/s², DESIGN.md)
//! minus the tool's vertical push is shared equally by the six wheels, and each wheel carries one sixth of
//! the tool's horizontal push as friction.

use glam::{Quat, Vec3};

use super::frame::{Arrow, ArrowKind, Camera, CameraPreset, Frame, Primitive, Shape, Terrain};
use super::palette::{ARM, CHASSIS, LINKAGE, ROCK, SLIPPING, TOOL, WHEEL};

/// Rover mass, kg, and Mars gravity, m/s² (DESIGN.md, from the paper).
const MASS_KG: f32 = 62.0;
const MARS_G: f32 = 3.693;
/// Wheel radius and half width, m (paper: diameter 0.200 m, width 0.123 m).
/// The hand-posed scene is Rocky 8's: its six wheels, by name.
pub const ROCKY8_WHEELS: [&str; 6] = ["lf", "lm", "lr", "rf", "rm", "rr"];
const WHEEL_R: f32 = 0.100;
const WHEEL_HALF_W: f32 = 0.0615;
/// Wheel hub positions (x, |y|), m, rover frame: front, middle, rear.
const WHEEL_X: [f32; 3] = [0.36, 0.0, -0.36];
const WHEEL_Y: f32 = 0.31;
/// Arm mount (top of the chassis, front left), m, rover frame; link lengths, m: shoulder→elbow,
/// elbow→wrist, wrist pitch link, roll link; then the tool (radius, length), m.
const ARM_MOUNT: Vec3 = Vec3::new(0.26, 0.12, 0.43);
const LINKS_M: [f32; 4] = [0.30, 0.26, 0.08, 0.05];
const TOOL_R: f32 = 0.03;
const TOOL_LEN: f32 = 0.16;
/// Arrow length per newton, m/N: a wheel's share of the Mars weight (38 N) is drawn 0.38 m long.
const FORCE_SCALE_M_PER_N: f32 = 0.01;

/// Arm configurations: absolute pitch of each link below horizontal, degrees (shoulder, elbow, wrist,
/// roll link, tool).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArmPose {
    /// Folded over the deck, tool pointing forward.
    Stowed,
    /// Reaching down to a rock ahead, tool axis vertical (least slip, per the paper).
    ToolDown,
    /// Fully extended horizontally against a rock face, tool axis horizontal (the paper's Fig. 10 case).
    Horizontal,
}

impl ArmPose {
    fn pitches_deg(self) -> [f32; 5] {
        match self {
            ArmPose::Stowed => [185.0, -15.0, 0.0, 0.0, 0.0],
            ArmPose::ToolDown => [-20.0, 55.0, 90.0, 90.0, 90.0],
            ArmPose::Horizontal => [0.0; 5],
        }
    }
}

/// Parameters of the demo scene.
#[derive(Clone, Debug, PartialEq)]
pub struct RoverScene {
    pub arm: ArmPose,
    /// Nose-up slope of the terrain, degrees.
    pub slope_deg: f32,
    /// Wheels drawn red (slipping), in [`ROCKY8_WHEELS`] order.
    pub slipping: [bool; ROCKY8_WHEELS.len()],
    /// Whether to draw the ground reaction force arrows.
    pub grf_arrows: bool,
    /// Push of the tool on the rock along the tool axis, N (0: no applied-force arrow).
    pub tool_force_n: f32,
    pub camera: Camera,
    /// Shown in the overlay, s.
    pub time_s: f64,
}

impl Default for RoverScene {
    fn default() -> Self {
        Self {
            arm: ArmPose::Stowed,
            slope_deg: 0.0,
            slipping: [false; 6],
            grf_arrows: true,
            tool_force_n: 0.0,
            camera: Camera::Preset(CameraPreset::Iso),
            time_s: 0.0,
        }
    }
}

/// A box spanning `a` → `b` (rover frame) with square section of half side `half_t`, m.
fn bar(a: Vec3, b: Vec3, half_t: f32, color: [f32; 3]) -> Primitive {
    let d = b - a;
    Primitive {
        shape: Shape::Box {
            half_extents: Vec3::new(0.5 * d.length(), half_t, half_t),
        },
        position: 0.5 * (a + b),
        rotation: Quat::from_rotation_arc(Vec3::X, d.normalize()),
        color,
    }
}

fn cuboid(position: Vec3, half_extents: Vec3, color: [f32; 3]) -> Primitive {
    Primitive {
        shape: Shape::Box { half_extents },
        position,
        rotation: Quat::IDENTITY,
        color,
    }
}

impl RoverScene {
    /// The tool tip and unit tool axis, m, rover frame.
    fn arm_parts(&self, out: &mut Vec<Primitive>) -> (Vec3, Vec3) {
        let base = ARM_MOUNT + Vec3::new(0.0, 0.0, 0.04);
        out.push(cuboid(base, Vec3::new(0.035, 0.035, 0.04), ARM));
        let mut joint = base + Vec3::new(0.0, 0.0, 0.04);
        let pitches = self.arm.pitches_deg();
        for (len, pitch) in LINKS_M.iter().zip(pitches) {
            // Pitch about y: rotation_y(p) takes +x to (cos p, 0, −sin p), i.e. p below horizontal.
            let rot = Quat::from_rotation_y(pitch.to_radians());
            let dir = rot * Vec3::X;
            out.push(Primitive {
                shape: Shape::Box {
                    half_extents: Vec3::new(0.5 * len, 0.028, 0.028),
                },
                position: joint + dir * (0.5 * len),
                rotation: rot,
                color: ARM,
            });
            joint += dir * *len;
        }
        let rot = Quat::from_rotation_y(pitches[4].to_radians());
        let axis = rot * Vec3::X;
        out.push(Primitive {
            shape: Shape::Cylinder {
                radius: TOOL_R,
                half_length: 0.5 * TOOL_LEN,
            },
            position: joint + axis * (0.5 * TOOL_LEN),
            rotation: rot * Quat::from_rotation_z(-std::f32::consts::FRAC_PI_2),
            color: TOOL,
        });
        (joint + axis * TOOL_LEN, axis)
    }

    /// Builds the frame.
    pub fn frame(&self) -> Frame {
        let mut prims = Vec::new();
        for (i, x) in WHEEL_X.iter().chain(&WHEEL_X).enumerate() {
            let side = if i < 3 { 1.0 } else { -1.0 };
            let color = if self.slipping[i] { SLIPPING } else { WHEEL };
            let shape = Shape::Cylinder {
                radius: WHEEL_R,
                half_length: WHEEL_HALF_W,
            };
            prims.push(Primitive {
                shape,
                position: Vec3::new(*x, side * WHEEL_Y, WHEEL_R),
                rotation: Quat::IDENTITY,
                color,
            });
        }
        prims.push(cuboid(
            Vec3::new(0.0, 0.0, 0.36),
            Vec3::new(0.28, 0.17, 0.07),
            CHASSIS,
        ));
        for side in [1.0, -1.0] {
            let y = side * 0.235;
            let (pivot, bogie) = (Vec3::new(0.05, y, 0.33), Vec3::new(-0.18, y, 0.20));
            prims.push(bar(
                Vec3::new(WHEEL_X[0], y, WHEEL_R),
                pivot,
                0.015,
                LINKAGE,
            ));
            prims.push(bar(pivot, bogie, 0.015, LINKAGE));
            prims.push(bar(
                Vec3::new(WHEEL_X[1], y, WHEEL_R),
                bogie,
                0.015,
                LINKAGE,
            ));
            prims.push(bar(
                bogie,
                Vec3::new(WHEEL_X[2], y, WHEEL_R),
                0.015,
                LINKAGE,
            ));
        }
        prims.push(cuboid(
            Vec3::new(-0.18, 0.0, 0.58),
            Vec3::new(0.02, 0.02, 0.15),
            LINKAGE,
        ));
        prims.push(cuboid(
            Vec3::new(-0.16, 0.0, 0.76),
            Vec3::new(0.05, 0.11, 0.035),
            LINKAGE,
        ));
        let (tip, axis) = self.arm_parts(&mut prims);
        let rock = match self.arm {
            ArmPose::Horizontal => Some(cuboid(
                Vec3::new(tip.x + 0.10, tip.y, 0.25),
                Vec3::new(0.10, 0.18, 0.25),
                ROCK,
            )),
            ArmPose::ToolDown => Some(cuboid(
                tip.with_z(0.5 * tip.z),
                Vec3::new(0.11, 0.10, 0.5 * tip.z),
                ROCK,
            )),
            ArmPose::Stowed => None,
        };
        prims.extend(rock);

        let slope = Quat::from_rotation_y(-self.slope_deg.to_radians());
        // Illustrative statics: the tool pushes the rock with `push` (world), the rock pushes the rover back
        // with −push, so the wheels together carry weight + push, shared equally.
        let push = slope * axis * self.tool_force_n;
        let support = (Vec3::new(0.0, 0.0, MASS_KG * MARS_G) + push) / 6.0;
        let mut arrows = Vec::new();
        if self.grf_arrows {
            for p in &prims[..6] {
                // Tail at the contact point under the hub (rover frame, then tilted with the rover).
                let origin = slope * (p.position - Vec3::Z * WHEEL_R);
                arrows.push(Arrow {
                    origin,
                    force_n: support,
                    kind: ArrowKind::GroundReaction,
                });
            }
        }
        if self.tool_force_n > 0.0 {
            // Drawn beside the tool (0.07 m to its left), ending level with the tip: the push on the rock.
            let origin = slope * (tip + Vec3::new(0.0, 0.07, 0.0)) - push * FORCE_SCALE_M_PER_N;
            arrows.push(Arrow {
                origin,
                force_n: push,
                kind: ArrowKind::Applied,
            });
        }
        // Bodies tilt with the slope; forces are world vectors (gravity is world −z).
        for p in &mut prims {
            p.position = slope * p.position;
            p.rotation = slope * p.rotation;
        }
        let mut overlay_lines = Vec::new();
        if self.slope_deg != 0.0 {
            overlay_lines.push(format!("slope: {:.0}°", self.slope_deg));
        }
        let slipping: Vec<&str> = ROCKY8_WHEELS
            .iter()
            .zip(self.slipping)
            .filter(|(_, s)| *s)
            .map(|(n, _)| *n)
            .collect();
        if !slipping.is_empty() {
            overlay_lines.push(format!("slip: {}", slipping.join(", ")));
        }
        Frame {
            primitives: prims,
            arrows,
            terrain: Terrain {
                point: Vec3::ZERO,
                normal: slope * Vec3::Z,
                extent_m: 6.0,
            },
            ground: None,
            focus: slope * Vec3::new(0.2, 0.0, 0.3),
            anchor: slope * Vec3::new(0.2, 0.0, 0.3),
            camera: self.camera,
            force_scale_m_per_n: FORCE_SCALE_M_PER_N,
            time_s: self.time_s,
            overlay_lines,
        }
    }
}
