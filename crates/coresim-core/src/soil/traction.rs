//! Maximum traction of one wheel and of the whole rover, and the critical slope (paper section 5).

use serde::Serialize;

use super::contact::WheelSoil;
use super::params::{Soil, SoilError, check};

/// Rocky 8's mass with arm and mast, kg (paper section 5).
pub const ROCKY8_MASS_KG: f64 = 62.0;
/// Mars gravity, m/s² (paper section 5).
pub const MARS_GRAVITY_MPS2: f64 = 3.693;
/// Earth gravity, m/s², for the paper's sandy-loam figure.
pub const EARTH_GRAVITY_MPS2: f64 = 9.81;

/// Maximum tangential traction H (N) of one wheel under normal load `normal_n` (N), paper section 5:
/// `H = (A·c + W·tan φ)·(1 − exp(−r·θ/(2k)))`, `A = b·r·θ` (θ and A from the wheel's
/// [`crate::soil::ContactAngle`]). A wheel with no load (`normal_n` ≤ 0 or NaN) has no traction.
/// Never allocates, never fails; validate inputs with [`WheelSoil::validate`] first.
pub fn traction_n(soil: &Soil, wheel: &WheelSoil, normal_n: f64) -> f64 {
    if normal_n.is_nan() || normal_n <= 0.0 {
        return 0.0;
    }
    let contact = wheel.contact(soil, normal_n);
    let mobilised =
        1.0 - (-wheel.radius_m * contact.theta_rad / (2.0 * soil.shear_modulus_m())).exp();
    (contact.area_m2 * soil.cohesion_pa() + normal_n * soil.tan_phi()) * mobilised
}

/// A rover whose weight is shared equally by identical wheels (the paper's assumption).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Rover {
    /// Total mass, kg, > 0.
    pub mass_kg: f64,
    /// Gravity, m/s², > 0.
    pub gravity_mps2: f64,
    /// Number of wheels on the ground, ≥ 1.
    pub wheel_count: u32,
    /// The wheel (all wheels alike).
    pub wheel: WheelSoil,
}

impl Rover {
    /// Rocky 8 on Mars: 62 kg, 6 wheels of 0.200 m × 0.123 m, g = 3.693 m/s², θ = 30° (paper section 5).
    pub const ROCKY8_MARS: Rover = Rover {
        mass_kg: ROCKY8_MASS_KG,
        gravity_mps2: MARS_GRAVITY_MPS2,
        wheel_count: 6,
        wheel: WheelSoil::ROCKY8,
    };

    /// Weight m·g, N.
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * self.gravity_mps2
    }

    /// Checks mass, gravity, wheel count and the wheel against `soil`.
    pub fn validate(&self, soil: &Soil) -> Result<(), SoilError> {
        check("mass_kg", self.mass_kg, "must be finite and > 0", |v| {
            v > 0.0
        })?;
        check(
            "gravity_mps2",
            self.gravity_mps2,
            "must be finite and > 0",
            |v| v > 0.0,
        )?;
        check(
            "wheel_count",
            f64::from(self.wheel_count),
            "must be >= 1",
            |v| v >= 1.0,
        )?;
        self.wheel.validate(soil)
    }
}

/// Net traction (N) of the rover along a slope of `slope_rad`: the traction of all wheels under the
/// normal load W·cos(slope), shared equally, minus the downslope weight W·sin(slope) (the paper's
/// Table 2 definition). Negative means the rover slips without any tool force.
pub fn rover_traction_n(soil: &Soil, rover: &Rover, slope_rad: f64) -> f64 {
    let weight = rover.weight_n();
    let wheels = f64::from(rover.wheel_count);
    let per_wheel = weight * slope_rad.cos() / wheels;
    wheels * traction_n(soil, &rover.wheel, per_wheel) - weight * slope_rad.sin()
}

/// The slope (rad) at which the rover's net traction falls to zero, found by bisection to 1e-12 rad
/// (net traction falls monotonically with slope, since each wheel's traction grows with its load).
/// 0 when it slips even on flat ground; `None` when it holds on any slope up to 90°.
/// With c = 0 and full shear mobilisation (r·θ ≫ k) this is φ.
pub fn critical_slope_rad(soil: &Soil, rover: &Rover) -> Option<f64> {
    let net = |slope: f64| rover_traction_n(soil, rover, slope);
    let (mut lo, mut hi) = (0.0_f64, std::f64::consts::FRAC_PI_2);
    if net(lo) <= 0.0 {
        return Some(0.0);
    }
    if net(hi) >= 0.0 {
        return None;
    }
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        if net(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
