//! Placement by inverse kinematics: a tool target given as a point and a direction in the rover frame.

use crate::common;

use coresim::math::DVec3;
use coresim::scenario::ToolTargetSpec;

/// The settled-free placement's tool tip and axis in the rover frame for `target`.
fn placed(point: [f64; 3], direction: [f64; 3]) -> Result<(DVec3, DVec3), String> {
    let mut s = common::scenario("rocky8_flat.ron");
    s.arm.tool_target = Some(ToolTargetSpec {
        point_m: point,
        direction,
    });
    let model = coresim::model::compile(&s, "ik.ron").map_err(|e| e.to_string())?;
    let state = coresim::sim::State::new(&model);
    // Rover frame: the placement's chassis pose undone (flat ground, heading 0: a vertical shift).
    let shift =
        model.placement.position - DVec3::new(0.0, 0.0, s.rover.family().unwrap().chassis_height_m);
    Ok((state.snapshot.tool_tip - shift, state.snapshot.tool_axis))
}

#[test]
fn straight_down_and_horizontal_targets_are_placed_within_a_millimetre() {
    for (point, dir) in [
        ([0.75, 0.14, 0.15], [0.0, 0.0, -1.0]),
        ([1.05, 0.14, 0.45], [1.0, 0.0, 0.0]),
        ([0.9, 0.4, 0.35], [0.9 - 0.26, 0.4 - 0.14, 0.0]),
    ] {
        let (tip, axis) = placed(point, dir).expect("reachable");
        let want = DVec3::from_array(dir).normalize();
        eprintln!("target {point:?} {dir:?}: tip {tip:.4?}, axis {axis:.4?}");
        // The yaw axis stands at (0.26, 0.14) in x, y: the last target's axis lies in the arm's plane.
        assert!(
            (tip - DVec3::from_array(point)).length() < 1e-3,
            "tip {tip:?}"
        );
        assert!(axis.angle_between(want) < 0.01, "axis {axis:?}");
    }
}

#[test]
fn an_unreachable_target_names_itself_and_the_nearest_reachable_pose() {
    let msg = placed([2.5, 0.14, 0.4], [1.0, 0.0, 0.0]).expect_err("out of reach");
    eprintln!("{msg}");
    assert!(
        msg.starts_with("ik.ron: field `arm.tool_target` = (point_m: [2.5, 0.14, 0.4]"),
        "{msg}"
    );
    assert!(msg.contains("nearest reachable pose: tip at ("), "{msg}");
    // A direction the arm's plane cannot hold at that point (azimuth off the arm's plane).
    let msg = placed([0.9, 0.14, 0.35], [0.0, 1.0, 0.0]).expect_err("azimuth off the plane");
    assert!(msg.contains("unreachable within the joint stops"), "{msg}");
}
