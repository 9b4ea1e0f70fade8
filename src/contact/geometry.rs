//! The terrain query of the contact stage: where a wheel's rim touches the ground, how deep, and the
//! ground's local normal and tangent directions there. The contact stage reads only this, so a terrain
//! other than a plane (a heightfield) changes this function and nothing downstream.

use crate::math::DVec3;
use crate::model::Terrain;

/// A wheel touching the terrain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelTouch {
    /// Contact point on the rim (mid-plane of the tread), m, world.
    pub point: DVec3,
    /// Penetration of the rim below the terrain, m (> 0).
    pub depth_m: f64,
    /// Terrain normal at the contact, unit, out of the ground.
    pub normal: DVec3,
    /// Two unit tangents of the terrain at the contact, orthogonal to each other and to `normal`.
    pub tangents: [DVec3; 2],
}

/// Contact of a wheel (centre `center` m, unit axle `axle`, radius `radius_m` m) with `terrain`; `None`
/// when the rim is above ground. The tread mid-plane is used: a rigid wheel on a plane touches along a line
/// across the tread, whose centre this is.
pub fn wheel_touch(
    terrain: &Terrain,
    center: DVec3,
    axle: DVec3,
    radius_m: f64,
) -> Option<WheelTouch> {
    let n = terrain.normal;
    // Direction in the wheel plane pointing most into the ground.
    let down = -(n - axle * n.dot(axle));
    let len = down.length();
    let dir = if len > 1e-9 { down / len } else { -n };
    let point = center + dir * radius_m;
    let depth_m = -terrain.height(point);
    (depth_m > 0.0).then_some(WheelTouch {
        point,
        depth_m,
        normal: n,
        tangents: [terrain.downhill, terrain.across],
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
        for d in c.tangents {
            assert!(d.dot(c.normal).abs() < 1e-15 && (d.length() - 1.0).abs() < 1e-15);
        }
    }
}
