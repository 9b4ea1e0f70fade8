//! The terrain query of the contact stage: where a wheel's rim touches the ground or a rock, how deep,
//! and the surface's local normal and tangent directions there. The contact stage reads only this, so
//! the ground's shape (plane, heightfield, rocks) changes this module and nothing downstream.
//!
//! A wheel is its rim's mid-plane circle (a rigid wheel on a plane touches along a line across the
//! tread, whose centre this is). Against each surface the query finds the rim point deepest below it;
//! of the ground and the rocks, the one the wheel sinks into deepest carries it.

use super::wheel_heightfield::wheel_heightfield;
use super::wheel_rock::wheel_rock;
use crate::math::DVec3;
use crate::model::{Surface, Terrain};

/// A point of a body touching a surface: a wheel's rim on the terrain or a rock, the tool tip in the
/// rock it cores.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touch {
    /// Contact point (a wheel's: on the rim, mid-plane of the tread), m, world.
    pub point: DVec3,
    /// Penetration of the rim below the surface, m (> 0).
    pub depth_m: f64,
    /// Surface normal at the contact, unit, out of the ground (or rock); the friction acts in the
    /// plane across it.
    pub normal: DVec3,
}

/// The rim point of a wheel (centre `center`, unit axle `axle`, radius `radius_m`, m) deepest along
/// `−n`: the direction in the wheel plane pointing most into a surface of normal `n`.
#[inline]
pub fn deepest_rim_point(center: DVec3, axle: DVec3, radius_m: f64, n: DVec3) -> DVec3 {
    let down = -(n - axle * n.dot(axle));
    let len = down.length();
    let dir = if len > 1e-9 { down / len } else { -n };
    center + dir * radius_m
}

/// Contact of a wheel (centre `center` m, unit axle `axle`, radius `radius_m` m) with `terrain`: the
/// deepest of the ground's and the rocks' touches; `None` when the rim is clear of all. Allocates
/// nothing.
pub fn wheel_touch(terrain: &Terrain, center: DVec3, axle: DVec3, radius_m: f64) -> Option<Touch> {
    let ground = match &terrain.surface {
        Surface::Plane => wheel_plane(terrain, center, axle, radius_m),
        Surface::Height(map) => wheel_heightfield(map, center, axle, radius_m),
    };
    terrain
        .rocks
        .iter()
        .filter_map(|r| wheel_rock(r, center, axle, radius_m))
        .fold(ground, |best, t| match best {
            Some(b) if b.depth_m >= t.depth_m => Some(b),
            _ => Some(t),
        })
}

/// Contact of a wheel with the reference plane.
fn wheel_plane(terrain: &Terrain, center: DVec3, axle: DVec3, radius_m: f64) -> Option<Touch> {
    let n = terrain.normal;
    let point = deepest_rim_point(center, axle, radius_m, n);
    let depth_m = -terrain.height(point);
    (depth_m > 0.0).then_some(Touch {
        point,
        depth_m,
        normal: n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn upright_wheel_touches_below_its_centre() {
        let t = Terrain::inclined(0.0, 0.0);
        let c = wheel_touch(&t, DVec3::new(1.0, 2.0, 0.099), DVec3::Y, 0.1).unwrap();
        assert!((c.point - DVec3::new(1.0, 2.0, -0.001)).length() < 1e-12);
        assert!((c.depth_m - 0.001).abs() < 1e-12);
        assert!(wheel_touch(&t, DVec3::new(0.0, 0.0, 0.101), DVec3::Y, 0.1).is_none());
    }

    #[test]
    fn on_a_slope_the_contact_is_along_the_normal() {
        let slope = 25f64.to_radians();
        let t = Terrain::inclined(slope, 0.0);
        // A wheel whose axle lies in the plane, centred one radius above the plane.
        let axle = t.across;
        let c = wheel_touch(&t, t.normal * 0.0999, axle, 0.1).expect("sunk 0.1 mm");
        assert!(
            (c.point + t.normal * 1e-4).length() < 1e-12,
            "contact at {:?}",
            c.point
        );
        assert_eq!(c.normal, t.normal);
    }
}
