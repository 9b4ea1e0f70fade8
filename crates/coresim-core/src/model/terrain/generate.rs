//! Generated terrain and boulders, deterministic for a seed.
//!
//! Surface height = mean plane + roughness + craters:
//! - roughness: a sum of `MODES` plane waves with wavelengths spread log-uniformly over the band,
//!   random directions and phases, amplitude ∝ λ^β (a power-law spectrum; β = 1 is self-similar,
//!   Shepard et al. 2001, "The roughness of natural terrain", JGR 106(E12)), scaled to the requested
//!   root-mean-square height (RMS of a sum of sines: sqrt(Σ aᵢ²/2));
//! - craters: a parabolic bowl to a raised rim of 0.18 × the depth (fresh simple craters: depth
//!   0.196·D, rim height 0.036·D, Pike 1977), and ejecta outside falling off as (r/R)⁻³ (McGetchin,
//!   Settle & Head 1973).

use super::heightmap::Grid;
use crate::math::{DVec2, DVec3};
use crate::scenario::{CraterSpec, GeneratedSpec};

/// Number of plane waves in the roughness.
const MODES: usize = 64;
/// Rim height over crater depth (Pike 1977: 0.036 D / 0.196 D).
const RIM_PER_DEPTH: f64 = 0.18;

/// SplitMix64 (Steele, Lea & Flood 2014): a small, seedable, portable generator.
pub struct SplitMix(u64);

impl SplitMix {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Height of a crater of `c` at world `xy` relative to the surrounding surface, m.
fn crater_z(c: &CraterSpec, xy: DVec2) -> f64 {
    let t = (xy - DVec2::from(c.center_m)).length() / c.radius_m;
    let rim = RIM_PER_DEPTH * c.depth_m;
    if t < 1.0 {
        (c.depth_m + rim) * t * t - c.depth_m
    } else {
        rim / (t * t * t)
    }
}

/// The grid of `spec` with sample spacing `cell_m` (m), its centre at world `center` (m).
pub fn generate(spec: &GeneratedSpec, cell_m: f64, center: DVec2) -> Grid {
    let [nx, ny] = spec.samples;
    let slope = spec.slope_deg.to_radians();
    let heading = spec.downhill_heading_deg.to_radians();
    let downhill = DVec2::new(heading.cos(), heading.sin());
    let mut rng = SplitMix::new(spec.seed);
    let [long, short] = spec.wavelength_m;
    let waves: Vec<(DVec2, f64, f64)> = (0..MODES)
        .map(|k| {
            let f = (k as f64 + rng.unit()) / MODES as f64;
            let lambda = long * (short / long).powf(f);
            let dir = std::f64::consts::TAU * rng.unit();
            let phase = std::f64::consts::TAU * rng.unit();
            let wavevector = DVec2::new(dir.cos(), dir.sin()) * (std::f64::consts::TAU / lambda);
            (wavevector, phase, lambda.powf(spec.spectral_exponent))
        })
        .collect();
    let power: f64 = waves.iter().map(|w| 0.5 * w.2 * w.2).sum();
    let gain = if power > 0.0 {
        spec.roughness_m / power.sqrt()
    } else {
        0.0
    };
    let origin = center - 0.5 * DVec2::new((nx - 1) as f64, (ny - 1) as f64) * cell_m;
    let mut heights_m = Vec::with_capacity(nx * ny);
    for iy in 0..ny {
        for ix in 0..nx {
            let xy = origin + DVec2::new(ix as f64, iy as f64) * cell_m;
            let mut z = -slope.tan() * downhill.dot(xy);
            if gain > 0.0 {
                z += gain
                    * waves
                        .iter()
                        .map(|(k, phase, a)| a * (k.dot(xy) + phase).sin())
                        .sum::<f64>();
            }
            z += spec.craters.iter().map(|c| crater_z(c, xy)).sum::<f64>();
            heights_m.push(z);
        }
    }
    Grid { nx, ny, heights_m }
}

/// Points of a seeded boulder of semi-axes `semi_axes_m` (m): 24 random directions on the ellipsoid,
/// its centre at 0.6 of the vertical semi-axis above z = 0.
pub fn boulder_points(semi_axes_m: [f64; 3], seed: u64) -> Vec<DVec3> {
    let mut rng = SplitMix::new(seed ^ 0xB0_01DE_5EED);
    let axes = DVec3::from(semi_axes_m);
    (0..24)
        .map(|_| {
            // Uniform on the sphere (Archimedes: z uniform in [−1, 1]), then stretched.
            let z = 2.0 * rng.unit() - 1.0;
            let a = std::f64::consts::TAU * rng.unit();
            let r = (1.0 - z * z).sqrt();
            DVec3::new(r * a.cos(), r * a.sin(), z) * axes + DVec3::Z * (0.6 * axes.z)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rms(g: &Grid) -> f64 {
        let mean = g.heights_m.iter().sum::<f64>() / g.heights_m.len() as f64;
        (g.heights_m.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / g.heights_m.len() as f64)
            .sqrt()
    }

    #[test]
    fn roughness_has_the_requested_rms_and_a_seed_fixes_it() {
        let spec = GeneratedSpec {
            samples: [161, 161],
            roughness_m: 0.03,
            wavelength_m: [2.0, 0.2],
            ..GeneratedSpec::default()
        };
        let g = generate(&spec, 0.05, DVec2::ZERO);
        let r = rms(&g);
        // Random phases: the sample RMS of 64 waves over an 8 m patch is within ~20 % of the target.
        assert!((r - 0.03).abs() < 0.006, "rms {r}");
        assert_eq!(g, generate(&spec, 0.05, DVec2::ZERO));
        let other = generate(
            &GeneratedSpec {
                seed: 1,
                ..spec.clone()
            },
            0.05,
            DVec2::ZERO,
        );
        assert_ne!(g, other);
    }

    #[test]
    fn a_crater_has_its_floor_at_its_depth_and_its_rim_raised() {
        let c = CraterSpec {
            center_m: [1.0, 0.0],
            radius_m: 0.5,
            depth_m: 0.1,
        };
        assert!((crater_z(&c, DVec2::new(1.0, 0.0)) + 0.1).abs() < 1e-15);
        assert!((crater_z(&c, DVec2::new(1.5, 0.0)) - 0.018).abs() < 1e-15);
        assert!((crater_z(&c, DVec2::new(2.0, 0.0)) - 0.018 / 8.0).abs() < 1e-15);
    }

    #[test]
    fn a_sloped_surface_descends_toward_its_heading() {
        let spec = GeneratedSpec {
            samples: [3, 3],
            slope_deg: 25.0,
            downhill_heading_deg: 180.0,
            ..GeneratedSpec::default()
        };
        let g = generate(&spec, 1.0, DVec2::ZERO);
        // Downhill toward −x: the west column is lower by tan 25° per metre.
        let t = 25f64.to_radians().tan();
        assert!((g.heights_m[0] + t).abs() < 1e-15 && (g.heights_m[2] - t).abs() < 1e-15);
    }
}
