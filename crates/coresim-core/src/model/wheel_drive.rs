//! The wheels' drive joints as the step uses them (scenario `wheel_drive` and `stabilization`):
//! which wheels push back against slip, their torque limit at the wheel and their position
//! resolution. `None` in `Model::drive` is every wheel braked, today's plant unchanged.

use super::layout::{Layout, MAX_WHEELS};
use crate::check::Checker;
use crate::scenario::{Scenario, ScenarioError, Strategy};

/// Rate at which a driven wheel's servo closes on its commanded angle, 1/s: the wheel turns at
/// this times the angle still to go (20 /s: 95 % of a step in 0.15 s, well inside the 0.3 s shove
/// of `rocky8_slip_accommodation.ron`). An assumed figure, stated once.
pub const SERVO_RATE_PER_S: f64 = 20.0;

/// Fastest a driven wheel's rim moves, m/s (5 cm/s: a rover's slow, precise drive; assumed).
pub const MAX_RIM_SPEED_MPS: f64 = 0.05;
/// Largest acceleration of a driven wheel's rim, m/s² (0.2: the whole 62 kg rover at it needs 12 N,
/// well inside its traction, so the drive's own start does not break the wheels away; assumed).
pub const MAX_RIM_ACCEL_MPS2: f64 = 0.2;

/// Driven wheels and their drive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelDrive {
    /// Largest torque the drive exerts at the wheel (motor limit × gear ratio), N·m.
    pub torque_limit_nm: f64,
    /// The smallest commanded wheel rotation, rad: commanded angles are whole multiples of it.
    pub resolution_rad: f64,
    /// Which wheels push back (by wheel index); the others stay braked.
    pub driven: [bool; MAX_WHEELS],
}

/// Checks `wheel_drive` and `stabilization` against the rover's wheels and compiles the drive: `None`
/// unless the strategy drives wheels.
pub fn compile_drive(
    c: &Checker,
    s: &Scenario,
    layout: &Layout,
) -> Result<Option<WheelDrive>, ScenarioError> {
    let d = &s.wheel_drive;
    let motor = c.positive("wheel_drive.motor_torque_limit_nm", d.motor_torque_limit_nm)?;
    let gear = c.positive("wheel_drive.gear_ratio", d.gear_ratio)?;
    let resolution_rad = c.positive("wheel_drive.resolution_rad", d.resolution_rad)?;
    let Some(st) = &s.stabilization else {
        return Ok(None);
    };
    let mut driven = [st.wheels.is_empty(); MAX_WHEELS];
    driven[layout.wheels()..].fill(false);
    for (i, name) in st.wheels.iter().enumerate() {
        let w = layout.wheel_index(name).ok_or_else(|| {
            c.custom::<ScenarioError>(
                &format!("stabilization.wheels[{i}]"),
                format!("{name:?}"),
                &format!(
                    "the rover has no such wheel; its {} wheels are {}",
                    layout.wheels(),
                    layout.wheel_list()
                ),
            )
        })?;
        driven[w] = true;
    }
    if st.strategy.uses_arm()
        && !matches!(s.arm.controller, crate::scenario::ControllerSpec::Osc(_))
    {
        return Err(c.custom(
            "stabilization.strategy",
            format!("{:?}", st.strategy),
            "arm accommodation needs the operational-space controller: `arm: (controller: Osc((...)))`",
        ));
    }
    Ok(
        matches!(st.strategy, Strategy::Wheels | Strategy::ArmWheels).then_some(WheelDrive {
            torque_limit_nm: motor * gear,
            resolution_rad,
            driven,
        }),
    )
}
