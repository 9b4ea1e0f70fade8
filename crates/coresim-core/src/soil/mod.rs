//! Wheel–soil traction, pure (no physics-engine types): soil parameters and presets, the paper's
//! per-wheel traction limit (section 5, after Iagnemma), contact angle choices, rover totals and the
//! paper's Table 2.
//!
//! Wiring into a simulation: compile a [`SoilSpec`] into a [`Soil`] once, check each [`WheelSoil`]
//! with [`WheelSoil::validate`], then per tick call [`traction_n`] with each wheel's normal load.

mod contact;
mod params;
mod presets;
pub mod table2;
mod traction;

use serde::{Deserialize, Serialize};

pub use contact::{Contact, ContactAngle, DEFAULT_THETA_RAD, WheelSoil};
pub use params::{BekkerParams, Soil, SoilError, SoilParams};
pub use presets::{
    MARS_BEKKER_ASSUMED, MER, PAPER_SHEAR_MODULUS_M, PF, PRESETS, Preset, SANDY_LOAM, VK1, VK2,
    preset,
};
pub use traction::{
    EARTH_GRAVITY_MPS2, MARS_GRAVITY_MPS2, ROCKY8_MASS_KG, Rover, critical_slope_rad,
    rover_traction_n, traction_n,
};

/// What a scenario says about the soil (RON): `soil: Preset("VK2")` or
/// `soil: Custom(( cohesion_pa: 1100.0, friction_angle_deg: 35.0, shear_modulus_m: 0.025 ))`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum SoilSpec {
    /// A named preset (see [`PRESETS`]), matched case-insensitively.
    Preset(String),
    /// A user-defined soil.
    Custom(SoilParams),
}

impl SoilSpec {
    /// Validates into a [`Soil`]. An unknown preset name gives an error listing the valid names.
    pub fn compile(&self) -> Result<Soil, SoilError> {
        match self {
            SoilSpec::Preset(name) => preset(name)?.soil(),
            SoilSpec::Custom(params) => params.compile(),
        }
    }
}
