//! The paper's Table 2 (predicted rover traction on Mars terrains, N) and its Earth sandy-loam figure,
//! compared with the model, with the soil value or θ that would reproduce each paper number.

use serde::Serialize;

use super::contact::{ContactAngle, WheelSoil};
use super::params::{Soil, SoilError};
use super::presets::{MER, PF, Preset, VK1, VK2};
use super::traction::{EARTH_GRAVITY_MPS2, Rover, critical_slope_rad, rover_traction_n};

/// Slope of the paper's second column, degrees.
pub const PAPER_SLOPE_DEG: f64 = 25.0;
/// The paper's Earth figure for sandy loam, N (section 5: "262 N (59 lb)", Earth gravity).
pub const PAPER_EARTH_SANDY_LOAM_N: f64 = 262.0;
/// A model value agrees with a paper value within this many newtons (Table 2 is given to 1 N).
pub const AGREEMENT_N: f64 = 1.0;

/// The paper's slope-column entry.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum PaperSlope {
    /// "Negative, slips".
    Slips,
    /// Net traction, N.
    Traction(f64),
}

/// One row of the paper's Table 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperRow {
    /// The soil the row is for.
    pub preset: Preset,
    /// Horizontal traction, N.
    pub flat_n: f64,
    /// 25° slope traction.
    pub slope: PaperSlope,
}

/// The paper's Table 2, in its order.
pub const TABLE2: [PaperRow; 4] = [
    PaperRow {
        preset: VK1,
        flat_n: 97.0,
        slope: PaperSlope::Slips,
    },
    PaperRow {
        preset: VK2,
        flat_n: 132.0,
        slope: PaperSlope::Traction(25.0),
    },
    PaperRow {
        preset: PF,
        flat_n: 110.0,
        slope: PaperSlope::Traction(4.0),
    },
    PaperRow {
        preset: MER,
        flat_n: 117.0,
        slope: PaperSlope::Traction(15.0),
    },
];

/// Values that would make the model give a paper number (each `None` where no valid value does).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Fit {
    /// Fixed contact angle, degrees, with the stated soil values.
    pub theta_deg: Option<f64>,
    /// Cohesion, Pa, with the stated φ and the rover's contact angle.
    pub cohesion_pa: Option<f64>,
    /// Friction angle, degrees, with the stated c and the rover's contact angle.
    pub friction_angle_deg: Option<f64>,
}

/// The model against one row of Table 2.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RowComparison {
    /// Preset name, e.g. "VK1".
    pub name: &'static str,
    /// Paper's location name, e.g. "Viking 1".
    pub label: &'static str,
    /// Stated cohesion, Pa.
    pub cohesion_pa: f64,
    /// Stated friction angle, degrees.
    pub friction_angle_deg: f64,
    /// Model flat-ground traction, N.
    pub model_flat_n: f64,
    /// Paper flat-ground traction, N.
    pub paper_flat_n: f64,
    /// |model − paper| ≤ [`AGREEMENT_N`] on flat ground.
    pub flat_agrees: bool,
    /// Slope of the slope column, degrees.
    pub slope_deg: f64,
    /// Model net traction on that slope, N.
    pub model_slope_n: f64,
    /// Paper value, when the slope is the paper's 25°.
    pub paper_slope: Option<PaperSlope>,
    /// Agreement on the slope (a "slips" entry agrees with a negative model value).
    pub slope_agrees: Option<bool>,
    /// Model critical slope, degrees (`None`: holds up to 90°).
    pub critical_slope_deg: Option<f64>,
    /// Contact angle of each wheel on flat ground under the rover's contact model, degrees.
    pub flat_contact_angle_deg: f64,
    /// Every compared number agrees.
    pub consistent: bool,
    /// What reproduces the paper's flat value.
    pub fit_flat: Fit,
    /// What reproduces the paper's slope value (when it is a number).
    pub fit_slope: Fit,
}

/// The model against the paper's Earth sandy-loam figure.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EarthComparison {
    /// Gravity used, m/s².
    pub gravity_mps2: f64,
    /// Model flat-ground traction, N.
    pub model_n: f64,
    /// Paper value, N.
    pub paper_n: f64,
    /// |model − paper| ≤ [`AGREEMENT_N`].
    pub agrees: bool,
}

