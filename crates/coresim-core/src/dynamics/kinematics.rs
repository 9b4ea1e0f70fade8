//! Forward kinematics: poses, velocities and velocity-product ("bias") accelerations of every body.

use super::linalg::Vector;
use super::tree::{Coords, MAX_BODIES, MAX_NV, Tree};
use crate::math::{DMat3, DQuat, DVec3, Pose};

/// Per-body kinematic quantities in the world frame, recomputed each tick; the first `Tree::bodies.len()`
/// entries are valid.
#[derive(Clone, Copy, Debug)]
pub struct Kinematics {
    /// Body frame poses (origin on the body's joint axis).
    pub pose: [Pose; MAX_BODIES],
    /// Joint axis, world, multiplied by the coupling sign: the body turns by `axis·q̇` about it.
    pub axis: [DVec3; MAX_BODIES],
    /// Centre of mass, world, m.
    pub com: [DVec3; MAX_BODIES],
    /// Inertia about the centre of mass, world axes, kg·m².
    pub inertia: [DMat3; MAX_BODIES],
    /// Angular velocity, rad/s.
    pub omega: [DVec3; MAX_BODIES],
    /// Velocity of the frame origin, m/s.
    pub v_origin: [DVec3; MAX_BODIES],
    /// Angular acceleration with zero generalised acceleration, rad/s².
    pub alpha_bias: [DVec3; MAX_BODIES],
    /// Acceleration of the frame origin with zero generalised acceleration, m/s².
    pub a_origin_bias: [DVec3; MAX_BODIES],
}

impl Default for Kinematics {
    fn default() -> Self {
        Self {
            pose: [Pose::IDENTITY; MAX_BODIES],
            axis: [DVec3::ZERO; MAX_BODIES],
            com: [DVec3::ZERO; MAX_BODIES],
            inertia: [DMat3::ZERO; MAX_BODIES],
            omega: [DVec3::ZERO; MAX_BODIES],
            v_origin: [DVec3::ZERO; MAX_BODIES],
            alpha_bias: [DVec3::ZERO; MAX_BODIES],
            a_origin_bias: [DVec3::ZERO; MAX_BODIES],
        }
    }
}

/// The centre of mass of the whole tree at the kinematics `kin`, m, world.
pub fn center_of_mass(tree: &Tree, kin: &Kinematics) -> DVec3 {
    tree.bodies
        .iter()
        .zip(&kin.com)
        .map(|(b, c)| *c * b.mass_kg)
        .sum::<DVec3>()
        / tree.mass_kg()
}

impl Kinematics {
    /// The poses (and centres of mass and axes) of `tree` at rest: the chassis at `base`, the joints
    /// at `q` (rad), every velocity zero. What placement, the IK, the arm–ground check and the
    /// operation's schedule ask of a configuration; a tick uses [`forward`] with its velocities.
    pub fn at_rest(tree: &Tree, base: &Pose, q: &Coords) -> Self {
        let mut kin = Kinematics::default();
        forward(tree, base, q, &[0.0; MAX_NV], &mut kin);
        kin
    }
}

/// Computes `out` from the chassis pose, the joint angles `q` (rad) and the generalised velocity `v`.
pub fn forward(tree: &Tree, base: &Pose, q: &Coords, v: &Vector, out: &mut Kinematics) {
    let v_lin = DVec3::new(v[0], v[1], v[2]);
    let w = DVec3::new(v[3], v[4], v[5]);
    for (i, b) in tree.bodies.iter().enumerate() {
        let (pose, axis, omega, v_o, alpha, a_o) = match (b.parent, b.dof) {
            (Some(p), Some((k, sign))) => {
                let pp = out.pose[p];
                let position = pp.transform_point(b.origin);
                let axis = pp.rotation * b.axis * sign;
                let rotation = pp.rotation * DQuat::from_axis_angle(b.axis, sign * q[k]);
                let rel = axis * v[6 + k];
                let r = position - pp.position;
                let (wp, ap) = (out.omega[p], out.alpha_bias[p]);
                (
                    Pose::new(position, rotation),
                    axis,
                    wp + rel,
                    out.v_origin[p] + wp.cross(r),
                    ap + wp.cross(rel),
                    out.a_origin_bias[p] + ap.cross(r) + wp.cross(wp.cross(r)),
                )
            }
            _ => (*base, DVec3::ZERO, w, v_lin, DVec3::ZERO, DVec3::ZERO),
        };
        let rot = DMat3::from_quat(pose.rotation);
        out.pose[i] = pose;
        out.axis[i] = axis;
        out.com[i] = pose.transform_point(b.com);
        out.inertia[i] = rot * b.inertia * rot.transpose();
        out.omega[i] = omega;
        out.v_origin[i] = v_o;
        out.alpha_bias[i] = alpha;
        out.a_origin_bias[i] = a_o;
    }
}
