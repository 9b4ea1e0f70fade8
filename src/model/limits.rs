//! Mechanism limits: joint stops (rocker differential, bogies, arm joints) and arm joint rate limits,
//! enforced in the dynamics as implicit unilateral springs (`sim::stage::limits`).

use super::layout::{ARM_JOINTS, DOF_COUNT, dof};
use super::validate::Checker;
use crate::scenario::{LimitsSpec, ScenarioError};

/// Stops and rate limits per joint coordinate (`State::q` order).
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// (min, max) per coordinate, rad.
    pub range_rad: [(f64, f64); DOF_COUNT],
    /// Rate limit per coordinate, rad/s (infinite for the suspension).
    pub rate_radps: [f64; DOF_COUNT],
    /// Stop stiffness, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// Stop damping and rate brake, N·m·s/rad.
    pub damping_nms_per_rad: f64,
}

impl Limits {
    /// Compiles `spec`, checking that each arm set-point in `targets_rad` lies within its stops.
    pub fn compile(
        c: &Checker,
        spec: &LimitsSpec,
        targets_rad: &[f64; ARM_JOINTS],
    ) -> Result<Limits, ScenarioError> {
        c.positive("limits.rocker_deg", spec.rocker_deg)?;
        c.positive("limits.bogie_deg", spec.bogie_deg)?;
        c.positive("limits.stiffness_nm_per_rad", spec.stiffness_nm_per_rad)?;
        c.non_negative("limits.damping_nms_per_rad", spec.damping_nms_per_rad)?;
        let mut range_rad = [(f64::NEG_INFINITY, f64::INFINITY); DOF_COUNT];
        let mut rate_radps = [f64::INFINITY; DOF_COUNT];
        let r = spec.rocker_deg.to_radians();
        let b = spec.bogie_deg.to_radians();
        range_rad[dof::DIFFERENTIAL] = (-r, r);
        range_rad[dof::BOGIE_L] = (-b, b);
        range_rad[dof::BOGIE_R] = (-b, b);
        for j in 0..ARM_JOINTS {
            let (lo, hi) = spec.arm_deg[j];
            c.finite(&format!("limits.arm_deg[{j}].0"), lo)?;
            c.finite(&format!("limits.arm_deg[{j}].1"), hi)?;
            if lo >= hi {
                return Err(c.custom(
                    &format!("limits.arm_deg[{j}]"),
                    format!("({lo}, {hi})"),
                    "the minimum must be below the maximum",
                ));
            }
            let t = targets_rad[j];
            if t < lo.to_radians() || t > hi.to_radians() {
                return Err(c.custom(
                    &format!("arm.joint_targets_deg[{j}]"),
                    t.to_degrees(),
                    &format!("is outside the joint's stops [{lo}, {hi}]°"),
                ));
            }
            range_rad[dof::ARM_0 + j] = (lo.to_radians(), hi.to_radians());
            rate_radps[dof::ARM_0 + j] = c.positive(
                &format!("limits.arm_rate_radps[{j}]"),
                spec.arm_rate_radps[j],
            )?;
        }
        Ok(Limits {
            range_rad,
            rate_radps,
            stiffness_nm_per_rad: spec.stiffness_nm_per_rad,
            damping_nms_per_rad: spec.damping_nms_per_rad,
        })
    }
}
