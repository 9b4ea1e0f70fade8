//! The ground: an inclined plane (the special case) or a heightfield, with convex rocks on it.
//!
//! Besides its surface, every terrain has a *reference plane*: the plane itself, or for a heightfield
//! the least-squares plane through the ground under the rover's wheels. The placement, the settling's
//! drift correction and the slip experiments' in-plane axes use it; the contacts use the surface.

mod build;
mod dem;
mod generate;
mod heightmap;
mod rock;

pub use build::{Footprint, MAX_CRATERS, MAX_ROCKS, build_terrain, place_on};
pub use heightmap::{Grid, HeightMap, SurfacePoint};
pub use rock::{Rock, RockPlane};

use std::sync::Arc;

use crate::math::{DVec2, DVec3};

/// What the wheels touch besides the rocks.
#[derive(Clone, Debug)]
pub enum Surface {
    /// The reference plane itself, without end.
    Plane,
    /// A finite heightfield.
    Height(Arc<HeightMap>),
}

/// The ground of a run.
#[derive(Clone, Debug)]
pub struct Terrain {
    /// Unit normal of the reference plane, pointing out of the ground.
    pub normal: DVec3,
    /// Inclination of the reference plane, rad.
    pub slope_rad: f64,
    /// Unit direction, in the reference plane, of steepest descent (any in-plane direction when flat).
    pub downhill: DVec3,
    /// A second in-plane unit direction, `normal × downhill`.
    pub across: DVec3,
    /// A point of the reference plane (the ground under the rover), m, world.
    pub origin: DVec3,
    /// The surface the wheels touch.
    pub surface: Surface,
    /// Rocks lying on it.
    pub rocks: Vec<Rock>,
}

impl Terrain {
    /// A plane through the origin inclined by `slope_rad`, descending toward world heading
    /// `downhill_heading_rad`, without rocks.
    pub fn inclined(slope_rad: f64, downhill_heading_rad: f64) -> Self {
        let (normal, downhill) = plane_axes(slope_rad, downhill_heading_rad);
        Self {
            normal,
            slope_rad,
            downhill,
            across: normal.cross(downhill),
            origin: DVec3::ZERO,
            surface: Surface::Plane,
            rocks: Vec::new(),
        }
    }

    /// Height of `p` above the reference plane along its normal, m (negative: below it).
    #[inline]
    pub fn height(&self, p: DVec3) -> f64 {
        self.normal.dot(p - self.origin)
    }

    /// Height of the ground (the surface, not the rocks) at world `xy`, m; `None` off a heightfield.
    pub fn ground_z(&self, xy: DVec2) -> Option<f64> {
        match &self.surface {
            Surface::Plane => {
                let n = self.normal;
                Some(
                    self.origin.z
                        - (n.x * (xy.x - self.origin.x) + n.y * (xy.y - self.origin.y)) / n.z,
                )
            }
            Surface::Height(map) => map.surface(xy).map(|s| s.height_m),
        }
    }

    /// How far a sphere of radius `radius_m` (m) centred at world `p` is into the ground or a rock, m,
    /// and the outward normal there (the surface's local normal, or the rock face's); the deepest of
    /// them, `None` when clear. Rock `skip` (if any) is left out. Off a heightfield there is no ground.
    /// On a heightfield the depth is along the normal of the triangle under `p`. Allocates nothing.
    pub fn sphere_touch(
        &self,
        p: DVec3,
        radius_m: f64,
        skip: Option<usize>,
    ) -> Option<(f64, DVec3)> {
        let ground = match &self.surface {
            Surface::Plane => Some((radius_m - self.height(p), self.normal)),
            // An arm point well above the highest ground touches nothing there: no query.
            Surface::Height(map) if map.clear_above(p, radius_m) => None,
            Surface::Height(map) => map
                .surface(p.truncate())
                .map(|s| (radius_m - s.normal.z * (p.z - s.height_m), s.normal)),
        };
        let mut deepest = ground.filter(|(d, _)| *d > 0.0);
        for (i, rock) in self.rocks.iter().enumerate() {
            if Some(i) == skip {
                continue;
            }
            if let Some(t) = rock.sphere_depth(p, radius_m)
                && deepest.is_none_or(|(d, _)| t.0 > d)
            {
                deepest = Some(t);
            }
        }
        deepest
    }

    /// Whether it is the bare plane: no heightfield, no rocks.
    #[inline]
    pub fn is_bare_plane(&self) -> bool {
        matches!(self.surface, Surface::Plane) && self.rocks.is_empty()
    }

    /// Whether a wheel centred over world `xy` has ground under its whole footprint (`margin_m` from a
    /// heightfield's edge, m). Always true on the plane.
    #[inline]
    pub fn holds(&self, xy: DVec2, margin_m: f64) -> bool {
        match &self.surface {
            Surface::Plane => true,
            Surface::Height(map) => map.contains(xy, margin_m),
        }
    }
}

/// Normal and downhill direction of a plane inclined by `slope_rad` toward heading
/// `downhill_heading_rad`.
pub(crate) fn plane_axes(slope_rad: f64, downhill_heading_rad: f64) -> (DVec3, DVec3) {
    let d = DVec3::new(downhill_heading_rad.cos(), downhill_heading_rad.sin(), 0.0);
    let normal = DVec3::Z * slope_rad.cos() + d * slope_rad.sin();
    let downhill = (d * slope_rad.cos() - DVec3::Z * slope_rad.sin()).normalize();
    (normal, downhill)
}

/// Steepest-descent direction in a surface of unit normal `n`; `fallback` where it is level.
#[inline]
pub fn downhill_of(n: DVec3, fallback: DVec3) -> DVec3 {
    let d = n * n.z - DVec3::Z;
    let len = d.length();
    if len > 1e-9 { d / len } else { fallback }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_descends_toward_its_heading() {
        let t = Terrain::inclined(25f64.to_radians(), std::f64::consts::PI);
        // Downhill is −x: a point on the plane further along −x is lower.
        assert!(t.downhill.x < 0.0 && t.downhill.z < 0.0);
        assert!(t.height(t.downhill).abs() < 1e-15);
        assert!((t.normal.z - 25f64.to_radians().cos()).abs() < 1e-15);
        assert!((t.downhill.z + 25f64.to_radians().sin()).abs() < 1e-15);
    }

    #[test]
    fn downhill_of_a_plane_normal_is_the_planes_downhill() {
        let t = Terrain::inclined(25f64.to_radians(), 0.7);
        let d = downhill_of(t.normal, DVec3::X);
        assert!(
            (d - t.downhill).length() < 1e-12,
            "{d:?} vs {:?}",
            t.downhill
        );
        assert_eq!(downhill_of(DVec3::Z, DVec3::Y), DVec3::Y);
    }
}
