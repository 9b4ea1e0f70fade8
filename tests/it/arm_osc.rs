//! Operational-space control of the tool on the rock face: the preload by force control, the hole held
//! across the tool axis, a tip step, and the ground reactions balancing what the arm pushes.

use crate::common;

use coresim::math::DVec3;
use coresim::runtime::Prepared;
use coresim::scenario::{ControllerSpec, Scenario};

/// The OSC coring scenario without the tool's own dynamics: the arm pushes `preload` on the rock.
fn static_press(preload: f64) -> Scenario {
    let mut s = common::scenario("rocky8_core_osc.ron");
    s.tool = None;
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.preload_n = Some(preload);
    }
    s
}

/// Means from `from_s` to the end of (rock force on the tool, ΣGRF).
fn means(p: &Prepared, from_s: f64) -> (DVec3, DVec3, f64) {
    let (mut rock, mut grf, mut n, mut drift) = (DVec3::ZERO, DVec3::ZERO, 0.0, 0.0_f64);
    let from = (from_s * f64::from(p.model.tick_rate_hz)) as u64;
    let tip0 = p.start.snapshot.tool_tip;
    common::run(p, None, p.script.duration_s, |s| {
        if s.tick > from {
            rock += s.snapshot.rock.force;
            grf += s.snapshot.grf_sum();
            n += 1.0;
        }
        let d = s.snapshot.tool_tip - tip0;
        drift = drift.max((d - DVec3::X * d.x).length());
    });
    (rock / n, grf / n, drift)
}

#[test]
fn the_osc_holds_a_50_n_preload_on_the_rock_and_the_ground_carries_weight_minus_preload() {
    let p = common::prepared_from(&static_press(50.0), "static_press");
    let (rock, grf, drift) = means(&p, 2.5);
    let weight = p.model.weight_n();
    eprintln!(
        "rock on tool {rock:.4?} N, ΣGRF {grf:.4?} N, weight {weight:.3} N, lateral drift {drift:.2e} m"
    );
    assert!(
        (rock.length() - 50.0).abs() < 0.5,
        "contact force {:.3} N",
        rock.length()
    );
    let residual = grf + rock + p.model.gravity * p.model.mass_kg();
    assert!(
        residual.length() < 0.005 * weight,
        "ΣGRF + rock + m·g = {residual:.4?} N"
    );
}

#[test]
fn vertical_coring_under_osc_unloads_the_wheels_by_the_preload() {
    // The bundled vertical scenario: the cored rock is a terrain rock (a block) under the tool.
    let mut s = common::scenario("rocky8_core_vertical.ron");
    s.tool = None;
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.preload_n = Some(50.0);
    }
    let p = common::prepared_from(&s, "vertical_press");
    assert_eq!(
        p.model.rock.as_ref().and_then(|r| r.terrain_index()),
        Some(0)
    );
    let (rock, grf, _) = means(&p, 2.5);
    let weight = p.model.weight_n();
    eprintln!("vertical: rock on tool {rock:.4?} N, ΣGRF {grf:.4?} N, weight {weight:.3} N");
    assert!(
        (rock.z - 50.0).abs() < 0.5,
        "the rock pushes the tool up by {:.3} N",
        rock.z
    );
    assert!(
        (grf.z - (weight - rock.z)).abs() < 0.005 * weight,
        "ΣFz {:.3} N vs m·g − preload {:.3} N",
        grf.z,
        weight - rock.z
    );
}

/// The step response of the tip: (settling time to within 2 % of the step, s; overshoot past the
/// step, m; peak tilt of the tool axis, rad; final error, m).
fn step_response(step: DVec3, at_s: f64) -> (f64, f64, f64, f64) {
    let mut s = common::scenario("rocky8_core_osc.ron");
    s.tool = None;
    s.rock = None;
    s.duration_s = at_s + 1.5;
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.step = Some(coresim::scenario::TargetStepSpec {
            at_s,
            offset_m: step.to_array(),
        });
    }
    let p = common::prepared_from(&s, "step");
    let tip0 = p.start.snapshot.tool_tip;
    let axis0 = p.start.snapshot.tool_axis;
    let (mut last_out, mut overshoot, mut tilt, mut err) = (at_s, 0.0_f64, 0.0_f64, 0.0);
    let dir = step.normalize();
    common::run(&p, None, s.duration_s, |st| {
        let t = st.time_s(&p.model);
        let moved = st.snapshot.tool_tip - tip0;
        let axis = st.snapshot.tool_axis;
        tilt = tilt.max(axis.angle_between(axis0));
        if t > at_s {
            err = (moved - step).length();
            if err > 0.02 * step.length() {
                last_out = t;
            }
            overshoot = overshoot.max(moved.dot(dir) - step.length());
        }
    });
    (last_out - at_s, overshoot, tilt, err)
}

#[test]
fn a_2_cm_tip_step_settles_within_0_4_s_with_under_5_percent_overshoot() {
    // Up, sideways, back toward the rover. The task is critically damped at 5 Hz (2 % settling of an
    // ideal second-order step: 5.8/ω = 0.19 s); the chassis on its wheel springs and the self-motion
    // of the arm add to it. Sideways, the tool axis turns with the yaw: for this arm (roll about the
    // tool axis) the axis's azimuth follows the tip's lateral position, 0.02 m / 0.9 m ≈ 0.022 rad.
    for step in [
        DVec3::new(0.0, 0.0, 0.02),
        DVec3::new(0.0, 0.02, 0.0),
        DVec3::new(-0.02, 0.0, 0.0),
    ] {
        let (settle, overshoot, tilt, err) = step_response(step, 0.5);
        eprintln!(
            "step {step:?}: settles (2 %) in {settle:.3} s, overshoot {overshoot:.2e} m, peak tilt {tilt:.2e} rad, final error {err:.2e} m"
        );
        assert!(settle < 0.4, "{step:?}: settles in {settle:.3} s");
        assert!(overshoot < 0.001, "{step:?}: overshoot {overshoot:.2e} m");
        assert!(tilt < 0.035, "{step:?}: tool axis tilted {tilt:.3} rad");
        assert!(err < 1e-4, "{step:?}: final error {err:.2e} m");
    }
}

#[test]
fn force_control_on_an_arm_straight_along_its_axis_is_refused_naming_the_pose() {
    // The fully extended arm (the paper's Fig. 10 pose): no joint moves the tip along the tool axis, so
    // τ = Jᵀ·F is zero for the preload and the arm would never press; refused, not a silent abort.
    let mut s = common::scenario("rocky8_core_horizontal.ron");
    s.arm.joint_targets_deg = vec![0.0; 5];
    let e = coresim::runtime::prepare(&s, "straight.ron")
        .expect_err("refused")
        .to_string();
    assert!(
        e.starts_with("straight.ron: field `arm.joint_targets_deg` = [0.0, 0.0, 0.0, 0.0, 0.0]"),
        "{e}"
    );
    assert!(e.contains("cannot press the rock; bend the elbow"), "{e}");
    // The bundled pose, elbow bent 30°, is accepted.
    common::prepared("rocky8_core_horizontal.ron");
}
