//! The rock the tool presses on: a body fixed in the world (a face or a box, parry3d shapes, or one of
//! the terrain's rocks, a parry3d convex hull the wheels can rest on too) with a stiff, damped contact
//! at the tool tip and Coulomb friction across the tool axis.

use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{Cuboid, HalfSpace};

use super::terrain::Terrain;
use crate::check::Checker;
use crate::math::{DQuat, DVec3, Pose};
use crate::scenario::{RockPlacementSpec, RockShapeSpec, RockSpec, ScenarioError};

/// The rock's shape in its own frame, where the face is the plane x = 0 and the rock lies at x ≥ 0
/// (the face's outward normal is −x); a terrain rock's frame is the world.
#[derive(Clone, Debug)]
pub enum RockShape {
    Plane(HalfSpace),
    /// A cuboid centred at `(half_extents.x, 0, 0)`.
    Box(Cuboid),
    /// `terrain.rocks[index]`: the tip meets whichever of its faces it is nearest.
    Terrain(usize),
}

/// The tool tip inside the rock: where, how deep and which way out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RockTouch {
    /// Penetration of the tip below the nearest face, m (> 0).
    pub depth_m: f64,
    /// Outward normal of that face, unit, world.
    pub normal: DVec3,
}

/// Deepest the tool tip may start inside the rock, m: on the face, within a millimetre.
pub const MAX_START_DEPTH_M: f64 = 1e-3;

/// The rock body and its contact law.
#[derive(Clone, Debug)]
pub struct Rock {
    pub shape: RockShape,
    /// The rock frame in the world: origin on the face, +x into the rock (identity for a terrain rock).
    pub pose: Pose,
    /// Normal contact stiffness, N/m.
    pub stiffness_n_per_m: f64,
    /// Normal contact damping, N·s/m.
    pub damping_ns_per_m: f64,
    /// Coulomb coefficient across the tool axis, dimensionless.
    pub friction_mu: f64,
    /// Tangential stick stiffness, N/m.
    pub grip_n_per_m: f64,
    /// Tangential stick damping, N·s/m.
    pub grip_damping_ns_per_m: f64,
}

impl Rock {
    /// Compiles `spec`; `tip` and `axis` (world) place an `AtToolTip` face (through the tip, facing
    /// the tool); a `TerrainRock` is taken from `terrain`.
    pub fn compile(
        c: &Checker,
        spec: &RockSpec,
        terrain: &Terrain,
        tip: DVec3,
        axis: DVec3,
    ) -> Result<Rock, ScenarioError> {
        c.positive("rock.stiffness_n_per_m", spec.stiffness_n_per_m)?;
        c.non_negative("rock.damping_ns_per_m", spec.damping_ns_per_m)?;
        c.non_negative("rock.friction_mu", spec.friction_mu)?;
        c.positive("rock.grip_n_per_m", spec.grip_n_per_m)?;
        c.non_negative("rock.grip_damping_ns_per_m", spec.grip_damping_ns_per_m)?;
        let shape = match &spec.shape {
            RockShapeSpec::Plane => RockShape::Plane(HalfSpace::new(-DVec3::X)),
            RockShapeSpec::Box { half_extents_m } => {
                for (i, h) in half_extents_m.iter().enumerate() {
                    c.positive(&format!("rock.shape.half_extents_m[{i}]"), *h)?;
                }
                RockShape::Box(Cuboid::new(DVec3::from_array(*half_extents_m)))
            }
            RockShapeSpec::TerrainRock(index) => {
                if *index >= terrain.rocks.len() {
                    return Err(c.custom(
                        "rock.shape",
                        format!("TerrainRock({index})"),
                        &format!(
                            "names no rock: the terrain has {} (terrain.rocks, counted from 0)",
                            terrain.rocks.len()
                        ),
                    ));
                }
                if spec.placement != RockPlacementSpec::AtToolTip {
                    return Err(c.custom(
                        "rock.placement",
                        format!("{:?}", spec.placement),
                        &format!("a terrain rock lies where terrain.rocks[{index}] puts it; leave placement out"),
                    ));
                }
                RockShape::Terrain(*index)
            }
        };
        // A terrain rock lies where the terrain has it; the tool tip may rest in it at the set-points
        // (the settled arm is held by it), so only a placed face or box is checked against the tip.
        if let RockShape::Terrain(_) = shape {
            return Ok(Self::with_law(shape, Pose::IDENTITY, spec));
        }
        let (point, normal) = match &spec.placement {
            RockPlacementSpec::AtToolTip => (tip, -axis),
            RockPlacementSpec::At { point_m, normal } => {
                for (i, v) in point_m.iter().chain(normal).enumerate() {
                    let field = if i < 3 {
                        format!("rock.placement.point_m[{i}]")
                    } else {
                        format!("rock.placement.normal[{}]", i - 3)
                    };
                    c.finite(&field, *v)?;
                }
                let n = DVec3::from_array(*normal);
                if n.length() < 1e-9 {
                    return Err(c.custom(
                        "rock.placement.normal",
                        format!("{normal:?}"),
                        "must not be zero",
                    ));
                }
                (DVec3::from_array(*point_m), n.normalize())
            }
        };
        let pose = Pose::new(point, DQuat::from_rotation_arc(DVec3::X, -normal));
        Self::with_law(shape, pose, spec).tip_outside(c, terrain, tip, "rock.placement")
    }

