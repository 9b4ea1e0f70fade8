//! A four-joint arm (yaw, shoulder, elbow, roll — the paper's testbed arm had four): inverse kinematics
//! over its three task joints places the tool, and the operational-space controller presses it on a
//! rock with the forces in balance.

use coresim::runtime::CoringMonitor;
use coresim::runtime::Verdict;
use coresim::scenario::ControllerSpec;
use coresim::sim::State;

use crate::common;

#[test]
fn inverse_kinematics_places_the_four_joint_arms_tool_on_its_target() {
    let s = common::scenario("rocky8_arm4_core_osc.ron");
    let model = coresim::model::compile(&s, "arm4").expect("compiles");
    assert_eq!(model.layout.arm.count, 4);
    let placed = State::new(&model).snapshot;
    let target = s.arm.tool_target.as_ref().unwrap();
    // Rover frame: flat ground, heading 0, so the placement is a vertical shift.
    let shift = model.placement.position.z - s.rover.family().unwrap().chassis_height_m;
    let tip = placed.tool_tip - coresim::math::DVec3::Z * shift;
    let miss = (tip - coresim::math::DVec3::from_array(target.point_m)).length();
    assert!(miss < 1e-3, "tip {tip:?} is {miss} m from the target");
    assert!(
        placed.tool_axis.angle_between(coresim::math::DVec3::X) < 0.01,
        "axis {:?}",
        placed.tool_axis
    );
}

#[test]
fn the_four_joint_arm_presses_50_n_on_the_rock_with_the_forces_in_balance() {
    let mut s = common::scenario("rocky8_arm4_core_osc.ron");
    // The arm's own push, without the tool's impacts: 50 N along the axis.
    s.tool = None;
    let ControllerSpec::Osc(osc) = &mut s.arm.controller else {
        panic!("the scenario runs under OSC")
    };
    osc.preload_n = Some(50.0);
    let p = common::prepared_from(&s, "arm4 press");
    let model = &p.model;
    let mut monitor = CoringMonitor::new(s.tool_start_s);
    let end = common::run(&p, None, s.duration_s, |st| monitor.observe(model, st));
    let (coring, quality) = monitor.report(model, end.time_s(model));
    assert_eq!(coring.verdict, Verdict::Held, "{coring:?}");
    let snap = &end.snapshot;
    let rock = snap.rock.force;
    let along = -rock.dot(snap.tool_axis);
    assert!(
        (along - 50.0).abs() < 0.5,
        "the rock gets {along:.3} N along the axis"
    );
    // Static balance of the whole rover: ground + rock on the tool + weight = 0.
    let residual = snap.grf_sum() + rock + model.gravity * model.mass_kg();
    assert!(
        residual.length() < 0.01 * 50.0,
        "ΣGRF + rock + m·g = {residual:?} N"
    );
    assert!(
        quality.lateral_drift_peak_m < 1e-3,
        "the hole holds: {} m",
        quality.lateral_drift_peak_m
    );
}
