//! The compliant contact the wheels and the tool–rock contact share: a normal spring–damper (stiffness
//! `k`, damping `c`) and, across the normal, the elasto-plastic Coulomb law
//! (`contact::FrictionState`). The stiff parts go on the left of the solve: `h·(c + h·k)` along the
//! normal, and across it the stick spring's `h·(c_t + h·k_t)` (sliding: the viscous term only).

use crate::contact::{FrictionLimits, FrictionState, TangentialLaw, Touch};
use crate::dynamics::{BodyJacobian, Mat, Vector};
use crate::math::DVec3;

/// A contact's normal law and friction law.
#[derive(Clone, Copy, Debug)]
pub(super) struct Compliant {
    /// Normal stiffness, N/m.
    pub stiffness_n_per_m: f64,
    /// Normal damping, N·s/m.
    pub damping_ns_per_m: f64,
    pub law: TangentialLaw,
}

/// A touching contact as the step works on it, from assembly to its force at `v⁺`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ContactWork {
    pub jac: BodyJacobian,
    pub touch: Touch,
    pub limits: FrictionLimits,
}

/// A contact's force at `v⁺`.
pub(super) struct Resolved {
    /// Force on the body, N, world.
    pub force: DVec3,
    /// Its component along the normal, N (≥ 0).
    pub normal_n: f64,
    /// Velocity of the body's point at the contact, m/s, world.
    pub velocity: DVec3,
    /// Its tangential part, m/s.
    pub slip_velocity: DVec3,
}

impl Compliant {
    /// The normal force at the tick's start velocity `v`, N (≥ 0): what the friction limits scale with.
    #[inline]
    pub fn normal_now(&self, jac: &BodyJacobian, touch: &Touch, v: &Vector) -> f64 {
        let vn = touch.normal.dot(jac.velocity(v));
        (self.stiffness_n_per_m * touch.depth_m - self.damping_ns_per_m * vn).max(0.0)
    }

    /// Adds the contact to the system (tick `h_s`, s). The stick spring lives in the tangent plane:
    /// where the normal turned (a heightfield's next triangle, a rock face), its deflection is carried
    /// into the new plane first.
    pub fn assemble(
        &self,
        work: &ContactWork,
        fr: &mut FrictionState,
        h_s: f64,
        force: &mut Vector,
        system: &mut Mat,
    ) {
        let (k, c, n) = (
            self.stiffness_n_per_m,
            self.damping_ns_per_m,
            work.touch.normal,
        );
        fr.deflection -= n * n.dot(fr.deflection);
        work.jac.add_wrench(
            n * (k * work.touch.depth_m) + fr.explicit_force(&self.law, &work.limits),
            DVec3::ZERO,
            force,
        );
        let (ct, kt) = if fr.sliding {
            (self.law.viscous_ns_per_m, 0.0)
        } else {
            (self.law.grip_damping_ns_per_m, self.law.grip_n_per_m)
        };
        work.jac
            .add_contact(n, h_s * (c + h_s * k), h_s * (ct + h_s * kt), system);
    }

    /// The contact's force at `v_new` (`v⁺`), advancing the friction state over the tick `h_s` (s).
    pub fn resolve(
        &self,
        work: &ContactWork,
        fr: &mut FrictionState,
        v_new: &Vector,
        h_s: f64,
    ) -> Resolved {
        let r = self.resolve_normal(work, v_new, h_s);
        let f_t = fr.advance(&self.law, &work.limits, r.slip_velocity, h_s);
        Resolved {
            force: r.force + f_t,
            ..r
        }
    }

    /// As [`Self::resolve`] for a driven wheel whose rim moves at `rim` (m/s, world) over the tick:
    /// the friction law sees the material point's velocity plus the rim's. `force` is the normal part
    /// only; the caller adds the tangential force it returns.
    pub fn resolve_driven(
        &self,
        work: &ContactWork,
        fr: &mut FrictionState,
        v_new: &Vector,
        h_s: f64,
        rim: DVec3,
    ) -> (Resolved, DVec3) {
        let r = self.resolve_normal(work, v_new, h_s);
        let slip_velocity = r.slip_velocity + rim;
        let f_t = fr.advance(&self.law, &work.limits, slip_velocity, h_s);
        (Resolved { slip_velocity, ..r }, f_t)
    }

    /// The normal force at `v_new` and the point's velocity, tangential force not yet added.
    fn resolve_normal(&self, work: &ContactWork, v_new: &Vector, h_s: f64) -> Resolved {
        let (k, c, n) = (
            self.stiffness_n_per_m,
            self.damping_ns_per_m,
            work.touch.normal,
        );
        let velocity = work.jac.velocity(v_new);
        let normal_n = (k * work.touch.depth_m - (c + h_s * k) * n.dot(velocity)).max(0.0);
        let slip_velocity = velocity - n * n.dot(velocity);
        Resolved {
            force: n * normal_n,
            normal_n,
            velocity,
            slip_velocity,
        }
    }
}
