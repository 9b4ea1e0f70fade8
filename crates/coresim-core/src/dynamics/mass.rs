//! Jacobians, the mass matrix and the bias forces.

use super::kinematics::Kinematics;
use super::linalg::{Mat, Vector};
use super::tree::MAX_BODIES;
use super::tree::{MAX_CHAIN_COLS, Tree};
use crate::math::{DMat3, DVec3};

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
    /// The point from the chassis origin, m, world.
    pub lever: DVec3,
}

impl BodyJacobian {
    /// No columns yet: a slot for [`BodyJacobian::set`] to fill.
    pub const EMPTY: Self = Self {
        linear: [DVec3::ZERO; MAX_CHAIN_COLS],
        angular: [DVec3::ZERO; MAX_CHAIN_COLS],
        cols: [0; MAX_CHAIN_COLS],
        n_cols: 0,
        lever: DVec3::ZERO,
    };

    /// The Jacobian of world point `x` on `body`.
    #[inline]
    pub fn at(tree: &Tree, kin: &Kinematics, body: usize, x: DVec3) -> Self {
        let mut j = Self::EMPTY;
        j.set(tree, kin, body, x);
        j
    }

    /// Makes `self` the Jacobian of world point `x` on `body`, in place (the tick's contacts refill
    /// their slots rather than copy a new one in); the slots past `n_cols` keep what they held.
    pub fn set(&mut self, tree: &Tree, kin: &Kinematics, body: usize, x: DVec3) {
        self.n_cols = 6;
        self.lever = x - kin.pose[0].position;
        let r0 = self.lever;
        for k in 0..3 {
            let e = DVec3::AXES[k];
            self.cols[k] = k;
            self.cols[3 + k] = 3 + k;
            self.linear[k] = e;
            self.angular[k] = DVec3::ZERO;
            self.linear[3 + k] = e.cross(r0);
            self.angular[3 + k] = e;
        }
        for &b in &tree.chain[body] {
            if let Some((dof, _)) = tree.bodies[b].dof {
                let c = 6 + dof;
                let s = kin.axis[b];
                // Coupled joints (the differential) add to the same column.
                let slot = match self.cols[6..self.n_cols].iter().position(|&x| x == c) {
                    Some(k) => 6 + k,
                    None => {
                        let slot = self.n_cols;
                        (self.cols[slot], self.linear[slot], self.angular[slot]) =
                            (c, DVec3::ZERO, DVec3::ZERO);
                        self.n_cols += 1;
                        slot
                    }
                };
                self.linear[slot] += s.cross(x - kin.pose[b].position);
                self.angular[slot] += s;
            }
        }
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

    /// Adds `Jᵀ·K·J` to the lower triangle of `a` (the part the Cholesky reads), `K` a stiffness or
    /// damping `k_normal` along the unit world direction `n` and `k_tangent` in every direction across
    /// it (`K = k_t·1 + (k_n − k_t)·n·nᵀ`): a contact's normal law and its friction in one symmetric
    /// update. The chassis' columns are the unit axes `e_k` and `e_k × r₀` (`r₀` the point from the
    /// chassis origin), so their products with `g = K·l` are `g` itself and `r₀ × g`.
    pub fn add_contact(&self, n: DVec3, k_normal: f64, k_tangent: f64, a: &mut Mat) {
        let extra = k_normal - k_tangent;
        let (lin, cols) = (&self.linear[..self.n_cols], &self.cols[..self.n_cols]);
        for (r, (&cr, &lr)) in cols.iter().zip(lin).enumerate() {
            let g = lr * k_tangent + n * (extra * lr.dot(n));
            let m = self.lever.cross(g);
            let chassis = [g.x, g.y, g.z, m.x, m.y, m.z];
            let row = &mut a[cr];
            for (c, x) in chassis.iter().enumerate().take(r + 1) {
                row[c] += x;
            }
            for (&cc, lc) in cols[..=r].iter().zip(lin).skip(6) {
                let x = lc.dot(g);
                if cc <= cr {
                    a[cr][cc] += x;
                } else {
                    a[cc][cr] += x;
                }
            }
        }
    }
}

/// One body's, or one subtree's, inertia and loads about a common world point (the chassis origin):
/// what the composite-rigid-body pass sums from the leaves to the root.
#[derive(Clone, Copy, Debug, Default)]
struct Composite {
    /// Mass, kg.
    mass_kg: f64,
    /// First moment of mass about the point, kg·m.
    moment_kg_m: DVec3,
    /// Rotational inertia about the point, world axes, kg·m².
    inertia: DMat3,
    /// Bias wrench (velocity-product inertial force minus gravity) and its moment about the point,
    /// N and N·m.
    bias_force: DVec3,
    bias_torque: DVec3,
    /// Gravity and its moment about the point, N and N·m.
    gravity_force: DVec3,
    gravity_torque: DVec3,
}

impl Composite {
    /// Body `i` on its own, about world point `r0`.
    fn body(tree: &Tree, kin: &Kinematics, gravity: DVec3, i: usize, r0: DVec3) -> Self {
        let m = tree.bodies[i].mass_kg;
        let c = kin.com[i];
        let inertia = kin.inertia[i];
        let w = kin.omega[i];
        let r = c - kin.pose[i].position;
        let alpha = kin.alpha_bias[i];
        let a_com = kin.a_origin_bias[i] + alpha.cross(r) + w.cross(w.cross(r));
        let f_bias = a_com * m - gravity * m;
        let t_bias = inertia * alpha + w.cross(inertia * w);
        let f_g = gravity * m;
        let d = c - r0;
        // Parallel axes: I + m·(|d|²·1 − d·dᵀ).
        let dd = d.dot(d);
        let shift = DMat3::from_cols(
            DVec3::new(dd - d.x * d.x, -d.y * d.x, -d.z * d.x),
            DVec3::new(-d.x * d.y, dd - d.y * d.y, -d.z * d.y),
            DVec3::new(-d.x * d.z, -d.y * d.z, dd - d.z * d.z),
        );
        Self {
            mass_kg: m,
            moment_kg_m: d * m,
            inertia: inertia + shift * m,
            bias_force: f_bias,
            bias_torque: t_bias + d.cross(f_bias),
            gravity_force: f_g,
            gravity_torque: d.cross(f_g),
        }
    }

