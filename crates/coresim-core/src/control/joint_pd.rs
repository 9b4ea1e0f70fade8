//! The joint PD servo: each arm joint held at its set-point, torque-limited, with gravity compensation.

use super::{Actuation, ArmArray, ArmJoints, ControlInput, Controller, MAX_ARM_JOINTS};

/// PD about set-points plus gravity compensation, torque-limited.
///
/// Per joint, `τ = kp·(q* − q) − kd·q̇⁺ + g(q)` while `|τ(now)| ≤ limit`, treated implicitly: the
/// stiffness acts on `q⁺ = q + h·q̇⁺`, so the implicit gain is `kd + h·kp`. A saturated joint applies its
/// limit and contributes no implicit gain.
#[derive(Clone, Copy, Debug)]
pub struct JointPd {
    /// The joints it serves.
    pub arm: ArmJoints,
    /// Set-points, rad.
    pub targets_rad: ArmArray<f64>,
    /// N·m/rad.
    pub kp: ArmArray<f64>,
    /// N·m·s/rad.
    pub kd: ArmArray<f64>,
    /// N·m.
    pub torque_limit_nm: ArmArray<f64>,
    pub gravity_compensation: bool,
}

impl Controller for JointPd {
    fn actuate(&self, input: &ControlInput<'_>, out: &mut Actuation) {
        let dt = input.dt_s;
        for j in self.arm.joints() {
            let c = self.arm.col(j);
            let e = self.targets_rad[j] - input.q[self.arm.dof(j)];
            let gc = if self.gravity_compensation {
                -input.gravity_force[c]
            } else {
                0.0
            };
            let now = self.kp[j] * e - self.kd[j] * input.v[c] + gc;
            let limit = self.torque_limit_nm[j];
            out.saturated[j] = now.abs() > limit;
            let (torque0, gain) = if out.saturated[j] {
                (now.clamp(-limit, limit), 0.0)
            } else {
                (self.kp[j] * e + gc, self.kd[j] + dt * self.kp[j])
            };
            out.torque0_nm[j] = torque0;
            out.damping[j] = [0.0; MAX_ARM_JOINTS];
            out.damping[j][j] = gain;
        }
    }
}
