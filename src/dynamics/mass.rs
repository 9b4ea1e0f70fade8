//! Jacobians, the mass matrix and the bias forces.

use super::kinematics::Kinematics;
use super::linalg::{Mat, Vector};
use super::tree::{MAX_NV, Tree};
use crate::math::DVec3;

/// Linear-velocity Jacobian of a point fixed to a body, by column, with the list of non-zero columns.
#[derive(Clone, Copy, Debug)]
pub struct BodyJacobian {
    /// `∂ẋ/∂v_k` for each generalised velocity component, m/s per unit.
    pub linear: [DVec3; MAX_NV],
    /// `∂ω/∂v_k`, rad/s per unit.
    pub angular: [DVec3; MAX_NV],
    /// Indices of the columns that can be non-zero.
    pub cols: [usize; MAX_NV],
    pub n_cols: usize,
}

impl BodyJacobian {
    /// The Jacobian of world point `x` on `body`.
    pub fn at(tree: &Tree, kin: &Kinematics, body: usize, x: DVec3) -> Self {
        let mut j = BodyJacobian {
            linear: [DVec3::ZERO; MAX_NV],
            angular: [DVec3::ZERO; MAX_NV],
            cols: [0; MAX_NV],
            n_cols: 6,
        };
        let r0 = x - kin.pose[0].position;
        for k in 0..3 {
            let e = DVec3::AXES[k];
            j.cols[k] = k;
            j.cols[3 + k] = 3 + k;
            j.linear[k] = e;
            j.linear[3 + k] = e.cross(r0);
            j.angular[3 + k] = e;
        }
        for &b in &tree.chain[body] {
            if let Some((dof, _)) = tree.bodies[b].dof {
                let c = 6 + dof;
                let s = kin.axis[b];
                // Coupled joints (the differential) add to the same column.
                j.linear[c] += s.cross(x - kin.pose[b].position);
                j.angular[c] += s;
                if !j.cols[..j.n_cols].contains(&c) {
                    j.cols[j.n_cols] = c;
                    j.n_cols += 1;
                }
            }
        }
        j
    }

    /// Generalised force of a world force `f` (N) at the point and a torque `t` (N·m) on the body.
    pub fn add_wrench(&self, f: DVec3, t: DVec3, out: &mut Vector) {
        for &c in &self.cols[..self.n_cols] {
            out[c] += self.linear[c].dot(f) + self.angular[c].dot(t);
        }
    }

    /// Velocity of the point, m/s.
    pub fn velocity(&self, v: &Vector) -> DVec3 {
        let mut out = DVec3::ZERO;
        for &c in &self.cols[..self.n_cols] {
            out += self.linear[c] * v[c];
        }
        out
    }

    /// Angular velocity of the body, rad/s.
    pub fn angular_velocity(&self, v: &Vector) -> DVec3 {
        let mut out = DVec3::ZERO;
        for &c in &self.cols[..self.n_cols] {
            out += self.angular[c] * v[c];
        }
        out
    }

    /// Adds `k·(dᵀJ)ᵀ(dᵀJ)` to `a`: a stiffness or damping `k` acting along world direction `d`.
    pub fn add_directional(&self, d: DVec3, k: f64, a: &mut Mat) {
        let cols = &self.cols[..self.n_cols];
        let mut row = [0.0; MAX_NV];
        for &c in cols {
            row[c] = self.linear[c].dot(d);
        }
        for &r in cols {
            let kr = k * row[r];
            for &c in cols {
                a[r][c] += kr * row[c];
            }
        }
    }
}

/// Assembles the mass matrix `m` and the bias force `bias` (velocity products minus gravity, so that
/// `M·v̇ = Q − bias`), and the generalised gravity force `gravity_force` (N or N·m per coordinate), over
/// the tree's leading `nv` entries (the rest of each array is left as it was: zero).
pub fn assemble(
    tree: &Tree,
    kin: &Kinematics,
    gravity: DVec3,
    m: &mut Mat,
    bias: &mut Vector,
    gravity_force: &mut Vector,
) {
    let nv = tree.nv();
    for row in &mut m[..nv] {
        row[..nv].fill(0.0);
    }
    bias[..nv].fill(0.0);
    gravity_force[..nv].fill(0.0);
    for i in 0..tree.bodies.len() {
        let b = &tree.bodies[i];
        let c = kin.com[i];
        let j = BodyJacobian::at(tree, kin, i, c);
        let inertia = kin.inertia[i];
        let w = kin.omega[i];
        let r = c - kin.pose[i].position;
        let alpha = kin.alpha_bias[i];
        let a_com = kin.a_origin_bias[i] + alpha.cross(r) + w.cross(w.cross(r));
        let f_bias = a_com * b.mass_kg;
        let t_bias = inertia * alpha + w.cross(inertia * w);
        let f_g = gravity * b.mass_kg;
        let cols = &j.cols[..j.n_cols];
        let mut i_ang = [DVec3::ZERO; MAX_NV];
        for &col in cols {
            i_ang[col] = inertia * j.angular[col];
            bias[col] += j.linear[col].dot(f_bias - f_g) + j.angular[col].dot(t_bias);
            gravity_force[col] += j.linear[col].dot(f_g);
        }
        for &r in cols {
            for &col in cols {
                m[r][col] +=
                    b.mass_kg * j.linear[r].dot(j.linear[col]) + j.angular[r].dot(i_ang[col]);
            }
        }
    }
}
