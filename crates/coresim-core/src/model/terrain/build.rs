//! Scenario → Terrain: the surface (plane, DEM file or generated), the rocks, and the rover's placement
//! on them. Every refusal names the scenario file, the field and the value (and the DEM file).

use std::path::PathBuf;
use std::sync::Arc;

use super::dem::{self, MAX_SAMPLES};
use super::generate::{boulder_points, generate};
use super::heightmap::{Grid, HeightMap};
use super::rock::Rock;
use super::{Surface, Terrain, downhill_of, plane_axes};
use crate::check::Checker;
use crate::math::{DMat3, DQuat, DVec2, DVec3, Pose};
use crate::number::shown;
use crate::scenario::{
    DemSource, GeneratedSpec, HeightFieldSpec, Scenario, ScenarioError, SurfaceSpec,
    TerrainRockShape,
};

/// The terrain of `s`, its reference plane still the nominal one (see [`place_on`]).
pub fn build_terrain(s: &Scenario, c: &Checker) -> Result<Terrain, ScenarioError> {
    let t = &s.terrain;
    c.in_range("terrain.slope_deg", t.slope_deg, 0.0, 60.0)?;
    c.finite("terrain.downhill_heading_deg", t.downhill_heading_deg)?;
    let mut terrain = Terrain::inclined(
        t.slope_deg.to_radians(),
        t.downhill_heading_deg.to_radians(),
    );
    if let SurfaceSpec::HeightField(h) = &t.surface {
        if t.slope_deg != 0.0 {
            return Err(c.custom(
                "terrain.slope_deg",
                t.slope_deg,
                "tilts the plane only; a heightfield's slope is in its heights (Generated.slope_deg)",
            ));
        }
        terrain.surface = Surface::Height(Arc::new(height_map(s, h, c)?));
    }
    if t.rocks.len() > MAX_ROCKS {
        return Err(c.custom(
            "terrain.rocks",
            format!("{} rocks", t.rocks.len()),
            &format!("at most {MAX_ROCKS}: every wheel tests every rock each tick"),
        ));
    }
    for (i, r) in t.rocks.iter().enumerate() {
        terrain.rocks.push(rock(&terrain, r, i, c)?);
    }
    Ok(terrain)
}

fn height_map(s: &Scenario, h: &HeightFieldSpec, c: &Checker) -> Result<HeightMap, ScenarioError> {
    const FIELD: &str = "terrain.surface.HeightField";
    c.positive(&format!("{FIELD}.cell_m"), h.cell_m)?;
    c.finite(&format!("{FIELD}.center_m[0]"), h.center_m[0])?;
    c.finite(&format!("{FIELD}.center_m[1]"), h.center_m[1])?;
    let center = DVec2::from(h.center_m);
    let path_of = |p: &str| -> PathBuf {
        match &s.base_dir {
            Some(dir) => dir.join(p),
            None => PathBuf::from(p),
        }
    };
    let dem_err = |p: &str, e: dem::DemError| {
        c.custom::<ScenarioError>(
            &format!("{FIELD}.source.path"),
            format!("{p:?}"),
            &e.to_string(),
        )
    };
    let grid = match &h.source {
        DemSource::Png {
            path,
            height_scale_m,
            height_offset_m,
        } => {
            c.positive(&format!("{FIELD}.source.height_scale_m"), *height_scale_m)?;
            c.finite(&format!("{FIELD}.source.height_offset_m"), *height_offset_m)?;
            dem::read_png(&path_of(path), *height_scale_m, *height_offset_m)
                .map_err(|e| dem_err(path, e))?
        }
        DemSource::Csv { path, height_scale } => {
            c.positive(&format!("{FIELD}.source.height_scale"), *height_scale)?;
            dem::read_csv(&path_of(path), *height_scale).map_err(|e| dem_err(path, e))?
        }
        DemSource::Generated(g) => {
            check_generated(g, c)?;
            generate(g, h.cell_m, center)
        }
    };
    check_finite(&grid, c)?;
    check_slopes(&grid, h.cell_m, c)?;
    Ok(HeightMap::new(&grid, h.cell_m, center))
}

/// Most rocks on the ground (`terrain.rocks`): every wheel's contact tests each rock every tick.
pub const MAX_ROCKS: usize = 32;

/// Most craters of a generated surface: each is summed into every cell (1000 took 43 s to set up).
pub const MAX_CRATERS: usize = 64;

