//! Mechanism limits: joint stops (rocker differential, bogies, arm joints) and arm joint rate limits,
//! enforced in the dynamics as implicit unilateral springs (`sim::stage::limits`).

use super::layout::{ArmJoints, MAX_DOFS};
use crate::check::Checker;
use crate::control::ArmArray;
use crate::scenario::{LimitsSpec, ScenarioError};

/// Stops and rate limits per joint coordinate (`State::q` order).
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// (min, max) per coordinate, rad.
    pub range_rad: [(f64, f64); MAX_DOFS],
    /// Rate limit per coordinate, rad/s (infinite for the suspension).
    pub rate_radps: [f64; MAX_DOFS],
    /// Stop stiffness, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// Stop damping and rate brake, N·m·s/rad.
    pub damping_nms_per_rad: f64,
}

impl Limits {
    /// Compiles `spec` for a rover whose suspension coordinates are the differential then one per
    /// bogie (`bogies`: 2 or 0) and whose arm is `arm`, checking that each arm set-point in
    /// `targets_rad` lies within its stops.
    pub fn compile(
        c: &Checker,
        spec: &LimitsSpec,
        bogies: usize,
        arm: ArmJoints,
        targets_rad: &ArmArray<f64>,
    ) -> Result<Limits, ScenarioError> {
        super::compile::per_joint(c, "limits.arm_deg", spec.arm_deg.len(), arm.count)?;
        super::compile::per_joint(
            c,
            "limits.arm_rate_radps",
            spec.arm_rate_radps.len(),
            arm.count,
        )?;
        c.positive("limits.rocker_deg", spec.rocker_deg)?;
        c.positive("limits.bogie_deg", spec.bogie_deg)?;
        c.positive("limits.stiffness_nm_per_rad", spec.stiffness_nm_per_rad)?;
        c.non_negative("limits.damping_nms_per_rad", spec.damping_nms_per_rad)?;
        let mut range_rad = [(f64::NEG_INFINITY, f64::INFINITY); MAX_DOFS];
        let mut rate_radps = [f64::INFINITY; MAX_DOFS];
        let r = spec.rocker_deg.to_radians();
        let b = spec.bogie_deg.to_radians();
        range_rad[0] = (-r, r);
        for k in 1..=bogies {
            range_rad[k] = (-b, b);
        }
        for j in arm.joints() {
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
            range_rad[arm.dof(j)] = (lo.to_radians(), hi.to_radians());
            rate_radps[arm.dof(j)] = c.positive(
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
