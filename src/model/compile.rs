//! Scenario → Model: validate every field, lay out the rover, place it on the terrain.

use std::time::Duration;

use super::arm::{ArmContext, compile_arm};
use super::arm_ground::{arm_points, check_placement};
use super::ik::{self, IkArm};
use super::layout::{WHEEL_NAMES, dof, wheel_index};
use super::rover::{layout, non_chassis_mass_kg};
use super::terrain::{build_terrain, place_on};
use super::validate::Checker;
use super::{Contact, ForcePoint, Friction, Model, SoilMap, SoilRegion, TractionLaw};
use crate::dynamics::DOF_COUNT;
use crate::math::{DVec2, DVec3};
use crate::scenario::{PointSpec, Scenario, ScenarioError};
use crate::soil::WheelSoil;

/// Compiles the plant of a parsed scenario: validates every field it reads and lays out and places the
/// rover. The run's script (pushes, tool, duration) is compiled by `runtime::RunScript::compile`, and the
/// rover is settled by `runtime::prepare`. `file` names the source in errors.
pub fn compile(s: &Scenario, file: &str) -> Result<Model, ScenarioError> {
    let c = Checker { file };
    if s.tick_rate_hz == 0 || 1_000_000_000 % s.tick_rate_hz != 0 {
        return Err(c.custom(
            "tick_rate_hz",
            s.tick_rate_hz,
            "must divide one second into whole nanoseconds (e.g. 500, 1000, 2000)",
        ));
    }
    c.non_negative("gravity_mps2", s.gravity_mps2)?;
    c.positive("slip_threshold_m", s.slip_threshold_m)?;

    let r = &s.rover;
    c.positive("rover.total_mass_kg", r.total_mass_kg)?;
    c.finite("rover.heading_deg", r.heading_deg)?;
    c.positive("rover.wheel_radius_m", r.wheel_radius_m)?;
    c.positive("rover.wheel_width_m", r.wheel_width_m)?;
    c.positive("rover.wheel_mass_kg", r.wheel_mass_kg)?;
    c.positive("rover.wheel_spacing_m", r.wheel_spacing_m)?;
    c.positive("rover.track_half_m", r.track_half_m)?;
    c.positive("rover.rocker_mass_kg", r.rocker_mass_kg)?;
    c.positive("rover.bogie_mass_kg", r.bogie_mass_kg)?;
    c.positive("rover.rocker_pivot_height_m", r.rocker_pivot_height_m)?;
    c.positive("rover.bogie_pivot_height_m", r.bogie_pivot_height_m)?;
    c.positive("rover.chassis_height_m", r.chassis_height_m)?;
    for (i, v) in r.chassis_size_m.iter().enumerate() {
        c.positive(&format!("rover.chassis_size_m[{i}]"), *v)?;
    }
    if r.track_half_m <= 0.5 * r.wheel_width_m + 0.025 {
        return Err(c.custom(
            "rover.track_half_m",
            r.track_half_m,
            "leaves no room for the rocker inside the wheel",
        ));
    }

    let a = &s.arm;
    for (i, v) in a.mount_m.iter().enumerate() {
        c.finite(&format!("arm.mount_m[{i}]"), *v)?;
    }
    for (i, l) in a.links.iter().chain(std::iter::once(&a.tool)).enumerate() {
        let name = if i < 5 {
            format!("arm.links[{i}]")
        } else {
            "arm.tool".to_string()
        };
        c.positive(&format!("{name}.length_m"), l.length_m)?;
        c.positive(&format!("{name}.mass_kg"), l.mass_kg)?;
        c.positive(&format!("{name}.radius_m"), l.radius_m)?;
    }
    for i in 0..5 {
        c.finite(
            &format!("arm.joint_targets_deg[{i}]"),
            a.joint_targets_deg[i],
        )?;
        c.non_negative(&format!("arm.kp_nm_per_rad[{i}]"), a.kp_nm_per_rad[i])?;
        c.non_negative(&format!("arm.kd_nms_per_rad[{i}]"), a.kd_nms_per_rad[i])?;
        c.positive(&format!("arm.torque_limit_nm[{i}]"), a.torque_limit_nm[i])?;
    }

    let f = &s.friction;
    c.non_negative("friction.static_mu", f.static_mu)?;
    c.in_range("friction.dynamic_mu", f.dynamic_mu, 0.0, f.static_mu)?;
    c.non_negative("friction.viscous_ns_per_m", f.viscous_ns_per_m)?;
    c.positive("friction.grip_n_per_m", f.grip_n_per_m)?;
    c.non_negative("friction.grip_damping_ns_per_m", f.grip_damping_ns_per_m)?;
    c.positive("contact.stiffness_n_per_m", s.contact.stiffness_n_per_m)?;
    c.non_negative("contact.damping_ns_per_m", s.contact.damping_ns_per_m)?;

    let chassis_mass = r.total_mass_kg - non_chassis_mass_kg(r, a);
    if chassis_mass <= 0.0 {
        return Err(c.custom(
            "rover.total_mass_kg",
            r.total_mass_kg,
            &format!(
                "is not more than the wheels, rockers, bogies, arm and tool ({:.2} kg)",
                non_chassis_mass_kg(r, a)
            ),
        ));
    }
    let soil_law = |field: &str, spec: &crate::soil::SoilSpec| {
        let soil = spec
            .compile()
            .map_err(|e| c.custom(field, format!("{spec:?}"), &e.to_string()))?;
        let wheel = WheelSoil {
            radius_m: r.wheel_radius_m,
            width_m: r.wheel_width_m,
            contact_angle: s.soil_contact_angle,
        };
        wheel.validate(&soil).map_err(|e| {
            c.custom(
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
    super::plausibility::check(s, &c)?;

    let layout = layout(r, a, chassis_mass);
    let mut terrain = build_terrain(s, &c)?;
    let gravity = DVec3::new(0.0, 0.0, -s.gravity_mps2);
    // Rest the rover on the ground with each wheel sunk by its share of the normal load.
    let level_sinkage = r.total_mass_kg * s.gravity_mps2 / 6.0 / s.contact.stiffness_n_per_m;
    let wheels_xy = layout.wheel_centers.map(|w| w.truncate());
    let placement = place_on(
        &mut terrain,
        r.heading_deg.to_radians(),
        &wheels_xy,
        r.wheel_radius_m,
        layout.chassis_com,
        level_sinkage,
        &c,
    )?;
    let set_points = a.joint_targets_deg.map(f64::to_radians);
    let targets_rad = match &a.tool_target {
        Some(target) => ik::solve(
            &c,
            target,
            &IkArm {
                tree: &layout.tree,
                tool_body: layout.tool_dyn_body,
                tip: layout.tool.tip,
                chassis_com: layout.chassis_com,
                range_rad: s
                    .limits
                    .arm_deg
                    .map(|(lo, hi)| (lo.to_radians(), hi.to_radians())),
            },
            set_points,
        )?,
        None => set_points,
    };
    let mut placement_q = [0.0; DOF_COUNT];
    placement_q[dof::ARM_0..].copy_from_slice(&targets_rad);
    let arm_points = arm_points(a, &layout.tool);
    check_placement(
        &c,
        a,
        &terrain,
        &layout.tree,
        &arm_points,
        &crate::sim::Configuration {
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
    })
}

/// Resolves a point name.
pub fn force_point(c: &Checker, field: &str, p: &PointSpec) -> Result<ForcePoint, ScenarioError> {
    Ok(match p {
        PointSpec::ToolTip => ForcePoint::ToolTip,
        PointSpec::Chassis => ForcePoint::Chassis,
        PointSpec::Wheel(name) => ForcePoint::Wheel(wheel_index(name).ok_or_else(|| {
            c.custom(
                field,
                format!("Wheel({name:?})"),
                &format!("unknown wheel; one of {}", WHEEL_NAMES.join(", ")),
            )
        })?),
    })
}
