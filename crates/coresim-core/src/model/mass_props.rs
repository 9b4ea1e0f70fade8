//! Mass properties of rigid parts — boxes, cylinders, point masses — and their parallel-axis sum: what
//! the family and the tree descriptions build bodies from.

use crate::math::{DMat3, DVec3};

/// Mass, centre of mass and inertia about that centre.
#[derive(Clone, Copy)]
pub struct MassProps {
    /// kg.
    pub mass: f64,
    /// Centre of mass, m, in the frame the part is given in.
    pub com: DVec3,
    /// Inertia about the centre of mass, kg·m², same axes.
    pub inertia: DMat3,
}

impl MassProps {
    /// `mass` (kg) shared equally by `points` (m).
    pub fn point_masses(mass: f64, points: &[DVec3]) -> Self {
        let each = mass / points.len() as f64;
        let parts: Vec<MassProps> = points
            .iter()
            .map(|&p| MassProps {
                mass: each,
                com: p,
                inertia: DMat3::ZERO,
            })
            .collect();
        Self::combine(&parts)
    }

    /// A solid cylinder of `mass` (kg) centred at `com` (m) along `axis`, `radius` and `length` m.
    pub fn cylinder(mass: f64, com: DVec3, axis: DVec3, radius: f64, length: f64) -> Self {
        let axial = 0.5 * mass * radius * radius;
        let perp = mass * (3.0 * radius * radius + length * length) / 12.0;
        let a = axis.normalize();
        let outer = DMat3::from_cols(a * a.x, a * a.y, a * a.z);
        let inertia = DMat3::IDENTITY * perp + outer * (axial - perp);
        Self { mass, com, inertia }
    }

    /// A solid box of `mass` (kg) centred at `com` (m), edges `size` (m) along the axes.
    pub fn boxed(mass: f64, com: DVec3, size: [f64; 3]) -> Self {
        let [x, y, z] = size.map(|s| s * s);
        let d = DVec3::new(y + z, x + z, x + y) * (mass / 12.0);
        Self {
            mass,
            com,
            inertia: DMat3::from_diagonal(d),
        }
    }

    /// Parallel-axis sum.
    pub fn combine(parts: &[MassProps]) -> Self {
        let mass: f64 = parts.iter().map(|p| p.mass).sum();
        let com = parts.iter().map(|p| p.com * p.mass).sum::<DVec3>() / mass;
        let mut inertia = DMat3::ZERO;
        for p in parts {
            let d = p.com - com;
            let outer = DMat3::from_cols(d * d.x, d * d.y, d * d.z);
            inertia += p.inertia + (DMat3::IDENTITY * d.length_squared() - outer) * p.mass;
        }
        Self { mass, com, inertia }
    }
}
