//! What a scenario says about the rover's own degrees of freedom against slip (issue 21.3): each
//! wheel's drive joint (`wheel_drive`) and the stabilization strategy (`stabilization`). Without a
//! `stabilization` the wheels are braked and the arm follows its own `accommodation`, as before.

use serde::{Deserialize, Serialize};

/// How the rover holds the hole while it cores. RON: `Brakes`, `Arm`, `Wheels`, `ArmWheels`;
/// `--stabilization brakes|arm|wheels|arm+wheels`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
pub enum Strategy {
    /// Braked wheels, the tool held to the chassis (no accommodation).
    Brakes,
    /// Braked wheels, the arm accommodating (the tool held in the world: `accommodation: true`).
    Arm,
    /// The wheels drive against the measured slip (push-back); the tool held to the chassis.
    Wheels,
    /// Push-back and arm accommodation together.
    ArmWheels,
}

impl Strategy {
    /// Every strategy, in the order `coresim stabilize` compares them.
    pub const ALL: [Strategy; 4] = [
        Strategy::Brakes,
        Strategy::Arm,
        Strategy::Wheels,
        Strategy::ArmWheels,
    ];

    /// Whether the arm accommodates the slip.
    pub fn uses_arm(self) -> bool {
        matches!(self, Strategy::Arm | Strategy::ArmWheels)
    }

    /// Whether the wheels push back.
    pub fn uses_wheels(self) -> bool {
        matches!(self, Strategy::Wheels | Strategy::ArmWheels)
    }

    /// The command line's name: `brakes`, `arm`, `wheels`, `arm+wheels`.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Brakes => "brakes",
            Strategy::Arm => "arm",
            Strategy::Wheels => "wheels",
            Strategy::ArmWheels => "arm+wheels",
        }
    }

    /// The strategy the command line names, or what it may name.
    pub fn parse(text: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|s| s.name() == text)
            .ok_or_else(|| {
                format!(
                    "--stabilization {text}: not a strategy; one of brakes, arm, wheels, arm+wheels"
                )
            })
    }
}

/// The stabilization a scenario runs under. RON: `stabilization: Some((strategy: Wheels))`, or with
/// only some wheels driven, `Some((strategy: ArmWheels, wheels: ["lf", "rf"]))`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StabilizationSpec {
    pub strategy: Strategy,
    /// The wheels that push back, by name (`rover`'s wheel names); empty: every wheel. The others
    /// stay braked. Only read by `Wheels` and `ArmWheels`.
    #[serde(default)]
    pub wheels: Vec<String>,
}

/// Every wheel's drive joint: a motor behind a gearbox turning the wheel about its axle. Braked (the
/// default, no `stabilization` or one without wheels) it holds any torque; driven, the wheel turns to
/// its commanded angle, which is a whole number of `resolution_rad`, and the motor's torque saturates
/// at `motor_torque_limit_nm · gear_ratio` at the wheel (the wheel is back-driven beyond it). The
/// defaults are assumed, Rocky-8-like figures (the paper gives none): a 0.1 N·m motor behind a
/// 100:1 gearbox (10 N·m at the wheel, 100 N at the rim of a 0.1 m wheel, well above its traction),
/// and 0.01 rad (0.57°, 1 mm at the rim) as the smallest wheel rotation the drive can command.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct WheelDriveSpec {
    /// Motor torque limit, N·m, > 0.
    pub motor_torque_limit_nm: f64,
    /// Gear ratio, motor turns per wheel turn, dimensionless, > 0.
    pub gear_ratio: f64,
    /// Position resolution: the smallest commanded wheel rotation, rad, > 0.
    pub resolution_rad: f64,
}

impl Default for WheelDriveSpec {
    fn default() -> Self {
        Self {
            motor_torque_limit_nm: 0.1,
            gear_ratio: 100.0,
            resolution_rad: 0.01,
        }
    }
}
