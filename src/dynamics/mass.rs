//! Jacobians, the mass matrix and the bias forces.

use super::kinematics::Kinematics;
use super::linalg::{Mat, Vector};
use super::tree::{MAX_CHAIN_COLS, Tree};
use crate::math::DVec3;

/// Linear- and angular-velocity Jacobian of a point fixed to a body, stored sparsely: only the
/// columns that can be non-zero (the chassis' six and the joints on the body's path from the root), in
/// slots, `cols[k]` being the generalised-velocity index of slot `k`.
#[derive(Clone, Copy, Debug)]
pub struct BodyJacobian {
    /// `∂ẋ/∂v_c` of each slot's column, m/s per unit.
    pub linear: [DVec3; MAX_CHAIN_COLS],
    /// `∂ω/∂v_c`, rad/s per unit.
    pub angular: [DVec3; MAX_CHAIN_COLS],
    /// Each slot's column; the chassis' six come first, as slots 0..6.
    pub cols: [usize; MAX_CHAIN_COLS],
    pub n_cols: usize,
}

impl BodyJacobian {
    /// The Jacobian of world point `x` on `body`.
    pub fn at(tree: &Tree, kin: &Kinematics, body: usize, x: DVec3) -> Self {
        let mut j = BodyJacobian {
            linear: [DVec3::ZERO; MAX_CHAIN_COLS],
            angular: [DVec3::ZERO; MAX_CHAIN_COLS],
            cols: [0; MAX_CHAIN_COLS],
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
                let slot = match j.cols[6..j.n_cols].iter().position(|&x| x == c) {
                    Some(k) => 6 + k,
                    None => {
                        j.cols[j.n_cols] = c;
                        j.n_cols += 1;
                        j.n_cols - 1
                    }
                };
                j.linear[slot] += s.cross(x - kin.pose[b].position);
                j.angular[slot] += s;
            }
        }
        j
    }

    /// The columns and their linear and angular parts, slot by slot.
    #[inline]
    fn slots(&self) -> impl Iterator<Item = (usize, DVec3, DVec3)> + '_ {
        (0..self.n_cols).map(|k| (self.cols[k], self.linear[k], self.angular[k]))
    }

    /// `∂ẋ/∂v_c` of column `c` (zero for a column the point does not depend on), m/s per unit.
    pub fn linear_col(&self, c: usize) -> DVec3 {
        self.slots().find(|s| s.0 == c).map_or(DVec3::ZERO, |s| s.1)
    }

    /// `∂ω/∂v_c` of column `c`, rad/s per unit.
    pub fn angular_col(&self, c: usize) -> DVec3 {
        self.slots().find(|s| s.0 == c).map_or(DVec3::ZERO, |s| s.2)
    }

    /// Generalised force of a world force `f` (N) at the point and a torque `t` (N·m) on the body.
    pub fn add_wrench(&self, f: DVec3, t: DVec3, out: &mut Vector) {
        for (c, lin, ang) in self.slots() {
            out[c] += lin.dot(f) + ang.dot(t);
        }
    }

    /// Velocity of the point, m/s.
    pub fn velocity(&self, v: &Vector) -> DVec3 {
        let mut out = DVec3::ZERO;
        for (c, lin, _) in self.slots() {
            out += lin * v[c];
        }
        out
    }

    /// Angular velocity of the body, rad/s.
    pub fn angular_velocity(&self, v: &Vector) -> DVec3 {
        let mut out = DVec3::ZERO;
        for (c, _, ang) in self.slots() {
            out += ang * v[c];
        }
        out
    }

    /// Adds `k·(dᵀJ)ᵀ(dᵀJ)` to `a`: a stiffness or damping `k` acting along world direction `d`.
    pub fn add_directional(&self, d: DVec3, k: f64, a: &mut Mat) {
        let n = self.n_cols;
        let mut row = [0.0; MAX_CHAIN_COLS];
        for s in 0..n {
            row[s] = self.linear[s].dot(d);
        }
        for r in 0..n {
            let kr = k * row[r];
            let out = &mut a[self.cols[r]];
            for c in 0..n {
                out[self.cols[c]] += kr * row[c];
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
        let n = j.n_cols;
        let mut i_ang = [DVec3::ZERO; MAX_CHAIN_COLS];
        for s in 0..n {
            let col = j.cols[s];
            i_ang[s] = inertia * j.angular[s];
            bias[col] += j.linear[s].dot(f_bias - f_g) + j.angular[s].dot(t_bias);
            gravity_force[col] += j.linear[s].dot(f_g);
        }
        for r in 0..n {
            let row = &mut m[j.cols[r]];
            for c in 0..n {
                row[j.cols[c]] +=
                    b.mass_kg * j.linear[r].dot(j.linear[c]) + j.angular[r].dot(i_ang[c]);
            }
        }
    }
}
