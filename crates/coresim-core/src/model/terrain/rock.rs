//! A rock: a convex polyhedron (parry3d's `ConvexPolyhedron`, the convex hull of its points) in the
//! world, with its face planes kept for the wheel query.

use parry3d_f64::shape::ConvexPolyhedron;

use crate::math::{DVec2, DVec3};

/// One face plane of a rock: the rock is where `normal·x ≤ offset_m` for every face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RockPlane {
    /// Outward unit normal, world.
    pub normal: DVec3,
    /// `normal·x` on the face, m.
    pub offset_m: f64,
    /// Smallest `normal·x` over the rock (its far side along this normal), m.
    pub back_m: f64,
}

/// A convex rock, world frame.
#[derive(Clone, Debug)]
pub struct Rock {
    hull: ConvexPolyhedron,
    planes: Vec<RockPlane>,
    /// Centre of the bounding sphere, m, world.
    pub center: DVec3,
    /// Radius of the bounding sphere, m.
    pub radius_m: f64,
}

impl Rock {
    /// The convex hull of `points` (world, m); `None` if they span no volume.
    pub fn hull_of(points: &[DVec3]) -> Option<Self> {
        let hull = ConvexPolyhedron::from_convex_hull(points)?;
        let vertices = hull.points();
        let adjacent = hull.vertices_adj_to_face();
        let planes: Vec<RockPlane> = hull
            .faces()
            .iter()
            .map(|f| {
                let v = vertices[adjacent[f.first_vertex_or_edge as usize] as usize];
                let back_m = vertices
                    .iter()
                    .map(|p| f.normal.dot(*p))
                    .fold(f64::INFINITY, f64::min);
                RockPlane {
                    normal: f.normal,
                    offset_m: f.normal.dot(v),
                    back_m,
                }
            })
            .collect();
        let center = vertices.iter().copied().sum::<DVec3>() / vertices.len() as f64;
        let radius_m = vertices
            .iter()
            .map(|p| (*p - center).length())
            .fold(0.0, f64::max);
        (radius_m > 0.0 && planes.len() >= 4).then_some(Self {
            hull,
            planes,
            center,
            radius_m,
        })
    }

    /// Face planes.
    #[inline]
    pub fn planes(&self) -> &[RockPlane] {
        &self.planes
    }

    /// Its surface as triangles (corners, m, world, and index triples into them), for drawing.
    pub fn triangles(&self) -> (Vec<DVec3>, Vec<[u32; 3]>) {
        self.hull.to_trimesh()
    }

    /// How far a sphere of radius `radius_m` (m) centred at world `p` reaches into the rock, m, and the
    /// outward normal of the face it leaves by; `None` when clear. Over the face planes (the separating
    /// axes of `contact::wheel_rock`): exact for a point (`radius_m` = 0: its distance to the nearest
    /// face) and for a sphere over a face; off an edge a sphere may touch up to r·(1 − cos 45°) early.
    /// Allocates nothing (parry's own inside projection, EPA, would).
    pub fn sphere_depth(&self, p: DVec3, radius_m: f64) -> Option<(f64, DVec3)> {
        if (p - self.center).length() > self.radius_m + radius_m {
            return None;
        }
        let mut best: Option<(f64, DVec3)> = None;
        for f in &self.planes {
            let out = f.offset_m + radius_m - f.normal.dot(p);
            if out <= 0.0 {
                return None;
            }
            if best.is_none_or(|(o, _)| out < o) {
                best = Some((out, f.normal));
            }
        }
        best
    }

    /// Height of its top surface above world `xy`, m; `None` where it does not cover `xy`.
    pub fn top_z(&self, xy: DVec2) -> Option<f64> {
        let (mut top, mut bottom) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &self.planes {
            let n = p.normal;
            let rest = p.offset_m - n.x * xy.x - n.y * xy.y;
            if n.z > 1e-9 {
                top = top.min(rest / n.z);
            } else if n.z < -1e-9 {
                bottom = bottom.max(rest / n.z);
            } else if rest < 0.0 {
                return None;
            }
        }
        (top.is_finite() && top >= bottom).then_some(top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block() -> Rock {
        let mut pts = Vec::new();
        for x in [-0.2, 0.2] {
            for y in [-0.1, 0.1] {
                for z in [0.0, 0.05] {
                    pts.push(DVec3::new(x, y, z));
                }
            }
        }
        Rock::hull_of(&pts).expect("a block")
    }

    #[test]
    fn a_block_has_six_faces_and_its_top_where_it_stands() {
        let r = block();
        assert_eq!(r.planes().len(), 6, "{:?}", r.planes());
        let top = r
            .planes()
            .iter()
            .find(|p| p.normal.z > 0.99)
            .expect("a top face");
        assert!((top.offset_m - 0.05).abs() < 1e-12 && top.back_m.abs() < 1e-12);
        assert_eq!(r.top_z(DVec2::new(0.1, 0.05)), Some(0.05));
        assert_eq!(r.top_z(DVec2::new(0.3, 0.0)), None);
        assert!((r.radius_m - DVec3::new(0.2, 0.1, 0.025).length()).abs() < 1e-12);
    }

    #[test]
    fn a_point_inside_is_as_deep_as_its_nearest_face_and_a_sphere_reaches_by_its_radius() {
        let r = block();
        // 0.01 m below the top, 0.05 m from the +y side: the top is the way out.
        let (d, n) = r
            .sphere_depth(DVec3::new(0.1, 0.05, 0.04), 0.0)
            .expect("inside");
        assert!(
            (d - 0.01).abs() < 1e-12 && (n - DVec3::Z).length() < 1e-12,
            "{d} {n:?}"
        );
        // A sphere of 0.03 m, 0.02 m above the top: 0.01 m in, pushed up.
        let (d, n) = r
            .sphere_depth(DVec3::new(0.0, 0.0, 0.07), 0.03)
            .expect("touching");
        assert!(
            (d - 0.01).abs() < 1e-12 && (n - DVec3::Z).length() < 1e-12,
            "{d} {n:?}"
        );
        assert!(r.sphere_depth(DVec3::new(0.0, 0.0, 0.07), 0.01).is_none());
        assert!(
            r.sphere_depth(DVec3::new(0.25, 0.0, 0.02), 0.0).is_none(),
            "beside it"
        );
    }

    #[test]
    fn flat_points_are_no_rock() {
        let pts = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)];
        assert!(Rock::hull_of(&pts).is_none());
    }
}