    /// The rock, if the tool tip starts outside it or on its surface (within
    /// [`MAX_START_DEPTH_M`]); a tip starting deeper would be thrown out by the contact spring in one
    /// tick, flinging the rover. `field` is the one that placed the rock.
    fn tip_outside(
        self,
        c: &Checker,
        terrain: &Terrain,
        tip: DVec3,
        field: &str,
    ) -> Result<Self, ScenarioError> {
        match self.touch(terrain, tip) {
            Some(t) if t.depth_m > MAX_START_DEPTH_M => Err(c.custom(
                field,
                format!("tool tip {:.4} m inside", t.depth_m),
                &format!(
                    "the tool tip must start outside the rock or on its face (at most {} m \
                     in); place the face at or beyond the tip",
                    crate::number::shown(MAX_START_DEPTH_M)
                ),
            )),
            _ => Ok(self),
        }
    }

    fn with_law(shape: RockShape, pose: Pose, spec: &RockSpec) -> Self {
        Rock {
            shape,
            pose,
            stiffness_n_per_m: spec.stiffness_n_per_m,
            damping_ns_per_m: spec.damping_ns_per_m,
            friction_mu: spec.friction_mu,
            grip_n_per_m: spec.grip_n_per_m,
            grip_damping_ns_per_m: spec.grip_damping_ns_per_m,
        }
    }

    /// Which of the terrain's rocks this is, if it is one.
    #[inline]
    pub fn terrain_index(&self) -> Option<usize> {
        match self.shape {
            RockShape::Terrain(index) => Some(index),
            _ => None,
        }
    }

    /// Whether world point `p` is inside the rock, and if so how deep below which face (parry3d's
    /// point projection onto the shape's boundary; a terrain rock's, of `terrain`, by its face planes).
    pub fn touch(&self, terrain: &Terrain, p: DVec3) -> Option<RockTouch> {
        let local = self.pose.rotation.inverse() * (p - self.pose.position);
        let (proj, offset) = match &self.shape {
            RockShape::Plane(h) => (h.project_local_point(local, false), DVec3::ZERO),
            RockShape::Box(b) => {
                let offset = DVec3::X * b.half_extents.x;
                (b.project_local_point(local - offset, false), offset)
            }
            RockShape::Terrain(index) => {
                return terrain.rocks[*index]
                    .sphere_depth(p, 0.0)
                    .map(|(depth_m, normal)| RockTouch { depth_m, normal });
            }
        };
        if !proj.is_inside {
            return None;
        }
        let out = proj.point + offset - local;
        let depth_m = out.length();
        if depth_m <= 0.0 {
            return None;
        }
        Some(RockTouch {
            depth_m,
            normal: self.pose.rotation * (out / depth_m),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat() -> Terrain {
        Terrain::inclined(0.0, 0.0)
    }

    fn rock(shape: RockShapeSpec) -> Rock {
        let spec = RockSpec {
            shape,
            placement: RockPlacementSpec::At {
                point_m: [1.0, 0.0, 0.0],
                normal: [-1.0, 0.0, 0.0],
            },
            ..RockSpec::default()
        };
        Rock::compile(&Checker::new("t"), &spec, &flat(), DVec3::ZERO, DVec3::X).expect("valid")
    }

    #[test]
    fn a_point_behind_the_face_is_inside_at_its_depth_with_the_face_normal() {
        for r in [
            rock(RockShapeSpec::Plane),
            rock(RockShapeSpec::Box {
                half_extents_m: [0.2, 0.3, 0.3],
            }),
        ] {
            let t = r
                .touch(&flat(), DVec3::new(1.003, 0.05, -0.02))
                .expect("inside");
            assert!((t.depth_m - 0.003).abs() < 1e-12, "{t:?}");
            assert!((t.normal - (-DVec3::X)).length() < 1e-12, "{t:?}");
            assert!(r.touch(&flat(), DVec3::new(0.999, 0.0, 0.0)).is_none());
        }
    }

    #[test]
    fn a_box_is_finite_and_a_plane_is_not() {
        let b = rock(RockShapeSpec::Box {
            half_extents_m: [0.2, 0.3, 0.3],
        });
        assert!(
            b.touch(&flat(), DVec3::new(1.01, 0.5, 0.0)).is_none(),
            "beside the box"
        );
        assert!(
            b.touch(&flat(), DVec3::new(1.5, 0.0, 0.0)).is_none(),
            "behind the box"
        );
        assert!(
            rock(RockShapeSpec::Plane)
                .touch(&flat(), DVec3::new(1.01, 5.0, 0.0))
                .is_some()
        );
    }
}
