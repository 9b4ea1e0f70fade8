//! What a scenario says about the ground: a plane (the default) or a heightfield (a DEM file or a
//! generated surface), rocks the wheels can rest on, and soil by region. World frame: x, y horizontal,
//! z up.

use serde::Deserialize;

/// The ground.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerrainSpec {
    /// Inclination of the plane from horizontal, degrees, in [0, 60]. Only for `surface: Plane`; a
    /// heightfield carries its own slope (`Generated.slope_deg`).
    pub slope_deg: f64,
    /// Direction (in the world x–y plane, degrees from +x toward +y) in which the plane descends.
    pub downhill_heading_deg: f64,
    /// The ground's shape: `Plane` (infinite, through the origin) or `HeightField((...))`.
    pub surface: SurfaceSpec,
    /// Convex rocks lying on the ground; each wheel rests on whichever of ground and rocks it sinks
    /// into deepest. At most 32 (`model::terrain::MAX_ROCKS`).
    pub rocks: Vec<TerrainRockSpec>,
    /// Soil by region: each wheel's traction uses the first region whose polygon holds its contact
    /// point, and the scenario's `soil` (or the Coulomb `friction`) elsewhere.
    pub soil_regions: Vec<SoilRegionSpec>,
}

impl Default for TerrainSpec {
    fn default() -> Self {
        Self {
            slope_deg: 0.0,
            downhill_heading_deg: 180.0,
            surface: SurfaceSpec::Plane,
            rocks: Vec::new(),
            soil_regions: Vec::new(),
        }
    }
}

/// The ground's shape.
#[derive(Clone, Debug, Default, Deserialize)]
pub enum SurfaceSpec {
    /// The inclined plane of `slope_deg` and `downhill_heading_deg`, without end.
    #[default]
    Plane,
    /// A finite heightfield (parry3d's `HeightField`), triangulated between samples.
    HeightField(HeightFieldSpec),
}

/// A grid of heights.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeightFieldSpec {
    /// Where the heights come from.
    pub source: DemSource,
    /// Spacing of the samples in x and y, m (> 0).
    pub cell_m: f64,
    /// World x, y of the grid's centre, m.
    #[serde(default)]
    pub center_m: [f64; 2],
}

/// Source of a heightfield's samples. Files are read relative to the scenario file. In a file, row 0
/// is the grid's north edge (largest y) and column 0 its west edge (smallest x), as on a map.
#[derive(Clone, Debug, Deserialize)]
pub enum DemSource {
    /// 16-bit greyscale PNG: height = `height_offset_m + height_scale_m · value / 65535`, m.
    Png {
        path: String,
        /// Height of a full-scale (65535) sample above a zero one, m.
        height_scale_m: f64,
        /// Height of a zero sample, m.
        #[serde(default)]
        height_offset_m: f64,
    },
    /// Comma-separated heights, one grid row a line: height = `height_scale · value`, m.
    Csv {
        path: String,
        /// Metres per unit in the file (1 for a file in metres).
        #[serde(default = "one")]
        height_scale: f64,
    },
    /// A seeded surface: a plane, a random roughness spectrum and craters.
    Generated(GeneratedSpec),
}

fn one() -> f64 {
    1.0
}

/// A generated surface: height = plane + roughness + craters, deterministic for a seed.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GeneratedSpec {
    /// Samples in x and y (each ≥ 2; at most 2049).
    pub samples: [usize; 2],
    /// Inclination of the mean plane, degrees, in [0, 60].
    pub slope_deg: f64,
    /// Direction in which the mean plane descends, degrees from +x toward +y.
    pub downhill_heading_deg: f64,
    /// Root-mean-square height of the roughness, m (0: no roughness).
    pub roughness_m: f64,
    /// Longest and shortest wavelength of the roughness, m.
    pub wavelength_m: [f64; 2],
    /// Spectral exponent β: the amplitude of a wave of length λ goes as λ^β (β = 1: a self-similar
    /// surface, slopes equal at every scale), dimensionless.
    pub spectral_exponent: f64,
    /// Bowl-shaped craters with a raised rim; at most 64 (`model::terrain::MAX_CRATERS`).
    pub craters: Vec<CraterSpec>,
    /// Seed of the roughness's random phases and directions.
    pub seed: u64,
}

impl Default for GeneratedSpec {
    fn default() -> Self {
        Self {
            samples: [121, 121],
            slope_deg: 0.0,
            downhill_heading_deg: 180.0,
            roughness_m: 0.0,
            wavelength_m: [4.0, 0.3],
            spectral_exponent: 1.0,
            craters: Vec::new(),
            seed: 0,
        }
    }
}

/// A crater.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CraterSpec {
    /// World x, y of the centre, m.
    pub center_m: [f64; 2],
    /// Rim radius, m (> 0).
    pub radius_m: f64,
    /// Depth of the floor below the surrounding surface, m (≥ 0).
    pub depth_m: f64,
}

/// A rock: a convex shape placed on the ground.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerrainRockSpec {
    /// World x, y where it lies, m. The shape's z = 0 is the ground height there.
    pub at_m: [f64; 2],
    /// Turn about the vertical, degrees.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Its shape, in its own frame (z up from the ground).
    pub shape: TerrainRockShape,
}

/// Shape of a rock, in the rock's frame.
#[derive(Clone, Debug, Deserialize)]
pub enum TerrainRockShape {
    /// A block of size (x, y, z), m, standing on its base, buried by `sink_m` (m).
    Block {
        size_m: [f64; 3],
        #[serde(default)]
        sink_m: f64,
    },
    /// The convex hull of these points, m (at least 4, not coplanar).
    Hull { points_m: Vec<[f64; 3]> },
    /// A seeded boulder: the hull of 24 random points on an ellipsoid of these semi-axes (x, y, z), m,
    /// its centre 0.6 of the vertical semi-axis above the ground (a fifth of its height buried).
    Boulder {
        semi_axes_m: [f64; 3],
        #[serde(default)]
        seed: u64,
    },
}

/// A soil region: a polygon in the world x–y plane and its soil.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoilRegionSpec {
    /// Corners in order (either sense), world x, y, m; at least 3.
    pub polygon_m: Vec<[f64; 2]>,
    /// The soil there, e.g. `Preset("VK1")`.
    pub soil: crate::soil::SoilSpec,
}
