//! The scenario's fields, struct by struct (`scenario::spec`, `terrain_spec`, `arm_control`), with the
//! bounds `model::compile`, `model::plausibility`, `model::limits`, `model::rock` and
//! `runtime::RunScript` enforce. The coring tool's are in `tool`.

use super::{Bounds, Rows};
use crate::model::plausibility::{
    MAX_DURATION_S, MAX_GRAVITY_MPS2, MAX_TICK_RATE_HZ, MAX_TOTAL_MASS_KG, MAX_WHEEL_RADIUS_M,
    MIN_WHEEL_RADIUS_M,
};
use crate::scenario::{
    ArmSpec, ContactSpec, ControllerSpec, FrictionSpec, LimitsSpec, LinkSpec, OscSpec, PushSpec,
    Rover, RoverSpec, Scenario, TerrainSpec,
};

const POSITIVE: Bounds = Bounds::positive();
const NON_NEGATIVE: Bounds = Bounds::non_negative();

pub(super) fn scenario(r: &mut Rows, s: &Scenario) {
    r.value(
        "name",
        &s.name,
        Bounds::NONE,
        "title shown in summaries and renders",
    );
    r.value(
        "tick_rate_hz",
        &s.tick_rate_hz,
        Bounds::above(0.0, false).at_most(f64::from(MAX_TICK_RATE_HZ)).and(
            "divides 1 s into whole nanoseconds; at least 10 ticks per period of the stiffest spring",
        ),
        "physics rate",
    );
    r.value(
        "gravity_mps2",
        &s.gravity_mps2,
        NON_NEGATIVE.at_most(MAX_GRAVITY_MPS2),
        "gravitational acceleration (Mars 3.693; 0 is free flight)",
    );
    r.value(
        "duration_s",
        &s.duration_s,
        POSITIVE.at_most(MAX_DURATION_S).and("at least one tick"),
        "default run length (`run --duration` overrides it)",
    );
    r.value(
        "slip_threshold_m",
        &s.slip_threshold_m,
        POSITIVE,
        "a wheel's accumulated sliding beyond which it counts as slipped",
    );
    r.within("terrain", |r| terrain(r, &s.terrain));
    rover(r, &s.rover);
    r.within("arm", |r| arm(r, &s.arm));
    r.within("friction", |r| friction(r, &s.friction));
    r.within("contact", |r| contact(r, &s.contact));
    r.value(
        "soil",
        &s.soil,
        Bounds::note("a preset name or soil parameters the soil model accepts"),
        "wheel–soil traction replacing friction's Coulomb limit, e.g. Some(Preset(\"VK2\"))",
    );
    r.value(
        "soil_contact_angle",
        &s.soil_contact_angle,
        Bounds::note("theta_rad in (0, π/2]; sinkage_m in [0, wheel radius]"),
        "how the wheel–soil contact angle is found",
    );
    super::tool::tool(r, s.tool.as_ref());
    r.value(
        "tool_start_s",
        &s.tool_start_s,
        NON_NEGATIVE,
        "when the tool starts pressing",
    );
    r.text(
        "push",
        "None",
        "a scripted force: zero, a linear ramp, then held",
    );
    if let Some(p) = &s.push {
        r.within("push", |r| push(r, p));
    }
    r.text(
        "rock",
        "None",
        "the rock face the tool presses on (None: an ideal force at the tip)",
    );
    if let Some(rock) = &s.rock {
        r.within("rock", |r| {
            r.text(
                "shape",
                "Plane",
                "Plane, Box(half_extents_m: ..) or TerrainRock(i)",
            );
            r.text(
                "placement",
                "AtToolTip",
                "AtToolTip or At(point_m: .., normal: ..)",
            );
            r.value(
                "stiffness_n_per_m",
                &rock.stiffness_n_per_m,
                POSITIVE,
                "normal stiffness of the tool–rock contact",
            );
            r.value(
                "damping_ns_per_m",
                &rock.damping_ns_per_m,
                NON_NEGATIVE,
                "normal damping of the tool–rock contact",
            );
            r.value(
                "friction_mu",
                &rock.friction_mu,
                NON_NEGATIVE,
                "Coulomb coefficient across the tool axis (the bit in its hole)",
            );
            r.value(
                "grip_n_per_m",
                &rock.grip_n_per_m,
                POSITIVE,
                "tangential stiffness while the bit sticks in its hole",
            );
            r.value(
                "grip_damping_ns_per_m",
                &rock.grip_damping_ns_per_m,
                NON_NEGATIVE,
                "tangential damping while the bit sticks",
            );
        });
    }
    r.within("limits", |r| limits(r, &s.limits));
    r.text(
        "pushes",
        "[]",
        "a force program: loads, each a timeline of segments at a point (as `inject --script`)",
    );
}

