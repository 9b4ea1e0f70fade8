//! Named soils: the paper's four Mars soils (section 5) and Earth sandy loam.

use super::params::{BekkerParams, Soil, SoilError, SoilParams};

/// The paper's shear deformation modulus, m: "we assume a value of k = 0.025" (section 5).
pub const PAPER_SHEAR_MODULUS_M: f64 = 0.025;

/// Bekker moduli assumed for the Mars soils. The paper gives only c and φ for them; these are the
/// moduli of a loose lunar regolith simulant (n = 1, k_c = 1.37 kN/m², k_φ = 814 kN/m³; Ishigami et
/// al., J. Field Robotics 24(3), 2007), close to Bekker's own lunar-soil estimate (1.4 kN/m²,
/// 820 kN/m³). An assumption, used only when a Bekker contact angle is asked for.
pub const MARS_BEKKER_ASSUMED: BekkerParams = BekkerParams {
    k_c: 1.37e3,
    k_phi: 8.14e5,
    n: 1.0,
};

/// A named soil and where its numbers come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Name used in scenarios and on the command line (matched case-insensitively).
    pub name: &'static str,
    /// Human-readable name, e.g. "Viking 1".
    pub label: &'static str,
    /// The soil values.
    pub params: SoilParams,
    /// Where the values come from.
    pub source: &'static str,
}

const fn mars(
    name: &'static str,
    label: &'static str,
    cohesion_pa: f64,
    friction_angle_deg: f64,
) -> Preset {
    Preset {
        name,
        label,
        params: SoilParams {
            cohesion_pa,
            friction_angle_deg,
            shear_modulus_m: PAPER_SHEAR_MODULUS_M,
            bekker: Some(MARS_BEKKER_ASSUMED),
        },
        source: "paper section 5 (c, phi, k); Bekker moduli assumed (lunar simulant, Ishigami 2007)",
    }
}

/// Viking 1 lander site: c = 1.7 kPa, φ = 20° (paper section 5).
pub const VK1: Preset = mars("VK1", "Viking 1", 1700.0, 20.0);
/// Viking 2 lander site: c = 1.1 kPa, φ = 35° (paper section 5).
pub const VK2: Preset = mars("VK2", "Viking 2", 1100.0, 35.0);
/// Pathfinder site: c = 0.25 kPa, φ = 35° (paper section 5).
pub const PF: Preset = mars("PF", "Pathfinder", 250.0, 35.0);
/// MER sites: c = 5 kPa, φ = 20° (paper section 5).
pub const MER: Preset = mars("MER", "MER", 5000.0, 20.0);

/// Earth sandy loam (Land Locomotion Laboratory, 15 % moisture): c = 1.72 kPa, φ = 29°, n = 0.7,
/// k_c = 5.27 kN/m^1.7, k_φ = 1515.04 kN/m^2.7 (Wong, *Theory of Ground Vehicles*, table of terrain
/// values after Bekker, the source Iagnemma's Table 1 draws on: c = 1.7 kPa, φ = 29°). Wong gives no
/// k for this entry; the paper's k = 0.025 m is used, and with it the paper's Earth figure (262 N)
/// is reproduced.
pub const SANDY_LOAM: Preset = Preset {
    name: "SandyLoam",
    label: "Earth sandy loam",
    params: SoilParams {
        cohesion_pa: 1720.0,
        friction_angle_deg: 29.0,
        shear_modulus_m: PAPER_SHEAR_MODULUS_M,
        bekker: Some(BekkerParams {
            k_c: 5.27e3,
            k_phi: 1.51504e6,
            n: 0.7,
        }),
    },
    source: "Wong, Theory of Ground Vehicles (LLL sandy loam, 15% moisture); k from the paper",
};

/// Every preset, Mars soils first in the paper's Table 2 order.
pub const PRESETS: [Preset; 5] = [VK1, VK2, PF, MER, SANDY_LOAM];

/// Finds a preset by name (case-insensitive).
pub fn preset(name: &str) -> Result<&'static Preset, SoilError> {
    PRESETS
        .iter()
        .find(|p| p.name.eq_ignore_ascii_case(name))
        .ok_or_else(|| SoilError::UnknownPreset {
            name: name.to_owned(),
            valid: PRESETS.map(|p| p.name).join(", "),
        })
}

impl Preset {
    /// The validated soil.
    pub fn soil(&self) -> Result<Soil, SoilError> {
        self.params.compile()
    }
}
