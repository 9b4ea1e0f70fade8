//! A heightfield on parry3d's `HeightField`, placed in the world.
//!
//! parry's heightfield is y-up: heights along its y, the grid over its x and z, centred on its origin.
//! coresim is z-up, so the field's local frame is the cyclic permutation (x, y, z)_local =
//! (y − c_y, z, x − c_x)_world — a proper rotation, so triangle orientation and normals carry over. Its
//! rows (local z) run along world x and its columns (local x) along world y.

use parry3d_f64::shape::{HeightField, Triangle};
use parry3d_f64::utils::Array2;

use crate::math::{DVec2, DVec3};

/// Heights on a regular grid, before they become a `HeightMap`.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Samples along world x.
    pub nx: usize,
    /// Samples along world y.
    pub ny: usize,
    /// Heights, m: sample (ix, iy) at `ix + iy·nx` (ix along +x, iy along +y).
    pub heights_m: Vec<f64>,
}

/// A lower bound on the normal z of every triangle of `grid` (spacing `cell_m`, m), whichever diagonal
/// splits its cells: each triangle's gradient has one x-edge and one y-edge difference of its cell.
fn least_normal_z(grid: &Grid, cell_m: f64) -> f64 {
    let h = |ix: usize, iy: usize| grid.heights_m[ix + iy * grid.nx];
    let mut steepest: f64 = 0.0;
    for iy in 0..grid.ny - 1 {
        for ix in 0..grid.nx - 1 {
            let gx = (h(ix + 1, iy) - h(ix, iy))
                .abs()
                .max((h(ix + 1, iy + 1) - h(ix, iy + 1)).abs());
            let gy = (h(ix, iy + 1) - h(ix, iy))
                .abs()
                .max((h(ix + 1, iy + 1) - h(ix + 1, iy)).abs());
            steepest = steepest.max((gx * gx + gy * gy) / (cell_m * cell_m));
        }
    }
    1.0 / (1.0 + steepest).sqrt()
}

/// The surface at one place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Height of the surface, m, world z.
    pub height_m: f64,
    /// Unit normal of the triangle there, out of the ground, world.
    pub normal: DVec3,
}

/// A heightfield in the world.
#[derive(Clone, Debug)]
pub struct HeightMap {
    field: HeightField,
    /// World x, y of the grid's centre, m.
    center: DVec2,
    /// Half the grid's extent along world x and y, m.
    half_extent: DVec2,
    /// Sample spacing, m.
    cell_m: f64,
    nx: usize,
    ny: usize,
    /// The highest sample, m, world z.
    top_m: f64,
    /// A lower bound on every triangle's normal's world z component (its cosine of slope), > 0.
    least_normal_z: f64,
}

impl HeightMap {
    /// The heightfield of `grid` (at least 2 × 2 samples) with sample spacing `cell_m` (m), centred on
    /// world `center` (m).
    pub fn new(grid: &Grid, cell_m: f64, center: DVec2) -> Self {
        // parry's Array2 is column-major over (row = local z = world x, column = local x = world y):
        // element (ix, iy) at ix + iy·nx, exactly the grid's order.
        let heights = Array2::new(grid.nx, grid.ny, grid.heights_m.clone());
        let extent = DVec2::new((grid.nx - 1) as f64, (grid.ny - 1) as f64) * cell_m;
        let field = HeightField::new(heights, DVec3::new(extent.y, 1.0, extent.x));
        Self {
            field,
            center,
            half_extent: 0.5 * extent,
            cell_m,
            nx: grid.nx,
            ny: grid.ny,
            top_m: grid
                .heights_m
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
            least_normal_z: least_normal_z(grid, cell_m),
        }
    }

    /// Whether a sphere of radius `radius_m` (m) centred at world `p` is clear of the surface
    /// everywhere: above the highest sample by more than `radius_m` over the least normal z, so that
    /// [`HeightMap::surface`]'s depth `radius_m − n_z·(p_z − h)` is negative under it.
    #[inline]
    pub fn clear_above(&self, p: DVec3, radius_m: f64) -> bool {
        p.z - self.top_m > radius_m / self.least_normal_z * (1.0 + 1e-9) + 1e-9
    }

