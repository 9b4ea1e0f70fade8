//! Soil parameters: what a scenario writes ([`SoilParams`], degrees allowed) and the validated,
//! SI-only [`Soil`] the traction model reads.

use serde::{Deserialize, Serialize};

/// Bekker pressure–sinkage moduli, `p = (k_c/b + k_φ)·z^n` (Bekker 1969; Wong, *Theory of Ground
/// Vehicles*, ch. 2). Used only by [`crate::soil::ContactAngle::Bekker`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BekkerParams {
    /// Cohesive modulus of deformation k_c, N/m^(n+1).
    pub k_c: f64,
    /// Frictional modulus of deformation k_φ, N/m^(n+2).
    pub k_phi: f64,
    /// Sinkage exponent n, dimensionless, in (0, 3) (the rigid-wheel sinkage formula needs n < 3).
    pub n: f64,
}

/// A soil as a scenario file writes it (RON):
/// `( cohesion_pa: 1100.0, friction_angle_deg: 35.0, shear_modulus_m: 0.025 )`, optionally with
/// `bekker: Some(( k_c: 1370.0, k_phi: 814000.0, n: 1.0 ))`. Compile it with
/// [`SoilParams::compile`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoilParams {
    /// Cohesion c, Pa, ≥ 0.
    pub cohesion_pa: f64,
    /// Internal friction angle φ, degrees, in [0, 90).
    pub friction_angle_deg: f64,
    /// Shear deformation modulus k, m, > 0 (the paper assumes 0.025 m for every soil).
    pub shear_modulus_m: f64,
    /// Bekker pressure–sinkage moduli, if known; needed only for Bekker contact angles.
    #[serde(default)]
    pub bekker: Option<BekkerParams>,
}

/// A validated soil, SI units only. Built by [`SoilParams::compile`] or
/// [`crate::soil::SoilSpec::compile`]; its fields cannot be set to invalid values afterwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Soil {
    /// Cohesion c, Pa.
    cohesion_pa: f64,
    /// Internal friction angle φ, rad.
    friction_angle_rad: f64,
    /// tan φ, dimensionless, cached for the per-tick path.
    tan_phi: f64,
    /// Shear deformation modulus k, m.
    shear_modulus_m: f64,
    /// Bekker moduli, if known.
    bekker: Option<BekkerParams>,
}

/// What can be wrong with a soil or wheel description.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SoilError {
    /// A numeric field out of its valid range (or not finite).
    #[error("{field} = {value}: {rule}")]
    Field {
        /// Field name as the scenario spells it.
        field: &'static str,
        /// The offending value, in the field's own unit.
        value: f64,
        /// The rule it breaks, e.g. "must be > 0".
        rule: &'static str,
    },
    /// A preset name that does not exist.
    #[error("unknown soil preset `{name}`: valid presets are {valid}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// The valid names, comma separated.
        valid: String,
    },
    /// A Bekker contact angle asked for on a soil without Bekker moduli.
    #[error(
        "contact_angle = Bekker needs the soil's `bekker` moduli (k_c, k_phi, n), which it lacks"
    )]
    MissingBekker,
}

/// Checks `value` with `ok`, naming `field` and `rule` in the error.
pub(crate) fn check(
    field: &'static str,
    value: f64,
    rule: &'static str,
    ok: impl Fn(f64) -> bool,
) -> Result<f64, SoilError> {
    if value.is_finite() && ok(value) {
        Ok(value)
    } else {
        Err(SoilError::Field { field, value, rule })
    }
}

impl BekkerParams {
    fn validate(&self) -> Result<(), SoilError> {
        check("bekker.k_c", self.k_c, "must be finite and >= 0", |v| {
            v >= 0.0
        })?;
        check("bekker.k_phi", self.k_phi, "must be finite and > 0", |v| {
            v > 0.0
        })?;
        check("bekker.n", self.n, "must be in (0, 3)", |v| {
            v > 0.0 && v < 3.0
        })?;
        Ok(())
    }
}

impl SoilParams {
    /// Validates and converts to SI. Errors name the field and value, e.g.
    /// `friction_angle_deg = 95: must be in [0, 90)`.
    pub fn compile(&self) -> Result<Soil, SoilError> {
        let c = check(
            "cohesion_pa",
            self.cohesion_pa,
            "must be finite and >= 0",
            |v| v >= 0.0,
        )?;
        let phi_deg = check(
            "friction_angle_deg",
            self.friction_angle_deg,
            "must be in [0, 90)",
            |v| (0.0..90.0).contains(&v),
        )?;
        let k = check(
            "shear_modulus_m",
            self.shear_modulus_m,
            "must be finite and > 0",
            |v| v > 0.0,
        )?;
        if let Some(b) = &self.bekker {
            b.validate()?;
        }
        let phi = phi_deg.to_radians();
        Ok(Soil {
            cohesion_pa: c,
            friction_angle_rad: phi,
            tan_phi: phi.tan(),
            shear_modulus_m: k,
            bekker: self.bekker,
        })
    }
}

impl Soil {
    /// Cohesion c, Pa.
    pub fn cohesion_pa(&self) -> f64 {
        self.cohesion_pa
    }

    /// Internal friction angle φ, rad.
    pub fn friction_angle_rad(&self) -> f64 {
        self.friction_angle_rad
    }

    /// tan φ, dimensionless.
    pub fn tan_phi(&self) -> f64 {
        self.tan_phi
    }

    /// Shear deformation modulus k, m.
    pub fn shear_modulus_m(&self) -> f64 {
        self.shear_modulus_m
    }

    /// Bekker pressure–sinkage moduli, if the soil has them.
    pub fn bekker(&self) -> Option<&BekkerParams> {
        self.bekker.as_ref()
    }

    /// The same soil with another cohesion (Pa); used to find the cohesion that reproduces a paper row.
    pub fn with_cohesion(&self, cohesion_pa: f64) -> Result<Soil, SoilError> {
        self.params_with(cohesion_pa, self.friction_angle_rad.to_degrees())
            .compile()
    }

    /// The same soil with another friction angle (degrees).
    pub fn with_friction_angle_deg(&self, friction_angle_deg: f64) -> Result<Soil, SoilError> {
        self.params_with(self.cohesion_pa, friction_angle_deg)
            .compile()
    }

    fn params_with(self, cohesion_pa: f64, friction_angle_deg: f64) -> SoilParams {
        SoilParams {
            cohesion_pa,
            friction_angle_deg,
            shear_modulus_m: self.shear_modulus_m,
            bekker: self.bekker,
        }
    }
}
