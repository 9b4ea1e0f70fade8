//! Stick/slip friction of one contact: an elasto-plastic ("bristle") law with a crisp stick state.
//!
//! While sticking, the contact is a stiff tangential spring (the *grip*, N/m) with damping from an
//! anchor: a load below the static limit gives a fixed elastic deflection, never a drift, which is what
//! keeps a braked rover from creeping (velocity-level solvers creep; MuJoCo issue #3328). When the spring
//! force exceeds the static limit the contact slides and carries the sliding force plus a viscous term;
//! the anchor is dragged along (return mapping), and the distance it is dragged is the contact's
//! accumulated slip. It sticks again once the spring unloads below the sliding force.

use crate::math::DVec3;

/// Tangential law parameters.
#[derive(Clone, Copy, Debug)]
pub struct TangentialLaw {
    /// Stick stiffness, N/m.
    pub grip_n_per_m: f64,
    /// Stick damping, N·s/m.
    pub grip_damping_ns_per_m: f64,
    /// Viscous friction while sliding, N·s/m.
    pub viscous_ns_per_m: f64,
}

/// Traction limits at the current normal load.
#[derive(Clone, Copy, Debug)]
pub struct FrictionLimits {
    /// Break-away force, N.
    pub static_n: f64,
    /// Sliding force, N.
    pub sliding_n: f64,
}

/// State of one contact.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrictionState {
    /// Elastic deflection of the contact from its anchor, tangential, m, world.
    pub deflection: DVec3,
    /// Sliding (true) or sticking.
    pub sliding: bool,
    /// Total distance slid, m.
    pub slid_m: f64,
}

impl FrictionState {
    /// The part of the tangential force that does not depend on the next velocity (the spring at the
    /// current deflection while sticking, the sliding force while sliding), N.
    pub fn explicit_force(&self, law: &TangentialLaw, limits: &FrictionLimits) -> DVec3 {
        if self.sliding {
            -self.deflection.normalize_or_zero() * limits.sliding_n
        } else {
            -self.deflection * law.grip_n_per_m
        }
    }

    /// Advances one step given the tangential velocity `v_t` (m/s) that the dynamics produced over `dt_s`
    /// (s), and returns the tangential force the contact carried, N.
    pub fn advance(
        &mut self,
        law: &TangentialLaw,
        limits: &FrictionLimits,
        v_t: DVec3,
        dt_s: f64,
    ) -> DVec3 {
        let k = law.grip_n_per_m;
        let trial = self.deflection + v_t * dt_s;
        if !self.sliding {
            let force = -(trial * k) - v_t * law.grip_damping_ns_per_m;
            if force.length() <= limits.static_n {
                self.deflection = trial;
                return force;
            }
            self.sliding = true;
        }
        let cap = limits.sliding_n / k;
        let len = trial.length();
        if len > cap {
            let kept = trial * (cap / len);
            self.slid_m += len - cap;
            self.deflection = kept;
            -kept.normalize_or_zero() * limits.sliding_n - v_t * law.viscous_ns_per_m
        } else {
            // The spring has unloaded below the sliding force: the contact sticks again.
            self.sliding = false;
            self.deflection = trial;
            -(trial * k) - v_t * law.grip_damping_ns_per_m
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAW: TangentialLaw = TangentialLaw {
        grip_n_per_m: 1.0e5,
        grip_damping_ns_per_m: 0.0,
        viscous_ns_per_m: 10.0,
    };
    const LIMITS: FrictionLimits = FrictionLimits {
        static_n: 12.0,
        sliding_n: 10.0,
    };

    #[test]
    fn sticks_below_the_static_limit_with_a_fixed_deflection() {
        let mut s = FrictionState::default();
        // Displace 0.1 mm: 10 N of spring force, below 12 N.
        let f = s.advance(&LAW, &LIMITS, DVec3::X * 0.1, 1e-3);
        assert!((f.x + 10.0).abs() < 1e-9 && !s.sliding);
        // Standing still: the force holds, nothing slides.
        for _ in 0..1000 {
            s.advance(&LAW, &LIMITS, DVec3::ZERO, 1e-3);
        }
        assert_eq!(s.slid_m, 0.0);
        assert!((s.explicit_force(&LAW, &LIMITS).x + 10.0).abs() < 1e-9);
    }

    #[test]
    fn breaks_away_above_the_static_limit_and_carries_the_sliding_force() {
        let mut s = FrictionState::default();
        let v = DVec3::X * 0.01;
        let mut f = DVec3::ZERO;
        for _ in 0..100 {
            f = s.advance(&LAW, &LIMITS, v, 1e-3);
        }
        assert!(s.sliding);
        // Sliding force plus the viscous term, opposite to motion.
        assert!((f.x + 10.0 + 10.0 * 0.01).abs() < 1e-9, "{f:?}");
        // Distance slid = distance moved minus the elastic deflection at the sliding force.
        assert!(
            (s.slid_m - (100.0 * 1e-5 - 10.0 / 1e5)).abs() < 1e-12,
            "{}",
            s.slid_m
        );
    }

    #[test]
    fn sticks_again_when_motion_reverses() {
        let mut s = FrictionState::default();
        for _ in 0..100 {
            s.advance(&LAW, &LIMITS, DVec3::X * 0.01, 1e-3);
        }
        s.advance(&LAW, &LIMITS, -DVec3::X * 0.01, 1e-3);
        assert!(!s.sliding);
    }
}