    fn add(&mut self, o: &Self) {
        self.mass_kg += o.mass_kg;
        self.moment_kg_m += o.moment_kg_m;
        self.inertia += o.inertia;
        self.bias_force += o.bias_force;
        self.bias_torque += o.bias_torque;
        self.gravity_force += o.gravity_force;
        self.gravity_torque += o.gravity_torque;
    }

    /// The momentum (torque about the point, force) of the subtree moving with spatial velocity
    /// `(ω, u)`, `u` the velocity of the body point at the reference point: `(I·ω + h × u, m·u + ω × h)`.
    fn momentum(&self, omega: DVec3, u: DVec3) -> (DVec3, DVec3) {
        let h = self.moment_kg_m;
        (
            self.inertia * omega + h.cross(u),
            u * self.mass_kg + omega.cross(h),
        )
    }
}

/// A joint's motion: the world axis (times its coupling sign) and the velocity of the body point at
/// the chassis origin `r0` per unit rate, `s × (r0 − p)`.
fn joint_motion(kin: &Kinematics, b: usize, r0: DVec3) -> (DVec3, DVec3) {
    let s = kin.axis[b];
    (s, s.cross(r0 - kin.pose[b].position))
}

/// Assembles the mass matrix `m` and the bias force `bias` (velocity products minus gravity, so that
/// `M·v̇ = Q − bias`), and the generalised gravity force `gravity_force` (N or N·m per coordinate), over
/// the tree's leading `nv` entries (the rest of each array is left as it was: zero).
///
/// Composite rigid bodies (Featherstone, *Rigid Body Dynamics Algorithms*, §6.2), every quantity in
/// world axes about the chassis origin: one pass from the leaves sums each subtree's inertia and loads,
/// then each joint's column is its subtree's momentum under the joint's motion, projected on the
/// joints above it — O(bodies × depth) rather than the O(bodies × depth²) of summing `Jᵀ·M·J` body by
/// body. A coupled coordinate (the differential) sums the columns of the joints it drives.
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
    let n = tree.bodies.len();
    let r0 = kin.pose[0].position;
    let mut sub = [Composite::default(); MAX_BODIES];
    let mut motion = [(DVec3::ZERO, DVec3::ZERO); MAX_BODIES];
    for i in 0..n {
        sub[i] = Composite::body(tree, kin, gravity, i, r0);
        motion[i] = joint_motion(kin, i, r0);
    }
    for i in (1..n).rev() {
        if let Some(p) = tree.bodies[i].parent {
            let (parents, children) = sub.split_at_mut(i);
            parents[p].add(&children[0]);
        }
    }
    for i in 1..n {
        let Some((dof, _)) = tree.bodies[i].dof else {
            continue;
        };
        let col = 6 + dof;
        let c = &sub[i];
        let (s, u) = motion[i];
        let (torque, force) = c.momentum(s, u);
        bias[col] += s.dot(c.bias_torque) + u.dot(c.bias_force);
        gravity_force[col] += s.dot(c.gravity_torque) + u.dot(c.gravity_force);
        for k in 0..3 {
            m[k][col] += force[k];
            m[col][k] += force[k];
            m[3 + k][col] += torque[k];
            m[col][3 + k] += torque[k];
        }
        for &j in &tree.chain[i] {
            let (sj, uj) = motion[j];
            let cj = 6 + tree.bodies[j].dof.map_or(0, |d| d.0);
            let x = sj.dot(torque) + uj.dot(force);
            m[cj][col] += x;
            if j != i {
                m[col][cj] += x;
            }
        }
    }
    let root = &sub[0];
    for k in 0..3 {
        let e = DVec3::AXES[k];
        m[k][k] = root.mass_kg;
        let (lin_t, _) = root.momentum(DVec3::ZERO, e);
        let (ang_t, ang_f) = root.momentum(e, DVec3::ZERO);
        for r in 0..3 {
            m[3 + r][k] = lin_t[r];
            m[r][3 + k] = ang_f[r];
            m[3 + r][3 + k] = ang_t[r];
        }
        bias[k] = root.bias_force[k];
        bias[3 + k] = root.bias_torque[k];
        gravity_force[k] = root.gravity_force[k];
        gravity_force[3 + k] = root.gravity_torque[k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{DynBody, MAX_NV, forward};
    use crate::math::{DQuat, Pose};

    /// A chassis, two rockers on one coupled coordinate (±1), a bogie on one of them and a two-link
    /// arm: every kind of column the rover has.
    fn tree() -> Tree {
        let body = |parent, origin: [f64; 3], axis: DVec3, dof, mass_kg: f64| DynBody {
            parent,
            origin: DVec3::from_array(origin),
            axis,
            dof,
            mass_kg,
            com: DVec3::new(0.03, -0.02, 0.05),
            inertia: DMat3::from_cols(
                DVec3::new(0.4, 0.01, -0.02),
                DVec3::new(0.01, 0.3, 0.03),
                DVec3::new(-0.02, 0.03, 0.5),
            ) * mass_kg,
        };
        Tree::new(vec![
            body(None, [0.0; 3], DVec3::ZERO, None, 30.0),
            body(Some(0), [0.0, 0.25, -0.07], DVec3::Y, Some((0, 1.0)), 3.0),
            body(Some(0), [0.0, -0.25, -0.07], DVec3::Y, Some((0, -1.0)), 3.0),
            body(Some(1), [-0.19, 0.0, -0.07], DVec3::Y, Some((1, 1.0)), 2.0),
            body(Some(0), [0.3, 0.1, 0.1], DVec3::Z, Some((2, 1.0)), 1.5),
            body(Some(4), [0.1, 0.0, 0.0], DVec3::Y, Some((3, 1.0)), 1.0),
        ])
        .expect("a valid tree")
    }

    #[test]
    fn a_contacts_update_is_jt_k_j_in_the_lower_triangle_and_leaves_the_upper_alone() {
        let tree = tree();
        let base = Pose::new(
            DVec3::new(0.3, -0.2, 0.4),
            DQuat::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7),
        );
        let q = std::array::from_fn(|k| 0.3 - 0.2 * k as f64);
        let mut kin = Kinematics::default();
        forward(&tree, &base, &q, &[0.0; MAX_NV], &mut kin);
        let n = DVec3::new(0.2, -0.1, 1.0).normalize();
        let (k_n, k_t) = (5.0e4, 2.0e5);
        // The bogie (coupled differential and its own joint) and the arm's tip: both kinds of path.
        for body in [3, 5] {
            let x = kin.pose[body].position + DVec3::new(0.05, -0.03, -0.2);
            let j = BodyJacobian::at(&tree, &kin, body, x);
            let mut a = [[0.0; MAX_NV]; MAX_NV];
            j.add_contact(n, k_n, k_t, &mut a);
            let k = |l: DVec3| l * k_t + n * ((k_n - k_t) * l.dot(n));
            for r in 0..tree.nv() {
                for c in 0..tree.nv() {
                    let want = j.linear_col(r).dot(k(j.linear_col(c)));
                    let got = if c <= r { a[r][c] } else { 0.0 };
                    assert!(
                        (got - want).abs() <= 1e-9 * want.abs().max(1.0) || c > r,
                        "body {body}: ({r}, {c}): {got} vs {want}"
                    );
                    if c > r {
                        assert_eq!(a[r][c], 0.0, "body {body}: upper ({r}, {c})");
                    }
                }
            }
        }
    }

    #[test]
    fn the_composite_mass_matrix_and_forces_equal_the_sum_over_bodies_of_their_jacobians() {
        let tree = tree();
        let base = Pose::new(
            DVec3::new(0.3, -0.2, 0.4),
            DQuat::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7),
        );
        let q = std::array::from_fn(|k| 0.3 - 0.2 * k as f64);
        let v: Vector = std::array::from_fn(|c| {
            if c < tree.nv() {
                0.5 - 0.1 * c as f64
            } else {
                0.0
            }
        });
        let mut kin = Kinematics::default();
        forward(&tree, &base, &q, &v, &mut kin);
        let gravity = DVec3::new(0.0, 0.0, -3.693);
        let (mut m, mut bias, mut g) = ([[0.0; MAX_NV]; MAX_NV], [0.0; MAX_NV], [0.0; MAX_NV]);
        assemble(&tree, &kin, gravity, &mut m, &mut bias, &mut g);
        // The definition: Σ m·Jcᵀ·Jc + Jωᵀ·I·Jω, and each body's Newton–Euler bias and weight through Jᵀ.
        let (mut m_ref, mut bias_ref, mut g_ref) =
            ([[0.0; MAX_NV]; MAX_NV], [0.0; MAX_NV], [0.0; MAX_NV]);
        for (i, b) in tree.bodies.iter().enumerate() {
            let j = BodyJacobian::at(&tree, &kin, i, kin.com[i]);
            let (inertia, w, alpha) = (kin.inertia[i], kin.omega[i], kin.alpha_bias[i]);
            let r = kin.com[i] - kin.pose[i].position;
            let a_com = kin.a_origin_bias[i] + alpha.cross(r) + w.cross(w.cross(r));
            let t_bias = inertia * alpha + w.cross(inertia * w);
            j.add_wrench((a_com - gravity) * b.mass_kg, t_bias, &mut bias_ref);
            j.add_wrench(gravity * b.mass_kg, DVec3::ZERO, &mut g_ref);
            for (cr, lr, ar) in j.slots() {
                for (cc, lc, ac) in j.slots() {
                    m_ref[cr][cc] += b.mass_kg * lr.dot(lc) + ar.dot(inertia * ac);
                }
            }
        }
        let nv = tree.nv();
        for r in 0..nv {
            assert!((bias[r] - bias_ref[r]).abs() < 1e-12, "bias[{r}]");
            assert!((g[r] - g_ref[r]).abs() < 1e-12, "gravity[{r}]");
            for c in 0..nv {
                assert!(
                    (m[r][c] - m_ref[r][c]).abs() < 1e-12,
                    "M[{r}][{c}]: {} vs {}",
                    m[r][c],
                    m_ref[r][c]
                );
                // The joints' entries are mirrored bit for bit; the chassis' rotational block is
                // the summed world inertias', symmetric to rounding.
                assert!((m[r][c] - m[c][r]).abs() < 1e-12, "M[{r}][{c}] symmetric");
            }
        }
    }
}
