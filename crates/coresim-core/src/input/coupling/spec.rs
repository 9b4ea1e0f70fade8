//! A device coupling as a file or a scenario states it (RON, `deny_unknown_fields`, every field
//! with a default, units in the names, angles in degrees), compiled into a [`VirtualCoupling`] for
//! a device's limits with errors naming the file, field and value.

use super::{CouplingParams, Guidance, Mapping, VirtualCoupling};
use crate::check::Checker;
use crate::input::device::DeviceLimits;
use crate::input::program::{LoadPoint, LoadPointSpec, PointNames, resolve_point};
use crate::math::{DQuat, DVec3};
use crate::scenario::ScenarioError;
use serde::Deserialize;

/// `Coupling(point: ToolTip, workspace_scale: 5, stiffness_n_per_m: 2000, ...)`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(rename = "Coupling", deny_unknown_fields, default)]
pub struct CouplingSpec {
    /// The rover point the device pulls. Default: the tool tip.
    pub point: LoadPointSpec,
    /// World metres per device metre. Default 5 (a 2 cm hand motion moves the proxy 10 cm).
    pub workspace_scale: f64,
    /// World position of the device's workspace origin, m (homing then places the proxy on the
    /// point). Default 0.
    pub workspace_offset_m: [f64; 3],
    /// Orientation of the device frame in the world: rotations about the world x, y and z axes, in
    /// that order, degrees. Default 0 (device axes are world axes).
    pub workspace_rotation_deg: [f64; 3],
    /// Spring between proxy and point, N/m (rover side). Default 2000.
    pub stiffness_n_per_m: f64,
    /// Damper between proxy and point, N·s/m (rover side). Default 10.
    pub damping_ns_per_m: f64,
    /// Device force per rover force. Default 0.1.
    pub force_scale: f64,
    /// Time the proxy takes to ease onto the point after engaging, s. Default 0.5.
    pub homing_s: f64,
    /// A fixture the proxy is held to, world frame. Default none.
    pub guidance: Option<GuidanceSpec>,
    /// The fixture's stiffness as the device renders it, N/m. Default 1000.
    pub guidance_stiffness_n_per_m: f64,
}

impl Default for CouplingSpec {
    fn default() -> Self {
        Self {
            point: LoadPointSpec::ToolTip,
            workspace_scale: 5.0,
            workspace_offset_m: [0.0; 3],
            workspace_rotation_deg: [0.0; 3],
            stiffness_n_per_m: 2000.0,
            damping_ns_per_m: 10.0,
            force_scale: 0.1,
            homing_s: 0.5,
            guidance: None,
            guidance_stiffness_n_per_m: 1000.0,
        }
    }
}

/// A fixture in a file: `Plane(point_m: (..), normal: (..))` or `Line(point_m: (..), direction:
/// (..))`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
pub enum GuidanceSpec {
    /// The plane through `point_m` (m, world) with normal `normal`.
    Plane { point_m: [f64; 3], normal: [f64; 3] },
    /// The line through `point_m` (m, world) along `direction`.
    Line {
        point_m: [f64; 3],
        direction: [f64; 3],
    },
}

impl CouplingSpec {
    /// The coupled point and the coupling, for a device with `limits`; `field` is where the spec
    /// sits in `file` (e.g. `device.coupling`).
    pub fn compile(
        &self,
        file: &str,
        field: &str,
        names: &PointNames,
        limits: DeviceLimits,
    ) -> Result<(LoadPoint, VirtualCoupling), ScenarioError> {
        let root = Checker::new(file);
        let c = root.at(field);
        let point = resolve_point(&self.point, file, &format!("{field}.point"), names)?;
        // The workspace mapping, by the names the file gives it; the coupling checks the rest.
        c.positive("workspace_scale", self.workspace_scale)?;
        let offset_m = DVec3::from_array(self.workspace_offset_m);
        c.ensure(
            offset_m.is_finite(),
            "workspace_offset_m",
            offset_m,
            "must be finite",
        )?;
        let deg = DVec3::from_array(self.workspace_rotation_deg);
        c.ensure(
            deg.is_finite(),
            "workspace_rotation_deg",
            deg,
            "every angle must be finite",
        )?;
        let r = deg * (std::f64::consts::PI / 180.0);
        let rotation =
            DQuat::from_rotation_z(r.z) * DQuat::from_rotation_y(r.y) * DQuat::from_rotation_x(r.x);
        let guidance = self.guidance.map(|g| match g {
            GuidanceSpec::Plane { point_m, normal } => Guidance::Plane {
                point_m: DVec3::from_array(point_m),
                normal: DVec3::from_array(normal),
            },
            GuidanceSpec::Line { point_m, direction } => Guidance::Line {
                point_m: DVec3::from_array(point_m),
                direction: DVec3::from_array(direction),
            },
        });
        let params = CouplingParams {
            mapping: Mapping {
                scale: self.workspace_scale,
                offset_m,
                rotation,
            },
            stiffness_n_per_m: self.stiffness_n_per_m,
            damping_ns_per_m: self.damping_ns_per_m,
            force_scale: self.force_scale,
            homing_s: self.homing_s,
            guidance,
            guidance_stiffness_n_per_m: self.guidance_stiffness_n_per_m,
        };
        let coupling = VirtualCoupling::checked(params, limits, &c)?;
        Ok((point, coupling))
    }
}
