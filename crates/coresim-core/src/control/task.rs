//! Task-space quantities of the tool tip over the arm's joints: the point Jacobian, the arm's mass
//! sub-block and its inverse, and the operational-space inertia Λ = (J·M⁻¹·Jᵀ)⁻¹ (Khatib 1987, eq. 8).
//!
//! Choice (stated once): Λ is formed over the arm's sub-block of the mass matrix, the chassis treated
//! as a fixed base as the paper's rover is for its arm — the braked rover on its ground springs is far
//! stiffer than the arm's task bandwidth. Joints outside the task (frozen, or the roll about the tool
//! axis, which moves neither the tip nor the axis) are held by their own servos and count as part of
//! that base.

use crate::dynamics::{BodyJacobian, Kinematics, Mat, Tree, cholesky_factor, cholesky_substitute};
use crate::math::{DMat3, DVec3};

/// Most joints an arm chain may have.
pub const MAX_ARM_JOINTS: usize = 7;

/// A square matrix over the arm joints (the leading `count × count` block valid).
pub type ArmMat = [[f64; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
/// A value per arm joint (the first `count` valid).
pub type ArmArray<T> = [T; MAX_ARM_JOINTS];

/// The arm's joints among the tree's coordinates: `count` consecutive coordinates from `first_dof`, in
/// chain order from the arm's base to the tool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArmJoints {
    /// Coordinate index (into `State::q`) of the first arm joint.
    pub first_dof: usize,
    /// Number of arm joints.
    pub count: usize,
}

impl ArmJoints {
    /// Coordinate index of arm joint `j`.
    #[inline]
    pub const fn dof(&self, j: usize) -> usize {
        self.first_dof + j
    }

    /// Index of arm joint `j` in the generalised velocity.
    #[inline]
    pub const fn col(&self, j: usize) -> usize {
        6 + self.first_dof + j
    }

    /// The arm joints' indices, `0..count`.
    #[inline]
    pub fn joints(&self) -> std::ops::Range<usize> {
        0..self.count
    }
}

/// The tool tip's task-space description at one configuration.
#[derive(Clone, Copy, Debug)]
pub struct TaskSpace {
    /// The point Jacobian of the whole tree at the tip (chassis columns included).
    pub jac: BodyJacobian,
    /// The arm's joints.
    pub arm: ArmJoints,
    /// Tip velocity per arm joint rate, m/s per rad/s (zero for joints outside the task).
    pub jp: ArmArray<DVec3>,
    /// Tool angular velocity per arm joint rate, rad/s per rad/s (zero outside the task).
    pub jw: ArmArray<DVec3>,
    /// Inverse of the arm's mass sub-block over the task joints (identity elsewhere), 1/(kg·m²).
    pub minv: ArmMat,
    /// Λ, kg: the inertia the tip presents to a force, task directions the joints cannot move dropped.
    pub lambda: DMat3,
    /// Λ⁻¹ = J·M⁻¹·Jᵀ, 1/kg.
    pub lambda_inv: DMat3,
}

impl TaskSpace {
    /// At the kinematics `kin` and mass matrix `mass`, for the tip at world point `tip` on `body`,
    /// over the arm joints marked in `active`.
    pub fn at(
        tree: &Tree,
        kin: &Kinematics,
        mass: &Mat,
        body: usize,
        tip: DVec3,
        arm: ArmJoints,
        active: &ArmArray<bool>,
    ) -> Self {
        let n = arm.count;
        let jac = BodyJacobian::at(tree, kin, body, tip);
        let mut jp = [DVec3::ZERO; MAX_ARM_JOINTS];
        let mut jw = [DVec3::ZERO; MAX_ARM_JOINTS];
        let mut sub = [[0.0; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
        for j in 0..n {
            if active[j] {
                jp[j] = jac.linear_col(arm.col(j));
                jw[j] = jac.angular_col(arm.col(j));
            }
            for k in 0..n {
                sub[j][k] = if active[j] && active[k] {
                    mass[arm.col(j)][arm.col(k)]
                } else if j == k {
                    1.0
                } else {
                    0.0
                };
            }
        }
        let minv = inverse_spd(&sub, n);
        let mut lambda_inv = DMat3::ZERO;
        for j in 0..n {
            for k in 0..n {
                lambda_inv += outer(jp[j], jp[k]) * minv[j][k];
            }
        }
        Self {
            jac,
            arm,
            jp,
            jw,
            minv,
            lambda: pseudo_inverse_sym(lambda_inv),
            lambda_inv,
        }
    }

    /// The effective mass the tip presents along unit direction `d`, kg: `1 / (dᵀ·Λ⁻¹·d)`.
    pub fn mass_along(&self, d: DVec3) -> f64 {
        1.0 / d.dot(self.lambda_inv * d)
    }

    /// The dynamically consistent null-space projector of the tip task, `N = I − J̄·J` with
    /// `J̄ = M⁻¹·Jᵀ·Λ` (Khatib 1987, eq. 19): `Nᵀ·τ` accelerates no tip motion.
    pub fn null_space(&self) -> ArmMat {
        let count = self.arm.count;
        let mut n = [[0.0; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
        for i in 0..count {
            // Row i of J̄ = (M⁻¹·Jᵀ)_i · Λ.
            let mj: DVec3 = (0..count).map(|k| self.jp[k] * self.minv[i][k]).sum();
            let jbar = self.lambda * mj;
            for j in 0..count {
                n[i][j] = if i == j { 1.0 } else { 0.0 } - jbar.dot(self.jp[j]);
            }
        }
        n
    }

    /// The inertia a secondary task with joint rows `rows` (its Jacobian's columns per joint) presents
    /// in the null space of the tip task: `Λ₂ = (J₂·N·M⁻¹·J₂ᵀ)⁺` (Khatib 1987, §6; `N·M⁻¹` is
    /// symmetric), directions it cannot move dropped — measured against the task's mobility without
    /// the projection, so an arm with no joints left over for it (three task joints, all the tip's)
    /// gets no secondary task rather than the inverse of rounding noise.
    pub fn secondary_lambda(&self, rows: &ArmArray<DVec3>, n: &ArmMat) -> DMat3 {
        let count = self.arm.count;
        let mut inv = DMat3::ZERO;
        let mut free_trace = 0.0;
        for j in 0..count {
            for k in 0..count {
                let nm: f64 = (0..count).map(|i| n[j][i] * self.minv[i][k]).sum();
                inv += outer(rows[j], rows[k]) * nm;
                free_trace += rows[j].dot(rows[k]) * self.minv[j][k];
            }
        }
        pseudo_inverse_sym_above(inv, 1e-9 * free_trace)
    }
}

/// `a·bᵀ`.
pub fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// Inverse of the leading `n × n` block of a symmetric positive-definite arm matrix by Cholesky (the
/// arm's mass sub-block always is one; were it not, which compilation rules out, the inverse is zero:
/// no task inertia to act through).
fn inverse_spd(a: &ArmMat, n: usize) -> ArmMat {
    let mut l = *a;
    let mut inv = [[0.0; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
    if !cholesky_factor(&mut l, n) {
        return inv;
    }
    for (c, col) in inv.iter_mut().enumerate().take(n) {
        col[c] = 1.0;
        cholesky_substitute(&l, col, n);
    }
    // Symmetric: the columns are the rows.
    inv
}

/// Pseudo-inverse of a symmetric positive semi-definite 3×3 matrix: eigenvalues below 1e-9 of the
/// largest (directions the joints cannot move the tip in) are dropped. Cyclic Jacobi rotations.
pub fn pseudo_inverse_sym(a: DMat3) -> DMat3 {
    pseudo_inverse_sym_above(a, 0.0)
}

/// [`pseudo_inverse_sym`], also dropping eigenvalues at or below `floor`.
fn pseudo_inverse_sym_above(a: DMat3, floor: f64) -> DMat3 {
    let mut m = a.to_cols_array_2d();
    let mut v = DMat3::IDENTITY.to_cols_array_2d();
    for _ in 0..12 {
        let off = m[0][1].powi(2) + m[0][2].powi(2) + m[1][2].powi(2);
        if off < 1e-30 * (m[0][0].powi(2) + m[1][1].powi(2) + m[2][2].powi(2)) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if m[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for k in 0..3 {
                let (mkp, mkq) = (m[k][p], m[k][q]);
                m[k][p] = c * mkp - s * mkq;
                m[k][q] = s * mkp + c * mkq;
            }
            for k in 0..3 {
                let (mpk, mqk) = (m[p][k], m[q][k]);
                m[p][k] = c * mpk - s * mqk;
                m[q][k] = s * mpk + c * mqk;
            }
            for row in v.iter_mut() {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let largest = m[0][0].max(m[1][1]).max(m[2][2]);
    let mut out = DMat3::ZERO;
    for i in 0..3 {
        if m[i][i] > 1e-9 * largest && m[i][i] > 0.0 && m[i][i] > floor {
            // Columns of glam's column-major array are the eigenvectors' components by row index.
            let e = DVec3::new(v[0][i], v[1][i], v[2][i]);
            out += outer(e, e) / m[i][i];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pseudo_inverse_inverts_a_full_rank_matrix_and_drops_a_null_direction() {
        let a = DMat3::from_cols(
            DVec3::new(4.0, 1.0, 0.5),
            DVec3::new(1.0, 3.0, 0.2),
            DVec3::new(0.5, 0.2, 2.0),
        );
        let p = pseudo_inverse_sym(a);
        assert!(
            (p * a - DMat3::IDENTITY)
                .abs()
                .to_cols_array()
                .iter()
                .all(|x| *x < 1e-12)
        );
        let d = DVec3::new(1.0, 2.0, -1.0).normalize();
        let rank2 = outer(DVec3::X, DVec3::X) * 2.0
            + outer(d.cross(DVec3::X).normalize(), d.cross(DVec3::X).normalize());
        let p = pseudo_inverse_sym(rank2);
        let null = DVec3::X.cross(d.cross(DVec3::X)).normalize();
        assert!((p * null).length() < 1e-9, "null direction carries nothing");
        assert!(((p * DVec3::X).x - 0.5).abs() < 1e-12);
    }

    #[test]
    fn the_cholesky_inverse_inverts() {
        for n in [3, 5, MAX_ARM_JOINTS] {
            let mut a = [[0.0; MAX_ARM_JOINTS]; MAX_ARM_JOINTS];
            for i in 0..n {
                for j in 0..n {
                    a[i][j] =
                        1.0 / (1.0 + (i as f64 - j as f64).abs()) + if i == j { 2.0 } else { 0.0 };
                }
            }
            let inv = inverse_spd(&a, n);
            for i in 0..n {
                for j in 0..n {
                    let p: f64 = (0..n).map(|k| a[i][k] * inv[k][j]).sum();
                    assert!(
                        (p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12,
                        "n = {n}"
                    );
                }
            }
        }
    }
}