fn check_generated(g: &GeneratedSpec, c: &Checker) -> Result<(), ScenarioError> {
    const FIELD: &str = "terrain.surface.HeightField.source.Generated";
    for (i, n) in g.samples.iter().enumerate() {
        if !(2..=MAX_SAMPLES).contains(n) {
            return Err(c.custom(
                &format!("{FIELD}.samples[{i}]"),
                n,
                &format!("must be in [2, {MAX_SAMPLES}]"),
            ));
        }
    }
    c.in_range(&format!("{FIELD}.slope_deg"), g.slope_deg, 0.0, 60.0)?;
    c.finite(
        &format!("{FIELD}.downhill_heading_deg"),
        g.downhill_heading_deg,
    )?;
    c.non_negative(&format!("{FIELD}.roughness_m"), g.roughness_m)?;
    c.positive(&format!("{FIELD}.wavelength_m[0]"), g.wavelength_m[0])?;
    c.in_range(
        &format!("{FIELD}.wavelength_m[1]"),
        g.wavelength_m[1],
        f64::MIN_POSITIVE,
        g.wavelength_m[0],
    )?;
    c.in_range(
        &format!("{FIELD}.spectral_exponent"),
        g.spectral_exponent,
        -4.0,
        4.0,
    )?;
    if g.craters.len() > MAX_CRATERS {
        return Err(c.custom(
            &format!("{FIELD}.craters"),
            format!("{} craters", g.craters.len()),
            &format!("at most {MAX_CRATERS}: each one is summed into every cell of the grid"),
        ));
    }
    for (i, k) in g.craters.iter().enumerate() {
        c.finite(&format!("{FIELD}.craters[{i}].center_m[0]"), k.center_m[0])?;
        c.finite(&format!("{FIELD}.craters[{i}].center_m[1]"), k.center_m[1])?;
        c.positive(&format!("{FIELD}.craters[{i}].radius_m"), k.radius_m)?;
        c.non_negative(&format!("{FIELD}.craters[{i}].depth_m"), k.depth_m)?;
    }
    Ok(())
}

fn check_finite(g: &Grid, c: &Checker) -> Result<(), ScenarioError> {
    match g.heights_m.iter().position(|h| !h.is_finite()) {
        None => Ok(()),
        Some(k) => Err(c.custom(
            "terrain.surface.HeightField",
            g.heights_m[k],
            &format!(
                "height of sample ({}, {}) is not finite",
                k % g.nx,
                k / g.nx
            ),
        )),
    }
}

/// Steepest ground between two neighbouring samples of a heightfield, degrees: as a plane's
/// `terrain.slope_deg`, beyond it no rover stands and the wheel contacts mean nothing.
pub const MAX_HEIGHTFIELD_SLOPE_DEG: f64 = 60.0;