/// Compares the model (`rover`, its contact-angle choice) with one paper row on `slope_deg`.
/// Fails if the row's soil does not validate with this rover.
pub fn compare_row(
    row: &PaperRow,
    rover: &Rover,
    slope_deg: f64,
) -> Result<RowComparison, SoilError> {
    let soil = row.preset.soil()?;
    rover.validate(&soil)?;
    let slope = slope_deg.to_radians();
    let model_flat_n = rover_traction_n(&soil, rover, 0.0);
    let model_slope_n = rover_traction_n(&soil, rover, slope);
    let flat_agrees = (model_flat_n - row.flat_n).abs() <= AGREEMENT_N;
    let paper_slope = ((slope_deg - PAPER_SLOPE_DEG).abs() < 1e-9).then_some(row.slope);
    let slope_agrees = paper_slope.map(|p| match p {
        PaperSlope::Slips => model_slope_n < 0.0,
        PaperSlope::Traction(n) => (model_slope_n - n).abs() <= AGREEMENT_N,
    });
    let fit_slope = match paper_slope {
        Some(PaperSlope::Traction(n)) => fit(&soil, rover, slope, n),
        _ => Fit::default(),
    };
    Ok(RowComparison {
        name: row.preset.name,
        label: row.preset.label,
        cohesion_pa: row.preset.params.cohesion_pa,
        friction_angle_deg: row.preset.params.friction_angle_deg,
        model_flat_n,
        paper_flat_n: row.flat_n,
        flat_agrees,
        slope_deg,
        model_slope_n,
        paper_slope,
        slope_agrees,
        critical_slope_deg: critical_slope_rad(&soil, rover).map(f64::to_degrees),
        flat_contact_angle_deg: {
            let per_wheel = rover.weight_n() / f64::from(rover.wheel_count);
            rover.wheel.contact(&soil, per_wheel).theta_rad.to_degrees()
        },
        consistent: flat_agrees && slope_agrees.unwrap_or(true),
        fit_flat: fit(&soil, rover, 0.0, row.flat_n),
        fit_slope,
    })
}

/// The model for `sandy_loam` on Earth (g = 9.81 m/s²) with `rover`'s mass and wheels, flat ground.
pub fn compare_earth(sandy_loam: &Soil, rover: &Rover) -> EarthComparison {
    let earth = Rover {
        gravity_mps2: EARTH_GRAVITY_MPS2,
        ..*rover
    };
    let model_n = rover_traction_n(sandy_loam, &earth, 0.0);
    EarthComparison {
        gravity_mps2: EARTH_GRAVITY_MPS2,
        model_n,
        paper_n: PAPER_EARTH_SANDY_LOAM_N,
        agrees: (model_n - PAPER_EARTH_SANDY_LOAM_N).abs() <= AGREEMENT_N,
    }
}

/// θ, c and φ that each make the rover's net traction on `slope_rad` equal `target_n`.
pub fn fit(soil: &Soil, rover: &Rover, slope_rad: f64, target_n: f64) -> Fit {
    let net = |s: &Soil, r: &Rover| rover_traction_n(s, r, slope_rad);
    // Net traction is affine in c (θ and A do not depend on c, paper section 5 / Bekker sinkage).
    let cohesion_pa = affine_root(target_n, 0.0, 1000.0, |c| {
        soil.with_cohesion(c)
            .map(|s| net(&s, rover))
            .unwrap_or(f64::NAN)
    })
    .filter(|c| *c >= 0.0);
    // ... and affine in tan φ.
    let friction_angle_deg = affine_root(target_n, 0.0, 1.0, |t| {
        let deg = t.atan().to_degrees();
        soil.with_friction_angle_deg(deg)
            .map(|s| net(&s, rover))
            .unwrap_or(f64::NAN)
    })
    .filter(|t| *t >= 0.0)
    .map(|t| t.atan().to_degrees());
    let with_theta = |theta_rad: f64| Rover {
        wheel: WheelSoil {
            contact_angle: ContactAngle::Fixed { theta_rad },
            ..rover.wheel
        },
        ..*rover
    };
    let theta_deg = increasing_root(target_n, 1e-9, std::f64::consts::FRAC_PI_2, |theta| {
        net(soil, &with_theta(theta))
    })
    .map(f64::to_degrees);
    Fit {
        theta_deg,
        cohesion_pa,
        friction_angle_deg,
    }
}

/// Root of an affine `f(x) = target`, from its values at `x0` and `x1`.
fn affine_root(target: f64, x0: f64, x1: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    let (f0, f1) = (f(x0), f(x1));
    let slope = (f1 - f0) / (x1 - x0);
    let x = x0 + (target - f0) / slope;
    (slope.abs() > 1e-12 && x.is_finite()).then_some(x)
}

/// Root of an increasing `f(x) = target` in `[lo, hi]` by bisection; `None` if out of range.
fn increasing_root(target: f64, mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    if !(f(lo) <= target && target <= f(hi)) {
        return None;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