fn terrain(r: &mut Rows, t: &TerrainSpec) {
    r.value(
        "slope_deg",
        &t.slope_deg,
        Bounds::within(0.0, 60.0),
        "inclination of the plane (surface: Plane only)",
    );
    r.value(
        "downhill_heading_deg",
        &t.downhill_heading_deg,
        Bounds::NONE,
        "direction the plane descends, from world +x toward +y",
    );
    r.text(
        "surface",
        "Plane",
        "the ground's shape: Plane or HeightField((source: .., cell_m: ..))",
    );
    r.text("rocks", "[]", "convex rocks lying on the ground");
    r.text(
        "soil_regions",
        "[]",
        "soil by region: polygons and their soils",
    );
}

fn rover(r: &mut Rows, rover: &Rover) {
    match rover {
        Rover::Family(f) => r.within("rover", |r| family(r, f)),
        Rover::Tree { description, .. } => {
            r.text(
                "rover",
                "",
                "a tree description (or URDF): its bodies are not listed here",
            );
            // `File("..")` wraps a path, not a struct: --set reaches the fields of an inline tree or a
            // `Urdf(..)` only.
            let named = r.in_text("rover").is_some_and(|t| !t.starts_with("File"));
            if named {
                r.within("rover", |r| {
                    r.value(
                        "total_mass_kg",
                        &description.total_mass_kg,
                        Bounds::note(
                            "Some(x): x > 0 and at most 10000, above the other bodies' mass",
                        ),
                        "total mass (None: the bodies' sum); the chassis takes the difference",
                    );
                    r.value(
                        "heading_deg",
                        &description.heading_deg,
                        Bounds::NONE,
                        "yaw about the terrain normal, from world +x",
                    );
                });
            }
        }
        Rover::File(_) | Rover::Urdf(_) => r.text("rover", "", "the rover's file, not read yet"),
    }
}

fn family(r: &mut Rows, f: &RoverSpec) {
    r.value(
        "wheels",
        &f.wheels,
        Bounds::note("4 or 6"),
        "6: rocker-bogie; 4: rockers only",
    );
    r.value(
        "total_mass_kg",
        &f.total_mass_kg,
        POSITIVE.at_most(MAX_TOTAL_MASS_KG).and(
            "above the wheels', rockers', bogies' and arm's mass (the chassis takes the rest)",
        ),
        "total mass with arm, tool and mast",
    );
    r.value(
        "heading_deg",
        &f.heading_deg,
        Bounds::NONE,
        "yaw about the terrain normal, from world +x",
    );
    r.value(
        "wheel_radius_m",
        &f.wheel_radius_m,
        Bounds::within(MIN_WHEEL_RADIUS_M, MAX_WHEEL_RADIUS_M),
        "wheel radius",
    );
    r.value("wheel_width_m", &f.wheel_width_m, POSITIVE, "wheel width");
    r.value(
        "wheel_mass_kg",
        &f.wheel_mass_kg,
        POSITIVE,
        "one wheel with its drive and steering motors",
    );
    r.value(
        "wheel_spacing_m",
        &f.wheel_spacing_m,
        POSITIVE,
        "from the rover's middle to the front and to the rear wheels",
    );
    r.value(
        "track_half_m",
        &f.track_half_m,
        POSITIVE.and("more than wheel_width_m/2 + 0.025 (room for the rocker)"),
        "from the centre line to each wheel's mid-plane",
    );
    r.value("rocker_mass_kg", &f.rocker_mass_kg, POSITIVE, "one rocker");
    r.value(
        "bogie_mass_kg",
        &f.bogie_mass_kg,
        POSITIVE,
        "one bogie (six wheels only)",
    );
    r.value(
        "rocker_pivot_height_m",
        &f.rocker_pivot_height_m,
        POSITIVE,
        "rocker pivots above ground",
    );
    r.value(
        "bogie_pivot_height_m",
        &f.bogie_pivot_height_m,
        POSITIVE,
        "bogie pivots above ground (six wheels only)",
    );
    r.value(
        "chassis_size_m",
        &f.chassis_size_m,
        Bounds::note("each > 0"),
        "chassis box (length, width, height)",
    );
    r.value(
        "chassis_height_m",
        &f.chassis_height_m,
        POSITIVE,
        "chassis centre above ground",
    );
}