/// Refuses a heightfield steeper than [`MAX_HEIGHTFIELD_SLOPE_DEG`] between neighbouring samples.
fn check_slopes(g: &Grid, cell_m: f64, c: &Checker) -> Result<(), ScenarioError> {
    let most = MAX_HEIGHTFIELD_SLOPE_DEG.to_radians().tan() * cell_m;
    let at = |ix: usize, iy: usize| g.heights_m[ix + iy * g.nx];
    for iy in 0..g.ny {
        for ix in 0..g.nx {
            let neighbours = [(ix + 1, iy), (ix, iy + 1)];
            for (jx, jy) in neighbours
                .into_iter()
                .filter(|&(x, y)| x < g.nx && y < g.ny)
            {
                let rise = (at(jx, jy) - at(ix, iy)).abs();
                if rise > most {
                    return Err(c.custom(
                        "terrain.surface.HeightField",
                        format!("{} m rise over cell_m = {} m", shown(rise), shown(cell_m)),
                        &format!(
                            "between samples ({ix}, {iy}) and ({jx}, {jy}) the ground slopes {:.1}°, \
                             steeper than the {MAX_HEIGHTFIELD_SLOPE_DEG}° a plane may tilt; lower the \
                             height scale or raise cell_m",
                            (rise / cell_m).atan().to_degrees()
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

fn rock(
    terrain: &Terrain,
    r: &crate::scenario::TerrainRockSpec,
    i: usize,
    c: &Checker,
) -> Result<Rock, ScenarioError> {
    let field = format!("terrain.rocks[{i}]");
    c.finite(&format!("{field}.at_m[0]"), r.at_m[0])?;
    c.finite(&format!("{field}.at_m[1]"), r.at_m[1])?;
    c.finite(&format!("{field}.yaw_deg"), r.yaw_deg)?;
    let at = DVec2::from(r.at_m);
    let ground = terrain.ground_z(at).ok_or_else(|| {
        c.custom::<ScenarioError>(
            &format!("{field}.at_m"),
            format!("{:?}", r.at_m),
            "is off the terrain",
        )
    })?;
    let local: Vec<DVec3> = match &r.shape {
        TerrainRockShape::Block { size_m, sink_m } => {
            for (k, v) in size_m.iter().enumerate() {
                c.positive(&format!("{field}.shape.size_m[{k}]"), *v)?;
            }
            c.in_range(&format!("{field}.shape.sink_m"), *sink_m, 0.0, size_m[2])?;
            let h = DVec3::from(*size_m) * 0.5;
            (0..8)
                .map(|k| {
                    let s = |b| if k & b == 0 { -1.0 } else { 1.0 };
                    DVec3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z + h.z - sink_m)
                })
                .collect()
        }
        TerrainRockShape::Hull { points_m } => {
            for (k, p) in points_m.iter().enumerate() {
                for (a, v) in p.iter().enumerate() {
                    c.finite(&format!("{field}.shape.points_m[{k}][{a}]"), *v)?;
                }
            }
            points_m.iter().map(|p| DVec3::from(*p)).collect()
        }
        TerrainRockShape::Boulder { semi_axes_m, seed } => {
            for (k, v) in semi_axes_m.iter().enumerate() {
                c.positive(&format!("{field}.shape.semi_axes_m[{k}]"), *v)?;
            }
            boulder_points(*semi_axes_m, *seed)
        }
    };
    let turn = DQuat::from_rotation_z(r.yaw_deg.to_radians());
    let base = DVec3::new(at.x, at.y, ground);
    let world: Vec<DVec3> = local.iter().map(|p| base + turn * *p).collect();
    Rock::hull_of(&world).ok_or_else(|| {
        c.custom(
            &format!("{field}.shape"),
            format!("{:?}", r.shape),
            "spans no volume (needs at least 4 points not in one plane)",
        )
    })
}

/// Top of the ground or the rocks at world `xy`, m.
fn top_z(terrain: &Terrain, xy: DVec2) -> Option<f64> {
    let ground = terrain.ground_z(xy)?;
    Some(
        terrain
            .rocks
            .iter()
            .filter_map(|r| r.top_z(xy))
            .fold(ground, f64::max),
    )
}

/// Where the rover's wheels stand, in the rover frame.
pub struct Footprint<'a> {
    /// Wheel centres' horizontal positions, m.
    pub wheels_xy: &'a [DVec2],
    /// Their names, for messages.
    pub names: &'a [String],
    /// Wheel radius, m.
    pub radius_m: f64,
}

/// Places the rover (heading `heading_rad`, its wheels at `footprint`, chassis centre of mass at
/// rover-frame `chassis_com` m) with each wheel's rim down to the ground or a rock and the highest one
/// sunk by `sinkage_m` (m, on level ground); sets the terrain's reference plane to the least-squares
/// plane through the ground under the wheels. Refused when a wheel is off the terrain.
pub fn place_on(
    terrain: &mut Terrain,
    heading_rad: f64,
    footprint: &Footprint,
    chassis_com: DVec3,
    sinkage_m: f64,
    c: &Checker,
) -> Result<Pose, ScenarioError> {
    let (wheels_xy, wheel_names, radius_m) =
        (footprint.wheels_xy, footprint.names, footprint.radius_m);
    let yaw = DQuat::from_rotation_z(heading_rad);
    if terrain.is_bare_plane() {
        let sinkage = sinkage_m * terrain.slope_rad.cos();
        let rotation = DQuat::from_rotation_arc(DVec3::Z, terrain.normal) * yaw;
        return Ok(Pose::new(
            rotation * (chassis_com - DVec3::Z * sinkage),
            rotation,
        ));
    }
    let mut ground = Vec::with_capacity(wheels_xy.len());
    for (k, w) in wheels_xy.iter().enumerate() {
        let xy = (yaw * w.extend(0.0)).truncate();
        let z = top_z(terrain, xy).filter(|_| terrain.holds(xy, radius_m));
        let Some(z) = z else {
            return Err(c.custom(
                "terrain.surface.HeightField",
                format!("wheel {} at ({:.3}, {:.3}) m", wheel_names[k], xy.x, xy.y),
                "the rover stands outside the terrain (each wheel needs ground one radius inside \
                 its edge); move the grid (center_m) or enlarge it",
            ));
        };
        ground.push(DVec3::new(xy.x, xy.y, z));
    }
    // Least-squares plane z = a + b·x + c·y through the ground under the wheels.
    let (mut m, mut rhs) = (DMat3::ZERO, DVec3::ZERO);
    for g in &ground {
        let row = DVec3::new(1.0, g.x, g.y);
        m += DMat3::from_cols(row * row.x, row * row.y, row * row.z);
        rhs += row * g.z;
    }
    let [a, b, cy] = (m.inverse() * rhs).to_array();
    let normal = DVec3::new(-b, -cy, 1.0).normalize();
    let (_, level_downhill) = plane_axes(0.0, std::f64::consts::PI);
    let fallback = terrain.downhill.reject_from(normal).try_normalize();
    terrain.normal = normal;
    terrain.slope_rad = normal.z.clamp(-1.0, 1.0).acos();
    terrain.downhill = downhill_of(normal, fallback.unwrap_or(level_downhill));
    terrain.across = normal.cross(terrain.downhill);
    terrain.origin = DVec3::new(0.0, 0.0, a);
    let rotation = DQuat::from_rotation_arc(DVec3::Z, normal) * yaw;
    let lift = ground
        .iter()
        .zip(wheels_xy)
        .map(|(g, w)| g.z - (rotation * w.extend(0.0)).z)
        .fold(f64::NEG_INFINITY, f64::max);
    let origin = DVec3::Z * (lift - sinkage_m * normal.z);
    Ok(Pose::new(origin + rotation * chassis_com, rotation))
}
