//! The arm's fields: mount, links, per-joint lists, gains and limits, and the operational-space
//! controller's (`ArmSpec`, `OscSpec`).

use super::table::POSITIVE;
use super::{Bounds, Rows};
use crate::model::plausibility::MAX_ROVER_LENGTH_M;
use crate::scenario::{ArmSpec, ControllerSpec, LinkSpec, OscSpec};

pub(super) fn arm(r: &mut Rows, a: &ArmSpec) {
    r.value(
        "mount_m",
        &a.mount_m,
        Bounds::NONE,
        "base of the yaw joint in the rover frame",
    );
    r.row(
        "links",
        format!(
            "[{}]",
            a.links.iter().map(link).collect::<Vec<_>>().join(", ")
        ),
        Bounds::note("3 to 7 links; each length_m, radius_m in (0, 5]; mass_kg > 0"),
        "link after each joint (m, kg, m): yaw turret, pitches, roll flange",
    );
    r.row(
        "tool",
        link(&a.tool),
        Bounds::note("length_m, radius_m in (0, 5]; mass_kg > 0"),
        "the coring tool body along the tool axis (m, kg, m)",
    );
    // A link has no defaults: its fields are set one by one only where the text has the link.
    if r.in_text("tool").is_some() {
        r.within("tool", |r| {
            r.value(
                "length_m",
                &a.tool.length_m,
                POSITIVE.at_most(MAX_ROVER_LENGTH_M),
                "coring tool body length along the tool axis",
            );
            r.value(
                "mass_kg",
                &a.tool.mass_kg,
                POSITIVE,
                "coring tool body mass",
            );
            r.value(
                "radius_m",
                &a.tool.radius_m,
                POSITIVE.at_most(MAX_ROVER_LENGTH_M),
                "coring tool body radius (inertia, drawing)",
            );
        });
    }
    r.value(
        "joint_targets_deg",
        &a.joint_targets_deg,
        Bounds::note("one per link; each in [-180, 180] and within limits.arm_deg"),
        "joint set-points (0: straight forward and horizontal; + pitch tips down)",
    );
    r.value(
        "kp_nm_per_rad",
        &a.kp_nm_per_rad,
        Bounds::note("one per link; each in [0, 1e6]"),
        "proportional gains",
    );
    r.value(
        "kd_nms_per_rad",
        &a.kd_nms_per_rad,
        Bounds::note("one per link; each in [0, 1e5]"),
        "derivative gains",
    );
    r.value(
        "torque_limit_nm",
        &a.torque_limit_nm,
        Bounds::note("one per link; each > 0"),
        "actuator torque limits (symmetric)",
    );
    r.value(
        "gravity_compensation",
        &a.gravity_compensation,
        Bounds::NONE,
        "add the arm's gravity torque to each joint command",
    );
    r.text(
        "controller",
        "JointPd",
        "JointPd or Osc((..)): operational-space control of the tool",
    );
    if let ControllerSpec::Osc(o) = &a.controller {
        r.within("controller", |r| osc(r, o));
    }
    r.text(
        "tool_target",
        "None",
        "place the tool by inverse kinematics: Some((point_m: .., direction: ..))",
    );
}

/// A link as RON.
fn link(l: &LinkSpec) -> String {
    let n = super::ron;
    format!(
        "(length_m: {}, mass_kg: {}, radius_m: {})",
        n(&l.length_m),
        n(&l.mass_kg),
        n(&l.radius_m)
    )
}

fn osc(r: &mut Rows, o: &OscSpec) {
    r.value(
        "position_hz",
        &o.position_hz,
        POSITIVE,
        "natural frequency of the tip-position task",
    );
    r.value(
        "damping_ratio",
        &o.damping_ratio,
        POSITIVE,
        "damping ratio of the tip-position task",
    );
    r.value(
        "axis_hz",
        &o.axis_hz,
        POSITIVE,
        "natural frequency of the tool-axis task",
    );
    r.value(
        "axis_damping_ratio",
        &o.axis_damping_ratio,
        POSITIVE,
        "damping ratio of the tool-axis task",
    );
    r.value(
        "preload_n",
        &o.preload_n,
        Bounds::note("Some(x): x in [0, 10000]"),
        "preload pushed along the tool axis (None: the tool's); with a rock only",
    );
    r.value(
        "axial_damping_ns_per_m",
        &o.axial_damping_ns_per_m,
        POSITIVE,
        "damping along the tool axis while force-controlled",
    );
    r.value(
        "accommodation",
        &o.accommodation,
        Bounds::NONE,
        "hold the tip fixed in the world (off: relative to the chassis)",
    );
    r.value(
        "three_dof",
        &o.three_dof,
        Bounds::NONE,
        "freeze the yaw and roll joints (the paper's three-DOF variant)",
    );
    r.text(
        "step",
        "None",
        "a step of the tip target: Some((at_s: .., offset_m: ..))",
    );
}
