//! The operational-space inertia of a point: the mass a force there "feels", `Λ = (J·A⁻¹·Jᵀ)⁻¹`
//! (Khatib 1987, eq. 12), with `J` the point's linear-velocity Jacobian and `A` the inertia the force
//! acts against — the mass matrix `M` with every joint free, or the tick's system matrix
//! `M + h·D + h²·K` with the servos and contacts holding (what one tick of the step responds with).

use super::linalg::{Mat, cholesky_factor, cholesky_substitute};
use super::mass::BodyJacobian;
use super::tree::MAX_NV;
use crate::math::{DMat3, DVec3};

/// `Λ` (kg, world axes) of the point of `jac` against the leading `nv × nv` block of `a`; `None` if `a` is not positive definite or
/// the point cannot move (a singular `J·A⁻¹·Jᵀ`).
pub fn effective_mass(a: &Mat, nv: usize, jac: &BodyJacobian) -> Option<DMat3> {
    // Rows of J (one per world axis) and A⁻¹·Jᵀ column by column.
    let rows: [[f64; MAX_NV]; 3] = std::array::from_fn(|k| {
        let axis = DVec3::AXES[k];
        std::array::from_fn(|c| jac.linear_col(c).dot(axis))
    });
    let mut factor = *a;
    if !cholesky_factor(&mut factor, nv) {
        return None;
    }
    let mut inv_a_jt = rows;
    for col in &mut inv_a_jt {
        cholesky_substitute(&factor, col, nv);
    }
    let entry = |r: usize, c: usize| (0..nv).map(|i| rows[r][i] * inv_a_jt[c][i]).sum::<f64>();
    let mobility = DMat3::from_cols_array_2d(&std::array::from_fn(|c| {
        std::array::from_fn(|r| entry(r, c))
    }));
    let det = mobility.determinant();
    (det.is_finite()
        && det.abs()
            > f64::EPSILON
                * mobility
                    .to_cols_array()
                    .iter()
                    .map(|x| x * x)
                    .sum::<f64>()
                    .powf(1.5))
    .then(|| mobility.inverse())
}
