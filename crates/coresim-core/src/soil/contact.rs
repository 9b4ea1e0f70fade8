//! Wheel–soil contact geometry: the contact angle θ and contact area A of one wheel.

use serde::{Deserialize, Serialize};

use super::params::{Soil, SoilError, check};

/// Default contact angle θ, rad (30°). The paper does not state θ. A single θ = 30° reproduces the
/// paper's Table 2 rows for VK1, VK2 and PF (flat and 25° slope, each within 0.4 N) and its Earth
/// sandy-loam figure (262 N); θ is the only free value in the paper's model, and only θ in about
/// [29.85°, 30.16°] keeps all of these within 1 N, so 30° is the θ the paper must have used. (The MER row needs θ ≈ 21.5° instead, or c ≈ 2.5 kPa at 30°: see `table2`.)
pub const DEFAULT_THETA_RAD: f64 = std::f64::consts::FRAC_PI_6;

/// How the contact angle θ of a wheel is chosen. Serde (RON): `Fixed(theta_rad: 0.5236)`, `Bekker`,
/// `SaiSinkage(theta_rad: 0.5236, sinkage_m: 0.01)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ContactAngle {
    /// A constant contact angle, as in the paper (section 5), with `A = b·r·θ`.
    Fixed {
        /// Contact angle θ, rad, in (0, π/2].
        theta_rad: f64,
    },
    /// θ from the wheel's own sinkage in Bekker's pressure–sinkage law (beyond the paper). A rigid wheel
    /// of diameter D = 2r under load W sinks `z = [3W / ((3 − n)(k_c + b·k_φ)·√D)]^(2/(2n+1))`
    /// (Bekker 1969; Wong, *Theory of Ground Vehicles*, ch. 2, rigid wheel on deformable terrain), and
    /// `θ = acos(1 − z/r)`, `A = b·r·θ`. Sinkage is capped at z = r (θ = π/2). Needs Bekker moduli.
    Bekker,
    /// The SAI simulator's sinkage approximation (paper section 4: "the effect of wheel sinkage was
    /// approximated by artificially increasing the contact area of the wheel in proportion to the
    /// expected sinkage depth"). The paper gives no formula; coresim reads it as the contact patch
    /// lengthened by the sinkage depth at each rim: `A = b·(r·θ + 2z)`, θ kept for the shear term.
    SaiSinkage {
        /// Contact angle θ, rad, in (0, π/2].
        theta_rad: f64,
        /// Expected sinkage depth z, m, in [0, r].
        sinkage_m: f64,
    },
}

impl Default for ContactAngle {
    fn default() -> Self {
        Self::Fixed {
            theta_rad: DEFAULT_THETA_RAD,
        }
    }
}

/// One wheel as the soil sees it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelSoil {
    /// Wheel radius r, m, > 0.
    pub radius_m: f64,
    /// Wheel width b, m, > 0.
    pub width_m: f64,
    /// How the contact angle θ is found.
    #[serde(default)]
    pub contact_angle: ContactAngle,
}

/// The contact region of one loaded wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Contact angle θ, rad.
    pub theta_rad: f64,
    /// Contact area A, m².
    pub area_m2: f64,
}

impl WheelSoil {
    /// Rocky 8's wheel (paper section 5: diameter 0.200 m, width 0.123 m) with the default θ = 30°.
    pub const ROCKY8: WheelSoil = WheelSoil {
        radius_m: 0.100,
        width_m: 0.123,
        contact_angle: ContactAngle::Fixed {
            theta_rad: DEFAULT_THETA_RAD,
        },
    };

    /// Checks the wheel and its contact-angle choice against `soil` (call when compiling a model).
    pub fn validate(&self, soil: &Soil) -> Result<(), SoilError> {
        let r = check("radius_m", self.radius_m, "must be finite and > 0", |v| {
            v > 0.0
        })?;
        check("width_m", self.width_m, "must be finite and > 0", |v| {
            v > 0.0
        })?;
        let theta_ok = |v: f64| v > 0.0 && v <= std::f64::consts::FRAC_PI_2;
        match self.contact_angle {
            ContactAngle::Fixed { theta_rad } => {
                check("theta_rad", theta_rad, "must be in (0, pi/2]", theta_ok)?;
            }
            ContactAngle::Bekker => {
                soil.bekker().ok_or(SoilError::MissingBekker)?;
            }
            ContactAngle::SaiSinkage {
                theta_rad,
                sinkage_m,
            } => {
                check("theta_rad", theta_rad, "must be in (0, pi/2]", theta_ok)?;
                check("sinkage_m", sinkage_m, "must be in [0, radius_m]", |v| {
                    v >= 0.0 && v <= r
                })?;
            }
        }
        Ok(())
    }

    /// Contact angle and area under normal load `normal_n` (N). A Bekker choice on a soil without
    /// Bekker moduli (rejected by [`WheelSoil::validate`]) gives no contact (θ = 0, A = 0).
    pub fn contact(&self, soil: &Soil, normal_n: f64) -> Contact {
        let (r, b) = (self.radius_m, self.width_m);
        match self.contact_angle {
            ContactAngle::Fixed { theta_rad } => Contact {
                theta_rad,
                area_m2: b * r * theta_rad,
            },
            ContactAngle::Bekker => {
                let z = self.bekker_sinkage_m(soil, normal_n);
                let theta_rad = (1.0 - z / r).acos();
                Contact {
                    theta_rad,
                    area_m2: b * r * theta_rad,
                }
            }
            ContactAngle::SaiSinkage {
                theta_rad,
                sinkage_m,
            } => Contact {
                theta_rad,
                area_m2: b * (r * theta_rad + 2.0 * sinkage_m),
            },
        }
    }

    /// Static sinkage z (m) of this rigid wheel under `normal_n` (N) by Bekker's law (see
    /// [`ContactAngle::Bekker`]), capped at the radius; 0 without load or without Bekker moduli.
    pub fn bekker_sinkage_m(&self, soil: &Soil, normal_n: f64) -> f64 {
        let Some(bk) = soil.bekker() else { return 0.0 };
        if normal_n.is_nan() || normal_n <= 0.0 {
            return 0.0;
        }
        let diameter = 2.0 * self.radius_m;
        let stiffness = (3.0 - bk.n) * (bk.k_c + self.width_m * bk.k_phi) * diameter.sqrt();
        let z = (3.0 * normal_n / stiffness).powf(2.0 / (2.0 * bk.n + 1.0));
        z.min(self.radius_m)
    }
}
