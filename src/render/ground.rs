//! The ground as a mesh: a heightfield's triangles (smooth normals from the grid) and the rocks' hulls
//! (flat faces), built once per model and uploaded once. The plane is drawn by its own pipeline.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};

use crate::math::DVec3;
use crate::model::{Surface, Terrain};

/// Most vertices drawn along a heightfield's side: a finer grid is drawn at every k-th sample.
const MAX_DRAWN_SAMPLES: usize = 64;

/// What a ground vertex is made of; selects its shading.
pub const REGOLITH: f32 = 0.0;
/// A rock's surface.
pub const ROCK: f32 = 1.0;

/// One vertex of the ground mesh, matching `GroundIn` in `shaders/ground.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct GroundVertex {
    /// m, world.
    pub position: [f32; 3],
    /// Unit, world, out of the ground.
    pub normal: [f32; 3],
    /// [`REGOLITH`] or [`ROCK`].
    pub material: f32,
}

/// Triangles of the ground, counter-clockwise seen from outside.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GroundMesh {
    pub vertices: Vec<GroundVertex>,
    pub indices: Vec<u32>,
    /// The mesh includes a heightfield, which replaces the drawn plane.
    pub replaces_plane: bool,
}

fn f3(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

impl GroundMesh {
    /// The mesh of `terrain`'s heightfield (if any) and rocks; `None` for a bare plane.
    pub fn of(terrain: &Terrain) -> Option<Arc<Self>> {
        let mut mesh = Self::default();
        if let Surface::Height(map) = &terrain.surface {
            mesh.replaces_plane = true;
            let (nx, ny) = map.samples();
            let stride = nx.max(ny).div_ceil(MAX_DRAWN_SAMPLES).max(1);
            let xs: Vec<usize> = (0..nx).step_by(stride).collect();
            let ys: Vec<usize> = (0..ny).step_by(stride).collect();
            for &iy in &ys {
                for &ix in &xs {
                    // Normal from central differences of the samples (one-sided at the edges).
                    let dx =
                        map.sample((ix + 1).min(nx - 1), iy) - map.sample(ix.saturating_sub(1), iy);
                    let dy =
                        map.sample(ix, (iy + 1).min(ny - 1)) - map.sample(ix, iy.saturating_sub(1));
                    mesh.vertices.push(GroundVertex {
                        position: f3(map.sample(ix, iy)),
                        normal: f3(dx.cross(dy).normalize()),
                        material: REGOLITH,
                    });
                }
            }
            let w = xs.len() as u32;
            for j in 0..ys.len() as u32 - 1 {
                for i in 0..w - 1 {
                    let (a, b, c, d) = (
                        j * w + i,
                        j * w + i + 1,
                        (j + 1) * w + i,
                        (j + 1) * w + i + 1,
                    );
                    mesh.indices.extend_from_slice(&[a, b, d, a, d, c]);
                }
            }
        }
        for rock in &terrain.rocks {
            let (points, triangles) = rock.triangles();
            for t in triangles {
                let [a, b, c] = t.map(|k| points[k as usize]);
                let mut n = (b - a).cross(c - a).normalize();
                let outward = (a + b + c) / 3.0 - rock.center;
                let order = if n.dot(outward) < 0.0 {
                    n = -n;
                    [a, c, b]
                } else {
                    [a, b, c]
                };
                for p in order {
                    mesh.indices.push(mesh.vertices.len() as u32);
                    mesh.vertices.push(GroundVertex {
                        position: f3(p),
                        normal: f3(n),
                        material: ROCK,
                    });
                }
            }
        }
        (!mesh.indices.is_empty()).then(|| Arc::new(mesh))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::prepare;
    use crate::scenario::{Scenario, TerrainRockShape, TerrainRockSpec};

    #[test]
    fn a_bare_plane_has_no_mesh_and_a_rock_on_it_is_a_closed_outward_hull() {
        let mut s = Scenario::default();
        assert!(GroundMesh::of(&prepare(&s, "plane").unwrap().model.terrain).is_none());
        s.terrain.rocks.push(TerrainRockSpec {
            at_m: [2.0, 0.0],
            yaw_deg: 0.0,
            shape: TerrainRockShape::Block {
                size_m: [0.2, 0.2, 0.1],
                sink_m: 0.0,
            },
        });
        let model = prepare(&s, "rock").unwrap().model;
        let mesh = GroundMesh::of(&model.terrain).expect("a rock mesh");
        assert!(!mesh.replaces_plane);
        assert_eq!(mesh.indices.len(), 12 * 3, "a block is 12 triangles");
        let center = model.terrain.rocks[0].center.as_vec3();
        for t in mesh.indices.chunks(3) {
            let [a, b, c] =
                [0, 1, 2].map(|k| glam::Vec3::from(mesh.vertices[t[k] as usize].position));
            let n = (b - a).cross(c - a);
            assert!(
                n.dot((a + b + c) / 3.0 - center) > 0.0,
                "an inward triangle"
            );
        }
    }
}
