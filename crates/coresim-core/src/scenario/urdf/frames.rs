//! URDF poses baked into coresim's frames. A URDF link frame may be turned against its parent's (a
//! joint origin's `rpy`), and inertials and shapes may be turned within their link; a description's
//! frames are all parallel to the rover frame at zero joint angles. So each link gets its rotation `R`
//! from its URDF frame to the rover axes (the product of the joint rotations from the root), and every
//! vector of the link is turned by it: points and axes `R·v`, inertias `R·I·Rᵀ`.

use glam::EulerRot;
use urdf_rs::{Geometry, Link};

use crate::math::{DMat3, DQuat, DVec3};
use crate::scenario::VisualDescription;

/// The rotation a URDF `rpy` = (roll, pitch, yaw) stands for, rad: fixed-axis roll about x, then
/// pitch about y, then yaw about z, R = Rz(yaw)·Ry(pitch)·Rx(roll).
pub fn rotation(rpy: [f64; 3]) -> DMat3 {
    let [roll, pitch, yaw] = rpy;
    DMat3::from_quat(DQuat::from_euler(EulerRot::ZYX, yaw, pitch, roll))
}

/// A URDF inertia (kg·m², about the centre of mass, in a frame turned by `r` from the rover axes) in
/// the rover axes: `r·I·rᵀ`, symmetrised against rounding.
pub fn inertia(i: &urdf_rs::Inertia, r: DMat3) -> [[f64; 3]; 3] {
    let m = DMat3::from_cols_array_2d(&[
        [i.ixx, i.ixy, i.ixz],
        [i.ixy, i.iyy, i.iyz],
        [i.ixz, i.iyz, i.izz],
    ]);
    let turned = r * m * r.transpose();
    ((turned + turned.transpose()) * 0.5).to_cols_array_2d()
}

/// A cylinder of a link, in the link's frame with rover axes.
#[derive(Clone, Copy, Debug)]
pub struct Cylinder {
    /// Centre, m.
    pub center: DVec3,
    /// Unit axis.
    pub axis: DVec3,
    /// m.
    pub radius_m: f64,
    /// Length along the axis, m.
    pub length_m: f64,
}

impl Cylinder {
    /// The ends, m: the one nearer the link frame's origin first.
    pub fn ends(&self) -> (DVec3, DVec3) {
        let half = self.axis * (0.5 * self.length_m);
        let (a, b) = (self.center - half, self.center + half);
        if b.length() < a.length() {
            (b, a)
        } else {
            (a, b)
        }
    }
}

/// The first `<collision>` cylinder of `link`, whose rotation to the rover axes is `r`.
pub fn collision_cylinder(link: &Link, r: DMat3) -> Option<Cylinder> {
    link.collision.iter().find_map(|c| match c.geometry {
        Geometry::Cylinder { radius, length } => Some(Cylinder {
            center: r * DVec3::from_array(c.origin.xyz.0),
            axis: (r * rotation(c.origin.rpy.0) * DVec3::Z).normalize(),
            radius_m: radius,
            length_m: length,
        }),
        _ => None,
    })
}

/// The largest radius of `link`'s round shapes (collision and visual cylinders, capsules and spheres),
/// m; 0 without any.
pub fn link_radius_m(link: &Link) -> f64 {
    let collisions = link.collision.iter().map(|c| &c.geometry);
    let visuals = link.visual.iter().map(|v| &v.geometry);
    collisions
        .chain(visuals)
        .filter_map(|g| match *g {
            Geometry::Cylinder { radius, .. }
            | Geometry::Capsule { radius, .. }
            | Geometry::Sphere { radius } => Some(radius),
            Geometry::Box { .. } | Geometry::Mesh { .. } => None,
        })
        .fold(0.0, f64::max)
}

/// How a URDF `<visual>` is drawn: `center` (m) and `r` (its rotation to the rover axes) already
/// baked. A cylinder runs along its local z; a capsule is drawn as the cylinder around it; a sphere as
/// a cylinder as long as it is wide; a box by its extent along the rover axes (exact for boxes turned
/// by quarter turns, the bounding box otherwise); meshes are not drawn.
pub fn visual(geometry: &Geometry, center: DVec3, r: DMat3) -> Option<VisualDescription> {
    let cylinder = |radius_m: f64, half_length_m: f64| VisualDescription::Cylinder {
        center_m: center.to_array(),
        axis: (r * DVec3::Z).normalize().to_array(),
        radius_m,
        half_length_m,
    };
    match *geometry {
        Geometry::Box { size } => {
            let half = DVec3::from_array(size.0) * 0.5;
            let abs = DMat3::from_cols(r.x_axis.abs(), r.y_axis.abs(), r.z_axis.abs());
            Some(VisualDescription::Box {
                center_m: center.to_array(),
                half_extents_m: (abs * half).to_array(),
            })
        }
        Geometry::Cylinder { radius, length } => Some(cylinder(radius, 0.5 * length)),
        Geometry::Capsule { radius, length } => Some(cylinder(radius, 0.5 * length + radius)),
        Geometry::Sphere { radius } => Some(cylinder(radius, radius)),
        Geometry::Mesh { .. } => None,
    }
}
