//! Wheel (rim mid-plane circle) against a heightfield: the rim point deepest below the surface and the
//! normal of the triangle it lies under.
//!
//! The deepest rim point below a plane of normal n is the rim point furthest along −n. On a
//! heightfield n depends on where that point lands, so the query iterates: take the normal of the
//! triangle under the wheel's centre, find the rim point deepest along it, take the normal of the
//! triangle under that point, until the triangle repeats (one round on a plane; at most `ROUNDS`).
//! The depth is that point's distance below its triangle's plane, along the triangle's normal.

use super::geometry::{Touch, deepest_rim_point};
use crate::math::DVec3;
use crate::model::terrain::{HeightMap, SurfacePoint};

/// Most rounds of the fixed-point search for the deepest rim point.
const ROUNDS: usize = 4;

/// Contact of a wheel (centre `center` m, unit axle `axle`, radius `radius_m` m) with `map`; `None`
/// when the rim is above the surface or off the grid. Allocates nothing.
pub fn wheel_heightfield(
    map: &HeightMap,
    center: DVec3,
    axle: DVec3,
    radius_m: f64,
) -> Option<Touch> {
    let mut normal = map.surface(center.truncate())?.normal;
    let mut found = None;
    for _ in 0..ROUNDS {
        let point = deepest_rim_point(center, axle, radius_m, normal);
        let s = map.surface(point.truncate())?;
        found = Some((point, s));
        if s.normal == normal {
            break;
        }
        normal = s.normal;
    }
    let (point, s): (DVec3, SurfacePoint) = found?;
    let depth_m = s.normal.z * (s.height_m - point.z);
    (depth_m > 0.0).then_some(Touch {
        point,
        depth_m,
        normal: s.normal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec2;
    use crate::model::terrain::Grid;

    /// A V-shaped valley along y: slopes of gradient ±g meeting at x = 0.
    fn valley(g: f64) -> HeightMap {
        let (nx, ny, cell) = (21, 5, 0.1);
        let mut heights_m = Vec::new();
        for _ in 0..ny {
            for ix in 0..nx {
                heights_m.push(g * ((ix as f64 - 10.0) * cell).abs());
            }
        }
        HeightMap::new(&Grid { nx, ny, heights_m }, cell, DVec2::ZERO)
    }

    #[test]
    fn on_one_flank_the_contact_is_along_that_flanks_normal() {
        let g = 0.5;
        let map = valley(g);
        // A wheel in the x–z plane (axle along y) centred above the +x flank.
        let n = DVec3::new(-g, 0.0, 1.0).normalize();
        let foot = DVec3::new(0.6, 0.0, g * 0.6);
        let center = foot + n * (0.1 - 1e-3);
        let t = wheel_heightfield(&map, center, DVec3::Y, 0.1).expect("touches");
        assert!((t.normal - n).length() < 1e-12, "{:?}", t.normal);
        assert!((t.depth_m - 1e-3).abs() < 1e-12, "{}", t.depth_m);
        assert!(
            (t.point - (foot - n * 1e-3)).length() < 1e-12,
            "{:?}",
            t.point
        );
        assert!(wheel_heightfield(&map, center + n * 2e-3, DVec3::Y, 0.1).is_none());
    }

    #[test]
    fn off_the_grid_there_is_no_contact() {
        let map = valley(0.0);
        assert!(wheel_heightfield(&map, DVec3::new(1.2, 0.0, 0.05), DVec3::Y, 0.1).is_none());
    }
}
