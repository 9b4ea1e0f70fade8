//! The scenario's fields, struct by struct (`scenario::spec`, `terrain_spec`, `arm_control`), with the
//! bounds `model::compile`, `model::plausibility`, `model::limits`, `model::rock` and
//! `runtime::RunScript` enforce. The rover's are in `rover`, the arm's in `arm`, the coring tool's in `tool`.

use super::arm::arm;
use super::rover::rover;
use super::{Bounds, Rows};
use crate::input::program::{LoadSpec, SegmentSpec};
use crate::model::plausibility::{MAX_DURATION_S, MAX_GRAVITY_MPS2, MAX_MU, MAX_TICK_RATE_HZ};
use crate::scenario::{ContactSpec, FrictionSpec, LimitsSpec, Scenario, TerrainSpec};

pub(super) const POSITIVE: Bounds = Bounds::positive();
pub(super) const NON_NEGATIVE: Bounds = Bounds::non_negative();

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
    r.text(
        "operation",
        "[]",
        "a whole sampling operation: timed phases Approach((..)) .. Stow((..)) in the paper's order",
    );
    r.value(
        "stabilization",
        &s.stabilization,
        Bounds::note("strategy Brakes, Arm, Wheels or ArmWheels; wheels: the rover's wheel names"),
        "how the rover holds the hole against slip (None: braked, the arm's own accommodation)",
    );
    r.within("wheel_drive", |r| {
        let d = &s.wheel_drive;
        r.value(
            "motor_torque_limit_nm",
            &d.motor_torque_limit_nm,
            POSITIVE,
            "each wheel motor's torque limit (times gear_ratio at the wheel)",
        );
        r.value(
            "gear_ratio",
            &d.gear_ratio,
            POSITIVE,
            "each wheel drive's gear ratio, motor turns per wheel turn",
        );
        r.value(
            "resolution_rad",
            &d.resolution_rad,
            POSITIVE,
            "the smallest commanded wheel rotation",
        );
    });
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
    let rocks = r.in_text("rocks").unwrap_or("[]").to_string();
    r.row(
        "rocks",
        super::one_line(&rocks),
        Bounds::note("at most 32"),
        "convex rocks lying on the ground",
    );
    r.text(
        "soil_regions",
        "[]",
        "soil by region: polygons and their soils",
    );
}

fn friction(r: &mut Rows, f: &FrictionSpec) {
    r.value(
        "static_mu",
        &f.static_mu,
        Bounds::within(0.0, MAX_MU),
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

/// The push's rows, as it is written (`scenario::push::FIELDS`), from the load it is read as.
fn push(r: &mut Rows, p: &LoadSpec) {
    r.text(
        "point",
        "ToolTip",
        "where it acts: ToolTip, Chassis, WheelCentre(\"lf\"), ContactPatch(\"lf\") or Body(..)",
    );
    let Some(&SegmentSpec::RampHold {
        start_s,
        ramp_s,
        to,
    }) = p.force.first()
    else {
        return;
    };
    r.value(
        "force_n",
        &to,
        Bounds::note("magnitude <= 1e5 N"),
        "final force, world frame",
    );
    r.value("start_s", &start_s, NON_NEGATIVE, "when the ramp starts");
    r.value("ramp_s", &ramp_s, NON_NEGATIVE, "ramp duration (0: a step)");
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
