//! Scenario → Model: validate every field, lay out the rover, place it on the terrain.

use std::time::Duration;

use super::arm::{ArmContext, compile_arm};
use super::arm_ground::check_placement;
use super::description::compile_description;
use super::family::compile_family;
use super::ik::{self, IkArm};
use super::layout::MAX_ARM_JOINTS;
use super::plausibility::{MAX_KD_NMS_PER_RAD, MAX_KP_NM_PER_RAD, MAX_MU};
use super::terrain::{Footprint, build_terrain, place_on};
use super::{Contact, Friction, Model, SoilMap, SoilRegion, TractionLaw};
use crate::check::Checker;
use crate::control::ArmArray;
use crate::dynamics::Configuration;
use crate::math::{DVec2, DVec3};
use crate::scenario::{Rover, Scenario, ScenarioError, UrdfSource};
use crate::soil::WheelSoil;

/// Compiles the plant of a parsed scenario: validates every field it reads and lays out and places the
/// rover. The run's script (pushes, tool, duration) is compiled by `runtime::RunScript::compile`, and the
/// rover is settled by `runtime::prepare`. `file` names the source in errors.
pub fn compile(s: &Scenario, file: &str) -> Result<Model, ScenarioError> {
    let c = Checker::new(file);
    if s.tick_rate_hz == 0 || 1_000_000_000 % s.tick_rate_hz != 0 {
        return Err(c.custom(
            "tick_rate_hz",
            s.tick_rate_hz,
            "must divide one second into whole nanoseconds (e.g. 500, 1000, 2000)",
        ));
    }
    c.non_negative("gravity_mps2", s.gravity_mps2)?;
    c.positive("slip_threshold_m", s.slip_threshold_m)?;

    let rover = match &s.rover {
        Rover::Family(r) => compile_family(&c, r, &s.arm)?,
        Rover::Tree {
            description,
            file: from,
        } => {
            let dc = Checker::new(from.as_deref().unwrap_or(file));
            compile_description(&dc, description)?
        }
        Rover::File(path) | Rover::Urdf(UrdfSource { path, .. }) => {
            return Err(c.custom(
                "rover",
                path.display(),
                "was not read: load the scenario with `scenario::load`, which reads the rover's file",
            ));
        }
    };
    let a = &s.arm;
    let joints = rover.layout.arm.count;
    per_joint(
        &c,
        "arm.joint_targets_deg",
        a.joint_targets_deg.len(),
        joints,
    )?;
    per_joint(&c, "arm.kp_nm_per_rad", a.kp_nm_per_rad.len(), joints)?;
    per_joint(&c, "arm.kd_nms_per_rad", a.kd_nms_per_rad.len(), joints)?;
    per_joint(&c, "arm.torque_limit_nm", a.torque_limit_nm.len(), joints)?;
    for i in 0..joints {
        c.finite(
            &format!("arm.joint_targets_deg[{i}]"),
            a.joint_targets_deg[i],
        )?;
        c.in_range(
            &format!("arm.kp_nm_per_rad[{i}]"),
            a.kp_nm_per_rad[i],
            0.0,
            MAX_KP_NM_PER_RAD,
        )?;
        c.in_range(
            &format!("arm.kd_nms_per_rad[{i}]"),
            a.kd_nms_per_rad[i],
            0.0,
            MAX_KD_NMS_PER_RAD,
        )?;
        c.positive(&format!("arm.torque_limit_nm[{i}]"), a.torque_limit_nm[i])?;
    }

    let f = &s.friction;
    c.non_negative("friction.static_mu", f.static_mu)?;
    c.in_range("friction.static_mu", f.static_mu, 0.0, MAX_MU)?;
    c.in_range("friction.dynamic_mu", f.dynamic_mu, 0.0, f.static_mu)?;
    c.non_negative("friction.viscous_ns_per_m", f.viscous_ns_per_m)?;
    c.positive("friction.grip_n_per_m", f.grip_n_per_m)?;
    c.non_negative("friction.grip_damping_ns_per_m", f.grip_damping_ns_per_m)?;
    c.positive("contact.stiffness_n_per_m", s.contact.stiffness_n_per_m)?;
    c.non_negative("contact.damping_ns_per_m", s.contact.damping_ns_per_m)?;

    let soil_law =
        |field: &str, spec: &crate::soil::SoilSpec| -> Result<TractionLaw, ScenarioError> {
            let soil = spec.compile().map_err(|e| {
                c.custom::<ScenarioError>(field, format!("{spec:?}"), &e.to_string())
            })?;
            let wheel = WheelSoil {
                radius_m: rover.wheel_radius_m,
                width_m: rover.wheel_width_m,
                contact_angle: s.soil_contact_angle,
            };
            wheel.validate(&soil).map_err(|e| {
                c.custom::<ScenarioError>(
                    "soil_contact_angle",
                    format!("{:?}", s.soil_contact_angle),
                    &e.to_string(),
                )
            })?;
            Ok(TractionLaw::Soil { soil, wheel })
        };
    let traction = match &s.soil {
        None => TractionLaw::Coulomb,
        Some(spec) => soil_law("soil", spec)?,
    };
    let mut soil_map = SoilMap::default();
    for (i, region) in s.terrain.soil_regions.iter().enumerate() {
        let field = format!("terrain.soil_regions[{i}]");
        if region.polygon_m.len() < 3 {
            return Err(c.custom(
                &format!("{field}.polygon_m"),
                format!("{:?}", region.polygon_m),
                "needs at least 3 corners",
            ));
        }
        for (k, p) in region.polygon_m.iter().enumerate() {
            c.finite(&format!("{field}.polygon_m[{k}][0]"), p[0])?;
            c.finite(&format!("{field}.polygon_m[{k}][1]"), p[1])?;
        }
        soil_map.regions.push(SoilRegion {
            polygon: region.polygon_m.iter().map(|p| DVec2::from(*p)).collect(),
            law: soil_law(&format!("{field}.soil"), &region.soil)?,
        });
    }
    super::plausibility::check(s, &c, &rover)?;
    let drive = super::wheel_drive::compile_drive(&c, s, &rover.layout)?;

    let layout = rover;
    let mut terrain = build_terrain(s, &c)?;
    let gravity = DVec3::new(0.0, 0.0, -s.gravity_mps2);
    // Rest the rover on the ground with each wheel sunk by its share of the normal load.
    let wheel_count = layout.wheels.len() as f64;
    let level_sinkage =
        layout.total_mass_kg * s.gravity_mps2 / wheel_count / s.contact.stiffness_n_per_m;
    let wheels_xy: Vec<DVec2> = layout.wheel_centers.iter().map(|w| w.truncate()).collect();
    let placement = place_on(
        &mut terrain,
        layout.heading_deg.to_radians(),
        &Footprint {
            wheels_xy: &wheels_xy,
            names: &layout.layout.wheel_names,
            radius_m: layout.wheel_radius_m,
        },
        layout.chassis_com,
        level_sinkage,
        &c,
    )?;
    let arm_joints = layout.layout.arm;
    let set_points = arm_array(a.joint_targets_deg.iter().map(|d| d.to_radians()));
    let targets_rad = match &a.tool_target {
        Some(target) => ik::solve(
            &c,
            target,
            &IkArm {
                tree: &layout.tree,
                tool_body: layout.tool_dyn_body,
                tip: layout.tool.tip,
                axis: layout.tool.axis,
                chassis_com: layout.chassis_com,
                arm: arm_joints,
                range_rad: arm_array(
                    s.limits
                        .arm_deg
                        .iter()
                        .map(|(lo, hi)| (lo.to_radians(), hi.to_radians())),
                ),
                free: ik::task_joints(arm_joints, false),
            },
            set_points,
        )?,
        None => set_points,
    };
    let mut placement_q = [0.0; crate::dynamics::MAX_DOFS];
    placement_q[arm_joints.dof(0)..arm_joints.dof(joints)].copy_from_slice(&targets_rad[..joints]);
    let arm_points = layout.arm_points.clone();
    check_placement(
        &c,
        a,
        &terrain,
        &layout.tree,
        &arm_points,
        &Configuration {
            base: placement,
            q: placement_q,
        },
        s.rock.as_ref().and_then(|r| r.shape.terrain_index()),
    )?;
    let arm = compile_arm(
        &c,
        s,
        &ArmContext {
            tree: &layout.tree,
            terrain: &terrain,
            tool_body: layout.tool_dyn_body,
            tip: layout.tool.tip,
            tool_axis: layout.tool.axis,
            arm: arm_joints,
            bogies: layout.layout.arm.first_dof - 1,
            placement,
            placement_q,
            targets_rad,
        },
    )?;

    Ok(Model {
        name: s.name.clone(),
        source: file.to_string(),
        tick_rate_hz: s.tick_rate_hz,
        tick: Duration::from_nanos(1_000_000_000 / u64::from(s.tick_rate_hz)),
        dt_s: 1.0 / f64::from(s.tick_rate_hz),
        gravity,
        terrain,
        tree: layout.tree,
        chassis_com: layout.chassis_com,
        layout: layout.layout,
        bodies: layout.bodies,
        wheels: layout.wheels,
        controller: arm.controller,
        rock: arm.rock,
        limits: arm.limits,
        arm_points,
        tool_dyn_body: layout.tool_dyn_body,
        tool: layout.tool,
        friction: Friction {
            static_mu: f.static_mu,
            dynamic_mu: f.dynamic_mu,
            viscous_ns_per_m: f.viscous_ns_per_m,
            grip_n_per_m: f.grip_n_per_m,
            grip_damping_ns_per_m: f.grip_damping_ns_per_m,
        },
        traction,
        soil_map,
        contact: Contact {
            stiffness_n_per_m: s.contact.stiffness_n_per_m,
            damping_ns_per_m: s.contact.damping_ns_per_m,
        },
        placement,
        placement_q,
        slip_threshold_m: s.slip_threshold_m,
        drive,
    })
}

/// Refuses a per-joint list whose length is not the arm's joint count.
pub(super) fn per_joint(
    c: &Checker,
    field: &str,
    len: usize,
    joints: usize,
) -> Result<(), ScenarioError> {
    if len == joints {
        return Ok(());
    }
    Err(c.custom(
        field,
        format!("{len} values"),
        &format!("needs one value per arm joint: the arm has {joints} (`arm.links`)"),
    ))
}

/// The per-joint values of `values` (at most `MAX_ARM_JOINTS`, checked by the caller) in a fixed array.
fn arm_array<T: Copy + Default>(values: impl Iterator<Item = T>) -> ArmArray<T> {
    let mut out = [T::default(); MAX_ARM_JOINTS];
    for (slot, v) in out.iter_mut().zip(values) {
        *slot = v;
    }
    out
}