    /// Samples along world x and y.
    pub fn samples(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// World x, y of the grid's south-west corner and north-east corner, m.
    pub fn bounds(&self) -> (DVec2, DVec2) {
        (
            self.center - self.half_extent,
            self.center + self.half_extent,
        )
    }

    /// World position of sample (ix, iy), m.
    pub fn sample(&self, ix: usize, iy: usize) -> DVec3 {
        let (lo, _) = self.bounds();
        DVec3::new(
            lo.x + ix as f64 * self.cell_m,
            lo.y + iy as f64 * self.cell_m,
            self.field.heights()[(ix, iy)],
        )
    }

    /// Whether world `xy` lies at least `margin_m` (m) inside the grid's edge.
    #[inline]
    pub fn contains(&self, xy: DVec2, margin_m: f64) -> bool {
        let d = (xy - self.center).abs();
        d.x <= self.half_extent.x - margin_m && d.y <= self.half_extent.y - margin_m
    }

    /// The surface above or below world `xy`: the height of the triangle there and its normal;
    /// `None` off the grid. Allocates nothing.
    pub fn surface(&self, xy: DVec2) -> Option<SurfacePoint> {
        let local = DVec3::new(xy.y - self.center.y, 0.0, xy.x - self.center.x);
        let (i, j) = self.field.cell_at_point(local)?;
        let (Some(a), Some(b)) = self.field.triangles_at(i, j) else {
            return None;
        };
        // parry splits cell (i, j) along its p10–p01 diagonal: `a` = (p00, p10, p01) covers
        // u + w ≤ 1, `b` = (p10, p11, p01) the rest, with u along local x and w along local z.
        let (u, w) = (
            (local.x - a.a.x) / (a.c.x - a.a.x),
            (local.z - a.a.z) / (a.b.z - a.a.z),
        );
        let tri = if u + w <= 1.0 { a } else { b };
        let n = up_normal(&tri);
        // The triangle's plane n·(p − a) = 0 solved for the height (n.y > 0 for a heightfield).
        let height_m = tri.a.y - (n.x * (local.x - tri.a.x) + n.z * (local.z - tri.a.z)) / n.y;
        Some(SurfacePoint {
            height_m,
            normal: DVec3::new(n.z, n.x, n.y),
        })
    }
}

/// Unit normal of a heightfield triangle, local frame, pointing up (+y).
fn up_normal(t: &Triangle) -> DVec3 {
    let n = t.scaled_normal().normalize();
    if n.y < 0.0 { -n } else { n }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tilted(nx: usize, ny: usize, gx: f64, gy: f64, cell: f64) -> HeightMap {
        let mut heights_m = Vec::new();
        for iy in 0..ny {
            for ix in 0..nx {
                heights_m.push(gx * ix as f64 * cell + gy * iy as f64 * cell);
            }
        }
        HeightMap::new(&Grid { nx, ny, heights_m }, cell, DVec2::new(1.0, -2.0))
    }

    #[test]
    fn a_planar_grid_gives_the_planes_height_and_normal_everywhere() {
        let (gx, gy) = (0.3, -0.1);
        let map = tilted(11, 7, gx, gy, 0.5);
        let (lo, hi) = map.bounds();
        assert_eq!(lo, DVec2::new(1.0 - 2.5, -2.0 - 1.5));
        assert_eq!(hi, DVec2::new(1.0 + 2.5, -2.0 + 1.5));
        let n = DVec3::new(-gx, -gy, 1.0).normalize();
        for (x, y) in [(0.13, -2.71), (3.2, -0.6), (-1.2, -3.3), (1.0, -2.0)] {
            let s = map.surface(DVec2::new(x, y)).expect("on the grid");
            let expected = gx * (x - lo.x) + gy * (y - lo.y);
            assert!(
                (s.height_m - expected).abs() < 1e-12,
                "{x},{y}: {}",
                s.height_m
            );
            assert!((s.normal - n).length() < 1e-12, "{:?}", s.normal);
        }
        assert!(map.surface(DVec2::new(3.6, -2.0)).is_none());
        assert!(map.contains(DVec2::new(3.3, -2.0), 0.1));
        assert!(!map.contains(DVec2::new(3.45, -2.0), 0.1));
    }

    #[test]
    fn a_sphere_called_clear_above_the_ground_has_no_depth_anywhere_under_it() {
        // A steep, bumpy grid: slopes up to ≈ 60° between samples 0.1 m apart.
        let (nx, ny, cell) = (9, 7, 0.1);
        let heights_m = (0..nx * ny)
            .map(|k| 0.17 * ((k * 7919) % 13) as f64 / 13.0)
            .collect();
        let map = HeightMap::new(&Grid { nx, ny, heights_m }, cell, DVec2::ZERO);
        let (lo, hi) = map.bounds();
        let (mut clear, mut touching) = (0, 0);
        for i in 0..=40 {
            for j in 0..=30 {
                let xy = lo + (hi - lo) * DVec2::new(i as f64 / 40.0, j as f64 / 30.0);
                let s = map.surface(xy).expect("on the grid");
                for k in 0..60 {
                    let (p, r) = (xy.extend(0.005 * k as f64), 0.02);
                    let depth = r - s.normal.z * (p.z - s.height_m);
                    if map.clear_above(p, r) {
                        assert!(depth < 0.0, "{p:?}: depth {depth}");
                        clear += 1;
                    } else if depth > 0.0 {
                        touching += 1;
                    }
                }
            }
        }
        assert!(
            clear > 0 && touching > 0,
            "{clear} clear, {touching} touching"
        );
    }

    #[test]
    fn heights_between_samples_follow_the_two_triangles_of_the_cell() {
        // One cell, corners (x, y): (0,0) 0, (1,0) 1, (0,1) 0, (1,1) 0. The diagonal from (1,0) to (0,1)
        // splits it: h = x below it (x + y ≤ 1), h = 1 − y above it.
        let grid = Grid {
            nx: 2,
            ny: 2,
            heights_m: vec![0.0, 1.0, 0.0, 0.0],
        };
        let map = HeightMap::new(&grid, 1.0, DVec2::splat(0.5));
        assert_eq!(map.sample(1, 0), DVec3::new(1.0, 0.0, 1.0));
        let h = |x, y| map.surface(DVec2::new(x, y)).unwrap().height_m;
        assert!((h(0.5, 0.25) - 0.5).abs() < 1e-12, "{}", h(0.5, 0.25));
        assert!((h(0.9, 0.05) - 0.9).abs() < 1e-12, "{}", h(0.9, 0.05));
        assert!((h(0.75, 0.75) - 0.25).abs() < 1e-12, "{}", h(0.75, 0.75));
        assert!((h(0.6, 0.9) - 0.1).abs() < 1e-12, "{}", h(0.6, 0.9));
    }
}
