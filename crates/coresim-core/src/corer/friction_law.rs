//! Dry friction between bit and rock: the kinetic branch of paper eq. 2 (Batako's law) or plain Coulomb
//! friction with a kinetic/static ratio, as [`super::DrillParams::friction_law`] chooses.
//!
//! The static branch (eq. 2, ẋ = 0) is not a function of speed; it is handled by the stick/slip state
//! machine in [`super::rotary_friction`], which holds the bit exactly still while the spring force it
//! must resist stays within the static limit.

/// Kinetic friction magnitude as a function of sliding speed, given the static limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FrictionLaw {
    /// Paper eq. 2: `f_st·(1 − |v|/v_cr + |v|³/(3·v_cr³))`. Falls from f_st at rest to f_st/3 at
    /// |v| = v_cr (the falling branch drives stick-slip), then rises again.
    Batako {
        /// Critical speed v_cr, m/s.
        critical_speed: f64,
    },
    /// Coulomb: `ratio·f_st` at any sliding speed (kinetic/static ratio in (0, 1]).
    Coulomb {
        /// Kinetic over static friction, dimensionless.
        kinetic_ratio: f64,
    },
}

impl FrictionLaw {
    /// Friction force magnitude, N, while sliding at `speed` (m/s, ≥ 0) with static limit `limit` (N).
    #[inline]
    pub fn kinetic(&self, limit: f64, speed: f64) -> f64 {
        match *self {
            FrictionLaw::Batako { critical_speed } => {
                let u = speed / critical_speed;
                limit * (1.0 - u + u * u * u / 3.0)
            }
            FrictionLaw::Coulomb { kinetic_ratio } => kinetic_ratio * limit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batako_law_has_its_minimum_of_a_third_at_the_critical_speed() {
        let law = FrictionLaw::Batako {
            critical_speed: 0.5,
        };
        assert_eq!(law.kinetic(90.0, 0.0), 90.0);
        assert!((law.kinetic(90.0, 0.5) - 30.0).abs() < 1e-12);
        assert!(law.kinetic(90.0, 0.45) > 30.0 && law.kinetic(90.0, 0.55) > 30.0);
        // Rising branch: back to f_st at |v| = √3·v_cr.
        assert!((law.kinetic(90.0, 0.5 * 3f64.sqrt()) - 90.0).abs() < 1e-9);
    }
}