fn arm(r: &mut Rows, a: &ArmSpec) {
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
        Bounds::note("3 to 7 links; each length_m, mass_kg, radius_m > 0"),
        "link after each joint (m, kg, m): yaw turret, pitches, roll flange",
    );
    r.row(
        "tool",
        link(&a.tool),
        Bounds::note("each > 0"),
        "the coring tool body along the tool axis (m, kg, m)",
    );
    // A link has no defaults: its fields are set one by one only where the text has the link.
    if r.in_text("tool").is_some() {
        r.within("tool", |r| {
            r.value(
                "length_m",
                &a.tool.length_m,
                POSITIVE,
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
                POSITIVE,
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
        Bounds::note("one per link; each >= 0"),
        "proportional gains",
    );
    r.value(
        "kd_nms_per_rad",
        &a.kd_nms_per_rad,
        Bounds::note("one per link; each >= 0"),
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
        Bounds::note("Some(x): x >= 0"),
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

fn friction(r: &mut Rows, f: &FrictionSpec) {
    r.value(
        "static_mu",
        &f.static_mu,
        NON_NEGATIVE,
        "static (break-away) coefficient",
    );
    r.value(
        "dynamic_mu",
        &f.dynamic_mu,
        NON_NEGATIVE.and("<= static_mu"),
        "dynamic (sliding) coefficient",
    );
    r.value(
        "viscous_ns_per_m",
        &f.viscous_ns_per_m,
        NON_NEGATIVE,
        "viscous term while sliding, per wheel",
    );
    r.value(
        "grip_n_per_m",
        &f.grip_n_per_m,
        POSITIVE.and("at least 10 ticks per period of a wheel's share on it"),
        "tangential stiffness of a sticking contact, per wheel",
    );
    r.value(
        "grip_damping_ns_per_m",
        &f.grip_damping_ns_per_m,
        NON_NEGATIVE,
        "damping of a sticking contact, per wheel",
    );
}

fn contact(r: &mut Rows, c: &ContactSpec) {
    r.value(
        "stiffness_n_per_m",
        &c.stiffness_n_per_m,
        POSITIVE.and("static sinkage at most 0.25 wheel radius; at least 10 ticks per period"),
        "normal stiffness per wheel",
    );
    r.value(
        "damping_ns_per_m",
        &c.damping_ns_per_m,
        NON_NEGATIVE,
        "normal damping per wheel",
    );
}

fn push(r: &mut Rows, p: &PushSpec) {
    r.text(
        "point",
        "ToolTip",
        "where it acts: ToolTip, Chassis or Wheel(\"lf\")",
    );
    r.value(
        "force_n",
        &p.force_n,
        Bounds::NONE,
        "final force, world frame",
    );
    r.value("start_s", &p.start_s, NON_NEGATIVE, "when the ramp starts");
    r.value(
        "ramp_s",
        &p.ramp_s,
        NON_NEGATIVE,
        "ramp duration (0: a step)",
    );
}

fn limits(r: &mut Rows, l: &LimitsSpec) {
    r.value(
        "rocker_deg",
        &l.rocker_deg,
        POSITIVE,
        "rocker differential stops, ± (180 or more: none)",
    );
    r.value(
        "bogie_deg",
        &l.bogie_deg,
        POSITIVE,
        "bogie stops relative to their rocker, ± (180 or more: none)",
    );
    r.value(
        "arm_deg",
        &l.arm_deg,
        Bounds::note("one (min, max) per link, min < max"),
        "arm joint stops",
    );
    r.value(
        "arm_rate_radps",
        &l.arm_rate_radps,
        Bounds::note("one per link; each > 0"),
        "arm joint rate limits",
    );
    r.value(
        "stiffness_nm_per_rad",
        &l.stiffness_nm_per_rad,
        POSITIVE,
        "stiffness of every stop",
    );
    r.value(
        "damping_nms_per_rad",
        &l.damping_nms_per_rad,
        NON_NEGATIVE,
        "damping of every stop; the brake above a rate limit",
    );
}
