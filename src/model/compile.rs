//! Scenario → Model: validate every field, lay out the rover, place it on the terrain.

use std::time::Duration;

use super::layout::{WHEEL_NAMES, dof, wheel_index};
use super::rover::{layout, non_chassis_mass_kg};
use super::validate::Checker;
use super::{Contact, ForcePoint, Friction, Model, Terrain, TractionLaw};
use crate::control::{ArmController, JointPd};
use crate::dynamics::DOF_COUNT;
use crate::math::{DQuat, DVec3, Pose};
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
    c.in_range("terrain.slope_deg", s.terrain.slope_deg, 0.0, 60.0)?;
    c.finite(
        "terrain.downhill_heading_deg",
        s.terrain.downhill_heading_deg,
    )?;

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
    let traction = match &s.soil {
        None => TractionLaw::Coulomb,
        Some(spec) => {
            let soil = spec
                .compile()
                .map_err(|e| c.custom("soil", format!("{spec:?}"), &e.to_string()))?;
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
            TractionLaw::Soil { soil, wheel }
        }
    };
    super::plausibility::check(s, &c)?;

    let layout = layout(r, a, chassis_mass);
    let terrain = Terrain::inclined(
        s.terrain.slope_deg.to_radians(),
        s.terrain.downhill_heading_deg.to_radians(),
    );
    let gravity = DVec3::new(0.0, 0.0, -s.gravity_mps2);
    // Rest the rover on the plane with each wheel sunk by its share of the normal load.
    let sinkage = r.total_mass_kg * s.gravity_mps2 * terrain.slope_rad.cos()
        / 6.0
        / s.contact.stiffness_n_per_m;
    let rotation = DQuat::from_rotation_arc(DVec3::Z, terrain.normal)
        * DQuat::from_rotation_z(r.heading_deg.to_radians());
    let placement = Pose::new(
        rotation * (layout.chassis_com - DVec3::Z * sinkage),
        rotation,
    );
    let targets_rad = a.joint_targets_deg.map(f64::to_radians);
    let mut placement_q = [0.0; DOF_COUNT];
    placement_q[dof::ARM_0..].copy_from_slice(&targets_rad);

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
        controller: ArmController::JointPd(JointPd {
            targets_rad,
            kp: a.kp_nm_per_rad,
            kd: a.kd_nms_per_rad,
            torque_limit_nm: a.torque_limit_nm,
            gravity_compensation: a.gravity_compensation,
        }),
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
