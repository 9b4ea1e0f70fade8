//! Wheel (rim mid-plane circle) against a convex rock: separating-axis test over the rock's face
//! normals (Gottschalk, Lin & Manocha 1996, "OBBTree", the SAT for convex shapes).
//!
//! Along a face normal n (the rock is where n·x ≤ d, its far side at n·x = b), the rim spans
//! [n·c − r·s, n·c + r·s] with s = |n projected into the wheel plane|: the overlap is
//! min(d − (n·c − r·s), (n·c + r·s) − b). Any face with no overlap separates the two; otherwise the
//! face with the least d − (n·c − r·s) (the way out through that face) is the contact: its normal, the
//! rim point deepest along −n, and that overlap as the depth. (The far-side term only separates: the
//! way out through the far side is another face's own term.) Only face normals are tested (not rim–edge axes), so near a rock's edge a wheel may
//! touch up to r·(1 − cos 45°) early; wheels resting on a face, the case this serves, are exact.

use super::geometry::{Touch, deepest_rim_point};
use crate::math::DVec3;
use crate::model::terrain::Rock;

/// Contact of a wheel (centre `center` m, unit axle `axle`, radius `radius_m` m) with `rock`; `None`
/// when clear. Allocates nothing.
pub fn wheel_rock(rock: &Rock, center: DVec3, axle: DVec3, radius_m: f64) -> Option<Touch> {
    if (center - rock.center).length() > radius_m + rock.radius_m {
        return None;
    }
    let mut best: Option<(f64, DVec3)> = None;
    for p in rock.planes() {
        let n = p.normal;
        let spread = radius_m * (n - axle * n.dot(axle)).length();
        let at = n.dot(center);
        // Overlap pushing the wheel out through this face, and through the rock's far side.
        let (out, through) = (p.offset_m - (at - spread), at + spread - p.back_m);
        if out.min(through) <= 0.0 {
            return None;
        }
        if best.is_none_or(|(o, _)| out < o) {
            best = Some((out, n));
        }
    }
    let (depth_m, n) = best?;
    let point = deepest_rim_point(center, axle, radius_m, n);
    Some(Touch {
        point,
        depth_m,
        normal: n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wedge: a 0.4 m square base, its top rising along +x at `slope` from 0.02 m to the far side.
    fn wedge(slope: f64) -> Rock {
        let (h0, h1) = (0.02, 0.02 + 0.4 * slope.tan());
        let mut pts = Vec::new();
        for (x, h) in [(-0.2, h0), (0.2, h1)] {
            for y in [-0.2, 0.2] {
                pts.push(DVec3::new(x, y, -0.05));
                pts.push(DVec3::new(x, y, h));
            }
        }
        Rock::hull_of(&pts).expect("a wedge")
    }

    #[test]
    fn a_wheel_on_a_wedge_touches_along_the_slope_normal() {
        let slope = 15f64.to_radians();
        let rock = wedge(slope);
        let n = DVec3::new(-slope.sin(), 0.0, slope.cos());
        // Ground point of the top face at x = 0: height 0.02 + 0.2 tan 15°.
        let foot = DVec3::new(0.0, 0.05, 0.02 + 0.2 * slope.tan());
        let center = foot + n * (0.1 - 2e-3);
        let t = wheel_rock(&rock, center, DVec3::Y, 0.1).expect("on the wedge");
        assert!((t.normal - n).length() < 1e-12, "{:?}", t.normal);
        assert!((t.depth_m - 2e-3).abs() < 1e-12, "{}", t.depth_m);
        assert!((t.point - (foot - n * 2e-3)).length() < 1e-12);
        // Lifted clear, or beside the rock: no contact.
        assert!(wheel_rock(&rock, center + n * 3e-3, DVec3::Y, 0.1).is_none());
        assert!(wheel_rock(&rock, center + DVec3::Y * 0.4, DVec3::Y, 0.1).is_none());
    }

    #[test]
    fn a_wheel_sunk_past_half_a_thin_slab_is_still_pushed_up() {
        // A slab 4 cm thick; the rim 3 cm into it: the way out is up through the top, not down.
        let mut pts = Vec::new();
        for x in [-0.2, 0.2] {
            for y in [-0.2, 0.2] {
                pts.push(DVec3::new(x, y, 0.0));
                pts.push(DVec3::new(x, y, 0.04));
            }
        }
        let slab = Rock::hull_of(&pts).unwrap();
        let t = wheel_rock(&slab, DVec3::new(0.0, 0.0, 0.11), DVec3::Y, 0.1).unwrap();
        assert!((t.normal - DVec3::Z).length() < 1e-12, "{:?}", t.normal);
        assert!((t.depth_m - 0.03).abs() < 1e-12, "{}", t.depth_m);
    }
}
